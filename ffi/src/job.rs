//! The per-frame calls as ozz-style jobs: a plain struct of inputs and
//! outputs, `*_validate` and `*_run` (the core's `job` module).

use super::feet::{On, apply, locks_from, locks_to, pw_feet, pw_feet_context, pw_foot_locks, pw_ground, pw_leg_state};
use super::layer::pw_layer;
use super::*;
use posewarp::feet::{Ground, MAX_LEGS};
use posewarp::job::{At, FeetJob, LayerJob};
use posewarp::layer::Layer;

/// A live layer's evaluation for one character and frame: [`pw_layer_job_validate`],
/// [`pw_layer_job_run`].
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct pw_layer_job {
    /// The layer.
    pub layer: *const pw_layer,
    /// A walk time (seconds) or, with `by_phase` 1, a phase of the walk's cycle.
    pub at: f32,
    /// 0: `at` is a time; 1: a phase. Other values are `PW_INVALID_ARGUMENT`.
    pub by_phase: u32,
    /// One weight per pose, `weight_count` of them.
    pub weights: *const f32,
    /// The weights' count.
    pub weight_count: usize,
    /// Pose count x bone count weights, or NULL (with a count of 0) for none.
    pub bone_weights: *const f32,
    /// The bone weights' count.
    pub bone_weight_count: usize,
    /// 1: the additive pose (`pw_layer_evaluate_additive`); 0: the whole one.
    /// Other values are `PW_INVALID_ARGUMENT`.
    pub additive: u32,
    /// One rotation per bone, written by the run.
    pub out: *mut pw_quat,
    /// The output's length.
    pub out_count: usize,
}

/// The feet pass for one character and frame: [`pw_feet_job_validate`], [`pw_feet_job_run`].
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct pw_feet_job {
    /// The feet.
    pub feet: *const pw_feet,
    /// The calling thread's context for these feet.
    pub context: *mut pw_feet_context,
    /// Walk time (seconds).
    pub time: f32,
    /// The layer's weights, `weight_count` of them.
    pub weights: *const f32,
    /// The weights' count.
    pub weight_count: usize,
    /// One ground per leg, or NULL (with a count of 0) for the walk's floor.
    pub ground: *const pw_ground,
    /// The grounds' count.
    pub ground_count: usize,
    /// Every bone's local rotation, corrected in place.
    pub rotations: *mut pw_quat,
    /// The rotations' count (the bone count).
    pub count: usize,
    /// The root bone's translation, corrected in place.
    pub root: *mut pw_vec3,
    /// One state per leg, or NULL.
    pub states: *mut pw_leg_state,
    /// The states' count.
    pub state_count: usize,
    /// The character's locks, kept from frame to frame
    /// ([`pw_feet_apply_held`](crate::feet::pw_feet_apply_held)), or NULL
    /// for the stateless pass.
    pub locks: *mut pw_foot_locks,
}

fn flag(name: &'static str, v: u32) -> FfiResult<bool> {
    match v {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(FfiError::Invalid(format!("{name} must be 0 or 1, not {v}"))),
    }
}

/// A layer job's inputs, read and checked (the output's pointer and length too).
type LayerParts<'a> = (&'a Layer, At, bool, &'a [f32], Option<&'a [f32]>, pw_layer_job);
fn layer_parts<'a>(job: *const pw_layer_job) -> FfiResult<LayerParts<'a>> {
    let j = read(job, "job")?;
    let layer = borrow(j.layer, "layer")?;
    let at = if flag("by_phase", j.by_phase)? { At::Phase(j.at) } else { At::Time(j.at) };
    let additive = flag("additive", j.additive)?;
    let weights = slice(j.weights, j.weight_count, "weights")?;
    let bone_weights = match (j.bone_weights.is_null(), j.bone_weight_count) {
        (true, 0) => None,
        (true, _) => return Err(FfiError::Null("bone_weights (with a non-zero count)")),
        (false, _) => Some(slice(j.bone_weights, j.bone_weight_count, "bone_weights")?),
    };
    LayerJob::check_inputs(layer, at, weights, bone_weights)?;
    if j.out.is_null() {
        return Err(FfiError::Null("out"));
    }
    if j.out_count < layer.bone_count() {
        return Err(Error::BufferTooSmall { needed: layer.bone_count(), provided: j.out_count }.into());
    }
    Ok((layer, at, additive, weights, bone_weights, j))
}

/// Checks a layer job's inputs as its run would, writing nothing.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (`by_phase`,
/// `additive`), `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, bone
/// weights), `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_job_validate(job: *const pw_layer_job) -> pw_status {
    entry!(|| layer_parts(job).map(|_| ()))
}

/// Validates a layer job, then evaluates it into its `out` (the per-frame
/// call: nothing allocated, any thread with its own output; nothing
/// written on failure).
///
/// Errors: as [`pw_layer_job_validate`]: `PW_NULL_POINTER`,
/// `PW_INVALID_ARGUMENT`, `PW_NON_FINITE`, `PW_COUNT_MISMATCH`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_job_run(job: *const pw_layer_job) -> pw_status {
    entry!(|| {
        let (layer, at, additive, weights, bone_weights, j) = layer_parts(job)?;
        let time = LayerJob::time(layer, at)?;
        let out = slice_mut(j.out, layer.bone_count(), "out")?;
        let write = |b: usize, q: glam::Quat| out[b] = q.into();
        if additive {
            layer.evaluate_additive_each(time, weights, bone_weights, write)?;
        } else {
            layer.evaluate_each(time, weights, bone_weights, write)?;
        }
        Ok(())
    })
}

/// A feet job's ground, as the pass takes it.
fn ground_of(j: &pw_feet_job, buf: &mut [Ground; MAX_LEGS]) -> FfiResult<Option<usize>> {
    if j.ground.is_null() && j.ground_count == 0 {
        return Ok(None);
    }
    let g = slice(j.ground, j.ground_count, "ground")?;
    if g.len() > MAX_LEGS {
        return Err(Error::CountMismatch { what: "grounds (one per leg)", expected: MAX_LEGS, found: g.len() }.into());
    }
    for (o, g) in buf.iter_mut().zip(g) {
        *o = Ground { height: g.height, normal: g.normal.into() };
    }
    Ok(Some(g.len()))
}

/// A feet job, read and checked as its run checks it before writing.
fn feet_job(job: *const pw_feet_job) -> FfiResult<pw_feet_job> {
    let j = read(job, "job")?;
    let f = borrow(j.feet, "feet")?;
    let ctx = borrow_mut(j.context, "context")?;
    let weights = slice(j.weights, j.weight_count, "weights")?;
    let rotations = slice_mut(j.rotations, j.count, "rotations")?;
    let root: glam::Vec3 = read(out_ptr(j.root, "root")?, "root")?.into();
    if !j.states.is_null() && j.state_count < f.legs().len() {
        return Err(Error::BufferTooSmall { needed: f.legs().len(), provided: j.state_count }.into());
    }
    let mut buf = [Ground::FLAT; MAX_LEGS];
    let ground = ground_of(&j, &mut buf)?.map(|n| &buf[..n]);
    FeetJob::check_inputs(f, ctx, j.time, weights, ground, rotations.len(), root)?;
    Ok(j)
}

/// Checks a feet job's inputs as its run checks them before writing
/// (counts, finiteness, the context's sizes, one ground per leg), writing nothing.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_BONE_COUNT_MISMATCH`,
/// `PW_BUFFER_TOO_SMALL` (`state_count`), `PW_COUNT_MISMATCH` (the
/// context's legs, the grounds).
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_job_validate(job: *const pw_feet_job) -> pw_status {
    entry!(|| feet_job(job).map(|_| ()))
}

/// Validates a feet job, then runs the pass in its context (nothing, the
/// job's locks included, written on failure; the pass's own checks too).
/// With `locks` the held pass; a held lock's offset must be finite.
///
/// Errors: as [`pw_feet_job_validate`], and `PW_ZERO_QUATERNION`,
/// `PW_INVALID_WEIGHT` (the pass's: a rotation of zero length, a root far
/// from the walk's, a bad ground): `PW_NULL_POINTER`, `PW_NON_FINITE`,
/// `PW_BONE_COUNT_MISMATCH`, `PW_BUFFER_TOO_SMALL`, `PW_COUNT_MISMATCH`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_feet_job_run(job: *const pw_feet_job) -> pw_status {
    entry!(|| {
        let j = feet_job(job)?;
        let w = slice(j.weights, j.weight_count, "weights")?;
        let mut buf = [Ground::FLAT; MAX_LEGS];
        let on = match ground_of(&j, &mut buf)? {
            Some(n) => On::Given(&buf[..n]),
            None => On::Floor,
        };
        if j.locks.is_null() {
            return apply(
                j.feet,
                j.context,
                j.time,
                w,
                on,
                None,
                j.rotations,
                j.count,
                j.root,
                j.states,
                j.state_count,
            );
        }
        let mut held = locks_from(read(j.locks, "locks")?)?;
        apply(
            j.feet,
            j.context,
            j.time,
            w,
            on,
            Some(&mut held),
            j.rotations,
            j.count,
            j.root,
            j.states,
            j.state_count,
        )?;
        write_out(out_ptr(j.locks, "locks")?, locks_to(&held));
        Ok(())
    })
}
