//! Values sanitised and formats read as they are written (issue 15): each
//! test here failed before its fix.

#[path = "../../tests/common/blender.rs"]
mod blender;
#[path = "../../tests/common/data.rs"]
mod data;

use std::ffi::c_char;
use std::ptr::{null, null_mut};

use base64::Engine as _;
use glam::{Quat, Vec3};
use posewarp::io::{bvh, gltf};
use posewarp::{Channel, Error, MorphData, SampleWindow, Skeleton, builtin};
use posewarp_ffi::clip::*;
use posewarp_ffi::skeleton::*;
use posewarp_ffi::warping::*;
use posewarp_ffi::*;
use serde_json::{Value, json};

const HUGE: pw_quat = pw_quat { x: 1e20, y: 0.0, z: 0.0, w: 1e20 };

fn unit(q: pw_quat) -> bool {
    let l = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
    (l - 1.0).abs() < 1e-6
}

// defect 5: huge finite quaternions are normalised, not turned into zeros or NaN
#[test]
fn huge_quaternions_are_normalised_everywhere() {
    let mut pose = null_mut();
    let mut rots = [pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }; 21];
    rots[13] = HUGE;
    assert_eq!(pw_clip_new_pose(rots.as_ptr(), 21, &mut pose), pw_status::PW_OK);
    let mut q = pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 0.0 };
    assert_eq!(pw_clip_rotation(pose, 13, 0.0, &mut q), pw_status::PW_OK);
    assert!((q.x - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6 && (q.w - q.x).abs() < 1e-6, "{q:?}");

    // as a warp's pose: the blended source stays finite and unit
    let mut walk = null_mut();
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    let mut w = null_mut();
    assert_eq!(pw_warping_new(walk, pose, null(), 0, &mut w), pw_status::PW_OK);
    let mut out = [q; 21];
    assert_eq!(
        pw_warping_rotations(w, pw_source::PW_SOURCE_BLENDED as u32, 3.0, out.as_mut_ptr(), 21),
        pw_status::PW_OK
    );
    assert!(out.iter().all(|q| unit(*q)), "{:?}", out[13]);

    // in joint positions: descendants of a huge rotation are finite
    let mut skel = null_mut();
    assert_eq!(pw_skeleton_builtin(&mut skel), pw_status::PW_OK);
    let origin = pw_vec3 { x: 0.0, y: 0.0, z: 0.0 };
    let mut joints = [pw_transform { rotation: pw_quat { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }, position: origin }; 21];
    let mut huge = rots;
    huge[0] = HUGE;
    assert_eq!(
        pw_skeleton_model_transforms(skel, huge.as_ptr(), 21, null(), joints.as_mut_ptr(), 21),
        pw_status::PW_OK
    );
    assert!(joints.iter().map(|t| t.position).all(|p| p.x.is_finite() && p.y.is_finite() && p.z.is_finite()));
    // and the Euler conversion
    let mut e = pw_euler { pitch: 0.0, heading: 0.0, bank: 0.0 };
    assert_eq!(pw_euler_from_quat(HUGE, &mut e), pw_status::PW_OK);
    assert!((e.pitch - std::f32::consts::FRAC_PI_2).abs() < 1e-5, "{e:?}");
    pw_warping_free(w);
    pw_skeleton_free(skel);
    pw_clip_free(walk);
    pw_clip_free(pose);

    // tiny but finite and normal: a direction, normalised; subnormal: refused
    let tiny = posewarp::Clip::pose(&[Quat::from_xyzw(0.0, 3e-30, 0.0, 4e-30)]).unwrap();
    let r = tiny.rotation(0, 0.0).unwrap();
    assert!((r.y - 0.6).abs() < 1e-6 && (r.w - 0.8).abs() < 1e-6);
    let sub = posewarp::Clip::pose(&[Quat::from_xyzw(0.0, 1e-39, 0.0, 0.0)]);
    assert!(matches!(sub, Err(Error::ZeroQuaternion { .. })));
}

/// A one-joint glTF whose rotation sampler has `times` and `rotations`; the
/// buffer embedded, or external at `uri` (then the bytes are returned too).
fn one_joint(times: &[f32], rotations: &[Quat], interp: &str, extras: Value, uri: Option<&str>) -> (Vec<u8>, Vec<u8>) {
    let mut bytes = Vec::new();
    for t in times {
        bytes.extend(t.to_le_bytes());
    }
    let rot_off = bytes.len();
    for r in rotations {
        for c in r.to_array() {
            bytes.extend(c.to_le_bytes());
        }
    }
    let embedded =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bytes));
    let doc = json!({
        "asset": {"version": "2.0", "extras": extras},
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "joint", "extras": extras}],
        "skins": [{"joints": [0]}],
        "buffers": [{"byteLength": bytes.len(), "uri": uri.unwrap_or(&embedded)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": rot_off},
            {"buffer": 0, "byteOffset": rot_off, "byteLength": bytes.len() - rot_off}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": times.len(), "type": "SCALAR",
             "min": [times[0]], "max": [times[times.len() - 1]]},
            {"bufferView": 1, "componentType": 5126, "count": rotations.len(), "type": "VEC4"}
        ],
        "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}],
                        "samplers": [{"input": 0, "output": 1, "interpolation": interp}]}]
    });
    (serde_json::to_vec(&doc).unwrap(), bytes)
}

fn load(doc: &[u8]) -> posewarp::Result<gltf::GltfMotion> {
    gltf::parse(doc, "test.gltf", None, gltf::AnimationRef::Index(0))
}

// defect 5 again: a rotation output scaled by 1e20 loads as unit quaternions
#[test]
fn gltf_rotations_scaled_by_1e20_load_as_unit_quaternions() {
    let q = Quat::from_rotation_z(0.5);
    let (doc, _) = one_joint(&[0.0, 1.0], &[q * 1e20, q * 1e20], "LINEAR", Value::Null, None);
    let m = load(&doc).unwrap();
    let r = m.clip.rotation(0, 0.5).unwrap();
    assert!(r.is_normalized() && r.angle_between(q) < 1e-5, "{r:?}");
}

// defect 7: STEP keys late in a long clip
#[test]
fn step_keys_after_2048_seconds_load() {
    let (a, b) = (Quat::from_rotation_z(0.1), Quat::from_rotation_z(0.9));
    for base in [2048.0f32, 3000.0, 100_000.0] {
        let (doc, _) = one_joint(&[base, base + 1.0, base + 2.0], &[a, b, a], "STEP", Value::Null, None);
        let m = load(&doc).unwrap_or_else(|e| panic!("{base}: {e}"));
        // held until just before the next key, then the next value
        let r = m.clip.rotation(0, base + 0.5).unwrap();
        assert!(r.angle_between(a) < 1e-5, "{base}: {r:?}");
        let r = m.clip.rotation(0, base + 1.0).unwrap();
        assert!(r.angle_between(b) < 1e-5, "{base}: {r:?}");
    }
}

// defect 8: extras may be any JSON value
#[test]
fn extras_of_any_json_type_are_accepted() {
    let q = Quat::from_rotation_z(0.5);
    for extras in [json!([1, 2, 3]), json!("text"), json!(42), json!(true), json!({"a": 1}), Value::Null] {
        let (doc, _) = one_joint(&[0.0, 1.0], &[q, q], "LINEAR", extras.clone(), None);
        load(&doc).unwrap_or_else(|e| panic!("extras {extras}: {e}"));
    }
}

// defect 9: buffer URIs are percent-decoded, and `..` is refused only as a path segment
#[test]
fn buffer_uris_are_percent_decoded_and_dot_dot_is_a_segment() {
    let dir = data::scratch("uris");
    let q = Quat::from_rotation_z(0.5);
    for (file, uri) in [
        ("anim#v2.bin", "anim%23v2.bin"),
        ("anim v2.bin", "anim%20v2.bin"),
        ("anim..v2.bin", "anim..v2.bin"),
        ("ünï.bin", "%C3%BCn%C3%AF.bin"),
        ("sub/x.bin", "sub/x.bin"),
    ] {
        let (doc, bytes) = one_joint(&[0.0, 1.0], &[q, q], "LINEAR", Value::Null, Some(uri));
        let path = dir.join(file);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bytes).unwrap();
        std::fs::write(dir.join("doc.gltf"), &doc).unwrap();
        gltf::load(dir.join("doc.gltf"), gltf::AnimationRef::Index(0)).unwrap_or_else(|e| panic!("{uri}: {e}"));
    }
    for uri in ["../x.bin", "sub/../../x.bin", "/etc/passwd", "a%2F..%2F..%2Fx.bin", "bad%zz.bin", "c:x.bin"] {
        let (doc, _) = one_joint(&[0.0, 1.0], &[q, q], "LINEAR", Value::Null, Some(uri));
        std::fs::write(dir.join("doc.gltf"), &doc).unwrap();
        let e = gltf::load(dir.join("doc.gltf"), gltf::AnimationRef::Index(0)).unwrap_err();
        assert!(matches!(e, Error::Parse { .. }), "{uri}: {e}");
    }
}

// defect 6: BVH export writes names the loader reads back, and refuses the rest
#[test]
fn bvh_export_round_trips_awkward_names() {
    let walk = builtin::walk();
    let skel = builtin::skeleton();
    let awkward = ["Left Arm", "a  b", "ünïcödé", "x{y}", "#hash", "mixamorig:LeftUpLeg", "a}", "{start"];
    let mut names: Vec<String> = skel.names().to_vec();
    for (i, n) in awkward.iter().enumerate() {
        names[i + 1] = n.to_string();
    }
    let renamed = Skeleton::new(names.clone(), skel.parents().to_vec(), skel.offsets().to_vec()).unwrap();
    let text = bvh::write(&renamed, &walk, 0.0, 1.0, 30.0).unwrap();
    let back = bvh::parse(text.as_bytes(), "names.bvh").unwrap();
    assert_eq!(back.skeleton.names(), &names[..]);
    // a name on the same line as its brace, as some writers do
    let same_line = text.replacen("JOINT Left Arm\n\t{", "JOINT Left Arm {", 1);
    assert_ne!(same_line, text);
    assert_eq!(bvh::parse(same_line.as_bytes(), "brace.bvh").unwrap().skeleton.names(), &names[..]);
    for bad in ["two\nlines", "tab\there", " lead", "trail ", "ends{"] {
        let mut n = skel.names().to_vec();
        n[3] = bad.to_string();
        let s = Skeleton::new(n, skel.parents().to_vec(), skel.offsets().to_vec()).unwrap();
        let e = bvh::write(&s, &walk, 0.0, 1.0, 30.0).unwrap_err();
        assert!(matches!(e, Error::InvalidName { .. }), "{bad:?}: {e}");
    }
}

// defect 10: every config field is checked, whatever the method
#[test]
fn a_nan_in_an_unused_config_field_is_refused() {
    let (mut walk, mut pose) = (null_mut(), null_mut());
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    assert_eq!(pw_clip_builtin(c"sad".as_ptr(), &mut pose), pw_status::PW_OK);
    let mut cfg = pw_warp_config_default();
    assert_eq!(cfg.method, pw_method::PW_METHOD_SHIFT as u32);
    cfg.timewarp.kb = f32::NAN;
    let mut w = null_mut();
    assert_eq!(pw_warping_new(walk, pose, &cfg, 0, &mut w), pw_status::PW_NON_FINITE);
    assert!(w.is_null());
    cfg.timewarp.kb = -1.0;
    assert_eq!(pw_warping_new(walk, pose, &cfg, 0, &mut w), pw_status::PW_INVALID_WEIGHT);
    let mut buf = [0 as c_char; 256];
    pw_last_error(buf.as_mut_ptr(), buf.len());
    pw_clip_free(walk);
    pw_clip_free(pose);
}

// defect 12: a channel constant up to float rounding is flat: its path is the diagonal
#[test]
fn the_time_warp_does_not_align_rounding_noise() {
    use posewarp::clip::{Clip, RotationKey, Track};
    use posewarp::euler::{Euler, to_quat};
    let clip = |pitch: &dyn Fn(usize) -> f32| {
        let keys = (0..61)
            .map(|k| RotationKey {
                time: k as f32 / 15.0,
                rotation: to_quat(Euler { pitch: pitch(k), heading: 0.2, bank: 0.0 }),
            })
            .collect();
        Clip::new(vec![Track { rotations: keys, positions: Vec::new() }]).unwrap()
    };
    let w = SampleWindow { start: 0.0, end: 4.0, rate: 15.0 };
    let target = MorphData::from_clip(&clip(&|_| 0.0), w).unwrap();
    let source = MorphData::from_clip(&clip(&|k| 0.4 * (0.3 * k as f32).sin()), w).unwrap();
    let h = source.signals().channel(0, Channel::Heading);
    let range = h.iter().cloned().fold(f32::MIN, f32::max) - h.iter().cloned().fold(f32::MAX, f32::min);
    assert!(range > 0.0 && range < 1e-6, "the heading carries rounding noise only: {range}");
    let tw = posewarp::timewarp::warp_signals(target.signals(), source.signals(), &Default::default()).unwrap();
    let path = &tw.paths[Channel::Heading as usize];
    assert_eq!(path.len(), 61, "{path:?}");
    assert!(path.iter().all(|&(i, j)| i == j));
    // the pitch, which really moves, is still aligned
    assert!(tw.paths[Channel::Pitch as usize].iter().any(|&(i, j)| i != j));
    let _ = Vec3::ZERO;
}

// found by fuzzing warp configurations: a subnormal rate made the legacy
// sampling step infinite (0 x inf is NaN) and a key search underflow
#[test]
fn a_subnormal_sample_rate_is_refused() {
    let (mut walk, mut pose) = (null_mut(), null_mut());
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    assert_eq!(pw_clip_builtin(c"sad".as_ptr(), &mut pose), pw_status::PW_OK);
    for mode in [0u32, 1] {
        let mut cfg = pw_warp_config_default();
        cfg.window.rate = f32::from_bits(0x0000_fc00); // 9e-41
        let mut w = null_mut();
        assert_eq!(pw_warping_new(walk, pose, &cfg, mode, &mut w), pw_status::PW_INVALID_SAMPLE_RATE, "mode {mode}");
        assert!(w.is_null());
    }
    // and the key search places a NaN time at the first key instead of failing
    let clip = posewarp::builtin::walk();
    let mut out = vec![Quat::IDENTITY; 21];
    assert!(clip.rotations(f32::NAN, &mut out).is_err(), "NaN times are refused at the entry point");
    pw_clip_free(walk);
    pw_clip_free(pose);
}

// (#29) the crowd batch on every instruction path the CPU runs: each
// character bit for bit the single call
#[test]
fn the_crowd_batch_is_the_single_call_on_every_instruction_path() {
    use posewarp::layer::{Form, Layer, LayerConfig, LiveWalk};
    use posewarp_ffi::layer::{BatchPath, batch_on, batch_path_available};
    let walk = builtin::walk();
    let poses = [builtin::clip("crouch").unwrap(), builtin::clip("arms_raised").unwrap()];
    let paths: Vec<BatchPath> = [BatchPath::Best, BatchPath::Baseline, BatchPath::Avx2, BatchPath::Avx512]
        .into_iter()
        .filter(|p| batch_path_available(*p))
        .collect();
    eprintln!("instruction paths this CPU runs: {paths:?}");
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32
    };
    let mut compared = 0;
    for form in [Form::Euler, Form::Quaternion] {
        let layer =
            Layer::new(LiveWalk::new(&walk).unwrap(), &[&poses[0], &poses[1]], LayerConfig { window: None, form })
                .unwrap();
        let n = 53;
        let times: Vec<f32> = (0..n).map(|_| (next() - 0.5) * 600.0).collect();
        let weights: Vec<f32> = (0..2 * n).map(|_| if next() < 0.05 { 30.0 } else { 3.0 * next() - 1.0 }).collect();
        let mask: Vec<f32> = (0..2 * n * 21).map(|_| next().round()).collect();
        for m in [None, Some(&mask[..])] {
            let mut single = vec![Quat::IDENTITY; 21];
            for &p in &paths {
                let mut out = vec![Quat::IDENTITY; n * 21];
                batch_on(p, &layer, &times, &weights, m, &mut out, 21).unwrap();
                for c in 0..n {
                    let mc = m.map(|m| &m[c * 42..(c + 1) * 42]);
                    layer.evaluate(times[c], &weights[2 * c..2 * c + 2], mc, &mut single).unwrap();
                    for b in 0..21 {
                        let (x, y) = (out[c * 21 + b].to_array(), single[b].to_array());
                        assert!(
                            x.iter().zip(y).all(|(a, b)| a.to_bits() == b.to_bits()),
                            "{form:?} {p:?}: character {c} bone {b}"
                        );
                        compared += 1;
                    }
                }
            }
        }
    }
    assert!(compared >= 2 * 2 * 53 * 21 * 2, "{compared}");
}

// (#30, 1) Blender opens what the C ABI writes: a live layer baked by
// pw_bvh_save_layer and pw_gltf_save_layer (the crouch at 0.8 with the feet
// pass), at our joint positions within 1 mm and 1e-3 rad
#[test]
fn blender_opens_what_the_c_abi_writes() {
    use posewarp::feet::{Feet, FeetConfig, Leg};
    use posewarp::layer::{Layer, LayerConfig, LiveWalk};
    use posewarp::motion::LayerMotion;
    use posewarp_ffi::feet::*;
    use posewarp_ffi::io::*;
    use posewarp_ffi::layer::*;
    let (mut skel, mut walk, mut crouch) = (null_mut(), null_mut(), null_mut());
    assert_eq!(pw_skeleton_builtin(&mut skel), pw_status::PW_OK);
    assert_eq!(pw_clip_builtin(c"walk".as_ptr(), &mut walk), pw_status::PW_OK);
    assert_eq!(pw_clip_builtin(c"crouch".as_ptr(), &mut crouch), pw_status::PW_OK);
    let (mut live, mut layer, mut feet) = (null_mut(), null_mut(), null_mut());
    assert_eq!(pw_live_walk_new(walk, &mut live), pw_status::PW_OK);
    assert_eq!(pw_layer_new(live, [crouch as *const pw_clip].as_ptr(), 1, null(), &mut layer), pw_status::PW_OK);
    assert_eq!(pw_feet_new_for_layer(skel, layer, null(), 0, null(), &mut feet), pw_status::PW_OK);
    let window = pw_sample_window { start: 0.0, end: 31.0 / blender::RATE, rate: blender::RATE };
    let dir = std::env::temp_dir().join(format!("posewarp_blender_ffi_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (bvh_path, glb_path) = (dir.join("c.bvh"), dir.join("c.glb"));
    let c = |p: &std::path::Path| std::ffi::CString::new(p.to_str().unwrap()).unwrap();
    assert_eq!(
        pw_bvh_save_layer(c(&bvh_path).as_ptr(), skel, layer, [0.8f32].as_ptr(), 1, feet, &window),
        pw_status::PW_OK
    );
    assert_eq!(
        pw_gltf_save_layer(c(&glb_path).as_ptr(), skel, layer, [0.8f32].as_ptr(), 1, feet, &window),
        pw_status::PW_OK
    );
    // the same layer and feet in Rust: our forward kinematics
    let (s, w) = (builtin::skeleton(), builtin::walk());
    let l =
        Layer::new(LiveWalk::new(&w).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::default()).unwrap();
    let f = Feet::new(&s, &w, &Leg::find(&s), FeetConfig::default()).unwrap().with_footing(&l).unwrap();
    let ours = blender::our_joints(&s, &LayerMotion { layer: &l, weights: &[0.8], feet: Some(&f) });
    for (kind, path) in [("BVH", &bvh_path), ("glTF", &glb_path)] {
        let (far, turn) = blender::compare(&s, &ours, &blender::blender_heads(path));
        eprintln!("{kind} from the C ABI: Blender's joints within {far:.2e} m and {turn:.2e} rad of ours");
        assert!(far <= 1e-3 && turn <= 1e-3, "{kind}: {far} m, {turn} rad");
    }
    // (#30, 3) and into that file: pw_gltf_save_layer_into adds the layer at
    // 0.5 as "half"; the document is otherwise the same (the JSON apart from
    // the added items, the binary chunk's old bytes), and Blender plays the
    // added action at our joints
    let into = dir.join("into.glb");
    assert_eq!(
        pw_gltf_save_layer_into(
            c(&glb_path).as_ptr(),
            c(&into).as_ptr(),
            c"half".as_ptr(),
            skel,
            layer,
            [0.5f32].as_ptr(),
            1,
            feet,
            &window
        ),
        pw_status::PW_OK
    );
    let parts = |p: &std::path::Path| {
        let data = std::fs::read(p).unwrap();
        let len = u32::from_le_bytes(data[12..16].try_into().unwrap()) as usize;
        let json: serde_json::Value = serde_json::from_slice(&data[20..20 + len]).unwrap();
        (json, data[28 + len..].to_vec())
    };
    let ((before, old_bin), (mut after, new_bin)) = (parts(&glb_path), parts(&into));
    assert_eq!(&new_bin[..old_bin.len()], &old_bin[..], "the binary chunk's old bytes changed");
    for key in ["animations", "accessors", "bufferViews"] {
        let old = before[key].as_array().unwrap().len();
        let added: Vec<_> = after[key].as_array_mut().unwrap().drain(old..).collect();
        assert!(!added.is_empty(), "nothing added to {key}");
    }
    after["buffers"][0]["byteLength"] = before["buffers"][0]["byteLength"].clone();
    assert_eq!(after, before, "the rest of the document changed");
    let half = blender::our_joints(&s, &LayerMotion { layer: &l, weights: &[0.5], feet: Some(&f) });
    let (far, turn) = blender::compare(&s, &half, &blender::blender_action(&into, "half").0);
    eprintln!("into the file through the C ABI: Blender's joints within {far:.2e} m and {turn:.2e} rad of ours");
    assert!(far <= 1e-3 && turn <= 1e-3, "into: {far} m, {turn} rad");
    pw_feet_free(feet);
    pw_layer_free(layer);
    pw_live_walk_free(live);
    pw_clip_free(crouch);
    pw_clip_free(walk);
    pw_skeleton_free(skel);
    std::fs::remove_dir_all(&dir).ok();
}
