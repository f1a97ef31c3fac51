//! The filter bank (thesis 6.4) measured side by side in one run and printed
//! as ratios; no figure is asserted. Cases: 35 bones x 61 samples x all
//! bands, and the thesis's own example in 6.4.2 (2 s at 15 Hz, 4 bands, 3
//! channels).
//!
//! - floor: the cascade's arithmetic alone on the same signals, into a
//!   caller's buffers (five taps a sample and level over a padded copy, then
//!   the gained sum), the least work for the same bands (the clamped edge
//!   rule's; the legacy rule's edges are the original's arithmetic);
//! - peer: the transcription of the original's `calculateLowPass` (C++,
//!   tests/legacy), which samples the clip first: it is set beside the
//!   library's sampling plus its filter (the transcription also fills the
//!   original's quaternion array, and its arrays cross the bridge: a little
//!   more work than ours).

mod common;
#[path = "../tests/common/legacy_clip.rs"]
mod legacy_clip;
#[path = "common/timing.rs"]
mod timing;

use std::hint::black_box;

use common::clip35;
use legacy_clip::clip_data;
use posewarp::filter::{EdgeRule, FilterBank};
use posewarp::{Clip, Mode, MorphData, SampleWindow, Signals, builtin};
use posewarp_legacy as orig;
use timing::time;

/// The floor: every channel of `s` through `bands - 1` low passes (the
/// kernel 1/16, 1/4, 3/8, 1/4, 1/16 dilated by 2^k over a copy padded with
/// the end samples, one straight loop a channel), into `low`, then the
/// gained sum into `out`.
fn floor(s: &Signals, bands: usize, gains: &[f32], low: &mut [f32], pad: &mut Vec<f32>, out: &mut [f32]) {
    let (n, per) = (s.sample_count(), s.raw().len());
    low[..per].copy_from_slice(s.raw());
    for k in 0..bands - 1 {
        let d = 1usize << k;
        let (done, rest) = low.split_at_mut((k + 1) * per);
        for (src, dst) in done[k * per..].chunks_exact(n).zip(rest[..per].chunks_exact_mut(n)) {
            pad.clear();
            pad.extend(std::iter::repeat_n(src[0], 2 * d));
            pad.extend_from_slice(src);
            pad.extend(std::iter::repeat_n(src[n - 1], 2 * d));
            let p = &pad[..n + 4 * d];
            for (i, o) in dst.iter_mut().enumerate() {
                *o = 0.375 * p[i + 2 * d] + 0.25 * (p[i + d] + p[i + 3 * d]) + 0.0625 * (p[i] + p[i + 4 * d]);
            }
        }
    }
    out.fill(0.0);
    let last = bands - 1;
    for (o, b) in out.iter_mut().zip(&low[last * per..]) {
        *o += gains[last] * b;
    }
    for k in (0..last).rev() {
        for ((o, a), b) in out.iter_mut().zip(&low[k * per..(k + 1) * per]).zip(&low[(k + 1) * per..]) {
            *o += gains[k] * (a - b);
        }
    }
}

fn main() {
    let walk35 = clip35(&builtin::walk());
    let s35 = MorphData::from_clip(&walk35, SampleWindow::default()).unwrap().signals().clone();
    let one = Clip::new(vec![builtin::walk().tracks()[13].clone()]).unwrap();
    let thesis =
        MorphData::from_clip(&one, SampleWindow { start: 2.0, end: 4.0, rate: 15.0 }).unwrap().signals().clone();

    println!("filter bank (µs; ratios measured in this run)");
    for (name, s, edges) in [
        ("35 bones x 61 samples, filter and gained sum", &s35, EdgeRule::Clamp),
        ("35 bones x 61 samples, the legacy edge rule", &s35, EdgeRule::Legacy),
        ("thesis 6.4.2: one bone, 31 samples", &thesis, EdgeRule::Clamp),
    ] {
        let bands = FilterBank::new(s, edges).unwrap().band_count();
        let gains: Vec<f32> = (0..bands).map(|k| [1.0, 0.5, 1.0, 1.5][k % 4]).collect();
        let (mut low, mut out) = (vec![0.0f32; bands * s.raw().len()], vec![0.0f32; s.raw().len()]);
        let mut pad = Vec::with_capacity(s.sample_count() + (4 << bands));
        let (rounds, iters) = (15, if s.bone_count() > 1 { 200 } else { 20_000 });
        let ours = time(rounds, iters, |_| {
            black_box(FilterBank::new(black_box(s), edges).unwrap().sum(&gains).unwrap());
        });
        let least =
            time(rounds, iters, |_| floor(black_box(s), bands, &gains, &mut low, &mut pad, black_box(&mut out)));
        println!(
            "  {name:<46} {bands} bands  ours {:8.2}  floor {:8.2}  {:5.2}x",
            ours / 1e3,
            least / 1e3,
            ours / least
        );
    }

    // against the original: sampling (2..6 s at 15 Hz) and the low passes, from the clip
    let data = clip_data(&walk35);
    let original = time(9, 20, |_| {
        black_box(orig::run_filter(black_box(&data)).unwrap());
    });
    let ours = time(9, 20, |_| {
        let m = MorphData::from_clip_in(black_box(&walk35), SampleWindow::default(), Mode::Legacy).unwrap();
        black_box(m.filter_bank().unwrap().low_pass(0, 1, posewarp::Channel::Pitch).unwrap()[0]);
    });
    println!(
        "  35 bones from the clip, sampled and low-passed: ours (legacy mode) {:.1}, the transcription {:.1}: {:.2}x",
        ours / 1e3,
        original / 1e3,
        original / ours
    );
}
