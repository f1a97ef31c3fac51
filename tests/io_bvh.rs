//! BVH import on real CMU captures, checked against assimp's independent
//! reading; export round trips; the pose warp on real motion; bad files.

use crate::common;
use crate::data;

use std::collections::HashMap;

use common::{Rng, angle_between};
use data::{CMU_FILES, assimp_json, bvh, scratch};
use glam::{Mat4, Quat, Vec3};
use posewarp::io::bvh;
use posewarp::mapping::BoneMap;
use posewarp::motion::WarpingMotion;
use posewarp::{Channel, Error, Source, WarpConfig, Warping};
use serde_json::Value;

fn f(v: &Value) -> f32 {
    v.as_f64().unwrap() as f32
}

/// assimp's per-node keys: rotation keys [t, [w, x, y, z]] and position keys [t, [x, y, z]].
struct AssimpNode {
    rest: Mat4,
    children: Vec<String>,
}

fn assimp_nodes(v: &Value, out: &mut HashMap<String, AssimpNode>) {
    let t: Vec<f32> = v["transformation"].as_array().unwrap().iter().map(f).collect();
    let rest = Mat4::from_cols_array(&t.try_into().unwrap()).transpose(); // assimp is row-major
    let children: Vec<String> = v["children"]
        .as_array()
        .map(|c| c.iter().map(|c| c["name"].as_str().unwrap().to_string()).collect())
        .unwrap_or_default();
    out.insert(v["name"].as_str().unwrap().to_string(), AssimpNode { rest, children });
    if let Some(c) = v["children"].as_array() {
        for c in c {
            assimp_nodes(c, out);
        }
    }
}

fn key_rot(k: &Value) -> Quat {
    let q = k[1].as_array().unwrap();
    Quat::from_xyzw(f(&q[1]), f(&q[2]), f(&q[3]), f(&q[0]))
}

fn key_pos(k: &Value) -> Vec3 {
    let p = k[1].as_array().unwrap();
    Vec3::new(f(&p[0]), f(&p[1]), f(&p[2]))
}

#[test]
fn cmu_files_match_assimps_reading() {
    for name in CMU_FILES {
        let path = bvh(name);
        let text = std::fs::read_to_string(&path).unwrap();
        let b = bvh::load(&path).unwrap();
        // counts straight from the file's text
        let joints = text.matches("ROOT ").count() + text.matches("JOINT ").count();
        assert_eq!(b.skeleton.bone_count(), joints, "{name}");
        let frames: usize = text.lines().find(|l| l.starts_with("Frames:")).unwrap()[7..].trim().parse().unwrap();
        assert_eq!(b.frames, frames, "{name}");
        let rows =
            text.lines().skip_while(|l| !l.starts_with("Frame Time:")).skip(1).filter(|l| !l.trim().is_empty()).count();
        assert_eq!(b.ignored_frames, rows - frames, "{name}: rows past the header's count");
        let ft: f32 = text.lines().find(|l| l.starts_with("Frame Time:")).unwrap()[11..].trim().parse().unwrap();
        assert_eq!(b.frame_time, ft, "{name}");
        assert_eq!(b.skeleton.end_sites().len(), text.matches("End Site").count());

        let dir = scratch(&format!("bvh-{name}"));
        let a = assimp_json(&path, &dir);
        let anim = &a["animations"][0];
        let tps = f(&anim["tickspersecond"]);
        assert!((1.0 / tps - b.frame_time).abs() < 1e-6, "{name}: assimp's frame time");
        let channels: HashMap<&str, &Value> =
            anim["channels"].as_array().unwrap().iter().map(|c| (c["name"].as_str().unwrap(), c)).collect();
        // every joint's rotation at every frame
        let mut worst = 0.0f32;
        for (bone, jname) in b.skeleton.names().iter().enumerate() {
            let ch = channels.get(jname.as_str()).unwrap_or_else(|| panic!("{name}: assimp has no channel {jname}"));
            let keys = ch["rotationkeys"].as_array().unwrap();
            assert_eq!(keys.len(), frames, "{name} {jname}");
            for (k, key) in keys.iter().enumerate() {
                let ours = b.clip.tracks()[bone].rotations[k].rotation;
                let err = angle_between(ours, key_rot(key));
                worst = worst.max(err);
                assert!(err < 1e-4, "{name} {jname} frame {k}: {err} rad from assimp");
            }
        }
        eprintln!("{name}: {joints} joints x {frames} frames, worst rotation difference to assimp {worst:.2e} rad");

        // joint positions: ours against assimp's nodes composed up its hierarchy
        let mut nodes = HashMap::new();
        assimp_nodes(&a["rootnode"], &mut nodes);
        let root = a["rootnode"]["name"].as_str().unwrap().to_string();
        let mut ours = vec![Vec3::ZERO; joints];
        for frame in (0..frames).step_by(97) {
            let t = frame as f32 * b.frame_time;
            b.skeleton.joint_positions(&b.clip, t.min(b.clip.duration()), &mut ours).unwrap();
            let mut world: HashMap<String, Mat4> = HashMap::new();
            let mut stack = vec![(root.clone(), Mat4::IDENTITY)];
            while let Some((n, parent)) = stack.pop() {
                let node = &nodes[&n];
                let local = match channels.get(n.as_str()) {
                    Some(ch) => {
                        let r = &ch["rotationkeys"][frame];
                        let pk = ch["positionkeys"].as_array().unwrap();
                        let p = if pk.len() > frame { key_pos(&pk[frame]) } else { key_pos(&pk[0]) };
                        Mat4::from_rotation_translation(key_rot(r), p)
                    }
                    None => node.rest,
                };
                let m = parent * local;
                for c in &node.children {
                    stack.push((c.clone(), m));
                }
                world.insert(n, m);
            }
            for (bone, jname) in b.skeleton.names().iter().enumerate() {
                let theirs = world[jname].w_axis.truncate();
                let d = (theirs - ours[bone]).length();
                assert!(d < 1e-3 * (1.0 + theirs.length()), "{name} {jname} frame {frame}: {d} from assimp");
            }
        }
        let _ = std::fs::remove_dir_all(dir);
    }
}

#[test]
fn export_round_trips_within_1e_4() {
    let b = bvh::load(bvh("01_01.bvh")).unwrap();
    let short = b.clip.range(1.0, 4.0).unwrap();
    let text = bvh::write(&b.skeleton, &short, 0.0, 3.0, 1.0 / b.frame_time).unwrap();
    let back = bvh::parse(text.as_bytes(), "exported").unwrap();
    assert_eq!(back.skeleton.names(), b.skeleton.names());
    assert_eq!(back.skeleton.parents(), b.skeleton.parents());
    assert_eq!(back.skeleton.end_sites().len(), b.skeleton.end_sites().len());
    assert_eq!(back.frames, 361);
    let mut worst = 0.0f32;
    for bone in 0..b.skeleton.bone_count() {
        for k in 0..back.frames {
            let t = k as f32 * back.frame_time;
            let err =
                angle_between(back.clip.rotation_clamped(bone, t).unwrap(), short.rotation_clamped(bone, t).unwrap());
            worst = worst.max(err);
        }
        if let Some(p) = short.position_clamped(bone, 1.5).unwrap() {
            assert!((back.clip.position_clamped(bone, 1.5).unwrap().unwrap() - p).length() < 1e-3);
        }
    }
    assert!(worst < 1e-4, "round trip error {worst} rad");

    // the built-in stick-man's warp, baked and saved, opens again as the same motion
    let skel = posewarp::builtin::skeleton();
    let warp =
        Warping::new(&posewarp::builtin::walk(), &posewarp::builtin::clip("stoop").unwrap(), WarpConfig::default())
            .unwrap();
    let m = WarpingMotion { warp: &warp, source: Source::Blended };
    let dir = scratch("export-warp");
    let out = dir.join("stoop_walk.bvh");
    bvh::save(&out, &skel, &m, 0.0, 8.0, 30.0).unwrap();
    let back = bvh::load(&out).unwrap();
    assert_eq!(back.frames, 241);
    for k in (0..241).step_by(7) {
        let t = k as f32 / 30.0;
        for bone in 0..skel.bone_count() {
            let err = angle_between(
                back.clip.rotation_clamped(bone, t).unwrap(),
                warp.rotation(Source::Blended, bone, t).unwrap(),
            );
            assert!(err < 1e-4, "bone {bone} t {t}: {err}");
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn pose_warp_on_real_capture_with_a_pose_from_another_capture() {
    let walk = bvh::load(bvh("01_01.bvh")).unwrap();
    let other = bvh::load(bvh("01_03.bvh")).unwrap();
    let map = BoneMap::by_name(&other.skeleton, &walk.skeleton).unwrap();
    assert!(map.unused.is_empty());
    let pose = map.apply(&other.clip.pose_at(20.0).unwrap()).unwrap();
    let segment = walk.clip.range(4.0, 12.0).unwrap();
    let warp = Warping::new(&segment, &pose, WarpConfig::default()).unwrap();
    let (src, res) = (warp.source().signals(), warp.result().signals());
    for bone in 0..walk.skeleton.bone_count() {
        let pe = warp.pose_eulers()[bone];
        assert!(angle_between(posewarp::euler::to_quat(pe), pose.rotation(bone, 0.0).unwrap()) < 1e-4);
        let mean = res.mean(bone);
        for c in Channel::ALL {
            assert!((mean.get(c) - pe.get(c)).abs() < 1e-4, "bone {bone} {c:?}");
            let (a, r) = (src.channel(bone, c), res.channel(bone, c));
            for s in 0..a.len() {
                assert!((r[s] - a[s] - (r[0] - a[0])).abs() < 1e-3, "bone {bone} {c:?} sample {s}");
            }
            for w in a.windows(2) {
                assert!((w[1] - w[0]).abs() < 1.0, "bone {bone} {c:?}: the real capture's signal jumps");
            }
        }
    }
}

#[test]
fn bone_mapping_reports_unmatched_bones() {
    let cmu = bvh::load(bvh("01_01.bvh")).unwrap();
    let boxing = bvh::load(bvh("Boxing_Toes.bvh")).unwrap();
    match BoneMap::by_name(&boxing.skeleton, &cmu.skeleton) {
        Err(Error::UnmatchedBones { names }) => {
            assert!(names.contains(&"LeftUpLeg".to_string()), "{names:?}");
            assert!(!names.contains(&"Hips".to_string()), "Hips is in both");
        }
        other => panic!("expected UnmatchedBones, got {other:?}"),
    }
}

#[test]
fn pose_from_frame_and_range() {
    let b = bvh::load(bvh("01_01.bvh")).unwrap();
    let pose = b.clip.pose_at(5.0).unwrap();
    assert_eq!(pose.duration(), 0.0);
    for bone in 0..b.skeleton.bone_count() {
        assert!(angle_between(pose.rotation(bone, 0.0).unwrap(), b.clip.rotation_clamped(bone, 5.0).unwrap()) < 1e-6);
    }
    assert!(pose.has_positions(0) && !pose.has_positions(1));
    let r = b.clip.range(2.0, 3.5).unwrap();
    assert!((r.duration() - 1.5).abs() < 1e-5);
    for k in 0..=30 {
        let t = k as f32 * 0.05;
        for bone in [0, 5, 17] {
            assert!(
                angle_between(r.rotation_clamped(bone, t).unwrap(), b.clip.rotation_clamped(bone, 2.0 + t).unwrap())
                    < 1e-5
            );
        }
    }
    assert!(matches!(b.clip.range(3.0, 3.0), Err(Error::InvalidWindow { .. })));
    assert!(matches!(b.clip.pose_at(f32::NAN), Err(Error::NonFinite { .. })));
}

fn parse_err(text: &str) -> String {
    match bvh::parse(text.as_bytes(), "bad.bvh") {
        Err(e @ Error::Parse { .. }) => e.to_string(),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn malformed_files_get_errors_naming_the_line() {
    let good = "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.5\n1 2 3\n4 5 6\n";
    assert!(bvh::parse(good.as_bytes(), "good.bvh").is_ok());
    let m = parse_err(&good.replace("Frames: 2", "Frames: 200000000"));
    assert!(m.contains("bad.bvh: line 12") && m.contains("frames"), "{m}");
    let m = parse_err(&good.replace("Frames: 2", "Frames: 3"));
    assert!(m.contains("ends in frame 3 of 3"), "{m}");
    let m = parse_err(&good.replace("4 5 6", "4 x 6"));
    assert!(m.contains("line 15") && m.contains("\"x\""), "{m}");
    let m = parse_err(&good.replace("Xrotation", "Wrotation"));
    assert!(m.contains("line 5") && m.contains("unknown channel name \"Wrotation\""), "{m}");
    let m = parse_err(&good.replace("CHANNELS 3", "CHANNELS 7"));
    assert!(m.contains("line 5"), "{m}");
    let m = parse_err(&good.replace("4 5 6", "4 5 6 7"));
    assert!(m.contains("not a whole number of frames"), "{m}");
    let m = parse_err(&good.replace("4 5 6", "4 5 6 end"));
    assert!(m.contains("after the last frame"), "{m}");
    let extra = bvh::parse(good.replace("4 5 6", "4 5 6\n7 8 9").as_bytes(), "extra.bvh").unwrap();
    assert_eq!((extra.frames, extra.ignored_frames), (2, 1));
    let m = parse_err(&good.replace("Frame Time: 0.5", "Frame Time: 0"));
    assert!(m.contains("not positive"), "{m}");
    let m = parse_err(&good.replace("4 5 6", "4 5 inf"));
    assert!(m.contains("not a finite number"), "{m}");
    let m = parse_err(&good[..good.find("MOTION").unwrap() - 2]);
    assert!(m.contains("ends"), "{m}");
    let m = parse_err(&good.replace("ROOT A", "JOINT A"));
    assert!(m.contains("JOINT outside any ROOT"), "{m}");
    let m = parse_err("HIERARCHY\nMOTION\nFrames: 1\nFrame Time: 1\n");
    assert!(m.contains("no joints"), "{m}");
    let e = bvh::load("/nonexistent/walk.bvh").unwrap_err();
    assert!(matches!(e, Error::Io { .. }) && e.to_string().contains("/nonexistent/walk.bvh"));
}

#[test]
fn mutated_real_files_never_panic() {
    let data = std::fs::read(bvh("Boxing_Toes.bvh")).unwrap();
    let head = &data[..data.len().min(40_000)];
    let mut rng = Rng(0xB0C5);
    let (mut ok, mut err) = (0, 0);
    // truncations everywhere in the header, and through the motion
    for cut in (0..head.len()).step_by(97) {
        match bvh::parse(&head[..cut], "cut.bvh") {
            Ok(_) => ok += 1,
            Err(_) => err += 1,
        }
    }
    // byte flips
    for _ in 0..400 {
        let mut m = head.to_vec();
        for _ in 0..1 + rng.next_u64() % 4 {
            let i = (rng.next_u64() as usize) % m.len();
            m[i] = rng.next_u64() as u8;
        }
        match bvh::parse(&m, "flipped.bvh") {
            Ok(_) => ok += 1,
            Err(e) => {
                assert!(e.to_string().starts_with("flipped.bvh"), "{e}");
                err += 1
            }
        }
    }
    assert!(err > 300, "mutations are rejected ({ok} accepted, {err} rejected)");
}
