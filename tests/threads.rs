//! The thread-safety promise (docs/API.md, "Thread safety"): any number of threads
//! may read one handle at once, and data built on first use is built once,
//! by one of them, while the others wait (issue 15). Its own test binary, so
//! no other test builds filter banks while it counts them.

use std::sync::{Arc, Barrier};

use glam::Quat;
use posewarp::{Source, WarpConfig, Warping, builtin, morph};

#[test]
fn many_first_readers_build_the_pass_band_once_and_agree() {
    let warp = Arc::new(Warping::new(&builtin::walk(), &builtin::clip("sad").unwrap(), WarpConfig::default()).unwrap());
    let gained = Arc::new(warp.with_band_gains(&[0.0, 1.0, 2.0, 1.0, 1.0]).unwrap());
    let before = morph::filter_builds();
    let threads = 8;
    let barrier = Arc::new(Barrier::new(threads));
    let handles: Vec<_> = (0..threads)
        .map(|_| {
            let (w, b) = (Arc::clone(&gained), Arc::clone(&barrier));
            std::thread::spawn(move || {
                b.wait();
                let mut out = vec![Quat::IDENTITY; w.bone_count()];
                w.rotations(Source::PassBand, 3.3, &mut out).unwrap();
                out
            })
        })
        .collect();
    let results: Vec<Vec<Quat>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(morph::filter_builds() - before, 1, "the bands were built more than once");
    assert!(results.windows(2).all(|p| p[0] == p[1]), "readers disagree");
    // and what they read is the gained pass band, not the plain walk
    let mut plain = vec![Quat::IDENTITY; warp.bone_count()];
    warp.rotations(Source::Sampled, 3.3, &mut plain).unwrap();
    assert!(results[0].iter().zip(&plain).any(|(a, b)| a.angle_between(*b) > 1e-3));
}
