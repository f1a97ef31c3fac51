//! Building and reading a warp (`Warping`), measured side by side in one run
//! against floors and the original, and printed as ratios. No figure is
//! asserted.
//!
//! - build: the transcription of the original's `CWarping::init` (the peer:
//!   the same sampling, Euler conversion and shift, in its C++; its arrays
//!   are read back through the bridge), and a floor: the walk read at every
//!   sample of the window into a table (each bone's keys walked once, a LERP
//!   a sample), what any build does before it can shift anything;
//! - reading all bones at one time: one normalised LERP per bone from a
//!   sample-major table of the same output (the least work for it), three
//!   in a ramp (the walk's, the warp's and their blend);
//! - 1,000 characters, each with its own warp and time, against 1,000 of
//!   the three-LERP floor.

mod common;
#[path = "common/floors.rs"]
mod floors;
#[path = "../tests/common/legacy_clip.rs"]
mod legacy_clip;
#[path = "common/timing.rs"]
mod timing;

use std::hint::black_box;

use common::clip35;
use floors::{nlerp, table};
use glam::Quat;
use legacy_clip::clip_data;
use posewarp::{Clip, SampleWindow, Source, WarpConfig, Warping, builtin};
use posewarp_legacy as orig;
use timing::time;

/// A 35-bone walk and a 35-bone pose.
fn clip35_and_pose() -> (Clip, Clip) {
    let pose = Clip::pose(&(0..35).map(|i| Quat::from_rotation_x(0.02 * i as f32)).collect::<Vec<_>>()).unwrap();
    (clip35(&builtin::walk()), pose)
}

fn main() {
    let w = SampleWindow::default();
    let n = ((w.end - w.start) * w.rate).round() as usize + 1;
    let walk = builtin::walk();
    let stoop = builtin::clip("stoop").unwrap();
    let (walk35, pose35) = clip35_and_pose();

    println!("building a warp (µs; ratios measured in this run)");
    println!("  {:<34} {:>9} {:>9} {:>9} {:>11} {:>11}", "", "floor", "ours", "original", "ours/floor", "orig/ours");
    for (name, wk, p) in [("built-in walk, 21 bones", &walk, &stoop), ("35-bone clip", &walk35, &pose35)] {
        let bones = wk.bone_count();
        let mut t = vec![Quat::IDENTITY; n * bones];
        // (the window's times looped once, then each bone's keys walked once
        // with a cursor, the clip's LERP between the two around each sample)
        let mut at = vec![0.0f32; n];
        let floor = time(9, 40, |_| {
            let d = black_box(wk).duration();
            for (k, a) in at.iter_mut().enumerate() {
                *a = posewarp::math::loop_time(w.start + k as f32 / w.rate, d);
            }
            for (b, track) in wk.tracks().iter().enumerate() {
                let keys = &track.rotations;
                let mut j = 0;
                for (k, &at) in at.iter().enumerate() {
                    if at < keys[j].time {
                        j = 0;
                    }
                    while j + 2 < keys.len() && keys[j + 1].time <= at {
                        j += 1;
                    }
                    let (a, c) = (&keys[j], &keys[(j + 1).min(keys.len() - 1)]);
                    let f = if c.time > a.time { ((at - a.time) / (c.time - a.time)).clamp(0.0, 1.0) } else { 0.0 };
                    t[k * bones + b] = posewarp::math::quat_lerp(a.rotation, c.rotation, f);
                }
            }
            black_box(&t);
        });
        let ours = time(9, 40, |_| {
            black_box(Warping::new(black_box(wk), black_box(p), WarpConfig::default()).unwrap());
        });
        let (cw, cp) = (clip_data(wk), clip_data(p));
        let original = match orig::run_init(&cw, &cp, &[], &[]) {
            Ok(_) => Some(time(9, 10, |_| {
                black_box(orig::run_init(black_box(&cw), &cp, &[], &[]).unwrap());
            })),
            Err(e) => {
                println!("  ({name}: the transcription refuses it: {e})");
                None
            }
        };
        let us = |ns: f64| ns / 1e3;
        println!(
            "  {name:<34} {:>9.1} {:>9.1} {:>9} {:>10.1}x {:>11}",
            us(floor),
            us(ours),
            original.map_or("-".into(), |o| format!("{:.1}", us(o))),
            ours / floor,
            original.map_or("-".into(), |o| format!("{:.2}x", o / ours)),
        );
    }

    // reading: the warp of the walk under the crouch
    let crouch = builtin::clip("crouch").unwrap();
    let warp = Warping::new(&walk, &crouch, WarpConfig::default()).unwrap();
    let bones = warp.bone_count();
    let mut out = vec![Quat::IDENTITY; bones];
    let mut read = |src: Source, b: usize, t: f32| {
        warp.rotations(src, t, &mut out).unwrap();
        out[b]
    };
    let warped = table(bones, w.start, w.end, n, |b, t| read(Source::Warped, b, t));
    let walked = table(bones, w.start, w.end, n, |b, t| walk.rotation(b, t).unwrap());
    // the warp's table in the walk table's hemisphere (a blend without a sign test)
    let aligned: Vec<Quat> = warped.iter().zip(&walked).map(|(r, a)| if r.dot(*a) < 0.0 { -*r } else { *r }).collect();
    let locate = |t: f32| {
        let x = ((t - w.start) * w.rate).clamp(0.0, (n - 1) as f32);
        let k = (x as usize).min(n - 2);
        (k, x - k as f32)
    };
    let one = |t: f32, out: &mut [Quat]| {
        let (k, f) = locate(t);
        let (a, b) = (&warped[k * bones..(k + 1) * bones], &warped[(k + 1) * bones..(k + 2) * bones]);
        for i in 0..bones {
            out[i] = nlerp(a[i], b[i], f);
        }
    };
    let three = |t: f32, weight: f32, out: &mut [Quat]| {
        let (k, f) = locate(t);
        let r = k * bones..(k + 1) * bones;
        let s = (k + 1) * bones..(k + 2) * bones;
        let (wa, wb, ra, rb) = (&walked[r.clone()], &walked[s.clone()], &aligned[r], &aligned[s]);
        for i in 0..bones {
            out[i] = nlerp(nlerp(wa[i], wb[i], f), nlerp(ra[i], rb[i], f), weight);
        }
    };
    let mut out = vec![Quat::IDENTITY; bones];
    let (rounds, iters) = (15, 20_000);
    let floor_one = time(rounds, iters, |i| one(black_box(4.0 + (i & 7) as f32 * 1e-3), black_box(&mut out)));
    let floor_three =
        time(rounds, iters, |i| three(black_box(2.7 + (i & 7) as f32 * 1e-3), black_box(0.4), black_box(&mut out)));
    let per_bone = |ns: f64| ns / bones as f64;
    println!("\nreading all {bones} bones at one time (ns per bone; ratios to the floor measured in this run)");
    for (name, src, t, floor, which) in [
        ("warped, t = 4.0", Source::Warped, 4.0f32, floor_one, "one LERP"),
        ("blended, in a ramp (t = 2.7)", Source::Blended, 2.7, floor_three, "three LERPs"),
        ("blended, outside the schedule (t = 7.3)", Source::Blended, 7.3, floor_one, "one LERP"),
    ] {
        let ours = time(rounds, iters, |i| {
            warp.rotations(src, black_box(t + (i & 7) as f32 * 1e-3), black_box(&mut out)).unwrap()
        });
        println!(
            "  {name:<40} {:6.2}   floor ({which}) {:6.2}   {:5.2}x",
            per_bone(ours),
            per_bone(floor),
            ours / floor
        );
    }

    // a crowd: 1,000 characters, each its own warp (of the seven poses) and time through the schedule
    let poses: Vec<Clip> = builtin::POSE_NAMES.iter().map(|n| builtin::clip(n).unwrap()).collect();
    let warps: Vec<Warping> = poses.iter().map(|p| Warping::new(&walk, p, WarpConfig::default()).unwrap()).collect();
    let mut buf = vec![Quat::IDENTITY; 1000 * bones];
    let crowd = time(9, 20, |_| {
        for (i, out) in buf.chunks_mut(bones).enumerate() {
            let t = 2.0 + (i % 400) as f32 * 0.01;
            warps[i % warps.len()].rotations(Source::Blended, t, out).unwrap();
        }
        black_box(&buf);
    });
    let crowd_floor = time(9, 20, |_| {
        for (i, out) in buf.chunks_mut(bones).enumerate() {
            three(2.0 + (i % 400) as f32 * 0.01, 0.5, out);
        }
        black_box(&buf);
    });
    println!(
        "\n1,000 characters x {bones} bones, blended, spread over the schedule: {:.1} µs, floor (three LERPs, one table) {:.1} µs, {:.2}x",
        crowd / 1e3,
        crowd_floor / 1e3,
        crowd / crowd_floor
    );
}
