//! Every entry point's bad input in one table (as ozz tests each job's
//! `Validate`): for each `pw_*` function of the header, NULL in each pointer
//! argument and each documented bad input, with the expected status, a
//! message naming the function, and out-parameters left as they were
//! (pre-filled sentinels). The "Errors:" list in each function's doc (the
//! header's copy) must be exactly the statuses its rows expect, so the docs
//! cannot drift from what the functions do.

#![allow(clippy::type_complexity)]

use std::collections::{BTreeMap, BTreeSet};
use std::ffi::{CStr, c_char};
use std::ptr::{null, null_mut};

use posewarp::ffi::clip::*;
use posewarp::ffi::morph::*;
use posewarp::ffi::skeleton::*;
use posewarp::ffi::warping::*;
use posewarp::ffi::*;

/// Handles every row may use, made once through the C ABI itself.
struct Fx {
    walk: *mut pw_clip,
    pose: *mut pw_clip,
    small: *mut pw_clip, // 3 bones
    warp: *mut pw_warping,
    short_warp: *mut pw_warping, // a 4-sample window: too short to filter
    morph: *mut pw_morph_data,
    short_morph: *mut pw_morph_data,
    skel: *mut pw_skeleton,
}

fn c(s: &str) -> Vec<c_char> {
    s.bytes().map(|b| b as c_char).chain(std::iter::once(0)).collect()
}

impl Fx {
    fn new() -> Fx {
        let clip = |name: &str| {
            let mut p = null_mut();
            assert_eq!(pw_clip_builtin(c(name).as_ptr(), &mut p), pw_status::PW_OK);
            p
        };
        let (walk, pose) = (clip("walk"), clip("stoop"));
        let q = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };
        let mut small = null_mut();
        assert_eq!(pw_clip_new_pose([q; 3].as_ptr(), 3, &mut small), pw_status::PW_OK);
        let mut warp = null_mut();
        assert_eq!(pw_warping_new(walk, pose, null(), &mut warp), pw_status::PW_OK);
        let mut cfg = pw_warp_config_default();
        cfg.window = pw_sample_window { start: 2.0, end: 2.2, rate: 15.0 };
        cfg.schedule = pw_schedule { walk1: 2.0, blend1: 2.05, warp: 2.1, blend2: 2.2 };
        let mut short_warp = null_mut();
        assert_eq!(pw_warping_new(walk, pose, &cfg, &mut short_warp), pw_status::PW_OK);
        let (mut morph, mut short_morph) = (null_mut(), null_mut());
        assert_eq!(pw_morph_data_new(walk, null(), 0, &mut morph), pw_status::PW_OK);
        assert_eq!(pw_morph_data_new(walk, &cfg.window, 0, &mut short_morph), pw_status::PW_OK);
        let mut skel = null_mut();
        assert_eq!(pw_skeleton_builtin(&mut skel), pw_status::PW_OK);
        Fx { walk, pose, small, warp, short_warp, morph, short_morph, skel }
    }
}

impl Drop for Fx {
    fn drop(&mut self) {
        for c in [self.walk, self.pose, self.small] {
            pw_clip_free(c);
        }
        pw_warping_free(self.warp);
        pw_warping_free(self.short_warp);
        pw_morph_data_free(self.morph);
        pw_morph_data_free(self.short_morph);
        pw_skeleton_free(self.skel);
    }
}

/// Runs `f` on an out-value pre-filled with `sentinel`: the status, and
/// whether the value is still the sentinel.
fn probe<T: Copy + PartialEq>(sentinel: T, f: impl FnOnce(*mut T) -> pw_status) -> (pw_status, bool) {
    let mut v = sentinel;
    let s = f(&mut v);
    (s, v == sentinel)
}

/// As [`probe`] for a buffer of `n` elements.
fn probe_buf<T: Copy + PartialEq>(
    sentinel: T,
    n: usize,
    f: impl FnOnce(*mut T, usize) -> pw_status,
) -> (pw_status, bool) {
    let mut v = vec![sentinel; n.max(1)];
    let s = f(v.as_mut_ptr(), n);
    (s, v.iter().all(|x| *x == sentinel))
}

/// A handle out-parameter's sentinel: a non-NULL address no handle has.
fn hs<T>() -> *mut T {
    std::ptr::dangling_mut()
}

const Q: pw_quat = pw_quat { x: 7.0, y: 7.0, z: 7.0, w: 7.0 };
const V: pw_vec3 = pw_vec3 { x: 7.0, y: 7.0, z: 7.0 };
const E: pw_euler = pw_euler { pitch: 7.0, heading: 7.0, bank: 7.0 };
const F: f32 = -7.25;
const U: usize = 777_777;
const ID: pw_quat = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };

struct Row {
    func: &'static str,
    case: &'static str,
    want: pw_status,
    run: fn(&Fx) -> (pw_status, bool),
}

macro_rules! rows {
    ($($func:ident : $case:literal => $want:ident, |$fx:ident| $body:expr;)*) => {
        vec![$(Row { func: stringify!($func), case: $case, want: pw_status::$want, run: |$fx: &Fx| $body }),*]
    };
}

fn table() -> Vec<Row> {
    use pw_status::*;
    let _ = PW_OK;
    rows! {
        // ---- general
        pw_euler_from_quat: "NULL out" => PW_NULL_POINTER, |_f| (pw_euler_from_quat(ID, null_mut()), true);
        pw_euler_from_quat: "NaN" => PW_NON_FINITE, |_f| probe(E, |o| pw_euler_from_quat(pw_quat { x: f32::NAN, ..ID }, o));
        pw_euler_from_quat: "zero" => PW_ZERO_QUATERNION, |_f| probe(E, |o| pw_euler_from_quat(pw_quat { w: 0.0, ..ID }, o));
        pw_quat_from_euler: "NULL out" => PW_NULL_POINTER, |_f| (pw_quat_from_euler(E, null_mut()), true);
        pw_quat_from_euler: "infinite" => PW_NON_FINITE, |_f| probe(Q, |o| pw_quat_from_euler(pw_euler { bank: f32::INFINITY, ..E }, o));

        // ---- clips
        pw_clip_new_pose: "NULL rotations" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_clip_new_pose(null(), 2, o));
        pw_clip_new_pose: "NULL out" => PW_NULL_POINTER, |_f| (pw_clip_new_pose([ID].as_ptr(), 1, null_mut()), true);
        pw_clip_new_pose: "no bones" => PW_NO_BONES, |_f| probe(hs(), |o| pw_clip_new_pose([ID].as_ptr(), 0, o));
        pw_clip_new_pose: "4097 bones" => PW_TOO_LARGE, |_f| probe(hs(), |o| pw_clip_new_pose(vec![ID; 4097].as_ptr(), 4097, o));
        pw_clip_new_pose: "NaN" => PW_NON_FINITE, |_f| probe(hs(), |o| pw_clip_new_pose([pw_quat { y: f32::NAN, ..ID }].as_ptr(), 1, o));
        pw_clip_new_pose: "zero" => PW_ZERO_QUATERNION, |_f| probe(hs(), |o| pw_clip_new_pose([pw_quat { w: 0.0, ..ID }].as_ptr(), 1, o));
        pw_clip_builtin: "NULL name" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_clip_builtin(null(), o));
        pw_clip_builtin: "NULL out" => PW_NULL_POINTER, |_f| (pw_clip_builtin(c("walk").as_ptr(), null_mut()), true);
        pw_clip_builtin: "not UTF-8" => PW_INVALID_ARGUMENT, |_f| probe(hs(), |o| pw_clip_builtin([0xff_u8 as c_char, 0].as_ptr(), o));
        pw_clip_builtin: "unknown" => PW_UNKNOWN_NAME, |_f| probe(hs(), |o| pw_clip_builtin(c("moonwalk").as_ptr(), o));
        pw_clip_free: "NULL is a no-op" => PW_OK, |_f| { pw_clip_free(null_mut()); (PW_OK, true) };
        pw_clip_bone_count: "NULL clip" => PW_NULL_POINTER, |_f| probe(U, |o| pw_clip_bone_count(null(), o));
        pw_clip_bone_count: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_bone_count(f.walk, null_mut()), true);
        pw_clip_duration: "NULL clip" => PW_NULL_POINTER, |_f| probe(F, |o| pw_clip_duration(null(), o));
        pw_clip_duration: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_duration(f.walk, null_mut()), true);
        pw_clip_rotation: "NULL clip" => PW_NULL_POINTER, |_f| probe(Q, |o| pw_clip_rotation(null(), 0, 0.0, o));
        pw_clip_rotation: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_rotation(f.walk, 0, 0.0, null_mut()), true);
        pw_clip_rotation: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(Q, |o| pw_clip_rotation(f.walk, 21, 0.0, o));
        pw_clip_rotation: "NaN time" => PW_NON_FINITE, |f| probe(Q, |o| pw_clip_rotation(f.walk, 0, f32::NAN, o));
        pw_clip_position: "NULL clip" => PW_NULL_POINTER, |_f| probe(V, |o| pw_clip_position(null(), 0, 0.0, o));
        pw_clip_position: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_position(f.walk, 0, 0.0, null_mut()), true);
        pw_clip_position: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(V, |o| pw_clip_position(f.walk, 21, 0.0, o));
        pw_clip_position: "infinite time" => PW_NON_FINITE, |f| probe(V, |o| pw_clip_position(f.walk, 0, f32::INFINITY, o));
        pw_clip_has_positions: "NULL clip" => PW_NULL_POINTER, |_f| probe(true, |o| pw_clip_has_positions(null(), 0, o));
        pw_clip_has_positions: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_has_positions(f.walk, 0, null_mut()), true);
        pw_clip_has_positions: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(true, |o| pw_clip_has_positions(f.walk, 21, o));
        pw_clip_rotations: "NULL clip" => PW_NULL_POINTER, |_f| probe_buf(Q, 21, |o, n| pw_clip_rotations(null(), 0.0, o, n));
        pw_clip_rotations: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_rotations(f.walk, 0.0, null_mut(), 21), true);
        pw_clip_rotations: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_clip_rotations(f.walk, 0.0, o, n));
        pw_clip_rotations: "NaN time" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_clip_rotations(f.walk, f32::NAN, o, n));
        pw_clip_key_count: "NULL clip" => PW_NULL_POINTER, |_f| probe(U, |o| pw_clip_key_count(null(), 0, o));
        pw_clip_key_count: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_key_count(f.walk, 0, null_mut()), true);
        pw_clip_key_count: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(U, |o| pw_clip_key_count(f.walk, 21, o));
        pw_clip_key_time: "NULL clip" => PW_NULL_POINTER, |_f| probe(F, |o| pw_clip_key_time(null(), 0, 0, o));
        pw_clip_key_time: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_key_time(f.walk, 0, 0, null_mut()), true);
        pw_clip_key_time: "key past the end" => PW_INDEX_OUT_OF_RANGE, |f| probe(F, |o| pw_clip_key_time(f.walk, 0, 1 << 20, o));
        pw_clip_pose_at: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_clip_pose_at(null(), 0.0, o));
        pw_clip_pose_at: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_pose_at(f.walk, 0.0, null_mut()), true);
        pw_clip_pose_at: "NaN time" => PW_NON_FINITE, |f| probe(hs(), |o| pw_clip_pose_at(f.walk, f32::NAN, o));
        pw_clip_range: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_clip_range(null(), 0.0, 0.5, o));
        pw_clip_range: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_range(f.walk, 0.0, 0.5, null_mut()), true);
        pw_clip_range: "NaN start" => PW_NON_FINITE, |f| probe(hs(), |o| pw_clip_range(f.walk, f32::NAN, 0.5, o));
        pw_clip_range: "end before start" => PW_INVALID_WINDOW, |f| probe(hs(), |o| pw_clip_range(f.walk, 0.5, 0.1, o));
        pw_clip_remap: "NULL clip" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_remap(null(), f.skel, f.skel, o));
        pw_clip_remap: "NULL from" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_remap(f.walk, null(), f.skel, o));
        pw_clip_remap: "NULL to" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_remap(f.walk, f.skel, null(), o));
        pw_clip_remap: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_remap(f.walk, f.skel, f.skel, null_mut()), true);
        pw_clip_remap: "clip not on from" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_clip_remap(f.small, f.skel, f.skel, o));
        pw_clip_remap: "no match" => PW_UNMATCHED_BONES, |f| {
            let names = [c("x"), c("y")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr()];
            let mut two = null_mut();
            let z = pw_vec3 { x: 0.0, y: 0.0, z: 0.0 };
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0].as_ptr(), [z, z].as_ptr(), 2, &mut two), PW_OK);
            let r = probe(hs(), |o| pw_clip_remap(f.walk, f.skel, two, o));
            pw_skeleton_free(two);
            r
        };

        // ---- warping
        pw_warping_new: "NULL walk" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_new(null(), f.pose, null(), o));
        pw_warping_new: "NULL pose" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_new(f.walk, null(), null(), o));
        pw_warping_new: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_new(f.walk, f.pose, null(), null_mut()), true);
        pw_warping_new: "mode 9" => PW_INVALID_ARGUMENT, |f| cfg_probe(f, |c| c.mode = 9);
        pw_warping_new: "method 9" => PW_INVALID_ARGUMENT, |f| cfg_probe(f, |c| c.method = 9);
        pw_warping_new: "3-bone pose" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_warping_new(f.walk, f.small, null(), o));
        pw_warping_new: "NaN window" => PW_NON_FINITE, |f| cfg_probe(f, |c| c.schedule.warp = f32::NAN);
        pw_warping_new: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| cfg_probe(f, |c| c.window.rate = 0.0);
        pw_warping_new: "end before start" => PW_INVALID_WINDOW, |f| cfg_probe(f, |c| c.window.end = 1.0);
        pw_warping_new: "schedule out of order" => PW_INVALID_SCHEDULE, |f| cfg_probe(f, |c| c.schedule.blend1 = 5.0);
        pw_warping_new: "an hour at 1 kHz" => PW_TOO_LARGE, |f| cfg_probe(f, |c| {
            c.window.end = 3600.0;
            c.window.rate = 1000.0;
        });
        pw_warping_new: "smoothing 5 of 5 bands" => PW_INDEX_OUT_OF_RANGE, |f| cfg_probe(f, |c| c.smoothing = 5);
        pw_warping_new: "smoothing on 4 samples" => PW_WINDOW_TOO_SHORT, |f| cfg_probe(f, |c| {
            c.window = pw_sample_window { start: 2.0, end: 2.2, rate: 15.0 };
            c.schedule = pw_schedule { walk1: 2.0, blend1: 2.05, warp: 2.1, blend2: 2.2 };
            c.smoothing = 1;
        });
        pw_warping_new: "negative kb" => PW_INVALID_WEIGHT, |f| cfg_probe(f, |c| {
            c.method = 1;
            c.timewarp.kb = -1.0;
        });
        pw_warping_free: "NULL is a no-op" => PW_OK, |_f| { pw_warping_free(null_mut()); (PW_OK, true) };
        pw_warping_bone_count: "NULL warping" => PW_NULL_POINTER, |_f| probe(U, |o| pw_warping_bone_count(null(), o));
        pw_warping_bone_count: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_bone_count(f.warp, null_mut()), true);
        pw_warping_config: "NULL warping" => PW_NULL_POINTER, |_f| (pw_warping_config(null(), &mut pw_warp_config_default()), true);
        pw_warping_config: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_config(f.warp, null_mut()), true);
        pw_warping_weight: "NULL warping" => PW_NULL_POINTER, |_f| probe(F, |o| pw_warping_weight(null(), 0.0, o));
        pw_warping_weight: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_weight(f.warp, 0.0, null_mut()), true);
        pw_warping_weight: "NaN time" => PW_NON_FINITE, |f| probe(F, |o| pw_warping_weight(f.warp, f32::NAN, o));
        pw_warping_rotation: "NULL warping" => PW_NULL_POINTER, |_f| probe(Q, |o| pw_warping_rotation(null(), 0, 0, 3.0, o));
        pw_warping_rotation: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_rotation(f.warp, 0, 0, 3.0, null_mut()), true);
        pw_warping_rotation: "source 4" => PW_INVALID_ARGUMENT, |f| probe(Q, |o| pw_warping_rotation(f.warp, 4, 0, 3.0, o));
        pw_warping_rotation: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(Q, |o| pw_warping_rotation(f.warp, 1, 21, 3.0, o));
        pw_warping_rotation: "NaN time" => PW_NON_FINITE, |f| probe(Q, |o| pw_warping_rotation(f.warp, 1, 0, f32::NAN, o));
        pw_warping_rotation: "pass band, 4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(Q, |o| pw_warping_rotation(f.short_warp, 3, 0, 2.1, o));
        pw_warping_position: "NULL warping" => PW_NULL_POINTER, |_f| probe(V, |o| pw_warping_position(null(), 0, 0, 3.0, o));
        pw_warping_position: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_position(f.warp, 0, 0, 3.0, null_mut()), true);
        pw_warping_position: "source 4" => PW_INVALID_ARGUMENT, |f| probe(V, |o| pw_warping_position(f.warp, 4, 0, 3.0, o));
        pw_warping_position: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(V, |o| pw_warping_position(f.warp, 1, 21, 3.0, o));
        pw_warping_position: "NaN time" => PW_NON_FINITE, |f| probe(V, |o| pw_warping_position(f.warp, 1, 0, f32::NAN, o));
        pw_warping_rotations: "NULL warping" => PW_NULL_POINTER, |_f| probe_buf(Q, 21, |o, n| pw_warping_rotations(null(), 0, 3.0, o, n));
        pw_warping_rotations: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_rotations(f.warp, 0, 3.0, null_mut(), 21), true);
        pw_warping_rotations: "source 4" => PW_INVALID_ARGUMENT, |f| probe_buf(Q, 21, |o, n| pw_warping_rotations(f.warp, 4, 3.0, o, n));
        pw_warping_rotations: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_warping_rotations(f.warp, 0, 3.0, o, n));
        pw_warping_rotations: "NaN time" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_warping_rotations(f.warp, 0, f32::NAN, o, n));
        pw_warping_rotations: "pass band, 4 samples" => PW_WINDOW_TOO_SHORT, |f| probe_buf(Q, 21, |o, n| pw_warping_rotations(f.short_warp, 3, 2.1, o, n));
        pw_warping_positions: "NULL warping" => PW_NULL_POINTER, |_f| probe_buf(V, 21, |o, n| pw_warping_positions(null(), 0, 3.0, o, n));
        pw_warping_positions: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_positions(f.warp, 0, 3.0, null_mut(), 21), true);
        pw_warping_positions: "source 4" => PW_INVALID_ARGUMENT, |f| probe_buf(V, 21, |o, n| pw_warping_positions(f.warp, 4, 3.0, o, n));
        pw_warping_positions: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(V, 20, |o, n| pw_warping_positions(f.warp, 0, 3.0, o, n));
        pw_warping_positions: "NaN time" => PW_NON_FINITE, |f| probe_buf(V, 21, |o, n| pw_warping_positions(f.warp, 0, f32::NAN, o, n));
        pw_warping_sample_count: "NULL warping" => PW_NULL_POINTER, |_f| probe(U, |o| pw_warping_sample_count(null(), o));
        pw_warping_sample_count: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_sample_count(f.warp, null_mut()), true);
        pw_warping_sample_times: "NULL warping" => PW_NULL_POINTER, |_f| probe_buf(F, 61, |o, n| pw_warping_sample_times(null(), o, n));
        pw_warping_sample_times: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_sample_times(f.warp, null_mut(), 61), true);
        pw_warping_sample_times: "60 for 61 samples" => PW_BUFFER_TOO_SMALL, |f| probe_buf(F, 60, |o, n| pw_warping_sample_times(f.warp, o, n));
        pw_warping_pose_euler: "NULL warping" => PW_NULL_POINTER, |_f| probe(E, |o| pw_warping_pose_euler(null(), 0, o));
        pw_warping_pose_euler: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_pose_euler(f.warp, 0, null_mut()), true);
        pw_warping_pose_euler: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(E, |o| pw_warping_pose_euler(f.warp, 21, o));
        pw_warping_morph_data: "NULL warping" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_warping_morph_data(null(), 0, o));
        pw_warping_morph_data: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_morph_data(f.warp, 0, null_mut()), true);
        pw_warping_morph_data: "role 2" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_warping_morph_data(f.warp, 2, o));
        pw_warping_band_count: "NULL warping" => PW_NULL_POINTER, |_f| probe(U, |o| pw_warping_band_count(null(), o));
        pw_warping_band_count: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_band_count(f.warp, null_mut()), true);
        pw_warping_with_band_gains: "NULL warping" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_warping_with_band_gains(null(), [1.0; 5].as_ptr(), 5, o));
        pw_warping_with_band_gains: "NULL gains" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_with_band_gains(f.warp, null(), 5, o));
        pw_warping_with_band_gains: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_with_band_gains(f.warp, [1.0; 5].as_ptr(), 5, null_mut()), true);
        pw_warping_with_band_gains: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_warping_with_band_gains(f.short_warp, [1.0; 5].as_ptr(), 0, o));
        pw_warping_with_band_gains: "4 gains for 5 bands" => PW_GAIN_COUNT_MISMATCH, |f| probe(hs(), |o| pw_warping_with_band_gains(f.warp, [1.0; 5].as_ptr(), 4, o));
        pw_warping_with_band_gains: "NaN gain" => PW_NON_FINITE, |f| probe(hs(), |o| pw_warping_with_band_gains(f.warp, [1.0, f32::NAN, 1.0, 1.0, 1.0].as_ptr(), 5, o));
        pw_warping_low_pass_rotation: "NULL warping" => PW_NULL_POINTER, |_f| probe(Q, |o| pw_warping_low_pass_rotation(null(), 0, 0, 3.0, o));
        pw_warping_low_pass_rotation: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_low_pass_rotation(f.warp, 0, 0, 3.0, null_mut()), true);
        pw_warping_low_pass_rotation: "band 5" => PW_INDEX_OUT_OF_RANGE, |f| probe(Q, |o| pw_warping_low_pass_rotation(f.warp, 0, 5, 3.0, o));
        pw_warping_low_pass_rotation: "NaN time" => PW_NON_FINITE, |f| probe(Q, |o| pw_warping_low_pass_rotation(f.warp, 0, 0, f32::NAN, o));
        pw_warping_low_pass_rotation: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(Q, |o| pw_warping_low_pass_rotation(f.short_warp, 0, 0, 2.1, o));

        // ---- morph data
        pw_morph_data_free: "NULL is a no-op" => PW_OK, |_f| { pw_morph_data_free(null_mut()); (PW_OK, true) };
        pw_morph_data_bone_count: "NULL data" => PW_NULL_POINTER, |_f| probe(U, |o| pw_morph_data_bone_count(null(), o));
        pw_morph_data_bone_count: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_bone_count(f.morph, null_mut()), true);
        pw_morph_data_sample_count: "NULL data" => PW_NULL_POINTER, |_f| probe(U, |o| pw_morph_data_sample_count(null(), o));
        pw_morph_data_sample_count: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_sample_count(f.morph, null_mut()), true);
        pw_morph_data_band_count: "NULL data" => PW_NULL_POINTER, |_f| probe(U, |o| pw_morph_data_band_count(null(), o));
        pw_morph_data_band_count: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_band_count(f.morph, null_mut()), true);
        pw_morph_data_rotation: "NULL data" => PW_NULL_POINTER, |_f| probe(Q, |o| pw_morph_data_rotation(null(), 0, 0, o));
        pw_morph_data_rotation: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_rotation(f.morph, 0, 0, null_mut()), true);
        pw_morph_data_rotation: "sample 61" => PW_INDEX_OUT_OF_RANGE, |f| probe(Q, |o| pw_morph_data_rotation(f.morph, 0, 61, o));
        pw_morph_data_with_band_gains: "NULL data" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_morph_data_with_band_gains(null(), [1.0; 5].as_ptr(), 5, o));
        pw_morph_data_with_band_gains: "NULL gains" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_morph_data_with_band_gains(f.morph, null(), 5, o));
        pw_morph_data_with_band_gains: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_with_band_gains(f.morph, [1.0; 5].as_ptr(), 5, null_mut()), true);
        pw_morph_data_with_band_gains: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_morph_data_with_band_gains(f.short_morph, [1.0; 5].as_ptr(), 0, o));
        pw_morph_data_with_band_gains: "6 gains" => PW_GAIN_COUNT_MISMATCH, |f| probe(hs(), |o| pw_morph_data_with_band_gains(f.morph, [1.0; 6].as_ptr(), 6, o));
        pw_morph_data_with_band_gains: "infinite gain" => PW_NON_FINITE, |f| probe(hs(), |o| pw_morph_data_with_band_gains(f.morph, [f32::INFINITY; 5].as_ptr(), 5, o));
        pw_morph_data_bake: "NULL data" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_morph_data_bake(null(), o));
        pw_morph_data_bake: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_bake(f.morph, null_mut()), true);
        pw_morph_data_bake: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_morph_data_bake(f.short_morph, o));

        // ---- skeletons
        pw_skeleton_builtin: "NULL out" => PW_NULL_POINTER, |_f| (pw_skeleton_builtin(null_mut()), true);
        pw_skeleton_free: "NULL is a no-op" => PW_OK, |_f| { pw_skeleton_free(null_mut()); (PW_OK, true) };
        pw_skeleton_bone_count: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(U, |o| pw_skeleton_bone_count(null(), o));
        pw_skeleton_bone_count: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_bone_count(f.skel, null_mut()), true);
        pw_skeleton_bone_name: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(null(), |o| pw_skeleton_bone_name(null(), 0, o));
        pw_skeleton_bone_name: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_bone_name(f.skel, 0, null_mut()), true);
        pw_skeleton_bone_name: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(null(), |o| pw_skeleton_bone_name(f.skel, 21, o));
        pw_skeleton_find_bone: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(U, |o| pw_skeleton_find_bone(null(), c("hip").as_ptr(), o));
        pw_skeleton_find_bone: "NULL name" => PW_NULL_POINTER, |f| probe(U, |o| pw_skeleton_find_bone(f.skel, null(), o));
        pw_skeleton_find_bone: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_find_bone(f.skel, c("calf_l").as_ptr(), null_mut()), true);
        pw_skeleton_find_bone: "not UTF-8" => PW_INVALID_ARGUMENT, |f| probe(U, |o| pw_skeleton_find_bone(f.skel, [0xfe_u8 as c_char, 0].as_ptr(), o));
        pw_skeleton_find_bone: "unknown" => PW_UNKNOWN_NAME, |f| probe(U, |o| pw_skeleton_find_bone(f.skel, c("tail").as_ptr(), o));
        pw_skeleton_parent: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(77, |o| pw_skeleton_parent(null(), 0, o));
        pw_skeleton_parent: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_parent(f.skel, 0, null_mut()), true);
        pw_skeleton_parent: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(77, |o| pw_skeleton_parent(f.skel, 21, o));
        pw_skeleton_rest_offset: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(V, |o| pw_skeleton_rest_offset(null(), 0, o));
        pw_skeleton_rest_offset: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_rest_offset(f.skel, 0, null_mut()), true);
        pw_skeleton_rest_offset: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(V, |o| pw_skeleton_rest_offset(f.skel, 21, o));
        pw_skeleton_joint_positions: "NULL skeleton" => PW_NULL_POINTER, |_f| probe_buf(V, 21, |o, n| pw_skeleton_joint_positions(null(), [ID; 21].as_ptr(), 21, null(), o, n));
        pw_skeleton_joint_positions: "NULL rotations" => PW_NULL_POINTER, |f| probe_buf(V, 21, |o, n| pw_skeleton_joint_positions(f.skel, null(), 21, null(), o, n));
        pw_skeleton_joint_positions: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_joint_positions(f.skel, [ID; 21].as_ptr(), 21, null(), null_mut(), 21), true);
        pw_skeleton_joint_positions: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(V, 21, |o, n| pw_skeleton_joint_positions(f.skel, [ID; 21].as_ptr(), 20, null(), o, n));
        pw_skeleton_joint_positions: "20 outputs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(V, 20, |o, n| pw_skeleton_joint_positions(f.skel, [ID; 21].as_ptr(), 21, null(), o, n));
        pw_skeleton_joint_positions: "NaN root" => PW_NON_FINITE, |f| probe_buf(V, 21, |o, n| pw_skeleton_joint_positions(f.skel, [ID; 21].as_ptr(), 21, &pw_vec3 { x: f32::NAN, y: 0.0, z: 0.0 }, o, n));
        pw_skeleton_joint_positions: "zero rotation" => PW_ZERO_QUATERNION, |f| probe_buf(V, 21, |o, n| pw_skeleton_joint_positions(f.skel, [pw_quat { w: 0.0, ..ID }; 21].as_ptr(), 21, null(), o, n));
    }
}

/// A warp built with the default configuration changed by `edit`.
fn cfg_probe(f: &Fx, edit: fn(&mut pw_warp_config)) -> (pw_status, bool) {
    let mut cfg = pw_warp_config_default();
    edit(&mut cfg);
    probe(hs(), |o| pw_warping_new(f.walk, f.pose, &cfg, o))
}

/// Functions not yet in the table (issue 11 is open until this is empty).
/// The test checks each has no row, so the list stays true.
const PENDING: &[&str] = &[
    "pw_clip_new",
    "pw_clip_equalise",
    "pw_bvh_load_file",
    "pw_bvh_load_memory",
    "pw_bvh_save_clip",
    "pw_bvh_save_warping",
    "pw_gltf_load_file",
    "pw_gltf_load_memory",
    "pw_gltf_animation_count",
    "pw_gltf_animation_name",
    "pw_morph_data_new",
    "pw_morph_data_window",
    "pw_morph_data_sample_times",
    "pw_morph_data_signal",
    "pw_morph_data_low_pass_rotation",
    "pw_morph_data_pass_band_rotation",
    "pw_morph_data_band_signal",
    "pw_morph_data_low_pass_signal",
    "pw_skeleton_new",
    "pw_timewarp_new",
    "pw_timewarp_new_with_mode",
    "pw_timewarp_free",
    "pw_timewarp_path_length",
    "pw_timewarp_path",
    "pw_timewarp_signal",
    "pw_clip_blend_timewarped",
];

/// Functions that cannot fail: a row each shows their one behaviour instead.
const INFALLIBLE: &[&str] = &[
    "pw_version",
    "pw_status_name",
    "pw_last_error",
    "pw_warp_config_default",
    "pw_sample_window_default",
    "pw_timewarp_params_default",
];

/// Each function of the header with the statuses its doc's "Errors:" names.
fn header_errors() -> BTreeMap<String, BTreeSet<String>> {
    let h = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/include/posewarp.h")).unwrap();
    // the status names, from the library (codes are dense from 0)
    let statuses: BTreeSet<String> = (0..1000u32)
        // SAFETY: pw_status_name returns a static NUL-terminated string.
        .map(|k| unsafe { CStr::from_ptr(pw_status_name(k)) }.to_string_lossy().into_owned())
        .filter(|n| n != "PW_UNKNOWN_STATUS")
        .collect();
    let mut out = BTreeMap::new();
    let mut doc = String::new();
    for line in h.lines() {
        let t = line.trim();
        if t.starts_with("/**") {
            doc.clear();
        }
        if t.starts_with('*') || t.starts_with("/**") {
            doc.push_str(t);
            doc.push(' ');
            continue;
        }
        // a declaration: the identifier right before its first '('
        let head = t.split('(').next().unwrap_or("");
        let name: String = head.rsplit(|c: char| !(c.is_alphanumeric() || c == '_')).next().unwrap_or("").to_string();
        if t.contains('(') && name.starts_with("pw_") && !t.starts_with('#') && !t.starts_with("typedef") {
            let errors = doc.split_once("Errors:").map(|(_, e)| e).unwrap_or("");
            let codes = errors.split('`').filter(|w| statuses.contains(*w)).map(str::to_string).collect();
            out.insert(name, codes);
            doc.clear();
        }
    }
    out
}

fn last_error() -> String {
    let mut buf = vec![0 as c_char; 1024];
    pw_last_error(buf.as_mut_ptr(), buf.len());
    // SAFETY: pw_last_error NUL-terminates what it writes.
    unsafe { CStr::from_ptr(buf.as_ptr()) }.to_string_lossy().into_owned()
}

#[test]
fn every_bad_input_gets_its_status_a_message_and_no_output() {
    let fx = Fx::new();
    let mut problems = Vec::new();
    for row in table() {
        let (status, untouched) = (row.run)(&fx);
        let msg = last_error();
        let ok = status == row.want
            && untouched
            && (row.want == pw_status::PW_OK || msg.starts_with(&format!("{}: ", row.func)));
        if !ok {
            problems.push(format!(
                "{} ({}): got {status:?}, wanted {:?}; out untouched: {untouched}; message: {msg:?}",
                row.func, row.case, row.want
            ));
        }
    }
    assert!(problems.is_empty(), "{} row(s) failed:\n{}", problems.len(), problems.join("\n"));
}

#[test]
fn the_table_covers_the_header_and_matches_each_errors_list() {
    let docs = header_errors();
    assert!(docs.len() > 70, "found only {} functions in the header", docs.len());
    let mut by_func: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    for row in table() {
        let e = by_func.entry(row.func).or_default();
        if row.want != pw_status::PW_OK {
            e.insert(format!("{:?}", row.want));
        }
    }
    let mut problems = Vec::new();
    for (func, documented) in &docs {
        let name = func.as_str();
        if INFALLIBLE.contains(&name) {
            continue;
        }
        if PENDING.contains(&name) {
            if by_func.contains_key(name) {
                problems.push(format!("{func} has rows: take it off PENDING"));
            }
            continue;
        }
        let Some(tested) = by_func.get(name) else {
            problems.push(format!("{func} has no row in the table"));
            continue;
        };
        if tested != documented {
            problems
                .push(format!("{func}: the doc's Errors list {documented:?} is not what the rows expect {tested:?}"));
        }
    }
    for func in by_func.keys() {
        if !docs.contains_key(*func) {
            problems.push(format!("{func} has rows but is not in the header"));
        }
    }
    assert!(problems.is_empty(), "{} problem(s):\n{}", problems.len(), problems.join("\n"));
    eprintln!("bad-input table: {} functions covered, {} pending", by_func.len(), PENDING.len());
}

#[test]
fn infallible_functions_do_what_they_say() {
    // SAFETY: both return static NUL-terminated strings.
    let v = unsafe { CStr::from_ptr(pw_version()) }.to_str().unwrap();
    assert_eq!(v, env!("CARGO_PKG_VERSION"));
    // SAFETY: as above.
    let n = unsafe { CStr::from_ptr(pw_status_name(u32::MAX)) }.to_str().unwrap();
    assert_eq!(n, "PW_UNKNOWN_STATUS");
    assert_eq!(pw_warp_config_default().window, pw_sample_window_default());
    assert_eq!(pw_timewarp_params_default().bend_weight, 5.0);
    // NULL buffer with length 0 asks the length and writes nothing.
    let _ = pw_last_error(null_mut(), 0);
}
