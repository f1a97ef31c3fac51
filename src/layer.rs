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
//! delta^w = normalise(identity + w * (delta - identity))
//! ```
//!
//! `delta^w` is the normalised LERP from the identity (ozz-animation's
//! additive blend), so for one pose `q = normalise((1 - w) walk + w warp)`:
//! the thesis's own blend (`getBlendedWarp` LERPs walk and warp) for
//! 0 <= w <= 1, exactly the walk at 0 (bit for bit) and the warp at 1, and
//! the same LERP extrapolated beyond: above 1 it exaggerates, below 0 it
//! inverts the shift, to first order `w` times the shift's angle (for a
//! 0.3 rad shift, w = 2 turns 0.593 rad and w = -1 turns back 0.302 rad; a
//! 1 rad shift at w = 2 turns 1.81 rad).
//!
//! - **Euler form** (the default, the thesis's definition): the delta is
//!   measured on the window's samples of the warp (7.4's shift of the Euler
//!   signals), folded into one walk cycle by phase and interpolated between
//!   those phases; so at the window's sample times a full-weight layer is the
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

use std::sync::Arc;

use glam::Quat;

use crate::clip::Clip;
use crate::error::{Error, Result, finite, try_vec};
use crate::limits::{MAX_BANK_SAMPLES, MAX_LAYER_WORK};
use crate::math::loop_time;
use crate::sample::{SampleBank, SampleWindow};
use crate::schedule::Schedule;
use crate::warp::{Method, WarpConfig, Warping};

/// Most poses one layer holds.
pub const MAX_POSES: usize = 16;

/// Rate at which a walk whose tracks do not share key times is resampled.
pub const RESAMPLE_RATE: f32 = 120.0;

/// A walk prepared for live layers, shared by every layer built on it (an
/// `Arc`): its rotation keys key-major (all bones of key 0, then key 1, ...),
/// each bone's consecutive keys in one hemisphere, so reading needs no sign
/// test. Tracks that do not share key times are resampled at
/// [`RESAMPLE_RATE`] (then weight 0 is that resampling of the walk).
#[derive(Debug, Clone, PartialEq)]
pub struct LiveWalk {
    clip: Clip,
    bones: usize,
    times: Vec<f32>,
    rotations: Vec<Quat>,
}

impl LiveWalk {
    /// Prepares `walk`.
    pub fn new(walk: &Clip) -> Result<Arc<LiveWalk>> {
        let bones = walk.bone_count();
        let times: Vec<f32> = match walk.shared_times() {
            Some(t) => t.to_vec(),
            None => {
                // f64: a huge duration saturates the cast instead of wrapping
                let n = (f64::from(walk.duration()) * f64::from(RESAMPLE_RATE)).ceil() as usize + 1;
                if n.saturating_mul(bones) > MAX_BANK_SAMPLES {
                    return Err(Error::TooLarge {
                        what: format!(
                            "a {} s walk resampled at {RESAMPLE_RATE} Hz: {n} keys x {bones} bones (at most {MAX_BANK_SAMPLES})",
                            walk.duration()
                        ),
                    });
                }
                (0..n).map(|k| (k as f32 / RESAMPLE_RATE).min(walk.duration())).collect()
            }
        };
        let mut rotations = try_vec(times.len() * bones, "walk keys")?;
        rotations.resize(times.len() * bones, Quat::IDENTITY);
        for b in 0..bones {
            let mut prev = Quat::IDENTITY;
            for (k, &t) in times.iter().enumerate() {
                let mut q = walk.rotation_at(b, t);
                if k > 0 && q.dot(prev) < 0.0 {
                    q = -q;
                }
                rotations[k * bones + b] = q;
                prev = q;
            }
        }
        Ok(Arc::new(LiveWalk { clip: walk.clone(), bones, times, rotations }))
    }

    /// The walk.
    pub fn clip(&self) -> &Clip {
        &self.clip
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.bones
    }

    /// Bytes this walk holds for evaluation (keys and times; the clip copy aside).
    pub fn bytes(&self) -> usize {
        self.rotations.len() * std::mem::size_of::<Quat>() + self.times.len() * 4
    }

    /// The keys around walk time `t` (looped): rows and the blend factor.
    #[inline]
    fn bracket(&self, t: f32) -> (usize, usize, f32) {
        let t = loop_time(t, self.clip.duration());
        let last = self.times.len() - 1;
        let hi = self.times.partition_point(|&x| x <= t);
        if hi == 0 {
            return (0, 0, 0.0);
        }
        if hi > last {
            return (last, last, 0.0);
        }
        let (lo, t0, t1) = (hi - 1, self.times[hi - 1], self.times[hi]);
        (lo, hi, (t - t0) / (t1 - t0))
    }

    #[inline(always)]
    fn row(&self, k: usize) -> &[Quat] {
        &self.rotations[k * self.bones..(k + 1) * self.bones]
    }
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
    /// Where the shift is measured (default: the original's 2.0 .. 6.0 s at 15 Hz).
    pub window: SampleWindow,
    /// Euler (default) or quaternion form.
    pub form: Form,
}

/// A built layer: immutable, readable from any number of threads.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer {
    walk: Arc<LiveWalk>,
    form: Form,
    poses: usize,
    /// Euler form: the window's sample phases in one walk cycle, sorted, with
    /// the first repeated one cycle on at the end (the wrap). Empty in the
    /// quaternion form.
    phases: Vec<f32>,
    /// `(pose * rows + row) * bones + bone`, one row per phase (one in the
    /// quaternion form); each in the identity's hemisphere.
    deltas: Vec<Quat>,
}

impl Layer {
    /// Builds a layer of `poses` (one rotation per bone each, read at t = 0)
    /// on `walk`. Fails for no poses or more than [`MAX_POSES`], poses with
    /// another bone count, and a window the warp refuses.
    pub fn new(walk: Arc<LiveWalk>, poses: &[&Clip], config: LayerConfig) -> Result<Layer> {
        if poses.is_empty() || poses.len() > MAX_POSES {
            return Err(Error::TooLarge { what: format!("{} poses (1 to {MAX_POSES})", poses.len()) });
        }
        let bones = walk.bone_count();
        for p in poses {
            if p.bone_count() != bones {
                return Err(Error::BoneCountMismatch { expected: bones, found: p.bone_count() });
            }
        }
        let w = config.window;
        let schedule = Schedule { walk1: w.start, blend1: w.start, warp: w.end, blend2: w.end };
        let warp_config = WarpConfig { window: w, schedule, method: Method::Shift, ..WarpConfig::default() };
        let (phases, deltas) = match config.form {
            Form::Euler => euler_deltas(&walk, poses, warp_config)?,
            Form::Quaternion => (Vec::new(), quaternion_deltas(&walk, poses, w)?),
        };
        Ok(Layer { walk, form: config.form, poses: poses.len(), phases, deltas })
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
        self.form
    }

    /// The shared walk.
    pub fn walk(&self) -> &Arc<LiveWalk> {
        &self.walk
    }

    /// Bytes this layer holds of its own (the shared walk not counted).
    pub fn bytes(&self) -> usize {
        std::mem::size_of::<Self>() + self.deltas.len() * std::mem::size_of::<Quat>() + self.phases.len() * 4
    }

    /// Every bone at walk time `time` (any finite time: the walk loops) into
    /// `out` (at least [`Layer::bone_count`] long): `weights` holds one
    /// finite weight per pose (0 the walk, 1 the warp, above 1 exaggerates,
    /// below 0 inverts), and `bone_weights`, when given, one per pose and
    /// bone (`pose * bones + bone`), multiplying the pose's weight (a mask:
    /// 0 leaves a bone to the walk). Nothing is allocated; on failure
    /// nothing is written.
    pub fn evaluate(&self, time: f32, weights: &[f32], bone_weights: Option<&[f32]>, out: &mut [Quat]) -> Result<()> {
        if out.len() < self.bone_count() {
            return Err(Error::BufferTooSmall { needed: self.bone_count(), provided: out.len() });
        }
        self.evaluate_each(time, weights, bone_weights, |b, q| out[b] = q)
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
        let time = finite(time, || "time".into())?;
        let bones = self.bone_count();
        if weights.len() != self.poses {
            return Err(Error::CountMismatch { what: "pose weights", expected: self.poses, found: weights.len() });
        }
        for (i, w) in weights.iter().enumerate() {
            finite(*w, || format!("pose {i} weight"))?;
        }
        if let Some(m) = bone_weights {
            if m.len() != self.poses * bones {
                return Err(Error::CountMismatch {
                    what: "bone weights (poses x bones)",
                    expected: self.poses * bones,
                    found: m.len(),
                });
            }
            if let Some(k) = m.iter().position(|w| !w.is_finite()) {
                return Err(Error::NonFinite {
                    what: format!("bone weight {k} (pose {}, bone {})", k / bones, k % bones),
                });
            }
        }
        match bone_weights {
            None => self.run(time, 0..self.poses, write, |i, _| weights[i]),
            Some(m) => self.run(time, 0..self.poses, write, |i, b| weights[i] * m[i * bones + b]),
        }
        Ok(())
    }

    /// As [`Layer::evaluate`] with pose `pose` at weight 1 and every other
    /// at 0 (the same rotations: a pose at weight 0 multiplies by exactly the
    /// identity), at the cost of that one pose: the feet pass's builder reads
    /// each pose alone this way.
    pub fn evaluate_pose(&self, time: f32, pose: usize, out: &mut [Quat]) -> Result<()> {
        let time = finite(time, || "time".into())?;
        if pose >= self.poses {
            return Err(Error::IndexOutOfRange { what: "pose", index: pose, len: self.poses });
        }
        if out.len() < self.bone_count() {
            return Err(Error::BufferTooSmall { needed: self.bone_count(), provided: out.len() });
        }
        self.run(time, pose..pose + 1, |b, q| out[b] = q, |_, _| 1.0);
        Ok(())
    }

    /// The evaluation loop, one per weight source (monomorphised): no
    /// per-bone check or dispatch inside.
    #[inline(always)]
    fn run(
        &self,
        time: f32,
        poses: std::ops::Range<usize>,
        mut write: impl FnMut(usize, Quat),
        weight: impl Fn(usize, usize) -> f32,
    ) {
        let bones = self.walk.bones;
        let (k0, k1, fk) = self.walk.bracket(time);
        let (a0, a1) = (self.walk.row(k0), self.walk.row(k1));
        // One normalisation per bone, at the end: the norm of a product of
        // quaternions is the product of their norms, so normalising the
        // walk's LERP and each delta^w first would give the same rotation.
        match self.form {
            Form::Quaternion => {
                for b in 0..bones {
                    let mut q = lerp(a0[b], a1[b], fk);
                    for i in poses.clone() {
                        q *= pow_unnormalised(self.deltas[i * bones + b], weight(i, b));
                    }
                    write(b, q.normalize());
                }
            }
            Form::Euler => {
                let rows = self.phases.len();
                let (j0, j1, fj) = self.phase_bracket(time);
                for b in 0..bones {
                    let mut q = lerp(a0[b], a1[b], fk);
                    for i in poses.clone() {
                        let base = i * rows * bones;
                        let d = lerp(self.deltas[base + j0 * bones + b], self.deltas[base + j1 * bones + b], fj);
                        q *= pow_unnormalised(d, weight(i, b));
                    }
                    write(b, q.normalize());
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

/// LERP of two keys already in one hemisphere (normalised by the caller).
#[inline(always)]
fn lerp(a: Quat, b: Quat, f: f32) -> Quat {
    a + (b - a) * f
}

/// `d^w` before normalisation: the LERP from the identity (see the module docs).
#[inline(always)]
fn pow_unnormalised(d: Quat, w: f32) -> Quat {
    Quat::IDENTITY + (d - Quat::IDENTITY) * w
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
    for pose in poses {
        let warp = Warping::new(clip, pose, config)?;
        let (src, res) = (warp.source().bank(), warp.result().bank());
        for &(_, k) in order.iter().chain(std::iter::once(&order[0])) {
            for b in 0..bones {
                let s = src.bone_rotations(b)[k];
                let w = res.bone_rotations(b)[k];
                deltas.push(near_identity(s.inverse() * w));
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
