//! `pw_gait` and `pw_gait_context`: locomotion cycles aligned once and
//! blended per frame in step by speed (the core's `gait::GaitSet`).

use super::*;
use posewarp::clip::Clip;
use posewarp::gait::{GaitContext, GaitFrame, GaitLocks, GaitSet, MAX_CYCLES};

/// The most cycles a gait set holds.
pub const PW_MAX_GAIT_CYCLES: usize = 8;
const _: () = assert!(PW_MAX_GAIT_CYCLES == MAX_CYCLES);

/// Two or more locomotion cycles on one skeleton, aligned for blending in
/// step. Opaque; free with [`pw_gait_free`]. Immutable: any number of threads
/// may evaluate one at once (each with its own [`pw_gait_context`]).
pub struct pw_gait {
    inner: GaitSet,
}
castable!(pw_gait => GaitSet);

/// The buffers one gait evaluation works in. Opaque; make one per thread
/// with [`pw_gait_context_new`], free it with [`pw_gait_context_free`].
pub struct pw_gait_context {
    inner: GaitContext,
}
castable!(pw_gait_context => GaitContext);

/// Builds a gait set of `cycle_count` cycles (each one loop of a locomotion
/// clip on `skeleton`: a walk, a run), ordered by speed, slowest first: the
/// order of every weights array. The clips are copied. The count is checked
/// before `cycles` is read.
///
/// Errors: `PW_NULL_POINTER` (`skeleton`, `cycles`, a cycle or `out`),
/// `PW_TOO_LARGE` (fewer than 2 or more than [`PW_MAX_GAIT_CYCLES`] cycles),
/// `PW_BONE_COUNT_MISMATCH`, `PW_UNKNOWN_NAME` (no two legs found by name),
/// `PW_INVALID_WEIGHT` (two cycles of the same speed, or a cycle whose feet
/// never touch down).
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_new(
    skeleton: *const super::skeleton::pw_skeleton,
    cycles: *const *const super::clip::pw_clip,
    cycle_count: usize,
    out: *mut *mut pw_gait,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let s = borrow(skeleton, "skeleton")?;
        if !(2..=PW_MAX_GAIT_CYCLES).contains(&cycle_count) {
            return Err(Error::TooLarge {
                what: format!("a gait set of {cycle_count} cycles (2 to {PW_MAX_GAIT_CYCLES})"),
            }
            .into());
        }
        let ptrs = slice(cycles, cycle_count, "cycles")?;
        let clips = ptrs.iter().map(|&p| borrow(p, "a cycle")).collect::<FfiResult<Vec<&Clip>>>()?;
        write_out(out, pw_gait::into_raw(GaitSet::new(s, &clips)?));
        Ok(())
    })
}

/// Frees a gait set; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_free(gait: *mut pw_gait) {
    free_handle(gait);
}

/// The number of cycles (the length of every weights array) and each
/// cycle's speed (skeleton units a second), slowest first, into `speeds`
/// (`speed_count` at least the cycle count). `cycles` or `speeds` may be NULL.
///
/// Errors: `PW_NULL_POINTER` (`gait`), `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_info(
    gait: *const pw_gait,
    cycles: *mut usize,
    speeds: *mut f32,
    speed_count: usize,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let n = g.cycle_count();
        if !speeds.is_null() {
            if speed_count < n {
                return Err(Error::BufferTooSmall { needed: n, provided: speed_count }.into());
            }
            let out = slice_mut(speeds, n, "speeds")?;
            for (o, s) in out.iter_mut().zip(g.speeds()) {
                *o = s;
            }
        }
        if !cycles.is_null() {
            write_out(cycles, n);
        }
        Ok(())
    })
}

/// The blend weights for `speed` into `weights` (`weight_count` = the cycle
/// count): the two cycles either side of it, weighted so the blended stride
/// over the blended cycle's duration is `speed`; the nearest cycle alone
/// outside the set's speeds. `duration`, when not NULL, receives the
/// blended cycle's duration in seconds.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `weights`), `PW_NON_FINITE`,
/// `PW_COUNT_MISMATCH`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_weights_for_speed(
    gait: *const pw_gait,
    speed: f32,
    weights: *mut f32,
    weight_count: usize,
    duration: *mut f32,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        if weights.is_null() {
            return Err(FfiError::Null("weights"));
        }
        let n = g.cycle_count();
        if weight_count != n {
            return Err(Error::CountMismatch { what: "gait weights", expected: n, found: weight_count }.into());
        }
        let mut w = [0.0f32; MAX_CYCLES];
        let d = g.weights_for_speed(speed, &mut w[..n])?;
        slice_mut(weights, n, "weights")?.copy_from_slice(&w[..n]);
        if !duration.is_null() {
            write_out(duration, d);
        }
        Ok(())
    })
}

/// The gait's phase (in [0, 1)) `dt` seconds after `phase` at `weights`
/// (one per cycle, not negative, their sum above 0) into `out`: the phase
/// moves at one cycle per the blended cycle's duration.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `weights`, `out`), `PW_NON_FINITE`,
/// `PW_COUNT_MISMATCH`, `PW_INVALID_WEIGHT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_advance(
    gait: *const pw_gait,
    phase: f32,
    dt: f32,
    weights: *const f32,
    weight_count: usize,
    out: *mut f32,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let w = slice(weights, weight_count, "weights")?;
        let out = out_ptr(out, "out")?;
        write_out(out, g.advance(phase, dt, w)?);
        Ok(())
    })
}

/// The speed `weights` (one per cycle, not negative, their sum above 0)
/// blend, into `out`: the blended stride over the blended cycle's duration,
/// the speed at which the blend's planted feet move back under the body
/// (what a game moves the character by at these weights; stride warping
/// covers another speed).
///
/// Errors: `PW_NULL_POINTER` (`gait`, `weights`, `out`), `PW_NON_FINITE`,
/// `PW_COUNT_MISMATCH`, `PW_INVALID_WEIGHT`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_speed(
    gait: *const pw_gait,
    weights: *const f32,
    weight_count: usize,
    out: *mut f32,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let w = slice(weights, weight_count, "weights")?;
        let out = out_ptr(out, "out")?;
        write_out(out, g.speed(w)?);
        Ok(())
    })
}

/// Makes the buffers for evaluations of `gait` (or of any gait set of the
/// same bone count). Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_context_new(gait: *const pw_gait, out: *mut *mut pw_gait_context) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let out = out_ptr(out, "out")?;
        write_out(out, pw_gait_context::into_raw(g.context()));
        Ok(())
    })
}

/// Frees a gait context; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_context_free(context: *mut pw_gait_context) {
    free_handle(context);
}

/// Every bone's blended rotation at the gait's `phase` into `out` (`count` =
/// the bone count): each cycle at its own time for the phase, blended by
/// `weights` (one per cycle, not negative, their sum above 0; normalised).
/// `context` (from [`pw_gait_context_new`], the calling thread's) holds the
/// buffers. Per frame: nothing allocated, nothing locked; nothing written on failure.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `context`, `weights`, `out`),
/// `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, a context of another bone
/// count), `PW_INVALID_WEIGHT`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_evaluate(
    gait: *const pw_gait,
    context: *mut pw_gait_context,
    phase: f32,
    weights: *const f32,
    weight_count: usize,
    out: *mut pw_quat,
    count: usize,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let ctx = borrow_mut(context, "context")?;
        let w = slice(weights, weight_count, "weights")?;
        if out.is_null() {
            return Err(FfiError::Null("out"));
        }
        let n = g.bone_count();
        if count < n {
            return Err(Error::BufferTooSmall { needed: n, provided: count }.into());
        }
        // (the core blends in the context and writes `out` once all is well)
        g.evaluate_in(phase, w, ctx, slice_mut(out, n, "out")?)?;
        Ok(())
    })
}

/// The time in cycle `cycle`'s clip (0 the slowest) at the gait's `phase`
/// (any finite value; whole cycles wrap) into `out`: where a style layer
/// built on that cycle is read so it goes on top in step.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `out`), `PW_NON_FINITE`,
/// `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_cycle_time(gait: *const pw_gait, cycle: usize, phase: f32, out: *mut f32) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let out = out_ptr(out, "out")?;
        write_out(out, g.cycle_time(cycle, phase)?);
        Ok(())
    })
}

/// Stride warping: the legs of `rotations` (local, `count` = the bone count,
/// corrected in place; `root` the root's translation, NULL for the
/// skeleton's rest offset) as if moving at `scale` times the speed their
/// cycle was made for, so planted feet keep still: each ankle's offset from
/// the root along `ahead` (the unit direction of travel in model space)
/// scaled by `scale` (0.5 to 2) and the leg solved by two-bone IK. The legs
/// are the set's (found by name). `context` holds the buffers. Per frame:
/// nothing allocated; nothing written on failure.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `context`, `rotations`),
/// `PW_NON_FINITE` (`ahead` not a finite unit vector, a rotation, `root`),
/// `PW_INVALID_WEIGHT` (`scale` outside 0.5 to 2), `PW_COUNT_MISMATCH`
/// (`count`, a context of another bone count), `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_stride_warp(
    gait: *const pw_gait,
    context: *mut pw_gait_context,
    ahead: pw_vec3,
    scale: f32,
    rotations: *mut pw_quat,
    count: usize,
    root: *const pw_vec3,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let ctx = borrow_mut(context, "context")?;
        let (rot, root) = stride_args(rotations, count, root)?;
        g.stride_warp_in(ahead.into(), scale, ctx, rot, root)?;
        Ok(())
    })
}

/// The stride warps' rotations (in place, `count` of them) and root (NULL:
/// the skeleton's rest offset), read.
fn stride_args<'a>(
    rotations: *mut pw_quat,
    count: usize,
    root: *const pw_vec3,
) -> FfiResult<(&'a mut [pw_quat], Option<glam::Vec3>)> {
    if rotations.is_null() {
        return Err(FfiError::Null("rotations"));
    }
    let root = if root.is_null() { None } else { Some(glam::Vec3::from(read(root, "root")?)) };
    Ok((slice_mut(rotations, count, "rotations")?, root))
}

/// As [`pw_gait_stride_warp`], leg `l` of the set by `scales[l]`
/// (`scale_count` = the set's leg count, each 0.5 to 2): what
/// [`pw_gait_job_run`] does, each leg by `1 + (scale - 1) * stance`
/// ([`pw_gait_stance`]; the scale and the cadence from
/// [`pw_gait_cadence_and_stride`]), so an engine composing the frame itself
/// warps as the job does. Per frame: nothing allocated; nothing written on
/// failure.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `context`, `scales`, `rotations`),
/// `PW_NON_FINITE` (`ahead` not a finite unit vector, a scale, a rotation,
/// `root`), `PW_INVALID_WEIGHT` (a scale outside 0.5 to 2),
/// `PW_COUNT_MISMATCH` (`scale_count`, `count`, a context of another bone
/// count), `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_gait_stride_warp_legs(
    gait: *const pw_gait,
    context: *mut pw_gait_context,
    ahead: pw_vec3,
    scales: *const f32,
    scale_count: usize,
    rotations: *mut pw_quat,
    count: usize,
    root: *const pw_vec3,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let ctx = borrow_mut(context, "context")?;
        let scales = slice(scales, scale_count, "scales")?;
        let (rot, root) = stride_args(rotations, count, root)?;
        g.stride_warp_legs_in(ahead.into(), scales, ctx, rot, root)?;
        Ok(())
    })
}

/// How [`pw_gait_job_run`] makes a speed `ratio` times the blend's own
/// (your speed over [`pw_gait_speed`]) where the cycles do not cover it:
/// the cadence (the phase moves on at `dt` times it: pass `dt * cadence` to
/// [`pw_gait_advance`]) and the stride scale, each the square root of the
/// ratio clamped to 0.25 to 4; within 1e-4 of 1, or a ratio that is not
/// finite, both 1.
///
/// Errors: `PW_NULL_POINTER` (`cadence`, `stride`).
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_cadence_and_stride(ratio: f32, cadence: *mut f32, stride: *mut f32) -> pw_status {
    entry!(|| {
        let cadence = out_ptr(cadence, "cadence")?;
        let stride = out_ptr(stride, "stride")?;
        let (c, s) = posewarp::gait::cadence_and_stride(ratio);
        write_out(cadence, c);
        write_out(stride, s);
        Ok(())
    })
}

/// Where each leg's current contact locked its foot after a gait blend,
/// kept by you from one frame of a character to the next: one per
/// character, zeroed (`pw_gait_locks locks = {0};`) for a new character or
/// one whose phase jumps. Read and written by [`pw_gait_plant`] and
/// [`pw_gait_job_run`] only.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_gait_locks {
    /// Bit `l` set: leg `l` holds a lock. 0: none.
    pub held: u32,
    /// Each leg's lock in model space (where its planted ankle goes), where held.
    pub lock: [pw_vec3; PW_MAX_LEGS],
}

fn gait_locks_from(c: &pw_gait_locks) -> FfiResult<GaitLocks> {
    let mut out = GaitLocks::default();
    for (l, p) in c.lock.iter().enumerate() {
        if c.held & (1 << l) != 0 {
            let v = glam::Vec3::from(*p);
            if !v.is_finite() {
                return Err(Error::NonFinite { what: format!("gait locks {l}") }.into());
            }
            out.set(l, Some(v));
        }
    }
    Ok(out)
}

fn gait_locks_to(h: &GaitLocks) -> pw_gait_locks {
    let zero = pw_vec3 { x: 0.0, y: 0.0, z: 0.0 };
    let mut out = pw_gait_locks { held: 0, lock: [zero; PW_MAX_LEGS] };
    for (l, p) in out.lock.iter_mut().enumerate() {
        if let Some(v) = h.get(l) {
            out.held |= 1 << l;
            *p = v.into();
        }
    }
    out
}

/// Leg `leg`'s contact weight at the gait's `phase` under `weights` (one
/// per cycle) into `out`: 1 where the blended cycle's foot is planted (its
/// contact the weighted mean of the cycles' landings and lengths), easing
/// in over the contact's first ramp and out over one after it, 0 in the
/// rest of the swing. What [`pw_gait_plant`] plants by.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `weights`, `out`), `PW_NON_FINITE`,
/// `PW_INDEX_OUT_OF_RANGE` (`leg`), `PW_COUNT_MISMATCH` (`weight_count`),
/// `PW_INVALID_WEIGHT` (a negative weight, or weights summing to 0).
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_contact(
    gait: *const pw_gait,
    leg: usize,
    phase: f32,
    weights: *const f32,
    weight_count: usize,
    out: *mut f32,
) -> pw_status {
    entry!(|| leg_weight_out(gait, weights, weight_count, out, |g, w| g.contact(leg, phase, w)))
}

/// A leg's weight (`weight` of the set and the weights) into `out`, the
/// pointers read first (the caller's `entry!` names the function in errors).
fn leg_weight_out(
    gait: *const pw_gait,
    weights: *const f32,
    weight_count: usize,
    out: *mut f32,
    weight: impl Fn(&GaitSet, &[f32]) -> posewarp::Result<f32>,
) -> FfiResult<()> {
    let g = borrow(gait, "gait")?;
    let w = slice(weights, weight_count, "weights")?;
    let out = out_ptr(out, "out")?;
    write_out(out, weight(g, w)?);
    Ok(())
}

/// Leg `leg`'s stance weight at the gait's `phase` under `weights` (one
/// per cycle) into `out`: 1 over the whole blended contact (landing to
/// lift-off), easing to 0 over the feet pass's ramp into the swing on
/// either side, 0 in the rest of the swing. What [`pw_gait_job_run`]
/// scales each leg's stride by (see [`pw_gait_stride_warp_legs`]).
///
/// Errors: `PW_NULL_POINTER` (`gait`, `weights`, `out`), `PW_NON_FINITE`,
/// `PW_INDEX_OUT_OF_RANGE` (`leg`), `PW_COUNT_MISMATCH` (`weight_count`),
/// `PW_INVALID_WEIGHT` (a negative weight, or weights summing to 0).
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_stance(
    gait: *const pw_gait,
    leg: usize,
    phase: f32,
    weights: *const f32,
    weight_count: usize,
    out: *mut f32,
) -> pw_status {
    entry!(|| leg_weight_out(gait, weights, weight_count, out, |g, w| g.stance(leg, phase, w)))
}

/// The feet pass after the blend, for a character whose `locks` you keep
/// from frame to frame: each leg planted where the blended cycle's contact
/// holds `phase`, its lock set where its foot is on the contact's first
/// frame and held in the world; the pelvis lowered where a planted leg
/// cannot reach, swinging feet kept above the floor. `rotations` (`count` =
/// the bone count: the blend's, with any style and stride warp) and `root`
/// (the root bone's translation) are corrected in place; `moved` is where
/// the ground under the character goes in model space by the next frame
/// (minus the direction of travel times the speed times the frame's time).
/// Per frame: nothing allocated; nothing, `locks` included, written on
/// failure.
///
/// Errors: `PW_NULL_POINTER` (`gait`, `context`, `weights`, `locks`,
/// `rotations`, `root`), `PW_NON_FINITE` (`phase`, `moved`, `root`, a
/// rotation, a held lock), `PW_COUNT_MISMATCH` (`weight_count`, `count`),
/// `PW_INVALID_WEIGHT`, `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_plant(
    gait: *const pw_gait,
    context: *mut pw_gait_context,
    phase: f32,
    weights: *const f32,
    weight_count: usize,
    moved: pw_vec3,
    locks: *mut pw_gait_locks,
    rotations: *mut pw_quat,
    count: usize,
    root: *mut pw_vec3,
) -> pw_status {
    entry!(|| {
        let g = borrow(gait, "gait")?;
        let ctx = borrow_mut(context, "context")?;
        let w = slice(weights, weight_count, "weights")?;
        let locks = out_ptr(locks, "locks")?;
        let mut held = gait_locks_from(&read(locks, "locks")?)?;
        if rotations.is_null() {
            return Err(FfiError::Null("rotations"));
        }
        let root = out_ptr(root, "root")?;
        let mut r = glam::Vec3::from(read(root, "root")?);
        let rot = slice_mut(rotations, count, "rotations")?;
        g.plant_in(ctx, phase, w, moved.into(), &mut held, rot, &mut r)?;
        write_out(root, r.into());
        write_out(locks, gait_locks_to(&held));
        Ok(())
    })
}

/// One character's locomotion frame: [`pw_gait_job_run`].
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct pw_gait_job {
    /// The gait set.
    pub gait: *const pw_gait,
    /// The calling thread's context for it.
    pub context: *mut pw_gait_context,
    /// The gait's phase now, in [0, 1) (any finite value wraps).
    pub phase: f32,
    /// Seconds to the next frame.
    pub dt: f32,
    /// The game's speed (skeleton units a second).
    pub speed: f32,
    /// The unit direction of travel in model space (for stride warping).
    pub ahead: pw_vec3,
    /// A style layer built on the slowest cycle, or NULL for none.
    pub style: *const super::layer::pw_layer,
    /// Its weights, one per pose (read when `style` is not NULL).
    pub style_weights: *const f32,
    /// The style weights' count.
    pub style_weight_count: usize,
    /// One rotation per bone, written by the run.
    pub out: *mut pw_quat,
    /// The output's length.
    pub out_count: usize,
    /// The root's blended translation ((0, 0, 0) where no cycle keys it), or NULL.
    pub root: *mut pw_vec3,
    /// The phase `dt` later (at the frame's cadence: the blend's own within
    /// the cycles' speeds, quickened or slowed outside them), or NULL.
    pub next_phase: *mut f32,
    /// The blend's weights (one per cycle, slowest first), or NULL.
    pub weights: *mut f32,
    /// The weights' buffer length (at least the cycle count when `weights` is not NULL).
    pub weight_count: usize,
    /// The character's feet locks for the feet pass after the blend
    /// ([`pw_gait_plant`], the ground moving at `speed` along `ahead`), or
    /// NULL for no feet pass.
    pub locks: *mut pw_gait_locks,
}

/// Runs one character's locomotion frame: the weights for `speed`, the
/// blend at `phase`, the style layer on top (as an additive at the slowest
/// cycle's time), outside the cycles' speeds the cadence and the stride
/// each warped by the square root of the speed over the blend's own (0.25
/// to 4 times it), into `out`; the root, the next phase and the
/// weights into their out-pointers when given; with `locks`, the feet pass
/// after the blend (as [`pw_gait_plant`], the root the planted one). Per
/// frame: nothing allocated, nothing locked; nothing, `locks` included,
/// written on failure.
///
/// Errors: `PW_NULL_POINTER` (`job`, `gait`, `context`, `out`, `style_weights`
/// with a style), `PW_NON_FINITE` (a held lock too), `PW_COUNT_MISMATCH` (style weights, a
/// context of another bone count), `PW_BUFFER_TOO_SMALL` (`out`, `weights`),
/// `PW_BONE_COUNT_MISMATCH` (a style layer of another skeleton).
#[unsafe(no_mangle)]
pub extern "C" fn pw_gait_job_run(job: *const pw_gait_job) -> pw_status {
    entry!(|| {
        let j = read(job, "job")?;
        let g = borrow(j.gait, "gait")?;
        let ctx = borrow_mut(j.context, "context")?;
        if j.out.is_null() {
            return Err(FfiError::Null("out"));
        }
        let n = g.bone_count();
        if j.out_count < n {
            return Err(Error::BufferTooSmall { needed: n, provided: j.out_count }.into());
        }
        if !j.weights.is_null() && j.weight_count < g.cycle_count() {
            return Err(Error::BufferTooSmall { needed: g.cycle_count(), provided: j.weight_count }.into());
        }
        let style = if j.style.is_null() {
            None
        } else {
            let layer = borrow(j.style, "style")?;
            Some((layer, slice(j.style_weights, j.style_weight_count, "style_weights")?))
        };
        let frame = GaitFrame { phase: j.phase, dt: j.dt, speed: j.speed, ahead: j.ahead.into(), style };
        let mut held = if j.locks.is_null() { None } else { Some(gait_locks_from(&read(j.locks, "locks")?)?) };
        let out = slice_mut(j.out, n, "out")?;
        let done = g.frame_in(&frame, ctx, held.as_mut(), out)?;
        if let Some(h) = &held {
            write_out(j.locks, gait_locks_to(h));
        }
        if !j.root.is_null() {
            write_out(j.root, done.root.unwrap_or(glam::Vec3::ZERO).into());
        }
        if !j.next_phase.is_null() {
            write_out(j.next_phase, done.next_phase);
        }
        if !j.weights.is_null() {
            slice_mut(j.weights, g.cycle_count(), "weights")?.copy_from_slice(&done.weights[..g.cycle_count()]);
        }
        Ok(())
    })
}
