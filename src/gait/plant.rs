//! The feet pass after the blend: contacts that follow the weights, locks
//! that move with the world at the game's speed.
//!
//! Each cycle's contacts are found at build (the feet pass's own, in its
//! clip's time) and carried into the gait's phase by the cycle's time map.
//! Per frame a leg's contact is the weighted mean of the cycles' (its
//! landing phase and its length), so it moves continuously with the
//! weights; the lock is set where the blended foot is on the contact's
//! first frame and moved back with the ground under the character (the
//! game's speed along the direction of travel) until the contact ends. The
//! IK is the feet pass's, given these targets ([`Feet::apply_targets_in`]).

use glam::{Quat, Vec3};

use super::{GaitContext, GaitSet};
use crate::error::{Error, Result, finite};
use crate::feet::{FeetContext, FootTarget, MAX_LEGS};

/// Where each leg's current contact locked its foot, carried by the caller
/// from one frame of a character to the next ([`GaitSet::plant_in`]).
/// `GaitLocks::default()` holds nothing: a new character, or one whose
/// phase jumped (a lock further than a leg's length from its foot is let
/// go by the pass itself).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GaitLocks {
    held: [Option<Vec3>; MAX_LEGS],
}

impl GaitLocks {
    /// Leg `leg`'s lock in model space (where its planted ankle goes this
    /// frame), if it holds one.
    pub fn get(&self, leg: usize) -> Option<Vec3> {
        self.held.get(leg).copied().flatten()
    }

    /// Sets leg `leg`'s lock, or lets it go; a leg past [`MAX_LEGS`] is ignored.
    pub fn set(&mut self, leg: usize, lock: Option<Vec3>) {
        if let Some(h) = self.held.get_mut(leg) {
            *h = lock;
        }
    }
}

/// One cycle's contact of one leg in the gait's phase.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PhaseContact {
    /// Where it begins, in [0, 1).
    pub(super) start: f32,
    /// How long it lasts, in (0, 1).
    pub(super) length: f32,
}

/// `x` wrapped into [-0.5, 0.5): the short way round a cycle of 1.
fn around(x: f32) -> f32 {
    (x + 0.5).rem_euclid(1.0) - 0.5
}

/// C1 ease from 0 to 1 over [0, 1].
fn smoothstep(x: f32) -> f32 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

impl GaitSet {
    /// Leg `leg`'s contact weight at the gait's `phase` under `weights`
    /// (checked by the caller): 1 inside the blended contact past its first
    /// ramp, easing in over that ramp and out over one after the contact's
    /// end (the feet pass's ramp in seconds of the blended cycle, at most a
    /// third of the contact and of the swing); 0 in the rest of the swing,
    /// and for a leg no weighted cycle plants.
    pub(super) fn contact_weight(&self, leg: usize, phase: f32, weights: &[f32], duration: f32) -> f32 {
        let Some((start, length, ramp)) = self.blended_contact(leg, weights, duration) else { return 0.0 };
        // in: inside the contact, from where the foot lands (still, near its
        // lock); out: after it, in the swing, where the foot moves anyway (a
        // hand-back inside the contact slides the planted foot by whatever the
        // lock and the blend's foot parted by over the contact)
        let (ramp_in, ramp_out) = (ramp.min(length / 3.0), ramp.min((1.0 - length) / 3.0));
        let since = (phase - start).rem_euclid(1.0);
        if since <= length {
            return if ramp_in > 0.0 { smoothstep(since / ramp_in) } else { 1.0 };
        }
        let after = since - length;
        if after < ramp_out { 1.0 - smoothstep(after / ramp_out) } else { 0.0 }
    }

    /// Leg `leg`'s stance weight at `phase` (checked by the caller; see
    /// [`GaitSet::stance`]): 1 over
    /// the whole blended contact, easing in over the swing's last ramp
    /// before it and out over its first after it, 0 in the rest of the
    /// swing. The stride warp scales by it: a planted foot the whole ratio
    /// from landing to lift-off, a swinging one not at all.
    pub(super) fn stance_weight(&self, leg: usize, phase: f32, weights: &[f32], duration: f32) -> f32 {
        let Some((start, length, ramp)) = self.blended_contact(leg, weights, duration) else { return 0.0 };
        let ramp = ramp.min((1.0 - length) / 3.0);
        let since = (phase - start).rem_euclid(1.0);
        if since <= length {
            return 1.0;
        }
        let (after, before) = (since - length, 1.0 - since);
        if ramp <= 0.0 {
            0.0
        } else if after < ramp {
            1.0 - smoothstep(after / ramp)
        } else if before < ramp {
            1.0 - smoothstep(before / ramp)
        } else {
            0.0
        }
    }

    /// Leg `leg`'s contact under `weights`: the weighted mean of the
    /// cycles' (its landing phase the short way round, its length) and the
    /// feet pass's ramp in phase; `None` where no weighted cycle plants it.
    fn blended_contact(&self, leg: usize, weights: &[f32], duration: f32) -> Option<(f32, f32, f32)> {
        let (mut reference, mut start, mut length, mut sum) = (None::<f32>, 0.0f32, 0.0f32, 0.0f32);
        for (c, &w) in self.contacts.iter().zip(weights) {
            let Some(k) = c.get(leg).copied().flatten() else { continue };
            if w <= 0.0 {
                continue;
            }
            // the landings, relative to the first weighted cycle's, the short way round
            let r = *reference.get_or_insert(k.start);
            start += w * around(k.start - r);
            length += w * k.length;
            sum += w;
        }
        let r = reference?;
        Some((r + start / sum, length / sum, self.ramp / duration))
    }

    /// Leg `leg`'s contact weight at the gait's `phase` under `weights`:
    /// 1 where the blended cycle's foot is planted (its contact the weighted
    /// mean of the cycles' landing phases and lengths), easing in and out
    /// over the contact's first and last ramp, 0 in the swing. What
    /// [`GaitSet::plant_in`] plants by (and footstep sounds could key on).
    pub fn contact(&self, leg: usize, phase: f32, weights: &[f32]) -> Result<f32> {
        self.leg_weight(leg, phase, weights, GaitSet::contact_weight)
    }

    /// Leg `leg`'s stance weight at the gait's `phase` under `weights`: 1
    /// over the whole blended contact (from landing to lift-off), easing to
    /// 0 over the feet pass's ramp into the swing on either side, 0 in the
    /// rest of the swing. [`GaitSet::frame_in`] warps each leg's stride by
    /// `1 + (scale - 1) * stance`: planted feet move back at the game's
    /// speed, swinging legs keep the blend's own shape.
    pub fn stance(&self, leg: usize, phase: f32, weights: &[f32]) -> Result<f32> {
        self.leg_weight(leg, phase, weights, GaitSet::stance_weight)
    }

    /// `weight` (a leg's contact or stance weight) of leg `leg` at `phase`
    /// under `weights`, the three checked first.
    fn leg_weight(
        &self,
        leg: usize,
        phase: f32,
        weights: &[f32],
        weight: fn(&GaitSet, usize, f32, &[f32], f32) -> f32,
    ) -> Result<f32> {
        finite(phase, || "gait phase".into())?;
        if leg >= self.legs.len() {
            return Err(Error::IndexOutOfRange { what: "gait leg", index: leg, len: self.legs.len() });
        }
        let duration = self.duration(weights)?;
        Ok(weight(self, leg, phase.rem_euclid(1.0), weights, duration))
    }

    /// Where leg `leg`'s planted ankle stands at `phase`: the cycles' own
    /// ankle heights there, by the weights (checked by the caller), so a
    /// style that folds the legs lowers the pelvis instead of lifting the
    /// feet off the ground.
    fn planted_height(&self, leg: usize, phase: f32, weights: &[f32]) -> f32 {
        let u = phase * super::HEIGHTS as f32;
        let k = (u as usize).min(super::HEIGHTS - 1);
        let f = u - k as f32;
        let (mut sum, mut total) = (0.0f32, 0.0f32);
        for (h, &w) in self.heights.iter().zip(weights) {
            if w > 0.0 {
                let h = &h[leg];
                sum += w * (h[k] + (h[k + 1] - h[k]) * f);
                total += w;
            }
        }
        sum / total
    }

    /// The feet pass after the blend, for a character whose `locks` the
    /// caller keeps from frame to frame: each leg planted where the blended
    /// cycle's contact (the weighted mean of the cycles') holds `phase`, its
    /// lock set where its foot is on the contact's first frame and held
    /// there in the world at the height the cycles' own ankles have there;
    /// the pelvis lowered for planted ankles a style (or the stride) lifted
    /// and where a planted leg cannot reach, swinging feet kept above the
    /// floor (as [`Feet::apply_in`]).
    /// `rotations` (one per bone: the blend's, with any style and stride
    /// warp) and `root` (the root bone's translation) are corrected in place;
    /// `moved` is where the ground under the character goes in model space
    /// by the next frame (minus the direction of travel times the speed
    /// times the frame's time), by which the held locks move. Nothing,
    /// `locks` included, is written on an error. No allocation.
    ///
    /// [`Feet::apply_in`]: crate::feet::Feet::apply_in
    #[allow(clippy::too_many_arguments)]
    pub fn plant_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        context: &mut GaitContext,
        phase: f32,
        weights: &[f32],
        moved: Vec3,
        locks: &mut GaitLocks,
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.plant(&mut context.feet, phase, weights, moved, locks, rotations, root)
    }

    /// [`GaitSet::plant_in`] in the context's buffers, taken apart.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn plant<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        feet: &mut FeetContext,
        phase: f32,
        weights: &[f32],
        moved: Vec3,
        locks: &mut GaitLocks,
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        finite(phase, || "gait phase".into())?;
        if !moved.is_finite() || !root.is_finite() {
            return Err(Error::NonFinite { what: "gait feet's motion or root".into() });
        }
        if rotations.len() != self.bones {
            return Err(Error::CountMismatch {
                what: "gait feet rotations",
                expected: self.bones,
                found: rotations.len(),
            });
        }
        let duration = self.duration(weights)?;
        let phase = phase.rem_euclid(1.0);
        let legs = self.legs.len();
        // the blended feet as they are (the legs and what carries them), for
        // the locks a contact sets and the planted ankles' heights (the pass
        // checks every rotation again before anything is written)
        let chain = self.feet.chain();
        for &b in chain {
            if !rotations[b].into().is_finite() {
                return Err(Error::NonFinite { what: format!("gait feet rotation {b}") });
            }
        }
        // (into the feet pass's own buffer: the pass reads it as composed)
        let model = feet.model_mut();
        self.skeleton.compose_subset_by(chain, |b| rotations[b].into(), Some(*root), model)?;
        let mut held = *locks;
        let mut targets = [FootTarget::default(); MAX_LEGS];
        let reach = self.leg_length;
        for (l, leg) in self.legs.iter().enumerate() {
            let c = self.contact_weight(l, phase, weights, duration);
            let ankle = model[leg.ankle].position;
            if c <= 0.0 {
                held.held[l] = None;
                continue;
            }
            // (a lock further than a leg from its foot: the phase or the
            // character jumped; locked afresh)
            let lock = match held.held[l] {
                Some(p) if ((p - ankle) * Vec3::new(1.0, 0.0, 1.0)).length() <= reach => p,
                _ => ankle,
            };
            held.held[l] = Some(lock);
            targets[l] =
                FootTarget { weight: c, ankle: Vec3::new(lock.x, self.planted_height(l, phase, weights), lock.z) };
        }
        let time = self.cycles[0].time_at(phase);
        self.feet.apply_targets_composed_in(feet, time, &targets[..legs], rotations, root)?;
        for h in held.held.iter_mut().flatten() {
            *h += moved;
        }
        *locks = held;
        Ok(())
    }
}

/// One cycle's contacts in its clip's time: per leg, (start, end) of each,
/// and the cycle's duration.
pub(super) type CycleContacts = (Vec<Vec<(f32, f32)>>, f32);

/// The cycles' contacts in the gait's phase: per cycle, per leg, its
/// longest contact (a cycle is one step of each leg).
pub(super) fn phase_contacts(
    per_cycle: &[CycleContacts],
    time_to_phase: impl Fn(usize, f32) -> f32,
) -> Vec<Vec<Option<PhaseContact>>> {
    per_cycle
        .iter()
        .enumerate()
        .map(|(k, (legs, duration))| {
            legs.iter()
                .map(|cs| {
                    cs.iter()
                        .map(|&(s, e)| ((e - s).rem_euclid(*duration), s, e))
                        .max_by(|a, b| a.0.total_cmp(&b.0))
                        .map(|(_, s, e)| {
                            let (ps, pe) = (time_to_phase(k, s), time_to_phase(k, e));
                            PhaseContact { start: ps, length: (pe - ps).rem_euclid(1.0) }
                        })
                })
                .collect()
        })
        .collect()
}
