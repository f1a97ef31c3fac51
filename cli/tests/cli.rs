//! The `posewarp` command (issue 16) on the built-ins and the CMU captures of
//! Debian's assimp-testmodels: outputs re-read by assimp (an independent
//! reader) and by the library, plots checked as images, crowd determinism,
//! bad command lines and bad files with their exit codes.

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use assert_cmd::cargo::CommandCargoExt;
use glam::Quat;
use posewarp::io::{bvh, gltf};
use posewarp::{Form, Layer, LayerConfig, LiveWalk, SampleWindow};

const BVH: &str = "/usr/share/assimp/models/BVH";

fn cmu(name: &str) -> String {
    let p = Path::new(BVH).join(name);
    assert!(p.exists(), "{} is missing: install Debian's assimp-testmodels (scripts/test.sh does)", p.display());
    p.display().to_string()
}

fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("posewarp-cli-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the command; returns (exit code, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::cargo_bin("posewarp").unwrap().args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Runs the command and expects exit 1 (bad input) with `needle` in its message; returns the message.
fn bad_input(args: &[&str], needle: &str) -> String {
    let (code, _, err) = run(args);
    assert_eq!(code, 1, "posewarp {args:?} exited {code}, not 1: {err}");
    assert!(err.contains(needle), "posewarp {args:?}: the message lacks {needle:?}: {err}");
    err
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "posewarp {args:?} failed: {err}");
    out
}

/// assimp's JSON reading of `file`.
fn assimp(file: &Path) -> serde_json::Value {
    let out = file.with_extension("assjson");
    let r =
        Command::new("assimp").arg("export").arg(file).arg(&out).arg("-fassjson").output().unwrap_or_else(|e| {
            panic!("cannot run assimp ({e}): install Debian's assimp-utils (scripts/test.sh does)")
        });
    assert!(r.status.success(), "assimp export {}: {}", file.display(), String::from_utf8_lossy(&r.stderr));
    serde_json::from_slice(&std::fs::read(out).unwrap()).unwrap()
}

/// The angle between two rotations (q and -q are one): 2 atan2(|a - b|, |a + b|)
/// with b in a's hemisphere, exact near 0 where acos of the dot is not.
fn angle(a: Quat, b: Quat) -> f32 {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    2.0 * (a - b).length().atan2((a + b).length())
}

#[test]
fn help_teaches_and_bad_usage_exits_2() {
    let out = ok(&["--help"]);
    for s in ["warp", "jog", "equalise", "crowd", "plot", "info", "First commands", "Exit codes"] {
        assert!(out.contains(s), "--help lacks {s}:\n{out}");
    }
    assert!(ok(&["warp", "--help"]).contains("--pose"));
    for args in [
        &[][..],
        &["frobnicate"],
        &["warp", "builtin:walk", "-o", "x.bvh"], // no --pose
        &["warp", "builtin:walk", "--pose", "builtin:sad", "--window", "1,2", "-o", "x.bvh"],
        &["warp", "builtin:walk", "--pose", "builtin:sad", "--schedule", "4,3,2,1", "-o", "x.bvh"],
        &["warp", "builtin:walk", "--pose", "builtin:sad", "-o", "x.fbx"],
        &["plot", "builtin:walk", "-o", "x.jpg"],
        &["crowd", "builtin:walk", "--variants", "0", "-o", "d"],
        &["equalise", "builtin:walk", "--gains", "a,b", "-o", "x.bvh"],
    ] {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "posewarp {args:?} exited {code}, not 2: {err}");
        assert!(!err.is_empty(), "posewarp {args:?}: no message");
    }
}

#[test]
fn bad_files_name_the_file_and_where_and_exit_1() {
    let d = scratch("badfiles");
    bad_input(&["info", "/no/such.bvh"], "/no/such.bvh");
    let broken = d.join("broken.bvh");
    std::fs::write(&broken, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n").unwrap();
    let err = bad_input(&["info", broken.to_str().unwrap()], "broken.bvh");
    assert!(err.contains("line 4"), "the message names the line: {err}");
    bad_input(&["warp", "builtin:walk", "--pose", "builtin:nope", "-o", d.join("x.bvh").to_str().unwrap()], "nope");
    // a pose that matches no bone of the walk
    let alien = d.join("alien.bvh");
    std::fs::write(
        &alien,
        "HIERARCHY\nROOT Wing\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  JOINT Tail\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n10 0 0 0 20 0\n",
    )
    .unwrap();
    let out = d.join("none.bvh");
    bad_input(
        &["warp", "builtin:walk", "--pose", alien.to_str().unwrap(), "-o", out.to_str().unwrap()],
        "matches no bone",
    );
    assert!(!out.exists());
    // times outside the clip, frames that are not numbers
    bad_input(
        &["warp", &cmu("01_01.bvh"), "--pose", &format!("{}@999", cmu("01_03.bvh")), "-o", out.to_str().unwrap()],
        "outside the clip",
    );
    // never over an existing output without --force
    let existing = d.join("keep.bvh");
    std::fs::write(&existing, "mine").unwrap();
    bad_input(&["warp", "builtin:walk", "--pose", "builtin:sad", "-o", existing.to_str().unwrap()], "--force");
    assert_eq!(std::fs::read_to_string(&existing).unwrap(), "mine");
    ok(&["warp", "builtin:walk", "--pose", "builtin:sad", "-o", existing.to_str().unwrap(), "--force"]);
    assert!(bvh::load(&existing).is_ok());
    // a gain count that is not the band count
    bad_input(&["equalise", "builtin:walk", "--gains", "1,1", "-o", d.join("eq.bvh").to_str().unwrap()], "gain");
}

#[test]
fn warp_01_01_with_a_pose_of_01_03_is_read_back_by_assimp() {
    let d = scratch("warp-cmu");
    let (walk_file, pose_file) = (cmu("01_01.bvh"), cmu("01_03.bvh"));
    let walk = bvh::load(&walk_file).unwrap();
    let pose = bvh::load(&pose_file).unwrap().clip.pose_at(10.0).unwrap();
    // the library's own warp: the live layer over the whole walk at 15 Hz
    let window = SampleWindow { start: 0.0, end: walk.clip.duration(), rate: 15.0 };
    let layer = Layer::new(
        LiveWalk::new(&walk.clip).unwrap(),
        &[&pose],
        LayerConfig { window: Some(window), form: Form::Euler },
    )
    .unwrap();
    let names = walk.skeleton.names();
    for ext in ["bvh", "glb"] {
        let out = d.join(format!("warped.{ext}"));
        let said = ok(&[
            "warp",
            &walk_file,
            "--pose",
            &format!("{pose_file}@10.0"),
            "--rate",
            "30",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(said.contains("31 of 31 bones warped"), "{said}");
        let a = assimp(&out);
        let ticks = a["animations"][0]["tickspersecond"].as_f64().unwrap_or(1.0).max(1e-9) as f32;
        let f = |v: &serde_json::Value| v.as_f64().unwrap() as f32;
        let (mut worst, mut keys) = (0.0f32, 0);
        let mut rot = vec![Quat::IDENTITY; names.len()];
        for ch in a["animations"][0]["channels"].as_array().unwrap() {
            let Some(b) = names.iter().position(|n| n == ch["name"].as_str().unwrap()) else { continue };
            for key in ch["rotationkeys"].as_array().unwrap().iter().step_by(7) {
                // the key's frame at 30 Hz (assimp prints times with six digits:
                // 21933.3 ms, 0.05 ms off, at which a toe turns 5e-4 rad)
                let t = (f(&key[0]) / ticks * 30.0).round() / 30.0;
                let q = key[1].as_array().unwrap();
                let theirs = Quat::from_xyzw(f(&q[1]), f(&q[2]), f(&q[3]), f(&q[0]));
                layer.evaluate(t, &[1.0], None, &mut rot).unwrap();
                worst = worst.max(angle(theirs, rot[b]));
                keys += 1;
            }
        }
        assert!(keys > 31 * 50, "{ext}: assimp read {keys} keys");
        assert!(worst < 1e-4, "{ext}: assimp's reading is {worst} rad from the library's warp");
    }
}

#[test]
fn a_pose_with_other_bone_names_warps_the_bones_that_match() {
    let d = scratch("warp-boxing");
    let out = d.join("boxing.bvh");
    let walk_file = cmu("01_01.bvh");
    let (code, said, err) = run(&[
        "warp",
        &walk_file,
        "--pose",
        &format!("{}#300", cmu("Boxing_Toes.bvh")),
        "--rate",
        "30",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(said.contains("5 of 31 bones warped"), "{said}");
    assert!(err.contains("warning") && err.contains("LeftUpLeg") && err.contains("keep the walk's motion"), "{err}");
    assert!(!err.contains("Hips,"), "Hips matches and is not listed: {err}");
    // the unmatched bones are the walk's; a matched one is not
    let walk = bvh::load(&walk_file).unwrap();
    let back = bvh::load(&out).unwrap();
    let s = &walk.skeleton;
    let (mut same, mut moved) = (0.0f32, 0.0f32);
    for k in 0..60 {
        let t = k as f32 / 30.0 * 5.0;
        for name in ["LeftUpLeg", "Spine", "RightHand"] {
            let b = s.find(name).unwrap();
            same = same.max(angle(back.clip.rotation(b, t).unwrap(), walk.clip.rotation(b, t).unwrap()));
        }
        let h = s.find("Head").unwrap();
        moved = moved.max(angle(back.clip.rotation(h, t).unwrap(), walk.clip.rotation(h, t).unwrap()));
    }
    assert!(same < 1e-3, "unmatched bones moved by {same} rad");
    assert!(moved > 0.01, "the matched Head did not move ({moved} rad)");
}

#[test]
fn warp_options_mask_schedule_method_feet_and_glb() {
    let d = scratch("warp-options");
    let out = d.join("masked.bvh");
    let said = ok(&[
        "warp",
        "builtin:walk",
        "--pose",
        "builtin:arms_raised",
        "--mask",
        "upperarm_l",
        "upperarm_r",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(said.contains("of 21 bones warped") && !said.contains("21 of 21"), "{said}");
    let walk = posewarp::builtin::walk();
    let back = bvh::load(&out).unwrap();
    let thigh = back.skeleton.find("thigh_l").unwrap();
    assert!(angle(back.clip.rotation(thigh, 0.5).unwrap(), walk.rotation(thigh, 0.5).unwrap()) < 1e-3);
    bad_input(
        &["warp", "builtin:walk", "--pose", "builtin:sad", "--mask", "tail", "-o", d.join("t.bvh").to_str().unwrap()],
        "tail",
    );
    for extra in [
        &["--method", "quat"][..],
        &["--schedule", "0.2,0.4,0.6,0.9", "--weight", "0.5"],
        &["--feet"],
        &["--weight", "-1"],
    ] {
        let out = d.join("opt.glb");
        let mut args = vec!["warp", "builtin:walk", "--pose", "builtin:crouch", "-o", out.to_str().unwrap(), "--force"];
        args.extend_from_slice(extra);
        ok(&args);
        let g = posewarp::io::gltf::load(&out, posewarp::io::gltf::AnimationRef::Index(0)).unwrap();
        assert_eq!(g.skeleton.bone_count(), 21, "{extra:?}");
    }
}

#[test]
fn info_jog_and_equalise() {
    let d = scratch("info-jog-eq");
    let info = ok(&["info", &cmu("01_01.bvh")]);
    for s in ["31 bones", "22.9", "120.0 frames per second", "LeftUpLeg <- LHipJoint", "planted", "frequency bands"] {
        assert!(info.contains(s), "info lacks {s}:\n{info}");
    }
    let jog = d.join("jog.bvh");
    ok(&["jog", "builtin:run", "builtin:walk", "--weight", "0.5", "-o", jog.to_str().unwrap()]);
    let j = bvh::load(&jog).unwrap();
    assert!(j.clip.duration() > 0.8 && j.clip.duration() < 1.2, "jog of {} s", j.clip.duration());
    let eq = d.join("eq.glb");
    ok(&["equalise", "builtin:walk", "--gains", "1,1,1,1", "-o", eq.to_str().unwrap()]);
    let g = posewarp::io::gltf::load(&eq, posewarp::io::gltf::AnimationRef::Index(0)).unwrap();
    let walk = posewarp::builtin::walk();
    // unit gains give the walk back (sampled at 15 Hz and baked)
    let worst = (0..30)
        .map(|k| k as f32 / 30.0)
        .fold(0.0f32, |m, t| m.max(angle(g.clip.rotation(5, t).unwrap(), walk.rotation(5, t).unwrap())));
    assert!(worst < 0.02, "unit gains moved the walk by {worst} rad");
}

#[test]
fn gait_bakes_one_blended_cycle_at_a_speed() {
    // (#28, 4) the walk and the run in step at 1.8 m/s: one cycle between the
    // two cycles' durations, the root carried forward at that speed
    let d = scratch("gait");
    let out = d.join("gait.bvh");
    let said = ok(&["gait", "builtin:run", "builtin:walk", "--speed", "1.8", "-o", out.to_str().unwrap()]);
    assert!(said.contains("one cycle of"), "{said}");
    let g = bvh::load(&out).unwrap();
    let (walk, run_clip) = (posewarp::builtin::walk(), posewarp::builtin::run());
    let t = g.clip.duration();
    assert!(t > run_clip.duration() && t < walk.duration(), "a blended cycle of {t} s");
    let p = |t: f32| g.clip.position(0, t).unwrap().unwrap();
    let travel = ((p(t) - p(0.0)) * glam::Vec3::new(1.0, 0.0, 1.0)).length();
    assert!((travel - 1.8 * t).abs() < 0.02 * 1.8 * t, "travelled {travel} in {t} s");
    // the same set at the walk's own speed is the walk (the weights say so)
    let slow = d.join("slow.bvh");
    let said = ok(&["gait", "builtin:walk", "builtin:run", "--speed", "0.1", "-o", slow.to_str().unwrap()]);
    assert!(said.contains("weights [1.00, 0.00]"), "{said}");
    // bad usage: exit 2 with a message
    let (code, _, err) = run(&["gait", "builtin:walk", "builtin:run", "--speed", "-1", "-o", "x.bvh"]);
    assert!(code == 2 && err.contains("--speed"), "{code}: {err}");
    let (code, _, _) = run(&["gait", "builtin:walk", "--speed", "1", "-o", "x.bvh"]);
    assert_eq!(code, 2, "one cycle");
    bad_input(
        &["gait", "builtin:walk", "builtin:walk", "--speed", "1", "-o", d.join("w.bvh").to_str().unwrap()],
        "same speed",
    );
    // past the run: its cadence and stride warped, up to four times its
    // speed (2.57 m/s); beyond, said
    let (code, out, err) =
        run(&["gait", "builtin:walk", "builtin:run", "--speed", "12", "-o", d.join("fast.bvh").to_str().unwrap()]);
    assert!(code == 0 && (out + &err).contains("past it"), "{code}: {err}");
    // a sweep: one file per speed and the table of speed, weights, cycle and stride
    let sweep = d.join("sweep");
    let figure = d.join("sweep.png");
    let table = ok(&[
        "gait",
        "builtin:walk",
        "builtin:run",
        "--sweep",
        "0.5,3,4",
        "--plot",
        figure.to_str().unwrap(),
        "-o",
        sweep.to_str().unwrap(),
    ]);
    let png = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&figure).unwrap())).read_info().unwrap();
    assert_eq!((png.info().width, png.info().height), (1200, 675), "the sweep's figure");
    let (code, _, err) =
        run(&["gait", "builtin:walk", "builtin:run", "--speed", "1", "--plot", "x.png", "-o", "x.bvh"]);
    assert_eq!(code, 2, "--plot without --sweep: {err}");
    let rows = table.lines().filter(|l| l.contains(".bvh |")).count();
    assert_eq!(rows, 4, "{table}");
    for speed in ["0.500", "1.333", "2.167", "3.000"] {
        let f = sweep.join(format!("gait_{speed}.bvh"));
        assert!(bvh::load(&f).is_ok(), "{} of the sweep", f.display());
    }
    let (code, _, err) =
        run(&["gait", "builtin:walk", "builtin:run", "--sweep", "3,1,4", "-o", sweep.to_str().unwrap()]);
    assert!(code == 2 && err.contains("--sweep"), "{code}: {err}");
}

/// Pixels of each palette colour in a PNG, and its size.
fn colours(file: &Path) -> (u32, u32, Vec<usize>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(file).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let px = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        t => panic!("{t:?}"),
    };
    const PALETTE: [[u8; 3]; 4] = [[31, 119, 180], [214, 39, 40], [44, 160, 44], [148, 103, 189]];
    let mut counts = vec![0; PALETTE.len() + 1];
    for p in buf[..info.buffer_size()].chunks(px) {
        if let Some(i) = PALETTE.iter().position(|c| c[..] == p[..3]) {
            counts[i] += 1;
        }
        if p[..3] != [255, 255, 255] {
            counts[PALETTE.len()] += 1;
        }
    }
    (info.width, info.height, counts)
}

#[test]
fn plots_are_figures_with_their_curves() {
    let d = scratch("plot");
    let fig = d.join("warp.png");
    ok(&[
        "plot",
        "builtin:walk",
        "--pose",
        "builtin:stoop",
        "--bone",
        "thigh_l",
        "--channel",
        "pitch",
        "-o",
        fig.to_str().unwrap(),
    ]);
    let (w, h, c) = colours(&fig);
    assert_eq!((w, h), (1200, 675));
    assert!(c[4] > 20_000, "the figure is nearly blank ({} pixels drawn)", c[4]);
    // walk, warped walk and the pose's level; no fourth curve
    assert!(c[0] > 500 && c[1] > 500 && c[2] > 300, "curves by colour: {c:?}");
    assert_eq!(c[3], 0, "a fourth curve: {c:?}");
    // the walk alone: one curve
    let one = d.join("walk.png");
    ok(&["plot", "builtin:walk", "--bone", "thigh_l", "-o", one.to_str().unwrap()]);
    let (_, _, c) = colours(&one);
    assert!(c[0] > 500 && c[1] == 0 && c[2] == 0, "{c:?}");
    // the bands: the signal and four bands (the built-in walk has four)
    let bands = d.join("bands.png");
    ok(&["plot", "builtin:walk", "--bands", "--bone", "thigh_l", "-o", bands.to_str().unwrap()]);
    let (_, _, c) = colours(&bands);
    assert!(c[..4].iter().all(|&n| n > 200), "{c:?}");
    // the time-warp path, as SVG
    let svg = d.join("tw.svg");
    ok(&["plot", "builtin:walk", "--timewarp", "builtin:run", "-o", svg.to_str().unwrap()]);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") && text.contains("warp path") && text.matches("<polyline").count() >= 2,
        "{}",
        &text[..200.min(text.len())]
    );
    bad_input(&["plot", "builtin:walk", "--bone", "wing", "-o", d.join("x.png").to_str().unwrap()], "wing");
}

#[test]
fn crowd_writes_distinct_loadable_variants_the_same_for_a_seed() {
    let d = scratch("crowd");
    let (a, b, c) = (d.join("a"), d.join("b"), d.join("c"));
    let said = ok(&[
        "crowd",
        "builtin:walk",
        "--variants",
        "200",
        "--seed",
        "7",
        "--poses",
        "builtin:sad",
        "-o",
        a.to_str().unwrap(),
    ]);
    assert!(said.contains("wrote 200 variants"), "{said}");
    ok(&[
        "crowd",
        "builtin:walk",
        "--variants",
        "200",
        "--seed",
        "7",
        "--poses",
        "builtin:sad",
        "--threads",
        "1",
        "-o",
        b.to_str().unwrap(),
    ]);
    ok(&[
        "crowd",
        "builtin:walk",
        "--variants",
        "20",
        "--seed",
        "8",
        "--poses",
        "builtin:sad",
        "-o",
        c.to_str().unwrap(),
    ]);
    let files = |dir: &Path| {
        let mut v: Vec<PathBuf> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
        v.sort();
        v
    };
    let (fa, fb) = (files(&a), files(&b));
    assert_eq!(fa.len(), 200);
    let contents: Vec<Vec<u8>> = fa.iter().map(|f| std::fs::read(f).unwrap()).collect();
    assert_eq!(contents.iter().collect::<HashSet<_>>().len(), 200, "variants repeat");
    for (x, y) in fa.iter().zip(&fb) {
        assert_eq!(
            std::fs::read(x).unwrap(),
            std::fs::read(y).unwrap(),
            "{}: the same seed on 1 thread differs",
            x.display()
        );
    }
    for f in fa.iter().step_by(20) {
        assert_eq!(bvh::load(f).unwrap().skeleton.bone_count(), 21, "{}", f.display());
    }
    assert_ne!(std::fs::read(&files(&c)[0]).unwrap(), contents[0], "another seed gives the same variant");
    // again into the same folder: refused without --force
    bad_input(&["crowd", "builtin:walk", "--variants", "200", "--seed", "7", "-o", a.to_str().unwrap()], "--force");
}

#[test]
fn crowd_shows_progress_on_a_terminal() {
    // indicatif draws only on a terminal: run it under `script`, which gives it one
    let d = scratch("crowd-tty");
    let bin = assert_cmd::cargo::cargo_bin("posewarp");
    let cmd = format!(
        "{} crowd builtin:walk --variants 400 --seed 1 --format glb -o {}",
        bin.display(),
        d.join("o").display()
    );
    let out = Command::new("script")
        .args(["-q", "-e", "-c", &cmd, "/dev/null"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run `script` ({e}): it is in Debian's bsdutils"));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(text.contains("/400 variants"), "no progress bar on the terminal:\n{text}");
    assert!(text.contains("wrote 400 variants"), "{text}");
}

#[test]
fn the_docs_figure_is_what_plot_writes() {
    // docs/CLI.md's plot command, run again: the figure it shows (docs/plot.png)
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let doc = std::fs::read_to_string(root.join("docs/CLI.md")).unwrap();
    let line = doc.lines().find(|l| l.starts_with("posewarp plot")).expect("docs/CLI.md has a plot command");
    let mut args: Vec<String> = line.split('#').next().unwrap().split_whitespace().skip(1).map(String::from).collect();
    let at = args.iter().position(|a| a == "-o").expect("-o in docs/CLI.md's command");
    assert_eq!(args[at + 1], "docs/plot.png");
    let d = scratch("readme-plot");
    args[at + 1] = d.join("plot.png").display().to_string();
    ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let (w, h, fresh) = colours(&d.join("plot.png"));
    let (w0, h0, shown) = colours(&root.join("docs/plot.png"));
    assert_eq!((w, h), (w0, h0));
    for (a, b) in fresh.iter().zip(&shown) {
        assert!(
            (*a as f64 - *b as f64).abs() <= 0.02 * (*b as f64).max(50.0),
            "docs/CLI.md's figure is stale: {fresh:?} vs {shown:?}"
        );
    }
}

#[test]
fn careless_use_is_refused_or_survived() {
    // (#23, 3) --threads has a bound, as --variants has: bad usage, exit 2
    let d = scratch("careless");
    let out = d.join("crowd").display().to_string();
    let (code, _, err) = run(&["crowd", "builtin:walk", "--variants", "2", "--threads", "100000", "-o", &out]);
    assert_eq!(code, 2, "--threads 100000 exited {code}: {err}");
    assert!(err.contains("256"), "the message does not say the bound: {err}");
    // (#23, 9) a crowd's whole output is bounded before any work: 100,000
    // variants of a 23 s capture (about 400 GB of BVH) are bad usage, and
    // nothing is written
    let big = d.join("big").display().to_string();
    let (code, _, err) = run(&["crowd", &cmu("01_01.bvh"), "--variants", "100000", "-o", &big]);
    assert_eq!(code, 2, "100,000 variants of 01_01 exited {code}: {err}");
    assert!(err.contains("at most") && err.contains("variants of this clip"), "no bound in the message: {err}");
    assert!(!d.join("big").exists(), "the refused crowd made its folder");
    // (#23, 5) negative gains, written the natural way
    let eq = d.join("eq.bvh").display().to_string();
    ok(&["equalise", "builtin:walk", "--gains", "-1,-1,-1,-1", "-o", &eq]);
    // (#23, 4) a closed stdout is no panic: the file is written, the exit is 0
    let x = d.join("x.bvh");
    let bin = assert_cmd::cargo::cargo_bin("posewarp");
    let script = format!(
        "\"{}\" warp builtin:walk --pose builtin:crouch -o \"{}\" | true; echo \"status ${{PIPESTATUS[0]}}\"",
        bin.display(),
        x.display()
    );
    let piped = Command::new("bash").arg("-c").arg(&script).output().unwrap();
    let said = String::from_utf8_lossy(&piped.stdout);
    let err = String::from_utf8_lossy(&piped.stderr);
    assert!(said.contains("status 0") && !err.contains("panicked"), "closed stdout: {said} {err}");
    assert!(x.exists());
    // (#23, 6) a write error names the file once
    let nowhere = d.join("none/y.bvh").display().to_string();
    let e = bad_input(&["warp", "builtin:walk", "--pose", "builtin:crouch", "-o", &nowhere], "y.bvh");
    assert_eq!(e.matches("y.bvh").count(), 1, "the path is said more than once: {e}");
}

#[test]
fn a_forced_save_that_fails_keeps_the_file_it_was_replacing() {
    // (#23, 2) under a 4 KiB file-size limit (SIGXFSZ ignored): exit 1, the
    // old file byte for byte, no temporary beside it
    let d = scratch("forced");
    let target = d.join("walk.bvh");
    std::fs::write(&target, b"the old file").unwrap();
    let bin = assert_cmd::cargo::cargo_bin("posewarp");
    for args in [
        format!("warp builtin:walk --pose builtin:crouch --force -o {}", target.display()),
        format!("equalise builtin:walk --gains 1,1,1,1 --force -o {}", target.display()),
        format!("jog builtin:walk builtin:run --weight 0.5 --force -o {}", target.display()),
    ] {
        let out = Command::new("sh")
            .arg("-c")
            .arg(format!("trap '' XFSZ; exec prlimit --fsize=4096 -- \"{}\" {args}", bin.display()))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args}: {err}");
        assert!(err.contains("too large"), "{args}: {err}");
        assert_eq!(std::fs::read(&target).unwrap(), b"the old file", "{args}: the old file changed");
        let names: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 1, "{args}: temporaries left: {names:?}");
    }
}

#[test]
fn glb_animation_errors_name_the_file_and_at_signs_in_file_names_work() {
    // (#23, 6)
    let d = scratch("names");
    let glb = d.join("w.glb").display().to_string();
    ok(&["warp", "builtin:walk", "--pose", "builtin:crouch", "-o", &glb]);
    let e = bad_input(&["info", &format!("{glb}#nope")], "nope");
    assert!(e.contains("w.glb"), "the file is not named: {e}");
    let at = d.join("take@2.bvh").display().to_string();
    ok(&["warp", "builtin:walk", "--pose", "builtin:crouch", "-o", &at]);
    let out = d.join("o.bvh").display().to_string();
    ok(&["warp", "builtin:walk", "--pose", &at, "-o", &out]);
    ok(&["warp", "builtin:walk", "--pose", &format!("{at}@0.5"), "-o", &out, "--force"]);
}

#[test]
fn the_quality_gate_holds_over_the_corpus() {
    // (#24) CI's gate: no spike and no non-unit output over the corpus (6 seeded
    // cases a clip; docs/QUALITY.md has 12). On the tree before the layer's
    // fixes the gate's first version found 70 spikes (the hips turning 2.05 rad in a 240th of
    // a second) and weight 0 off the keys on tracks keyed at different times.
    let _ = cmu("01_01.bvh"); // says what to install when the captures are missing
    let (code, out, err) = run(&["qa", "--cases", "6", "--gate"]);
    assert_eq!(code, 0, "the quality gate failed:\n{out}\n{err}");
    let all = out.lines().find(|l| l.starts_with("| all |")).expect("a total row");
    let cells: Vec<&str> = all.split('|').map(str::trim).collect();
    assert_eq!((cells[5], cells[7], cells[8]), ("0", "0", "0"), "spikes, non-unit, weight-0 ulps: {all}");
    assert_eq!(cells[11], "0", "joint spikes by forward kinematics: {all}");
    assert!(out.contains("| 01_01 | CMU ASF | both legs |"), "the rig conventions' legs table is missing:\n{out}");
    assert!(cells[4].parse::<usize>().unwrap() > 1_000_000, "too few bone-frames measured: {all}");
    let full: f64 = cells[9].parse().unwrap();
    assert!(full <= 1e-5, "full weight is {full} rad off the warp at the window's samples");
    // the live gait blend over the corpus's walk and run variants (#28): no spike, no non-unit output
    let gait = out
        .lines()
        .find(|l| l.starts_with("| all | ") && l.as_bytes().get(8).is_some_and(u8::is_ascii_digit))
        .expect("the gait table's total row");
    let g: Vec<&str> = gait.split('|').map(str::trim).collect();
    assert!(g[3].parse::<usize>().unwrap() > 500_000, "too few gait bone-frames: {gait}");
    assert_eq!((g[4], g[6]), ("0", "0"), "gait spikes, non-unit or phase off: {gait}");
    // a bad argument is usage
    let (code, _, _) = run(&["qa", "--cases", "0"]);
    assert_eq!(code, 2);
}

#[path = "../../tests/common/blender.rs"]
mod blender;

#[test]
fn blender_opens_what_the_tool_writes() {
    // (#30, 1) `posewarp warp ... -o x.bvh` and `-o x.glb`, imported by
    // Blender's own importers: every bone at our own reading of the same
    // file (posewarp's loader and forward kinematics), within 1 mm and 1e-3 rad
    let d = scratch("blender");
    for file in ["warp.bvh", "warp.glb"] {
        let out = d.join(file);
        ok(&["warp", "builtin:walk", "--pose", "builtin:crouch", "--rate", "30", "-o", out.to_str().unwrap()]);
        let (skel, clip) = if file.ends_with(".bvh") {
            let b = bvh::load(&out).unwrap();
            (b.skeleton, b.clip)
        } else {
            let g = posewarp::io::gltf::load(&out, posewarp::io::gltf::AnimationRef::Index(0)).unwrap();
            (g.skeleton, g.clip)
        };
        let ours = blender::our_joints(&skel, &clip);
        let (far, turn) = blender::compare(&skel, &ours, &blender::blender_heads(&out));
        eprintln!("{file} from the tool: Blender's joints within {far:.2e} m and {turn:.2e} rad of ours");
        assert!(far <= 1e-3 && turn <= 1e-3, "{file}: {far} m, {turn} rad");
    }
}

#[path = "../../tests/common/threejs.rs"]
mod threejs;

#[test]
fn three_js_plays_what_the_tool_writes() {
    // (#30, 2) `posewarp warp ... --feet -o x.glb` played by three.js's
    // AnimationMixer in headless Chromium: every bone at our own reading of
    // the same file, within 1 mm and 1e-3 rad
    let d = scratch("threejs");
    let out = d.join("warp.glb");
    ok(&["warp", "builtin:walk", "--pose", "builtin:crouch", "--feet", "--rate", "30", "-o", out.to_str().unwrap()]);
    let g = posewarp::io::gltf::load(&out, posewarp::io::gltf::AnimationRef::Index(0)).unwrap();
    let times: Vec<f32> = [0usize, 3, 7, 12, 20, 31].iter().map(|&f| f as f32 / 30.0).collect();
    let ours = threejs::our_joints(&g.skeleton, &g.clip, &times);
    let (_, theirs) = threejs::read(&out, None, &times, None);
    let (far, turn) = threejs::compare(&g.skeleton, &ours, &theirs);
    eprintln!("warp.glb from the tool: three.js's joints within {far:.2e} m and {turn:.2e} rad of ours");
    assert!(far <= 1e-3 && turn <= 1e-3, "{far} m, {turn} rad");
}

#[test]
fn warp_goes_into_the_users_own_gltf() {
    // (#30, 3) `posewarp warp hero.glb#Walk --pose hero.glb#Crouch@0.4 -o
    // out.glb --name N`: the walk's own document written back with the warp
    // added; its other animations, nodes and bytes kept. The user's file
    // here has two animations, each made by the tool.
    let d = scratch("into");
    let p = |f: &str| d.join(f).to_str().unwrap().to_string();
    ok(&["warp", "builtin:walk", "--pose", "builtin:stoop", "--rate", "30", "-o", &p("one.glb")]);
    let said = ok(&[
        "warp",
        &format!("{}#one", p("one.glb")),
        "--pose",
        "builtin:crouch",
        "-o",
        &p("hero.glb"),
        "--name",
        "Crouch",
    ]);
    assert!(said.contains("added to") && said.contains("\"Crouch\""), "{said}");
    assert_eq!(gltf::load_animation_names(d.join("hero.glb")).unwrap(), ["one", "Crouch"]);
    let hero = format!("{}#one", p("hero.glb"));
    let pose = format!("{}#Crouch@0.4", p("hero.glb"));
    ok(&["warp", &hero, "--pose", &pose, "--feet", "-o", &p("out.glb"), "--name", "Crouched"]);
    // the document as it was, the animation added: JSON apart from the
    // added items, the binary chunk's old bytes
    let parts = |f: &str| {
        let data = std::fs::read(d.join(f)).unwrap();
        let len = u32::from_le_bytes(data[12..16].try_into().unwrap()) as usize;
        let json: serde_json::Value = serde_json::from_slice(&data[20..20 + len]).unwrap();
        (json, data[28 + len..].to_vec())
    };
    let ((before, old_bin), (mut after, new_bin)) = (parts("hero.glb"), parts("out.glb"));
    assert_eq!(&new_bin[..old_bin.len()], &old_bin[..]);
    for key in ["animations", "accessors", "bufferViews"] {
        let old = before[key].as_array().unwrap().len();
        let tail: Vec<_> = after[key].as_array_mut().unwrap().drain(old..).collect();
        if key == "animations" {
            assert_eq!(tail.len(), 1);
            assert_eq!(tail[0]["name"], "Crouched");
        }
    }
    after["buffers"][0]["byteLength"] = before["buffers"][0]["byteLength"].clone();
    assert_eq!(after, before, "the rest of the document changed");
    // three.js plays the added animation at our own reading of it
    let g = gltf::load(d.join("out.glb"), gltf::AnimationRef::Name("Crouched")).unwrap();
    let times: Vec<f32> = [0usize, 4, 9, 15, 22, 30].iter().map(|&f| f as f32 / 30.0).collect();
    let (names, theirs) = threejs::read(&d.join("out.glb"), Some("Crouched"), &times, None);
    assert_eq!(names, ["one", "Crouch", "Crouched"]);
    let (far, turn) = threejs::compare(&g.skeleton, &threejs::our_joints(&g.skeleton, &g.clip, &times), &theirs);
    assert!(far <= 1e-3 && turn <= 1e-3, "{far} m, {turn} rad");
    // refused clearly: a name taken, a container changed, --name without a glTF walk
    let (code, _, err) = run(&["warp", &hero, "--pose", &pose, "-o", &p("x.glb"), "--name", "Crouch"]);
    assert!(code != 0 && err.contains("already has an animation"), "{err}");
    let (code, _, err) = run(&["warp", &hero, "--pose", &pose, "-o", &p("x.gltf"), "--name", "New"]);
    assert!(code != 0 && err.contains("--name"), "{err}");
    let (code, _, err) = run(&["warp", "builtin:walk", "--pose", &pose, "-o", &p("x.glb"), "--name", "New"]);
    assert!(code != 0 && err.contains("--name"), "{err}");
    assert!(!d.join("x.glb").exists() && !d.join("x.gltf").exists());
    // --skeleton-only writes the fresh document as before
    ok(&["warp", &hero, "--pose", &pose, "-o", &p("bare.glb"), "--skeleton-only"]);
    assert_eq!(gltf::load_animation_names(d.join("bare.glb")).unwrap(), ["bare"]);
}

#[test]
fn gait_feet_bakes_a_loop_with_its_planted_feet_still() {
    // (#28) `gait ... --feet`: the feet pass after the blend, locks carried
    // frame to frame over a cycle of run-in, so the baked cycle's planted
    // feet stay where they land in the world (the file's root travels at
    // the speed) and the file loops. At a blended speed, below the walk
    // (stride warped to 0.56) and past the run (1.36): planted ankles
    // within 0.5 cm over each contact with the pass (without it 4.4 and 7.9
    // cm at the first two; 0.6 at the third, where the stride warp alone
    // nearly holds them).
    use posewarp::gait::GaitSet;
    let d = scratch("gait_feet");
    let (skel, walk, run_clip) =
        (posewarp::builtin::skeleton(), posewarp::builtin::walk(), posewarp::builtin::clip("run").unwrap());
    let gait = GaitSet::new(&skel, &[&walk, &run_clip]).unwrap();
    let legs = posewarp::feet::Leg::find(&skel);
    let mut unplanted = 0.0f32;
    for speed in [0.6f32, 1.8, 3.5] {
        let skate = |feet: bool| {
            let out = d.join(format!("g_{speed}_{feet}.bvh"));
            let mut args = vec!["gait", "builtin:walk", "builtin:run", "--speed"];
            let s = speed.to_string();
            args.push(&s);
            if feet {
                args.push("--feet");
            }
            args.extend(["--rate", "60", "-o", out.to_str().unwrap()]);
            ok(&args);
            let b = bvh::load(&out).unwrap();
            let mut w = [0.0f32; 2];
            gait.weights_for_speed(speed, &mut w).unwrap();
            let n = b.skeleton.bone_count();
            let (mut rot, mut scratch_m, mut j) = (
                vec![Quat::IDENTITY; n],
                vec![posewarp::skeleton::ModelTransform { rotation: Quat::IDENTITY, position: glam::Vec3::ZERO }; n],
                vec![glam::Vec3::ZERO; n],
            );
            let frames = (b.clip.duration() * 60.0).round() as usize;
            let mut worst = 0.0f32;
            for leg in &legs {
                let l = legs.iter().position(|x| x == leg).unwrap();
                let mut began: Option<glam::Vec3> = None;
                // two laps of the loop: a contact over the loop's end is measured whole
                for k in 0..2 * frames {
                    let (lap, f) = (k / frames, k % frames);
                    let t = f as f32 / 60.0;
                    // (one cycle of the file is one of the gait's: its
                    // cadence outside the cycles' speeds is not the blend's own)
                    let c = gait.contact(l, t / b.clip.duration(), &w).unwrap();
                    b.clip.rotations(t, &mut rot).unwrap();
                    let root = b
                        .clip
                        .position(0, t)
                        .unwrap()
                        .map(|p| p + gait.direction() * speed * b.clip.duration() * lap as f32);
                    b.skeleton.joint_positions_from(&rot, root, &mut scratch_m, &mut j).unwrap();
                    let a = j[leg.ankle] * glam::Vec3::new(1.0, 0.0, 1.0);
                    if c >= 0.999 {
                        let first = *began.get_or_insert(a);
                        if lap == 1 || f > frames / 2 {
                            worst = worst.max((a - first).length());
                        }
                    } else {
                        began = None;
                    }
                }
            }
            worst * 100.0
        };
        let (with, without) = (skate(true), skate(false));
        // the loop's seam steps no further than its other frames do
        let b = bvh::load(d.join(format!("g_{speed}_true.bvh"))).unwrap();
        let n = b.skeleton.bone_count();
        let keys = (b.clip.duration() * 60.0).round() as usize;
        let (mut prev, mut now) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
        let (mut inside, mut seam) = (0.0f32, 0.0f32);
        for k in 1..=keys {
            b.clip.rotations((k - 1) as f32 / 60.0, &mut prev).unwrap();
            b.clip.rotations(k as f32 / 60.0, &mut now).unwrap();
            let step = prev.iter().zip(&now).map(|(a, b)| a.angle_between(*b)).fold(0.0, f32::max);
            if k == keys { seam = step } else { inside = inside.max(step) }
        }
        assert!(
            seam <= 1.5 * inside,
            "at {speed}: the loop's seam turns a bone {seam} rad, its frames at most {inside}"
        );
        eprintln!("gait at {speed}: planted ankles move {with:.3} cm with --feet, {without:.2} without");
        assert!(with <= 0.5, "at {speed}: planted feet slide {with} cm with the pass");
        unplanted = unplanted.max(without);
    }
    // (the measure sees the blend's own sliding feet)
    assert!(unplanted > 1.0, "no speed needs the pass ({unplanted} cm)");
}
