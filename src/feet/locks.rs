//! Locks an engine carries from frame to frame: a planted foot keeps the
//! spot it landed on while the layer's weights change under it.

use glam::Vec3;

use super::{Feet, MAX_LEGS};

/// Where each leg's current contact locked its foot, carried by the caller
/// from one frame of a character to the next ([`Feet::apply_held`]).
///
/// Without it the pass is a function of its inputs: a lock moves by each
/// pose's footing at the weights of this frame, so a weight that changes
/// while a foot is planted (a style faded in or out) slides that foot.
/// With it, a contact's lock is set at its first frame and kept until the
/// contact ends or another one (or the same one a loop later) begins. One per
/// character; `FootLocks::default()` holds nothing (a new character, or one
/// whose time jumped: a held lock of a contact the time no longer lies in is
/// let go by the pass itself).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FootLocks {
    held: [Option<Held>; MAX_LEGS],
}

/// One leg's lock: which contact, in which loop of the cycle, and the
/// footing's offset it was set with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Held {
    pub(super) contact: u32,
    pub(super) lap: i64,
    pub(super) offset: Vec3,
}

impl FootLocks {
    /// Whether leg `leg` holds a lock (its foot planted in a contact the
    /// last pass saw).
    pub fn holds(&self, leg: usize) -> bool {
        self.held.get(leg).is_some_and(Option::is_some)
    }

    /// Lets every lock go: the next pass locks each planted foot afresh.
    pub fn release(&mut self) {
        *self = FootLocks::default();
    }

    /// Leg `leg`'s lock as (contact, lap, offset), for the C ABI's copy.
    pub fn get(&self, leg: usize) -> Option<(u32, i64, Vec3)> {
        self.held.get(leg).copied().flatten().map(|h| (h.contact, h.lap, h.offset))
    }

    /// Sets leg `leg`'s lock from (contact, lap, offset), or lets it go;
    /// a leg past [`MAX_LEGS`] is ignored.
    pub fn set(&mut self, leg: usize, lock: Option<(u32, i64, Vec3)>) {
        if let Some(h) = self.held.get_mut(leg) {
            *h = lock.map(|(contact, lap, offset)| Held { contact, lap, offset });
        }
    }
}

impl Feet {
    /// As [`Feet::target_at`] for the frame at `time` (`phase` in the
    /// cycle), the footing's offset of the contact held in `locks`, or set
    /// there: in the contact's ramp in, with these `weights`; past it (the
    /// pass coming in mid-contact: the weight back from 0, a time jump, a
    /// new character) where the foot is now, `ankle` (model space), so it
    /// does not snap to the lock.
    #[inline]
    pub(super) fn target_held(
        &self,
        leg: usize,
        time: f32,
        phase: f32,
        weights: &[f32],
        locks: &mut FootLocks,
        ankle: Vec3,
    ) -> (f32, Vec3) {
        let Some((ci, w, since)) = self.contact_at(leg, phase) else {
            locks.held[leg] = None;
            return (0.0, Vec3::ZERO);
        };
        // the loop of the cycle the contact began in
        let lap =
            ((f64::from(time) - f64::from(phase)) / f64::from(self.cycle)).round() as i64 - i64::from(since > phase);
        let contact = ci as u32;
        let offset = match locks.held[leg] {
            Some(h) if h.contact == contact && h.lap == lap => h.offset,
            _ => {
                let offset = if w < 1.0 {
                    self.footing_offset(leg, ci, weights)
                } else {
                    let d = ankle - self.lock_at(leg, ci, since, phase);
                    Vec3::new(d.x, 0.0, d.z)
                };
                locks.held[leg] = Some(Held { contact, lap, offset });
                offset
            }
        };
        (w, self.lock_at(leg, ci, since, phase) + offset)
    }
}
