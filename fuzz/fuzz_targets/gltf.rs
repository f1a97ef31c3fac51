//! Fuzzes glTF loading from memory: any bytes give a motion or an error, and
//! nothing panics. The loader checks what it reads before the `gltf` crate
//! can panic on it (its contained panics would still print to the host's
//! stderr), so libFuzzer's own hook stays: any panic, contained or not, is a
//! crash here.
#![no_main]

use libfuzzer_sys::fuzz_target;
use posewarp::io::gltf::{self, AnimationRef};

fuzz_target!(|data: &[u8]| {
    let _ = gltf::animation_names(data, "fuzz.gltf");
    let _ = gltf::parse(data, "fuzz.gltf", None, AnimationRef::Index(0));
});
