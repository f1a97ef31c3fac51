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
