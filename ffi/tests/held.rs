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
    let clip = |name: &str| {
        let mut p = null_mut();
        assert_eq!(pw_clip_builtin(c(name).as_ptr(), &mut p), pw_status::PW_OK);
        p
    };
    let (cwalk, cpose) = (clip("walk"), clip("crouch"));
    let (mut cskel, mut live, mut clayer, mut cfeet, mut cctx) =
        (null_mut(), null_mut(), null_mut(), null_mut(), null_mut());
    assert_eq!(pw_skeleton_builtin(&mut cskel), pw_status::PW_OK);
    assert_eq!(pw_live_walk_new(cwalk, &mut live), pw_status::PW_OK);
    assert_eq!(pw_layer_new(live, [cpose as *const pw_clip].as_ptr(), 1, null(), &mut clayer), pw_status::PW_OK);
    assert_eq!(pw_feet_new_for_layer(cskel, clayer, null(), 0, null(), &mut cfeet), pw_status::PW_OK);
    assert_eq!(pw_feet_context_new(cfeet, &mut cctx), pw_status::PW_OK);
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
    pw_feet_context_free(cctx);
    pw_feet_free(cfeet);
    pw_layer_free(clayer);
    pw_live_walk_free(live);
    pw_skeleton_free(cskel);
    pw_clip_free(cpose);
    pw_clip_free(cwalk);
}
