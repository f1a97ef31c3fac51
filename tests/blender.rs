//! Blender opens what posewarp writes (#30, 1): our BVH and glTF exports of
//! a live layer (the built-in walk under the crouch, the feet pass after)
//! imported by Blender's own importers (Debian's blender, headless), every
//! bone's head read at a set of frames and compared with our forward
//! kinematics: within 1 mm, and each bone's direction within 1e-3 rad. A
//! deliberately wrong export (one thigh's rotation turned half a turn) is
//! shown failing the same comparison.

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::{Quat, Vec3};
use posewarp::feet::{Feet, FeetConfig, Leg};
use posewarp::io::{bvh, gltf_export};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::{LayerMotion, Motion};
use posewarp::skeleton::ModelTransform;
use posewarp::{Skeleton, builtin};

const RATE: f32 = 30.0;
const FRAMES: [usize; 6] = [0, 3, 7, 12, 20, 31];

/// Blender, or a failure saying what is missing (never a silent skip).
fn blender() -> PathBuf {
    let found = std::env::var_os("PATH")
        .and_then(|p| std::env::split_paths(&p).map(|d| d.join("blender")).find(|b| b.is_file()));
    found.unwrap_or_else(|| panic!("blender is missing: install Debian's blender (scripts/test.sh does)"))
}

/// Blender's bone heads at [`FRAMES`] for `file`, in Blender's Z-up world.
fn blender_heads(file: &Path) -> Vec<std::collections::HashMap<String, Vec3>> {
    let out = file.with_extension("json");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/blender/joints.py");
    let frames: Vec<String> = FRAMES.iter().map(|f| f.to_string()).collect();
    let run = Command::new(blender())
        .args(["-b", "--factory-startup", "-noaudio", "--python-exit-code", "1", "--python"])
        .arg(&script)
        .arg("--")
        .arg(file)
        .arg(&out)
        .arg(RATE.to_string())
        .arg(frames.join(","))
        .output()
        .expect("blender runs");
    assert!(
        run.status.success(),
        "blender failed on {}:\n{}\n{}",
        file.display(),
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&out).expect("blender wrote the joints");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    FRAMES
        .iter()
        .map(|f| {
            v["frames"][f.to_string()]
                .as_object()
                .unwrap()
                .iter()
                .map(|(name, p)| {
                    let a = p.as_array().unwrap();
                    let c = |i: usize| a[i].as_f64().unwrap() as f32;
                    (name.clone(), Vec3::new(c(0), c(1), c(2)))
                })
                .collect()
        })
        .collect()
}

/// Our joints at [`FRAMES`] by forward kinematics of `motion`, in Blender's
/// axes (posewarp is Y-up, Blender Z-up: x, y, z -> x, -z, y).
fn our_joints(skel: &Skeleton, motion: &dyn Motion) -> Vec<Vec<Vec3>> {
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
fn compare(skel: &Skeleton, ours: &[Vec<Vec3>], theirs: &[std::collections::HashMap<String, Vec3>]) -> (f32, f32) {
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
                    turn = turn.max(a.angle_between(c));
                }
            }
        }
    }
    (far, turn)
}

/// The motion with one thigh turned half a turn about its x axis.
struct Flipped<'a>(&'a dyn Motion, usize);
impl Motion for Flipped<'_> {
    fn bone_count(&self) -> usize {
        self.0.bone_count()
    }
    fn sample(&self, t: f32, r: &mut [Quat], tr: &mut [Option<Vec3>]) -> posewarp::Result<()> {
        self.0.sample(t, r, tr)?;
        r[self.1] *= Quat::from_rotation_x(std::f32::consts::PI);
        Ok(())
    }
}

#[test]
fn blender_opens_our_bvh_and_gltf_at_our_joint_positions() {
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::default())
        .unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let motion = LayerMotion { layer: &layer, weights: &[0.8], feet: Some(&feet) };
    let thigh = skel.find("thigh_l").unwrap();
    let flipped = Flipped(&motion, thigh);
    let dir = std::env::temp_dir().join(format!("posewarp_blender_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let end = 31.0 / RATE;
    let ours = our_joints(&skel, &motion);
    for (kind, good, bad) in [("BVH", "good.bvh", "bad.bvh"), ("glTF", "good.glb", "bad.glb")] {
        let save = |path: &Path, m: &dyn Motion| {
            if kind == "BVH" {
                bvh::save(path, &skel, m, 0.0, end, RATE).unwrap();
            } else {
                gltf_export::save(path, &skel, m, 0.0, end, RATE, "crouch walk").unwrap();
            }
        };
        save(&dir.join(good), &motion);
        save(&dir.join(bad), &flipped);
        let (far, turn) = compare(&skel, &ours, &blender_heads(&dir.join(good)));
        eprintln!("{kind}: Blender's joints within {:.2e} m and {:.2e} rad of ours", far, turn);
        assert!(far <= 1e-3 && turn <= 1e-3, "{kind}: Blender's joints {far} m and {turn} rad from ours");
        // the wrong export is seen as wrong
        let (far, turn) = compare(&skel, &ours, &blender_heads(&dir.join(bad)));
        eprintln!("{kind}, one thigh flipped: {:.3} m and {:.3} rad", far, turn);
        assert!(far > 0.1 && turn > 0.5, "{kind}: a flipped thigh passes ({far} m, {turn} rad)");
    }
    std::fs::remove_dir_all(&dir).ok();
}
