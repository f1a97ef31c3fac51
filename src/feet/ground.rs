//! The engine's ground: the pass on slopes, steps and bumps the engine
//! knows and the walk does not. Per frame the engine asks where each foot
//! will be ([`Feet::probe`]), looks the ground up there (a ray, a height
//! field), and gives it back ([`Feet::apply_on_ground`]).

use glam::{Quat, Vec3};

use super::{Feet, FeetContext, FootLocks, LegState, Lock};
use crate::error::{Error, Result};
use crate::skeleton::ModelTransform;

/// The ground under one foot for one frame, as the engine knows it, in the
/// character's (model) frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ground {
    /// How far the ground under the foot lies above the floor the
    /// character stands on (the walk's own floor, where the engine put the
    /// character's origin): 0 is flat ground as the walk has it, 0.2 a
    /// step 0.2 up (skeleton units).
    pub height: f32,
    /// The ground's normal there, pointing up (any length but zero, y > 0).
    /// Read only with [`FeetConfig::align_sole`](super::FeetConfig::align_sole):
    /// a planted sole turns from the walk's floor onto it.
    pub normal: Vec3,
}

impl Ground {
    /// The walk's own floor: height 0, normal up.
    pub const FLAT: Ground = Ground { height: 0.0, normal: Vec3::Y };
}

impl Default for Ground {
    fn default() -> Self {
        Ground::FLAT
    }
}

/// What the pass stands the feet on.
pub(super) enum Under<'a> {
    /// The walk's own floor.
    Floor,
    /// The engine's ground, one per leg.
    Given(&'a [Ground]),
    /// The engine's ground, looked up at the probe's points once the pass
    /// has them (one composition for both).
    Lookup(&'a mut dyn FnMut(&[Vec3], &mut [Ground])),
}

impl Feet {
    /// Leg `leg`'s ankle height (model space) when its foot stands on the
    /// walk's floor: the ankle's lowest in the walk (sampled at the
    /// configured rate). On the engine's ground
    /// the pass keeps every ankle at least this high above the ground
    /// under it.
    pub fn floor(&self, leg: usize) -> f32 {
        self.floors[leg]
    }

    /// One ground per leg, each finite, its height within the pass's range
    /// (ten legs' length) and its normal pointing up.
    pub(super) fn check_ground(&self, ground: &[Ground]) -> Result<()> {
        if ground.len() != self.legs.len() {
            return Err(Error::CountMismatch {
                what: "grounds (one per leg)",
                expected: self.legs.len(),
                found: ground.len(),
            });
        }
        for (l, g) in ground.iter().enumerate() {
            if !g.height.is_finite() || !g.normal.is_finite() {
                return Err(Error::NonFinite { what: format!("ground under leg {l}") });
            }
            if g.height.abs() > self.root_range {
                return Err(Error::InvalidWeight {
                    what: format!("ground height under leg {l} (at most {} from the floor)", self.root_range),
                    value: g.height,
                });
            }
            // a normal of zero length (or one that points down) has no up
            if g.normal.y <= 0.0 || g.normal.length_squared() < 1e-12 {
                return Err(Error::InvalidWeight {
                    what: format!("ground normal's y under leg {l} (pointing up: above 0)"),
                    value: g.normal.y,
                });
            }
        }
        Ok(())
    }

    /// Where to look the ground up this frame: for each leg, the point (in
    /// model space, on the walk's floor) under which its ankle will be, the
    /// contact's lock blended with the input's ankle by the contact's
    /// weight. `local`, `root`, `weights`, `time` are what the pass will be
    /// given; `scratch` as for [`Feet::apply`]; `out` one per leg. Reads the
    /// input only: nothing is corrected.
    #[allow(clippy::too_many_arguments)]
    pub fn probe(
        &self,
        time: f32,
        weights: &[f32],
        local: &[Quat],
        root: Vec3,
        scratch: &mut [ModelTransform],
        out: &mut [Vec3],
    ) -> Result<()> {
        let (phase, _) = self.check(true, time, weights, local, root, scratch.len(), out.len())?;
        self.skeleton.compose_subset_by(&self.chain, |b| local[b], Some(root), scratch)?;
        for (l, (leg, o)) in self.legs.iter().zip(out.iter_mut()).enumerate() {
            let (c, lock) = self.target_at(l, phase, weights);
            *o = self.probe_point(l, c, lock, scratch[leg.ankle].position);
        }
        Ok(())
    }

    /// Leg `l`'s probe: its `ankle` moved towards its contact's `lock` by
    /// the contact's weight `c`, on the walk's floor.
    #[inline]
    pub(super) fn probe_point(&self, l: usize, c: f32, lock: Vec3, ankle: Vec3) -> Vec3 {
        let at = ankle + (lock - ankle) * c;
        Vec3::new(at.x, self.floors[l], at.z)
    }

    /// As [`Feet::apply_weights`] on the engine's ground (one per leg, from
    /// where [`Feet::probe`] said to look): planted feet land on it (their
    /// walk's height above its floor, above the ground instead), the pelvis
    /// drops by the planted feet's ground as by their pose (further for a
    /// foot that cannot reach, the lower one on a step), and no ankle, planted, handed
    /// back or swinging, goes below [`Feet::floor`] above the ground under it:
    /// a leg that would is lifted by the IK. With
    /// [`FeetConfig::align_sole`](super::FeetConfig::align_sole) planted soles
    /// turn onto the ground's normal. [`Ground::FLAT`] under every foot is the
    /// walk's floor, with the swinging feet kept above it.
    #[allow(clippy::too_many_arguments)]
    pub fn apply_on_ground(
        &self,
        time: f32,
        weights: &[f32],
        ground: &[Ground],
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        self.pass(time, weights, Under::Given(ground), Lock::Walk, local, root, scratch, states)
    }

    /// As [`Feet::apply_on_ground`] with the ground looked up by `lookup`
    /// inside the pass: it is called once, with the points [`Feet::probe`]
    /// would give (one per leg), and fills one [`Ground`] per leg (each
    /// [`Ground::FLAT`] before the call). One composition of the legs
    /// instead of the probe's and the pass's.
    #[allow(clippy::too_many_arguments)]
    pub fn apply_on_ground_with(
        &self,
        time: f32,
        weights: &[f32],
        lookup: &mut dyn FnMut(&[Vec3], &mut [Ground]),
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        self.pass(time, weights, Under::Lookup(lookup), Lock::Walk, local, root, scratch, states)
    }

    /// As [`Feet::probe`] on rotations of any type that converts to a
    /// quaternion, with the buffers of `ctx` (see [`Feet::apply_in`]).
    pub fn probe_in<R: Copy + Into<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        rotations: &[R],
        root: Vec3,
        out: &mut [Vec3],
    ) -> Result<()> {
        self.context_fits(ctx, rotations.len())?;
        for (q, r) in ctx.local.iter_mut().zip(rotations.iter()) {
            *q = (*r).into();
        }
        self.probe(time, weights, &ctx.local, root, &mut ctx.model, out)
    }

    /// As [`Feet::apply_on_ground`] with the buffers of `ctx`, on rotations
    /// of any type that converts to and from a quaternion (see
    /// [`Feet::apply_in`]). On an error `rotations` and `root` are as they were.
    pub fn apply_on_ground_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        ground: &[Ground],
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, weights, Under::Given(ground), Lock::Walk, rotations, root)
    }

    /// As [`Feet::apply_on_ground_with`] with the buffers of `ctx` (see
    /// [`Feet::apply_in`]).
    pub fn apply_on_ground_with_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        lookup: &mut dyn FnMut(&[Vec3], &mut [Ground]),
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, weights, Under::Lookup(lookup), Lock::Walk, rotations, root)
    }

    /// As [`Feet::apply_on_ground_with_in`] for a character whose `locks`
    /// the caller keeps from frame to frame (as [`Feet::apply_held`]): the
    /// ground looked up inside the pass, planted feet held where they landed
    /// on it. Nothing, `locks` included, is written on an error (the
    /// lookup's ground refused included).
    #[allow(clippy::too_many_arguments)]
    pub fn apply_held_on_ground_with_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        locks: &mut FootLocks,
        time: f32,
        weights: &[f32],
        lookup: &mut dyn FnMut(&[Vec3], &mut [Ground]),
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, weights, Under::Lookup(lookup), Lock::Held(locks), rotations, root)
    }
}
