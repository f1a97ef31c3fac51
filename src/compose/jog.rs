//! The walk + run jog: two clips time warped onto each other along their
//! dominant channel, then blended (thesis 6.5, 7.2).

use glam::{Quat, Vec3};

use crate::clip::{Clip, PositionKey, RotationKey, Track};
use crate::error::{Error, Result, finite};
use crate::euler::{Channel, Euler, Signals, to_quat};
use crate::morph::MorphData;
use crate::sample::SampleWindow;
use crate::timewarp::{WorkParams, warp};

/// The channel whose motion is most one swing over both signal sets: the
/// largest energy in a single frequency (the strongest of its discrete
/// Fourier terms, mean removed, summed over the two sets). Its path sets the
/// timing of a whole-character blend. (Raw variance picked a knee, whose
/// walk bends twice a cycle, loading and swing, against once in the run:
/// its path paired a stance bend with a swing bend and the thighs
/// cancelled.)
pub fn dominant_channel(a: &Signals, b: &Signals) -> (usize, Channel) {
    let mut best = (0, Channel::Pitch, -1.0f32);
    for bone in 0..a.bone_count().min(b.bone_count()) {
        for c in Channel::ALL {
            let v = strongest_term(a.channel(bone, c)) + strongest_term(b.channel(bone, c));
            if v > best.2 {
                best = (bone, c, v);
            }
        }
    }
    (best.0, best.1)
}

/// Discrete Fourier terms [`strongest_term`] looks at: windows of up to
/// this many cycles (a blend's windows hold a few), at a cost of this many
/// passes over each channel.
const TERMS: usize = 32;

/// The largest squared magnitude of `v`'s discrete Fourier terms 1 to
/// [`TERMS`] (at most n/2; its mean removed), per sample squared: the energy
/// of its strongest single frequency. Goertzel's recurrence, in f64.
fn strongest_term(v: &[f32]) -> f32 {
    let n = v.len();
    if n < 3 {
        return 0.0;
    }
    let mean = v.iter().map(|&x| f64::from(x)).sum::<f64>() / n as f64;
    let mut best = 0.0f64;
    for k in 1..=(n / 2).min(TERMS) {
        let w = std::f64::consts::TAU * k as f64 / n as f64;
        let c = 2.0 * w.cos();
        let (mut s1, mut s2) = (0.0f64, 0.0f64);
        for &x in v {
            let s0 = f64::from(x) - mean + c * s1 - s2;
            (s2, s1) = (s1, s0);
        }
        best = best.max(s1 * s1 + s2 * s2 - c * s1 * s2);
    }
    (best / (n * n) as f64) as f32
}

/// Blends two clips after aligning them (thesis 6.5, 7.2: walk + run -> jog).
///
/// Each clip is sampled over its own window (give each a whole number of
/// cycles, the same number for both, so the blend loops); `a` is time warped
/// onto `b` along the path of their dominant channel, and along that path
/// every channel and the root translation are blended with weight `w` (0 is
/// `b`, 1 is `a`), and so are the sample times. The result is resampled at `b`'s
/// rate and timed from 0; its duration lies between the two windows'.
pub fn blend(
    a: &Clip,
    a_window: SampleWindow,
    b: &Clip,
    b_window: SampleWindow,
    w: f32,
    params: &WorkParams,
) -> Result<Clip> {
    finite(w, || "blend weight".into())?;
    if !(0.0..=1.0).contains(&w) {
        return Err(Error::InvalidWeight { what: "blend weight".into(), value: w });
    }
    if a.bone_count() != b.bone_count() {
        return Err(Error::BoneCountMismatch { expected: b.bone_count(), found: a.bone_count() });
    }
    let ma = MorphData::from_clip(a, a_window)?;
    let mb = MorphData::from_clip(b, b_window)?;
    let (sa, sb) = (ma.signals(), mb.signals());
    let (bone, ch) = dominant_channel(sa, sb);
    let dt = 1.0 / b_window.rate;
    let tw = warp(sb.channel(bone, ch), sa.channel(bone, ch), dt, params)?;
    // Blended time of each path node, then values resampled on a uniform grid.
    let ta = |j: usize| j as f32 / a_window.rate;
    let tb = |i: usize| i as f32 / b_window.rate;
    let times: Vec<f32> = tw.path.iter().map(|&(i, j)| (1.0 - w) * tb(i) + w * ta(j)).collect();
    let duration = *times.last().unwrap_or(&0.0);
    let rate = b_window.rate;
    let n_out = ((duration * rate) as f64 + 1e-4).floor() as usize + 1;
    let lerp_at = |t: f32, value: &dyn Fn(usize) -> f32| -> f32 {
        // times are non-decreasing along the path: find the bracketing nodes
        let hi = times.partition_point(|&x| x <= t).min(times.len() - 1);
        let lo = hi.saturating_sub(1);
        let span = times[hi] - times[lo];
        let f = if span > 0.0 { ((t - times[lo]) / span).clamp(0.0, 1.0) } else { 0.0 };
        value(lo) * (1.0 - f) + value(hi) * f
    };
    let bones = a.bone_count();
    let mut tracks = Vec::with_capacity(bones);
    for bone in 0..bones {
        let mut rotations = Vec::with_capacity(n_out);
        let mut prev = Quat::IDENTITY;
        // channel values along the path, a's made continuous with b's (whole turns)
        let node_euler = |k: usize| {
            let (i, j) = tw.path[k];
            let (eb, ea) = (sb.euler(bone, i), sa.euler(bone, j).nearest_to(sb.euler(bone, i)));
            [
                eb.pitch + w * (ea.pitch - eb.pitch),
                eb.heading + w * (ea.heading - eb.heading),
                eb.bank + w * (ea.bank - eb.bank),
            ]
        };
        let per_node: Vec<[f32; 3]> = (0..tw.path.len()).map(node_euler).collect();
        for s in 0..n_out {
            let t = s as f32 / rate;
            let e = Euler {
                pitch: lerp_at(t, &|k| per_node[k][0]),
                heading: lerp_at(t, &|k| per_node[k][1]),
                bank: lerp_at(t, &|k| per_node[k][2]),
            };
            let mut q = to_quat(e);
            if s > 0 && q.dot(prev) < 0.0 {
                q = -q;
            }
            prev = q;
            rotations.push(RotationKey { time: t, rotation: q });
        }
        let positions = if ma.bank().has_positions(bone) || mb.bank().has_positions(bone) {
            let (pa, pb) = (ma.bank().positions(), mb.bank().positions());
            let (na, nb) = (ma.sample_count(), mb.sample_count());
            let node_pos: Vec<Vec3> =
                tw.path.iter().map(|&(i, j)| pb[bone * nb + i].lerp(pa[bone * na + j], w)).collect();
            (0..n_out)
                .map(|s| {
                    let t = s as f32 / rate;
                    let p = Vec3::new(
                        lerp_at(t, &|k| node_pos[k].x),
                        lerp_at(t, &|k| node_pos[k].y),
                        lerp_at(t, &|k| node_pos[k].z),
                    );
                    PositionKey { time: t, position: p }
                })
                .collect()
        } else {
            Vec::new()
        };
        tracks.push(Track { rotations, positions });
    }
    Clip::new(tracks)
}

#[cfg(test)]
mod tests {
    use super::{TERMS, strongest_term};
    use crate::math::TestRng;

    #[test]
    fn goertzel_finds_the_strongest_fourier_term() {
        // against the terms summed directly, on seeded signals of several lengths
        let mut rng = TestRng(0x5eed_d0a1);
        for n in [3usize, 4, 17, 61, 128] {
            let v: Vec<f32> = (0..n).map(|_| rng.unit() * 2.0 - 1.0).collect();
            let mean = v.iter().map(|&x| f64::from(x)).sum::<f64>() / n as f64;
            let mut best = 0.0f64;
            for k in 1..=(n / 2).min(TERMS) {
                let (mut re, mut im) = (0.0f64, 0.0f64);
                for (i, &x) in v.iter().enumerate() {
                    let a = std::f64::consts::TAU * ((k * i) % n) as f64 / n as f64;
                    re += (f64::from(x) - mean) * a.cos();
                    im -= (f64::from(x) - mean) * a.sin();
                }
                best = best.max(re * re + im * im);
            }
            let direct = (best / (n * n) as f64) as f32;
            let got = strongest_term(&v);
            assert!((got - direct).abs() <= 1e-5 * direct.max(1e-6), "n = {n}: {got} vs {direct}");
        }
        // a swing once a cycle outweighs one of more variance that bends twice
        let n = 60;
        let once: Vec<f32> = (0..n).map(|i| (std::f32::consts::TAU * i as f32 / 20.0).sin()).collect();
        let twice: Vec<f32> = (0..n)
            .map(|i| {
                let a = std::f32::consts::TAU * i as f32 / 20.0;
                0.8 * a.sin() + 0.9 * (2.0 * a).sin()
            })
            .collect();
        let var = |v: &[f32]| v.iter().map(|x| x * x).sum::<f32>();
        assert!(var(&twice) > var(&once));
        assert!(strongest_term(&once) > strongest_term(&twice));
    }
}
