//! The per-frame calls in one shape, ozz-animation's jobs: a plain struct
//! of inputs and outputs, [`validate`](LayerJob::validate) and
//! [`run`](LayerJob::run), the caller's buffers and scratch, nothing
//! allocated, any thread (each job its own outputs and context).

use glam::{Quat, Vec3};

use crate::error::{Error, Result, finite};
use crate::feet::{Feet, FeetContext, FootLocks, Ground};
use crate::layer::Layer;

/// When a layer is evaluated: a walk time (seconds, looping) or a phase of
/// the walk's cycle in [0, 1) (an engine's own clock, at the cycle's
/// precision however long it has run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum At {
    /// Walk time, seconds.
    Time(f32),
    /// Phase of the walk's cycle.
    Phase(f32),
}

/// A live layer's evaluation for one character and frame.
#[derive(Debug)]
pub struct LayerJob<'a> {
    /// The layer.
    pub layer: &'a Layer,
    /// When.
    pub at: At,
    /// One weight per pose.
    pub weights: &'a [f32],
    /// Per pose and bone (`pose * bones + bone`), multiplying the weights; `None` for none.
    pub bone_weights: Option<&'a [f32]>,
    /// The additive pose ([`Layer::evaluate_additive`]) instead of the whole one.
    pub additive: bool,
    /// One rotation per bone, written by [`LayerJob::run`].
    pub output: &'a mut [Quat],
}

impl LayerJob<'_> {
    /// Every input as the layer takes it: a finite time or phase, one
    /// weight per pose, bone weights of pose count x bone count, all
    /// finite; an output of at least the bone count.
    pub fn validate(&self) -> Result<()> {
        Self::check_inputs(self.layer, self.at, self.weights, self.bone_weights)?;
        if self.output.len() < self.layer.bone_count() {
            return Err(Error::BufferTooSmall { needed: self.layer.bone_count(), provided: self.output.len() });
        }
        Ok(())
    }

    /// The checks of [`LayerJob::validate`] but the output's: for callers
    /// that hold their output elsewhere (the C ABI's job).
    pub fn check_inputs(l: &Layer, at: At, weights: &[f32], bone_weights: Option<&[f32]>) -> Result<()> {
        match at {
            At::Time(t) => finite(t, || "time".into())?,
            At::Phase(p) => finite(p, || "phase".into())?,
        };
        if weights.len() != l.pose_count() {
            return Err(Error::CountMismatch { what: "pose weights", expected: l.pose_count(), found: weights.len() });
        }
        if let Some((i, w)) = weights.iter().enumerate().find(|(_, w)| !w.is_finite()) {
            return Err(Error::NonFinite { what: format!("pose {i} weight ({w})") });
        }
        if let Some(m) = bone_weights {
            let n = l.pose_count() * l.bone_count();
            if m.len() != n {
                return Err(Error::CountMismatch { what: "bone weights (poses x bones)", expected: n, found: m.len() });
            }
            if let Some(k) = m.iter().position(|w| !w.is_finite()) {
                return Err(Error::NonFinite { what: format!("bone weight {k}") });
            }
        }
        Ok(())
    }

    /// The walk time `at` names (a phase's time on the layer's cycle).
    pub fn time(layer: &Layer, at: At) -> Result<f32> {
        match at {
            At::Time(t) => finite(t, || "time".into()),
            At::Phase(p) => layer.time_of_phase(p),
        }
    }

    /// Validates, then evaluates into `output` (nothing written on failure).
    pub fn run(&mut self) -> Result<()> {
        self.validate()?;
        let time = Self::time(self.layer, self.at)?;
        if self.additive {
            self.layer.evaluate_additive(time, self.weights, self.bone_weights, self.output)
        } else {
            self.layer.evaluate(time, self.weights, self.bone_weights, self.output)
        }
    }
}

/// The feet pass for one character and frame, in the caller's context.
#[derive(Debug)]
pub struct FeetJob<'a> {
    /// The feet.
    pub feet: &'a Feet,
    /// The caller's buffers ([`Feet::context`]), one per thread.
    pub context: &'a mut FeetContext,
    /// Walk time (seconds, looping).
    pub time: f32,
    /// The layer's weights (one per pose with a layer's footing).
    pub weights: &'a [f32],
    /// The engine's ground under each leg, or `None` for the walk's floor.
    pub ground: Option<&'a [Ground]>,
    /// Every bone's local rotation, corrected in place by [`FeetJob::run`].
    pub rotations: &'a mut [Quat],
    /// The root bone's translation, corrected in place.
    pub root: &'a mut Vec3,
    /// The character's locks, kept from frame to frame ([`Feet::apply_held`]),
    /// or `None` for the stateless pass.
    pub locks: Option<&'a mut FootLocks>,
}

impl FeetJob<'_> {
    /// The inputs the pass checks before it writes anything: a finite time,
    /// the weights, one rotation per bone, a finite root, a context of these
    /// feet's sizes, one ground per leg when given.
    pub fn validate(&self) -> Result<()> {
        Self::check_inputs(
            self.feet,
            self.context,
            self.time,
            self.weights,
            self.ground,
            self.rotations.len(),
            *self.root,
        )
    }

    /// The checks of [`FeetJob::validate`] on the parts, for callers that
    /// hold the rotations in another type (the C ABI's job): `rotations` is
    /// their count.
    pub fn check_inputs(
        feet: &Feet,
        context: &FeetContext,
        time: f32,
        weights: &[f32],
        ground: Option<&[Ground]>,
        rotations: usize,
        root: Vec3,
    ) -> Result<()> {
        finite(time, || "time".into())?;
        if let Some((i, w)) = weights.iter().enumerate().find(|(_, w)| !w.is_finite()) {
            return Err(Error::NonFinite { what: format!("weight {i} ({w})") });
        }
        let n = feet.skeleton().bone_count();
        if rotations != n {
            return Err(Error::BoneCountMismatch { expected: n, found: rotations });
        }
        if !root.is_finite() {
            return Err(Error::NonFinite { what: "root".into() });
        }
        let legs = feet.legs().len();
        if context.states().len() != legs {
            return Err(Error::CountMismatch {
                what: "feet context legs",
                expected: legs,
                found: context.states().len(),
            });
        }
        if let Some(g) = ground
            && g.len() != legs
        {
            return Err(Error::CountMismatch { what: "grounds (one per leg)", expected: legs, found: g.len() });
        }
        Ok(())
    }

    /// Validates, then runs the pass (nothing written on failure; the
    /// pass's own checks, of rotations of zero length or a root far from
    /// the walk's, too). [`FeetContext::states`] and
    /// [`FeetContext::pelvis_drop`] then say what it did.
    pub fn run(&mut self) -> Result<()> {
        self.validate()?;
        let locks = self.locks.as_deref_mut();
        self.feet.apply_options_in(self.context, self.time, self.weights, self.ground, locks, self.rotations, self.root)
    }
}
