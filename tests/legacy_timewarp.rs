//! Differential tests of the time warp: the library's legacy mode
//! (`posewarp::legacy::sederberg`) against the transcription of the
//! original's `CSederberg` and `bSpline` (tests/legacy/cpp/graph.cpp), grid
//! costs, path and result, on synthetic signals, random signals (property
//! tests), the built-in clips and the CMU captures.

use crate::common;
use crate::data;

use posewarp::legacy::sederberg::{self, Point};
use posewarp::timewarp::WorkParams;
use posewarp::{Channel, Error, Mode, MorphData, SampleWindow, Signals, builtin};
use posewarp_legacy as orig;

/// Within 1e-5, relative where values are large.
fn close(a: f32, b: f32) -> bool {
    (a - b).abs() <= 1e-5 * (1.0 + a.abs().max(b.abs()))
}

fn points(times: &[f32], values: &[f32]) -> Vec<Point> {
    times.iter().copied().zip(values.iter().copied()).collect()
}

fn to_orig(p: &[Point]) -> Vec<orig::Point> {
    p.iter().map(|&(x, y)| orig::Point { x, y }).collect()
}

/// The original's sample times for a window (start + j / rate, in f32).
fn times(n: usize, start: f32, rate: f32) -> Vec<f32> {
    (0..n).map(|j| start + j as f32 * (1.0 / rate)).collect()
}

/// Runs both on one grid and checks costs, path and result agree. Returns
/// whether both gave a result (false: both reported the same kind of limit).
fn same_grid(down: &[Point], across: &[Point], what: &str) -> bool {
    let ours = sederberg::grid(down, across, &WorkParams::default());
    let theirs = orig::run_sederberg_grid(&to_orig(down), &to_orig(across));
    let (ours, theirs) = match (ours, theirs) {
        (Ok(o), Ok(t)) => (o, t),
        (Err(Error::LegacyOutOfBounds { .. }), Err(_)) => return false,
        (o, t) => panic!("{what}: ours {:?}, original {:?}", o.map(|_| ()), t.map(|_| ())),
    };
    assert_eq!((ours.across, ours.down), (theirs.across, theirs.down));
    for (k, (a, b)) in ours.costs.iter().zip(&theirs.costs).enumerate() {
        assert!(
            close(*a, *b),
            "{what}: cost of node ({}, {}): ours {a} original {b}",
            k % ours.across,
            k / ours.across
        );
    }
    let their_path: Vec<(usize, usize)> = theirs.path.iter().map(|p| (p.x as usize, p.y as usize)).collect();
    assert_eq!(ours.path, their_path, "{what}: paths differ");
    assert_eq!(ours.result.len(), theirs.result.len(), "{what}: result lengths differ");
    for (k, (a, b)) in ours.result.iter().zip(&theirs.result).enumerate() {
        assert!(close(a.0, b.x) && close(a.1, b.y), "{what}: result {k}: ours {a:?} original ({}, {})", b.x, b.y);
    }
    true
}

#[test]
fn sines_out_of_phase_match() {
    let t = times(61, 2.0, 15.0);
    let mut matched = 0;
    for (k, phase) in [0.0f32, 0.4, 1.3, 2.2, 3.1].iter().enumerate() {
        for amp in [0.05f32, 0.4, 1.5] {
            let a: Vec<f32> = t.iter().map(|&x| amp * (x * 5.7).sin() + 0.1).collect();
            let b: Vec<f32> = t.iter().map(|&x| amp * 0.8 * (x * 5.7 + phase).sin() - 0.05 * k as f32).collect();
            if same_grid(&points(&t, &a), &points(&t, &b), &format!("phase {phase} amp {amp}")) {
                matched += 1;
            }
        }
    }
    assert!(matched >= 10, "only {matched} of 15 grids had a result to compare");
}

#[test]
fn the_grid_log_lists_every_cost() {
    let t = times(9, 2.0, 15.0);
    let a: Vec<f32> = t.iter().map(|&x| (x * 3.0).sin()).collect();
    let b: Vec<f32> = t.iter().map(|&x| (x * 3.0 + 0.5).cos()).collect();
    let g = orig::run_sederberg_grid(&to_orig(&points(&t, &a)), &to_orig(&points(&t, &b))).unwrap();
    let logged: Vec<f32> = g.grid_info.split_whitespace().map(|s| s.parse().unwrap()).collect();
    assert_eq!(logged.len(), 81);
    let ours = sederberg::grid(&points(&t, &a), &points(&t, &b), &WorkParams::default()).unwrap();
    for (a, b) in logged.iter().zip(&ours.costs) {
        // gridInfo prints six significant digits
        assert!((a - b).abs() <= 1e-5 * (1.0 + b.abs()) * 10.0, "{a} vs {b}");
    }
}

#[test]
fn tiny_and_zero_signals_match() {
    // Averages under 1e-9 make the original's scale overflow an int (x86 gives
    // INT_MIN); exact zeros skip the scaling; values under 1e-7 abort the
    // spline's scaling.
    let t = times(31, 2.0, 15.0);
    for amp in [0.0f32, 1e-12, 3e-10, 2e-8, 1e-6] {
        let a: Vec<f32> = t.iter().map(|&x| amp * (x * 4.0).sin()).collect();
        let b: Vec<f32> = t.iter().map(|&x| amp * (x * 4.0 + 1.0).sin()).collect();
        same_grid(&points(&t, &a), &points(&t, &b), &format!("amplitude {amp}"));
    }
}

#[test]
fn negative_signals_where_the_original_never_ends_match() {
    // Runs down over an all-negative stretch of the across signal: the
    // original's scale loop never ends (undefined behaviour); both stop at 10^9.
    let t = times(61, 2.0, 15.0);
    let a: Vec<f32> = t.iter().map(|&x| 0.6 * (x * 5.7).sin() - 2.0).collect();
    let b: Vec<f32> = t.iter().map(|&x| 0.5 * (x * 5.7 + 2.5).sin() - 2.0).collect();
    let g = sederberg::grid(&points(&t, &a), &points(&t, &b), &WorkParams::default()).unwrap();
    assert!(g.path.windows(2).any(|w| w[0].0 == w[1].0), "the path has no run down: the case is not exercised");
    assert!(same_grid(&points(&t, &a), &points(&t, &b), "negative"));
}

#[test]
fn right_angle_turns_match() {
    // A zigzag of slope +-1 around 3 (scale 1): every corner is a right
    // angle, where bendingWork2 uses its constants (1.7123889 for 90 degrees
    // on the first line, 1.5707963 on the second).
    let t = times(41, 2.0, 15.0);
    let zig = |shift: f32| -> Vec<f32> {
        t.iter()
            .map(|&x| {
                let p = ((x - 2.0) * 15.0 + shift).rem_euclid(6.0);
                3.0 + (if p < 3.0 { p } else { 6.0 - p }) / 15.0
            })
            .collect()
    };
    for shift in [0.0f32, 1.0, 2.0, 3.0] {
        assert!(same_grid(&points(&t, &zig(0.0)), &points(&t, &zig(shift)), &format!("zigzag {shift}")));
    }
}

/// `n` samples: uniform in +-2, or a sine (amplitude 0.01-1.5, 1-9 rad a
/// second at 15 Hz, any phase, offset +-1); a tenth all zero (a flat signal
/// against anything was a failure once).
fn signal(rng: &mut common::Rng, n: usize) -> Vec<f32> {
    match rng.next_u64() % 10 {
        0 => vec![0.0; n],
        1..=4 => (0..n).map(|_| rng.range(-2.0, 2.0)).collect(),
        _ => {
            let (a, f, p, o) = (rng.range(0.01, 1.5), rng.range(1.0, 9.0), rng.range(0.0, 6.3), rng.range(-1.0, 1.0));
            (0..n).map(|i| a * (i as f32 / 15.0 * f + p).sin() + o).collect()
        }
    }
}

#[test]
fn random_signals_match() {
    // the case proptest once shrank a failure to: two flat signals of 3 samples from 0 s
    let t = times(3, 0.0, 15.0);
    same_grid(&points(&t, &[0.0; 3]), &points(&t, &[0.0; 3]), "flat");
    let mut rng = common::Rng(0x5EDE_51C5);
    for case in 0..96 {
        let n = 3 + (rng.next_u64() % 37) as usize;
        let (a, b, start) = (signal(&mut rng, n), signal(&mut rng, n), rng.range(0.0, 3.0));
        // (shown only when the case fails)
        eprintln!("case {case}: n {n}, start {start}, a {a:?}, b {b:?}");
        let t = times(n, start, 15.0);
        same_grid(&points(&t, &a), &points(&t, &b), "random");
    }
}

#[test]
fn random_grids_of_unequal_sides_match() {
    let t = times(3, 2.0, 15.0);
    same_grid(&points(&t, &[0.0; 3]), &points(&t, &[0.0; 3]), "flat, unequal");
    let mut rng = common::Rng(0x5EDE_6A1D);
    for case in 0..96 {
        let (n, m) = (3 + (rng.next_u64() % 17) as usize, 3 + (rng.next_u64() % 17) as usize);
        let (a, b) = (signal(&mut rng, n), signal(&mut rng, m));
        eprintln!("case {case}: a {a:?}, b {b:?}");
        let (ta, tb) = (times(n, 2.0, 15.0), times(m, 2.0, 15.0));
        same_grid(&points(&ta, &a), &points(&tb, &b), "unequal");
    }
}

fn bank_data(bands: &[Signals], t: &[f32]) -> orig::BankData {
    let (bones, n) = (bands[0].bone_count(), bands[0].sample_count());
    let (mut times, mut euler) = (Vec::new(), Vec::new());
    for s in bands {
        for bone in 0..bones {
            for (i, &ti) in t.iter().enumerate().take(n) {
                times.push(ti);
                let e = s.euler(bone, i);
                euler.extend_from_slice(&[e.pitch, e.heading, e.bank]);
            }
        }
    }
    orig::BankData { bones, samples: n, bands: bands.len(), times, euler }
}

/// The band passes of `clip` over the original's window (2..6 s at 15 Hz), legacy mode.
fn bands(clip: &posewarp::Clip) -> Vec<Signals> {
    let m = MorphData::from_clip_in(clip, SampleWindow::default(), Mode::Legacy).unwrap();
    let fb = m.filter_bank().unwrap();
    (0..fb.band_count()).map(|k| fb.band_signals(k).unwrap()).collect()
}

/// The whole `CSederberg` constructor (every band, channel and bone) against
/// the legacy mode's, on two clips. Returns the number of grids compared, or
/// None when both report the original's read past a result.
fn same_bank(a: &posewarp::Clip, b: &posewarp::Clip, what: &str) -> Option<usize> {
    let t = posewarp::legacy::sample_times(SampleWindow::default()).unwrap();
    let (ba, bb) = (bands(a), bands(b));
    let theirs = orig::run_sederberg(&bank_data(&ba, &t), &bank_data(&bb, &t));
    let mut ours = Vec::new();
    for (x, y) in ba.iter().zip(&bb) {
        match sederberg::warp_signals(x, &t, y, &t, &WorkParams::default()) {
            Ok((s, _)) => ours.push(s),
            Err(Error::LegacyOutOfBounds { .. }) => {
                assert!(theirs.is_err(), "{what}: ours reports a read past the result, the original does not");
                return None;
            }
            Err(e) => panic!("{what}: {e}"),
        }
    }
    let theirs = theirs.unwrap_or_else(|e| panic!("{what}: the original fails ({e}), ours does not"));
    let n = t.len();
    assert_eq!(theirs.times, bank_data(&ba, &t).times, "{what}: times are a's (timeReassignment)");
    let mut grids = 0;
    for (k, s) in ours.iter().enumerate() {
        for bone in 0..s.bone_count() {
            for (c, ch) in Channel::ALL.iter().enumerate() {
                grids += 1;
                for i in 0..n {
                    let v = s.channel(bone, *ch)[i];
                    let o = theirs.euler[((k * s.bone_count() + bone) * n + i) * 3 + c];
                    assert!(close(v, o), "{what}: band {k} bone {bone} {ch:?} sample {i}: ours {v} original {o}");
                }
            }
        }
    }
    Some(grids)
}

#[test]
fn the_whole_character_matches_on_the_builtin_and_cmu_clips() {
    let cmu = |name: &str| posewarp::io::bvh::load(data::bvh(name)).unwrap().clip.range(0.0, 9.0).unwrap();
    let pairs = [
        ("built-in walk onto run", builtin::walk(), builtin::run()),
        ("built-in run onto walk", builtin::run(), builtin::walk()),
        ("built-in walk onto a pose", builtin::walk(), builtin::clip("sad").unwrap()),
        ("CMU 01_01 onto 01_03", cmu("01_01.bvh"), cmu("01_03.bvh")),
    ];
    let mut compared = 0;
    for (what, a, b) in &pairs {
        match same_bank(a, b, what) {
            Some(g) => compared += g,
            None => eprintln!("{what}: both report the original's read past its result"),
        }
    }
    assert!(compared > 0, "no pair gave a result to compare");
}

/// Mean distance, in samples, between the source index a path pairs with each
/// target sample and the true map `phi` (in samples).
fn map_error(path: &[(usize, usize)], n: usize, phi: impl Fn(usize) -> f32) -> f32 {
    let mut err = 0.0;
    for i in 0..n {
        let js: Vec<usize> = path.iter().filter(|p| p.0 == i).map(|p| p.1).collect();
        let j = js.iter().sum::<usize>() as f32 / js.len() as f32;
        err += (j - phi(i)).abs();
    }
    err / n as f32
}

#[test]
fn where_the_clean_and_legacy_time_warps_differ() {
    let (n, dt) = (61usize, 1.0f32 / 15.0);
    let t = times(n, 2.0, 15.0);
    let p = WorkParams::default();
    let g = |x: f32| 0.4 * (2.0 * std::f32::consts::PI * x / 1.1).sin() + 0.1 * (x * 3.0).cos();

    // 1. They agree where nothing needs warping: the same signal, whose first
    //    sample is its mean (so the original's built-in pose shift is 0).
    //    Both paths are the diagonal; the results are the signal, except the
    //    original's second-last sample, the mean of its neighbours.
    let a: Vec<f32> = (0..n).map(|i| (2.0 * std::f32::consts::PI * i as f32 / 30.0).sin()).collect();
    let clean = posewarp::timewarp::warp(&a, &a, dt, &p).unwrap();
    let old = sederberg::grid(&points(&t, &a), &points(&t, &a), &p).unwrap();
    assert!(clean.path.iter().all(|&(i, j)| i == j) && old.path.iter().all(|&(x, y)| x == y));
    assert_eq!(old.result.len(), n);
    let mut worst = 0.0f32;
    for i in 0..n - 2 {
        worst = worst.max((old.result[i].1 - clean.warped[i]).abs());
    }
    let second_last = (old.result[n - 2].1 - clean.warped[n - 2]).abs();
    eprintln!(
        "same signal: results agree within {worst:.1e} but the original's second-last sample by {second_last:.4}"
    );
    assert!(worst < 1e-4, "{worst}");
    assert!(second_last > 1e-3 && (old.result[n - 2].1 - 0.5 * (a[n - 3] + a[n - 1])).abs() < 1e-5);

    // 2. A known smooth time map: the exact DP recovers it within a sample;
    //    the original's greedy trace back over one cost per node does not.
    let total = (n - 1) as f32 * dt;
    let phi = |x: f32| total * (x / total + 0.12 * (std::f32::consts::PI * x / total).sin());
    let source: Vec<f32> = (0..n).map(|j| g(j as f32 * dt)).collect();
    let target: Vec<f32> = (0..n).map(|i| g(phi(i as f32 * dt))).collect();
    let clean = posewarp::timewarp::warp(&target, &source, dt, &p).unwrap();
    // the original: the target down the side, the source across
    let old = sederberg::grid(&points(&t, &target), &points(&t, &source), &p).unwrap();
    let old_path: Vec<(usize, usize)> = old.path.iter().rev().map(|&(x, y)| (y, x)).collect();
    let in_samples = |i: usize| phi(i as f32 * dt) / dt;
    let (e_clean, e_old) = (map_error(&clean.path, n, in_samples), map_error(&old_path, n, in_samples));
    eprintln!("known time map: mean error {e_clean:.2} samples (clean), {e_old:.2} samples (original)");
    assert!(e_clean <= 1.0 && e_old > 2.0 * e_clean.max(0.5), "clean {e_clean}, original {e_old}");

    // 3. Against a pose (a flat signal): the original's result is the walk
    //    already shifted to oscillate about the pose (its `shift` line); the
    //    clean warp only re-times the walk, and Warping shifts it afterwards.
    let walk: Vec<f32> = (0..n).map(|i| g(i as f32 * dt)).collect();
    let pose = vec![0.3f32; n];
    let old = sederberg::grid(&points(&t, &walk), &points(&t, &pose), &p).unwrap();
    let clean = posewarp::timewarp::warp(&pose, &walk, dt, &p).unwrap();
    let mean = |v: &mut dyn Iterator<Item = f32>| {
        let (s, c) = v.fold((0.0, 0), |(s, c), x| (s + x, c + 1));
        s / c as f32
    };
    let (m_walk, m_clean) = (mean(&mut walk.iter().copied()), mean(&mut clean.warped.iter().copied()));
    let m_old = mean(&mut old.result[..n].iter().map(|p| p.1));
    eprintln!("walk against a pose at 0.3: mean of the walk {m_walk:.3}, clean warp {m_clean:.3}, original {m_old:.3}");
    assert!((m_clean - m_walk).abs() < 0.03 && (m_old - 0.3).abs() < 0.03);
}

#[test]
fn the_summed_time_warped_bands_match() {
    // CSederberg over every band, then eulerSumMorphed (no factor 10 here).
    let t = posewarp::legacy::sample_times(SampleWindow::default()).unwrap();
    let w = SampleWindow::default();
    for (what, a, b) in [
        ("walk onto run", builtin::walk(), builtin::run()),
        ("walk onto a pose", builtin::walk(), builtin::clip("crouch").unwrap()),
    ] {
        let (ba, bb) = (bands(&a), bands(&b));
        let o = orig::run_sederberg_summed(&bank_data(&ba, &t), &bank_data(&bb, &t)).unwrap();
        let (ma, mb) = (
            MorphData::from_clip_in(&a, w, Mode::Legacy).unwrap(),
            MorphData::from_clip_in(&b, w, Mode::Legacy).unwrap(),
        );
        let ones = vec![1.0; ba.len()];
        let ours = posewarp::compose::warp_bands_in(&ma, &mb, &ones, &WorkParams::default(), Mode::Legacy).unwrap();
        let n = ours.sample_count();
        for bone in 0..ours.bone_count() {
            for (c, ch) in Channel::ALL.iter().enumerate() {
                for i in 0..n {
                    let (v, x) = (ours.channel(bone, *ch)[i], o.sum[(bone * n + i) * 3 + c]);
                    assert!(close(v, x), "{what}: bone {bone} {ch:?} sample {i}: ours {v} original {x}");
                }
            }
        }
    }
}

#[test]
fn reads_past_the_original_arrays_are_reported_alike() {
    // Where the original reads past an array (the diagonal case indexes the
    // first signal with the second's coordinate; a result shorter than the
    // first signal), both report it. Search seeded random grids of unequal
    // sides for such cases; every grid must agree either way.
    let mut rng = common::Rng(0x5EDE_2BE6);
    let (mut reported, mut results) = (0, 0);
    for _ in 0..300 {
        let (n, m) = (3 + (rng.next_u64() % 12) as usize, 3 + (rng.next_u64() % 12) as usize);
        let (ta, tb) = (times(n, 2.0, 15.0), times(m, 2.0, 15.0));
        let a: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 1.0)).collect();
        let b: Vec<f32> = (0..m).map(|_| rng.range(-1.0, 1.0)).collect();
        let ours = sederberg::grid(&points(&ta, &a), &points(&tb, &b), &WorkParams::default());
        let theirs = orig::run_sederberg_grid(&to_orig(&points(&ta, &a)), &to_orig(&points(&tb, &b)));
        match (&ours, &theirs) {
            (Err(Error::LegacyOutOfBounds { what }), Err(e)) => {
                let array = |s: &str| ["m_pDown", "m_pAcross", "m_vPathResult"].into_iter().find(|x| s.contains(x));
                assert_eq!(array(what), array(e.what()), "{what} / {}", e.what());
                reported += 1;
            }
            (Ok(_), Ok(_)) => {
                assert!(same_grid(&points(&ta, &a), &points(&tb, &b), "random unequal"));
                results += 1;
            }
            _ => panic!("{n} x {m}: ours {:?}, original {:?}", ours.map(|_| ()), theirs.map(|_| ())),
        }
    }
    eprintln!("{reported} grids read past the original's arrays, {results} gave results");
    assert!(reported > 0 && results > 0, "{reported} reported, {results} results");
}
