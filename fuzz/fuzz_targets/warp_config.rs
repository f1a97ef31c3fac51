//! Fuzzes `pw_warping_new` with any configuration (window, schedule, mode,
//! method, smoothing, time-warp terms, all from the bytes) on the built-in
//! walk and a pose, then reads every source at times from the bytes. Every
//! input is a warp or a status; every read of a warp is a status, and a
//! rotation it returns is a unit quaternion.
#![no_main]

#[path = "bytes.rs"]
mod bytes;

use bytes::f32_at;
use libfuzzer_sys::fuzz_target;
use posewarp_ffi::clip::*;
use posewarp_ffi::warping::*;
use posewarp_ffi::*;

fuzz_target!(|data: &[u8]| {
    let mut k = 0;
    let mut cfg = pw_warp_config_default();
    let fields: [&mut f32; 14] = [
        &mut cfg.window.start,
        &mut cfg.window.end,
        &mut cfg.window.rate,
        &mut cfg.schedule.walk1,
        &mut cfg.schedule.blend1,
        &mut cfg.schedule.warp,
        &mut cfg.schedule.blend2,
        &mut cfg.timewarp.bend_weight,
        &mut cfg.timewarp.stretch_weight,
        &mut cfg.timewarp.kb,
        &mut cfg.timewarp.eb,
        &mut cfg.timewarp.ks,
        &mut cfg.timewarp.es,
        &mut cfg.timewarp.cs,
    ];
    // each field: keep the default (byte 0) or take the next four bytes
    for f in fields {
        if data.get(k).copied().unwrap_or(0) & 1 == 1 {
            k += 1;
            *f = f32_at(data, &mut k);
        } else {
            k += 1;
        }
    }
    let small = |b: Option<&u8>| b.copied().unwrap_or(0) as u32;
    let mode = small(data.get(k)) % 3;
    cfg.method = small(data.get(k + 1)) % 3;
    cfg.smoothing = small(data.get(k + 2)) % 7;
    k += 3;
    // keep each input quick: the limits admit windows that take seconds
    let samples = (cfg.window.end - cfg.window.start) * cfg.window.rate;
    if samples.is_finite() && samples > 2000.0 {
        return;
    }
    let (mut walk, mut pose) = (std::ptr::null_mut(), std::ptr::null_mut());
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    let names = [c"stoop", c"crouch", c"arms_raised", c"sad", c"enthusiastic"];
    let name = names[small(data.get(k)) as usize % names.len()];
    k += 1;
    assert_eq!(pw_clip_builtin(name.as_ptr(), &mut pose), pw_status::PW_OK);
    let mut w = std::ptr::null_mut();
    if pw_warping_new(walk, pose, &cfg, mode, &mut w) == pw_status::PW_OK {
        let mut out = [pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; 21];
        for _ in 0..4 {
            let t = f32_at(data, &mut k);
            for source in 0..5u32 {
                if pw_warping_rotations(w, source, t, out.as_mut_ptr(), 21) == pw_status::PW_OK {
                    for q in &out {
                        let l = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
                        assert!((l - 1.0).abs() < 1e-3, "source {source} at {t}: {q:?}");
                    }
                }
            }
        }
        pw_warping_free(w);
    }
    pw_clip_free(pose);
    pw_clip_free(walk);
});
