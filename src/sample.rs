//! Sampling a clip at a fixed rate over a window: the `CMorphData` bank (thesis 6.2).

use glam::{Quat, Vec3};

use crate::clip::Clip;
use crate::error::{Error, Result, finite, try_vec};
use crate::math::quat_lerp;
use crate::mode::Mode;

pub use crate::limits::{MAX_BANK_SAMPLES, MAX_SAMPLE_RATE, MAX_SAMPLES};

/// Where and how often to sample. The original's defaults: 15 Hz over 2.0 s .. 6.0 s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleWindow {
    /// First sample time, in seconds (at or after 0).
    pub start: f32,
    /// Last sample time, in seconds (after `start`).
    pub end: f32,
    /// Samples per second, in (0, [`MAX_SAMPLE_RATE`]].
    pub rate: f32,
}

impl Default for SampleWindow {
    fn default() -> Self {
        SampleWindow { start: 2.0, end: 6.0, rate: 15.0 }
    }
}

impl SampleWindow {
    /// Checks the window and returns its sample count,
    /// `floor((end - start) * rate) + 1` as in `CMorphData::initA` (61 by default).
    pub fn validate(&self) -> Result<usize> {
        finite(self.start, || "window start".into())?;
        finite(self.end, || "window end".into())?;
        finite(self.rate, || "sample rate".into())?;
        // a subnormal rate has an infinite step (1 / rate): refused with the rest
        if !(self.rate >= f32::MIN_POSITIVE && self.rate <= MAX_SAMPLE_RATE) {
            return Err(Error::InvalidSampleRate { rate: self.rate });
        }
        if self.start < 0.0 || self.end <= self.start {
            return Err(Error::InvalidWindow { start: self.start, end: self.end });
        }
        // f64 with a little slack, so 4 s at 15 Hz is 60 intervals and not 59.999.
        let intervals = ((self.end as f64 - self.start as f64) * self.rate as f64 + 1e-4).floor();
        if intervals >= MAX_SAMPLES as f64 {
            return Err(Error::TooLarge { what: format!("{intervals} samples per bone (at most {MAX_SAMPLES})") });
        }
        Ok(intervals as usize + 1)
    }

    /// Time of sample `i`.
    #[inline]
    pub fn time_of(&self, i: usize) -> f32 {
        self.start + i as f32 / self.rate
    }
}

/// A clip sampled uniformly: rotations and positions per bone and sample.
///
/// Storage is contiguous, indexed `bone * samples + sample`. Neighbouring
/// rotations of a bone lie in the same hemisphere (`dot >= 0`).
#[derive(Debug, Clone, PartialEq)]
pub struct SampleBank {
    window: SampleWindow,
    bones: usize,
    samples: usize,
    rotations: Vec<Quat>,
    positions: Vec<Vec3>,
    has_positions: Vec<bool>,
}

/// Checks that `bones x samples` fits the documented limit.
pub(crate) fn check_bank_size(bones: usize, samples: usize) -> Result<()> {
    match bones.checked_mul(samples) {
        Some(n) if n <= MAX_BANK_SAMPLES => Ok(()),
        _ => Err(Error::TooLarge {
            what: format!("{bones} bones x {samples} samples (at most {MAX_BANK_SAMPLES} in all)"),
        }),
    }
}

impl SampleBank {
    /// Samples `clip` over `window`, reading it with looping time so a short
    /// cycle fills a long window (`SampleAnimation`, thesis 6.2).
    pub fn sample(clip: &Clip, window: SampleWindow) -> Result<Self> {
        Self::sample_in(clip, window, Mode::Clean)
    }

    /// As [`SampleBank::sample`]; in legacy mode the times are the original's
    /// (`start + j * (1 / rate)` in f32, looped by `CWarping::setTime`'s
    /// truncating arithmetic, which can land a whole-cycle time at the clip's end).
    pub fn sample_in(clip: &Clip, window: SampleWindow, mode: Mode) -> Result<Self> {
        let samples = window.validate()?;
        let bones = clip.bone_count();
        check_bank_size(bones, samples)?;
        let mut rotations: Vec<Quat> = try_vec(bones * samples, "sampled rotations")?;
        let mut positions: Vec<Vec3> = try_vec(bones * samples, "sampled positions")?;
        let mut has_positions = Vec::with_capacity(bones);
        let times: Vec<f32> = match mode {
            Mode::Clean => (0..samples).map(|i| clip.loop_time(window.time_of(i))).collect(),
            Mode::Legacy => {
                let step = 1.0 / window.rate;
                let len = clip.duration();
                (0..samples)
                    .map(|j| {
                        let t = window.start + j as f32 * step;
                        if t > len { t - (((t / len) as i16) as f32) * len } else { t }
                    })
                    .collect()
            }
        };
        // where every track has the same key times, the keys around each
        // sample time are found once for all bones
        let shared: Option<Vec<_>> = times.iter().map(|&t| clip.shared_bracket(t)).collect();
        for bone in 0..bones {
            let mut prev = Quat::IDENTITY;
            for (i, &t) in times.iter().enumerate() {
                let mut q = match &shared {
                    Some(br) => clip.rotation_bracketed(bone, br[i]),
                    None => clip.rotation_at(bone, t),
                };
                if i > 0 && q.dot(prev) < 0.0 {
                    q = -q;
                }
                rotations.push(q);
                prev = q;
            }
            has_positions.push(clip.has_positions(bone));
            if clip.has_positions(bone) {
                positions.extend(times.iter().map(|&t| clip.position_at(bone, t).unwrap_or(Vec3::ZERO)));
            } else {
                positions.resize(positions.len() + samples, Vec3::ZERO);
            }
        }
        Ok(SampleBank { window, bones, samples, rotations, positions, has_positions })
    }

    /// Builds a bank from rotations already on the window's grid
    /// (`bone * samples + sample`), keeping `positions` as given.
    pub(crate) fn from_parts(
        window: SampleWindow,
        bones: usize,
        rotations: Vec<Quat>,
        positions: Vec<Vec3>,
        has_positions: Vec<bool>,
    ) -> Self {
        let samples = rotations.len() / bones;
        SampleBank { window, bones, samples, rotations, positions, has_positions }
    }

    /// The window and rate.
    pub fn window(&self) -> SampleWindow {
        self.window
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.bones
    }

    /// Samples per bone.
    pub fn sample_count(&self) -> usize {
        self.samples
    }

    /// Time of sample `i` (not bounds-checked: any `i` gives its grid time).
    pub fn time_of(&self, i: usize) -> f32 {
        self.window.time_of(i)
    }

    /// All rotations, `bone * samples + sample`.
    pub fn rotations(&self) -> &[Quat] {
        &self.rotations
    }

    /// All positions, `bone * samples + sample` (zero for bones without translation keys).
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// Whether the clip had translation keys for `bone`.
    pub fn has_positions(&self, bone: usize) -> bool {
        self.has_positions.get(bone).copied().unwrap_or(false)
    }

    /// The rotations of one bone.
    pub fn bone_rotations(&self, bone: usize) -> &[Quat] {
        &self.rotations[bone * self.samples..(bone + 1) * self.samples]
    }

    /// Sample index and blend factor for `time`, clamped to the window.
    /// The grid is uniform, so this is O(1): no search.
    #[inline]
    pub fn locate(&self, time: f32) -> (usize, usize, f32) {
        let x = (time - self.window.start) * self.window.rate;
        let last = self.samples - 1;
        if x.is_nan() || x <= 0.0 {
            return (0, 0, 0.0);
        }
        if x >= last as f32 {
            return (last, last, 0.0);
        }
        let i = x as usize;
        (i, i + 1, x - i as f32)
    }

    /// Rotation of `bone` at a place found by [`SampleBank::locate`]: LERP
    /// between the bracketing samples (`CWarping::getRotation`). `bone` must be valid.
    #[inline]
    pub(crate) fn rotation_located(&self, bone: usize, (lo, hi, f): (usize, usize, f32)) -> Quat {
        let base = bone * self.samples;
        if lo == hi {
            self.rotations[base + lo]
        } else {
            quat_lerp(self.rotations[base + lo], self.rotations[base + hi], f)
        }
    }

    /// Position of `bone` at `time`, linear between samples (`CWarping::getPosition`).
    #[inline]
    pub(crate) fn position_at(&self, bone: usize, time: f32) -> Vec3 {
        let (lo, hi, f) = self.locate(time);
        let base = bone * self.samples;
        self.positions[base + lo].lerp(self.positions[base + hi], f)
    }
}
