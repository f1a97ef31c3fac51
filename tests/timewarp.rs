//! The time warp (thesis 6.5, 6.6): path rules, exact optimum, map recovery,
//! and the out-of-phase blend it exists for.

use crate::common;

use common::Rng;
use posewarp::timewarp::{Move, WorkParams, scale_for, warp};

fn check_path(path: &[(usize, usize)], n: usize, m: usize) {
    assert_eq!(path[0], (0, 0));
    assert_eq!(*path.last().unwrap(), (n - 1, m - 1));
    let mut prev: Option<Move> = None;
    for w in path.windows(2) {
        let (di, dj) = (w[1].0 as isize - w[0].0 as isize, w[1].1 as isize - w[0].1 as isize);
        let mv = match (di, dj) {
            (1, 1) => Move::Diagonal,
            (0, 1) => Move::Across,
            (1, 0) => Move::Down,
            _ => panic!("illegal step {:?} -> {:?}", w[0], w[1]),
        };
        if let Some(p) = prev {
            assert!(mv.may_follow(p), "{p:?} then {mv:?} at {:?}", w[1]);
        }
        prev = Some(mv);
    }
}

/// The work of a path, computed here from the documented terms (independent of the DP).
fn path_cost(path: &[(usize, usize)], t: &[f32], s: &[f32], dt: f32, p: &WorkParams) -> f32 {
    let k = scale_for(t, s, dt);
    let seg = |v: &[f32], a: usize, b: usize| if a == b { None } else { Some((dt, (v[b] - v[a]) * k)) };
    let len = |v: Option<(f32, f32)>| v.map_or(0.0, |(x, y)| (x * x + y * y).sqrt());
    let mut total = 0.0;
    for q in 1..path.len() {
        let (a, b) = (path[q - 1], path[q]);
        let (ts, ss) = (seg(t, a.0, b.0), seg(s, a.1, b.1));
        let (l0, l1) = (len(ts), len(ss));
        let den = (1.0 - p.cs) * l0.min(l1) + p.cs * l0.max(l1);
        total += p.stretch_weight * if den > 0.0 { p.ks * (l1 - l0).abs().powf(p.es) / den } else { 0.0 };
        if q >= 2 {
            let z = path[q - 2];
            let (pts, pss) = (seg(t, z.0, a.0), seg(s, z.1, a.1));
            let turn = |x: Option<(f32, f32)>, y: Option<(f32, f32)>| match (x, y) {
                (Some(x), Some(y)) => {
                    let d = y.1.atan2(y.0) - x.1.atan2(x.0);
                    (d + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI
                }
                _ => 0.0,
            };
            let dtheta = (turn(pts, ts) - turn(pss, ss)).abs();
            total += p.bend_weight * p.kb * dtheta.powf(p.eb);
        }
    }
    total
}

fn all_paths(n: usize, m: usize) -> Vec<Vec<(usize, usize)>> {
    fn go(p: &mut Vec<(usize, usize)>, last: Option<Move>, n: usize, m: usize, out: &mut Vec<Vec<(usize, usize)>>) {
        let (i, j) = *p.last().unwrap();
        if (i, j) == (n - 1, m - 1) {
            out.push(p.clone());
            return;
        }
        for (mv, di, dj) in [(Move::Diagonal, 1, 1), (Move::Across, 0, 1), (Move::Down, 1, 0)] {
            if i + di >= n || j + dj >= m || last.is_some_and(|l| !mv.may_follow(l)) {
                continue;
            }
            p.push((i + di, j + dj));
            go(p, Some(mv), n, m, out);
            p.pop();
        }
    }
    let mut out = Vec::new();
    go(&mut vec![(0, 0)], None, n, m, &mut out);
    out
}

#[test]
fn the_dp_finds_the_brute_force_optimum_on_small_grids() {
    let mut rng = Rng(77);
    let p = WorkParams::default();
    for n in 3..=6 {
        for m in 3..=6 {
            for _ in 0..4 {
                let t: Vec<f32> = (0..n).map(|_| rng.range(-0.5, 0.5)).collect();
                let s: Vec<f32> = (0..m).map(|_| rng.range(-0.5, 0.5)).collect();
                let w = warp(&t, &s, 1.0 / 15.0, &p).unwrap();
                check_path(&w.path, n, m);
                let best =
                    all_paths(n, m).iter().map(|q| path_cost(q, &t, &s, 1.0 / 15.0, &p)).fold(f32::MAX, f32::min);
                let mine = path_cost(&w.path, &t, &s, 1.0 / 15.0, &p);
                assert!((mine - w.cost).abs() <= 1e-4 * (1.0 + best), "{n}x{m}: reported {} recomputed {mine}", w.cost);
                assert!((w.cost - best).abs() <= 1e-4 * (1.0 + best), "{n}x{m}: DP {} brute force {best}", w.cost);
            }
        }
    }
}

#[test]
fn paths_obey_the_rules_on_random_signals() {
    let mut rng = Rng(5);
    for _ in 0..30 {
        let (n, m) = (3 + (rng.next_u64() % 40) as usize, 3 + (rng.next_u64() % 40) as usize);
        let t: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
        let s: Vec<f32> = (0..m).map(|_| rng.range(-1.0, 1.0)).collect();
        let w = warp(&t, &s, 1.0 / 15.0, &WorkParams::default()).unwrap();
        check_path(&w.path, n, m);
        assert_eq!(w.warped.len(), n, "the result has the target's sample count");
    }
}

#[test]
fn a_known_time_map_is_recovered() {
    // source: g sampled uniformly; target: g read through a smooth monotone map phi
    let (n, dt) = (61usize, 1.0f32 / 15.0);
    let total = (n - 1) as f32 * dt;
    let g = |t: f32| 0.4 * (2.0 * std::f32::consts::PI * t / 1.1).sin() + 0.1 * (t * 3.0).cos();
    let phi = |t: f32| total * (t / total + 0.12 * (std::f32::consts::PI * t / total).sin()) / 1.0;
    let source: Vec<f32> = (0..n).map(|j| g(j as f32 * dt)).collect();
    let target: Vec<f32> = (0..n).map(|i| g(phi(i as f32 * dt))).collect();
    let w = warp(&target, &source, dt, &WorkParams::default()).unwrap();
    // for each target sample, the mean source index the path pairs it with
    let mut err = 0.0;
    for i in 0..n {
        let js: Vec<usize> = w.path.iter().filter(|p| p.0 == i).map(|p| p.1).collect();
        let j = js.iter().sum::<usize>() as f32 / js.len() as f32;
        err += (j - phi(i as f32 * dt) / dt).abs();
    }
    let mean = err / n as f32;
    assert!(mean <= 1.0, "mean error {mean} samples");
    // and the warped source follows the target
    let diff: f32 = w.warped.iter().zip(&target).map(|(a, b)| (a - b).abs()).sum::<f32>() / n as f32;
    assert!(diff < 0.05, "mean |warped - target| {diff}");
}

#[test]
fn out_of_phase_walks_blend_without_cancelling() {
    let walk = posewarp::builtin::walk();
    let window = posewarp::SampleWindow::default();
    let a = posewarp::MorphData::from_clip(&walk, window).unwrap();
    let shifted = posewarp::SampleWindow { start: window.start + 0.55, end: window.end + 0.55, rate: window.rate };
    let b = posewarp::MorphData::from_clip(&walk, shifted).unwrap();
    let thigh = 13;
    let (x, y) =
        (a.signals().channel(thigh, posewarp::Channel::Pitch), b.signals().channel(thigh, posewarp::Channel::Pitch));
    let amp = |v: &[f32]| v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min);
    let plain: Vec<f32> = x.iter().zip(y).map(|(p, q)| 0.5 * (p + q)).collect();
    let w = warp(x, y, 1.0 / 15.0, &WorkParams::default()).unwrap();
    let warped: Vec<f32> = x.iter().zip(&w.warped).map(|(p, q)| 0.5 * (p + q)).collect();
    let (full, flat, kept) = (amp(x), amp(&plain), amp(&warped));
    eprintln!("swing: walk {full:.3}, plain 50/50 {flat:.3}, time-warped 50/50 {kept:.3} rad");
    assert!(flat < 0.5 * full, "the plain blend cancels");
    assert!(kept >= 0.9 * full, "the time-warped blend keeps the swing");
}

#[test]
fn bad_input_is_refused() {
    let p = WorkParams::default();
    assert!(matches!(warp(&[0.0, 1.0], &[0.0, 1.0, 2.0], 0.1, &p), Err(posewarp::Error::TooShort { .. })));
    assert!(matches!(warp(&[0.0, f32::NAN, 1.0], &[0.0, 1.0, 2.0], 0.1, &p), Err(posewarp::Error::NonFinite { .. })));
    let neg = WorkParams { bend_weight: -1.0, ..p };
    assert!(matches!(warp(&[0.0; 3], &[0.0; 3], 0.1, &neg), Err(posewarp::Error::InvalidWeight { .. })));
    let big = vec![0.0f32; 3000];
    assert!(matches!(warp(&big, &big, 0.1, &p), Err(posewarp::Error::TooLarge { .. })));
}

/// Cycle length and swing of one channel of a clip over [0, duration], measured
/// from the signal: mean crossings give the cycles, max - min the swing.
fn cycle_and_swing(clip: &posewarp::Clip, bone: usize, start: f32, seconds: f32) -> (f32, f32) {
    let v: Vec<f32> = (0..=(seconds * 100.0) as usize)
        .map(|k| posewarp::euler::to_euler(clip.rotation(bone, start + k as f32 * 0.01).unwrap()).pitch)
        .collect();
    let mean = v.iter().sum::<f32>() / v.len() as f32;
    let crossings: Vec<usize> = (1..v.len()).filter(|&k| (v[k - 1] - mean) < 0.0 && (v[k] - mean) >= 0.0).collect();
    let period = (crossings[crossings.len() - 1] - crossings[0]) as f32 * 0.01 / (crossings.len() - 1) as f32;
    let swing = v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min);
    (period, swing)
}

#[test]
fn walk_and_run_make_a_jog_between_them() {
    use posewarp::SampleWindow;
    let (walk, run) = (posewarp::builtin::walk(), posewarp::builtin::run());
    let wa = SampleWindow { start: 2.0, end: 2.0 + 4.0 * 1.1, rate: 15.0 };
    let wb = SampleWindow { start: 2.0, end: 2.0 + 4.0 * 0.7, rate: 15.0 };
    let jog = posewarp::compose::blend(&walk, wa, &run, wb, 0.5, &WorkParams::default()).unwrap();
    let thigh = 13;
    let (pw, sw) = cycle_and_swing(&walk, thigh, 2.0, 4.4);
    let (pr, sr) = cycle_and_swing(&run, thigh, 2.0, 2.8);
    let (pj, sj) = cycle_and_swing(&jog, thigh, 0.0, jog.duration());
    eprintln!("cycle: walk {pw:.3} s, run {pr:.3} s, jog {pj:.3} s; swing: walk {sw:.3}, run {sr:.3}, jog {sj:.3} rad");
    assert!(pr < pj && pj < pw, "jog cycle {pj} between {pr} and {pw}");
    assert!(sw.min(sr) < sj && sj < sw.max(sr), "jog swing {sj} between {sw} and {sr}");
    assert!((jog.duration() - 3.6).abs() < 0.1, "duration {}", jog.duration());
    // weights at the ends give the inputs' timing back
    let only_run = posewarp::compose::blend(&walk, wa, &run, wb, 0.0, &WorkParams::default()).unwrap();
    assert!((only_run.duration() - 2.8).abs() < 0.07);
    assert!(matches!(
        posewarp::compose::blend(&walk, wa, &run, wb, 1.5, &WorkParams::default()),
        Err(posewarp::Error::InvalidWeight { .. })
    ));
}

#[test]
fn every_signal_of_a_character_is_warped() {
    let walk = posewarp::builtin::walk();
    let a = posewarp::MorphData::from_clip(&walk, posewarp::SampleWindow::default()).unwrap();
    let b = posewarp::MorphData::from_clip(&posewarp::builtin::run(), posewarp::SampleWindow::default()).unwrap();
    let w = posewarp::timewarp::warp_signals(b.signals(), a.signals(), &WorkParams::default()).unwrap();
    assert_eq!(w.paths.len(), 21 * 3);
    assert_eq!(w.warped.sample_count(), b.sample_count());
    for p in &w.paths {
        check_path(p, 61, 61);
    }
    let other = posewarp::MorphData::from_clip(
        &posewarp::Clip::pose(&[glam::Quat::IDENTITY; 3]).unwrap(),
        posewarp::SampleWindow::default(),
    )
    .unwrap();
    assert!(matches!(
        posewarp::timewarp::warp_signals(b.signals(), other.signals(), &WorkParams::default()),
        Err(posewarp::Error::BoneCountMismatch { .. })
    ));
}

#[test]
fn the_filtered_case_warps_every_band() {
    let window = posewarp::SampleWindow::default();
    let a = posewarp::MorphData::from_clip(&posewarp::builtin::walk(), window).unwrap();
    // a copy of itself: every band's warp is the identity, so the sum is the signal
    let same = posewarp::compose::warp_bands(&a, &a, &[1.0; 5], &WorkParams::default()).unwrap();
    let worst = same.raw().iter().zip(a.signals().raw()).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
    assert!(worst < 1e-5, "identity warp of the bands differs by {worst}");
    let shifted = posewarp::SampleWindow { start: 2.55, end: 6.55, rate: 15.0 };
    let b = posewarp::MorphData::from_clip(&posewarp::builtin::walk(), shifted).unwrap();
    let w = posewarp::compose::warp_bands(&a, &b, &[1.0; 5], &WorkParams::default()).unwrap();
    assert_eq!(w.sample_count(), 61);
    assert!(matches!(
        posewarp::compose::warp_bands(&a, &b, &[1.0; 4], &WorkParams::default()),
        Err(posewarp::Error::GainCount { .. })
    ));
}
