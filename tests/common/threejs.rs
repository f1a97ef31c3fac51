//! three.js as a test's reader of our glTF (#30, 2): npm's `three` (pinned
//! in tests/threejs/package.json, installed by scripts/test.sh) in Debian's
//! headless Chromium, on tests/threejs/joints.html. Shared by the core's
//! suite and the CLI's tests.

#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use glam::{Quat, Vec3};

/// One time's reading: every named node's world position, and each skinned
/// mesh's bounds (min, max) as the skin deforms it.
pub struct Reading {
    /// Named nodes' world positions (three.js is Y-up, as posewarp is) and rotations.
    pub joints: HashMap<String, (Vec3, Quat)>,
    /// Each skinned mesh's deformed vertices' bounds.
    pub skinned: Vec<(Vec3, Vec3)>,
}

fn dir() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    [root.join("tests/threejs"), root.join("../tests/threejs")]
        .into_iter()
        .find(|p| p.join("joints.html").is_file())
        .expect("tests/threejs/joints.html")
}

/// Chromium, or a failure saying what is missing (never a silent skip).
pub fn chromium() -> PathBuf {
    let found = std::env::var_os("PATH").and_then(|p| {
        std::env::split_paths(&p).flat_map(|d| [d.join("chromium"), d.join("chromium-browser")]).find(|b| b.is_file())
    });
    found.unwrap_or_else(|| panic!("chromium is missing: install Debian's chromium (scripts/test.sh does)"))
}

fn three() {
    let module = dir().join("node_modules/three/build/three.module.js");
    assert!(
        module.is_file(),
        "three.js is missing: {} (run `npm ci --prefix tests/threejs`; scripts/test.sh does)",
        module.display()
    );
}

fn url(p: &Path) -> String {
    let p = p.canonicalize().expect("the file exists");
    format!("file://{}", p.display())
}

/// Runs the page on `glb`, playing `clip` (the first animation where
/// `None`), at `times`; with `shot`, also writes a 640x480 picture of the
/// skinned scene at the first time there. Returns the animations' names and
/// the readings.
pub fn read(glb: &Path, clip: Option<&str>, times: &[f32], shot: Option<&Path>) -> (Vec<String>, Vec<Reading>) {
    three();
    let times: Vec<String> = times.iter().map(|t| format!("{t}")).collect();
    let mut page = format!("{}?glb={}&times={}", url(&dir().join("joints.html")), url(glb), times.join(","));
    if let Some(clip) = clip {
        page.push_str("&clip=");
        page.push_str(clip);
    }
    let profile = std::env::temp_dir()
        .join(format!("posewarp_chromium_{}_{}", std::process::id(), glb.display()).replace('/', "_"));
    let mut cmd = Command::new(chromium());
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu-sandbox",
        "--allow-file-access-from-files",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--virtual-time-budget=20000",
        "--hide-scrollbars",
    ])
    .arg(format!("--user-data-dir={}", profile.display()));
    if let Some(shot) = shot {
        page.push_str("&shot=1");
        cmd.arg("--window-size=640,480").arg(format!("--screenshot={}", shot.display()));
        let run = Command::new(cmd.get_program()).args(cmd.get_args()).arg(&page).output().expect("chromium runs");
        assert!(run.status.success(), "chromium's screenshot failed:\n{}", String::from_utf8_lossy(&run.stderr));
    }
    let run = cmd.arg("--dump-dom").arg(&page).output().expect("chromium runs");
    std::fs::remove_dir_all(&profile).ok();
    let dom = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "chromium failed on {page}:\n{}", String::from_utf8_lossy(&run.stderr));
    let json = dom
        .split_once("<pre id=\"out\">")
        .and_then(|(_, rest)| rest.split_once("</pre>"))
        .map(|(j, _)| j.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))
        .unwrap_or_else(|| panic!("the page wrote no result:\n{dom}"));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));
    assert!(v["ok"].as_bool() == Some(true), "three.js failed on {}: {}", glb.display(), v["error"]);
    let vec = |a: &serde_json::Value| {
        let c = |i: usize| a[i].as_f64().unwrap() as f32;
        Vec3::new(c(0), c(1), c(2))
    };
    let names = v["animations"].as_array().unwrap().iter().map(|n| n.as_str().unwrap().to_string()).collect();
    let readings = v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| Reading {
            joints: f["joints"]
                .as_object()
                .unwrap()
                .iter()
                .map(|(n, p)| {
                    let c = |i: usize| p[i].as_f64().unwrap() as f32;
                    (n.clone(), (vec(p), Quat::from_xyzw(c(3), c(4), c(5), c(6))))
                })
                .collect(),
            skinned: f["skinned"].as_array().unwrap().iter().map(|b| (vec(&b[0]), vec(&b[1]))).collect(),
        })
        .collect();
    (names, readings)
}

/// Our joints at `times` by forward kinematics of `motion` (Y-up, as
/// three.js): each bone's position and rotation in the model's space.
pub fn our_joints(
    skel: &posewarp::Skeleton,
    motion: &dyn posewarp::motion::Motion,
    times: &[f32],
) -> Vec<Vec<(Vec3, Quat)>> {
    use posewarp::skeleton::ModelTransform;
    let n = skel.bone_count();
    let (mut rot, mut tr) = (vec![Quat::IDENTITY; n], vec![None; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut j = vec![Vec3::ZERO; n];
    times
        .iter()
        .map(|&t| {
            motion.sample(t, &mut rot, &mut tr).unwrap();
            skel.joint_positions_from(&rot, tr[0], &mut scratch, &mut j).unwrap();
            scratch.iter().map(|m| (m.position, m.rotation)).collect()
        })
        .collect()
}

/// The largest distance and angle (rad: each bone's direction from its
/// parent, and its rotation) between three.js's joints and ours, over every
/// time and every bone of `skel`.
pub fn compare(skel: &posewarp::Skeleton, ours: &[Vec<(Vec3, Quat)>], theirs: &[Reading]) -> (f32, f32) {
    let (mut far, mut turn) = (0.0f32, 0.0f32);
    for (o, t) in ours.iter().zip(theirs) {
        let at = |b: usize| {
            let name = skel.names()[b].as_str();
            *t.joints.get(name).unwrap_or_else(|| panic!("three.js has no node {name}: {:?}", t.joints.keys()))
        };
        for b in 0..skel.bone_count() {
            far = far.max((at(b).0 - o[b].0).length());
            let (q, r) = (at(b).1.as_dquat(), o[b].1.as_dquat());
            turn = turn.max((2.0 * (q.conjugate() * r).xyz().length().atan2((q.dot(r)).abs())) as f32);
            if let Some(parent) = skel.parents()[b] {
                let (a, c) = (at(b).0 - at(parent).0, o[b].0 - o[parent].0);
                if a.length() > 1e-4 && c.length() > 1e-4 {
                    turn = turn.max(super::blender::direction_angle(a, c));
                }
            }
        }
    }
    (far, turn)
}
