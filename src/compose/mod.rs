//! Composing motions from aligned signals: the time warp in either
//! arithmetic, the filtered case (every band warped, then summed) and the
//! walk + run jog blend (thesis 6.5, 6.6, 7.2).

mod jog;

pub use jog::{blend, dominant_channel};

use crate::error::{Error, Result};
use crate::euler::Signals;
use crate::filter::check_gains;
use crate::legacy;
use crate::mode::Mode;
use crate::morph::MorphData;
use crate::timewarp::{MAX_LEGACY_TIMEWARP_WORK, MAX_TIMEWARP_WORK, TimeWarp, WorkParams, check_work, warp_signals};

/// As [`warp_signals`], with the arithmetic of `mode`: [`Mode::Legacy`] is
/// the original's `CSederberg` ([`legacy::sederberg::warped_signals`], which
/// says how its paths and costs read).
pub fn warp_signals_in(target: &Signals, source: &Signals, params: &WorkParams, mode: Mode) -> Result<TimeWarp> {
    match mode {
        Mode::Clean => warp_signals(target, source, params),
        Mode::Legacy => legacy::sederberg::warped_signals(target, source, params),
    }
}

/// The filtered case (`CSederberg` over every band, then `eulerSumMorphed`):
/// each band of each bone and channel of `source` is time warped onto the same
/// band of `target`, and the warped bands are summed with `gains` (one per band),
/// the lowest band first. Both must be filterable (5 samples or more) with the
/// same band count.
pub fn warp_bands(target: &MorphData, source: &MorphData, gains: &[f32], params: &WorkParams) -> Result<Signals> {
    warp_bands_in(target, source, gains, params, Mode::Clean)
}

/// As [`warp_bands`], with the arithmetic of `mode`: [`Mode::Legacy`] warps
/// each band with [`warp_signals_in`]'s legacy mode, and with all gains 1
/// the sum is `eulerSumMorphed`'s.
pub fn warp_bands_in(
    target: &MorphData,
    source: &MorphData,
    gains: &[f32],
    params: &WorkParams,
    mode: Mode,
) -> Result<Signals> {
    let (tb, sb) = (target.filter_bank()?, source.filter_bank()?);
    if tb.band_count() != sb.band_count() {
        return Err(Error::GainCount { expected: tb.band_count(), found: sb.band_count() });
    }
    check_gains(gains, tb.band_count())?;
    if target.bone_count() != source.bone_count() {
        return Err(Error::BoneCountMismatch { expected: target.bone_count(), found: source.bone_count() });
    }
    let budget = match mode {
        Mode::Clean => MAX_TIMEWARP_WORK,
        Mode::Legacy => MAX_LEGACY_TIMEWARP_WORK,
    };
    // every band is a whole character's warp: the budget covers them all
    check_work(target.sample_count(), source.sample_count() * gains.len(), target.bone_count() * 3, budget)?;
    let signals = target.signals();
    let mut data = vec![0.0f32; signals.raw().len()];
    for k in (0..gains.len()).rev() {
        let w = warp_signals_in(&tb.band_signals(k)?, &sb.band_signals(k)?, params, mode)?;
        for (o, v) in data.iter_mut().zip(w.warped.raw()) {
            *o += gains[k] * v;
        }
    }
    Ok(signals.with_raw(data))
}
