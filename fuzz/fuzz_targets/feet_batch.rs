//! Fuzzes the crowd's feet pass through the C ABI (issue #29): a batch of
//! one to twelve characters of the built-in walk's feet under a one- or
//! two-pose layer, with times, weights, roots, rotations (the layer's, some
//! bit patterns from the bytes instead), a stride, locks of any bit pattern,
//! the engine's ground from the bytes or none, states and drops or none; the
//! held pass over a few frames so the locks carry. Each call is compared
//! with its single calls:
//! - a batch that succeeds: every character's output is its single call's
//!   (`pw_feet_apply_held`, `pw_feet_apply_weights`, `pw_feet_apply_ground`
//!   or `pw_feet_apply_held_ground`) bit for bit, finite and of unit length;
//! - a batch that fails: nothing is written (rotations, roots, locks, states,
//!   drops as they were) and some character's single call fails too, unless
//!   the failure is the batch's own sizes.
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
const LEGS: usize = 2;

fn unit(qs: &[pw_quat]) -> bool {
    qs.iter().all(|q| {
        let l = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
        l.is_finite() && (l - 1.0).abs() < 1e-3
    })
}

fn bits(q: &[pw_quat]) -> Vec<u32> {
    q.iter().flat_map(|q| [q.x, q.y, q.z, q.w].map(f32::to_bits)).collect()
}

/// pw_foot_locks from the bytes, field by field (padding left zero).
fn locks_from_bytes(data: &[u8], k: &mut usize) -> pw_foot_locks {
    // SAFETY: pw_foot_locks is plain old data; all zeros is a valid value.
    let mut l: pw_foot_locks = unsafe { std::mem::zeroed() };
    let byte = |k: &mut usize| {
        let b = data.get(*k).copied().unwrap_or(0);
        *k += 1;
        b
    };
    l.held = u32::from(byte(k) & 0x0f);
    for leg in 0..4 {
        l.contact[leg] = u32::from(byte(k)) | if byte(k) & 1 == 1 { 1 << 31 } else { 0 };
        l.lap[leg] = i64::from(byte(k) as i8);
        l.offset[leg] = pw_vec3 { x: f32_at(data, k), y: f32_at(data, k), z: f32_at(data, k) };
        for t in 0..3 {
            l.turns[leg][t] = if byte(k) & 1 == 1 {
                pw_quat { x: f32_at(data, k), y: f32_at(data, k), z: f32_at(data, k), w: f32_at(data, k) }
            } else {
                pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }
            };
        }
        l.extra[leg] = f32_at(data, k);
    }
    l
}

fn same_locks(a: &pw_foot_locks, b: &pw_foot_locks) -> bool {
    let f = |x: f32| x.to_bits();
    a.held == b.held
        && a.contact == b.contact
        && a.lap == b.lap
        && (0..4).all(|l| {
            [a.offset[l].x, a.offset[l].y, a.offset[l].z].map(f) == [b.offset[l].x, b.offset[l].y, b.offset[l].z].map(f)
                && bits(&a.turns[l]) == bits(&b.turns[l])
                && f(a.extra[l]) == f(b.extra[l])
        })
}

fuzz_target!(|data: &[u8]| {
    let mut k = 0;
    let byte = |k: &mut usize| {
        let b = data.get(*k).copied().unwrap_or(0);
        *k += 1;
        b
    };
    let poses_n = 1 + (byte(&mut k) as usize % 2);
    let n = 1 + (byte(&mut k) as usize % 12);
    let stride = BONES + (byte(&mut k) as usize % 3);
    let with_ground = byte(&mut k) & 1 == 1;
    let with_locks = byte(&mut k) & 1 == 1;
    let with_outs = byte(&mut k) & 1 == 1;

    let names = [c"stoop", c"crouch", c"arms_raised", c"sad", c"enthusiastic"];
    let (mut walk, mut skel, mut live) = (std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut());
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    assert_eq!(pw_skeleton_builtin(&mut skel), pw_status::PW_OK);
    assert_eq!(pw_live_walk_new(walk, &mut live), pw_status::PW_OK);
    let mut poses = Vec::new();
    for _ in 0..poses_n {
        let mut p = std::ptr::null_mut();
        assert_eq!(pw_clip_builtin(names[byte(&mut k) as usize % names.len()].as_ptr(), &mut p), pw_status::PW_OK);
        poses.push(p as *const pw_clip);
    }
    let (mut layer, mut feet, mut ctx) = (std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut());
    assert_eq!(pw_layer_new(live, poses.as_ptr(), poses.len(), std::ptr::null(), &mut layer), pw_status::PW_OK);
    assert_eq!(pw_feet_new_for_layer(skel, layer, std::ptr::null(), 0, std::ptr::null(), &mut feet), pw_status::PW_OK);
    assert_eq!(pw_feet_context_new(feet, &mut ctx), pw_status::PW_OK);

    let mut locks: Vec<pw_foot_locks> = (0..n).map(|_| locks_from_bytes(data, &mut k)).collect();
    let mut single_locks = locks.clone();
    let start: Vec<f32> = (0..n).map(|_| f32_at(data, &mut k)).collect();
    for frame in 0..3 {
        let times: Vec<f32> = start.iter().map(|t| t + frame as f32 / 60.0).collect();
        let weights: Vec<f32> = (0..n * poses_n)
            .map(|_| {
                let w = f32_at(data, &mut k);
                if w.is_finite() { w.clamp(-8.0, 8.0) } else { w }
            })
            .collect();
        let mut rotations = vec![pw_quat { x: 7.0, y: 7.0, z: 7.0, w: 7.0 }; (n - 1) * stride + BONES];
        // (a character given a rotation from the bytes keeps it where the
        // pass does not turn that bone: its output is unit only otherwise)
        let mut injected = vec![false; n];
        for c in 0..n {
            let row = &mut rotations[c * stride..c * stride + BONES];
            let s = pw_layer_evaluate(layer, times[c], &weights[c * poses_n], poses_n, std::ptr::null(), 0, row.as_mut_ptr(), BONES);
            if s != pw_status::PW_OK {
                row.fill(pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 });
            }
            // (a bone of some characters from the bytes: any bit pattern)
            if byte(&mut k) & 3 == 3 {
                injected[c] = true;
                let b = byte(&mut k) as usize % BONES;
                row[b] = pw_quat { x: f32_at(data, &mut k), y: f32_at(data, &mut k), z: f32_at(data, &mut k), w: f32_at(data, &mut k) };
            }
        }
        let mut roots: Vec<pw_vec3> = (0..n)
            .map(|_| if byte(&mut k) & 1 == 1 { pw_vec3 { x: f32_at(data, &mut k), y: f32_at(data, &mut k), z: 0.0 } } else { pw_vec3 { x: 0.0, y: 0.95, z: 0.0 } })
            .collect();
        let ground: Vec<pw_ground> = (0..n * LEGS)
            .map(|_| {
                if byte(&mut k) & 1 == 1 {
                    pw_ground { height: f32_at(data, &mut k), normal: pw_vec3 { x: f32_at(data, &mut k), y: f32_at(data, &mut k), z: 0.0 } }
                } else {
                    pw_ground { height: 0.0, normal: pw_vec3 { x: 0.0, y: 1.0, z: 0.0 } }
                }
            })
            .collect();
        let (input, input_roots, input_locks) = (rotations.clone(), roots.clone(), locks.clone());
        let mut states = vec![pw_leg_state { active: true, unreachable: true }; n * LEGS];
        let mut drops = vec![7.0f32; n];
        let status = pw_feet_apply_batch(
            feet,
            ctx,
            n,
            times.as_ptr(),
            weights.as_ptr(),
            weights.len(),
            if with_locks { locks.as_mut_ptr() } else { std::ptr::null_mut() },
            rotations.as_mut_ptr(),
            rotations.len(),
            stride,
            roots.as_mut_ptr(),
            if with_outs { states.as_mut_ptr() } else { std::ptr::null_mut() },
            if with_outs { states.len() } else { 0 },
            if with_outs { drops.as_mut_ptr() } else { std::ptr::null_mut() },
            if with_ground { ground.as_ptr() } else { std::ptr::null() },
            if with_ground { ground.len() } else { 0 },
        );
        // each character through its single call, from the same inputs
        let mut any_failed = false;
        for c in 0..n {
            let mut one = input[c * stride..c * stride + BONES].to_vec();
            let mut root = input_roots[c];
            let w = &weights[c * poses_n..(c + 1) * poses_n];
            let g = &ground[c * LEGS..(c + 1) * LEGS];
            let l = &mut single_locks[c];
            let s = match (with_locks, with_ground) {
                (true, true) => pw_feet_apply_held_ground(feet, ctx, l, times[c], w.as_ptr(), w.len(), g.as_ptr(), LEGS, one.as_mut_ptr(), BONES, &mut root, std::ptr::null_mut(), 0),
                (true, false) => pw_feet_apply_held(feet, ctx, l, times[c], w.as_ptr(), w.len(), one.as_mut_ptr(), BONES, &mut root, std::ptr::null_mut(), 0),
                (false, true) => pw_feet_apply_ground(feet, ctx, times[c], w.as_ptr(), w.len(), g.as_ptr(), LEGS, one.as_mut_ptr(), BONES, &mut root, std::ptr::null_mut(), 0),
                (false, false) => pw_feet_apply_weights(feet, ctx, times[c], w.as_ptr(), w.len(), one.as_mut_ptr(), BONES, &mut root, std::ptr::null_mut(), 0),
            };
            any_failed |= s != pw_status::PW_OK;
            if status == pw_status::PW_OK {
                assert_eq!(s, pw_status::PW_OK, "character {c}: the batch took what its single call refused");
                assert!(injected[c] || unit(&rotations[c * stride..c * stride + BONES]), "character {c}: not unit");
                assert_eq!(bits(&rotations[c * stride..c * stride + BONES]), bits(&one), "character {c}: not its single call's");
                assert_eq!(
                    [roots[c].x, roots[c].y, roots[c].z].map(f32::to_bits),
                    [root.x, root.y, root.z].map(f32::to_bits),
                    "character {c}: root"
                );
                if with_locks {
                    assert!(same_locks(&locks[c], l), "character {c}: locks");
                }
            }
        }
        if status != pw_status::PW_OK {
            assert!(any_failed, "the batch failed ({status:?}) where every single call succeeded");
            assert_eq!(bits(&rotations), bits(&input), "written on failure");
            assert!(roots.iter().zip(&input_roots).all(|(a, b)| [a.x, a.y, a.z].map(f32::to_bits) == [b.x, b.y, b.z].map(f32::to_bits)));
            assert!(locks.iter().zip(&input_locks).all(|(a, b)| same_locks(a, b)), "locks written on failure");
            assert!(states.iter().all(|s| s.active && s.unreachable) && drops.iter().all(|d| *d == 7.0));
            // (the single calls go on from where the batch stands: as it was)
            single_locks.clone_from(&locks);
        }
    }
    pw_feet_context_free(ctx);
    pw_feet_free(feet);
    pw_layer_free(layer);
    for p in poses {
        pw_clip_free(p as *mut pw_clip);
    }
    pw_live_walk_free(live);
    pw_skeleton_free(skel);
    pw_clip_free(walk);
});
