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

#[path = "../../tests/common/data.rs"]
mod data;

use posewarp_ffi::clip::*;
use posewarp_ffi::feet::*;
use posewarp_ffi::gait::*;
use posewarp_ffi::io::*;
use posewarp_ffi::job::*;
use posewarp_ffi::layer::*;
use posewarp_ffi::morph::*;
use posewarp_ffi::skeleton::*;
use posewarp_ffi::timewarp::*;
use posewarp_ffi::warping::*;
use posewarp_ffi::*;

/// Handles every row may use, made once through the C ABI itself.
struct Fx {
    walk: *mut pw_clip,
    pose: *mut pw_clip,
    small: *mut pw_clip, // 3 bones
    warp: *mut pw_warping,
    short_warp: *mut pw_warping,  // a 4-sample window: too short to filter
    legacy_warp: *mut pw_warping, // legacy mode: the original's blend table
    morph: *mut pw_morph_data,
    short_morph: *mut pw_morph_data,
    skel: *mut pw_skeleton,
    tiny_morph: *mut pw_morph_data,   // 2 samples: too short to time warp
    long_morph: *mut pw_morph_data,   // 2,056 samples: a grid with itself is too large
    legacy_morph: *mut pw_morph_data, // 2..4 s, legacy mode
    timewarp: *mut pw_timewarp,
    live: *mut pw_live_walk,
    layer: *mut pw_layer,
    feet: *mut pw_feet,
    /// Feet with the footing of `layer` (one pose).
    layer_feet: *mut pw_feet,
    /// A context for `feet`, and one for a one-legged pass (the wrong leg count for `feet`).
    fctx: *mut pw_feet_context,
    one_leg_ctx: *mut pw_feet_context,
    /// The built-in walk and run as a gait set, and a context for it.
    run: *mut pw_clip,
    gait: *mut pw_gait,
    gctx: *mut pw_gait_context,
    dir: std::path::PathBuf,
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
        assert_eq!(pw_warping_new(walk, pose, null(), 0, &mut warp), pw_status::PW_OK);
        let mut cfg = pw_warp_config_default();
        cfg.window = pw_sample_window { start: 2.0, end: 2.2, rate: 15.0 };
        cfg.schedule = pw_schedule { walk1: 2.0, blend1: 2.05, warp: 2.1, blend2: 2.2 };
        let mut short_warp = null_mut();
        assert_eq!(pw_warping_new(walk, pose, &cfg, 0, &mut short_warp), pw_status::PW_OK);
        let mut legacy_warp = null_mut();
        assert_eq!(pw_warping_new(walk, pose, null(), 1, &mut legacy_warp), pw_status::PW_OK);
        let (mut morph, mut short_morph) = (null_mut(), null_mut());
        assert_eq!(pw_morph_data_new(walk, null(), 0, &mut morph), pw_status::PW_OK);
        assert_eq!(pw_morph_data_new(walk, &cfg.window, 0, &mut short_morph), pw_status::PW_OK);
        let mut skel = null_mut();
        assert_eq!(pw_skeleton_builtin(&mut skel), pw_status::PW_OK);
        let morph_of = |clip, w: pw_sample_window, mode| {
            let mut m = null_mut();
            assert_eq!(pw_morph_data_new(clip, &w, mode, &mut m), pw_status::PW_OK);
            m
        };
        let tiny_morph = morph_of(walk, pw_sample_window { start: 2.0, end: 2.1, rate: 15.0 }, 0);
        let long_morph = morph_of(walk, pw_sample_window { start: 0.0, end: 137.0, rate: 15.0 }, 0);
        let legacy_morph = morph_of(walk, pw_sample_window { start: 2.0, end: 4.0, rate: 15.0 }, 1);
        let mut timewarp = null_mut();
        assert_eq!(pw_timewarp_new(morph, morph, null(), 0, &mut timewarp), pw_status::PW_OK);
        let mut live = null_mut();
        assert_eq!(pw_live_walk_new(walk, &mut live), pw_status::PW_OK);
        let mut layer = null_mut();
        assert_eq!(pw_layer_new(live, [pose as *const pw_clip].as_ptr(), 1, null(), &mut layer), pw_status::PW_OK);
        let mut feet = null_mut();
        assert_eq!(pw_feet_new(skel, walk, null(), 0, null(), &mut feet), pw_status::PW_OK);
        let mut layer_feet = null_mut();
        assert_eq!(pw_feet_new_for_layer(skel, layer, null(), 0, null(), &mut layer_feet), pw_status::PW_OK);
        let (mut fctx, mut one_leg, mut one_leg_ctx) = (null_mut(), null_mut(), null_mut());
        assert_eq!(pw_feet_context_new(feet, &mut fctx), pw_status::PW_OK);
        assert_eq!(pw_feet_new(skel, walk, [LEG].as_ptr(), 1, null(), &mut one_leg), pw_status::PW_OK);
        assert_eq!(pw_feet_context_new(one_leg, &mut one_leg_ctx), pw_status::PW_OK);
        pw_feet_free(one_leg);
        let run = clip("run");
        let (mut gait, mut gctx) = (null_mut(), null_mut());
        assert_eq!(pw_gait_new(skel, [walk as *const pw_clip, run].as_ptr(), 2, &mut gait), pw_status::PW_OK);
        assert_eq!(pw_gait_context_new(gait, &mut gctx), pw_status::PW_OK);
        let dir = std::env::temp_dir().join(format!("posewarp-ffi-table-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        Fx {
            walk,
            pose,
            small,
            warp,
            short_warp,
            legacy_warp,
            morph,
            short_morph,
            skel,
            tiny_morph,
            long_morph,
            legacy_morph,
            timewarp,
            live,
            layer,
            feet,
            layer_feet,
            fctx,
            one_leg_ctx,
            run,
            gait,
            gctx,
            dir,
        }
    }
}

impl Drop for Fx {
    fn drop(&mut self) {
        for c in [self.walk, self.pose, self.small, self.run] {
            pw_clip_free(c);
        }
        pw_gait_context_free(self.gctx);
        pw_gait_free(self.gait);
        pw_warping_free(self.warp);
        pw_warping_free(self.short_warp);
        pw_warping_free(self.legacy_warp);
        pw_feet_context_free(self.fctx);
        pw_feet_free(self.layer_feet);
        pw_feet_context_free(self.one_leg_ctx);
        pw_morph_data_free(self.morph);
        pw_morph_data_free(self.short_morph);
        for m in [self.tiny_morph, self.long_morph, self.legacy_morph] {
            pw_morph_data_free(m);
        }
        pw_timewarp_free(self.timewarp);
        pw_layer_free(self.layer);
        pw_feet_free(self.feet);
        pw_live_walk_free(self.live);
        pw_skeleton_free(self.skel);
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Runs `f` on an out-value pre-filled with `sentinel`: the status, and
/// whether the value is still the sentinel.
fn probe<T: Copy + PartialEq>(sentinel: T, f: impl FnOnce(*mut T) -> pw_status) -> (pw_status, bool) {
    let mut v = sentinel;
    let s = f(&mut v);
    (s, v == sentinel)
}

/// As [`probe_buf`] for the list pattern: the buffer and the length's
/// out-parameter are both left as they were.
fn probe_list<T: Copy + PartialEq>(
    sentinel: T,
    n: usize,
    f: impl FnOnce(*mut T, usize, *mut usize) -> pw_status,
) -> (pw_status, bool) {
    let mut needed = U;
    let (s, untouched) = probe_buf(sentinel, n, |o, n| f(o, n, &mut needed));
    (s, untouched && needed == U)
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
const C: c_char = 0x55;
const T: pw_transform =
    pw_transform { rotation: pw_quat { x: 7.0, y: 7.0, z: 7.0, w: 7.0 }, position: pw_vec3 { x: 7.0, y: 7.0, z: 7.0 } };
const LEG: pw_leg = pw_leg { hip: 13, knee: 14, ankle: 15, toe: -1 };
const CONTACT: pw_contact = pw_contact { start: 7.0, end: 7.0, lock: V, ramp_in: 7.0, ramp_out: 7.0 };
const STATE: pw_leg_state = pw_leg_state { active: true, unreachable: true };
const LOCKS: pw_foot_locks = pw_foot_locks {
    held: 0,
    contact: [0; 4],
    lap: [0; 4],
    offset: [pw_vec3 { x: 0.0, y: 0.0, z: 0.0 }; 4],
    turns: [[pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }; 3]; 4],
    extra: [0.0; 4],
};
const UP: pw_vec3 = pw_vec3 { x: 0.0, y: 1.0, z: 0.0 };
const SCHED: pw_schedule = pw_schedule { walk1: 2.0, blend1: 2.0, warp: 5.0, blend2: 5.0 };
const PT: pw_point = pw_point { x: 7.0, y: 7.0 };
const WAVE: [pw_point; 4] = [
    pw_point { x: 2.0, y: 0.0 },
    pw_point { x: 2.1, y: 0.5 },
    pw_point { x: 2.2, y: 0.2 },
    pw_point { x: 2.3, y: -0.3 },
];
const MARK: pw_sync_marker = pw_sync_marker { phase: 7.0, leg: 7, down: 7 };
const MOTION: pw_root_motion = pw_root_motion { translation: V, heading: 7.0 };
const KEY: pw_rotation_key = pw_rotation_key { time: 7.0, rotation: Q };
const FLAT: pw_ground = pw_ground { height: 0.0, normal: UP };

/// A layer job on the fixture's layer (`states` for feet jobs: 0 none, else that many).
fn lj(f: &Fx, at: f32, by_phase: u32, weights: &[f32], additive: u32, out: *mut pw_quat, count: usize) -> pw_layer_job {
    pw_layer_job {
        layer: f.layer,
        at,
        by_phase,
        weights: weights.as_ptr(),
        weight_count: weights.len(),
        bone_weights: null(),
        bone_weight_count: 0,
        additive,
        out,
        out_count: count,
    }
}

/// A feet job on the fixture's feet and context, the root the walk's, one state buffer of `states` (0: none).
fn fj(f: &Fx, time: f32, rotations: *mut pw_quat, count: usize, states: usize) -> pw_feet_job {
    thread_local! {
        static ROOT: std::cell::Cell<pw_vec3> = const { std::cell::Cell::new(pw_vec3 { x: 0.0, y: 0.9, z: 0.0 }) };
        static STATES: std::cell::Cell<[pw_leg_state; 4]> = const { std::cell::Cell::new([STATE; 4]) };
    }
    let root = ROOT.with(|r| r.as_ptr());
    let st = STATES.with(|s| s.as_ptr() as *mut pw_leg_state);
    pw_feet_job {
        feet: f.feet,
        context: f.fctx,
        time,
        weights: [1.0f32].as_ptr(),
        weight_count: 1,
        ground: null(),
        ground_count: 0,
        rotations,
        count,
        root,
        states: if states == 0 { null_mut() } else { st },
        state_count: states,
        locks: null_mut(),
    }
}

/// Zeroed gait locks: nothing held.
const GAIT_LOCKS: pw_gait_locks = pw_gait_locks { held: 0, lock: [pw_vec3 { x: 0.0, y: 0.0, z: 0.0 }; 4] };

/// The arguments of one `pw_gait_plant` call on the fixture, to be edited.
struct Plant {
    gait: *const pw_gait,
    context: *mut pw_gait_context,
    phase: f32,
    w: [f32; 2],
    weights: *const f32,
    weight_count: usize,
    moved: pw_vec3,
    lock: pw_gait_locks,
    locks: *mut pw_gait_locks,
    rot: [pw_quat; 21],
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
}

/// `pw_gait_plant` on the walk's first contact with `edit` applied; untouched:
/// the rotations, the locks and the root are as they were.
fn gplant(f: &Fx, edit: impl FnOnce(&mut Plant)) -> (pw_status, bool) {
    let id = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };
    let mut root = pw_vec3 { x: 0.0, y: 0.9, z: 0.0 };
    let mut a = Plant {
        gait: f.gait,
        context: f.gctx,
        phase: 0.2,
        w: [1.0, 0.0],
        weights: null(),
        weight_count: 2,
        moved: pw_vec3 { x: 0.0, y: 0.0, z: -0.02 },
        lock: GAIT_LOCKS,
        locks: null_mut(),
        rot: [id; 21],
        rotations: null_mut(),
        count: 21,
        root: null_mut(),
    };
    a.weights = a.w.as_ptr();
    a.locks = &mut a.lock;
    a.rotations = a.rot.as_mut_ptr();
    a.root = &mut root;
    edit(&mut a);
    if a.weights == [1.0f32, 0.0].as_ptr() || (!a.weights.is_null() && a.weight_count == 2) {
        a.weights = a.w.as_ptr();
    }
    if !a.locks.is_null() {
        a.locks = &mut a.lock;
    }
    if !a.rotations.is_null() {
        a.rotations = a.rot.as_mut_ptr();
    }
    let (lock0, rot0, root0) = (a.lock, a.rot, root);
    let s = pw_gait_plant(
        a.gait,
        a.context,
        a.phase,
        a.weights,
        a.weight_count,
        a.moved,
        a.locks,
        a.rotations,
        a.count,
        a.root,
    );
    // (compared as printed: a NaN the row put in is then equal to itself)
    let same = format!("{:?}{:?}{root:?}", a.lock, a.rot) == format!("{lock0:?}{rot0:?}{root0:?}");
    (s, same)
}

/// A gait job on the fixture's gait and context at a speed between the
/// cycles', `edit` applied; its other outputs in thread-local sentinels.
fn gj(f: &Fx, out: *mut pw_quat, count: usize, edit: impl FnOnce(&mut pw_gait_job)) -> pw_gait_job {
    thread_local! {
        static PHASE: std::cell::Cell<f32> = const { std::cell::Cell::new(F) };
        static W: std::cell::Cell<[f32; 2]> = const { std::cell::Cell::new([F; 2]) };
    }
    let mut j = pw_gait_job {
        gait: f.gait,
        context: f.gctx,
        phase: 0.2,
        dt: 1.0 / 60.0,
        speed: 1.8,
        ahead: pw_vec3 { x: 0.0, y: 0.0, z: 1.0 },
        style: null(),
        style_weights: null(),
        style_weight_count: 0,
        out,
        out_count: count,
        root: null_mut(),
        next_phase: PHASE.with(|p| p.as_ptr()),
        weights: W.with(|w| w.as_ptr() as *mut f32),
        weight_count: 2,
        locks: null_mut(),
    };
    edit(&mut j);
    j
}

/// Ground lookups for the table: one that leaves the grounds flat, one
/// that gives a NaN height, one a normal pointing down.
unsafe extern "C" fn keep_flat(_: *mut std::ffi::c_void, _: *const pw_vec3, _: usize, _: *mut pw_ground) {}
unsafe extern "C" fn nan_ground(_: *mut std::ffi::c_void, _: *const pw_vec3, n: usize, out: *mut pw_ground) {
    // SAFETY: the pass hands `n` grounds to fill
    unsafe { std::slice::from_raw_parts_mut(out, n)[0].height = f32::NAN };
}
unsafe extern "C" fn down_ground(_: *mut std::ffi::c_void, _: *const pw_vec3, n: usize, out: *mut pw_ground) {
    // SAFETY: the pass hands `n` grounds to fill
    unsafe { std::slice::from_raw_parts_mut(out, n)[1].normal.y = -1.0 };
}
const PAIR: pw_index_pair = pw_index_pair { target: 777, source: 777 };
const ID: pw_quat = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 };
/// A two-bone IK job that runs: a leg reaching a point within its reach.
const IK: pw_two_bone_ik = pw_two_bone_ik {
    start: pw_vec3 { x: 0.0, y: 1.0, z: 0.0 },
    mid: pw_vec3 { x: 0.0, y: 0.56, z: 0.08 },
    end: pw_vec3 { x: 0.0, y: 0.14, z: 0.02 },
    target: pw_vec3 { x: 0.0, y: 0.3, z: 0.1 },
    pole: pw_vec3 { x: 0.0, y: 0.0, z: 1.0 },
    soften: 1.0,
    weight: 1.0,
};
/// The sentinel a failing run must leave in its output.
const IK_OUT: pw_two_bone_ik_result = pw_two_bone_ik_result { start_correction: ID, mid_correction: ID, reached: true };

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
        pw_warping_new: "NULL walk" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_new(null(), f.pose, null(), 0, o));
        pw_warping_new: "NULL pose" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_new(f.walk, null(), null(), 0, o));
        pw_warping_new: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_new(f.walk, f.pose, null(), 0, null_mut()), true);
        pw_warping_new: "mode 9" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_warping_new(f.walk, f.pose, null(), 9, o));
        pw_warping_new: "method 9" => PW_INVALID_ARGUMENT, |f| cfg_probe(f, |c| c.method = 9);
        pw_warping_new: "3-bone pose" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_warping_new(f.walk, f.small, null(), 0, o));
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
        pw_warping_mode: "NULL warping" => PW_NULL_POINTER, |_f| probe(777_777u32, |o| pw_warping_mode(null(), o));
        pw_warping_mode: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_mode(f.warp, null_mut()), true);
        pw_warping_config: "NULL warping" => PW_NULL_POINTER, |_f| (pw_warping_config(null(), &mut pw_warp_config_default()), true);
        pw_warping_config: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_config(f.warp, null_mut()), true);
        pw_warping_weight: "NULL warping" => PW_NULL_POINTER, |_f| probe(F, |o| pw_warping_weight(null(), 0.0, o));
        pw_warping_weight: "NULL out" => PW_NULL_POINTER, |f| (pw_warping_weight(f.warp, 0.0, null_mut()), true);
        pw_warping_weight: "NaN time" => PW_NON_FINITE, |f| probe(F, |o| pw_warping_weight(f.warp, f32::NAN, o));
        pw_layer_job_validate: "NULL job" => PW_NULL_POINTER, |_f| (pw_layer_job_validate(null()), true);
        pw_layer_job_validate: "by_phase 2" => PW_INVALID_ARGUMENT, |f| probe_buf(Q, 21, |o, n| pw_layer_job_validate(&lj(f, 0.5, 2, &[1.0], 0, o, n)));
        pw_layer_job_validate: "NaN time" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_job_validate(&lj(f, f32::NAN, 0, &[1.0], 0, o, n)));
        pw_layer_job_validate: "two weights" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_job_validate(&lj(f, 0.5, 0, &[1.0, 1.0], 0, o, n)));
        pw_layer_job_validate: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_layer_job_validate(&lj(f, 0.5, 0, &[1.0], 0, o, n)));
        pw_layer_job_run: "NULL out" => PW_NULL_POINTER, |f| (pw_layer_job_run(&lj(f, 0.5, 0, &[1.0], 0, null_mut(), 21)), true);
        pw_layer_job_run: "additive 7" => PW_INVALID_ARGUMENT, |f| probe_buf(Q, 21, |o, n| pw_layer_job_run(&lj(f, 0.5, 1, &[1.0], 7, o, n)));
        pw_layer_job_run: "NaN phase" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_job_run(&lj(f, f32::NAN, 1, &[1.0], 1, o, n)));
        pw_layer_job_run: "no weights" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_job_run(&lj(f, 0.5, 0, &[], 0, o, n)));
        pw_layer_job_run: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_layer_job_run(&lj(f, 0.5, 0, &[1.0], 0, o, n)));
        pw_feet_job_validate: "NULL job" => PW_NULL_POINTER, |_f| (pw_feet_job_validate(null()), true);
        pw_feet_job_validate: "NaN time" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_job_validate(&fj(f, f32::NAN, o, n, 0)));
        pw_feet_job_validate: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_job_validate(&fj(f, 0.2, o, n, 0)));
        pw_feet_job_validate: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_job_validate(&fj(f, 0.2, o, n, 1)));
        pw_feet_job_validate: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_job_validate(&pw_feet_job { context: f.one_leg_ctx, ..fj(f, 0.2, o, n, 0) }));
        pw_feet_job_run: "NULL feet" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_job_run(&pw_feet_job { feet: null(), ..fj(f, 0.2, o, n, 0) }));
        pw_feet_job_run: "a held lock's offset infinite" => PW_NON_FINITE, |f| { let mut l = LOCKS; l.held = 2; l.offset[1].z = f32::INFINITY; let before = l; let mut r = [ID; 21]; let s = pw_feet_job_run(&pw_feet_job { locks: &mut l, ..fj(f, 0.2, r.as_mut_ptr(), 21, 0) }); (s, l == before && r == [ID; 21]) };
        pw_feet_job_run: "NaN weight" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_job_run(&pw_feet_job { weights: [f32::NAN].as_ptr(), ..fj(f, 0.2, o, n, 0) }));
        pw_feet_job_run: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_job_run(&fj(f, 0.2, o, n, 0)));
        pw_feet_job_run: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_job_run(&fj(f, 0.2, o, n, 1)));
        pw_feet_job_run: "1 ground for 2 legs" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_job_run(&pw_feet_job { ground: [FLAT].as_ptr(), ground_count: 1, ..fj(f, 0.2, o, n, 0) }));
        pw_feet_job_run: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let s = pw_feet_job_run(&fj(f, 0.2, r.as_mut_ptr(), 21, 0)); (s, r == before) };
        pw_feet_job_run: "a root 1e6 away" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| { let mut root = pw_vec3 { x: 1e6, y: 0.0, z: 0.0 }; pw_feet_job_run(&pw_feet_job { root: &mut root, ..fj(f, 0.2, o, n, 0) }) });
        pw_layer_evaluate_additive: "NULL layer" => PW_NULL_POINTER, |_f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_additive(null(), 0.5, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate_additive: "NaN time" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_additive(f.layer, f32::NAN, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate_additive: "two weights for one pose" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_additive(f.layer, 0.5, [1.0, 1.0].as_ptr(), 2, null(), 0, o, n));
        pw_layer_evaluate_additive: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_layer_evaluate_additive(f.layer, 0.5, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate_additive_phase: "NULL weights" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_additive_phase(f.layer, 0.5, null(), 1, null(), 0, o, n));
        pw_layer_evaluate_additive_phase: "NaN phase" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_additive_phase(f.layer, f32::NAN, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate_additive_phase: "3 bone weights" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_additive_phase(f.layer, 0.5, [1.0].as_ptr(), 1, [1.0; 3].as_ptr(), 3, o, n));
        pw_layer_evaluate_additive_phase: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_layer_evaluate_additive_phase(f.layer, 0.5, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_phase_of_time: "NULL layer" => PW_NULL_POINTER, |_f| probe(F, |o| pw_layer_phase_of_time(null(), 0.5, o));
        pw_layer_phase_of_time: "NaN time" => PW_NON_FINITE, |f| probe(F, |o| pw_layer_phase_of_time(f.layer, f32::NAN, o));
        pw_apply_additive: "NULL additive" => PW_NULL_POINTER, |_f| probe_buf(ID, 3, |o, n| pw_apply_additive(o, null(), n));
        pw_apply_additive: "a NaN additive" => PW_NON_FINITE, |_f| probe_buf(ID, 3, |o, n| pw_apply_additive(o, [pw_quat { x: f32::NAN, y: 0.0, z: 0.0, w: 1.0 }; 3].as_ptr(), n));
        pw_apply_additive: "a zero additive" => PW_ZERO_QUATERNION, |_f| probe_buf(ID, 3, |o, n| pw_apply_additive(o, [pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; 3].as_ptr(), n));
        pw_warping_rotation: "legacy blended on a walk shorter than the search" => PW_LEGACY_OUT_OF_BOUNDS, |f| probe(Q, |o| pw_warping_rotation(f.legacy_warp, 2, 0, 3.0, o));
        pw_warping_rotations: "legacy blended at time 0" => PW_LEGACY_OUT_OF_BOUNDS, |f| probe_buf(Q, 21, |o, n| pw_warping_rotations(f.legacy_warp, 2, 0.0, o, n));
        pw_warping_with_legacy_blend: "NULL warping" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_with_legacy_blend(null(), f.walk, &SCHED, o));
        pw_warping_with_legacy_blend: "NULL walk" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_with_legacy_blend(f.legacy_warp, null(), &SCHED, o));
        pw_warping_with_legacy_blend: "NULL schedule" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_warping_with_legacy_blend(f.legacy_warp, f.walk, null(), o));
        pw_warping_with_legacy_blend: "a 3-bone walk" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_warping_with_legacy_blend(f.legacy_warp, f.small, &SCHED, o));
        pw_warping_with_legacy_blend: "NaN walk1" => PW_NON_FINITE, |f| probe(hs(), |o| pw_warping_with_legacy_blend(f.legacy_warp, f.walk, &pw_schedule { walk1: f32::NAN, ..SCHED }, o));
        pw_warping_with_legacy_blend: "out of order" => PW_INVALID_SCHEDULE, |f| probe(hs(), |o| pw_warping_with_legacy_blend(f.legacy_warp, f.walk, &pw_schedule { walk1: 3.0, blend1: 2.0, warp: 4.0, blend2: 5.0 }, o));
        pw_warping_with_legacy_blend: "a clean-mode warping" => PW_INVALID_SCHEDULE, |f| probe(hs(), |o| pw_warping_with_legacy_blend(f.warp, f.walk, &SCHED, o));
        pw_warping_legacy_blend_table: "NULL warping" => PW_NULL_POINTER, |_f| probe_buf(KEY, 17, |o, n| pw_warping_legacy_blend_table(null(), 0, o, n, &mut U.clone()));
        pw_warping_legacy_blend_table: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(KEY, 17, |o, n| pw_warping_legacy_blend_table(f.legacy_warp, 0, o, n, null_mut()));
        pw_warping_legacy_blend_table: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe_buf(KEY, 17, |o, n| pw_warping_legacy_blend_table(f.legacy_warp, 21, o, n, &mut U.clone()));
        pw_warping_legacy_blend_table: "room for 3 entries" => PW_BUFFER_TOO_SMALL, |f| probe_buf(KEY, 3, |o, n| pw_warping_legacy_blend_table(f.legacy_warp, 0, o, n, &mut U.clone()));
        pw_warping_legacy_blend_table: "a clean-mode warping" => PW_INVALID_ARGUMENT, |f| probe_buf(KEY, 17, |o, n| pw_warping_legacy_blend_table(f.warp, 0, o, n, &mut U.clone()));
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
        pw_warping_sample_times: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(F, 61, |o, n| pw_warping_sample_times(f.warp, o, n, null_mut()));
        pw_warping_sample_times: "NULL warping" => PW_NULL_POINTER, |_f| probe_list(F, 61, |o, n, m| pw_warping_sample_times(null(), o, n, m));
        pw_warping_sample_times: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_warping_sample_times(f.warp, null_mut(), 61, m));
        pw_warping_sample_times: "60 for 61 samples" => PW_BUFFER_TOO_SMALL, |f| probe_list(F, 60, |o, n, m| pw_warping_sample_times(f.warp, o, n, m));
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
        pw_skeleton_model_transforms: "NULL skeleton" => PW_NULL_POINTER, |_f| probe_buf(T, 21, |o, n| pw_skeleton_model_transforms(null(), [ID; 21].as_ptr(), 21, null(), o, n));
        pw_skeleton_model_transforms: "NULL rotations" => PW_NULL_POINTER, |f| probe_buf(T, 21, |o, n| pw_skeleton_model_transforms(f.skel, null(), 21, null(), o, n));
        pw_skeleton_model_transforms: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_model_transforms(f.skel, [ID; 21].as_ptr(), 21, null(), null_mut(), 21), true);
        pw_skeleton_model_transforms: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(T, 21, |o, n| pw_skeleton_model_transforms(f.skel, [ID; 21].as_ptr(), 20, null(), o, n));
        pw_skeleton_model_transforms: "20 outputs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(T, 20, |o, n| pw_skeleton_model_transforms(f.skel, [ID; 21].as_ptr(), 21, null(), o, n));
        pw_skeleton_model_transforms: "NaN root" => PW_NON_FINITE, |f| probe_buf(T, 21, |o, n| pw_skeleton_model_transforms(f.skel, [ID; 21].as_ptr(), 21, &pw_vec3 { x: f32::NAN, y: 0.0, z: 0.0 }, o, n));
        pw_skeleton_model_transforms: "zero rotation" => PW_ZERO_QUATERNION, |f| probe_buf(T, 21, |o, n| pw_skeleton_model_transforms(f.skel, [pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; 21].as_ptr(), 21, null(), o, n));
        pw_skeleton_free: "NULL is a no-op" => PW_OK, |_f| { pw_skeleton_free(null_mut()); (PW_OK, true) };
        pw_skeleton_bone_count: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(U, |o| pw_skeleton_bone_count(null(), o));
        pw_skeleton_bone_count: "NULL out" => PW_NULL_POINTER, |f| (pw_skeleton_bone_count(f.skel, null_mut()), true);
        pw_skeleton_bone_name: "NULL skeleton" => PW_NULL_POINTER, |_f| probe_list(C, 16, |o, n, m| pw_skeleton_bone_name(null(), 0, o, n, m));
        pw_skeleton_bone_name: "NULL buf" => PW_NULL_POINTER, |f| probe(U, |m| pw_skeleton_bone_name(f.skel, 0, null_mut(), 16, m));
        pw_skeleton_bone_name: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(C, 16, |o, n| pw_skeleton_bone_name(f.skel, 0, o, n, null_mut()));
        pw_skeleton_bone_name: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe_list(C, 16, |o, n, m| pw_skeleton_bone_name(f.skel, 21, o, n, m));
        pw_skeleton_bone_name: "2 bytes" => PW_BUFFER_TOO_SMALL, |f| probe_list(C, 2, |o, n, m| pw_skeleton_bone_name(f.skel, 0, o, n, m));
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

        // ---- clips, continued
        pw_clip_new: "NULL tracks" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_clip_new(null(), 1, o));
        pw_clip_new: "NULL out" => PW_NULL_POINTER, |_f| (pw_clip_new(null(), 1, null_mut()), true);
        pw_clip_new: "NULL keys, count 1" => PW_NULL_POINTER, |_f| {
            let t = pw_track { rotation_keys: null(), rotation_key_count: 1, position_keys: null(), position_key_count: 0 };
            probe(hs(), |o| pw_clip_new(&t, 1, o))
        };
        pw_clip_new: "no bones" => PW_NO_BONES, |_f| probe(hs(), |o| pw_clip_new(null(), 0, o));
        pw_clip_new: "4097 bones" => PW_TOO_LARGE, |_f| probe(hs(), |o| pw_clip_new(null(), 4097, o));
        pw_clip_new: "no rotation keys" => PW_EMPTY_TRACK, |_f| one_track(&[], &[]);
        pw_clip_new: "keys out of order" => PW_UNSORTED_KEYS, |_f| one_track(&[rk(0.5, ID), rk(0.2, ID)], &[]);
        pw_clip_new: "negative time" => PW_INVALID_ARGUMENT, |_f| one_track(&[rk(-1.0, ID)], &[]);
        pw_clip_new: "NaN position" => PW_NON_FINITE, |_f| one_track(&[rk(0.0, ID)], &[pw_position_key { time: 0.0, position: pw_vec3 { y: f32::NAN, ..Z } }]);
        pw_clip_new: "zero rotation" => PW_ZERO_QUATERNION, |_f| one_track(&[rk(0.0, pw_quat { w: 0.0, ..ID })], &[]);
        pw_clip_equalise: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_clip_equalise(null(), null(), [1.0; 5].as_ptr(), 5, 0, o));
        pw_clip_equalise: "NULL gains" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_equalise(f.walk, null(), null(), 5, 0, o));
        pw_clip_equalise: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_equalise(f.walk, null(), [1.0; 5].as_ptr(), 5, 0, null_mut()), true);
        pw_clip_equalise: "mode 3" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_clip_equalise(f.walk, null(), [1.0; 5].as_ptr(), 5, 3, o));
        pw_clip_equalise: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_clip_equalise(f.walk, &pw_sample_window { start: 2.0, end: 2.2, rate: 15.0 }, [1.0; 5].as_ptr(), 0, 0, o));
        pw_clip_equalise: "4 gains" => PW_GAIN_COUNT_MISMATCH, |f| probe(hs(), |o| pw_clip_equalise(f.walk, null(), [1.0; 5].as_ptr(), 4, 0, o));
        pw_clip_equalise: "NaN gain" => PW_NON_FINITE, |f| probe(hs(), |o| pw_clip_equalise(f.walk, null(), [f32::NAN; 5].as_ptr(), 5, 0, o));
        pw_clip_equalise: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_clip_equalise(f.walk, &pw_sample_window { rate: 0.0, ..W }, [1.0; 5].as_ptr(), 5, 0, o));
        pw_clip_equalise: "end before start" => PW_INVALID_WINDOW, |f| probe(hs(), |o| pw_clip_equalise(f.walk, &pw_sample_window { end: 1.0, ..W }, [1.0; 5].as_ptr(), 5, 0, o));
        pw_clip_equalise: "an hour at 1 kHz" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_clip_equalise(f.walk, &pw_sample_window { start: 0.0, end: 3600.0, rate: 1000.0 }, [1.0; 5].as_ptr(), 5, 0, o));
        pw_clip_blend_timewarped: "NULL a" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_blend_timewarped(null(), &W, f.walk, &W, 0.5, null(), o));
        pw_clip_blend_timewarped: "NULL a_window" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, null(), f.walk, &W, 0.5, null(), o));
        pw_clip_blend_timewarped: "NULL b" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &W, null(), &W, 0.5, null(), o));
        pw_clip_blend_timewarped: "NULL b_window" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &W, f.walk, null(), 0.5, null(), o));
        pw_clip_blend_timewarped: "NULL out" => PW_NULL_POINTER, |f| (pw_clip_blend_timewarped(f.walk, &W, f.walk, &W, 0.5, null(), null_mut()), true);
        pw_clip_blend_timewarped: "3 bones against 21" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.small, &W, f.walk, &W, 0.5, null(), o));
        pw_clip_blend_timewarped: "weight 1.5" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &W, f.walk, &W, 1.5, null(), o));
        pw_clip_blend_timewarped: "NaN weight" => PW_NON_FINITE, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &W, f.walk, &W, f32::NAN, null(), o));
        pw_clip_blend_timewarped: "rate -1" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &pw_sample_window { rate: -1.0, ..W }, f.walk, &W, 0.5, null(), o));
        pw_clip_blend_timewarped: "end before start" => PW_INVALID_WINDOW, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &W, f.walk, &pw_sample_window { end: 0.0, ..W }, 0.5, null(), o));
        pw_clip_blend_timewarped: "2 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_clip_blend_timewarped(f.walk, &pw_sample_window { end: 2.1, ..W }, f.walk, &W, 0.5, null(), o));

        // ---- files
        pw_bvh_load_file: "NULL path" => PW_NULL_POINTER, |_f| pair(|sk, cl| pw_bvh_load_file(null(), sk, cl));
        pw_bvh_load_file: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_bvh_load_file(c("x.bvh").as_ptr(), null_mut(), o));
        pw_bvh_load_file: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_bvh_load_file(c("x.bvh").as_ptr(), o, null_mut()));
        pw_bvh_load_file: "path not UTF-8" => PW_INVALID_ARGUMENT, |_f| pair(|sk, cl| pw_bvh_load_file(BAD_UTF8.as_ptr(), sk, cl));
        pw_bvh_load_file: "no such file" => PW_IO_ERROR, |f| pair(|sk, cl| pw_bvh_load_file(scratch(f, "none.bvh").as_ptr(), sk, cl));
        pw_bvh_load_file: "not BVH" => PW_PARSE_ERROR, |f| {
            std::fs::write(f.dir.join("bad.bvh"), "HIERARCHY\nROOT x {\n").unwrap();
            pair(|sk, cl| pw_bvh_load_file(scratch(f, "bad.bvh").as_ptr(), sk, cl))
        };
        pw_bvh_load_memory: "NULL data" => PW_NULL_POINTER, |_f| pair(|sk, cl| pw_bvh_load_memory(null(), 5, c("m").as_ptr(), sk, cl));
        pw_bvh_load_memory: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_bvh_load_memory(b"x".as_ptr(), 1, c("m").as_ptr(), o, null_mut()));
        pw_bvh_load_memory: "NULL skeleton" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_bvh_load_memory(b"x".as_ptr(), 1, c("m").as_ptr(), null_mut(), o));
        pw_bvh_load_memory: "name not UTF-8" => PW_INVALID_ARGUMENT, |_f| pair(|sk, cl| pw_bvh_load_memory(b"x".as_ptr(), 1, BAD_UTF8.as_ptr(), sk, cl));
        pw_bvh_load_memory: "not BVH" => PW_PARSE_ERROR, |_f| pair(|sk, cl| pw_bvh_load_memory(b"MOTION".as_ptr(), 6, c("m").as_ptr(), sk, cl));
        pw_bvh_save_clip: "NULL path" => PW_NULL_POINTER, |f| (pw_bvh_save_clip(null(), f.skel, f.walk, 30.0), true);
        pw_bvh_save_clip: "NULL skeleton" => PW_NULL_POINTER, |f| (pw_bvh_save_clip(scratch(f, "a.bvh").as_ptr(), null(), f.walk, 30.0), true);
        pw_bvh_save_clip: "NULL clip" => PW_NULL_POINTER, |f| (pw_bvh_save_clip(scratch(f, "a.bvh").as_ptr(), f.skel, null(), 30.0), true);
        pw_bvh_save_clip: "path not UTF-8" => PW_INVALID_ARGUMENT, |f| (pw_bvh_save_clip(BAD_UTF8.as_ptr(), f.skel, f.walk, 30.0), true);
        pw_bvh_save_clip: "3-bone clip" => PW_BONE_COUNT_MISMATCH, |f| no_file(f, "b.bvh", |p| pw_bvh_save_clip(p, f.skel, f.small, 30.0));
        pw_bvh_save_clip: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "c.bvh", |p| pw_bvh_save_clip(p, f.skel, f.walk, 0.0));
        pw_bvh_save_clip: "NaN rate" => PW_NON_FINITE, |f| no_file(f, "d.bvh", |p| pw_bvh_save_clip(p, f.skel, f.walk, f32::NAN));
        pw_bvh_save_clip: "100 s at 1 kHz" => PW_TOO_LARGE, |f| {
            let keys = [rk(0.0, ID), rk(100.0, ID)];
            let t = pw_track { rotation_keys: keys.as_ptr(), rotation_key_count: 2, position_keys: null(), position_key_count: 0 };
            let mut long = null_mut();
            assert_eq!(pw_clip_new([t; 21].as_ptr(), 21, &mut long), PW_OK);
            let r = no_file(f, "k.bvh", |p| pw_bvh_save_clip(p, f.skel, long, 1000.0));
            pw_clip_free(long);
            r
        };
        pw_bvh_save_clip: "no such folder" => PW_IO_ERROR, |f| (pw_bvh_save_clip(scratch(f, "none/x.bvh").as_ptr(), f.skel, f.walk, 30.0), true);
        pw_bvh_save_warping: "NULL window" => PW_NULL_POINTER, |f| no_file(f, "wn.bvh", |p| pw_bvh_save_warping(p, f.skel, f.warp, 2, null()));
        pw_bvh_save_warping: "NULL path" => PW_NULL_POINTER, |f| (pw_bvh_save_warping(null(), f.skel, f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }), true);
        pw_bvh_save_warping: "NULL skeleton" => PW_NULL_POINTER, |f| (pw_bvh_save_warping(scratch(f, "w.bvh").as_ptr(), null(), f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }), true);
        pw_bvh_save_warping: "NULL warping" => PW_NULL_POINTER, |f| (pw_bvh_save_warping(scratch(f, "w.bvh").as_ptr(), f.skel, null(), 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }), true);
        pw_bvh_save_warping: "source 7" => PW_INVALID_ARGUMENT, |f| no_file(f, "e.bvh", |p| pw_bvh_save_warping(p, f.skel, f.warp, 7, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }));
        pw_bvh_save_warping: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "g.bvh", |p| pw_bvh_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 0.0 }));
        pw_bvh_save_warping: "NaN start" => PW_NON_FINITE, |f| no_file(f, "h.bvh", |p| pw_bvh_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: f32::NAN, end: 6.0, rate: 30.0 }));
        pw_bvh_save_warping: "end before start" => PW_INVALID_WINDOW, |f| no_file(f, "i.bvh", |p| pw_bvh_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: 6.0, end: 2.0, rate: 30.0 }));
        pw_bvh_save_warping: "an hour at 1 kHz" => PW_TOO_LARGE, |f| no_file(f, "j.bvh", |p| pw_bvh_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: 0.0, end: 3600.0, rate: 1000.0 }));
        pw_bvh_save_warping: "no such folder" => PW_IO_ERROR, |f| (pw_bvh_save_warping(scratch(f, "none/x.bvh").as_ptr(), f.skel, f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }), true);
        pw_bvh_save_layer: "NULL window" => PW_NULL_POINTER, |f| no_file(f, "ln.bvh", |p| pw_bvh_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), null()));
        pw_bvh_save_layer: "NULL path" => PW_NULL_POINTER, |f| (pw_bvh_save_layer(null(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }), true);
        pw_bvh_save_layer: "NULL skeleton" => PW_NULL_POINTER, |f| no_file(f, "l1.bvh", |p| pw_bvh_save_layer(p, null(), f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_bvh_save_layer: "NULL layer" => PW_NULL_POINTER, |f| no_file(f, "l2.bvh", |p| pw_bvh_save_layer(p, f.skel, null(), [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_bvh_save_layer: "NULL weights" => PW_NULL_POINTER, |f| no_file(f, "l3.bvh", |p| pw_bvh_save_layer(p, f.skel, f.layer, null(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_bvh_save_layer: "path not UTF-8" => PW_INVALID_ARGUMENT, |f| (pw_bvh_save_layer(BAD_UTF8.as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }), true);
        pw_bvh_save_layer: "two weights" => PW_COUNT_MISMATCH, |f| no_file(f, "l4.bvh", |p| pw_bvh_save_layer(p, f.skel, f.layer, [1.0, 1.0].as_ptr(), 2, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_bvh_save_layer: "skeleton of 3 bones" => PW_BONE_COUNT_MISMATCH, |f| {
            let names = [c("a"), c("b"), c("c")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr(), names[2].as_ptr()];
            let mut three = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z, Z, Z].as_ptr(), 3, &mut three), PW_OK);
            let r = no_file(f, "l5.bvh", |p| pw_bvh_save_layer(p, three, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
            pw_skeleton_free(three);
            r
        };
        pw_bvh_save_layer: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "l6.bvh", |p| pw_bvh_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 0.0 }));
        pw_bvh_save_layer: "NaN start" => PW_NON_FINITE, |f| no_file(f, "l7.bvh", |p| pw_bvh_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: f32::NAN, end: 1.0, rate: 30.0 }));
        pw_bvh_save_layer: "end before start" => PW_INVALID_WINDOW, |f| no_file(f, "l8.bvh", |p| pw_bvh_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, f.feet, &pw_sample_window { start: 2.0, end: 1.0, rate: 30.0 }));
        pw_bvh_save_layer: "no such folder" => PW_IO_ERROR, |f| (pw_bvh_save_layer(scratch(f, "none/x.bvh").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, f.feet, &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }), true);
        pw_gltf_save_clip: "NULL path" => PW_NULL_POINTER, |f| (pw_gltf_save_clip(null(), f.skel, f.walk, 30.0), true);
        pw_gltf_save_clip: "NULL skeleton" => PW_NULL_POINTER, |f| no_file(f, "g1.glb", |p| pw_gltf_save_clip(p, null(), f.walk, 30.0));
        pw_gltf_save_clip: "NULL clip" => PW_NULL_POINTER, |f| no_file(f, "g2.glb", |p| pw_gltf_save_clip(p, f.skel, null(), 30.0));
        pw_gltf_save_clip: "path not UTF-8" => PW_INVALID_ARGUMENT, |f| (pw_gltf_save_clip(BAD_UTF8.as_ptr(), f.skel, f.walk, 30.0), true);
        pw_gltf_save_clip: "a .fbx path" => PW_INVALID_ARGUMENT, |f| no_file(f, "g3.fbx", |p| pw_gltf_save_clip(p, f.skel, f.walk, 30.0));
        pw_gltf_save_clip: "3-bone clip" => PW_BONE_COUNT_MISMATCH, |f| no_file(f, "g4.glb", |p| pw_gltf_save_clip(p, f.skel, f.small, 30.0));
        pw_gltf_save_clip: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "g5.gltf", |p| pw_gltf_save_clip(p, f.skel, f.walk, 0.0));
        pw_gltf_save_clip: "NaN rate" => PW_NON_FINITE, |f| no_file(f, "g6.glb", |p| pw_gltf_save_clip(p, f.skel, f.walk, f32::NAN));
        pw_gltf_save_clip: "2,000 s at 1 kHz" => PW_TOO_LARGE, |f| {
            let keys = [rk(0.0, ID), rk(2000.0, ID)];
            let t = pw_track { rotation_keys: keys.as_ptr(), rotation_key_count: 2, position_keys: null(), position_key_count: 0 };
            let mut long = null_mut();
            assert_eq!(pw_clip_new([t; 21].as_ptr(), 21, &mut long), PW_OK);
            let r = no_file(f, "g7.glb", |p| pw_gltf_save_clip(p, f.skel, long, 1000.0));
            pw_clip_free(long);
            r
        };
        pw_gltf_save_clip: "no such folder" => PW_IO_ERROR, |f| (pw_gltf_save_clip(scratch(f, "none/x.glb").as_ptr(), f.skel, f.walk, 30.0), true);
        pw_gltf_save_warping: "NULL window" => PW_NULL_POINTER, |f| no_file(f, "gwn.glb", |p| pw_gltf_save_warping(p, f.skel, f.warp, 2, null()));
        pw_gltf_save_warping: "NULL path" => PW_NULL_POINTER, |f| (pw_gltf_save_warping(null(), f.skel, f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }), true);
        pw_gltf_save_warping: "NULL skeleton" => PW_NULL_POINTER, |f| no_file(f, "gw1.glb", |p| pw_gltf_save_warping(p, null(), f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }));
        pw_gltf_save_warping: "NULL warping" => PW_NULL_POINTER, |f| no_file(f, "gw2.glb", |p| pw_gltf_save_warping(p, f.skel, null(), 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }));
        pw_gltf_save_warping: "source 7" => PW_INVALID_ARGUMENT, |f| no_file(f, "gw3.glb", |p| pw_gltf_save_warping(p, f.skel, f.warp, 7, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }));
        pw_gltf_save_warping: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "gw4.glb", |p| pw_gltf_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 0.0 }));
        pw_gltf_save_warping: "NaN start" => PW_NON_FINITE, |f| no_file(f, "gw5.glb", |p| pw_gltf_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: f32::NAN, end: 6.0, rate: 30.0 }));
        pw_gltf_save_warping: "end before start" => PW_INVALID_WINDOW, |f| no_file(f, "gw6.glb", |p| pw_gltf_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: 6.0, end: 2.0, rate: 30.0 }));
        pw_gltf_save_warping: "an hour at 1 kHz" => PW_TOO_LARGE, |f| no_file(f, "gw7.glb", |p| pw_gltf_save_warping(p, f.skel, f.warp, 2, &pw_sample_window { start: 0.0, end: 3600.0, rate: 1000.0 }));
        pw_gltf_save_warping: "no such folder" => PW_IO_ERROR, |f| (pw_gltf_save_warping(scratch(f, "none/x.glb").as_ptr(), f.skel, f.warp, 2, &pw_sample_window { start: 2.0, end: 6.0, rate: 30.0 }), true);
        pw_gltf_save_layer: "NULL window" => PW_NULL_POINTER, |f| no_file(f, "gln.glb", |p| pw_gltf_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), null()));
        pw_gltf_save_layer: "NULL path" => PW_NULL_POINTER, |f| (pw_gltf_save_layer(null(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }), true);
        pw_gltf_save_layer: "NULL skeleton" => PW_NULL_POINTER, |f| no_file(f, "gl1.glb", |p| pw_gltf_save_layer(p, null(), f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "NULL layer" => PW_NULL_POINTER, |f| no_file(f, "gl2.glb", |p| pw_gltf_save_layer(p, f.skel, null(), [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "NULL weights" => PW_NULL_POINTER, |f| no_file(f, "gl3.glb", |p| pw_gltf_save_layer(p, f.skel, f.layer, null(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "a .bvh path" => PW_INVALID_ARGUMENT, |f| no_file(f, "gl4.bvh", |p| pw_gltf_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "two weights" => PW_COUNT_MISMATCH, |f| no_file(f, "gl5.glb", |p| pw_gltf_save_layer(p, f.skel, f.layer, [1.0, 1.0].as_ptr(), 2, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "skeleton of 3 bones" => PW_BONE_COUNT_MISMATCH, |f| {
            let names = [c("a"), c("b"), c("c")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr(), names[2].as_ptr()];
            let mut three = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z, Z, Z].as_ptr(), 3, &mut three), PW_OK);
            let r = no_file(f, "gl6.glb", |p| pw_gltf_save_layer(p, three, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
            pw_skeleton_free(three);
            r
        };
        pw_gltf_save_layer: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "gl7.glb", |p| pw_gltf_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 0.0 }));
        pw_gltf_save_layer: "NaN start" => PW_NON_FINITE, |f| no_file(f, "gl8.glb", |p| pw_gltf_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: f32::NAN, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "end before start" => PW_INVALID_WINDOW, |f| no_file(f, "gl9.glb", |p| pw_gltf_save_layer(p, f.skel, f.layer, [1.0].as_ptr(), 1, f.feet, &pw_sample_window { start: 2.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer: "no such folder" => PW_IO_ERROR, |f| (pw_gltf_save_layer(scratch(f, "none/x.glb").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, f.feet, &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }), true);
        pw_gltf_save_layer_into: "NULL source" => PW_NULL_POINTER, |f| no_file(f, "gi0.glb", |p| pw_gltf_save_layer_into(null(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "NULL path" => PW_NULL_POINTER, |f| (pw_gltf_save_layer_into(hero(f).as_ptr(), null(), c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }), true);
        pw_gltf_save_layer_into: "NULL name" => PW_NULL_POINTER, |f| no_file(f, "gi1.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, null(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "NULL skeleton" => PW_NULL_POINTER, |f| no_file(f, "gi2.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), null(), f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "NULL layer" => PW_NULL_POINTER, |f| no_file(f, "gi3.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, null(), [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "NULL weights" => PW_NULL_POINTER, |f| no_file(f, "gi4.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, null(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "NULL window" => PW_NULL_POINTER, |f| no_file(f, "gi5.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), null()));
        pw_gltf_save_layer_into: "a .bvh path" => PW_INVALID_ARGUMENT, |f| no_file(f, "gi6.bvh", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "a name the file has" => PW_INVALID_ARGUMENT, |f| no_file(f, "gi7.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("hero").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "two weights" => PW_COUNT_MISMATCH, |f| no_file(f, "gi8.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0, 1.0].as_ptr(), 2, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "a skeleton of 3 of its bones" => PW_BONE_COUNT_MISMATCH, |f| {
            let names = [c("pelvis"), c("spine"), c("chest")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr(), names[2].as_ptr()];
            let mut three = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z, Z, Z].as_ptr(), 3, &mut three), PW_OK);
            let r = no_file(f, "gi9.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), three, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
            pw_skeleton_free(three);
            r
        };
        pw_gltf_save_layer_into: "bones the file's skin lacks" => PW_UNMATCHED_BONES, |f| {
            let names = [c("a"), c("b"), c("c")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr(), names[2].as_ptr()];
            let mut three = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z, Z, Z].as_ptr(), 3, &mut three), PW_OK);
            let r = no_file(f, "gia.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), three, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
            pw_skeleton_free(three);
            r
        };
        pw_gltf_save_layer_into: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| no_file(f, "gib.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 0.0 }));
        pw_gltf_save_layer_into: "NaN start" => PW_NON_FINITE, |f| no_file(f, "gic.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: f32::NAN, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "end before start" => PW_INVALID_WINDOW, |f| no_file(f, "gid.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, f.feet, &pw_sample_window { start: 2.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "an hour at 1 kHz" => PW_TOO_LARGE, |f| no_file(f, "gie.glb", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 3600.0, rate: 1000.0 }));
        pw_gltf_save_layer_into: "no such source" => PW_IO_ERROR, |f| no_file(f, "gif.glb", |p| pw_gltf_save_layer_into(scratch(f, "none.glb").as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "a .gltf for a .glb" => PW_IO_ERROR, |f| no_file(f, "gig.gltf", |p| pw_gltf_save_layer_into(hero(f).as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }));
        pw_gltf_save_layer_into: "source not glTF" => PW_PARSE_ERROR, |f| {
            std::fs::write(f.dir.join("bad_source.glb"), "{\"asset\": 5}").unwrap();
            no_file(f, "gih.glb", |p| pw_gltf_save_layer_into(scratch(f, "bad_source.glb").as_ptr(), p, c("new").as_ptr(), f.skel, f.layer, [1.0].as_ptr(), 1, null(), &pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 }))
        };
        pw_gltf_load_file: "NULL path" => PW_NULL_POINTER, |_f| pair(|sk, cl| pw_gltf_load_file(null(), null(), 0, sk, cl));
        pw_gltf_load_file: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_gltf_load_file(glb().as_ptr(), null(), 0, o, null_mut()));
        pw_gltf_load_file: "path not UTF-8" => PW_INVALID_ARGUMENT, |_f| pair(|sk, cl| pw_gltf_load_file(BAD_UTF8.as_ptr(), null(), 0, sk, cl));
        pw_gltf_load_file: "no such file" => PW_IO_ERROR, |f| pair(|sk, cl| pw_gltf_load_file(scratch(f, "none.glb").as_ptr(), null(), 0, sk, cl));
        pw_gltf_load_file: "not glTF" => PW_PARSE_ERROR, |f| {
            std::fs::write(f.dir.join("bad.gltf"), "{\"asset\": 5}").unwrap();
            pair(|sk, cl| pw_gltf_load_file(scratch(f, "bad.gltf").as_ptr(), null(), 0, sk, cl))
        };
        pw_gltf_load_file: "no such animation" => PW_UNKNOWN_NAME, |_f| pair(|sk, cl| pw_gltf_load_file(glb().as_ptr(), c("nope").as_ptr(), 0, sk, cl));
        pw_gltf_load_file: "animation 9" => PW_INDEX_OUT_OF_RANGE, |_f| pair(|sk, cl| pw_gltf_load_file(glb().as_ptr(), null(), 9, sk, cl));
        pw_gltf_load_memory: "NULL data" => PW_NULL_POINTER, |_f| pair(|sk, cl| pw_gltf_load_memory(null(), 5, c("m.gltf").as_ptr(), null(), 0, sk, cl));
        pw_gltf_load_memory: "name not UTF-8" => PW_INVALID_ARGUMENT, |_f| pair(|sk, cl| pw_gltf_load_memory(b"{}".as_ptr(), 2, BAD_UTF8.as_ptr(), null(), 0, sk, cl));
        pw_gltf_load_memory: "not glTF" => PW_PARSE_ERROR, |_f| pair(|sk, cl| pw_gltf_load_memory(b"{}".as_ptr(), 2, c("m.gltf").as_ptr(), null(), 0, sk, cl));
        pw_gltf_load_memory: "no such animation" => PW_UNKNOWN_NAME, |_f| {
            let d = std::fs::read(data::model("glTF2/simple_skin/simple_skin.gltf")).unwrap();
            pair(|sk, cl| pw_gltf_load_memory(d.as_ptr(), d.len(), c("m.gltf").as_ptr(), c("nope").as_ptr(), 0, sk, cl))
        };
        pw_gltf_load_memory: "animation 9" => PW_INDEX_OUT_OF_RANGE, |_f| {
            let d = std::fs::read(data::model("glTF2/simple_skin/simple_skin.gltf")).unwrap();
            pair(|sk, cl| pw_gltf_load_memory(d.as_ptr(), d.len(), c("m.gltf").as_ptr(), null(), 9, sk, cl))
        };
        pw_gltf_animation_count: "NULL path" => PW_NULL_POINTER, |_f| probe(U, |o| pw_gltf_animation_count(null(), o));
        pw_gltf_animation_count: "NULL out" => PW_NULL_POINTER, |_f| (pw_gltf_animation_count(glb().as_ptr(), null_mut()), true);
        pw_gltf_animation_count: "path not UTF-8" => PW_INVALID_ARGUMENT, |_f| probe(U, |o| pw_gltf_animation_count(BAD_UTF8.as_ptr(), o));
        pw_gltf_animation_count: "no such file" => PW_IO_ERROR, |f| probe(U, |o| pw_gltf_animation_count(scratch(f, "none.glb").as_ptr(), o));
        pw_gltf_animation_count: "not glTF" => PW_PARSE_ERROR, |f| {
            std::fs::write(f.dir.join("bad2.gltf"), "[1, 2]").unwrap();
            probe(U, |o| pw_gltf_animation_count(scratch(f, "bad2.gltf").as_ptr(), o))
        };
        pw_gltf_animation_name: "NULL path" => PW_NULL_POINTER, |_f| probe(U, |o| pw_gltf_animation_name(null(), 0, null_mut(), 0, o));
        pw_gltf_animation_name: "NULL needed" => PW_NULL_POINTER, |_f| (pw_gltf_animation_name(glb().as_ptr(), 0, null_mut(), 0, null_mut()), true);
        pw_gltf_animation_name: "path not UTF-8" => PW_INVALID_ARGUMENT, |_f| probe(U, |o| pw_gltf_animation_name(BAD_UTF8.as_ptr(), 0, null_mut(), 0, o));
        pw_gltf_animation_name: "no such file" => PW_IO_ERROR, |f| probe(U, |o| pw_gltf_animation_name(scratch(f, "none.glb").as_ptr(), 0, null_mut(), 0, o));
        pw_gltf_animation_name: "not glTF" => PW_PARSE_ERROR, |f| {
            std::fs::write(f.dir.join("bad3.gltf"), "nope").unwrap();
            probe(U, |o| pw_gltf_animation_name(scratch(f, "bad3.gltf").as_ptr(), 0, null_mut(), 0, o))
        };
        pw_gltf_animation_name: "0 bytes" => PW_BUFFER_TOO_SMALL, |_f| probe_list(C, 0, |o, n, m| pw_gltf_animation_name(glb().as_ptr(), 0, o, n, m));
        pw_gltf_animation_name: "NULL buf" => PW_NULL_POINTER, |_f| probe(U, |m| pw_gltf_animation_name(glb().as_ptr(), 0, null_mut(), 8, m));
        pw_gltf_animation_name: "animation 9" => PW_INDEX_OUT_OF_RANGE, |_f| probe(U, |o| pw_gltf_animation_name(glb().as_ptr(), 9, null_mut(), 0, o));

        // ---- morph data, continued
        pw_morph_data_new: "NULL clip" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_morph_data_new(null(), null(), 0, o));
        pw_morph_data_new: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_new(f.walk, null(), 0, null_mut()), true);
        pw_morph_data_new: "mode 2" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_morph_data_new(f.walk, null(), 2, o));
        pw_morph_data_new: "NaN start" => PW_NON_FINITE, |f| probe(hs(), |o| pw_morph_data_new(f.walk, &pw_sample_window { start: f32::NAN, ..W }, 0, o));
        pw_morph_data_new: "rate 1001" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_morph_data_new(f.walk, &pw_sample_window { rate: 1001.0, ..W }, 0, o));
        pw_morph_data_new: "start below 0" => PW_INVALID_WINDOW, |f| probe(hs(), |o| pw_morph_data_new(f.walk, &pw_sample_window { start: -1.0, ..W }, 0, o));
        pw_morph_data_new: "an hour at 1 kHz" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_morph_data_new(f.walk, &pw_sample_window { start: 0.0, end: 3600.0, rate: 1000.0 }, 0, o));
        pw_morph_data_window: "NULL data" => PW_NULL_POINTER, |_f| probe(W, |o| pw_morph_data_window(null(), o));
        pw_morph_data_window: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_window(f.morph, null_mut()), true);
        pw_morph_data_sample_times: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(F, 61, |o, n| pw_morph_data_sample_times(f.morph, o, n, null_mut()));
        pw_morph_data_sample_times: "NULL data" => PW_NULL_POINTER, |_f| probe_list(F, 61, |o, n, m| pw_morph_data_sample_times(null(), o, n, m));
        pw_morph_data_sample_times: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_morph_data_sample_times(f.morph, null_mut(), 61, m));
        pw_morph_data_sample_times: "60 for 61" => PW_BUFFER_TOO_SMALL, |f| probe_list(F, 60, |o, n, m| pw_morph_data_sample_times(f.morph, o, n, m));
        pw_morph_data_signal: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(F, 61, |o, n| pw_morph_data_signal(f.morph, 0, 0, o, n, null_mut()));
        pw_morph_data_signal: "NULL data" => PW_NULL_POINTER, |_f| probe_list(F, 61, |o, n, m| pw_morph_data_signal(null(), 0, 0, o, n, m));
        pw_morph_data_signal: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_morph_data_signal(f.morph, 0, 0, null_mut(), 61, m));
        pw_morph_data_signal: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe_list(F, 61, |o, n, m| pw_morph_data_signal(f.morph, 21, 0, o, n, m));
        pw_morph_data_signal: "channel 3" => PW_INVALID_ARGUMENT, |f| probe_list(F, 61, |o, n, m| pw_morph_data_signal(f.morph, 0, 3, o, n, m));
        pw_morph_data_signal: "60 for 61" => PW_BUFFER_TOO_SMALL, |f| probe_list(F, 60, |o, n, m| pw_morph_data_signal(f.morph, 0, 0, o, n, m));
        pw_morph_data_low_pass_rotation: "NULL data" => PW_NULL_POINTER, |_f| probe(Q, |o| pw_morph_data_low_pass_rotation(null(), 0, 0, 3.0, o));
        pw_morph_data_low_pass_rotation: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_low_pass_rotation(f.morph, 0, 0, 3.0, null_mut()), true);
        pw_morph_data_low_pass_rotation: "band 5" => PW_INDEX_OUT_OF_RANGE, |f| probe(Q, |o| pw_morph_data_low_pass_rotation(f.morph, 0, 5, 3.0, o));
        pw_morph_data_low_pass_rotation: "NaN time" => PW_NON_FINITE, |f| probe(Q, |o| pw_morph_data_low_pass_rotation(f.morph, 0, 0, f32::NAN, o));
        pw_morph_data_low_pass_rotation: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(Q, |o| pw_morph_data_low_pass_rotation(f.short_morph, 0, 0, 2.1, o));
        pw_morph_data_pass_band_rotation: "NULL data" => PW_NULL_POINTER, |_f| probe(Q, |o| pw_morph_data_pass_band_rotation(null(), 0, 3.0, o));
        pw_morph_data_pass_band_rotation: "NULL out" => PW_NULL_POINTER, |f| (pw_morph_data_pass_band_rotation(f.morph, 0, 3.0, null_mut()), true);
        pw_morph_data_pass_band_rotation: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe(Q, |o| pw_morph_data_pass_band_rotation(f.morph, 21, 3.0, o));
        pw_morph_data_pass_band_rotation: "NaN time" => PW_NON_FINITE, |f| probe(Q, |o| pw_morph_data_pass_band_rotation(f.morph, 0, f32::NAN, o));
        pw_morph_data_pass_band_rotation: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe(Q, |o| pw_morph_data_pass_band_rotation(f.short_morph, 0, 2.1, o));
        pw_morph_data_band_signal: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(F, 61, |o, n| pw_morph_data_band_signal(f.morph, 0, 0, 0, o, n, null_mut()));
        pw_morph_data_band_signal: "NULL data" => PW_NULL_POINTER, |_f| probe_list(F, 61, |o, n, m| pw_morph_data_band_signal(null(), 0, 0, 0, o, n, m));
        pw_morph_data_band_signal: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_morph_data_band_signal(f.morph, 0, 0, 0, null_mut(), 61, m));
        pw_morph_data_band_signal: "band 5" => PW_INDEX_OUT_OF_RANGE, |f| probe_list(F, 61, |o, n, m| pw_morph_data_band_signal(f.morph, 0, 5, 0, o, n, m));
        pw_morph_data_band_signal: "channel 3" => PW_INVALID_ARGUMENT, |f| probe_list(F, 61, |o, n, m| pw_morph_data_band_signal(f.morph, 0, 0, 3, o, n, m));
        pw_morph_data_band_signal: "60 for 61" => PW_BUFFER_TOO_SMALL, |f| probe_list(F, 60, |o, n, m| pw_morph_data_band_signal(f.morph, 0, 0, 0, o, n, m));
        pw_morph_data_band_signal: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe_list(F, 4, |o, n, m| pw_morph_data_band_signal(f.short_morph, 0, 0, 0, o, n, m));
        pw_morph_data_low_pass_signal: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(F, 61, |o, n| pw_morph_data_low_pass_signal(f.morph, 0, 0, 0, o, n, null_mut()));
        pw_morph_data_low_pass_signal: "NULL data" => PW_NULL_POINTER, |_f| probe_list(F, 61, |o, n, m| pw_morph_data_low_pass_signal(null(), 0, 0, 0, o, n, m));
        pw_morph_data_low_pass_signal: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_morph_data_low_pass_signal(f.morph, 0, 0, 0, null_mut(), 61, m));
        pw_morph_data_low_pass_signal: "band 5" => PW_INDEX_OUT_OF_RANGE, |f| probe_list(F, 61, |o, n, m| pw_morph_data_low_pass_signal(f.morph, 0, 5, 0, o, n, m));
        pw_morph_data_low_pass_signal: "channel 3" => PW_INVALID_ARGUMENT, |f| probe_list(F, 61, |o, n, m| pw_morph_data_low_pass_signal(f.morph, 0, 0, 3, o, n, m));
        pw_morph_data_low_pass_signal: "60 for 61" => PW_BUFFER_TOO_SMALL, |f| probe_list(F, 60, |o, n, m| pw_morph_data_low_pass_signal(f.morph, 0, 0, 0, o, n, m));
        pw_morph_data_low_pass_signal: "4 samples" => PW_WINDOW_TOO_SHORT, |f| probe_list(F, 4, |o, n, m| pw_morph_data_low_pass_signal(f.short_morph, 0, 0, 0, o, n, m));

        // ---- skeletons, continued
        pw_skeleton_new: "NULL names" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_skeleton_new(null(), [-1].as_ptr(), [Z].as_ptr(), 1, o));
        pw_skeleton_new: "NULL parents" => PW_NULL_POINTER, |_f| {
            let n = c("root");
            probe(hs(), |o| pw_skeleton_new([n.as_ptr()].as_ptr(), null(), [Z].as_ptr(), 1, o))
        };
        pw_skeleton_new: "NULL offsets" => PW_NULL_POINTER, |_f| {
            let n = c("root");
            probe(hs(), |o| pw_skeleton_new([n.as_ptr()].as_ptr(), [-1].as_ptr(), null(), 1, o))
        };
        pw_skeleton_new: "NULL name" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_skeleton_new([null()].as_ptr(), [-1].as_ptr(), [Z].as_ptr(), 1, o));
        pw_skeleton_new: "NULL out" => PW_NULL_POINTER, |_f| (pw_skeleton_new(null(), null(), null(), 0, null_mut()), true);
        pw_skeleton_new: "no bones" => PW_NO_BONES, |_f| skeleton_probe(&[], &[], &[]);
        pw_skeleton_new: "4097 bones" => PW_TOO_LARGE, |_f| probe(hs(), |o| pw_skeleton_new(null(), null(), null(), 4097, o));
        pw_skeleton_new: "name not UTF-8" => PW_INVALID_ARGUMENT, |_f| probe(hs(), |o| pw_skeleton_new([BAD_UTF8.as_ptr()].as_ptr(), [-1].as_ptr(), [Z].as_ptr(), 1, o));
        pw_skeleton_new: "parent after child" => PW_INVALID_HIERARCHY, |_f| skeleton_probe(&["a", "b"], &[1, -1], &[Z, Z]);
        pw_skeleton_new: "NaN offset" => PW_NON_FINITE, |_f| skeleton_probe(&["a"], &[-1], &[pw_vec3 { z: f32::NAN, ..Z }]);

        // ---- time warps
        pw_legacy_sederberg_grid: "NULL down" => PW_NULL_POINTER, |_f| probe_buf(PT, 8, |o, n| pw_legacy_sederberg_grid(null(), 4, WAVE.as_ptr(), 4, null(), o, n, &mut U.clone()));
        pw_legacy_sederberg_grid: "NULL needed" => PW_NULL_POINTER, |_f| probe_buf(PT, 8, |o, n| pw_legacy_sederberg_grid(WAVE.as_ptr(), 4, WAVE.as_ptr(), 4, null(), o, n, null_mut()));
        pw_legacy_sederberg_grid: "2 points down" => PW_WINDOW_TOO_SHORT, |_f| probe_buf(PT, 8, |o, n| pw_legacy_sederberg_grid(WAVE.as_ptr(), 2, WAVE.as_ptr(), 4, null(), o, n, &mut U.clone()));
        pw_legacy_sederberg_grid: "a NaN value" => PW_NON_FINITE, |_f| { let mut w = WAVE; w[1].y = f32::NAN; probe_buf(PT, 8, |o, n| pw_legacy_sederberg_grid(w.as_ptr(), 4, WAVE.as_ptr(), 4, null(), o, n, &mut U.clone())) };
        pw_legacy_sederberg_grid: "a negative bend weight" => PW_INVALID_WEIGHT, |_f| { let mut p = pw_timewarp_params_default(); p.bend_weight = -1.0; probe_buf(PT, 8, |o, n| pw_legacy_sederberg_grid(WAVE.as_ptr(), 4, WAVE.as_ptr(), 4, &p, o, n, &mut U.clone())) };
        pw_legacy_sederberg_grid: "a grid of 2049 x 2049" => PW_TOO_LARGE, |_f| { let w = vec![pw_point { x: 0.0, y: 0.0 }; 2049]; probe_buf(PT, 8, |o, n| pw_legacy_sederberg_grid(w.as_ptr(), w.len(), w.as_ptr(), w.len(), null(), o, n, &mut U.clone())) };
        pw_legacy_sederberg_grid: "room for 1 point" => PW_BUFFER_TOO_SMALL, |_f| probe_buf(PT, 1, |o, n| pw_legacy_sederberg_grid(WAVE.as_ptr(), 4, WAVE.as_ptr(), 4, null(), o, n, &mut U.clone()));
        pw_legacy_sederberg_grid: "5 points down, 9 across (the diagonal reads m_pDown past its end)" => PW_LEGACY_OUT_OF_BOUNDS, |_f| { let p = |v: &[f32]| v.iter().enumerate().map(|(i, &y)| pw_point { x: 2.0 + i as f32 / 15.0, y }).collect::<Vec<_>>(); let (d, a) = (p(&[-0.8924105, 0.27129936, 0.48094165, 0.46054363, 0.720222]), p(&[-0.5025077, 0.6514523, 0.06556451, -0.028009772, 0.10011852, -0.03392762, -0.38851058, 0.2665813, 0.7081685])); probe_buf(PT, 16, |o, n| pw_legacy_sederberg_grid(d.as_ptr(), d.len(), a.as_ptr(), a.len(), null(), o, n, &mut U.clone())) };
        pw_timewarp_new: "NULL target" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_timewarp_new(null(), f.morph, null(), 0, o));
        pw_timewarp_new: "NULL source" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_timewarp_new(f.morph, null(), null(), 0, o));
        pw_timewarp_new: "NULL out" => PW_NULL_POINTER, |f| (pw_timewarp_new(f.morph, f.morph, null(), 0, null_mut()), true);
        pw_timewarp_new: "3 bones against 21" => PW_BONE_COUNT_MISMATCH, |f| {
            let mut m = null_mut();
            assert_eq!(pw_morph_data_new(f.small, null(), 0, &mut m), PW_OK);
            let r = probe(hs(), |o| pw_timewarp_new(f.morph, m, null(), 0, o));
            pw_morph_data_free(m);
            r
        };
        pw_timewarp_new: "2 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_timewarp_new(f.tiny_morph, f.tiny_morph, null(), 0, o));
        pw_timewarp_new: "NaN weight" => PW_NON_FINITE, |f| probe(hs(), |o| pw_timewarp_new(f.morph, f.morph, &pw_timewarp_params { kb: f32::NAN, ..pw_timewarp_params_default() }, 0, o));
        pw_timewarp_new: "cs above 1" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_timewarp_new(f.morph, f.morph, &pw_timewarp_params { cs: 1.5, ..pw_timewarp_params_default() }, 0, o));
        pw_timewarp_new: "2,056 x 2,056 grid" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_timewarp_new(f.long_morph, f.long_morph, null(), 0, o));
        pw_timewarp_new: "legacy: NULL target" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_timewarp_new(null(), f.morph, null(), 1, o));
        pw_timewarp_new: "legacy: NULL source" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_timewarp_new(f.morph, null(), null(), 1, o));
        pw_timewarp_new: "legacy: NULL out" => PW_NULL_POINTER, |f| (pw_timewarp_new(f.morph, f.morph, null(), 1, null_mut()), true);
        pw_timewarp_new: "legacy: 3 bones against 21" => PW_BONE_COUNT_MISMATCH, |f| {
            let mut m = null_mut();
            assert_eq!(pw_morph_data_new(f.small, null(), 1, &mut m), PW_OK);
            let r = probe(hs(), |o| pw_timewarp_new(f.morph, m, null(), 1, o));
            pw_morph_data_free(m);
            r
        };
        pw_timewarp_new: "legacy: 2 samples" => PW_WINDOW_TOO_SHORT, |f| probe(hs(), |o| pw_timewarp_new(f.tiny_morph, f.tiny_morph, null(), 0, o));
        pw_timewarp_new: "legacy: NaN weight" => PW_NON_FINITE, |f| probe(hs(), |o| pw_timewarp_new(f.morph, f.morph, &pw_timewarp_params { eb: f32::NAN, ..pw_timewarp_params_default() }, 1, o));
        pw_timewarp_new: "legacy: negative bend weight" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_timewarp_new(f.morph, f.morph, &pw_timewarp_params { bend_weight: -1.0, ..pw_timewarp_params_default() }, 1, o));
        pw_timewarp_new: "legacy: 2,056 x 2,056 grid" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_timewarp_new(f.long_morph, f.long_morph, null(), 1, o));
        pw_timewarp_new: "mode 5" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_timewarp_new(f.morph, f.morph, null(), 5, o));
        pw_timewarp_new: "legacy, source longer" => PW_LEGACY_OUT_OF_BOUNDS, |f| probe(hs(), |o| pw_timewarp_new(f.legacy_morph, f.morph, null(), 1, o));
        pw_timewarp_free: "NULL is a no-op" => PW_OK, |_f| { pw_timewarp_free(null_mut()); (PW_OK, true) };
        pw_timewarp_path: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(PAIR, 200, |o, n| pw_timewarp_path(f.timewarp, 0, 0, o, n, null_mut()));
        pw_timewarp_path: "NULL timewarp" => PW_NULL_POINTER, |_f| probe_list(PAIR, 200, |o, n, m| pw_timewarp_path(null(), 0, 0, o, n, m));
        pw_timewarp_path: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_timewarp_path(f.timewarp, 0, 0, null_mut(), 200, m));
        pw_timewarp_path: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe_list(PAIR, 200, |o, n, m| pw_timewarp_path(f.timewarp, 21, 0, o, n, m));
        pw_timewarp_path: "channel 3" => PW_INVALID_ARGUMENT, |f| probe_list(PAIR, 200, |o, n, m| pw_timewarp_path(f.timewarp, 0, 3, o, n, m));
        pw_timewarp_path: "2 for a longer path" => PW_BUFFER_TOO_SMALL, |f| probe_list(PAIR, 2, |o, n, m| pw_timewarp_path(f.timewarp, 0, 0, o, n, m));
        pw_timewarp_signal: "NULL needed" => PW_NULL_POINTER, |f| probe_buf(F, 61, |o, n| pw_timewarp_signal(f.timewarp, 0, 0, o, n, null_mut()));
        pw_timewarp_signal: "NULL timewarp" => PW_NULL_POINTER, |_f| probe_list(F, 61, |o, n, m| pw_timewarp_signal(null(), 0, 0, o, n, m));
        pw_timewarp_signal: "NULL out" => PW_NULL_POINTER, |f| probe(U, |m| pw_timewarp_signal(f.timewarp, 0, 0, null_mut(), 61, m));
        pw_timewarp_signal: "bone 21" => PW_INDEX_OUT_OF_RANGE, |f| probe_list(F, 61, |o, n, m| pw_timewarp_signal(f.timewarp, 21, 0, o, n, m));
        pw_timewarp_signal: "channel 3" => PW_INVALID_ARGUMENT, |f| probe_list(F, 61, |o, n, m| pw_timewarp_signal(f.timewarp, 0, 3, o, n, m));
        pw_timewarp_signal: "60 for 61" => PW_BUFFER_TOO_SMALL, |f| probe_list(F, 60, |o, n, m| pw_timewarp_signal(f.timewarp, 0, 0, o, n, m));

        // ---- live layers
        pw_live_walk_new: "NULL walk" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_live_walk_new(null(), o));
        pw_live_walk_new: "NULL out" => PW_NULL_POINTER, |f| (pw_live_walk_new(f.walk, null_mut()), true);
        pw_live_walk_free: "NULL is a no-op" => PW_OK, |_f| { pw_live_walk_free(null_mut()); (PW_OK, true) };
        pw_layer_new: "NULL walk" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new(null(), [f.pose as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new: "NULL poses" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new(f.live, null(), 1, null(), o));
        pw_layer_new: "a NULL pose" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new(f.live, [null::<pw_clip>()].as_ptr(), 1, null(), o));
        pw_layer_new: "NULL out" => PW_NULL_POINTER, |f| (pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 1, null(), null_mut()), true);
        pw_layer_new: "form 2" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { form: 2, ..pw_layer_config_default() }, o));
        pw_layer_new: "whole_walk 2" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { whole_walk: 2, ..pw_layer_config_default() }, o));
        pw_layer_new: "no poses" => PW_COUNT_MISMATCH, |f| probe(hs(), |o| pw_layer_new(f.live, null(), 0, null(), o));
        pw_layer_new: "a count of 64 for a one-pose array" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 64, null(), o));
        pw_layer_new: "a pose with two keys" => PW_COUNT_MISMATCH, |f| probe(hs(), |o| pw_layer_new(f.live, [f.walk as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new: "17 poses" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip; 17].as_ptr(), 17, null(), o));
        pw_layer_new: "16 poses over 4 h at 15 Hz" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip; 16].as_ptr(), 16, &pw_layer_config { window: pw_sample_window { start: 0.0, end: 14400.0, rate: 15.0 }, form: 0, whole_walk: 0 }, o));
        pw_layer_new: "a 3-bone pose" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_layer_new(f.live, [f.small as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new: "NaN window" => PW_NON_FINITE, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { window: pw_sample_window { end: f32::NAN, ..W }, form: 0, whole_walk: 0 }, o));
        pw_layer_new: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { window: pw_sample_window { rate: 0.0, ..W }, form: 1, whole_walk: 0 }, o));
        pw_layer_new: "end before start" => PW_INVALID_WINDOW, |f| probe(hs(), |o| pw_layer_new(f.live, [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { window: pw_sample_window { end: 1.0, ..W }, form: 0, whole_walk: 0 }, o));
        pw_layer_new_named: "NULL skeleton" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new_named(null(), f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new_named: "NULL walk" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new_named(f.skel, null(), [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new_named: "NULL pose_skeletons" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, null(), [f.pose as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new_named: "NULL poses" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), null(), 1, null(), o));
        pw_layer_new_named: "a NULL pose skeleton" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [null::<pw_skeleton>()].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new_named: "NULL out" => PW_NULL_POINTER, |f| (pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, null(), null_mut()), true);
        pw_layer_new_named: "form 2" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { form: 2, ..pw_layer_config_default() }, o));
        pw_layer_new_named: "no poses" => PW_COUNT_MISMATCH, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, null(), null(), 0, null(), o));
        pw_layer_new_named: "a count of 64 for one pose" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 64, null(), o));
        pw_layer_new_named: "a 21-bone skeleton with a 3-bone pose" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.small as *const pw_clip].as_ptr(), 1, null(), o));
        pw_layer_new_named: "a pose skeleton of other names" => PW_UNMATCHED_BONES, |f| {
            let names: Vec<Vec<c_char>> = (0..3).map(|i| c(&format!("other{i}"))).collect();
            let ptrs: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
            let mut other = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z; 3].as_ptr(), 3, &mut other), PW_OK);
            let r = probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [other as *const pw_skeleton].as_ptr(), [f.small as *const pw_clip].as_ptr(), 1, null(), o));
            pw_skeleton_free(other);
            r
        };
        pw_layer_new_named: "NaN window" => PW_NON_FINITE, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { window: pw_sample_window { end: f32::NAN, ..W }, form: 0, whole_walk: 0 }, o));
        pw_layer_new_named: "rate 0" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { window: pw_sample_window { rate: 0.0, ..W }, form: 0, whole_walk: 0 }, o));
        pw_layer_new_named: "end before start" => PW_INVALID_WINDOW, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.pose as *const pw_clip].as_ptr(), 1, &pw_layer_config { window: pw_sample_window { end: 1.0, ..W }, form: 0, whole_walk: 0 }, o));
        pw_layer_new_named: "a pose with two keys" => PW_COUNT_MISMATCH, |f| probe(hs(), |o| pw_layer_new_named(f.skel, f.live, [f.skel as *const pw_skeleton].as_ptr(), [f.walk as *const pw_clip].as_ptr(), 1, null(), o));
        // ---- gait
        pw_gait_new: "NULL skeleton" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_gait_new(null(), [f.walk as *const pw_clip, f.run].as_ptr(), 2, o));
        pw_gait_new: "NULL cycles" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_gait_new(f.skel, null(), 2, o));
        pw_gait_new: "a NULL cycle" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_gait_new(f.skel, [f.walk as *const pw_clip, null()].as_ptr(), 2, o));
        pw_gait_new: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_new(f.skel, [f.walk as *const pw_clip, f.run].as_ptr(), 2, null_mut()), true);
        pw_gait_new: "one cycle" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_gait_new(f.skel, [f.walk as *const pw_clip].as_ptr(), 1, o));
        pw_gait_new: "a count of 64 (read before the array)" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_gait_new(f.skel, [f.walk as *const pw_clip, f.run].as_ptr(), 64, o));
        pw_gait_new: "a 3-bone cycle" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_gait_new(f.skel, [f.walk as *const pw_clip, f.small].as_ptr(), 2, o));
        pw_gait_new: "the walk twice" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_gait_new(f.skel, [f.walk as *const pw_clip, f.walk].as_ptr(), 2, o));
        pw_gait_new: "a skeleton without legs by name" => PW_UNKNOWN_NAME, |f| {
            let (names, parents, offsets) = (["a", "b", "c"].map(c), [-1i32, 0, 1], [V; 3]);
            let ptrs: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
            let mut sk = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), parents.as_ptr(), offsets.as_ptr(), 3, &mut sk), PW_OK);
            let r = probe(hs(), |o| pw_gait_new(sk, [f.small as *const pw_clip, f.small].as_ptr(), 2, o));
            pw_skeleton_free(sk);
            r
        };
        pw_gait_free: "NULL is a no-op" => PW_OK, |_f| { pw_gait_free(null_mut()); (PW_OK, true) };
        pw_gait_info: "NULL gait" => PW_NULL_POINTER, |_f| probe(U, |o| pw_gait_info(null(), o, null_mut(), 0));
        pw_gait_info: "a speed buffer of 1" => PW_BUFFER_TOO_SMALL, |f| probe_buf(F, 1, |o, n| pw_gait_info(f.gait, null_mut(), o, n));
        pw_gait_weights_for_speed: "NULL gait" => PW_NULL_POINTER, |_f| probe_buf(F, 2, |o, n| pw_gait_weights_for_speed(null(), 1.0, o, n, null_mut()));
        pw_gait_weights_for_speed: "NULL weights" => PW_NULL_POINTER, |f| probe(F, |o| pw_gait_weights_for_speed(f.gait, 1.0, null_mut(), 2, o));
        pw_gait_weights_for_speed: "NaN speed" => PW_NON_FINITE, |f| probe_buf(F, 2, |o, n| pw_gait_weights_for_speed(f.gait, f32::NAN, o, n, null_mut()));
        pw_gait_weights_for_speed: "three weights for two cycles" => PW_COUNT_MISMATCH, |f| probe_buf(F, 3, |o, n| pw_gait_weights_for_speed(f.gait, 1.0, o, n, null_mut()));
        pw_gait_speed: "NULL gait" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_speed(null(), [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_speed: "NULL weights" => PW_NULL_POINTER, |f| probe(F, |o| pw_gait_speed(f.gait, null(), 2, o));
        pw_gait_speed: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_speed(f.gait, [1.0, 0.0].as_ptr(), 2, null_mut()), true);
        pw_gait_speed: "NaN weight" => PW_NON_FINITE, |f| probe(F, |o| pw_gait_speed(f.gait, [f32::NAN, 1.0].as_ptr(), 2, o));
        pw_gait_speed: "one weight" => PW_COUNT_MISMATCH, |f| probe(F, |o| pw_gait_speed(f.gait, [1.0].as_ptr(), 1, o));
        pw_gait_speed: "weights summing to 0" => PW_INVALID_WEIGHT, |f| probe(F, |o| pw_gait_speed(f.gait, [0.0, 0.0].as_ptr(), 2, o));
        pw_gait_advance: "NULL gait" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_advance(null(), 0.0, 0.01, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_advance: "NULL weights" => PW_NULL_POINTER, |f| probe(F, |o| pw_gait_advance(f.gait, 0.0, 0.01, null(), 2, o));
        pw_gait_advance: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_advance(f.gait, 0.0, 0.01, [1.0, 0.0].as_ptr(), 2, null_mut()), true);
        pw_gait_advance: "infinite dt" => PW_NON_FINITE, |f| probe(F, |o| pw_gait_advance(f.gait, 0.0, f32::INFINITY, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_advance: "one weight" => PW_COUNT_MISMATCH, |f| probe(F, |o| pw_gait_advance(f.gait, 0.0, 0.01, [1.0].as_ptr(), 1, o));
        pw_gait_advance: "weights summing to 0" => PW_INVALID_WEIGHT, |f| probe(F, |o| pw_gait_advance(f.gait, 0.0, 0.01, [0.0, 0.0].as_ptr(), 2, o));
        pw_gait_context_new: "NULL gait" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_gait_context_new(null(), o));
        pw_gait_context_new: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_context_new(f.gait, null_mut()), true);
        pw_gait_context_free: "NULL is a no-op" => PW_OK, |_f| { pw_gait_context_free(null_mut()); (PW_OK, true) };
        pw_gait_evaluate: "NULL gait" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_evaluate(null(), f.gctx, 0.1, [1.0, 0.0].as_ptr(), 2, o, n));
        pw_gait_evaluate: "NULL context" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_evaluate(f.gait, null_mut(), 0.1, [1.0, 0.0].as_ptr(), 2, o, n));
        pw_gait_evaluate: "NULL weights" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_evaluate(f.gait, f.gctx, 0.1, null(), 2, o, n));
        pw_gait_evaluate: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_evaluate(f.gait, f.gctx, 0.1, [1.0, 0.0].as_ptr(), 2, null_mut(), 21), true);
        pw_gait_evaluate: "NaN phase" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_evaluate(f.gait, f.gctx, f32::NAN, [1.0, 0.0].as_ptr(), 2, o, n));
        pw_gait_evaluate: "one weight" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_gait_evaluate(f.gait, f.gctx, 0.1, [1.0].as_ptr(), 1, o, n));
        pw_gait_evaluate: "a negative weight" => PW_INVALID_WEIGHT, |f| probe_buf(Q, 21, |o, n| pw_gait_evaluate(f.gait, f.gctx, 0.1, [-1.0, 2.0].as_ptr(), 2, o, n));
        pw_gait_evaluate: "20 of 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_gait_evaluate(f.gait, f.gctx, 0.1, [1.0, 0.0].as_ptr(), 2, o, n));
        pw_gait_cycle_time: "NULL gait" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_cycle_time(null(), 0, 0.5, o));
        pw_gait_cycle_time: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_cycle_time(f.gait, 0, 0.5, null_mut()), true);
        pw_gait_cycle_time: "NaN phase" => PW_NON_FINITE, |f| probe(F, |o| pw_gait_cycle_time(f.gait, 0, f32::NAN, o));
        pw_gait_cycle_time: "cycle 2 of 2" => PW_INDEX_OUT_OF_RANGE, |f| probe(F, |o| pw_gait_cycle_time(f.gait, 2, 0.5, o));
        pw_gait_stride_warp: "NULL gait" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp(null(), f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, 1.5, o, n, null()));
        pw_gait_stride_warp: "NULL context" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp(f.gait, null_mut(), pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, 1.5, o, n, null()));
        pw_gait_stride_warp: "NULL rotations" => PW_NULL_POINTER, |f| (pw_gait_stride_warp(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, 1.5, null_mut(), 21, null()), true);
        pw_gait_stride_warp: "a NaN direction" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp(f.gait, f.gctx, pw_vec3 { x: f32::NAN, y: 0.0, z: 1.0 }, 1.5, o, n, null()));
        pw_gait_stride_warp: "scale 3" => PW_INVALID_WEIGHT, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, 3.0, o, n, null()));
        pw_gait_stride_warp: "20 of 21 bones" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 20, |o, n| pw_gait_stride_warp(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, 1.5, o, n, null()));
        pw_gait_stride_warp: "a zero rotation" => PW_ZERO_QUATERNION, |f| {
            let mut r = vec![ID; 21];
            r[13] = pw_quat { w: 0.0, ..ID };
            let before = r.clone();
            let s = pw_gait_stride_warp(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, 1.5, r.as_mut_ptr(), 21, null());
            (s, r == before)
        };
        pw_gait_stride_warp_legs: "NULL gait" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(null(), f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, 1.2].as_ptr(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "NULL context" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(f.gait, null_mut(), pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, 1.2].as_ptr(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "NULL scales" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, null(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "NULL rotations" => PW_NULL_POINTER, |f| (pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, 1.2].as_ptr(), 2, null_mut(), 21, null()), true);
        pw_gait_stride_warp_legs: "a NaN direction" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: f32::NAN, y: 0.0, z: 1.0 }, [1.5, 1.2].as_ptr(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "a NaN scale" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, f32::NAN].as_ptr(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "scale 3" => PW_INVALID_WEIGHT, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, 3.0].as_ptr(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "one scale for two legs" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5].as_ptr(), 1, o, n, null()));
        pw_gait_stride_warp_legs: "20 of 21 bones" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 20, |o, n| pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, 1.2].as_ptr(), 2, o, n, null()));
        pw_gait_stride_warp_legs: "a zero rotation" => PW_ZERO_QUATERNION, |f| {
            let mut r = vec![ID; 21];
            r[13] = pw_quat { w: 0.0, ..ID };
            let before = r.clone();
            let s = pw_gait_stride_warp_legs(f.gait, f.gctx, pw_vec3 { x: 0.0, y: 0.0, z: 1.0 }, [1.5, 1.2].as_ptr(), 2, r.as_mut_ptr(), 21, null());
            (s, r == before)
        };
        pw_gait_cadence_and_stride: "NULL cadence" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_cadence_and_stride(2.0, null_mut(), o));
        pw_gait_cadence_and_stride: "NULL stride" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_cadence_and_stride(2.0, o, null_mut()));
        pw_gait_stance: "NULL gait" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_stance(null(), 0, 0.1, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_stance: "NULL weights" => PW_NULL_POINTER, |f| probe(F, |o| pw_gait_stance(f.gait, 0, 0.1, null(), 2, o));
        pw_gait_stance: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_stance(f.gait, 0, 0.1, [1.0, 0.0].as_ptr(), 2, null_mut()), true);
        pw_gait_stance: "NaN phase" => PW_NON_FINITE, |f| probe(F, |o| pw_gait_stance(f.gait, 0, f32::NAN, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_stance: "leg 2 of 2" => PW_INDEX_OUT_OF_RANGE, |f| probe(F, |o| pw_gait_stance(f.gait, 2, 0.1, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_stance: "one weight" => PW_COUNT_MISMATCH, |f| probe(F, |o| pw_gait_stance(f.gait, 0, 0.1, [1.0].as_ptr(), 1, o));
        pw_gait_stance: "weights summing to 0" => PW_INVALID_WEIGHT, |f| probe(F, |o| pw_gait_stance(f.gait, 0, 0.1, [0.0, 0.0].as_ptr(), 2, o));
        pw_gait_contact: "NULL gait" => PW_NULL_POINTER, |_f| probe(F, |o| pw_gait_contact(null(), 0, 0.1, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_contact: "NULL weights" => PW_NULL_POINTER, |f| probe(F, |o| pw_gait_contact(f.gait, 0, 0.1, null(), 2, o));
        pw_gait_contact: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_contact(f.gait, 0, 0.1, [1.0, 0.0].as_ptr(), 2, null_mut()), true);
        pw_gait_contact: "NaN phase" => PW_NON_FINITE, |f| probe(F, |o| pw_gait_contact(f.gait, 0, f32::NAN, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_contact: "leg 2 of 2" => PW_INDEX_OUT_OF_RANGE, |f| probe(F, |o| pw_gait_contact(f.gait, 2, 0.1, [1.0, 0.0].as_ptr(), 2, o));
        pw_gait_contact: "one weight" => PW_COUNT_MISMATCH, |f| probe(F, |o| pw_gait_contact(f.gait, 0, 0.1, [1.0].as_ptr(), 1, o));
        pw_gait_contact: "weights summing to 0" => PW_INVALID_WEIGHT, |f| probe(F, |o| pw_gait_contact(f.gait, 0, 0.1, [0.0, 0.0].as_ptr(), 2, o));
        pw_gait_plant: "NULL gait" => PW_NULL_POINTER, |f| gplant(f, |a| a.gait = null());
        pw_gait_plant: "NULL context" => PW_NULL_POINTER, |f| gplant(f, |a| a.context = null_mut());
        pw_gait_plant: "NULL weights" => PW_NULL_POINTER, |f| gplant(f, |a| a.weights = null());
        pw_gait_plant: "NULL locks" => PW_NULL_POINTER, |f| gplant(f, |a| a.locks = null_mut());
        pw_gait_plant: "NULL rotations" => PW_NULL_POINTER, |f| gplant(f, |a| a.rotations = null_mut());
        pw_gait_plant: "NULL root" => PW_NULL_POINTER, |f| gplant(f, |a| a.root = null_mut());
        pw_gait_plant: "NaN phase" => PW_NON_FINITE, |f| gplant(f, |a| a.phase = f32::NAN);
        pw_gait_plant: "an infinite motion" => PW_NON_FINITE, |f| gplant(f, |a| a.moved.x = f32::INFINITY);
        pw_gait_plant: "a held lock NaN" => PW_NON_FINITE, |f| gplant(f, |a| { a.lock.held = 1; a.lock.lock[0].y = f32::NAN; });
        pw_gait_plant: "a NaN rotation" => PW_NON_FINITE, |f| gplant(f, |a| a.rot[13].x = f32::NAN);
        pw_gait_plant: "one weight" => PW_COUNT_MISMATCH, |f| gplant(f, |a| a.weight_count = 1);
        pw_gait_plant: "20 of 21 bones" => PW_COUNT_MISMATCH, |f| gplant(f, |a| a.count = 20);
        pw_gait_plant: "weights summing to 0" => PW_INVALID_WEIGHT, |f| gplant(f, |a| a.w = [0.0, 0.0]);
        pw_gait_plant: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| gplant(f, |a| a.rot[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 });
        pw_gait_job_run: "a held lock infinite" => PW_NON_FINITE, |f| {
            let mut l = GAIT_LOCKS;
            l.held = 2;
            l.lock[1].z = f32::INFINITY;
            let before = l;
            let (s, untouched) = probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| j.locks = &mut l)));
            (s, untouched && l == before)
        };
        pw_gait_job_run: "NULL job" => PW_NULL_POINTER, |_f| (pw_gait_job_run(null()), true);
        pw_gait_job_run: "NULL gait" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| j.gait = null())));
        pw_gait_job_run: "NULL context" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| j.context = null_mut())));
        pw_gait_job_run: "NULL out" => PW_NULL_POINTER, |f| (pw_gait_job_run(&gj(f, null_mut(), 21, |_| ())), true);
        pw_gait_job_run: "a style without weights" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| { j.style = f.layer; j.style_weight_count = 1; })));
        pw_gait_job_run: "NaN speed" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| j.speed = f32::NAN)));
        pw_gait_job_run: "two style weights for one pose" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| { j.style = f.layer; j.style_weights = [1.0f32, 1.0].as_ptr(); j.style_weight_count = 2; })));
        pw_gait_job_run: "20 of 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_gait_job_run(&gj(f, o, n, |_| ())));
        pw_gait_job_run: "a style of 3 bones" => PW_BONE_COUNT_MISMATCH, |f| {
            // a 3-bone walk of two keys a track, and a layer on it
            let keys = [pw_rotation_key { time: 0.0, rotation: ID }, pw_rotation_key { time: 1.0, rotation: ID }];
            let t = pw_track { rotation_keys: keys.as_ptr(), rotation_key_count: 2, position_keys: null(), position_key_count: 0 };
            let (mut walk3, mut live) = (null_mut(), null_mut());
            assert_eq!(pw_clip_new([t; 3].as_ptr(), 3, &mut walk3), PW_OK);
            assert_eq!(pw_live_walk_new(walk3, &mut live), PW_OK);
            let mut small_layer = null_mut();
            assert_eq!(pw_layer_new(live, [f.small as *const pw_clip].as_ptr(), 1, null(), &mut small_layer), PW_OK);
            pw_clip_free(walk3);
            let r = probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| { j.style = small_layer; j.style_weights = [1.0f32].as_ptr(); j.style_weight_count = 1; })));
            pw_layer_free(small_layer);
            pw_live_walk_free(live);
            r
        };
        pw_gait_job_run: "a stride direction of length 2" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| { j.speed = 20.0; j.ahead = pw_vec3 { x: 0.0, y: 0.0, z: 2.0 }; })));
        pw_gait_job_run: "a weight buffer of 1" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| j.weight_count = 1)));
        pw_gait_job_run: "an infinite style weight" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_gait_job_run(&gj(f, o, n, |j| { j.style = f.layer; j.style_weights = [f32::INFINITY].as_ptr(); j.style_weight_count = 1; })));
        pw_layer_free: "NULL is a no-op" => PW_OK, |_f| { pw_layer_free(null_mut()); (PW_OK, true) };
        pw_layer_counts: "NULL layer" => PW_NULL_POINTER, |_f| probe(U, |o| pw_layer_counts(null(), o, null_mut()));
        pw_layer_bytes: "NULL layer" => PW_NULL_POINTER, |_f| probe(U, |o| pw_layer_bytes(null(), o));
        pw_layer_bytes: "NULL out" => PW_NULL_POINTER, |f| (pw_layer_bytes(f.layer, null_mut()), true);
        pw_layer_prepare_batch: "NULL layer" => PW_NULL_POINTER, |_f| (pw_layer_prepare_batch(null()), true);
        pw_layer_evaluate_batch: "NULL layer" => PW_NULL_POINTER, |_f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(null(), [0.1f32, 0.2].as_ptr(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 0, o, n, 21));
        pw_layer_evaluate_batch: "NULL times" => PW_NULL_POINTER, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, null(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 0, o, n, 21));
        pw_layer_evaluate_batch: "NULL weights" => PW_NULL_POINTER, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, null(), 2, null(), 0, o, n, 21));
        pw_layer_evaluate_batch: "NULL bone weights with a count" => PW_NULL_POINTER, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 42, o, n, 21));
        pw_layer_evaluate_batch: "NULL out" => PW_NULL_POINTER, |f| (pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 0, null_mut(), 42, 21), true);
        pw_layer_evaluate_batch: "a NaN time" => PW_NON_FINITE, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, f32::NAN].as_ptr(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 0, o, n, 21));
        pw_layer_evaluate_batch: "an infinite weight" => PW_NON_FINITE, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, [1.0f32, f32::INFINITY].as_ptr(), 2, null(), 0, o, n, 21));
        pw_layer_evaluate_batch: "one weight for two characters" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, [1.0f32].as_ptr(), 1, null(), 0, o, n, 21));
        pw_layer_evaluate_batch: "a stride of 20" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 42, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 0, o, n, 20));
        pw_layer_evaluate_batch: "an output one short" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 41, |o, n| pw_layer_evaluate_batch(f.layer, [0.1f32, 0.2].as_ptr(), 2, [1.0f32, 0.5].as_ptr(), 2, null(), 0, o, n, 21));
        pw_layer_evaluate: "NULL layer" => PW_NULL_POINTER, |_f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(null(), 1.0, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate: "NULL weights" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(f.layer, 1.0, null(), 1, null(), 0, o, n));
        pw_layer_evaluate: "NULL out" => PW_NULL_POINTER, |f| (pw_layer_evaluate(f.layer, 1.0, [1.0].as_ptr(), 1, null(), 0, null_mut(), 21), true);
        pw_layer_evaluate: "NaN time" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(f.layer, f32::NAN, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate: "infinite weight" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(f.layer, 1.0, [f32::INFINITY].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate: "two weights, one pose" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(f.layer, 1.0, [1.0, 1.0].as_ptr(), 2, null(), 0, o, n));
        pw_layer_evaluate: "20 bone weights" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(f.layer, 1.0, [1.0].as_ptr(), 1, [1.0; 20].as_ptr(), 20, o, n));
        pw_layer_evaluate: "NULL bone weights, count 21" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate(f.layer, 1.0, [1.0].as_ptr(), 1, null(), 21, o, n));
        pw_layer_evaluate_phase: "NULL layer" => PW_NULL_POINTER, |_f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_phase(null(), 0.5, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate_phase: "NULL bone weights, count 21" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_phase(f.layer, 0.5, [1.0].as_ptr(), 1, null(), 21, o, n));
        pw_layer_evaluate_phase: "NaN phase" => PW_NON_FINITE, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_phase(f.layer, f32::NAN, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_evaluate_phase: "two weights, one pose" => PW_COUNT_MISMATCH, |f| probe_buf(Q, 21, |o, n| pw_layer_evaluate_phase(f.layer, 0.5, [1.0, 1.0].as_ptr(), 2, null(), 0, o, n));
        pw_layer_evaluate_phase: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_layer_evaluate_phase(f.layer, 0.5, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_layer_info: "NULL layer" => PW_NULL_POINTER, |_f| probe(777_777u32, |o| pw_layer_info(null(), o, null_mut(), null_mut()));
        pw_layer_evaluate: "20 for 21 bones" => PW_BUFFER_TOO_SMALL, |f| probe_buf(Q, 20, |o, n| pw_layer_evaluate(f.layer, 1.0, [1.0].as_ptr(), 1, null(), 0, o, n));
        pw_schedule_weight: "NULL schedule" => PW_NULL_POINTER, |_f| probe(F, |o| pw_schedule_weight(null(), 0, 1.0, o));
        pw_schedule_weight: "NULL out" => PW_NULL_POINTER, |_f| (pw_schedule_weight(&pw_warp_config_default().schedule, 0, 1.0, null_mut()), true);
        pw_schedule_weight: "ramp 2" => PW_INVALID_ARGUMENT, |_f| probe(F, |o| pw_schedule_weight(&pw_warp_config_default().schedule, 2, 1.0, o));
        pw_schedule_weight: "NaN time" => PW_NON_FINITE, |_f| probe(F, |o| pw_schedule_weight(&pw_warp_config_default().schedule, 1, f32::NAN, o));
        pw_schedule_weight: "out of order" => PW_INVALID_SCHEDULE, |_f| probe(F, |o| pw_schedule_weight(&pw_schedule { walk1: 3.0, blend1: 2.0, warp: 4.0, blend2: 5.0 }, 0, 1.0, o));

        // ---- feet
        pw_feet_new: "NULL skeleton" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_feet_new(null(), f.walk, null(), 0, null(), o));
        pw_feet_new: "NULL walk" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_feet_new(f.skel, null(), null(), 0, null(), o));
        pw_feet_new: "NULL out" => PW_NULL_POINTER, |f| (pw_feet_new(f.skel, f.walk, null(), 0, null(), null_mut()), true);
        pw_feet_new: "5 legs" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, [LEG; 5].as_ptr(), 5, null(), o));
        pw_feet_new: "no legs" => PW_UNKNOWN_NAME, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, [LEG].as_ptr(), 0, null(), o));
        pw_feet_new: "ankle past the skeleton" => PW_INDEX_OUT_OF_RANGE, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, [pw_leg { ankle: 99, ..LEG }].as_ptr(), 1, null(), o));
        pw_feet_new: "not a chain" => PW_INVALID_HIERARCHY, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, [pw_leg { knee: 15, ankle: 14, ..LEG }].as_ptr(), 1, null(), o));
        pw_feet_new: "3-bone walk" => PW_BONE_COUNT_MISMATCH, |f| probe(hs(), |o| pw_feet_new(f.skel, f.small, null(), 0, null(), o));
        pw_feet_new: "NaN ramp" => PW_NON_FINITE, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, null(), 0, &pw_feet_config { ramp: f32::NAN, ..pw_feet_config_default() }, o));
        pw_feet_new: "align_sole 2" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, null(), 0, &pw_feet_config { align_sole: 2, ..pw_feet_config_default() }, o));
        pw_feet_new: "tolerance 0" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, null(), 0, &pw_feet_config { height_tolerance: 0.0, ..pw_feet_config_default() }, o));
        pw_feet_new: "rate 5000" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_feet_new(f.skel, f.walk, null(), 0, &pw_feet_config { rate: 5000.0, ..pw_feet_config_default() }, o));
        pw_feet_free: "NULL is a no-op" => PW_OK, |_f| { pw_feet_free(null_mut()); (PW_OK, true) };
        pw_feet_legs: "NULL feet" => PW_NULL_POINTER, |_f| probe(U, |o| pw_feet_legs(null(), null_mut(), 0, o));
        pw_feet_legs: "NULL needed" => PW_NULL_POINTER, |f| (pw_feet_legs(f.feet, null_mut(), 0, null_mut()), true);
        pw_feet_legs: "1 for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe(U, |o| pw_feet_legs(f.feet, [LEG].as_mut_ptr(), 1, o));
        pw_feet_contacts: "NULL feet" => PW_NULL_POINTER, |_f| probe(U, |o| pw_feet_contacts(null(), 0, null_mut(), 0, o));
        pw_feet_contacts: "NULL needed" => PW_NULL_POINTER, |f| (pw_feet_contacts(f.feet, 0, null_mut(), 0, null_mut()), true);
        pw_feet_contacts: "leg 2" => PW_INDEX_OUT_OF_RANGE, |f| probe(U, |o| pw_feet_contacts(f.feet, 2, null_mut(), 0, o));
        pw_feet_contacts: "no room" => PW_BUFFER_TOO_SMALL, |f| probe(U, |o| pw_feet_contacts(f.feet, 0, [CONTACT].as_mut_ptr(), 0, o));
        pw_feet_root_velocity: "NULL feet" => PW_NULL_POINTER, |_f| probe(V, |o| pw_feet_root_velocity(null(), o));
        pw_feet_root_velocity: "NULL out" => PW_NULL_POINTER, |f| (pw_feet_root_velocity(f.feet, null_mut()), true);
        pw_feet_apply: "NULL context" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply(f.feet, null_mut(), 0.2, 1.0, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply(f.feet, f.one_leg_ctx, 0.2, 1.0, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_context_free: "NULL is a no-op" => PW_OK, |_f| { pw_feet_context_free(null_mut()); (PW_OK, true) };
        pw_feet_context_new: "NULL feet" => PW_NULL_POINTER, |_f| probe(hs(), |o| pw_feet_context_new(null(), o));
        pw_feet_context_new: "NULL out" => PW_NULL_POINTER, |f| (pw_feet_context_new(f.feet, null_mut()), true);
        pw_feet_apply: "NULL feet" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_feet_apply(null(), f.fctx, 0.2, 1.0, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply: "NULL rotations" => PW_NULL_POINTER, |f| probe(V, |r| pw_feet_apply(f.feet, f.fctx, 0.2, 1.0, null_mut(), 21, r, null_mut(), 0));
        pw_feet_apply: "NULL root" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply(f.feet, f.fctx, 0.2, 1.0, o, n, null_mut(), null_mut(), 0));
        pw_feet_apply: "NaN time" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_apply(f.feet, f.fctx, f32::NAN, 1.0, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply(f.feet, f.fctx, 0.2, 1.0, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let s = pw_feet_apply(f.feet, f.fctx, 0.2, 1.0, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before) };
        pw_feet_apply: "a root 1e6 away" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply(f.feet, f.fctx, 0.2, 1.0, o, n, &mut pw_vec3 { x: 1e6, y: 0.0, z: 0.0 }, null_mut(), 0));
        pw_feet_sync_markers: "NULL feet" => PW_NULL_POINTER, |_f| probe_buf(MARK, 8, |o, n| pw_feet_sync_markers(null(), o, n, &mut U.clone()));
        pw_feet_sync_markers: "room for 1 marker" => PW_BUFFER_TOO_SMALL, |f| probe_buf(MARK, 1, |o, n| pw_feet_sync_markers(f.feet, o, n, &mut U.clone()));
        pw_feet_root_motion: "NULL out" => PW_NULL_POINTER, |f| (pw_feet_root_motion(f.feet, 0.0, 1.0, null_mut()), true);
        pw_feet_root_motion: "NaN from" => PW_NON_FINITE, |f| probe(MOTION, |o| pw_feet_root_motion(f.feet, f32::NAN, 1.0, o));
        pw_feet_context_pelvis_drop: "NULL context" => PW_NULL_POINTER, |_f| probe(F, |o| pw_feet_context_pelvis_drop(null(), o));
        pw_feet_probe: "NULL feet" => PW_NULL_POINTER, |f| probe_buf(V, 2, |o, n| pw_feet_probe(null(), f.fctx, 0.2, [1.0].as_ptr(), 1, [ID; 21].as_ptr(), 21, &V, o, n));
        pw_feet_probe: "NULL out" => PW_NULL_POINTER, |f| (pw_feet_probe(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [ID; 21].as_ptr(), 21, &V, null_mut(), 2), true);
        pw_feet_probe: "NaN time" => PW_NON_FINITE, |f| probe_buf(V, 2, |o, n| pw_feet_probe(f.feet, f.fctx, f32::NAN, [1.0].as_ptr(), 1, [ID; 21].as_ptr(), 21, &V, o, n));
        pw_feet_probe: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(V, 2, |o, n| pw_feet_probe(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [ID; 21].as_ptr(), 20, &V, o, n));
        pw_feet_probe: "1 point for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(V, 1, |o, n| pw_feet_probe(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [ID; 21].as_ptr(), 21, &V, o, n));
        pw_feet_probe: "two weights for a one-pose layer's feet" => PW_COUNT_MISMATCH, |f| probe_buf(V, 2, |o, n| pw_feet_probe(f.layer_feet, f.fctx, 0.2, [1.0, 1.0].as_ptr(), 2, [ID; 21].as_ptr(), 21, &V, o, n));
        pw_feet_probe: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; probe_buf(V, 2, |o, n| pw_feet_probe(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, r.as_ptr(), 21, &V, o, n)) };
        pw_feet_probe: "a root 1e6 away" => PW_INVALID_WEIGHT, |f| probe_buf(V, 2, |o, n| pw_feet_probe(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [ID; 21].as_ptr(), 21, &pw_vec3 { x: 1e6, y: 0.0, z: 0.0 }, o, n));
        pw_feet_apply_ground: "NULL ground" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, null(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground: "NaN ground height" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [pw_ground { height: f32::NAN, normal: UP }; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
        pw_feet_apply_ground: "1 ground for 2 legs" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [FLAT; 1].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground: "5 grounds" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [FLAT; 5].as_ptr(), 5, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let s = pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before) };
        pw_feet_apply_ground: "a normal pointing down" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [pw_ground { height: 0.0, normal: pw_vec3 { x: 0.0, y: -1.0, z: 0.0 } }; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground: "a ground 1e30 up" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, [pw_ground { height: 1e30, normal: UP }; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "NULL lookup" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, None, null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "NULL locks" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.fctx, null_mut(), 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "NaN time" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut LOCKS.clone(), f32::NAN, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "a NaN ground looked up, the locks kept" => PW_NON_FINITE, |f| { let mut l = LOCKS; let mut r = [ID; 21]; let s = pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, Some(nan_ground), null_mut(), r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, l == LOCKS && r == [ID; 21]) };
        pw_feet_apply_held_ground_lookup: "a ground looked up facing down" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, Some(down_ground), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
        pw_feet_apply_held_ground_lookup: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground_lookup(f.feet, f.one_leg_ctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground_lookup: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let mut l = LOCKS; let s = pw_feet_apply_held_ground_lookup(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before && l == LOCKS) };
        pw_feet_apply_ground_lookup: "NULL lookup" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground_lookup(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, None, null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground_lookup: "NaN time" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground_lookup(f.feet, f.fctx, f32::NAN, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground_lookup: "a NaN ground looked up" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground_lookup(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, Some(nan_ground), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground_lookup: "a normal looked up pointing down" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground_lookup(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, Some(down_ground), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground_lookup: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply_ground_lookup(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground_lookup: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground_lookup(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
        pw_feet_apply_ground_lookup: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_ground_lookup(f.feet, f.one_leg_ctx, 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_ground_lookup: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let s = pw_feet_apply_ground_lookup(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, Some(keep_flat), null_mut(), r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before) };
        pw_feet_apply_weights: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let s = pw_feet_apply_weights(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before) };
        pw_feet_apply_weights: "a root 1e6 away" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_weights(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, o, n, &mut pw_vec3 { x: 1e6, y: 0.0, z: 0.0 }, null_mut(), 0));
        pw_feet_apply: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply(f.feet, f.fctx, 0.2, 1.0, o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
        pw_feet_new_for_layer: "NULL skeleton" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_feet_new_for_layer(null(), f.layer, null(), 0, null(), o));
        pw_feet_new_for_layer: "NULL layer" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, null(), null(), 0, null(), o));
        pw_feet_new_for_layer: "5 legs" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, [LEG; 5].as_ptr(), 5, null(), o));
        pw_feet_new_for_layer: "NULL out" => PW_NULL_POINTER, |f| (pw_feet_new_for_layer(f.skel, f.layer, null(), 0, null(), null_mut()), true);
        pw_feet_new_for_layer: "no legs" => PW_UNKNOWN_NAME, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, [LEG].as_ptr(), 0, null(), o));
        pw_feet_new_for_layer: "ankle past the skeleton" => PW_INDEX_OUT_OF_RANGE, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, [pw_leg { ankle: 99, ..LEG }].as_ptr(), 1, null(), o));
        pw_feet_new_for_layer: "not a chain" => PW_INVALID_HIERARCHY, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, [pw_leg { knee: 15, ankle: 14, ..LEG }].as_ptr(), 1, null(), o));
        pw_feet_new_for_layer: "3-bone skeleton" => PW_BONE_COUNT_MISMATCH, |f| {
            let names = [c("a"), c("b"), c("c")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr(), names[2].as_ptr()];
            let mut three = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z, Z, Z].as_ptr(), 3, &mut three), PW_OK);
            let legs = [pw_leg { hip: 0, knee: 1, ankle: 2, toe: -1 }];
            let r = probe(hs(), |o| pw_feet_new_for_layer(three, f.layer, legs.as_ptr(), 1, null(), o));
            pw_skeleton_free(three);
            r
        };
        pw_feet_new_for_layer: "NaN ramp" => PW_NON_FINITE, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, null(), 0, &pw_feet_config { ramp: f32::NAN, ..pw_feet_config_default() }, o));
        pw_feet_new_for_layer: "align_sole 7" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, null(), 0, &pw_feet_config { align_sole: 7, ..pw_feet_config_default() }, o));
        pw_feet_new_for_layer: "tolerance 0" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, null(), 0, &pw_feet_config { speed_tolerance: 0.0, ..pw_feet_config_default() }, o));
        pw_feet_new_for_layer: "rate 1e-30 (found by fuzzing)" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, null(), 0, &pw_feet_config { rate: 1e-30, ..pw_feet_config_default() }, o));
        pw_feet_new_for_layer: "rate 5000" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_feet_new_for_layer(f.skel, f.layer, null(), 0, &pw_feet_config { rate: 5000.0, ..pw_feet_config_default() }, o));
        pw_feet_new_for_layer_masked: "NULL layer" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, null(), null(), 0, null(), [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "NULL bone weights with a count" => PW_NULL_POINTER, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, null(), 0, null(), null(), 21, o));
        pw_feet_new_for_layer_masked: "20 bone weights for 1 pose x 21 bones" => PW_COUNT_MISMATCH, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, null(), 0, null(), [1.0; 20].as_ptr(), 20, o));
        pw_feet_new_for_layer_masked: "a NaN bone weight" => PW_NON_FINITE, |f| { let mut m = [1.0f32; 21]; m[3] = f32::NAN; probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, null(), 0, null(), m.as_ptr(), 21, o)) };
        pw_feet_new_for_layer_masked: "no legs" => PW_UNKNOWN_NAME, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, [LEG].as_ptr(), 0, null(), [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "5 legs" => PW_TOO_LARGE, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, [LEG; 5].as_ptr(), 5, null(), [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "ankle past the skeleton" => PW_INDEX_OUT_OF_RANGE, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, [pw_leg { ankle: 99, ..LEG }].as_ptr(), 1, null(), [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "not a chain" => PW_INVALID_HIERARCHY, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, [pw_leg { knee: 15, ankle: 14, ..LEG }].as_ptr(), 1, null(), [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "3-bone skeleton" => PW_BONE_COUNT_MISMATCH, |f| {
            let names = [c("a"), c("b"), c("c")];
            let ptrs = [names[0].as_ptr(), names[1].as_ptr(), names[2].as_ptr()];
            let mut three = null_mut();
            assert_eq!(pw_skeleton_new(ptrs.as_ptr(), [-1, 0, 1].as_ptr(), [Z, Z, Z].as_ptr(), 3, &mut three), PW_OK);
            let legs = [pw_leg { hip: 0, knee: 1, ankle: 2, toe: -1 }];
            let r = probe(hs(), |o| pw_feet_new_for_layer_masked(three, f.layer, legs.as_ptr(), 1, null(), [1.0; 21].as_ptr(), 21, o));
            pw_skeleton_free(three);
            r
        };
        pw_feet_new_for_layer_masked: "tolerance 0" => PW_INVALID_WEIGHT, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, null(), 0, &pw_feet_config { speed_tolerance: 0.0, ..pw_feet_config_default() }, [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "rate 5000" => PW_INVALID_SAMPLE_RATE, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, null(), 0, &pw_feet_config { rate: 5000.0, ..pw_feet_config_default() }, [1.0; 21].as_ptr(), 21, o));
        pw_feet_new_for_layer_masked: "align_sole 7" => PW_INVALID_ARGUMENT, |f| probe(hs(), |o| pw_feet_new_for_layer_masked(f.skel, f.layer, null(), 0, &pw_feet_config { align_sole: 7, ..pw_feet_config_default() }, [1.0; 21].as_ptr(), 21, o));
        pw_two_bone_ik_run: "NULL job" => PW_NULL_POINTER, |_f| probe(IK_OUT, |o| pw_two_bone_ik_run(null(), o));
        pw_two_bone_ik_run: "NULL out" => PW_NULL_POINTER, |_f| (pw_two_bone_ik_run(&IK, null_mut()), true);
        pw_two_bone_ik_run: "NaN target" => PW_NON_FINITE, |_f| probe(IK_OUT, |o| pw_two_bone_ik_run(&pw_two_bone_ik { target: pw_vec3 { x: f32::NAN, y: 0.0, z: 0.0 }, ..IK }, o));
        pw_two_bone_ik_run: "a bone of zero length" => PW_INVALID_HIERARCHY, |_f| probe(IK_OUT, |o| pw_two_bone_ik_run(&pw_two_bone_ik { mid: IK.start, ..IK }, o));
        pw_two_bone_ik_run: "a zero pole" => PW_ZERO_QUATERNION, |_f| probe(IK_OUT, |o| pw_two_bone_ik_run(&pw_two_bone_ik { pole: pw_vec3 { x: 0.0, y: 0.0, z: 0.0 }, ..IK }, o));
        pw_two_bone_ik_run: "soften 0" => PW_INVALID_WEIGHT, |_f| probe(IK_OUT, |o| pw_two_bone_ik_run(&pw_two_bone_ik { soften: 0.0, ..IK }, o));
        pw_two_bone_ik_run: "weight 2" => PW_INVALID_WEIGHT, |_f| probe(IK_OUT, |o| pw_two_bone_ik_run(&pw_two_bone_ik { weight: 2.0, ..IK }, o));
        pw_feet_apply_weights: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_weights(f.feet, f.one_leg_ctx, 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_weights: "two weights for a one-pose layer's feet" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_weights(f.layer_feet, f.fctx, 0.2, [1.0, 1.0].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_weights: "NULL feet" => PW_NULL_POINTER, |f| probe_buf(Q, 21, |o, n| pw_feet_apply_weights(null(), f.fctx, 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_weights: "NULL weights" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_weights(f.feet, f.fctx, 0.2, null(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_weights: "NaN weight" => PW_NON_FINITE, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_weights(f.feet, f.fctx, 0.2, [f32::NAN].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_weights: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply_weights(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_batch: "NULL feet" => PW_NULL_POINTER, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(null(), f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "NULL context" => PW_NULL_POINTER, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, null_mut(), 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "NULL times" => PW_NULL_POINTER, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, null(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "NULL rotations" => PW_NULL_POINTER, |f| (pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), null_mut(), 42, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0), true);
        pw_feet_apply_batch: "NULL roots" => PW_NULL_POINTER, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, null_mut(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "NaN weight of character 1" => PW_NON_FINITE, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, f32::NAN].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "3 weights for 2 characters" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0, 1.0].as_ptr(), 3, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "stride 20" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 20, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "41 rotations for 2 characters" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 41, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "3 states for 2 characters of 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), [STATE; 3].as_mut_ptr(), 3, null_mut(), null(), 0));
        pw_feet_apply_batch: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.one_leg_ctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "a zero thigh rotation of character 1" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 42]; r[21 + 13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let mut l = [LOCKS; 2]; let s = pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, l.as_mut_ptr(), r.as_mut_ptr(), 42, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0); (s, r == before && l == [LOCKS; 2]) };
        pw_feet_apply_batch: "a held lock's offset infinite" => PW_NON_FINITE, |f| { let mut l = [LOCKS; 2]; l[1].held = 1; l[1].offset[0].x = f32::INFINITY; let before = l; let mut r = [ID; 42]; let s = pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, l.as_mut_ptr(), r.as_mut_ptr(), 42, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0); (s, l == before && r == [ID; 42]) };
        pw_feet_apply_batch: "a root 1e6 away" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, pw_vec3 { x: 1e6, y: 0.0, z: 0.0 }].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 0));
        pw_feet_apply_batch: "NULL ground with a count" => PW_NULL_POINTER, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), null(), 4));
        pw_feet_apply_batch: "3 grounds for 2 characters of 2 legs" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), [FLAT; 3].as_ptr(), 3));
        pw_feet_apply_batch: "a NaN ground under character 1" => PW_NON_FINITE, |f| probe_buf(ID, 42, |o, n| pw_feet_apply_batch(f.feet, f.fctx, 2, [0.2f32, 0.4].as_ptr(), [1.0f32, 1.0].as_ptr(), 2, null_mut(), o, n, 21, [V, V].as_mut_ptr(), null_mut(), 0, null_mut(), [FLAT, FLAT, FLAT, pw_ground { height: f32::NAN, ..FLAT }].as_ptr(), 4));
        pw_feet_apply_held_ground: "NULL locks" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground(f.feet, f.fctx, null_mut(), 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground: "NULL feet" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground(null(), f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground: "NaN ground height" => PW_NON_FINITE, |f| { let mut l = LOCKS; let mut r = [ID; 21]; let s = pw_feet_apply_held_ground(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, [pw_ground { height: f32::NAN, normal: UP }; 2].as_ptr(), 2, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, l == LOCKS && r == [ID; 21]) };
        pw_feet_apply_held_ground: "three grounds for two legs" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, [FLAT; 3].as_ptr(), 3, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground: "a held lock's offset infinite" => PW_NON_FINITE, |f| { let mut l = LOCKS; l.held = 1; l.offset[0].x = f32::INFINITY; let before = l; let mut r = [ID; 21]; let s = pw_feet_apply_held_ground(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, l == before && r == [ID; 21]) };
        pw_feet_apply_held_ground: "a normal pointing down" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, [pw_ground { height: 0.0, normal: pw_vec3 { x: 0.0, y: -1.0, z: 0.0 } }; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply_held_ground(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held_ground: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held_ground(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
        pw_feet_apply_held_ground: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let mut l = LOCKS; let s = pw_feet_apply_held_ground(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, [FLAT; 2].as_ptr(), 2, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before && l == LOCKS) };
        pw_feet_apply_held: "NULL locks" => PW_NULL_POINTER, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held(f.feet, f.fctx, null_mut(), 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held: "a held lock's offset infinite" => PW_NON_FINITE, |f| { let mut l = LOCKS; l.held = 1; l.offset[0].x = f32::INFINITY; let before = l; let mut r = [ID; 21]; let s = pw_feet_apply_held(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, l == before && r == [ID; 21]) };
        pw_feet_apply_held: "a handed-back lock's turn zero" => PW_NON_FINITE, |f| { let mut l = LOCKS; l.held = 1; l.contact[0] = 1 << 31; l.turns[0][1] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = l; let mut r = [ID; 21]; let s = pw_feet_apply_held(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, l == before && r == [ID; 21]) };
        pw_feet_apply_held: "NaN weight" => PW_NON_FINITE, |f| { let mut l = LOCKS; let mut r = [ID; 21]; let s = pw_feet_apply_held(f.feet, f.fctx, &mut l, 0.2, [f32::NAN].as_ptr(), 1, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, l == LOCKS && r == [ID; 21]) };
        pw_feet_apply_held: "20 rotations" => PW_BONE_COUNT_MISMATCH, |f| probe_buf(ID, 20, |o, n| pw_feet_apply_held(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
        pw_feet_apply_held: "a one-legged feet's context" => PW_COUNT_MISMATCH, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held(f.feet, f.one_leg_ctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), null_mut(), 0));
        pw_feet_apply_held: "a zero thigh rotation" => PW_ZERO_QUATERNION, |f| { let mut r = [ID; 21]; r[13] = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 }; let before = r; let mut l = LOCKS; let s = pw_feet_apply_held(f.feet, f.fctx, &mut l, 0.2, [1.0].as_ptr(), 1, r.as_mut_ptr(), 21, &mut V.clone(), null_mut(), 0); (s, r == before && l == LOCKS) };
        pw_feet_apply_held: "a root 1e6 away" => PW_INVALID_WEIGHT, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_held(f.feet, f.fctx, &mut LOCKS.clone(), 0.2, [1.0].as_ptr(), 1, o, n, &mut pw_vec3 { x: 1e6, y: 0.0, z: 0.0 }, null_mut(), 0));
        pw_feet_apply_weights: "1 state for 2 legs" => PW_BUFFER_TOO_SMALL, |f| probe_buf(ID, 21, |o, n| pw_feet_apply_weights(f.feet, f.fctx, 0.2, [1.0].as_ptr(), 1, o, n, &mut V.clone(), [STATE].as_mut_ptr(), 1));
    }
}

/// A loader's two handle out-parameters, pre-filled with sentinels: the
/// status, and whether both are untouched.
fn pair(f: impl FnOnce(*mut *mut pw_skeleton, *mut *mut pw_clip) -> pw_status) -> (pw_status, bool) {
    let (mut sk, mut cl): (*mut pw_skeleton, *mut pw_clip) = (hs(), hs());
    let s = f(&mut sk, &mut cl);
    (s, sk == hs() && cl == hs())
}

/// A save to `name` in the scratch folder that must fail and leave no file.
fn no_file(f: &Fx, name: &str, save: impl FnOnce(*const c_char) -> pw_status) -> (pw_status, bool) {
    let p = scratch(f, name);
    let s = save(p.as_ptr());
    (s, !f.dir.join(name).exists())
}

/// `path` in the fixture's scratch folder, NUL-terminated.
fn scratch(f: &Fx, name: &str) -> Vec<c_char> {
    c(f.dir.join(name).to_str().unwrap())
}

/// A one-bone clip from the given rotation and position keys.
fn one_track(rk: &[pw_rotation_key], pk: &[pw_position_key]) -> (pw_status, bool) {
    let t = pw_track {
        rotation_keys: rk.as_ptr(),
        rotation_key_count: rk.len(),
        position_keys: pk.as_ptr(),
        position_key_count: pk.len(),
    };
    probe(hs(), |o| pw_clip_new(&t, 1, o))
}

fn rk(time: f32, rotation: pw_quat) -> pw_rotation_key {
    pw_rotation_key { time, rotation }
}

/// A skeleton from names, parents and offsets (all `count` long).
fn skeleton_probe(names: &[&str], parents: &[i32], offsets: &[pw_vec3]) -> (pw_status, bool) {
    let owned: Vec<Vec<c_char>> = names.iter().map(|n| c(n)).collect();
    let ptrs: Vec<*const c_char> = owned.iter().map(|n| n.as_ptr()).collect();
    probe(hs(), |o| pw_skeleton_new(ptrs.as_ptr(), parents.as_ptr(), offsets.as_ptr(), names.len(), o))
}

/// A `.glb` of the built-in skeleton with one animation ("hero"), written
/// once into the fixture's folder through the C ABI: the user's file rows
/// of `pw_gltf_save_layer_into` write into.
fn hero(f: &Fx) -> Vec<c_char> {
    let p = f.dir.join("hero.glb");
    if !p.exists() {
        let w = pw_sample_window { start: 0.0, end: 1.0, rate: 30.0 };
        assert_eq!(
            pw_gltf_save_layer(scratch(f, "hero.glb").as_ptr(), f.skel, f.layer, [0.0].as_ptr(), 1, null(), &w),
            pw_status::PW_OK
        );
    }
    scratch(f, "hero.glb")
}

fn glb() -> Vec<c_char> {
    c(data::model("glTF2/simple_skin/simple_skin.gltf").to_str().unwrap())
}

const Z: pw_vec3 = pw_vec3 { x: 0.0, y: 0.0, z: 0.0 };
const W: pw_sample_window = pw_sample_window { start: 2.0, end: 6.0, rate: 15.0 };
const BAD_UTF8: [c_char; 2] = [0xff_u8 as c_char, 0];

/// A warp built with the default configuration changed by `edit`.
fn cfg_probe(f: &Fx, edit: fn(&mut pw_warp_config)) -> (pw_status, bool) {
    let mut cfg = pw_warp_config_default();
    edit(&mut cfg);
    probe(hs(), |o| pw_warping_new(f.walk, f.pose, &cfg, 0, o))
}

/// Functions not yet in the table (to be empty; the test checks each listed
/// one has no row, so the list stays true).
const PENDING: &[&str] = &[];

/// Functions that cannot fail: a row each shows their one behaviour instead.
const INFALLIBLE: &[&str] = &[
    "pw_version",
    "pw_status_name",
    "pw_last_error",
    "pw_warp_config_default",
    "pw_sample_window_default",
    "pw_timewarp_params_default",
    "pw_layer_config_default",
    "pw_feet_config_default",
];

/// Each function of the header with the statuses its doc's "Errors:" names.
fn header_errors() -> BTreeMap<String, BTreeSet<String>> {
    let h = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../include/posewarp.h")).unwrap();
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
