//! Locks an engine carries from frame to frame: a planted foot keeps the
//! spot it landed on while the layer's weights change under it.

use glam::{Quat, Vec3};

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
    /// Handing back: the turns the pass gave the thigh, calf and foot as
    /// the contact ended, on the pose's, and the pelvis' extra drop then.
    pub(super) turns: [Quat; 3],
    pub(super) extra: f32,
}

/// What the held pass does with a swinging leg.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Swing {
    /// Nothing held: the pose's foot (brought to the walk's height before landing).
    Free,
    /// The swing's first frame: where the lock goes on holding the foot,
    /// as in the contact (the pass solves it so and keeps what that does).
    Fresh(Vec3),
    /// The turns and extra drop the lock left at lift-off (the stateless
    /// pass: the footing's), and how much of them is left.
    Turns([Quat; 3], f32, f32),
}

/// Set in a held lock's contact once the contact has ended and the lock is
/// handed back over the swing after it ([`HeldLock::turns`]).
pub const HANDING_BACK: u32 = 1 << 31;

impl FootLocks {
    /// Leg `leg`'s lock, held as its contact ended, becomes what it did to
    /// the leg then: the `turns` on the pose's and the `extra` pelvis drop,
    /// handed back over the swing.
    #[inline]
    pub(super) fn hand_back(&mut self, leg: usize, turns: [Quat; 3], extra: f32) {
        if let Some(Some(h)) = self.held.get_mut(leg) {
            h.contact |= HANDING_BACK;
            (h.turns, h.extra) = (turns, extra);
        }
    }

    /// Whether any leg holds a lock (or hands one back).
    pub(super) fn any(&self) -> bool {
        self.held.iter().any(Option::is_some)
    }

    /// Whether leg `leg` holds a lock (its foot planted in a contact the
    /// last pass saw).
    pub fn holds(&self, leg: usize) -> bool {
        self.held.get(leg).is_some_and(Option::is_some)
    }

    /// Lets every lock go: the next pass locks each planted foot afresh.
    pub fn release(&mut self) {
        *self = FootLocks::default();
    }

    /// Leg `leg`'s lock, for the C ABI's copy.
    pub fn get(&self, leg: usize) -> Option<HeldLock> {
        self.held.get(leg).copied().flatten().map(|h| HeldLock {
            contact: h.contact,
            lap: h.lap,
            offset: h.offset,
            turns: h.turns,
            extra: h.extra,
        })
    }

    /// Sets leg `leg`'s lock, or lets it go; a leg past [`MAX_LEGS`] is ignored.
    pub fn set(&mut self, leg: usize, lock: Option<HeldLock>) {
        if let Some(h) = self.held.get_mut(leg) {
            *h =
                lock.map(|k| Held { contact: k.contact, lap: k.lap, offset: k.offset, turns: k.turns, extra: k.extra });
        }
    }
}

/// One leg's lock as [`FootLocks::get`] gives it and [`FootLocks::set`]
/// takes it (what the C ABI's `pw_foot_locks` holds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldLock {
    /// The contact (its index among the leg's), with [`HANDING_BACK`] set
    /// once it has ended and its lock is handed back over the swing.
    pub contact: u32,
    /// The loop of the walk's cycle the contact began in.
    pub lap: i64,
    /// The footing's offset the lock was set with (model space).
    pub offset: Vec3,
    /// Handing back: the thigh's, calf's and foot's turns the lock gave the
    /// leg as the contact ended, on the pose's (identity otherwise).
    pub turns: [Quat; 3],
    /// Handing back: the pelvis' extra drop then (skeleton units).
    pub extra: f32,
}

impl Feet {
    /// As [`Feet::target_at`] for the frame at `time` (`phase` in the
    /// cycle), the footing's offset of the contact held in `locks`, or set
    /// there: in the contact's ramp in, with these `weights`; past it (the
    /// pass coming in mid-contact: the weight back from 0, a time jump, a
    /// new character) where the foot is now, `ankle` (model space), so it
    /// does not snap to the lock.
    /// The third value says what the swing after a contact whose lock is
    /// held (with a layer's footing) does: hand back the turns the lock left
    /// (how much is left of them), or, in the swing's first frame, hold the
    /// foot on the lock for that frame, as in the contact, so the pass can
    /// keep what that does to the leg ([`FootLocks::hand_back`]). At
    /// `finishing` (weight 0) no new lock is set.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn target_held(
        &self,
        leg: usize,
        time: f32,
        phase: f32,
        weights: &[f32],
        locks: &mut FootLocks,
        ankle: Vec3,
        finishing: bool,
    ) -> (f32, Vec3, Swing) {
        let Some((ci, w, since)) = self.contact_at(leg, phase) else {
            // in the swing: the lock of the contact it lifted from, if held,
            // is handed back; otherwise the foot is the pose's already
            if let (Some((ci, u)), Some((_, since, _))) = (self.swing_at(leg, phase), self.last_started(leg, phase))
                && let Some(h) = locks.held[leg]
                && h.lap == self.lap(time, since, ci, leg)
                && !self.swing_wraps(leg, ci, phase)
            {
                if h.contact == ci as u32 | HANDING_BACK {
                    return (0.0, Vec3::ZERO, Swing::Turns(h.turns, h.extra, super::turns_left(u)));
                }
                if h.contact == ci as u32 {
                    // (the lock goes on with the walk's ankle for this frame, as in the contact)
                    return (0.0, Vec3::ZERO, Swing::Fresh(self.lock_at(leg, phase) + h.offset));
                }
            }
            locks.held[leg] = None;
            return (0.0, Vec3::ZERO, Swing::Free);
        };
        // the loop of the cycle the contact began in
        let lap = self.lap(time, since, ci, leg);
        let contact = ci as u32;
        let offset = match locks.held[leg] {
            Some(h) if h.contact == contact && h.lap == lap => h.offset,
            _ if finishing => {
                // (at weight 0 no new lock is set)
                locks.held[leg] = None;
                return (0.0, Vec3::ZERO, Swing::Free);
            }
            _ => {
                // where the foot is as the lock is set: it lands where the
                // pose (and the hand-back over the swing before) brings it
                // with a layer's footing, and where the pass comes in
                // mid-contact (the weight back from 0, a time jump, a new
                // character); in a ramp in without one, where the footing puts it
                let offset = if w < 1.0 && !self.hands_back_in_swing() {
                    self.footing_offset(leg, ci, weights)
                } else {
                    let d = ankle - self.lock_at(leg, phase);
                    Vec3::new(d.x, 0.0, d.z)
                };
                locks.held[leg] = Some(Held { contact, lap, offset, turns: [Quat::IDENTITY; 3], extra: 0.0 });
                offset
            }
        };
        (w, self.lock_at(leg, phase) + offset, Swing::Free)
    }

    /// The loop of the cycle in which contact `ci` of `leg`, begun `since`
    /// seconds before `time`, began.
    #[inline]
    fn lap(&self, time: f32, since: f32, ci: usize, leg: usize) -> i64 {
        let start = f64::from(time) - f64::from(since) - f64::from(self.contacts[leg][ci].start);
        (start / f64::from(self.cycle)).round() as i64
    }
}
