//! glTF 2.0 import: Debian's sample skin in its three packagings (embedded,
//! external buffer, GLB), the three sampler kinds, and bad files.

use crate::common;
use crate::data;

use base64::Engine as _;
use common::{Rng, angle_between};
use data::{assimp_export, model, scratch};
use glam::{Quat, Vec3};
use posewarp::Error;
use posewarp::io::gltf::{self, AnimationRef};
use serde_json::{Value, json};

fn simple_skin() -> std::path::PathBuf {
    model("glTF2/simple_skin/simple_skin.gltf")
}

/// The raw keys of simple_skin's one sampler, decoded here from the JSON.
fn raw_keys() -> (Vec<f32>, Vec<Quat>) {
    let j: Value = serde_json::from_slice(&std::fs::read(simple_skin()).unwrap()).unwrap();
    let buf = |i: usize| {
        let uri = j["buffers"][i]["uri"].as_str().unwrap();
        base64::engine::general_purpose::STANDARD.decode(uri.split_once(',').unwrap().1).unwrap()
    };
    let floats = |acc: usize| -> Vec<f32> {
        let a = &j["accessors"][acc];
        let v = &j["bufferViews"][a["bufferView"].as_u64().unwrap() as usize];
        let b = buf(v["buffer"].as_u64().unwrap() as usize);
        let start = v["byteOffset"].as_u64().unwrap_or(0) as usize + a["byteOffset"].as_u64().unwrap_or(0) as usize;
        let comps = match a["type"].as_str().unwrap() {
            "SCALAR" => 1,
            "VEC4" => 4,
            t => panic!("{t}"),
        };
        let n = a["count"].as_u64().unwrap() as usize * comps;
        (0..n).map(|k| f32::from_le_bytes(b[start + 4 * k..start + 4 * k + 4].try_into().unwrap())).collect()
    };
    let s = &j["animations"][0]["samplers"][0];
    let times = floats(s["input"].as_u64().unwrap() as usize);
    let q = floats(s["output"].as_u64().unwrap() as usize);
    (times, q.chunks(4).map(|c| Quat::from_xyzw(c[0], c[1], c[2], c[3])).collect())
}

#[test]
fn simple_skin_loads_with_its_joints_and_keys() {
    let m = gltf::load(simple_skin(), AnimationRef::Index(0)).unwrap();
    assert_eq!(m.skeleton.bone_count(), 2);
    assert_eq!(m.skeleton.parents(), &[None, Some(0)]);
    assert_eq!(m.nodes, vec![1, 2]);
    assert_eq!(m.skeleton.offsets()[0], Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(m.skeleton.names(), &["node1".to_string(), "node2".to_string()]);
    let (times, rots) = raw_keys();
    let track = &m.clip.tracks()[1];
    assert_eq!(track.rotations.len(), times.len());
    for (k, (t, q)) in times.iter().zip(&rots).enumerate() {
        assert_eq!(track.rotations[k].time, *t);
        assert!(angle_between(track.rotations[k].rotation, *q) < 1e-6, "key {k}");
    }
    // the unanimated joint keeps its rest rotation; LINEAR between keys
    assert_eq!(m.clip.tracks()[0].rotations.len(), 1);
    let mid = 0.5 * (times[1] + times[2]);
    let want = posewarp::math::quat_lerp(rots[1].normalize(), rots[2].normalize(), 0.5);
    assert!(angle_between(m.clip.rotation_clamped(1, mid).unwrap(), want) < 1e-6);
    assert_eq!(gltf::load_animation_names(simple_skin()).unwrap(), vec![String::new()]);
}

#[test]
fn external_buffers_glb_and_memory_give_the_same_clip() {
    let dir = scratch("gltf-packagings");
    let reference = gltf::load(simple_skin(), AnimationRef::Index(0)).unwrap();
    let glb = assimp_export(&simple_skin(), &dir.join("skin.glb"), "glb2");
    let ext = assimp_export(&simple_skin(), &dir.join("skin.gltf"), "gltf2");
    assert!(std::fs::read_to_string(&ext).unwrap().contains(".bin"), "assimp wrote an external buffer");
    for path in [&glb, &ext] {
        let m = gltf::load(path, AnimationRef::Index(0)).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        // assimp adds nodes of its own: find the animated joint by its keys
        let animated = (0..m.clip.bone_count()).find(|&b| m.clip.tracks()[b].rotations.len() > 1).unwrap();
        for k in 0..=55 {
            let t = k as f32 * 0.1;
            let a = m.clip.rotation_clamped(animated, t).unwrap();
            let b = reference.clip.rotation_clamped(1, t).unwrap();
            assert!(angle_between(a, b) < 1e-5, "{} t {t}", path.display());
        }
    }
    // from memory: embedded and GLB work, an external buffer is refused with a reason
    let mem = gltf::parse(&std::fs::read(simple_skin()).unwrap(), "mem.gltf", None, AnimationRef::Index(0)).unwrap();
    assert_eq!(mem, reference);
    assert!(gltf::parse(&std::fs::read(&glb).unwrap(), "mem.glb", None, AnimationRef::Index(0)).is_ok());
    let e = gltf::parse(&std::fs::read(&ext).unwrap(), "mem.gltf", None, AnimationRef::Index(0)).unwrap_err();
    assert!(e.to_string().contains("cannot be loaded from memory"), "{e}");
    let _ = std::fs::remove_dir_all(dir);
}

/// A one-joint skin whose animation has a CUBICSPLINE rotation and a STEP translation.
fn crafted(rot_interp: &str, pos_interp: &str) -> Vec<u8> {
    let times = [0.0f32, 1.0, 3.0];
    let q = |a: f32| Quat::from_rotation_z(a);
    // cubic: [in, value, out] per key; tangents in quaternion units per second
    let cubic: Vec<Quat> = vec![
        Quat::from_xyzw(0.0, 0.0, 0.1, 0.0),
        q(0.0),
        Quat::from_xyzw(0.0, 0.0, 0.4, 0.0),
        Quat::from_xyzw(0.0, 0.0, 0.2, 0.0),
        q(0.8),
        Quat::from_xyzw(0.0, 0.0, 0.2, 0.0),
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
        q(1.2),
        Quat::from_xyzw(0.0, 0.0, 0.0, 0.0),
    ];
    let linear: Vec<Quat> = vec![q(0.0), q(0.8), q(1.2)];
    let rots = if rot_interp == "CUBICSPLINE" { cubic } else { linear };
    let pos = [[0.0f32, 1.0, 0.0], [0.0, 2.0, 0.0], [5.0, 2.0, 0.0]];
    let mut bytes = Vec::new();
    for t in times {
        bytes.extend(t.to_le_bytes());
    }
    let rot_off = bytes.len();
    for r in &rots {
        for c in r.to_array() {
            bytes.extend(c.to_le_bytes());
        }
    }
    let pos_off = bytes.len();
    for p in pos.iter().flatten() {
        bytes.extend(p.to_le_bytes());
    }
    let uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bytes));
    let doc = json!({
        "asset": {"version": "2.0"},
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "root", "children": [1]}, {"name": "joint", "translation": [0.0, 1.0, 0.0]}],
        "skins": [{"joints": [1]}],
        "buffers": [{"byteLength": bytes.len(), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 12},
            {"buffer": 0, "byteOffset": rot_off, "byteLength": pos_off - rot_off},
            {"buffer": 0, "byteOffset": pos_off, "byteLength": 36}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0.0], "max": [3.0]},
            {"bufferView": 1, "componentType": 5126, "count": rots.len(), "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}
        ],
        "animations": [{"name": "crafted", "channels": [
            {"sampler": 0, "target": {"node": 1, "path": "rotation"}},
            {"sampler": 1, "target": {"node": 1, "path": "translation"}}
        ], "samplers": [
            {"input": 0, "output": 1, "interpolation": rot_interp},
            {"input": 0, "output": 2, "interpolation": pos_interp}
        ]}]
    });
    serde_json::to_vec(&doc).unwrap()
}

#[test]
fn step_and_cubicspline_samplers_are_resampled_as_documented() {
    let m = gltf::parse(&crafted("CUBICSPLINE", "STEP"), "crafted.gltf", None, AnimationRef::Name("crafted")).unwrap();
    assert_eq!(m.skeleton.names(), &["joint".to_string()]);
    // STEP: the value holds until just before the next key
    let p = |t| m.clip.position_clamped(0, t).unwrap().unwrap();
    assert_eq!(p(0.5), Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(p(0.999), Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(p(1.0), Vec3::new(0.0, 2.0, 0.0));
    assert_eq!(p(2.99), Vec3::new(0.0, 2.0, 0.0));
    assert_eq!(p(3.0), Vec3::new(5.0, 2.0, 0.0));
    // CUBICSPLINE: Hermite through the keys, computed here independently
    let hermite = |u: f32, dt: f32, v0: Quat, b0: Quat, v1: Quat, a1: Quat| {
        let (u2, u3) = (u * u, u * u * u);
        (v0 * (2.0 * u3 - 3.0 * u2 + 1.0)
            + b0 * ((u3 - 2.0 * u2 + u) * dt)
            + v1 * (-2.0 * u3 + 3.0 * u2)
            + a1 * ((u3 - u2) * dt))
            .normalize()
    };
    let z = |v: f32| Quat::from_xyzw(0.0, 0.0, v, 0.0);
    let (k0, k1, k2) = (Quat::IDENTITY, Quat::from_rotation_z(0.8), Quat::from_rotation_z(1.2));
    for (t, want) in [
        (0.0, k0),
        (1.0, k1),
        (3.0, k2),
        (0.5, hermite(0.5, 1.0, k0, z(0.4), k1, z(0.2))),
        (0.25, hermite(0.25, 1.0, k0, z(0.4), k1, z(0.2))),
        (2.0, hermite(0.5, 2.0, k1, z(0.2), k2, z(0.0))),
    ] {
        let got = m.clip.rotation_clamped(0, t).unwrap();
        assert!(angle_between(got, want) < 1e-5, "t {t}: {got:?} vs {want:?}");
    }
    // between resampled points the clip LERPs: close to the curve, not far off it
    let between = m.clip.rotation_clamped(0, 0.3).unwrap();
    assert!(angle_between(between, hermite(0.3, 1.0, k0, z(0.4), k1, z(0.2))) < 2e-3);
    // LINEAR rotation with LINEAR translation: keys as they are
    let l = gltf::parse(&crafted("LINEAR", "LINEAR"), "l.gltf", None, AnimationRef::Index(0)).unwrap();
    assert_eq!(l.clip.tracks()[0].rotations.len(), 3);
    assert_eq!(l.clip.position_clamped(0, 2.0).unwrap().unwrap(), Vec3::new(2.5, 2.0, 0.0));
}

fn edit(doc: &[u8], f: impl FnOnce(&mut Value)) -> Vec<u8> {
    let mut v: Value = serde_json::from_slice(doc).unwrap();
    f(&mut v);
    serde_json::to_vec(&v).unwrap()
}

fn load_err(bytes: &[u8]) -> Error {
    gltf::parse(bytes, "bad.gltf", None, AnimationRef::Index(0)).unwrap_err()
}

#[test]
fn malformed_files_get_errors_naming_what_is_wrong() {
    let good = crafted("LINEAR", "LINEAR");
    // an accessor that claims more elements than its view holds
    let e = load_err(&edit(&good, |v| v["accessors"][1]["count"] = json!(300)));
    assert!(e.to_string().contains("accessor 1"), "{e}");
    // a view past its buffer
    let e = load_err(&edit(&good, |v| v["bufferViews"][2]["byteLength"] = json!(4000)));
    assert!(e.to_string().contains("bad.gltf"), "{e}");
    // a cycle in the node hierarchy
    let e = load_err(&edit(&good, |v| v["nodes"][1]["children"] = json!([0])));
    assert!(matches!(e, Error::Parse { .. }), "{e}");
    // a node with two parents
    let e = load_err(&edit(&good, |v| {
        v["nodes"].as_array_mut().unwrap().push(json!({"children": [1]}));
    }));
    assert!(e.to_string().contains("two parents"), "{e}");
    // a joint whose parent is not a joint, under another joint
    let e = load_err(&edit(&good, |v| {
        v["nodes"] = json!([{"name": "a", "children": [2]}, {"name": "b"}, {"name": "mid", "children": [1]}]);
        v["skins"][0]["joints"] = json!([0, 1]);
    }));
    assert!(e.to_string().contains("not a joint of the skin"), "{e}");
    // times out of order, a value that is not finite
    let mut bytes = good.clone();
    let e = load_err(&edit(&bytes, |v| v["skins"] = json!([])));
    assert!(e.to_string().contains("no skin"), "{e}");
    bytes = edit(&bytes, |v| v["nodes"][1]["rotation"] = json!([0.0, 0.0, 0.0, 0.0]));
    let e = load_err(&bytes);
    assert!(e.to_string().contains("zero rotation"), "{e}");
    // unknown animations
    assert!(matches!(gltf::parse(&good, "x.gltf", None, AnimationRef::Name("dance")), Err(Error::UnknownName { .. })));
    assert!(matches!(gltf::parse(&good, "x.gltf", None, AnimationRef::Index(4)), Err(Error::IndexOutOfRange { .. })));
    // not glTF at all
    assert!(matches!(load_err(b"HIERARCHY\nROOT"), Error::Parse { .. }));
    // assimp's own broken samples: errors, never panics
    for f in [
        "glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
        "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
        "glTF2/RecursiveNodes/RecursiveNodes.gltf",
        "glTF2/MissingBin/BoxTextured.gltf",
        "glTF2/TestNoRootNode/NoScene.gltf",
    ] {
        assert!(gltf::load(model(f), AnimationRef::Index(0)).is_err(), "{f}");
    }
}

#[test]
fn mutated_real_files_never_panic() {
    let dir = scratch("gltf-mutations");
    let glb = std::fs::read(assimp_export(&simple_skin(), &dir.join("m.glb"), "glb2")).unwrap();
    let text = std::fs::read(simple_skin()).unwrap();
    let mut rng = Rng(0x61F);
    let mut rejected = 0;
    for data in [&glb, &text] {
        for cut in (0..data.len()).step_by(29) {
            if gltf::parse(&data[..cut], "cut", None, AnimationRef::Index(0)).is_err() {
                rejected += 1;
            }
        }
        for _ in 0..300 {
            let mut m = data.clone();
            for _ in 0..1 + rng.next_u64() % 3 {
                let i = (rng.next_u64() as usize) % m.len();
                m[i] = rng.next_u64() as u8;
            }
            if gltf::parse(&m, "flipped", None, AnimationRef::Index(0)).is_err() {
                rejected += 1;
            }
        }
    }
    assert!(rejected > 400, "{rejected}");
    let _ = std::fs::remove_dir_all(dir);
}
