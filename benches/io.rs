//! Loading figures (printed, never asserted): the largest CMU capture in
//! Debian's assimp-testmodels (01_03.bvh: 31 joints x 4,511 frames), and glTF.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use posewarp::io::{bvh, gltf};

const BIG: &str = "/usr/share/assimp/models/BVH/01_03.bvh";
const SKIN: &str = "/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf";

fn read(path: &str) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}: install Debian's assimp-testmodels"))
}

fn loading(c: &mut Criterion) {
    let big = read(BIG);
    let mut g = c.benchmark_group("bvh");
    g.throughput(Throughput::Bytes(big.len() as u64));
    g.bench_function("parse_01_03_from_memory", |b| b.iter(|| bvh::parse(&big, "01_03.bvh").unwrap()));
    g.bench_function("load_01_03_from_file", |b| b.iter(|| bvh::load(BIG).unwrap()));
    let parsed = bvh::parse(&big, "01_03.bvh").unwrap();
    g.bench_function("write_01_03", |b| {
        b.iter(|| {
            bvh::write(&parsed.skeleton, &parsed.clip, 0.0, parsed.clip.duration(), 1.0 / parsed.frame_time).unwrap()
        })
    });
    g.finish();
    let skin = read(SKIN);
    c.bench_function("gltf/parse_simple_skin", |b| {
        b.iter(|| gltf::parse(&skin, "simple_skin.gltf", None, gltf::AnimationRef::Index(0)).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = loading
}
criterion_main!(benches);
