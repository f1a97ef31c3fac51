//! Loading and saving motion: BVH import and export, glTF 2.0 import and export.
//!
//! Behind the default-on cargo feature `io`. Every loader validates as it
//! reads and reports a malformed file as [`crate::Error::Parse`], naming the
//! file and the line, node or accessor; none trusts a count in a header for an
//! allocation.

pub mod atomic;
pub mod bvh;
pub mod gltf;
pub mod gltf_export;
pub mod gltf_insert;
