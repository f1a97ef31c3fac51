//! The committed C header must be what cbindgen makes of this crate today,
//! and its version macros must match Cargo.toml.

use std::path::Path;

fn generate() -> String {
    let root = env!("CARGO_MANIFEST_DIR");
    let config = cbindgen::Config::from_file(Path::new(root).join("cbindgen.toml")).expect("cbindgen.toml");
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(root)
        .with_config(config)
        .generate()
        .expect("cbindgen could not read the ffi crate")
        .write(&mut out);
    String::from_utf8(out).unwrap()
}

#[test]
fn header_is_not_stale() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../include/posewarp.h");
    let fresh = generate();
    if std::env::var_os("POSEWARP_BLESS").is_some() {
        std::fs::write(&path, &fresh).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != fresh {
        let (a, b): (Vec<_>, Vec<_>) = (committed.lines().collect(), fresh.lines().collect());
        let mut diff = String::new();
        let first = a.iter().zip(&b).position(|(x, y)| x != y).unwrap_or(a.len().min(b.len()));
        for l in a.iter().skip(first).take(15) {
            diff += &format!("- {l}\n");
        }
        for l in b.iter().skip(first).take(15) {
            diff += &format!("+ {l}\n");
        }
        panic!(
            "include/posewarp.h is stale (first difference at line {}):\n{diff}\nRegenerate it with \
             `POSEWARP_BLESS=1 cargo test -p posewarp-ffi --test header` and commit it.",
            first + 1
        );
    }
}

#[test]
fn version_macros_match_cargo_toml() {
    let header = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../include/posewarp.h")).unwrap();
    for (name, want) in [
        ("PW_VERSION_MAJOR", env!("CARGO_PKG_VERSION_MAJOR")),
        ("PW_VERSION_MINOR", env!("CARGO_PKG_VERSION_MINOR")),
        ("PW_VERSION_PATCH", env!("CARGO_PKG_VERSION_PATCH")),
    ] {
        let line = header
            .lines()
            .find(|l| l.starts_with(&format!("#define {name} ")))
            .unwrap_or_else(|| panic!("{name} missing from the header"));
        let value = line.split_whitespace().nth(2).unwrap();
        assert_eq!(value, want, "{name} in the header is {value}, Cargo.toml says {want}");
    }
    // SAFETY: pw_version returns a static NUL-terminated string.
    let v = unsafe { std::ffi::CStr::from_ptr(posewarp_ffi::pw_version()) };
    assert_eq!(v.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
}

#[test]
fn the_cpp_header_reaches_every_c_function() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let c = std::fs::read_to_string(root.join("include/posewarp.h")).unwrap();
    let cpp = std::fs::read_to_string(root.join("include/posewarp.hpp")).unwrap();
    let mut missing = Vec::new();
    for line in c.lines().filter(|l| l.contains('(') && !l.trim_start().starts_with(['*', '/', '#'])) {
        let head = line.split('(').next().unwrap();
        let name = head.rsplit(|ch: char| !(ch.is_alphanumeric() || ch == '_')).next().unwrap();
        // called, or named as a handle's free function (`Handle<pw_clip, pw_clip_free>`)
        if name.starts_with("pw_") && !cpp.contains(&format!("{name}(")) && !cpp.contains(&format!("{name}>")) {
            missing.push(name.to_string());
        }
    }
    assert!(missing.is_empty(), "posewarp.hpp does not call: {}", missing.join(", "));
}

/// Every struct of the header with its fields, in order: Rust's layout of
/// each (size, alignment, each field's offset), for the C compiler to check.
macro_rules! layouts {
    ($($t:ident { $($f:ident),* $(,)? }),* $(,)?) => {
        vec![$((
            stringify!($t),
            std::mem::size_of::<$t>(),
            std::mem::align_of::<$t>(),
            vec![$((stringify!($f), std::mem::offset_of!($t, $f))),*],
        )),*]
    };
}

#[test]
fn every_public_struct_has_one_layout_in_rust_and_in_c() {
    // (#30, 5) the header's structs as the C compiler lays them out against
    // the Rust crate's repr(C) structs: size, alignment and every field's
    // offset, checked by _Static_assert in a C file compiled against the
    // committed header; and the list below is the header's (a struct or
    // field added, removed or reordered fails here until it is listed)
    use posewarp_ffi::clip::*;
    use posewarp_ffi::feet::*;
    use posewarp_ffi::gait::*;
    use posewarp_ffi::job::*;
    use posewarp_ffi::layer::*;
    use posewarp_ffi::skeleton::*;
    use posewarp_ffi::timewarp::*;
    use posewarp_ffi::*;
    type Layout = (&'static str, usize, usize, Vec<(&'static str, usize)>);
    let rust: Vec<Layout> = layouts![
        pw_timewarp_params { bend_weight, stretch_weight, kb, eb, ks, es, cs },
        pw_quat { x, y, z, w },
        pw_euler { pitch, heading, bank },
        pw_sample_window { start, end, rate },
        pw_schedule { walk1, blend1, warp, blend2 },
        pw_warp_config { window, schedule, smoothing, method, timewarp },
        pw_rotation_key { time, rotation },
        pw_vec3 { x, y, z },
        pw_position_key { time, position },
        pw_track { rotation_keys, rotation_key_count, position_keys, position_key_count },
        pw_feet_config { height_tolerance, speed_tolerance, merge_gap, min_contact, ramp, rate, align_sole },
        pw_leg { hip, knee, ankle, toe },
        pw_contact { start, end, lock, ramp_in, ramp_out },
        pw_sync_marker { phase, leg, down },
        pw_root_motion { translation, heading },
        pw_leg_state { active, unreachable },
        pw_foot_locks { held, contact, lap, offset, turns, extra },
        pw_ground { height, normal },
        pw_two_bone_ik { start, mid, end, target, pole, soften, weight },
        pw_two_bone_ik_result { start_correction, mid_correction, reached },
        pw_gait_locks { held, lock },
        pw_gait_job {
            gait,
            context,
            phase,
            dt,
            speed,
            ahead,
            style,
            style_weights,
            style_weight_count,
            out,
            out_count,
            root,
            next_phase,
            weights,
            weight_count,
            locks
        },
        pw_layer_job {
            layer,
            at,
            by_phase,
            weights,
            weight_count,
            bone_weights,
            bone_weight_count,
            additive,
            out,
            out_count
        },
        pw_feet_job {
            feet,
            context,
            time,
            weights,
            weight_count,
            ground,
            ground_count,
            rotations,
            count,
            root,
            states,
            state_count,
            locks
        },
        pw_layer_config { window, form, whole_walk },
        pw_transform { rotation, position },
        pw_point { x, y },
        pw_index_pair { target, source },
    ];
    // the header's structs and fields, read from the committed file
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let header = std::fs::read_to_string(root.join("include/posewarp.h")).unwrap();
    let mut in_c: Vec<(String, Vec<String>)> = Vec::new();
    let mut rest = header.as_str();
    while let Some(at) = rest.find("typedef struct pw_") {
        let after = &rest[at + "typedef struct ".len()..];
        let name: String = after.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        let tail = &after[name.len()..];
        rest = tail;
        let Some(body) = tail.strip_prefix(" {") else { continue };
        let end = body.find(&format!("}} {name};")).expect("a struct's closing brace");
        let mut text = body[..end].to_string();
        while let Some(s) = text.find("/*") {
            let e = text[s..].find("*/").map_or(text.len(), |e| s + e + 2);
            text.replace_range(s..e, "");
        }
        let fields = text
            .split(';')
            .map(str::trim)
            .filter(|l| !l.is_empty())
            .map(|l| {
                let l = l.split('[').next().unwrap().trim_end();
                l.rsplit(|c: char| !(c.is_alphanumeric() || c == '_')).next().unwrap().to_string()
            })
            .collect();
        in_c.push((name, fields));
    }
    let listed: Vec<(String, Vec<String>)> =
        rust.iter().map(|(n, _, _, f)| (n.to_string(), f.iter().map(|x| x.0.to_string()).collect())).collect();
    assert_eq!(listed, in_c, "the structs listed here are not the header's (update the list)");
    // the C compiler's layout against Rust's
    let mut c = String::from("#include <stddef.h>\n#include \"posewarp.h\"\n");
    for (name, size, align, fields) in &rust {
        c += &format!("_Static_assert(sizeof(struct {name}) == {size}, \"{name}: size\");\n");
        c += &format!("_Static_assert(_Alignof(struct {name}) == {align}, \"{name}: alignment\");\n");
        for (f, off) in fields {
            c += &format!("_Static_assert(offsetof(struct {name}, {f}) == {off}, \"{name}.{f}: offset\");\n");
        }
    }
    let dir = std::env::temp_dir().join(format!("posewarp_layouts_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("layouts.c");
    std::fs::write(&file, &c).unwrap();
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = std::process::Command::new(&compiler)
        .args(["-std=c11", "-fsyntax-only", "-Wall", "-Werror"])
        .arg(format!("-I{}", root.join("include").display()))
        .arg(&file)
        .output()
        .unwrap_or_else(|e| panic!("no C compiler to check the layouts ({compiler}: {e}); install gcc"));
    assert!(out.status.success(), "the C layouts differ from Rust's:\n{}", String::from_utf8_lossy(&out.stderr));
    let asserts = c.matches("_Static_assert").count();
    assert!(asserts > 150, "{asserts} layout checks");
    std::fs::remove_dir_all(&dir).ok();
}
