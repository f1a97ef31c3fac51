//! glTF 2.0 export (issue 16): the built-in walk, a CMU capture and a warp,
//! written as .glb and .gltf, read back by our loader and by assimp (an
//! independent reader), every joint rotation within 1e-4 rad.

use crate::common;
use crate::data;

use common::angle_between;
use data::{assimp_json, scratch};
use glam::{Quat, Vec3};
use posewarp::io::bvh;
use posewarp::io::gltf::{self, AnimationRef};
use posewarp::io::gltf_export::{self, Container};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::Motion;
use posewarp::skeleton::Skeleton;
use posewarp::{Clip, Error, builtin};

/// Every bone's rotation of `motion` at `t`.
fn sample(motion: &dyn Motion, t: f32) -> (Vec<Quat>, Vec<Option<Vec3>>) {
    let n = motion.bone_count();
    let (mut r, mut p) = (vec![Quat::IDENTITY; n], vec![None; n]);
    motion.sample(t, &mut r, &mut p).unwrap();
    (r, p)
}

/// Writes, re-reads with our loader (same joints, same rotations at every
/// frame) and returns the file.
fn round_trip(skel: &Skeleton, motion: &dyn Motion, end: f32, rate: f32, file: &std::path::Path) {
    gltf_export::save(file, skel, motion, 0.0, end, rate, "test").unwrap();
    let back = gltf::load(file, AnimationRef::Index(0)).unwrap();
    assert_eq!(back.skeleton.names(), skel.names(), "{}: joint names", file.display());
    assert_eq!(back.skeleton.parents(), skel.parents());
    let frames = (end * rate).round() as usize;
    let mut worst = 0.0f32;
    for k in 0..=frames {
        let t = k as f32 / rate;
        let (want, pos) = sample(motion, t);
        for b in 0..skel.bone_count() {
            worst = worst.max(angle_between(back.clip.rotation(b, t).unwrap(), want[b]));
            if let Some(p) = pos[b] {
                let got = back.clip.position(b, t).unwrap().unwrap_or(skel.offsets()[b]);
                assert!((got - p).length() < 1e-3 * p.length().max(1.0), "{}: bone {b} at {t}", file.display());
            }
        }
    }
    assert!(worst < 1e-4, "{}: our loader reads {worst} rad off", file.display());
}

/// assimp's rotation keys of every channel, by node name, against `motion`.
fn assimp_agrees(skel: &Skeleton, motion: &dyn Motion, rate: f32, file: &std::path::Path, dir: &std::path::Path) {
    let a = assimp_json(file, dir);
    let channels = a["animations"][0]["channels"].as_array().expect("assimp read an animation");
    let f = |v: &serde_json::Value| v.as_f64().unwrap() as f32;
    let ticks = a["animations"][0]["tickspersecond"].as_f64().unwrap_or(1.0) as f32;
    let mut compared = 0;
    let mut worst = 0.0f32;
    for ch in channels {
        let name = ch["name"].as_str().unwrap();
        let Some(b) = skel.find(name) else { continue };
        for key in ch["rotationkeys"].as_array().unwrap() {
            let t = f(&key[0]) / if ticks > 0.0 { ticks } else { 1.0 };
            let q = key[1].as_array().unwrap();
            let theirs = Quat::from_xyzw(f(&q[1]), f(&q[2]), f(&q[3]), f(&q[0]));
            let (ours, _) = sample(motion, t);
            worst = worst.max(angle_between(theirs, ours[b]));
            compared += 1;
        }
    }
    assert!(compared >= skel.bone_count() * (rate as usize), "assimp gave only {compared} keys");
    assert!(worst < 1e-4, "{}: assimp reads {worst} rad off", file.display());
}

#[test]
fn the_built_in_walk_round_trips_in_both_containers() {
    let dir = scratch("gltf-export-walk");
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    for ext in ["glb", "gltf"] {
        let file = dir.join(format!("walk.{ext}"));
        round_trip(&skel, &walk, walk.duration(), 30.0, &file);
        assimp_agrees(&skel, &walk, 30.0, &file, &dir);
    }
    let bytes = std::fs::read(dir.join("walk.glb")).unwrap();
    assert_eq!(&bytes[..4], b"glTF");
    assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize, bytes.len());
}

#[test]
fn a_cmu_capture_and_a_warp_round_trip() {
    let dir = scratch("gltf-export-cmu");
    let b = bvh::load(data::bvh("01_01.bvh")).unwrap();
    let clip = b.clip.range(0.0, 3.0).unwrap();
    let file = dir.join("01_01.glb");
    round_trip(&b.skeleton, &clip, clip.duration(), 60.0, &file);
    assimp_agrees(&b.skeleton, &clip, 60.0, &file, &dir);
    // a warp: the live layer of the built-in walk under the crouch, baked
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let motion = posewarp::motion::LayerMotion { layer: &layer, weights: &[1.0], feet: None };
    let file = dir.join("crouch.gltf");
    round_trip(&skel, &motion, 2.2, 30.0, &file);
    assimp_agrees(&skel, &motion, 30.0, &file, &dir);
}

#[test]
fn bad_exports_are_refused() {
    let dir = scratch("gltf-export-bad");
    let (skel, walk) = (builtin::skeleton(), builtin::walk());
    let e = gltf_export::save(dir.join("walk.fbx"), &skel, &walk, 0.0, 1.0, 30.0, "x").unwrap_err();
    assert!(matches!(e, Error::Io { .. }), "{e}");
    let short = Clip::pose(&[Quat::IDENTITY; 3]).unwrap();
    let e = gltf_export::write(&skel, &short, 0.0, 1.0, 30.0, "x", Container::Glb).unwrap_err();
    assert!(matches!(e, Error::BoneCountMismatch { .. }), "{e}");
    for (s, e, r) in [(0.0, 1.0, 0.0), (0.0, f32::NAN, 30.0), (1.0, 0.5, 30.0)] {
        assert!(gltf_export::write(&skel, &walk, s, e, r, "x", Container::Glb).is_err(), "{s} {e} {r}");
    }
    let e = gltf_export::write(&skel, &walk, 0.0, 1e5, 1000.0, "x", Container::Glb).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. } | Error::InvalidWindow { .. }), "{e}");
    // names that need escaping survive
    let names: Vec<String> = skel.names().iter().map(|n| format!("{n} \"q\" \\ é")).collect();
    let odd = Skeleton::new(names.clone(), skel.parents().to_vec(), skel.offsets().to_vec()).unwrap();
    let file = dir.join("odd.glb");
    gltf_export::save(&file, &odd, &walk, 0.0, 1.0, 30.0, "a \"b\"").unwrap();
    assert_eq!(gltf::load(&file, AnimationRef::Index(0)).unwrap().skeleton.names(), &names[..]);
}
