//! Feet on the ground (issue 13): contacts from the walk, the pelvis drop and
//! two-bone IK after the warp, measured before and after on the built-in walk
//! under its five poses. The table this prints is in docs/FEET.md.

use glam::{Quat, Vec3};
use posewarp::feet::{Feet, FeetConfig, Leg, LegState};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::skeleton::ModelTransform;
use posewarp::{Error, builtin};

#[derive(Debug, Default, Clone, Copy)]
struct Measure {
    skate_max: f32,
    /// Over whole contacts, ramps included (reported, not held).
    skate_with_ramps: f32,
    skate_mean: f32,
    penetration: f32,
    float: f32,
    knee_pop_deg: f32,
    /// The knee's bend a frame beyond the input's own change that frame
    /// (issue #25's measure).
    knee_added_deg: f32,
    outside_legs: f32,
}

fn knee_angle(m: &[ModelTransform], leg: &Leg) -> f32 {
    let (h, k, a) = (m[leg.hip].position, m[leg.knee].position, m[leg.ankle].position);
    (k - h).angle_between(a - k)
}

/// Runs a 1-pose full-weight layer over `cycles` walk cycles at 60 fps, with
/// and without the feet pass, and measures each.
fn measure(pose: &str, cycles: usize, footing: bool) -> (Measure, Measure, Feet) {
    let walk = builtin::walk();
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    assert_eq!(legs.len(), 2, "the built-in legs are found by name");
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip(pose).unwrap()], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    // after the pass: with the layer's footing (the warped walk's own footsteps)
    let feet = if footing { feet.with_footing(&layer).unwrap() } else { feet };
    let n = skel.bone_count();
    let frames = (walk.duration() * 60.0 * cycles as f32) as usize;
    let mut out = [Measure::default(); 2];
    for (pass, m) in out.iter_mut().enumerate() {
        let mut rot = vec![Quat::IDENTITY; n];
        let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut states = vec![LegState::default(); legs.len()];
        let mut anchor: Vec<Option<Vec3>> = vec![None; legs.len()];
        let mut whole: Vec<Option<Vec3>> = vec![None; legs.len()];
        let (mut drift_sum, mut drift_n) = (0.0f32, 0usize);
        let mut prev_knee: Vec<Option<(f32, f32)>> = vec![None; legs.len()];
        let mut input = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        for f in 0..frames {
            let t = f as f32 / 60.0;
            layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
            let before = rot.clone();
            let mut root = walk.position(0, t).unwrap().unwrap();
            if pass == 1 {
                feet.apply(t, 1.0, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
                // the solved legs are products of unit quaternions, not renormalised
                for q in &rot {
                    assert!((q.length() - 1.0).abs() < 1e-5, "a rotation of length {} after the pass", q.length());
                }
            }
            for b in (0..n).filter(|b| !legs.iter().any(|l| [l.hip, l.knee, l.ankle].contains(b))) {
                if before[b] != rot[b] {
                    m.outside_legs = m.outside_legs.max((before[b].inverse() * rot[b]).xyz().length() * 2.0);
                }
            }
            skel.compose_by(|b| before[b], walk.position(0, t).unwrap(), &mut input).unwrap();
            skel.compose_by(|b| rot[b], Some(root), &mut scratch).unwrap();
            let own = crate::common::walk_ankles(&skel, &walk, t, &legs);
            for (l, leg) in legs.iter().enumerate() {
                let (c, target) = feet.target_weighted(l, t, &[1.0]);
                let ankle = scratch[leg.ankle].position;
                // (from the walk's own ankle: a planted foot rolls, its ankle moving with the heel)
                let world = ankle - own[l];
                if c > 0.0 {
                    let a = *whole[l].get_or_insert(world);
                    m.skate_with_ramps = m.skate_with_ramps.max(((world - a) * Vec3::new(1.0, 0.0, 1.0)).length());
                } else {
                    whole[l] = None;
                }
                if c >= 1.0 {
                    let a = *anchor[l].get_or_insert(world);
                    let drift = ((world - a) * Vec3::new(1.0, 0.0, 1.0)).length();
                    m.skate_max = m.skate_max.max(drift);
                    drift_sum += drift;
                    drift_n += 1;
                    m.penetration = m.penetration.max(target.y - ankle.y);
                    m.float = m.float.max(ankle.y - target.y);
                } else {
                    anchor[l] = None;
                }
                let (ka, ki) = (knee_angle(&scratch, leg), knee_angle(&input, leg));
                if let Some((p, pi)) = prev_knee[l] {
                    m.knee_pop_deg = m.knee_pop_deg.max((ka - p).abs().to_degrees());
                    m.knee_added_deg = m.knee_added_deg.max(((ka - p).abs() - (ki - pi).abs()).to_degrees());
                }
                prev_knee[l] = Some((ka, ki));
            }
        }
        m.skate_mean = drift_sum / drift_n.max(1) as f32;
    }
    (out[0], out[1], feet)
}

#[test]
fn the_pass_plants_the_feet_of_every_warped_walk() {
    let mut table = String::from(
        "| pose | skate max (cm) | with ramps | skate mean | penetration | float | knee pop (deg/frame) | knee added (deg/frame) | outside the legs |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut knee_added = 0.0f32;
    for pose in builtin::POSE_NAMES {
        let (b, _, _) = measure(pose, 3, false);
        let (_, a, _) = measure(pose, 3, true);
        for (when, m) in [("before", b), ("after", a)] {
            table += &format!(
                "| {pose} {when} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {:.1} | {:.1e} |\n",
                100.0 * m.skate_max,
                100.0 * m.skate_with_ramps,
                100.0 * m.skate_mean,
                100.0 * m.penetration.max(0.0),
                100.0 * m.float.max(0.0),
                m.knee_pop_deg,
                m.knee_added_deg,
                m.outside_legs
            );
        }
        assert_eq!(a.outside_legs, 0.0, "{pose}: the pass changed bones outside the legs");
        assert!(a.skate_max <= 0.005, "{pose}: skate {} m after the pass", a.skate_max);
        assert!(a.penetration <= 0.001, "{pose}: penetration {} m", a.penetration);
        assert!(a.float <= 0.005, "{pose}: float {} m", a.float);
        // the whole contact, the hand-over included (issue #25's drift bound,
        // 2 cm: the lock is handed back over the swing)
        assert!(a.skate_with_ramps <= 0.02, "{pose}: a planted foot drifts {} m over its contact", a.skate_with_ramps);
        knee_added = knee_added.max(a.knee_added_deg);
    }
    eprintln!("{table}");
    // issue #25's knee bound (the pass adds at most 5 degrees a frame to the
    // knee's own change) is not met on every pose here: reported, as in
    // docs/FEET.md (the stoop's nearly straight legs, coming down to the
    // walk's height before landing, 5.1)
    eprintln!("knee bend added: at most {knee_added:.1} degrees a frame (issue #25: 5, not met on every pose)");
}

#[test]
fn contacts_and_root_speed_of_the_built_in_walk() {
    let (_, _, feet) = measure("stoop", 1, false);
    for l in 0..2 {
        let c = feet.contacts(l);
        assert!(!c.is_empty(), "leg {l} has contacts");
        let total: f32 = c.iter().map(|c| (c.end - c.start).rem_euclid(feet.cycle())).sum();
        assert!(
            total > 0.25 * feet.cycle() && total < 0.75 * feet.cycle(),
            "leg {l}: planted {total} s of {}",
            feet.cycle()
        );
    }
    let v = feet.root_velocity();
    assert!(v.z > 0.5 && v.z < 2.5 && v.x.abs() < 0.2, "root speed {v}");
}

#[test]
fn no_weight_no_change_and_bad_input_is_refused() {
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let n = skel.bone_count();
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(0.3, &mut rot).unwrap();
    let (orig, mut root) = (rot.clone(), walk.position(0, 0.3).unwrap().unwrap());
    let root0 = root;
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); 2];
    feet.apply(0.3, 0.0, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
    assert_eq!(rot, orig);
    assert_eq!(root, root0);
    // bad legs
    let bad = Leg { hip: 13, knee: 15, ankle: 14, toe: None };
    assert!(matches!(Feet::new(&skel, &walk, &[bad], FeetConfig::default()), Err(Error::InvalidHierarchy { .. })));
    let out = Leg { hip: 13, knee: 14, ankle: 99, toe: None };
    assert!(matches!(Feet::new(&skel, &walk, &[out], FeetConfig::default()), Err(Error::IndexOutOfRange { .. })));
    assert!(Feet::new(&skel, &walk, &[], FeetConfig::default()).is_err());
    // more legs than the pass takes: an error, not the first four
    let five = [legs[0], legs[1], legs[0], legs[1], legs[0]];
    assert!(matches!(Feet::new(&skel, &walk, &five, FeetConfig::default()), Err(Error::TooLarge { .. })));
    for cfg in [
        FeetConfig { height_tolerance: 0.0, ..Default::default() },
        FeetConfig { ramp: f32::NAN, ..Default::default() },
    ] {
        assert!(Feet::new(&skel, &walk, &legs, cfg).is_err());
    }
    // a walk with no contacts: the feet never slow down
    let tight = FeetConfig { speed_tolerance: 1e-6, height_tolerance: 1e-6, ..Default::default() };
    assert!(Feet::new(&skel, &walk, &legs, tight).is_err());
    // NaN time or rotations
    assert!(feet.apply(f32::NAN, 1.0, &mut rot, &mut root, &mut scratch, &mut states).is_err());
    let mut nan = rot.clone();
    nan[3] = Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0);
    assert!(feet.apply(0.3, 1.0, &mut nan, &mut root, &mut scratch, &mut states).is_err());
    assert!(feet.apply(0.3, 1.0, &mut rot[..20], &mut root, &mut scratch, &mut states).is_err());
}

#[test]
fn align_sole_turns_planted_feet_to_the_walks_footing() {
    // a crouch bends the ankles; with align_sole the planted foot takes the
    // walk's own orientation in the character's frame (sole on the ground),
    // without it the warped one; the ankle's position is the same either way
    let walk = builtin::walk();
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let keep = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let sole = Feet::new(&skel, &walk, &legs, FeetConfig { align_sole: true, ..Default::default() }).unwrap();
    let n = skel.bone_count();
    let mt = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    let (mut checked, mut warped_apart) = (0, 0.0f32);
    for f in 0..66 {
        let t = f as f32 / 60.0;
        for (l, leg) in legs.iter().enumerate() {
            let (c, _) = sole.target(l, t);
            if c < 1.0 {
                continue;
            }
            let mut walk_rot = vec![Quat::IDENTITY; n];
            walk.rotations(t, &mut walk_rot).unwrap();
            let root = walk.position(0, t).unwrap();
            let mut walk_m = vec![mt; n];
            skel.compose_by(|b| walk_rot[b], root, &mut walk_m).unwrap();
            let mut out = Vec::new();
            for feet in [&keep, &sole] {
                let mut rot = vec![Quat::IDENTITY; n];
                layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
                let mut r = walk.position(0, t).unwrap().unwrap();
                let mut scratch = vec![mt; n];
                let mut states = vec![LegState::default(); legs.len()];
                feet.apply(t, 1.0, &mut rot, &mut r, &mut scratch, &mut states).unwrap();
                let mut m = vec![mt; n];
                skel.compose_by(|b| rot[b], Some(r), &mut m).unwrap();
                out.push(m);
            }
            // (the angle between two rotations without acos, which loses
            // about 1e-3 rad in f32 near equal ones)
            let apart = |a: Quat, b: Quat| {
                let b = if a.dot(b) < 0.0 { -b } else { b };
                2.0 * (a - b).length().atan2((a + b).length())
            };
            let walk_foot = walk_m[leg.ankle].rotation;
            assert!(
                apart(out[1][leg.ankle].rotation, walk_foot) < 2e-3,
                "t {t} leg {l}: the aligned foot is {} rad from the walk's",
                apart(out[1][leg.ankle].rotation, walk_foot)
            );
            warped_apart = warped_apart.max(apart(out[0][leg.ankle].rotation, walk_foot));
            assert!((out[0][leg.ankle].position - out[1][leg.ankle].position).length() < 1e-4);
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} planted frames");
    assert!(warped_apart > 0.05, "the crouch does not turn the feet ({warped_apart} rad): the test shows nothing");
}

#[test]
fn composing_a_subset_equals_the_whole_on_those_bones() {
    let skel = builtin::skeleton();
    let walk = builtin::walk();
    let n = skel.bone_count();
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(0.4, &mut rot).unwrap();
    let root = Some(Vec3::new(0.1, 0.9, -0.2));
    let mt = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    let mut whole = vec![mt; n];
    skel.compose_by(|b| rot[b], root, &mut whole).unwrap();
    let legs = Leg::find(&skel);
    let bones = skel.and_ancestors(&[legs[0].ankle, legs[1].knee]);
    assert!(bones.windows(2).all(|w| w[0] < w[1]) && bones.contains(&0) && bones.len() < n);
    let sentinel = ModelTransform { rotation: Quat::from_xyzw(9.0, 9.0, 9.0, 9.0), position: Vec3::splat(9.0) };
    let mut part = vec![sentinel; n];
    skel.compose_subset_by(&bones, |b| rot[b], root, &mut part).unwrap();
    for b in 0..n {
        if bones.contains(&b) {
            assert_eq!(part[b], whole[b], "bone {b}");
        } else {
            assert_eq!(part[b], sentinel, "bone {b} is not in the subset and was written");
        }
    }
    assert!(skel.compose_subset_by(&bones, |b| rot[b], root, &mut part[..5]).is_err());
}

#[test]
fn times_outside_the_cycle_read_the_same_contacts() {
    // the pass wraps time into the cycle without a division: any cycle
    // count, before or after the clip, reads the contact it falls in
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap();
    let cycle = feet.cycle();
    let mut compared = 0;
    for f in 0..66 {
        let t = f as f32 / 60.0;
        for l in 0..2 {
            let (c, at) = feet.target(l, t);
            for k in [-3.0f32, 1.0, 7.0, 100.0] {
                let (c2, at2) = feet.target(l, t + k * cycle);
                // away from a contact's first and last sample (where the
                // rounding of t + k * cycle may fall either side)
                if (c - c2).abs() > 0.05 || (c == 0.0) != (c2 == 0.0) {
                    continue;
                }
                assert!(c == 0.0 || (at - at2).length() < 1e-3, "leg {l} at {t} + {k} cycles: {at} vs {at2}");
                compared += 1;
            }
        }
    }
    assert!(compared > 400, "{compared} comparisons");
    // far past 2^23 cycles: still a weight in [0, 1], no panic
    for t in [1.0e9f32, -1.0e9, f32::MAX] {
        let (c, at) = feet.target(0, t);
        assert!((0.0..=1.0).contains(&c) && at.is_finite(), "t {t}: {c} {at}");
    }
}

#[test]
fn composing_takes_unit_rotations_as_they_are_and_normalises_the_rest() {
    // the compose skips the square root for rotations within 1e-5 of unit
    // length (all the library makes) and normalises any other: the model
    // transforms are the same either way
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    let n = skel.bone_count();
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(0.7, &mut rot).unwrap();
    let mt = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    let (mut unit, mut scaled) = (vec![mt; n], vec![mt; n]);
    skel.compose_by(|b| rot[b], None, &mut unit).unwrap();
    let scale = |b: usize| [3.0f32, 0.5, 1.0 + 4e-6, 1.0 - 4e-6, 1.2][b % 5];
    skel.compose_by(|b| rot[b] * scale(b), None, &mut scaled).unwrap();
    // and `compose` (per-bone translations) treats its rotations the same
    // way: a root rotation three times too long no longer scales the body
    let given: Vec<Quat> = (0..n).map(|b| rot[b] * scale(b)).collect();
    let mut composed = vec![mt; n];
    skel.compose(&given, &[], &mut composed).unwrap();
    for (what, out) in [("compose_by", &scaled), ("compose", &composed)] {
        for b in 0..n {
            assert!((unit[b].position - out[b].position).length() < 1e-5, "{what}: bone {b} position");
            assert!(unit[b].rotation.dot(out[b].rotation.normalize()).abs() > 1.0 - 1e-6, "{what}: bone {b} rotation");
            assert!(
                (out[b].rotation.length() - 1.0).abs() < 1e-5,
                "{what}: bone {b}: length {}",
                out[b].rotation.length()
            );
        }
    }
}

#[test]
fn a_rotation_too_short_for_its_square_composes_and_the_feet_pass_takes_it() {
    // (found by the feet_batch fuzz target: a root rotation whose largest
    // component is 1.2e-29 has a squared length that underflows to 0; the
    // compose took it as a non-zero rotation, as it is, but normalised it by
    // glam's 1 / length: NaN model transforms, and the feet pass on the
    // engine's ground at weight 0 then panicked in a clamp)
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    let n = skel.bone_count();
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(0.7, &mut rot).unwrap();
    let tiny = Quat::from_xyzw(0.0, 3.489_749e-39, 7.346_84e-40, 1.175_737e-29);
    let mt = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    let (mut want, mut got) = (vec![mt; n], vec![mt; n]);
    skel.compose_by(|b| rot[b], None, &mut want).unwrap();
    // (the same direction: the root's rotation is that one, near the identity)
    let mut tiny_rot = rot.clone();
    tiny_rot[0] = tiny;
    skel.compose_by(|b| tiny_rot[b], None, &mut got).unwrap();
    let unit_root = posewarp::math::normalized(tiny).unwrap();
    rot[0] = unit_root;
    skel.compose_by(|b| rot[b], None, &mut want).unwrap();
    for b in 0..n {
        assert!(got[b].rotation.is_finite() && got[b].position.is_finite(), "bone {b}: {:?}", got[b]);
        assert!((got[b].position - want[b].position).length() < 1e-5, "bone {b}");
    }
    // the feet pass on the engine's ground at weight 0 (it runs there) with it
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let mut ctx = feet.context().unwrap();
    let mut root = walk.position(0, 0.7).unwrap().unwrap();
    let ground = [posewarp::feet::Ground::FLAT; 2];
    feet.apply_options_in(&mut ctx, 0.7, &[0.0], Some(&ground), None, &mut tiny_rot, &mut root).unwrap();
    assert!(tiny_rot.iter().skip(1).all(|q| q.is_finite() && (q.length() - 1.0).abs() < 1e-4), "{tiny_rot:?}");
    assert!(root.is_finite());
}

#[test]
fn a_context_runs_the_pass_in_place_and_refuses_other_feet() {
    let skel = builtin::skeleton();
    let walk = builtin::walk();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap();
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::thesis()).unwrap();
    let n = skel.bone_count();
    let mut local = vec![Quat::IDENTITY; n];
    layer.evaluate(0.2, &[1.0], None, &mut local).unwrap();
    let root0 = walk.position(0, 0.2).unwrap().unwrap();
    // the context's pass equals the caller-buffer pass, bit for bit
    let (mut want, mut want_root) = (local.clone(), root0);
    let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); feet.legs().len()];
    feet.apply_weights(0.2, &[1.0], &mut want, &mut want_root, &mut model, &mut states).unwrap();
    let mut ctx = feet.context().unwrap();
    let (mut got, mut got_root) = (local.clone(), root0);
    feet.apply_in(&mut ctx, 0.2, &[1.0], &mut got, &mut got_root).unwrap();
    assert_eq!(got, want);
    assert_eq!(got_root, want_root);
    assert_eq!(ctx.states(), &states[..]);
    assert!(ctx.states().iter().any(|s| s.active), "the crouch at 0.2 s plants a foot");
    // a context for one leg does not fit feet of two; nothing is written
    let one = Feet::new(&skel, &walk, &[feet.legs()[0]], FeetConfig::default()).unwrap();
    let mut one_ctx = one.context().unwrap();
    let (mut r, mut root) = (local.clone(), root0);
    let e = feet.apply_in(&mut one_ctx, 0.2, &[1.0], &mut r, &mut root).unwrap_err();
    assert!(matches!(e, Error::CountMismatch { .. }), "{e}");
    assert_eq!((r, root), (local, root0));
}

#[test]
fn feet_for_a_layer_take_one_weight_per_pose() {
    // (#23, 8) feet with a 2-pose layer's footing refused 1 or 3 weights only in the layer
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let poses = [builtin::clip("crouch").unwrap(), builtin::clip("sad").unwrap()];
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&poses[0], &poses[1]], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let mut ctx = feet.context().unwrap();
    let mut rot = vec![Quat::IDENTITY; skel.bone_count()];
    layer.evaluate(0.2, &[1.0, 0.5], None, &mut rot).unwrap();
    let mut root = walk.position(0, 0.2).unwrap().unwrap();
    for weights in [&[1.0][..], &[1.0, 0.5, 0.5][..]] {
        let e = feet.apply_in(&mut ctx, 0.2, weights, &mut rot, &mut root).unwrap_err();
        assert!(matches!(e, Error::CountMismatch { expected: 2, .. }), "{} weights: {e}", weights.len());
    }
    feet.apply_in(&mut ctx, 0.2, &[1.0, 0.5], &mut rot, &mut root).unwrap();
}

#[test]
fn a_ramp_longer_than_the_cycle_builds_a_layers_footing() {
    // found by the layer_feet fuzz target: the pelvis drop's cyclic low pass
    // indexed before its ring (an overflow) when the ramp outlasted the cycle
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::thesis()).unwrap();
    for ramp in [2.0, 1e6, f32::MAX] {
        let cfg = FeetConfig { ramp, ..FeetConfig::default() };
        let feet = Feet::new(&skel, &walk, &Leg::find(&skel), cfg).and_then(|f| f.with_footing(&layer));
        if let Ok(feet) = feet {
            let mut ctx = feet.context().unwrap();
            let mut rot = vec![Quat::IDENTITY; skel.bone_count()];
            layer.evaluate(0.3, &[1.0], None, &mut rot).unwrap();
            let mut root = walk.position(0, 0.3).unwrap().unwrap();
            feet.apply_in(&mut ctx, 0.3, &[1.0], &mut rot, &mut root).unwrap();
            assert!(
                root.is_finite() && rot.iter().all(|q| q.is_finite() && (q.length() - 1.0).abs() < 1e-4),
                "ramp {ramp}"
            );
        }
    }
}

#[test]
fn a_feet_rate_below_1_hz_is_refused() {
    // found by the layer_feet fuzz target: at 1e-30 Hz the cycle became 1e30 s
    // and a layer's footing never finished lengthening its ramps
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    for rate in [1e-30, 0.5, 1001.0] {
        let cfg = FeetConfig { rate, ..FeetConfig::default() };
        let e = Feet::new(&skel, &walk, &Leg::find(&skel), cfg).unwrap_err();
        assert!(matches!(e, Error::InvalidSampleRate { .. }), "rate {rate}: {e}");
    }
    assert!(Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig { rate: 1.0, ..FeetConfig::default() }).is_ok());
}

#[test]
fn the_pass_returns_unit_rotations_far_from_the_walk() {
    // found by the layer_feet fuzz target: weights (8, 8, -3.2) drop the pelvis
    // far, and the IK's arcs came out a per cent off unit
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let names = ["stoop", "crouch", "arms_raised", "sad", "enthusiastic"];
    let clips: Vec<_> = names.iter().map(|n| builtin::clip(n).unwrap()).collect();
    let mut worst = 0.0f32;
    for a in 0..names.len() {
        for b in 0..names.len() {
            let poses = [&clips[a], &clips[b], &clips[(a + b) % names.len()]];
            let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &poses, LayerConfig::thesis()).unwrap();
            let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default())
                .unwrap()
                .with_footing(&layer)
                .unwrap();
            let mut ctx = feet.context().unwrap();
            let weights = [8.0, 8.0, -3.2235293];
            for t in [0.1, 0.37, 0.8, 867908740.0] {
                let mut rot = vec![Quat::IDENTITY; skel.bone_count()];
                if layer.evaluate(t, &weights, None, &mut rot).is_err() {
                    continue;
                }
                let mut root = walk.position(0, t).unwrap().unwrap();
                feet.apply_in(&mut ctx, t, &weights, &mut rot, &mut root).unwrap();
                for q in &rot {
                    worst = worst.max((q.length() - 1.0).abs());
                }
            }
        }
    }
    assert!(worst < 1e-5, "an output is {worst} off unit length");
}

#[test]
fn legs_are_found_under_every_naming_convention_and_asf_thighs_are_the_femurs() {
    // (#24 corpus, #25 any rig) the built-in skeleton's leg bones renamed to
    // each convention: the same bones are found. CMU ASF's lhipjoint runs from
    // the pelvis to the hip, so the thigh is lfemur (it was taken one bone up).
    let skel = builtin::skeleton();
    let base = Leg::find(&skel);
    assert_eq!(base.len(), 2);
    let conventions: [([&str; 3], [&str; 3]); 7] = [
        (["lfemur", "ltibia", "lfoot"], ["rfemur", "rtibia", "rfoot"]),
        (
            ["mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot"],
            ["mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot"],
        ),
        (["LeftUpperLeg", "LeftLowerLeg", "LeftFoot"], ["RightUpperLeg", "RightLowerLeg", "RightFoot"]),
        (["DEF-thigh.L", "DEF-shin.L", "DEF-foot.L"], ["DEF-thigh.R", "DEF-shin.R", "DEF-foot.R"]),
        (["thigh.L", "shin.L", "foot.L"], ["thigh.R", "shin.R", "foot.R"]),
        (["LeftHip", "LeftKnee", "LeftAnkle"], ["RightHip", "RightKnee", "RightAnkle"]),
        (["thigh_l", "calf_l", "foot_l"], ["thigh_r", "calf_r", "foot_r"]),
    ];
    for (left, right) in conventions {
        let mut names = skel.names().to_vec();
        for (leg, marks) in base.iter().zip([left, right]) {
            for (b, m) in [leg.hip, leg.knee, leg.ankle].into_iter().zip(marks) {
                names[b] = m.to_string();
            }
            if let Some(t) = leg.toe {
                names[t] = format!("unnamed_toe_{t}");
            }
        }
        let renamed = posewarp::Skeleton::new(names.clone(), skel.parents().to_vec(), skel.offsets().to_vec()).unwrap();
        let found = Leg::find(&renamed);
        let chains: Vec<_> = found.iter().map(|l| (l.hip, l.knee, l.ankle)).collect();
        let want: Vec<_> = base.iter().map(|l| (l.hip, l.knee, l.ankle)).collect();
        assert_eq!(chains, want, "{left:?}: {names:?}");
    }
    // (#25, 7) a rig of no known convention: the error lists the names tried
    let names: Vec<String> = (0..skel.bone_count()).map(|b| format!("bone{b}")).collect();
    let anon = posewarp::Skeleton::new(names, skel.parents().to_vec(), skel.offsets().to_vec()).unwrap();
    let walk = builtin::walk();
    let e = Feet::new(&anon, &walk, &Leg::find(&anon), FeetConfig::default()).unwrap_err().to_string();
    for tried in
        ["thigh_l/calf_l/foot_l", "leftupleg/leftleg/leftfoot", "lfemur/ltibia/lfoot", "def-thigh.l", "lefthip"]
    {
        assert!(e.contains(tried), "the error does not say it tried {tried}: {e}");
    }
}

/// Planted skate and height error (cm) of the pass over three cycles of the
/// built-in walk at 60 fps, the layer at `weights` (masked by `mask`), the
/// feet built with the same mask; and the largest pelvis drop (cm).
fn planted_at(poses: &[&str], weights: &[f32], mask: Option<&[f32]>, masked_footing: bool) -> (f32, f32, f32) {
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let clips: Vec<_> = poses.iter().map(|p| builtin::clip(p).unwrap()).collect();
    let refs: Vec<_> = clips.iter().collect();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &refs, LayerConfig::thesis()).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let feet = if masked_footing { feet.with_footing_masked(&layer, mask) } else { feet.with_footing(&layer) };
    let feet = feet.unwrap();
    let n = skel.bone_count();
    let (mut rot, mut scratch) =
        (vec![Quat::IDENTITY; n], vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n]);
    let mut states = vec![LegState::default(); legs.len()];
    let mut anchor: Vec<Option<Vec3>> = vec![None; legs.len()];
    let (mut skate, mut height, mut drop) = (0.0f32, 0.0f32, 0.0f32);
    for f in 0..(walk.duration() * 180.0) as usize {
        let t = f as f32 / 60.0;
        layer.evaluate(t, weights, mask, &mut rot).unwrap();
        let walk_root = walk.position(0, t).unwrap().unwrap();
        let mut root = walk_root;
        feet.apply_weights(t, weights, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
        drop = drop.max(walk_root.y - root.y);
        skel.compose_by(|b| rot[b], Some(root), &mut scratch).unwrap();
        let own = crate::common::walk_ankles(&skel, &walk, t, &legs);
        for (l, leg) in legs.iter().enumerate() {
            let (c, target) = feet.target(l, t);
            let ankle = scratch[leg.ankle].position;
            if c >= 1.0 {
                // (from the walk's own ankle: a planted foot rolls)
                let world = ankle - own[l];
                let a = *anchor[l].get_or_insert(world);
                skate = skate.max(((world - a) * Vec3::new(1.0, 0.0, 1.0)).length());
                height = height.max((ankle.y - target.y).abs());
            } else {
                anchor[l] = None;
            }
        }
    }
    (skate * 100.0, height * 100.0, drop * 100.0)
}

#[test]
fn planted_feet_stay_planted_at_partial_weights() {
    // (#25, 4) the pass blended the solved leg with the warped one by contact
    // weight x layer weight: at 0.5 a planted foot slid 3.4-13.8 cm and sank
    // 1-5 cm. It plants fully at any weight above 0.
    for (poses, weights) in [
        (&["crouch"][..], &[0.5f32][..]),
        (&["crouch"][..], &[0.25][..]),
        (&["stoop"][..], &[0.5][..]),
        (&["crouch", "sad"][..], &[0.6, 0.4][..]),
    ] {
        let (skate, height, _) = planted_at(poses, weights, None, false);
        assert!(skate <= 0.5, "{poses:?} at {weights:?}: planted feet slide {skate} cm");
        assert!(height <= 0.5, "{poses:?} at {weights:?}: planted feet {height} cm off the walk's height");
    }
}

#[test]
fn the_footing_sees_the_engines_mask() {
    // (#25, 5) with an upper-body mask the legs are the walk's own, yet the
    // footing (computed unmasked) dropped the pelvis: it is built from the
    // masked poses now
    let skel = builtin::skeleton();
    let upper: Vec<f32> = skel
        .names()
        .iter()
        .map(|n| if ["thigh", "calf", "foot", "toe"].iter().any(|k| n.contains(k)) { 0.0 } else { 1.0 })
        .collect();
    assert!(upper.contains(&0.0) && upper.contains(&1.0), "a mask of legs: {:?}", skel.names());
    let (s0, h0, unmasked) = planted_at(&["crouch"], &[1.0], Some(&upper), false);
    let (skate, height, masked) = planted_at(&["crouch"], &[1.0], Some(&upper), true);
    println!(
        "upper-body mask: unmasked footing skate {s0:.2} height {h0:.2} drop {unmasked:.2}; masked skate {skate:.2} height {height:.2} drop {masked:.2} (cm)"
    );
    assert!(unmasked > 30.0, "the unmasked footing drops the pelvis {unmasked} cm under the mask");
    // (the hips are the pose's under this mask: their tilt moves the legs a little)
    assert!(masked < 5.0, "the masked footing drops the pelvis {masked} cm with the legs the walk's own");
    assert!(skate <= 0.5 && height <= 0.5, "masked: skate {skate} cm, height {height} cm");
    // with the hips left to the walk too, the body under the legs is the
    // walk's: the drop is the one the pass gives the walk itself (every bone
    // masked; its stance legs straighter than the pass's 98.5 % reach)
    let mut no_hips = upper.clone();
    no_hips[0] = 0.0;
    let (_, _, legs_own) = planted_at(&["crouch"], &[1.0], Some(&no_hips), true);
    let (_, _, walk_own) = planted_at(&["crouch"], &[1.0], Some(&vec![0.0; upper.len()]), true);
    assert!(
        (legs_own - walk_own).abs() < 0.1,
        "legs and hips the walk's own: drop {legs_own} cm, the walk's {walk_own}"
    );
    // a mask of another size is refused
    let (walk, layer) = (builtin::walk(), {
        let c = builtin::clip("crouch").unwrap();
        Layer::new(LiveWalk::new(&builtin::walk()).unwrap(), &[&c], LayerConfig::thesis()).unwrap()
    });
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap();
    let e = feet.with_footing_masked(&layer, Some(&upper[1..])).unwrap_err();
    assert!(matches!(e, Error::CountMismatch { .. }), "{e}");
}

/// The largest step (cm) a knee makes off its hip-ankle line (along the
/// hip-to-hip axis) between two
/// frames at `rate` over three cycles of `walk` (a built-in clip), beyond the
/// step the layer's own knee makes, with the pass on the layer's footing.
fn knee_side_step(walk: &posewarp::Clip, pose: &str, config: LayerConfig, rate: f32) -> f32 {
    let skel = builtin::skeleton();
    let clip = builtin::clip(pose).unwrap();
    let layer = Layer::new(LiveWalk::new(walk).unwrap(), &[&clip], config).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let n = skel.bone_count();
    let (mut rot, mut scratch) =
        (vec![Quat::IDENTITY; n], vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n]);
    let mut states = vec![LegState::default(); legs.len()];
    let (mut joints_in, mut joints_out) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
    // along the hip-to-hip axis (as the quality corpus measures it): a knee
    // coming forward as its leg folds is not a sideways step
    let side = |j: &[Vec3], leg: &Leg| {
        let (h, k, a) = (j[leg.hip], j[leg.knee], j[leg.ankle]);
        let line = (a - h).normalize();
        let across = (j[legs[1].hip] - j[legs[0].hip]).normalize();
        across * ((k - h) - line * (k - h).dot(line)).dot(across)
    };
    let mut last: Option<Vec<(Vec3, Vec3)>> = None;
    let mut worst = 0.0f32;
    for f in 0..(walk.duration() * 3.0 * rate) as usize {
        let t = f as f32 / rate;
        layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
        let root0 = walk.position(0, t).unwrap();
        skel.joint_positions_from(&rot, root0, &mut scratch, &mut joints_in).unwrap();
        let mut root = root0.unwrap();
        feet.apply(t, 1.0, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
        skel.joint_positions_from(&rot, Some(root), &mut scratch, &mut joints_out).unwrap();
        let now: Vec<(Vec3, Vec3)> = legs.iter().map(|leg| (side(&joints_in, leg), side(&joints_out, leg))).collect();
        if let Some(prev) = &last {
            for (p, q) in prev.iter().zip(&now) {
                worst = worst.max((q.1 - p.1).length() - (q.0 - p.0).length());
            }
        }
        last = Some(now);
    }
    worst * 100.0
}

#[test]
fn knees_do_not_flip_sideways() {
    // (#25, 2) where the warped leg was nearly straight the knee's offset and
    // the walk's pole term cancelled in the IK and the bend flipped: the left
    // knee jumped about 14 cm sideways within 7 ms once a cycle under these
    // poses. Measured at 240 Hz on the knee's position, under both windows.
    // On the run the plan lifted the swinging foot of a leg the crouch had
    // folded already while it was far above the floor (the plan rises ahead
    // of the need), until the knee flipped: 17 cm in a 60th of a second.
    for (name, walk) in [("walk", builtin::walk()), ("run", builtin::run())] {
        for pose in ["stoop", "sad", "arms_raised", "enthusiastic", "crouch"] {
            for config in [LayerConfig::thesis(), LayerConfig::default()] {
                for rate in [60.0, 240.0] {
                    let step = knee_side_step(&walk, pose, config, rate);
                    assert!(
                        step <= 1.0,
                        "{name} under {pose} ({:?}): a knee steps {step:.2} cm sideways in 1/{rate} s",
                        config.window
                    );
                }
            }
        }
    }
}

#[test]
fn rotations_of_any_length_give_one_answer_and_bad_inputs_are_refused() {
    // (#25, 9) scaled rotations changed the answer (x2: 1.9 degrees, x1e-18:
    // 14.8, x1e20: the thigh came back (0, 0, 0, 0)); a zero quaternion gave
    // Ok and a NaN root; a root 1e6 away gave non-unit rotations and Ok
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let mut ctx = feet.context().unwrap();
    let n = skel.bone_count();
    for t in [0.1f32, 0.3, 0.6, 0.9] {
        let mut unit = vec![Quat::IDENTITY; n];
        layer.evaluate(t, &[1.0], None, &mut unit).unwrap();
        let root0 = walk.position(0, t).unwrap().unwrap();
        let (mut expected, mut root_expected) = (unit.clone(), root0);
        feet.apply_in(&mut ctx, t, &[1.0], &mut expected, &mut root_expected).unwrap();
        for scale in [2.0f32, 1e-18, 1e20, 0.5] {
            let mut scaled: Vec<Quat> = unit.iter().map(|q| *q * scale).collect();
            let mut root = root0;
            feet.apply_in(&mut ctx, t, &[1.0], &mut scaled, &mut root).unwrap();
            assert!((root - root_expected).length() < 1e-6, "x{scale} at {t}: root {root} against {root_expected}");
            // the joints where the unit input puts them (a nearly straight
            // leg's bend is ill-conditioned: rounding of the normalised input
            // turns it by up to 1e-3 rad, and moves no joint)
            let joints = |r: &[Quat], root: Vec3| {
                let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
                let mut j = vec![Vec3::ZERO; n];
                skel.joint_positions_from(r, Some(root), &mut scratch, &mut j).unwrap();
                j
            };
            for (b, (p, e)) in joints(&scaled, root).iter().zip(joints(&expected, root_expected)).enumerate() {
                assert!((*p - e).length() < 1e-5, "x{scale} at {t}: joint {b} {} m off", (*p - e).length());
            }
            // the legs the pass solved are unit; the rest are the caller's as given
            let active: Vec<bool> = ctx.states().iter().map(|s| s.active).collect();
            assert!(active.iter().any(|&a| a), "no leg planted at {t}");
            for (leg, _) in Leg::find(&skel).into_iter().zip(active).filter(|(_, a)| *a) {
                for b in [leg.hip, leg.knee, leg.ankle] {
                    let (q, e) = (scaled[b], expected[b]);
                    assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-5, "x{scale}: bone {b} {q}");
                    // (3e-3: a lifted, nearly straight calf's twist about its
                    // own axis is as ill-conditioned; it moves no joint)
                    assert!(q.angle_between(e) < 3e-3, "x{scale} at {t}: bone {b} {} rad off", q.angle_between(e));
                }
            }
        }
        // a zero rotation where the pass reads is refused, nothing written
        let mut zero = unit.clone();
        zero[0] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0); // the pelvis: it carries every planted leg
        let before = zero.clone();
        let mut root = root0;
        let e = feet.apply_in(&mut ctx, t, &[1.0], &mut zero, &mut root).unwrap_err();
        assert!(matches!(e, Error::ZeroRotation { .. }), "{e}");
        assert_eq!((zero, root), (before, root0), "written on an error");
        // a root far from the walk's (another frame) is refused
        let mut far = root0 + Vec3::new(1e6, 0.0, 0.0);
        let e = feet.apply_in(&mut ctx, t, &[1.0], &mut unit.clone(), &mut far).unwrap_err();
        assert!(matches!(e, Error::InvalidWeight { .. }), "{e}");
    }
}

#[test]
fn every_foot_stays_above_the_floor_and_an_unreachable_lock_does_not_sink_the_pelvis() {
    // (#25, 1) the pelvis drop lowered swinging legs through the floor (a
    // walk's frame as the pose: 8.9 cm below, the crouch on the run 34 cm),
    // and where a planted leg could not reach its lock the extra drop took
    // the hip down to the ankle's height. Poses drawn from the clips
    // themselves (a seeded generator) and the built-in ones, at partial,
    // full and extrapolated weights and a ramp, every 60th of a second.
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32
    };
    let mut worst = (0.0f32, String::new());
    for (name, walk) in [("walk", builtin::walk()), ("run", builtin::run())] {
        let feet0 = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
        let mut poses: Vec<(String, posewarp::Clip)> =
            ["stoop", "crouch", "sad"].iter().map(|p| (p.to_string(), builtin::clip(p).unwrap())).collect();
        for _ in 0..4 {
            let at = next() * walk.duration();
            poses.push((format!("frame at {at:.3}"), walk.pose_at(at).unwrap()));
        }
        // the lowest every ankle and toe goes in the walk
        let mut floor = vec![[f32::INFINITY; 2]; legs.len()];
        let (mut rot, mut scratch) =
            (vec![Quat::IDENTITY; n], vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n]);
        let mut joints = vec![Vec3::ZERO; n];
        for k in 0..=(walk.duration() * 240.0) as usize {
            let t = k as f32 / 240.0;
            walk.rotations(t, &mut rot).unwrap();
            skel.joint_positions_from(&rot, walk.position(0, t).unwrap(), &mut scratch, &mut joints).unwrap();
            for (f, leg) in floor.iter_mut().zip(&legs) {
                f[0] = f[0].min(joints[leg.ankle].y);
                f[1] = f[1].min(joints[leg.toe.unwrap()].y);
            }
        }
        let reach = skel.offsets()[legs[0].knee].length() + skel.offsets()[legs[0].ankle].length();
        for (label, pose) in &poses {
            let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[pose], LayerConfig::default()).unwrap();
            let feet = feet0.clone().with_footing(&layer).unwrap();
            let mut states = vec![LegState::default(); legs.len()];
            for weight in [0.25f32, 0.5, 1.0, 2.0, -1.0] {
                for k in 0..(3.0 * walk.duration() * 60.0) as usize {
                    let t = k as f32 / 60.0;
                    // -1 stands for a smooth ramp 0-1-0 over the three cycles
                    let w = if weight < 0.0 {
                        (std::f32::consts::PI * t / (3.0 * walk.duration())).sin().powi(2)
                    } else {
                        weight
                    };
                    layer.evaluate(t, &[w], None, &mut rot).unwrap();
                    let root0 = walk.position(0, t).unwrap().unwrap();
                    let mut root = root0;
                    feet.apply(t, w, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
                    skel.joint_positions_from(&rot, Some(root), &mut scratch, &mut joints).unwrap();
                    for (f, leg) in floor.iter().zip(&legs) {
                        let below = (f[0] - joints[leg.ankle].y).max(f[1] - joints[leg.toe.unwrap()].y) * 100.0;
                        if below > worst.0 {
                            worst = (below, format!("{name} under {label} at weight {weight}, t = {t:.3}"));
                        }
                    }
                    // the pelvis goes no lower than a leg's length below the walk's
                    // (before: down to the ankle where a lock was out of reach)
                    assert!(
                        root0.y - root.y < 0.6 * reach,
                        "{name} under {label} at {weight}, t = {t}: pelvis down {}",
                        root0.y - root.y
                    );
                }
            }
        }
    }
    eprintln!("the lowest any foot went below the walk's lowest: {:.3} cm ({})", worst.0, worst.1);
    assert!(worst.0 <= 0.1, "a foot {:.2} cm below the floor: {}", worst.0, worst.1);
}

#[test]
fn a_held_lock_keeps_a_planted_foot_while_the_weight_changes() {
    // (#25, done-when: skate <= 0.5 cm at every layer weight above 0) the
    // stateless pass moves a lock with each pose's footing at this frame's
    // weights, so a style faded in or out slides a planted foot; with the
    // caller's locks the contact keeps the lock it landed on
    use posewarp::feet::FootLocks;
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let cycle = walk.duration();
    let mut worst = [0.0f32; 2];
    for pose in ["crouch", "stoop", "sad"] {
        let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip(pose).unwrap()], LayerConfig::default())
            .unwrap();
        let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
        let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut joints = vec![Vec3::ZERO; n];
        let mut states = vec![LegState::default(); legs.len()];
        for (k, held) in [false, true].into_iter().enumerate() {
            let mut locks = FootLocks::default();
            let mut anchor = [None::<Vec3>; 2];
            // a smooth fade in and out over three cycles
            for f in 0..(3.0 * cycle * 60.0) as usize {
                let t = f as f32 / 60.0;
                let w = (std::f32::consts::PI * t / (3.0 * cycle)).sin().powi(2);
                let mut rot = vec![Quat::IDENTITY; n];
                layer.evaluate(t, &[w], None, &mut rot).unwrap();
                let mut root = walk.position(0, t).unwrap().unwrap();
                if held {
                    feet.apply_held(t, &[w], &mut locks, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
                } else {
                    feet.apply_weights(t, &[w], &mut rot, &mut root, &mut scratch, &mut states).unwrap();
                }
                skel.joint_positions_from(&rot, Some(root), &mut scratch, &mut joints).unwrap();
                for (l, leg) in legs.iter().enumerate() {
                    if feet.target(l, t).0 >= 1.0 {
                        // (from the walk's own ankle: a planted foot rolls)
                        let at = joints[leg.ankle] - crate::common::walk_ankles(&skel, &walk, t, &legs)[l];
                        let a = *anchor[l].get_or_insert(at);
                        worst[k] = worst[k].max(((at - a) * Vec3::new(1.0, 0.0, 1.0)).length() * 100.0);
                    } else {
                        anchor[l] = None;
                    }
                }
            }
        }
    }
    eprintln!("skate under a fading weight: stateless {:.2} cm, held {:.3} cm", worst[0], worst[1]);
    assert!(
        worst[0] > 1.0,
        "the stateless pass slides under a fading weight ({} cm): the case tests nothing",
        worst[0]
    );
    assert!(worst[1] <= 0.5, "a held lock slides {} cm", worst[1]);

    // at weights that do not change, the held pass is the stateless one, bit
    // for bit; after a time jump into the middle of a contact it locks the
    // foot where it is (no snap to the lock)
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::default()).unwrap();
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); legs.len()];
    let run = |t: f32,
               w: f32,
               locks: Option<&mut FootLocks>,
               scratch: &mut Vec<ModelTransform>,
               states: &mut Vec<LegState>| {
        let mut rot = vec![Quat::IDENTITY; n];
        layer.evaluate(t, &[w], None, &mut rot).unwrap();
        let mut root = walk.position(0, t).unwrap().unwrap();
        match locks {
            Some(l) => feet.apply_held(t, &[w], l, &mut rot, &mut root, scratch, states).unwrap(),
            None => feet.apply_weights(t, &[w], &mut rot, &mut root, scratch, states).unwrap(),
        }
        (rot, root)
    };
    // at weights that do not change the two plant the same contacts; they
    // differ by how each hands a lock back over the swing (the held pass by
    // what the lock did to the leg, the stateless one by the footing's
    // prediction of the gap) and where a lock is set (the held pass where
    // the foot lands, the stateless one where the footing puts it)
    let ankles = |r: &(Vec<Quat>, Vec3), scratch: &mut Vec<ModelTransform>| {
        let mut joints = vec![Vec3::ZERO; n];
        skel.joint_positions_from(&r.0, Some(r.1), scratch, &mut joints).unwrap();
        legs.iter().map(|l| joints[l.ankle]).collect::<Vec<_>>()
    };
    for w in [1.0f32, 0.7] {
        let mut locks = FootLocks::default();
        let mut apart = [0.0f32; 2];
        for f in 0..240 {
            let t = f as f32 / 60.0;
            let a = run(t, w, Some(&mut locks), &mut scratch, &mut states);
            let b = run(t, w, None, &mut scratch, &mut states);
            let (a, b) = (ankles(&a, &mut scratch), ankles(&b, &mut scratch));
            for l in 0..2 {
                let d = (a[l] - b[l]).length() * 100.0;
                let planted = feet.target(l, t).0 >= 1.0;
                apart[usize::from(!planted)] = apart[usize::from(!planted)].max(d);
            }
        }
        eprintln!(
            "held vs stateless at weight {w}: planted ankles {:.2} cm apart, swinging {:.2} cm",
            apart[0], apart[1]
        );
    }
    let mut locks = FootLocks::default();
    for f in 0..120 {
        let t = f as f32 / 60.0;
        run(t, 0.7, Some(&mut locks), &mut scratch, &mut states);
    }
    // locked at weight 0.7 in the last contact; jump to a leg's mid-contact
    // two loops back, at weight 0.3
    assert!(locks.holds(0) || locks.holds(1));
    let c = feet.contacts(1)[0];
    let t = c.start + 0.5 * (c.end - c.start).rem_euclid(cycle) - 2.0 * cycle;
    assert_eq!(feet.target(1, t).0, 1.0);
    let mut rot = vec![Quat::IDENTITY; n];
    layer.evaluate(t, &[0.3], None, &mut rot).unwrap();
    let mut joints = vec![Vec3::ZERO; n];
    skel.joint_positions_from(&rot, walk.position(0, t).unwrap(), &mut scratch, &mut joints).unwrap();
    let input = joints[legs[1].ankle];
    let (rot, root) = run(t, 0.3, Some(&mut locks), &mut scratch, &mut states);
    skel.joint_positions_from(&rot, Some(root), &mut scratch, &mut joints).unwrap();
    let out = joints[legs[1].ankle];
    assert!(
        ((out - input) * Vec3::new(1.0, 0.0, 1.0)).length() < 1e-4,
        "after a jump: {out} against the input's {input}"
    );
    let (stateless, _) = run(t, 0.3, None, &mut scratch, &mut states);
    assert_ne!(rot, stateless, "the stateless pass snaps to the lock: the case tests nothing");
    // nothing written on an error, the locks included
    let before = locks;
    let mut rot = vec![Quat::IDENTITY; n];
    let mut root = walk.position(0, 0.5).unwrap().unwrap();
    assert!(feet.apply_held(0.5, &[f32::NAN], &mut locks, &mut rot, &mut root, &mut scratch, &mut states).is_err());
    assert_eq!(before, locks);
    locks.release();
    assert!(!locks.holds(0) && !locks.holds(1));
}

#[test]
fn the_built_in_cycles_keep_planted_feet_still_and_swinging_feet_off_the_ground() {
    // The cycles themselves (tools/stickman.py), before any warp or pass, in
    // the world their feet pass measures (the ground moving under them at
    // its root speed), at 60 and 240 Hz: the ball of a foot on the ground
    // (the toe joint within 2 mm of its lowest) moves at most 0.35 m/s, and
    // at most 2 % of ankle-frames are within 5 cm of the ankle's lowest
    // while moving faster than 0.5 m/s (#28's foot-skating ratio). The
    // cosine cycles before 2026-12-25 measured 0.50 m/s and 26 % (the walk)
    // and 2.16 m/s and 29 % (the run).
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    for name in builtin::CLIP_NAMES {
        let clip = builtin::clip(name).unwrap();
        let v = Feet::new(&skel, &clip, &legs, FeetConfig::default()).unwrap().root_velocity();
        for rate in [60.0f32, 240.0] {
            let frames = (clip.duration() * rate).round() as usize;
            let mut rot = vec![Quat::IDENTITY; n];
            let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
            let mut j = vec![Vec3::ZERO; n];
            let mut track: Vec<Vec<(Vec3, Vec3)>> = vec![Vec::new(); legs.len()];
            for k in 0..=frames {
                let t = k as f32 / rate;
                clip.rotations(t, &mut rot).unwrap();
                skel.joint_positions_from(&rot, clip.position(0, t).unwrap(), &mut scratch, &mut j).unwrap();
                for (tr, leg) in track.iter_mut().zip(&legs) {
                    tr.push((j[leg.ankle] + v * t, j[leg.toe.expect("the built-in legs have toes")] + v * t));
                }
            }
            let flat = |d: Vec3| (d * Vec3::new(1.0, 0.0, 1.0)).length() * rate;
            let (mut skating, mut all, mut ball) = (0usize, 0usize, 0.0f32);
            for tr in &track {
                let low_ankle = tr.iter().map(|p| p.0.y).fold(f32::INFINITY, f32::min);
                let low_ball = tr.iter().map(|p| p.1.y).fold(f32::INFINITY, f32::min);
                for w in tr.windows(2) {
                    all += 1;
                    skating += usize::from(w[1].0.y <= low_ankle + 0.05 && flat(w[1].0 - w[0].0) > 0.5);
                    if w[0].1.y <= low_ball + 0.002 && w[1].1.y <= low_ball + 0.002 {
                        ball = ball.max(flat(w[1].1 - w[0].1));
                    }
                }
            }
            let ratio = skating as f32 / all as f32;
            eprintln!("built-in {name} at {rate} Hz: ball on the ground {ball:.3} m/s, skating {skating} of {all}");
            assert!(ball > 0.0, "{name}: no ball on the ground: the case tests nothing");
            assert!(ball <= 0.35, "{name} at {rate} Hz: a planted ball moves {ball} m/s");
            assert!(ratio <= 0.02, "{name} at {rate} Hz: skating ratio {:.1} %", 100.0 * ratio);
        }
    }
}

#[test]
fn with_a_footing_an_aligned_sole_turns_in_and_out_over_the_swing() {
    // with a layer's footing there are no ramps: the sole the contact aligns
    // to the walk's is turned back over the swing with the rest of the leg
    // and turned to the walk's as the foot comes down, so the foot does not
    // snap round at lift-off or landing. Measured: how much faster, a frame,
    // the aligned pass turns a foot in model space than the fastest of the
    // pass without align_sole and the walk's own foot (held pass, 60 Hz).
    // (Without align_sole the pass itself turns a crouched swinging foot up
    // to 16 degrees a frame faster than its input, as before the hand-back
    // over the swing: the toe kept above its floor; reported in docs/FEET.md.)
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let mt = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    let (mut worst, mut near_landing) = ([0.0f32; 2], [0.0f32; 2]);
    for (k, pose) in ["crouch", "stoop"].into_iter().enumerate() {
        let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip(pose).unwrap()], LayerConfig::default())
            .unwrap();
        let build = |align_sole| {
            Feet::new(&skel, &walk, &legs, FeetConfig { align_sole, ..Default::default() })
                .unwrap()
                .with_footing(&layer)
                .unwrap()
        };
        let feet = [build(false), build(true)];
        let mut locks = [posewarp::feet::FootLocks::default(); 2];
        let (mut scratch, mut states) = (vec![mt; n], vec![LegState::default(); legs.len()]);
        let mut prev: Option<[Vec<ModelTransform>; 3]> = None;
        for f in 0..(3.0 * walk.duration() * 60.0) as usize {
            let t = f as f32 / 60.0;
            let (mut rot, mut walk_rot) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
            layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
            walk.rotations(t, &mut walk_rot).unwrap();
            let root0 = walk.position(0, t).unwrap();
            let mut m_walk = vec![mt; n];
            skel.compose_by(|b| walk_rot[b], root0, &mut m_walk).unwrap();
            let mut out = [vec![mt; n], vec![mt; n]];
            for (i, m) in out.iter_mut().enumerate() {
                let mut r = rot.clone();
                let mut root = root0.unwrap();
                feet[i].apply_held(t, &[1.0], &mut locks[i], &mut r, &mut root, &mut scratch, &mut states).unwrap();
                skel.compose_by(|b| r[b], Some(root), m).unwrap();
            }
            let [plain, aligned] = out;
            if let Some([pp, pw, pa]) = &prev {
                for leg in &legs {
                    let turn = |a: &[ModelTransform], b: &[ModelTransform]| {
                        crate::common::angle_between(a[leg.ankle].rotation, b[leg.ankle].rotation).to_degrees()
                    };
                    let inputs = turn(&plain, pp).max(turn(&m_walk, pw));
                    let d = turn(&aligned, pa) - inputs;
                    // (about a landing: the frames a tenth of a second either
                    // side of a contact's start, where the sole snapped)
                    let l = legs.iter().position(|x| x.ankle == leg.ankle).unwrap();
                    let landing = feet[1].contacts(l).iter().any(|c| {
                        let d = (t - c.start).rem_euclid(walk.duration());
                        d.min(walk.duration() - d) <= 0.1
                    });
                    worst[k] = worst[k].max(d);
                    if landing {
                        near_landing[k] = near_landing[k].max(d);
                    }
                }
            }
            prev = Some([plain, m_walk, aligned]);
        }
    }
    eprintln!(
        "an aligned sole turns at most {:.1} (crouch) and {:.1} (stoop) degrees a frame faster than the unaligned pass's foot and the walk's; about a landing {:.1} and {:.1}",
        worst[0], worst[1], near_landing[0], near_landing[1]
    );
    // about a landing the sole snapped to the walk's (17.3 degrees a frame
    // under the stoop when the swing's IK kept the warped one); over the
    // rest of the swing it turns back as the leg does, at the hand-back's
    // rate (reported: issue #25's knee bound is not met by that rate either)
    for (pose, w) in ["crouch", "stoop"].iter().zip(near_landing) {
        assert!(w <= 5.0, "{pose}: about a landing an aligned sole turns {w} degrees a frame faster than its inputs");
    }
}

#[test]
fn the_hand_back_over_the_swing_does_not_depend_on_the_frame_rate() {
    // the held pass solves the swing's first frame as the contact's last and
    // keeps what the lock did to the leg then: at 240 Hz that frame is a
    // quarter as long as at 60. Measured per 60th of a second either way:
    // the knee's bend beyond the input's and the fastest foot in the world.
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    for pose in ["crouch", "stoop"] {
        let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip(pose).unwrap()], LayerConfig::default())
            .unwrap();
        let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
        let mut figures = Vec::new();
        for rate in [60.0f32, 240.0] {
            let mut locks = posewarp::feet::FootLocks::default();
            let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
            let mut states = vec![LegState::default(); legs.len()];
            let (mut ji, mut jo) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
            let mut hist = Vec::new();
            for k in 0..(3.0 * walk.duration() * rate) as usize {
                let t = k as f32 / rate;
                let mut rot = vec![Quat::IDENTITY; n];
                layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
                let before = rot.clone();
                let root0 = walk.position(0, t).unwrap();
                let mut root = root0.unwrap();
                feet.apply_held(t, &[1.0], &mut locks, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
                skel.joint_positions_from(&before, root0, &mut scratch, &mut ji).unwrap();
                skel.joint_positions_from(&rot, Some(root), &mut scratch, &mut jo).unwrap();
                let bend =
                    |j: &[Vec3], l: &Leg| (j[l.knee] - j[l.hip]).angle_between(j[l.ankle] - j[l.knee]).to_degrees();
                let frame: Vec<(f32, f32, Vec3)> =
                    legs.iter().map(|l| (bend(&ji, l), bend(&jo, l), jo[l.ankle] + feet.root_velocity() * t)).collect();
                hist.push(frame);
            }
            let step = (rate / 60.0) as usize;
            let (mut added, mut fastest) = (0.0f32, 0.0f32);
            for k in step..hist.len() {
                for (a, b) in hist[k - step].iter().zip(&hist[k]) {
                    added = added.max((b.1 - a.1).abs() - (b.0 - a.0).abs());
                    fastest = fastest.max(((b.2 - a.2) * Vec3::new(1.0, 0.0, 1.0)).length() * 60.0);
                }
            }
            figures.push((added, fastest));
        }
        let [(a60, f60), (a240, f240)] = [figures[0], figures[1]];
        eprintln!(
            "{pose}: knee added {a60:.2} / {a240:.2} degrees a 60th, fastest foot {f60:.2} / {f240:.2} m/s at 60 / 240 Hz"
        );
        assert!((a240 - a60).abs() <= 1.0, "{pose}: the knee's added bend {a60} at 60 Hz, {a240} at 240");
        assert!((f240 / f60 - 1.0).abs() <= 0.05, "{pose}: the fastest foot {f60} m/s at 60 Hz, {f240} at 240");
    }
}
