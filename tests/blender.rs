//! Blender opens what posewarp writes (#30, 1): our BVH and glTF exports of
//! a live layer (the built-in walk under the crouch, the feet pass after)
//! imported by Blender's own importers (Debian's blender, headless), every
//! bone's head read at a set of frames and compared with our forward
//! kinematics: within 1 mm, and each bone's direction within 1e-3 rad. A
//! deliberately wrong export (one thigh's rotation turned half a turn) is
//! shown failing the same comparison.

use std::path::Path;

use posewarp::builtin;
use posewarp::feet::{Feet, FeetConfig, Leg};
use posewarp::io::{bvh, gltf_export};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::{LayerMotion, Motion};

use crate::common::Flipped;
use crate::common::blender::{RATE, blender_heads, compare, our_joints};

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
