//! Criterion benchmarks of the realtime pose warp (printed, never asserted).
//!
//! - building a warp (sample, convert, shift, bake) for the built-in walk and a 35-bone clip
//! - evaluating all bones of a finished warp at one time
//! - 1,000 warped characters evaluated at one time

mod common;

use common::clip35;
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::Quat;
use posewarp::{Clip, Source, WarpConfig, Warping, builtin};
use std::hint::black_box;

/// A 35-bone walk and a 35-bone pose.
fn clip35_and_pose() -> (Clip, Clip) {
    let pose = Clip::pose(&(0..35).map(|i| Quat::from_rotation_x(0.02 * i as f32)).collect::<Vec<_>>()).unwrap();
    (clip35(&builtin::walk()), pose)
}

fn build(c: &mut Criterion) {
    let mut g = c.benchmark_group("build_warp");
    let walk = builtin::walk();
    let stoop = builtin::clip("stoop").unwrap();
    let (walk35, pose35) = clip35_and_pose();
    for (name, w, p) in [("builtin_21_bones", &walk, &stoop), ("clip_35_bones", &walk35, &pose35)] {
        g.throughput(Throughput::Elements(w.bone_count() as u64));
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| Warping::new(black_box(w), black_box(p), WarpConfig::default()).unwrap())
        });
    }
    g.finish();
}

fn evaluate(c: &mut Criterion) {
    let mut g = c.benchmark_group("evaluate_all_bones");
    let walk = builtin::walk();
    let warp = Warping::new(&walk, &builtin::clip("crouch").unwrap(), WarpConfig::default()).unwrap();
    let mut out = vec![Quat::IDENTITY; warp.bone_count()];
    g.throughput(Throughput::Elements(warp.bone_count() as u64));
    for (name, src, t) in [
        ("warped_t4.0", Source::Warped, 4.0f32),
        ("blended_ramp_t2.7", Source::Blended, 2.7),
        ("blended_walk_t7.3", Source::Blended, 7.3),
    ] {
        g.bench_function(name, |b| b.iter(|| warp.rotations(src, black_box(t), &mut out).unwrap()));
    }
    g.finish();

    let mut g = c.benchmark_group("crowd");
    let poses: Vec<Clip> = builtin::POSE_NAMES.iter().map(|n| builtin::clip(n).unwrap()).collect();
    let warps: Vec<Warping> = poses.iter().map(|p| Warping::new(&walk, p, WarpConfig::default()).unwrap()).collect();
    let mut buf = vec![Quat::IDENTITY; 1000 * 21];
    g.throughput(Throughput::Elements(1000 * 21));
    g.bench_function("1000_characters_blended", |b| {
        b.iter(|| {
            for (i, out) in buf.chunks_mut(21).enumerate() {
                // each character at its own time through the schedule
                let t = 2.0 + (i % 400) as f32 * 0.01;
                warps[i % warps.len()].rotations(Source::Blended, t, out).unwrap();
            }
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(50).measurement_time(std::time::Duration::from_secs(2));
    targets = build, evaluate
}
criterion_main!(benches);
