//! Blender as a test's reader of our files (#30, 1): shared by the core's
//! suite (the library's writers) and the FFI crate's tests (the C ABI's).
//! Blender is Debian's, run headless on tests/blender/joints.py.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::{Quat, Vec3};
use posewarp::Skeleton;
use posewarp::motion::Motion;
use posewarp::skeleton::ModelTransform;

/// The frame rate the exports are written at.
pub const RATE: f32 = 30.0;
/// The frames (0-based samples at [`RATE`]) Blender is asked for.
pub const FRAMES: [usize; 6] = [0, 3, 7, 12, 20, 31];

/// Blender, or a failure saying what is missing (never a silent skip).
pub fn blender() -> PathBuf {
    let found = std::env::var_os("PATH")
        .and_then(|p| std::env::split_paths(&p).map(|d| d.join("blender")).find(|b| b.is_file()));
    found.unwrap_or_else(|| panic!("blender is missing: install Debian's blender (scripts/test.sh does)"))
}

/// Blender's bone heads at [`FRAMES`] for `file`, in Blender's Z-up world.
pub fn blender_heads(file: &Path) -> Heads {
    run(file, None).0
}

/// Bone heads by name, one map a frame.
pub type Heads = Vec<std::collections::HashMap<String, Vec3>>;
/// Each skinned mesh's bounds (min, max), one list a frame.
pub type Boxes = Vec<Vec<(Vec3, Vec3)>>;

/// The same with the glTF animation `action` played, and each skinned
/// mesh's deformed bounds (min, max) at each frame, Z-up.
pub fn blender_action(file: &Path, action: &str) -> (Heads, Boxes) {
    run(file, Some(action))
}

fn run(file: &Path, action: Option<&str>) -> (Heads, Boxes) {
    let out = file.with_extension("json");
    // (from the core's manifest directory, or the FFI crate's beside it)
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let script = [root.join("tests/blender/joints.py"), root.join("../tests/blender/joints.py")]
        .into_iter()
        .find(|p| p.is_file())
        .expect("tests/blender/joints.py");
    let frames: Vec<String> = FRAMES.iter().map(|f| f.to_string()).collect();
    let mut cmd = Command::new(blender());
    cmd.args(["-b", "--factory-startup", "-noaudio", "--python-exit-code", "1", "--python"])
        .arg(&script)
        .arg("--")
        .arg(file)
        .arg(&out)
        .arg(RATE.to_string())
        .arg(frames.join(","));
    if let Some(a) = action {
        cmd.arg(a);
    }
    let run = cmd.output().expect("blender runs");
    assert!(
        run.status.success(),
        "blender failed on {}:\n{}\n{}",
        file.display(),
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&out).expect("blender wrote the joints");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let vec = |p: &serde_json::Value| {
        let a = p.as_array().unwrap();
        let c = |i: usize| a[i].as_f64().unwrap() as f32;
        Vec3::new(c(0), c(1), c(2))
    };
    let heads = FRAMES
        .iter()
        .map(|f| {
            v["frames"][f.to_string()].as_object().unwrap().iter().map(|(name, p)| (name.clone(), vec(p))).collect()
        })
        .collect();
    let skinned = FRAMES
        .iter()
        .map(|f| {
            v["skinned"][f.to_string()]
                .as_array()
                .map_or(Vec::new(), |boxes| boxes.iter().map(|b| (vec(&b[0]), vec(&b[1]))).collect())
        })
        .collect();
    (heads, skinned)
}

/// Our joints at [`FRAMES`] by forward kinematics of `motion`, in Blender's
/// axes (posewarp is Y-up, Blender Z-up: x, y, z -> x, -z, y).
pub fn our_joints(skel: &Skeleton, motion: &dyn Motion) -> Vec<Vec<Vec3>> {
    let n = skel.bone_count();
    let (mut rot, mut tr) = (vec![Quat::IDENTITY; n], vec![None; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut j = vec![Vec3::ZERO; n];
    FRAMES
        .iter()
        .map(|&f| {
            motion.sample(f as f32 / RATE, &mut rot, &mut tr).unwrap();
            skel.joint_positions_from(&rot, tr[0], &mut scratch, &mut j).unwrap();
            j.iter().map(|p| Vec3::new(p.x, -p.z, p.y)).collect()
        })
        .collect()
}

/// The largest distance (m) and bone-direction angle (rad) between
/// Blender's heads and ours, over every frame and every bone of `skel`.
pub fn compare(skel: &Skeleton, ours: &[Vec<Vec3>], theirs: &[std::collections::HashMap<String, Vec3>]) -> (f32, f32) {
    let (mut far, mut turn) = (0.0f32, 0.0f32);
    for (o, t) in ours.iter().zip(theirs) {
        for b in 0..skel.bone_count() {
            let name = skel.names()[b].as_str();
            let p = *t.get(name).unwrap_or_else(|| panic!("Blender has no bone {name}: {:?}", t.keys()));
            far = far.max((p - o[b]).length());
            if let Some(parent) = skel.parents()[b] {
                let q = t[skel.names()[parent].as_str()];
                let (a, c) = (p - q, o[b] - o[parent]);
                if a.length() > 1e-4 && c.length() > 1e-4 {
                    turn = turn.max(direction_angle(a, c));
                }
            }
        }
    }
    (far, turn)
}

/// The angle between two directions, as atan2 of their cross and dot
/// products in f64: exact near zero, where f32 `acos` of a dot product
/// cannot resolve less than about 4e-4 rad.
pub fn direction_angle(a: glam::Vec3, b: glam::Vec3) -> f32 {
    let (a, b) = (a.as_dvec3(), b.as_dvec3());
    a.cross(b).length().atan2(a.dot(b)) as f32
}
