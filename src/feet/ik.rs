//! Two-bone IK: the pass's leg solve, and the same arithmetic as a job of
//! its own for engines that want IK without the rest.

use glam::{Quat, Vec3};

use super::Feet;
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
        let leg = &self.legs[l];
        let [l1, l2, inv1, inv2] = self.lengths[l];
        let (hip, k, a) = (m[leg.hip].position, m[leg.knee].position, m[leg.ankle].position);
        let (thigh_rot, calf_rot) = (m[leg.hip].rotation, m[leg.knee].rotation);
        let to = goal - hip;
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
        let soft = (SOFT * reach).max((a - hip).length().min(0.995 * reach));
        let d = if d0 > soft { soft + (reach - soft) * (1.0 - (-(d0 - soft) / (reach - soft)).exp()) } else { d0 };
        let d = d.max((l1 - l2).abs() + 1e-5);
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
        let walk = thigh_rot * self.poles[l];
        let walk = (walk - ah * walk.dot(line)).normalize_or_zero();
        let p = off + walk * ((-off.dot(walk)).max(0.0) + 0.05 * l1);
        // carried with the leg's axis onto the goal's direction: the knee
        // plane turns with the leg (a projection flips it where the goal
        // lies far off the warped leg's axis)
        let axis = ah * ah.length_squared().max(1e-12).sqrt().recip();
        let p = Arc::new(axis, dir).map_or(p, |arc| arc.rotate(p));
        let pole = (p - dir * p.dot(dir)).try_normalize().unwrap_or_else(|| dir.any_orthonormal_vector());
        let cos_h = ((l1 * l1 + d * d - l2 * l2) * (0.5 * inv1) / d).clamp(-1.0, 1.0);
        let thigh_dir = dir * cos_h + pole * (1.0 - cos_h * cos_h).max(0.0).sqrt();
        // the thigh turns by the shortest arc onto its new direction; the
        // calf, carried by it, then turns onto the reach
        let (from, calf) = (kh * inv1, (a - k) * inv2);
        let (r1, calf_now) = match Arc::new(from, thigh_dir) {
            Some(arc) => (arc.quat(), arc.rotate(calf)),
            None => {
                let r = half_turn(from);
                (r, r * calf)
            }
        };
        let calf_dir = (dir * d - thigh_dir * l1) * inv2;
        let r2 = Arc::new(calf_now, calf_dir).map_or_else(|| half_turn(calf_now), |arc| arc.quat());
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

/// The share of a leg's length past which its reach eases towards full
/// stretch (the soft limit that keeps knees from popping straight).
const SOFT: f32 = 0.97;

/// The shortest rotation from unit `from` to unit `to`, unnormalised: the
/// quaternion `(from x to, 1 + from . to)`, whose squared length is twice
/// its `w` (the half-angle form without its square root).
#[derive(Clone, Copy)]
struct Arc {
    axis: Vec3,
    w: f32,
}

impl Arc {
    /// `None` within 1e-6 of half a turn, where the axis is undefined.
    #[inline(always)]
    fn new(from: Vec3, to: Vec3) -> Option<Arc> {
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
    fn rotate(self, v: Vec3) -> Vec3 {
        let cv = self.axis.cross(v);
        v + cv + self.axis.cross(cv) * (1.0 / self.w)
    }
}

/// Half a turn about an axis perpendicular to unit `from`.
fn half_turn(from: Vec3) -> Quat {
    Quat::from_axis_angle(from.any_orthonormal_vector(), std::f32::consts::PI)
}
