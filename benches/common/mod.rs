//! Shared by the benches: a 35-bone clip, the thesis's character size.

use glam::Quat;
use posewarp::{Clip, Track};

/// `base`'s tracks repeated to 35 bones, each turned a little about y so no two are identical.
pub fn clip35(base: &Clip) -> Clip {
    let n = base.bone_count();
    Clip::new(
        (0..35)
            .map(|i| {
                let mut t: Track = base.tracks()[i % n].clone();
                for k in &mut t.rotations {
                    k.rotation = Quat::from_rotation_y(0.05 * i as f32) * k.rotation;
                }
                t
            })
            .collect(),
    )
    .unwrap()
}
