//! Reading motion: `builtin:NAME`, BVH and glTF files, poses at a time or a
//! frame, and bone matching by name between skeletons.

use std::path::{Path, PathBuf};

use glam::Quat;
use posewarp::io::{bvh, gltf};
use posewarp::skeleton::Skeleton;
use posewarp::{Clip, builtin};

use crate::CliError;

/// A clip, its skeleton and the rate its frames come at.
pub struct Motion {
    /// Where it came from, for messages.
    pub name: String,
    /// The skeleton.
    pub skeleton: Skeleton,
    /// The keys.
    pub clip: Clip,
    /// Frames per second of the source (a BVH's frame time; 30 for the others).
    pub rate: f32,
    /// The glTF animations of the file, if it is one.
    pub animations: Vec<String>,
    /// For a glTF file: where it is and the node of each bone, so a warp
    /// can go back into it.
    pub gltf: Option<GltfSource>,
}

/// The glTF document a motion was read from.
pub struct GltfSource {
    /// The file.
    pub path: PathBuf,
    /// The document's node for each bone.
    pub nodes: Vec<usize>,
    /// The animation read (its name, or `#N` for an unnamed one).
    pub animation: String,
}

/// Loads `spec`: `builtin:walk` (and the other built-ins), `FILE.bvh`, or
/// `FILE.gltf` / `FILE.glb`, optionally `#ANIMATION` (a name or an index).
pub fn motion(spec: &str) -> Result<Motion, CliError> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        let clip = builtin::clip(name).map_err(|e| CliError::input(format!("{spec}: {e}")))?;
        return Ok(Motion {
            name: spec.into(),
            skeleton: builtin::skeleton(),
            clip,
            rate: 30.0,
            animations: vec![],
            gltf: None,
        });
    }
    let (path, anim) = match spec.rsplit_once('#') {
        Some((p, a)) if is_gltf(Path::new(p)) => (PathBuf::from(p), Some(a)),
        _ => (PathBuf::from(spec), None),
    };
    if !path.exists() {
        return Err(CliError::input(format!("{}: no such file", path.display())));
    }
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    match ext.as_str() {
        "bvh" => {
            let b = bvh::load(&path).map_err(|e| CliError::input(e.to_string()))?;
            let rate = if b.frame_time > 0.0 { 1.0 / b.frame_time } else { 30.0 };
            Ok(Motion { name: spec.into(), skeleton: b.skeleton, clip: b.clip, rate, animations: vec![], gltf: None })
        }
        "gltf" | "glb" => {
            let names = gltf::load_animation_names(&path).map_err(|e| CliError::input(e.to_string()))?;
            let which = match anim {
                None => gltf::AnimationRef::Index(0),
                Some(a) => match a.parse::<usize>() {
                    Ok(i) => gltf::AnimationRef::Index(i),
                    Err(_) => gltf::AnimationRef::Name(a),
                },
            };
            let g = gltf::load(&path, which).map_err(|e| match e {
                // these name the file themselves
                posewarp::Error::Parse { .. } | posewarp::Error::Io { .. } => CliError::input(e.to_string()),
                _ => CliError::input(format!(
                    "{}: {e} (its animations: {})",
                    path.display(),
                    if names.is_empty() { "none".to_string() } else { names.join(", ") }
                )),
            })?;
            let index = match which {
                gltf::AnimationRef::Index(i) => i,
                gltf::AnimationRef::Name(a) => names.iter().position(|n| n == a).unwrap_or(0),
            };
            let animation = match names.get(index) {
                Some(n) if !n.is_empty() => n.clone(),
                _ => format!("#{index}"),
            };
            let source = GltfSource { path: path.clone(), nodes: g.nodes, animation };
            Ok(Motion {
                name: spec.into(),
                skeleton: g.skeleton,
                clip: g.clip,
                rate: 30.0,
                animations: names,
                gltf: Some(source),
            })
        }
        _ => Err(CliError::input(format!("{}: not a .bvh, .gltf or .glb file (nor builtin:NAME)", path.display()))),
    }
}

fn is_gltf(p: &Path) -> bool {
    matches!(p.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref(), Some("gltf" | "glb"))
}

/// A pose: `builtin:NAME`, or `FILE@TIME` (seconds) or `FILE#FRAME` (for
/// BVH; a glTF file's `#` names its animation, so give it `@TIME`), or a
/// file read at its first frame.
pub fn pose(spec: &str) -> Result<(Motion, Clip), CliError> {
    if spec.starts_with("builtin:") {
        let m = motion(spec)?;
        let p = m.clip.pose_at(0.0).map_err(|e| CliError::input(format!("{spec}: {e}")))?;
        return Ok((m, p));
    }
    // a file whose own name holds an @ is that file (give FILE@TIME to read it at a time)
    let (file, time) = match spec.rsplit_once('@') {
        Some((f, t)) if !Path::new(spec).exists() => {
            let t: f32 = t.parse().map_err(|_| CliError::usage(format!("{spec}: the time after @ is not a number")))?;
            (f.to_string(), Some(t))
        }
        _ => (spec.to_string(), None),
    };
    let (file, frame) = match file.rsplit_once('#') {
        Some((f, k)) if !is_gltf(Path::new(f)) => {
            let k: usize =
                k.parse().map_err(|_| CliError::usage(format!("{spec}: the frame after # is not a whole number")))?;
            (f.to_string(), Some(k))
        }
        _ => (file, None),
    };
    let m = motion(&file)?;
    let t = match (time, frame) {
        (Some(t), _) => t,
        (None, Some(k)) => k as f32 / m.rate,
        (None, None) => 0.0,
    };
    if !(t.is_finite() && t >= 0.0 && t <= m.clip.duration() + 1e-4) {
        return Err(CliError::input(format!(
            "{spec}: time {t} s is outside the clip (0 to {:.3} s)",
            m.clip.duration()
        )));
    }
    let p = m.clip.pose_at(t).map_err(|e| CliError::input(format!("{spec}: {e}")))?;
    Ok((m, p))
}

/// `pose` (on `from`) as a pose on `to`, matched by bone name (exactly,
/// then ignoring case and a `prefix:`), with each bone's weight: 1 where the
/// pose has the bone, 0 where it does not (that bone keeps the walk's motion).
/// Returns the pose, the weights and the names of `to`'s unmatched bones.
/// Fails when no bone matches.
pub fn match_pose(pose: &Clip, from: &Skeleton, to: &Skeleton) -> Result<(Clip, Vec<f32>, Vec<String>), CliError> {
    let plain = |s: &str| s.rsplit(':').next().unwrap_or(s).to_ascii_lowercase();
    let mut rot = Vec::with_capacity(to.bone_count());
    let (mut weights, mut missing) = (Vec::new(), Vec::new());
    for name in to.names() {
        let found = from.find(name).or_else(|| from.names().iter().position(|n| plain(n) == plain(name)));
        match found {
            Some(i) => {
                rot.push(pose.rotation(i, 0.0).map_err(|e| CliError::input(e.to_string()))?);
                weights.push(1.0);
            }
            None => {
                rot.push(Quat::IDENTITY);
                weights.push(0.0);
                missing.push(name.clone());
            }
        }
    }
    if missing.len() == to.bone_count() {
        return Err(CliError::input(format!(
            "the pose matches no bone of the walk by name (walk: {}; pose: {})",
            list(to.names()),
            list(from.names())
        )));
    }
    let clip = Clip::pose(&rot).map_err(|e| CliError::input(e.to_string()))?;
    Ok((clip, weights, missing))
}

/// Up to eight names, then a count.
pub fn list(names: &[String]) -> String {
    if names.len() <= 8 { names.join(", ") } else { format!("{}, ... ({} in all)", names[..8].join(", "), names.len()) }
}
