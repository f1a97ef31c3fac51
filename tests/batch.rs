//! The crowd batch (#29): many characters of one layer in lanes, each
//! character bit for bit the single call, on every path.

use glam::Quat;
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
