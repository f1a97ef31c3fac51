//! The realtime pose warp (thesis 7.4, `WarpAnimPose`) and the blend schedule
//! that brings it in and out (`getBlendedWarp`, `getBlendedWarpRotation`).

use glam::{Quat, Vec3};

use crate::clip::{Bracket, Clip, check_buffer};
use crate::error::{Error, Result, finite};
use crate::euler::{Euler, Signals, to_euler};
use crate::filter::{self, EdgeRule, FilterBank, MIN_FILTER_SAMPLES, band_count};
use crate::legacy::{self, BlendTable};
use crate::math::quat_lerp;
use crate::mode::Mode;
use crate::mode::Signs;
use crate::morph::MorphData;
use crate::sample::SampleWindow;
pub use crate::schedule::Schedule;
use crate::timewarp::{self, TimeWarp, WorkParams};

/// Everything that shapes a warp.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WarpConfig {
    /// Where the walk is sampled and the warp defined (default 2.0 .. 6.0 s at 15 Hz).
    pub window: SampleWindow,
    /// When the warp blends in and out (default 2.0, 3.5, 4.5, 6.0 s).
    pub schedule: Schedule,
    /// Smooth the warped signal before it is converted back
    /// (`calculateResultLowPass`, "use this function if the output is noisy"):
    /// 0 is off, k > 0 takes low pass k (each level halves the cut-off).
    /// Must be below the window's band count (5 for 61 samples).
    pub smoothing: u32,
    /// How the walk is brought to the pose: 7.4's shift (default) or 7.3's
    /// time warp against the pose, then the shift.
    pub method: Method,
    /// The time warp's work terms, for [`Method::TimeWarpThenShift`].
    pub timewarp: WorkParams,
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
    /// original's `CSederberg(walk, pose)` ([`legacy::sederberg::warped_signals`]),
    /// whose result is already shifted about the pose, replaces the shift.
    TimeWarpThenShift = 1,
}

impl WarpConfig {
    /// Checks the window and the schedule; returns the sample count.
    pub fn validate(&self) -> Result<usize> {
        let n = self.window.validate()?;
        self.schedule.validate(&self.window)?;
        // Every field is checked, whether or not the method reads it: a NaN
        // left in an unused field is a bug in the caller's config all the same.
        self.timewarp.validate()?;
        if self.method == Method::TimeWarpThenShift && n < 3 {
            return Err(Error::TooShort { samples: n, needed: 3 });
        }
        if self.smoothing > 0 {
            if n < MIN_FILTER_SAMPLES {
                return Err(Error::TooShort { samples: n, needed: MIN_FILTER_SAMPLES });
            }
            let bands = band_count(n);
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

/// Step 2 of a warp, for [`Method::TimeWarpThenShift`] (thesis 7.3): the walk
/// time warped against the sampled pose.
fn time_warp(walk: &MorphData, pose: &MorphData, config: &WarpConfig, mode: Mode) -> Result<TimeWarp> {
    match mode {
        Mode::Clean => timewarp::warp_signals(pose.signals(), walk.signals(), &config.timewarp),
        // CSederberg(walk, pose): the walk down the side, the result on its samples
        Mode::Legacy => legacy::sederberg::warped_signals(walk.signals(), pose.signals(), &config.timewarp),
    }
}

/// Step 3 (thesis 7.4, `WarpAnimPose`): each bone's channels moved so their
/// mean over the window is the pose's value. Returns the pose's Euler triple
/// per bone and the shifted signals.
fn shift(
    signals: &Signals,
    pose: &Clip,
    sampled_pose: Option<&MorphData>,
    config: &WarpConfig,
    mode: Mode,
) -> (Vec<Euler>, Signals) {
    let bones = signals.bone_count();
    let (pose, means): (Vec<Euler>, Vec<Euler>) = match (mode, sampled_pose) {
        // The pose is sampled and converted like the walk; its first sample
        // is the target; means are summed in f32.
        (Mode::Legacy, Some(p)) => (0..bones).map(|b| (p.signals().euler(b, 0), legacy::mean(signals, b))).unzip(),
        _ => (0..bones)
            .map(|b| {
                let mean = signals.mean(b);
                (to_euler(pose.rotation_at(b, 0.0)).nearest_to(mean), mean)
            })
            .unzip(),
    };
    if mode == Mode::Legacy && config.method == Method::TimeWarpThenShift {
        // init's CSederberg overwrites WarpAnimPose's result with its own,
        // which has the shift about the pose built in
        return (pose, signals.clone());
    }
    let shifted = signals.map(|b, c, v| v + (pose[b].get(c) - means[b].get(c)));
    (pose, shifted)
}

/// Step 4 (`calculateResultLowPass`): the shifted signals low-passed when
/// `config.smoothing` asks for it.
fn smooth(shifted: Signals, config: &WarpConfig, mode: Mode) -> Result<Signals> {
    if config.smoothing == 0 {
        return Ok(shifted);
    }
    FilterBank::new(&shifted, EdgeRule::of(mode))?.low_pass_signals(config.smoothing as usize)
}

/// The clean shift's warped rotations of `pose` over `source` (the walk
/// sampled and converted over `config.window`, as [`MorphData::from_clip`]
/// makes it), `bone * samples + sample`: the rotations [`Warping::new`]
/// keeps as its result's bank, without the rest of a warp, so several poses
/// share one sampling of the walk.
pub(crate) fn shifted_rotations(source: &MorphData, pose: &Clip, config: &WarpConfig) -> Result<Vec<Quat>> {
    let (_, shifted) = shift(source.signals(), pose, None, config, Mode::Clean);
    let shifted = smooth(shifted, config, Mode::Clean)?;
    // (as MorphData::from_signals converts a clean warp back)
    Ok(shifted.rotations(Signs::Continuous))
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
    walk_keys: Option<Bracket>,
    weight: f32,
}

/// A finished pose warp: immutable, so it can be read from many threads at once.
#[derive(Debug, Clone, PartialEq)]
pub struct Warping {
    config: WarpConfig,
    mode: Mode,
    walk: Clip,
    source: MorphData,
    pose: Vec<Euler>,
    result: MorphData,
    legacy_blend: Option<BlendTable>,
}

impl Warping {
    /// Builds the warp of `walk` about `pose` (`CWarping::init` without the time warp,
    /// as 7.4 prescribes): sample the walk, convert to Euler signals, shift each
    /// bone's channels so their mean over the window is the pose's value, and
    /// convert back to quaternions.
    ///
    /// The pose is read at time 0. Its Euler triple is taken nearest the walk's
    /// mean ([`Euler::nearest_to`]), so a pose rotated past +-pi or through
    /// gimbal lock shifts the walk by the small difference it really is.
    pub fn new(walk: &Clip, pose: &Clip, config: WarpConfig) -> Result<Self> {
        Self::new_in(walk, pose, config, Mode::Clean)
    }

    /// As [`Warping::new`], with the arithmetic of `mode` where the original
    /// differs ([`Mode::Legacy`] is the port kit's).
    pub fn new_in(walk: &Clip, pose: &Clip, config: WarpConfig, mode: Mode) -> Result<Self> {
        if walk.bone_count() != pose.bone_count() {
            return Err(Error::BoneCountMismatch { expected: walk.bone_count(), found: pose.bone_count() });
        }
        let samples = config.validate()?;
        if config.smoothing > 0 {
            filter::check_work(walk.bone_count(), samples)?;
        }
        let source = MorphData::from_clip_in(walk, config.window, mode)?;
        // The pose sampled like the walk: the legacy shift and the time warp read it.
        let sampled_pose = match (mode, config.method) {
            (Mode::Clean, Method::Shift) => None,
            _ => Some(MorphData::from_clip_in(pose, config.window, mode)?),
        };
        let time_warped = match &sampled_pose {
            Some(p) if config.method == Method::TimeWarpThenShift => Some(time_warp(&source, p, &config, mode)?),
            _ => None,
        };
        let signals = time_warped.as_ref().map_or(source.signals(), |w| &w.warped);
        let (pose, shifted) = shift(signals, pose, sampled_pose.as_ref(), &config, mode);
        let shifted = smooth(shifted, &config, mode)?;
        let result = MorphData::from_signals(shifted, source.bank(), mode);
        let legacy_blend =
            (mode == Mode::Legacy).then(|| BlendTable::new(walk, source.bank(), result.bank(), &config.schedule));
        Ok(Warping { config, mode, walk: walk.clone(), source, pose, result, legacy_blend })
    }

    /// The configuration it was built with.
    pub fn config(&self) -> &WarpConfig {
        &self.config
    }

    /// The arithmetic it was built with.
    pub fn mode(&self) -> Mode {
        self.mode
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

    /// A copy whose [`Source::PassBand`] reads the sampled walk's bands with `gains`.
    pub fn with_band_gains(&self, gains: &[f32]) -> Result<Self> {
        Ok(Warping { source: self.source.with_gains(gains)?, ..self.clone() })
    }

    /// The legacy blend table (`getBlendedWarp`), in legacy mode.
    pub fn legacy_blend_table(&self) -> Option<&BlendTable> {
        self.legacy_blend.as_ref()
    }

    /// The original's `getBlendedWarp(walk1, blend1, warp, blend2, walk)`
    /// after init: a copy whose blend table is baked again with `schedule`
    /// over `walk` (its length, and its rotations on the ramps and after
    /// them), reading this warp's sampled walk before `walk1` and this
    /// warp's result on the ramps, as the original does; nothing else
    /// changes (the warp stays the one init made). Legacy mode only
    /// ([`Error::InvalidSchedule`] otherwise: the clean blend follows the
    /// schedule of [`WarpConfig`]); `walk` of this warp's bone count; the
    /// schedule's times in order (zero-length ramps allowed), anywhere.
    pub fn with_legacy_blend(&self, walk: &Clip, schedule: Schedule) -> Result<Self> {
        if self.mode != Mode::Legacy {
            return Err(Error::InvalidSchedule {
                reason:
                    "a legacy blend table asked of a clean-mode warp (its blend follows its configuration's schedule)"
                        .into(),
            });
        }
        if walk.bone_count() != self.bone_count() {
            return Err(Error::BoneCountMismatch { expected: self.bone_count(), found: walk.bone_count() });
        }
        schedule.validate_order()?;
        let table = BlendTable::new(walk, self.source.bank(), self.result.bank(), &schedule);
        Ok(Warping { legacy_blend: Some(table), ..self.clone() })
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

    /// In legacy mode, a blended read where the original's
    /// `getBlendedWarpRotation` reads outside its table is refused
    /// ([`Error::LegacyOutOfBounds`]): the original's answer there is not defined.
    fn check_read(&self, source: Source, time: f32) -> Result<()> {
        match (&self.legacy_blend, source) {
            (Some(table), Source::Blended) => table.check_read(time),
            _ => Ok(()),
        }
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
        self.check_read(source, time)?;
        Ok(self.rotation_unchecked(source, bone, &self.at(time)))
    }

    /// Position of `bone` at `time` from `source`: the walk's, since the pose
    /// warp changes rotations only (thesis 7.3). Zero for bones without translation keys.
    pub fn position(&self, source: Source, bone: usize, time: f32) -> Result<Vec3> {
        let time = finite(time, || "time".into())?;
        self.check_bone(bone)?;
        Ok(self.position_unchecked(source, bone, time, self.walk.loop_time(time)))
    }

    /// Every bone's rotation at `time` into `out` (at least [`Warping::bone_count`] long).
    /// O(1) per bone in the number of samples: the warp is indexed, not searched.
    pub fn rotations(&self, source: Source, time: f32, out: &mut [Quat]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        check_buffer(self.bone_count(), out.len())?;
        self.check_source(source)?;
        self.check_read(source, time)?;
        let at = self.at(time);
        for (bone, q) in out.iter_mut().take(self.bone_count()).enumerate() {
            *q = self.rotation_unchecked(source, bone, &at);
        }
        Ok(())
    }

    /// Rotations of bones `first .. first + out.len()` at `time`.
    pub fn rotations_range(&self, source: Source, time: f32, first: usize, out: &mut [Quat]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        if first.checked_add(out.len()).is_none_or(|end| end > self.bone_count()) {
            // the first bone asked for that does not exist (`first + len` may not fit in a usize)
            let index = first.max(self.bone_count());
            return Err(Error::IndexOutOfRange { what: "bone", index, len: self.bone_count() });
        }
        self.check_source(source)?;
        self.check_read(source, time)?;
        let at = self.at(time);
        for (i, q) in out.iter_mut().enumerate() {
            *q = self.rotation_unchecked(source, first + i, &at);
        }
        Ok(())
    }

    /// Every bone's position at `time` into `out` (at least [`Warping::bone_count`] long).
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
