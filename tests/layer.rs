//! The live layer (issue 12): any time, engine weights, per-bone weights,
//! several poses, Euler and quaternion forms.

use crate::common;

use common::angle_between;
use glam::Quat;
use posewarp::layer::{Form, Layer, LayerConfig, LiveWalk, MAX_POSES, mean_rotation};
use posewarp::{Clip, Error, SampleWindow, Source, WarpConfig, Warping, builtin};

fn layer(poses: &[&str], form: Form) -> (Clip, Layer) {
    let walk = builtin::walk();
    let clips: Vec<Clip> = poses.iter().map(|p| builtin::clip(p).unwrap()).collect();
    let refs: Vec<&Clip> = clips.iter().collect();
    let l = Layer::new(LiveWalk::new(&walk).unwrap(), &refs, LayerConfig { form, ..LayerConfig::thesis() }).unwrap();
    (walk, l)
}

fn eval(l: &Layer, t: f32, w: &[f32], mask: Option<&[f32]>) -> Vec<Quat> {
    let mut out = vec![Quat::IDENTITY; l.bone_count()];
    l.evaluate(t, w, mask, &mut out).unwrap();
    out
}

fn worst(a: &[Quat], b: &[Quat]) -> f32 {
    a.iter().zip(b).map(|(x, y)| angle_between(*x, *y)).fold(0.0, f32::max)
}

#[test]
fn at_the_window_samples_a_full_layer_is_the_warped_source_and_an_hour_later_too() {
    let (walk, l) = layer(&["crouch"], Form::Euler);
    let warp = Warping::new(&walk, &builtin::clip("crouch").unwrap(), WarpConfig::default()).unwrap();
    let mut warped = vec![Quat::IDENTITY; 21];
    let d = walk.duration();
    let mut worst_sample = 0.0f32;
    let mut worst_hour = 0.0f32;
    for k in 0..61 {
        let t = 2.0 + k as f32 / 15.0;
        warp.rotations(Source::Warped, t, &mut warped).unwrap();
        let ours = eval(&l, t, &[1.0], None);
        worst_sample = worst_sample.max(worst(&ours, &warped));
        // the same walk phase an hour on: a whole number of cycles later
        let cycles = ((3600.0 - t as f64) / d as f64).round();
        let later = (t as f64 + cycles * d as f64) as f32;
        // an f32 time near 3,600 s holds the phase to 1e-4 s: compare with
        // the time in the window at the phase it holds
        let mut gap = posewarp::math::loop_time(later, d) - posewarp::math::loop_time(t, d);
        if gap > d / 2.0 {
            gap -= d;
        } else if gap < -d / 2.0 {
            gap += d;
        }
        assert!(gap.abs() < 3e-4, "{t}: phase gap {gap}");
        let hour = eval(&l, later, &[1.0], None);
        let same_phase = eval(&l, t + gap, &[1.0], None);
        worst_hour = worst_hour.max(worst(&hour, &same_phase));
    }
    assert!(worst_sample < 1e-5, "layer vs warped source at the samples: {worst_sample} rad");
    assert!(worst_hour < 1e-5, "an hour later vs the same phase in the window: {worst_hour} rad");
}

#[test]
fn weight_zero_is_the_walk_and_weight_one_the_warp() {
    let (walk, l) = layer(&["stoop"], Form::Euler);
    let mut w = vec![Quat::IDENTITY; 21];
    for t in [0.0f32, 0.37, 2.9, 77.123, 3600.5] {
        walk.rotations(t, &mut w).unwrap();
        assert!(worst(&eval(&l, t, &[0.0], None), &w) < 1e-6, "{t}");
    }
    // a mask of zeros on the legs leaves them exactly the walk
    let mut mask = vec![1.0f32; 21];
    mask[13..].fill(0.0);
    let t = 4.2;
    walk.rotations(t, &mut w).unwrap();
    let masked = eval(&l, t, &[1.0], Some(&mask));
    let full = eval(&l, t, &[1.0], None);
    assert!(worst(&masked[13..], &w[13..]) < 1e-6);
    assert!(worst(&masked[..13], &full[..13]) < 1e-6);
    assert!(worst(&full, &w) > 0.05, "the stoop changes the walk");
}

#[test]
fn weights_past_one_and_below_zero_behave_as_documented() {
    for form in [Form::Euler, Form::Quaternion] {
        let (walk, l) = layer(&["sad"], form);
        let mut a = vec![Quat::IDENTITY; 21];
        let t = 3.3;
        walk.rotations(t, &mut a).unwrap();
        let full = eval(&l, t, &[1.0], None);
        let twice = eval(&l, t, &[2.0], None);
        let inverse = eval(&l, t, &[-1.0], None);
        for b in 0..21 {
            // the LERP of walk and warp, extrapolated: exactly
            for (w, got) in [(2.0f32, twice[b]), (-1.0, inverse[b])] {
                let want = (a[b] * (1.0 - w) + full[b] * w).normalize();
                assert!(angle_between(got, want) < 1e-5, "{form:?} bone {b}: w = {w}");
            }
            // and to first order the shift twice and undone, for small shifts
            let d = a[b].inverse() * full[b];
            if d.angle_between(Quat::IDENTITY) < 0.3 {
                assert!(angle_between(twice[b], a[b] * d * d) < 0.01, "{form:?} bone {b}: w = 2");
                assert!(angle_between(inverse[b], a[b] * d.inverse()) < 0.01, "{form:?} bone {b}: w = -1");
            }
        }
    }
}

#[test]
fn two_poses_at_one_and_zero_are_the_one_pose_warp_and_shifts_add() {
    let (_, one) = layer(&["stoop"], Form::Euler);
    let (walk, two) = layer(&["stoop", "arms_raised"], Form::Euler);
    for t in [0.1f32, 2.5, 4.0, 1000.0] {
        assert!(worst(&eval(&two, t, &[1.0, 0.0], None), &eval(&one, t, &[1.0], None)) < 1e-6);
    }
    // Euler-form shifts add: both poses at 1 against one warp whose pose is
    // the sum of the two shifts (the thesis's definition), to first order
    let (s, a) = (builtin::clip("stoop").unwrap(), builtin::clip("arms_raised").unwrap());
    let ws = Warping::new(&walk, &s, WarpConfig::default()).unwrap();
    let wa = Warping::new(&walk, &a, WarpConfig::default()).unwrap();
    let sum: Vec<Quat> = (0..21)
        .map(|b| {
            let m = ws.source().signals().mean(b);
            let (ps, pa) = (ws.pose_eulers()[b], wa.pose_eulers()[b]);
            posewarp::euler::to_quat(posewarp::Euler {
                pitch: ps.pitch + pa.pitch - m.pitch,
                heading: ps.heading + pa.heading - m.heading,
                bank: ps.bank + pa.bank - m.bank,
            })
        })
        .collect();
    let both = Warping::new(&walk, &Clip::pose(&sum).unwrap(), WarpConfig::default()).unwrap();
    let mut exact = vec![Quat::IDENTITY; 21];
    let mut gap = 0.0f32;
    for k in 0..61 {
        let t = 2.0 + k as f32 / 15.0;
        both.rotations(Source::Warped, t, &mut exact).unwrap();
        gap = gap.max(worst(&eval(&two, t, &[1.0, 1.0], None), &exact));
    }
    // the arms' shift is large (over 1 rad): the product of deltas and the
    // sum of Euler shifts part by second-order terms; stated in docs/LAYER.md
    assert!(gap < 0.15, "two poses at (1, 1) vs the summed shift: {gap} rad");
    eprintln!("Euler form, stoop + arms raised at (1, 1) vs the summed shift: {gap:.4} rad");
}

#[test]
fn the_quaternion_forms_mean_is_the_pose_and_it_differs_from_euler_where_tracks_are_yawed() {
    let walk = builtin::walk();
    let pose = builtin::clip("crouch").unwrap();
    let (_, l) = layer(&["crouch"], Form::Quaternion);
    let w = SampleWindow::default();
    // the mean of the warped walk over the window (hemisphere-aligned) is the pose
    let mut sums = vec![Quat::from_xyzw(0.0, 0.0, 0.0, 0.0); 21];
    let first = eval(&l, w.time_of(0), &[1.0], None);
    for k in 0..61 {
        for (b, q) in eval(&l, w.time_of(k), &[1.0], None).into_iter().enumerate() {
            sums[b] += if q.dot(first[b]) < 0.0 { -q } else { q };
        }
    }
    for (b, sum) in sums.iter().enumerate() {
        let e = angle_between(sum.normalize(), pose.rotation(b, 0.0).unwrap());
        assert!(e < 1e-5, "bone {b}: mean {e} rad from the pose");
    }
    // on the built-in walk the forms agree closely for a pose away from the
    // Euler angles' gimbal lock, and part where the pose is near it: the
    // crouch's thighs are pitched 85 degrees and the walk's thighs bank
    let gap_of = |pose: &str| {
        let (_, lq) = layer(&[pose], Form::Quaternion);
        let (_, le) = layer(&[pose], Form::Euler);
        let mut gap = 0.0f32;
        for k in 0..61 {
            gap = gap.max(worst(&eval(&lq, w.time_of(k), &[1.0], None), &eval(&le, w.time_of(k), &[1.0], None)));
        }
        gap
    };
    let (stoop, crouch) = (gap_of("stoop"), gap_of("crouch"));
    assert!(stoop < 0.03, "built-in walk under the stoop: Euler vs quaternion form {stoop} rad");
    assert!(crouch > 2.0 * stoop, "the crouch's thighs near gimbal lock: {crouch} rad against {stoop}");
    // a walk whose tracks are yawed far from the pose: they part
    let yaw = Quat::from_rotation_y(1.7);
    let yawed = Clip::new(
        walk.tracks()
            .iter()
            .map(|t| posewarp::clip::Track {
                rotations: t
                    .rotations
                    .iter()
                    .map(|k| posewarp::clip::RotationKey { time: k.time, rotation: yaw * k.rotation })
                    .collect(),
                positions: t.positions.clone(),
            })
            .collect(),
    )
    .unwrap();
    let lw = LiveWalk::new(&yawed).unwrap();
    let cfg = |form| LayerConfig { form, ..LayerConfig::thesis() };
    let lq = Layer::new(lw.clone(), &[&pose], cfg(Form::Quaternion)).unwrap();
    let leu = Layer::new(lw, &[&pose], cfg(Form::Euler)).unwrap();
    let mut far = 0.0f32;
    for k in 0..61 {
        far = far.max(worst(&eval(&lq, w.time_of(k), &[1.0], None), &eval(&leu, w.time_of(k), &[1.0], None)));
    }
    assert!(far > 0.2, "yawed tracks: the forms should part, got {far} rad");
    eprintln!(
        "Euler vs quaternion form: built-in walk {stoop:.4} rad (stoop), {crouch:.4} (crouch), tracks yawed 1.7 rad {far:.3} rad"
    );
    let r = mean_rotation(&walk, 13, w).unwrap();
    assert!(r.is_normalized());
}

#[test]
fn a_layer_is_small_and_shares_its_walk() {
    let walk = LiveWalk::new(&builtin::walk()).unwrap();
    let pose = builtin::clip("crouch").unwrap();
    let a = Layer::new(walk.clone(), &[&pose], LayerConfig::thesis()).unwrap();
    let b =
        Layer::new(walk.clone(), &[&pose], LayerConfig { form: Form::Quaternion, ..LayerConfig::thesis() }).unwrap();
    assert!(std::sync::Arc::ptr_eq(a.walk(), b.walk()));
    assert!(a.bytes() <= 24 * 1024, "Euler layer: {} bytes", a.bytes());
    assert!(b.bytes() <= 1024, "quaternion layer: {} bytes", b.bytes());
    eprintln!(
        "21-bone layer: Euler {} bytes, quaternion {} bytes; shared walk {} bytes",
        a.bytes(),
        b.bytes(),
        walk.bytes()
    );
}

#[test]
fn bad_input_gets_a_status_and_nothing_is_written() {
    let walk = LiveWalk::new(&builtin::walk()).unwrap();
    let pose = builtin::clip("sad").unwrap();
    let cfg = LayerConfig::default();
    assert!(matches!(Layer::new(walk.clone(), &[], cfg), Err(Error::CountMismatch { found: 0, .. })));
    let many = vec![&pose; MAX_POSES + 1];
    assert!(matches!(Layer::new(walk.clone(), &many, cfg), Err(Error::TooLarge { .. })));
    let small = Clip::pose(&[Quat::IDENTITY; 3]).unwrap();
    assert!(matches!(Layer::new(walk.clone(), &[&small], cfg), Err(Error::BoneCountMismatch { .. })));
    let l = Layer::new(walk, &[&pose], cfg).unwrap();
    let sentinel = Quat::from_xyzw(7.0, 7.0, 7.0, 7.0);
    let mut out = vec![sentinel; 21];
    let cases: Vec<(posewarp::Result<()>, &str)> = vec![
        (l.evaluate(f32::NAN, &[1.0], None, &mut out), "NaN time"),
        (l.evaluate(1.0, &[f32::INFINITY], None, &mut out), "infinite weight"),
        (l.evaluate(1.0, &[1.0, 1.0], None, &mut out), "two weights, one pose"),
        (l.evaluate(1.0, &[1.0], Some(&[1.0; 20]), &mut out), "20 bone weights"),
        (l.evaluate(1.0, &[1.0], Some(&[f32::NAN; 21]), &mut out), "NaN bone weight"),
    ];
    for (r, what) in cases {
        assert!(r.is_err(), "{what}");
    }
    assert!(out.iter().all(|q| *q == sentinel), "nothing written");
    assert!(matches!(l.evaluate(1.0, &[1.0], None, &mut out[..20]), Err(Error::BufferTooSmall { .. })));
}

// ---- #24: the layer's defects, each against an oracle that does not read the layer

/// One bone pitching +-20 degrees at 1 Hz, keyed at 30 Hz over one second.
fn pitching() -> Clip {
    let keys = (0..=30)
        .map(|k| {
            let t = k as f32 / 30.0;
            posewarp::RotationKey {
                time: t,
                rotation: Quat::from_rotation_x(20f32.to_radians() * (std::f32::consts::TAU * t).sin()),
            }
        })
        .collect();
    Clip::new(vec![posewarp::Track { rotations: keys, positions: vec![] }]).unwrap()
}

fn dq(q: Quat) -> glam::DQuat {
    glam::DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64)
}

#[test]
fn between_phases_the_power_is_of_the_normalised_delta() {
    // (A) the documented blend, in f64: the delta LERPed between the rows
    // around the phase and normalised, then normalise((1 - w) walk + w walk delta)
    let walk = pitching();
    let pose = Clip::pose(&[Quat::from_rotation_y(std::f32::consts::FRAC_PI_2)]).unwrap();
    let window = SampleWindow { start: 2.0, end: 2.4, rate: 5.0 };
    let schedule = posewarp::Schedule { walk1: 2.0, blend1: 2.0, warp: 2.4, blend2: 2.4 };
    let warp = Warping::new(&walk, &pose, WarpConfig { window, schedule, ..WarpConfig::default() }).unwrap();
    let row =
        |k: usize| dq(warp.source().bank().bone_rotations(0)[k].inverse() * warp.result().bank().bone_rotations(0)[k]);
    let l =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], LayerConfig { window: Some(window), form: Form::Euler })
            .unwrap();
    let mut worst = 0.0f64;
    for (t, lo, hi, f) in [(0.70f32, 2, 0, 0.5f64), (0.30, 1, 2, 0.5), (0.05, 0, 1, 0.25)] {
        let (a, mut b) = (row(lo), row(hi));
        if a.dot(b) < 0.0 {
            b = -b;
        }
        let mut d = (a + (b - a) * f).normalize();
        if d.w < 0.0 {
            d = -d;
        }
        let w_t = dq(walk.rotation(0, t).unwrap());
        for w in [2.0f64, 0.5, -1.0] {
            let want = (w_t * (1.0 - w) + (w_t * d) * w).normalize();
            let mut o = [Quat::IDENTITY];
            l.evaluate(t, &[w as f32], None, &mut o).unwrap();
            let got = dq(o[0]);
            let e = 2.0 * (want.conjugate() * got).xyz().length().atan2((want.conjugate() * got).w.abs());
            worst = worst.max(e);
        }
    }
    // before the fix: 0.0067 rad over these cases (the issue measured 0.026 at other settings)
    assert!(worst < 1e-5, "{worst} rad from the documented blend between phases");
}

#[test]
fn a_delta_near_a_half_turn_does_not_spin_between_rows() {
    // (B) heading 180 and bank 40 degrees against a pitching bone: the rows'
    // signs used to alternate, and the LERP between them passed through zero
    let walk = pitching();
    let pose =
        Clip::pose(&[Quat::from_rotation_y(std::f32::consts::PI) * Quat::from_rotation_z(40f32.to_radians())]).unwrap();
    for form in [Form::Euler, Form::Quaternion] {
        let l = Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], LayerConfig { form, ..LayerConfig::default() })
            .unwrap();
        for w in [1.0f32, 0.5, 0.25, 2.0] {
            let (mut prev, mut fastest) = (None::<Quat>, 0.0f32);
            for k in 0..=480 {
                let mut o = [Quat::IDENTITY];
                l.evaluate(k as f32 / 240.0, &[w], None, &mut o).unwrap();
                if let Some(p) = prev {
                    fastest = fastest.max(angle_between(p, o[0]));
                }
                prev = Some(o[0]);
            }
            // the walk turns at most 0.009 rad a 240th; before the fix: 2.1 rad in one frame
            assert!(fastest < 0.05, "{form:?} w {w}: {fastest} rad in a 240th of a second");
        }
    }
}

#[test]
fn tracks_keyed_at_different_times_keep_their_keys() {
    // (C) bone 1 keyed at 0, 0.505, 0.51 and 1 s: weight 0 reads the clip,
    // bit for bit, at the keys and between them (it was resampled at 120 Hz)
    let r = |a: f32| Quat::from_rotation_z(a);
    let k = |time: f32, rotation: Quat| posewarp::RotationKey { time, rotation };
    let tracks = vec![
        posewarp::Track { rotations: vec![k(0.0, r(0.0)), k(1.0, r(0.5))], positions: vec![] },
        posewarp::Track {
            rotations: vec![k(0.0, r(0.0)), k(0.505, r(0.0)), k(0.51, r(1.2)), k(1.0, r(0.0))],
            positions: vec![],
        },
    ];
    let walk = Clip::new(tracks).unwrap();
    let pose = Clip::pose(&[r(0.3), r(-0.2)]).unwrap();
    let l = Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], LayerConfig::default()).unwrap();
    for t in [0.0f32, 0.25, 0.505, 0.5075, 0.51, 0.75, 1.0, 1.5075, -0.4925] {
        let mut o = [Quat::IDENTITY; 2];
        l.evaluate(t, &[0.0], None, &mut o).unwrap();
        for (b, &q) in o.iter().enumerate() {
            let want = walk.rotation(b, t).unwrap();
            let got = if q.dot(want) < 0.0 { -q } else { q };
            assert!(
                want.to_array().iter().zip(got.to_array()).all(|(x, y)| x.to_bits().abs_diff(y.to_bits()) <= 1),
                "bone {b} at t = {t}: {got} where the clip has {want}"
            );
        }
    }
}

#[test]
fn any_finite_weight_gives_unit_rotations() {
    // (D) the powers were multiplied unnormalised: 16 poses at 1000 gave
    // (0, 0, 0, 0), 8 at 1024 NaN
    let walk = LiveWalk::new(&builtin::walk()).unwrap();
    let names = ["stoop", "crouch", "arms_raised", "sad", "enthusiastic"];
    let poses: Vec<Clip> = (0..16).map(|i| builtin::clip(names[i % 5]).unwrap()).collect();
    let refs: Vec<&Clip> = poses.iter().collect();
    for form in [Form::Euler, Form::Quaternion] {
        let l = Layer::new(walk.clone(), &refs, LayerConfig { form, ..LayerConfig::default() }).unwrap();
        let mask_huge = vec![1e30f32; 16 * 21];
        let cases: [(Vec<f32>, Option<&[f32]>); 6] = [
            (vec![1000.0; 16], None),
            (vec![1024.0; 16], None),
            (vec![-3.0e38; 16], None),
            (vec![f32::MAX; 16], None),
            (vec![1e30; 16], Some(&mask_huge)),
            (vec![4.0; 16], Some(&mask_huge[..])),
        ];
        for (w, mask) in &cases {
            for t in [0.0f32, 0.37, 0.9] {
                let mut o = [Quat::IDENTITY; 21];
                l.evaluate(t, w, *mask, &mut o).unwrap();
                for q in o {
                    assert!(
                        q.is_finite() && (q.length() - 1.0).abs() < 1e-5,
                        "{form:?} w {} mask {}: {q}",
                        w[0],
                        mask.is_some()
                    );
                }
            }
        }
        // and the two loops agree where both apply: just under and just over the fast loop's bound
        let (mut a, mut b) = ([Quat::IDENTITY; 21], [Quat::IDENTITY; 21]);
        l.evaluate(0.3, &[3.999_999; 16], None, &mut a).unwrap();
        l.evaluate(0.3, &[4.000_001; 16], None, &mut b).unwrap();
        assert!(worst(&a, &b) < 1e-3, "{form:?}: the loops part by {}", worst(&a, &b));
    }
}

#[test]
fn a_phase_reads_the_time_a_cycle_fraction_in_and_the_layer_says_what_it_is() {
    // (E) engines keep the phase; (G) the layer's form, window and cycle
    let (walk, l) = layer(&["sad"], Form::Euler);
    let cycle = l.cycle();
    assert_eq!(cycle, walk.duration());
    assert_eq!(l.form(), Form::Euler);
    assert_eq!(l.window(), SampleWindow::default());
    for (phase, same) in [(0.25f32, 0.25f32), (3.25, 0.25), (-0.75, 0.25), (0.999_999_9, 0.999_999_9)] {
        let (mut a, mut b) = ([Quat::IDENTITY; 21], [Quat::IDENTITY; 21]);
        l.evaluate_phase(phase, &[0.7], None, &mut a).unwrap();
        l.evaluate(same * cycle, &[0.7], None, &mut b).unwrap();
        assert_eq!(a, b, "phase {phase}");
    }
    assert!(matches!(
        l.evaluate_phase(f32::NAN, &[1.0], None, &mut [Quat::IDENTITY; 21]),
        Err(Error::NonFinite { .. })
    ));
    // a pose with more than one key is refused, not read at one of them
    assert!(matches!(
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&walk], LayerConfig::default()),
        Err(Error::CountMismatch { expected: 1, .. })
    ));
}

#[test]
fn by_default_a_layer_measures_every_phase_of_a_long_walk() {
    // (F) CMU 01_01 runs 23 s; the original's window measures 2 to 6 s of it
    // and leaves the rest of the loop to a LERP between those ends. The
    // default window is the whole walk: at its samples a full-weight layer is
    // the warp measured over the whole walk.
    let walk = posewarp::io::bvh::load(crate::data::bvh("01_01.bvh")).unwrap().clip;
    let pose = walk.pose_at(10.0).unwrap();
    let live = LiveWalk::new(&walk).unwrap();
    let whole = Layer::new(live.clone(), &[&pose], LayerConfig::default()).unwrap();
    let w = whole.window();
    assert_eq!((w.start, w.end, w.rate), (0.0, walk.duration(), 15.0));
    let schedule = posewarp::Schedule { walk1: w.start, blend1: w.start, warp: w.end, blend2: w.end };
    let warp = Warping::new(&walk, &pose, WarpConfig { window: w, schedule, ..WarpConfig::default() }).unwrap();
    let thesis = Layer::new(live, &[&pose], LayerConfig::thesis()).unwrap();
    let (mut at_samples, mut thesis_apart) = (0.0f32, 0.0f32);
    for k in 0..w.validate().unwrap() {
        let t = w.time_of(k);
        let got = eval(&whole, t, &[1.0], None);
        let old = eval(&thesis, t, &[1.0], None);
        for (b, q) in got.iter().enumerate() {
            let want = warp.rotation(Source::Warped, b, t).unwrap();
            at_samples = at_samples.max(angle_between(*q, want));
            thesis_apart = thesis_apart.max(angle_between(old[b], want));
        }
    }
    assert!(at_samples < 1e-5, "the default layer is {at_samples} rad off the whole-walk warp");
    // what the original's window leaves to interpolation (docs/GUIDE.md has the figure)
    println!("01_01, pose at 10 s: the original's window is up to {thesis_apart} rad off the whole-walk warp");
    assert!(thesis_apart > 0.05, "the two windows agree ({thesis_apart}): the test no longer shows F");
}

#[test]
fn poses_from_other_files_are_matched_by_bone_name() {
    // (G) the layer never saw a skeleton: a pose from a file whose bones come
    // in another order was taken bone for bone. new_named matches by name.
    let skel = builtin::skeleton();
    let walk = builtin::walk();
    let crouch = builtin::clip("crouch").unwrap();
    let n = skel.bone_count();
    // the same skeleton, bones reversed (parents after children are fine for names), and an extra bone
    let order: Vec<usize> = (0..n).rev().collect();
    let mut names: Vec<String> = order.iter().map(|&b| skel.names()[b].clone()).collect();
    names.push("prop".into());
    let other = posewarp::Skeleton::new(names, vec![None; n + 1], vec![glam::Vec3::Y; n + 1]).unwrap();
    let mut rotations: Vec<Quat> = order.iter().map(|&b| crouch.rotation(b, 0.0).unwrap()).collect();
    rotations.push(Quat::from_rotation_x(1.0));
    let reordered = Clip::pose(&rotations).unwrap();
    let live = LiveWalk::new(&walk).unwrap();
    let direct = Layer::new(live.clone(), &[&crouch], LayerConfig::default()).unwrap();
    let named = Layer::new_named(&skel, live.clone(), &[(&other, &reordered)], LayerConfig::default()).unwrap();
    for t in [0.0f32, 0.3, 0.8] {
        assert_eq!(eval(&direct, t, &[0.7], None), eval(&named, t, &[0.7], None), "t = {t}");
    }
    // taken bone for bone, the reordered pose is another pose
    let wrong = Clip::pose(&rotations[..n]).unwrap();
    let naive = Layer::new(live.clone(), &[&wrong], LayerConfig::default()).unwrap();
    assert!(worst(&eval(&direct, 0.3, &[1.0], None), &eval(&naive, 0.3, &[1.0], None)) > 0.1);
    // a pose skeleton without a bone of the walk's: named, never guessed
    let short =
        posewarp::Skeleton::new(skel.names()[1..].to_vec(), vec![None; n - 1], vec![glam::Vec3::Y; n - 1]).unwrap();
    let short_pose = Clip::pose(&vec![Quat::IDENTITY; n - 1]).unwrap();
    match Layer::new_named(&skel, live.clone(), &[(&short, &short_pose)], LayerConfig::default()) {
        Err(Error::UnmatchedBones { names }) => assert_eq!(names, vec![skel.names()[0].clone()]),
        other => panic!("wanted UnmatchedBones, got {other:?}"),
    }
    // a skeleton and its clip that disagree
    assert!(matches!(
        Layer::new_named(&skel, live, &[(&other, &crouch)], LayerConfig::default()),
        Err(Error::BoneCountMismatch { .. })
    ));
}

/// Every bone at 60 Hz over two cycles, at weights 1 and 0.6, bit for bit.
fn frames(l: &Layer) -> Vec<u32> {
    let mut out = Vec::new();
    let poses = l.pose_count();
    for k in 0..(2.2 * 60.0) as usize {
        let t = k as f32 / 60.0;
        for w in [1.0, 0.6] {
            out.extend(eval(l, t, &vec![w; poses], None).iter().flat_map(|q| q.to_array().map(f32::to_bits)));
        }
    }
    out
}

#[test]
fn layers_after_the_first_on_a_walk_share_its_sampling_and_equal_layers_on_a_fresh_walk() {
    // The first Euler-form layer keeps the walk sampled and converted over
    // its window; the layers after it on the same walk read it. Each must be
    // what a layer on a walk nobody built on gives, bit for bit: other poses,
    // several at once, the same window and others, and many threads at once.
    let walk = builtin::walk();
    let thesis = LayerConfig::thesis();
    let whole = LayerConfig { window: None, form: Form::Euler };
    let short = LayerConfig { window: Some(SampleWindow { start: 0.3, end: 0.9, rate: 30.0 }), form: Form::Euler };
    let poses: Vec<Clip> =
        ["stoop", "crouch", "sad", "arms_raised"].iter().map(|n| builtin::clip(n).unwrap()).collect();
    let fresh =
        |ps: &[&Clip], config: LayerConfig| frames(&Layer::new(LiveWalk::new(&walk).unwrap(), ps, config).unwrap());
    let shared = LiveWalk::new(&walk).unwrap();
    Layer::new(shared.clone(), &[&poses[0]], thesis).unwrap();
    let cases: Vec<(Vec<&Clip>, LayerConfig)> = vec![
        (vec![&poses[1]], thesis),
        (vec![&poses[0]], thesis),
        (vec![&poses[2], &poses[3], &poses[1]], thesis),
        (vec![&poses[1]], whole),
        (vec![&poses[3]], short),
        (vec![&poses[2]], LayerConfig { form: Form::Quaternion, ..thesis }),
    ];
    for (k, (ps, config)) in cases.iter().enumerate() {
        let on_shared = frames(&Layer::new(shared.clone(), ps, *config).unwrap());
        assert!(on_shared == fresh(ps, *config), "case {k}: the layer on the shared walk differs");
    }
    // a layer of several poses is each pose's one-pose layer, pose by pose
    let three = Layer::new(shared.clone(), &[&poses[2], &poses[3], &poses[1]], thesis).unwrap();
    let one = Layer::new(shared.clone(), &[&poses[3]], thesis).unwrap();
    for k in 0..30 {
        let t = k as f32 * 0.07;
        assert_eq!(eval(&three, t, &[0.0, 1.0, 0.0], None), eval(&one, t, &[1.0], None), "t = {t}");
    }
    // eight threads building on one fresh walk at once, with two windows
    let walk_once = LiveWalk::new(&walk).unwrap();
    let expect = [fresh(&[&poses[1]], thesis), fresh(&[&poses[1]], whole)];
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|i| {
                let (w, p) = (walk_once.clone(), &poses[1]);
                s.spawn(move || frames(&Layer::new(w, &[p], if i % 2 == 0 { thesis } else { whole }).unwrap()))
            })
            .collect();
        for (i, h) in handles.into_iter().enumerate() {
            assert!(h.join().unwrap() == expect[i % 2], "thread {i}");
        }
    });
}
