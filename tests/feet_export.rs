//! The crouched built-in walk, exported to BVH with the feet pass, stands on
//! the ground: checked on assimp's reading of the file (an independent
//! reader), against the same export without the pass (issue 13).

use crate::data;

use posewarp::builtin;
use posewarp::feet::{Feet, FeetConfig, Leg};
use posewarp::io::bvh;
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::LayerMotion;

#[test]
fn the_crouched_walk_exported_with_the_pass_stands_on_the_ground() {
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::thesis()).unwrap();
    let dir = data::scratch("feet-export");
    let rate = 60.0;
    let mut worst = [0.0f32; 2];
    for (k, with) in [None, Some(&feet)].into_iter().enumerate() {
        let path = dir.join(format!("crouch{k}.bvh"));
        bvh::save(&path, &skel, &LayerMotion { layer: &layer, weights: &[1.0], feet: with }, 0.0, 2.2, rate).unwrap();
        let a = data::assimp_json(&path, &dir);
        for frame in 0..(2.2 * rate) as usize {
            let t = frame as f32 / rate;
            let joints = data::assimp_joint_positions(&a, frame);
            for (l, leg) in legs.iter().enumerate() {
                let (c, target) = feet.target(l, t);
                if c >= 1.0 {
                    let ankle = joints[&skel.names()[leg.ankle]];
                    worst[k] = worst[k].max((ankle.y - target.y).abs());
                }
            }
        }
    }
    // planted ankles at the walk's planted height, as assimp reads the file
    // (the file's 6-decimal text and its Euler angles cost a little)
    assert!(worst[1] < 0.005, "with the pass: planted ankles {} m off the ground", worst[1]);
    assert!(worst[0] > 0.2, "without it the crouch floats: {} m", worst[0]);
    eprintln!(
        "crouched walk, planted ankle height off the ground in assimp's reading: {:.1} cm without the pass, {:.2} cm with it",
        100.0 * worst[0],
        100.0 * worst[1]
    );
    let _ = std::fs::remove_dir_all(dir);
}
