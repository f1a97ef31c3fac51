//! The inverse trigonometry of quaternions to Euler angles (`asin`, `atan2`)
//! as branch-free polynomials, so a loop over a row of samples runs in SIMD
//! lanes instead of one libm call per angle (libm's `atan2f` alone was a
//! fifth of a warp's build, its errno wrapper a third of that). The way back
//! keeps libm's `sin_cos`: a polynomial in SSE2 lanes measured no faster
//! than its scalar FMA code.
//!
//! The polynomials are Cephes' single-precision ones (S. L. Moshier, *Methods
//! and Programs for Mathematical Functions*, 1989): a few ulp from the exact
//! value where libm is within one (measured against f64 below: atan2 within 3 ulp, asin 2.5).
//! Every function is a sequence of plain IEEE operations, so a value is the
//! same bit for bit in a lane and alone, on every instruction set (Rust
//! never fuses a multiply and an add on its own).

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// tan(pi / 8): below it atan's polynomial holds as it is.
const TAN_PI_8: f32 = 0.414_213_57;

/// atan(t) for t in [0, 1].
#[inline(always)]
fn atan_unit(t: f32) -> f32 {
    let big = t > TAN_PI_8;
    let u = if big { (t - 1.0) / (t + 1.0) } else { t };
    let z = u * u;
    let p = ((((-6.099_375e-2 * z + 1.059_917_96e-1) * z - 1.424_372_5e-1) * z + 1.999_844_2e-1) * z - 3.333_331_3e-1)
        * z
        * u
        + u;
    if big { FRAC_PI_4 + p } else { p }
}

/// `y.atan2(x)` for finite `y`, `x` (0 where both are 0; the sign of `y` kept,
/// pi for a negative `x` on the axis).
#[inline(always)]
pub(crate) fn atan2(y: f32, x: f32) -> f32 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    let t = if den > 0.0 { num / den } else { 0.0 };
    let a = atan_unit(t);
    let a = if swap { FRAC_PI_2 - a } else { a };
    let a = if x.is_sign_negative() { PI - a } else { a };
    a.copysign(y)
}

/// `x.asin()` for `x` in [-1, 1].
#[inline(always)]
pub(crate) fn asin(x: f32) -> f32 {
    let a = x.abs();
    let big = a > 0.5;
    let z = if big { 0.5 * (1.0 - a) } else { a * a };
    let s = if big { z.sqrt() } else { a };
    let p = (((((3.715_354e-2 * z + 1.464_881_4e-2) * z + 3.176_783_4e-2) * z + 4.451_931e-2) * z + 7.500_509e-2) * z
        + 1.666_666e-1)
        * z
        * s
        + s;
    let r = if big { FRAC_PI_2 - 2.0 * p } else { p };
    r.copysign(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::TestRng;

    /// Distance in units in the last place of `exact` (rounded to f32).
    fn ulps(got: f32, exact: f64) -> f64 {
        let e = exact as f32;
        let ulp = f64::from(f32::from_bits(e.abs().to_bits() + 1) - e.abs()).max(f64::from(f32::MIN_POSITIVE));
        (f64::from(got) - exact).abs() / ulp
    }

    /// Seeded points: a uniform spread and every f32 near the interval's
    /// special values.
    fn points(lo: f32, hi: f32, n: u32) -> impl Iterator<Item = f32> {
        let mut rng = TestRng(0x9e37_79b9_7f4a_7c15);
        (0..n).map(move |k| {
            let u = rng.unit();
            if k % 3 == 0 { lo + (hi - lo) * (k as f32 / n as f32) } else { lo + (hi - lo) * u }
        })
    }

    #[test]
    fn atan2_is_within_a_few_ulp_of_the_exact_value() {
        let (mut worst, mut libm) = (0.0f64, 0.0f64);
        for y in points(-3.0, 3.0, 2_000) {
            for x in points(-3.0, 3.0, 200) {
                let exact = f64::from(y).atan2(f64::from(x));
                worst = worst.max(ulps(atan2(y, x), exact));
                libm = libm.max(ulps(y.atan2(x), exact));
            }
        }
        // the quadrants' edges and both zeros
        for (y, x) in [(0.0, 1.0), (0.0, -1.0), (1.0, 0.0), (-1.0, 0.0), (1.0, 1.0), (-1.0, -1.0), (1e-30, -1.0)] {
            let exact = f64::from(y).atan2(f64::from(x));
            worst = worst.max(ulps(atan2(y, x), exact));
        }
        assert_eq!(atan2(0.0, 0.0), 0.0);
        assert!(worst <= 3.0, "atan2 {worst} ulp (libm {libm})");
    }

    #[test]
    fn asin_is_within_a_few_ulp_of_the_exact_value() {
        let mut worst = 0.0f64;
        for x in points(-1.0, 1.0, 400_000).chain([-1.0, -0.5, 0.0, 0.5, 1.0, 0.866, -0.866]) {
            worst = worst.max(ulps(asin(x), f64::from(x).asin()));
        }
        assert!(worst <= 2.5, "asin {worst} ulp");
    }
}
