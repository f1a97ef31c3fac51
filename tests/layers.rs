//! The stages import in one direction only (`lib.rs`, `docs/ARCHITECTURE`):
//! this test reads every `crate::` path in `src/` and fails when a module
//! names one at or above its own layer, which rules out import cycles, and
//! when code names a module through an inline path instead of a `use` line
//! at the top of the file, where the dependencies are visible.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The top-level modules, lowest first. A module may name only modules
/// before it. A new module must be placed here.
const LAYERS: &[&str] = &[
    "math", "trig", "limits", "error", "mode", // the vocabulary every stage uses
    "clip", "skeleton", "mapping", // data the caller gives us
    "sample", "schedule", "euler", "filter",   // signal stages
    "timewarp", // the DP and its params; knows no legacy
    "legacy",   // the original's arithmetic
    "morph",    // the CMorphData role: bank + signals + bands
    "warp",     // orchestration: build once, evaluate per frame
    "layer",    // the live layer an engine drives
    "feet",     // contacts, pelvis drop, leg IK after the warp
    "job",      // the per-frame calls in ozz's job shape
    "compose",  // jog blends, band warps
    "gait",     // locomotion cycles blended in step by speed
    "motion",   // what exporters sample: clips, warps, layers
    "builtin", "io", // data in and out
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The top-level module a file belongs to (`src/timewarp/dp.rs` -> `timewarp`).
fn module_of(src: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next().unwrap().as_os_str().to_str().unwrap();
    first.trim_end_matches(".rs").to_string()
}

/// Every `crate::NAME` in `text`, with the line it is on.
fn crate_paths(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (ln, line) in text.lines().enumerate() {
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            let before = rest[..i].chars().last();
            rest = &rest[i + 7..];
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                continue; // e.g. `posewarp_crate::`
            }
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            if !name.is_empty() {
                out.push((ln + 1, name));
            }
            // `use crate::{a, b::c}`: each group member is a module too
            if let Some(group) = rest.strip_prefix('{') {
                let group: String = group.chars().take_while(|&c| c != '}').collect();
                for part in group.split(',') {
                    let m: String = part.trim().chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
                    if !m.is_empty() {
                        out.push((ln + 1, m));
                    }
                }
            }
        }
    }
    out
}

fn is_use_line(line: &str) -> bool {
    let t = line.trim_start();
    t.starts_with("use crate::") || t.starts_with("pub use crate::") || t.starts_with("pub(crate) use crate::")
}

fn is_comment(line: &str) -> bool {
    line.trim_start().starts_with("//")
}

#[test]
fn modules_import_only_lower_layers_and_only_at_the_top() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m);
    let mut problems = BTreeSet::new();
    for file in &files {
        if file.file_name().unwrap() == "lib.rs" {
            continue;
        }
        let module = module_of(&src, file);
        let Some(own) = rank(&module) else {
            problems.insert(format!("{}: module `{module}` is not in LAYERS", file.display()));
            continue;
        };
        let text = std::fs::read_to_string(file).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        for (ln, name) in crate_paths(&text) {
            let line = lines[ln - 1];
            // In doc comments, links to the crate root's re-exports are not module names.
            let Some(r) = rank(&name) else {
                if !is_comment(line) && name.chars().next().is_some_and(|c| c.is_lowercase()) {
                    problems.insert(format!("{}:{ln}: `crate::{name}` is not a module in LAYERS", file.display()));
                }
                continue;
            };
            if r > own || (r == own && name != module) {
                problems.insert(format!(
                    "{}:{ln}: `{module}` names `{name}`, which is not below it (LAYERS order)",
                    file.display()
                ));
            }
            if !is_comment(line) && !is_use_line(line) && name != module {
                problems.insert(format!(
                    "{}:{ln}: inline path `crate::{name}::` in code: import it with a `use` line at the top",
                    file.display()
                ));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} layering problem(s):\n{}",
        problems.len(),
        problems.into_iter().collect::<Vec<_>>().join("\n")
    );
}

#[test]
fn the_checker_sees_a_cycle_and_an_inline_path() {
    // `crate::warp` named from `sample` (a layer below it) and an inline path.
    let text = "use crate::warp::Warping;\nfn f() { crate::clip::loop_time(0.0, 1.0); }\n";
    let paths = crate_paths(text);
    assert_eq!(paths, [(1, "warp".to_string()), (2, "clip".to_string())]);
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m).unwrap();
    assert!(rank("warp") > rank("sample"));
    assert!(!is_use_line(text.lines().nth(1).unwrap()));
    assert_eq!(
        crate_paths("use crate::{clip::Clip, error};").iter().map(|p| p.1.as_str()).collect::<Vec<_>>(),
        ["clip", "error"]
    );
}

#[test]
fn the_docs_list_the_layers_in_order() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // docs/ARCHITECTURE.md's module table, in order
    let arch = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md")).unwrap();
    let start = arch.find("| module |").expect("docs/ARCHITECTURE.md has the module table");
    let table: Vec<String> = arch[start..]
        .lines()
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| l.split('|').nth(1).unwrap().trim().trim_matches('`').to_string())
        .collect();
    assert_eq!(table, LAYERS, "docs/ARCHITECTURE.md's module table is not LAYERS");
    // lib.rs's doc list names every layer, in order
    let lib = std::fs::read_to_string(root.join("src/lib.rs")).unwrap();
    let list = &lib[lib.find("//! Modules are layered").expect("lib.rs lists the modules")..];
    let list = &list[..list.find("\n//!\n").unwrap()];
    let named: Vec<&str> = list.split('`').skip(1).step_by(2).filter(|w| LAYERS.contains(w)).collect();
    assert_eq!(named, LAYERS, "src/lib.rs's module list is not LAYERS");
    // and every top-level module of src/ is a layer
    let mut mods: Vec<String> = std::fs::read_dir(root.join("src"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap() != "lib.rs")
        .map(|p| p.file_stem().unwrap().to_str().unwrap().to_string())
        .collect();
    mods.sort();
    let mut layers: Vec<String> = LAYERS.iter().map(|s| s.to_string()).collect();
    layers.sort();
    assert_eq!(mods, layers, "src/ and LAYERS differ");
}
