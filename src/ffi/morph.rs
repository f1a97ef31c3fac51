//! `pw_morph_data`: the sampled bank and its Euler signals (the original's `CMorphData`).

use super::*;
use crate::morph::MorphData;

/// A clip sampled over a window, with its Euler signals. Opaque; free with
/// [`pw_morph_data_free`].
pub struct pw_morph_data {
    pub(crate) data: MorphData,
}

pub(crate) fn new_morph(data: MorphData, out: *mut *mut pw_morph_data) {
    write_out(out, into_handle(pw_morph_data { data }));
}

fn morph_ref<'a>(p: *const pw_morph_data) -> FfiResult<&'a MorphData> {
    handle(p, "morph_data").map(|m| &m.data)
}

/// Samples `clip` over `window` (NULL: 15 Hz over 2.0 .. 6.0 s) and converts
/// the samples to continuous Euler signals.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_INVALID_SAMPLE_RATE`,
/// `PW_INVALID_WINDOW`, `PW_TOO_LARGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_new(
    clip: *const super::clip::pw_clip,
    window: *const pw_sample_window,
    out: *mut *mut pw_morph_data,
) -> pw_status {
    guard("pw_morph_data_new", || {
        let out = out_ptr(out, "out")?;
        let c = super::clip::clip_ref(clip, "clip")?;
        let w = if window.is_null() {
            SampleWindow::default()
        } else {
            (*handle(window, "window")?).into()
        };
        new_morph(MorphData::from_clip(c, w)?, out);
        Ok(())
    })
}

/// Frees a morph-data handle; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_free(data: *mut pw_morph_data) {
    guard_free(|| free_handle(data));
}

/// Number of bones. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_bone_count(
    data: *const pw_morph_data,
    out: *mut usize,
) -> pw_status {
    guard("pw_morph_data_bone_count", || {
        let m = morph_ref(data)?;
        write_out(out_ptr(out, "out")?, m.bone_count());
        Ok(())
    })
}

/// Samples per bone (61 for the default window). Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_sample_count(
    data: *const pw_morph_data,
    out: *mut usize,
) -> pw_status {
    guard("pw_morph_data_sample_count", || {
        let m = morph_ref(data)?;
        write_out(out_ptr(out, "out")?, m.sample_count());
        Ok(())
    })
}

/// The window and sample rate. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_window(
    data: *const pw_morph_data,
    out: *mut pw_sample_window,
) -> pw_status {
    guard("pw_morph_data_window", || {
        let m = morph_ref(data)?;
        write_out(out_ptr(out, "out")?, m.window().into());
        Ok(())
    })
}

/// The sample times into `out[0 .. sample count]`; `count` is the buffer length.
///
/// Errors: `PW_NULL_POINTER`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_morph_data_sample_times(
    data: *const pw_morph_data,
    out: *mut f32,
    count: usize,
) -> pw_status {
    guard("pw_morph_data_sample_times", || {
        let m = morph_ref(data)?;
        let n = m.sample_count();
        if count < n {
            return Err(Error::BufferTooSmall {
                needed: n,
                provided: count,
            }
            .into());
        }
        for (i, o) in slice_mut(out, n, "out")?.iter_mut().enumerate() {
            *o = m.bank().time_of(i);
        }
        Ok(())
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
) -> pw_status {
    guard("pw_morph_data_signal", || {
        let m = morph_ref(data)?;
        let c = super::channel(channel)?;
        let sig = m.signals().try_channel(bone, c)?;
        if count < sig.len() {
            return Err(Error::BufferTooSmall {
                needed: sig.len(),
                provided: count,
            }
            .into());
        }
        slice_mut(out, sig.len(), "out")?.copy_from_slice(sig);
        Ok(())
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
    guard("pw_morph_data_rotation", || {
        let m = morph_ref(data)?;
        let out = out_ptr(out, "out")?;
        if bone >= m.bone_count() {
            return Err(Error::IndexOutOfRange {
                what: "bone",
                index: bone,
                len: m.bone_count(),
            }
            .into());
        }
        if sample >= m.sample_count() {
            return Err(Error::IndexOutOfRange {
                what: "sample",
                index: sample,
                len: m.sample_count(),
            }
            .into());
        }
        write_out(out, m.bank().bone_rotations(bone)[sample].into());
        Ok(())
    })
}
