//! The layer inside an engine's graph (#27): its additive pose on the
//! engine's own sampled walk, and evaluation by phase. Seeded cases over
//! clips, poses, times, weights, masks and both forms.

use crate::common::{Rng, angle_between};
use crate::data;
use glam::Quat;
use posewarp::layer::apply_additive;
use posewarp::{Clip, Error, Form, Layer, LayerConfig, LiveWalk, builtin};

fn clips() -> Vec<(&'static str, Clip)> {
    let cmu = posewarp::io::bvh::load(data::bvh("01_01.bvh")).unwrap().clip.range(0.0, 6.0).unwrap();
    vec![("built-in walk", builtin::walk()), ("built-in run", builtin::run()), ("CMU 01_01", cmu)]
}

/// Poses for `walk`: built-in ones on the stick-man, frames of the clip itself otherwise.
fn poses(walk: &Clip, rng: &mut Rng) -> Vec<Clip> {
    if walk.bone_count() == builtin::skeleton().bone_count() {
        builtin::POSE_NAMES.iter().map(|p| builtin::clip(p).unwrap()).collect()
    } else {
        (0..4).map(|_| walk.pose_at(rng.range(0.0, walk.duration())).unwrap()).collect()
    }
}

#[test]
fn additive_on_the_engines_own_walk_is_the_layer() {
    let mut rng = Rng(0x27_ADD1);
    let mut worst = 0.0f32;
    let mut cases = 0;
    for (name, walk) in clips() {
        let live = LiveWalk::new(&walk).unwrap();
        let all = poses(&walk, &mut rng);
        for form in [Form::Euler, Form::Quaternion] {
            for count in [1usize, 2, 4] {
                let chosen: Vec<&Clip> = (0..count).map(|i| &all[(i * 3 + count) % all.len()]).collect();
                let layer = Layer::new(live.clone(), &chosen, LayerConfig { window: None, form }).unwrap();
                let n = layer.bone_count();
                let (mut add, mut base, mut whole) =
                    (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
                for _ in 0..24 {
                    let t = rng.range(-3.0, 40.0);
                    let weights: Vec<f32> = (0..count).map(|_| rng.range(-1.0, 2.0)).collect();
                    let mask: Option<Vec<f32>> =
                        (rng.range(0.0, 1.0) < 0.5).then(|| (0..count * n).map(|_| rng.range(0.0, 1.0)).collect());
                    layer.evaluate(t, &weights, mask.as_deref(), &mut whole).unwrap();
                    layer.evaluate_additive(t, &weights, mask.as_deref(), &mut add).unwrap();
                    // the engine's own sample of its walk (the clip, looping)
                    walk.rotations(t, &mut base).unwrap();
                    apply_additive(&mut base, &add).unwrap();
                    for b in 0..n {
                        let a = angle_between(base[b], whole[b]);
                        assert!(a < 1e-5, "{name} {form:?} {count} poses at {t}: bone {b} {a} rad from the layer");
                        worst = worst.max(a);
                    }
                    cases += 1;
                }
            }
        }
    }
    eprintln!("additive on the engine's walk: {cases} cases, at most {worst:e} rad from the layer");
}

#[test]
fn a_weight_of_zero_is_the_identity_and_bad_input_is_refused() {
    let walk = builtin::walk();
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let n = layer.bone_count();
    let mut add = vec![Quat::from_xyzw(7.0, 7.0, 7.0, 7.0); n];
    layer.evaluate_additive(1.3, &[0.0], None, &mut add).unwrap();
    assert!(add.iter().all(|q| angle_between(*q, Quat::IDENTITY) < 1e-6), "weight 0 adds nothing");
    // the layer's own checks
    assert!(matches!(layer.evaluate_additive(f32::NAN, &[1.0], None, &mut add), Err(Error::NonFinite { .. })));
    assert!(matches!(layer.evaluate_additive(1.0, &[1.0, 1.0], None, &mut add), Err(Error::CountMismatch { .. })));
    assert!(matches!(layer.evaluate_additive(1.0, &[1.0], None, &mut add[..3]), Err(Error::BufferTooSmall { .. })));
    // apply: lengths, zero, huge, NaN; nothing written on an error
    let mut base = vec![Quat::IDENTITY; n];
    assert!(matches!(apply_additive(&mut base, &add[..n - 1]), Err(Error::CountMismatch { .. })));
    for bad in [
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        Quat::from_xyzw(0.0, 0.0, 0.0, 1e20),
        Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0),
    ] {
        let mut b = base.clone();
        b[4] = bad;
        let before = b.clone();
        assert!(apply_additive(&mut b, &add).is_err(), "{bad:?}");
        assert_eq!(format!("{b:?}"), format!("{before:?}"), "{bad:?}: written on an error");
    }
    // rotations of any length in range are their direction
    let mut scaled: Vec<Quat> = base.iter().map(|q| *q * 1e6).collect();
    let mut unit = base.clone();
    layer.evaluate_additive(1.3, &[1.0], None, &mut add).unwrap();
    apply_additive(&mut scaled, &add).unwrap();
    apply_additive(&mut unit, &add).unwrap();
    for (a, b) in scaled.iter().zip(&unit) {
        assert!(angle_between(*a, *b) < 1e-6);
    }
}

#[test]
fn phase_and_time_are_one_and_the_wrap_is_continuous() {
    let walk = builtin::walk();
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("stoop").unwrap()], LayerConfig::thesis()).unwrap();
    let cycle = layer.cycle();
    let mut rng = Rng(0x27_F45E);
    for _ in 0..200 {
        let p = rng.range(0.0, 1.0);
        let t = layer.time_of_phase(p).unwrap();
        let back = layer.phase_of_time(t).unwrap();
        assert!((back - p).abs() < 1e-5 || (back - p).abs() > 1.0 - 1e-5, "phase {p} -> {t} s -> {back}");
        let far = t + cycle * 1000.0;
        assert!((layer.phase_of_time(far).unwrap() - p).abs() < 2e-3, "a thousand cycles on");
    }
    assert!(layer.phase_of_time(f32::NAN).is_err());
    // across the wrap at 240 Hz of phase steps, no bone turns faster than the walk under it (plus 10 %)
    let n = layer.bone_count();
    let (mut prev, mut now) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let (mut wp, mut wn) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let step = 1.0 / (240.0 * cycle);
    let mut phase = 1.0 - 20.0 * step;
    layer.evaluate_phase(phase, &[1.0], None, &mut prev).unwrap();
    walk.rotations(layer.time_of_phase(phase).unwrap(), &mut wp).unwrap();
    for _ in 0..40 {
        phase += step;
        layer.evaluate_phase(phase, &[1.0], None, &mut now).unwrap();
        walk.rotations(layer.time_of_phase(phase).unwrap(), &mut wn).unwrap();
        for b in 0..n {
            let (ours, walks) = (angle_between(prev[b], now[b]), angle_between(wp[b], wn[b]));
            assert!(ours <= 1.1 * walks + 0.01, "phase {phase}: bone {b} turns {ours} rad in a step, the walk {walks}");
        }
        prev.copy_from_slice(&now);
        wp.copy_from_slice(&wn);
    }
}

#[test]
fn sync_markers_are_the_contacts_and_root_motion_is_the_travel() {
    use posewarp::feet::{Feet, FeetConfig, Leg};
    // the built-in walk (in place) and 6 s of CMU 01_01 (its root travels)
    let cmu = posewarp::io::bvh::load(data::bvh("01_01.bvh")).unwrap();
    let cases = [
        ("built-in walk", builtin::skeleton(), builtin::walk()),
        ("CMU 01_01", cmu.skeleton.clone(), cmu.clip.range(0.0, 6.0).unwrap()),
    ];
    for (name, skel, walk) in cases {
        let legs = Leg::find(&skel);
        let len = skel.offsets()[legs[0].knee].length() + skel.offsets()[legs[0].ankle].length();
        let feet = Feet::new(&skel, &walk, &legs, FeetConfig::for_leg_length(len)).unwrap();
        let markers = feet.sync_markers();
        let cycle = feet.cycle();
        // one landing and one lifting per contact, in phase order, at the contacts' ends
        let contacts: usize = (0..legs.len()).map(|l| feet.contacts(l).len()).sum();
        assert_eq!(markers.len(), 2 * contacts, "{name}");
        assert!(markers.windows(2).all(|w| w[0].phase <= w[1].phase), "{name}: sorted");
        for m in &markers {
            assert!((0.0..1.0).contains(&m.phase), "{name}: {m:?}");
            let c = feet.contacts(m.leg);
            let at = m.phase * cycle;
            assert!(
                c.iter().any(|c| ((if m.down { c.start } else { c.end }) - at).abs() < 1e-4),
                "{name}: {m:?} is no contact's {}",
                if m.down { "start" } else { "end" }
            );
            // and the pass agrees: the contact weight is 0 just outside a landing, rising inside
            if m.down {
                let (before, _) = feet.target(m.leg, at - 1e-3);
                let (after, _) = feet.target(m.leg, at + 0.05);
                assert!(before < after, "{name}: {m:?}: weight {before} before, {after} after");
            }
        }
        // root motion summed cycle by cycle is the travel, within 1 mm a cycle
        let scale = len / 0.85; // skeleton units per metre of the stick-man's legs
        let travel = |cycles: i32| {
            let mut sum = glam::Vec3::ZERO;
            for k in 0..cycles {
                sum += feet.root_motion(k as f32 * cycle, (k + 1) as f32 * cycle).unwrap().translation;
            }
            sum
        };
        let whole = feet.root_motion(0.0, 5.0 * cycle).unwrap().translation;
        let expect = if feet.root_velocity() != glam::Vec3::ZERO {
            feet.root_velocity() * 5.0 * cycle
        } else {
            (walk.position(0, walk.duration()).unwrap().unwrap() - walk.position(0, 0.0).unwrap().unwrap()) * 5.0
        };
        assert!((travel(5) - expect).length() < 5.0 * 0.001 * scale, "{name}: {} vs {expect}", travel(5));
        assert!((whole - expect).length() < 5.0 * 0.001 * scale, "{name}: {whole} vs {expect}");
        // within a cycle it follows the root's own path (traveling clips), within 1 mm
        if feet.root_velocity() == glam::Vec3::ZERO {
            let p0 = walk.position(0, 0.0).unwrap().unwrap();
            for k in 1..40 {
                let t = cycle * k as f32 / 40.0;
                let ours = feet.root_motion(0.0, t).unwrap().translation;
                let theirs = walk.position(0, t).unwrap().unwrap() - p0;
                assert!((ours - theirs).length() < 0.001 * scale, "{name} at {t}: {ours} vs {theirs}");
            }
        }
        // back is the motion negated
        let m = feet.root_motion(0.3 * cycle, 0.7 * cycle).unwrap();
        let back = feet.root_motion(0.7 * cycle, 0.3 * cycle).unwrap();
        assert!((m.translation + back.translation).length() < 1e-4 * scale && (m.heading + back.heading).abs() < 1e-5);
        assert!(feet.root_motion(f32::NAN, 1.0).is_err());
    }
}

#[test]
fn the_pelvis_drop_is_an_output() {
    use posewarp::feet::{Feet, FeetConfig, Leg};
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let mut ctx = feet.context().unwrap();
    let mut rot = vec![Quat::IDENTITY; skel.bone_count()];
    layer.evaluate(0.4, &[1.0], None, &mut rot).unwrap();
    let root0 = walk.position(0, 0.4).unwrap().unwrap();
    let mut root = root0;
    feet.apply_in(&mut ctx, 0.4, &[1.0], &mut rot, &mut root).unwrap();
    assert!(ctx.pelvis_drop() > 0.1, "the crouch drops the pelvis: {}", ctx.pelvis_drop());
    assert!((ctx.pelvis_drop() - (root0.y - root.y)).abs() < 1e-6);
}

#[test]
fn the_additive_on_a_blended_base_measured() {
    // What the additive costs on a pose the engine blends itself: the
    // crouch's delta from the walk, put on a 50/50 walk-run blend, against
    // a layer built on that blend itself (the blend baked as a clip over the
    // walk's cycle). Reported (docs/GUIDE.md), bounded only loosely.
    let (walk, run) = (builtin::walk(), builtin::run());
    let pose = builtin::clip("crouch").unwrap();
    let n = walk.bone_count();
    let cycle = walk.duration();
    let frames = 66;
    let mut tracks: Vec<posewarp::Track> = vec![posewarp::Track::default(); n];
    let (mut a, mut b) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    for f in 0..=frames {
        let p = f as f32 / frames as f32;
        walk.rotations(p * cycle, &mut a).unwrap();
        run.rotations(p * run.duration(), &mut b).unwrap();
        for (bone, t) in tracks.iter_mut().enumerate() {
            let q = posewarp::math::quat_lerp(a[bone], b[bone], 0.5);
            t.rotations.push(posewarp::RotationKey { time: p * cycle, rotation: q });
        }
        let root = walk.position(0, p * cycle).unwrap().unwrap();
        tracks[0].positions.push(posewarp::PositionKey { time: p * cycle, position: root });
    }
    let blended = Clip::new(tracks).unwrap();
    let config = LayerConfig { window: None, form: Form::Euler };
    let on_walk = Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], config).unwrap();
    let on_blend = Layer::new(LiveWalk::new(&blended).unwrap(), &[&pose], config).unwrap();
    let (mut add, mut base, mut truth) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let (mut worst, mut sum, mut count) = (0.0f32, 0.0f64, 0usize);
    for k in 0..240 {
        let p = k as f32 / 240.0;
        on_walk.evaluate_additive(on_walk.time_of_phase(p).unwrap(), &[1.0], None, &mut add).unwrap();
        blended.rotations(p * cycle, &mut base).unwrap();
        apply_additive(&mut base, &add).unwrap();
        on_blend.evaluate_phase(p, &[1.0], None, &mut truth).unwrap();
        for bone in 0..n {
            let d = angle_between(base[bone], truth[bone]);
            worst = worst.max(d);
            sum += f64::from(d);
            count += 1;
        }
    }
    let mean = sum / count as f64;
    eprintln!(
        "the crouch's additive on a 50/50 walk-run blend against a layer on the blend: mean {:.4} rad, largest {:.4} rad",
        mean, worst
    );
    assert!(worst.is_finite() && worst < std::f32::consts::PI);
}

#[test]
fn the_jobs_are_the_calls() {
    use posewarp::feet::{Feet, FeetConfig, Leg};
    use posewarp::job::{At, FeetJob, LayerJob};
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("sad").unwrap()], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let n = layer.bone_count();
    let mut rng = Rng(0x27_70B5);
    let mut ctx = feet.context().unwrap();
    for _ in 0..50 {
        let t = rng.range(0.0, 5.0);
        let w = [rng.range(0.0, 1.5)];
        let (mut a, mut b) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
        layer.evaluate(t, &w, None, &mut a).unwrap();
        let mut job = LayerJob {
            layer: &layer,
            at: At::Phase(layer.phase_of_time(t).unwrap()),
            weights: &w,
            bone_weights: None,
            additive: false,
            output: &mut b,
        };
        job.run().unwrap();
        for k in 0..n {
            assert!(angle_between(a[k], b[k]) < 1e-5, "layer job at {t}");
        }
        let mut add = vec![Quat::IDENTITY; n];
        let mut job = LayerJob {
            layer: &layer,
            at: At::Time(t),
            weights: &w,
            bone_weights: None,
            additive: true,
            output: &mut add,
        };
        job.run().unwrap();
        let mut expect = vec![Quat::IDENTITY; n];
        layer.evaluate_additive(t, &w, None, &mut expect).unwrap();
        assert_eq!(add, expect);
        // the feet job is the pass in the context
        let (mut ra, mut rb) = (walk.position(0, t).unwrap().unwrap(), walk.position(0, t).unwrap().unwrap());
        let mut c = a.clone();
        feet.apply_in(&mut ctx, t, &w, &mut c, &mut ra).unwrap();
        let (mut held, mut locks) = (a.clone(), posewarp::feet::FootLocks::default());
        let mut job = FeetJob {
            feet: &feet,
            context: &mut ctx,
            time: t,
            weights: &w,
            ground: None,
            rotations: &mut a,
            root: &mut rb,
            locks: None,
        };
        job.run().unwrap();
        assert_eq!((a, ra), (c, rb));
        // and with the character's locks, the held pass
        let (mut rc, mut rd) = (walk.position(0, t).unwrap().unwrap(), walk.position(0, t).unwrap().unwrap());
        let (mut e, mut locks2) = (held.clone(), posewarp::feet::FootLocks::default());
        feet.apply_held_in(&mut ctx, &mut locks2, t, &w, &mut e, &mut rc).unwrap();
        let mut job = FeetJob {
            feet: &feet,
            context: &mut ctx,
            time: t,
            weights: &w,
            ground: None,
            rotations: &mut held,
            root: &mut rd,
            locks: Some(&mut locks),
        };
        job.run().unwrap();
        assert_eq!((held, rd, locks), (e, rc, locks2));
    }
    // bad input: refused before anything is written
    let mut out = vec![Quat::from_xyzw(7.0, 7.0, 7.0, 7.0); n];
    for (at, w) in [(At::Time(f32::NAN), 1.0f32), (At::Phase(0.5), f32::INFINITY)] {
        let ws = [w];
        let mut job =
            LayerJob { layer: &layer, at, weights: &ws, bone_weights: None, additive: false, output: &mut out };
        assert!(matches!(job.run(), Err(Error::NonFinite { .. })));
    }
    assert!(out.iter().all(|q| q.x == 7.0), "written on an error");
    let mut short = vec![Quat::IDENTITY; 3];
    let job = LayerJob {
        layer: &layer,
        at: At::Time(0.0),
        weights: &[1.0],
        bone_weights: None,
        additive: false,
        output: &mut short,
    };
    assert!(matches!(job.validate(), Err(Error::BufferTooSmall { .. })));
    let mut rot = vec![Quat::IDENTITY; n - 1];
    let mut root = glam::Vec3::ZERO;
    let job = FeetJob {
        feet: &feet,
        context: &mut ctx,
        time: 0.0,
        weights: &[1.0],
        ground: None,
        rotations: &mut rot,
        root: &mut root,
        locks: None,
    };
    assert!(matches!(job.validate(), Err(Error::BoneCountMismatch { .. })));
}

#[test]
fn the_additive_blends_as_ozz_blends_an_additive_layer() {
    // ozz-animation's BlendingJob puts an additive layer of weight w on the
    // blended pose as base * nlerp(identity, additive, w) per joint (local
    // space). The layer's additive at weight w is that of its additive at
    // weight 1 (one pose, no mask): the same convention, so an engine may
    // hand our weight-1 additive to its own additive blending instead.
    let walk = builtin::walk();
    let pose = builtin::clip("enthusiastic").unwrap();
    for form in [Form::Euler, Form::Quaternion] {
        let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], LayerConfig { window: None, form }).unwrap();
        let n = layer.bone_count();
        let mut rng = Rng(0x27_0220);
        for _ in 0..40 {
            let (t, w) = (rng.range(0.0, 3.0), rng.range(0.0, 1.0));
            let (mut full, mut ours, mut base) =
                (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
            layer.evaluate_additive(t, &[1.0], None, &mut full).unwrap();
            layer.evaluate_additive(t, &[w], None, &mut ours).unwrap();
            walk.rotations(t, &mut base).unwrap();
            let mut theirs = base.clone();
            for (b, a) in theirs.iter_mut().zip(&full) {
                // ozz: nlerp from the identity, then multiplied on
                let a = if a.w < 0.0 { -*a } else { *a };
                *b = (*b * (Quat::IDENTITY + (a - Quat::IDENTITY) * w).normalize()).normalize();
            }
            apply_additive(&mut base, &ours).unwrap();
            for k in 0..n {
                assert!(angle_between(base[k], theirs[k]) < 1e-5, "{form:?} at {t}, weight {w}: bone {k}");
            }
        }
    }
}
