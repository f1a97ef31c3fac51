//! Writing motion: BVH or glTF by the output's extension, never over an
//! existing file without `--force`.

use std::path::Path;

use glam::{Quat, Vec3};
use posewarp::io::bvh;
use posewarp::io::{gltf_export, gltf_insert};
use posewarp::motion::Motion;
use posewarp::skeleton::Skeleton;

use crate::CliError;

/// Fails when `path` exists and `force` is off.
pub fn check_new(path: &Path, force: bool) -> Result<(), CliError> {
    if path.exists() && !force {
        return Err(CliError::input(format!("{} exists: give --force to overwrite it", path.display())));
    }
    Ok(())
}

/// Writes `motion` from 0 to `end` seconds at `rate` Hz to `path`: `.bvh`,
/// `.glb` or `.gltf`.
pub fn save(
    path: &Path,
    skeleton: &Skeleton,
    motion: &dyn Motion,
    end: f32,
    rate: f32,
    force: bool,
) -> Result<(), CliError> {
    check_new(path, force)?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let r = match ext.as_str() {
        "bvh" => bvh::save(path, skeleton, motion, 0.0, end, rate),
        "glb" | "gltf" => {
            let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or("posewarp");
            gltf_export::save(path, skeleton, motion, 0.0, end, rate, name)
        }
        _ => return Err(CliError::usage(format!("{}: the output must end in .bvh, .glb or .gltf", path.display()))),
    };
    // the library's errors name the file already
    r.map_err(|e| CliError::input(e.to_string()))
}

/// Whether `a` and `b` are glTF files of one container (both `.glb`, or both `.gltf`).
pub fn same_container(a: &Path, b: &Path) -> bool {
    let c = gltf_export::Container::of(a);
    c.is_some() && c == gltf_export::Container::of(b)
}

/// Writes the document `source` again to `path` with `motion` (bone `b` on
/// node `nodes[b]`) baked from 0 to `end` seconds at `rate` Hz, added as
/// the animation `name`; everything else in the document kept.
#[allow(clippy::too_many_arguments)]
pub fn save_into(
    source: &Path,
    path: &Path,
    skeleton: &Skeleton,
    nodes: &[usize],
    motion: &dyn Motion,
    end: f32,
    rate: f32,
    name: &str,
    force: bool,
) -> Result<(), CliError> {
    check_new(path, force)?;
    let bake = gltf_insert::Bake { skeleton, nodes, motion, start: 0.0, end, rate, name };
    gltf_insert::save_into(source, path, &bake).map_err(|e| CliError::input(e.to_string()))
}

/// A motion from a function of time: rotations into the first buffer,
/// translations (where animated) into the second.
pub struct FnMotion<F: Fn(f32, &mut [Quat], &mut [Option<Vec3>]) -> posewarp::Result<()>> {
    /// Bones.
    pub bones: usize,
    /// The function.
    pub f: F,
}

impl<F: Fn(f32, &mut [Quat], &mut [Option<Vec3>]) -> posewarp::Result<()>> Motion for FnMotion<F> {
    fn bone_count(&self) -> usize {
        self.bones
    }
    fn sample(&self, time: f32, rotations: &mut [Quat], translations: &mut [Option<Vec3>]) -> posewarp::Result<()> {
        (self.f)(time, rotations, translations)
    }
}
