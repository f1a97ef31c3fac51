//! The built-in stick-man: a 21-bone humanoid, a walk and a run cycle, and five poses.
//!
//! The tables live in `data.rs`, written by `tools/stickman.py`: the legs
//! solved per key to where the feet go (a planted ball of the foot, a swing
//! that clears the ground), the rest of the body from gait curves (see that
//! script for how they were authored and the conventions: y up, facing +z,
//! degrees as heading/pitch/bank).

use glam::{Quat, Vec3};

use crate::clip::{Clip, PositionKey, RotationKey, Track};
use crate::error::{Error, Result};
use crate::euler::{Euler, to_quat};
use crate::skeleton::Skeleton;

#[rustfmt::skip]
mod data;

struct BoneTable {
    name: &'static str,
    parent: Option<usize>,
    offset: [f32; 3],
}

struct ClipTable {
    name: &'static str,
    times: &'static [f32],
    rotations: &'static [&'static [[f32; 3]]],
    root: &'static [[f32; 3]],
}

struct PoseTable {
    name: &'static str,
    rotations: &'static [[f32; 3]],
    root: Option<[f32; 3]>,
}

/// Names of the built-in looping clips.
pub const CLIP_NAMES: [&str; 2] = ["walk", "run"];
/// Names of the built-in poses.
pub const POSE_NAMES: [&str; 5] = ["stoop", "crouch", "arms_raised", "sad", "enthusiastic"];

fn degrees(hpb: [f32; 3]) -> Quat {
    to_quat(Euler::new(hpb[0].to_radians(), hpb[1].to_radians(), hpb[2].to_radians()))
}

/// The built-in skeleton.
pub fn skeleton() -> Skeleton {
    Skeleton::new(
        data::BONES.iter().map(|b| b.name.to_string()).collect(),
        data::BONES.iter().map(|b| b.parent).collect(),
        data::BONES.iter().map(|b| Vec3::from(b.offset)).collect(),
    )
    .expect("the built-in skeleton is valid")
}

fn clip_from(table: &ClipTable) -> Clip {
    let tracks = table
        .rotations
        .iter()
        .enumerate()
        .map(|(bone, keys)| Track {
            rotations: table
                .times
                .iter()
                .zip(keys.iter())
                .map(|(&time, &hpb)| RotationKey { time, rotation: degrees(hpb) })
                .collect(),
            positions: if bone == 0 {
                table
                    .times
                    .iter()
                    .zip(table.root)
                    .map(|(&time, &p)| PositionKey { time, position: Vec3::from(p) })
                    .collect()
            } else {
                Vec::new()
            },
        })
        .collect();
    Clip::new(tracks).expect("the built-in clips are valid")
}

fn pose_from(table: &PoseTable) -> Clip {
    let tracks = table
        .rotations
        .iter()
        .enumerate()
        .map(|(bone, &hpb)| {
            let mut track = Track::constant(degrees(hpb));
            if bone == 0 {
                let position = Vec3::from(table.root.unwrap_or(data::BONES[0].offset));
                track.positions.push(PositionKey { time: 0.0, position });
            }
            track
        })
        .collect();
    Clip::new(tracks).expect("the built-in poses are valid")
}

/// A built-in clip or pose by name: `"walk"`, `"run"` (looping cycles) or one of
/// [`POSE_NAMES`]. A pose is a clip with one key per track.
pub fn clip(name: &str) -> Result<Clip> {
    if let Some(t) = [&data::WALK, &data::RUN].into_iter().find(|t| t.name == name) {
        return Ok(clip_from(t));
    }
    if let Some(t) = data::POSES.iter().find(|t| t.name == name) {
        return Ok(pose_from(t));
    }
    Err(Error::UnknownName { name: name.to_string() })
}

/// The built-in walk cycle (1.1 s, looping).
pub fn walk() -> Clip {
    clip_from(&data::WALK)
}

/// The built-in run cycle (0.7 s, looping).
pub fn run() -> Clip {
    clip_from(&data::RUN)
}
