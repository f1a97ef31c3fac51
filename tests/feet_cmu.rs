//! The feet pass on a real capture (issue 13): CMU's 01_01 (jumps and
//! steps: contacts come and go, the root travels), warped with a pose from a
//! frame of 01_03 (the same skeleton), before and after the pass.

use crate::data;

use glam::{Quat, Vec3};
use posewarp::feet::{Feet, FeetConfig, Leg, LegState};
use posewarp::io::bvh;
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::skeleton::ModelTransform;

#[test]
fn the_pass_on_cmu_01_01() {
    let walk = bvh::load(data::bvh("01_01.bvh")).unwrap();
    let other = bvh::load(data::bvh("01_03.bvh")).unwrap();
    let pose = other.clip.pose_at(10.0).unwrap();
    let (skel, clip) = (&walk.skeleton, &walk.clip);
    let legs = Leg::find(skel);
    assert_eq!(legs.len(), 2, "LeftUpLeg/LeftLeg/LeftFoot and the right found by name");
    let leg_len = skel.offsets()[legs[0].knee].length() + skel.offsets()[legs[0].ankle].length();
    let cm = 85.0 / leg_len; // the capture's units in cm, by leg length (0.85 m)
    let feet = Feet::new(skel, clip, &legs, FeetConfig::for_leg_length(leg_len)).unwrap();
    assert_eq!(feet.root_velocity(), Vec3::ZERO, "the root travels: its frame is the world");
    assert!(feet.contacts(0).len() > 3 && feet.contacts(1).len() > 3, "contacts come and go");
    let layer = Layer::new(LiveWalk::new(clip).unwrap(), &[&pose], LayerConfig::thesis()).unwrap();
    // without a pose the ramps are the configured 0.2 s, at most a third of a contact
    for l in 0..2 {
        for c in feet.contacts(l) {
            let d = 0.2f32.min((c.end - c.start) / 3.0);
            assert!((c.ramp_in - d).abs() < 1e-5 && (c.ramp_out - d).abs() < 1e-5, "{c:?}");
        }
    }
    // the weight is non-zero exactly inside a contact (the pass finds the
    // contact by a binary search over starts: the same as a scan)
    for l in 0..2 {
        for k in 0..4000 {
            let t = clip.duration() * k as f32 / 4000.0;
            let inside = feet.contacts(l).iter().any(|c| t >= c.start && t <= c.end);
            let (w, _) = feet.target(l, t);
            // (a contact's first instant has weight 0: its ramp starts there)
            assert!(inside == (w > 0.0) || (inside && feet.contacts(l).iter().any(|c| t == c.start)), "leg {l} t {t}");
        }
    }
    // the warped walk's own footsteps (pw_feet_new_for_layer): the pass removes their skate
    let feet = feet.with_footing(&layer).unwrap();
    // with the pose's footing the lock is handed back over the swing after
    // its contact: no ramps, the foot planted over the whole contact
    for l in 0..2 {
        for c in feet.contacts(l) {
            assert!(c.ramp_in == 0.0 && c.ramp_out == 0.0, "{c:?}");
        }
    }
    let n = skel.bone_count();
    let (mut rows, mut results) = (Vec::new(), Vec::new());
    // each leg's knee angle per frame, per pass: what the pass adds to the
    // capture's own knee motion (its jumps bend knees 20 degrees a frame)
    let mut knees: Vec<[Vec<f32>; 2]> = Vec::new();
    for pass in [false, true] {
        let (mut rot, mut scratch) =
            (vec![Quat::IDENTITY; n], vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n]);
        let mut states = vec![LegState::default(); 2];
        let (mut anchor, mut skate, mut sum, mut count, mut pen, mut float) =
            ([None::<Vec3>; 2], 0.0f32, 0.0f32, 0usize, 0.0f32, 0.0f32);
        // skate over whole contacts, ramps included (where the IK blends with the warped leg)
        let (mut whole_anchor, mut whole_skate) = ([None::<Vec3>; 2], 0.0f32);
        let (mut prev_knee, mut pop) = ([None::<f32>; 2], 0.0f32);
        let mut knee_track: [Vec<f32>; 2] = [Vec::new(), Vec::new()];
        let frames = (clip.duration() * 60.0) as usize - 1;
        for f in 0..frames {
            let t = f as f32 / 60.0;
            layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
            let before = rot.clone();
            let mut root = clip.position(0, t).unwrap().unwrap();
            if pass {
                feet.apply(t, 1.0, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
                for b in (0..n).filter(|b| !legs.iter().any(|l| [l.hip, l.knee, l.ankle].contains(b))) {
                    assert_eq!(before[b], rot[b], "bone {b} outside the legs changed");
                }
            }
            skel.compose_by(|b| rot[b], Some(root), &mut scratch).unwrap();
            let own = crate::common::walk_ankles(skel, clip, t, &legs);
            for (l, leg) in legs.iter().enumerate() {
                let (c, target) = feet.target(l, t);
                let ankle = scratch[leg.ankle].position;
                // (the drift from the walk's own ankle: a planted foot rolls)
                let drift = ankle - own[l];
                let (h, k) = (scratch[leg.hip].position, scratch[leg.knee].position);
                let knee = (k - h).angle_between(ankle - k).to_degrees();
                if let Some(p) = prev_knee[l] {
                    pop = pop.max((knee - p).abs());
                }
                prev_knee[l] = Some(knee);
                knee_track[l].push(knee);
                if c > 0.0 {
                    let a = *whole_anchor[l].get_or_insert(drift);
                    whole_skate = whole_skate.max(((drift - a) * Vec3::new(1.0, 0.0, 1.0)).length());
                } else {
                    whole_anchor[l] = None;
                }
                if c >= 1.0 {
                    let a = *anchor[l].get_or_insert(drift);
                    let d = ((drift - a) * Vec3::new(1.0, 0.0, 1.0)).length();
                    skate = skate.max(d);
                    sum += d;
                    count += 1;
                    pen = pen.max(target.y - ankle.y);
                    float = float.max(ankle.y - target.y);
                } else {
                    anchor[l] = None;
                }
            }
        }
        rows.push(format!(
            "| 01_01 {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} |",
            if pass { "after" } else { "before" },
            skate * cm,
            whole_skate * cm,
            sum / count.max(1) as f32 * cm,
            pen.max(0.0) * cm,
            float.max(0.0) * cm,
            pop
        ));
        knees.push(knee_track);
        results.push((
            skate * cm,
            sum / count.max(1) as f32 * cm,
            pen.max(0.0) * cm,
            float.max(0.0) * cm,
            pop,
            whole_skate * cm,
        ));
    }
    eprintln!(
        "| clip | skate max (cm) | with ramps | skate mean | penetration | float | knee pop (deg/frame) |\n|---|---|---|---|---|---|---|\n{}",
        rows.join("\n")
    );
    let (b, a) = (results[0], results[1]);
    // what the pass adds to the knees' own motion, frame to frame
    // (as the quality corpus measures it: how much faster the knee turns
    // than its input; the difference of the two changes counts a knee the
    // pass holds steadier than the capture's as "added" too: reported)
    let (mut added, mut apart) = (0.0f32, 0.0f32);
    for (k0, k1) in knees[0].iter().zip(&knees[1]) {
        for f in 1..k0.len() {
            let (d0, d1) = (k0[f] - k0[f - 1], k1[f] - k1[f - 1]);
            added = added.max(d1.abs() - d0.abs());
            apart = apart.max((d1 - d0).abs());
        }
    }
    eprintln!("the pass turns a knee at most {added:.1} degrees per frame faster than its input ({apart:.1} apart)");
    // the aims: skate 0.5 cm, penetration 0.1, float 0.5
    assert!(a.0 <= 0.5, "skate {} cm after ({} before)", a.0, b.0);
    assert!(a.2 <= 0.1, "penetration {} cm after ({} before)", a.2, b.2);
    assert!(a.3 <= 0.5, "float {} cm after ({} before)", a.3, b.3);
    // and over whole contacts (issue #25's drift, 2 cm): the lock is held to
    // the contact's end and handed back over the swing (it slid 52 cm over
    // a contact while ramps inside the contacts handed it back)
    assert!(a.5 <= 2.0, "a planted foot drifts {} cm over its contact", a.5);
    // issue #25's knee bound (5 degrees a frame beyond the capture's own,
    // whose jumps reach 20) is not met here: where the pose takes the foot
    // 40 cm from the lock within a tenth of a second before the capture
    // lifts it, holding the lock to the end straightens the leg at 8 degrees
    // a frame (docs/FEET.md); reported
    eprintln!("knee bend added {added:.1} degrees a frame (issue #25: 5, not met)");
}

#[test]
fn a_weight_coming_back_from_0_does_not_bend_a_straight_planted_leg_at_once() {
    // (#25, knee bend) where the capture's planted leg was straighter than
    // the hip's reach allowance (0.985 of the leg), the extra drop bent it
    // in the first frame the weight was above 0: Boxing_Toes' knee turned
    // 15.4 degrees in a 60th of a second, in every pose (the pose has no
    // share yet). The held pass, the weight at 0 and then ramping up from
    // frames drawn by a seeded generator; the knee's bend a frame against
    // the layer output's own, as the quality corpus measures it.
    use posewarp::feet::FootLocks;
    for (file, pose_at) in [("Boxing_Toes.bvh", 8.071f32), ("01_01.bvh", 5.0)] {
        let walk = bvh::load(data::bvh(file)).unwrap();
        let (skel, clip) = (&walk.skeleton, &walk.clip);
        let legs = Leg::find(skel);
        let leg_len = skel.offsets()[legs[0].knee].length() + skel.offsets()[legs[0].ankle].length();
        let pose = clip.pose_at(pose_at).unwrap();
        let layer = Layer::new(LiveWalk::new(clip).unwrap(), &[&pose], LayerConfig::default()).unwrap();
        let feet =
            Feet::new(skel, clip, &legs, FeetConfig::for_leg_length(leg_len)).unwrap().with_footing(&layer).unwrap();
        let n = skel.bone_count();
        let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut states = vec![LegState::default(); legs.len()];
        let (mut before, mut after) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
        let (mut j_in, mut j_out) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
        let bend = |j: &[Vec3], leg: &Leg| (j[leg.knee] - j[leg.hip]).angle_between(j[leg.ankle] - j[leg.knee]);
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let (mut worst, mut at) = (0.0f32, 0.0f32);
        for _ in 0..24 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let on = 0.5 + (seed >> 40) as f32 / (1u64 << 24) as f32 * (clip.duration().min(12.0) - 1.0);
            let mut locks = FootLocks::default();
            let mut last: Option<Vec<(f32, f32)>> = None;
            for f in 0..12 {
                let t = on - 2.0 / 60.0 + f as f32 / 60.0;
                let w = ((t - on) / 0.5).clamp(0.0, 1.0);
                layer.evaluate(t, &[w], None, &mut before).unwrap();
                after.copy_from_slice(&before);
                let root0 = clip.position(0, t).unwrap();
                let mut root = root0.unwrap();
                feet.apply_held(t, &[w], &mut locks, &mut after, &mut root, &mut scratch, &mut states).unwrap();
                skel.joint_positions_from(&before, root0, &mut scratch, &mut j_in).unwrap();
                skel.joint_positions_from(&after, Some(root), &mut scratch, &mut j_out).unwrap();
                let now: Vec<(f32, f32)> = legs.iter().map(|leg| (bend(&j_in, leg), bend(&j_out, leg))).collect();
                if let Some(prev) = &last {
                    for (p, q) in prev.iter().zip(&now) {
                        let added = ((q.1 - p.1).abs() - (q.0 - p.0).abs()).to_degrees();
                        if added > worst {
                            (worst, at) = (added, t);
                        }
                    }
                }
                last = Some(now);
            }
        }
        eprintln!(
            "{file}: a weight coming back from 0 bends a knee at most {worst:.2} degrees a frame faster than its input"
        );
        assert!(worst <= 5.0, "{file}: a knee bends {worst:.1} degrees a frame faster than its input at t = {at:.3}");
    }
}
