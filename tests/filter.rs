//! The filter bank and the equaliser (thesis 6.4).

use crate::common;

use common::{Rng, angle_between};
use posewarp::filter::{EdgeRule, FilterBank, band_count};
use posewarp::{Channel, Clip, Error, Mode, MorphData, SampleWindow, Source, WarpConfig, Warping, builtin};

/// The original's band count: `CMorphData::initA`'s do-while loop, transcribed.
fn init_a_bands(samples: usize) -> i64 {
    let (mut n, base) = (0.0f32, 2.0f32);
    loop {
        let result = base.powf(n);
        n += 1.0;
        if result > samples as f32 {
            break;
        }
    }
    n as i64 - 2
}

#[test]
fn band_count_follows_init_a_for_1_to_1000_samples() {
    for m in 1..=1000 {
        assert_eq!(band_count(m) as i64, init_a_bands(m).max(0), "{m} samples");
        if m >= 2 {
            let n = band_count(m) as u32;
            assert!(2usize.pow(n) <= m && m < 2usize.pow(n + 1));
        }
    }
    assert_eq!(band_count(61), 5);
}

fn signals_of(clip: &Clip, rate: f32) -> posewarp::Signals {
    MorphData::from_clip(clip, SampleWindow { start: 2.0, end: 6.0, rate }).unwrap().signals().clone()
}

#[test]
fn unit_gains_reconstruct_the_signal_exactly() {
    let mut clips: Vec<Clip> = vec![builtin::walk(), builtin::run()];
    // random smooth-ish clips
    let mut rng = Rng(42);
    for _ in 0..5 {
        let tracks = (0..7)
            .map(|_| posewarp::Track {
                rotations: (0..9)
                    .map(|k| posewarp::RotationKey { time: k as f32 * 0.4, rotation: rng.quat() })
                    .collect(),
                positions: vec![],
            })
            .collect();
        clips.push(Clip::new(tracks).unwrap());
    }
    for clip in &clips {
        for edges in [EdgeRule::Clamp, EdgeRule::Legacy] {
            let s = signals_of(clip, 15.0);
            let bank = FilterBank::new(&s, edges).unwrap();
            let sum = bank.sum(&vec![1.0; bank.band_count()]).unwrap();
            let worst = s.raw().iter().zip(sum.raw()).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
            assert!(worst < 1e-6, "{edges:?}: {worst} rad");
        }
    }
}

#[test]
fn low_passes_follow_the_dilated_kernel_with_clamped_edges() {
    let s = signals_of(&builtin::walk(), 15.0);
    let bank = FilterBank::new(&s, EdgeRule::Clamp).unwrap();
    let (a, b, c) = (0.375f32, 0.25f32, 0.0625f32);
    for k in 0..bank.band_count() - 1 {
        let d = 1isize << k;
        let src = bank.low_pass(13, k, Channel::Pitch).unwrap();
        let dst = bank.low_pass(13, k + 1, Channel::Pitch).unwrap();
        let n = src.len() as isize;
        let at = |i: isize| src[i.clamp(0, n - 1) as usize];
        for i in 0..n {
            let want = c * at(i - 2 * d) + b * at(i - d) + a * at(i) + b * at(i + d) + c * at(i + 2 * d);
            assert!((dst[i as usize] - want).abs() < 1e-6, "level {} sample {i}", k + 1);
        }
    }
    // band k = low pass k - low pass k+1; the last band is the lowest low pass
    let last = bank.band_count() - 1;
    assert_eq!(bank.band(3, last, Channel::Bank).unwrap(), bank.low_pass(3, last, Channel::Bank).unwrap());
}

#[test]
fn legacy_edges_differ_only_near_the_ends() {
    let s = signals_of(&builtin::walk(), 15.0);
    let clean = FilterBank::new(&s, EdgeRule::Clamp).unwrap();
    let legacy = FilterBank::new(&s, EdgeRule::Legacy).unwrap();
    let (x, y) = (clean.low_pass(13, 1, Channel::Pitch).unwrap(), legacy.low_pass(13, 1, Channel::Pitch).unwrap());
    // (the two sum the taps in their own orders: equal but for rounding, a
    // few ulp of the largest tap)
    let scale = s.channel(13, Channel::Pitch).iter().fold(0.0f32, |m, v| m.max(v.abs()));
    let near = |a: f32, b: f32| (a - b).abs() <= 4.0 * f32::EPSILON * scale;
    // level 1 uses d = 1: samples 2 .. n-3 read only real neighbours in both
    for i in 2..x.len() - 2 {
        assert!(near(x[i], y[i]), "sample {i}: {} vs {}", x[i], y[i]);
    }
    // The listing's start branches read sample 0 for every tap before the
    // start, which is what clamping does; its end branch reads the last sample
    // for the i + d tap as soon as i + 2d runs past the end, even when i + d is
    // inside. At level 2 (d = 2) of 61 samples that is sample 57 (59 is inside).
    let (x, y) = (clean.low_pass(13, 2, Channel::Pitch).unwrap(), legacy.low_pass(13, 2, Channel::Pitch).unwrap());
    let src = clean.low_pass(13, 1, Channel::Pitch).unwrap();
    for i in 0..57 {
        assert!(near(x[i], y[i]), "sample {i}: {} vs {}", x[i], y[i]);
    }
    let want57 = 0.0625 * src[53] + 0.25 * src[55] + 0.375 * src[57] + 0.25 * src[60] + 0.0625 * src[60];
    assert!((y[57] - want57).abs() < 1e-6);
    assert!((x[57] - y[57]).abs() > 1e-6, "the quirk shows on the walk");
}

fn hf_energy(v: &[f32]) -> f64 {
    v.windows(3).map(|w| ((w[2] - 2.0 * w[1] + w[0]) as f64).powi(2)).sum()
}

#[test]
fn a_zero_highest_band_removes_noise_and_doubling_low_bands_grows_the_swing() {
    let walk = builtin::walk();
    let base = signals_of(&walk, 15.0);
    let mut rng = Rng(9);
    let noisy = {
        let mut m = MorphData::from_clip(&walk, SampleWindow::default()).unwrap();
        // add noise through a pose-free path: perturb the signals directly
        let s = base.map(|_, _, v| v + rng.range(-0.05, 0.05)); // about 3 degrees of capture noise
        let bank = FilterBank::new(&s, EdgeRule::Clamp).unwrap();
        let mut g = vec![1.0; bank.band_count()];
        g[0] = 0.0;
        let smooth = bank.sum(&g).unwrap();
        let thigh = 13;
        let (before, after) =
            (hf_energy(s.channel(thigh, Channel::Pitch)), hf_energy(smooth.channel(thigh, Channel::Pitch)));
        assert!(after < 0.5 * before, "high-frequency energy {before} -> {after}");
        m.set_gains(&g).unwrap();
        m
    };
    assert_eq!(noisy.gains()[0], 0.0);
    // doubling the lowest bands increases the thigh's swing amplitude
    let bank = FilterBank::new(&base, EdgeRule::Clamp).unwrap();
    let n = bank.band_count();
    let mut g = vec![1.0; n];
    g[n - 2] = 2.0;
    g[n - 3] = 2.0;
    let louder = bank.sum(&g).unwrap();
    let swing = |v: &[f32]| v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min);
    let (a, b) = (swing(base.channel(13, Channel::Pitch)), swing(louder.channel(13, Channel::Pitch)));
    assert!(b > 1.3 * a, "swing {a} -> {b}");
}

#[test]
fn quaternion_output_is_continuous_in_clean_mode_and_flips_in_legacy() {
    let walk = builtin::walk();
    for (mode, expect_flips) in [(Mode::Clean, false), (Mode::Legacy, true)] {
        let mut m = MorphData::from_clip_in(&walk, SampleWindow::default(), mode).unwrap();
        m.set_gains(&[0.5, 1.0, 1.5, 1.0, 1.0]).unwrap();
        let mut flips = 0;
        for bone in 0..walk.bone_count() {
            let mut prev = None;
            for s in 0..m.sample_count() {
                let t = 2.0 + s as f32 / 15.0;
                let q = m.pass_band_rotation(bone, t).unwrap();
                if let Some(p) = prev {
                    if q.dot(p) < 0.0 {
                        flips += 1;
                    }
                    // as rotations, neighbours are always close
                    assert!(angle_between(q, p) < 0.6, "{mode:?} bone {bone} sample {s}");
                }
                prev = Some(q);
            }
        }
        assert_eq!(flips > 0, expect_flips, "{mode:?}: {flips} sign flips");
    }
}

#[test]
fn the_crowd_cheers_at_many_intensities() {
    // One clip (the built-in run stands in for a cheer), several gain sets:
    // baked variants whose arm swing grows as the gains say.
    let cheer = builtin::run();
    let window = SampleWindow { start: 0.0, end: 4.0, rate: 15.0 };
    let base = MorphData::from_clip(&cheer, window).unwrap();
    let n = base.band_count();
    let arm = 6; // upperarm_l
    let swing = |clip: &Clip| {
        let v: Vec<f32> =
            (0..=60).map(|i| posewarp::euler::to_euler(clip.rotation(arm, i as f32 / 15.0).unwrap()).pitch).collect();
        v.iter().cloned().fold(f32::MIN, f32::max) - v.iter().cloned().fold(f32::MAX, f32::min)
    };
    let mut last = 0.0;
    for scale in [0.25f32, 0.5, 1.0, 1.5] {
        // scale every band but the lowest (the mean posture stays)
        let mut g = vec![scale; n];
        g[n - 1] = 1.0;
        let variant = posewarp::morph::equalise(&cheer, window, &g).unwrap();
        assert_eq!(variant.bone_count(), cheer.bone_count());
        assert!((variant.duration() - 4.0).abs() < 1e-5);
        let s = swing(&variant);
        assert!(s > last, "gain {scale}: swing {s} not above {last}");
        last = s;
    }
    let unity = posewarp::morph::equalise(&cheer, window, &vec![1.0; n]).unwrap();
    assert!((swing(&unity) - swing(&cheer)).abs() < 0.02);
}

#[test]
fn smoothing_option_low_passes_the_warp_result() {
    let walk = builtin::walk();
    let pose = builtin::clip("stoop").unwrap();
    let plain = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();
    let smooth = Warping::new(&walk, &pose, WarpConfig { smoothing: 2, ..Default::default() }).unwrap();
    let (a, b) = (plain.result().signals(), smooth.result().signals());
    let thigh = 13;
    assert!(hf_energy(b.channel(thigh, Channel::Pitch)) < 0.8 * hf_energy(a.channel(thigh, Channel::Pitch)));
    // smoothing keeps the pose: the mean moves little
    assert!((a.mean(thigh).pitch - b.mean(thigh).pitch).abs() < 0.02);
    assert!(matches!(
        Warping::new(&walk, &pose, WarpConfig { smoothing: 5, ..Default::default() }),
        Err(Error::IndexOutOfRange { .. })
    ));
}

#[test]
fn pass_band_source_and_bad_gains() {
    let walk = builtin::walk();
    let mut warp = Warping::new(&walk, &builtin::clip("sad").unwrap(), WarpConfig::default()).unwrap();
    // unit gains: the pass band is the sampled walk
    for b in 0..walk.bone_count() {
        let (x, y) =
            (warp.rotation(Source::PassBand, b, 3.3).unwrap(), warp.rotation(Source::Sampled, b, 3.3).unwrap());
        assert!(angle_between(x, y) < 1e-5);
    }
    assert!(matches!(warp.set_band_gains(&[1.0; 4]), Err(Error::GainCount { expected: 5, found: 4 })));
    assert!(matches!(warp.set_band_gains(&[1.0, f32::NAN, 1.0, 1.0, 1.0]), Err(Error::NonFinite { .. })));
    warp.set_band_gains(&[1.0, 1.0, 1.0, 1.0, 0.0]).unwrap();
    let x = warp.rotation(Source::PassBand, 13, 3.3).unwrap();
    assert!(angle_between(x, warp.rotation(Source::Sampled, 13, 3.3).unwrap()) > 0.05, "gains change the pass band");
    let m = warp.source();
    assert!(matches!(m.band_signal(0, 5, Channel::Pitch), Err(Error::IndexOutOfRange { .. })));
    assert!(matches!(m.low_pass_rotation(0, 9, 3.0), Err(Error::IndexOutOfRange { .. })));
    // a window too short to filter says so
    let short = MorphData::from_clip(&walk, SampleWindow { start: 0.0, end: 0.2, rate: 15.0 }).unwrap();
    assert_eq!(short.sample_count(), 4);
    assert!(matches!(short.pass_band_rotation(0, 0.1), Err(Error::TooShort { samples: 4, needed: 5 })));
    assert!(matches!(FilterBank::new(short.signals(), EdgeRule::Clamp), Err(Error::TooShort { .. })));
}

#[test]
fn baking_other_gains_from_one_filter_bank_is_equalise_bit_for_bit() {
    // the crowd's path (one bank, many gains) against a fresh equalise per variant,
    // on seeded gains (negative and above 1 included) over three cases and both modes
    let mut rng = Rng(0x2300_5eed);
    let clips =
        [("walk", builtin::walk(), 15.0), ("run", builtin::run(), 15.0), ("walk at 47 Hz", builtin::walk(), 47.0)];
    for (name, clip, rate) in clips {
        let window = SampleWindow { start: 0.0, end: clip.duration(), rate };
        for mode in [Mode::Clean, Mode::Legacy] {
            let md = MorphData::from_clip_in(&clip, window, mode).unwrap();
            let n = md.band_count();
            for _ in 0..4 {
                let g: Vec<f32> = (0..n).map(|_| rng.range(-1.0, 2.5)).collect();
                let fresh = posewarp::morph::equalise_in(&clip, window, &g, mode).unwrap();
                assert_eq!(md.bake_equalised(&g).unwrap(), fresh, "{name} {mode:?} gains {g:?}");
            }
            assert!(matches!(md.bake_equalised(&vec![1.0; n + 1]), Err(Error::GainCount { .. })));
            assert!(matches!(md.bake_equalised(&vec![f32::NAN; n]), Err(Error::NonFinite { .. })));
        }
    }
}
