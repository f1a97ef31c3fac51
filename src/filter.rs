//! Multiresolution filtering of Euler signals (thesis 6.4, after Bruderlin and
//! Williams): a cascade of low passes, band passes between them, per-band gains
//! and their sum (`calculateLowPass`, `eulerBandPass`, `eulerSumPassBands`).
//!
//! Low pass 0 is the signal itself; low pass k+1 is low pass k through the
//! kernel (c, b, a, b, c) = (1/16, 1/4, 3/8, 1/4, 1/16) dilated by 2^k (taps at
//! i - 2d, i - d, i, i + d, i + 2d with d = 2^k). Band k is low pass k minus
//! low pass k+1; the last band is the lowest low pass, so the bands sum back to
//! the signal exactly, whatever the edge rule.

use crate::error::{Error, Result, finite, try_vec};
use crate::euler::{Channel, Signals};
use crate::limits::MAX_FILTER_WORK;
use crate::mode::Mode;

const A: f32 = 0.375;
const B: f32 = 0.25;
const C: f32 = 0.0625;

/// Fewest samples a window must have to be filtered: the kernel's width.
pub const MIN_FILTER_SAMPLES: usize = 5;

/// Number of frequency bands for `samples` samples, as `CMorphData::initA`
/// computes it: the n with 2^n <= samples < 2^(n+1) (0 below 2 samples).
pub fn band_count(samples: usize) -> usize {
    if samples < 2 { 0 } else { samples.ilog2() as usize }
}

/// How the kernel reads past the ends of a signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[repr(u32)]
pub enum EdgeRule {
    /// Samples past either end take the end value.
    #[default]
    Clamp = 0,
    /// The listing's branches in `calculateLowPass`. Near the start, every tap
    /// before the first sample reads sample 0, which is what clamping does.
    /// Near the end, once i + 2d runs past the last sample, both right taps
    /// read the last sample, even when i + d is inside: that is where the two
    /// rules differ. Where the original would read past the end (windows
    /// shorter than 4d + 1), the last sample is read instead.
    Legacy = 1,
}

impl EdgeRule {
    /// The rule `mode` filters with: clamping, or the listing's branches.
    pub fn of(mode: Mode) -> EdgeRule {
        match mode {
            Mode::Clean => EdgeRule::Clamp,
            Mode::Legacy => EdgeRule::Legacy,
        }
    }
}

/// The low passes and bands of every bone and channel of a set of signals.
///
/// Storage: `((level * bones + bone) * 3 + channel) * samples + sample`.
/// The bands are differences of the low passes, made on first use (the sum
/// reads the low passes directly).
#[derive(Debug, Clone)]
pub struct FilterBank {
    /// The signals' window and shape (no values: level 0 of `low` holds them).
    template: Signals,
    per_level: usize,
    bands: usize,
    low: Vec<f32>,
    band: std::sync::OnceLock<Vec<f32>>,
}

impl PartialEq for FilterBank {
    fn eq(&self, other: &Self) -> bool {
        self.template == other.template && self.bands == other.bands && self.low == other.low
    }
}

/// One low-pass step of `src` into `dst` with dilation `d`; `pad` is scratch.
fn low_pass_step(src: &[f32], dst: &mut [f32], d: usize, edges: EdgeRule, pad: &mut Vec<f32>) {
    let n = src.len();
    let last = n - 1;
    match edges {
        EdgeRule::Clamp => {
            // The source with 2d copies of each end sample on either side, so
            // one loop without clamping covers every sample and vectorises.
            let pad = &mut *pad;
            pad.clear();
            pad.extend(std::iter::repeat_n(src[0], 2 * d));
            pad.extend_from_slice(src);
            pad.extend(std::iter::repeat_n(src[last], 2 * d));
            let (l2, l1, c0) = (&pad[..n], &pad[d..d + n], &pad[2 * d..2 * d + n]);
            let (r1, r2) = (&pad[3 * d..3 * d + n], &pad[4 * d..4 * d + n]);
            for (i, o) in dst.iter_mut().enumerate() {
                *o = C * (l2[i] + r2[i]) + B * (l1[i] + r1[i]) + A * c0[i];
            }
        }
        EdgeRule::Legacy => {
            let s = |i: usize| src[i.min(last)];
            for (i, o) in dst.iter_mut().enumerate() {
                *o = if i < d {
                    C * s(0) + B * s(0) + A * s(i) + B * s(i + d) + C * s(i + 2 * d)
                } else if i < 2 * d {
                    let right = if i + 2 * d > n - 1 { s(last) } else { s(i + 2 * d) };
                    C * s(0) + B * s(i - d) + A * s(i) + B * s(i + d) + C * right
                } else if i + 2 * d >= n {
                    // Both branches of the listing for this case read the last sample twice.
                    C * s(i - 2 * d) + B * s(i - d) + A * s(i) + B * s(last) + C * s(last)
                } else {
                    C * s(i - 2 * d) + B * s(i - d) + A * s(i) + B * s(i + d) + C * s(i + 2 * d)
                };
            }
        }
    }
}

/// Refuses, before any work, a filter bank of `bones` x `samples` over
/// [`MAX_FILTER_WORK`] (bones x samples x bands).
pub fn check_work(bones: usize, samples: usize) -> Result<()> {
    let bands = if samples >= MIN_FILTER_SAMPLES { band_count(samples) } else { 0 };
    let work = bones.saturating_mul(samples).saturating_mul(bands);
    if work > MAX_FILTER_WORK {
        return Err(Error::TooLarge {
            what: format!(
                "filtering {bones} bones x {samples} samples into {bands} bands ({work}; at most {MAX_FILTER_WORK})"
            ),
        });
    }
    Ok(())
}

impl FilterBank {
    /// Filters every channel of `signals` into [`band_count`] bands.
    /// Fails for fewer than [`MIN_FILTER_SAMPLES`] samples: too short to filter.
    pub fn new(signals: &Signals, edges: EdgeRule) -> Result<Self> {
        let n = signals.sample_count();
        if n < MIN_FILTER_SAMPLES {
            return Err(Error::TooShort { samples: n, needed: MIN_FILTER_SAMPLES });
        }
        let bands = band_count(n);
        check_work(signals.bone_count(), n)?;
        let per_level = signals.bone_count() * 3 * n;
        let mut low = try_vec(bands * per_level, "filter samples")?;
        low.resize(bands * per_level, 0.0f32);
        low[..per_level].copy_from_slice(signals.raw());
        let mut pad = Vec::with_capacity(n + (4 << bands));
        for k in 0..bands - 1 {
            let (done, rest) = low.split_at_mut((k + 1) * per_level);
            let src = &done[k * per_level..];
            let dst = &mut rest[..per_level];
            for (s, d) in src.chunks_exact(n).zip(dst.chunks_exact_mut(n)) {
                low_pass_step(s, d, 1 << k, edges, &mut pad);
            }
        }
        Ok(FilterBank { template: signals.shape(), per_level, bands, low, band: std::sync::OnceLock::new() })
    }

    /// Number of bands (and of low passes).
    pub fn band_count(&self) -> usize {
        self.bands
    }

    fn slice<'a>(&self, data: &'a [f32], level: usize, bone: usize, c: Channel) -> Result<&'a [f32]> {
        let (bones, n) = (self.template.bone_count(), self.template.sample_count());
        if level >= self.bands {
            return Err(Error::IndexOutOfRange { what: "band", index: level, len: self.bands });
        }
        if bone >= bones {
            return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: bones });
        }
        let base = ((level * bones + bone) * 3 + c as usize) * n;
        Ok(&data[base..base + n])
    }

    /// Low pass `k` of one channel (0 is the signal itself).
    pub fn low_pass(&self, bone: usize, k: usize, c: Channel) -> Result<&[f32]> {
        self.slice(&self.low, k, bone, c)
    }

    /// Band `k` of one channel (0 is the highest frequencies, the last the lowest low pass).
    pub fn band(&self, bone: usize, k: usize, c: Channel) -> Result<&[f32]> {
        self.slice(self.bands(), k, bone, c)
    }

    /// Every band: low pass k minus low pass k + 1; the last band is the last low pass.
    fn bands(&self) -> &[f32] {
        self.band.get_or_init(|| {
            let per = self.per_level;
            let mut band = vec![0.0f32; self.bands * per];
            for (k, out) in band.chunks_exact_mut(per).enumerate() {
                let this = &self.low[k * per..(k + 1) * per];
                if k + 1 < self.bands {
                    for ((o, a), b) in out.iter_mut().zip(this).zip(&self.low[(k + 1) * per..(k + 2) * per]) {
                        *o = a - b;
                    }
                } else {
                    out.copy_from_slice(this);
                }
            }
            band
        })
    }

    /// Low pass `k` of every channel, as signals.
    pub fn low_pass_signals(&self, k: usize) -> Result<Signals> {
        if k >= self.bands {
            return Err(Error::IndexOutOfRange { what: "band", index: k, len: self.bands });
        }
        let per = self.per_level;
        Ok(self.template.with_raw(self.low[k * per..(k + 1) * per].to_vec()))
    }

    /// Band pass `k` of every channel, as signals (`m_pBandPassArray[k]`).
    pub fn band_signals(&self, k: usize) -> Result<Signals> {
        if k >= self.bands {
            return Err(Error::IndexOutOfRange { what: "band", index: k, len: self.bands });
        }
        let per = self.per_level;
        Ok(self.template.with_raw(self.bands()[k * per..(k + 1) * per].to_vec()))
    }

    /// The sum of the bands, band k scaled by `gains[k]` (the equaliser).
    /// `gains` must have [`FilterBank::band_count`] finite values; all ones
    /// give back the signal (to float rounding).
    pub fn sum(&self, gains: &[f32]) -> Result<Signals> {
        check_gains(gains, self.bands)?;
        let per = self.per_level;
        let mut out = vec![0.0f32; per];
        // Lowest band first, as eulerSumPassBands adds them; each band is
        // the difference of two low passes, rounded as `band` rounds it.
        let level = |k: usize| &self.low[k * per..(k + 1) * per];
        let last = self.bands - 1;
        for (o, b) in out.iter_mut().zip(level(last)) {
            *o += gains[last] * b;
        }
        for k in (0..last).rev() {
            let g = gains[k];
            for ((o, a), b) in out.iter_mut().zip(level(k)).zip(level(k + 1)) {
                *o += g * (a - b);
            }
        }
        Ok(self.template.with_raw(out))
    }
}

/// Checks a gain set: one finite value per band.
pub fn check_gains(gains: &[f32], bands: usize) -> Result<()> {
    if gains.len() != bands {
        return Err(Error::GainCount { expected: bands, found: gains.len() });
    }
    for (k, &g) in gains.iter().enumerate() {
        finite(g, || format!("gain of band {k}"))?;
    }
    Ok(())
}
