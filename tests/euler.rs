//! Quaternion <-> Euler conversion and signal continuity (thesis 4.6, 6.3).

use crate::common;

use std::f32::consts::{FRAC_PI_2, PI};

use common::{Rng, angle_between};
use glam::{EulerRot, Quat};
use posewarp::euler::{Euler, to_euler, to_quat};

#[test]
fn to_quat_is_heading_pitch_bank_in_that_order() {
    // Independent construction: glam's intrinsic Y-X-Z composition.
    let mut rng = Rng(7);
    for _ in 0..1000 {
        let (h, p, b) = (rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI));
        let ours = to_quat(Euler::new(h, p, b));
        let glam = Quat::from_euler(EulerRot::YXZ, h, p, b);
        assert!(angle_between(ours, glam) < 1e-5, "h={h} p={p} b={b}");
        assert!((ours.length() - 1.0).abs() < 1e-5);
    }
}

#[test]
fn round_trip_away_from_gimbal_lock() {
    let mut rng = Rng(11);
    let mut worst = 0.0f32;
    for _ in 0..20_000 {
        let q = rng.quat();
        let e = to_euler(q);
        if e.pitch.abs() > FRAC_PI_2 - 1e-3 {
            continue;
        }
        assert!(e.heading.abs() <= PI && e.bank.abs() <= PI && e.pitch.abs() <= FRAC_PI_2);
        worst = worst.max(angle_between(q, to_quat(e)));
    }
    assert!(worst < 1e-6, "worst round trip error {worst} rad");
}

#[test]
fn round_trip_in_and_near_gimbal_lock() {
    let mut rng = Rng(3);
    for &p in &[FRAC_PI_2, -FRAC_PI_2] {
        for _ in 0..500 {
            let (h, b) = (rng.range(-PI, PI), rng.range(-PI, PI));
            let q = Quat::from_euler(EulerRot::YXZ, h, p, b);
            let e = to_euler(q);
            assert!((e.pitch.abs() - FRAC_PI_2).abs() < 1e-3, "pitch {}", e.pitch);
            // In lock heading and bank share an axis: the rotation must still come back.
            let err = angle_between(q, to_quat(e));
            assert!(err < 1e-3, "h={h} p={p} b={b}: error {err}");
        }
    }
    // Just off the lock: the general branch keeps accuracy (f64 inside).
    for k in 1..6 {
        let p = FRAC_PI_2 - 10f32.powi(-k);
        let q = Quat::from_euler(EulerRot::YXZ, 0.7, p, -0.4);
        assert!(angle_between(q, to_quat(to_euler(q))) < 1e-5, "p = pi/2 - 1e-{k}");
    }
}

#[test]
fn alternate_triple_is_the_same_rotation() {
    let mut rng = Rng(5);
    for _ in 0..1000 {
        let e = Euler::new(rng.range(-PI, PI), rng.range(-FRAC_PI_2, FRAC_PI_2), rng.range(-PI, PI));
        assert!(angle_between(to_quat(e), to_quat(e.alternate())) < 1e-5);
        let r = Euler::new(rng.range(-9.0, 9.0), rng.range(-9.0, 9.0), rng.range(-9.0, 9.0));
        let n = e.nearest_to(r);
        assert!(angle_between(to_quat(e), to_quat(n)) < 1e-4);
    }
}

#[test]
fn signals_are_continuous_through_pi_and_gimbal_lock() {
    use posewarp::{Clip, RotationKey, SampleBank, SampleWindow, Signals, Track};
    // A bone spinning twice about y (heading passes +-pi), and one pitching
    // through +90 degrees, where the canonical triple jumps.
    let spin: Vec<RotationKey> = (0..=16)
        .map(|k| RotationKey { time: k as f32 * 0.25, rotation: Quat::from_rotation_y(k as f32 * PI / 4.0) })
        .collect();
    let over: Vec<RotationKey> = (0..=16)
        .map(|k| RotationKey {
            time: k as f32 * 0.25,
            rotation: Quat::from_euler(EulerRot::YXZ, 0.3, k as f32 * 0.2, 0.2),
        })
        .collect();
    let clip =
        Clip::new(vec![Track { rotations: spin, positions: vec![] }, Track { rotations: over, positions: vec![] }])
            .unwrap();
    let bank = SampleBank::sample(&clip, SampleWindow { start: 0.0, end: 4.0, rate: 30.0 }).unwrap();
    let signals = Signals::from_bank(&bank);
    for bone in 0..2 {
        for c in posewarp::Channel::ALL {
            let v = signals.channel(bone, c);
            for w in v.windows(2) {
                assert!((w[1] - w[0]).abs() < 0.2, "bone {bone} {c:?} jumps {} -> {}", w[0], w[1]);
            }
        }
        // and every sample still is the sampled rotation
        for s in 0..bank.sample_count() {
            let q = bank.bone_rotations(bone)[s];
            assert!(angle_between(q, to_quat(signals.euler(bone, s))) < 1e-4);
        }
    }
    // the spinning bone's heading covers two whole turns
    let h = signals.channel(0, posewarp::Channel::Heading);
    assert!((h[h.len() - 1] - h[0] - 4.0 * PI).abs() < 1e-3, "{} .. {}", h[0], h[h.len() - 1]);
}

/// A one-bone walk over the default window whose pitch rises to `peak` (in
/// the middle sample, exactly on a sample time) and falls back, with heading
/// and bank turning all the while; and a pose.
fn through_the_pole(peak: f32) -> (posewarp::Clip, posewarp::Clip) {
    use posewarp::clip::{Clip, RotationKey, Track};
    use posewarp::euler::to_quat;
    let keys: Vec<RotationKey> = (0..91)
        .map(|k| {
            let u = (k as f32 - 45.0) / 45.0; // -1 .. 1, 0 at key 45 = t 3.0 s
            let pitch = if k == 45 { peak } else { peak.signum() * (peak.abs() - 0.6 * u * u) };
            let e = Euler { pitch, heading: 0.3 + 0.5 * u, bank: -0.2 + 0.4 * u * u };
            RotationKey { time: k as f32 / 15.0, rotation: to_quat(e) }
        })
        .collect();
    let walk = Clip::new(vec![Track { rotations: keys, positions: Vec::new() }]).unwrap();
    let pose = Clip::pose(&[to_quat(Euler { pitch: 0.9, heading: 0.4, bank: 0.1 })]).unwrap();
    (walk, pose)
}

#[test]
fn a_sample_exactly_in_gimbal_lock_continues_its_neighbours() {
    use posewarp::{Source, WarpConfig, Warping};
    let half_pi = std::f32::consts::FRAC_PI_2;
    for sign in [1.0f32, -1.0] {
        let (locked, pose) = through_the_pole(sign * half_pi);
        let (tilted, _) = through_the_pole(sign * (half_pi - 1e-4));
        // the middle sample is in lock (t = 3.0 s is sample 15 of the default window)
        let cfg = WarpConfig {
            window: posewarp::SampleWindow { start: 2.0, end: 4.0, rate: 15.0 },
            schedule: posewarp::Schedule { walk1: 2.0, blend1: 2.5, warp: 3.5, blend2: 4.0 },
            ..WarpConfig::default()
        };
        let a = Warping::new(&locked, &pose, cfg).unwrap();
        let b = Warping::new(&tilted, &pose, cfg).unwrap();
        let sig = a.source().signals();
        let e = sig.euler(0, 15);
        assert!((e.pitch.abs() - half_pi).abs() < 1e-6, "sample 15 is in lock: {e:?}");
        let (before, after) = (sig.euler(0, 14), sig.euler(0, 16));
        assert!(
            (e.heading - before.heading).abs() < 0.1 && (e.heading - after.heading).abs() < 0.1,
            "{before:?} {e:?} {after:?}"
        );
        let mut worst = 0.0f32;
        for k in 0..a.result().sample_count() {
            let t = a.result().bank().time_of(k);
            let (qa, qb) = (a.rotation(Source::Warped, 0, t).unwrap(), b.rotation(Source::Warped, 0, t).unwrap());
            worst = worst.max(common::angle_between(qa, qb));
        }
        assert!(
            worst < 1e-3,
            "pitch {}90: locked and tilted warps differ by {worst} rad",
            if sign > 0.0 { "+" } else { "-" }
        );
    }
}

#[test]
fn checked_conversions_refuse_what_has_no_answer() {
    use posewarp::Error;
    use posewarp::euler::{try_to_euler, try_to_quat};
    let q = Quat::from_rotation_y(0.5);
    assert_eq!(try_to_euler(q, "q").unwrap(), to_euler(q));
    assert!(matches!(try_to_euler(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), "q"), Err(Error::ZeroRotation { .. })));
    assert!(matches!(try_to_euler(Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0), "q"), Err(Error::NonFinite { .. })));
    let e = Euler { pitch: 0.1, heading: 0.2, bank: 0.3 };
    assert_eq!(try_to_quat(e, "e").unwrap(), to_quat(e));
    assert!(matches!(try_to_quat(Euler { bank: f32::INFINITY, ..e }, "e"), Err(Error::NonFinite { .. })));
}
