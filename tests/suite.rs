//! The core's integration tests, one binary with a module per file (one
//! link instead of seventeen; CI's time is mostly building). `limits` (its
//! own main, each case in a child process), `no_panic` (a process-wide
//! panic hook) and `threads` (a process-wide count of filter builds) stay
//! binaries of their own.

#[path = "common/mod.rs"]
mod common;
#[path = "common/data.rs"]
mod data;

#[path = "batch.rs"]
mod batch;
#[path = "blender.rs"]
mod blender;
#[path = "clip.rs"]
mod clip;
#[path = "docs.rs"]
mod docs;
#[path = "euler.rs"]
mod euler;
#[path = "feet.rs"]
mod feet;
#[path = "feet_cmu.rs"]
mod feet_cmu;
#[path = "feet_export.rs"]
mod feet_export;
#[path = "feet_ground.rs"]
mod feet_ground;
#[path = "filter.rs"]
mod filter;
#[path = "gait.rs"]
mod gait;
#[path = "ik.rs"]
mod ik;
#[path = "io_bvh.rs"]
mod io_bvh;
#[path = "io_gltf.rs"]
mod io_gltf;
#[path = "io_gltf_export.rs"]
mod io_gltf_export;
#[path = "io_gltf_insert.rs"]
mod io_gltf_insert;
#[path = "layer.rs"]
mod layer;
#[path = "layer_additive.rs"]
mod layer_additive;
#[path = "layers.rs"]
mod layers;
#[path = "legacy_diff.rs"]
mod legacy_diff;
#[path = "legacy_timewarp.rs"]
mod legacy_timewarp;
#[path = "saves.rs"]
mod saves;
#[path = "threejs.rs"]
mod threejs;
#[path = "timewarp.rs"]
mod timewarp;
#[path = "warp.rs"]
mod warp;
