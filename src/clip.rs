//! Keyframed clips: the original's `IAnimation` (thesis 6.2).
//!
//! A clip holds, per bone, rotation keys and optional position keys. It is
//! immutable once built; every constructor validates its input.

use glam::{Quat, Vec3};

use crate::error::{Error, Result, finite};
use crate::math::{loop_time, normalized, quat_lerp};

pub use crate::limits::{MAX_BONES, MAX_KEYS_PER_TRACK};

/// A rotation at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationKey {
    /// Seconds from the start of the clip.
    pub time: f32,
    /// The bone's local rotation. Any non-zero length: construction normalises it.
    pub rotation: Quat,
}

/// A position at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionKey {
    /// Seconds from the start of the clip.
    pub time: f32,
    /// The bone's local translation.
    pub position: Vec3,
}

/// One bone's keys.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Track {
    /// At least one key, times strictly increasing.
    pub rotations: Vec<RotationKey>,
    /// Any number of keys, times strictly increasing. Empty means the bone
    /// has no animated translation (it keeps its skeleton's rest offset).
    pub positions: Vec<PositionKey>,
}

impl Track {
    /// A track holding one rotation and no translation: one bone of a pose.
    pub fn constant(rotation: Quat) -> Self {
        Track { rotations: vec![RotationKey { time: 0.0, rotation }], positions: Vec::new() }
    }
}

/// A validated keyframe animation (the original's `IAnimation`).
#[derive(Debug, Clone, PartialEq)]
pub struct Clip {
    tracks: Vec<Track>,
    duration: f32,
    /// The rotation key times, when every track has the same ones (the usual
    /// case for exported clips): all-bones reads then search once, not per bone.
    shared_times: Option<Vec<f32>>,
}

/// Where a time falls among a track's keys: the two keys and the blend factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bracket {
    lo: usize,
    hi: usize,
    f: f32,
}

/// Index of the last key at or before `t`, and the blend factor to the next one.
/// `times` is non-empty and strictly increasing; `t` before the first key or
/// after the last clamps.
#[inline]
fn bracket<K>(keys: &[K], time_of: impl Fn(&K) -> f32, t: f32) -> Bracket {
    let last = keys.len() - 1;
    // a NaN time takes the first key too: no comparison below would place it
    if t.is_nan() || t <= time_of(&keys[0]) {
        return Bracket { lo: 0, hi: 0, f: 0.0 };
    }
    if t >= time_of(&keys[last]) {
        return Bracket { lo: last, hi: last, f: 0.0 };
    }
    // First key strictly after t; it exists and is not key 0.
    let hi = keys.partition_point(|k| time_of(k) <= t);
    let lo = hi - 1;
    let (t0, t1) = (time_of(&keys[lo]), time_of(&keys[hi]));
    Bracket { lo, hi, f: (t - t0) / (t1 - t0) }
}

impl Clip {
    /// Builds a clip, validating every track.
    ///
    /// Rejects: no bones, more than [`MAX_BONES`] bones or [`MAX_KEYS_PER_TRACK`]
    /// keys, a track with no rotation keys, key times that are negative or
    /// not strictly increasing, non-finite values, zero quaternions. Other
    /// quaternions are normalised.
    pub fn new(mut tracks: Vec<Track>) -> Result<Self> {
        if tracks.is_empty() {
            return Err(Error::NoBones);
        }
        if tracks.len() > MAX_BONES {
            return Err(Error::TooLarge { what: format!("{} bones (at most {MAX_BONES})", tracks.len()) });
        }
        let mut duration = 0.0f32;
        for (bone, track) in tracks.iter_mut().enumerate() {
            if track.rotations.is_empty() {
                return Err(Error::EmptyTrack { bone });
            }
            for (n, kind) in [(track.rotations.len(), "rotation"), (track.positions.len(), "position")] {
                if n > MAX_KEYS_PER_TRACK {
                    return Err(Error::TooLarge {
                        what: format!("bone {bone} has {n} {kind} keys (at most {MAX_KEYS_PER_TRACK})"),
                    });
                }
            }
            check_times(bone, "rotation", track.rotations.iter().map(|k| k.time))?;
            check_times(bone, "position", track.positions.iter().map(|k| k.time))?;
            for (key, k) in track.rotations.iter_mut().enumerate() {
                let q = k.rotation;
                if !q.is_finite() {
                    return Err(Error::NonFinite { what: format!("bone {bone} rotation key {key}") });
                }
                k.rotation = normalized(q).ok_or(Error::ZeroQuaternion { bone, key })?;
            }
            for (key, k) in track.positions.iter().enumerate() {
                if !k.position.is_finite() {
                    return Err(Error::NonFinite { what: format!("bone {bone} position key {key}") });
                }
            }
            duration = duration.max(track.rotations.last().map_or(0.0, |k| k.time));
            duration = duration.max(track.positions.last().map_or(0.0, |k| k.time));
        }
        let first: Vec<f32> = tracks[0].rotations.iter().map(|k| k.time).collect();
        let shared = tracks
            .iter()
            .all(|t| t.rotations.len() == first.len() && t.rotations.iter().zip(&first).all(|(k, &f)| k.time == f));
        let shared_times = shared.then_some(first);
        Ok(Clip { tracks, duration, shared_times })
    }

    /// A pose: one rotation per bone, no translation keys, duration 0.
    pub fn pose(rotations: &[Quat]) -> Result<Self> {
        Clip::new(rotations.iter().map(|&q| Track::constant(q)).collect())
    }

    /// A pose taken from this clip at `time` (clamped to its keys, not looped):
    /// each bone's rotation, and its translation where it has translation keys.
    /// Use it to take a crouch or a jump from one frame of another clip.
    pub fn pose_at(&self, time: f32) -> Result<Clip> {
        let time = finite(time, || "time".into())?;
        let tracks = self
            .tracks
            .iter()
            .map(|t| Track {
                rotations: vec![RotationKey { time: 0.0, rotation: self.rotation_unchecked(t, time) }],
                positions: self
                    .position_unchecked(t, time)
                    .map(|position| vec![PositionKey { time: 0.0, position }])
                    .unwrap_or_default(),
            })
            .collect();
        Clip::new(tracks)
    }

    /// The part of this clip from `start` to `end` seconds, re-timed to start
    /// at 0. Keys inside the range are kept; keys at the two ends are
    /// interpolated. `end` past the duration is clamped to it.
    pub fn range(&self, start: f32, end: f32) -> Result<Clip> {
        finite(start, || "range start".into())?;
        finite(end, || "range end".into())?;
        let end = end.min(self.duration);
        if start < 0.0 || end <= start {
            return Err(Error::InvalidWindow { start, end });
        }
        let tracks = self
            .tracks
            .iter()
            .map(|t| {
                let mut rotations = vec![RotationKey { time: 0.0, rotation: self.rotation_unchecked(t, start) }];
                rotations.extend(
                    t.rotations
                        .iter()
                        .filter(|k| k.time > start && k.time < end)
                        .map(|k| RotationKey { time: k.time - start, ..*k }),
                );
                rotations.push(RotationKey { time: end - start, rotation: self.rotation_unchecked(t, end) });
                let positions = if t.positions.is_empty() {
                    Vec::new()
                } else {
                    let at = |x| self.position_unchecked(t, x).unwrap_or_default();
                    let mut p = vec![PositionKey { time: 0.0, position: at(start) }];
                    p.extend(
                        t.positions
                            .iter()
                            .filter(|k| k.time > start && k.time < end)
                            .map(|k| PositionKey { time: k.time - start, ..*k }),
                    );
                    p.push(PositionKey { time: end - start, position: at(end) });
                    p
                };
                Track { rotations, positions }
            })
            .collect();
        Clip::new(tracks)
    }

    /// Number of bones (tracks).
    pub fn bone_count(&self) -> usize {
        self.tracks.len()
    }

    /// Time of the last key of any track, in seconds; 0 for a pose.
    pub fn duration(&self) -> f32 {
        self.duration
    }

    /// The validated tracks.
    pub fn tracks(&self) -> &[Track] {
        &self.tracks
    }

    /// Whether `bone` has translation keys.
    pub fn has_positions(&self, bone: usize) -> bool {
        self.tracks.get(bone).is_some_and(|t| !t.positions.is_empty())
    }

    fn track(&self, bone: usize) -> Result<&Track> {
        self.tracks.get(bone).ok_or(Error::IndexOutOfRange { what: "bone", index: bone, len: self.tracks.len() })
    }

    /// Rotation of `bone` at `time`, clamped to the keys (no looping).
    ///
    /// Binary search for the bracketing keys, then [`quat_lerp`].
    pub fn rotation_clamped(&self, bone: usize, time: f32) -> Result<Quat> {
        let time = finite(time, || "time".into())?;
        Ok(self.rotation_unchecked(self.track(bone)?, time))
    }

    /// Position of `bone` at `time`, clamped to the keys, linearly interpolated;
    /// `None` when the bone has no translation keys.
    pub fn position_clamped(&self, bone: usize, time: f32) -> Result<Option<Vec3>> {
        let time = finite(time, || "time".into())?;
        Ok(self.position_unchecked(self.track(bone)?, time))
    }

    /// Rotation of `bone` at `time` with looping time (`CWarping::setTime`):
    /// times past the duration wrap round.
    pub fn rotation(&self, bone: usize, time: f32) -> Result<Quat> {
        let time = finite(time, || "time".into())?;
        Ok(self.rotation_unchecked(self.track(bone)?, self.loop_time(time)))
    }

    /// Position of `bone` at `time` with looping time; `None` when the bone
    /// has no translation keys.
    pub fn position(&self, bone: usize, time: f32) -> Result<Option<Vec3>> {
        let time = finite(time, || "time".into())?;
        Ok(self.position_unchecked(self.track(bone)?, self.loop_time(time)))
    }

    /// Every bone's rotation at `time` (looping) into `out`, which must hold
    /// at least [`Clip::bone_count`] elements.
    pub fn rotations(&self, time: f32, out: &mut [Quat]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        check_buffer(self.tracks.len(), out.len())?;
        let t = self.loop_time(time);
        match self.shared_bracket(t) {
            Some(br) => {
                for (bone, q) in out.iter_mut().take(self.tracks.len()).enumerate() {
                    *q = self.rotation_bracketed(bone, br);
                }
            }
            None => {
                for (q, track) in out.iter_mut().zip(&self.tracks) {
                    *q = self.rotation_unchecked(track, t);
                }
            }
        }
        Ok(())
    }

    /// Where `t` (already looped) falls among the keys, when all tracks share
    /// their key times; `None` otherwise.
    #[inline]
    pub(crate) fn shared_bracket(&self, t: f32) -> Option<Bracket> {
        self.shared_times.as_deref().map(|ts| bracket(ts, |&x| x, t))
    }

    /// The key times every track shares, when they all share them (as BVH
    /// and most exported clips do).
    pub fn shared_times(&self) -> Option<&[f32]> {
        self.shared_times.as_deref()
    }

    /// Rotation of `bone` at a bracket from [`Clip::shared_bracket`].
    #[inline]
    pub(crate) fn rotation_bracketed(&self, bone: usize, br: Bracket) -> Quat {
        let keys = &self.tracks[bone].rotations;
        if br.lo == br.hi { keys[br.lo].rotation } else { quat_lerp(keys[br.lo].rotation, keys[br.hi].rotation, br.f) }
    }

    /// `time` looped into the clip's range.
    #[inline]
    pub fn loop_time(&self, time: f32) -> f32 {
        loop_time(time, self.duration)
    }

    #[inline]
    pub(crate) fn rotation_at(&self, bone: usize, time: f32) -> Quat {
        self.rotation_unchecked(&self.tracks[bone], time)
    }

    #[inline]
    pub(crate) fn position_at(&self, bone: usize, time: f32) -> Option<Vec3> {
        self.position_unchecked(&self.tracks[bone], time)
    }

    #[inline]
    fn rotation_unchecked(&self, track: &Track, t: f32) -> Quat {
        let Bracket { lo, hi, f } = bracket(&track.rotations, |k| k.time, t);
        if lo == hi {
            track.rotations[lo].rotation
        } else {
            quat_lerp(track.rotations[lo].rotation, track.rotations[hi].rotation, f)
        }
    }

    #[inline]
    fn position_unchecked(&self, track: &Track, t: f32) -> Option<Vec3> {
        if track.positions.is_empty() {
            return None;
        }
        let Bracket { lo, hi, f } = bracket(&track.positions, |k| k.time, t);
        Some(track.positions[lo].position.lerp(track.positions[hi].position, f))
    }
}

pub(crate) fn check_buffer(needed: usize, provided: usize) -> Result<()> {
    if provided < needed { Err(Error::BufferTooSmall { needed, provided }) } else { Ok(()) }
}

fn check_times(bone: usize, kind: &str, times: impl Iterator<Item = f32>) -> Result<()> {
    let mut prev = f32::NEG_INFINITY;
    for (key, t) in times.enumerate() {
        if !t.is_finite() {
            return Err(Error::NonFinite { what: format!("bone {bone} {kind} key {key} time") });
        }
        if t < 0.0 {
            return Err(Error::NegativeKeyTime { bone, key, time: t });
        }
        if key > 0 && t <= prev {
            return Err(Error::UnsortedKeys { bone, key });
        }
        prev = t;
    }
    Ok(())
}
