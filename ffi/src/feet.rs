//! `pw_feet`: foot contacts of a walk and the feet pass after the warp
//! (pelvis drop, two-bone leg IK).

use super::*;
use crate::layer::{BatchPath, batch_path_available};
use posewarp::clip::Clip;
use posewarp::feet::ik::TwoBoneIk;
use posewarp::feet::{
    Contact, Feet, FeetBatch, FeetConfig, FeetContext, FootLocks, Ground, HANDING_BACK, HeldLock, Leg, LegState,
    LockSlot,
};
use posewarp::skeleton::Skeleton;

/// The contacts and legs of one walk on one skeleton. Opaque; free with
/// [`pw_feet_free`]. Immutable: any number of threads may apply it at once.
pub struct pw_feet {
    inner: Feet,
}
castable!(pw_feet => Feet);

/// A leg: the bones whose joints are the hip (thigh), knee (calf) and ankle
/// (foot); `toe` is -1 for none.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_leg {
    /// The thigh bone.
    pub hip: u32,
    /// The calf bone.
    pub knee: u32,
    /// The foot bone.
    pub ankle: u32,
    /// The toe bone, or -1.
    pub toe: i32,
}

/// Tolerances and ramps of the feet pass. Start from [`pw_feet_config_default`].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_feet_config {
    /// A foot is low within this height above its lowest point (default 0.03).
    pub height_tolerance: f32,
    /// A foot is still below this speed in the world (default 0.75 per second).
    pub speed_tolerance: f32,
    /// Low gaps shorter than this join the contacts around them (default 0.1 s).
    pub merge_gap: f32,
    /// Contacts shorter than this are ignored (default 0.05 s).
    pub min_contact: f32,
    /// The IK's C1 ramp inside each contact's ends (default 0.2 s, at most a
    /// third of it; with [`pw_feet_new_for_layer`] none: the foot is planted
    /// over the whole contact and its lock handed back over the swing after).
    pub ramp: f32,
    /// Rate at which the walk is sampled for contacts, in [1, 1000] Hz (default 120 Hz).
    pub rate: f32,
    /// 1: during a contact the foot takes the walk's own planted orientation
    /// (its sole on the ground as the walk's); 0 (default): the ankle keeps
    /// the warped orientation. Other values are `PW_INVALID_ARGUMENT`.
    pub align_sole: u32,
}

/// One interval in which a foot is planted, in walk time (`end < start`
/// when it wraps round the cycle), and where the ankle is locked.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_contact {
    /// When the foot lands (seconds into the cycle).
    pub start: f32,
    /// When it lifts.
    pub end: f32,
    /// The walk's ankle as the foot lands, in the walk's world frame (in
    /// place: model space at `start`); a planted ankle then goes where the
    /// walk's goes (a planted foot rolls), moved by the footing.
    pub lock: pw_vec3,
    /// The IK blends in over this long from `start` (seconds): the
    /// configured ramp, at most a third of the contact; with
    /// [`pw_feet_new_for_layer`] 0 (the lock is handed back over the swing).
    pub ramp_in: f32,
    /// The IK blends out over this long before `end`.
    pub ramp_out: f32,
}

/// The ground under one foot for one frame, as the engine knows it, in the
/// character's (model) frame: for [`pw_feet_apply_ground`].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_ground {
    /// How far the ground under the foot lies above the floor the character
    /// stands on (the walk's own floor, where the engine put the character's
    /// origin): 0 is flat ground as the walk has it.
    pub height: f32,
    /// The ground's normal there, pointing up (any length but zero, y > 0):
    /// read only with `align_sole`, which turns planted soles onto it.
    pub normal: pw_vec3,
}

/// What the feet pass did to one leg.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct pw_leg_state {
    /// The IK ran on this leg.
    pub active: bool,
    /// Its target was out of reach: the ankle stopped short.
    pub unreachable: bool,
}

impl From<FeetConfig> for pw_feet_config {
    fn from(c: FeetConfig) -> Self {
        pw_feet_config {
            height_tolerance: c.height_tolerance,
            speed_tolerance: c.speed_tolerance,
            merge_gap: c.merge_gap,
            min_contact: c.min_contact,
            ramp: c.ramp,
            rate: c.rate,
            align_sole: u32::from(c.align_sole),
        }
    }
}

impl From<pw_feet_config> for FeetConfig {
    fn from(c: pw_feet_config) -> Self {
        FeetConfig {
            height_tolerance: c.height_tolerance,
            speed_tolerance: c.speed_tolerance,
            merge_gap: c.merge_gap,
            min_contact: c.min_contact,
            ramp: c.ramp,
            rate: c.rate,
            align_sole: c.align_sole != 0,
        }
    }
}

/// The default tolerances.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_config_default() -> pw_feet_config {
    FeetConfig::default().into()
}

/// Finds the contacts of `walk` on `skeleton` for `legs` (`leg_count` of
/// them), or for the legs found by bone name when `legs` is NULL, with or
/// without a `prefix:`: the built-in stick-man and Unreal (`thigh_l`,
/// `calf_l`, `foot_l`), CMU BVH and Mixamo (`LeftUpLeg`, `LeftLeg`,
/// `LeftFoot`), CMU ASF (`lfemur`, `ltibia`, `lfoot`), Unity humanoid
/// (`LeftUpperLeg`, `LeftLowerLeg`, `LeftFoot`), Blender rigify and metarig
/// (`DEF-thigh.L` / `thigh.L`, `shin.L`, `foot.L`), Vicon and MotionBuilder
/// (`LeftHip`, `LeftKnee`, `LeftAnkle`).
/// `config` NULL means [`pw_feet_config_default`].
///
/// Errors: `PW_NULL_POINTER`, `PW_UNKNOWN_NAME` (no legs given or found),
/// `PW_TOO_LARGE` (more than [`PW_MAX_LEGS`] legs, or the walk's samples at
/// the feet rate x bones above [`PW_MAX_FEET_WORK`]),
/// `PW_INDEX_OUT_OF_RANGE` (a leg bone past the skeleton), `PW_INVALID_HIERARCHY`
/// (not a parent-to-child chain, or a bone of zero length), `PW_BONE_COUNT_MISMATCH`,
/// `PW_NON_FINITE`, `PW_INVALID_WEIGHT` (a tolerance at or below 0, or no contact found),
/// `PW_INVALID_SAMPLE_RATE`, `PW_INVALID_ARGUMENT` (`align_sole` not 0 or 1).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_new(
    skeleton: *const super::skeleton::pw_skeleton,
    walk: *const super::clip::pw_clip,
    legs: *const pw_leg,
    leg_count: usize,
    config: *const pw_feet_config,
    out: *mut *mut pw_feet,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let s = borrow(skeleton, "skeleton")?;
        let w: &Clip = borrow(walk, "walk")?;
        let legs = legs_from(s, legs, leg_count)?;
        let cfg = config_from(config)?;
        write_out(out, pw_feet::into_raw(Feet::new(s, w, &legs, cfg)?));
        Ok(())
    })
}

/// As [`pw_feet_new`], on `layer`'s walk, with the footing of its poses:
/// each contact's lock moves, by each pose's weight, to where that pose puts
/// the foot as it lands, so the pass keeps the warped walk's own footsteps and
/// removes only their skate; the foot is planted over the whole of each
/// contact and its lock handed back over the swing after it (the build runs
/// the pass once a contact and pose for the stateless pass's hand-back).
/// Apply it with [`pw_feet_apply_weights`] (or [`pw_feet_apply_held`]) and
/// the layer's weights.
///
/// Errors: `PW_NULL_POINTER`, `PW_UNKNOWN_NAME` (no legs given or found),
/// `PW_TOO_LARGE` (as [`pw_feet_new`], with the work x (1 + the layer's
/// poses) against [`PW_MAX_FEET_WORK`]), `PW_INDEX_OUT_OF_RANGE`, `PW_INVALID_HIERARCHY`, `PW_BONE_COUNT_MISMATCH`,
/// `PW_NON_FINITE`, `PW_INVALID_WEIGHT`, `PW_INVALID_SAMPLE_RATE`, `PW_INVALID_ARGUMENT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_new_for_layer(
    skeleton: *const super::skeleton::pw_skeleton,
    layer: *const super::layer::pw_layer,
    legs: *const pw_leg,
    leg_count: usize,
    config: *const pw_feet_config,
    out: *mut *mut pw_feet,
) -> pw_status {
    entry!(|| for_layer(skeleton, layer, legs, leg_count, config, None, out))
}

/// As [`pw_feet_new_for_layer`] for a layer you evaluate with
/// `bone_weights` (`bone_weight_count` = poses x bones, as
/// `pw_layer_evaluate` takes them): the footing, the pelvis drop and the
/// ramps are those of the masked poses, so a mask that leaves the legs to the
/// walk leaves the pelvis and the feet where the walk has them. NULL
/// `bone_weights` with a count of 0 is [`pw_feet_new_for_layer`].
///
/// Errors: `PW_NULL_POINTER` (also NULL `bone_weights` with a count),
/// `PW_UNKNOWN_NAME`, `PW_TOO_LARGE`, `PW_INDEX_OUT_OF_RANGE`,
/// `PW_INVALID_HIERARCHY`, `PW_BONE_COUNT_MISMATCH`, `PW_COUNT_MISMATCH`
/// (`bone_weight_count` not poses x bones), `PW_NON_FINITE` (also a bone
/// weight), `PW_INVALID_WEIGHT`, `PW_INVALID_SAMPLE_RATE`, `PW_INVALID_ARGUMENT`.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_feet_new_for_layer_masked(
    skeleton: *const super::skeleton::pw_skeleton,
    layer: *const super::layer::pw_layer,
    legs: *const pw_leg,
    leg_count: usize,
    config: *const pw_feet_config,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut *mut pw_feet,
) -> pw_status {
    entry!(|| {
        let mask = if bone_weights.is_null() && bone_weight_count == 0 {
            None
        } else {
            Some(slice(bone_weights, bone_weight_count, "bone_weights")?)
        };
        if let Some(k) = mask.and_then(|m| m.iter().position(|w| !w.is_finite())) {
            return Err(FfiError::Core(posewarp::Error::NonFinite { what: format!("bone weight {k}") }));
        }
        for_layer(skeleton, layer, legs, leg_count, config, mask, out)
    })
}

/// The body of [`pw_feet_new_for_layer`] and [`pw_feet_new_for_layer_masked`].
fn for_layer(
    skeleton: *const super::skeleton::pw_skeleton,
    layer: *const super::layer::pw_layer,
    legs: *const pw_leg,
    leg_count: usize,
    config: *const pw_feet_config,
    mask: Option<&[f32]>,
    out: *mut *mut pw_feet,
) -> FfiResult<()> {
    let out = out_ptr(out, "out")?;
    let s = borrow(skeleton, "skeleton")?;
    let l = borrow(layer, "layer")?;
    let legs = legs_from(s, legs, leg_count)?;
    let cfg = config_from(config)?;
    let feet = Feet::new(s, l.walk().clip(), &legs, cfg)?.with_footing_masked(l, mask)?;
    write_out(out, pw_feet::into_raw(feet));
    Ok(())
}

/// The legs at `legs`, or those found by name when it is NULL.
fn legs_from(s: &Skeleton, legs: *const pw_leg, leg_count: usize) -> FfiResult<Vec<Leg>> {
    if legs.is_null() {
        return Ok(Leg::find(s));
    }
    Ok(slice(legs, leg_count, "legs")?
        .iter()
        .map(|l| Leg {
            hip: l.hip as usize,
            knee: l.knee as usize,
            ankle: l.ankle as usize,
            toe: usize::try_from(l.toe).ok(),
        })
        .collect())
}

/// The configuration at `p`, or the defaults for NULL.
fn config_from(p: *const pw_feet_config) -> FfiResult<FeetConfig> {
    if p.is_null() {
        return Ok(FeetConfig::default());
    }
    let c = read(p, "config")?;
    if c.align_sole > 1 {
        return Err(FfiError::Invalid(format!("config.align_sole {} is not 0 or 1", c.align_sole)));
    }
    Ok(c.into())
}

/// Frees a feet handle; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_free(feet: *mut pw_feet) {
    free_handle(feet);
}

/// The legs (`out[0 .. leg count]`, `count` its length) and their number in `needed`.
/// `out` may be NULL with `count` 0 to ask the number.
///
/// Errors: `PW_NULL_POINTER`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_legs(feet: *const pw_feet, out: *mut pw_leg, count: usize, needed: *mut usize) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let needed = out_ptr(needed, "needed")?;
        let legs: Vec<pw_leg> = f
            .legs()
            .iter()
            .map(|l| pw_leg {
                hip: l.hip as u32,
                knee: l.knee as u32,
                ankle: l.ankle as u32,
                toe: l.toe.map_or(-1, |t| t as i32),
            })
            .collect();
        list_out(legs.iter().copied(), out, count, needed)
    })
}

/// The contacts of leg `leg` into `out` (`count` its length; NULL with 0 to
/// ask the number, given in `needed`), in order of their start: usable as
/// sync markers.
///
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_contacts(
    feet: *const pw_feet,
    leg: usize,
    out: *mut pw_contact,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let needed = out_ptr(needed, "needed")?;
        if leg >= f.legs().len() {
            return Err(Error::IndexOutOfRange { what: "leg", index: leg, len: f.legs().len() }.into());
        }
        let cs: Vec<pw_contact> = f
            .contacts(leg)
            .iter()
            .map(|c: &Contact| pw_contact {
                start: c.start,
                end: c.end,
                lock: c.lock.into(),
                ramp_in: c.ramp_in,
                ramp_out: c.ramp_out,
            })
            .collect();
        list_out(cs.iter().copied(), out, count, needed)
    })
}

/// The walk's root motion per second: zero for a walk whose root travels,
/// otherwise estimated from the planted feet (an in-place walk's speed).
///
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_root_velocity(feet: *const pw_feet, out: *mut pw_vec3) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        write_out(out_ptr(out, "out")?, f.root_velocity().into());
        Ok(())
    })
}

/// A foot landing or lifting as a phase of the walk's cycle (a sync marker).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_sync_marker {
    /// The phase, in [0, 1).
    pub phase: f32,
    /// The leg (an index into [`pw_feet_legs`]' list).
    pub leg: u32,
    /// 1 where the foot lands, 0 where it lifts.
    pub down: u32,
}

/// The walk's root motion between two times, in the walk's frame.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_root_motion {
    /// How far the root travels (skeleton units).
    pub translation: pw_vec3,
    /// How far it turns about up (radians, counterclockwise from above).
    pub heading: f32,
}

/// Every foot landing and lifting of the walk as a phase of its cycle,
/// sorted by phase: sync markers for an engine's sync groups. By the list
/// pattern (`out` NULL and `count` 0 ask the length into `needed`).
///
/// Errors: `PW_NULL_POINTER`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_sync_markers(
    feet: *const pw_feet,
    out: *mut pw_sync_marker,
    count: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let m = f.sync_markers();
        let items = m.iter().map(|m| pw_sync_marker { phase: m.phase, leg: m.leg as u32, down: u32::from(m.down) });
        list_out(items, out, count, needed)
    })
}

/// The walk's root motion from walk time `from` to `to` (any finite times,
/// either order): a clip whose root travels repeats its cycle's travel and
/// turn cycle after cycle (in the walk's frame: the turn is not applied to
/// the later cycles' travel); an in-place walk moves at its root speed
/// ([`pw_feet_root_velocity`]) and does not turn.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_root_motion(feet: *const pw_feet, from: f32, to: f32, out: *mut pw_root_motion) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let out = out_ptr(out, "out")?;
        let m = f.root_motion(from, to)?;
        write_out(out, pw_root_motion { translation: m.translation.into(), heading: m.heading });
        Ok(())
    })
}

/// How far the last pass run in `context` lowered the root (the pelvis
/// drop; negative where it raised it, on the engine's ground).
///
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_context_pelvis_drop(context: *const pw_feet_context, out: *mut f32) -> pw_status {
    entry!(|| {
        let c = borrow(context, "context")?;
        write_out(out_ptr(out, "out")?, c.pelvis_drop());
        Ok(())
    })
}

/// The buffers one feet pass works in, sized for one `pw_feet` (the core's
/// `FeetContext`). Opaque; make one per thread that runs passes with
/// [`pw_feet_context_new`], free it with [`pw_feet_context_free`]. Not to be
/// used by two threads at once.
pub struct pw_feet_context {
    inner: FeetContext,
}
castable!(pw_feet_context => FeetContext);

/// Makes a context for passes of `feet` (or of any feet with the same bone
/// and leg counts). Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_context_new(feet: *const pw_feet, out: *mut *mut pw_feet_context) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let out = out_ptr(out, "out")?;
        write_out(out, pw_feet_context::into_raw(f.context()?));
        Ok(())
    })
}

/// Frees a feet context; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_context_free(context: *mut pw_feet_context) {
    free_handle(context);
}

/// The feet pass at walk time `time`: `rotations` (`count` = bone count)
/// are every bone's local rotation (the warp's, a layer's, your engine's),
/// `root` the root bone's translation; both are corrected in place. `weight`
/// is the warp's: at 0 (or below) the pass does nothing, above 0 it plants
/// the feet fully and keeps every ankle and toe at or above its lowest in
/// the walk (a swinging leg lifted where the pelvis drop would put it
/// under). `context`
/// (from [`pw_feet_context_new`], the calling thread's) holds the pass's
/// buffers. `states`, when not NULL, receives one `pw_leg_state` per leg
/// (`state_count` at least the leg count). Per frame: nothing allocated,
/// nothing locked; nothing written on failure.
///
/// The rotations the pass reads (the legs and the bones that carry them) may
/// be of any non-zero length: they are normalised. `root` is in the walk's
/// frame (the walk's own root translation at `time`, as the layer leaves it).
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_BONE_COUNT_MISMATCH`
/// (`count`), `PW_BUFFER_TOO_SMALL` (`state_count`), `PW_COUNT_MISMATCH` (a
/// context made for feet of other bone or leg counts), `PW_ZERO_QUATERNION`
/// (a rotation the pass reads of zero length), `PW_INVALID_WEIGHT` (`root`
/// more than ten legs' length from the walk's root: another frame).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_apply(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    time: f32,
    weight: f32,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| apply(feet, context, time, &[weight], On::Floor, None, rotations, count, root, states, state_count))
}

/// As [`pw_feet_apply`] after a layer of several poses: `weights` are the
/// layer's (`weight_count` of them: for feet made by [`pw_feet_new_for_layer`]
/// exactly one per pose of that layer). The pass runs where the largest is
/// above 0 and then plants each foot fully (a planted foot stays planted at
/// weight 0.25 as at 1); with [`pw_feet_new_for_layer`] each pose's footing
/// moves the locks, and its pelvis drop lowers the root, by its weight
/// (clamped to [0, 1]).
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_BONE_COUNT_MISMATCH`
/// (`count`), `PW_BUFFER_TOO_SMALL` (`state_count`), `PW_COUNT_MISMATCH` (a
/// context made for feet of other bone or leg counts, or not one weight per
/// pose of the layer the feet were made for), `PW_ZERO_QUATERNION`,
/// `PW_INVALID_WEIGHT` (as [`pw_feet_apply`]).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_apply_weights(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| {
        let w = slice(weights, weight_count, "weights")?;
        apply(feet, context, time, w, On::Floor, None, rotations, count, root, states, state_count)
    })
}

/// Where each leg's current contact locked its foot, kept by the caller from
/// one frame of a character to the next for [`pw_feet_apply_held`]: one per
/// character, zeroed (`pw_foot_locks locks = {0};`) for a new character or
/// one whose time jumps (the pass itself lets go of a lock whose contact
/// the time no longer lies in). Read and written by the pass only. A lock
/// whose offset or extra drop lies further than ten of the walk's longest
/// legs, or a lock handed back with a turn not of unit length, is refused
/// (`PW_INVALID_WEIGHT`; not finite: `PW_NON_FINITE`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_foot_locks {
    /// Bit `l` set: leg `l` holds a lock. 0: none.
    pub held: u32,
    /// Each leg's contact, where held; its top bit set once the contact has
    /// ended and the lock is handed back over the swing after it.
    pub contact: [u32; PW_MAX_LEGS],
    /// The loop of the walk's cycle the contact began in, where held.
    pub lap: [i64; PW_MAX_LEGS],
    /// The footing's offset the lock was set with (model space), where held.
    pub offset: [pw_vec3; PW_MAX_LEGS],
    /// Once a contact has ended (its `contact` with the top bit set), the
    /// turns the lock gave the leg's thigh, calf and foot as it lifted, on
    /// the pose's, handed back over the swing.
    pub turns: [[pw_quat; 3]; PW_MAX_LEGS],
    /// And the pelvis' extra drop then (skeleton units).
    pub extra: [f32; PW_MAX_LEGS],
}

/// As [`pw_feet_apply_weights`] for a character whose `locks` you keep from
/// frame to frame: each contact's lock is set at its first frame, where the
/// foot is, and held until the contact ends, so a planted foot stays where
/// it landed while the layer's weights change (a style faded in or out);
/// without it a lock moves with each pose's footing at this frame's
/// weights. With a layer's footing ([`pw_feet_new_for_layer`]) the lock is
/// then handed back over the swing after its contact: what it did to the
/// leg as the foot lifted (kept in `locks`; the stateless pass hands back
/// the footing's prediction of it). At weight 0 the pass finishes the locks
/// it holds before it is off. Nothing, `locks` included, written on failure.
///
/// Errors: `PW_NULL_POINTER` (also `locks`), `PW_NON_FINITE` (also an offset
/// of a held lock, or the turns or extra drop of one handed back), `PW_BONE_COUNT_MISMATCH` (`count`), `PW_BUFFER_TOO_SMALL`
/// (`state_count`), `PW_COUNT_MISMATCH`, `PW_ZERO_QUATERNION`,
/// `PW_INVALID_WEIGHT` (as [`pw_feet_apply_weights`]).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_apply_held(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    locks: *mut pw_foot_locks,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| {
        with_locks(locks, |held| {
            let w = slice(weights, weight_count, "weights")?;
            apply(feet, context, time, w, On::Floor, Some(held), rotations, count, root, states, state_count)
        })
    })
}

/// `run` on the caller's `locks`, read and checked first ([`locks_from`]),
/// written back only once it has succeeded: the held calls' one pattern.
fn with_locks(locks: *mut pw_foot_locks, run: impl FnOnce(&mut FootLocks) -> FfiResult<()>) -> FfiResult<()> {
    let out = out_ptr(locks, "locks")?;
    let mut held = locks_from(read(out, "locks")?)?;
    run(&mut held)?;
    write_out(out, locks_to(&held));
    Ok(())
}

/// The caller's grounds, one per leg, on the stack (at most
/// [`posewarp::feet::MAX_LEGS`]: more cannot be one per leg); the count.
fn grounds_from(g: &[pw_ground]) -> FfiResult<([Ground; posewarp::feet::MAX_LEGS], usize)> {
    let mut grounds = [Ground::FLAT; posewarp::feet::MAX_LEGS];
    if g.len() > grounds.len() {
        let (expected, found) = (grounds.len(), g.len());
        return Err(Error::CountMismatch { what: "grounds (one per leg)", expected, found }.into());
    }
    for (o, g) in grounds.iter_mut().zip(g) {
        *o = (*g).into();
    }
    Ok((grounds, g.len()))
}

impl From<pw_ground> for Ground {
    fn from(g: pw_ground) -> Self {
        Ground { height: g.height, normal: g.normal.into() }
    }
}

impl From<LegState> for pw_leg_state {
    fn from(s: LegState) -> Self {
        pw_leg_state { active: s.active, unreachable: s.unreachable }
    }
}

impl LockSlot for pw_foot_locks {
    fn load(&self) -> posewarp::Result<FootLocks> {
        locks_from(*self).map_err(|e| match e {
            FfiError::Core(e) => e,
            other => Error::NonFinite { what: format!("locks: {other:?}") },
        })
    }

    fn store(&mut self, locks: &FootLocks) {
        *self = locks_to(locks);
    }
}

/// The feet pass for a crowd of `count` characters of these feet, in one
/// call: character `c` at walk time `times[c]` with the weights
/// `weights[c * k ..][.. k]` (`weight_count` = `count` x `k`, `k` at least
/// 1; one per pose of the layer with [`pw_feet_new_for_layer`]), its
/// rotations `rotations[c * stride ..][.. bones]` (`rotation_count` at least
/// `(count - 1) * stride + bones`; what lies between is not read nor
/// written) and root `roots[c]` corrected in place, as
/// [`pw_feet_apply_weights`] corrects one character's; with `locks` (one per
/// character, or NULL for the stateless pass) as [`pw_feet_apply_held`].
/// `states` (`count` x the leg count, or NULL) gets what the pass did to
/// each leg, `drops` (`count`, or NULL) how far it lowered each root.
/// `ground` (`ground_count` = `count` x the leg count; NULL and 0 for the
/// walk's floor) is the engine's ground under each foot, character `c`'s at
/// `ground[c * legs ..]`, as [`pw_feet_apply_ground`] takes one character's.
///
/// Each character's output is its own call's, bit for bit (the legs' chains
/// of eight characters at a time are composed in SIMD lanes, in AVX2 where
/// the CPU has it, chosen at run time). Every character is checked before
/// any is written: on failure nothing is written (the error names the
/// character where it can). The per-frame call for crowds: one context per
/// thread, nothing allocated.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_COUNT_MISMATCH`
/// (weights, grounds, a context of other feet), `PW_BUFFER_TOO_SMALL`
/// (`stride`, `rotation_count`, `state_count`), `PW_ZERO_QUATERNION`,
/// `PW_INVALID_WEIGHT` (a root far from the walk's, a ground too far or
/// facing down), as the single calls.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_feet_apply_batch(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    count: usize,
    times: *const f32,
    weights: *const f32,
    weight_count: usize,
    locks: *mut pw_foot_locks,
    rotations: *mut pw_quat,
    rotation_count: usize,
    stride: usize,
    roots: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
    drops: *mut f32,
    ground: *const pw_ground,
    ground_count: usize,
) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let ctx = borrow_mut(context, "context")?;
        let t = slice(times, count, "times")?;
        let w = slice(weights, weight_count, "weights")?;
        if count > 0 && rotations.is_null() {
            return Err(FfiError::Null("rotations"));
        }
        let r = slice_mut(rotations, rotation_count, "rotations")?;
        let p = slice_mut(roots, count, "roots")?;
        let legs = f.legs().len();
        let states = if states.is_null() {
            None
        } else if state_count < count.saturating_mul(legs) {
            return Err(Error::BufferTooSmall { needed: count.saturating_mul(legs), provided: state_count }.into());
        } else {
            Some(slice_mut(states, count * legs, "states")?)
        };
        let drops = if drops.is_null() { None } else { Some(slice_mut(drops, count, "drops")?) };
        let locks = if locks.is_null() { None } else { Some(slice_mut(locks, count, "locks")?) };
        let ground = match (ground.is_null(), ground_count) {
            (true, 0) => None,
            (true, _) => return Err(FfiError::Null("ground (with a non-zero count)")),
            (false, _) => Some(slice(ground, ground_count, "ground")?),
        };
        feet_batch_on(
            BatchPath::Best,
            f,
            ctx,
            FeetBatch { times: t, weights: w, locks, rotations: r, stride, roots: p, states, drops, ground },
        )?;
        Ok(())
    })
}

/// The feet batch in `path`'s instructions (AVX2 where the CPU has it:
/// `BatchPath::Best`), for the C ABI and the benchmarks. Bit for bit on
/// every path.
#[doc(hidden)]
pub fn feet_batch_on<R, P, L, S, G>(
    path: BatchPath,
    f: &Feet,
    ctx: &mut FeetContext,
    batch: FeetBatch<'_, R, P, L, S, G>,
) -> posewarp::Result<()>
where
    R: Copy + Into<Quat> + From<Quat>,
    P: Copy + Into<Vec3> + From<Vec3>,
    L: LockSlot,
    S: From<LegState>,
    G: Copy + Into<Ground>,
{
    if !batch_path_available(path) {
        return Err(Error::UnknownName { name: format!("the {path:?} instructions (this CPU lacks them)") });
    }
    #[cfg(target_arch = "x86_64")]
    if matches!(path, BatchPath::Best | BatchPath::Avx2 | BatchPath::Avx512) && batch_path_available(BatchPath::Avx2) {
        // SAFETY: the CPU reports AVX2 and FMA (checked just above), the
        // instructions this function is compiled for; it is otherwise an
        // ordinary safe function. (Eight lanes fill AVX2's vectors: AVX-512
        // runs it too.)
        return unsafe { f.apply_batch_avx2(ctx, batch) };
    }
    f.apply_batch_on(posewarp::layer::SimdPath::Lanes, ctx, batch)
}

/// The library's locks from the caller's struct (a held lock's offset
/// finite; handing back, its turns finite and not zero, and its extra drop).
pub(crate) fn locks_from(c: pw_foot_locks) -> FfiResult<FootLocks> {
    let mut held = FootLocks::default();
    for l in 0..PW_MAX_LEGS {
        if c.held & (1 << l) != 0 {
            let o: Vec3 = c.offset[l].into();
            if !o.is_finite() {
                return Err(Error::NonFinite { what: format!("locks offset {l}") }.into());
            }
            let mut turns = [Quat::IDENTITY; 3];
            let mut extra = 0.0;
            if c.contact[l] & HANDING_BACK != 0 {
                for (t, q) in turns.iter_mut().zip(c.turns[l]) {
                    let q: Quat = q.into();
                    // (as the pass wrote them, unit: kept bit for bit)
                    let unit = q.is_finite() && (q.length_squared() - 1.0).abs() <= 1e-5;
                    *t = if unit { Some(q) } else { posewarp::math::normalized(q).filter(|q| q.is_finite()) }
                        .ok_or_else(|| Error::NonFinite { what: format!("locks turns {l}") })?;
                }
                extra = c.extra[l];
                if !extra.is_finite() {
                    return Err(Error::NonFinite { what: format!("locks extra {l}") }.into());
                }
            }
            held.set(l, Some(HeldLock { contact: c.contact[l], lap: c.lap[l], offset: o, turns, extra }));
        }
    }
    Ok(held)
}

/// The caller's struct from the library's locks.
pub(crate) fn locks_to(held: &FootLocks) -> pw_foot_locks {
    let zero = pw_vec3 { x: 0.0, y: 0.0, z: 0.0 };
    let one = pw_quat::from(Quat::IDENTITY);
    let mut out = pw_foot_locks {
        held: 0,
        contact: [0; PW_MAX_LEGS],
        lap: [0; PW_MAX_LEGS],
        offset: [zero; PW_MAX_LEGS],
        turns: [[one; 3]; PW_MAX_LEGS],
        extra: [0.0; PW_MAX_LEGS],
    };
    for l in 0..PW_MAX_LEGS {
        if let Some(k) = held.get(l) {
            out.held |= 1 << l;
            (out.contact[l], out.lap[l], out.offset[l]) = (k.contact, k.lap, k.offset.into());
            out.turns[l] = k.turns.map(pw_quat::from);
            out.extra[l] = k.extra;
        }
    }
    out
}

/// What the apply calls stand the feet on.
pub(crate) enum On<'a> {
    Floor,
    Given(&'a [Ground]),
    Lookup(&'a mut dyn FnMut(&[Vec3], &mut [Ground])),
}

/// The body of the apply calls.
#[allow(clippy::too_many_arguments)]
pub(crate) fn apply(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    time: f32,
    weights: &[f32],
    on: On<'_>,
    locks: Option<&mut FootLocks>,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> FfiResult<()> {
    let f = borrow(feet, "feet")?;
    let ctx = borrow_mut(context, "context")?;
    let rot = slice_mut(rotations, count, "rotations")?;
    let root_out = out_ptr(root, "root")?;
    let mut r: Vec3 = read(root_out, "root")?.into();
    let legs = f.legs().len();
    if !states.is_null() && state_count < legs {
        return Err(Error::BufferTooSmall { needed: legs, provided: state_count }.into());
    }
    match on {
        On::Floor => f.apply_options_in(ctx, time, weights, None, locks, rot, &mut r)?,
        On::Given(g) => f.apply_options_in(ctx, time, weights, Some(g), locks, rot, &mut r)?,
        On::Lookup(l) => match locks {
            Some(h) => f.apply_held_on_ground_with_in(ctx, h, time, weights, l, rot, &mut r)?,
            None => f.apply_on_ground_with_in(ctx, time, weights, l, rot, &mut r)?,
        },
    }
    write_out(root_out, r.into());
    if !states.is_null() {
        for (o, v) in slice_mut(states, legs, "states")?.iter_mut().zip(ctx.states()) {
            *o = pw_leg_state { active: v.active, unreachable: v.unreachable };
        }
    }
    Ok(())
}

/// Where to look the ground up this frame, before [`pw_feet_apply_ground`]:
/// for each leg (`out_count` at least the leg count) the point in model
/// space, on the walk's floor, under which its ankle will be (the
/// contact's lock blended with the input's ankle by the contact's weight).
/// The arguments are those the pass will be given; nothing is corrected.
/// Nothing written on failure.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_BONE_COUNT_MISMATCH`
/// (`count`), `PW_BUFFER_TOO_SMALL` (`out_count`), `PW_COUNT_MISMATCH` (a
/// context of other feet, or not one weight per pose of the layer the feet
/// were made for), `PW_ZERO_QUATERNION`, `PW_INVALID_WEIGHT` (`root` far
/// from the walk's, as [`pw_feet_apply`]).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_probe(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    rotations: *const pw_quat,
    count: usize,
    root: *const pw_vec3,
    out: *mut pw_vec3,
    out_count: usize,
) -> pw_status {
    entry!(|| {
        let f = borrow(feet, "feet")?;
        let ctx = borrow_mut(context, "context")?;
        let w = slice(weights, weight_count, "weights")?;
        let rot = slice(rotations, count, "rotations")?;
        let r: Vec3 = read(root, "root")?.into();
        let legs = f.legs().len();
        let o = slice_mut(out, out_count, "out")?;
        if o.len() < legs {
            return Err(Error::BufferTooSmall { needed: legs, provided: o.len() }.into());
        }
        let mut at = [Vec3::ZERO; posewarp::feet::MAX_LEGS];
        f.probe_in(ctx, time, w, rot, r, &mut at[..legs])?;
        for (o, a) in o.iter_mut().zip(&at[..legs]) {
            *o = (*a).into();
        }
        Ok(())
    })
}

/// As [`pw_feet_apply_weights`] on the engine's ground: `ground` (one per
/// leg, `ground_count` of them, looked up where [`pw_feet_probe`] said).
/// Planted feet land on it, the pelvis drops by the planted feet's ground
/// (further for a foot that cannot reach), and no ankle, planted, handed
/// back or swinging, goes below its lowest in the walk above the ground
/// under it (the IK lifts a leg that would). On this ground the pass runs
/// at every weight, 0 included. With `align_sole` planted soles turn onto
/// the ground's normal.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE` (also a ground's height or
/// normal), `PW_BONE_COUNT_MISMATCH` (`count`), `PW_BUFFER_TOO_SMALL`
/// (`state_count`), `PW_COUNT_MISMATCH` (as [`pw_feet_apply_weights`], or not
/// one ground per leg), `PW_ZERO_QUATERNION`, `PW_INVALID_WEIGHT` (`root` far
/// from the walk's, a normal that does not point up, or a height more than
/// ten legs' length from the floor).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_apply_ground(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    ground: *const pw_ground,
    ground_count: usize,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| {
        let w = slice(weights, weight_count, "weights")?;
        let (grounds, n) = grounds_from(slice(ground, ground_count, "ground")?)?;
        apply(feet, context, time, w, On::Given(&grounds[..n]), None, rotations, count, root, states, state_count)
    })
}

/// As [`pw_feet_apply_ground`] for a character whose `locks` you keep from
/// frame to frame, as [`pw_feet_apply_held`] keeps them: a planted foot
/// stays where it landed on the engine's ground while the weights change.
/// Nothing, `locks` included, written on failure.
///
/// Errors: `PW_NULL_POINTER` (also `locks`), `PW_NON_FINITE` (also a
/// ground's height or normal, a held lock's offset, turns or extra drop),
/// `PW_BONE_COUNT_MISMATCH` (`count`), `PW_BUFFER_TOO_SMALL`
/// (`state_count`), `PW_COUNT_MISMATCH` (not one ground per leg, as
/// [`pw_feet_apply_weights`]), `PW_ZERO_QUATERNION`, `PW_INVALID_WEIGHT`
/// (as [`pw_feet_apply_ground`]).
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_feet_apply_held_ground(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    locks: *mut pw_foot_locks,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    ground: *const pw_ground,
    ground_count: usize,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| {
        with_locks(locks, |held| {
            let w = slice(weights, weight_count, "weights")?;
            let (grounds, n) = grounds_from(slice(ground, ground_count, "ground")?)?;
            apply(
                feet,
                context,
                time,
                w,
                On::Given(&grounds[..n]),
                Some(held),
                rotations,
                count,
                root,
                states,
                state_count,
            )
        })
    })
}

/// The engine's ground lookup for [`pw_feet_apply_ground_lookup`]: called
/// once inside the pass with `user`, `count` points (one per leg, model
/// space, as [`pw_feet_probe`] gives them) and `count` grounds to fill
/// (each flat before the call: height 0, normal up). It must not unwind.
pub type pw_ground_lookup =
    Option<unsafe extern "C" fn(user: *mut std::ffi::c_void, at: *const pw_vec3, count: usize, out: *mut pw_ground)>;

/// As [`pw_feet_apply_ground`] with the ground looked up inside the pass:
/// `lookup` is called once with `user` and the points [`pw_feet_probe`]
/// would give, and fills one `pw_ground` per leg. One composition of the
/// legs instead of the probe's and the pass's.
///
/// Errors: as [`pw_feet_apply_ground`]: `PW_NULL_POINTER` (also `lookup`),
/// `PW_NON_FINITE`, `PW_BONE_COUNT_MISMATCH`, `PW_BUFFER_TOO_SMALL`,
/// `PW_COUNT_MISMATCH`, `PW_ZERO_QUATERNION`, `PW_INVALID_WEIGHT` (also a
/// ground the lookup gives that does not point up, or is too far).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_apply_ground_lookup(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    lookup: pw_ground_lookup,
    user: *mut std::ffi::c_void,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| {
        let w = slice(weights, weight_count, "weights")?;
        let Some(lookup) = lookup else {
            return Err(FfiError::Null("lookup"));
        };
        let mut call = |at: &[Vec3], out: &mut [Ground]| ground_from(lookup, user, at, out);
        apply(feet, context, time, w, On::Lookup(&mut call), None, rotations, count, root, states, state_count)
    })
}

/// As [`pw_feet_apply_ground_lookup`] for a character whose `locks` you
/// keep from frame to frame, as [`pw_feet_apply_held`] keeps them: the
/// ground looked up inside the pass, planted feet held where they landed on
/// it. Nothing, `locks` included, written on failure.
///
/// Errors: `PW_NULL_POINTER` (also `lookup`, `locks`), `PW_NON_FINITE`
/// (also a held lock's offset, turns or extra drop), `PW_BONE_COUNT_MISMATCH`,
/// `PW_BUFFER_TOO_SMALL`, `PW_COUNT_MISMATCH`, `PW_ZERO_QUATERNION`,
/// `PW_INVALID_WEIGHT` (as [`pw_feet_apply_ground_lookup`]).
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_feet_apply_held_ground_lookup(
    feet: *const pw_feet,
    context: *mut pw_feet_context,
    locks: *mut pw_foot_locks,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    lookup: pw_ground_lookup,
    user: *mut std::ffi::c_void,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
    states: *mut pw_leg_state,
    state_count: usize,
) -> pw_status {
    entry!(|| {
        with_locks(locks, |held| {
            let w = slice(weights, weight_count, "weights")?;
            let Some(lookup) = lookup else {
                return Err(FfiError::Null("lookup"));
            };
            let mut call = |at: &[Vec3], out: &mut [Ground]| ground_from(lookup, user, at, out);
            apply(
                feet,
                context,
                time,
                w,
                On::Lookup(&mut call),
                Some(held),
                rotations,
                count,
                root,
                states,
                state_count,
            )
        })
    })
}

/// The caller's `lookup` (with `user`) asked for the ground under the
/// points `at`, into `out`: one per leg.
fn ground_from(
    lookup: unsafe extern "C" fn(*mut std::ffi::c_void, *const pw_vec3, usize, *mut pw_ground),
    user: *mut std::ffi::c_void,
    at: &[Vec3],
    out: &mut [Ground],
) {
    let mut pts = [pw_vec3 { x: 0.0, y: 0.0, z: 0.0 }; posewarp::feet::MAX_LEGS];
    let mut gs = [pw_ground { height: 0.0, normal: pw_vec3 { x: 0.0, y: 1.0, z: 0.0 } }; posewarp::feet::MAX_LEGS];
    let n = at.len().min(pts.len());
    for (p, a) in pts.iter_mut().zip(at) {
        *p = (*a).into();
    }
    // SAFETY: the caller's function, by the documented contract: it reads
    // `n` points and writes `n` grounds, both arrays of at least `n` that
    // live through the call, and passes `user` back untouched.
    unsafe { lookup(user, pts.as_ptr(), n, gs.as_mut_ptr()) };
    for (o, g) in out.iter_mut().zip(&gs[..n]) {
        *o = (*g).into();
    }
}

/// A two-bone IK job (ozz-animation's `IKTwoBoneJob` shape): three joints in
/// model space, a target, a pole, a soften and a weight. The feet pass's leg
/// solve, for engines that want IK without the rest.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_two_bone_ik {
    /// The first joint (a hip, a shoulder), model space.
    pub start: pw_vec3,
    /// The middle joint (a knee, an elbow).
    pub mid: pw_vec3,
    /// The end joint (an ankle, a wrist).
    pub end: pw_vec3,
    /// Where the end joint should be.
    pub target: pw_vec3,
    /// The direction the middle joint bends towards (not zero; only its part
    /// across the start-target line counts).
    pub pole: pw_vec3,
    /// The share of full reach past which the reach eases instead of snapping
    /// straight, in (0, 1]; 1 for none.
    pub soften: f32,
    /// How much of the correction to apply, in [0, 1].
    pub weight: f32,
}

/// What [`pw_two_bone_ik_run`] gives: model-space corrections. The first
/// joint's new model rotation is `start_correction * old`, the middle one's
/// `mid_correction * start_correction * old`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_two_bone_ik_result {
    /// The turn of the whole chain about the first joint.
    pub start_correction: pw_quat,
    /// The turn of the second bone about the middle joint, after the first.
    pub mid_correction: pw_quat,
    /// The end joint reaches the target (not when out of reach or softened short).
    pub reached: bool,
}

/// Runs a two-bone IK job into `out`. Allocates nothing; any thread.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_INVALID_HIERARCHY` (a bone
/// of zero length), `PW_ZERO_QUATERNION` (a zero pole), `PW_INVALID_WEIGHT`
/// (`soften` not in (0, 1], `weight` not in [0, 1]).
#[unsafe(no_mangle)]
pub extern "C" fn pw_two_bone_ik_run(job: *const pw_two_bone_ik, out: *mut pw_two_bone_ik_result) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let j = read(job, "job")?;
        let r = TwoBoneIk {
            start: j.start.into(),
            mid: j.mid.into(),
            end: j.end.into(),
            target: j.target.into(),
            pole: j.pole.into(),
            soften: j.soften,
            weight: j.weight,
        }
        .run()?;
        write_out(
            out,
            pw_two_bone_ik_result {
                start_correction: r.start_correction.into(),
                mid_correction: r.mid_correction.into(),
                reached: r.reached,
            },
        );
        Ok(())
    })
}
