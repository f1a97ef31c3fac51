//! Filter bank figures (printed, never asserted): 35 bones x 61 samples x all
//! bands, and the thesis's own example in 6.4.2 (2 s at 15 Hz, 4 bands, 3 channels).

mod common;

use common::clip35;
use criterion::{Criterion, criterion_group, criterion_main};
use posewarp::filter::{EdgeRule, FilterBank};
use posewarp::{Clip, MorphData, SampleWindow, builtin};
use std::hint::black_box;

fn filter(c: &mut Criterion) {
    let s35 = MorphData::from_clip(&clip35(&builtin::walk()), SampleWindow::default()).unwrap().signals().clone();
    let one = Clip::new(vec![builtin::walk().tracks()[13].clone()]).unwrap();
    let thesis =
        MorphData::from_clip(&one, SampleWindow { start: 2.0, end: 4.0, rate: 15.0 }).unwrap().signals().clone();
    let mut g = c.benchmark_group("filter");
    g.bench_function("35_bones_61_samples_5_bands_filter_and_sum", |b| {
        b.iter(|| {
            let bank = FilterBank::new(black_box(&s35), EdgeRule::Clamp).unwrap();
            bank.sum(&[1.0, 0.5, 1.0, 1.5, 1.0]).unwrap()
        })
    });
    g.bench_function("35_bones_61_samples_legacy_edges", |b| {
        b.iter(|| FilterBank::new(black_box(&s35), EdgeRule::Legacy).unwrap())
    });
    g.bench_function("thesis_6_4_2_one_bone_31_samples_4_bands", |b| {
        b.iter(|| {
            let bank = FilterBank::new(black_box(&thesis), EdgeRule::Clamp).unwrap();
            bank.sum(&[1.0, 1.0, 1.0, 1.0]).unwrap()
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(50).measurement_time(std::time::Duration::from_secs(2));
    targets = filter
}
criterion_main!(benches);
