//! The pose warp's promises (thesis 7.4), measured on the built-in walk and every pose.

use crate::common;

use std::f32::consts::{PI, TAU};

use common::angle_between;
use glam::{EulerRot, Quat};
use posewarp::builtin::{self, POSE_NAMES};
use posewarp::{Channel, Source, WarpConfig, Warping};

/// Heading, pitch, bank of `q` by glam's own YXZ decomposition (independent of the library).
fn hpb(q: Quat) -> [f32; 3] {
    let (h, p, b) = q.to_euler(EulerRot::YXZ);
    [h, p, b]
}

fn unwrap_toward(e: [f32; 3], r: [f32; 3]) -> [f32; 3] {
    let mut o = e;
    for i in 0..3 {
        o[i] = e[i] + TAU * ((r[i] - e[i]) / TAU).round();
    }
    o
}

fn l1(a: [f32; 3], b: [f32; 3]) -> f32 {
    (0..3).map(|i| (a[i] - b[i]).abs()).sum()
}

/// The triple for rotation `q` nearest `r`: canonical or `(h+pi, pi-p, b+pi)`, unwrapped.
fn nearest(q: Quat, r: [f32; 3]) -> [f32; 3] {
    let [h, p, b] = hpb(q);
    let a = unwrap_toward([h, p, b], r);
    let c = unwrap_toward([h + PI, PI - p, b + PI], r);
    if l1(a, r) <= l1(c, r) { a } else { c }
}

fn from_hpb(e: [f32; 3]) -> Quat {
    Quat::from_euler(EulerRot::YXZ, e[0], e[1], e[2])
}

#[test]
fn warped_walk_is_the_walk_shifted_onto_every_pose() {
    let walk = builtin::walk();
    let cfg = WarpConfig::default();
    for name in POSE_NAMES {
        let pose = builtin::clip(name).unwrap();
        let warp = Warping::new(&walk, &pose, cfg).unwrap();
        let n = warp.source().sample_count();
        assert_eq!(n, 61, "4 s at 15 Hz");
        let times: Vec<f32> = (0..n).map(|i| 2.0 + i as f32 / 15.0).collect();
        for bone in 0..walk.bone_count() {
            // The walk's signal, decomposed and made continuous here, not by the library.
            let mut sig: Vec<[f32; 3]> = Vec::new();
            for &t in &times {
                let q = walk.rotation(bone, t).unwrap();
                let e = match sig.last() {
                    None => hpb(q),
                    Some(&prev) => nearest(q, prev),
                };
                sig.push(e);
            }
            let mut mean = [0.0f32; 3];
            for e in &sig {
                for c in 0..3 {
                    mean[c] += e[c] / n as f32;
                }
            }
            let target = nearest(pose.rotation(bone, 0.0).unwrap(), mean);
            for (s, &t) in times.iter().enumerate() {
                let mut shifted = sig[s];
                for c in 0..3 {
                    shifted[c] += target[c] - mean[c];
                }
                let got = warp.rotation(Source::Warped, bone, t).unwrap();
                let err = angle_between(got, from_hpb(shifted));
                assert!(err < 1e-4, "{name} bone {bone} sample {s}: {err} rad from walk + (pose - mean)");
            }
        }
        // The library's own signals say the same: warped - walk is constant per
        // channel and the warped mean is the pose's value, which is the pose.
        let (src, res) = (warp.source().signals(), warp.result().signals());
        for bone in 0..walk.bone_count() {
            let pe = warp.pose_eulers()[bone];
            let pose_q = pose.rotation(bone, 0.0).unwrap();
            assert!(angle_between(posewarp::euler::to_quat(pe), pose_q) < 1e-5, "{name} bone {bone}");
            let mean = res.mean(bone);
            for c in Channel::ALL {
                assert!((mean.get(c) - pe.get(c)).abs() < 1e-4, "{name} bone {bone} {c:?} mean");
                let (a, b) = (src.channel(bone, c), res.channel(bone, c));
                let d0 = b[0] - a[0];
                for s in 0..n {
                    assert!((b[s] - a[s] - d0).abs() < 1e-4, "{name} bone {bone} {c:?} sample {s}");
                }
            }
        }
    }
}

#[test]
fn the_warp_keeps_the_walk_moving() {
    // A shift keeps the whole swing: the thigh's pitch range is unchanged.
    let walk = builtin::walk();
    let pose = builtin::clip("crouch").unwrap();
    let warp = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();
    let thigh = 13;
    let range = |v: &[f32]| v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min);
    let a = range(warp.source().signals().channel(thigh, Channel::Pitch));
    let b = range(warp.result().signals().channel(thigh, Channel::Pitch));
    assert!(a > 0.5, "the walk's thigh swings ({a} rad)");
    assert!((a - b).abs() < 1e-4);
}

#[test]
fn outside_the_schedule_the_output_is_the_walk() {
    let walk = builtin::walk();
    for name in POSE_NAMES {
        let warp = Warping::new(&walk, &builtin::clip(name).unwrap(), WarpConfig::default()).unwrap();
        let mut t = -1.0f32;
        while t < 12.0 {
            if !(2.0..6.0).contains(&t) {
                for bone in 0..walk.bone_count() {
                    let got = warp.rotation(Source::Blended, bone, t).unwrap();
                    let want = walk.rotation(bone, t).unwrap();
                    assert!(angle_between(got, want) < 1e-6, "{name} bone {bone} t {t}");
                }
            }
            t += 0.0137;
        }
    }
}

#[test]
fn between_the_ramps_the_output_is_the_warp() {
    let walk = builtin::walk();
    let warp = Warping::new(&walk, &builtin::clip("stoop").unwrap(), WarpConfig::default()).unwrap();
    let mut t = 3.5f32;
    while t < 4.5 {
        for bone in 0..walk.bone_count() {
            let a = warp.rotation(Source::Blended, bone, t).unwrap();
            let b = warp.rotation(Source::Warped, bone, t).unwrap();
            assert!(angle_between(a, b) < 1e-6);
        }
        t += 0.01;
    }
    // and the warp really is different from the walk there
    let spine_diff = angle_between(warp.rotation(Source::Blended, 1, 4.0).unwrap(), walk.rotation(1, 4.0).unwrap());
    assert!(spine_diff > 0.4, "stoop bends the spine ({spine_diff} rad)");
}

#[test]
fn no_bone_jumps_across_the_schedule() {
    let walk = builtin::walk();
    for name in POSE_NAMES {
        let warp = Warping::new(&walk, &builtin::clip(name).unwrap(), WarpConfig::default()).unwrap();
        let bones = walk.bone_count();
        let mut prev = vec![Quat::IDENTITY; bones];
        let mut cur = vec![Quat::IDENTITY; bones];
        warp.rotations(Source::Blended, 1.9, &mut prev).unwrap();
        let mut worst = 0.0f32;
        for step in 1..=4200 {
            let t = 1.9 + step as f32 * 0.001;
            warp.rotations(Source::Blended, t, &mut cur).unwrap();
            for b in 0..bones {
                let d = angle_between(prev[b], cur[b]);
                worst = worst.max(d);
                assert!(d < 0.01, "{name} bone {b} jumps {d} rad at t = {t}");
            }
            std::mem::swap(&mut prev, &mut cur);
        }
        assert!(worst > 1e-4, "the motion moves at all");
    }
}

#[test]
fn all_bones_call_matches_per_bone_getters() {
    let walk = builtin::walk();
    let warp = Warping::new(&walk, &builtin::clip("sad").unwrap(), WarpConfig::default()).unwrap();
    let mut all = vec![Quat::IDENTITY; walk.bone_count()];
    let mut pos = vec![glam::Vec3::ZERO; walk.bone_count()];
    for src in [Source::Sampled, Source::Warped, Source::Blended] {
        for &t in &[0.3f32, 2.71, 3.9, 5.2, 7.7] {
            warp.rotations(src, t, &mut all).unwrap();
            warp.positions(src, t, &mut pos).unwrap();
            for b in 0..walk.bone_count() {
                assert_eq!(all[b], warp.rotation(src, b, t).unwrap());
                assert_eq!(pos[b], warp.position(src, b, t).unwrap());
            }
        }
    }
}

#[test]
fn sampled_source_is_the_walk_on_the_grid() {
    let walk = builtin::walk();
    let warp = Warping::new(&walk, &builtin::clip("sad").unwrap(), WarpConfig::default()).unwrap();
    for i in 0..61 {
        let t = 2.0 + i as f32 / 15.0;
        for b in 0..walk.bone_count() {
            let a = warp.rotation(Source::Sampled, b, t).unwrap();
            assert!(angle_between(a, walk.rotation(b, t).unwrap()) < 1e-5);
        }
        let p = warp.position(Source::Sampled, 0, t).unwrap();
        assert!((p - walk.position(0, t).unwrap().unwrap()).length() < 1e-5);
    }
}

#[test]
fn bad_configurations_are_rejected() {
    use posewarp::{Error, SampleWindow, Schedule};
    let walk = builtin::walk();
    let pose = builtin::clip("stoop").unwrap();
    let with = |f: &dyn Fn(&mut WarpConfig)| {
        let mut c = WarpConfig::default();
        f(&mut c);
        Warping::new(&walk, &pose, c)
    };
    assert!(matches!(with(&|c| c.window.rate = 0.0), Err(Error::InvalidSampleRate { .. })));
    assert!(matches!(with(&|c| c.window.rate = -15.0), Err(Error::InvalidSampleRate { .. })));
    assert!(matches!(with(&|c| c.window.rate = 1000.5), Err(Error::InvalidSampleRate { .. })));
    assert!(matches!(with(&|c| c.window.rate = f32::NAN), Err(Error::NonFinite { .. })));
    assert!(matches!(with(&|c| c.window.end = 2.0), Err(Error::InvalidWindow { .. })));
    assert!(matches!(with(&|c| c.window.start = f32::INFINITY), Err(Error::NonFinite { .. })));
    assert!(matches!(with(&|c| c.schedule.blend1 = 1.9), Err(Error::InvalidSchedule { .. })));
    assert!(matches!(with(&|c| c.schedule.warp = 3.0), Err(Error::InvalidSchedule { .. })));
    assert!(matches!(with(&|c| c.schedule.blend2 = 7.0), Err(Error::InvalidSchedule { .. })));
    assert!(matches!(with(&|c| c.schedule.walk1 = f32::NAN), Err(Error::NonFinite { .. })));
    // absurd: 1 kHz over an hour is 3.6 M samples per bone
    let huge = WarpConfig {
        window: SampleWindow { start: 0.0, end: 3600.0, rate: 1000.0 },
        schedule: Schedule { walk1: 0.0, blend1: 1.0, warp: 2.0, blend2: 3.0 },

        ..Default::default()
    };
    assert!(matches!(Warping::new(&walk, &pose, huge), Err(Error::TooLarge { .. })));
    let short = posewarp::Clip::pose(&[Quat::IDENTITY; 3]).unwrap();
    assert!(matches!(
        Warping::new(&walk, &short, WarpConfig::default()),
        Err(Error::BoneCountMismatch { expected: 21, found: 3 })
    ));
    let warp = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();
    assert!(matches!(warp.rotation(Source::Warped, 21, 3.0), Err(Error::IndexOutOfRange { .. })));
    assert!(matches!(warp.rotation(Source::Warped, 0, f32::NAN), Err(Error::NonFinite { .. })));
    let mut short_buf = vec![Quat::IDENTITY; 20];
    assert!(matches!(
        warp.rotations(Source::Blended, 3.0, &mut short_buf),
        Err(Error::BufferTooSmall { needed: 21, provided: 20 })
    ));
}

#[test]
fn the_7_3_method_time_warps_then_shifts() {
    let walk = builtin::walk();
    let pose = builtin::clip("crouch").unwrap();
    let cfg = WarpConfig { method: posewarp::Method::TimeWarpThenShift, ..Default::default() };
    let warp = Warping::new(&walk, &pose, cfg).unwrap();
    let shift = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();
    // still centred on the pose
    for bone in 0..walk.bone_count() {
        let (m, pe) = (warp.result().signals().mean(bone), warp.pose_eulers()[bone]);
        for c in Channel::ALL {
            assert!((m.get(c) - pe.get(c)).abs() < 1e-4, "bone {bone} {c:?}");
        }
    }
    // but its timing differs from the plain shift somewhere
    let differs = (0..walk.bone_count()).any(|b| {
        let (x, y) =
            (warp.result().signals().channel(b, Channel::Pitch), shift.result().signals().channel(b, Channel::Pitch));
        x.iter().zip(y).any(|(p, q)| (p - q).abs() > 1e-3)
    });
    assert!(differs, "the time warp changed the walk's timing");
    let bad = WarpConfig {
        method: posewarp::Method::TimeWarpThenShift,
        timewarp: posewarp::timewarp::WorkParams { cs: 2.0, ..Default::default() },
        ..Default::default()
    };
    assert!(matches!(Warping::new(&walk, &pose, bad), Err(posewarp::Error::InvalidWeight { .. })));
}

#[test]
fn zero_length_ramps_are_steps_as_documented() {
    let s = posewarp::Schedule { walk1: 3.0, blend1: 3.0, warp: 5.0, blend2: 5.0 };
    assert_eq!(s.weight(2.999), 0.0);
    assert_eq!(s.weight(3.0), 1.0, "walk1 == blend1: full weight from walk1");
    assert_eq!(s.weight(4.999), 1.0);
    assert_eq!(s.weight(5.0), 0.0, "warp == blend2: back to the walk from warp");
    let all = posewarp::Schedule { walk1: 4.0, blend1: 4.0, warp: 4.0, blend2: 4.0 };
    assert!([3.9, 4.0, 4.1].iter().all(|&t| all.weight(t) == 0.0), "a zero-length schedule never warps");
}

#[test]
fn a_bone_range_past_the_end_fails_without_overflow() {
    let warp = Warping::new(&builtin::walk(), &builtin::clip("sad").unwrap(), WarpConfig::default()).unwrap();
    let mut out = [Quat::IDENTITY; 4];
    for first in [18, 21, usize::MAX - 2, usize::MAX] {
        let e = warp.rotations_range(Source::Warped, 3.0, first, &mut out).unwrap_err();
        assert!(matches!(e, posewarp::Error::IndexOutOfRange { what: "bone", len: 21, .. }), "{first}: {e}");
        assert!(out.iter().all(|q| *q == Quat::IDENTITY), "nothing written on failure");
    }
    // the pass band on a window too short to filter fails for a range as for one bone
    let cfg = WarpConfig {
        window: posewarp::SampleWindow { start: 2.0, end: 2.2, rate: 15.0 },
        schedule: posewarp::Schedule { walk1: 2.0, blend1: 2.05, warp: 2.1, blend2: 2.2 },
        ..WarpConfig::default()
    };
    let short = Warping::new(&builtin::walk(), &builtin::clip("sad").unwrap(), cfg).unwrap();
    let one = short.rotation(Source::PassBand, 0, 2.1).unwrap_err();
    let range = short.rotations_range(Source::PassBand, 2.1, 0, &mut out).unwrap_err();
    assert_eq!(one, range);
    assert!(matches!(range, posewarp::Error::TooShort { samples: 4, .. }));
}
