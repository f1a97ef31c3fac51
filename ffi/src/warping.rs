//! `pw_warping`: the pose warp and its blend (the original's `CWarping`).

use glam::{Quat, Vec3};

use super::*;
use posewarp::error::finite;
use posewarp::warp::Warping;

use crate::clip::pw_rotation_key;

/// A finished pose warp. Opaque; free with [`pw_warping_free`]. Immutable:
/// any number of threads may read one at once.
pub struct pw_warping {
    inner: Warping,
}
castable!(pw_warping => Warping);

/// Builds the warp of `walk` about `pose` (`CWarping::init`, the realtime
/// method of thesis 7.4): the walk is sampled over the window, shifted per bone
/// and Euler channel so its mean is the pose's value, and baked. `config` NULL
/// means [`pw_warp_config_default`]; `mode` is a `pw_mode` (the arithmetic, as
/// for every call that builds). The clips are copied; free them when you like.
///
/// A pose with several keys is read at one time: t = 0 in the clean mode, the
/// window's start in legacy mode (the original samples the pose like the walk
/// and takes its first sample). Give a one-key pose (`pw_clip_new_pose`,
/// `pw_clip_pose_at`) to avoid the difference.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (mode or method not a
/// `pw_mode`/`pw_method`), `PW_BONE_COUNT_MISMATCH`, `PW_NON_FINITE`,
/// `PW_INVALID_SAMPLE_RATE`, `PW_INVALID_WINDOW`, `PW_INVALID_SCHEDULE`,
/// `PW_TOO_LARGE`, `PW_INDEX_OUT_OF_RANGE` (smoothing at or above the band
/// count), `PW_WINDOW_TOO_SHORT` (smoothing or the time warp on too few
/// samples), `PW_INVALID_WEIGHT` (a negative time-warp term). The legacy
/// time warp (mode 1, method 1) also returns PW_LEGACY_OUT_OF_BOUNDS where
/// the original reads past an array (tests/legacy_timewarp.rs shows the inputs).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_new(
    walk: *const super::clip::pw_clip,
    pose: *const super::clip::pw_clip,
    config: *const pw_warp_config,
    mode: u32,
    out: *mut *mut pw_warping,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let walk = borrow(walk, "walk")?;
        let pose = borrow(pose, "pose")?;
        let cfg = if config.is_null() { WarpConfig::default() } else { config_from(read(config, "config")?)? };
        let warp = Warping::new_in(walk, pose, cfg, super::mode(mode)?)?;
        write_out(out, pw_warping::into_raw(warp));
        Ok(())
    })
}

/// Frees a warping; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_free(warping: *mut pw_warping) {
    free_handle(warping);
}

/// Number of bones. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_bone_count(warping: *const pw_warping, out: *mut usize) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        write_out(out_ptr(out, "out")?, w.bone_count());
        Ok(())
    })
}

/// The configuration the warp was built with. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_config(warping: *const pw_warping, out: *mut pw_warp_config) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        write_out(out_ptr(out, "out")?, (*w.config()).into());
        Ok(())
    })
}

/// The arithmetic (a `pw_mode`) the warp was built with. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_mode(warping: *const pw_warping, out: *mut u32) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        write_out(out_ptr(out, "out")?, w.mode() as u32);
        Ok(())
    })
}

/// Weight of the warp at `time` by the schedule: 0 is the walk, 1 the warp.
/// 0 before `walk1` and from `blend2` on; rising linearly over
/// `[walk1, blend1)`, 1 over `[blend1, warp)`, falling over `[warp, blend2)`.
/// A zero-length ramp is a step: with `walk1 == blend1` the weight is 1 from
/// `walk1`; with `warp == blend2` it is 0 from `warp`.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_weight(warping: *const pw_warping, time: f32, out: *mut f32) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let out = out_ptr(out, "out")?;
        let t = finite(time, || "time".into())?;
        write_out(out, w.config().schedule.weight(t));
        Ok(())
    })
}

/// Rotation of `bone` at `time` from `source` (a `pw_source`):
/// `PW_SOURCE_SAMPLED` is the original's `getRotation`, `PW_SOURCE_WARPED` the
/// warp result, `PW_SOURCE_BLENDED` `getBlendedWarpRotation`. Sampled and warped
/// clamp to the window; blended is the looping walk outside the schedule.
///
/// In legacy mode `PW_SOURCE_BLENDED` reads the original's table as
/// `getBlendedWarpRotation` does, and a time at which the original reads
/// outside it (time 0 and before; every time on a walk under about 4.07 s,
/// whose table is shorter than the search) is refused.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (source),
/// `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE` (time), `PW_WINDOW_TOO_SHORT`
/// (`PW_SOURCE_PASS_BAND` on a window under 5 samples),
/// `PW_LEGACY_OUT_OF_BOUNDS` (above).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_rotation(
    warping: *const pw_warping,
    source: u32,
    bone: usize,
    time: f32,
    out: *mut pw_quat,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let s = super::source(source)?;
        let out = out_ptr(out, "out")?;
        write_out(out, w.rotation(s, bone, time)?.into());
        Ok(())
    })
}

/// Position of `bone` at `time` from `source` (`getPosition`): the walk's,
/// since the pose warp changes rotations only; (0, 0, 0) for bones without
/// translation keys.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (source),
/// `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE` (time).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_position(
    warping: *const pw_warping,
    source: u32,
    bone: usize,
    time: f32,
    out: *mut pw_vec3,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let s = super::source(source)?;
        let out = out_ptr(out, "out")?;
        write_out(out, w.position(s, bone, time)?.into());
        Ok(())
    })
}

/// Every bone's rotation at `time` from `source` into `out[0 .. bone count]`;
/// `count` is the buffer length. O(1) per bone in the number of samples.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_BUFFER_TOO_SMALL`, `PW_NON_FINITE`,
/// `PW_WINDOW_TOO_SHORT` (`PW_SOURCE_PASS_BAND` on a window under 5 samples),
/// `PW_LEGACY_OUT_OF_BOUNDS` (as [`pw_warping_rotation`]).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_rotations(
    warping: *const pw_warping,
    source: u32,
    time: f32,
    out: *mut pw_quat,
    count: usize,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let s = super::source(source)?;
        let n = w.bone_count();
        if count < n {
            return Err(Error::BufferTooSmall { needed: n, provided: count }.into());
        }
        let out = slice_mut(out, n, "out")?;
        let mut tmp = [Quat::IDENTITY; 64];
        // Evaluate in stack chunks: no allocation on the per-frame path.
        let mut done = 0;
        while done < n {
            let m = (n - done).min(tmp.len());
            w.rotations_range(s, time, done, &mut tmp[..m])?;
            for (o, q) in out[done..done + m].iter_mut().zip(&tmp[..m]) {
                *o = (*q).into();
            }
            done += m;
        }
        Ok(())
    })
}

/// Every bone's position at `time` from `source` into `out[0 .. bone count]`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_BUFFER_TOO_SMALL`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_positions(
    warping: *const pw_warping,
    source: u32,
    time: f32,
    out: *mut pw_vec3,
    count: usize,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let s = super::source(source)?;
        let n = w.bone_count();
        if count < n {
            return Err(Error::BufferTooSmall { needed: n, provided: count }.into());
        }
        let out = slice_mut(out, n, "out")?;
        for (bone, o) in out.iter_mut().enumerate() {
            *o = w.position(s, bone, time).map(Vec3::into)?;
        }
        Ok(())
    })
}

/// Number of samples in the warp's window (61 for the default).
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_sample_count(warping: *const pw_warping, out: *mut usize) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        write_out(out_ptr(out, "out")?, w.result().sample_count());
        Ok(())
    })
}

/// The times of the warp's samples, in seconds (the window's: `start + k / rate`,
/// one per sample), into `out[0 .. sample count]`; `count` is the buffer length.
/// `PW_SOURCE_SAMPLED` and `PW_SOURCE_WARPED` read at these times return the
/// samples themselves.
///
/// Errors: `PW_NULL_POINTER`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_sample_times(
    warping: *const pw_warping,
    out: *mut f32,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let bank = borrow(warping, "warping")?.result().bank();
        list_out((0..bank.sample_count()).map(|k| bank.time_of(k)), out, count, needed)
    })
}

/// The pose's Euler triple for `bone`, as used for the shift (radians).
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_pose_euler(warping: *const pw_warping, bone: usize, out: *mut pw_euler) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let out = out_ptr(out, "out")?;
        let e = w.pose_eulers().get(bone).ok_or(Error::IndexOutOfRange {
            what: "bone",
            index: bone,
            len: w.bone_count(),
        })?;
        write_out(out, (*e).into());
        Ok(())
    })
}

/// Copies the warp's sampled walk (`role` 0) or result (`role` 1) into a new
/// morph-data handle, for plots and tools. Free it with `pw_morph_data_free`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (role).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_morph_data(
    warping: *const pw_warping,
    role: u32,
    out: *mut *mut super::morph::pw_morph_data,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let out = out_ptr(out, "out")?;
        let data = match decode::<pw_morph_role>("role", role)? {
            pw_morph_role::PW_MORPH_SOURCE => w.source().clone(),
            pw_morph_role::PW_MORPH_RESULT => w.result().clone(),
        };
        super::morph::new_morph(data, out);
        Ok(())
    })
}

/// Number of frequency bands of the warp's sampled walk (5 for the default window).
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_band_count(warping: *const pw_warping, out: *mut usize) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        write_out(out_ptr(out, "out")?, w.source().band_count());
        Ok(())
    })
}

/// A new warping equal to `warping` whose `PW_SOURCE_PASS_BAND` reads the
/// sampled walk's bands with `gains` (one per band; band 0 the highest
/// frequencies). `warping` is not changed (handles are immutable, so other
/// threads may go on reading it); free the new one with `pw_warping_free`.
///
/// Errors: `PW_NULL_POINTER`, `PW_WINDOW_TOO_SHORT`, `PW_GAIN_COUNT_MISMATCH`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_with_band_gains(
    warping: *const pw_warping,
    gains: *const f32,
    count: usize,
    out: *mut *mut pw_warping,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let out = out_ptr(out, "out")?;
        let g = slice(gains, count, "gains")?;
        write_out(out, pw_warping::into_raw(w.with_band_gains(g)?));
        Ok(())
    })
}

/// Legacy mode: the original's `getBlendedWarp(walk1, blend1, warp, blend2,
/// walk)` after init, as a new warping equal to `warping` whose blended
/// table is baked again with `schedule` over `walk` (its length, and its
/// rotations on the ramps and after them), reading the warp's sampled walk
/// before `walk1` and its result on the ramps, as the original does; the
/// warp itself is init's. `warping` is not changed; free the new one with
/// `pw_warping_free`.
///
/// Errors: `PW_NULL_POINTER`, `PW_BONE_COUNT_MISMATCH` (`walk`),
/// `PW_NON_FINITE`, `PW_INVALID_SCHEDULE` (times out of order, or a
/// clean-mode warping, whose blend follows its configuration).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_with_legacy_blend(
    warping: *const pw_warping,
    walk: *const super::clip::pw_clip,
    schedule: *const pw_schedule,
    out: *mut *mut pw_warping,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let out = out_ptr(out, "out")?;
        let clip = borrow(walk, "walk")?;
        let s: posewarp::schedule::Schedule = read(schedule, "schedule")?.into();
        write_out(out, pw_warping::into_raw(w.with_legacy_blend(clip, s)?));
        Ok(())
    })
}

/// Legacy mode: `bone`'s entries of the original's blended table
/// (`m_pQBlendedWarpDisplayArray`, baked by `getBlendedWarp` at 15 Hz from
/// time 0 over the walk's length) into `out[0 .. entries]`, by the list
/// pattern (`out` NULL and `count` 0 asks the length into `needed`).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE` (bone),
/// `PW_BUFFER_TOO_SMALL`, `PW_INVALID_ARGUMENT` (a clean-mode warping: it has no table).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_legacy_blend_table(
    warping: *const pw_warping,
    bone: usize,
    out: *mut pw_rotation_key,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let table = w
            .legacy_blend_table()
            .ok_or_else(|| FfiError::Invalid("a clean-mode warping has no legacy blend table".into()))?;
        if bone >= w.bone_count() {
            return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: w.bone_count() }.into());
        }
        let keys = table.entries(bone).map(|(time, q)| pw_rotation_key { time, rotation: q.into() });
        list_out(keys, out, count, needed)
    })
}

/// Rotation of `bone` at `time` from low pass `band` of the sampled walk (`getLowPassRotation`).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE`, `PW_WINDOW_TOO_SHORT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_warping_low_pass_rotation(
    warping: *const pw_warping,
    bone: usize,
    band: usize,
    time: f32,
    out: *mut pw_quat,
) -> pw_status {
    entry!(|| {
        let w = borrow(warping, "warping")?;
        let out = out_ptr(out, "out")?;
        write_out(out, w.source().low_pass_rotation(bone, band, time)?.into());
        Ok(())
    })
}
