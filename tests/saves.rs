//! A save never destroys data (#23): a failed save of any kind leaves the
//! target byte for byte as it was, or absent if it was absent, and no
//! temporary in the folder. The failures are real ones: a child process
//! under a 4 KiB file-size limit (SIGXFSZ ignored, so writes fail with
//! EFBIG), and a 64 KiB tmpfs that fills up (mounted by the test: CI runs as
//! root; elsewhere the test fails and says so).

use std::path::{Path, PathBuf};
use std::process::Command;

use posewarp::io::{bvh, gltf_export};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::motion::{LayerMotion, WarpingMotion};
use posewarp::{Source, WarpConfig, Warping, builtin};

/// Every exporter of the core, each to `dir/NAME`, over a file already there
/// (`old` bytes), or to a new name when `old` is None: the statuses, in order.
fn save_all(dir: &Path) -> Vec<(String, Result<(), String>)> {
    let skel = builtin::skeleton();
    let walk = builtin::walk();
    let pose = builtin::clip("crouch").unwrap();
    let warp = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&pose], LayerConfig::default()).unwrap();
    let wm = WarpingMotion { warp: &warp, source: Source::Blended };
    let lm = LayerMotion { layer: &layer, weights: &[1.0], feet: None };
    let mut out = Vec::new();
    for (name, r) in [
        ("clip.bvh", bvh::save(dir.join("clip.bvh"), &skel, &walk, 0.0, 1.0, 60.0)),
        ("warping.bvh", bvh::save(dir.join("warping.bvh"), &skel, &wm, 2.0, 6.0, 30.0)),
        ("layer.bvh", bvh::save(dir.join("layer.bvh"), &skel, &lm, 0.0, 2.0, 30.0)),
        ("clip.glb", gltf_export::save(dir.join("clip.glb"), &skel, &walk, 0.0, 1.0, 60.0, "walk")),
        ("warping.gltf", gltf_export::save(dir.join("warping.gltf"), &skel, &wm, 2.0, 6.0, 30.0, "w")),
        ("layer.glb", gltf_export::save(dir.join("layer.glb"), &skel, &lm, 0.0, 2.0, 30.0, "l")),
    ] {
        out.push((name.to_string(), r.map_err(|e| e.to_string())));
    }
    out
}

const OLD: &[u8] = b"HIERARCHY\nthe file that was here\n";

fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("posewarp-saves-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Each target's bytes after the saves failed: `OLD` where a file was, nothing where none was; no temporaries.
fn check_untouched(dir: &Path, existing: &[&str], results: &[(String, Result<(), String>)]) {
    for (name, r) in results {
        assert!(r.is_err(), "{name}: the save was meant to fail here and did not");
        let path = dir.join(name);
        if existing.contains(&name.as_str()) {
            let now = std::fs::read(&path).unwrap();
            assert!(now == OLD, "{name}: the old file changed: {} bytes now, {} before ({r:?})", now.len(), OLD.len());
        } else {
            assert!(!path.exists(), "{name}: a partial file was left ({r:?})");
        }
    }
    check_no_temporaries(dir);
}

#[test]
fn a_save_that_fails_under_a_file_size_limit_keeps_the_old_file() {
    if let Some(dir) = std::env::var_os("POSEWARP_SAVES_CHILD") {
        // the child: save everything; the parent reads what happened
        for (name, r) in save_all(Path::new(&dir)) {
            println!("\nSAVE {name}: {}", r.err().unwrap_or_else(|| "ok".into()));
        }
        return;
    }
    let dir = fresh_dir("fsize");
    let existing = ["clip.bvh", "warping.bvh", "layer.glb"];
    for n in existing {
        std::fs::write(dir.join(n), OLD).unwrap();
    }
    // every output is over 4 KiB (the exports below write 20 KiB to 300 KiB)
    let exe = std::env::current_exe().unwrap();
    let script = "trap '' XFSZ; exec prlimit --fsize=4096 -- \"$0\" --exact saves::a_save_that_fails_under_a_file_size_limit_keeps_the_old_file --nocapture --test-threads 1";
    let out = Command::new("sh")
        .arg("-c")
        .arg(script)
        .arg(&exe)
        .env("POSEWARP_SAVES_CHILD", &dir)
        .output()
        .expect("sh runs (prlimit is Debian's util-linux)");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "the child failed: {text}{}", String::from_utf8_lossy(&out.stderr));
    let results: Vec<(String, Result<(), String>)> =
        ["clip.bvh", "warping.bvh", "layer.bvh", "clip.glb", "warping.gltf", "layer.glb"]
            .iter()
            .map(|n| {
                let tag = format!("SAVE {n}: ");
                let line =
                    text.lines().find(|l| l.starts_with(&tag)).unwrap_or_else(|| panic!("no line for {n}: {text}"));
                let said = line[tag.len()..].to_string();
                (n.to_string(), if said == "ok" { Ok(()) } else { Err(said) })
            })
            .collect();
    for (n, r) in &results {
        let e = r.as_ref().err().unwrap_or_else(|| panic!("{n} was saved whole under a 4 KiB limit"));
        assert!(e.contains(n) && e.contains("too large"), "{n}: the error names neither the file nor the cause: {e}");
    }
    check_untouched(&dir, &existing, &results);
    // and without the limit the same saves replace the old files whole
    for (n, r) in save_all(&dir) {
        assert!(r.is_ok(), "{n}: {r:?}");
        assert_ne!(std::fs::read(dir.join(&n)).unwrap(), OLD);
    }
    check_no_temporaries(&dir);
    let _ = std::fs::remove_dir_all(&dir);
}

fn check_no_temporaries(dir: &Path) {
    let left: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporaries left: {left:?}");
}

#[test]
fn a_save_that_fills_the_disk_keeps_the_old_file() {
    let dir = fresh_dir("tmpfs");
    let mounted = Command::new("mount").args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"]).arg(&dir).status();
    assert!(
        mounted.is_ok_and(|s| s.success()),
        "could not mount a 64 KiB tmpfs on {} (the test needs root, as CI has)",
        dir.display()
    );
    let existing = ["clip.bvh", "warping.gltf"];
    for n in existing {
        std::fs::write(dir.join(n), OLD).unwrap();
    }
    // fill the disk but for a little: every export below is larger than what is left
    let filler = dir.join("filler");
    let _ = std::fs::write(&filler, vec![7u8; 60 * 1024]);
    let results = save_all(&dir);
    let outcome = std::panic::catch_unwind(|| {
        for (n, r) in &results {
            if let Err(e) = r {
                assert!(
                    e.contains(n) && e.contains("No space left"),
                    "{n}: the error names neither the file nor the cause: {e}"
                );
            }
        }
        check_untouched(&dir, &existing, &results)
    });
    let _ = Command::new("umount").arg(&dir).status();
    let _ = std::fs::remove_dir_all(&dir);
    if let Err(e) = outcome {
        std::panic::resume_unwind(e);
    }
}
