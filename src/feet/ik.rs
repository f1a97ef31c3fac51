//! Two-bone IK: the pass's leg solve, and the same arithmetic as a job of
//! its own for engines that want IK without the rest.

use glam::{Quat, Vec3, Vec3A};

use super::Feet;
use crate::error::{Error, Result, finite};
use crate::math::quat_lerp;
use crate::skeleton::ModelTransform;

impl Feet {
    /// Two-bone IK of one leg towards `goal` (model space), on the model
    /// transforms in `m`; writes the thigh, calf and foot local rotations.
    /// Returns whether the goal was out of reach.
    ///
    /// Written for latency (it is most of the pass): the bones' lengths are
    /// the skeleton's (a rotation does not change them, so neither they nor
    /// the unit directions along them need a square root), and the calf's
    /// direction after the thigh's turn comes from the unnormalised arc
    /// (one division) while the normalised arc is made beside it. The
    /// results are products of unit quaternions: unit to a few ulp, so not
    /// normalised again.
    pub(super) fn solve(&self, l: usize, goal: Vec3, foot: Quat, local: &mut [Quat], m: &[ModelTransform]) -> bool {
        self.solve_landing(l, goal, foot, local, m, 1.0)
    }

    /// As [`Feet::solve`] for a leg lifted off the ground from where it is:
    /// the soft limit starts no nearer than the leg's own reach, so a lift
    /// that starts at nothing starts from the leg as it is (a straight leg
    /// is not pulled in by the soft limit as the lift begins).
    pub(super) fn lift(&self, l: usize, goal: Vec3, foot: Quat, local: &mut [Quat], m: &[ModelTransform]) -> bool {
        self.solve_landing(l, goal, foot, local, m, 0.0)
    }

    /// Between [`Feet::lift`] (`planted` 0) and [`Feet::solve`] (1): a
    /// swinging leg coming down to be planted goes from one to the other
    /// continuously, so its knee does not step as it lands.
    pub(super) fn solve_landing(
        &self,
        l: usize,
        goal: Vec3,
        foot: Quat,
        local: &mut [Quat],
        m: &[ModelTransform],
        planted: f32,
    ) -> bool {
        // (in glam's SIMD vectors throughout: the model's positions are
        // three-float vectors, and turning them by quaternions one by one
        // moved them in and out of registers; the arithmetic is the same)
        let leg = &self.legs[l];
        let [l1, l2, inv1, inv2] = self.lengths[l];
        let a3 = |v: Vec3| Vec3A::from(v);
        let (hip, k, a) = (a3(m[leg.hip].position), a3(m[leg.knee].position), a3(m[leg.ankle].position));
        let (thigh_rot, calf_rot) = (m[leg.hip].rotation, m[leg.knee].rotation);
        let to = a3(goal) - hip;
        let d0 = to.length();
        if d0 < 1e-6 {
            return false;
        }
        let dir = to * (1.0 / d0);
        // soft limit: past 97 % of the leg's length (or past the warped
        // leg's own reach, if further: a leg the pose holds straight is not
        // bent by it) the reach eases towards full length instead of
        // snapping straight
        let reach = l1 + l2;
        let own = (a - hip).length();
        let soft = (SOFT * reach).max(own.min((1.0 - 0.005 * planted) * reach));
        let d = soft_reach(d0, soft, reach).max((l1 - l2).abs() + 1e-5);
        let unreachable = d0 > d + 1e-4;
        // The knee bends where the warped knee bends (its offset from the
        // hip-ankle line), so a pose's knees keep their side; where the
        // warped leg is nearly straight that offset says nothing and the
        // walk's knee direction, turned by the warped thigh, takes over
        // smoothly (it weighs as a bend of about 3 degrees). A knee bent
        // against the walk's direction counts as straight: the offset and
        // the walk's term never cancel, so the bend cannot flip sideways.
        let (kh, ah) = (k - hip, a - hip);
        let line = ah * ah.length_squared().max(1e-12).recip();
        let off = kh - ah * kh.dot(line);
        let walk = thigh_rot * a3(self.poles[l]);
        let walk = (walk - ah * walk.dot(line)).normalize_or_zero();
        let p = off + walk * ((-off.dot(walk)).max(0.0) + 0.05 * l1);
        // carried with the leg's axis onto the goal's direction: the knee
        // plane turns with the leg (a projection flips it where the goal
        // lies far off the warped leg's axis)
        let axis = ah * ah.length_squared().max(1e-12).sqrt().recip();
        let p = Arc::new(axis, dir).map_or(p, |arc| arc.rotate(p));
        let pole = (p - dir * p.dot(dir)).try_normalize().unwrap_or_else(|| dir.any_orthonormal_vector());
        let (r1, r2) = bend(hip, k, a, [l1, l2, inv1, inv2], dir, d, pole);
        let thigh = r1 * thigh_rot;
        let calf = r2 * (r1 * calf_rot);
        let parent = self.skeleton.parents()[leg.hip].map_or(Quat::IDENTITY, |p| m[p].rotation);
        // The arcs are unit when their vectors are; far from the walk (large
        // pose weights: a big pelvis drop) they drift from unit by a per cent
        // (found by the layer_feet fuzz target), so an output off unit by more
        // than a rounding is normalised (a compare per bone otherwise).
        let unit = |q: Quat| {
            let l2 = q.length_squared();
            if (l2 - 1.0).abs() <= 4e-6 { q } else { q * l2.sqrt().recip() }
        };
        local[leg.hip] = unit(parent.inverse() * thigh);
        local[leg.knee] = unit(thigh.inverse() * calf);
        // the ankle keeps its orientation in model space (the warped one, or
        // the walk's planted one with align_sole)
        local[leg.ankle] = unit(calf.inverse() * foot);
        unreachable
    }
}

/// The reach of a chain `reach` long asked to reach `d0`: `d0` up to
/// `soft`, then easing towards `reach` (C1 at `soft`, never past `reach`).
#[inline(always)]
fn soft_reach(d0: f32, soft: f32, reach: f32) -> f32 {
    if d0 > soft && reach > soft { soft + (reach - soft) * (1.0 - (-(d0 - soft) / (reach - soft)).exp()) } else { d0 }
}

/// The model-space turns of a two-bone chain (joints `start`, `mid`, `end`;
/// `lengths` its bones' lengths and their reciprocals) that put its end `d`
/// along unit `dir` from its start, the middle joint bending towards unit
/// `pole` (perpendicular to `dir`): the first turns the whole chain about the
/// start joint, the second (after it) the second bone about the middle one.
/// `d` lies within the chain's reach (at least `|l1 - l2|`, at most `l1 + l2`).
#[inline(always)]
fn bend(start: Vec3A, mid: Vec3A, end: Vec3A, lengths: [f32; 4], dir: Vec3A, d: f32, pole: Vec3A) -> (Quat, Quat) {
    let [l1, l2, inv1, inv2] = lengths;
    let cos_h = ((l1 * l1 + d * d - l2 * l2) * (0.5 * inv1) / d).clamp(-1.0, 1.0);
    let first_dir = dir * cos_h + pole * (1.0 - cos_h * cos_h).max(0.0).sqrt();
    // the first bone turns by the shortest arc onto its new direction; the
    // second, carried by it, then turns onto the reach
    let (from, second) = ((mid - start) * inv1, (end - mid) * inv2);
    let (r1, second_now) = match Arc::new(from, first_dir) {
        Some(arc) => (arc.quat(), arc.rotate(second)),
        None => {
            let r = half_turn(from);
            (r, r * second)
        }
    };
    let second_dir = (dir * d - first_dir * l1) * inv2;
    let r2 = Arc::new(second_now, second_dir).map_or_else(|| half_turn(second_now), |arc| arc.quat());
    (r1, r2)
}

/// A two-bone IK job in the shape of ozz-animation's `IKTwoBoneJob`: plain
/// inputs (three joints in model space, a target, a pole, a soften and a
/// weight), [`TwoBoneIk::validate`], [`TwoBoneIk::run`] into a plain output.
/// Allocates nothing, shares nothing: any thread. The feet pass's leg solve
/// is the same arithmetic with its own pole and soften.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoBoneIk {
    /// The first joint (a hip, a shoulder), in model space.
    pub start: Vec3,
    /// The middle joint (a knee, an elbow).
    pub mid: Vec3,
    /// The end joint (an ankle, a wrist).
    pub end: Vec3,
    /// Where the end joint should be.
    pub target: Vec3,
    /// The direction the middle joint bends towards (any length but zero;
    /// only its part perpendicular to the start-target line counts; where it
    /// has none, the chain's own bend is kept).
    pub pole: Vec3,
    /// The share of the chain's full reach past which the reach eases
    /// towards full stretch instead of snapping straight: in (0, 1], 1 for
    /// none (ozz's `soften`).
    pub soften: f32,
    /// How much of the correction to apply, in [0, 1].
    pub weight: f32,
}

/// What [`TwoBoneIk::run`] gives: two model-space corrections. The new
/// first joint's rotation is `start_correction * (its model rotation)`, the
/// middle joint's `mid_correction * start_correction * (its model rotation)`;
/// a caller with local rotations turns them back through the parents'.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoBoneIkOutput {
    /// The turn of the whole chain about the first joint.
    pub start_correction: Quat,
    /// The turn of the second bone about the middle joint, after the first.
    pub mid_correction: Quat,
    /// Whether the end joint reaches the target (within 1e-4 of the
    /// chain's length; not when it is out of reach or the soften holds it short).
    pub reached: bool,
}

impl TwoBoneIk {
    /// Every input finite, both bones longer than 1e-6 (and the target
    /// further than that from the first joint is not required), the pole
    /// not zero, `soften` in (0, 1], `weight` in [0, 1].
    pub fn validate(&self) -> Result<()> {
        for (what, v) in
            [("start", self.start), ("mid", self.mid), ("end", self.end), ("target", self.target), ("pole", self.pole)]
        {
            if !v.is_finite() {
                return Err(Error::NonFinite { what: format!("two-bone IK {what}") });
            }
        }
        for (what, x) in [("soften", self.soften), ("weight", self.weight)] {
            finite(x, || format!("two-bone IK {what}"))?;
        }
        for (bone, (a, b)) in [(self.start, self.mid), (self.mid, self.end)].into_iter().enumerate() {
            if (b - a).length() <= 1e-6 {
                return Err(Error::InvalidHierarchy { bone, reason: "a two-bone IK bone of zero length".into() });
            }
        }
        if self.pole.length_squared() == 0.0 {
            return Err(Error::ZeroRotation { what: "two-bone IK pole (a zero vector)".into() });
        }
        if !(self.soften > 0.0 && self.soften <= 1.0) {
            return Err(Error::InvalidWeight { what: "two-bone IK soften (in (0, 1])".into(), value: self.soften });
        }
        if !(0.0..=1.0).contains(&self.weight) {
            return Err(Error::InvalidWeight { what: "two-bone IK weight (in [0, 1])".into(), value: self.weight });
        }
        Ok(())
    }

    /// Validates, then solves: the corrections that put the end joint on
    /// the target (or as near as the chain reaches, along the line to it),
    /// the middle joint bending towards the pole, scaled by the weight.
    pub fn run(&self) -> Result<TwoBoneIkOutput> {
        self.validate()?;
        let (l1, l2) = ((self.mid - self.start).length(), (self.end - self.mid).length());
        let reach = l1 + l2;
        let to = self.target - self.start;
        let d0 = to.length();
        if d0 <= 1e-6 * reach {
            // the target on the first joint: no direction to reach along
            return Ok(TwoBoneIkOutput {
                start_correction: Quat::IDENTITY,
                mid_correction: Quat::IDENTITY,
                reached: false,
            });
        }
        let dir = to / d0;
        let d = soft_reach(d0, self.soften * reach, reach).clamp((l1 - l2).abs() + 1e-6 * reach, reach);
        // the pole's part across the line; without one, the chain's own bend
        let across = |v: Vec3| (v - dir * v.dot(dir)).try_normalize();
        let pole =
            across(self.pole).or_else(|| across(self.mid - self.start)).unwrap_or_else(|| dir.any_orthonormal_vector());
        let v = Vec3A::from;
        let (r1, r2) = bend(v(self.start), v(self.mid), v(self.end), [l1, l2, 1.0 / l1, 1.0 / l2], v(dir), d, v(pole));
        let (r1, r2) = (r1.normalize(), r2.normalize());
        let end = self.start + r1 * (self.mid - self.start) + r2 * (r1 * (self.end - self.mid));
        let reached = (end - self.target).length() <= 1e-4 * reach;
        let weighted = |q: Quat| if self.weight >= 1.0 { q } else { quat_lerp(Quat::IDENTITY, q, self.weight) };
        Ok(TwoBoneIkOutput { start_correction: weighted(r1), mid_correction: weighted(r2), reached })
    }
}

/// The share of a leg's length past which its reach eases towards full
/// stretch (the soft limit that keeps knees from popping straight).
const SOFT: f32 = 0.97;

/// The shortest rotation from unit `from` to unit `to`, unnormalised: the
/// quaternion `(from x to, 1 + from . to)`, whose squared length is twice
/// its `w` (the half-angle form without its square root).
#[derive(Clone, Copy)]
struct Arc {
    axis: Vec3A,
    w: f32,
}

impl Arc {
    /// `None` within 1e-6 of half a turn, where the axis is undefined.
    #[inline(always)]
    fn new(from: Vec3A, to: Vec3A) -> Option<Arc> {
        let w = 1.0 + from.dot(to);
        (w >= 1e-6).then(|| Arc { axis: from.cross(to), w })
    }

    /// The unit quaternion (as glam's `from_rotation_arc`).
    #[inline(always)]
    fn quat(self) -> Quat {
        let s = 1.0 / (2.0 * self.w).sqrt();
        Quat::from_xyzw(self.axis.x * s, self.axis.y * s, self.axis.z * s, self.w * s)
    }

    /// `v` turned by the arc: v + c x v + c x (c x v) / w, the unit
    /// quaternion's sandwich with its scale folded in (one division, no root).
    #[inline(always)]
    fn rotate(self, v: Vec3A) -> Vec3A {
        let cv = self.axis.cross(v);
        v + cv + self.axis.cross(cv) * (1.0 / self.w)
    }
}

/// Half a turn about an axis perpendicular to unit `from`.
fn half_turn(from: Vec3A) -> Quat {
    Quat::from_axis_angle(from.any_orthonormal_vector().into(), std::f32::consts::PI)
}
