//! The warp as a live layer an engine drives (issue 12; thesis 7.4, 7.5): at
//! any time, with the engine's own weight per pose and per bone, several
//! poses on one walk, in the thesis's Euler form or the quaternion form.
//!
//! A layer holds, per pose and bone, the rotation that takes the walk to
//! the warped walk: `delta = walk^-1 * warp`. Evaluation reads the live,
//! looping walk and multiplies each pose's delta in, raised to its weight:
//!
//! ```text
//! q = walk(t) * delta_0(t)^w_0 * delta_1(t)^w_1 * ...    (pose 0 first)
//! delta^w = normalise(identity + w * (delta - identity))  (delta a unit quaternion)
//! ```
//!
//! `delta^w` is the normalised LERP from the identity (ozz-animation's
//! additive blend), so for one pose `q = normalise((1 - w) walk + w warp)`:
//! the thesis's own blend (`getBlendedWarp` LERPs walk and warp) for
//! 0 <= w <= 1, the walk at 0 (its keys as the clip reads them) and the warp
//! at 1, and the same LERP extrapolated beyond: above 1 it exaggerates,
//! below 0 it inverts the shift, to first order `w` times the shift's angle
//! (for a 0.3 rad shift, w = 2 turns 0.593 rad and w = -1 turns back 0.302
//! rad; a 1 rad shift at w = 2 turns 1.81 rad). Every finite weight gives a
//! unit rotation (frames whose weights pass 4 normalise each power).
//!
//! A delta and its negation are one rotation but not one power: the sign
//! says which way round `w` scales it. Each bone's deltas are stored with
//! consecutive rows in one hemisphere (so the LERP between rows never
//! passes near zero) and their mean in the identity's, so a partial weight
//! turns the short way about the delta's mean and moves continuously over
//! the cycle. A bone whose delta turns more than a half turn round the cycle
//! has one place per cycle (the wrap) where partial weights jump between
//! the two ways round.
//!
//! - **Euler form** (the default, the thesis's definition): the delta is
//!   measured on the window's samples of the warp (7.4's shift of the Euler
//!   signals), folded into one walk cycle by phase and interpolated between
//!   those phases (the LERP of two rows normalised before the power); so at
//!   the window's sample times a full-weight layer is the
//!   warped source, and at any other time of the same phase (an hour later)
//!   it is what it was there. Several Euler-form poses compose by product:
//!   to first order that is the sum of their shifts.
//! - **Quaternion form** (thesis 7.5): one constant delta per bone,
//!   `ref^-1 * pose`, `ref` the walk's hemisphere-aligned mean rotation over
//!   the window (each sample put in the first one's hemisphere, summed and
//!   normalised), so the warped walk's mean is the pose. No Euler angles:
//!   no gimbal lock, no wrap, but where the walk's tracks are yawed far from
//!   the pose the two forms part (the Euler shift removes a yaw, the
//!   quaternion delta turns the oscillation with it; `tests/layer.rs`).

use std::sync::{Arc, OnceLock};

use glam::Quat;

use crate::clip::{Clip, Track};
use crate::error::{Error, Result, finite, try_vec};
use crate::limits::MAX_LAYER_WORK;
use crate::mapping::BoneMap;
use crate::math::loop_time;
use crate::morph::MorphData;
use crate::sample::{SampleBank, SampleWindow};
use crate::schedule::Schedule;
use crate::skeleton::Skeleton;
use crate::warp::{Method, WarpConfig, shifted_rotations};

mod batch;

pub use batch::SimdPath;

/// Sample rate of the whole-walk window (the original's rate).
pub const WHOLE_WALK_RATE: f32 = 15.0;

/// Most poses one layer holds.
pub const MAX_POSES: usize = 16;

/// A walk prepared for live layers, shared by every layer built on it (an
/// `Arc`): its rotation keys exactly as the clip holds them, each bone's
/// consecutive keys put in one hemisphere so reading needs no sign test.
/// Where every track is keyed at the same times the keys are stored
/// key-major (all bones of key 0, then key 1, ...) and one search finds a
/// time's keys for every bone; otherwise each track keeps its own times and
/// is searched on its own. Either way weight 0 reads what the clip reads.
///
/// The first Euler-form layer built on it keeps the walk sampled and
/// converted to signals over that layer's window (40 bytes a bone and
/// sample: 51 KB for the built-in walk over the thesis window, 430 KB for a
/// 23 s capture of 31 bones over the whole walk; not in [`LiveWalk::bytes`],
/// which counts what evaluation reads), and the layers
/// built after it with the same window start from that instead of sampling
/// the walk again: the same layers, bit for bit, in about a third of the
/// build. A layer of several poses samples the walk once for all of them.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveWalk {
    clip: Clip,
    bones: usize,
    /// Shared key times (empty when the tracks' times differ).
    times: Vec<f32>,
    /// Key-major rows over `times`, or, per bone, that bone's keys in turn
    /// (`starts[b]..starts[b + 1]`, times in `track_times`).
    rotations: Vec<Quat>,
    track_times: Vec<f32>,
    starts: Vec<usize>,
    /// The shared key rows again, bones in lanes of eight (the crowd
    /// batch's layout); empty where the tracks' times differ.
    lanes: batch::Lanes,
    /// The walk sampled and converted to signals over the window the first
    /// Euler-form layer on it was built with, for the layers after it.
    source: SourceCache,
}

/// [`LiveWalk`]'s sampled walk: work kept, not part of its value (two walks
/// of the same clip are equal whether or not a layer was built on them).
#[derive(Debug, Clone, Default)]
struct SourceCache(OnceLock<(SampleWindow, Arc<MorphData>)>);

impl PartialEq for SourceCache {
    fn eq(&self, _: &SourceCache) -> bool {
        true
    }
}

impl LiveWalk {
    /// Prepares `walk`.
    pub fn new(walk: &Clip) -> Result<Arc<LiveWalk>> {
        let bones = walk.bone_count();
        let keys: usize = walk.tracks().iter().map(|t| t.rotations.len()).sum();
        let mut rotations = try_vec(keys, "walk keys")?;
        let (times, track_times, starts) = match walk.shared_times() {
            Some(t) => {
                rotations.resize(keys, Quat::IDENTITY);
                for (b, track) in walk.tracks().iter().enumerate() {
                    for (k, q) in aligned(track).enumerate() {
                        rotations[k * bones + b] = q;
                    }
                }
                (t.to_vec(), Vec::new(), Vec::new())
            }
            None => {
                let mut track_times = try_vec(keys, "walk key times")?;
                let mut starts = Vec::with_capacity(bones + 1);
                for track in walk.tracks() {
                    starts.push(rotations.len());
                    rotations.extend(aligned(track));
                    track_times.extend(track.rotations.iter().map(|k| k.time));
                }
                starts.push(rotations.len());
                (Vec::new(), track_times, starts)
            }
        };
        let lanes = if times.is_empty() { batch::Lanes::default() } else { batch::Lanes::new(&rotations, bones) };
        let source = SourceCache::default();
        Ok(Arc::new(LiveWalk { clip: walk.clone(), bones, times, rotations, track_times, starts, lanes, source }))
    }

    /// The walk.
    pub fn clip(&self) -> &Clip {
        &self.clip
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.bones
    }

    /// The cycle: the walk's length in seconds (it loops).
    pub fn cycle(&self) -> f32 {
        self.clip.duration()
    }

    /// The walk sampled and converted over `window` (shared by the layers
    /// built with the same window: the first keeps it).
    fn source(&self, window: SampleWindow) -> Result<Arc<MorphData>> {
        if let Some((w, m)) = self.source.0.get()
            && *w == window
        {
            return Ok(Arc::clone(m));
        }
        let m = Arc::new(MorphData::from_clip(&self.clip, window)?);
        let _ = self.source.0.set((window, Arc::clone(&m)));
        Ok(m)
    }

    /// Bytes this walk holds for evaluation (keys and times; the clip copy aside).
    pub fn bytes(&self) -> usize {
        self.rotations.len() * std::mem::size_of::<Quat>()
            + (self.times.len() + self.track_times.len()) * 4
            + self.starts.len() * std::mem::size_of::<usize>()
            + self.lanes.bytes()
    }

    /// Where `t` falls in `times`: keys and the blend factor, as the clip's own search.
    #[inline]
    fn bracket_in(times: &[f32], t: f32) -> (usize, usize, f32) {
        let last = times.len() - 1;
        if t.is_nan() || t <= times[0] {
            return (0, 0, 0.0);
        }
        if t >= times[last] {
            return (last, last, 0.0);
        }
        let hi = times.partition_point(|&x| x <= t);
        let (lo, t0, t1) = (hi - 1, times[hi - 1], times[hi]);
        (lo, hi, (t - t0) / (t1 - t0))
    }

    #[inline(always)]
    fn row(&self, k: usize) -> &[Quat] {
        &self.rotations[k * self.bones..(k + 1) * self.bones]
    }

    /// Bone `b`'s keys around looped time `t` (per-track storage), unnormalised.
    #[inline]
    fn track_lerp(&self, b: usize, t: f32) -> Quat {
        let (s, e) = (self.starts[b], self.starts[b + 1]);
        let (lo, hi, f) = Self::bracket_in(&self.track_times[s..e], t);
        lerp(self.rotations[s + lo], self.rotations[s + hi], f)
    }
}

/// A track's rotation keys, each put in the previous one's hemisphere.
fn aligned(track: &Track) -> impl Iterator<Item = Quat> + '_ {
    let mut prev = Quat::IDENTITY;
    track.rotations.iter().enumerate().map(move |(k, key)| {
        let q = if k > 0 && key.rotation.dot(prev) < 0.0 { -key.rotation } else { key.rotation };
        prev = q;
        q
    })
}

/// How a layer's poses shift the walk.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
#[repr(u32)]
pub enum Form {
    /// Thesis 7.4: shift the Euler signals (the default).
    #[default]
    Euler = 0,
    /// Thesis 7.5: one quaternion delta per bone, `ref^-1 * pose`.
    Quaternion = 1,
}

/// What shapes a layer.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LayerConfig {
    /// Where the shift is measured. `None` (the default): the whole walk, its
    /// cycle from 0 at [`WHOLE_WALK_RATE`], so every phase of the loop is
    /// measured. A window shorter than the cycle measures only the phases it
    /// covers; the others are a LERP between the window's ends.
    pub window: Option<SampleWindow>,
    /// Euler (default) or quaternion form.
    pub form: Form,
}

impl LayerConfig {
    /// The original's window (2.0 .. 6.0 s at 15 Hz, as [`WarpConfig`]'s
    /// default) in the Euler form: at its sample times a full-weight layer is
    /// [`Warping::new`](crate::warp::Warping::new)'s warp with the default configuration.
    pub fn thesis() -> LayerConfig {
        LayerConfig { window: Some(SampleWindow::default()), form: Form::Euler }
    }
}

/// A built layer: immutable, readable from any number of threads.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    walk: Arc<LiveWalk>,
    config: LayerConfig,
    poses: usize,
    /// Euler form: the window's sample phases in one walk cycle, sorted, with
    /// the first repeated one cycle on at the end (the wrap). Empty in the
    /// quaternion form.
    phases: Vec<f32>,
    /// `(pose * rows + row) * bones + bone`, one row per phase (one in the
    /// quaternion form). Each bone's rows of one pose lie in one hemisphere,
    /// consecutive rows (and the wrap) continuous, their mean in the
    /// identity's hemisphere: the weight scales a delta the way round its
    /// rows agree on.
    deltas: Vec<Quat>,
    /// The deltas again, bones in lanes of eight (the crowd batch's layout),
    /// laid out by the first batch.
    lanes: batch::LazyLanes,
}

/// Largest |weight| (pose weight times bone weight) the fast evaluation
/// loop takes: there the unnormalised product of 16 poses' powers stays far
/// inside f32. Frames with larger weights take the loop that normalises
/// each power (a frame's choice, not a bone's).
const FAST_WEIGHT: f32 = 4.0;

/// Bones evaluated together in the Euler form (stack buffers of this many).
const CHUNK: usize = 32;

impl Layer {
    /// Builds a layer of `poses` (one rotation per bone each: a one-key pose,
    /// as [`Clip::pose_at`] makes) on `walk`. Fails for no poses
    /// ([`Error::CountMismatch`]) or more than [`MAX_POSES`]
    /// ([`Error::TooLarge`]), a pose with another bone count or with more
    /// than one key on a track (it would be read at one of them), and a
    /// window the warp refuses.
    pub fn new(walk: Arc<LiveWalk>, poses: &[&Clip], config: LayerConfig) -> Result<Layer> {
        if poses.is_empty() {
            return Err(Error::CountMismatch { what: "poses (a layer takes 1 to 16)", expected: 1, found: 0 });
        }
        if poses.len() > MAX_POSES {
            return Err(Error::TooLarge { what: format!("{} poses (1 to {MAX_POSES})", poses.len()) });
        }
        let bones = walk.bone_count();
        for p in poses {
            if p.bone_count() != bones {
                return Err(Error::BoneCountMismatch { expected: bones, found: p.bone_count() });
            }
            if let Some(t) = p.tracks().iter().find(|t| t.rotations.len() > 1) {
                return Err(Error::CountMismatch {
                    what: "rotation keys on a pose's track (a pose holds one; Clip::pose_at makes one)",
                    expected: 1,
                    found: t.rotations.len(),
                });
            }
        }
        let w = config.window.unwrap_or(SampleWindow { start: 0.0, end: walk.cycle(), rate: WHOLE_WALK_RATE });
        let config = LayerConfig { window: Some(w), ..config };
        let schedule = Schedule { walk1: w.start, blend1: w.start, warp: w.end, blend2: w.end };
        let warp_config = WarpConfig { window: w, schedule, method: Method::Shift, ..WarpConfig::default() };
        let (phases, deltas) = match config.form {
            Form::Euler => euler_deltas(&walk, poses, warp_config)?,
            Form::Quaternion => (Vec::new(), quaternion_deltas(&walk, poses, w)?),
        };
        Ok(Layer { walk, config, poses: poses.len(), phases, deltas, lanes: batch::LazyLanes::default() })
    }

    /// As [`Layer::new`] for poses from other files: each pose comes with
    /// its skeleton, and its tracks are matched to `skeleton` (the walk's)
    /// by bone name ([`BoneMap::by_name`]), so a pose whose skeleton orders
    /// its bones differently, or has bones the walk lacks, still lines up.
    /// Fails with [`Error::UnmatchedBones`] naming every bone of the walk a
    /// pose's skeleton lacks (it never guesses), and with
    /// [`Error::BoneCountMismatch`] where a skeleton and its clip disagree.
    pub fn new_named(
        skeleton: &Skeleton,
        walk: Arc<LiveWalk>,
        poses: &[(&Skeleton, &Clip)],
        config: LayerConfig,
    ) -> Result<Layer> {
        if skeleton.bone_count() != walk.bone_count() {
            return Err(Error::BoneCountMismatch { expected: skeleton.bone_count(), found: walk.bone_count() });
        }
        // the pose count is Layer::new's to check
        let mut mapped = Vec::with_capacity(poses.len());
        for (s, clip) in poses {
            if s.bone_count() != clip.bone_count() {
                return Err(Error::BoneCountMismatch { expected: s.bone_count(), found: clip.bone_count() });
            }
            mapped.push(BoneMap::by_name(s, skeleton)?.apply(clip)?);
        }
        let refs: Vec<&Clip> = mapped.iter().collect();
        Layer::new(walk, &refs, config)
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.walk.bones
    }

    /// Number of poses.
    pub fn pose_count(&self) -> usize {
        self.poses
    }

    /// The form it was built in.
    pub fn form(&self) -> Form {
        self.config.form
    }

    /// The window its shift was measured over (the whole walk's, by default).
    pub fn window(&self) -> SampleWindow {
        self.config.window.unwrap_or_default()
    }

    /// The walk's cycle in seconds: times a cycle apart read the same.
    pub fn cycle(&self) -> f32 {
        self.walk.cycle()
    }

    /// The shared walk.
    pub fn walk(&self) -> &Arc<LiveWalk> {
        &self.walk
    }

    /// Bytes this layer holds of its own (the shared walk not counted).
    pub fn bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.deltas.len() * std::mem::size_of::<Quat>()
            + self.phases.len() * 4
            + self.lanes.bytes()
    }

    /// Every bone at walk time `time` (any finite time: the walk loops) into
    /// `out` (at least [`Layer::bone_count`] long): `weights` holds one
    /// finite weight per pose (0 the walk, 1 the warp, above 1 exaggerates,
    /// below 0 inverts), and `bone_weights`, when given, one per pose and
    /// bone (`pose * bones + bone`), multiplying the pose's weight (a mask:
    /// 0 leaves a bone to the walk). Every finite weight gives unit
    /// rotations. Nothing is allocated; on failure nothing is written.
    ///
    /// `time` is an f32: past about an hour it steps coarser than a
    /// millisecond. Engines that run longer keep the phase themselves and
    /// call [`Layer::evaluate_phase`].
    pub fn evaluate(&self, time: f32, weights: &[f32], bone_weights: Option<&[f32]>, out: &mut [Quat]) -> Result<()> {
        if out.len() < self.bone_count() {
            return Err(Error::BufferTooSmall { needed: self.bone_count(), provided: out.len() });
        }
        self.evaluate_each(time, weights, bone_weights, |b, q| out[b] = q)
    }

    /// As [`Layer::evaluate`] at a phase of the walk's cycle: `phase` in
    /// [0, 1) (any finite value, wrapped) is the time `phase * cycle`, so
    /// the precision is the cycle's, however long the engine has run.
    pub fn evaluate_phase(
        &self,
        phase: f32,
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [Quat],
    ) -> Result<()> {
        self.evaluate(self.time_of_phase(phase)?, weights, bone_weights, out)
    }

    /// The walk time of `phase` (any finite value, wrapped into [0, 1)).
    pub fn time_of_phase(&self, phase: f32) -> Result<f32> {
        let phase = finite(phase, || "phase".into())?;
        // phase - floor can round up to 1 just below an integer: 1 is the cycle's end, the same pose as 0
        Ok((phase - phase.floor()).min(1.0) * self.cycle())
    }

    /// As [`Layer::evaluate`], handing each bone's rotation to `write(bone,
    /// rotation)` (bones in order, each once) instead of storing it: for
    /// callers whose rotation type is not glam's (the C ABI writes its own).
    /// On failure `write` is not called.
    pub fn evaluate_each(
        &self,
        time: f32,
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        write: impl FnMut(usize, Quat),
    ) -> Result<()> {
        self.each(time, weights, bone_weights, write, false)
    }

    /// The layer as an additive pose at walk time `time`: per bone, the
    /// product of each pose's delta raised to its weight (masked), the
    /// rotation the layer multiplies onto the walk's local rotation
    /// (`layer = walk(t) * additive`: local space, post-multiplied, as
    /// ozz-animation's additive blending and Unreal's local-space
    /// additive). [`apply_additive`] puts it onto the engine's own pose;
    /// on the walk sampled at `time` that is [`Layer::evaluate`]. Arguments,
    /// checks and cost as [`Layer::evaluate`] without reading the walk.
    pub fn evaluate_additive(
        &self,
        time: f32,
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [Quat],
    ) -> Result<()> {
        if out.len() < self.bone_count() {
            return Err(Error::BufferTooSmall { needed: self.bone_count(), provided: out.len() });
        }
        self.each(time, weights, bone_weights, |b, q| out[b] = q, true)
    }

    /// As [`Layer::evaluate_additive`], handing each bone's additive rotation to `write`.
    pub fn evaluate_additive_each(
        &self,
        time: f32,
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        write: impl FnMut(usize, Quat),
    ) -> Result<()> {
        self.each(time, weights, bone_weights, write, true)
    }

    /// The phase in [0, 1) of walk time `time` (any finite time: the walk
    /// loops), the inverse of [`Layer::time_of_phase`].
    pub fn phase_of_time(&self, time: f32) -> Result<f32> {
        let time = finite(time, || "time".into())?;
        let cycle = self.cycle();
        if cycle <= 0.0 {
            return Ok(0.0);
        }
        let p = loop_time(time, cycle) / cycle;
        // the cycle's end is its start
        Ok(if p >= 1.0 { 0.0 } else { p })
    }

    fn each(
        &self,
        time: f32,
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        write: impl FnMut(usize, Quat),
        additive: bool,
    ) -> Result<()> {
        let time = finite(time, || "time".into())?;
        let bones = self.bone_count();
        if weights.len() != self.poses {
            return Err(Error::CountMismatch { what: "pose weights", expected: self.poses, found: weights.len() });
        }
        let mut most = 0.0f32;
        for (i, w) in weights.iter().enumerate() {
            most = most.max(finite(*w, || format!("pose {i} weight"))?.abs());
        }
        if let Some(m) = bone_weights {
            if m.len() != self.poses * bones {
                return Err(Error::CountMismatch {
                    what: "bone weights (poses x bones)",
                    expected: self.poses * bones,
                    found: m.len(),
                });
            }
            let mut most_bone = 0.0f32;
            for (k, w) in m.iter().enumerate() {
                if !w.is_finite() {
                    return Err(Error::NonFinite {
                        what: format!("bone weight {k} (pose {}, bone {})", k / bones, k % bones),
                    });
                }
                most_bone = most_bone.max(w.abs());
            }
            most *= most_bone;
        }
        let all = 0..self.poses;
        // one choice a frame: the fast loop where its product cannot leave f32
        let identity = |_: usize| Quat::IDENTITY;
        match (bone_weights, most <= FAST_WEIGHT, additive) {
            (None, true, false) => self.run::<false>(time, all, write, |i, _| weights[i]),
            (None, false, false) => self.run::<true>(time, all, write, |i, _| weights[i]),
            (Some(m), true, false) => self.run::<false>(time, all, write, |i, b| weights[i] * m[i * bones + b]),
            (Some(m), false, false) => self.run::<true>(time, all, write, |i, b| weights[i] * m[i * bones + b]),
            (None, true, true) => self.run_with::<false>(time, all, write, |i, _| weights[i], identity),
            (None, false, true) => self.run_with::<true>(time, all, write, |i, _| weights[i], identity),
            (Some(m), true, true) => {
                self.run_with::<false>(time, all, write, |i, b| weights[i] * m[i * bones + b], identity)
            }
            (Some(m), false, true) => {
                self.run_with::<true>(time, all, write, |i, b| weights[i] * m[i * bones + b], identity)
            }
        }
        Ok(())
    }

    /// As [`Layer::evaluate`] with pose `pose` at weight 1 and every other
    /// at 0 (the same rotations: a pose at weight 0 multiplies by exactly the
    /// identity), at the cost of that one pose: the feet pass's builder reads
    /// each pose alone this way.
    pub fn evaluate_pose(&self, time: f32, pose: usize, out: &mut [Quat]) -> Result<()> {
        self.evaluate_pose_masked(time, pose, None, out)
    }

    /// As [`Layer::evaluate_pose`] with `bone_weights` as [`Layer::evaluate`]
    /// takes them (one per pose and bone; only pose `pose`'s are read): the
    /// feet pass's builder reads each pose under the engine's mask this way.
    pub fn evaluate_pose_masked(
        &self,
        time: f32,
        pose: usize,
        bone_weights: Option<&[f32]>,
        out: &mut [Quat],
    ) -> Result<()> {
        let time = finite(time, || "time".into())?;
        let bones = self.bone_count();
        if pose >= self.poses {
            return Err(Error::IndexOutOfRange { what: "pose", index: pose, len: self.poses });
        }
        if out.len() < bones {
            return Err(Error::BufferTooSmall { needed: bones, provided: out.len() });
        }
        match bone_weights {
            None => self.run::<false>(time, pose..pose + 1, |b, q| out[b] = q, |_, _| 1.0),
            Some(m) => {
                if m.len() != self.poses * bones {
                    return Err(Error::CountMismatch {
                        what: "bone weights (poses x bones)",
                        expected: self.poses * bones,
                        found: m.len(),
                    });
                }
                let row = &m[pose * bones..(pose + 1) * bones];
                if let Some(k) = row.iter().position(|w| !w.is_finite()) {
                    return Err(Error::NonFinite { what: format!("bone weight of pose {pose}, bone {k}") });
                }
                if row.iter().all(|w| w.abs() <= FAST_WEIGHT) {
                    self.run::<false>(time, pose..pose + 1, |b, q| out[b] = q, |_, b| row[b]);
                } else {
                    self.run::<true>(time, pose..pose + 1, |b, q| out[b] = q, |_, b| row[b]);
                }
            }
        }
        Ok(())
    }

    /// The evaluation loop, one per weight source and walk storage
    /// (monomorphised): no per-bone check or dispatch inside.
    #[inline(always)]
    fn run<const SAFE: bool>(
        &self,
        time: f32,
        poses: std::ops::Range<usize>,
        write: impl FnMut(usize, Quat),
        weight: impl Fn(usize, usize) -> f32,
    ) {
        let walk = &*self.walk;
        // (looped once: the phase search takes the looped time as it is,
        // so the remainder, a software fmod, is not taken twice)
        let t = loop_time(time, walk.clip.duration());
        if walk.times.is_empty() {
            self.run_with::<SAFE>(t, poses, write, weight, |b| walk.track_lerp(b, t));
        } else {
            let (k0, k1, fk) = LiveWalk::bracket_in(&walk.times, t);
            let (a0, a1) = (walk.row(k0), walk.row(k1));
            self.run_with::<SAFE>(t, poses, write, weight, |b| lerp(a0[b], a1[b], fk));
        }
    }

    #[inline(always)]
    fn run_with<const SAFE: bool>(
        &self,
        time: f32,
        poses: std::ops::Range<usize>,
        mut write: impl FnMut(usize, Quat),
        weight: impl Fn(usize, usize) -> f32,
        walk: impl Fn(usize) -> Quat,
    ) {
        let bones = self.walk.bones;
        // One normalisation per bone, at the end (and, for large weights, one
        // per power): the norm of a product of quaternions is the product of
        // their norms, so normalising the walk's LERP and each power first
        // would give the same rotation.
        match self.config.form {
            Form::Quaternion => {
                for b in 0..bones {
                    let mut q = walk(b);
                    for i in poses.clone() {
                        // stored unit: no length to divide by
                        q *= power::<SAFE>(self.deltas[i * bones + b], 1.0, weight(i, b));
                    }
                    write(b, q.normalize());
                }
            }
            Form::Euler => {
                let rows = self.phases.len();
                let (j0, j1, fj) = self.phase_bracket(time);
                // Bones in chunks, so each pose's LERPed deltas are normalised
                // by one vector loop (the compiler's packed square roots and
                // divisions) instead of one scalar root and division per bone.
                let mut acc = [Quat::IDENTITY; CHUNK];
                let mut d = [Quat::IDENTITY; CHUNK];
                let mut recip = [0.0f32; CHUNK];
                for c0 in (0..bones).step_by(CHUNK) {
                    let n = CHUNK.min(bones - c0);
                    for (k, a) in acc[..n].iter_mut().enumerate() {
                        *a = walk(c0 + k);
                    }
                    for i in poses.clone() {
                        let base = i * rows * bones;
                        let r0 = &self.deltas[base + j0 * bones + c0..][..n];
                        let r1 = &self.deltas[base + j1 * bones + c0..][..n];
                        for k in 0..n {
                            d[k] = lerp(r0[k], r1[k], fj);
                            recip[k] = d[k].length_squared();
                        }
                        // the power of the unit delta: the LERP of two rows is shorter
                        for r in &mut recip[..n] {
                            *r = 1.0 / r.sqrt();
                        }
                        for k in 0..n {
                            acc[k] *= power::<SAFE>(d[k], recip[k], weight(i, c0 + k));
                        }
                    }
                    for (k, a) in acc[..n].iter().enumerate() {
                        write(c0 + k, a.normalize());
                    }
                }
            }
        }
    }

    /// The phase rows around `time` and the blend factor (Euler form).
    #[inline]
    fn phase_bracket(&self, time: f32) -> (usize, usize, f32) {
        let d = self.walk.clip.duration();
        let mut t = loop_time(time, d);
        let p = &self.phases;
        if t < p[0] {
            t += d; // between the last phase and the first one of the next cycle
        }
        let hi = p.partition_point(|&x| x <= t).min(p.len() - 1);
        if hi == 0 {
            return (0, 0, 0.0);
        }
        let (lo, t0, t1) = (hi - 1, p[hi - 1], p[hi]);
        let f = if t1 > t0 { ((t - t0) / (t1 - t0)).clamp(0.0, 1.0) } else { 0.0 };
        (lo, hi, f)
    }
}

/// Puts an additive pose ([`Layer::evaluate_additive`]) onto the engine's
/// own local pose in place: `base[b] = base[b] * additive[b]` (local
/// space, post-multiplied), normalised. On the walk the layer was built
/// on, sampled at the additive's time, the result is the layer's. Both of
/// one length ([`Error::CountMismatch`]); every rotation finite
/// ([`Error::NonFinite`]), of a length in 1e-9 .. 1e9 (taken as its
/// direction; [`Error::ZeroRotation`] outside); on an error `base` is as
/// it was. Allocates nothing.
pub fn apply_additive(base: &mut [Quat], additive: &[Quat]) -> Result<()> {
    if base.len() != additive.len() {
        return Err(Error::CountMismatch { what: "additive rotations", expected: base.len(), found: additive.len() });
    }
    check_additive(base.iter().chain(additive).copied())?;
    for (b, a) in base.iter_mut().zip(additive) {
        *b = (*b * *a).normalize();
    }
    Ok(())
}

/// The checks of [`apply_additive`] on its rotations (base and additive, in
/// any order): each finite, of a length in 1e-9 .. 1e9, so that a product
/// of two normalises; `k` in the messages counts them in the order given.
pub fn check_additive(rotations: impl IntoIterator<Item = Quat>) -> Result<()> {
    for (k, q) in rotations.into_iter().enumerate() {
        let l = q.length_squared();
        if !l.is_finite() {
            return Err(Error::NonFinite { what: format!("rotation {k} of the base and the additive") });
        }
        // lengths in 1e-9 .. 1e9: their product's square stays a normal f32
        if !(1e-18..=1e18).contains(&l) {
            return Err(Error::ZeroRotation {
                what: format!("rotation {k} of the base and the additive (length {}, outside 1e-9 .. 1e9)", l.sqrt()),
            });
        }
    }
    Ok(())
}

/// LERP of two keys already in one hemisphere (normalised by the caller).
#[inline(always)]
fn lerp(a: Quat, b: Quat, f: f32) -> Quat {
    a + (b - a) * f
}

/// `d^w` up to a positive scale: the LERP from the identity to the unit
/// delta `d * recip` (`recip` is `1 / |d|`; see the module docs):
/// `w * recip * d + (1 - w) * identity`, exactly the identity at w = 0.
/// `SAFE` scales it by `1 / max(1, |w|)` first and normalises, so any
/// finite weight gives a unit power.
#[inline(always)]
fn power<const SAFE: bool>(d: Quat, recip: f32, w: f32) -> Quat {
    if SAFE {
        // identity + w (unit delta - identity), scaled by 1 / max(1, |w|). Past
        // |w| = 1e18 the direction no longer moves in f32 (w |delta - identity|
        // is then over 1e10 wherever the delta is not exactly the identity), so
        // the clamp changes nothing but keeps the scale a normal float; it also
        // catches a pose weight times a bone weight that overflowed.
        let w = w.clamp(-1e18, 1e18);
        let s = 1.0 / w.abs().max(1.0);
        let ws = w * s;
        let mut p = d * (recip * ws);
        p.w = s + ws * (d.w * recip - 1.0);
        p.normalize()
    } else {
        // whole-vector operations (a lane written alone costs shuffles); the
        // identity's term is exactly (0, 0, 0, 1 - w), so w = 0 gives the identity
        d * (w * recip) + Quat::IDENTITY * (1.0 - w)
    }
}

/// `d` or `-d`, whichever has w >= 0 (the identity's hemisphere).
fn near_identity(d: Quat) -> Quat {
    if d.w < 0.0 { -d } else { d }
}

/// Euler form: each pose's warp over the window (7.4), its deltas per
/// sample, sorted by walk phase (duplicates of one phase kept once), and the
/// first phase repeated a cycle later.
fn euler_deltas(walk: &LiveWalk, poses: &[&Clip], config: WarpConfig) -> Result<(Vec<f32>, Vec<Quat>)> {
    let clip = &walk.clip;
    let bones = walk.bones;
    let n = config.validate()?;
    let work = poses.len().saturating_mul(n).saturating_mul(bones);
    if work > MAX_LAYER_WORK {
        return Err(Error::TooLarge {
            what: format!(
                "a layer of {} poses x {n} window samples x {bones} bones (at most {MAX_LAYER_WORK} in all)",
                poses.len()
            ),
        });
    }
    let d = clip.duration();
    let mut order: Vec<(f32, usize)> = (0..n).map(|k| (loop_time(config.window.time_of(k), d), k)).collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    order.dedup_by(|a, b| (a.0 - b.0).abs() <= 1e-6 * d.max(1.0));
    let mut phases: Vec<f32> = order.iter().map(|(p, _)| *p).collect();
    phases.push(phases[0] + d.max(f32::MIN_POSITIVE));
    let rows = phases.len();
    let mut deltas = try_vec(poses.len() * rows * bones, "layer deltas")?;
    deltas.resize(poses.len() * rows * bones, Quat::IDENTITY);
    let source = walk.source(config.window)?;
    let src = source.bank();
    for (i, pose) in poses.iter().enumerate() {
        let res = shifted_rotations(&source, pose, &config)?;
        let at = |row: usize, b: usize| (i * rows + row) * bones + b;
        for b in 0..bones {
            // consecutive rows (the wrap row after the last) in one hemisphere, so
            // no LERP between rows passes near zero; then all of them in the
            // hemisphere where their mean lies nearest the identity
            let mut sum = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
            let mut prev = Quat::IDENTITY;
            for (row, &(_, k)) in order.iter().chain(std::iter::once(&order[0])).enumerate() {
                let mut d = src.bone_rotations(b)[k].inverse() * res[b * n + k];
                if (row == 0 && d.w < 0.0) || (row > 0 && d.dot(prev) < 0.0) {
                    d = -d;
                }
                deltas[at(row, b)] = d;
                sum += d;
                prev = d;
            }
            if sum.w < 0.0 {
                for row in 0..rows {
                    deltas[at(row, b)] = -deltas[at(row, b)];
                }
            }
        }
    }
    Ok((phases, deltas))
}

/// Quaternion form: `ref^-1 * pose` per pose and bone, `ref` the walk's
/// hemisphere-aligned mean over the window.
fn quaternion_deltas(walk: &LiveWalk, poses: &[&Clip], window: SampleWindow) -> Result<Vec<Quat>> {
    let bank = SampleBank::sample(&walk.clip, window)?;
    let bones = walk.bones;
    let refs: Vec<Quat> = (0..bones).map(|b| hemisphere_mean(bank.bone_rotations(b))).collect();
    let mut deltas = try_vec(poses.len() * bones, "layer deltas")?;
    for pose in poses {
        for (b, r) in refs.iter().enumerate() {
            deltas.push(near_identity(r.inverse() * pose.rotation_at(b, 0.0)));
        }
    }
    Ok(deltas)
}

/// Each rotation put in the first one's hemisphere, summed, normalised.
fn hemisphere_mean(qs: &[Quat]) -> Quat {
    let first = qs[0];
    qs.iter()
        .fold(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), |acc, &q| acc + if q.dot(first) < 0.0 { -q } else { q })
        .normalize()
}

/// The hemisphere-aligned mean rotation of `bone` of `clip` over `window`
/// (the quaternion form's `ref`): the window's samples, each put in the
/// first sample's hemisphere, summed and normalised. Robust where a bone's
/// rotations stay within a right angle of each other, as a walk's do; for
/// wider spreads the eigenvector (Markley) mean is the better definition.
pub fn mean_rotation(clip: &Clip, bone: usize, window: SampleWindow) -> Result<Quat> {
    if bone >= clip.bone_count() {
        return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: clip.bone_count() });
    }
    let bank = SampleBank::sample(clip, window)?;
    Ok(hemisphere_mean(bank.bone_rotations(bone)))
}
