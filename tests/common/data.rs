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

/// Joint positions in model space at `frame` of animation 0 of assimp's JSON
/// reading (its nodes' rest transforms, replaced by their channels' keys,
/// composed down its hierarchy), by node name.
pub fn assimp_joint_positions(a: &serde_json::Value, frame: usize) -> std::collections::HashMap<String, glam::Vec3> {
    use glam::{Mat4, Quat, Vec3};
    let f = |v: &serde_json::Value| v.as_f64().unwrap() as f32;
    let channels: std::collections::HashMap<&str, &serde_json::Value> =
        a["animations"][0]["channels"].as_array().unwrap().iter().map(|c| (c["name"].as_str().unwrap(), c)).collect();
    let mut out = std::collections::HashMap::new();
    let mut stack = vec![(&a["rootnode"], Mat4::IDENTITY)];
    while let Some((node, parent)) = stack.pop() {
        let name = node["name"].as_str().unwrap();
        let local = match channels.get(name) {
            Some(ch) => {
                let r = ch["rotationkeys"][frame][1].as_array().unwrap();
                let pk = ch["positionkeys"].as_array().unwrap();
                let p = pk[frame.min(pk.len() - 1)][1].as_array().unwrap();
                Mat4::from_rotation_translation(
                    Quat::from_xyzw(f(&r[1]), f(&r[2]), f(&r[3]), f(&r[0])),
                    Vec3::new(f(&p[0]), f(&p[1]), f(&p[2])),
                )
            }
            None => {
                let t: Vec<f32> = node["transformation"].as_array().unwrap().iter().map(f).collect();
                Mat4::from_cols_array(&t.try_into().unwrap()).transpose() // assimp is row-major
            }
        };
        let m = parent * local;
        out.insert(name.to_string(), m.w_axis.truncate());
        for c in node["children"].as_array().into_iter().flatten() {
            stack.push((c, m));
        }
    }
    out
}
