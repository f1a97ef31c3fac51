//! Real data for the tests: Debian's assimp-testmodels (CMU BVH captures,
//! glTF samples) and assimp-utils (an independent reader). A missing package
//! fails the test with a message; nothing is skipped.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

pub const BVH_DIR: &str = "/usr/share/assimp/models/BVH";
pub const GLTF_DIR: &str = "/usr/share/assimp/models/glTF2";
pub const CMU_FILES: [&str; 3] = ["01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"];

/// Path of a file shipped by assimp-testmodels, or a failure saying what to install.
pub fn model(rel: &str) -> PathBuf {
    let p = Path::new("/usr/share/assimp/models").join(rel);
    assert!(
        p.exists(),
        "{} is missing: install Debian's assimp-testmodels (apt-get install assimp-testmodels); \
         scripts/test.sh does this",
        p.display()
    );
    p
}

pub fn bvh(name: &str) -> PathBuf {
    model(&format!("BVH/{name}"))
}

/// A scratch directory for one test.
pub fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("posewarp-test-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `assimp export FILE OUT FORMAT` and returns OUT.
pub fn assimp_export(file: &Path, out: &Path, format: &str) -> PathBuf {
    let r = Command::new("assimp").arg("export").arg(file).arg(out).arg(format!("-f{format}")).output();
    let r = r.unwrap_or_else(|e| {
        panic!("cannot run `assimp` ({e}): install Debian's assimp-utils (apt-get install assimp-utils); scripts/test.sh does this")
    });
    assert!(
        r.status.success() && out.exists(),
        "assimp export {} failed: {}",
        file.display(),
        String::from_utf8_lossy(&r.stderr)
    );
    out.to_path_buf()
}

/// assimp's reading of a file, as its JSON export.
pub fn assimp_json(file: &Path, dir: &Path) -> serde_json::Value {
    let out = assimp_export(file, &dir.join("out.assjson"), "assjson");
    serde_json::from_slice(&std::fs::read(out).unwrap()).unwrap()
}
