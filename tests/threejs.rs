//! three.js opens what posewarp writes (#30, 2): our glTF export of a live
//! layer (the built-in walk under the crouch, the feet pass after) loaded
//! with three.js's `GLTFLoader` in headless Chromium and played with its
//! `AnimationMixer`; every bone's world position at a set of times compared
//! with our forward kinematics: within 1 mm, each bone's direction within
//! 1e-3 rad. A deliberately wrong export (one thigh turned half a turn) is
//! shown failing the same comparison.

use posewarp::builtin;
use posewarp::feet::{Feet, FeetConfig, Leg};
use posewarp::io::gltf_export;
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::{LayerMotion, Motion};

use crate::common::Flipped;
use crate::common::threejs::{compare, our_joints, read};

/// The export's rate, and the frames asked for (between frames three.js
/// slerps the file's keys, which the live motion is not: the tool's test
/// in the CLI compares with our own reading of the file).
const RATE: f32 = 30.0;
const FRAMES: [usize; 7] = [0, 3, 7, 12, 17, 24, 31];

#[test]
fn three_js_plays_our_gltf_at_our_joint_positions() {
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::default())
        .unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let motion = LayerMotion { layer: &layer, weights: &[0.8], feet: Some(&feet) };
    let flipped = Flipped(&motion, skel.find("thigh_l").unwrap());
    let dir = std::env::temp_dir().join(format!("posewarp_threejs_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let end = 31.0 / RATE;
    let save = |name: &str, m: &dyn Motion| {
        let path = dir.join(name);
        gltf_export::save(&path, &skel, m, 0.0, end, RATE, "crouch walk").unwrap();
        path
    };
    let (good, bad) = (save("good.glb", &motion), save("bad.glb", &flipped));
    let on_frames: Vec<f32> = FRAMES.iter().map(|&f| f as f32 / RATE).collect();
    let ours = our_joints(&skel, &motion, &on_frames);
    let (names, theirs) = read(&good, None, &on_frames, None);
    assert_eq!(names, ["crouch walk"]);
    let (far, turn) = compare(&skel, &ours, &theirs);
    eprintln!("three.js: joints within {far:.2e} m and {turn:.2e} rad of ours");
    assert!(far <= 1e-3 && turn <= 1e-3, "three.js's joints {far} m and {turn} rad from ours");
    // the wrong export is seen as wrong
    let (far, turn) = compare(&skel, &ours, &read(&bad, None, &on_frames, None).1);
    eprintln!("three.js, one thigh flipped: {far:.3} m and {turn:.3} rad");
    assert!(far > 0.1 && turn > 0.5, "a flipped thigh passes ({far} m, {turn} rad)");
    std::fs::remove_dir_all(&dir).ok();
}
