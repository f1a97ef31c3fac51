//! Live gait blending (#28): cycles aligned by their feet's landings and the
//! time-warp DP between them, blended in step at any speed.

use glam::{Quat, Vec3};
use posewarp::Error;
use posewarp::builtin;
use posewarp::feet::Leg;
use posewarp::gait::GaitSet;

/// The thigh's swing over one cycle of a pose sequence: the largest angle
/// between two of its directions in the pelvis' frame (radians).
fn swing(frames: &[Vec<Quat>], thigh: usize, knee_offset: Vec3) -> f32 {
    let dirs: Vec<Vec3> = frames.iter().map(|r| (r[thigh] * knee_offset).normalize()).collect();
    let mut most = 0.0f32;
    for a in &dirs {
        for b in &dirs {
            most = most.max(a.angle_between(*b));
        }
    }
    most
}

#[test]
fn a_blend_in_step_keeps_the_thighs_swing() {
    // (#28, 2) blending a walk and a run frame for frame at the same share of
    // their cycles cancels their swings; in step (the gait set's alignment)
    // at 25, 50 and 75 % the thigh keeps at least 90 % of its inputs' mean
    // swing (the figure)
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    assert_eq!(gait.cycle_count(), 2);
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let (mut scratch, mut out) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let samples = 120;
    let sample_clip = |clip: &posewarp::Clip| -> Vec<Vec<Quat>> {
        (0..samples)
            .map(|k| {
                let mut r = vec![Quat::IDENTITY; n];
                clip.rotations(clip.duration() * k as f32 / samples as f32, &mut r).unwrap();
                r
            })
            .collect()
    };
    let (walk_frames, run_frames) = (sample_clip(&walk), sample_clip(&run));
    for leg in &legs {
        let knee = skel.offsets()[leg.knee];
        let (sw, sr) = (swing(&walk_frames, leg.hip, knee), swing(&run_frames, leg.hip, knee));
        for w in [0.25f32, 0.5, 0.75] {
            let weights = [1.0 - w, w];
            let mut blended = Vec::with_capacity(samples);
            let mut naive = Vec::with_capacity(samples);
            for k in 0..samples {
                let phase = k as f32 / samples as f32;
                gait.evaluate(phase, &weights, &mut scratch, &mut out).unwrap();
                blended.push(out.clone());
                // frame for frame: the same share of each cycle, from its start
                let (a, b) = (&walk_frames[k], &run_frames[k]);
                naive.push(a.iter().zip(b).map(|(p, q)| p.slerp(*q, w)).collect::<Vec<Quat>>());
            }
            let mean = (1.0 - w) * sw + w * sr;
            let (kept, kept_naive) = (swing(&blended, leg.hip, knee) / mean, swing(&naive, leg.hip, knee) / mean);
            eprintln!(
                "thigh {} at {w}: in step {:.0} %, frame for frame {:.0} %",
                leg.hip,
                kept * 100.0,
                kept_naive * 100.0
            );
            assert!(kept_naive < 0.9, "the frame-for-frame blend keeps {kept_naive}: the case tests nothing");
            assert!(kept >= 0.9, "thigh {} at {w}: {:.0} % of its inputs' mean swing", leg.hip, kept * 100.0);
        }
    }
}

#[test]
fn one_cycle_at_full_weight_is_that_cycle() {
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&run, &walk]).unwrap();
    let speeds: Vec<f32> = gait.speeds().collect();
    assert!(speeds[0] < speeds[1], "slowest first: {speeds:?}");
    let n = skel.bone_count();
    let (mut scratch, mut out, mut direct) =
        (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    for (cycle, clip, weights) in [(0, &walk, [1.0, 0.0]), (1, &run, [0.0, 1.0])] {
        for k in 0..50 {
            let phase = k as f32 / 50.0;
            gait.evaluate(phase, &weights, &mut scratch, &mut out).unwrap();
            clip.rotations(gait.cycle_time(cycle, phase).unwrap(), &mut direct).unwrap();
            for (a, b) in out.iter().zip(&direct) {
                assert!(a.dot(*b).abs() > 1.0 - 1e-6, "cycle {cycle} at phase {phase}: {a} against {b}");
            }
        }
        // the weights' scale does not matter
        gait.evaluate(0.3, &weights.map(|w| w * 7.0), &mut scratch, &mut out).unwrap();
    }
}

#[test]
fn speed_sets_the_weights_and_the_phase_moves_on_continuously() {
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let s: Vec<f32> = gait.speeds().collect();
    let mut w = [0.0f32; 2];
    assert_eq!(gait.weights_for_speed(0.5 * s[0], &mut w).unwrap(), walk.duration());
    assert_eq!(w, [1.0, 0.0]);
    assert_eq!(gait.weights_for_speed(2.0 * s[1], &mut w).unwrap(), run.duration());
    assert_eq!(w, [0.0, 1.0]);
    // between the two: the blended stride over the blended duration is the speed asked for
    for k in 0..=20 {
        let speed = s[0] + (s[1] - s[0]) * k as f32 / 20.0;
        let d = gait.weights_for_speed(speed, &mut w).unwrap();
        assert!((w[0] + w[1] - 1.0).abs() < 1e-6 && w.iter().all(|&x| (0.0..=1.0).contains(&x)), "{w:?}");
        assert!((d - (w[0] * walk.duration() + w[1] * run.duration())).abs() < 1e-5);
        let got = gait.speed(&w).unwrap();
        assert!((got - speed).abs() <= 1e-4 * speed, "asked {speed}, the blend moves at {got}");
    }
    // a speed changing every frame from half the walk's to twice the run's:
    // the phase advances every frame by the frame over the blended cycle
    let (mut phase, dt) = (0.0f32, 1.0 / 60.0);
    let (lo, hi) = (walk.duration().min(run.duration()), walk.duration().max(run.duration()));
    for f in 0..600 {
        let speed = 0.5 * s[0] + (2.0 * s[1] - 0.5 * s[0]) * (f as f32 / 600.0 * 6.0).sin().abs();
        let d = gait.weights_for_speed(speed, &mut w).unwrap();
        let next = gait.advance(phase, dt, &w).unwrap();
        let step = (next - phase).rem_euclid(1.0);
        assert!(step >= dt / hi - 1e-6 && step <= dt / lo + 1e-6, "frame {f}: the phase moved {step}");
        assert!((step - dt / d).abs() < 1e-5);
        phase = next;
    }
}

#[test]
fn bad_gait_input_is_refused() {
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    assert!(matches!(GaitSet::new(&skel, &[&walk]), Err(Error::TooLarge { .. })));
    assert!(matches!(GaitSet::new(&skel, &[&walk, &walk]), Err(Error::InvalidWeight { .. })));
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let n = skel.bone_count();
    let (mut scratch, mut out) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    for weights in [vec![1.0], vec![0.0, 0.0], vec![-1.0, 2.0], vec![f32::NAN, 1.0], vec![f32::MAX, f32::MAX]] {
        assert!(gait.evaluate(0.1, &weights, &mut scratch, &mut out).is_err(), "{weights:?}");
    }
    assert!(gait.evaluate(f32::NAN, &[1.0, 0.0], &mut scratch, &mut out).is_err());
    assert!(gait.evaluate(0.1, &[1.0, 0.0], &mut scratch, &mut out[1..]).is_err());
    let mut w = [0.0f32; 2];
    assert!(gait.weights_for_speed(f32::INFINITY, &mut w).is_err());
    assert!(gait.weights_for_speed(1.0, &mut w[..1]).is_err());
    assert!(gait.cycle_time(2, 0.0).is_err());
}

/// The largest slide (m) of a planted ankle over the walk's full contacts,
/// the gait at the walk alone, the body moving at `k` times the walk's
/// speed, with stride warping at scale `k` or without.
fn walk_slide(k: f32, warp: bool) -> f32 {
    use posewarp::feet::{Feet, FeetConfig};
    use posewarp::gait::stride_warp;
    use posewarp::skeleton::ModelTransform;
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let v0 = feet.root_velocity();
    let n = skel.bone_count();
    let (mut ctx, mut rot) = (gait.context(), vec![Quat::IDENTITY; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut joints = vec![Vec3::ZERO; n];
    let weights = [1.0, 0.0];
    let dt = 1.0 / 240.0;
    let (mut phase, mut worst) = (0.0f32, 0.0f32);
    let mut anchor = vec![None::<Vec3>; legs.len()];
    for f in 0..(3.0 * walk.duration() / dt) as usize {
        gait.evaluate_in(phase, &weights, &mut ctx, &mut rot).unwrap();
        let root = gait.root_position(phase, &weights).unwrap();
        if warp {
            stride_warp(&skel, &legs, v0.normalize(), k, &mut rot, root, &mut scratch).unwrap();
        }
        skel.joint_positions_from(&rot, root, &mut scratch, &mut joints).unwrap();
        let t_walk = gait.cycle_time(0, phase).unwrap();
        for (l, leg) in legs.iter().enumerate() {
            if feet.target(l, t_walk).0 >= 1.0 {
                let at = joints[leg.ankle] + v0 * k * (f as f32 * dt);
                let a = *anchor[l].get_or_insert(at);
                worst = worst.max(((at - a) * Vec3::new(1.0, 0.0, 1.0)).length());
            } else {
                anchor[l] = None;
            }
        }
        phase = gait.advance(phase, dt, &weights).unwrap();
    }
    worst
}

#[test]
fn stride_warping_keeps_planted_feet_at_speeds_the_cycles_do_not_cover() {
    // (#28, 3) the walk alone at half to twice its speed: without stride
    // warping a planted foot slides by the difference of the speeds over
    // the contact; with it, by about the walk's own creep at that scale
    let own = walk_slide(1.0, false);
    for k in [0.5f32, 0.75, 1.5, 2.0] {
        let (plain, warped) = (walk_slide(k, false), walk_slide(k, true));
        eprintln!(
            "x{k}: a planted foot slides {:.1} cm plain, {:.1} warped ({:.1} at the walk's own speed)",
            plain * 100.0,
            warped * 100.0,
            own * 100.0
        );
        assert!(plain > own + 0.005, "x{k}: plain {plain} m against the walk's own {own}: the case tests nothing");
        // (the walk's own creep along its travel is part of its stride, so
        // the warp scales it with the stride: at twice the stride, twice)
        assert!(
            warped <= own * k.max(1.0) + 0.005,
            "x{k}: a planted foot slides {warped} m with stride warping ({own} at the walk's speed)"
        );
    }
    // bad input
    use posewarp::gait::stride_warp;
    use posewarp::skeleton::ModelTransform;
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let (mut rot, mut scratch) =
        (vec![Quat::IDENTITY; n], vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n]);
    for (scale, ahead) in
        [(2.5, Vec3::Z), (0.4, Vec3::Z), (f32::NAN, Vec3::Z), (1.0, Vec3::new(0.0, 0.0, 2.0)), (1.0, Vec3::NAN)]
    {
        assert!(stride_warp(&skel, &legs, ahead, scale, &mut rot, None, &mut scratch).is_err(), "{scale} {ahead}");
    }
    assert!(stride_warp(&skel, &legs, Vec3::Z, 1.0, &mut rot[1..], None, &mut scratch).is_err());
}

#[test]
fn the_frame_call_warps_planted_legs_and_leaves_swinging_ones_the_blends() {
    // outside the cycles' speeds a leg whose stance is 0 keeps the blend's
    // own knee (scaled, a run's swinging foot kicked back behind the pelvis
    // lies out of reach, and the IK straightened the knee the run bends
    // about 80 degrees there), and a planted leg is warped: its ankle
    // moves back under the body at the game's speed, not the blend's
    use posewarp::gait::GaitFrame;
    use posewarp::skeleton::ModelTransform;
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let s: Vec<f32> = gait.speeds().collect();
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let bend = |j: &[Vec3], l: &Leg| (j[l.knee] - j[l.hip]).angle_between(j[l.ankle] - j[l.knee]);
    let zero = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    for speed in [0.5 * s[0], 0.8 * s[0], 1.5 * s[1], 2.0 * s[1]] {
        let mut ctx = gait.context();
        let (mut out, mut bare, mut m) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![zero; n]);
        let (mut jo, mut jb) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
        let (mut phase, dt) = (0.0f32, 1.0 / 120.0);
        let (mut swing_off, mut swung, mut planted_ratio) = (0.0f32, 0usize, Vec::new());
        let mut last: Option<(Vec<Vec3>, Vec<Vec3>)> = None;
        for _ in 0..240 {
            let frame = GaitFrame { phase, dt, speed, ahead: gait.direction(), style: None };
            let done = gait.frame_in(&frame, &mut ctx, None, &mut out).unwrap();
            assert!(done.scale != 1.0 && done.rate != 1.0, "{speed}: not outside the cycles' speeds");
            let w = [done.weights[0], done.weights[1]];
            gait.evaluate_in(phase, &w, &mut ctx, &mut bare).unwrap();
            skel.joint_positions_from(&out, done.root, &mut m, &mut jo).unwrap();
            skel.joint_positions_from(&bare, done.root, &mut m, &mut jb).unwrap();
            for (l, leg) in legs.iter().enumerate() {
                let stance = gait.stance(l, phase, &w).unwrap();
                if stance == 0.0 {
                    swing_off = swing_off.max((bend(&jo, leg) - bend(&jb, leg)).abs());
                    swung += 1;
                } else if stance == 1.0
                    && let Some((po, pb)) = &last
                {
                    // a planted ankle's motion along travel against the blend's own
                    let along = |now: &[Vec3], was: &[Vec3]| (now[leg.ankle] - was[leg.ankle]).dot(gait.direction());
                    let own = along(&jb, pb);
                    if own.abs() > 1e-4 {
                        planted_ratio.push(along(&jo, po) / own);
                    }
                }
            }
            last = Some((jo.clone(), jb.clone()));
            phase = done.next_phase;
        }
        assert!(swung > 20, "{speed}: {swung} swinging leg-frames");
        assert!(swing_off < 1e-4, "{speed}: a swinging knee {swing_off} rad off the blend's");
        // planted ankles move back by the stride scale times the blend's (the
        // cadence's share of the speed is in the phase): the median ratio
        planted_ratio.sort_by(f32::total_cmp);
        let median = planted_ratio[planted_ratio.len() / 2];
        // (the square root of the speed over the nearest cycle's)
        let stride = (speed / if speed > s[1] { s[1] } else { s[0] }).sqrt();
        eprintln!(
            "{speed:.2} m/s: swinging knees within {swing_off:.1e} rad of the blend's, planted ankles {median:.3} x its motion (stride {stride:.3})"
        );
        assert!(
            (median - stride).abs() < 0.05 * stride,
            "{speed}: planted ankles move {median} x the blend's, the stride is {stride}"
        );
    }
}

#[test]
fn a_style_layer_goes_on_top_by_the_gait_s_phase() {
    // (#28, 2) the style layer (built on the slowest cycle, the walk) as an
    // additive pose at the walk's time for the gait's phase, put on the
    // blend: with the walk alone it is the layer itself (the additive's
    // contract), at every phase; on a blend it keeps the legs in step
    use posewarp::layer::{Layer, LayerConfig, LiveWalk, apply_additive};
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::default()).unwrap();
    let n = skel.bone_count();
    let (mut ctx, mut blend, mut add, mut direct) =
        (gait.context(), vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let mut worst = 0.0f32;
    for k in 0..97 {
        let phase = k as f32 / 97.0;
        let t = gait.cycle_time(0, phase).unwrap();
        gait.evaluate_in(phase, &[1.0, 0.0], &mut ctx, &mut blend).unwrap();
        layer.evaluate_additive(t, &[1.0], None, &mut add).unwrap();
        apply_additive(&mut blend, &add).unwrap();
        layer.evaluate(t, &[1.0], None, &mut direct).unwrap();
        for (a, b) in blend.iter().zip(&direct) {
            // (2 atan2(|a - b|, |a + b|), b in a's hemisphere: exact near 0, where acos is not)
            let b = if a.dot(*b) < 0.0 { -*b } else { *b };
            worst = worst.max(2.0 * (*a - b).length().atan2((*a + b).length()));
        }
        // and on a 50/50 blend the additive goes on by the same phase
        gait.evaluate_in(phase, &[0.5, 0.5], &mut ctx, &mut blend).unwrap();
        apply_additive(&mut blend, &add).unwrap();
        assert!(blend.iter().all(|q| (q.length() - 1.0).abs() < 1e-5));
    }
    assert!(worst < 1e-5, "the walk alone with the style on top is {worst} rad from the layer");
}

/// The angle between two rotations (q and -q are one), exact near 0.
fn turn(a: Quat, b: Quat) -> f32 {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    2.0 * (a - b).length().atan2((a + b).length())
}

#[test]
fn no_bone_spikes_as_the_speed_changes_every_frame() {
    // (#28, done-when) the quality corpus's spike: a bone turning in a frame
    // more than 1.25 x the fastest of its inputs plus 2e-3 rad; the inputs
    // here are each cycle's own turn between its times at the two frames
    // and the change of weight times the angle between the cycles. A speed
    // drawn anew every frame by a seeded generator, half the walk's to
    // twice the run's, at 60 and 240 Hz.
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let s: Vec<f32> = gait.speeds().collect();
    let n = skel.bone_count();
    let mut ctx = gait.context();
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    for rate in [60.0f32, 240.0] {
        let (mut phase, dt) = (0.0f32, 1.0 / rate);
        // the last frame's output, each cycle's rotations and the weights
        type Frame = (Vec<Quat>, [Vec<Quat>; 2], [f32; 2]);
        let mut prev: Option<Frame> = None;
        let mut worst = (0.0f32, 0usize, 0usize);
        for f in 0..(4.0 * rate) as usize {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let u = (seed >> 40) as f32 / (1u64 << 24) as f32;
            // a slowly wandering speed plus a per-frame jitter of 5 %
            let base = 0.5 * s[0] + (2.0 * s[1] - 0.5 * s[0]) * (0.5 + 0.5 * (f as f32 * dt * 0.7).sin());
            let speed = base * (0.95 + 0.1 * u);
            let mut w = [0.0f32; 2];
            gait.weights_for_speed(speed, &mut w).unwrap();
            let mut out = vec![Quat::IDENTITY; n];
            gait.evaluate_in(phase, &w, &mut ctx, &mut out).unwrap();
            let mut cyc = [vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]];
            walk.rotations(gait.cycle_time(0, phase).unwrap(), &mut cyc[0]).unwrap();
            run.rotations(gait.cycle_time(1, phase).unwrap(), &mut cyc[1]).unwrap();
            if let Some((po, pc, pw)) = &prev {
                for b in 0..n {
                    let inputs = turn(pc[0][b], cyc[0][b])
                        .max(turn(pc[1][b], cyc[1][b]))
                        .max((w[1] - pw[1]).abs() * turn(cyc[0][b], cyc[1][b]));
                    let bound = 1.25 * inputs + 2e-3 * 60.0 / rate;
                    let got = turn(po[b], out[b]);
                    if got - bound > worst.0 {
                        worst = (got - bound, b, f);
                    }
                }
            }
            phase = gait.advance(phase, dt, &w).unwrap();
            prev = Some((out, cyc, w));
        }
        assert!(
            worst.0 <= 0.0,
            "at {rate} Hz bone {} turned {} rad past its bound at frame {}",
            worst.1,
            worst.0,
            worst.2
        );
    }
}

#[test]
fn one_frame_call_is_the_pieces_in_order() {
    // GaitSet::frame_in (weights for the speed, the blend, the style on top,
    // the stride warped outside the cycles' speeds by each leg's stance, the phase advanced) is
    // bit for bit the calls an engine would make one by one
    use posewarp::gait::{GaitFrame, stride_warp_legs};
    use posewarp::layer::{Layer, LayerConfig, LiveWalk, apply_additive};
    use posewarp::skeleton::ModelTransform;
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let style =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("sad").unwrap()], LayerConfig::default()).unwrap();
    let legs = Leg::find(&skel);
    let s: Vec<f32> = gait.speeds().collect();
    let n = skel.bone_count();
    let ahead = Vec3::new(0.33, 0.0, 0.94).normalize();
    let (mut ctx, mut out, mut by_hand, mut add) =
        (gait.context(), vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    for (k, speed) in [0.4 * s[0], s[0], 0.5 * (s[0] + s[1]), s[1], 1.7 * s[1], 3.0 * s[1]].into_iter().enumerate() {
        let phase = 0.13 * k as f32;
        let frame = GaitFrame { phase, dt: 1.0 / 60.0, speed, ahead, style: Some((&style, &[0.8])) };
        let got = gait.frame_in(&frame, &mut ctx, None, &mut out).unwrap();
        let mut w = [0.0f32; 2];
        gait.weights_for_speed(speed, &mut w).unwrap();
        let mut c2 = gait.context();
        gait.evaluate_in(phase, &w, &mut c2, &mut by_hand).unwrap();
        style.evaluate_additive(gait.cycle_time(0, phase).unwrap(), &[0.8], None, &mut add).unwrap();
        apply_additive(&mut by_hand, &add).unwrap();
        let root = gait.root_position(phase, &w).unwrap();
        // (the cadence and the stride each the square root of the speed's
        // ratio, clamped to 0.25 to 4: written out, not read from the library)
        let ratio = speed / gait.speed(&w).unwrap();
        let scale = ratio.clamp(0.25, 4.0).sqrt();
        if (ratio - 1.0).abs() > 1e-4 {
            // each leg by its stance: planted the whole scale, swinging none
            let scales: Vec<f32> =
                (0..legs.len()).map(|l| 1.0 + (scale - 1.0) * gait.stance(l, phase, &w).unwrap()).collect();
            stride_warp_legs(&skel, &legs, ahead, &scales, &mut by_hand, root, &mut scratch).unwrap();
        }
        assert_eq!(out, by_hand, "speed {speed}");
        let cadence = if (ratio - 1.0).abs() > 1e-4 { scale } else { 1.0 };
        assert_eq!(got.next_phase, gait.advance(phase, 1.0 / 60.0 * cadence, &w).unwrap());
        assert_eq!(got.rate, cadence);
        assert_eq!(&got.weights[..2], &w);
        assert_eq!(got.root, root);
        assert!(
            (got.scale - if speed < s[0] || speed > s[1] { scale } else { 1.0 }).abs() < 1e-6,
            "{speed}: {}",
            got.scale
        );
    }
    // nothing written on an error
    let before = out.clone();
    let bad = GaitFrame { phase: 0.1, dt: f32::NAN, speed: 1.0, ahead, style: None };
    assert!(gait.frame_in(&bad, &mut ctx, None, &mut out).is_err());
    let small =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("sad").unwrap()], LayerConfig::default()).unwrap();
    let _ = small;
    assert_eq!(out, before);
}

/// What the feet do over one speed schedule (#28's done-when figures).
#[derive(Debug, Default, Clone, Copy)]
struct Sweep {
    /// Planted (contact weight 1) horizontal slide of an ankle in the world, m.
    skate: f32,
    /// An ankle below the cycles' lowest, m.
    below: f32,
    /// Low foot-frames moving faster than 0.5 m/s, those of them planted
    /// (contact weight 1), and all foot-frames.
    skating: usize,
    skating_planted: usize,
    frames: usize,
    /// The knee's bend a frame beyond the blend's own, radians.
    knee_added: f32,
    /// A planted ankle above or below the cycles' own ankles at the phase, by the weights, m.
    float: f32,
}

/// The gait's frames at `rate` Hz for `seconds`, the speed `speed_at(frame)`,
/// with the feet pass or without; measured after one second.
fn sweep(
    gait: &GaitSet,
    plant: bool,
    style: Option<(&posewarp::layer::Layer, &[f32])>,
    rate: f32,
    seconds: f32,
    speed_at: &dyn Fn(usize) -> f32,
) -> Sweep {
    use posewarp::gait::{GaitFrame, GaitLocks};
    use posewarp::skeleton::ModelTransform;
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let n = skel.bone_count();
    let ahead = gait.direction();
    let (mut ctx, mut out, mut blend) = (gait.context(), vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let (mut joints, mut input, mut plain) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
    let mut unstyled = vec![Quat::IDENTITY; n];
    // the floor: the cycles' lowest ankle
    let mut floor = f32::INFINITY;
    let cycles = [builtin::walk(), builtin::run()];
    for (c, clip) in cycles.iter().enumerate() {
        for k in 0..=120 {
            let phase = k as f32 / 120.0;
            clip.rotations(gait.cycle_time(c, phase).unwrap(), &mut out).unwrap();
            let root = clip.position(0, gait.cycle_time(c, phase).unwrap()).unwrap();
            skel.joint_positions_from(&out, root, &mut scratch, &mut joints).unwrap();
            for leg in &legs {
                floor = floor.min(joints[leg.ankle].y);
            }
        }
    }
    let bend = |j: &[Vec3], l: usize| {
        let leg = &legs[l];
        (j[leg.knee] - j[leg.hip]).angle_between(j[leg.ankle] - j[leg.knee])
    };
    let (dt, mut phase, mut travelled) = (1.0 / rate, 0.0f32, Vec3::ZERO);
    let mut locks = GaitLocks::default();
    let mut f = Sweep::default();
    // the last frame's input and output joints, and where the output's
    // ankles were in the world
    let mut last: Option<(Vec<Vec3>, Vec<Vec3>, Vec<Vec3>)> = None;
    let mut anchor = vec![None::<Vec3>; legs.len()];
    for k in 0..(seconds * rate) as usize {
        let speed = speed_at(k);
        // where planted ankles stand: each cycle's own ankle at its time for
        // the phase, by the blend's weights; the blend with the style (the
        // knees' input), then with the feet pass
        let bare = GaitFrame { phase, dt, speed, ahead, style: None };
        let w = gait.frame_in(&bare, &mut ctx, None, &mut unstyled).unwrap().weights;
        let mut own = vec![0.0f32; legs.len()];
        for (c, clip) in cycles.iter().enumerate() {
            let t = gait.cycle_time(c, phase).unwrap();
            clip.rotations(t, &mut unstyled).unwrap();
            skel.joint_positions_from(&unstyled, clip.position(0, t).unwrap(), &mut scratch, &mut plain).unwrap();
            for (o, leg) in own.iter_mut().zip(&legs) {
                *o += w[c] / (w[0] + w[1]) * plain[leg.ankle].y;
            }
        }
        let frame = GaitFrame { style, ..bare };
        let done = gait.frame_in(&frame, &mut ctx, None, &mut blend).unwrap();
        let root_in = done.root;
        let done_out = if plant { gait.frame_in(&frame, &mut ctx, Some(&mut locks), &mut out).unwrap() } else { done };
        if !plant {
            out.copy_from_slice(&blend);
        }
        skel.joint_positions_from(&blend, root_in, &mut scratch, &mut input).unwrap();
        skel.joint_positions_from(&out, done_out.root, &mut scratch, &mut joints).unwrap();
        if k as f32 * dt >= 1.0 {
            for (l, leg) in legs.iter().enumerate() {
                let a = joints[leg.ankle] + travelled;
                f.below = f.below.max(floor - a.y);
                f.frames += 1;
                let planted = gait.contact(l, phase, &done.weights[..2]).unwrap() >= 1.0;
                if planted {
                    f.float = f.float.max((joints[leg.ankle].y - own[l]).abs());
                    let at = *anchor[l].get_or_insert(a);
                    f.skate = f.skate.max(((a - at) * Vec3::new(1.0, 0.0, 1.0)).length());
                } else {
                    anchor[l] = None;
                }
                if let Some((pin, pout, world)) = &last {
                    let was = world[l];
                    let v = ((a - was) * Vec3::new(1.0, 0.0, 1.0)).length() / dt;
                    if a.y <= floor + 0.05 && v > 0.5 {
                        f.skating += 1;
                        f.skating_planted += usize::from(planted);
                    }
                    let added = (bend(&joints, l) - bend(pout, l)).abs() - (bend(&input, l) - bend(pin, l)).abs();
                    f.knee_added = f.knee_added.max(added);
                    if std::env::var_os("PW_GAIT_DEBUG").is_some() && plant && added.to_degrees() > 5.0 {
                        let c = gait.contact(l, phase, &done.weights[..2]).unwrap();
                        eprintln!(
                            "  {speed:.2} leg {l} phase {phase:.3} c {c:.2} added {:.1} bend in {:.1} out {:.1}",
                            added.to_degrees(),
                            bend(&input, l).to_degrees(),
                            bend(&joints, l).to_degrees()
                        );
                    }
                }
            }
            let world = legs.iter().map(|leg| joints[leg.ankle] + travelled).collect();
            last = Some((input.clone(), joints.clone(), world));
        }
        travelled += ahead * speed * dt;
        phase = done.next_phase;
    }
    f
}

#[test]
fn the_feet_stay_planted_after_the_blend_over_a_speed_sweep() {
    // (#28, done-when) half the walk's speed to twice the run's: planted
    // feet (the blend's contact at weight 1) do not slide, no foot goes
    // under the floor, no planted frame counts in the foot-skating ratio
    // (the ratio itself is not met: the cycles' own swings stay low and fast,
    // see docs/GAIT.md), at 60 and 240 Hz; each speed held, and a speed
    // jittered every frame
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let s: Vec<f32> = gait.speeds().collect();
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut jitter = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32
    };
    let held: Vec<f32> = (0..=8).map(|k| 0.5 * s[0] + (2.0 * s[1] - 0.5 * s[0]) * k as f32 / 8.0).collect();
    let wander: Vec<f32> = (0..2400).map(|_| jitter()).collect();
    // (planted foot-frames that skate without the pass, over all cases)
    let mut exercised = 0;
    for rate in [60.0f32, 240.0] {
        type SpeedAt = Box<dyn Fn(usize) -> f32>;
        let mut cases: Vec<(String, SpeedAt)> =
            held.iter().map(|&v| (format!("{v:.2} m/s"), Box::new(move |_| v) as SpeedAt)).collect();
        let w = wander.clone();
        let (lo, hi) = (0.5 * s[0], 2.0 * s[1]);
        cases.push((
            "a wandering speed, jittered 5 % a frame".into(),
            Box::new(move |k| {
                let t = k as f32 / rate;
                let base = lo + (hi - lo) * (0.5 + 0.5 * (t * 0.9).sin());
                base * (0.95 + 0.1 * w[k % w.len()])
            }),
        ));
        for (name, speed) in &cases {
            let (plain, planted) =
                (sweep(&gait, false, None, rate, 5.0, speed), sweep(&gait, true, None, rate, 5.0, speed));
            eprintln!(
                "{rate} Hz, {name}: skate {:.2} cm (no pass {:.2}), below {:.2} cm, skating {:.1} % (no pass {:.1} %, planted {} of {}), knee added {:.1} deg a frame",
                planted.skate * 100.0,
                plain.skate * 100.0,
                planted.below * 100.0,
                100.0 * planted.skating as f32 / planted.frames as f32,
                100.0 * plain.skating as f32 / plain.frames as f32,
                plain.skating_planted,
                plain.skating,
                planted.knee_added.to_degrees()
            );
            assert!(planted.skate <= 0.005, "{rate} Hz, {name}: a planted foot slides {} m", planted.skate);
            assert!(planted.below <= 0.001, "{rate} Hz, {name}: a foot {} m under the floor", planted.below);
            exercised += plain.skating_planted;
            assert!(
                planted.skating_planted == 0,
                "{rate} Hz, {name}: {} planted foot-frames skate with the pass",
                planted.skating_planted
            );
        }
    }
    assert!(exercised > 0, "without the pass no planted foot-frame skates: the cases test nothing");
}

#[test]
fn a_cycle_that_never_plants_a_foot_is_aligned_by_its_thighs() {
    // the sync markers are where each foot lands; a cycle whose left foot
    // never stays still (its thigh banking +-29 degrees twice a cycle) has
    // no landing for it, and the set falls back to where each thigh swings
    // furthest: still built, still in step
    use posewarp::clip::{RotationKey, Track};
    use posewarp::feet::{Feet, FeetConfig};
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let legs = Leg::find(&skel);
    let d = run.duration();
    let shaky = posewarp::Clip::new(
        run.tracks()
            .iter()
            .enumerate()
            .map(|(b, t)| Track {
                rotations: t
                    .rotations
                    .iter()
                    .map(|k| {
                        let bank =
                            if b == legs[0].hip { 0.5 * (k.time / d * 4.0 * std::f32::consts::PI).sin() } else { 0.0 };
                        RotationKey { time: k.time, rotation: k.rotation * Quat::from_rotation_z(bank) }
                    })
                    .collect(),
                positions: t.positions.clone(),
            })
            .collect(),
    )
    .unwrap();
    let feet = Feet::new(&skel, &shaky, &legs, FeetConfig::default()).unwrap();
    assert!(feet.contacts(0).is_empty() && !feet.contacts(1).is_empty(), "the case: the left foot never planted");
    let gait = GaitSet::new(&skel, &[&walk, &shaky]).unwrap();
    // in step: the right thigh keeps its swing at 50 %
    let n = skel.bone_count();
    let (mut scratch, mut out) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let sample = |clip: &posewarp::Clip| -> Vec<Vec<Quat>> {
        (0..120)
            .map(|k| {
                let mut r = vec![Quat::IDENTITY; n];
                clip.rotations(clip.duration() * k as f32 / 120.0, &mut r).unwrap();
                r
            })
            .collect()
    };
    let knee = skel.offsets()[legs[1].knee];
    let mean = 0.5 * (swing(&sample(&walk), legs[1].hip, knee) + swing(&sample(&shaky), legs[1].hip, knee));
    let blended: Vec<Vec<Quat>> = (0..120)
        .map(|k| {
            gait.evaluate(k as f32 / 120.0, &[0.5, 0.5], &mut scratch, &mut out).unwrap();
            out.clone()
        })
        .collect();
    let kept = swing(&blended, legs[1].hip, knee) / mean;
    assert!(kept >= 0.9, "the right thigh keeps {:.0} % of its swing", kept * 100.0);
}

#[test]
fn a_style_that_folds_the_legs_keeps_the_blends_feet_on_the_ground() {
    // the crouch as a style on top of the blend folds the legs: planted
    // ankles stand where the cycles' own ankles are at the phase, by the
    // weights (the pelvis comes down), within 0.5 cm, and do not slide; at
    // three speeds and 60 Hz
    use posewarp::layer::{Layer, LayerConfig, LiveWalk};
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let s: Vec<f32> = gait.speeds().collect();
    let crouch =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::default())
            .unwrap();
    for (v, w) in [(0.5 * s[0], 1.0f32), (0.5 * (s[0] + s[1]), 0.6), (1.5 * s[1], 0.3)] {
        let style = Some((&crouch, &[w][..]));
        let (without, with) =
            (sweep(&gait, false, style, 60.0, 5.0, &|_| v), sweep(&gait, true, style, 60.0, 5.0, &|_| v));
        eprintln!(
            "{v:.2} m/s, crouch {w}: planted ankles {:.2} cm off the cycles' own ({:.2} without the pass), skate {:.2} cm, knee added {:.1} deg a frame",
            with.float * 100.0,
            without.float * 100.0,
            with.skate * 100.0,
            with.knee_added.to_degrees()
        );
        assert!(
            without.float > 0.05,
            "{v}: the style lifts the feet by {} m only: the case tests nothing",
            without.float
        );
        assert!(with.float <= 0.005, "{v}: a planted ankle {} m off the cycles' own", with.float);
        assert!(with.skate <= 0.005, "{v}: a planted foot slides {} m", with.skate);
    }
}
