//! Differential tests: the library's legacy mode against a transcription of
//! the thesis's own C++ (tests/legacy), stage by stage, on the built-in clips,
//! the CMU captures in Debian's assimp-testmodels, and random clips.

use crate::common;
use crate::data;

use common::legacy_clip::clip_data;
use common::{Rng, angle_between};
use glam::Quat;
use posewarp::filter::{EdgeRule, FilterBank};
use posewarp::legacy::{self, Conversion};
use posewarp::{
    Channel, Clip, Error, Mode, MorphData, SampleBank, SampleWindow, Signals, Source, WarpConfig, Warping, builtin,
};
use posewarp_legacy as orig;

fn q(k: &orig::RotKey) -> Quat {
    Quat::from_xyzw(k.x, k.y, k.z, k.w)
}

/// Within 1e-5, relative where values are large.
fn close(a: f32, b: f32) -> bool {
    close_to(a, b, 1e-5)
}

fn close_to(a: f32, b: f32, tol: f32) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

/// Compares our signals with the transcription's bone-major x, y, z array.
fn same_signals(ours: &Signals, theirs: &[f32], what: &str) -> f32 {
    same_signals_within(ours, theirs, what, 1e-5)
}

fn same_signals_within(ours: &Signals, theirs: &[f32], what: &str, tol: f32) -> f32 {
    let n = ours.sample_count();
    let mut worst = 0.0f32;
    for bone in 0..ours.bone_count() {
        for (c, ch) in Channel::ALL.iter().enumerate() {
            let v = ours.channel(bone, *ch);
            for s in 0..n {
                let t = theirs[(bone * n + s) * 3 + c];
                worst = worst.max((v[s] - t).abs());
                assert!(close_to(v[s], t, tol), "{what}: bone {bone} {ch:?} sample {s}: ours {} original {t}", v[s]);
            }
        }
    }
    worst
}

/// An 8.8 s walk: the built-in cycle keyed eight times over, so the original's
/// blended-warp table covers its whole search (see RECONSTRUCTION.md).
fn long_walk() -> Clip {
    let w = builtin::walk();
    let tracks = w
        .tracks()
        .iter()
        .map(|t| {
            let mut r = posewarp::Track::default();
            for cycle in 0..8 {
                for (i, k) in t.rotations.iter().enumerate() {
                    if cycle > 0 && i == 0 {
                        continue;
                    }
                    r.rotations.push(posewarp::RotationKey { time: k.time + 1.1 * cycle as f32, rotation: k.rotation });
                }
                for (i, k) in t.positions.iter().enumerate() {
                    if cycle > 0 && i == 0 {
                        continue;
                    }
                    r.positions.push(posewarp::PositionKey { time: k.time + 1.1 * cycle as f32, position: k.position });
                }
            }
            r
        })
        .collect();
    Clip::new(tracks).unwrap()
}

fn cmu(name: &str, seconds: f32) -> Clip {
    posewarp::io::bvh::load(data::bvh(name)).unwrap().clip.range(0.0, seconds).unwrap()
}

fn walks() -> Vec<(String, Clip)> {
    vec![
        ("built-in walk".into(), builtin::walk()),
        ("built-in run".into(), builtin::run()),
        ("8.8 s walk".into(), long_walk()),
        ("CMU 01_01".into(), cmu("01_01.bvh", 9.0)),
        ("CMU Boxing_Toes".into(), cmu("Boxing_Toes.bvh", 9.0)),
    ]
}

#[test]
fn both_euler_conversions_match() {
    let mut rng = Rng(1);
    for _ in 0..5000 {
        let r = rng.quat();
        let k = orig::RotKey { time: 0.0, x: r.x, y: r.y, z: r.z, w: r.w };
        let theirs = orig::convert_to_euler(k);
        let ours = legacy::to_euler(r);
        assert!(close(ours.pitch, theirs.x) && close(ours.heading, theirs.y) && close(ours.bank, theirs.z), "{r:?}");
        let e = orig::Euler3 { x: ours.pitch, y: ours.heading, z: ours.bank };
        let back = q(&orig::convert_to_quaternion(e));
        let mine = posewarp::euler::to_quat(ours);
        for (a, b) in mine.to_array().iter().zip(back.to_array()) {
            assert!(close(*a, b), "convertToQuaternion {mine:?} vs {back:?}");
        }
        // the clean conversion agrees as a rotation, wherever it is
        assert!(angle_between(posewarp::euler::to_quat(posewarp::euler::to_euler(r)), back) < 1e-3);
    }
}

#[test]
fn sampling_get_rotation_and_flip_correction_match() {
    let times: Vec<f32> = (0..40).map(|i| 2.0 + i as f32 * 0.0997).collect();
    for (name, walk) in walks() {
        let pose = builtin_pose_for(&walk);
        let o =
            orig::run_init(&clip_data(&walk), &clip_data(&pose), &times, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
        let bank = SampleBank::sample_in(&walk, SampleWindow::default(), Mode::Legacy).unwrap();
        assert_eq!((o.bones, o.samples), (walk.bone_count(), bank.sample_count()));
        for bone in 0..o.bones {
            for s in 0..o.samples {
                let k = &o.source_samples[bone * o.samples + s];
                assert!((k.time - bank.time_of(s)).abs() < 1e-5, "{name}: sample time");
                let err = angle_between(q(k), bank.bone_rotations(bone)[s]);
                assert!(err < 1e-5, "{name} bone {bone} sample {s}: SampleAnimation differs by {err}");
            }
        }
        let worst = same_signals(&legacy::signals(&bank, Conversion::AnimToEulers), &o.source_euler, &name);
        eprintln!("{name}: convertAnimToEulers within {worst:.1e}");
        // getRotation on the sampled walk
        let warp =
            Warping::new_in(&walk, &pose, WarpConfig { smoothing: 1, ..Default::default() }, Mode::Legacy).unwrap();
        for bone in 0..o.bones {
            for (i, &t) in times.iter().enumerate() {
                let theirs = q(&o.get_rotation[bone * times.len() + i]);
                let ours = warp.rotation(Source::Sampled, bone, t).unwrap();
                assert!(angle_between(ours, theirs) < 1e-5, "{name} getRotation bone {bone} t {t}");
            }
        }
    }
}

/// A pose for `walk`: a frame of the walk itself, bent at every bone.
fn builtin_pose_for(walk: &Clip) -> Clip {
    if walk.bone_count() == 21 {
        return builtin::clip("stoop").unwrap();
    }
    let frame = walk.pose_at(0.5).unwrap();
    let rots: Vec<Quat> =
        (0..walk.bone_count()).map(|b| Quat::from_rotation_x(0.3) * frame.rotation(b, 0.0).unwrap()).collect();
    Clip::pose(&rots).unwrap()
}

#[test]
fn pose_shift_smoothing_and_blended_warp_match() {
    let times: Vec<f32> = (1..60).map(|i| i as f32 * 0.0663).collect(); // inside the original's 4 s search
    for (name, walk) in walks() {
        let mut poses: Vec<Clip> = builtin::POSE_NAMES
            .iter()
            .map(|p| builtin::clip(p).unwrap())
            .filter(|p| p.bone_count() == walk.bone_count())
            .collect();
        if poses.is_empty() {
            poses.push(builtin_pose_for(&walk));
        }
        for pose in &poses {
            let long_enough = walk.duration() * 15.0 >= 61.0;
            let o = orig::run_init(&clip_data(&walk), &clip_data(pose), &[], if long_enough { &times } else { &[] });
            let o = o.unwrap_or_else(|e| panic!("{name}: {e}"));
            let shift_only = Warping::new_in(&walk, pose, WarpConfig { ..Default::default() }, Mode::Legacy).unwrap();
            same_signals(shift_only.result().signals(), &o.result_euler, &format!("{name}: WarpAnimPose"));
            let warp =
                Warping::new_in(&walk, pose, WarpConfig { smoothing: 1, ..Default::default() }, Mode::Legacy).unwrap();
            same_signals(warp.result().signals(), &o.one_pass_euler, &format!("{name}: calculateResultLowPass"));
            for bone in 0..o.bones {
                for s in 0..o.samples {
                    let t = 2.0 + s as f32 / 15.0;
                    let theirs = q(&o.one_pass[bone * o.samples + s]);
                    assert!(angle_between(warp.rotation(Source::Warped, bone, t).unwrap(), theirs) < 1e-5);
                }
            }
            // the blended table, and getBlendedWarpRotation where the original can read it
            let table = warp.legacy_blend_table().unwrap();
            assert_eq!(table.len(), o.table_len, "{name}: table length");
            if long_enough {
                for bone in 0..o.bones {
                    for (i, &t) in times.iter().enumerate() {
                        let theirs = q(&o.blended_rotation[bone * times.len() + i]);
                        let ours = warp.rotation(Source::Blended, bone, t).unwrap();
                        assert!(angle_between(ours, theirs) < 1e-5, "{name} blended bone {bone} t {t}");
                    }
                }
            }
        }
    }
}

#[test]
fn the_time_warp_flow_of_init_matches() {
    // init with its commented-out CSederberg put back (thesis 7.3) against
    // the legacy mode's Method::TimeWarpThenShift.
    let times: Vec<f32> = (1..60).map(|i| i as f32 * 0.0663).collect();
    let mut compared = 0;
    for (name, walk) in walks() {
        let poses: Vec<Clip> = if walk.bone_count() == 21 {
            ["stoop", "sad", "crouch"].iter().map(|p| builtin::clip(p).unwrap()).collect()
        } else {
            vec![builtin_pose_for(&walk)]
        };
        for pose in &poses {
            let long_enough = walk.duration() * 15.0 >= 61.0;
            let blended = if long_enough { &times[..] } else { &[][..] };
            let at: Vec<f32> = (0..40).map(|i| 2.0 + i as f32 * 0.1).collect();
            let o = orig::run_init_timewarp(&clip_data(&walk), &clip_data(pose), &at, blended);
            let config =
                |smoothing| WarpConfig { method: posewarp::Method::TimeWarpThenShift, smoothing, ..Default::default() };
            let ours = Warping::new_in(&walk, pose, config(0), Mode::Legacy);
            let (o, ours) = match (o, ours) {
                (Ok(o), Ok(w)) => (o, w),
                (Err(e), Err(posewarp::Error::LegacyOutOfBounds { .. })) => {
                    eprintln!("{name}: both stop where the original reads past its result ({})", e.what());
                    continue;
                }
                (o, w) => panic!("{name}: original {:?}, ours {:?}", o.map(|_| ()), w.map(|_| ())),
            };
            same_signals(
                ours.result().signals(),
                &o.result_euler,
                &format!("{name}: CSederberg(m_Source, m_BlendedAnim)"),
            );
            for bone in 0..o.bones {
                for (i, &t) in at.iter().enumerate() {
                    let theirs = q(&o.morphed_rotation[bone * at.len() + i]);
                    let mine = ours.rotation(Source::Warped, bone, t).unwrap();
                    assert!(angle_between(mine, theirs) < 1e-5, "{name} getMorphedRotation bone {bone} t {t}");
                }
            }
            let warp = Warping::new_in(&walk, pose, config(1), Mode::Legacy).unwrap();
            same_signals(warp.result().signals(), &o.one_pass_euler, &format!("{name}: calculateResultLowPass"));
            assert_eq!(warp.legacy_blend_table().unwrap().len(), o.table_len);
            for bone in 0..o.bones {
                for (i, &t) in blended.iter().enumerate() {
                    let theirs = q(&o.blended_rotation[bone * blended.len() + i]);
                    let ours = warp.rotation(Source::Blended, bone, t).unwrap();
                    assert!(angle_between(ours, theirs) < 1e-5, "{name} blended bone {bone} t {t}");
                }
            }
            compared += 1;
        }
    }
    assert!(compared >= 4, "only {compared} walk and pose pairs had a result to compare");
}

#[test]
fn the_original_cannot_read_its_blended_warp_for_short_walks() {
    // getBlendedWarpRotation searches m_Source.m_noSamples (61) entries of a
    // table of length * 15 + 1: past its end for walks under 4 s.
    let e = orig::run_init(&clip_data(&builtin::walk()), &clip_data(&builtin::clip("sad").unwrap()), &[], &[3.0])
        .unwrap_err();
    assert!(e.what().contains("getBlendedWarpRotation"), "{}", e.what());
}

#[test]
fn low_pass_band_pass_and_band_sum_match() {
    for (name, walk) in walks() {
        let o = orig::run_filter(&clip_data(&walk)).unwrap();
        let m = MorphData::from_clip_in(&walk, SampleWindow::default(), Mode::Legacy).unwrap();
        let bank = m.filter_bank().unwrap();
        assert_eq!(bank.band_count(), o.bands);
        let per = o.bones * o.samples * 3;
        for k in 0..o.bands {
            let low = bank.low_pass_signals(k).unwrap();
            same_signals(&low, &o.low_pass[k * per..(k + 1) * per], &format!("{name}: low pass {k}"));
            let theirs = &o.band_pass[k * per..(k + 1) * per];
            for bone in 0..o.bones {
                for (c, ch) in Channel::ALL.iter().enumerate() {
                    let v = bank.band(bone, k, *ch).unwrap();
                    for s in 0..o.samples {
                        let t = theirs[(bone * o.samples + s) * 3 + c];
                        assert!(close(v[s], t), "{name} band {k} bone {bone} {ch:?} sample {s}");
                    }
                }
            }
        }
        // eulerSumPassBands counts the lowest band ten times: gains (1, .., 1, 10)
        let mut gains = vec![1.0; o.bands];
        gains[o.bands - 1] = 10.0;
        let sum = bank.sum(&gains).unwrap();
        // (the factor 10 scales the bands' float rounding too: 10 times the tolerance)
        same_signals_within(&sum, &o.sum, &format!("{name}: eulerSumPassBands"), 1e-4);
        // fillQDisplayArray and fillQSignalArray, as rotations
        let flips = sum.to_bank(m.bank(), posewarp::euler::Signs::FillQSignal);
        for bone in 0..o.bones {
            for s in 0..o.samples {
                let ours = flips.bone_rotations(bone)[s];
                assert!(angle_between(ours, q(&o.display[bone * o.samples + s])) < 1e-4, "{name} display");
            }
        }
        // As rotations: three angles each within 1e-5 relative make a rotation
        // within 3e-5 (1 + pi) of the original's.
        let mut worst = 0.0f32;
        for k in 0..o.bands {
            for bone in 0..o.bones {
                for s in 0..o.samples {
                    let t = 2.0 + s as f32 / 15.0;
                    let theirs = q(&o.low_pass_quats[(k * o.bones + bone) * o.samples + s]);
                    let err = angle_between(m.low_pass_rotation(bone, k, t).unwrap(), theirs);
                    worst = worst.max(err);
                    assert!(err < 1.3e-4, "{name} LP quats band {k} bone {bone} sample {s}: {err}");
                }
            }
        }
        eprintln!("{name}: fillQSignalArray rotations within {worst:.1e} rad");
    }
}

/// Random clips with a few bones and keys: legacy mode equals the original.
mod random {
    use super::*;

    /// 1-4 bones of 2-6 keys 0.37 s apart, each angle in +-1.2 rad.
    fn clip(rng: &mut Rng) -> Clip {
        let bones = 1 + (rng.next_u64() % 4) as usize;
        let keys = 2 + (rng.next_u64() % 5) as usize;
        let tracks = (0..bones)
            .map(|_| posewarp::Track {
                rotations: (0..keys)
                    .map(|i| {
                        let mut angle = || rng.range(-1.2, 1.2);
                        let (h, p, b) = (angle(), angle(), angle());
                        posewarp::RotationKey {
                            time: i as f32 * 0.37,
                            rotation: posewarp::euler::to_quat(posewarp::Euler::new(h, p, b)),
                        }
                    })
                    .collect(),
                positions: vec![],
            })
            .collect();
        Clip::new(tracks).unwrap()
    }

    #[test]
    fn legacy_equals_the_original_on_random_clips() {
        let mut rng = Rng(0x5EDE_8B16);
        for case in 0..48 {
            let walk = clip(&mut rng);
            let pose = Clip::pose(&(0..walk.bone_count()).map(|_| rng.quat()).collect::<Vec<_>>()).unwrap();
            // (shown only when the case fails)
            eprintln!("case {case}: walk {walk:?}, pose {pose:?}");
            let o = orig::run_init(&clip_data(&walk), &clip_data(&pose), &[], &[]).unwrap();
            let bank = SampleBank::sample_in(&walk, SampleWindow::default(), Mode::Legacy).unwrap();
            same_signals(&legacy::signals(&bank, Conversion::AnimToEulers), &o.source_euler, "random: eulers");
            let w =
                Warping::new_in(&walk, &pose, WarpConfig { smoothing: 1, ..Default::default() }, Mode::Legacy).unwrap();
            same_signals(w.result().signals(), &o.one_pass_euler, "random: result");
            let f = orig::run_filter(&clip_data(&walk)).unwrap();
            let m = MorphData::from_clip_in(&walk, SampleWindow::default(), Mode::Legacy).unwrap();
            let per = f.bones * f.samples * 3;
            for k in 0..f.bands {
                same_signals(
                    &m.filter_bank().unwrap().low_pass_signals(k).unwrap(),
                    &f.low_pass[k * per..(k + 1) * per],
                    "random: low pass",
                );
            }
        }
    }
}

/// Where the clean default deliberately differs: the inputs where the two
/// agree, and where the original goes wrong, with the size of the difference.
#[test]
fn where_clean_and_legacy_differ() {
    // 1. Euler flips: on the built-in walk (no angle near +-pi) both signal sets
    //    are the same rotations; on a bone turning through +-pi the original's
    //    negation gives rotations that are not the samples'.
    let window = SampleWindow::default();
    let walk = builtin::walk();
    let bank = SampleBank::sample(&walk, window).unwrap();
    let (clean, old) = (Signals::from_bank(&bank), legacy::signals(&bank, Conversion::AnimToEulers));
    for bone in 0..walk.bone_count() {
        for s in 0..bank.sample_count() {
            let a = posewarp::euler::to_quat(clean.euler(bone, s));
            let b = posewarp::euler::to_quat(old.euler(bone, s));
            assert!(angle_between(a, b) < 1e-3, "walk bone {bone} sample {s}");
        }
    }
    let spin = Clip::new(vec![posewarp::Track {
        rotations: (0..=8)
            .map(|k| posewarp::RotationKey { time: k as f32, rotation: Quat::from_rotation_y(k as f32 * 0.8) })
            .collect(),
        positions: vec![],
    }])
    .unwrap();
    let bank = SampleBank::sample(&spin, window).unwrap();
    let (clean, old) = (Signals::from_bank(&bank), legacy::signals(&bank, Conversion::AnimToEulers));
    let mut worst_clean = 0.0f32;
    let mut worst_old = 0.0f32;
    for s in 0..bank.sample_count() {
        let truth = bank.bone_rotations(0)[s];
        worst_clean = worst_clean.max(angle_between(truth, posewarp::euler::to_quat(clean.euler(0, s))));
        worst_old = worst_old.max(angle_between(truth, posewarp::euler::to_quat(old.euler(0, s))));
    }
    eprintln!(
        "spinning bone: clean signals within {worst_clean:.1e} rad of the samples, the original's off by {worst_old:.2} rad"
    );
    assert!(worst_clean < 1e-4 && worst_old > 0.5);

    // 2. Filter edges: equal in the interior, different at the end.
    let s = MorphData::from_clip(&walk, window).unwrap().signals().clone();
    let (c, l) = (FilterBank::new(&s, EdgeRule::Clamp).unwrap(), FilterBank::new(&s, EdgeRule::Legacy).unwrap());
    let (x, y) = (c.low_pass(13, 2, Channel::Pitch).unwrap(), l.low_pass(13, 2, Channel::Pitch).unwrap());
    let end_diff = (x[57] - y[57]).abs();
    eprintln!("filter edge: level 2 sample 57 differs by {end_diff:.2e} rad");
    assert!((x[30] - y[30]).abs() < 1e-7 && end_diff > 1e-5);

    // 3. Blended warp before walk1: the original reads the sampled walk, clamped
    //    to the window, so the character freezes in the window's first frame.
    let long = long_walk();
    let pose = builtin::clip("stoop").unwrap();
    let clean = Warping::new(&long, &pose, WarpConfig::default()).unwrap();
    let old = Warping::new_in(&long, &pose, WarpConfig { smoothing: 1, ..Default::default() }, Mode::Legacy).unwrap();
    let thigh = 13;
    let (a0, a1) =
        (old.rotation(Source::Blended, thigh, 0.5).unwrap(), old.rotation(Source::Blended, thigh, 1.0).unwrap());
    let (c0, c1) =
        (clean.rotation(Source::Blended, thigh, 0.5).unwrap(), clean.rotation(Source::Blended, thigh, 1.0).unwrap());
    eprintln!(
        "before walk1: the original's thigh moves {:.2e} rad from 0.5 to 1.0 s, the walk's {:.2} rad",
        angle_between(a0, a1),
        angle_between(c0, c1)
    );
    assert!(angle_between(a0, a1) < 1e-6 && angle_between(c0, c1) > 0.1);
}

#[test]
fn blended_reads_are_refused_exactly_where_the_original_reads_outside_its_table() {
    // (#26, 3) BlendTable used to clamp where getBlendedWarpRotation reads
    // past its table (entry -1 at t <= 0; the search of 61 entries on a walk
    // under about 4.07 s): a read the original cannot make is refused, every
    // other one is the original's
    let times = [-0.5f32, 0.0, 1e-3, 0.2, 2.0, 3.0, 4.0, 4.5, 6.0, 8.0];
    let mut refused = 0;
    for (name, walk) in walks() {
        let pose = builtin_pose_for(&walk);
        let warp =
            Warping::new_in(&walk, &pose, WarpConfig { smoothing: 1, ..Default::default() }, Mode::Legacy).unwrap();
        for &t in &times {
            let theirs = orig::run_init(&clip_data(&walk), &clip_data(&pose), &[], &[t]);
            for bone in [0, 5, walk.bone_count() - 1] {
                match (warp.rotation(Source::Blended, bone, t), &theirs) {
                    (Err(Error::LegacyOutOfBounds { .. }), Err(e)) => {
                        assert!(e.what().contains("getBlendedWarpRotation"), "{name} at {t}: {}", e.what());
                        refused += 1;
                    }
                    (Ok(ours), Ok(o)) => {
                        let theirs = q(&o.blended_rotation[bone]);
                        assert!(angle_between(ours, theirs) < 1e-5, "{name} bone {bone} at {t}");
                    }
                    (ours, theirs) => panic!(
                        "{name} at {t}: ours {:?}, the original {:?}",
                        ours.map(|_| ()),
                        theirs.as_ref().map(|_| ())
                    ),
                }
            }
        }
    }
    assert!(refused > 0, "no read the original cannot make was tried");
}

#[test]
fn a_legacy_blend_over_another_walk_rebakes_only_the_table() {
    // (#26, 4) getBlendedWarp(.., otherWalk) after init bakes the table again
    // from init's warp over the other walk; the warp itself stays init's
    let long = cmu("01_01.bvh", 9.0);
    let pose = long.pose_at(10.0).unwrap_or_else(|_| builtin_pose_for(&long));
    let warp = Warping::new_in(&long, &pose, WarpConfig { smoothing: 1, ..Default::default() }, Mode::Legacy).unwrap();
    let other = cmu("01_01.bvh", 7.0);
    let schedule = posewarp::Schedule { walk1: 2.5, blend1: 2.5, warp: 4.0, blend2: 5.0 };
    let rebaked = warp.with_legacy_blend(&other, schedule).unwrap();
    let table = rebaked.legacy_blend_table().unwrap();
    // 0, 1/15, .. below the other walk's length, the times summed in f32 as the original's loop
    let (mut entries, mut t) = (0, 0.0f32);
    while t < other.duration() {
        entries += 1;
        t += 1.0 / 15.0;
    }
    assert!(entries > 100);
    assert_eq!(table.len(), entries, "the table over the other walk's {} s", other.duration());
    for bone in [0, 7, long.bone_count() - 1] {
        for (t, q) in table.entries(bone) {
            let expect = if t < 2.5 {
                warp.rotation(Source::Sampled, bone, t).unwrap()
            } else if t < 4.0 {
                warp.rotation(Source::Warped, bone, t).unwrap()
            } else if t < 5.0 {
                let w = 1.0 - (t - 4.0) / (5.0 - 4.0);
                posewarp::math::quat_lerp(
                    other.rotation_clamped(bone, t).unwrap(),
                    warp.rotation(Source::Warped, bone, t).unwrap(),
                    w,
                )
            } else {
                other.rotation_clamped(bone, t).unwrap()
            };
            assert!(angle_between(q, expect) < 1e-6, "bone {bone} at {t}");
        }
        for t in [2.0f32, 3.3, 5.9] {
            // the warp is init's
            let (a, b) =
                (warp.rotation(Source::Warped, bone, t).unwrap(), rebaked.rotation(Source::Warped, bone, t).unwrap());
            assert_eq!(a, b);
        }
    }
    // another bone count, a clean warp, times out of order: refused
    assert!(matches!(warp.with_legacy_blend(&builtin::walk(), schedule), Err(Error::BoneCountMismatch { .. })));
    let clean = Warping::new(&long, &pose, WarpConfig::default()).unwrap();
    assert!(matches!(clean.with_legacy_blend(&long, schedule), Err(Error::InvalidSchedule { .. })));
    let backwards = posewarp::Schedule { walk1: 3.0, blend1: 2.0, warp: 4.0, blend2: 5.0 };
    assert!(matches!(warp.with_legacy_blend(&long, backwards), Err(Error::InvalidSchedule { .. })));
}
