//! Fuzzes `pw_clip_new` through the C ABI: the bytes become a bone count,
//! per-bone key counts and the keys' floats (any bit patterns: NaN,
//! infinities, huge and denormal values, unsorted times). Every input is a
//! clip or a status; a clip is then read at a few times.
#![no_main]

#[path = "bytes.rs"]
mod bytes;

use bytes::f32_at;
use libfuzzer_sys::fuzz_target;
use posewarp_ffi::clip::*;
use posewarp_ffi::*;

fuzz_target!(|data: &[u8]| {
    if data.len() < 2 {
        return;
    }
    let bones = (data[0] % 8) as usize;
    let mut k = 1;
    let mut rot: Vec<Vec<pw_rotation_key>> = Vec::new();
    let mut pos: Vec<Vec<pw_position_key>> = Vec::new();
    for _ in 0..bones {
        let (nr, np) = (data.get(k).map_or(0, |b| b % 6) as usize, data.get(k + 1).map_or(0, |b| b % 4) as usize);
        k += 2;
        rot.push(
            (0..nr)
                .map(|_| pw_rotation_key {
                    time: f32_at(data, &mut k),
                    rotation: pw_quat { x: f32_at(data, &mut k), y: f32_at(data, &mut k), z: f32_at(data, &mut k), w: f32_at(data, &mut k) },
                })
                .collect(),
        );
        pos.push(
            (0..np)
                .map(|_| pw_position_key {
                    time: f32_at(data, &mut k),
                    position: pw_vec3 { x: f32_at(data, &mut k), y: f32_at(data, &mut k), z: f32_at(data, &mut k) },
                })
                .collect(),
        );
    }
    let tracks: Vec<pw_track> = rot
        .iter()
        .zip(&pos)
        .map(|(r, p)| pw_track {
            rotation_keys: r.as_ptr(),
            rotation_key_count: r.len(),
            position_keys: p.as_ptr(),
            position_key_count: p.len(),
        })
        .collect();
    let mut clip = std::ptr::null_mut();
    if pw_clip_new(tracks.as_ptr(), tracks.len(), &mut clip) != pw_status::PW_OK {
        return;
    }
    let mut out = vec![pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; bones];
    for t in [0.0f32, 0.5, 1e9, -3.0] {
        assert_eq!(pw_clip_rotations(clip, t, out.as_mut_ptr(), bones), pw_status::PW_OK);
        for q in &out {
            let l = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
            assert!((l - 1.0).abs() < 1e-3, "a clip's rotation is not unit: {q:?}");
        }
    }
    let mut pose = std::ptr::null_mut();
    if pw_clip_pose_at(clip, 0.25, &mut pose) == pw_status::PW_OK {
        pw_clip_free(pose);
    }
    pw_clip_free(clip);
});
