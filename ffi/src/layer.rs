//! `pw_live_walk` and `pw_layer`: the warp as a live layer an engine drives
//! (any time, a weight per pose, per-bone weights, several poses, Euler or
//! quaternion form).

use std::sync::Arc;

use super::*;
use posewarp::clip::Clip;
use posewarp::layer::{Form, Layer, LayerConfig, LiveWalk};
use posewarp::schedule::{Ramp, Schedule};

/// A walk prepared for live layers. Opaque; free with [`pw_live_walk_free`].
/// Layers built on it share it (it is freed when the last of them and this
/// handle are gone), so a crowd holds one walk.
pub struct pw_live_walk {
    inner: Arc<LiveWalk>,
}
castable!(pw_live_walk => Arc<LiveWalk>);

/// A live layer. Opaque; free with [`pw_layer_free`]. Immutable: any number
/// of threads may evaluate one at once.
pub struct pw_layer {
    inner: Layer,
}
castable!(pw_layer => Layer);

impl From<pw_layer_form> for Form {
    fn from(f: pw_layer_form) -> Form {
        match f {
            pw_layer_form::PW_FORM_EULER => Form::Euler,
            pw_layer_form::PW_FORM_QUATERNION => Form::Quaternion,
        }
    }
}

/// What shapes a layer. Start from [`pw_layer_config_default`].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_layer_config {
    /// Where the shift is measured, read when `whole_walk` is 0 (the
    /// original's 2.0 .. 6.0 s at 15 Hz in the default). A window shorter
    /// than the walk's cycle measures only the phases it covers: the others
    /// are a LERP between the window's ends.
    pub window: pw_sample_window,
    /// A `pw_layer_form`: Euler (0, default) or quaternion (1).
    pub form: u32,
    /// 1 (the default): measure over the whole walk, its cycle from 0 at
    /// `window.rate`, so every phase of the loop is measured; 0: over `window`.
    pub whole_walk: u32,
}

/// The default layer configuration: the whole walk at 15 Hz, the Euler form.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_config_default() -> pw_layer_config {
    pw_layer_config { window: SampleWindow::default().into(), form: pw_layer_form::PW_FORM_EULER as u32, whole_walk: 1 }
}

/// Prepares `walk` for live layers (its keys copied as they are). Free with
/// [`pw_live_walk_free`]; the layers built on it keep what they need.
///
/// Errors: `PW_NULL_POINTER`. (Should memory for the keys run out, the
/// call returns PW_OUT_OF_MEMORY.)
#[unsafe(no_mangle)]
pub extern "C" fn pw_live_walk_new(walk: *const super::clip::pw_clip, out: *mut *mut pw_live_walk) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let clip: &Clip = borrow(walk, "walk")?;
        write_out(out, pw_live_walk::into_raw(LiveWalk::new(clip)?));
        Ok(())
    })
}

/// Frees a live walk; NULL is a no-op. Layers built on it stay valid.
#[unsafe(no_mangle)]
pub extern "C" fn pw_live_walk_free(walk: *mut pw_live_walk) {
    free_handle(walk);
}

/// Builds a layer of `pose_count` poses (each a one-key clip with the walk's
/// bones, as `pw_clip_pose_at` makes) on `walk`. `config` NULL means
/// [`pw_layer_config_default`]. Poses are copied into deltas; free them
/// when you like. The count is checked before `poses` is read.
///
/// Errors: `PW_NULL_POINTER` (`walk`, `poses`, a pose or `out`),
/// `PW_INVALID_ARGUMENT` (form, `whole_walk`), `PW_COUNT_MISMATCH` (no poses, or a pose
/// with more than one key on a track), `PW_TOO_LARGE` (more than
/// [`PW_MAX_POSES`] poses, or, in the Euler form, poses x window samples x
/// bones above [`PW_MAX_LAYER_WORK`]),
/// `PW_BONE_COUNT_MISMATCH`, `PW_NON_FINITE`, `PW_INVALID_SAMPLE_RATE`,
/// `PW_INVALID_WINDOW`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_new(
    walk: *const pw_live_walk,
    poses: *const *const super::clip::pw_clip,
    pose_count: usize,
    config: *const pw_layer_config,
    out: *mut *mut pw_layer,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let w = borrow(walk, "walk")?;
        let config = layer_config(config, w, pose_count)?;
        let ptrs = slice(poses, pose_count, "poses")?;
        let clips = ptrs.iter().map(|&p| borrow(p, "a pose")).collect::<FfiResult<Vec<&Clip>>>()?;
        let layer = Layer::new(Arc::clone(w), &clips, config)?;
        write_out(out, pw_layer::into_raw(layer));
        Ok(())
    })
}

/// As [`pw_layer_new`] for poses from other files: `pose_skeletons[i]` is
/// the skeleton of `poses[i]`, and each pose's tracks are matched to
/// `skeleton` (the walk's) by bone name, so a pose whose file orders its
/// bones differently, or has bones the walk lacks, still lines up.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (form, `whole_walk`),
/// `PW_COUNT_MISMATCH` (no poses, or a pose with more than one key on a
/// track), `PW_TOO_LARGE` (as [`pw_layer_new`]), `PW_UNMATCHED_BONES` (a
/// pose's skeleton lacks a bone of the walk's; the message names them all),
/// `PW_BONE_COUNT_MISMATCH` (a skeleton and its clip, or the walk's skeleton
/// and the walk, disagree), `PW_NON_FINITE`, `PW_INVALID_SAMPLE_RATE`,
/// `PW_INVALID_WINDOW`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_new_named(
    skeleton: *const super::skeleton::pw_skeleton,
    walk: *const pw_live_walk,
    pose_skeletons: *const *const super::skeleton::pw_skeleton,
    poses: *const *const super::clip::pw_clip,
    pose_count: usize,
    config: *const pw_layer_config,
    out: *mut *mut pw_layer,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let s = borrow(skeleton, "skeleton")?;
        let w = borrow(walk, "walk")?;
        let config = layer_config(config, w, pose_count)?;
        let skels = slice(pose_skeletons, pose_count, "pose_skeletons")?;
        let clips = slice(poses, pose_count, "poses")?;
        let pairs = skels
            .iter()
            .zip(clips)
            .map(|(&sk, &c)| Ok((borrow(sk, "a pose skeleton")?, borrow(c, "a pose")?)))
            .collect::<FfiResult<Vec<_>>>()?;
        write_out(out, pw_layer::into_raw(Layer::new_named(s, Arc::clone(w), &pairs, config)?));
        Ok(())
    })
}

/// A C layer configuration (NULL: the default) as a Rust one, the form and
/// `whole_walk` checked, and the pose count bounded before any array is read.
fn layer_config(config: *const pw_layer_config, walk: &LiveWalk, pose_count: usize) -> FfiResult<LayerConfig> {
    let cfg = if config.is_null() { pw_layer_config_default() } else { read(config, "config")? };
    let form: Form = decode::<pw_layer_form>("form", cfg.form)?.into();
    let window: SampleWindow = cfg.window.into();
    let window = match cfg.whole_walk {
        0 => window,
        1 => SampleWindow { start: 0.0, end: walk.cycle(), rate: window.rate },
        v => return Err(FfiError::Invalid(format!("whole_walk {v} (0 or 1)"))),
    };
    if pose_count > PW_MAX_POSES {
        return Err(Error::TooLarge { what: format!("{pose_count} poses (1 to {PW_MAX_POSES})") }.into());
    }
    Ok(LayerConfig { window: Some(window), form })
}

/// Frees a layer; NULL is a no-op.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_free(layer: *mut pw_layer) {
    free_handle(layer);
}

/// Number of bones and of poses of `layer`. Either out-pointer may be NULL.
///
/// Errors: `PW_NULL_POINTER` (`layer`).
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_counts(layer: *const pw_layer, bones: *mut usize, poses: *mut usize) -> pw_status {
    entry!(|| {
        let l = borrow(layer, "layer")?;
        if !bones.is_null() {
            write_out(bones, l.bone_count());
        }
        if !poses.is_null() {
            write_out(poses, l.pose_count());
        }
        Ok(())
    })
}

/// The layer's form (a `pw_layer_form`), the window its shift was
/// measured over, and its walk's cycle in seconds. Any out-pointer may be NULL.
///
/// Errors: `PW_NULL_POINTER` (`layer`).
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_info(
    layer: *const pw_layer,
    form: *mut u32,
    window: *mut pw_sample_window,
    cycle: *mut f32,
) -> pw_status {
    entry!(|| {
        let l = borrow(layer, "layer")?;
        if !form.is_null() {
            write_out(form, l.form() as u32);
        }
        if !window.is_null() {
            write_out(window, l.window().into());
        }
        if !cycle.is_null() {
            write_out(cycle, l.cycle());
        }
        Ok(())
    })
}

/// Every bone of the layer at walk time `time` (any finite time: the walk
/// loops) into `out[0 .. bone count]`, `count` its length. `time` is a
/// float: past about an hour it steps coarser than a millisecond, so an
/// engine that runs longer keeps the phase itself and calls
/// [`pw_layer_evaluate_phase`]. `weights` holds
/// one finite weight per pose (`weight_count` = pose count): 0 the walk, 1
/// the warp, above 1 exaggerates, below 0 inverts (the LERP of walk and warp,
/// extrapolated). `bone_weights`, when not NULL, holds pose count x bone
/// count finite weights (`pose * bones + bone`) multiplying each pose's
/// weight per bone: a mask (0 leaves a bone to the walk). The per-frame
/// call: nothing is allocated, any thread may call it.
///
/// Every finite weight gives unit rotations.
///
/// Errors: `PW_NULL_POINTER` (also `bone_weights` NULL with a count other
/// than 0), `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, bone weights),
/// `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_evaluate(
    layer: *const pw_layer,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut pw_quat,
    count: usize,
) -> pw_status {
    entry!(|| evaluate_into(
        layer,
        |l, w, m, write| l.evaluate_each(time, w, m, write),
        weights,
        weight_count,
        bone_weights,
        bone_weight_count,
        out,
        count
    ))
}

/// Lays the layer's deltas out in lanes for [`pw_layer_evaluate_batch`]
/// now (its first call does it otherwise: one allocation of about the
/// deltas' size). Call it when the layer is built, where a frame must not
/// allocate. Any thread; once is enough.
///
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_prepare_batch(layer: *const pw_layer) -> pw_status {
    entry!(|| {
        borrow(layer, "layer")?.prepare_batch();
        Ok(())
    })
}

/// A crowd of `count` characters of one layer in one call: character `c`
/// at walk time `times[c]`, its pose weights `weights[c * poses ..][..
/// poses]` (`weight_count` = `count` x the pose count) and, when
/// `bone_weights` is not NULL, its bone weights `bone_weights[c * poses *
/// bones ..][.. poses * bones]` (`bone_weight_count` = `count` x poses x
/// bones), each as [`pw_layer_evaluate`] takes them; its rotations into
/// `out[c * stride ..][.. bones]` (`stride` at least the bone count, what
/// lies between not written; `out_count` at least `(count - 1) * stride +
/// bones`). Each character's rotations are [`pw_layer_evaluate`]'s, bit for
/// bit; the bones go through in lanes of eight, in the best instructions the
/// CPU has (SSE2, AVX2, AVX-512, chosen at run time). The per-frame call
/// for crowds: nothing is allocated (after [`pw_layer_prepare_batch`] or a
/// first call), any thread may call it; on failure nothing is written.
///
/// Errors: `PW_NULL_POINTER` (`layer`, `times` or `weights` with a count
/// other than 0, `bone_weights` NULL with a non-zero count, `out`),
/// `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, bone weights),
/// `PW_BUFFER_TOO_SMALL` (`stride`, `out_count`).
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_layer_evaluate_batch(
    layer: *const pw_layer,
    times: *const f32,
    count: usize,
    weights: *const f32,
    weight_count: usize,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut pw_quat,
    out_count: usize,
    stride: usize,
) -> pw_status {
    entry!(|| {
        let l = borrow(layer, "layer")?;
        let t = slice(times, count, "times")?;
        let w = slice(weights, weight_count, "weights")?;
        let m = match (bone_weights.is_null(), bone_weight_count) {
            (true, 0) => None,
            (true, _) => return Err(FfiError::Null("bone_weights (with a non-zero count)")),
            (false, _) => Some(slice(bone_weights, bone_weight_count, "bone_weights")?),
        };
        if out.is_null() {
            return Err(FfiError::Null("out"));
        }
        let o = slice_mut(out, out_count, "out")?;
        batch_on(BatchPath::Best, l, t, w, m, o, stride)?;
        Ok(())
    })
}

/// The instructions a crowd batch runs in ([`batch_on`]).
#[doc(hidden)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BatchPath {
    /// The best the CPU has: AVX-512, else AVX2 with FMA, else the baseline.
    Best,
    /// The build's baseline (SSE2 on x86-64).
    Baseline,
    /// AVX2 and FMA (refused where the CPU lacks them).
    Avx2,
    /// AVX-512 (refused where the CPU lacks it).
    Avx512,
}

/// Whether the CPU runs `path`.
#[doc(hidden)]
pub fn batch_path_available(path: BatchPath) -> bool {
    match path {
        BatchPath::Best | BatchPath::Baseline => true,
        #[cfg(target_arch = "x86_64")]
        BatchPath::Avx2 => std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma"),
        #[cfg(target_arch = "x86_64")]
        BatchPath::Avx512 => {
            std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
        }
        #[cfg(not(target_arch = "x86_64"))]
        _ => false,
    }
}

/// [`pw_layer_evaluate_batch`]'s dispatch: the layer's batch compiled for
/// the instructions `path` names, chosen at run time from what the CPU
/// reports (the core has no `unsafe`: calling a function compiled for
/// instructions the build does not assume is this crate's). For tests and
/// benchmarks of each path; a path the CPU lacks is `PW_UNKNOWN_NAME`.
#[doc(hidden)]
#[allow(clippy::too_many_arguments)]
pub fn batch_on<R: From<glam::Quat>>(
    path: BatchPath,
    l: &Layer,
    times: &[f32],
    weights: &[f32],
    bone_weights: Option<&[f32]>,
    out: &mut [R],
    stride: usize,
) -> posewarp::Result<()> {
    use posewarp::layer::SimdPath;
    if !batch_path_available(path) {
        return Err(Error::UnknownName { name: format!("the {path:?} instructions (this CPU lacks them)") });
    }
    #[cfg(target_arch = "x86_64")]
    {
        let best = |p| path == p || (path == BatchPath::Best && batch_path_available(p));
        if best(BatchPath::Avx512) {
            // SAFETY: the CPU reports AVX-512F, AVX2 and FMA (checked just
            // above), the instructions this function is compiled for; it is
            // otherwise an ordinary safe function.
            return unsafe { l.evaluate_batch_avx512(times, weights, bone_weights, out, stride) };
        }
        if best(BatchPath::Avx2) {
            // SAFETY: the CPU reports AVX2 and FMA (checked just above), the
            // instructions this function is compiled for.
            return unsafe { l.evaluate_batch_avx2(times, weights, bone_weights, out, stride) };
        }
    }
    l.evaluate_batch_into(SimdPath::Lanes, times, weights, bone_weights, out, stride)
}

/// As [`pw_layer_evaluate`] at a phase of the walk's cycle: `phase` in
/// [0, 1) (any finite value, wrapped) is the time phase x cycle
/// ([`pw_layer_info`]), at the cycle's precision however long the engine
/// has run.
///
/// Errors: `PW_NULL_POINTER` (also `bone_weights` NULL with a count other
/// than 0), `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, bone weights),
/// `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_evaluate_phase(
    layer: *const pw_layer,
    phase: f32,
    weights: *const f32,
    weight_count: usize,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut pw_quat,
    count: usize,
) -> pw_status {
    entry!(|| evaluate_into(
        layer,
        |l, w, m, write| { l.evaluate_each(l.time_of_phase(phase)?, w, m, write) },
        weights,
        weight_count,
        bone_weights,
        bone_weight_count,
        out,
        count
    ))
}

/// The layer as an additive pose at walk time `time`: per bone the
/// rotation the layer multiplies onto the walk's local rotation (`layer =
/// walk(t) * additive`, local space, post-multiplied: ozz-animation's
/// additive blending, Unreal's local-space additive), each pose's delta
/// raised to its weight and masked. Put it onto the engine's own pose with
/// [`pw_apply_additive`]; on the walk the layer was built on, sampled at
/// `time`, that is [`pw_layer_evaluate`]. Arguments and errors as
/// [`pw_layer_evaluate`]; the walk is not read. The per-frame call.
///
/// Errors: `PW_NULL_POINTER` (also `bone_weights` NULL with a count other
/// than 0), `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, bone weights),
/// `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_evaluate_additive(
    layer: *const pw_layer,
    time: f32,
    weights: *const f32,
    weight_count: usize,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut pw_quat,
    count: usize,
) -> pw_status {
    entry!(|| evaluate_into(
        layer,
        |l, w, m, write| l.evaluate_additive_each(time, w, m, write),
        weights,
        weight_count,
        bone_weights,
        bone_weight_count,
        out,
        count
    ))
}

/// As [`pw_layer_evaluate_additive`] at a phase of the walk's cycle (as
/// [`pw_layer_evaluate_phase`]): for an engine whose own locomotion sets the phase.
///
/// Errors: `PW_NULL_POINTER` (also `bone_weights` NULL with a count other
/// than 0), `PW_NON_FINITE`, `PW_COUNT_MISMATCH` (weights, bone weights),
/// `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_evaluate_additive_phase(
    layer: *const pw_layer,
    phase: f32,
    weights: *const f32,
    weight_count: usize,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut pw_quat,
    count: usize,
) -> pw_status {
    entry!(|| evaluate_into(
        layer,
        |l, w, m, write| l.evaluate_additive_each(l.time_of_phase(phase)?, w, m, write),
        weights,
        weight_count,
        bone_weights,
        bone_weight_count,
        out,
        count
    ))
}

/// The phase in [0, 1) of walk time `time` (any finite time: the walk
/// loops): the inverse of the phase's time (phase x cycle).
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_phase_of_time(layer: *const pw_layer, time: f32, out: *mut f32) -> pw_status {
    entry!(|| {
        let l = borrow(layer, "layer")?;
        let out = out_ptr(out, "out")?;
        write_out(out, l.phase_of_time(time)?);
        Ok(())
    })
}

/// Puts an additive pose ([`pw_layer_evaluate_additive`]) onto the
/// engine's own local pose in place: `base[b] = base[b] * additive[b]`
/// (local space, post-multiplied), normalised, `count` rotations each.
/// Rotations of any length in 1e-9 .. 1e9 are taken as their direction.
/// Nothing written on failure; nothing allocated.
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_ZERO_QUATERNION` (a
/// length outside 1e-9 .. 1e9).
#[unsafe(no_mangle)]
pub extern "C" fn pw_apply_additive(base: *mut pw_quat, additive: *const pw_quat, count: usize) -> pw_status {
    entry!(|| {
        let b = slice_mut(base, count, "base")?;
        let a = slice(additive, count, "additive")?;
        // pw_quat and glam's Quat differ in type, not layout: in chunks on the stack
        let mut qb = [glam::Quat::IDENTITY; 64];
        let mut qa = [glam::Quat::IDENTITY; 64];
        // checked whole first, so nothing is written on failure
        posewarp::layer::check_additive(b.iter().chain(a.iter()).map(|q| glam::Quat::from(*q)))?;
        let mut done = 0;
        while done < count {
            let m = (count - done).min(qb.len());
            for i in 0..m {
                qb[i] = b[done + i].into();
                qa[i] = a[done + i].into();
            }
            posewarp::layer::apply_additive(&mut qb[..m], &qa[..m])?;
            for i in 0..m {
                b[done + i] = qb[i].into();
            }
            done += m;
        }
        Ok(())
    })
}

/// The checks and the write shared by the two evaluations.
#[allow(clippy::too_many_arguments)]
fn evaluate_into(
    layer: *const pw_layer,
    eval: impl FnOnce(&Layer, &[f32], Option<&[f32]>, &mut dyn FnMut(usize, glam::Quat)) -> posewarp::Result<()>,
    weights: *const f32,
    weight_count: usize,
    bone_weights: *const f32,
    bone_weight_count: usize,
    out: *mut pw_quat,
    count: usize,
) -> FfiResult<()> {
    let l = borrow(layer, "layer")?;
    let w = slice(weights, weight_count, "weights")?;
    let m = match (bone_weights.is_null(), bone_weight_count) {
        (true, 0) => None,
        (true, _) => return Err(FfiError::Null("bone_weights (with a non-zero count)")),
        (false, _) => Some(slice(bone_weights, bone_weight_count, "bone_weights")?),
    };
    let n = l.bone_count();
    if count < n {
        return Err(Error::BufferTooSmall { needed: n, provided: count }.into());
    }
    let out = slice_mut(out, n, "out")?;
    eval(l, w, m, &mut |b, q| out[b] = q.into())?;
    Ok(())
}

/// Bytes the layer holds of its own (its shared walk not counted).
///
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_layer_bytes(layer: *const pw_layer, out: *mut usize) -> pw_status {
    entry!(|| {
        let l = borrow(layer, "layer")?;
        write_out(out_ptr(out, "out")?, l.bytes());
        Ok(())
    })
}

/// The weight `schedule` gives at `time` (0 before `walk1` and from
/// `blend2`, 1 between `blend1` and `warp`), its ramps linear or smooth
/// (`ramp`, a `pw_ramp`): the thesis's schedule as one way to drive a layer.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (ramp), `PW_NON_FINITE`,
/// `PW_INVALID_SCHEDULE` (times out of order).
#[unsafe(no_mangle)]
pub extern "C" fn pw_schedule_weight(schedule: *const pw_schedule, ramp: u32, time: f32, out: *mut f32) -> pw_status {
    entry!(|| {
        let s = read(schedule, "schedule")?;
        let out = out_ptr(out, "out")?;
        let ramp = match decode::<pw_ramp>("ramp", ramp)? {
            pw_ramp::PW_RAMP_LINEAR => Ramp::Linear,
            pw_ramp::PW_RAMP_SMOOTH => Ramp::Smooth,
        };
        write_out(out, Schedule::from(s).checked_weight(ramp, time)?);
        Ok(())
    })
}
