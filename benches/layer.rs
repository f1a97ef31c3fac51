//! The live layer against its floors, measured side by side in one run and
//! printed as ratios (issue 12). No figure is asserted.
//!
//! - floor (a): one normalised LERP per bone from a sample-major table of the
//!   warped walk: the least work for a full-weight warp;
//! - floor (b): the same output as a partial weight from precomputed tables:
//!   the walk and the warp each LERPed between their samples, then blended
//!   (three normalised LERPs per bone);
//! - (c) an ozz-style runtime: walk keys sampled with a per-character cursor,
//!   an additive delta multiplied in, one LERP by the weight.

#[path = "common/floors.rs"]
mod floors;
#[path = "common/timing.rs"]
mod timing;

use std::hint::black_box;

use floors::{nlerp, table};
use glam::Quat;
use posewarp::layer::{Form, Layer, LayerConfig, LiveWalk};
use posewarp::{Clip, Source, WarpConfig, Warping, builtin};
use timing::time;

const BONES: usize = 21;

fn main() {
    let walk = builtin::walk();
    let pose = builtin::clip("crouch").unwrap();
    let d = walk.duration();
    let live = LiveWalk::new(&walk).unwrap();
    let euler = Layer::new(live.clone(), &[&pose], LayerConfig::thesis()).unwrap();
    let quat =
        Layer::new(live.clone(), &[&pose], LayerConfig { form: Form::Quaternion, ..LayerConfig::thesis() }).unwrap();
    let warp = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();

    // the floors' tables: 61 samples per cycle, sample-major
    let n = 61;
    let wt = table(BONES, 0.0, d, n, |b, t| walk.rotation(b, t).unwrap());
    let mut full = vec![Quat::IDENTITY; BONES];
    let warped = table(BONES, 0.0, d, n, |b, t| {
        euler.evaluate(t, &[1.0], None, &mut full).unwrap();
        full[b]
    });
    // the warp's table in the walk table's hemisphere, sample by sample, so
    // the blend needs no sign test (the least work)
    let warped_aligned: Vec<Quat> =
        warped.iter().zip(&wt).map(|(r, a)| if r.dot(*a) < 0.0 { -*r } else { *r }).collect();
    let mut out = vec![Quat::IDENTITY; BONES];
    let times: Vec<f32> = (0..1024).map(|i| 2.0 + (i as f32) * 0.00391).collect();
    let at = |i: usize| times[i & 1023];
    let locate = |t: f32| {
        let x = posewarp::math::loop_time(t, d) / d * (n - 1) as f32;
        let k = (x as usize).min(n - 2);
        (k, x - k as f32)
    };
    let (rounds, iters) = (15, 20_000);

    let floor_a = time(rounds, iters, |i| {
        let (k, f) = locate(at(i));
        let (r0, r1) = (&warped[k * BONES..][..BONES], &warped[(k + 1) * BONES..][..BONES]);
        for b in 0..BONES {
            out[b] = nlerp(r0[b], r1[b], f);
        }
        black_box(&out);
    });
    let w = black_box(0.4f32);
    let floor_b = time(rounds, iters, |i| {
        let (k, f) = locate(at(i));
        let (a0, a1) = (&wt[k * BONES..][..BONES], &wt[(k + 1) * BONES..][..BONES]);
        let (r0, r1) = (&warped_aligned[k * BONES..][..BONES], &warped_aligned[(k + 1) * BONES..][..BONES]);
        for b in 0..BONES {
            out[b] = nlerp(nlerp(a0[b], a1[b], f), nlerp(r0[b], r1[b], f), w);
        }
        black_box(&out);
    });
    // (c) ozz-style: keys with a cursor, a constant additive delta, one LERP by the weight
    let keys: Vec<Vec<(f32, Quat)>> =
        walk.tracks().iter().map(|t| t.rotations.iter().map(|k| (k.time, k.rotation)).collect()).collect();
    let deltas: Vec<Quat> = (0..BONES)
        .map(|b| {
            let r = posewarp::layer::mean_rotation(&walk, b, Default::default()).unwrap();
            r.inverse() * pose.rotation(b, 0.0).unwrap()
        })
        .collect();
    let mut cursor = [0usize; BONES];
    let ozz = time(rounds, iters, |i| {
        let t = posewarp::math::loop_time(at(i), d);
        for b in 0..BONES {
            let k = &keys[b];
            let mut c = cursor[b];
            if k[c].0 > t {
                c = 0;
            }
            while c + 1 < k.len() - 1 && k[c + 1].0 <= t {
                c += 1;
            }
            cursor[b] = c;
            let (t0, t1) = (k[c].0, k[c + 1].0);
            let (q0, q1) = (k[c].1, k[c + 1].1);
            let q1 = if q0.dot(q1) < 0.0 { -q1 } else { q1 };
            let a = nlerp(q0, q1, ((t - t0) / (t1 - t0)).clamp(0.0, 1.0));
            out[b] = a * nlerp(Quat::IDENTITY, deltas[b], w);
        }
        black_box(&out);
    });

    let mut mask = vec![1.0f32; BONES];
    mask[13..].fill(0.0);
    let mut layer_full =
        |l: &Layer| time(rounds, iters, |i| l.evaluate(at(i), &[1.0], None, black_box(&mut out)).unwrap());
    let (ours_full_e, ours_full_q) = (layer_full(&euler), layer_full(&quat));
    let mut layer_part =
        |l: &Layer| time(rounds, iters, |i| l.evaluate(at(i), &[w], Some(&mask), black_box(&mut out)).unwrap());
    let (ours_part_e, ours_part_q) = (layer_part(&euler), layer_part(&quat));
    let blended = time(rounds, iters, |i| {
        warp.rotations(Source::Blended, 2.0 + 1.5 * (i & 1023) as f32 / 1024.0, &mut out).unwrap()
    });

    // 1,000 characters, each with its own layer and time, against one shared layer
    let layers: Vec<Layer> = (0..1000)
        .map(|i| {
            let p = builtin::clip(builtin::POSE_NAMES[i % 5]).unwrap();
            Layer::new(live.clone(), &[&p], LayerConfig::thesis()).unwrap()
        })
        .collect();
    let mut crowd_out = vec![Quat::IDENTITY; 1000 * BONES];
    let crowd = time(7, 40, |_| {
        for (i, o) in crowd_out.chunks_mut(BONES).enumerate() {
            layers[i].evaluate(at(i), &[w], None, o).unwrap();
        }
        black_box(&crowd_out);
    }) / 1000.0;
    let shared = time(7, 40, |_| {
        for (i, o) in crowd_out.chunks_mut(BONES).enumerate() {
            layers[0].evaluate(at(i), &[w], None, o).unwrap();
        }
        black_box(&crowd_out);
    }) / 1000.0;

    // builds: on the shared walk (layers were built on it: the walk's
    // sampling over the window is kept), and the first on a fresh walk
    let build_euler = time(9, 40, |_| {
        black_box(Layer::new(live.clone(), &[&pose], LayerConfig::thesis()).unwrap());
    });
    let prepare = time(9, 40, |_| {
        black_box(LiveWalk::new(&walk).unwrap());
    });
    let first_euler = time(9, 40, |_| {
        black_box(Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], LayerConfig::thesis()).unwrap());
    }) - prepare;
    let four: Vec<Clip> = ["crouch", "stoop", "sad", "arms_raised"].iter().map(|n| builtin::clip(n).unwrap()).collect();
    let four: Vec<&Clip> = four.iter().collect();
    let build_four = time(9, 20, |_| {
        black_box(Layer::new(live.clone(), &four, LayerConfig::thesis()).unwrap());
    });
    let first_four = time(9, 20, |_| {
        black_box(Layer::new(LiveWalk::new(&walk).unwrap(), &four, LayerConfig::thesis()).unwrap());
    }) - prepare;
    let build_quat = time(9, 200, |_| {
        black_box(
            Layer::new(live.clone(), &[&pose], LayerConfig { form: Form::Quaternion, ..LayerConfig::thesis() })
                .unwrap(),
        );
    });
    let build_warp = time(9, 40, |_| {
        black_box(Warping::new(&walk, &pose, WarpConfig::default()).unwrap());
    });

    let per_bone = |ns: f64| ns / BONES as f64;
    println!("live layer, built-in walk, 21 bones (ns per bone; ratios measured in this run)");
    println!("  floor (a) one LERP from the warped table        {:6.2}", per_bone(floor_a));
    println!("  floor (b) three LERPs (walk, warp, blend)       {:6.2}", per_bone(floor_b));
    println!("  (c) ozz-style: cursor keys, delta, LERP by w    {:6.2}", per_bone(ozz));
    println!(
        "  layer, Euler, full weight                       {:6.2}   {:.2}x floor (a)",
        per_bone(ours_full_e),
        ours_full_e / floor_a
    );
    println!(
        "  layer, quaternion, full weight                  {:6.2}   {:.2}x floor (a)",
        per_bone(ours_full_q),
        ours_full_q / floor_a
    );
    println!(
        "  layer, Euler, weight 0.4 + mask                 {:6.2}   {:.2}x floor (b), {:.2}x (c)",
        per_bone(ours_part_e),
        ours_part_e / floor_b,
        ours_part_e / ozz
    );
    println!(
        "  layer, quaternion, weight 0.4 + mask            {:6.2}   {:.2}x floor (b), {:.2}x (c)",
        per_bone(ours_part_q),
        ours_part_q / floor_b,
        ours_part_q / ozz
    );
    println!(
        "  warp, blended source in a ramp                  {:6.2}   {:.2}x floor (b)",
        per_bone(blended),
        blended / floor_b
    );
    println!(
        "  1,000 characters, own layer and time            {:6.2}   {:.2}x one shared layer ({:.2})",
        per_bone(crowd),
        crowd / shared,
        per_bone(shared)
    );
    println!(
        "builds (µs): Euler-form layer {:.1} (the first on a walk {:.1}), 4 poses {:.1} (first {:.1}), \
         quaternion-form layer {:.1}, warp {:.1}, LiveWalk::new {:.1}",
        build_euler / 1e3,
        first_euler / 1e3,
        build_four / 1e3,
        first_four / 1e3,
        build_quat / 1e3,
        build_warp / 1e3,
        prepare / 1e3
    );
    println!("bytes: Euler layer {}, quaternion layer {}, shared walk {}", euler.bytes(), quat.bytes(), live.bytes());
}
