//! Loading and saving motion through the C ABI: BVH and glTF files or memory
//! buffers, poses from frames, clip ranges, bone mapping.

// The module is compiled only with the `io` feature, but cbindgen reads `cfg`
// per item: each entry point carries it, so the header guards its
// declaration with POSEWARP_FEATURE_IO.
#![cfg(feature = "io")]

use std::ffi::c_char;
use std::path::Path;

use super::clip::pw_clip;
use super::skeleton::pw_skeleton;
use super::warping::pw_warping;
use super::*;
use posewarp::clip::Clip;
use posewarp::io::{bvh, gltf, gltf_export, gltf_insert};
use posewarp::motion;
use posewarp::skeleton::Skeleton;

fn write_pair(skeleton: *mut *mut pw_skeleton, clip: *mut *mut pw_clip, s: Skeleton, c: Clip) {
    write_out(skeleton, pw_skeleton::into_raw(s));
    write_out(clip, pw_clip::into_raw(c));
}

fn from_bvh(b: bvh::Bvh, skeleton: *mut *mut pw_skeleton, clip: *mut *mut pw_clip) {
    write_pair(skeleton, clip, b.skeleton, b.clip);
}

fn name_or(name: *const c_char, default: &str) -> FfiResult<&str> {
    if name.is_null() { Ok(default) } else { c_str(name, "name") }
}

fn animation_ref<'a>(name: *const c_char, index: usize) -> FfiResult<gltf::AnimationRef<'a>> {
    Ok(if name.is_null() {
        gltf::AnimationRef::Index(index)
    } else {
        gltf::AnimationRef::Name(c_str(name, "animation")?)
    })
}

/// Loads a BVH file: its joints as a new skeleton (End Sites kept for saving)
/// and its motion as a new clip (one key per frame). Free both.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (path not UTF-8),
/// `PW_IO_ERROR`, `PW_PARSE_ERROR` (the message names the file and line).
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_bvh_load_file(
    path: *const c_char,
    skeleton: *mut *mut pw_skeleton,
    clip: *mut *mut pw_clip,
) -> pw_status {
    entry!(|| {
        let (s, c) = (out_ptr(skeleton, "skeleton")?, out_ptr(clip, "clip")?);
        let path = c_str(path, "path")?;
        from_bvh(bvh::load(path)?, s, c);
        Ok(())
    })
}

/// Loads BVH text from `len` bytes at `data`; `name` (may be NULL) names it in messages.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_PARSE_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_bvh_load_memory(
    data: *const u8,
    len: usize,
    name: *const c_char,
    skeleton: *mut *mut pw_skeleton,
    clip: *mut *mut pw_clip,
) -> pw_status {
    entry!(|| {
        let (s, c) = (out_ptr(skeleton, "skeleton")?, out_ptr(clip, "clip")?);
        let bytes = slice(data, len, "data")?;
        from_bvh(bvh::parse(bytes, name_or(name, "memory")?)?, s, c);
        Ok(())
    })
}

/// Saves `clip` on `skeleton` as BVH, baked at `rate` Hz from 0 to the clip's
/// duration. A skeleton loaded from BVH keeps its End Sites.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_BONE_COUNT_MISMATCH`,
/// `PW_INVALID_SAMPLE_RATE`, `PW_NON_FINITE`, `PW_TOO_LARGE`, `PW_IO_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_bvh_save_clip(
    path: *const c_char,
    skeleton: *const pw_skeleton,
    clip: *const pw_clip,
    rate: f32,
) -> pw_status {
    entry!(|| {
        let path = c_str(path, "path")?;
        let s = borrow(skeleton, "skeleton")?;
        let c = borrow(clip, "clip")?;
        bvh::save(Path::new(path), s, c, 0.0, c.duration(), rate)?;
        Ok(())
    })
}

/// Saves a warp read from `source` (a `pw_source`) as BVH, baked over `window`
/// (its `rate` Hz from `start` to `end` seconds, both written), so it opens in
/// Blender or any BVH viewer.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (path not UTF-8, or `source`),
/// `PW_INVALID_SAMPLE_RATE`, `PW_NON_FINITE`, `PW_INVALID_WINDOW` for `end <= start`,
/// `PW_TOO_LARGE`, `PW_IO_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_bvh_save_warping(
    path: *const c_char,
    skeleton: *const pw_skeleton,
    warping: *const pw_warping,
    source: u32,
    window: *const pw_sample_window,
) -> pw_status {
    entry!(|| {
        let path = c_str(path, "path")?;
        let s = borrow(skeleton, "skeleton")?;
        let w = borrow(warping, "warping")?;
        let source = super::source(source)?;
        let m = motion::WarpingMotion { warp: w, source };
        let w = read(window, "window")?;
        bvh::save(Path::new(path), s, &m, w.start, w.end, w.rate)?;
        Ok(())
    })
}

/// Loads skin 0 of a `.gltf` (external or embedded buffers) or `.glb` file as
/// a skeleton, and one animation as a clip: by `animation` name, or when
/// `animation` is NULL by `index`. LINEAR keys are kept; STEP and CUBICSPLINE
/// are resampled to LINEAR keys (see the Rust docs of `posewarp::io::gltf`).
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_IO_ERROR`, `PW_PARSE_ERROR`,
/// `PW_UNKNOWN_NAME`, `PW_INDEX_OUT_OF_RANGE` (animation index).
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_load_file(
    path: *const c_char,
    animation: *const c_char,
    index: usize,
    skeleton: *mut *mut pw_skeleton,
    clip: *mut *mut pw_clip,
) -> pw_status {
    entry!(|| {
        let (s, c) = (out_ptr(skeleton, "skeleton")?, out_ptr(clip, "clip")?);
        let path = c_str(path, "path")?;
        let m = gltf::load(path, animation_ref(animation, index)?)?;
        write_pair(s, c, m.skeleton, m.clip);
        Ok(())
    })
}

/// Loads glTF from `len` bytes at `data` (a `.glb`, or a `.gltf` whose
/// buffers are embedded); `name` (may be NULL) names it in messages.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_PARSE_ERROR` (an external
/// buffer too), `PW_UNKNOWN_NAME`, `PW_INDEX_OUT_OF_RANGE` (animation index).
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_load_memory(
    data: *const u8,
    len: usize,
    name: *const c_char,
    animation: *const c_char,
    index: usize,
    skeleton: *mut *mut pw_skeleton,
    clip: *mut *mut pw_clip,
) -> pw_status {
    entry!(|| {
        let (s, c) = (out_ptr(skeleton, "skeleton")?, out_ptr(clip, "clip")?);
        let bytes = slice(data, len, "data")?;
        let m = gltf::parse(bytes, name_or(name, "memory")?, None, animation_ref(animation, index)?)?;
        write_pair(s, c, m.skeleton, m.clip);
        Ok(())
    })
}

/// Number of animations in a glTF file. Errors: `PW_NULL_POINTER`,
/// `PW_INVALID_ARGUMENT`, `PW_IO_ERROR`, `PW_PARSE_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_animation_count(path: *const c_char, out: *mut usize) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        let names = gltf::load_animation_names(c_str(path, "path")?)?;
        write_out(out, names.len());
        Ok(())
    })
}

/// The name of animation `index` of a glTF file (empty when unnamed), copied
/// NUL-terminated into `buf` (`len` bytes); `needed` gets its size in bytes
/// with the NUL. `buf` NULL with `len` 0 asks the size only.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT`, `PW_IO_ERROR`, `PW_PARSE_ERROR`,
/// `PW_INDEX_OUT_OF_RANGE`, `PW_BUFFER_TOO_SMALL`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_animation_name(
    path: *const c_char,
    index: usize,
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        out_ptr(needed, "needed")?;
        let names = gltf::load_animation_names(c_str(path, "path")?)?;
        let name = names.get(index).ok_or(Error::IndexOutOfRange { what: "animation", index, len: names.len() })?;
        str_out(name, buf, len, needed)
    })
}

/// Bakes a live layer at fixed `weights` (one per pose), with the feet pass
/// after it when `feet` is not NULL (given the same weights, as
/// `pw_feet_apply_weights` takes them live), over `window` (`rate` Hz from `start` to `end` s) into a BVH file on `skeleton`:
/// the fixed walk, to open in Blender.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (path not UTF-8),
/// `PW_COUNT_MISMATCH` (weights), `PW_BONE_COUNT_MISMATCH`, `PW_INVALID_SAMPLE_RATE`,
/// `PW_NON_FINITE`, `PW_INVALID_WINDOW`, `PW_IO_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_bvh_save_layer(
    path: *const c_char,
    skeleton: *const pw_skeleton,
    layer: *const super::layer::pw_layer,
    weights: *const f32,
    weight_count: usize,
    feet: *const super::feet::pw_feet,
    window: *const pw_sample_window,
) -> pw_status {
    entry!(|| {
        let path = c_str(path, "path")?;
        let s = borrow(skeleton, "skeleton")?;
        let motion = layer_motion(layer, weights, weight_count, feet)?;
        let w = read(window, "window")?;
        bvh::save(Path::new(path), s, &motion, w.start, w.end, w.rate)?;
        Ok(())
    })
}

/// The path as UTF-8, refused unless it ends in `.glb` or `.gltf`.
fn gltf_path<'a>(path: *const c_char) -> FfiResult<&'a str> {
    let p = c_str(path, "path")?;
    match gltf_export::Container::of(Path::new(p)) {
        Some(_) => Ok(p),
        None => Err(FfiError::Invalid(format!("path {p:?} does not end in .glb or .gltf"))),
    }
}

/// Writes `motion` as glTF to `path` (checked by [`gltf_path`]), the animation named after the file.
fn save_gltf(
    path: &str,
    skeleton: &Skeleton,
    motion: &dyn motion::Motion,
    (start, end, rate): (f32, f32, f32),
) -> FfiResult<()> {
    let p = Path::new(path);
    let name = p.file_stem().and_then(|s| s.to_str()).unwrap_or("posewarp");
    Ok(gltf_export::save(p, skeleton, motion, start, end, rate, name)?)
}

/// A layer at `weights` (one per pose) with the feet pass when `feet` is not NULL, as a motion to bake.
fn layer_motion<'a>(
    layer: *const super::layer::pw_layer,
    weights: *const f32,
    weight_count: usize,
    feet: *const super::feet::pw_feet,
) -> FfiResult<motion::LayerMotion<'a>> {
    let l = borrow(layer, "layer")?;
    let w = slice(weights, weight_count, "weights")?;
    if w.len() != l.pose_count() {
        return Err(Error::CountMismatch { what: "pose weights", expected: l.pose_count(), found: w.len() }.into());
    }
    let f = if feet.is_null() { None } else { Some(borrow(feet, "feet")?) };
    Ok(motion::LayerMotion { layer: l, weights: w, feet: f })
}

/// Saves `clip` on `skeleton` as glTF 2.0, `.glb` or `.gltf` by the path's
/// extension (the skeleton as a skin, one LINEAR animation), baked at `rate`
/// Hz from 0 to the clip's duration: Blender, three.js and engines import it.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (path not UTF-8 or not
/// `.glb`/`.gltf`), `PW_BONE_COUNT_MISMATCH`, `PW_INVALID_SAMPLE_RATE`, `PW_NON_FINITE`,
/// `PW_TOO_LARGE`, `PW_IO_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_save_clip(
    path: *const c_char,
    skeleton: *const pw_skeleton,
    clip: *const pw_clip,
    rate: f32,
) -> pw_status {
    entry!(|| {
        let path = gltf_path(path)?;
        let s = borrow(skeleton, "skeleton")?;
        let c = borrow(clip, "clip")?;
        save_gltf(path, s, c, (0.0, c.duration(), rate))
    })
}

/// Saves a warp read from `source` (a `pw_source`) as glTF 2.0 (`.glb` or
/// `.gltf`), baked over `window` (`rate` Hz from `start` to `end` seconds).
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (path, or `source`),
/// `PW_INVALID_SAMPLE_RATE`, `PW_NON_FINITE`, `PW_INVALID_WINDOW` for `end <= start`,
/// `PW_TOO_LARGE`, `PW_IO_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_save_warping(
    path: *const c_char,
    skeleton: *const pw_skeleton,
    warping: *const pw_warping,
    source: u32,
    window: *const pw_sample_window,
) -> pw_status {
    entry!(|| {
        let path = gltf_path(path)?;
        let s = borrow(skeleton, "skeleton")?;
        let w = borrow(warping, "warping")?;
        let source = super::source(source)?;
        let win = read(window, "window")?;
        save_gltf(path, s, &motion::WarpingMotion { warp: w, source }, (win.start, win.end, win.rate))
    })
}

/// Bakes a live layer at fixed `weights` (one per pose), with the feet pass
/// after it when `feet` is not NULL, over `window` (`rate` Hz from `start` to
/// `end` seconds) into a glTF 2.0 file (`.glb` or `.gltf`) on `skeleton`.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (path), `PW_COUNT_MISMATCH`
/// (weights), `PW_BONE_COUNT_MISMATCH`, `PW_INVALID_SAMPLE_RATE`, `PW_NON_FINITE`,
/// `PW_INVALID_WINDOW`, `PW_IO_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
pub extern "C" fn pw_gltf_save_layer(
    path: *const c_char,
    skeleton: *const pw_skeleton,
    layer: *const super::layer::pw_layer,
    weights: *const f32,
    weight_count: usize,
    feet: *const super::feet::pw_feet,
    window: *const pw_sample_window,
) -> pw_status {
    entry!(|| {
        let path = gltf_path(path)?;
        let s = borrow(skeleton, "skeleton")?;
        let motion = layer_motion(layer, weights, weight_count, feet)?;
        let w = read(window, "window")?;
        save_gltf(path, s, &motion, (w.start, w.end, w.rate))
    })
}

/// Bakes a live layer at fixed `weights` (one per pose), with the feet pass
/// after it when `feet` is not NULL, over `window`, into the user's own glTF:
/// the document at `source` is written to `path` with everything in it kept
/// (meshes, materials, skins, node names, other animations: its JSON text
/// and its binary chunk's bytes unchanged) and the bake added as a new
/// animation called `name`. `skeleton`'s bones are matched by name to the
/// joints of the document's skin 0 (load the walk with
/// `pw_gltf_load_file` from the same file, or bring a skeleton of the same
/// joint names). The container stays the source's (`.glb` to `.glb`,
/// `.gltf` to `.gltf`); a `.gltf` whose buffers or images are files beside
/// it must be written into its own folder. `source` may equal `path`: the
/// file is replaced whole (a temporary renamed over it), or not at all.
///
/// Errors: `PW_NULL_POINTER`, `PW_INVALID_ARGUMENT` (paths not UTF-8, `path`
/// not `.glb`/`.gltf`, `name` already an animation of the document),
/// `PW_COUNT_MISMATCH` (weights), `PW_BONE_COUNT_MISMATCH`,
/// `PW_UNMATCHED_BONES` (a bone with no joint of its name),
/// `PW_INVALID_SAMPLE_RATE`, `PW_NON_FINITE`, `PW_INVALID_WINDOW`,
/// `PW_TOO_LARGE`, `PW_IO_ERROR` (also: `path` of the other container, or
/// out of the folder of the files a `.gltf` refers to), `PW_PARSE_ERROR`.
#[cfg(feature = "io")]
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn pw_gltf_save_layer_into(
    source: *const c_char,
    path: *const c_char,
    name: *const c_char,
    skeleton: *const pw_skeleton,
    layer: *const super::layer::pw_layer,
    weights: *const f32,
    weight_count: usize,
    feet: *const super::feet::pw_feet,
    window: *const pw_sample_window,
) -> pw_status {
    entry!(|| {
        let source = c_str(source, "source")?;
        let path = gltf_path(path)?;
        let name = c_str(name, "name")?;
        let s = borrow(skeleton, "skeleton")?;
        let motion = layer_motion(layer, weights, weight_count, feet)?;
        let w = read(window, "window")?;
        let (skin, skin_nodes) = gltf::load_skin(source)?;
        let nodes = gltf_insert::nodes_by_name(s, &skin, &skin_nodes)?;
        let bake = gltf_insert::Bake {
            skeleton: s,
            nodes: &nodes,
            motion: &motion,
            start: w.start,
            end: w.end,
            rate: w.rate,
            name,
        };
        gltf_insert::save_into(source, path, &bake)?;
        Ok(())
    })
}
