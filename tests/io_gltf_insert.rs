//! Into the user's own glTF (#30, 3): a warp written back into the document
//! its walk came from, with the document's meshes, materials, skins, names,
//! extras and other animations intact and the new animation added; nothing
//! else changes (the JSON compared apart from what was added, the binary
//! chunk byte for byte up to its old end). On a skinned, multi-animation
//! character the test makes and on Debian's glTF skin sample; three.js plays
//! the added animation and the mesh deforms where our forward kinematics
//! puts it.

use std::path::{Path, PathBuf};

use glam::{Mat4, Quat, Vec3};
use posewarp::io::gltf::{self, AnimationRef};
use posewarp::io::gltf_insert::{Bake, insert, save_into};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::{LayerMotion, Motion};
use posewarp::skeleton::ModelTransform;
use posewarp::{Error, Skeleton, builtin};
use serde_json::{Value, json};

use crate::common::Flipped;
use crate::common::{blender, threejs};

const RATE: f32 = 30.0;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("posewarp_insert_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rest_positions(skel: &Skeleton) -> Vec<Vec3> {
    let mut p = vec![Vec3::ZERO; skel.bone_count()];
    for b in 0..skel.bone_count() {
        p[b] = skel.parents()[b].map_or(Vec3::ZERO, |q| p[q]) + skel.offsets()[b];
    }
    p
}

/// A character as a user brings one: the built-in skeleton with a skinned
/// body (a box along every bone, bound to the bone's parent), a material, a
/// mesh node and a lamp node beside the armature, extras, and two
/// animations ("Walk", the built-in walk at 30 Hz, and "Crouch", the crouch
/// held for a second).
fn character() -> Vec<u8> {
    let skel = builtin::skeleton();
    let n = skel.bone_count();
    let rest = rest_positions(&skel);
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors) = (Vec::<Value>::new(), Vec::<Value>::new());
    let mut push = |bin: &mut Vec<u8>, bytes: Vec<u8>, acc: Value| -> usize {
        let offset = bin.len();
        bin.extend_from_slice(&bytes);
        while bin.len() % 4 != 0 {
            bin.push(0);
        }
        views.push(json!({"buffer": 0, "byteOffset": offset, "byteLength": bytes.len()}));
        let mut acc = acc;
        acc["bufferView"] = json!(views.len() - 1);
        accessors.push(acc);
        accessors.len() - 1
    };
    let f32s = |v: &[f32]| v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>();
    // the body: 8 corners per bone with a parent, 12 triangles
    let (mut pos, mut normals, mut joints, mut weights, mut index) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::<u16>::new());
    for b in 0..n {
        let Some(p) = skel.parents()[b] else { continue };
        let (a, c) = (rest[p], rest[b]);
        let base = (pos.len() / 3) as u16;
        for k in 0..8 {
            let end = if k & 1 == 0 { a } else { c };
            let off = Vec3::new(if k & 2 == 0 { -0.02 } else { 0.02 }, 0.0, if k & 4 == 0 { -0.02 } else { 0.02 });
            pos.extend_from_slice(&(end + off).to_array());
            normals.extend_from_slice(&off.normalize().to_array());
            joints.extend_from_slice(&[p as u16, 0, 0, 0]);
            weights.extend_from_slice(&[1.0f32, 0.0, 0.0, 0.0]);
        }
        for tri in [
            [0, 1, 3],
            [0, 3, 2],
            [4, 7, 5],
            [4, 6, 7],
            [0, 5, 1],
            [0, 4, 5],
            [2, 3, 7],
            [2, 7, 6],
            [0, 2, 6],
            [0, 6, 4],
            [1, 5, 7],
            [1, 7, 3],
        ] {
            index.extend(tri.iter().map(|&i| base + i));
        }
    }
    let lo = (0..3).map(|i| pos.iter().skip(i).step_by(3).fold(f32::INFINITY, |m, &x| m.min(x))).collect::<Vec<_>>();
    let hi =
        (0..3).map(|i| pos.iter().skip(i).step_by(3).fold(f32::NEG_INFINITY, |m, &x| m.max(x))).collect::<Vec<_>>();
    let verts = pos.len() / 3;
    let pos_acc = push(
        &mut bin,
        f32s(&pos),
        json!({"componentType": 5126, "count": verts, "type": "VEC3", "min": lo, "max": hi}),
    );
    let j_acc = push(
        &mut bin,
        joints.iter().flat_map(|x| x.to_le_bytes()).collect(),
        json!({"componentType": 5123, "count": verts, "type": "VEC4"}),
    );
    let w_acc = push(&mut bin, f32s(&weights), json!({"componentType": 5126, "count": verts, "type": "VEC4"}));
    let n_acc = push(&mut bin, f32s(&normals), json!({"componentType": 5126, "count": verts, "type": "VEC3"}));
    let i_acc = push(
        &mut bin,
        index.iter().flat_map(|x| x.to_le_bytes()).collect(),
        json!({"componentType": 5123, "count": index.len(), "type": "SCALAR"}),
    );
    let ibm: Vec<f32> = rest.iter().flat_map(|p| Mat4::from_translation(*p).inverse().to_cols_array()).collect();
    let ibm_acc = push(&mut bin, f32s(&ibm), json!({"componentType": 5126, "count": n, "type": "MAT4"}));
    // the animations
    let mut animation = |name: &str, clip: &posewarp::Clip, frames: usize, bin: &mut Vec<u8>| -> Value {
        let times: Vec<f32> = (0..frames).map(|k| k as f32 / RATE).collect();
        let t_acc = push(
            bin,
            f32s(&times),
            json!({"componentType": 5126, "count": frames, "type": "SCALAR", "min": [0.0], "max": [times[frames - 1]]}),
        );
        let (mut samplers, mut channels) = (Vec::new(), Vec::new());
        let mut rot = vec![Quat::IDENTITY; n];
        let mut keys = vec![Vec::new(); n];
        let mut root = Vec::new();
        for &t in &times {
            clip.rotations(t.min(clip.duration()), &mut rot).unwrap();
            for (k, q) in keys.iter_mut().zip(&rot) {
                k.extend_from_slice(&q.to_array());
            }
            root.extend_from_slice(
                &clip.position(0, t.min(clip.duration())).unwrap().unwrap_or(skel.offsets()[0]).to_array(),
            );
        }
        for (b, k) in keys.iter().enumerate() {
            let a = push(bin, f32s(k), json!({"componentType": 5126, "count": frames, "type": "VEC4"}));
            samplers.push(json!({"input": t_acc, "output": a, "interpolation": "LINEAR"}));
            channels.push(json!({"sampler": samplers.len() - 1, "target": {"node": b, "path": "rotation"}}));
        }
        let a = push(bin, f32s(&root), json!({"componentType": 5126, "count": frames, "type": "VEC3"}));
        samplers.push(json!({"input": t_acc, "output": a, "interpolation": "LINEAR"}));
        channels.push(json!({"sampler": samplers.len() - 1, "target": {"node": 0, "path": "translation"}}));
        json!({"name": name, "samplers": samplers, "channels": channels, "extras": {"take": name}})
    };
    let walk = builtin::walk();
    let walk_anim = animation("Walk", &walk, (walk.duration() * RATE).round() as usize + 1, &mut bin);
    let crouch_anim = animation("Crouch", &builtin::clip("crouch").unwrap(), 31, &mut bin);
    let mut nodes: Vec<Value> = (0..n)
        .map(|b| {
            let children: Vec<usize> = (0..n).filter(|&c| skel.parents()[c] == Some(b)).collect();
            let mut node = json!({"name": skel.names()[b], "translation": skel.offsets()[b].to_array()});
            if !children.is_empty() {
                node["children"] = json!(children);
            }
            node
        })
        .collect();
    nodes.push(json!({"name": "Body", "mesh": 0, "skin": 0}));
    nodes.push(json!({"name": "Lamp", "translation": [1.0, 3.0, 2.0], "extras": {"watts": 60}}));
    let doc = json!({
        "asset": {"version": "2.0", "generator": "posewarp's tests, by hand", "extras": {"author": "test"}},
        "scene": 0,
        "scenes": [{"name": "Stage", "nodes": [0, n, n + 1]}],
        "nodes": nodes,
        "skins": [{"name": "Armature", "joints": (0..n).collect::<Vec<_>>(), "inverseBindMatrices": ibm_acc, "skeleton": 0}],
        "meshes": [{"name": "BodyMesh", "primitives": [{"attributes": {"POSITION": pos_acc, "NORMAL": n_acc, "JOINTS_0": j_acc, "WEIGHTS_0": w_acc}, "indices": i_acc, "material": 0}]}],
        "materials": [{"name": "Skin", "doubleSided": true, "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.55, 0.4, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.7}}],
        "animations": [walk_anim, crouch_anim],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": bin.len()}],
    });
    let mut text = serde_json::to_vec(&doc).unwrap();
    while text.len() % 4 != 0 {
        text.push(b' ');
    }
    let mut out = b"glTF".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&((28 + text.len() + bin.len()) as u32).to_le_bytes());
    out.extend_from_slice(&(text.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&text);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

/// A `.glb`'s or `.gltf`'s JSON and binary chunk.
fn parts(data: &[u8]) -> (Value, Vec<u8>) {
    if !data.starts_with(b"glTF") {
        return (serde_json::from_slice(data).unwrap(), Vec::new());
    }
    let len = u32::from_le_bytes(data[12..16].try_into().unwrap()) as usize;
    let json = serde_json::from_slice(&data[20..20 + len]).unwrap();
    let bin = data.get(28 + len..).map_or(Vec::new(), <[u8]>::to_vec);
    (json, bin)
}

/// Asserts that `after` is `before` with one animation added (and the
/// accessors, views and buffer it needs): every other value equal, the
/// binary chunk's old bytes the same. Returns the added animation.
fn only_added(before: &[u8], after: &[u8]) -> Value {
    let ((mut b, old_bin), (mut a, new_bin)) = (parts(before), parts(after));
    assert_eq!(&new_bin[..old_bin.len()], &old_bin[..], "the binary chunk's old bytes changed");
    let mut added = None;
    for key in ["animations", "accessors", "bufferViews", "buffers"] {
        let old = b[key].as_array().cloned().unwrap_or_default();
        let new = a[key].as_array_mut().unwrap_or_else(|| panic!("no {key} after"));
        assert!(new.len() >= old.len(), "{key} lost items");
        if key == "buffers" && new.len() == old.len() {
            // the binary chunk grew: only buffer 0's length differs
            let grown = new[0]["byteLength"].as_u64().unwrap();
            assert!(grown > old[0]["byteLength"].as_u64().unwrap());
            new[0]["byteLength"] = old[0]["byteLength"].clone();
        }
        let tail: Vec<Value> = new.drain(old.len()..).collect();
        if key == "animations" {
            assert_eq!(tail.len(), 1, "one animation added");
            added = tail.into_iter().next();
        }
        if old.is_empty() && b.get(key).is_none() {
            a.as_object_mut().unwrap().remove(key);
        }
        assert_eq!(a[key], b[key], "{key}: the document's own items changed");
    }
    for key in ["animations", "accessors", "bufferViews", "buffers"] {
        a.as_object_mut().unwrap().remove(key);
        b.as_object_mut().unwrap().remove(key);
    }
    assert_eq!(a, b, "the rest of the document changed");
    added.unwrap()
}

/// Each skinned vertex of the test's character where our forward
/// kinematics puts it (rigid: each box on one bone), as the bounds three.js reports.
fn our_bounds(skel: &Skeleton, motion: &dyn Motion, t: f32) -> (Vec3, Vec3) {
    let n = skel.bone_count();
    let rest = rest_positions(skel);
    let (mut rot, mut tr) = (vec![Quat::IDENTITY; n], vec![None; n]);
    let mut world = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut j = vec![Vec3::ZERO; n];
    motion.sample(t, &mut rot, &mut tr).unwrap();
    skel.joint_positions_from(&rot, tr[0], &mut world, &mut j).unwrap();
    let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
    for b in 0..n {
        let Some(p) = skel.parents()[b] else { continue };
        for k in 0..8 {
            let end = if k & 1 == 0 { rest[p] } else { rest[b] };
            let off = Vec3::new(if k & 2 == 0 { -0.02 } else { 0.02 }, 0.0, if k & 4 == 0 { -0.02 } else { 0.02 });
            let v = world[p].rotation * (end + off - rest[p]) + world[p].position;
            (lo, hi) = (lo.min(v), hi.max(v));
        }
    }
    (lo, hi)
}

fn warp_of(walk: &posewarp::Clip, pose: &posewarp::Clip) -> Layer {
    Layer::new(LiveWalk::new(walk).unwrap(), &[pose], LayerConfig::default()).unwrap()
}

#[test]
fn a_warp_goes_into_the_users_own_file_and_nothing_else_changes() {
    let d = scratch("character");
    let hero = d.join("hero.glb");
    std::fs::write(&hero, character()).unwrap();
    let walk = gltf::load(&hero, AnimationRef::Name("Walk")).unwrap();
    let crouch = gltf::load(&hero, AnimationRef::Name("Crouch")).unwrap().clip.pose_at(0.4).unwrap();
    let layer = warp_of(&walk.clip, &crouch);
    let motion = LayerMotion { layer: &layer, weights: &[1.0], feet: None };
    let end = walk.clip.duration();
    let bake = Bake {
        skeleton: &walk.skeleton,
        nodes: &walk.nodes,
        motion: &motion,
        start: 0.0,
        end,
        rate: RATE,
        name: "Crouched walk",
    };
    let out = d.join("out.glb");
    save_into(&hero, &out, &bake).unwrap();
    let (before, after) = (std::fs::read(&hero).unwrap(), std::fs::read(&out).unwrap());
    let added = only_added(&before, &after);
    assert_eq!(added["name"], "Crouched walk");
    assert_eq!(
        added["channels"].as_array().unwrap().len(),
        walk.skeleton.bone_count() + 1,
        "a rotation channel per bone, the root's translation"
    );
    // the document's own animations read as before, the new one as the motion
    for name in ["Walk", "Crouch"] {
        assert_eq!(
            gltf::load(&out, AnimationRef::Name(name)).unwrap(),
            gltf::load(&hero, AnimationRef::Name(name)).unwrap()
        );
    }
    let back = gltf::load(&out, AnimationRef::Name("Crouched walk")).unwrap();
    assert_eq!(back.skeleton, walk.skeleton);
    let (mut a, mut b) =
        (vec![Quat::IDENTITY; back.skeleton.bone_count()], vec![Quat::IDENTITY; back.skeleton.bone_count()]);
    let mut tr = vec![None; a.len()];
    let mut worst = 0.0f32;
    for k in 0..=(end * RATE) as usize {
        let t = k as f32 / RATE;
        back.clip.rotations(t, &mut a).unwrap();
        motion.sample(t, &mut b, &mut tr).unwrap();
        worst = a.iter().zip(&b).map(|(x, y)| crate::common::angle_between(*x, *y)).fold(worst, f32::max);
    }
    assert!(worst < 1e-5, "the added animation reads back {worst} rad off the motion");

    // three.js plays it: the joints and the skinned body where ours are
    let times: Vec<f32> = [0usize, 5, 11, 17, 24].iter().map(|&f| f as f32 / RATE).collect();
    let shot = std::env::var_os("POSEWARP_THREEJS_SHOT").map(PathBuf::from);
    let picture = shot.clone().unwrap_or_else(|| d.join("shot.png"));
    let (names, theirs) = threejs::read(&out, Some("Crouched walk"), &times, Some(&picture));
    assert_eq!(names, ["Walk", "Crouch", "Crouched walk"]);
    let (far, turn) = threejs::compare(&walk.skeleton, &threejs::our_joints(&walk.skeleton, &motion, &times), &theirs);
    eprintln!("three.js on the user's file: joints within {far:.2e} m and {turn:.2e} rad of ours");
    assert!(far <= 1e-3 && turn <= 1e-3, "{far} m, {turn} rad");
    let mut moved = 0.0f32;
    for (t, r) in times.iter().zip(&theirs) {
        assert_eq!(r.skinned.len(), 1, "one skinned mesh");
        let (lo, hi) = our_bounds(&walk.skeleton, &motion, *t);
        let off = (r.skinned[0].0 - lo).abs().max_element().max((r.skinned[0].1 - hi).abs().max_element());
        assert!(off <= 1e-3, "at {t} s the skinned body's bounds are {off} m from ours");
        moved = moved.max((r.skinned[0].0 - theirs[0].skinned[0].0).abs().max_element());
    }
    assert!(moved > 0.02, "the body does not deform ({moved} m)");
    // the picture is drawn (not one flat colour)
    let png = std::fs::read(&picture).expect("chromium wrote the screenshot");
    assert!(png.starts_with(b"\x89PNG") && png.len() > 8_000, "the screenshot is {} bytes", png.len());

    // and Blender: the added action's joints, and the body where ours is
    let (heads, boxes) = blender::blender_action(&out, "Crouched walk");
    let (far, turn) = blender::compare(&walk.skeleton, &blender::our_joints(&walk.skeleton, &motion), &heads);
    eprintln!("Blender on the user's file: joints within {far:.2e} m and {turn:.2e} rad of ours");
    assert!(far <= 1e-3 && turn <= 1e-3, "Blender: {far} m, {turn} rad");
    let mut spread = 0.0f32;
    for (f, b) in blender::FRAMES.iter().zip(&boxes) {
        assert_eq!(b.len(), 1, "Blender sees one skinned mesh");
        let (lo, hi) = our_bounds(&walk.skeleton, &motion, *f as f32 / blender::RATE);
        let (lo, hi) = (Vec3::new(lo.x, -hi.z, lo.y), Vec3::new(hi.x, -lo.z, hi.y)); // Y-up to Blender's Z-up
        let off = (b[0].0 - lo).abs().max_element().max((b[0].1 - hi).abs().max_element());
        assert!(off <= 1e-3, "Blender: at frame {f} the body's bounds are {off} m from ours");
        spread = spread.max((b[0].0 - boxes[0][0].0).abs().max_element());
    }
    assert!(spread > 0.02, "Blender: the body does not deform ({spread} m)");

    // a wrong bake is seen as wrong through the same path
    let thigh = walk.skeleton.find("thigh_l").unwrap();
    let flipped = Flipped(&motion, thigh);
    let bad = d.join("bad.glb");
    save_into(&hero, &bad, &Bake { motion: &flipped, ..bake }).unwrap();
    let (_, theirs) = threejs::read(&bad, Some("Crouched walk"), &times, None);
    let (far, _) = threejs::compare(&walk.skeleton, &threejs::our_joints(&walk.skeleton, &motion, &times), &theirs);
    assert!(far > 0.1, "a flipped thigh passes ({far} m)");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn a_warp_goes_into_debians_skin_sample() {
    // glTF's simple_skin (assimp-testmodels): a .gltf with its buffer inlined
    // as a data: URI, one unnamed animation of two joints, a skinned strip
    let sample = Path::new("/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf");
    assert!(
        sample.is_file(),
        "{} is missing: install Debian's assimp-testmodels (scripts/test.sh does)",
        sample.display()
    );
    let d = scratch("simple_skin");
    let walk = gltf::load(sample, AnimationRef::Index(0)).unwrap();
    let pose = walk.clip.pose_at(walk.clip.duration() * 0.5).unwrap();
    let layer = warp_of(&walk.clip, &pose);
    let motion = LayerMotion { layer: &layer, weights: &[0.7], feet: None };
    let end = walk.clip.duration();
    let bake = Bake {
        skeleton: &walk.skeleton,
        nodes: &walk.nodes,
        motion: &motion,
        start: 0.0,
        end,
        rate: RATE,
        name: "warped",
    };
    let out = d.join("out.gltf");
    save_into(sample, &out, &bake).unwrap();
    let (before, after) = (std::fs::read(sample).unwrap(), std::fs::read(&out).unwrap());
    let added = only_added(&before, &after);
    assert_eq!(added["name"], "warped");
    let buffers = |d: &[u8]| parts(d).0["buffers"].as_array().unwrap().len();
    assert_eq!(buffers(&after), buffers(&before) + 1, "a buffer of its own for the keys");
    let times: Vec<f32> = (0..5).map(|k| k as f32 * end / 4.0).map(|t| (t * RATE).round() / RATE).collect();
    let (names, theirs) = threejs::read(&out, Some("warped"), &times, None);
    assert_eq!(names.len(), 2);
    let (far, turn) = threejs::compare(&walk.skeleton, &threejs::our_joints(&walk.skeleton, &motion, &times), &theirs);
    eprintln!("three.js on simple_skin: joints within {far:.2e} and {turn:.2e} rad of ours");
    assert!(far <= 1e-3 && turn <= 1e-3, "{far}, {turn} rad");
    let spread =
        theirs.iter().map(|r| (r.skinned[0].1 - theirs[0].skinned[0].1).abs().max_element()).fold(0.0, f32::max);
    assert!(spread > 0.05, "the strip does not deform ({spread})");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn the_users_file_is_refused_clearly_and_never_damaged() {
    let d = scratch("refusals");
    let hero = d.join("hero.glb");
    let data = character();
    std::fs::write(&hero, &data).unwrap();
    let walk = gltf::load(&hero, AnimationRef::Name("Walk")).unwrap();
    let layer = warp_of(&walk.clip, &walk.clip.pose_at(0.3).unwrap());
    let motion = LayerMotion { layer: &layer, weights: &[1.0], feet: None };
    let bake = Bake {
        skeleton: &walk.skeleton,
        nodes: &walk.nodes,
        motion: &motion,
        start: 0.0,
        end: 1.0,
        rate: RATE,
        name: "Walk",
    };
    // a name the document has
    let e = insert(&data, "hero.glb", &bake).unwrap_err();
    assert!(matches!(&e, Error::InvalidName { name, .. } if name == "Walk"), "{e}");
    let bake = Bake { name: "new", ..bake };
    // a node past the document's, and a count that is not one per bone
    let mut nodes = walk.nodes.clone();
    nodes[3] = 999;
    assert!(matches!(
        insert(&data, "hero.glb", &Bake { nodes: &nodes, ..bake }),
        Err(Error::IndexOutOfRange { index: 999, .. })
    ));
    assert!(matches!(
        insert(&data, "hero.glb", &Bake { nodes: &nodes[1..], ..bake }),
        Err(Error::CountMismatch { .. })
    ));
    // another container: refused, and the file there is left as it was
    let other = d.join("out.gltf");
    std::fs::write(&other, b"mine").unwrap();
    let e = save_into(&hero, &other, &bake).unwrap_err();
    assert!(e.to_string().contains(".glb"), "{e}");
    assert_eq!(std::fs::read(&other).unwrap(), b"mine");
    // a failing bake (NaN time) leaves an existing output untouched
    let out = d.join("out.glb");
    std::fs::write(&out, b"old").unwrap();
    assert!(save_into(&hero, &out, &Bake { end: f32::NAN, ..bake }).is_err());
    assert_eq!(std::fs::read(&out).unwrap(), b"old");
    // a .gltf whose buffer is a file beside it goes into its own folder only
    let (mut json, bin) = parts(&data);
    json["buffers"][0]["uri"] = json!("hero.bin");
    let side = d.join("side");
    std::fs::create_dir_all(&side).unwrap();
    std::fs::write(side.join("hero.bin"), &bin).unwrap();
    std::fs::write(side.join("hero.gltf"), serde_json::to_vec(&json).unwrap()).unwrap();
    let e = save_into(side.join("hero.gltf"), d.join("elsewhere.gltf"), &bake).unwrap_err();
    assert!(e.to_string().contains("same folder"), "{e}");
    save_into(side.join("hero.gltf"), side.join("warped.gltf"), &bake).unwrap();
    let back = gltf::load(side.join("warped.gltf"), AnimationRef::Name("new")).unwrap();
    assert_eq!(back.skeleton, walk.skeleton);
    assert_eq!(gltf::load(side.join("warped.gltf"), AnimationRef::Name("Walk")).unwrap().clip, walk.clip);
    std::fs::remove_dir_all(&d).ok();
}
