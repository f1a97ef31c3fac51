//! # posewarp
//!
//! Realtime pose warping after D. Maloney, *Pose Warping for Realtime
//! Animation* (2007): a keyframed walk and a single pose go in; the walk is
//! sampled over a window, turned into per-bone Euler signals, shifted so that
//! it oscillates about the pose (thesis 7.4), turned back into quaternions and
//! blended in from the walk and back out over time. Rotations come out at any time.
//!
//! Data flows one way, one module per stage:
//!
//! ```text
//! Clip --sample--> SampleBank --euler--> Signals [--filter--> bands] [--timewarp--> Signals]
//!      --warp (shift to pose)--> Signals --euler--> SampleBank (baked warp) --Schedule--> rotations at t
//! ```
//!
//! Modules are layered, lowest first, and each imports only layers below it
//! (checked by `tests/layers.rs`, whose list is the one to read): `math`,
//! `trig`, `limits`, `error`, `mode`; `clip`, `skeleton`, `mapping`; `sample`,
//! `schedule`, `euler`, `filter`; `timewarp` (the DP, clean only); `legacy`
//! (the original's arithmetic); `morph`; `warp` (orchestration); `layer` (the
//! live layer); `feet` (contacts, pelvis drop, leg IK); `job` (the per-frame
//! calls as ozz-style jobs); `compose` (jog blends,
//! band warps, the time warp in either mode); `gait` (locomotion cycles
//! blended in step by speed); `motion` (what exporters
//! sample); `builtin`, `io`.
//!
//! ```
//! use posewarp::{builtin, warp::{Source, Warping, WarpConfig}};
//!
//! let walk = builtin::walk();
//! let pose = builtin::clip("stoop").unwrap();
//! let warp = Warping::new(&walk, &pose, WarpConfig::default()).unwrap();
//! let mut out = vec![glam::Quat::IDENTITY; warp.bone_count()];
//! warp.rotations(Source::Blended, 4.0, &mut out).unwrap();
//! ```
//!
//! The C ABI is the crate `posewarp-ffi` (`ffi/`), over this one; its header is
//! `include/posewarp.h`. This crate has no `unsafe`.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod builtin;
pub mod clip;
pub mod compose;
pub mod error;
pub mod euler;
pub mod feet;
pub mod filter;
pub mod gait;
#[cfg(feature = "io")]
pub mod io;
pub mod job;
pub mod layer;
pub mod legacy;
pub mod limits;
pub mod mapping;
pub mod math;
pub mod mode;
pub mod morph;
pub mod motion;
pub mod sample;
pub mod schedule;
pub mod skeleton;
pub mod timewarp;
mod trig;
pub mod warp;

pub use clip::{Clip, PositionKey, RotationKey, Track};
pub use error::{Error, Result};
pub use euler::{Channel, Euler, Signals};
pub use layer::{Form, Layer, LayerConfig, LiveWalk};
pub use mode::Mode;
pub use morph::MorphData;
pub use sample::{SampleBank, SampleWindow};
pub use schedule::Schedule;
pub use skeleton::Skeleton;
pub use warp::{Method, Source, WarpConfig, Warping};
