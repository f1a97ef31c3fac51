//! Fuzzes glTF loading from memory: any bytes give a motion or an error, and
//! no panic reaches the caller.
//!
//! The `gltf` crate (1.4) panics on some malformed documents inside its own
//! validation (for example an out-of-range POSITION accessor, gltf-json
//! mesh.rs); `posewarp::io::gltf` contains those panics and returns an error.
//! libFuzzer's panic hook would abort on the contained panic too, so this
//! target puts the default hook back: a panic that escapes still aborts (the
//! harness aborts when the input function unwinds), a contained one does not.
#![no_main]

use std::sync::Once;

use libfuzzer_sys::fuzz_target;
use posewarp::io::gltf::{self, AnimationRef};

static HOOK: Once = Once::new();

fuzz_target!(|data: &[u8]| {
    HOOK.call_once(|| std::panic::set_hook(Box::new(|_| {})));
    let _ = gltf::animation_names(data, "fuzz.gltf");
    let _ = gltf::parse(data, "fuzz.gltf", None, AnimationRef::Index(0));
});
