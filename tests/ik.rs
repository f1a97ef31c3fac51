//! The two-bone IK job alone (#25, structure): reach and no reach, soften,
//! weights 0 and 1, the pole on either side, degenerate chains. Checked on
//! the joints the corrections put where, not on the corrections' numbers.

use glam::{Quat, Vec3};
use posewarp::Error;
use posewarp::feet::ik::{TwoBoneIk, TwoBoneIkOutput};

/// The middle and end joints after the corrections.
fn applied(job: &TwoBoneIk, out: &TwoBoneIkOutput) -> (Vec3, Vec3) {
    let mid = job.start + out.start_correction * (job.mid - job.start);
    let end = mid + out.mid_correction * (out.start_correction * (job.end - job.mid));
    (mid, end)
}

/// A leg: hip at 1 m, knee 0.45 below and a little forward, ankle 0.42 below that.
fn leg(target: Vec3) -> TwoBoneIk {
    TwoBoneIk {
        start: Vec3::new(0.0, 1.0, 0.0),
        mid: Vec3::new(0.0, 0.56, 0.08),
        end: Vec3::new(0.0, 0.14, 0.02),
        target,
        pole: Vec3::Z,
        soften: 1.0,
        weight: 1.0,
    }
}

#[test]
fn a_reachable_target_is_reached_with_the_bones_lengths_kept() {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut unit = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32
    };
    let mut checked = 0;
    for _ in 0..500 {
        let target = Vec3::new(unit() - 0.5, unit() * 1.2, unit() - 0.5);
        let job = leg(target);
        let out = job.run().unwrap();
        let (mid, end) = applied(&job, &out);
        let (l1, l2) = ((job.mid - job.start).length(), (job.end - job.mid).length());
        assert!(((mid - job.start).length() - l1).abs() < 1e-5 && ((end - mid).length() - l2).abs() < 1e-5);
        let d = (target - job.start).length();
        if d < l1 + l2 - 1e-3 && d > (l1 - l2).abs() + 1e-3 {
            assert!(out.reached, "{target} is within reach");
            assert!((end - target).length() < 1e-4, "{target}: the end lands {} away", (end - target).length());
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} targets within reach");
}

#[test]
fn an_unreachable_target_stretches_the_chain_towards_it() {
    let job = leg(Vec3::new(0.0, -1.0, 0.3));
    let out = job.run().unwrap();
    assert!(!out.reached);
    let (_, end) = applied(&job, &out);
    let dir = (job.target - job.start).normalize();
    let reach = (job.mid - job.start).length() + (job.end - job.mid).length();
    assert!((end - (job.start + dir * reach)).length() < 1e-4, "the end is not at full stretch along the line: {end}");
}

#[test]
fn soften_eases_the_reach_before_full_stretch() {
    let base = leg(Vec3::ZERO);
    let reach = (base.mid - base.start).length() + (base.end - base.mid).length();
    let mut last = 0.0f32;
    for k in 0..=40 {
        let d = 0.75 + 0.006 * k as f32;
        let job = TwoBoneIk { soften: 0.9, ..leg(Vec3::new(0.0, 1.0 - d, 0.0)) };
        let out = job.run().unwrap();
        let (_, end) = applied(&job, &out);
        let got = (end - job.start).length();
        assert!(got <= d + 1e-5 && got < reach, "at {d}: reaches {got}");
        assert!(got >= last - 1e-6, "the reach shrinks as the target goes further: {got} after {last}");
        if d <= 0.9 * reach {
            assert!(out.reached && (got - d).abs() < 1e-4, "within the soften's share, {d} is reached ({got})");
        }
        last = got;
    }
    assert!(last > 0.9 * reach && last < reach, "the eased reach {last}");
}

#[test]
fn weight_zero_is_no_correction_and_weights_between_blend() {
    let job = leg(Vec3::new(0.1, 0.3, 0.2));
    let none = TwoBoneIk { weight: 0.0, ..job }.run().unwrap();
    assert_eq!((none.start_correction, none.mid_correction), (Quat::IDENTITY, Quat::IDENTITY));
    let full = job.run().unwrap();
    let half = TwoBoneIk { weight: 0.5, ..job }.run().unwrap();
    for (h, f) in [(half.start_correction, full.start_correction), (half.mid_correction, full.mid_correction)] {
        let (a, b) = (Quat::IDENTITY.angle_between(h), Quat::IDENTITY.angle_between(f));
        assert!((a - 0.5 * b).abs() < 0.05 * b.max(1e-3), "half weight turns {a} of {b}");
    }
}

#[test]
fn the_middle_joint_bends_towards_the_pole_on_either_side() {
    for pole in [Vec3::Z, -Vec3::Z, Vec3::X, -Vec3::X] {
        let job = TwoBoneIk { pole, ..leg(Vec3::new(0.05, 0.3, 0.1)) };
        let out = job.run().unwrap();
        let (mid, end) = applied(&job, &out);
        assert!((end - job.target).length() < 1e-4);
        let line = (job.target - job.start).normalize();
        let off = (mid - job.start) - line * (mid - job.start).dot(line);
        let across = pole - line * pole.dot(line);
        assert!(off.dot(across) > 0.0, "pole {pole}: the knee bends to {off}");
    }
}

#[test]
fn degenerate_chains_and_inputs_are_refused_or_safe() {
    let job = leg(Vec3::new(0.0, 0.3, 0.1));
    let bad = [
        (TwoBoneIk { mid: job.start, ..job }, "zero-length first bone"),
        (TwoBoneIk { end: job.mid, ..job }, "zero-length second bone"),
        (TwoBoneIk { pole: Vec3::ZERO, ..job }, "zero pole"),
        (TwoBoneIk { target: Vec3::NAN, ..job }, "NaN target"),
        (TwoBoneIk { soften: 0.0, ..job }, "soften 0"),
        (TwoBoneIk { soften: 1.5, ..job }, "soften 1.5"),
        (TwoBoneIk { weight: -0.1, ..job }, "weight -0.1"),
        (TwoBoneIk { weight: f32::INFINITY, ..job }, "weight inf"),
    ];
    for (j, what) in bad {
        let e = j.run().unwrap_err();
        assert!(
            matches!(
                e,
                Error::InvalidHierarchy { .. }
                    | Error::ZeroRotation { .. }
                    | Error::NonFinite { .. }
                    | Error::InvalidWeight { .. }
            ),
            "{what}: {e}"
        );
        assert!(j.validate().is_err(), "{what}");
    }
    // the target on the first joint, a pole along the line, a straight chain: unit, finite corrections
    let straight = TwoBoneIk { mid: Vec3::new(0.0, 0.55, 0.0), end: Vec3::new(0.0, 0.1, 0.0), ..job };
    for j in [
        TwoBoneIk { target: job.start, ..job },
        TwoBoneIk { pole: job.target - job.start, ..job },
        TwoBoneIk { target: Vec3::new(0.0, 0.3, 0.0), pole: Vec3::Y, ..straight },
        TwoBoneIk { target: Vec3::new(0.0, 0.99, 0.0), ..job },
    ] {
        let out = j.run().unwrap();
        for q in [out.start_correction, out.mid_correction] {
            assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-5, "{j:?}: {q}");
        }
    }
}
