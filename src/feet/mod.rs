//! Feet on the ground after the warp (issue 13; thesis 7.3, 7.6): foot
//! contacts found in the walk, a pelvis drop (the positional strand) and a
//! two-bone IK per leg, as a post-process over any bone rotations.
//!
//! The pose warp turns bones and leaves positions alone, so a crouched walk
//! floats and a time-warped one skates. From the walk this module finds when
//! each foot is planted (low and still in the world; for an in-place walk
//! "the world" moves at the root speed estimated from the planted feet) and
//! where. At run time, wherever the warp's weight is above 0 (fully at any
//! such weight: a planted foot stays planted at 0.25 as at 1) it lowers the
//! root so the planted feet reach their height, then turns each leg's thigh
//! and calf so the ankle goes where the walk's planted ankle goes, moved by
//! the footing: the knee stays in the plane the warped pose gives it, a soft
//! limit keeps a leg near full stretch from snapping straight, and the
//! ankle keeps its warped orientation. With a layer's footing the foot is
//! planted over the whole contact and what the lock did to the leg is
//! handed back over the swing after it (without one, by a C1 ramp at the
//! edges of each contact). A swinging foot the drop would put under the
//! floor is lifted (planned ahead, at build, with a layer's footing), and
//! no ankle or toe ends below its lowest in the walk. Only the legs' thigh,
//! calf and foot rotations and the root's translation change.

mod batch;
mod contacts;
mod footing;
mod ground;
pub mod ik;
mod legs;
mod locks;
mod motion;

use glam::{Quat, Vec3, Vec4};

use crate::error::{Error, Result, finite, try_vec};
use crate::limits::MAX_FEET_WORK;
use crate::math::{loop_time, normalized, quat_lerp, smoothstep};
use crate::skeleton::{ModelTransform, Skeleton};

pub use batch::{FeetBatch, LockSlot};
pub use contacts::Contact;
pub use ground::Ground;
use ground::Under;
pub use legs::Leg;
use locks::Swing;
pub use locks::{FootLocks, HANDING_BACK, HeldLock};
pub use motion::{RootMotion, SyncMarker};

/// Most legs one [`Feet`] takes (a quadruped's four).
pub const MAX_LEGS: usize = 4;

/// Tolerances and the ramp of the feet pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeetConfig {
    /// A foot is low within this height above its lowest point (skeleton
    /// units; default 0.03: 3 cm for a skeleton in metres).
    pub height_tolerance: f32,
    /// A foot is still below this speed in the world (units per second;
    /// default 0.75: a foot in stance moves less even in noisy capture, a
    /// swinging one several times faster).
    pub speed_tolerance: f32,
    /// Gaps shorter than this (seconds; default 0.1) in which a foot stays
    /// low but moves a little are part of the contact around them.
    pub merge_gap: f32,
    /// Contacts shorter than this are ignored (seconds; default 0.05).
    pub min_contact: f32,
    /// The IK blends in over this long at the start of a contact and out
    /// over as long at its end (seconds; both eases C1, the one out
    /// smoothstep, the one in holding its rate through the middle; default 0.2, at
    /// most a third of the contact). With a layer's footing there are none:
    /// the foot is planted over the whole contact and its lock handed back
    /// over the swing after it.
    pub ramp: f32,
    /// Rate at which the walk is sampled to find contacts (Hz; default 120).
    pub rate: f32,
    /// During a contact, turn the foot to the walk's own planted orientation
    /// in the character's frame, so its sole lies on the ground as the
    /// walk's does (blended by the contact's ramp); off (the default), the
    /// ankle keeps the warped pose's orientation.
    pub align_sole: bool,
}

impl Default for FeetConfig {
    fn default() -> Self {
        FeetConfig {
            height_tolerance: 0.03,
            speed_tolerance: 0.75,
            merge_gap: 0.1,
            min_contact: 0.05,
            ramp: 0.2,
            rate: 120.0,
            align_sole: false,
        }
    }
}

impl FeetConfig {
    /// The defaults scaled to a skeleton whose legs (hip to ankle) are
    /// `leg_length` long in its own units: the defaults suit the built-in
    /// stick-man's 0.85 m legs, so CMU captures (legs about 14.6 units) get
    /// tolerances about 17 times larger.
    pub fn for_leg_length(leg_length: f32) -> FeetConfig {
        let k = leg_length / 0.85;
        let d = FeetConfig::default();
        FeetConfig { height_tolerance: d.height_tolerance * k, speed_tolerance: d.speed_tolerance * k, ..d }
    }

    /// Every value finite and positive, the rate in [1, 1000] Hz.
    pub fn validate(&self) -> Result<()> {
        let v = [
            ("height_tolerance", self.height_tolerance),
            ("speed_tolerance", self.speed_tolerance),
            ("min_contact", self.min_contact),
            ("merge_gap", self.merge_gap),
            ("ramp", self.ramp),
            ("rate", self.rate),
        ];
        for (n, x) in v {
            finite(x, || format!("feet {n}"))?;
            if x <= 0.0 {
                return Err(Error::InvalidWeight { what: format!("feet {n}"), value: x });
            }
        }
        // below 1 Hz a walk's cycle is stretched to a second of samples or
        // more (found by the layer_feet fuzz target: at 1e-30 Hz contacts and
        // ramps of 1e29 s, and the ramps' hand-over would not end)
        if !(1.0..=1000.0).contains(&self.rate) {
            return Err(Error::InvalidSampleRate { rate: self.rate });
        }
        Ok(())
    }
}

/// What the pass did to one leg at one time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LegState {
    /// The IK ran on this leg (a contact or its ramp, at a non-zero weight).
    pub active: bool,
    /// The target was out of reach: the leg was stretched as far as the
    /// soft limit lets it and the ankle stopped short.
    pub unreachable: bool,
}

/// The buffers one feet pass works in ([`Feet::context`], [`Feet::apply_in`]):
/// the caller's, so the pass allocates nothing and shares nothing between
/// threads (ozz-animation's job context). Use one per thread at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct FeetContext {
    local: Vec<Quat>,
    model: Vec<ModelTransform>,
    states: Vec<LegState>,
    drop: f32,
    /// The legs' chains of a batch's characters in lanes ([`Feet::apply_batch`]).
    lanes: Vec<batch::ChainLane>,
}

impl FeetContext {
    /// The model transforms the pass works in (one per bone), for a
    /// caller that composes the legs' chain into them first
    /// ([`Feet::apply_targets_composed_in`]).
    pub(crate) fn model_mut(&mut self) -> &mut [ModelTransform] {
        &mut self.model
    }

    /// What the last pass run in this context did, one state per leg.
    pub fn states(&self) -> &[LegState] {
        &self.states
    }

    /// How far the last pass run in this context lowered the root (the
    /// pelvis drop, skeleton units; negative where it raised it, on the
    /// engine's ground), for an engine that moves its capsule or camera with it.
    pub fn pelvis_drop(&self) -> f32 {
        self.drop
    }
}

/// The feet of one walk: legs, contacts and the walk's root speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Feet {
    skeleton: Skeleton,
    legs: Vec<Leg>,
    contacts: Vec<Vec<Contact>>,
    velocity: Vec3,
    cycle: f32,
    /// The walk loops in place (its root does not travel): what is sampled
    /// over its cycle wraps round the cycle's end. A travelling root's does not.
    cyclic: bool,
    /// Samples of `heights` (and `soles`, `drops`) per second of the cycle.
    samples_per_second: f32,
    config: FeetConfig,
    /// Each leg's ankle height in the walk over one cycle, at `config.rate`:
    /// the planted height a target takes (so a heel rising at push-off rises).
    heights: Vec<Vec<f32>>,
    /// Each leg's ankle in the walk over one cycle, as `heights` (model
    /// space, the walk's root): where a planted foot goes.
    paths: Vec<Vec<Vec3>>,
    /// Each leg's lowest ankle height in the walk: on the engine's ground
    /// no ankle goes lower above the ground under it.
    floors: Vec<f32>,
    /// Each leg's lowest toe height in the walk (infinite without a toe):
    /// no toe goes lower (above the engine's ground).
    toe_floors: Vec<f32>,
    /// Each leg's knee direction in its thigh's frame (the walk's mean).
    poles: Vec<Vec3>,
    /// Each leg's thigh and calf lengths (hip to knee, knee to ankle) and
    /// their reciprocals.
    lengths: Vec<[f32; 4]>,
    /// With `config.align_sole`: each leg's ankle rotation in model space
    /// over one cycle, as `heights` (empty without).
    soles: Vec<Vec<Quat>>,
    /// With [`Feet::with_footing`]: per leg, contact and pose, how far (in
    /// the ground plane) the pose at full weight moves the foot from the
    /// walk's lock as it lands. Empty without.
    footing: Vec<Vec<Vec<Vec3>>>,
    /// With [`Feet::with_footing`]: per leg, contact and pose, what the pass
    /// at full weight of that pose does to the leg as the contact ends (the
    /// thigh's, calf's and foot's turns on the pose's) and the pelvis' extra
    /// drop then: handed back over the swing after it. Empty without.
    lift_turns: Vec<Vec<Vec<LiftTurns>>>,
    /// With [`Feet::with_footing`]: per pose, its smoothed pelvis drop over
    /// one cycle at `config.rate` (see `drop_curves`). Empty without.
    drops: Vec<Vec<f32>>,
    /// With [`Feet::with_footing`]: per pose and leg, how far that pose at
    /// full weight lifts the foot off its path over one cycle (as `drops`),
    /// planned ahead of where the pelvis drop would put it under the floor.
    lifts: Vec<Vec<Vec<f32>>>,
    /// The walk's root translation over one cycle, as `heights`: the pass
    /// works in the walk's frame and refuses a root far from it.
    roots: Vec<Vec3>,
    /// The walk's root at the cycle's end (`roots` holds the samples before it).
    root_end: Vec3,
    /// The root's heading (radians about up, unwrapped) at each of `roots`'
    /// samples and at the cycle's end.
    headings: Vec<f32>,
    /// How far from the walk's root a root may be: ten of its longest legs.
    root_range: f32,
    /// The legs' bones and the bones that carry them, ascending: what the
    /// pass composes (every leg: it keeps a swinging foot above the floor too).
    chain: Vec<usize>,
}

impl Feet {
    /// The legs.
    pub fn legs(&self) -> &[Leg] {
        &self.legs
    }

    /// Each leg's contacts, in order of their start.
    pub fn contacts(&self, leg: usize) -> &[Contact] {
        &self.contacts[leg]
    }

    /// The walk's root motion per second: zero for a clip whose root
    /// travels (its frame is the world), else estimated from the planted feet.
    pub fn root_velocity(&self) -> Vec3 {
        self.velocity
    }

    /// The walk's cycle (its duration), over which contacts repeat.
    pub fn cycle(&self) -> f32 {
        self.cycle
    }

    /// The skeleton.
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// The legs and the bones that carry them, ascending (what the pass composes).
    pub(crate) fn chain(&self) -> &[usize] {
        &self.chain
    }

    /// The contact weight of `leg` at walk time `t` (1 inside a contact,
    /// easing from and to 0 over its first and last `ramp` seconds) and that
    /// contact's target for the ankle in model space at `t`.
    pub fn target(&self, leg: usize, t: f32) -> (f32, Vec3) {
        self.target_weighted(leg, t, &[])
    }

    /// As [`Feet::target`], the lock moved by the footing of each pose at
    /// its weight (see [`Feet::with_footing`]; without it, as `target`).
    pub fn target_weighted(&self, leg: usize, t: f32, weights: &[f32]) -> (f32, Vec3) {
        self.target_at(leg, self.phase(t), weights)
    }

    /// `t` wrapped into the cycle, `[0, cycle)`: as [`loop_time`], with a
    /// truncation in place of its division (a libm call on x86-64's base
    /// instruction set) for times within about 2^23 cycles.
    #[inline]
    fn phase(&self, t: f32) -> f32 {
        if (0.0..self.cycle).contains(&t) {
            return t;
        }
        let x = t / self.cycle;
        if x.abs() >= 8.0e6 {
            return loop_time(t, self.cycle) % self.cycle;
        }
        let k = x as i32 as f32;
        let k = if k > x { k - 1.0 } else { k };
        (t - k * self.cycle).clamp(0.0, self.cycle * (1.0 - f32::EPSILON))
    }

    /// As [`Feet::target_weighted`] at `phase`, already in the cycle.
    #[inline]
    fn target_at(&self, leg: usize, phase: f32, weights: &[f32]) -> (f32, Vec3) {
        let Some((ci, w, _)) = self.contact_at(leg, phase) else {
            return (0.0, Vec3::ZERO);
        };
        (w, self.lock_at(leg, phase) + self.footing_offset(leg, ci, weights))
    }

    /// The contact of `leg` that holds `phase`: its index, its weight there
    /// (the ramps') and the time since it began.
    #[inline]
    fn contact_at(&self, leg: usize, phase: f32) -> Option<(usize, f32, f32)> {
        let (ci, since, len) = self.last_started(leg, phase)?;
        if since > len {
            return None;
        }
        let c = &self.contacts[leg][ci];
        // (the ramp out keeps smoothstep, whose rate falls to nothing over
        // more of the ramp: with the ramp in's ease the foot left the
        // contact faster than the pose's foot; docs/FEET.md)
        let out = if len - since < c.ramp_out { smoothstep((len - since) / c.ramp_out) } else { 1.0 };
        Some((ci, ramp_weight(since, c.ramp_in).min(out), since))
    }

    /// The contact of `leg` that began last at or before `phase`: its index,
    /// the time since it began and its length (cyclic; the foot is in it
    /// where the time since is no longer than its length, else in the swing
    /// after it).
    #[inline]
    fn last_started(&self, leg: usize, phase: f32) -> Option<(usize, f32, f32)> {
        // A leg's contacts are disjoint and sorted by start, so the one that
        // can hold `phase` is the last to start at or before it, or (before
        // the first start) the last one, which may wrap round the cycle's end.
        let cs = &self.contacts[leg];
        let k = cs.partition_point(|c| c.start <= phase);
        let ci = if k == 0 { cs.len().checked_sub(1)? } else { k - 1 };
        let c = &cs[ci];
        // time since the contact started, cyclic, and its length (both
        // differences lie within one cycle: one add wraps them, as
        // rem_euclid would, without its division)
        let wrap = |x: f32| if x < 0.0 { x + self.cycle } else { x };
        Some((ci, wrap(phase - c.start), wrap(c.end - c.start)))
    }

    /// Whether the pass hands a lock back over the swing after its contact
    /// (with a layer's footing) rather than over a ramp inside it.
    #[inline]
    fn hands_back_in_swing(&self) -> bool {
        !self.lift_turns.is_empty()
    }

    /// Where `leg` swings at `phase` (not in a contact), with a footing: the
    /// contact it lifted from and its share of the swing's time (by the time
    /// into the swing, not the cycle's samples: the phase just before a
    /// contact's start reads the swing's end).
    #[inline]
    fn swing_at(&self, leg: usize, phase: f32) -> Option<(usize, f32)> {
        if !self.hands_back_in_swing() {
            return None;
        }
        let (ci, since, len) = self.last_started(leg, phase)?;
        if since <= len {
            return None;
        }
        let cs = &self.contacts[leg];
        let next = &cs[(ci + 1) % cs.len()];
        // (both within one cycle: one add wraps the difference, as
        // rem_euclid would, without its division)
        let d = next.start - cs[ci].end;
        let swing = if d < 0.0 { d + self.cycle } else { d };
        let swing = if swing <= 0.0 { self.cycle - len } else { swing };
        // (a swing of no length is over)
        Some((ci, if swing > 0.0 { ((since - len) / swing).clamp(0.0, 1.0) } else { 1.0 }))
    }

    /// Whether `leg`'s swing at `phase`, after contact `ci`, runs round the
    /// cycle's end of a walk that travels: it does not loop in the world, so
    /// nothing is handed back from that contact (the swing still comes down
    /// to the walk's height before its landing).
    #[inline]
    fn swing_wraps(&self, leg: usize, ci: usize, phase: f32) -> bool {
        !self.cyclic && phase < self.contacts[leg][ci].start
    }

    /// What the pass does to `leg` as contact `ci` ends under `weights`,
    /// from each pose's at full weight: each turn by its pose's weight (one
    /// after another), the extra drop by the sum of the weights'.
    #[inline]
    fn lift_turns_at(&self, leg: usize, ci: usize, weights: &[f32]) -> LiftTurns {
        let mut out = LiftTurns { turns: [Quat::IDENTITY; 3], extra: 0.0 };
        if let Some(per_pose) = self.lift_turns.get(leg).and_then(|c| c.get(ci)) {
            for (p, &w) in per_pose.iter().zip(weights) {
                for (o, q) in out.turns.iter_mut().zip(p.turns) {
                    *o = Quat::IDENTITY.slerp(q, w) * *o;
                }
                out.extra += p.extra * w.clamp(0.0, 1.0);
            }
        }
        out
    }

    /// Where a planted foot of `leg` goes at `phase`, before any footing:
    /// the walk's own ankle (model space). A planted foot rolls (its heel
    /// rises about the ball), and its ankle moves as it does: an ankle held
    /// still while the foot rolls slides the ball back.
    #[inline]
    fn lock_at(&self, leg: usize, phase: f32) -> Vec3 {
        let p = &self.paths[leg];
        let (k, next, f) = self.sample_at(phase);
        // (a travelling root jumps back by its stride at the cycle's end:
        // the last step goes on as the one before it)
        let b = if next == 0 && !self.cyclic && k > 0 { p[k] * 2.0 - p[k - 1] } else { p[next] };
        p[k] + (b - p[k]) * f
    }

    /// How far each pose's footing at its weight moves contact `ci` of
    /// `leg`'s lock (zero without a footing).
    #[inline]
    fn footing_offset(&self, leg: usize, ci: usize, weights: &[f32]) -> Vec3 {
        let mut offset = Vec3::ZERO;
        if let Some(f) = self.footing.get(leg).and_then(|f| f.get(ci)) {
            for (d, w) in f.iter().zip(weights) {
                offset += *d * *w;
            }
        }
        offset
    }

    /// The lift the footing plans for `leg` at `phase` under `weights` (each
    /// clamped to [0, 1]); 0 without a footing.
    #[inline]
    fn planned_lift(&self, leg: usize, phase: f32, weights: &[f32]) -> f32 {
        if self.lifts.is_empty() {
            return 0.0;
        }
        let (k, next, f) = self.sample_at(phase);
        weights
            .iter()
            .zip(&self.lifts)
            .map(|(w, p)| {
                let p = &p[leg];
                w.clamp(0.0, 1.0) * (p[k] + (p[next] - p[k]) * f)
            })
            .sum()
    }

    /// The foot's model-space rotation for the IK: `warped`, or with
    /// `align_sole` the walk's planted one blended in by the contact weight `c`.
    fn sole(&self, leg: usize, phase: f32, c: f32, warped: Quat) -> Quat {
        let Some(s) = self.soles.get(leg) else { return warped };
        let (k, next, f) = self.sample_at(phase);
        let walk = quat_lerp(s[k], s[next], f);
        quat_lerp(warped, walk, c)
    }

    /// Where `phase` falls among the cycle's samples (`heights`, `soles`,
    /// `drops`): the sample before it, the one after (cyclic) and the
    /// fraction between them.
    #[inline]
    fn sample_at(&self, phase: f32) -> (usize, usize, f32) {
        let n = self.heights[0].len();
        let x = phase * self.samples_per_second;
        // (a phase lies in [0, cycle): the sample index fits 32 bits, and the
        // 32-bit conversion is one instruction where usize's is several)
        let k = (x as u32 as usize).min(n - 1);
        (k, if k + 1 == n { 0 } else { k + 1 }, x - k as f32)
    }

    /// The pass: `local` holds every bone's local rotation at walk time
    /// `time` (the warp's, a layer's, the engine's), `root` the root bone's
    /// translation; both are corrected in place. `weight` is the warp's:
    /// at 0 (or below) the pass does nothing, above 0 it plants the feet
    /// fully (the pelvis drop measured on the weighted pose itself) and keeps
    /// every foot, planted or swinging, at or above its lowest in the walk
    /// (ankle and toe: a swinging leg the drop would put under is lifted).
    /// `scratch` holds at least a bone count of model transforms (the
    /// caller's, so nothing is allocated; afterwards it holds the model
    /// transforms of the legs and the bones that carry them, lowered by the
    /// pelvis drop, mostly before the IK, and other entries are not
    /// written); `states`, one per leg, says what happened (a lifted
    /// swinging leg is active).
    pub fn apply(
        &self,
        time: f32,
        weight: f32,
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        self.apply_weights(time, &[weight], local, root, scratch, states)
    }

    /// A context for [`Feet::apply_in`]: the buffers one pass needs, sized
    /// for these feet, owned by the caller (one per thread that runs passes).
    pub fn context(&self) -> Result<FeetContext> {
        let n = self.skeleton.bone_count();
        let mut local = try_vec(n, "feet context rotations")?;
        local.resize(n, Quat::IDENTITY);
        let mut model = try_vec(n, "feet context model transforms")?;
        model.resize(n, ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO });
        let mut lanes = try_vec(self.chain.len(), "feet context lanes")?;
        lanes.resize(self.chain.len(), [[0.0; batch::LANES]; 7]);
        Ok(FeetContext { local, model, states: vec![LegState::default(); self.legs.len()], drop: 0.0, lanes })
    }

    /// As [`Feet::apply_weights`] on rotations of any type that converts to and
    /// from a quaternion (glam's, or a C struct read and written in place),
    /// with the buffers of `ctx` (made by [`Feet::context`] for feet of the
    /// same bone and leg counts); `ctx.states()` then says what the pass did.
    /// On an error `rotations` and `root` are as they were. Allocates nothing.
    pub fn apply_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, weights, Under::Floor, Lock::Walk, rotations, root)
    }

    /// The pass with the caller's own contacts (an engine's contact
    /// tracks, a gait blend's feet): `targets`, one per leg, give each leg's
    /// contact weight (0: swinging, 1: planted, between: the IK blended in
    /// by it) and where its ankle goes in model space (kept at least at its
    /// floor, [`Feet::floor`]). The walk gives the rest: its floors, its
    /// legs' reach and knee directions; the pelvis drops where a planted
    /// ankle is lower than the pose puts it or out of reach, swinging feet
    /// are kept above the floor, as in [`Feet::apply_in`]; a footing
    /// ([`Feet::with_footing`]) is not read. `time` is the walk's (the
    /// phase its heights and soles are read at). Nothing is written on an
    /// error: targets not one per leg, a weight outside [0, 1] or a target
    /// not finite. Allocates nothing.
    pub fn apply_targets_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        targets: &[FootTarget],
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, &[], Under::Floor, Lock::Given(targets), rotations, root)
    }

    /// As [`Feet::apply_targets_in`] where the caller has composed the legs'
    /// chain ([`Feet::chain`]) into `ctx`'s model transforms
    /// ([`FeetContext::model_mut`]) from these `rotations` and `root`
    /// already, by [`Skeleton::compose_subset_by`]: the pass does not
    /// compose it again.
    ///
    /// [`Skeleton::compose_subset_by`]: crate::skeleton::Skeleton::compose_subset_by
    pub(crate) fn apply_targets_composed_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        targets: &[FootTarget],
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, &[], Under::Floor, Lock::Composed(targets), rotations, root)
    }

    /// Whether `ctx` was made for feet of these bone and leg counts, and
    /// `rotations` is a bone count.
    fn context_fits(&self, ctx: &FeetContext, rotations: usize) -> Result<()> {
        let n = self.skeleton.bone_count();
        if rotations != n {
            return Err(Error::BoneCountMismatch { expected: n, found: rotations });
        }
        if ctx.local.len() != n {
            return Err(Error::CountMismatch { what: "feet context bones", expected: n, found: ctx.local.len() });
        }
        if ctx.states.len() != self.legs.len() {
            return Err(Error::CountMismatch {
                what: "feet context legs",
                expected: self.legs.len(),
                found: ctx.states.len(),
            });
        }
        Ok(())
    }

    /// The pass in `ctx`'s buffers, on any rotation type; `rotations` and
    /// `root` written only on success.
    #[allow(clippy::too_many_arguments)]
    fn run_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        under: Under<'_>,
        lock: Lock<'_>,
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.context_fits(ctx, rotations.len())?;
        for (q, r) in ctx.local.iter_mut().zip(rotations.iter()) {
            *q = (*r).into();
        }
        let mut r = *root;
        self.pass(time, weights, under, lock, &mut ctx.local, &mut r, &mut ctx.model, &mut ctx.states)?;
        for (o, q) in rotations.iter_mut().zip(ctx.local.iter()) {
            *o = R::from(*q);
        }
        ctx.drop = root.y - r.y;
        *root = r;
        Ok(())
    }

    /// As [`Feet::apply`] after a layer with several poses: `weights` are
    /// the layer's (one per pose: with [`Feet::with_footing`], exactly as
    /// many as the layer has poses, else [`Error::CountMismatch`]). The pass
    /// runs where the largest weight is above 0 and then plants each foot
    /// fully (by its contact's ramp alone: a planted foot stays planted at
    /// weight 0.25 as at 1); with [`Feet::with_footing`] each pose's footing
    /// moves the locks, and its pelvis drop lowers the root, by its weight
    /// (clamped to [0, 1]).
    pub fn apply_weights(
        &self,
        time: f32,
        weights: &[f32],
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        self.pass(time, weights, Under::Floor, Lock::Walk, local, root, scratch, states)
    }

    /// As [`Feet::apply_weights`] for a character whose `locks` the caller
    /// keeps from frame to frame (one [`FootLocks`] per character): each
    /// contact's lock is set at its first frame, where the foot is, and held
    /// until it ends, so a planted foot stays where it landed while the
    /// weights change (the stateless pass moves the lock with each pose's
    /// footing at this frame's weights). With a layer's footing the lock is
    /// then handed back over the swing: what it did to the leg as the foot
    /// lifted (measured; the stateless pass hands back the footing's
    /// prediction of it), undone over the swing's first 80 % of its time, and
    /// the foot comes down to the walk's height before it lands. At weight
    /// 0 the pass finishes the locks it holds (their contacts and swings)
    /// before it is off. Nothing, `locks` included, is written on an error.
    #[allow(clippy::too_many_arguments)]
    pub fn apply_held(
        &self,
        time: f32,
        weights: &[f32],
        locks: &mut FootLocks,
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        self.pass(time, weights, Under::Floor, Lock::Held(locks), local, root, scratch, states)
    }

    /// The pass in `ctx`'s buffers with its options: the engine's `ground`
    /// (one per leg; `None`: the walk's floor, as [`Feet::apply_in`]; `Some`:
    /// as [`Feet::apply_on_ground_in`]) and the caller's `locks` (`None`:
    /// stateless; `Some`: held, as [`Feet::apply_held`]). What the feet
    /// job runs. Allocates nothing.
    #[allow(clippy::too_many_arguments)]
    pub fn apply_options_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        ground: Option<&[Ground]>,
        locks: Option<&mut FootLocks>,
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        let under = ground.map_or(Under::Floor, Under::Given);
        let lock = locks.map_or(Lock::Walk, Lock::Held);
        self.run_in(ctx, time, weights, under, lock, rotations, root)
    }

    /// As [`Feet::apply_held`] in `ctx`'s buffers, on rotations of any
    /// type (as [`Feet::apply_in`]). Allocates nothing.
    pub fn apply_held_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        locks: &mut FootLocks,
        time: f32,
        weights: &[f32],
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        self.run_in(ctx, time, weights, Under::Floor, Lock::Held(locks), rotations, root)
    }

    /// Checks what every pass and probe reads, before anything is written:
    /// the time, the weights (one per pose with a layer's footing), the
    /// rotations and root, the buffers' sizes, the root's distance from the
    /// walk's. Returns the phase and the largest weight, clamped to [0, 1].
    #[allow(clippy::too_many_arguments)]
    fn check<R: Copy + Into<Quat>>(
        &self,
        footing: bool,
        time: f32,
        weights: &[f32],
        local: &[R],
        root: Vec3,
        scratch: usize,
        states: usize,
    ) -> Result<(f32, f32)> {
        let time = finite(time, || "time".into())?;
        // feet with a layer's footing read one weight per pose of that layer
        if footing && !self.drops.is_empty() && weights.len() != self.drops.len() {
            return Err(Error::CountMismatch {
                what: "pose weights",
                expected: self.drops.len(),
                found: weights.len(),
            });
        }
        let mut weight = 0.0f32;
        for (i, w) in weights.iter().enumerate() {
            weight = weight.max(finite(*w, || format!("weight {i}"))?);
        }
        let n = self.skeleton.bone_count();
        if local.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: local.len() });
        }
        if !root.is_finite() || !all_finite(local) {
            return Err(Error::NonFinite { what: "rotations or root".into() });
        }
        if scratch < n || states < self.legs.len() {
            return Err(Error::BufferTooSmall { needed: n.max(self.legs.len()), provided: scratch.min(states) });
        }
        let phase = self.phase(time);
        let away = (root - self.roots[self.sample_at(phase).0]).abs().max_element();
        if away > self.root_range {
            return Err(Error::InvalidWeight {
                what: format!(
                    "the root's distance from the walk's root at time {time} (the pass works in the walk's frame; at most {})",
                    self.root_range
                ),
                value: away,
            });
        }
        Ok((phase, weight.clamp(0.0, 1.0)))
    }

    /// Checks the caller's held locks before a pass reads them: each held
    /// lock's offset and extra drop finite and within [`Feet::check`]'s
    /// range of the walk (ten of its longest legs), and a lock handed back
    /// turns of unit length (to within 1e-3). A lock set by hand
    /// ([`FootLocks::set`], the C ABI's `pw_foot_locks`) may hold anything.
    pub(super) fn check_locks(&self, locks: &FootLocks) -> Result<()> {
        for l in 0..self.legs.len() {
            let Some(h) = locks.get(l) else { continue };
            if !h.offset.is_finite() || !h.extra.is_finite() {
                return Err(Error::NonFinite { what: format!("held lock of leg {l}: its offset or extra drop") });
            }
            let far = h.offset.abs().max_element().max(h.extra.abs());
            if far > self.root_range {
                return Err(Error::InvalidWeight {
                    what: format!("held lock of leg {l}: its offset or extra drop (at most {})", self.root_range),
                    value: far,
                });
            }
            if h.contact & HANDING_BACK != 0
                && let Some(t) = h.turns.iter().find(|t| !t.is_finite() || (t.length_squared() - 1.0).abs() > 1e-3)
            {
                return Err(Error::InvalidWeight {
                    what: format!("held lock of leg {l}: a turn handed back not of unit length"),
                    value: t.length(),
                });
            }
        }
        Ok(())
    }

    /// Whether the held pass at weight 0 goes on with `locks` (it finishes
    /// the locks it holds: their contacts and swings).
    #[inline]
    pub(super) fn finishes(&self, locks: &FootLocks) -> bool {
        locks.any() && self.hands_back_in_swing()
    }

    /// Whether a pass at largest weight `w` (clamped), on the engine's
    /// ground or not, `finishing` held locks ([`Feet::finishes`]) or not,
    /// reads the legs' chain at all: at weight 0 on the walk's floor with
    /// nothing to finish it is off, and a rotation of no length there is not
    /// refused.
    #[inline]
    pub(super) fn reads_chain(&self, w: f32, on_ground: bool, finishing: bool) -> bool {
        w != 0.0 || on_ground || finishing
    }

    /// What [`Feet::check`] returns for a time and weights it accepted: the
    /// phase and the largest weight, clamped to [0, 1].
    #[inline]
    fn phase_and_weight(&self, time: f32, weights: &[f32]) -> (f32, f32) {
        (self.phase(time), weights.iter().fold(0.0f32, |m, w| m.max(*w)).clamp(0.0, 1.0))
    }

    /// The pass of [`Feet::apply_weights`], on the walk's flat floor or on
    /// the engine's ground (given, one per leg, or looked up once the pass
    /// knows where the feet will be), checked.
    #[allow(clippy::too_many_arguments)]
    fn pass(
        &self,
        time: f32,
        weights: &[f32],
        under: Under<'_>,
        lock: Lock<'_>,
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        let callers = matches!(lock, Lock::Given(_) | Lock::Composed(_));
        let (phase, w) = self.check(!callers, time, weights, local, *root, scratch.len(), states.len())?;
        self.pass_checked(time, phase, w, weights, under, lock, false, local, root, scratch, states)
    }

    /// The pass after [`Feet::check`] (its phase and largest weight): fails
    /// only on what the check does not see (the caller's targets and
    /// ground, a zero rotation in the legs' chain). `composed`: the legs'
    /// chain is in `scratch` already (composed from these rotations and root).
    #[allow(clippy::too_many_arguments)]
    fn pass_checked(
        &self,
        time: f32,
        phase: f32,
        mut w: f32,
        weights: &[f32],
        under: Under<'_>,
        lock: Lock<'_>,
        composed: bool,
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        let (callers, composed) = match lock {
            Lock::Given(t) => (Some(t), composed),
            Lock::Composed(t) => (Some(t), true),
            _ => (None, composed),
        };
        if let Some(t) = callers {
            self.check_targets(t)?;
            w = 1.0;
        }
        // (the footing is the layer's: not read with the caller's targets)
        let weights = if callers.is_some() { &[][..] } else { weights };
        let locks = if let Lock::Held(l) = lock { Some(l) } else { None };
        if let Some(l) = locks.as_deref() {
            self.check_locks(l)?;
        }
        let legs = self.legs.len();
        let mut given = [Ground::FLAT; MAX_LEGS];
        if let Under::Given(g) = under {
            self.check_ground(g)?;
            given[..legs].copy_from_slice(g);
        }
        let on_ground = !matches!(under, Under::Floor);
        states[..legs].fill(LegState::default());
        // on the walk's floor the walk at weight 0 is planted already; on
        // the engine's ground it is not
        // (held locks, handed back over the swing, are finished at weight 0:
        // a foot the lock holds stays until its contact ends and is handed
        // back, so the legs do not snap to the pose's as the weight reaches 0)
        let finishing = w == 0.0 && locks.as_ref().is_some_and(|l| self.finishes(l));
        if !self.reads_chain(w, on_ground, finishing) {
            // (held locks let go: a weight coming back locks where the foot is then)
            if let Some(locks) = locks {
                locks.release();
            }
            return Ok(());
        }
        // only the legs and what carries them: the rest of the body is
        // neither read nor composed (a swinging foot is kept above the floor,
        // so every leg is)
        let chain = &self.chain;
        // what the pass reads must be rotations of any non-zero length (the
        // compose normalises them; a zero one is refused before anything is written)
        if !composed {
            self.skeleton.compose_subset_by(chain, |b| local[b], Some(*root), scratch)?;
        }
        // (the caller's locks are written in place: nothing after this
        // fails but the engine's ground looked up inside the pass, which is
        // checked once the locks have moved, so with it they move in a copy
        // written back once the pass has succeeded)
        let mut locks = locks;
        let lookup = matches!(under, Under::Lookup(_));
        let mut copy = if lookup { locks.as_deref().copied() } else { None };
        let mut held = if lookup { copy.as_mut() } else { locks.as_deref_mut() };
        let mut targets = [(0.0f32, Vec3::ZERO); MAX_LEGS];
        // (what a swinging leg has to hand back from its last lock; or, in
        // the swing's first frame with held locks, where the lock goes on
        // holding the foot for that frame)
        let mut swings = [Swing::Free; MAX_LEGS];
        // (where each leg is in its swing, once: the time's share of it)
        let mut swing_time = [None; MAX_LEGS];
        for (l, t) in targets.iter_mut().enumerate().take(legs) {
            (*t, swings[l]) = match (callers, held.as_deref_mut()) {
                (Some(g), _) => ((g[l].weight, g[l].ankle), Swing::Free),
                (None, Some(h)) => {
                    let (c, at, swing) =
                        self.target_held(l, time, phase, weights, h, scratch[self.legs[l].ankle].position, finishing);
                    ((c, at), swing)
                }
                (None, None) => {
                    let t = self.target_at(l, phase, weights);
                    let at = if t.0 <= 0.0 { self.swing_at(l, phase) } else { None };
                    swing_time[l] = at.map(|(_, u)| u);
                    let swing = match at {
                        Some((ci, u)) if !self.swing_wraps(l, ci, phase) => {
                            let lt = self.lift_turns_at(l, ci, weights);
                            Swing::Turns(lt.turns, lt.extra, turns_left(u))
                        }
                        _ => Swing::Free,
                    };
                    (t, swing)
                }
            };
            if callers.is_none() && t.0 <= 0.0 && swing_time[l].is_none() {
                swing_time[l] = self.swing_at(l, phase).map(|(_, u)| u);
            }
        }
        // the swing's first frame after a held lock: the leg stays on the
        // lock's last target for this frame, solved as in the contact (so it
        // does not jump as it lifts), and what that does to it is handed
        // back over the swing from the next
        for (t, s) in targets.iter_mut().zip(&swings) {
            if let Swing::Fresh(end) = *s {
                *t = (1.0, end);
            }
        }
        if finishing && targets[..legs].iter().zip(&swings).all(|(t, s)| t.0 <= 0.0 && *s == Swing::Free) {
            // (all handed back: the pass is off, as at weight 0 without locks)
            if let Some(h) = held {
                h.release();
            }
            if let (Some(l), Some(c)) = (locks, copy) {
                *l = c;
            }
            states[..legs].fill(LegState::default());
            return Ok(());
        }
        if let Under::Lookup(lookup) = under {
            let mut at = [Vec3::ZERO; MAX_LEGS];
            for (l, (leg, &(c, lock))) in self.legs.iter().zip(&targets).enumerate() {
                at[l] = self.probe_point(l, c, lock, scratch[leg.ankle].position);
            }
            lookup(&at[..legs], &mut given[..legs]);
            self.check_ground(&given[..legs])?;
        }
        let ground = on_ground.then_some(&given[..legs]);
        if let Some(g) = ground {
            for (t, g) in targets.iter_mut().zip(g) {
                t.1.y += g.height;
            }
        }
        let targets = &targets[..legs];
        // the pelvis drop: planted ankles down to their targets' height
        let drop = if self.drops.is_empty() || self.drops.len() != weights.len() || callers.is_some() {
            let (mut sum, mut cs) = (0.0f32, 0.0f32);
            for (leg, &(c, t)) in self.legs.iter().zip(targets).filter(|(_, t)| t.0 > 0.0) {
                sum += c * (scratch[leg.ankle].position.y - t.y);
                cs += c;
            }
            // (most of the time one leg is planted: no division); the
            // geometry is the weighted pose's, so the weight is in it already
            if cs > 1.0 { sum / cs } else { sum }
        } else {
            // the footing's smoothed drop of each pose, by its weight
            let (k, next, f) = self.sample_at(phase);
            let pose: f32 =
                weights.iter().zip(&self.drops).map(|(wi, d)| wi.clamp(0.0, 1.0) * (d[k] + (d[next] - d[k]) * f)).sum();
            // and the ground under the planted feet, as the geometry path has it
            let (mut sum, mut cs) = (0.0f32, 0.0f32);
            if let Some(g) = ground {
                for (&(c, _), g) in targets.iter().zip(g) {
                    sum += c * g.height;
                    cs += c;
                }
            }
            pose - if cs > 1.0 { sum / cs } else { sum }
        };
        // a swinging foot coming down (the swing's later half) goes from the
        // pose's foot (lowered by the drop, not by the extra below: that only
        // helps legs reach) to the walk's height; one handing back turns is
        // given its goal from where the turns put it, below
        let mut swing_goals = [None; MAX_LEGS];
        for (l, (leg, &(c, _))) in self.legs.iter().zip(targets).enumerate() {
            if c > 0.0 {
                continue;
            }
            let Some(u) = swing_time[l] else { continue };
            let pose = scratch[leg.ankle].position - Vec3::Y * drop;
            // the height: the walk's own near the landing (where the foot is
            // planted at it), the pose's in the swing's middle (a leg still
            // handing back turns goes to it from where the turns put it, in
            // the swing below; this goal is its reach's, for the hip)
            if u < 0.5 {
                continue;
            }
            let mut goal = pose;
            goal.y += (self.lock_at(l, phase).y - pose.y) * (1.0 - swing_middle(u));
            swing_goals[l] = Some((goal, u));
        }
        // and further where a planted leg could not reach its target: the
        // hip comes down until the leg that needs it most can (by its
        // contact weight; the other legs can bend)
        let mut extra = 0.0f32;
        for (l, (leg, &(c, t))) in self.legs.iter().zip(targets).enumerate() {
            // a foot handed back over its swing asks for its goal's reach
            // near the swing's ends, so the hip does not rise the moment it
            // lifts nor drop the moment it lands (in the air a goal out of
            // reach is reached as far as the leg goes)
            if let (true, Swing::Turns(_, e, h)) = (c <= 0.0, swings[l]) {
                extra = extra.max(e * h);
            }
            let (c, t) = match swing_goals[l] {
                _ if c > 0.0 => (c, t),
                Some((goal, u)) => (1.0 - swing_middle(u), goal),
                None => continue,
            };
            let hip = scratch[leg.hip].position - Vec3::Y * drop;
            let reach = self.hip_reach(l, scratch);
            let (dx2, dy) = (((t - hip) * Vec3::new(1.0, 0.0, 1.0)).length_squared(), hip.y - t.y);
            if dx2 + dy * dy > reach * reach {
                // down until the hip is within reach; past reach horizontally,
                // down to the target's height (continuous where the two meet)
                let down = if dx2 < reach * reach { dy - (reach * reach - dx2).sqrt() } else { dy };
                extra = f32::max(extra, c * capped_drop(down, reach));
            }
        }
        // a root translated down moves every joint down with it: no new composition
        let by = drop + extra;
        if by != 0.0 {
            root.y -= by;
            for &b in chain {
                scratch[b].position.y -= by;
            }
        }
        for (l, (leg, &(c, mut target))) in self.legs.iter().zip(targets).enumerate() {
            // where the ankle is when the foot stands on the floor: the
            // walk's lowest, above the engine's ground if given
            let floor = self.floors[l] + ground.map_or(0.0, |g| g[l].height);
            let planned = self.planned_lift(l, phase, weights);
            if c <= 0.0 {
                // a swinging foot is the pose's, lifted where the footing
                // plans it (ahead of where the drop would put it under the
                // floor, smoothly) and never below the floor
                let mut turned = None;
                if let Swing::Turns(turns, _, h) = swings[l]
                    && h > 0.0
                {
                    // the turns the lock gave the leg as it lifted, handed back
                    for (b, q) in [leg.hip, leg.knee, leg.ankle].into_iter().zip(turns) {
                        // (the caller's rotations may be of any length)
                        let own = normalized(local[b]).unwrap_or(Quat::IDENTITY);
                        local[b] = (quat_lerp(Quat::IDENTITY, q, h) * own).normalize();
                    }
                    self.compose_leg(l, local, scratch);
                    // (and towards the walk's height before landing, from there)
                    let mut goal = scratch[leg.ankle].position;
                    if let Some(u) = swing_time[l]
                        && u >= 0.5
                    {
                        goal.y += (self.lock_at(l, phase).y - goal.y) * (1.0 - swing_middle(u));
                    }
                    turned = Some(goal);
                }
                let mut a = scratch[leg.ankle];
                let at = turned.or(swing_goals[l].map(|g| g.0)).unwrap_or(a.position);
                // (handed back over the swing, the plan comes in after
                // lift-off and goes before landing: the foot is planted at
                // the walk's height on either side)
                let planned = swing_time[l].map_or(planned, |u| planned * swing_middle(u));
                let goal = lifted(at.y, planned, floor, self.lift_band(l));
                if goal > a.position.y || at != a.position {
                    let goal = Vec3::new(at.x, goal, at.z);
                    // (solved as a planted leg is where it comes to be planted)
                    let planted = swing_time[l].map_or(0.0, |u| 1.0 - swing_middle(u));
                    // (with align_sole the sole turns to the walk's planted one
                    // as the foot comes down: the contact takes it so)
                    let landing = swing_time[l].is_some_and(|u| u >= 0.5);
                    let foot = if landing { self.sole(l, phase, planted, a.rotation) } else { a.rotation };
                    let unreachable = self.solve_landing(l, goal, foot, local, scratch, planted);
                    states[l] = LegState { active: true, unreachable };
                    // (the lift keeps the foot's orientation, or takes the sole's)
                    if unreachable {
                        self.compose_leg(l, local, scratch);
                        a = scratch[leg.ankle];
                    } else {
                        a = ModelTransform { rotation: foot, position: goal };
                    }
                }
                self.keep_toe_up(l, ground.map_or(0.0, |g| g[l].height), a, local, scratch);
                continue;
            }
            target.y = target.y.max(floor);
            // a lock the lowered hip still cannot reach (the drop's extra is
            // capped) is reached along the floor: the foot keeps its height
            // and comes towards the hip, so it slides (skate) rather than the
            // pelvis going down to the ground
            let hip = scratch[leg.hip].position;
            let reach = self.hip_reach(l, scratch);
            let flat = (target - hip) * Vec3::new(1.0, 0.0, 1.0);
            let dy = hip.y - target.y;
            let most = (reach * reach - dy * dy).max(0.0).sqrt();
            let dx = flat.length();
            if dx > most {
                target -= flat * ((dx - most) / dx);
            }
            // a planted foot is planted at any weight above 0 (the warped leg
            // at a partial weight lands near the lock as it does at full):
            // solve for the target itself, then blend the leg's rotations by
            // the contact's ramp
            let bones = [leg.hip, leg.knee, leg.ankle];
            // (the caller's, normalised: the blend below reads them)
            let before = bones.map(|b| {
                let q = local[b];
                if (q.length_squared() - 1.0).abs() <= 1e-5 { q } else { normalized(q).unwrap_or(q) }
            });
            let mut foot = self.sole(l, phase, c, scratch[leg.ankle].rotation);
            if let Some(g) = ground
                && self.config.align_sole
            {
                // the sole onto the ground's slope, by the contact's weight
                let tilt = Quat::from_rotation_arc(Vec3::Y, g[l].normal.normalize());
                foot = quat_lerp(Quat::IDENTITY, tilt, c) * foot;
            }
            let mut unreachable = self.solve(l, target, foot, local, scratch);
            // where the foot ends: at its target, in the orientation asked
            // for, where the solve reached it in full
            let mut ankle = (!unreachable).then_some(ModelTransform { rotation: foot, position: target });
            if c < 1.0 {
                for (b, q0) in bones.into_iter().zip(before) {
                    local[b] = quat_lerp(q0, local[b], c);
                }
                // a leg handed back to a pose that goes into the ground is
                // kept on it (the blend of two legs above it may not be)
                // (lifted from the blended leg itself, whose knee plane the
                // solve keeps: no step where the lift starts; the plan lifts
                // the pose's share of the leg)
                self.compose_leg(l, local, scratch);
                let a = scratch[leg.ankle];
                ankle = Some(a);
                let goal = lifted(a.position.y, (1.0 - c) * planned, floor, self.lift_band(l));
                if goal > a.position.y {
                    let goal = Vec3::new(a.position.x, goal, a.position.z);
                    unreachable = self.lift(l, goal, a.rotation, local, scratch);
                    // (the lift keeps the foot's orientation)
                    ankle = (!unreachable).then_some(ModelTransform { rotation: a.rotation, position: goal });
                }
            }
            let ankle = ankle.unwrap_or_else(|| {
                self.compose_leg(l, local, scratch);
                scratch[leg.ankle]
            });
            self.keep_toe_up(l, ground.map_or(0.0, |g| g[l].height), ankle, local, scratch);
            if let (Swing::Fresh(..), Some(h)) = (swings[l], held.as_deref_mut()) {
                // what the lock did to the leg, to hand back over the swing
                let turns = [0, 1, 2].map(|j| (local[bones[j]] * before[j].inverse()).normalize());
                h.hand_back(l, turns, by - drop);
            }
            // the legs are independent chains: the next leg's joints are as
            // they were, so no new composition is needed
            states[l] = LegState { active: true, unreachable };
        }
        if let (Some(l), Some(c)) = (locks, copy) {
            *l = c;
        }
        Ok(())
    }

    /// Turns leg `l`'s foot, whose ankle ended at `a` (model space), about
    /// the ankle so its toe is no lower than the walk's lowest toe plus
    /// `ground`; a leg without a toe, or a toe above it, is left alone (and
    /// `m` is composed for the leg only when it is not).
    fn keep_toe_up(&self, l: usize, ground: f32, a: ModelTransform, local: &mut [Quat], m: &mut [ModelTransform]) {
        let leg = &self.legs[l];
        let Some(toe) = leg.toe else { return };
        let floor = self.toe_floors[l] + ground;
        let v = a.rotation * self.skeleton.offsets()[toe];
        if a.position.y + v.y >= floor {
            return;
        }
        // the toe as far round as it must go, its heading kept (straight
        // down from an ankle too low for it to reach: as high as it can)
        let len = v.length();
        let flat = Vec3::new(v.x, 0.0, v.z);
        let up = (floor - a.position.y).clamp(-len, len);
        let across = (len * len - up * up).max(0.0).sqrt();
        let to = flat.try_normalize().map_or(Vec3::new(0.0, up, 0.0), |h| h * across + Vec3::Y * up);
        let Some(turn) = (len > 0.0).then(|| Quat::from_rotation_arc(v / len, to / len)) else { return };
        self.compose_leg(l, local, m);
        let calf = m[leg.knee].rotation;
        local[leg.ankle] = (calf.inverse() * (turn * a.rotation)).normalize();
    }

    /// How far from its target leg `l`'s hip may be (model transforms in
    /// `m`, the pose's): [`HIP_REACH`] of the leg's length, or as far as the
    /// pose's own leg reaches if further (up to its length), so a leg the
    /// pose holds straighter than that is not bent by the pass: at a weight
    /// coming back from 0 the walk's own straight leg was, in one frame.
    #[inline(always)]
    fn hip_reach(&self, l: usize, m: &[ModelTransform]) -> f32 {
        let leg = &self.legs[l];
        let full = self.lengths[l][0] + self.lengths[l][1];
        (HIP_REACH * full).max((m[leg.ankle].position - m[leg.hip].position).length().min(full))
    }

    /// How far over the floor a planned lift raises leg `l`'s foot at most.
    #[inline(always)]
    fn lift_band(&self, l: usize) -> f32 {
        LIFT_BAND * (self.lengths[l][0] + self.lengths[l][1])
    }

    /// Leg `l`'s thigh, calf and foot model transforms in `m` from their
    /// rotations in `local`, below its hip (as `m` has it) and the hip's parent.
    fn compose_leg(&self, l: usize, local: &[Quat], m: &mut [ModelTransform]) {
        let leg = &self.legs[l];
        let offsets = self.skeleton.offsets();
        let parent = self.skeleton.parents()[leg.hip].map_or(Quat::IDENTITY, |p| m[p].rotation);
        let thigh = parent * local[leg.hip];
        let calf = thigh * local[leg.knee];
        let knee = m[leg.hip].position + thigh * offsets[leg.knee];
        m[leg.hip].rotation = thigh;
        m[leg.knee] = ModelTransform { rotation: calf, position: knee };
        m[leg.ankle] = ModelTransform { rotation: calf * local[leg.ankle], position: knee + calf * offsets[leg.ankle] };
    }
}

/// What the pass did to a leg as a contact ended, handed back over the swing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LiftTurns {
    /// The thigh's, calf's and foot's local turns on the pose's.
    pub(crate) turns: [Quat; 3],
    /// The pelvis' extra drop (beyond the pose's) the leg needed.
    pub(crate) extra: f32,
}

/// A leg's contact as the caller gives it ([`Feet::apply_targets_in`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FootTarget {
    /// The contact's weight: 0 swinging, 1 planted, between the IK blended in by it.
    pub weight: f32,
    /// Where the ankle goes, in model space.
    pub ankle: Vec3,
}

/// Where a pass takes its locks from.
enum Lock<'a> {
    /// The walk's contacts, moved by the footing at this frame's weights.
    Walk,
    /// The walk's contacts, each lock held from its contact's first frame.
    Held(&'a mut FootLocks),
    /// The caller's, one per leg.
    Given(&'a [FootTarget]),
    /// The caller's, one per leg, with the legs' chain already composed
    /// into the pass's model transforms from these very rotations and root
    /// (a gait's feet read the blended ankles first: not composed twice).
    Composed(&'a [FootTarget]),
}

impl Feet {
    /// Checks the caller's targets: one per leg, weights in [0, 1], finite.
    fn check_targets(&self, targets: &[FootTarget]) -> Result<()> {
        if targets.len() != self.legs.len() {
            return Err(Error::CountMismatch { what: "foot targets", expected: self.legs.len(), found: targets.len() });
        }
        for (l, t) in targets.iter().enumerate() {
            let w = finite(t.weight, || format!("foot target {l}'s weight"))?;
            if !(0.0..=1.0).contains(&w) {
                return Err(Error::InvalidWeight { what: format!("foot target {l}'s weight (0 to 1)"), value: w });
            }
            if !t.ankle.is_finite() {
                return Err(Error::NonFinite { what: format!("foot target {l}'s ankle") });
            }
        }
        Ok(())
    }
}

/// Where a foot at height `y` goes with the lift `planned` over a floor at
/// `floor`: raised by the plan, but not above `band` over the floor (a foot
/// higher than that is left where it is), and never below the floor. The
/// plan rises ahead of the need, so without the band it lifted feet far
/// above the floor and folded legs the pose had bent already until their
/// knees flipped sideways (a crouch on the run: 17 cm in a frame).
#[inline(always)]
fn lifted(y: f32, planned: f32, floor: f32, band: f32) -> f32 {
    // smoothly (C1, over a tenth of the band each side) where the foot
    // comes into the band and where the plan meets its top
    let k = LIFT_SMOOTH * band;
    let x = floor + band - y;
    let room = if x <= -k {
        0.0
    } else if x >= k {
        x
    } else {
        (x + k) * (x + k) / (4.0 * k)
    };
    let h = (0.5 + 0.5 * (room - planned) / k).clamp(0.0, 1.0);
    let lift = room + (planned - room) * h - k * h * (1.0 - h);
    (y + lift.max(0.0)).max(floor)
}

/// The most the pelvis goes down beyond the pose's drop so a planted leg
/// can reach its lock, as a share of the leg's reach: a lock further off is
/// reached along the floor (the foot slides towards the hip) instead of the
/// pelvis going down to the ground (it did, by 80 cm on a 01_03 contact
/// whose pose turns the body off the capture's path).
const EXTRA_DROP: f32 = 0.2;

/// The extra drop `down` a planted leg of reach `reach` asks for, as given
/// up to half of [`EXTRA_DROP`] and then easing (C1) towards it.
#[inline]
fn capped_drop(down: f32, reach: f32) -> f32 {
    let cap = EXTRA_DROP * reach;
    let knee = 0.5 * cap;
    if down <= knee { down } else { knee + (cap - knee) * (1.0 - (-(down - knee) / (cap - knee)).exp()) }
}

/// Where a planted leg cannot reach, the extra pelvis drop brings the hip to
/// this fraction of the leg's length from the target: inside full extension,
/// so the leg stays nearly as straight as the pose has it (a smaller knee
/// change as the IK comes in). The soft limit starts at [`SOFT`] or at the
/// warped leg's own reach, if further, so a leg the pose holds straight
/// reaches its target.
const HIP_REACH: f32 = 0.985;

/// A planned lift raises a foot to at most this share of the leg's length
/// over the floor ([`lifted`]).
const LIFT_BAND: f32 = 0.3;

/// The shares of a swing's time after lift-off and before landing over
/// which, where the pass hands locks back over the swing, a planned lift
/// comes in and goes, the leg's reach stops and starts lowering the hip,
/// and the foot leaves and comes to the walk's height (the one before
/// landing longer: a pose that folds a swinging leg comes down from high).
const SWING_EDGES: [f32; 2] = [0.25, 0.4];

/// The share of a swing's time over which what a lock did to a leg is
/// handed back (smoothstep). By the time, not by the walk's foot's progress:
/// by progress the leg turned back fastest mid-swing, where the foot is
/// fastest already (docs/FEET.md has the corpus's figures).
const TURNS_BACK: f32 = 0.8;

/// What is left to hand back at time share `u` of a swing: 1 at lift-off,
/// 0 from [`TURNS_BACK`] on, C1.
#[inline]
fn turns_left(u: f32) -> f32 {
    1.0 - smoothstep((u / TURNS_BACK).clamp(0.0, 1.0))
}

/// 0 at a swing's ends (time share `u` 0 and 1), 1 in its middle, C1 over
/// [`SWING_EDGES`].
#[inline]
fn swing_middle(u: f32) -> f32 {
    smoothstep((u / SWING_EDGES[0]).min((1.0 - u) / SWING_EDGES[1]).clamp(0.0, 1.0))
}

/// The share of the band over which [`lifted`] rounds its corners (the
/// whole band: the CMU 01_01 knee then turns no faster than without it).
const LIFT_SMOOTH: f32 = 1.0;

/// Whether every component of every rotation is finite. The fast path sums
/// them (four lanes, four sums in flight: about one add per rotation): a
/// NaN or an infinity makes the sum non-finite, and finite values only do
/// past f32's range, so a finite sum settles it and otherwise each
/// component is looked at (the check runs on every bone each frame).
fn all_finite<R: Copy + Into<Quat>>(q: &[R]) -> bool {
    let mut acc = [Vec4::ZERO; 4];
    let chunks = q.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for (a, r) in acc.iter_mut().zip(c) {
            *a += Vec4::from((*r).into());
        }
    }
    for (a, r) in acc.iter_mut().zip(rest) {
        *a += Vec4::from((*r).into());
    }
    (acc[0] + acc[1] + acc[2] + acc[3]).is_finite() || q.iter().all(|r| (*r).into().is_finite())
}

/// The weight `at` seconds into a contact's ramp in of `ramp` seconds: a
/// C1 ease whose rate rises over the ramp's first fifth, holds, and falls
/// over its last (its peak 1.25 / `ramp`, smoothstep's 1.5 / `ramp`: the
/// knee the lock bends turns a sixth slower at its fastest), up to 1 at the
/// ramp's end.
fn ramp_weight(at: f32, ramp: f32) -> f32 {
    if at < ramp { ease(at / ramp) } else { 1.0 }
}

/// The ramp in's ease over [0, 1] (see [`ramp_weight`]): the rate rises over
/// the first `EDGE`, holds at `1 / (1 - EDGE)`, and falls over the last.
fn ease(u: f32) -> f32 {
    const EDGE: f32 = 0.2;
    let u = u.clamp(0.0, 1.0);
    let v = 1.0 / (1.0 - EDGE);
    if u < EDGE {
        v * u * u / (2.0 * EDGE)
    } else if u <= 1.0 - EDGE {
        v * (u - 0.5 * EDGE)
    } else {
        1.0 - v * (1.0 - u) * (1.0 - u) / (2.0 * EDGE)
    }
}

/// A build's work (samples of the walk x bones x (1 + poses)) within
/// [`MAX_FEET_WORK`], checked before any is done.
fn check_work(samples: usize, bones: usize, poses: usize) -> Result<()> {
    if samples.saturating_mul(bones).saturating_mul(poses + 1) > MAX_FEET_WORK {
        return Err(Error::TooLarge {
            what: format!(
                "a feet pass over {samples} samples of the walk x {bones} bones x (1 + {poses} poses) (at most {MAX_FEET_WORK})"
            ),
        });
    }
    Ok(())
}
