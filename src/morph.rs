//! The `CMorphData` role: a clip sampled over a window, with its Euler
//! signals and, on demand, their filter bank (thesis 6.2, 6.4).

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use glam::Quat;

use crate::clip::{Clip, PositionKey, RotationKey, Track};
use crate::error::{Error, Result, finite};
use crate::euler::{Channel, Signals};
use crate::filter::{EdgeRule, FilterBank, MIN_FILTER_SAMPLES, band_count, check_gains};
use crate::legacy::{self, Conversion};
use crate::mode::{Mode, Signs};
use crate::sample::{SampleBank, SampleWindow};

static FILTER_BUILDS: AtomicUsize = AtomicUsize::new(0);

/// How many times this process has built a morph data's filtered views (for
/// the test that many first readers build them once).
#[doc(hidden)]
pub fn filter_builds() -> usize {
    FILTER_BUILDS.load(Ordering::Relaxed)
}

/// The filtered views of a morph data, made the first time one is asked for.
#[derive(Debug, Clone, PartialEq)]
struct Filtered {
    bank: FilterBank,
    /// The gained band sum as rotations (`fillQDisplayArray`).
    sum: SampleBank,
    sum_signals: Signals,
    /// Each low pass as rotations (`fillQSignalArray`).
    low: Vec<SampleBank>,
}

/// A sampled bank, its continuous Euler signals, and band gains.
///
/// The bank is what rotations are read from; the signals are what the warp
/// shifts, filters and time warps, and what tools plot. The filter bank is
/// built lazily and safely from many threads; [`MorphData::set_gains`] needs
/// `&mut` and resets it.
#[derive(Debug, Clone, PartialEq)]
pub struct MorphData {
    bank: SampleBank,
    signals: Signals,
    mode: Mode,
    gains: Vec<f32>,
    /// Built once: the first reader builds it while any others wait, and a
    /// failure is kept too (so a too-large bank is refused, not rebuilt, by
    /// every reader).
    filtered: OnceLock<Result<Filtered>>,
}

impl MorphData {
    /// Samples `clip` over `window` and converts the samples to signals
    /// (`CMorphData::initA`, `SampleAnimation`, `convertAnimToEulers`).
    pub fn from_clip(clip: &Clip, window: SampleWindow) -> Result<Self> {
        Self::from_clip_in(clip, window, Mode::Clean)
    }

    /// As [`MorphData::from_clip`], with the arithmetic of `mode` for filtering.
    /// In legacy mode the signals are `convertAnimToEulers`'s, and the filter
    /// reads `calculateLowPass`'s own conversion, as the original does.
    pub fn from_clip_in(clip: &Clip, window: SampleWindow, mode: Mode) -> Result<Self> {
        let bank = SampleBank::sample_in(clip, window, mode)?;
        let signals = match mode {
            Mode::Clean => Signals::from_bank(&bank),
            Mode::Legacy => legacy::signals(&bank, Conversion::AnimToEulers),
        };
        Ok(Self::new(bank, signals, mode))
    }

    fn new(bank: SampleBank, signals: Signals, mode: Mode) -> Self {
        let n = bank.sample_count();
        let bands = if n >= MIN_FILTER_SAMPLES { band_count(n) } else { 0 };
        MorphData { bank, signals, mode, gains: vec![1.0; bands], filtered: OnceLock::new() }
    }

    /// Pairs signals with the bank they convert to, positions from `positions_from`.
    pub(crate) fn from_signals(signals: Signals, positions_from: &SampleBank, mode: Mode) -> Self {
        // the original converts its warp back without changing a sign
        let signs = if mode == Mode::Legacy { Signs::AsConverted } else { Signs::Continuous };
        let bank = signals.to_bank(positions_from, signs);
        Self::new(bank, signals, mode)
    }

    /// The arithmetic it was made with.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The time of sample `i` as this mode stores it: the window's start
    /// plus `i / rate` (clean), or plus `i * (1 / rate)` in f32 as the
    /// original's `SampleAnimation` writes its times (legacy; the two differ
    /// by a rounding at some samples).
    pub fn sample_time(&self, i: usize) -> f32 {
        let w = self.bank.window();
        match self.mode {
            Mode::Clean => self.bank.time_of(i),
            Mode::Legacy => w.start + i as f32 * (1.0 / w.rate),
        }
    }

    /// The sampled rotations and positions.
    pub fn bank(&self) -> &SampleBank {
        &self.bank
    }

    /// The Euler signals.
    pub fn signals(&self) -> &Signals {
        &self.signals
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.bank.bone_count()
    }

    /// Samples per bone.
    pub fn sample_count(&self) -> usize {
        self.bank.sample_count()
    }

    /// The window and rate.
    pub fn window(&self) -> SampleWindow {
        self.bank.window()
    }

    /// Number of frequency bands (0 when the window is too short to filter).
    pub fn band_count(&self) -> usize {
        self.gains.len()
    }

    /// The band gains (all 1 by default).
    pub fn gains(&self) -> &[f32] {
        &self.gains
    }

    /// A copy with other band gains (see [`MorphData::set_gains`]).
    pub fn with_gains(&self, gains: &[f32]) -> Result<Self> {
        self.too_short()?;
        check_gains(gains, self.band_count())?;
        let mut m = self.clone();
        m.set_gains(gains)?;
        Ok(m)
    }

    /// Sets the band gains: one finite value per band, band 0 the highest frequencies.
    pub fn set_gains(&mut self, gains: &[f32]) -> Result<()> {
        self.too_short()?;
        check_gains(gains, self.band_count())?;
        self.gains = gains.to_vec();
        self.filtered = OnceLock::new();
        Ok(())
    }

    fn too_short(&self) -> Result<()> {
        if self.sample_count() < MIN_FILTER_SAMPLES {
            Err(Error::TooShort { samples: self.sample_count(), needed: MIN_FILTER_SAMPLES })
        } else {
            Ok(())
        }
    }

    fn filtered(&self) -> Result<&Filtered> {
        self.filtered.get_or_init(|| self.build_filtered()).as_ref().map_err(Clone::clone)
    }

    fn build_filtered(&self) -> Result<Filtered> {
        FILTER_BUILDS.fetch_add(1, Ordering::Relaxed);
        self.too_short()?;
        let input = match self.mode {
            Mode::Clean => None,
            Mode::Legacy => Some(legacy::signals(&self.bank, Conversion::LowPass)),
        };
        let bank = FilterBank::new(input.as_ref().unwrap_or(&self.signals), EdgeRule::of(self.mode))?;
        let flips = self.mode.low_pass_signs();
        let sum_signals = bank.sum(&self.gains)?;
        let sum = sum_signals.to_bank(&self.bank, flips);
        let low = (0..bank.band_count())
            .map(|k| bank.low_pass_signals(k).map(|s| s.to_bank(&self.bank, flips)))
            .collect::<Result<Vec<_>>>()?;
        Ok(Filtered { bank, sum, sum_signals, low })
    }

    /// The filter bank of the signals (built on first use).
    pub fn filter_bank(&self) -> Result<&FilterBank> {
        self.filtered().map(|f| &f.bank)
    }

    /// The gained band sum as signals.
    pub fn pass_band_signals(&self) -> Result<&Signals> {
        self.filtered().map(|f| &f.sum_signals)
    }

    fn check_bone(&self, bone: usize) -> Result<()> {
        if bone < self.bone_count() {
            Ok(())
        } else {
            Err(Error::IndexOutOfRange { what: "bone", index: bone, len: self.bone_count() })
        }
    }

    /// Rotation of `bone` at `time` from low pass `k` (`getLowPassRotation`;
    /// 0 is the unfiltered signal), clamped to the window.
    pub fn low_pass_rotation(&self, bone: usize, k: usize, time: f32) -> Result<Quat> {
        let time = finite(time, || "time".into())?;
        self.check_bone(bone)?;
        let f = self.filtered()?;
        let b = f.low.get(k).ok_or(Error::IndexOutOfRange { what: "band", index: k, len: f.low.len() })?;
        Ok(b.rotation_located(bone, b.locate(time)))
    }

    /// Rotation of `bone` at `time` from the gained band sum (`getPassBandRotation`).
    pub fn pass_band_rotation(&self, bone: usize, time: f32) -> Result<Quat> {
        let time = finite(time, || "time".into())?;
        self.check_bone(bone)?;
        let b = &self.filtered()?.sum;
        Ok(b.rotation_located(bone, b.locate(time)))
    }

    /// The gained band sum's bank (rotations on the window's grid).
    pub(crate) fn pass_band_bank(&self) -> Result<&SampleBank> {
        self.filtered().map(|f| &f.sum)
    }

    /// The Euler signal of band `k` of one channel, for plots.
    pub fn band_signal(&self, bone: usize, k: usize, c: Channel) -> Result<&[f32]> {
        self.filtered()?.bank.band(bone, k, c)
    }

    /// The Euler signal of low pass `k` of one channel.
    pub fn low_pass_signal(&self, bone: usize, k: usize, c: Channel) -> Result<&[f32]> {
        self.filtered()?.bank.low_pass(bone, k, c)
    }

    /// The gained band sum baked into a clip of its own, timed from 0 (one key
    /// per sample; translation keys where the sampled clip had them): an
    /// equalised variant an engine can store and play.
    pub fn bake(&self) -> Result<Clip> {
        self.bake_bank(&self.filtered()?.sum)
    }

    /// As [`MorphData::bake`] with other band gains, the same clip as
    /// `with_gains(gains)?.bake()` without filtering again: the filter bank
    /// is built once (on first use) and each call only sums the bands, so a
    /// crowd of equalised variants costs one filter.
    pub fn bake_equalised(&self, gains: &[f32]) -> Result<Clip> {
        self.too_short()?;
        check_gains(gains, self.band_count())?;
        let sum = self.filtered()?.bank.sum(gains)?.to_bank(&self.bank, self.mode.low_pass_signs());
        self.bake_bank(&sum)
    }

    fn bake_bank(&self, sum: &SampleBank) -> Result<Clip> {
        let (n, w) = (self.sample_count(), self.window());
        let tracks = (0..self.bone_count())
            .map(|bone| Track {
                rotations: sum
                    .bone_rotations(bone)
                    .iter()
                    .enumerate()
                    .map(|(i, &rotation)| RotationKey { time: i as f32 / w.rate, rotation })
                    .collect(),
                positions: if self.bank.has_positions(bone) {
                    self.bank.positions()[bone * n..(bone + 1) * n]
                        .iter()
                        .enumerate()
                        .map(|(i, &position)| PositionKey { time: i as f32 / w.rate, position })
                        .collect()
                } else {
                    Vec::new()
                },
            })
            .collect();
        Clip::new(tracks)
    }
}

/// The motion equaliser on any clip: samples `clip` over `window`, filters it,
/// scales band k by `gains[k]`, and bakes the sum into a new clip timed from 0
/// (thesis 7.5's crowd: one cheer, many intensities).
pub fn equalise(clip: &Clip, window: SampleWindow, gains: &[f32]) -> Result<Clip> {
    equalise_in(clip, window, gains, Mode::Clean)
}

/// As [`equalise`], with the arithmetic of `mode` for the filter.
pub fn equalise_in(clip: &Clip, window: SampleWindow, gains: &[f32], mode: Mode) -> Result<Clip> {
    let mut m = MorphData::from_clip_in(clip, window, mode)?;
    m.set_gains(gains)?;
    m.bake()
}
