//! `pw_clip`: keyframe clips (the original's `IAnimation`).

use std::ffi::c_char;

use glam::Quat;

use super::*;
use posewarp::builtin;
use posewarp::clip::{Clip, MAX_BONES, MAX_KEYS_PER_TRACK, PositionKey, RotationKey, Track};
use posewarp::error::try_vec;
use posewarp::mapping::BoneMap;
use posewarp::morph::equalise_in;

/// A validated keyframe clip or pose. Opaque; free with [`pw_clip_free`].
pub struct pw_clip {
    inner: Clip,
}
castable!(pw_clip => Clip);

/// A rotation key: local rotation of a bone at a time.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_rotation_key {
    /// Seconds from the clip's start, at or after 0.
    pub time: f32,
    /// Any non-zero quaternion; normalised on input.
    pub rotation: pw_quat,
}

/// A position key: local translation of a bone at a time.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct pw_position_key {
    /// Seconds from the clip's start, at or after 0.
    pub time: f32,
    /// The translation.
    pub position: pw_vec3,
}

/// One bone's keys, as caller arrays (copied by [`pw_clip_new`]).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct pw_track {
    /// At least one key, times strictly increasing.
    pub rotation_keys: *const pw_rotation_key,
    /// Number of rotation keys (at most 65536).
    pub rotation_key_count: usize,
    /// Times strictly increasing; may be NULL when the count is 0 (no translation).
    pub position_keys: *const pw_position_key,
    /// Number of position keys (at most 65536).
    pub position_key_count: usize,
}

fn new_clip(clip: Clip, out: *mut *mut pw_clip) {
    write_out(out, pw_clip::into_raw(clip));
}

/// Makes a clip from `bone_count` tracks. Inputs are copied.
///
/// Errors: `PW_NULL_POINTER` (`tracks` or `out`, or a key array with a
/// non-zero count), `PW_NO_BONES`, `PW_TOO_LARGE` (more than 4096 bones or
/// 65536 keys in a track), `PW_EMPTY_TRACK`, `PW_UNSORTED_KEYS`,
/// `PW_INVALID_ARGUMENT` (a negative time), `PW_NON_FINITE`, `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_new(tracks: *const pw_track, bone_count: usize, out: *mut *mut pw_clip) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        if bone_count == 0 {
            return Err(Error::NoBones.into());
        }
        if bone_count > MAX_BONES {
            return Err(Error::TooLarge { what: format!("{bone_count} bones (at most {MAX_BONES})") }.into());
        }
        let tracks = slice(tracks, bone_count, "tracks")?;
        let mut built = try_vec(bone_count, "tracks")?;
        for (bone, t) in tracks.iter().enumerate() {
            for n in [t.rotation_key_count, t.position_key_count] {
                if n > MAX_KEYS_PER_TRACK {
                    return Err(Error::TooLarge {
                        what: format!("bone {bone} has {n} keys (at most {MAX_KEYS_PER_TRACK})"),
                    }
                    .into());
                }
            }
            let rk = slice(t.rotation_keys, t.rotation_key_count, "rotation_keys")?;
            let pk = slice(t.position_keys, t.position_key_count, "position_keys")?;
            // copied fallibly: the counts come from the caller
            let mut rotations = try_vec(rk.len(), "rotation keys")?;
            rotations.extend(rk.iter().map(|k| RotationKey { time: k.time, rotation: k.rotation.into() }));
            let mut positions = try_vec(pk.len(), "position keys")?;
            positions.extend(pk.iter().map(|k| PositionKey { time: k.time, position: k.position.into() }));
            built.push(Track { rotations, positions });
        }
        new_clip(Clip::new(built)?, out);
        Ok(())
    })
}

/// Makes a pose: one rotation per bone, no translation, duration 0.
///
/// Errors: `PW_NULL_POINTER`, `PW_NO_BONES`, `PW_TOO_LARGE`, `PW_NON_FINITE`, `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_new_pose(rotations: *const pw_quat, bone_count: usize, out: *mut *mut pw_clip) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        if bone_count > MAX_BONES {
            return Err(Error::TooLarge { what: format!("{bone_count} bones (at most {MAX_BONES})") }.into());
        }
        let r = slice(rotations, bone_count, "rotations")?;
        let q: Vec<Quat> = r.iter().map(|&q| q.into()).collect();
        new_clip(Clip::pose(&q)?, out);
        Ok(())
    })
}

/// A built-in clip of the stick-man by name: `"walk"`, `"run"`, or a pose:
/// `"stoop"`, `"crouch"`, `"arms_raised"`, `"sad"`, `"enthusiastic"`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (not UTF-8), `PW_UNKNOWN_NAME`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_builtin(name: *const c_char, out: *mut *mut pw_clip) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let name = c_str(name, "name")?;
        new_clip(builtin::clip(name)?, out);
        Ok(())
    })
}

/// Frees a clip; NULL is a no-op. Warpings made from it keep their own copy.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_free(clip: *mut pw_clip) {
    free_handle(clip);
}

/// Number of bones. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_bone_count(clip: *const pw_clip, out: *mut usize) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        write_out(out_ptr(out, "out")?, c.bone_count());
        Ok(())
    })
}

/// Time of the last key, in seconds (0 for a pose). Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_duration(clip: *const pw_clip, out: *mut f32) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        write_out(out_ptr(out, "out")?, c.duration());
        Ok(())
    })
}

/// Rotation of `bone` at `time`, looping past the end (`CWarping::setTime`).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE` (time).
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_rotation(clip: *const pw_clip, bone: usize, time: f32, out: *mut pw_quat) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        let out = out_ptr(out, "out")?;
        write_out(out, c.rotation(bone, time)?.into());
        Ok(())
    })
}

/// Position of `bone` at `time`, looping; (0, 0, 0) for a bone without
/// translation keys (see [`pw_clip_has_positions`]).
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_NON_FINITE` (time).
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_position(clip: *const pw_clip, bone: usize, time: f32, out: *mut pw_vec3) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        let out = out_ptr(out, "out")?;
        write_out(out, c.position(bone, time)?.unwrap_or(glam::Vec3::ZERO).into());
        Ok(())
    })
}

/// Whether `bone` has translation keys. Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_has_positions(clip: *const pw_clip, bone: usize, out: *mut bool) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        let out = out_ptr(out, "out")?;
        if bone >= c.bone_count() {
            return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: c.bone_count() }.into());
        }
        write_out(out, c.has_positions(bone));
        Ok(())
    })
}

/// Every bone's rotation at `time` (looping) into `out[0 .. bone count]`;
/// `count` is the buffer's length in elements.
///
/// Errors: `PW_NULL_POINTER`, `PW_BUFFER_TOO_SMALL`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_rotations(clip: *const pw_clip, time: f32, out: *mut pw_quat, count: usize) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        let n = c.bone_count();
        if count < n {
            return Err(Error::BufferTooSmall { needed: n, provided: count }.into());
        }
        let out = slice_mut(out, n, "out")?;
        let mut tmp = vec![Quat::IDENTITY; n];
        c.rotations(time, &mut tmp)?;
        for (o, q) in out.iter_mut().zip(tmp) {
            *o = q.into();
        }
        Ok(())
    })
}

/// Number of rotation keys of `bone` (frames, for a clip loaded from BVH).
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_key_count(clip: *const pw_clip, bone: usize, out: *mut usize) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        let out = out_ptr(out, "out")?;
        let t =
            c.tracks().get(bone).ok_or(Error::IndexOutOfRange { what: "bone", index: bone, len: c.bone_count() })?;
        write_out(out, t.rotations.len());
        Ok(())
    })
}

/// Time in seconds of rotation key `key` of `bone`. For a clip loaded from
/// BVH, key k is frame k, so key 1's time is the file's `Frame Time`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE` (bone or key).
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_key_time(clip: *const pw_clip, bone: usize, key: usize, out: *mut f32) -> pw_status {
    entry!(|| {
        let c = borrow(clip, "clip")?;
        let out = out_ptr(out, "out")?;
        let t =
            c.tracks().get(bone).ok_or(Error::IndexOutOfRange { what: "bone", index: bone, len: c.bone_count() })?;
        let k =
            t.rotations.get(key).ok_or(Error::IndexOutOfRange { what: "key", index: key, len: t.rotations.len() })?;
        write_out(out, k.time);
        Ok(())
    })
}

/// The motion equaliser on any clip: samples `clip` over `window` (NULL:
/// the default window), filters it into bands, scales band k by `gains[k]`
/// (`count` must be the band count), and bakes the sum into a new clip timed
/// from 0. `mode` is a `pw_mode`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_WINDOW_TOO_SHORT`,
/// `PW_GAIN_COUNT_MISMATCH`, `PW_NON_FINITE`, and the window's: `PW_INVALID_SAMPLE_RATE`,
/// `PW_INVALID_WINDOW`, `PW_TOO_LARGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_equalise(
    clip: *const pw_clip,
    window: *const pw_sample_window,
    gains: *const f32,
    count: usize,
    mode: u32,
    out: *mut *mut pw_clip,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let c = borrow(clip, "clip")?;
        let w = window_or_default(window)?;
        let g = slice(gains, count, "gains")?;
        let eq = equalise_in(c, w, g, super::mode(mode)?)?;
        new_clip(eq, out);
        Ok(())
    })
}

/// A pose made from `clip` at `time` (clamped to its keys): every bone's
/// rotation, and translation where animated. Take a crouch from a frame of another clip.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_pose_at(clip: *const pw_clip, time: f32, out: *mut *mut pw_clip) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let c = borrow(clip, "clip")?.pose_at(time)?;
        write_out(out, pw_clip::into_raw(c));
        Ok(())
    })
}

/// The part of `clip` from `start` to `end` seconds as a new clip starting at 0
/// (`end` past the duration is clamped).
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_INVALID_WINDOW`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_range(clip: *const pw_clip, start: f32, end: f32, out: *mut *mut pw_clip) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let c = borrow(clip, "clip")?.range(start, end)?;
        write_out(out, pw_clip::into_raw(c));
        Ok(())
    })
}

/// `clip`, made on skeleton `from`, with its tracks reordered onto skeleton
/// `to` by bone name, so a pose from one file can warp a walk from another.
///
/// Errors: `PW_NULL_POINTER`, `PW_BONE_COUNT_MISMATCH` (`clip` is not on `from`),
/// `PW_UNMATCHED_BONES` (the message lists the bones of `to` with no match).
#[unsafe(no_mangle)]
pub extern "C" fn pw_clip_remap(
    clip: *const pw_clip,
    from: *const super::skeleton::pw_skeleton,
    to: *const super::skeleton::pw_skeleton,
    out: *mut *mut pw_clip,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let c = borrow(clip, "clip")?;
        let (f, t) = (borrow(from, "skeleton")?, borrow(to, "skeleton")?);
        if c.bone_count() != f.bone_count() {
            return Err(Error::BoneCountMismatch { expected: f.bone_count(), found: c.bone_count() }.into());
        }
        let mapped = BoneMap::by_name(f, t)?.apply(c)?;
        write_out(out, pw_clip::into_raw(mapped));
        Ok(())
    })
}
