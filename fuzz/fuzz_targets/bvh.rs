//! Fuzzes the BVH parser: any bytes give a result or an error, never a panic,
//! and a file that parses exports and parses again.
#![no_main]

use libfuzzer_sys::fuzz_target;
use posewarp::io::bvh;

fuzz_target!(|data: &[u8]| {
    if let Ok(b) = bvh::parse(data, "fuzz.bvh") {
        let rate = 1.0 / b.frame_time;
        if rate.is_finite() && rate <= 1000.0 && b.frames <= 64 {
            let text = bvh::write(&b.skeleton, &b.clip, 0.0, b.clip.duration(), rate);
            if let Ok(text) = text {
                bvh::parse(text.as_bytes(), "export.bvh").expect("our own export parses");
            }
        }
    }
});
