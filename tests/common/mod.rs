//! Helpers shared by the integration tests.
#![allow(dead_code)]

use glam::Quat;

pub mod blender;
pub mod legacy_clip;
pub mod threejs;

/// Angle between two rotations in radians, sign of the quaternions ignored.
/// Computed as 2 atan2(|v|, |w|) of `conj(a) b` in f64, which stays accurate
/// for tiny angles (acos of a dot product does not).
pub fn angle_between(a: Quat, b: Quat) -> f32 {
    let d = |q: Quat| glam::DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64).normalize();
    let r = d(a).conjugate() * d(b);
    (2.0 * r.xyz().length().atan2(r.w.abs())) as f32
}

/// A small deterministic generator (xorshift64*), so failures reproduce.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        let u = (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32;
        lo + (hi - lo) * u
    }
    /// A uniformly random unit quaternion.
    pub fn quat(&mut self) -> Quat {
        loop {
            let q = Quat::from_xyzw(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            let l = q.length();
            if l > 0.1 && l <= 1.0 {
                return q / l;
            }
        }
    }
}

/// A motion with one bone turned half a turn about its x axis: the
/// deliberately wrong export a reader's test must see as wrong.
pub struct Flipped<'a>(pub &'a dyn posewarp::motion::Motion, pub usize);

impl posewarp::motion::Motion for Flipped<'_> {
    fn bone_count(&self) -> usize {
        self.0.bone_count()
    }
    fn sample(&self, t: f32, r: &mut [Quat], tr: &mut [Option<glam::Vec3>]) -> posewarp::Result<()> {
        self.0.sample(t, r, tr)?;
        r[self.1] *= Quat::from_rotation_x(std::f32::consts::PI);
        Ok(())
    }
}

/// Each leg's ankle in `walk` at `t` (model space, the walk's root): where
/// a planted foot goes (a planted foot rolls, its ankle moving with the
/// heel), so a planted ankle's skate is its drift from this.
pub fn walk_ankles(
    skel: &posewarp::Skeleton,
    walk: &posewarp::Clip,
    t: f32,
    legs: &[posewarp::feet::Leg],
) -> Vec<glam::Vec3> {
    let n = skel.bone_count();
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(t, &mut rot).unwrap();
    let mut scratch =
        vec![posewarp::skeleton::ModelTransform { rotation: Quat::IDENTITY, position: glam::Vec3::ZERO }; n];
    let mut joints = vec![glam::Vec3::ZERO; n];
    skel.joint_positions_from(&rot, walk.position(0, t).unwrap(), &mut scratch, &mut joints).unwrap();
    legs.iter().map(|l| joints[l.ankle]).collect()
}
