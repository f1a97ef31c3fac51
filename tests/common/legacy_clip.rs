//! A clip as the transcription of the original reads it (tests/legacy's
//! `ClipData`): shared by the differential tests and the benches.

use posewarp::Clip;
use posewarp_legacy as orig;

/// `c`'s rotation and position keys, as the transcription's `ClipData`.
pub fn clip_data(c: &Clip) -> orig::ClipData {
    orig::ClipData {
        tracks: c
            .tracks()
            .iter()
            .map(|t| orig::Track {
                rotations: t
                    .rotations
                    .iter()
                    .map(|k| orig::RotKey {
                        time: k.time,
                        x: k.rotation.x,
                        y: k.rotation.y,
                        z: k.rotation.z,
                        w: k.rotation.w,
                    })
                    .collect(),
                positions: t
                    .positions
                    .iter()
                    .map(|k| orig::PosKey { time: k.time, x: k.position.x, y: k.position.y, z: k.position.z })
                    .collect(),
            })
            .collect(),
    }
}
