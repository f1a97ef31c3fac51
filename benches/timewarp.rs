//! Time-warp figures (printed, never asserted): the thesis's configuration,
//! 35 bones x 3 channels of 61 x 61 grids (4 s at 15 Hz).
//!
//! `side_by_side` times, in one run and on the same input, the transcription
//! of the original's `CSederberg` (C++, tests/legacy), the library's legacy
//! mode (the same arithmetic in Rust) and the default mode, and prints the
//! medians with their ratios. Criterion then measures each on its own.

mod common;

use std::time::{Duration, Instant};

use common::clip35;
use criterion::{Criterion, criterion_group, criterion_main};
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

fn side_by_side(_: &mut Criterion) {
    let x = input();
    let p = WorkParams::default();
    // the run warped against the walk: CSederberg(a = run, b = walk), down = run
    let transcription = median(5, || {
        black_box(orig::run_sederberg(&x.run_bank, &x.walk_bank).expect("the transcription runs on this input"));
    });
    let legacy = median(5, || {
        black_box(warp_signals_in(x.run.signals(), x.walk.signals(), &p, Mode::Legacy).unwrap());
    });
    let default = median(21, || {
        black_box(warp_signals(x.walk.signals(), x.run.signals(), &p).unwrap());
    });
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!("\ntime warp, 35 bones x 3 channels, 61 x 61 grids (median of runs, one process):");
    println!(
        "  transcription (C++ CSederberg) {:>9.3} ms   {:>6.1} x default",
        ms(transcription),
        ms(transcription) / ms(default)
    );
    println!("  legacy mode (Rust)             {:>9.3} ms   {:>6.1} x default", ms(legacy), ms(legacy) / ms(default));
    println!("  default mode (exact DP)        {:>9.3} ms   {:>6.1} x default", ms(default), 1.0);
    println!("  transcription / legacy: {:.1}\n", ms(transcription) / ms(legacy));
}

fn timewarp(c: &mut Criterion) {
    let x = input();
    let p = WorkParams::default();
    let mut g = c.benchmark_group("timewarp");
    g.sample_size(20);
    g.bench_function("one_61x61_grid", |bch| {
        bch.iter(|| {
            warp(
                black_box(x.run.signals().channel(13, posewarp::Channel::Pitch)),
                x.walk.signals().channel(13, posewarp::Channel::Pitch),
                1.0 / 15.0,
                &p,
            )
            .unwrap()
        })
    });
    g.bench_function("character_35_bones_x_3_channels_61x61", |bch| {
        bch.iter(|| warp_signals(black_box(x.walk.signals()), x.run.signals(), &p).unwrap())
    });
    g.bench_function("legacy_character_35x3", |bch| {
        bch.iter(|| warp_signals_in(black_box(x.run.signals()), x.walk.signals(), &p, Mode::Legacy).unwrap())
    });
    g.sample_size(10);
    g.bench_function("transcription_character_35x3", |bch| {
        bch.iter(|| orig::run_sederberg(black_box(&x.run_bank), &x.walk_bank).unwrap())
    });
    g.finish();
}

criterion_group!(benches, side_by_side, timewarp);
criterion_main!(benches);
