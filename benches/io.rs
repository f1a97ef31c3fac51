//! Loading figures, measured side by side in one run and printed as ratios
//! (no figure is asserted): the largest CMU capture in Debian's
//! assimp-testmodels (01_03.bvh: 31 joints x 4,511 frames), and glTF.
//!
//! - BVH floor: the motion section's numbers parsed into one array (every
//!   number read once, nothing built), the least a reader does;
//! - BVH write floor: the file's bytes copied into a new string (the least
//!   work that makes text of that size; formatting with std's `{:.4}` is
//!   slower than our writer, so it is no floor);
//! - glTF peer: the `gltf` crate's own parse of the document (ours builds on
//!   it, then resolves the buffers and builds the skeleton and clip).

#[path = "common/timing.rs"]
mod timing;

use std::hint::black_box;

use posewarp::io::{bvh, gltf};
use timing::time;

const BIG: &str = "/usr/share/assimp/models/BVH/01_03.bvh";
const SKIN: &str = "/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf";

fn read(path: &str) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}: install Debian's assimp-testmodels"))
}

/// The numbers after the `Frame Time` line, parsed.
fn motion_numbers(text: &str, out: &mut Vec<f32>) {
    out.clear();
    let at = text.find("Frame Time").expect("a BVH motion section");
    let body = &text[at..];
    let body = &body[body.find('\n').unwrap_or(body.len())..];
    out.extend(body.split_ascii_whitespace().map(|w| w.parse::<f32>().unwrap()));
}

fn main() {
    let big = read(BIG);
    let text = std::str::from_utf8(&big).unwrap();
    let ms = |ns: f64| ns / 1e6;
    let mut numbers = Vec::new();
    motion_numbers(text, &mut numbers);

    let parse = time(7, 3, |_| {
        black_box(bvh::parse(black_box(&big), "01_03.bvh").unwrap());
    });
    let load = time(7, 3, |_| {
        black_box(bvh::load(BIG).unwrap());
    });
    let floor = time(7, 3, |_| motion_numbers(black_box(text), black_box(&mut numbers)));
    let parsed = bvh::parse(&big, "01_03.bvh").unwrap();
    let write = time(7, 3, |_| {
        let (s, c) = (&parsed.skeleton, &parsed.clip);
        black_box(bvh::write(s, c, 0.0, c.duration(), 1.0 / parsed.frame_time).unwrap());
    });
    let mut back = String::with_capacity(big.len());
    let write_floor = time(7, 3, |_| {
        back.clear();
        back.push_str(black_box(text));
        black_box(&back);
    });
    println!(
        "BVH, 01_03 (31 joints x 4,511 frames, {:.1} MB; ms, ratios measured in this run)",
        big.len() as f64 / 1e6
    );
    println!(
        "  parse from memory       {:7.2}   floor (its {} numbers parsed) {:6.2}   {:5.2}x",
        ms(parse),
        numbers.len(),
        ms(floor),
        parse / floor
    );
    println!(
        "  load from its file      {:7.2}                                          {:5.2}x",
        ms(load),
        load / floor
    );
    println!(
        "  write back as BVH text  {:7.2}   floor (the bytes copied)      {:6.2}   {:5.2}x",
        ms(write),
        ms(write_floor),
        write / write_floor
    );

    let skin = read(SKIN);
    let ours = time(15, 200, |_| {
        black_box(gltf::parse(black_box(&skin), "simple_skin.gltf", None, gltf::AnimationRef::Index(0)).unwrap());
    });
    let peer = time(15, 200, |_| {
        black_box(::gltf::Gltf::from_slice(black_box(&skin)).unwrap());
    });
    println!(
        "glTF, simple_skin.gltf (embedded buffers): ours {:.1} µs, the gltf crate's parse alone {:.1} µs, {:.2}x",
        ours / 1e3,
        peer / 1e3,
        ours / peer
    );
}
