//! Lists in the docs that name code are checked against the code, as the
//! header is: the handles and the C++ owners in docs/API.md, the commands in
//! docs/CLI.md; the README stays short and its links resolve. (The module
//! table of docs/ARCHITECTURE.md is checked by tests/layers.rs.)

use std::collections::BTreeSet;
use std::path::Path;

fn read(rel: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The first column's code names (`` `name` ``) of the table that follows `heading` in `doc`.
fn table_names(doc: &str, heading: &str) -> Vec<String> {
    let start = doc.find(heading).unwrap_or_else(|| panic!("no heading {heading:?}"));
    let rows = doc[start..].lines().skip_while(|l| !l.starts_with('|')).take_while(|l| l.starts_with('|'));
    rows.skip(2) // the header row and the rule
        .map(|l| l.split('|').nth(1).unwrap().trim().trim_matches('`').to_string())
        .collect()
}

fn differ(what: &str, docs: &[String], code: &BTreeSet<String>) -> Option<String> {
    let listed: BTreeSet<String> = docs.iter().cloned().collect();
    (listed != *code || listed.len() != docs.len()).then(|| {
        let missing: Vec<_> = code.difference(&listed).collect();
        let extra: Vec<_> = listed.difference(code).collect();
        format!("{what}: the docs lack {missing:?} and list {extra:?} the code does not have (or list one twice)")
    })
}

#[test]
fn the_handles_and_the_cpp_owners_are_the_headers() {
    let header = read("include/posewarp.h");
    let handles: BTreeSet<String> = header
        .lines()
        .filter_map(|l| l.strip_prefix("typedef struct "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|n| header.contains(&format!("typedef struct {n} {n};")))
        .map(String::from)
        .collect();
    assert!(handles.len() >= 9, "found only {handles:?} in the header");
    let api = read("docs/API.md");
    let mut problems: Vec<String> = differ("handles", &table_names(&api, "## Handles"), &handles).into_iter().collect();

    // `class Clip : public detail::Handle<pw_clip, pw_clip_free>` -> (posewarp::Clip, pw_clip)
    let hpp = read("include/posewarp.hpp");
    let owners: BTreeSet<String> = hpp
        .lines()
        .filter_map(|l| l.strip_prefix("class "))
        .filter(|l| l.contains(": public detail::Handle<"))
        .map(|l| {
            let name = l.split_whitespace().next().unwrap();
            let handle = l.split("Handle<").nth(1).unwrap().split(',').next().unwrap();
            format!("posewarp::{name} {handle}")
        })
        .collect();
    let start = api.find("## C++").unwrap();
    let listed: Vec<String> = api[start..]
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| {
            let cols: Vec<&str> = l.split('|').map(|c| c.trim().trim_matches('`')).collect();
            format!("{} {}", cols[1], cols[2])
        })
        .collect();
    problems.extend(differ("C++ owners", &listed, &owners));
    let owned: BTreeSet<String> = owners.iter().map(|o| o.split(' ').nth(1).unwrap().to_string()).collect();
    if owned != handles {
        problems.push(format!("handles without a C++ owner: {:?}", handles.difference(&owned).collect::<Vec<_>>()));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_cli_commands_are_the_tools() {
    // the variants of `enum Command` in cli/src/main.rs, as clap names them
    let main = read("cli/src/main.rs");
    let body = &main[main.find("enum Command {").expect("enum Command in cli/src/main.rs")..];
    let body = &body[..body.find("\n}").unwrap()];
    let commands: BTreeSet<String> = body
        .lines()
        .filter(|l| l.starts_with("    ") && !l.starts_with("     "))
        .filter_map(|l| l.trim().strip_suffix(" {").or_else(|| l.trim().strip_suffix(',')))
        .filter(|n| n.chars().next().is_some_and(char::is_uppercase))
        .map(|n| n.to_lowercase())
        .collect();
    assert!(commands.contains("warp") && commands.len() >= 6, "found {commands:?}");
    if let Some(p) = differ("commands", &table_names(&read("docs/CLI.md"), "The commands"), &commands) {
        panic!("{p}");
    }
}

#[test]
fn the_readme_is_short_and_its_links_resolve() {
    let readme = read("README.md");
    let lines = readme.lines().count();
    assert!(lines <= 150, "README.md has {lines} lines; reference material belongs in docs/");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut missing = Vec::new();
    for doc in ["README.md", "docs/API.md", "docs/GUIDE.md", "docs/ARCHITECTURE.md", "docs/LIMITS.md"] {
        let text = read(doc);
        let dir = root.join(doc).parent().unwrap().to_path_buf();
        for link in text.split("](").skip(1).filter_map(|r| r.split(')').next()) {
            let target = link.split('#').next().unwrap();
            if !target.is_empty() && !target.contains("://") && !dir.join(target).exists() {
                missing.push(format!("{doc}: {link}"));
            }
        }
    }
    assert!(missing.is_empty(), "links to nothing: {missing:?}");
}

#[test]
fn the_built_in_tables_are_what_their_script_writes() {
    // src/builtin/data.rs is generated ("edit the script, not this file"):
    // the script run again writes it byte for byte
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = std::process::Command::new("python3").arg(root.join("tools/stickman.py")).output().unwrap_or_else(|e| {
        panic!("cannot run python3 ({e}): tools/stickman.py writes src/builtin/data.rs; install python3")
    });
    assert!(out.status.success(), "tools/stickman.py failed: {}", String::from_utf8_lossy(&out.stderr));
    let written = String::from_utf8(out.stdout).expect("the script writes text");
    assert!(
        written == read("src/builtin/data.rs"),
        "src/builtin/data.rs is not what tools/stickman.py writes: run `python3 tools/stickman.py > src/builtin/data.rs`"
    );
}

#[test]
fn the_docs_find_package_the_version_the_package_accepts() {
    // CMake's config accepts the same major and minor version only
    // (SameMinorVersion), so a snippet asking for another series fails for
    // whoever copies it: README.md asked for 0.1 after the 0.2 bump.
    let version = env!("CARGO_PKG_VERSION");
    let series = version.rsplit_once('.').map_or(version, |(s, _)| s);
    let mut seen = 0;
    let mut docs: Vec<String> = vec!["README.md".into()];
    for e in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs")).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".md") {
            docs.push(format!("docs/{name}"));
        }
    }
    for doc in &docs {
        let text = read(doc);
        for (at, _) in text.match_indices("find_package(posewarp ") {
            let asked = text[at + "find_package(posewarp ".len()..].split([' ', ')']).next().unwrap();
            if !asked.starts_with(|c: char| c.is_ascii_digit()) {
                continue; // no version asked: any is accepted
            }
            assert_eq!(asked, series, "{doc} asks find_package for posewarp {asked}; the package is {version}");
            seen += 1;
        }
    }
    assert!(seen >= 2, "the README's and docs/API.md's find_package lines were not found ({seen})");
}
