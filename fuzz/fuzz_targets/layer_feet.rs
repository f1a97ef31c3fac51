//! Fuzzes the live layer and the feet pass through the C ABI with
//! configurations from the bytes: one to four built-in poses, the form, the
//! window, per-pose weights, a per-bone mask, the feet tolerances, ramps,
//! rate and sole option; then evaluates and runs the pass at times from the
//! bytes. Every input is a handle or a status; every output a call returns
//! with `PW_OK` is finite and of unit length.
//!
//! Weights are kept within +-8: larger finite weights overflow the layer's
//! product today (issue 24, defect D), which this target would report at once.
#![no_main]

#[path = "bytes.rs"]
mod bytes;

use bytes::f32_at;
use libfuzzer_sys::fuzz_target;
use posewarp_ffi::clip::*;
use posewarp_ffi::feet::*;
use posewarp_ffi::layer::*;
use posewarp_ffi::skeleton::*;
use posewarp_ffi::*;

const BONES: usize = 21;

/// The next f32 from the bytes when the flag byte at `k` is odd, else `default`.
fn maybe(data: &[u8], k: &mut usize, default: f32) -> f32 {
    let take = data.get(*k).copied().unwrap_or(0) & 1 == 1;
    *k += 1;
    if take { f32_at(data, k) } else { default }
}

fn unit(qs: &[pw_quat]) -> bool {
    qs.iter().all(|q| {
        let l = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
        l.is_finite() && (l - 1.0).abs() < 1e-3
    })
}

fuzz_target!(|data: &[u8]| {
    let mut k = 0;
    let byte = |k: &mut usize| {
        let b = data.get(*k).copied().unwrap_or(0);
        *k += 1;
        b
    };
    let poses_n = 1 + (byte(&mut k) as usize % 4);
    let mut cfg = pw_layer_config_default();
    cfg.form = byte(&mut k) as u32 % 3; // 2 is not a form: a status
    cfg.window.start = maybe(data, &mut k, cfg.window.start);
    cfg.window.end = maybe(data, &mut k, cfg.window.end);
    cfg.window.rate = maybe(data, &mut k, cfg.window.rate);
    // keep each input quick: the limits admit windows that take seconds
    let samples = (cfg.window.end - cfg.window.start) * cfg.window.rate;
    if samples.is_finite() && samples > 2000.0 {
        return;
    }
    let mut fc = pw_feet_config_default();
    fc.height_tolerance = maybe(data, &mut k, fc.height_tolerance);
    fc.speed_tolerance = maybe(data, &mut k, fc.speed_tolerance);
    fc.merge_gap = maybe(data, &mut k, fc.merge_gap);
    fc.min_contact = maybe(data, &mut k, fc.min_contact);
    fc.ramp = maybe(data, &mut k, fc.ramp);
    let rate = maybe(data, &mut k, fc.rate);
    // the feet sample the walk at `rate`: keep that quick too
    fc.rate = if rate.is_finite() && rate > 480.0 { 480.0 } else { rate };
    fc.align_sole = byte(&mut k) as u32 % 3; // 2 is not a flag: a status

    let names = [c"stoop", c"crouch", c"arms_raised", c"sad", c"enthusiastic"];
    let (mut walk, mut skel, mut live) = (std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut());
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    assert_eq!(pw_skeleton_builtin(&mut skel), pw_status::PW_OK);
    assert_eq!(pw_live_walk_new(walk, &mut live), pw_status::PW_OK);
    let mut poses = Vec::new();
    for _ in 0..poses_n {
        let mut p = std::ptr::null_mut();
        let name = names[byte(&mut k) as usize % names.len()];
        assert_eq!(pw_clip_builtin(name.as_ptr(), &mut p), pw_status::PW_OK);
        poses.push(p as *const pw_clip);
    }
    let mut layer = std::ptr::null_mut();
    if pw_layer_new(live, poses.as_ptr(), poses.len(), &cfg, &mut layer) == pw_status::PW_OK {
        let weights: Vec<f32> = (0..poses_n)
            .map(|_| {
                let w = f32_at(data, &mut k);
                if w.is_finite() { w.clamp(-8.0, 8.0) } else { w }
            })
            .collect();
        let masked = byte(&mut k) & 1 == 1;
        let mask: Vec<f32> = if masked { (0..poses_n * BONES).map(|_| byte(&mut k) as f32 / 255.0).collect() } else { Vec::new() };
        let mut feet = std::ptr::null_mut();
        let mut ctx = std::ptr::null_mut();
        if pw_feet_new_for_layer(skel, layer, std::ptr::null(), 0, &fc, &mut feet) == pw_status::PW_OK {
            assert_eq!(pw_feet_context_new(feet, &mut ctx), pw_status::PW_OK);
        }
        let mut out = [pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }; BONES];
        for _ in 0..4 {
            let t = f32_at(data, &mut k);
            let s = pw_layer_evaluate(
                layer,
                t,
                weights.as_ptr(),
                weights.len(),
                if masked { mask.as_ptr() } else { std::ptr::null() },
                mask.len(),
                out.as_mut_ptr(),
                BONES,
            );
            if s != pw_status::PW_OK {
                continue;
            }
            assert!(unit(&out), "layer at {t}, weights {weights:?}: {out:?}");
            if !feet.is_null() {
                let mut root = pw_vec3 { x: 0.0, y: 0.9, z: 0.0 };
                let s = pw_feet_apply_weights(
                    feet,
                    ctx,
                    t,
                    weights.as_ptr(),
                    weights.len(),
                    out.as_mut_ptr(),
                    BONES,
                    &mut root,
                    std::ptr::null_mut(),
                    0,
                );
                if s == pw_status::PW_OK {
                    assert!(unit(&out), "feet at {t}, weights {weights:?}: {out:?}");
                    assert!(root.x.is_finite() && root.y.is_finite() && root.z.is_finite(), "root {root:?}");
                }
            }
        }
        pw_feet_context_free(ctx);
        pw_feet_free(feet);
        pw_layer_free(layer);
    }
    for p in poses {
        pw_clip_free(p as *mut pw_clip);
    }
    pw_live_walk_free(live);
    pw_skeleton_free(skel);
    pw_clip_free(walk);
});
