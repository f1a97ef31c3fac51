//! Time-warp figures (printed, never asserted): the thesis's configuration,
//! 35 bones x 3 channels of 61 x 61 grids (4 s at 15 Hz), in the default mode.

mod common;

use common::clip35;
use criterion::{Criterion, black_box, criterion_group, criterion_main};
use posewarp::timewarp::{WorkParams, warp, warp_signals};
use posewarp::{MorphData, SampleWindow, builtin};

fn timewarp(c: &mut Criterion) {
    let a = MorphData::from_clip(&clip35(&builtin::walk()), SampleWindow::default()).unwrap();
    let b = MorphData::from_clip(&clip35(&builtin::run()), SampleWindow::default()).unwrap();
    let p = WorkParams::default();
    let mut g = c.benchmark_group("timewarp");
    g.sample_size(20);
    g.bench_function("one_61x61_grid", |bch| {
        bch.iter(|| {
            warp(
                black_box(b.signals().channel(13, posewarp::Channel::Pitch)),
                a.signals().channel(13, posewarp::Channel::Pitch),
                1.0 / 15.0,
                &p,
            )
            .unwrap()
        })
    });
    g.bench_function("character_35_bones_x_3_channels_61x61", |bch| {
        bch.iter(|| warp_signals(black_box(b.signals()), a.signals(), &p).unwrap())
    });
    g.finish();
}

criterion_group!(benches, timewarp);
criterion_main!(benches);
