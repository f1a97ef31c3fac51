//! Live gait blending (issue #28): two or more locomotion cycles (a walk,
//! a run, any a user brings) aligned once, then blended per frame in step at
//! any speed between them, the feet planted after the blend ([`GaitSet::plant_in`]).
//!
//! Alignment, at build: each cycle's sync markers are where each foot lands
//! (the feet pass's contacts; where a cycle never plants a foot, where each
//! thigh swings furthest); every cycle is timed from its first leg's
//! marker, and between markers the time-warp DP of thesis 6.5
//! ([`crate::timewarp::warp`]) aligns the first leg's thigh with the
//! first (slowest) cycle's, so each cycle has one time map from the gait's
//! phase to its own time. Blending two cycles frame for frame at the same
//! share of their durations cancels their swings (thesis 6.5); in step it
//! keeps them.
//!
//! Per frame: a speed gives blend weights ([`GaitSet::weights_for_speed`]),
//! the weights a cycle duration ([`GaitSet::duration`]), the phase advances
//! by the frame's time over it ([`GaitSet::advance`]), and
//! [`GaitSet::evaluate`] writes the blended rotations into the caller's
//! buffer (no allocation).

use glam::{Quat, Vec3};

use crate::clip::Clip;
use crate::error::{Error, Result, finite};
use crate::euler::{Channel, Signals};
use crate::feet::ik::TwoBoneIk;
use crate::feet::{Feet, FeetConfig, FeetContext, Leg, MAX_LEGS};
use crate::layer::{Layer, apply_additive};
use crate::morph::MorphData;
use crate::sample::SampleWindow;
use crate::skeleton::{ModelTransform, Skeleton};
use crate::timewarp::{WorkParams, warp};

mod plant;

pub use plant::GaitLocks;
use plant::PhaseContact;

/// Samples of the gait's phase in each cycle's time map.
const PHASES: usize = 256;

/// The rate (samples a second) at which the cycles' channels are sampled for
/// the alignment.
const ALIGN_RATE: f32 = 60.0;

/// The most cycles a gait set holds.
pub const MAX_CYCLES: usize = 8;

/// One cycle of a gait set: the clip, its speed and its time map.
#[derive(Debug, Clone)]
struct Cycle {
    clip: Clip,
    duration: f32,
    speed: f32,
    /// The cycle's time (from its first marker) at each of the gait's
    /// [`PHASES`] + 1 phase samples: non-decreasing, from 0 to `duration`.
    times: Vec<f32>,
    /// The clip's time of its first marker.
    offset: f32,
}

/// Two or more locomotion cycles on one skeleton, aligned for blending in
/// step. Read-only after build: any number of threads may evaluate it.
#[derive(Debug, Clone)]
pub struct GaitSet {
    cycles: Vec<Cycle>,
    bones: usize,
    skeleton: Skeleton,
    legs: Vec<Leg>,
    direction: Vec3,
    /// The slowest cycle's feet: the pass after the blend runs on its
    /// floors, reach and knee directions, with the blend's contacts.
    feet: Feet,
    /// A context for it, cloned into each [`GaitContext`].
    feet_context: FeetContext,
    /// Per cycle, per leg: its contact in the gait's phase (none where the
    /// cycle never plants that leg).
    contacts: Vec<Vec<Option<PhaseContact>>>,
    /// The feet pass's ramp (seconds).
    ramp: f32,
    /// The first leg's length (thigh and calf).
    leg_length: f32,
    /// Per cycle, per leg: its ankle's height at [`HEIGHTS`] + 1 phases of
    /// the gait (the last the first again), where a planted foot of the
    /// blend stands whatever a style does to its legs.
    heights: Vec<Vec<Vec<f32>>>,
}

/// Samples of the gait's phase in each cycle's ankle heights.
const HEIGHTS: usize = 128;

impl GaitSet {
    /// Builds a gait set from `cycles` (each one loop of an in-place or
    /// travelling locomotion clip on `skeleton`, legs found by name),
    /// ordered by speed. Fails for fewer than two cycles or more than
    /// [`MAX_CYCLES`], a clip of another bone count, a skeleton without two
    /// legs, a cycle whose feet land in another order than the first's, or
    /// two cycles of the same speed.
    pub fn new(skeleton: &Skeleton, cycles: &[&Clip]) -> Result<GaitSet> {
        if cycles.len() < 2 || cycles.len() > MAX_CYCLES {
            return Err(Error::TooLarge {
                what: format!("a gait set of {} cycles (two to {MAX_CYCLES})", cycles.len()),
            });
        }
        let legs = Leg::find(skeleton);
        if legs.len() < 2 {
            return Err(Error::UnknownName {
                name: "two legs for the gait's sync markers (none found by name)".into(),
            });
        }
        let leg_length = {
            let o = skeleton.offsets();
            o[legs[0].knee].length() + o[legs[0].ankle].length()
        };
        let config = FeetConfig::for_leg_length(leg_length);
        let mut built = Vec::with_capacity(cycles.len());
        for clip in cycles {
            if clip.bone_count() != skeleton.bone_count() {
                return Err(Error::BoneCountMismatch { expected: skeleton.bone_count(), found: clip.bone_count() });
            }
            let feet = Feet::new(skeleton, clip, &legs, config)?;
            let duration = clip.duration();
            let travel = {
                let p = |t: f32| clip.position(0, t).ok().flatten().unwrap_or(Vec3::ZERO);
                (p(duration) - p(0.0)) * Vec3::new(1.0, 0.0, 1.0)
            };
            // in place: the speed the feet pass measures; else the root's travel
            let velocity = if feet.root_velocity() != Vec3::ZERO { feet.root_velocity() } else { travel / duration };
            built.push((*clip, duration, velocity, signals(clip, duration)?, feet));
        }
        built.sort_by(|a, b| a.2.length().total_cmp(&b.2.length()));
        for pair in built.windows(2) {
            let (a, b) = (pair[0].2.length(), pair[1].2.length());
            if b - a <= 1e-3 * b.max(1e-6) {
                return Err(Error::InvalidWeight { what: "gait cycles of the same speed".into(), value: a });
            }
        }
        let all: Vec<Signals> = built.iter().map(|b| b.3.clone()).collect();
        let contact_times: Vec<plant::CycleContacts> = built
            .iter()
            .map(|b| {
                ((0..legs.len()).map(|l| b.4.contacts(l).iter().map(|c| (c.start, c.end)).collect()).collect(), b.1)
            })
            .collect();
        let ch = main_channel(&all, legs[0].hip);
        // the sync markers: where each of the first two legs lands (its
        // longest contact's start) in every cycle; where a cycle never
        // plants one of them, where each thigh swings furthest instead
        let landings: Option<Vec<Vec<f32>>> = built.iter().map(|b| landing_markers(&b.4, b.1)).collect();
        let marks: Vec<Vec<f32>> =
            landings.unwrap_or_else(|| built.iter().map(|b| markers(&b.3, b.1, &legs[..2], ch)).collect());
        // the first (slowest) cycle is the reference: its markers, relative
        // to its first, are the gait's
        let (_, ref_duration, _, ref_signals, _) = &built[0];
        let mut out = Vec::with_capacity(built.len());
        let direction = built[0].2.try_normalize().unwrap_or(Vec3::Z);
        for (k, (clip, duration, velocity, sig, _)) in built.iter().enumerate() {
            let times = if k == 0 {
                (0..=PHASES).map(|i| i as f32 / PHASES as f32 * duration).collect()
            } else {
                time_map(
                    (legs[0].hip, ch),
                    (ref_signals, *ref_duration, &marks[0]),
                    (sig, *duration, &marks[k]),
                    &WorkParams::default(),
                )?
            };
            let (clip, duration, speed) = (Clip::clone(clip), *duration, velocity.length());
            out.push(Cycle { clip, duration, speed, times, offset: marks[k][0] });
        }
        let contacts = plant::phase_contacts(&contact_times, |k, t| out[k].phase_at(t));
        let mut heights = Vec::with_capacity(out.len());
        {
            let n = skeleton.bone_count();
            let mut rot = vec![Quat::IDENTITY; n];
            let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
            for c in &out {
                let mut per_leg = vec![Vec::with_capacity(HEIGHTS + 1); legs.len()];
                for k in 0..=HEIGHTS {
                    let t = c.time_at(k as f32 / HEIGHTS as f32);
                    c.clip.rotations(t, &mut rot)?;
                    skeleton.compose_by(|b| rot[b], c.clip.position(0, t)?, &mut model)?;
                    for (h, leg) in per_leg.iter_mut().zip(&legs) {
                        h.push(model[leg.ankle].position.y);
                    }
                }
                heights.push(per_leg);
            }
        }
        let feet = built.swap_remove(0).4;
        let feet_context = feet.context()?;
        Ok(GaitSet {
            cycles: out,
            bones: skeleton.bone_count(),
            skeleton: skeleton.clone(),
            legs,
            direction,
            feet,
            feet_context,
            contacts,
            ramp: config.ramp,
            leg_length,
            heights,
        })
    }

    /// The slowest cycle's unit direction of travel in model space (+z for
    /// a cycle that neither travels nor plants a foot): where a body moving
    /// at the gait's speed goes, and the `ahead` of stride warping.
    pub fn direction(&self) -> Vec3 {
        self.direction
    }

    /// How many bones each cycle has (the length of an output slice).
    pub fn bone_count(&self) -> usize {
        self.bones
    }

    /// How many cycles the set holds (the length of a weights slice).
    pub fn cycle_count(&self) -> usize {
        self.cycles.len()
    }

    /// Each cycle's speed (skeleton units a second), slowest first: the
    /// order of the weights.
    pub fn speeds(&self) -> impl Iterator<Item = f32> + '_ {
        self.cycles.iter().map(|c| c.speed)
    }

    /// The blend weights for `speed` into `out` (one per cycle): the two
    /// cycles either side of it, weighted so the blended stride over the
    /// blended duration is `speed` ([`GaitSet::speed`]); below the slowest
    /// the slowest alone, above the fastest the fastest alone. Returns the
    /// duration of the blended cycle. Fails for a non-finite speed or a
    /// slice of another length.
    pub fn weights_for_speed(&self, speed: f32, out: &mut [f32]) -> Result<f32> {
        finite(speed, || "gait speed".into())?;
        if out.len() != self.cycles.len() {
            return Err(Error::CountMismatch { what: "gait weights", expected: self.cycles.len(), found: out.len() });
        }
        out.fill(0.0);
        let last = self.cycles.len() - 1;
        let upper = self.cycles.iter().position(|c| c.speed >= speed).unwrap_or(last + 1);
        if upper == 0 {
            out[0] = 1.0;
        } else if upper > last {
            out[last] = 1.0;
        } else {
            // speed = ((1 - w) s0 d0 + w s1 d1) / ((1 - w) d0 + w d1), for w
            let (c0, c1) = (&self.cycles[upper - 1], &self.cycles[upper]);
            let (s0, d0, s1, d1) = (c0.speed, c0.duration, c1.speed, c1.duration);
            let w = (d0 * (speed - s0) / (d1 * (s1 - speed) + d0 * (speed - s0))).clamp(0.0, 1.0);
            out[upper - 1] = 1.0 - w;
            out[upper] = w;
        }
        self.duration(out)
    }

    /// The duration of the cycle the weights blend (the weighted mean of the
    /// cycles' durations). Fails for weights of another count, not finite,
    /// negative or summing to 0.
    pub fn duration(&self, weights: &[f32]) -> Result<f32> {
        let sum = self.check_weights(weights)?;
        Ok(weights.iter().zip(&self.cycles).map(|(w, c)| w * c.duration).sum::<f32>() / sum)
    }

    /// The speed the weights blend: the blended stride (each cycle's speed
    /// times its duration) over the blended duration, the speed at which
    /// the blend's planted feet move back under the body.
    pub fn speed(&self, weights: &[f32]) -> Result<f32> {
        let sum = self.check_weights(weights)?;
        let stride: f32 = weights.iter().zip(&self.cycles).map(|(w, c)| w * c.speed * c.duration).sum();
        Ok(stride / sum / self.duration(weights)?)
    }

    /// The gait's phase (in [0, 1)) `dt` seconds after `phase` at these
    /// weights: the phase moves at one cycle per [`GaitSet::duration`].
    pub fn advance(&self, phase: f32, dt: f32, weights: &[f32]) -> Result<f32> {
        finite(phase, || "gait phase".into())?;
        finite(dt, || "gait time step".into())?;
        let d = self.duration(weights)?;
        Ok((phase + dt / d).rem_euclid(1.0))
    }

    /// The time in cycle `cycle`'s clip at the gait's `phase` (any finite
    /// value; whole cycles wrap).
    pub fn cycle_time(&self, cycle: usize, phase: f32) -> Result<f32> {
        finite(phase, || "gait phase".into())?;
        let c = self.cycles.get(cycle).ok_or(Error::IndexOutOfRange {
            what: "gait cycle",
            index: cycle,
            len: self.cycles.len(),
        })?;
        Ok(c.time_at(phase))
    }

    /// The root bone's translation at the gait's `phase`, blended by
    /// `weights` as the rotations are (each cycle at its own time), or
    /// `None` where no cycle keys it. For in-place cycles: the bounce and sway.
    pub fn root_position(&self, phase: f32, weights: &[f32]) -> Result<Option<Vec3>> {
        finite(phase, || "gait phase".into())?;
        let sum = self.check_weights(weights)?;
        let mut out: Option<Vec3> = None;
        for (c, &w) in self.cycles.iter().zip(weights) {
            if w == 0.0 {
                continue;
            }
            if let Some(p) = c.clip.position(0, c.time_at(phase))? {
                *out.get_or_insert(Vec3::ZERO) += p * (w / sum);
            }
        }
        Ok(out)
    }

    /// The buffers [`GaitSet::evaluate_in`] works in, sized for this set
    /// (one per thread that evaluates).
    pub fn context(&self) -> GaitContext {
        let bones = self.bones;
        GaitContext {
            cycle: vec![Quat::IDENTITY; bones],
            sum: vec![Quat::IDENTITY; bones],
            model: vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; bones],
            feet: self.feet_context.clone(),
        }
    }

    /// As [`GaitSet::evaluate`] into any rotation type (the C ABI's), in
    /// the buffers of `context` ([`GaitSet::context`]). No allocation.
    pub fn evaluate_in<R: From<Quat>>(
        &self,
        phase: f32,
        weights: &[f32],
        context: &mut GaitContext,
        out: &mut [R],
    ) -> Result<()> {
        if out.len() != self.bones {
            return Err(Error::CountMismatch { what: "gait output rotations", expected: self.bones, found: out.len() });
        }
        let GaitContext { cycle, sum, .. } = context;
        self.evaluate(phase, weights, cycle, sum)?;
        for (o, q) in out.iter_mut().zip(sum.iter()) {
            *o = R::from(*q);
        }
        Ok(())
    }

    /// One character's locomotion frame in one call (the job an engine runs
    /// per character): the weights for `frame.speed`, the blend at
    /// `frame.phase`, the style layer on top as an additive at the slowest
    /// cycle's time (when given: a layer built on that cycle), where the
    /// speed is outside the cycles' the stride warped (each leg by its
    /// [`GaitSet::stance`]) and the cadence quickened or slowed
    /// ([`cadence_and_stride`] of the speed over the blend's own), into
    /// `out` (one per bone); then the phase advanced by `frame.dt` at that
    /// cadence. Nothing is written to `out` on an error. The feet pass goes
    /// after, at the slowest cycle's time
    /// ([`GaitSet::cycle_time`]). No allocation.
    pub fn frame_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        frame: &GaitFrame<'_>,
        context: &mut GaitContext,
        locks: Option<&mut GaitLocks>,
        out: &mut [R],
    ) -> Result<GaitFrameOut> {
        if out.len() != self.bones {
            return Err(Error::CountMismatch { what: "gait output rotations", expected: self.bones, found: out.len() });
        }
        finite(frame.dt, || "gait time step".into())?;
        let n = self.cycles.len();
        let mut weights = [0.0f32; MAX_CYCLES];
        self.weights_for_speed(frame.speed, &mut weights[..n])?;
        let natural = self.speed(&weights[..n])?;
        let wanted = frame.speed / natural.max(f32::MIN_POSITIVE);
        let (rate, scale) = cadence_and_stride(wanted);
        let GaitContext { cycle, sum, model, feet } = context;
        self.evaluate(frame.phase, &weights[..n], cycle, sum)?;
        let mut root = self.root_position(frame.phase, &weights[..n])?;
        if let Some((layer, style_weights)) = frame.style {
            if layer.bone_count() != self.bones {
                return Err(Error::BoneCountMismatch { expected: self.bones, found: layer.bone_count() });
            }
            let t = self.cycle_time(0, frame.phase)?;
            layer.evaluate_additive(t, style_weights, None, cycle)?;
            apply_additive(sum, &cycle[..self.bones])?;
        }
        if scale != 1.0 {
            // planted feet by the whole scale, swinging ones not (scaled,
            // a run's foot kicked back behind the pelvis is out of reach: the
            // IK straightens the knee the run bends and bends it back within
            // frames); eased between them in the swing
            let duration = self.duration(&weights[..n])?;
            let mut scales = [1.0f32; MAX_LEGS];
            for (l, s) in scales.iter_mut().enumerate().take(self.legs.len()) {
                *s = 1.0 + (scale - 1.0) * self.stance_weight(l, frame.phase.rem_euclid(1.0), &weights[..n], duration);
            }
            stride_warp_legs(&self.skeleton, &self.legs, frame.ahead, &scales, sum, root, model)?;
        }
        if let Some(locks) = locks {
            // the ground under the character by the next frame
            let moved = -frame.ahead * (frame.speed * frame.dt);
            let mut r = root.unwrap_or(self.skeleton.offsets()[0]);
            self.plant(feet, frame.phase, &weights[..n], moved, locks, sum, &mut r)?;
            root = Some(r);
        }
        // (the cadence: the phase at `rate` times the blend's own)
        let next_phase = self.advance(frame.phase, frame.dt * rate, &weights[..n])?;
        for (o, q) in out.iter_mut().zip(sum.iter()) {
            *o = R::from(*q);
        }
        Ok(GaitFrameOut { next_phase, weights, root, scale, rate })
    }

    /// [`stride_warp`] on the set's skeleton and legs (found by name at
    /// build), in the buffers of `context`, for rotations of any type (the
    /// C ABI's). On an error `rotations` are as they were. No allocation.
    pub fn stride_warp_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ahead: Vec3,
        scale: f32,
        context: &mut GaitContext,
        rotations: &mut [R],
        root: Option<Vec3>,
    ) -> Result<()> {
        self.stride_warp_legs_in(ahead, &[scale; MAX_LEGS][..self.legs.len().min(MAX_LEGS)], context, rotations, root)
    }

    /// As [`GaitSet::stride_warp_in`], leg `l` by `scales[l]` (one per leg
    /// of the set, [`stride_warp_legs`]): an engine composing the frame
    /// itself warps as [`GaitSet::frame_in`] does with each leg's
    /// `1 + (scale - 1) * stance` ([`GaitSet::stance`]).
    pub fn stride_warp_legs_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ahead: Vec3,
        scales: &[f32],
        context: &mut GaitContext,
        rotations: &mut [R],
        root: Option<Vec3>,
    ) -> Result<()> {
        if rotations.len() != self.bones {
            return Err(Error::CountMismatch {
                what: "stride rotations",
                expected: self.bones,
                found: rotations.len(),
            });
        }
        if scales.len() != self.legs.len() {
            return Err(Error::CountMismatch {
                what: "stride scales (one per leg)",
                expected: self.legs.len(),
                found: scales.len(),
            });
        }
        let GaitContext { cycle, model, .. } = context;
        if cycle.len() != self.bones {
            return Err(Error::CountMismatch { what: "gait context", expected: self.bones, found: cycle.len() });
        }
        for (c, r) in cycle.iter_mut().zip(rotations.iter()) {
            *c = (*r).into();
        }
        stride_warp_legs(&self.skeleton, &self.legs, ahead, scales, cycle, root, model)?;
        for (r, c) in rotations.iter_mut().zip(cycle.iter()) {
            *r = R::from(*c);
        }
        Ok(())
    }

    /// The blended rotations at the gait's `phase` into `out` (one per bone):
    /// each cycle at its own time for that phase, blended by `weights`
    /// (normalised; a cycle at weight 0 is not read). `scratch` holds one
    /// cycle's rotations (one per bone). No allocation.
    pub fn evaluate(&self, phase: f32, weights: &[f32], scratch: &mut [Quat], out: &mut [Quat]) -> Result<()> {
        finite(phase, || "gait phase".into())?;
        let sum = self.check_weights(weights)?;
        for (what, len) in [("gait output rotations", out.len()), ("gait scratch rotations", scratch.len())] {
            if len != self.bones {
                return Err(Error::CountMismatch { what, expected: self.bones, found: len });
            }
        }
        let mut first = true;
        for (c, &w) in self.cycles.iter().zip(weights) {
            if w == 0.0 {
                continue;
            }
            c.clip.rotations(c.time_at(phase), scratch)?;
            let w = w / sum;
            if first {
                for (o, q) in out.iter_mut().zip(scratch.iter()) {
                    *o = *q * w;
                }
                first = false;
            } else {
                for (o, q) in out.iter_mut().zip(scratch.iter()) {
                    // the same hemisphere as the sum so far
                    let s = if o.dot(*q) < 0.0 { -w } else { w };
                    *o += *q * s;
                }
            }
        }
        for o in out.iter_mut() {
            *o = o.normalize();
        }
        Ok(())
    }

    fn check_weights(&self, weights: &[f32]) -> Result<f32> {
        if weights.len() != self.cycles.len() {
            return Err(Error::CountMismatch {
                what: "gait weights",
                expected: self.cycles.len(),
                found: weights.len(),
            });
        }
        let mut sum = 0.0;
        for &w in weights {
            finite(w, || "gait weight".into())?;
            if w < 0.0 {
                return Err(Error::InvalidWeight { what: "gait weight (at least 0)".into(), value: w });
            }
            sum += w;
        }
        if sum <= 0.0 || !sum.is_finite() {
            return Err(Error::InvalidWeight { what: "gait weights (their sum above 0)".into(), value: sum });
        }
        Ok(sum)
    }
}

/// How [`GaitSet::frame_in`] makes a speed `ratio` times the blend's own
/// where the cycles do not cover it: the cadence (the rate the phase
/// moves on at) and the stride scale ([`stride_warp`]), each the square
/// root of the ratio (clamped to 0.25 to 4), as a runner quickens the step
/// and lengthens it together. Scaling the stride alone asks legs for
/// reaches they do not have (at twice the run's speed, feet twice as far
/// ahead and behind): near full stretch a small change of target turns the
/// knee a lot. Within 1e-4 of 1 (or for a ratio that is not finite): (1, 1).
pub fn cadence_and_stride(ratio: f32) -> (f32, f32) {
    if !ratio.is_finite() || (ratio - 1.0).abs() <= 1e-4 {
        return (1.0, 1.0);
    }
    let r = ratio.clamp(0.25, 4.0).sqrt();
    (r, r)
}

/// Stride warping (#28, 3): the legs of a pose moving at `scale` times the
/// speed its cycle was made for, so a planted foot keeps still in the
/// world: each ankle's offset from the root along `ahead` (the unit
/// direction of travel, in model space) is scaled by `scale` and the leg
/// solved to reach it by two-bone IK (its knee bending as it bends, the
/// foot's orientation kept). `rotations` (local, one per bone) are
/// corrected in place; `root` is the root's translation; `scratch` (one per
/// bone) holds the model transforms. `scale` in [0.5, 2] (the issue's
/// range; a game asking for more should blend another cycle in). No
/// allocation.
pub fn stride_warp(
    skeleton: &Skeleton,
    legs: &[Leg],
    ahead: Vec3,
    scale: f32,
    rotations: &mut [Quat],
    root: Option<Vec3>,
    scratch: &mut [ModelTransform],
) -> Result<()> {
    warp_legs(skeleton, legs, ahead, &[scale], |_| 0, rotations, root, scratch)
}

/// As [`stride_warp`], leg `l` of `legs` by `scales[l]` (each in [0.5, 2];
/// a leg without a scale is left alone): what [`GaitSet::frame_in`] warps
/// by, each leg by its stance ([`GaitSet::stance`]). No allocation.
pub fn stride_warp_legs(
    skeleton: &Skeleton,
    legs: &[Leg],
    ahead: Vec3,
    scales: &[f32],
    rotations: &mut [Quat],
    root: Option<Vec3>,
    scratch: &mut [ModelTransform],
) -> Result<()> {
    warp_legs(skeleton, &legs[..legs.len().min(scales.len())], ahead, scales, |l| l, rotations, root, scratch)
}

/// The stride warp of `legs`, leg `l` by `scales[pick(l)]` (every scale checked).
#[allow(clippy::too_many_arguments)]
fn warp_legs(
    skeleton: &Skeleton,
    legs: &[Leg],
    ahead: Vec3,
    scales: &[f32],
    pick: impl Fn(usize) -> usize,
    rotations: &mut [Quat],
    root: Option<Vec3>,
    scratch: &mut [ModelTransform],
) -> Result<()> {
    for &scale in scales {
        finite(scale, || "stride scale".into())?;
        if !(0.5..=2.0).contains(&scale) {
            return Err(Error::InvalidWeight { what: "stride scale (0.5 to 2)".into(), value: scale });
        }
    }
    if !ahead.is_finite() || (ahead.length() - 1.0).abs() > 1e-3 {
        return Err(Error::NonFinite { what: "stride direction (a unit vector)".into() });
    }
    for (what, len) in [("stride rotations", rotations.len()), ("stride scratch", scratch.len())] {
        if len != skeleton.bone_count() {
            return Err(Error::CountMismatch { what, expected: skeleton.bone_count(), found: len });
        }
    }
    for leg in legs {
        leg.validate(skeleton)?;
    }
    // every rotation of a length the compose can take as a direction (as
    // the feet pass reads them), so nothing is written for a bad one
    for (b, q) in rotations.iter().enumerate() {
        if !q.is_finite() {
            return Err(Error::NonFinite { what: format!("stride rotation {b}") });
        }
        let l2 = q.length_squared();
        if !(1e-18..=1e18).contains(&l2) {
            return Err(Error::ZeroRotation { what: format!("stride rotation {b} (length {})", l2.sqrt()) });
        }
    }
    if root.is_some_and(|r| !r.is_finite()) {
        return Err(Error::NonFinite { what: "stride root".into() });
    }
    skeleton.compose_by(|b| rotations[b].normalize(), root, scratch)?;
    let pelvis = scratch[0].position;
    for (l, leg) in legs.iter().enumerate() {
        let scale = scales[pick(l)];
        let (hip, knee, ankle) = (scratch[leg.hip], scratch[leg.knee], scratch[leg.ankle]);
        let along = (ankle.position - pelvis).dot(ahead);
        let target = ankle.position + ahead * ((scale - 1.0) * along);
        // the soft limit from the leg's own reach where that is further than
        // 95 %: a straight planted leg keeps its ankle's height (a later
        // start bends a landing leg faster: docs/GAIT.md)
        let full = (knee.position - hip.position).length() + (ankle.position - knee.position).length();
        let own = if full > 0.0 { (ankle.position - hip.position).length() / full } else { 1.0 };
        // the knee bends where it bends now (its offset from the hip-ankle
        // line), never backwards and, where the leg is nearly straight and
        // that offset says nothing, forwards: along the direction of travel
        // (the thigh's own direction, the pole before, has no side on a
        // straight leg: the quality corpus's gait counted 10 % more knee
        // frames past #25's knee bounds with it)
        let (kh, ah) = (knee.position - hip.position, ankle.position - hip.position);
        let line = ah.try_normalize().unwrap_or(Vec3::NEG_Y);
        let off = kh - line * kh.dot(line);
        let pole = off + ahead * ((-off.dot(ahead)).max(0.0) + 0.05 * kh.length());
        let ik = TwoBoneIk {
            start: hip.position,
            mid: knee.position,
            end: ankle.position,
            target,
            pole: pole.try_normalize().unwrap_or(ahead),
            soften: own.clamp(0.95, 1.0),
            weight: 1.0,
        };
        let Ok(out) = ik.run() else { continue };
        let thigh = out.start_correction * hip.rotation;
        let calf = out.mid_correction * out.start_correction * knee.rotation;
        let parent = skeleton.parents()[leg.hip].map_or(Quat::IDENTITY, |p| scratch[p].rotation);
        rotations[leg.hip] = (parent.inverse() * thigh).normalize();
        rotations[leg.knee] = (thigh.inverse() * calf).normalize();
        rotations[leg.ankle] = (calf.inverse() * ankle.rotation).normalize();
    }
    Ok(())
}

/// What [`GaitSet::frame_in`] takes: one character's frame.
#[derive(Debug, Clone, Copy)]
pub struct GaitFrame<'a> {
    /// The gait's phase now, in [0, 1) (any finite value wraps).
    pub phase: f32,
    /// Seconds to the next frame: the phase returned is this far on.
    pub dt: f32,
    /// The game's speed (skeleton units a second).
    pub speed: f32,
    /// The unit direction of travel in model space (for stride warping).
    pub ahead: Vec3,
    /// A style layer built on the slowest cycle and its weights, or `None`.
    pub style: Option<(&'a Layer, &'a [f32])>,
}

/// What [`GaitSet::frame_in`] gives besides the rotations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitFrameOut {
    /// The phase `dt` later (the next frame's).
    pub next_phase: f32,
    /// The blend's weights, slowest first (the first [`GaitSet::cycle_count`] used).
    pub weights: [f32; MAX_CYCLES],
    /// The root's translation, blended (`None` where no cycle keys it).
    pub root: Option<Vec3>,
    /// The stride scale applied to planted feet (1 within the cycles' speeds;
    /// each leg by its [`GaitSet::stance`]).
    pub scale: f32,
    /// The cadence: the phase moved on at this times the blend's own rate
    /// (1 within the cycles' speeds; see [`cadence_and_stride`]).
    pub rate: f32,
}

/// The buffers one gait evaluation works in ([`GaitSet::context`]).
#[derive(Debug, Clone)]
pub struct GaitContext {
    cycle: Vec<Quat>,
    sum: Vec<Quat>,
    model: Vec<ModelTransform>,
    feet: FeetContext,
}

impl Cycle {
    /// The clip's time at the gait's `phase`.
    fn time_at(&self, phase: f32) -> f32 {
        let u = phase.rem_euclid(1.0) * PHASES as f32;
        let i = (u as usize).min(PHASES - 1);
        let f = u - i as f32;
        let t = self.times[i] + (self.times[i + 1] - self.times[i]) * f;
        (self.offset + t).rem_euclid(self.duration)
    }

    /// The gait's phase at the clip's time `t` (the inverse of
    /// [`Cycle::time_at`]; where the map holds still, its first phase).
    fn phase_at(&self, t: f32) -> f32 {
        let rel = (t - self.offset).rem_euclid(self.duration);
        let i = self.times.partition_point(|&x| x <= rel).clamp(1, PHASES) - 1;
        let span = self.times[i + 1] - self.times[i];
        let f = if span > 0.0 { ((rel - self.times[i]) / span).clamp(0.0, 1.0) } else { 0.0 };
        ((i as f32 + f) / PHASES as f32).rem_euclid(1.0)
    }
}

/// The cycle's sync markers from its feet: for each of the first two legs
/// the start of its longest contact (where the foot lands), or `None` where
/// the cycle never plants one of them.
fn landing_markers(feet: &Feet, duration: f32) -> Option<Vec<f32>> {
    (0..2)
        .map(|l| {
            feet.contacts(l)
                .iter()
                .max_by(|a, b| {
                    (a.end - a.start).rem_euclid(duration).total_cmp(&(b.end - b.start).rem_euclid(duration))
                })
                .map(|c| c.start)
        })
        .collect()
}

/// The cycle's sync markers where its feet give none: one time per leg, in
/// leg order, where its thigh swings furthest (the maximum of channel `ch` of the thigh, the
/// channel that moves most): where the foot reaches out to land.
fn markers(signals: &Signals, duration: f32, legs: &[Leg], ch: Channel) -> Vec<f32> {
    legs.iter()
        .map(|leg| {
            let v = signals.channel(leg.hip, ch);
            let n = v.len() - 1; // the last sample is the first's time again
            let k = (0..n).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap_or(0);
            k as f32 * duration / n as f32
        })
        .collect()
}

/// The channel of `thigh` that moves most over all `cycles`' signals.
fn main_channel(cycles: &[Signals], thigh: usize) -> Channel {
    let var = |v: &[f32]| {
        let m = v.iter().sum::<f32>() / v.len() as f32;
        v.iter().map(|x| (x - m) * (x - m)).sum::<f32>()
    };
    let total = |c: Channel| cycles.iter().map(|s| var(s.channel(thigh, c))).sum::<f32>();
    Channel::ALL.into_iter().max_by(|&a, &b| total(a).total_cmp(&total(b))).unwrap_or(Channel::Pitch)
}

/// The clip's channels over one cycle at [`ALIGN_RATE`].
fn signals(clip: &Clip, duration: f32) -> Result<Signals> {
    let window = SampleWindow { start: 0.0, end: duration, rate: ALIGN_RATE };
    Ok(MorphData::from_clip(clip, window)?.signals().clone())
}

/// A channel's value at cycle time `t` (wrapping), linearly between samples.
fn value_at(v: &[f32], duration: f32, t: f32) -> f32 {
    let n = v.len() - 1; // the last sample is the cycle's end, the first's time again
    let u = t.rem_euclid(duration) / duration * n as f32;
    let i = (u as usize).min(n - 1);
    let f = u - i as f32;
    v[i] + (v[i + 1] - v[i]) * f
}

/// The time map of cycle `c` onto the reference `r`: at each of the gait's
/// phase samples, `c`'s time (from its first marker). Markers first (each
/// marker of `r` maps to `c`'s), then the DP between them.
fn time_map(
    thigh: (usize, Channel),
    r: (&Signals, f32, &[f32]),
    c: (&Signals, f32, &[f32]),
    params: &WorkParams,
) -> Result<Vec<f32>> {
    let (rs, rd, rm) = r;
    let (cs, cd, cm) = c;
    let (bone, ch) = thigh;
    let (rv, cv) = (rs.channel(bone, ch), cs.channel(bone, ch));
    // markers relative to the first, increasing; the cycle's end closes the loop
    let rel = |m: &[f32], d: f32| -> Vec<f32> {
        let mut v: Vec<f32> = m.iter().map(|&t| (t - m[0]).rem_euclid(d)).collect();
        v.push(d);
        v
    };
    let (ra, ca) = (rel(rm, rd), rel(cm, cd));
    for w in [&ra, &ca] {
        if w.windows(2).any(|p| p[1] <= p[0]) {
            return Err(Error::InvalidHierarchy {
                bone: 0,
                reason: "gait cycles whose feet land in different orders (or at once)".into(),
            });
        }
    }
    // per segment: both sides sampled alike, the DP's path, then for each of
    // the reference's samples the mean of the cycle's samples it meets
    let mut seg_maps: Vec<Vec<f32>> = Vec::with_capacity(ra.len() - 1);
    for k in 0..ra.len() - 1 {
        let (r0, r1, c0, c1) = (ra[k], ra[k + 1], ca[k], ca[k + 1]);
        let s = (((r1 - r0) * ALIGN_RATE) as usize).max(8);
        let sample = |v: &[f32], d: f32, off: f32, a: f32, b: f32| -> Vec<f32> {
            (0..s).map(|i| value_at(v, d, off + a + (b - a) * i as f32 / (s - 1) as f32)).collect()
        };
        let target = sample(rv, rd, rm[0], r0, r1);
        let source = sample(cv, cd, cm[0], c0, c1);
        let path = warp(&target, &source, (r1 - r0) / (s - 1) as f32, params)?.path;
        let (mut sum, mut count) = (vec![0.0f32; s], vec![0u32; s]);
        for (i, j) in path {
            sum[i] += j as f32;
            count[i] += 1;
        }
        let map: Vec<f32> =
            sum.iter().zip(&count).map(|(&x, &n)| c0 + (c1 - c0) * (x / n.max(1) as f32) / (s - 1) as f32).collect();
        seg_maps.push(map);
    }
    let mut times = Vec::with_capacity(PHASES + 1);
    for i in 0..=PHASES {
        let tr = i as f32 / PHASES as f32 * rd;
        let k = ra.partition_point(|&m| m <= tr).clamp(1, ra.len() - 1) - 1;
        let map = &seg_maps[k];
        let u = ((tr - ra[k]) / (ra[k + 1] - ra[k])).clamp(0.0, 1.0) * (map.len() - 1) as f32;
        let j = (u as usize).min(map.len() - 2);
        let f = u - j as f32;
        times.push(map[j] + (map[j + 1] - map[j]) * f);
    }
    // exact ends and never backwards
    times[0] = 0.0;
    times[PHASES] = cd;
    for i in 1..=PHASES {
        times[i] = times[i].max(times[i - 1]);
    }
    Ok(times)
}
