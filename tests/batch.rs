//! The crowd batch (#29): many characters of one layer in lanes, each
//! character bit for bit the single call, on every path; and the feet pass
//! for many characters in one call, each bit for bit its own pass.

use glam::{Quat, Vec3};
use posewarp::feet::{Feet, FeetBatch, FeetConfig, FeetContext, FootLocks, Ground, Leg, LegState};
use posewarp::layer::{Form, Layer, LayerConfig, LiveWalk, SimdPath};
use posewarp::{Clip, builtin};

use crate::common::Rng;

fn layers() -> Vec<(String, Layer)> {
    let walk = builtin::walk();
    let poses: Vec<Clip> = builtin::POSE_NAMES.iter().map(|p| builtin::clip(p).unwrap()).collect();
    let mut out = Vec::new();
    for form in [Form::Euler, Form::Quaternion] {
        for count in [1usize, 2, 5] {
            let refs: Vec<&Clip> = poses.iter().take(count).collect();
            let l = Layer::new(LiveWalk::new(&walk).unwrap(), &refs, LayerConfig { window: None, form }).unwrap();
            out.push((format!("{form:?}, {count} poses"), l));
        }
    }
    // a walk whose tracks have keys of their own (the single call's path)
    let run = builtin::run();
    let tracks: Vec<posewarp::clip::Track> = run
        .tracks()
        .iter()
        .enumerate()
        .map(|(b, t)| {
            let mut t = t.clone();
            if b == 3 {
                t.rotations.retain(|k| k.time != 0.35);
            }
            t
        })
        .collect();
    let uneven = Clip::new(tracks).unwrap();
    let l = Layer::new(LiveWalk::new(&uneven).unwrap(), &[&poses[1]], LayerConfig::default()).unwrap();
    out.push(("keys at different times".into(), l));
    out
}

#[test]
fn a_batch_is_the_single_call_bit_for_bit_on_every_path() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let paths = [SimdPath::Auto, SimdPath::Scalar, SimdPath::Lanes];
    let mut compared = 0usize;
    for (name, layer) in layers() {
        let (bones, poses) = (layer.bone_count(), layer.pose_count());
        for n in [1usize, 7, 8, 9, 37, 100] {
            // times over hours either side, weights from -2 to 3 and some past
            // the fast loop's bound, a mask on some
            let times: Vec<f32> = (0..n).map(|_| (rng.range(0.0, 1.0) - 0.5) * 7200.0).collect();
            let weights: Vec<f32> = (0..n * poses)
                .map(|_| {
                    let u = rng.range(0.0, 1.0);
                    if u < 0.05 {
                        40.0 * (rng.range(0.0, 1.0) - 0.5)
                    } else if u < 0.15 {
                        0.0
                    } else {
                        5.0 * u - 2.0
                    }
                })
                .collect();
            let masked = rng.range(0.0, 1.0) < 0.5;
            let mask: Vec<f32> =
                (0..n * poses * bones).map(|_| rng.range(0.0, 1.0).round() * rng.range(0.0, 1.0) * 1.5).collect();
            let stride = bones + (rng.range(0.0, 1.0) * 3.0) as usize;
            let mut single = vec![Quat::IDENTITY; bones];
            for &path in &paths {
                let mut out = vec![Quat::from_xyzw(7.0, 7.0, 7.0, 7.0); (n - 1) * stride + bones];
                layer.evaluate_batch_on(path, &times, &weights, masked.then_some(&mask[..]), &mut out, stride).unwrap();
                for c in 0..n {
                    let m = masked.then(|| &mask[c * poses * bones..(c + 1) * poses * bones]);
                    layer.evaluate(times[c], &weights[c * poses..(c + 1) * poses], m, &mut single).unwrap();
                    for b in 0..bones {
                        let got = out[c * stride + b];
                        assert!(
                            got.to_array().iter().zip(single[b].to_array()).all(|(x, y)| x.to_bits() == y.to_bits()),
                            "{name}, {n} characters, {path:?}: character {c} bone {b}: {got} against {}",
                            single[b]
                        );
                        compared += 1;
                    }
                    // the stride's gap is not written
                    for k in bones..stride {
                        if c + 1 < n {
                            assert_eq!(out[c * stride + k], Quat::from_xyzw(7.0, 7.0, 7.0, 7.0));
                        }
                    }
                }
            }
        }
    }
    assert!(compared > 60_000, "{compared} rotations compared");
}

#[test]
fn a_bad_batch_is_refused_and_nothing_is_written() {
    let (_, layer) = layers().swap_remove(1);
    let (bones, poses) = (layer.bone_count(), layer.pose_count());
    let times = [0.1f32, 0.2, 0.3];
    let weights = vec![0.5f32; 3 * poses];
    let fresh = || vec![Quat::from_xyzw(7.0, 7.0, 7.0, 7.0); 3 * bones];
    let untouched = |o: &[Quat]| o.iter().all(|q| *q == Quat::from_xyzw(7.0, 7.0, 7.0, 7.0));
    type Case<'a> = Box<dyn Fn(&mut [Quat]) -> posewarp::Result<()> + 'a>;
    let cases: Vec<(&str, Case)> = vec![
        ("a NaN time", Box::new(|o| layer.evaluate_batch(&[0.1, f32::NAN, 0.3], &weights, None, o, bones))),
        ("a weight missing", Box::new(|o| layer.evaluate_batch(&times, &weights[1..], None, o, bones))),
        (
            "an infinite weight",
            Box::new(|o| {
                let mut w = weights.clone();
                w[poses] = f32::INFINITY;
                layer.evaluate_batch(&times, &w, None, o, bones)
            }),
        ),
        (
            "a mask of one character",
            Box::new(|o| layer.evaluate_batch(&times, &weights, Some(&vec![1.0; poses * bones]), o, bones)),
        ),
        (
            "a NaN bone weight",
            Box::new(|o| {
                let mut m = vec![1.0; 3 * poses * bones];
                m[5] = f32::NAN;
                layer.evaluate_batch(&times, &weights, Some(&m), o, bones)
            }),
        ),
        ("a stride under the bone count", Box::new(|o| layer.evaluate_batch(&times, &weights, None, o, bones - 1))),
        ("an output one short", Box::new(|o| layer.evaluate_batch(&times, &weights, None, &mut o[1..], bones))),
        ("a stride that does not fit", Box::new(|o| layer.evaluate_batch(&times, &weights, None, o, 2 * bones))),
    ];
    for (what, run) in &cases {
        let mut out = fresh();
        assert!(run(&mut out).is_err(), "{what}: accepted");
        assert!(untouched(&out), "{what}: written on failure");
    }
    // nothing to do: fine
    assert!(layer.evaluate_batch(&[], &[], None, &mut [], bones).is_ok());
}

/// Feet of the built-in walk: with a one-pose and a two-pose layer's
/// footing (and those layers), and without a footing.
fn feet_cases() -> Vec<(String, Feet, Layer)> {
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let legs = Leg::find(&skel);
    let poses: Vec<Clip> = ["crouch", "stoop"].iter().map(|p| builtin::clip(p).unwrap()).collect();
    let mut out = Vec::new();
    for (count, form) in [(1usize, Form::Euler), (2, Form::Quaternion)] {
        let refs: Vec<&Clip> = poses.iter().take(count).collect();
        let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &refs, LayerConfig { window: None, form }).unwrap();
        let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
        out.push((format!("{count} poses' footing"), feet, layer));
    }
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&poses[0]], LayerConfig::default()).unwrap();
    out.push(("no footing".into(), Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap(), layer));
    out
}

#[test]
fn a_feet_batch_is_each_characters_pass_bit_for_bit() {
    let mut rng = Rng(0x5eed_f00d);
    let bits = |q: Quat| q.to_array().map(f32::to_bits);
    let mut compared = 0usize;
    for (name, feet, layer) in feet_cases() {
        let (bones, legs, poses) = (layer.bone_count(), feet.legs().len(), layer.pose_count());
        let rest = builtin::skeleton().offsets()[0];
        for (n, held) in [(1usize, true), (9, true), (33, false), (40, true)] {
            // each character its own clock, speed and weights (0 some of the
            // time, ramps, past 1), carried over 90 frames at 60 Hz
            let start: Vec<f32> = (0..n).map(|_| rng.range(0.0, 30.0)).collect();
            let speed: Vec<f32> = (0..n).map(|_| rng.range(0.5, 1.5)).collect();
            let kind: Vec<u32> = (0..n).map(|_| (rng.range(0.0, 4.0)) as u32).collect();
            let stride = bones + (rng.range(0.0, 3.0)) as usize;
            let mut locks = vec![FootLocks::default(); n];
            let mut single_locks = locks.clone();
            let mut ctx = feet.context().unwrap();
            let mut one = vec![Quat::IDENTITY; bones];
            for frame in 0..90 {
                let s = frame as f32 / 60.0;
                let times: Vec<f32> = (0..n).map(|c| start[c] + speed[c] * s).collect();
                let weights: Vec<f32> = (0..n * poses)
                    .map(|i| match kind[i / poses] {
                        0 => 1.0,
                        1 => (s - 0.5).clamp(0.0, 1.0),
                        2 => {
                            if frame % 40 < 15 {
                                0.0
                            } else {
                                0.6
                            }
                        }
                        _ => 1.5 - 0.4 * (i % poses) as f32,
                    })
                    .collect();
                let mut rotations = vec![Quat::from_xyzw(7.0, 7.0, 7.0, 7.0); (n - 1) * stride + bones];
                let mut roots = vec![rest; n];
                for c in 0..n {
                    let row = &mut rotations[c * stride..c * stride + bones];
                    layer.evaluate(times[c], &weights[c * poses..(c + 1) * poses], None, row).unwrap();
                    roots[c].y -= 0.01 * (c % 3) as f32;
                    // (some rotations as an engine may hand them: not unit,
                    // the thigh's or the pelvis'; such a character's chain is its own pass's)
                    if c % 5 == 3 {
                        row[if c % 2 == 0 { 0 } else { 13 }] *= 1.5;
                    }
                }
                let (input, input_roots) = (rotations.clone(), roots.clone());
                let mut states = vec![LegState { active: true, unreachable: true }; n * legs];
                let mut drops = vec![f32::NAN; n];
                // each frame on one of the paths (the locks carry over between them)
                let path = frame % 4;
                let batch = FeetBatch::new(&times, &weights, &mut rotations, stride, &mut roots)
                    .states(&mut states)
                    .drops(&mut drops);
                let run = |ctx: &mut FeetContext, b: FeetBatch<'_>| match path {
                    0 => feet.apply_batch(ctx, b),
                    1 => feet.apply_batch_on(SimdPath::Scalar, ctx, b),
                    2 => feet.apply_batch_on(SimdPath::Lanes, ctx, b),
                    #[cfg(target_arch = "x86_64")]
                    _ if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") => {
                        // SAFETY: the CPU has AVX2 and FMA (checked on this line).
                        unsafe { feet.apply_batch_avx2(ctx, b) }
                    }
                    _ => feet.apply_batch(ctx, b),
                };
                if held {
                    run(&mut ctx, batch.locks(&mut locks)).unwrap();
                } else {
                    run(&mut ctx, batch).unwrap();
                }
                for c in 0..n {
                    one.copy_from_slice(&input[c * stride..c * stride + bones]);
                    let mut root = input_roots[c];
                    let w = &weights[c * poses..(c + 1) * poses];
                    let l = held.then(|| &mut single_locks[c]);
                    feet.apply_options_in(&mut ctx, times[c], w, None, l, &mut one, &mut root).unwrap();
                    let at = || format!("{name}, {n} characters, frame {frame}, character {c}");
                    for b in 0..bones {
                        assert_eq!(bits(rotations[c * stride + b]), bits(one[b]), "{}: bone {b}", at());
                        compared += 1;
                    }
                    for k in bones..stride {
                        if c + 1 < n {
                            assert_eq!(rotations[c * stride + k], Quat::from_xyzw(7.0, 7.0, 7.0, 7.0), "{}", at());
                        }
                    }
                    assert_eq!(roots[c].to_array().map(f32::to_bits), root.to_array().map(f32::to_bits), "{}", at());
                    assert_eq!(&states[c * legs..(c + 1) * legs], ctx.states(), "{}", at());
                    assert_eq!(drops[c].to_bits(), ctx.pelvis_drop().to_bits(), "{}", at());
                    if held {
                        assert_eq!(locks[c], single_locks[c], "{}: locks", at());
                    }
                }
            }
        }
    }
    assert!(compared > 450_000, "{compared} rotations compared");
}

#[test]
fn a_bad_feet_batch_is_refused_and_nothing_is_written() {
    let (_, feet, layer) = feet_cases().swap_remove(1);
    let (bones, legs) = (layer.bone_count(), feet.legs().len());
    let rest = builtin::skeleton().offsets()[0];
    let times = [0.1f32, 0.4, 0.7];
    let weights = [1.0f32, 0.5, 0.3, 0.2, 0.0, 1.0];
    let mut good = vec![Quat::IDENTITY; 3 * bones];
    for c in 0..3 {
        layer.evaluate(times[c], &weights[2 * c..2 * c + 2], None, &mut good[c * bones..(c + 1) * bones]).unwrap();
    }
    let mut ctx = feet.context().unwrap();
    // (locks of a pass some frames on, so there is something to spoil)
    let mut held = vec![FootLocks::default(); 3];
    let mut warm = good.clone();
    let mut roots = vec![rest; 3];
    let batch = FeetBatch::new(&times, &weights, &mut warm, bones, &mut roots).locks(&mut held);
    feet.apply_batch(&mut ctx, batch).unwrap();
    assert!(held.iter().any(|l| (0..legs).any(|k| l.holds(k))), "no lock held to spoil");
    type Spoil = fn(&mut Vec<f32>, &mut Vec<f32>, &mut Vec<Quat>, &mut Vec<Vec3>, &mut usize);
    let cases: Vec<(&str, Option<&str>, Spoil)> = vec![
        ("a NaN time", Some("character 2"), |t, _, _, _, _| t[2] = f32::NAN),
        ("a weight missing", None, |_, w, _, _, _| {
            w.pop();
        }),
        ("an infinite weight", Some("character 1"), |_, w, _, _, _| w[3] = f32::INFINITY),
        ("one weight a character", None, |_, w, _, _, _| w.truncate(3)),
        ("a NaN rotation", Some("character 1"), |_, _, r, _, s| r[*s + 4].x = f32::NAN),
        ("a zero rotation in a leg", Some("character 2"), |_, _, r, _, s| {
            let thigh = Leg::find(&builtin::skeleton())[0].hip;
            r[2 * *s + thigh] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)
        }),
        ("a root far from the walk's", Some("character 0"), |_, _, _, p, _| p[0].x = 1e6),
        ("a root missing", None, |_, _, _, p, _| {
            p.pop();
        }),
        ("a stride under the bone count", None, |_, _, _, _, s| *s -= 1),
        ("a stride that does not fit", None, |_, _, _, _, s| *s += 3),
    ];
    for (what, names, spoil) in cases {
        let (mut t, mut w, mut r, mut p, mut stride) =
            (times.to_vec(), weights.to_vec(), good.clone(), vec![rest; 3], bones);
        spoil(&mut t, &mut w, &mut r, &mut p, &mut stride);
        let (r0, p0, mut locks) = (r.clone(), p.clone(), held.clone());
        let mut states = vec![LegState { active: true, unreachable: true }; 3 * legs];
        let mut drops = vec![7.0f32; 3];
        let batch =
            FeetBatch::new(&t, &w, &mut r, stride, &mut p).locks(&mut locks).states(&mut states).drops(&mut drops);
        let err = feet.apply_batch(&mut ctx, batch).expect_err(what);
        if let Some(c) = names {
            assert!(err.to_string().contains(c), "{what}: {err} does not name {c}");
        }
        let same = r.iter().zip(&r0).all(|(a, b)| a.to_array().map(f32::to_bits) == b.to_array().map(f32::to_bits));
        assert!(same && p == p0 && locks == held, "{what}: written on failure");
        assert!(states.iter().all(|s| s.active && s.unreachable) && drops == [7.0; 3], "{what}: written on failure");
    }
    // states of another count
    let mut r = good.clone();
    let mut p = vec![rest; 3];
    let mut states = vec![LegState::default(); 3 * legs - 1];
    let batch = FeetBatch::new(&times, &weights, &mut r, bones, &mut p).states(&mut states);
    assert!(feet.apply_batch(&mut ctx, batch).is_err(), "states one short: accepted");
    // nothing to do: fine
    let batch = FeetBatch::<Quat, Vec3>::new(&[], &[], &mut [], bones, &mut []);
    assert!(feet.apply_batch(&mut ctx, batch).is_ok());
}

#[test]
fn a_feet_batch_on_the_engines_ground_is_each_characters_ground_pass() {
    let (_, feet, layer) = feet_cases().swap_remove(0);
    let (bones, legs) = (layer.bone_count(), feet.legs().len());
    let rest = builtin::skeleton().offsets()[0];
    let mut rng = Rng(0x67_0d);
    let bits = |q: Quat| q.to_array().map(f32::to_bits);
    let n = 19;
    let mut ctx = feet.context().unwrap();
    let (mut locks, mut one_locks) = (vec![FootLocks::default(); n], vec![FootLocks::default(); n]);
    let start: Vec<f32> = (0..n).map(|_| rng.range(0.0, 10.0)).collect();
    for frame in 0..60 {
        let times: Vec<f32> = start.iter().map(|s| s + frame as f32 / 60.0).collect();
        let weights: Vec<f32> = (0..n).map(|c| 0.2 + 0.05 * c as f32).collect();
        // slopes and steps under each foot, a few cm, changing as the character goes
        let ground: Vec<Ground> = (0..n * legs)
            .map(|i| Ground {
                height: 0.06 * ((times[i / legs] * 1.3 + i as f32).sin()),
                normal: Vec3::new(0.2 * (i as f32).cos(), 1.0, 0.1).normalize(),
            })
            .collect();
        let mut rotations = vec![Quat::IDENTITY; n * bones];
        for c in 0..n {
            layer.evaluate(times[c], &weights[c..c + 1], None, &mut rotations[c * bones..(c + 1) * bones]).unwrap();
        }
        let input = rotations.clone();
        let mut roots = vec![rest; n];
        let batch =
            FeetBatch::new(&times, &weights, &mut rotations, bones, &mut roots).locks(&mut locks).ground(&ground);
        feet.apply_batch(&mut ctx, batch).unwrap();
        for c in 0..n {
            let mut one = input[c * bones..(c + 1) * bones].to_vec();
            let mut root = rest;
            let g = Some(&ground[c * legs..(c + 1) * legs]);
            feet.apply_options_in(
                &mut ctx,
                times[c],
                &weights[c..c + 1],
                g,
                Some(&mut one_locks[c]),
                &mut one,
                &mut root,
            )
            .unwrap();
            for b in 0..bones {
                assert_eq!(bits(rotations[c * bones + b]), bits(one[b]), "frame {frame}, character {c}, bone {b}");
            }
            assert_eq!(roots[c].to_array().map(f32::to_bits), root.to_array().map(f32::to_bits));
            assert_eq!(locks[c], one_locks[c]);
        }
    }
    // a ground facing down under one character's foot: refused, nothing written
    let times = [0.2f32, 0.5];
    let mut rotations = vec![Quat::IDENTITY; 2 * bones];
    for c in 0..2 {
        layer.evaluate(times[c], &[1.0], None, &mut rotations[c * bones..(c + 1) * bones]).unwrap();
    }
    let before = rotations.clone();
    let mut ground = vec![Ground::FLAT; 2 * legs];
    ground[legs + 1].normal = Vec3::NEG_Y;
    let mut roots = vec![rest; 2];
    let batch = FeetBatch::new(&times, &[1.0, 1.0], &mut rotations, bones, &mut roots).ground(&ground);
    let err = feet.apply_batch(&mut ctx, batch).expect_err("a ground facing down");
    assert!(err.to_string().contains("character 1"), "{err}");
    assert_eq!(rotations, before);
    // one ground short
    let batch = FeetBatch::new(&times, &[1.0, 1.0], &mut rotations, bones, &mut roots).ground(&ground[1..]);
    assert!(feet.apply_batch(&mut ctx, batch).is_err());
}

#[test]
fn a_feet_batch_split_between_threads_is_the_batch_in_one_thread() {
    let (_, feet, layer) = feet_cases().swap_remove(1);
    let (bones, poses) = (layer.bone_count(), layer.pose_count());
    let rest = builtin::skeleton().offsets()[0];
    let n = 64;
    let times: Vec<f32> = (0..n).map(|c| 0.37 * c as f32).collect();
    let weights: Vec<f32> = (0..n * poses).map(|i| 0.1 + 0.013 * i as f32).collect();
    let mut input = vec![Quat::IDENTITY; n * bones];
    layer.evaluate_batch(&times, &weights, None, &mut input, bones).unwrap();
    // one thread
    let (mut one, mut one_roots, mut one_locks) = (input.clone(), vec![rest; n], vec![FootLocks::default(); n]);
    let mut ctx = feet.context().unwrap();
    for _ in 0..3 {
        one.copy_from_slice(&input);
        one_roots.fill(rest);
        let b = FeetBatch::new(&times, &weights, &mut one, bones, &mut one_roots).locks(&mut one_locks);
        feet.apply_batch(&mut ctx, b).unwrap();
    }
    // four threads, each its own context and quarter, the feet shared
    let (mut many, mut roots, mut locks) = (input.clone(), vec![rest; n], vec![FootLocks::default(); n]);
    for _ in 0..3 {
        many.copy_from_slice(&input);
        roots.fill(rest);
        std::thread::scope(|s| {
            let q = n / 4;
            let parts = many.chunks_mut(q * bones).zip(roots.chunks_mut(q)).zip(locks.chunks_mut(q));
            for (k, ((r, p), l)) in parts.enumerate() {
                let (feet, times, weights) =
                    (&feet, &times[k * q..(k + 1) * q], &weights[k * q * poses..(k + 1) * q * poses]);
                s.spawn(move || {
                    let mut ctx = feet.context().unwrap();
                    feet.apply_batch(&mut ctx, FeetBatch::new(times, weights, r, bones, p).locks(l)).unwrap();
                });
            }
        });
    }
    let bits = |v: &[Quat]| v.iter().flat_map(|q| q.to_array().map(f32::to_bits)).collect::<Vec<_>>();
    assert_eq!(bits(&many), bits(&one));
    assert_eq!(roots, one_roots);
    assert_eq!(locks, one_locks);
}

#[test]
fn a_feet_batch_takes_what_each_single_call_takes_a_zero_thigh_at_weight_0() {
    // (found by the feet_batch fuzz target: at weight 0 on the walk's floor
    // the single call is off and never reads the legs, so it takes a zero
    // rotation there; the batch refused the whole crowd for it)
    let (_, feet, layer) = feet_cases().swap_remove(0);
    let bones = layer.bone_count();
    let thigh = Leg::find(&builtin::skeleton())[0].hip;
    let rest = builtin::skeleton().offsets()[0];
    let times = [0.2f32, 0.5, 0.8];
    let weights = [1.0f32, 0.0, 0.5];
    let mut rotations = vec![Quat::IDENTITY; 3 * bones];
    for c in 0..3 {
        layer.evaluate(times[c], &weights[c..c + 1], None, &mut rotations[c * bones..(c + 1) * bones]).unwrap();
    }
    rotations[bones + thigh] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    let input = rotations.clone();
    let mut ctx = feet.context().unwrap();
    let mut roots = vec![rest; 3];
    feet.apply_batch(&mut ctx, FeetBatch::new(&times, &weights, &mut rotations, bones, &mut roots)).unwrap();
    for c in 0..3 {
        let mut one = input[c * bones..(c + 1) * bones].to_vec();
        let mut root = rest;
        feet.apply_options_in(&mut ctx, times[c], &weights[c..c + 1], None, None, &mut one, &mut root).unwrap();
        assert_eq!(&rotations[c * bones..(c + 1) * bones], &one[..], "character {c}");
    }
    // with a weight above 0 the single call refuses it, and so does the batch
    let weights = [1.0f32, 0.3, 0.5];
    let mut rotations = input.clone();
    let err = feet.apply_batch(&mut ctx, FeetBatch::new(&times, &weights, &mut rotations, bones, &mut roots));
    assert!(err.is_err_and(|e| e.to_string().contains("character 1")));
    assert_eq!(rotations, input);
}

#[test]
fn held_locks_far_from_the_walk_or_with_turns_not_unit_are_refused() {
    // (found by the feet_batch fuzz target: a pw_foot_locks whose held offset
    // was 8.8e24, finite, reached the IK and gave a NaN foot with PW_OK)
    let (_, feet, layer) = feet_cases().swap_remove(0);
    let bones = layer.bone_count();
    let rest = builtin::skeleton().offsets()[0];
    let mut input = vec![Quat::IDENTITY; bones];
    layer.evaluate(0.3, &[1.0], None, &mut input).unwrap();
    let mut ctx = feet.context().unwrap();
    let mut good = FootLocks::default();
    let (mut r, mut p) = (input.clone(), rest);
    feet.apply_held_in(&mut ctx, &mut good, 0.3, &[1.0], &mut r, &mut p).unwrap();
    let leg = (0..feet.legs().len()).find(|&l| good.holds(l)).expect("a planted leg at 0.3 s");
    let held = good.get(leg).unwrap();
    let spoiled = [
        posewarp::feet::HeldLock { offset: Vec3::new(0.0, 0.0, 8.8e24), ..held },
        posewarp::feet::HeldLock { extra: -8.8e24, ..held },
        posewarp::feet::HeldLock { offset: Vec3::new(f32::INFINITY, 0.0, 0.0), ..held },
        posewarp::feet::HeldLock {
            contact: held.contact | posewarp::feet::HANDING_BACK,
            turns: [Quat::IDENTITY, Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), Quat::IDENTITY],
            ..held
        },
    ];
    for (k, bad) in spoiled.into_iter().enumerate() {
        let mut locks = good;
        locks.set(leg, Some(bad));
        let before = locks;
        let (mut r, mut p) = (input.clone(), rest);
        assert!(feet.apply_held_in(&mut ctx, &mut locks, 0.31, &[1.0], &mut r, &mut p).is_err(), "lock {k}: taken");
        assert!(locks == before && r == input && p == rest, "lock {k}: written on failure");
        // and the batch, naming its character
        let mut crowd = [input.clone(), input.clone()].concat();
        let mut roots = vec![rest; 2];
        let mut two = vec![good, locks];
        let err = feet
            .apply_batch(
                &mut ctx,
                FeetBatch::new(&[0.31, 0.31], &[1.0, 1.0], &mut crowd, bones, &mut roots).locks(&mut two),
            )
            .expect_err("a bad lock in the batch");
        assert!(err.to_string().contains("character 1"), "lock {k}: {err}");
        assert!(two[0] == good && two[1] == locks && roots == [rest, rest], "lock {k}: the batch wrote on failure");
    }
}
