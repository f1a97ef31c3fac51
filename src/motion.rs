//! Anything an exporter can sample at any time, as one trait: a clip, a
//! finished warp read from one of its sources, a live layer at fixed weights
//! with the feet pass after it. The BVH and glTF exporters both take a
//! [`Motion`]; neither knows what is behind it.

use glam::{Quat, Vec3};

use crate::clip::Clip;
use crate::error::{Error, Result};
use crate::feet::Feet;
use crate::layer::Layer;
use crate::limits::MAX_EXPORT_KEYS;
use crate::sample::SampleWindow;
use crate::skeleton::Skeleton;
use crate::warp::{Source, Warping};

/// Something that can be sampled at any time: a clip, a finished warp.
pub trait Motion {
    /// Number of bones.
    fn bone_count(&self) -> usize;
    /// Rotations (and, where animated, translations) of every bone at `time`.
    fn sample(&self, time: f32, rotations: &mut [Quat], translations: &mut [Option<Vec3>]) -> Result<()>;
}

impl Motion for Clip {
    fn bone_count(&self) -> usize {
        Clip::bone_count(self)
    }
    fn sample(&self, time: f32, rotations: &mut [Quat], translations: &mut [Option<Vec3>]) -> Result<()> {
        // Clamped, not looped: an export covers the clip itself.
        for (b, (r, t)) in rotations.iter_mut().zip(translations.iter_mut()).enumerate() {
            *r = self.rotation_clamped(b, time)?;
            *t = self.position_clamped(b, time)?;
        }
        Ok(())
    }
}

/// A warp read from one of its sources, as a [`Motion`].
pub struct WarpingMotion<'a> {
    /// The warp.
    pub warp: &'a Warping,
    /// Which of its motions.
    pub source: Source,
}

impl Motion for WarpingMotion<'_> {
    fn bone_count(&self) -> usize {
        self.warp.bone_count()
    }
    fn sample(&self, time: f32, rotations: &mut [Quat], translations: &mut [Option<Vec3>]) -> Result<()> {
        self.warp.rotations(self.source, time, rotations)?;
        let walk = self.warp.walk();
        for (b, t) in translations.iter_mut().enumerate() {
            *t = if walk.has_positions(b) { Some(self.warp.position(self.source, b, time)?) } else { None };
        }
        Ok(())
    }
}

/// A live layer at fixed weights, with the feet pass after it when given,
/// as a [`Motion`]: so the fixed walk can be opened in Blender.
pub struct LayerMotion<'a> {
    /// The layer.
    pub layer: &'a Layer,
    /// One weight per pose.
    pub weights: &'a [f32],
    /// The feet pass, given the same weights (as [`Feet::apply_weights`]
    /// takes them live: one per pose for feet with the layer's footing).
    pub feet: Option<&'a Feet>,
}

impl Motion for LayerMotion<'_> {
    fn bone_count(&self) -> usize {
        self.layer.bone_count()
    }
    fn sample(&self, time: f32, rotations: &mut [Quat], translations: &mut [Option<Vec3>]) -> Result<()> {
        self.layer.evaluate(time, self.weights, None, rotations)?;
        let walk = self.layer.walk().clip();
        for (b, t) in translations.iter_mut().enumerate() {
            *t = walk.position(b, time)?;
        }
        if let Some(feet) = self.feet {
            let mut root = translations[0].unwrap_or(feet.skeleton().offsets()[0]);
            // the live pass's own call (an export, not a frame: a context
            // per sample is cheap beside the file)
            feet.apply_in(&mut feet.context()?, time, self.weights, rotations, &mut root)?;
            translations[0] = Some(root);
        }
        Ok(())
    }
}

/// The frames an export of `motion` on `skeleton` from `start` to `end` at
/// `rate` Hz writes (one when `start == end`), at most `max`, and their
/// window; fails for a motion of another bone count or a bad window.
pub fn export_frames(
    skeleton: &Skeleton,
    motion: &dyn Motion,
    start: f32,
    end: f32,
    rate: f32,
    max: usize,
) -> Result<(SampleWindow, usize)> {
    let n = skeleton.bone_count();
    if motion.bone_count() != n {
        return Err(Error::BoneCountMismatch { expected: n, found: motion.bone_count() });
    }
    let window = SampleWindow { start, end, rate };
    let frames =
        if end == start && start.is_finite() && rate.is_finite() && rate > 0.0 { 1 } else { window.validate()? };
    if frames > max {
        return Err(Error::TooLarge { what: format!("{frames} frames (at most {max})") });
    }
    if frames.saturating_mul(n.max(1)) > MAX_EXPORT_KEYS {
        return Err(Error::TooLarge {
            what: format!("{frames} frames of {n} bones (at most {MAX_EXPORT_KEYS} keys in all)"),
        });
    }
    Ok((window, frames))
}
