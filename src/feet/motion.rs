//! What an engine's graph reads of the walk beside the pass: sync markers
//! (the feet's contacts as phases of the cycle) and root motion (how far
//! and which way the walk carries its root between two times).

use glam::{Quat, Vec3};

use super::Feet;
use crate::error::{Result, finite};
use crate::math::loop_time;

/// A foot landing or lifting, as a phase of the walk's cycle: what a sync
/// group aligns another clip's markers to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyncMarker {
    /// The phase, in [0, 1).
    pub phase: f32,
    /// The leg (an index into [`Feet::legs`]).
    pub leg: usize,
    /// True where the foot lands (its contact starts), false where it lifts.
    pub down: bool,
}

/// The walk's root motion between two times, in the walk's frame (model
/// space): what the engine moves its character by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootMotion {
    /// How far the root travels (skeleton units). For an in-place walk,
    /// the speed found from its planted feet times the time; for a clip
    /// whose root travels, its root's own path, cycle after cycle.
    pub translation: Vec3,
    /// How far the root turns about up (radians, counterclockwise seen from
    /// above; 0 for an in-place walk, whose turning is its own).
    pub heading: f32,
}

/// The heading of a root rotation: its forward axis (+z) turned, measured
/// about up (+y) from +z.
pub(super) fn heading_of(q: Quat) -> f32 {
    let f = q * Vec3::Z;
    f.x.atan2(f.z)
}

/// Unwraps a run of headings so that neighbours differ by less than half a turn.
pub(super) fn unwrap(h: &mut [f32]) {
    use std::f32::consts::{PI, TAU};
    for k in 1..h.len() {
        let d = h[k] - h[k - 1];
        if d > PI {
            h[k] -= TAU * ((d + PI) / TAU).floor();
        } else if d < -PI {
            h[k] += TAU * ((-d + PI) / TAU).floor();
        }
    }
}

impl Feet {
    /// Every foot landing and lifting of the walk as a phase of its cycle,
    /// sorted by phase (the contacts' starts and ends).
    pub fn sync_markers(&self) -> Vec<SyncMarker> {
        let mut out = Vec::new();
        for (leg, cs) in self.contacts.iter().enumerate() {
            for c in cs {
                let phase = |t: f32| {
                    let p = loop_time(t, self.cycle) / self.cycle;
                    if p >= 1.0 { 0.0 } else { p }
                };
                out.push(SyncMarker { phase: phase(c.start), leg, down: true });
                // a contact's last planted sample: the foot lifts after it
                out.push(SyncMarker { phase: phase(c.end), leg, down: false });
            }
        }
        out.sort_by(|a, b| a.phase.total_cmp(&b.phase).then(a.leg.cmp(&b.leg)));
        out
    }

    /// The walk's root motion from walk time `from` to `to` (any finite
    /// times, either order: going back gives the motion negated). A clip
    /// whose root travels repeats its cycle's travel and turn cycle after
    /// cycle; an in-place walk moves at [`Feet::root_velocity`].
    pub fn root_motion(&self, from: f32, to: f32) -> Result<RootMotion> {
        let from = finite(from, || "from time".into())?;
        let to = finite(to, || "to time".into())?;
        if self.velocity != Vec3::ZERO {
            // f64: a difference of two large times keeps its precision
            let dt = (f64::from(to) - f64::from(from)) as f32;
            return Ok(RootMotion { translation: self.velocity * dt, heading: 0.0 });
        }
        let (pa, ha) = self.root_at(from);
        let (pb, hb) = self.root_at(to);
        Ok(RootMotion { translation: (pb - pa).as_vec3(), heading: (hb - ha) as f32 })
    }

    /// The root's position and heading at walk time `t` along its path,
    /// whole cycles added on (f64: an engine that runs for hours).
    fn root_at(&self, t: f32) -> (glam::DVec3, f64) {
        let cycle = f64::from(self.cycle);
        let t = f64::from(t);
        let k = (t / cycle).floor();
        let phase = ((t - k * cycle) as f32).clamp(0.0, self.cycle);
        let n = self.roots.len();
        let x = phase * self.samples_per_second;
        let i = (x as usize).min(n - 1);
        let f = x - i as f32;
        let next_root = if i + 1 < n { self.roots[i + 1] } else { self.root_end };
        let root = self.roots[i] + (next_root - self.roots[i]) * f;
        let heading = self.headings[i] + (self.headings[i + 1] - self.headings[i]) * f;
        let travel = (self.root_end - self.roots[0]).as_dvec3();
        let turn = f64::from(self.headings[n] - self.headings[0]);
        (root.as_dvec3() + travel * k, f64::from(heading) + turn * k)
    }
}
