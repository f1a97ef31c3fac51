//! `pw_timewarp`: the `CSederberg` role: one signal set time warped onto another.

use super::morph::pw_morph_data;
use super::*;
use posewarp::compose::{blend, warp_signals_in};
use posewarp::timewarp::{TimeWarp, WorkParams};

/// Every bone and channel of one morph data time warped onto another's
/// timeline, with the paths. Opaque; free with [`pw_timewarp_free`].
pub struct pw_timewarp {
    inner: TimeWarp,
}
castable!(pw_timewarp => TimeWarp);

/// A node on a time-warp path: a target sample and the source sample paired with it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct pw_index_pair {
    /// Index into the target's samples.
    pub target: usize,
    /// Index into the source's samples.
    pub source: usize,
}

fn params(p: *const pw_timewarp_params) -> FfiResult<WorkParams> {
    Ok(if p.is_null() { WorkParams::default() } else { read(p, "params")?.into() })
}

fn slot(w: &TimeWarp, bone: usize, channel: u32) -> FfiResult<usize> {
    let c = super::channel(channel)?;
    let bones = w.warped.bone_count();
    if bone >= bones {
        return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: bones }.into());
    }
    Ok(bone * 3 + c as usize)
}

/// A point of one signal as the original's `MYPOINT` holds it: `x` the
/// time, `y` the value.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_point {
    /// Time (seconds).
    pub x: f32,
    /// Value.
    pub y: f32,
}

/// One grid of the original's `CSederberg`, on signals the caller holds:
/// `down` (`down_count` points: the first signal, `a`, down the side of the
/// grid, whose samples the result takes) against `across` (the second,
/// `b`), with the original's costs, trace back and result (diagonal moves
/// take `a`'s value shifted about `b`'s first sample, runs `b`'s values);
/// `params` NULL for the original's weights (its `ks`, `es` and `cs` are
/// unused, as in the original). Writes `m_vPathResult`, its (time, value)
/// points, into `out` by the list pattern (`out` NULL and `count` 0 ask
/// the length into `needed`). The port kit's CSederberg runs one per band,
/// channel and bone of the arrays it is given, as the original does.
///
/// Errors: `PW_NULL_POINTER`, `PW_WINDOW_TOO_SHORT` (fewer than 3 points
/// either side), `PW_NON_FINITE`, `PW_INVALID_WEIGHT` (a negative weight),
/// `PW_TOO_LARGE` (a grid over 4,194,304 nodes), `PW_BUFFER_TOO_SMALL`,
/// `PW_LEGACY_OUT_OF_BOUNDS` (where the original reads past an array).
#[unsafe(no_mangle)]
pub extern "C" fn pw_legacy_sederberg_grid(
    down: *const pw_point,
    down_count: usize,
    across: *const pw_point,
    across_count: usize,
    params_in: *const pw_timewarp_params,
    out: *mut pw_point,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let d = slice(down, down_count, "down")?;
        let a = slice(across, across_count, "across")?;
        let p = params(params_in)?;
        let pts = |v: &[pw_point]| v.iter().map(|q| (q.x, q.y)).collect::<Vec<_>>();
        let g = posewarp::legacy::sederberg::grid(&pts(d), &pts(a), &p)?;
        list_out(g.result.iter().map(|&(x, y)| pw_point { x, y }), out, count, needed)
    })
}

/// Time warps every bone and channel of `source` onto `target` (thesis 6.5,
/// 6.6) with the arithmetic of `mode` (a `pw_mode`); `params` NULL means the
/// original's weights. `PW_MODE_CLEAN` solves an exact dynamic program per
/// signal (grids limited to 4,194,304 nodes). `PW_MODE_LEGACY` is the
/// original's `CSederberg(target, source)`: one cost per node, a greedy trace
/// back, and a result that shifts the target about the source's first sample
/// on diagonal moves and takes the source's values on runs; its `ks`, `es` and
/// `cs` are unused (docs/LEGACY.md).
///
/// Errors: `PW_NULL_POINTER`, `PW_BONE_COUNT_MISMATCH`, `PW_WINDOW_TOO_SHORT`
/// (fewer than 3 samples), `PW_NON_FINITE`, `PW_INVALID_WEIGHT`, `PW_TOO_LARGE`,
/// `PW_INVALID_ARGUMENT` (mode), and, in legacy mode, `PW_LEGACY_OUT_OF_BOUNDS`
/// where the original reads past an array.
#[unsafe(no_mangle)]
pub extern "C" fn pw_timewarp_new(
    target: *const pw_morph_data,
    source: *const pw_morph_data,
    params_in: *const pw_timewarp_params,
    mode: u32,
    out: *mut *mut pw_timewarp,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let t = borrow(target, "target")?;
        let s = borrow(source, "source")?;
        let w = warp_signals_in(t.signals(), s.signals(), &params(params_in)?, super::mode(mode)?)?;
        write_out(out, pw_timewarp::into_raw(w));
        Ok(())
    })
}

/// Frees a time warp; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_timewarp_free(timewarp: *mut pw_timewarp) {
    free_handle(timewarp);
}

/// The path of `bone`, `channel` from (0, 0) to the last node into `out[0 .. length]`.
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_INVALID_ARGUMENT` (channel),
/// `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_timewarp_path(
    timewarp: *const pw_timewarp,
    bone: usize,
    channel: u32,
    out: *mut pw_index_pair,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let w = borrow(timewarp, "timewarp")?;
        let p = &w.paths[slot(w, bone, channel)?];
        list_out(p.iter().map(|&(target, source)| pw_index_pair { target, source }), out, count, needed)
    })
}

/// The warped Euler signal of `bone`, `channel`: one value per target sample.
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_INVALID_ARGUMENT` (channel),
/// `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_timewarp_signal(
    timewarp: *const pw_timewarp,
    bone: usize,
    channel: u32,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let w = borrow(timewarp, "timewarp")?;
        let k = slot(w, bone, channel)?;
        list_out(w.warped.channel(k / 3, Channel::ALL[k % 3]).iter().copied(), out, count, needed)
    })
}

/// Blends clip `a` into clip `b` with weight `w` (0 is `b`, 1 is `a`) after
/// time warping `a` onto `b` (walk + run -> jog). Each clip is sampled over its
/// own window (give both the same number of whole cycles); values, the root
/// translation and time are blended along the alignment, so the result's
/// duration lies between the windows'. The new clip is timed from 0.
///
/// Errors: `PW_NULL_POINTER`, `PW_BONE_COUNT_MISMATCH`, `PW_INVALID_WEIGHT`
/// (`w` outside [0, 1] or bad params), `PW_NON_FINITE`, and the windows':
/// `PW_INVALID_SAMPLE_RATE`, `PW_INVALID_WINDOW`, `PW_WINDOW_TOO_SHORT` (under 3 samples).
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_blend_timewarped(
    a: *const super::clip::pw_clip,
    a_window: *const pw_sample_window,
    b: *const super::clip::pw_clip,
    b_window: *const pw_sample_window,
    w: f32,
    params_in: *const pw_timewarp_params,
    out: *mut *mut super::clip::pw_clip,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let (ca, cb) = (borrow(a, "a")?, borrow(b, "b")?);
        let wa: SampleWindow = read(a_window, "a_window")?.into();
        let wb: SampleWindow = read(b_window, "b_window")?.into();
        let clip = blend(ca, wa, cb, wb, w, &params(params_in)?)?;
        write_out(out, super::clip::pw_clip::into_raw(clip));
        Ok(())
    })
}
