//! The `CMorphData` role: a clip sampled over a window, with its Euler signals.

use crate::clip::Clip;
use crate::error::Result;
use crate::euler::Signals;
use crate::sample::{SampleBank, SampleWindow};

/// A sampled bank and the continuous Euler signals of its rotations.
///
/// The bank is what rotations are read from; the signals are what the warp
/// shifts (and, later, filters and time warps) and what tools plot.
#[derive(Debug, Clone, PartialEq)]
pub struct MorphData {
    bank: SampleBank,
    signals: Signals,
}

impl MorphData {
    /// Samples `clip` over `window` and converts the samples to signals
    /// (`CMorphData::initA`, `SampleAnimation`, `convertAnimToEulers`).
    pub fn from_clip(clip: &Clip, window: SampleWindow) -> Result<Self> {
        let bank = SampleBank::sample(clip, window)?;
        let signals = Signals::from_bank(&bank);
        Ok(MorphData { bank, signals })
    }

    /// Pairs signals with the bank they were converted to.
    pub(crate) fn from_signals(signals: Signals, positions_from: &SampleBank) -> Self {
        let bank = signals.to_bank(positions_from);
        MorphData { bank, signals }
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
}
