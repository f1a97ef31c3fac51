//! Nothing kills the host: every case runs in a child process of this test
//! (the test binary re-run with `PW_CASE` set) under a 2 GiB address-space
//! limit (`prlimit --as`). A case passes when the child exits cleanly with the
//! status it expects; an abort on allocation or a stack overflow fails it, and
//! the host (this parent) goes on to the next case. The verdict bounds bytes
//! (the memory limit) and work (each "largest accepted" case sits at a
//! `PW_MAX_*` bound, checked before any work), never seconds: the seconds are
//! printed, and belong in benchmarks. Only a hang is cut off, after
//! `HANG_GUARD` (the slowest case takes about 10 s here, 60 times less).
//!
//! `harness = false`: the parent prints one line per case and the closing
//! "N passed, N failed" line.

use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use glam::{Quat, Vec3};
use posewarp::clip::{Clip, PositionKey, RotationKey, Track};
use posewarp::compose::warp_signals_in;
use posewarp::feet::{Feet, FeetConfig, Leg};
use posewarp::io::{bvh, gltf};
use posewarp::timewarp::{WorkParams, warp_signals};
use posewarp::{
    Error, Form, Layer, LayerConfig, LiveWalk, Mode, MorphData, SampleWindow, Schedule, Skeleton, Source, WarpConfig,
    Warping,
};

const MEMORY: &str = "2147483648"; // 2 GiB
/// Not a time budget: a case still running after this has hung (see the top).
const HANG_GUARD: Duration = Duration::from_secs(600);

/// A clip of `bones` bones with two keys each, swinging about x, the root
/// translated: something every stage has to work on.
fn swinging(bones: usize, duration: f32) -> Clip {
    let tracks = (0..bones)
        .map(|b| Track {
            rotations: vec![
                RotationKey { time: 0.0, rotation: Quat::from_rotation_x(0.1 * b as f32) },
                RotationKey { time: duration, rotation: Quat::from_rotation_x(0.3 + 0.1 * b as f32) },
            ],
            positions: if b == 0 {
                vec![PositionKey { time: 0.0, position: Vec3::ZERO }, PositionKey { time: duration, position: Vec3::X }]
            } else {
                Vec::new()
            },
        })
        .collect();
    Clip::new(tracks).unwrap()
}

/// A warp config over `[0, end]` at `rate`, schedule across the whole window.
fn config(end: f32, rate: f32) -> WarpConfig {
    WarpConfig {
        window: SampleWindow { start: 0.0, end, rate },
        schedule: Schedule { walk1: 0.0, blend1: end / 4.0, warp: end / 2.0, blend2: end },
        ..WarpConfig::default()
    }
}

/// The built-in walk repeated for `seconds`, its root carried on by a stride
/// a cycle: a long walk the feet pass finds contacts in.
fn long_walk(seconds: f32) -> Clip {
    let walk = posewarp::builtin::walk();
    let d = walk.duration();
    let cycles = (seconds / d).ceil() as usize;
    let stride = walk.position(0, d).unwrap().unwrap() - walk.position(0, 0.0).unwrap().unwrap();
    let tracks = walk
        .tracks()
        .iter()
        .map(|t| {
            let at = |c: usize| c as f32 * d;
            let rotations = (0..cycles)
                .flat_map(|c| t.rotations.iter().skip(usize::from(c > 0)).map(move |k| (c, k)))
                .map(|(c, k)| RotationKey { time: k.time + at(c), rotation: k.rotation })
                .collect();
            let positions = (0..cycles)
                .flat_map(|c| t.positions.iter().skip(usize::from(c > 0)).map(move |k| (c, k)))
                .map(|(c, k)| PositionKey { time: k.time + at(c), position: k.position + stride * c as f32 })
                .collect();
            Track { rotations, positions }
        })
        .collect();
    Clip::new(tracks).unwrap()
}

/// Sixteen poses: the built-in ones, repeated.
fn sixteen_poses() -> Vec<Clip> {
    let names = ["stoop", "crouch", "arms_raised", "sad", "enthusiastic"];
    (0..16).map(|i| posewarp::builtin::clip(names[i % names.len()]).unwrap()).collect()
}

fn layer_of(walk: &Clip, window: SampleWindow) -> posewarp::Result<Layer> {
    let poses = sixteen_poses();
    let refs: Vec<&Clip> = poses.iter().collect();
    Layer::new(LiveWalk::new(walk)?, &refs, LayerConfig { window: Some(window), form: Form::Euler })
}

fn feet_for_layer(seconds: f32) -> posewarp::Result<Feet> {
    let walk = long_walk(seconds);
    let skel = posewarp::builtin::skeleton();
    let layer = layer_of(&walk, SampleWindow::default())?;
    Feet::new(&skel, &walk, &Leg::find(&skel), FeetConfig::default())?.with_footing(&layer)
}

/// A skeleton of `n` bones, each the child of the one before.
fn chain(n: usize) -> Result<Skeleton, String> {
    Skeleton::new(
        (0..n).map(|i| format!("b{i}")).collect(),
        (0..n).map(|i| i.checked_sub(1)).collect(),
        vec![Vec3::Y; n],
    )
    .map_err(|e| e.to_string())
}

fn expect_too_large<T>(r: posewarp::Result<T>) -> Result<String, String> {
    match r {
        Err(Error::TooLarge { what }) => Ok(format!("PW_TOO_LARGE ({what})")),
        Err(e) => Err(format!("wanted PW_TOO_LARGE, got {e}")),
        Ok(_) => Err("wanted PW_TOO_LARGE, got success".into()),
    }
}

/// A BVH chain of `n` joints, each the child of the one before.
fn bvh_chain(n: usize, channels: &str, frames: usize) -> String {
    let mut s = String::from("HIERARCHY\n");
    for j in 0..n {
        let kind = if j == 0 { "ROOT" } else { "JOINT" };
        s += &format!("{kind} j{j}\n{{\nOFFSET 0 1 0\nCHANNELS {channels}\n");
    }
    s += "End Site\n{\nOFFSET 0 1 0\n}\n";
    s += &"}\n".repeat(n);
    let per = if channels.starts_with('0') { 0 } else { 3 };
    s += &format!("MOTION\nFrames: {frames}\nFrame Time: 0.033333\n");
    for _ in 0..frames {
        s += &vec!["0"; per * n].join(" ");
        s += "\n";
    }
    s
}

/// A glTF document whose skin is `chain` joints deep (each joint the child
/// of the one before), under `plain` nodes that are not joints.
fn gltf_chain(plain: usize, chain: usize) -> Vec<u8> {
    let total = plain + chain;
    let nodes: Vec<String> = (0..total)
        .map(|i| {
            let kids = if i + 1 < total { format!(",\"children\":[{}]", i + 1) } else { String::new() };
            format!("{{\"name\":\"n{i}\",\"translation\":[0,1,0]{kids}}}")
        })
        .collect();
    let joints: Vec<String> = (plain..total).map(|i| i.to_string()).collect();
    format!(
        "{{\"asset\":{{\"version\":\"2.0\"}},\"scenes\":[{{\"nodes\":[0]}}],\"nodes\":[{}],\"skins\":[{{\"joints\":[{}]}}],\"animations\":[{{\"channels\":[],\"samplers\":[]}}]}}",
        nodes.join(","),
        joints.join(",")
    )
    .into_bytes()
}

/// Runs `f` on a thread with a 256 KiB stack (engines load on job threads).
fn small_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new().stack_size(256 * 1024).spawn(f).unwrap().join().unwrap()
}

type Case = (&'static str, fn() -> Result<String, String>);

const CASES: &[Case] = &[
    // defect 1: a header's counts no longer size allocations the data does not back
    ("bvh: 4,096 channel-less joints x 65,536 frames", || {
        let text = bvh_chain(4096, "0", 0).replace("Frames: 0", "Frames: 65536");
        let b = bvh::parse(text.as_bytes(), "chain.bvh").map_err(|e| e.to_string())?;
        let keys: usize = b.clip.tracks().iter().map(|t| t.rotations.len()).sum();
        if keys != 4096 {
            return Err(format!("{keys} keys for 4,096 still joints (one each expected)"));
        }
        Ok(format!("loaded, {} bones, one key each", b.skeleton.bone_count()))
    }),
    // defect 2: no recursion on the hierarchy's depth
    ("bvh: load and save a 4,096-deep chain on a 256 KiB stack", || {
        small_stack(|| {
            let text = bvh_chain(4096, "3 Zrotation Xrotation Yrotation", 2);
            let b = bvh::parse(text.as_bytes(), "deep.bvh").map_err(|e| e.to_string())?;
            let out = bvh::write(&b.skeleton, &b.clip, 0.0, 0.0333, 30.0).map_err(|e| e.to_string())?;
            let again = bvh::parse(out.as_bytes(), "again.bvh").map_err(|e| e.to_string())?;
            if again.skeleton != b.skeleton {
                return Err("the saved chain reads back different".into());
            }
            Ok("saved and re-read".into())
        })
    }),
    ("gltf: load a 4,096-deep joint chain on a 256 KiB stack", || {
        small_stack(|| {
            let doc = gltf_chain(0, 4096);
            let m = gltf::parse(&doc, "deep.gltf", None, gltf::AnimationRef::Index(0)).map_err(|e| e.to_string())?;
            Ok(format!("{} bones", m.skeleton.bone_count()))
        })
    }),
    // defect 3: the parent checks are linear (160k plain nodes took over 10 s)
    ("gltf: one joint under 160,000 plain nodes", || {
        let doc = gltf_chain(160_000, 1);
        let m = gltf::parse(&doc, "tall.gltf", None, gltf::AnimationRef::Index(0)).map_err(|e| e.to_string())?;
        Ok(format!("{} bone", m.skeleton.bone_count()))
    }),
    // defect 4: limits that bound the work
    ("warp: 16 bones x 1,048,001 samples builds; its pass band is refused", || {
        let walk = swinging(16, 10.0);
        let cfg = config(69866.6, 15.0);
        let w = Warping::new(&walk, &Clip::pose(&[Quat::from_rotation_y(0.3); 16]).unwrap(), cfg)
            .map_err(|e| e.to_string())?;
        expect_too_large(w.rotation(Source::PassBand, 3, 100.0)).map(|s| format!("warp built; pass band {s}"))
    }),
    ("warp: the same window with smoothing 1 is refused", || {
        let cfg = WarpConfig { smoothing: 1, ..config(69866.6, 15.0) };
        expect_too_large(Warping::new(
            &swinging(16, 10.0),
            &Clip::pose(&[Quat::from_rotation_y(0.3); 16]).unwrap(),
            cfg,
        ))
    }),
    ("filter: the largest accepted bank (21 bones x 50,001 samples, 15 bands)", || {
        let m = MorphData::from_clip(&swinging(21, 10.0), SampleWindow { start: 0.0, end: 3333.4, rate: 15.0 })
            .map_err(|e| e.to_string())?;
        let q = m.pass_band_rotation(3, 100.0).map_err(|e| e.to_string())?;
        Ok(format!("{} bands, finite: {}", m.band_count(), q.is_finite()))
    }),
    ("timewarp: 1,024 bones x 2,048 samples is refused before work", || {
        let m = MorphData::from_clip(&swinging(1024, 10.0), SampleWindow { start: 0.0, end: 136.5, rate: 15.0 })
            .map_err(|e| e.to_string())?;
        expect_too_large(warp_signals(m.signals(), m.signals(), &WorkParams::default()))
    }),
    ("timewarp: the largest accepted character (21 bones, 1,459 x 1,459)", || {
        let m = MorphData::from_clip(&swinging(21, 10.0), SampleWindow { start: 0.0, end: 97.2, rate: 15.0 })
            .map_err(|e| e.to_string())?;
        let w = warp_signals(m.signals(), m.signals(), &WorkParams::default()).map_err(|e| e.to_string())?;
        Ok(format!("{} paths", w.paths.len()))
    }),
    ("timewarp, legacy: the largest accepted character (21 bones, 516 x 516)", || {
        let m = MorphData::from_clip_in(
            &swinging(21, 10.0),
            SampleWindow { start: 0.0, end: 34.34, rate: 15.0 },
            Mode::Legacy,
        )
        .map_err(|e| e.to_string())?;
        let w = warp_signals_in(m.signals(), m.signals(), &WorkParams::default(), Mode::Legacy)
            .map_err(|e| e.to_string())?;
        Ok(format!("{} paths", w.paths.len()))
    }),
    ("timewarp, legacy: one sample more per side is refused", || {
        let m = MorphData::from_clip_in(
            &swinging(21, 10.0),
            SampleWindow { start: 0.0, end: 34.4, rate: 15.0 },
            Mode::Legacy,
        )
        .map_err(|e| e.to_string())?;
        expect_too_large(warp_signals_in(m.signals(), m.signals(), &WorkParams::default(), Mode::Legacy))
    }),
    // #23 item 9: every builder bounded before work
    ("layer: 16 poses x 21 bones over the largest accepted window (12,483 samples)", || {
        let w = SampleWindow { start: 0.0, end: 12482.0, rate: 1.0 };
        let l = layer_of(&posewarp::builtin::walk(), w).map_err(|e| e.to_string())?;
        Ok(format!("{} bytes of deltas", l.bytes()))
    }),
    ("layer: one window sample more is refused", || {
        expect_too_large(layer_of(&posewarp::builtin::walk(), SampleWindow { start: 0.0, end: 12483.0, rate: 1.0 }))
    }),
    ("feet: 16 poses' footing on a 600 s walk", || {
        let f = feet_for_layer(600.0).map_err(|e| e.to_string())?;
        Ok(format!("{} contacts on the left leg", f.contacts(0).len()))
    }),
    ("feet: 16 poses' footing on an 800 s walk is refused", || expect_too_large(feet_for_layer(800.0))),
    ("feet: a 10^5 s walk at 1,000 Hz is refused (no layer)", || {
        let skel = posewarp::builtin::skeleton();
        let walk = long_walk(10.0);
        let mut tracks = walk.tracks().to_vec();
        let last = tracks[1].rotations.last().copied().unwrap();
        tracks[1].rotations.push(RotationKey { time: 1.0e5, rotation: last.rotation });
        let walk = Clip::new(tracks).map_err(|e| e.to_string())?;
        let cfg = FeetConfig { rate: 1000.0, ..FeetConfig::default() };
        expect_too_large(Feet::new(&skel, &walk, &Leg::find(&skel), cfg))
    }),
    ("export: 4,096 bones x 4,097 frames is refused (BVH and glTF)", || {
        let n: usize = 4096;
        let s = chain(n)?;
        let c = swinging(n, 1.0);
        let b = expect_too_large(bvh::write(&s, &c, 0.0, 4.096, 1000.0))?;
        let g = expect_too_large(posewarp::io::gltf_export::write(
            &s,
            &c,
            0.0,
            4.096,
            1000.0,
            "a",
            posewarp::io::gltf_export::Container::Glb,
        ))?;
        Ok(format!("BVH {b}; glTF {g}"))
    }),
    ("skeleton: a 4,096-deep chain composes", || {
        let n: usize = 4096;
        let s = chain(n)?;
        let mut out = vec![Vec3::ZERO; n];
        small_stack(move || s.joint_positions(&swinging(n, 1.0), 0.5, &mut out).map(|_| out[n - 1]))
            .map(|p| format!("tip at {p}"))
            .map_err(|e| e.to_string())
    }),
];

fn run_child(name: &str) -> i32 {
    let case = CASES.iter().find(|(n, _)| *n == name).expect("a known case");
    match (case.1)() {
        Ok(what) => {
            println!("CASE OK: {what}");
            0
        }
        Err(e) => {
            println!("CASE FAILED: {e}");
            1
        }
    }
}

/// Runs one case in a child under the memory limit: whether it passed, and its line.
fn run_case(exe: &std::path::Path, name: &str) -> (bool, String) {
    let start = Instant::now();
    let mut child = Command::new("prlimit")
        .arg(format!("--as={MEMORY}"))
        .arg("--")
        .arg(exe)
        .env("PW_CASE", name)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("prlimit runs");
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if start.elapsed() > HANG_GUARD {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut out = String::new();
    let mut err = String::new();
    child.stdout.take().map(|mut s| s.read_to_string(&mut out));
    child.stderr.take().map(|mut s| s.read_to_string(&mut err));
    let took = start.elapsed().as_secs_f32();
    match status {
        Some(s) if s.success() && out.contains("CASE OK") && err.is_empty() => {
            (true, format!("ok   {name} ({took:.2} s): {}", out.trim().trim_start_matches("CASE OK: ")))
        }
        Some(s) => (false, format!("FAIL {name} ({took:.2} s, {s}): {} {}", out.trim(), err.trim())),
        None => (false, format!("FAIL {name}: hung: still running after {} s (killed)", HANG_GUARD.as_secs())),
    }
}

fn main() {
    if let Ok(name) = std::env::var("PW_CASE") {
        std::process::exit(run_child(&name));
    }
    let exe = std::env::current_exe().unwrap();
    if Command::new("prlimit").arg("--version").output().is_err() {
        println!("limits: prlimit is missing (Debian's util-linux): cannot run the cases under a memory limit");
        println!("0 passed, 1 failed");
        std::process::exit(1);
    }
    // two children at a time (the machine has two cores; each case is single-threaded)
    let next = std::sync::atomic::AtomicUsize::new(0);
    let lines: Vec<std::sync::Mutex<Option<(bool, String)>>> = CASES.iter().map(|_| Default::default()).collect();
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some((name, _)) = CASES.get(i) else { break };
                    *lines[i].lock().unwrap() = Some(run_case(&exe, name));
                }
            });
        }
    });
    let (mut passed, mut failed) = (0, 0);
    for line in lines {
        let (ok, text) = line.into_inner().unwrap().expect("every case ran");
        if ok {
            passed += 1;
        } else {
            failed += 1;
        }
        println!("{text}");
    }
    println!("limits: {passed} passed, {failed} failed");
    std::process::exit(if failed == 0 { 0 } else { 1 });
}
