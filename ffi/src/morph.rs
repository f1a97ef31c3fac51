//! `pw_morph_data`: the sampled bank and its Euler signals (the original's `CMorphData`).

use super::*;
use posewarp::morph::MorphData;

/// A clip sampled over a window, with its Euler signals. Opaque; free with
/// [`pw_morph_data_free`].
pub struct pw_morph_data {
    inner: MorphData,
}
castable!(pw_morph_data => MorphData);

pub(crate) fn new_morph(data: MorphData, out: *mut *mut pw_morph_data) {
    write_out(out, pw_morph_data::into_raw(data));
}

/// Samples `clip` over `window` (NULL: 15 Hz over 2.0 .. 6.0 s) and converts
/// the samples to continuous Euler signals; `mode` (a `pw_mode`) picks the
/// filter's arithmetic. Band gains start at 1.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (mode), `PW_NON_FINITE`,
/// `PW_INVALID_SAMPLE_RATE`, `PW_INVALID_WINDOW`, `PW_TOO_LARGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_new(
    clip: *const super::clip::pw_clip,
    window: *const pw_sample_window,
    mode: u32,
    out: *mut *mut pw_morph_data,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let c = borrow(clip, "clip")?;
        let w = window_or_default(window)?;
        new_morph(MorphData::from_clip_in(c, w, super::mode(mode)?)?, out);
        Ok(())
    })
}

/// Frees a morph-data handle; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_free(data: *mut pw_morph_data) {
    free_handle(data);
}

/// Number of bones. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_bone_count(data: *const pw_morph_data, out: *mut usize) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        write_out(out_ptr(out, "out")?, m.bone_count());
        Ok(())
    })
}

/// Samples per bone (61 for the default window). Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_sample_count(data: *const pw_morph_data, out: *mut usize) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        write_out(out_ptr(out, "out")?, m.sample_count());
        Ok(())
    })
}

/// The window and sample rate. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_window(data: *const pw_morph_data, out: *mut pw_sample_window) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        write_out(out_ptr(out, "out")?, m.window().into());
        Ok(())
    })
}

/// The sample times into `out[0 .. sample count]`; `count` is the buffer
/// length. Legacy mode: as the original's `SampleAnimation` stores them
/// (the window's start plus `i * (1 / rate)` in floats).
///
/// Errors: `PW_NULL_POINTER`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_sample_times(
    data: *const pw_morph_data,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        list_out((0..m.sample_count()).map(|i| m.sample_time(i)), out, count, needed)
    })
}

/// The Euler signal of `bone`, `channel` (a `pw_channel`) into `out[0 .. sample count]`,
/// in radians, continuous (no jumps of a turn).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE` (bone), `PW_INVALID_ARGUMENT`
/// (channel), `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_signal(
    data: *const pw_morph_data,
    bone: usize,
    channel: u32,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        let c = super::channel(channel)?;
        let sig = m.signals().try_channel(bone, c)?;
        list_out(sig.iter().copied(), out, count, needed)
    })
}

/// The sampled rotation of `bone` at sample index `sample`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_rotation(
    data: *const pw_morph_data,
    bone: usize,
    sample: usize,
    out: *mut pw_quat,
) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        let out = out_ptr(out, "out")?;
        if bone >= m.bone_count() {
            return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: m.bone_count() }.into());
        }
        if sample >= m.sample_count() {
            return Err(Error::IndexOutOfRange { what: "sample", index: sample, len: m.sample_count() }.into());
        }
        write_out(out, m.bank().bone_rotations(bone)[sample].into());
        Ok(())
    })
}

/// Number of frequency bands: n with 2^n <= samples < 2^(n+1) (5 for 61
/// samples), 0 when the window is shorter than the filter's 5 taps.
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_band_count(data: *const pw_morph_data, out: *mut usize) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        write_out(out_ptr(out, "out")?, m.band_count());
        Ok(())
    })
}

/// A new morph data equal to `data` with other band gains: `count` must be
/// the band count; band 0 holds the highest frequencies, the last band the
/// lowest low pass. `data` is not changed (handles are immutable, so other
/// threads may go on reading it); free the new one with `pw_morph_data_free`.
///
/// Errors: `PW_NULL_POINTER`, `PW_WINDOW_TOO_SHORT`, `PW_GAIN_COUNT_MISMATCH`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_with_band_gains(
    data: *const pw_morph_data,
    gains: *const f32,
    count: usize,
    out: *mut *mut pw_morph_data,
) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        let out = out_ptr(out, "out")?;
        let g = slice(gains, count, "gains")?;
        new_morph(m.with_gains(g)?, out);
        Ok(())
    })
}

/// Rotation of `bone` at `time` from low pass `band` (`getLowPassRotation`; 0 is unfiltered).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE`, `PW_WINDOW_TOO_SHORT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_low_pass_rotation(
    data: *const pw_morph_data,
    bone: usize,
    band: usize,
    time: f32,
    out: *mut pw_quat,
) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        let out = out_ptr(out, "out")?;
        write_out(out, m.low_pass_rotation(bone, band, time)?.into());
        Ok(())
    })
}

/// Rotation of `bone` at `time` from the gained band sum (`getPassBandRotation`).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE`, `PW_WINDOW_TOO_SHORT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_pass_band_rotation(
    data: *const pw_morph_data,
    bone: usize,
    time: f32,
    out: *mut pw_quat,
) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        let out = out_ptr(out, "out")?;
        write_out(out, m.pass_band_rotation(bone, time)?.into());
        Ok(())
    })
}

#[allow(clippy::too_many_arguments)]
fn level_signal(
    data: *const pw_morph_data,
    bone: usize,
    band: usize,
    channel: u32,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
    low: bool,
) -> FfiResult<()> {
    let m = borrow(data, "morph_data")?;
    let c = super::channel(channel)?;
    let sig = if low { m.low_pass_signal(bone, band, c)? } else { m.band_signal(bone, band, c)? };
    list_out(sig.iter().copied(), out, count, needed)
}

/// The Euler signal of band `band` of `bone`, `channel` into `out[0 .. sample count]`, for plots.
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_INVALID_ARGUMENT`,
/// `PW_BUFFER_TOO_SMALL`, `PW_WINDOW_TOO_SHORT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_band_signal(
    data: *const pw_morph_data,
    bone: usize,
    band: usize,
    channel: u32,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| level_signal(data, bone, band, channel, out, count, needed, false))
}

/// The Euler signal of low pass `band` of `bone`, `channel` (0 is the signal itself).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_INVALID_ARGUMENT`,
/// `PW_BUFFER_TOO_SMALL`, `PW_WINDOW_TOO_SHORT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_low_pass_signal(
    data: *const pw_morph_data,
    bone: usize,
    band: usize,
    channel: u32,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| level_signal(data, bone, band, channel, out, count, needed, true))
}

/// Bakes the gained band sum into a new clip timed from 0, one key per sample:
/// an equalised variant to store and play. Free it with `pw_clip_free`.
///
/// Errors: `PW_NULL_POINTER`, `PW_WINDOW_TOO_SHORT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_bake(data: *const pw_morph_data, out: *mut *mut super::clip::pw_clip) -> pw_status {
    entry!(|| {
        let m = borrow(data, "morph_data")?;
        let out = out_ptr(out, "out")?;
        let clip = m.bake()?;
        write_out(out, super::clip::pw_clip::into_raw(clip));
        Ok(())
    })
}
