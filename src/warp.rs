//! The realtime pose warp (thesis 7.4, `WarpAnimPose`) and the blend schedule
//! that brings it in and out (`getBlendedWarp`, `getBlendedWarpRotation`).

use glam::{Quat, Vec3};

use crate::clip::{Clip, check_buffer, quat_lerp};
use crate::error::{Error, Result, finite};
use crate::euler::{Euler, to_euler};
use crate::filter::FilterBank;
use crate::mode::Mode;
use crate::morph::MorphData;
use crate::sample::SampleWindow;

/// When the warp comes in and goes out, in seconds (`getBlendedWarp`'s four times).
///
/// Before `walk1`: the walk. `walk1..blend1`: LERP from walk to warp.
/// `blend1..warp`: the warp. `warp..blend2`: LERP back. From `blend2`: the walk.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    /// Start of the ramp in.
    pub walk1: f32,
    /// End of the ramp in: the warp is at full weight.
    pub blend1: f32,
    /// Start of the ramp out.
    pub warp: f32,
    /// End of the ramp out: back to the walk.
    pub blend2: f32,
}

impl Default for Schedule {
    /// The original's `getBlendedWarp(2.0, 3.5, 4.5, 6.0)`.
    fn default() -> Self {
        Schedule { walk1: 2.0, blend1: 3.5, warp: 4.5, blend2: 6.0 }
    }
}

impl Schedule {
    /// Checks the times are finite, in order (`walk1 <= blend1 <= warp <= blend2`)
    /// and inside `window`, where the warp is defined.
    pub fn validate(&self, window: &SampleWindow) -> Result<()> {
        let t = [self.walk1, self.blend1, self.warp, self.blend2];
        let names = ["walk1", "blend1", "warp", "blend2"];
        for (v, n) in t.iter().zip(names) {
            finite(*v, || format!("schedule time {n}"))?;
        }
        for i in 1..4 {
            if t[i] < t[i - 1] {
                return Err(Error::InvalidSchedule {
                    reason: format!("{} ({}) is before {} ({})", names[i], t[i], names[i - 1], t[i - 1]),
                });
            }
        }
        if self.walk1 < window.start || self.blend2 > window.end {
            return Err(Error::InvalidSchedule {
                reason: format!(
                    "[{}, {}] s is not inside the sampled window [{}, {}] s",
                    self.walk1, self.blend2, window.start, window.end
                ),
            });
        }
        Ok(())
    }

    /// Weight of the warp at `time`: 0 is the walk, 1 the warp.
    #[inline]
    pub fn weight(&self, time: f32) -> f32 {
        if time < self.walk1 || time >= self.blend2 {
            0.0
        } else if time < self.blend1 {
            (time - self.walk1) / (self.blend1 - self.walk1)
        } else if time < self.warp {
            1.0
        } else {
            1.0 - (time - self.warp) / (self.blend2 - self.warp)
        }
    }
}

/// Everything that shapes a warp.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WarpConfig {
    /// Where the walk is sampled and the warp defined (default 2.0 .. 6.0 s at 15 Hz).
    pub window: SampleWindow,
    /// When the warp blends in and out (default 2.0, 3.5, 4.5, 6.0 s).
    pub schedule: Schedule,
    /// Clean or legacy arithmetic where the original differs (default clean).
    pub mode: Mode,
    /// Smooth the warped signal before it is converted back
    /// (`calculateResultLowPass`, "use this function if the output is noisy"):
    /// 0 is off, k > 0 takes low pass k (each level halves the cut-off).
    /// Must be below the window's band count (5 for 61 samples).
    pub smoothing: u32,
    /// How the walk is brought to the pose: 7.4's shift (default) or 7.3's
    /// time warp against the pose, then the shift.
    pub method: Method,
    /// The time warp's work terms, for [`Method::TimeWarpThenShift`].
    pub timewarp: crate::timewarp::WorkParams,
}

/// How a warp brings the walk to the pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
#[repr(u32)]
pub enum Method {
    /// Thesis 7.4: shift the walk's signals to oscillate about the pose. The
    /// realtime method, and the default.
    #[default]
    Shift = 0,
    /// Thesis 7.3: time warp the walk against the (sampled) pose, then shift
    /// (`getMorphedRotation`). A pose is flat, so the warp mostly holds or
    /// skips walk samples; the thesis found slight foot skate. In legacy mode
    /// it is what `init` does with its time-warp lines put back: the
    /// original's `CSederberg(walk, pose)` ([`crate::timewarp::warp_signals_with`]),
    /// whose result is already shifted about the pose, replaces the shift.
    TimeWarpThenShift = 1,
}

impl WarpConfig {
    /// Checks the window and the schedule; returns the sample count.
    pub fn validate(&self) -> Result<usize> {
        let n = self.window.validate()?;
        self.schedule.validate(&self.window)?;
        if self.method == Method::TimeWarpThenShift {
            self.timewarp.validate()?;
            if n < 3 {
                return Err(Error::TooShort { samples: n, needed: 3 });
            }
        }
        if self.smoothing > 0 {
            if n < crate::filter::MIN_FILTER_SAMPLES {
                return Err(Error::TooShort { samples: n, needed: crate::filter::MIN_FILTER_SAMPLES });
            }
            let bands = crate::filter::band_count(n);
            if self.smoothing as usize >= bands {
                return Err(Error::IndexOutOfRange {
                    what: "smoothing level",
                    index: self.smoothing as usize,
                    len: bands,
                });
            }
        }
        Ok(n)
    }
}

/// Which motion a query reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum Source {
    /// The walk as sampled over the window (the original's `getRotation`, `getPosition`).
    Sampled = 0,
    /// The warped walk, over the window (the original's `get1PassRotation`).
    Warped = 1,
    /// Walk, ramp, warp, ramp, walk by the schedule (`getBlendedWarpRotation`).
    /// Outside the schedule this is the live walk clip, looping.
    Blended = 2,
    /// The sampled walk filtered into bands, scaled by the band gains and summed
    /// (`getPassBandRotation`); the walk itself while every gain is 1.
    PassBand = 3,
}

/// The bone-independent part of a query at one time.
struct At {
    time: f32,
    grid: (usize, usize, f32),
    walk_time: f32,
    walk_keys: Option<crate::clip::Bracket>,
    weight: f32,
}

/// A finished pose warp: immutable, so it can be read from many threads at once.
#[derive(Debug, Clone, PartialEq)]
pub struct Warp {
    config: WarpConfig,
    walk: Clip,
    source: MorphData,
    pose: Vec<Euler>,
    result: MorphData,
    legacy_blend: Option<crate::legacy::BlendTable>,
}

impl Warp {
    /// Builds the warp of `walk` about `pose` (`CWarping::init` without the time warp,
    /// as 7.4 prescribes): sample the walk, convert to Euler signals, shift each
    /// bone's channels so their mean over the window is the pose's value, and
    /// convert back to quaternions.
    ///
    /// The pose is read at time 0. Its Euler triple is taken nearest the walk's
    /// mean ([`Euler::nearest_to`]), so a pose rotated past +-pi or through
    /// gimbal lock shifts the walk by the small difference it really is.
    pub fn new(walk: &Clip, pose: &Clip, config: WarpConfig) -> Result<Self> {
        if walk.bone_count() != pose.bone_count() {
            return Err(Error::BoneCountMismatch { expected: walk.bone_count(), found: pose.bone_count() });
        }
        config.validate()?;
        let source = MorphData::from_clip_with(walk, config.window, config.mode)?;
        // The pose sampled like the walk: the legacy shift and the time warp read it.
        let sampled_pose = match (config.mode, config.method) {
            (Mode::Clean, Method::Shift) => None,
            _ => Some(MorphData::from_clip_with(pose, config.window, config.mode)?),
        };
        let time_warped = match (config.method, &sampled_pose) {
            (Method::TimeWarpThenShift, Some(p)) => Some(match config.mode {
                Mode::Clean => crate::timewarp::warp_signals(p.signals(), source.signals(), &config.timewarp)?,
                // CSederberg(walk, pose): the walk down the side, the result on its samples
                Mode::Legacy => {
                    crate::timewarp::warp_signals_with(source.signals(), p.signals(), &config.timewarp, Mode::Legacy)?
                }
            }),
            _ => None,
        };
        let signals = time_warped.as_ref().map_or(source.signals(), |w| &w.warped);
        let (pose, means): (Vec<Euler>, Vec<Euler>) = match (config.mode, &sampled_pose) {
            // WarpAnimPose: the pose is sampled and converted like the walk; its
            // first sample is the target; means are summed in f32.
            (Mode::Legacy, Some(p)) => {
                (0..walk.bone_count()).map(|b| (p.signals().euler(b, 0), crate::legacy::mean(signals, b))).unzip()
            }
            _ => (0..walk.bone_count())
                .map(|b| {
                    let mean = signals.mean(b);
                    (to_euler(pose.rotation_at(b, 0.0)).nearest_to(mean), mean)
                })
                .unzip(),
        };
        let mut shifted = if config.mode == Mode::Legacy && config.method == Method::TimeWarpThenShift {
            // init's CSederberg overwrites WarpAnimPose's result with its own,
            // which has the shift about the pose built in
            signals.clone()
        } else {
            signals.map(|b, c, v| v + (pose[b].get(c) - means[b].get(c)))
        };
        if config.smoothing > 0 {
            shifted = FilterBank::new(&shifted, config.mode.edges())?.low_pass_signals(config.smoothing as usize)?;
        }
        let result = MorphData::from_signals(shifted, source.bank(), config.mode);
        let legacy_blend = (config.mode == Mode::Legacy)
            .then(|| crate::legacy::BlendTable::new(walk, source.bank(), result.bank(), &config.schedule));
        Ok(Warp { config, walk: walk.clone(), source, pose, result, legacy_blend })
    }

    /// The configuration it was built with.
    pub fn config(&self) -> &WarpConfig {
        &self.config
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.walk.bone_count()
    }

    /// The walk it was built from.
    pub fn walk(&self) -> &Clip {
        &self.walk
    }

    /// The sampled walk and its signals (`m_Source`).
    pub fn source(&self) -> &MorphData {
        &self.source
    }

    /// The warped signals and their rotations (`m_Result`).
    pub fn result(&self) -> &MorphData {
        &self.result
    }

    /// Sets the band gains of the sampled walk, read by [`Source::PassBand`]
    /// (one finite value per band; see [`MorphData::set_gains`]).
    pub fn set_band_gains(&mut self, gains: &[f32]) -> Result<()> {
        self.source.set_gains(gains)
    }

    /// The legacy blend table (`getBlendedWarp`), in legacy mode.
    pub fn legacy_blend_table(&self) -> Option<&crate::legacy::BlendTable> {
        self.legacy_blend.as_ref()
    }

    /// The pose's Euler triple per bone, as used for the shift.
    pub fn pose_eulers(&self) -> &[Euler] {
        &self.pose
    }

    /// The pass band needs a window that can be filtered (and builds its bank once).
    fn check_source(&self, source: Source) -> Result<()> {
        if source == Source::PassBand {
            self.source.pass_band_bank()?;
        }
        Ok(())
    }

    fn check_bone(&self, bone: usize) -> Result<()> {
        if bone < self.bone_count() {
            Ok(())
        } else {
            Err(Error::IndexOutOfRange { what: "bone", index: bone, len: self.bone_count() })
        }
    }

    /// Everything about `time` that does not depend on the bone: found once per call.
    #[inline]
    fn at(&self, time: f32) -> At {
        let walk_time = self.walk.loop_time(time);
        At {
            time,
            grid: self.result.bank().locate(time),
            walk_time,
            walk_keys: self.walk.shared_bracket(walk_time),
            weight: self.config.schedule.weight(time),
        }
    }

    #[inline]
    fn walk_rotation(&self, bone: usize, at: &At) -> Quat {
        match at.walk_keys {
            Some(br) => self.walk.rotation_bracketed(bone, br),
            None => self.walk.rotation_at(bone, at.walk_time),
        }
    }

    #[inline]
    fn rotation_unchecked(&self, source: Source, bone: usize, at: &At) -> Quat {
        match source {
            Source::Sampled => self.source.bank().rotation_located(bone, at.grid),
            Source::PassBand => match self.source.pass_band_bank() {
                Ok(b) => b.rotation_located(bone, at.grid),
                // Checked by the public entry points before they get here.
                Err(_) => self.source.bank().rotation_located(bone, at.grid),
            },
            Source::Warped => self.result.bank().rotation_located(bone, at.grid),
            Source::Blended if self.legacy_blend.is_some() => {
                self.legacy_blend.as_ref().map_or(Quat::IDENTITY, |t| t.rotation(bone, at.time))
            }
            Source::Blended => {
                if at.weight <= 0.0 {
                    self.walk_rotation(bone, at)
                } else if at.weight >= 1.0 {
                    self.result.bank().rotation_located(bone, at.grid)
                } else {
                    quat_lerp(
                        self.walk_rotation(bone, at),
                        self.result.bank().rotation_located(bone, at.grid),
                        at.weight,
                    )
                }
            }
        }
    }

    #[inline]
    fn position_unchecked(&self, source: Source, bone: usize, time: f32, walk_time: f32) -> Vec3 {
        match source {
            Source::Sampled | Source::Warped | Source::PassBand => self.source.bank().position_at(bone, time),
            Source::Blended => self.walk.position_at(bone, walk_time).unwrap_or(Vec3::ZERO),
        }
    }

    /// Rotation of `bone` at `time` from `source`. Sampled and warped reads
    /// clamp to the window; blended reads follow the schedule.
    pub fn rotation(&self, source: Source, bone: usize, time: f32) -> Result<Quat> {
        let time = finite(time, || "time".into())?;
        self.check_bone(bone)?;
        self.check_source(source)?;
        Ok(self.rotation_unchecked(source, bone, &self.at(time)))
    }

    /// Position of `bone` at `time` from `source`: the walk's, since the pose
    /// warp changes rotations only (thesis 7.3). Zero for bones without translation keys.
    pub fn position(&self, source: Source, bone: usize, time: f32) -> Result<Vec3> {
        let time = finite(time, || "time".into())?;
        self.check_bone(bone)?;
        Ok(self.position_unchecked(source, bone, time, self.walk.loop_time(time)))
    }

    /// Every bone's rotation at `time` into `out` (at least [`Warp::bone_count`] long).
    /// O(1) per bone in the number of samples: the warp is indexed, not searched.
    pub fn rotations(&self, source: Source, time: f32, out: &mut [Quat]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        check_buffer(self.bone_count(), out.len())?;
        self.check_source(source)?;
        let at = self.at(time);
        for (bone, q) in out.iter_mut().take(self.bone_count()).enumerate() {
            *q = self.rotation_unchecked(source, bone, &at);
        }
        Ok(())
    }

    /// Rotations of bones `first .. first + out.len()` at `time`.
    pub fn rotations_range(&self, source: Source, time: f32, first: usize, out: &mut [Quat]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        let end = first.checked_add(out.len()).filter(|&e| e <= self.bone_count());
        if end.is_none() {
            return Err(Error::IndexOutOfRange { what: "bone", index: first + out.len(), len: self.bone_count() });
        }
        let at = self.at(time);
        for (i, q) in out.iter_mut().enumerate() {
            *q = self.rotation_unchecked(source, first + i, &at);
        }
        Ok(())
    }

    /// Every bone's position at `time` into `out` (at least [`Warp::bone_count`] long).
    pub fn positions(&self, source: Source, time: f32, out: &mut [Vec3]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        check_buffer(self.bone_count(), out.len())?;
        let wt = self.walk.loop_time(time);
        for (bone, p) in out.iter_mut().take(self.bone_count()).enumerate() {
            *p = self.position_unchecked(source, bone, time, wt);
        }
        Ok(())
    }
}
