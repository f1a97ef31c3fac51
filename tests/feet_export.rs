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

#[test]
fn an_export_runs_the_live_pass_at_every_weight() {
    // (#25, 6) the exporters ran the pass at the first pose's weight only: at
    // weights [0, 1] no pass at all, and feet with a 2-pose layer's footing
    // refused the single weight. One code path now: the live call.
    use glam::{Quat, Vec3};
    use posewarp::motion::Motion;
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let poses = [builtin::clip("sad").unwrap(), builtin::clip("crouch").unwrap()];
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&poses[0], &poses[1]], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let n = skel.bone_count();
    for weights in [[0.0f32, 1.0], [0.3, 0.7], [1.0, 0.0]] {
        let motion = LayerMotion { layer: &layer, weights: &weights, feet: Some(&feet) };
        let mut ctx = feet.context().unwrap();
        for k in 0..40 {
            let t = k as f32 * 0.037;
            let (mut baked, mut translations) = (vec![Quat::IDENTITY; n], vec![None; n]);
            motion.sample(t, &mut baked, &mut translations).unwrap();
            let mut live = vec![Quat::IDENTITY; n];
            layer.evaluate(t, &weights, None, &mut live).unwrap();
            let mut root: Vec3 = walk.position(0, t).unwrap().unwrap();
            feet.apply_in(&mut ctx, t, &weights, &mut live, &mut root).unwrap();
            assert_eq!(baked, live, "weights {weights:?} at {t}: the export is not the live pass");
            assert_eq!(translations[0], Some(root), "weights {weights:?} at {t}: the root");
        }
    }
}
