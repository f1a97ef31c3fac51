//! Time-warp figures (printed, never asserted): the thesis's configuration,
//! 35 bones x 3 channels of 61 x 61 grids (4 s at 15 Hz).
//!
//! Times, in one run and on the same input, the transcription of the
//! original's `CSederberg` (C++, tests/legacy: the peer), the library's
//! legacy mode (the same arithmetic in Rust), the default mode, and a floor:
//! a plain dynamic time warp over the same grids (one cost a node, the
//! cheapest of three predecessors, no stretching or bending terms, no path
//! read back), the least a warp over these grids does. Prints medians and
//! their ratios.

mod common;

use std::time::{Duration, Instant};

use common::clip35;
use posewarp::compose::warp_signals_in;
use posewarp::timewarp::{WorkParams, warp, warp_signals};
use posewarp::{Mode, MorphData, SampleWindow, Signals, builtin};
use posewarp_legacy as orig;
use std::hint::black_box;

struct Input {
    walk: MorphData,
    run: MorphData,
    walk_bank: orig::BankData,
    run_bank: orig::BankData,
}

/// One band (the signals) as the transcription's CMorphData holds it.
fn bank(s: &Signals, times: &[f32]) -> orig::BankData {
    let (bones, n) = (s.bone_count(), s.sample_count());
    let (mut t, mut euler) = (Vec::new(), Vec::new());
    for bone in 0..bones {
        for (i, &ti) in times.iter().enumerate().take(n) {
            t.push(ti);
            let e = s.euler(bone, i);
            euler.extend_from_slice(&[e.pitch, e.heading, e.bank]);
        }
    }
    orig::BankData { bones, samples: n, bands: 1, times: t, euler }
}

fn input() -> Input {
    let w = SampleWindow::default();
    let walk = MorphData::from_clip_in(&clip35(&builtin::walk()), w, Mode::Legacy).unwrap();
    let run = MorphData::from_clip_in(&clip35(&builtin::run()), w, Mode::Legacy).unwrap();
    let t = posewarp::legacy::sample_times(w).unwrap();
    let (walk_bank, run_bank) = (bank(walk.signals(), &t), bank(run.signals(), &t));
    Input { walk, run, walk_bank, run_bank }
}

/// Median wall time of `f` over `runs` runs after one warm-up.
fn median(runs: usize, mut f: impl FnMut()) -> Duration {
    f();
    let mut v: Vec<Duration> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    v.sort();
    v[runs / 2]
}

/// The floor: a plain DTW over the grid of `a` against `b` (one absolute
/// difference a node, the cheapest of three predecessors), in `row`; returns
/// the last node's cost.
fn dtw(a: &[f32], b: &[f32], row: &mut Vec<f32>) -> f32 {
    row.clear();
    row.resize(b.len() + 1, f32::INFINITY);
    row[0] = 0.0;
    for &x in a {
        let mut diag = row[0];
        row[0] = f32::INFINITY;
        for (j, &y) in b.iter().enumerate() {
            let up = row[j + 1];
            let best = diag.min(up).min(row[j]);
            diag = up;
            row[j + 1] = (x - y).abs() + best;
        }
    }
    row[b.len()]
}

fn main() {
    let x = input();
    let p = WorkParams::default();
    let (walk, run) = (x.walk.signals(), x.run.signals());
    let channels = [posewarp::Channel::Pitch, posewarp::Channel::Heading, posewarp::Channel::Bank];
    let mut row = Vec::new();
    // the run warped against the walk: CSederberg(a = run, b = walk), down = run
    let transcription = median(5, || {
        black_box(orig::run_sederberg(&x.run_bank, &x.walk_bank).expect("the transcription runs on this input"));
    });
    let legacy = median(5, || {
        black_box(warp_signals_in(run, walk, &p, Mode::Legacy).unwrap());
    });
    let default = median(21, || {
        black_box(warp_signals(walk, run, &p).unwrap());
    });
    let floor = median(21, || {
        for bone in 0..walk.bone_count() {
            for c in channels {
                black_box(dtw(black_box(walk.channel(bone, c)), run.channel(bone, c), &mut row));
            }
        }
    });
    let one = median(201, || {
        black_box(
            warp(
                black_box(run.channel(13, posewarp::Channel::Pitch)),
                walk.channel(13, posewarp::Channel::Pitch),
                1.0 / 15.0,
                &p,
            )
            .unwrap(),
        );
    });
    let one_floor = median(201, || {
        black_box(dtw(
            black_box(run.channel(13, posewarp::Channel::Pitch)),
            walk.channel(13, posewarp::Channel::Pitch),
            &mut row,
        ));
    });
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let r = |a: Duration, b: Duration| a.as_secs_f64() / b.as_secs_f64();
    println!("\ntime warp, 35 bones x 3 channels, 61 x 61 grids (median of runs, one process):");
    println!(
        "  transcription (C++ CSederberg) {:>9.3} ms   {:>6.1} x default",
        ms(transcription),
        r(transcription, default)
    );
    println!("  legacy mode (Rust)             {:>9.3} ms   {:>6.1} x default", ms(legacy), r(legacy, default));
    println!(
        "  default mode (exact DP)        {:>9.3} ms   {:>6.1} x default   {:>5.2} x floor",
        ms(default),
        1.0,
        r(default, floor)
    );
    println!("  floor (plain DTW, same grids)  {:>9.3} ms", ms(floor));
    println!("  transcription / legacy: {:.1}", r(transcription, legacy));
    println!(
        "one 61 x 61 grid: default {:.1} µs, floor {:.1} µs, {:.2}x (the character's 105 grids go eight at a time)\n",
        one.as_secs_f64() * 1e6,
        one_floor.as_secs_f64() * 1e6,
        r(one, one_floor)
    );
}
