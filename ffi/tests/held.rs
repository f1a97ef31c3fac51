//! The held feet pass through the C ABI is the library's, frame after frame:
//! what a lock did to a leg as its foot lifted is kept in `pw_foot_locks`
//! and handed back over the swing exactly as the Rust pass hands it back.

use std::ffi::c_char;
use std::ptr::{null, null_mut};

use glam::{Quat, Vec3};
use posewarp::feet::{Feet, FeetConfig, FootLocks, HANDING_BACK, Leg};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::{Schedule, builtin, schedule::Ramp};
use posewarp_ffi::clip::*;
use posewarp_ffi::feet::*;
use posewarp_ffi::layer::*;
use posewarp_ffi::skeleton::*;
use posewarp_ffi::*;

fn c(s: &str) -> Vec<c_char> {
    s.bytes().map(|b| b as c_char).chain(std::iter::once(0)).collect()
}

/// The built-in walk's feet for a layer of the crouch through the C ABI, with
/// a context; freed when dropped.
struct CFeet {
    walk: *mut pw_clip,
    pose: *mut pw_clip,
    skeleton: *mut pw_skeleton,
    live: *mut pw_live_walk,
    layer: *mut pw_layer,
    feet: *mut pw_feet,
    ctx: *mut pw_feet_context,
}

impl CFeet {
    fn walk_under_crouch() -> CFeet {
        let clip = |name: &str| {
            let mut p = null_mut();
            assert_eq!(pw_clip_builtin(c(name).as_ptr(), &mut p), pw_status::PW_OK);
            p
        };
        let (walk, pose) = (clip("walk"), clip("crouch"));
        let (mut skeleton, mut live, mut layer, mut feet, mut ctx) =
            (null_mut(), null_mut(), null_mut(), null_mut(), null_mut());
        assert_eq!(pw_skeleton_builtin(&mut skeleton), pw_status::PW_OK);
        assert_eq!(pw_live_walk_new(walk, &mut live), pw_status::PW_OK);
        assert_eq!(pw_layer_new(live, [pose as *const pw_clip].as_ptr(), 1, null(), &mut layer), pw_status::PW_OK);
        assert_eq!(pw_feet_new_for_layer(skeleton, layer, null(), 0, null(), &mut feet), pw_status::PW_OK);
        assert_eq!(pw_feet_context_new(feet, &mut ctx), pw_status::PW_OK);
        CFeet { walk, pose, skeleton, live, layer, feet, ctx }
    }
}

impl Drop for CFeet {
    fn drop(&mut self) {
        pw_feet_context_free(self.ctx);
        pw_feet_free(self.feet);
        pw_layer_free(self.layer);
        pw_live_walk_free(self.live);
        pw_skeleton_free(self.skeleton);
        pw_clip_free(self.pose);
        pw_clip_free(self.walk);
    }
}

#[test]
fn the_held_pass_through_the_c_abi_hands_a_lock_back_as_the_library_does() {
    let (walk, skel, crouch) = (builtin::walk(), builtin::skeleton(), builtin::clip("crouch").unwrap());
    let n = skel.bone_count();
    // the library's
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::default()).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let mut ctx = feet.context().unwrap();
    // the C ABI's, from the same inputs
    let c_feet = CFeet::walk_under_crouch();
    let (cfeet, cctx) = (c_feet.feet, c_feet.ctx);
    let mut locks = FootLocks::default();
    // SAFETY: a zeroed pw_foot_locks is a valid one (nothing held).
    let mut clocks: pw_foot_locks = unsafe { std::mem::zeroed() };
    let span = 4.0 * walk.duration();
    let schedule = Schedule { walk1: 0.1 * span, blend1: 0.35 * span, warp: 0.55 * span, blend2: 0.8 * span };
    let (mut handed_back, mut frames) = (0, 0);
    for k in 0..(span * 60.0) as usize {
        let t = k as f32 / 60.0;
        // full weight, then a smooth ramp down and up again
        let w = if t < 0.5 * span { 1.0 } else { schedule.weight_by(Ramp::Smooth, t).max(0.3) };
        let mut rot = vec![Quat::IDENTITY; n];
        layer.evaluate(t, &[w], None, &mut rot).unwrap();
        let root0 = walk.position(0, t).unwrap().unwrap();
        let mut crot: Vec<pw_quat> = rot.iter().map(|q| pw_quat::from(*q)).collect();
        let (mut root, mut croot) = (root0, pw_vec3::from(root0));
        feet.apply_held_in(&mut ctx, &mut locks, t, &[w], &mut rot, &mut root).unwrap();
        let status = pw_feet_apply_held(
            cfeet,
            cctx,
            &mut clocks,
            t,
            [w].as_ptr(),
            1,
            crot.as_mut_ptr(),
            n,
            &mut croot,
            null_mut(),
            0,
        );
        assert_eq!(status, pw_status::PW_OK);
        let back: Vec<Quat> = crot.iter().map(|q| Quat::from(*q)).collect();
        assert_eq!(back, rot, "t = {t}: the C ABI's held pass is not the library's");
        assert_eq!(Vec3::from(croot), root, "t = {t}");
        for l in 0..legs.len() {
            let turned = clocks.turns[l].iter().any(|q| Quat::from(*q).angle_between(Quat::IDENTITY) > 1e-3);
            handed_back += usize::from(clocks.held & (1 << l) != 0 && clocks.contact[l] & HANDING_BACK != 0 && turned);
        }
        frames += 1;
    }
    // (the case hands locks back: the turns cross the boundary)
    assert!(handed_back > 10, "{handed_back} leg-frames of {frames} handed a lock back with turns");
}

#[test]
fn the_c_abis_feet_batch_is_each_characters_held_call_bit_for_bit() {
    let c_feet = CFeet::walk_under_crouch();
    let (clayer, cfeet, cctx) = (c_feet.layer, c_feet.feet, c_feet.ctx);
    let (n, chars, stride, legs) = (21usize, 12usize, 23usize, 2usize);
    // SAFETY: a zeroed pw_foot_locks is a valid one (nothing held).
    let zero: pw_foot_locks = unsafe { std::mem::zeroed() };
    let (mut batch_locks, mut one_locks) = (vec![zero; chars], vec![zero; chars]);
    let rest = builtin::skeleton().offsets()[0];
    let mut held = 0usize;
    for k in 0..120 {
        let times: Vec<f32> = (0..chars).map(|c| 0.37 * c as f32 + k as f32 / 60.0 * (0.8 + 0.05 * c as f32)).collect();
        let weights: Vec<f32> =
            (0..chars).map(|c| if (k + 7 * c) % 50 < 10 { 0.0 } else { 0.25 + 0.07 * c as f32 }).collect();
        let mut rotations = vec![pw_quat::from(Quat::from_xyzw(7.0, 7.0, 7.0, 7.0)); (chars - 1) * stride + n];
        for c in 0..chars {
            let row = &mut rotations[c * stride..c * stride + n];
            let s = pw_layer_evaluate(clayer, times[c], &weights[c], 1, null(), 0, row.as_mut_ptr(), n);
            assert_eq!(s, pw_status::PW_OK);
        }
        let input = rotations.clone();
        let mut roots = vec![pw_vec3::from(rest); chars];
        let mut states = vec![pw_leg_state { active: true, unreachable: true }; chars * legs];
        let mut drops = vec![f32::NAN; chars];
        let status = pw_feet_apply_batch(
            cfeet,
            cctx,
            chars,
            times.as_ptr(),
            weights.as_ptr(),
            chars,
            batch_locks.as_mut_ptr(),
            rotations.as_mut_ptr(),
            rotations.len(),
            stride,
            roots.as_mut_ptr(),
            states.as_mut_ptr(),
            states.len(),
            drops.as_mut_ptr(),
            null(),
            0,
        );
        assert_eq!(status, pw_status::PW_OK);
        for c in 0..chars {
            let mut one = input[c * stride..c * stride + n].to_vec();
            let mut root = pw_vec3::from(rest);
            let mut st = [pw_leg_state { active: true, unreachable: true }; 2];
            let s = pw_feet_apply_held(
                cfeet,
                cctx,
                &mut one_locks[c],
                times[c],
                &weights[c],
                1,
                one.as_mut_ptr(),
                n,
                &mut root,
                st.as_mut_ptr(),
                2,
            );
            assert_eq!(s, pw_status::PW_OK);
            let mut drop = f32::NAN;
            assert_eq!(pw_feet_context_pelvis_drop(cctx, &mut drop), pw_status::PW_OK);
            let bits = |q: &pw_quat| [q.x, q.y, q.z, q.w].map(f32::to_bits);
            let same = rotations[c * stride..c * stride + n].iter().zip(&one).all(|(a, b)| bits(a) == bits(b));
            assert!(same, "frame {k}, character {c}: the batch's rotations are not the single call's");
            assert_eq!(Vec3::from(roots[c]), Vec3::from(root), "frame {k}, character {c}");
            assert_eq!(&states[c * legs..(c + 1) * legs], &st, "frame {k}, character {c}");
            assert_eq!(drops[c].to_bits(), drop.to_bits(), "frame {k}, character {c}");
            assert_eq!(batch_locks[c], one_locks[c], "frame {k}, character {c}: locks");
            held += batch_locks[c].held.count_ones() as usize;
        }
    }
    assert!(held > 500, "{held} leg-frames held a lock");
}

#[test]
fn the_held_pass_on_the_engines_ground_through_the_c_abi_is_the_librarys() {
    let (walk, skel, crouch) = (builtin::walk(), builtin::skeleton(), builtin::clip("crouch").unwrap());
    let n = skel.bone_count();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::default()).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let mut ctx = feet.context().unwrap();
    let c_feet = CFeet::walk_under_crouch();
    let (cfeet, cctx) = (c_feet.feet, c_feet.ctx);
    let mut locks = FootLocks::default();
    // SAFETY: a zeroed pw_foot_locks is a valid one (nothing held).
    let mut clocks: pw_foot_locks = unsafe { std::mem::zeroed() };
    let mut held = 0;
    for k in 0..240 {
        let t = k as f32 / 60.0;
        let w = 0.6 + 0.4 * (t * 1.7).sin();
        // a step up under the feet for a while, a slope after
        let g: Vec<posewarp::feet::Ground> = (0..legs.len())
            .map(|l| posewarp::feet::Ground {
                height: if t > 1.0 { 0.05 + 0.01 * l as f32 } else { 0.0 },
                normal: if t > 2.5 { Vec3::new(0.1, 1.0, 0.0) } else { Vec3::Y },
            })
            .collect();
        let cg: Vec<pw_ground> =
            g.iter().map(|g| pw_ground { height: g.height, normal: pw_vec3::from(g.normal) }).collect();
        let mut rot = vec![Quat::IDENTITY; n];
        layer.evaluate(t, &[w], None, &mut rot).unwrap();
        let root0 = walk.position(0, t).unwrap().unwrap();
        let mut crot: Vec<pw_quat> = rot.iter().map(|q| pw_quat::from(*q)).collect();
        let (mut root, mut croot) = (root0, pw_vec3::from(root0));
        feet.apply_options_in(&mut ctx, t, &[w], Some(&g), Some(&mut locks), &mut rot, &mut root).unwrap();
        let status = pw_feet_apply_held_ground(
            cfeet,
            cctx,
            &mut clocks,
            t,
            [w].as_ptr(),
            1,
            cg.as_ptr(),
            cg.len(),
            crot.as_mut_ptr(),
            n,
            &mut croot,
            null_mut(),
            0,
        );
        assert_eq!(status, pw_status::PW_OK);
        let back: Vec<Quat> = crot.iter().map(|q| Quat::from(*q)).collect();
        assert_eq!(back, rot, "t = {t}: the C ABI's held pass on the ground is not the library's");
        assert_eq!(Vec3::from(croot), root, "t = {t}");
        held += clocks.held.count_ones();
    }
    assert!(held > 100, "{held} leg-frames held a lock");
}

/// A ground lookup for the test below: 4 cm up under every foot.
unsafe extern "C" fn four_cm_up(_: *mut std::ffi::c_void, _: *const pw_vec3, n: usize, out: *mut pw_ground) {
    for i in 0..n {
        // SAFETY: the pass hands `n` grounds to fill (pw_ground_lookup's contract).
        unsafe { *out.add(i) = pw_ground { height: 0.04, normal: pw_vec3 { x: 0.0, y: 1.0, z: 0.0 } } };
    }
}

#[test]
fn the_held_pass_with_the_ground_looked_up_is_the_held_pass_on_that_ground() {
    let c_feet = CFeet::walk_under_crouch();
    let (clayer, cfeet, cctx) = (c_feet.layer, c_feet.feet, c_feet.ctx);
    // SAFETY: a zeroed pw_foot_locks is a valid one (nothing held).
    let (mut a, mut b): (pw_foot_locks, pw_foot_locks) = unsafe { (std::mem::zeroed(), std::mem::zeroed()) };
    let up = [pw_ground { height: 0.04, normal: pw_vec3 { x: 0.0, y: 1.0, z: 0.0 } }; 2];
    let n = 21;
    let mut held = 0;
    for k in 0..180 {
        let t = k as f32 / 60.0;
        let w = 0.5 + 0.5 * (t * 2.1).sin();
        let mut rot = vec![pw_quat::from(Quat::IDENTITY); n];
        assert_eq!(pw_layer_evaluate(clayer, t, &w, 1, null(), 0, rot.as_mut_ptr(), n), pw_status::PW_OK);
        let mut looked = rot.clone();
        let mut root_g = pw_vec3::from(builtin::walk().position(0, t).unwrap().unwrap());
        let mut root_l = root_g;
        let s = pw_feet_apply_held_ground(
            cfeet,
            cctx,
            &mut a,
            t,
            &w,
            1,
            up.as_ptr(),
            2,
            rot.as_mut_ptr(),
            n,
            &mut root_g,
            null_mut(),
            0,
        );
        assert_eq!(s, pw_status::PW_OK);
        let s = pw_feet_apply_held_ground_lookup(
            cfeet,
            cctx,
            &mut b,
            t,
            &w,
            1,
            Some(four_cm_up),
            null_mut(),
            looked.as_mut_ptr(),
            n,
            &mut root_l,
            null_mut(),
            0,
        );
        assert_eq!(s, pw_status::PW_OK);
        assert_eq!(looked, rot, "t = {t}");
        assert_eq!(Vec3::from(root_l), Vec3::from(root_g), "t = {t}");
        assert_eq!(a, b, "t = {t}: locks");
        held += a.held.count_ones();
    }
    assert!(held > 100, "{held} leg-frames held a lock");
}
