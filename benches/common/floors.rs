//! What the floors of the benches read: rotation tables and the normalised
//! LERP between their rows.

use glam::Quat;

/// The normalised LERP (no hemisphere test: a table's rows are aligned).
#[inline(always)]
pub fn nlerp(a: Quat, b: Quat, f: f32) -> Quat {
    (a + (b - a) * f).normalize()
}

/// A sample-major table of `bones` rotations at `n` samples from `start`
/// to `end` (`rot(bone, time)`), each bone's samples in one hemisphere.
pub fn table(bones: usize, start: f32, end: f32, n: usize, mut rot: impl FnMut(usize, f32) -> Quat) -> Vec<Quat> {
    let mut t = vec![Quat::IDENTITY; n * bones];
    for b in 0..bones {
        let mut prev = Quat::IDENTITY;
        for k in 0..n {
            let mut q = rot(b, start + (end - start) * k as f32 / (n - 1) as f32);
            if k > 0 && q.dot(prev) < 0.0 {
                q = -q;
            }
            t[k * bones + b] = q;
            prev = q;
        }
    }
    t
}
