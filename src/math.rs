//! The general maths every stage uses: normalising a quaternion that may have
//! no direction, the shortest-arc LERP, looping time, smoothstep. Below every
//! other module; it knows nothing of clips or bones.

use glam::Quat;

/// `q` at unit length, or `None` when it has no direction: a zero, subnormal
/// or non-finite component set. The largest component is divided out first,
/// so huge finite values (1e20) do not overflow to infinity in the squared
/// length, and tiny ones do not vanish.
#[inline]
pub fn normalized(q: Quat) -> Option<Quat> {
    let len2 = q.length_squared();
    // The common case, as before (bit for bit: the legacy mode is compared
    // with the original's arithmetic on these values).
    if len2.is_finite() && len2 >= 1e-12 {
        return Some(q / len2.sqrt());
    }
    let m = glam::Vec4::from(q).abs().max_element();
    if !m.is_finite() || m < f32::MIN_POSITIVE {
        return None;
    }
    let s = q / m;
    Some(s / s.length())
}

/// Quaternion LERP along the shortest arc, normalised (thesis 5.3, Instinct's `QuatLerp`).
///
/// `b` is negated when it lies in the other hemisphere from `a`, so the blend
/// never takes the long way round.
#[inline]
pub fn quat_lerp(a: Quat, b: Quat, t: f32) -> Quat {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    (a + (b - a) * t).normalize()
}

/// Loops `time` into `[0, length]` as `CWarping::setTime` does, but for negative
/// times too. A clip of length 0 (a pose) always reads at 0.
#[inline]
pub fn loop_time(time: f32, length: f32) -> f32 {
    if length <= 0.0 {
        return 0.0;
    }
    if (0.0..=length).contains(&time) { time } else { time.rem_euclid(length) }
}

/// Smoothstep of `u` clamped to [0, 1]: `3u^2 - 2u^3`, C1 at both ends.
#[inline]
pub fn smoothstep(u: f32) -> f32 {
    let u = u.clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

/// A seeded xorshift generator for the crate's unit tests (the
/// integration tests have their own in `tests/common`).
#[cfg(test)]
pub(crate) struct TestRng(pub(crate) u64);

#[cfg(test)]
impl TestRng {
    /// Uniform in [0, 1).
    pub(crate) fn unit(&mut self) -> f32 {
        let s = &mut self.0;
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s >> 40) as f32 / (1u64 << 24) as f32
    }
}
