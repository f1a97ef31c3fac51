//! When a warp comes in and goes out (`getBlendedWarp`'s four times): the
//! schedule the thesis's flow and legacy mode follow, and the weight it gives
//! at any time.

use crate::error::{Error, Result, finite};
use crate::math::smoothstep;
use crate::sample::SampleWindow;

/// When the warp comes in and goes out, in seconds (`getBlendedWarp`'s four times).
///
/// Before `walk1`: the walk. `walk1..blend1`: LERP from walk to warp.
/// `blend1..warp`: the warp. `warp..blend2`: LERP back. From `blend2`: the walk.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    /// Start of the ramp in.
    pub walk1: f32,
    /// End of the ramp in: the warp is at full weight.
    pub blend1: f32,
    /// Start of the ramp out.
    pub warp: f32,
    /// End of the ramp out: back to the walk.
    pub blend2: f32,
}

impl Default for Schedule {
    /// The original's `getBlendedWarp(2.0, 3.5, 4.5, 6.0)`.
    fn default() -> Self {
        Schedule { walk1: 2.0, blend1: 3.5, warp: 4.5, blend2: 6.0 }
    }
}

impl Schedule {
    /// Checks the times are finite, in order (`walk1 <= blend1 <= warp <= blend2`)
    /// and inside `window`, where the warp is defined.
    pub fn validate(&self, window: &SampleWindow) -> Result<()> {
        self.validate_order()?;
        if self.walk1 < window.start || self.blend2 > window.end {
            return Err(Error::InvalidSchedule {
                reason: format!(
                    "[{}, {}] s is not inside the sampled window [{}, {}] s",
                    self.walk1, self.blend2, window.start, window.end
                ),
            });
        }
        Ok(())
    }

    /// Checks the times are finite and in order, wherever they lie.
    pub fn validate_order(&self) -> Result<()> {
        let t = [self.walk1, self.blend1, self.warp, self.blend2];
        let names = ["walk1", "blend1", "warp", "blend2"];
        for (v, n) in t.iter().zip(names) {
            finite(*v, || format!("schedule time {n}"))?;
        }
        for i in 1..4 {
            if t[i] < t[i - 1] {
                return Err(Error::InvalidSchedule {
                    reason: format!("{} ({}) is before {} ({})", names[i], t[i], names[i - 1], t[i - 1]),
                });
            }
        }
        Ok(())
    }

    /// Weight of the warp at `time`: 0 is the walk, 1 the warp.
    #[inline]
    pub fn weight(&self, time: f32) -> f32 {
        // The ramps in f64: with times near f32's limits a difference of two
        // finite f32 overflows (and inf / inf is NaN).
        let ramp =
            |from: f32, to: f32| ((f64::from(time) - f64::from(from)) / (f64::from(to) - f64::from(from))) as f32;
        if time < self.walk1 || time >= self.blend2 {
            0.0
        } else if time < self.blend1 {
            ramp(self.walk1, self.blend1).clamp(0.0, 1.0)
        } else if time < self.warp {
            1.0
        } else {
            1.0 - ramp(self.warp, self.blend2).clamp(0.0, 1.0)
        }
    }

    /// The weight at `time` with the ramps `ramp` gives them.
    #[inline]
    pub fn weight_by(&self, ramp: Ramp, time: f32) -> f32 {
        match ramp {
            Ramp::Linear => self.weight(time),
            Ramp::Smooth => self.weight_smooth(time),
        }
    }

    /// [`Schedule::weight_by`] for a schedule and time from outside the
    /// library: the times finite and in order ([`Schedule::validate_order`]),
    /// `time` finite.
    pub fn checked_weight(&self, ramp: Ramp, time: f32) -> Result<f32> {
        self.validate_order()?;
        let time = finite(time, || "time".into())?;
        Ok(self.weight_by(ramp, time))
    }

    /// As [`Schedule::weight`] with the ramps eased by smoothstep
    /// (`3u^2 - 2u^3`): C1-continuous, so a live layer comes in and goes out
    /// without a kink in angular velocity. Equal to the linear weight at the
    /// ends of each ramp and at its middle.
    #[inline]
    pub fn weight_smooth(&self, time: f32) -> f32 {
        smoothstep(self.weight(time))
    }
}

/// How a schedule's ramps rise and fall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
#[repr(u32)]
pub enum Ramp {
    /// Straight lines (the thesis's `getBlendedWarp`, the default).
    #[default]
    Linear = 0,
    /// Smoothstep: C1, no kink where a ramp starts or ends.
    Smooth = 1,
}
