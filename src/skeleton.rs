//! Bone hierarchy and local-to-model composition (`multiplyBonesUsingParents`, thesis 4.5).

use glam::{Quat, Vec3};

use crate::clip::{Clip, MAX_BONES, check_buffer};
use crate::error::{Error, Result};
use crate::math::normalized;

/// Bone names, parents and rest offsets.
///
/// Parents come before their children (`parent[i] < i`), so one pass in index
/// order composes the whole hierarchy; that rule also rules out cycles.
#[derive(Debug, Clone, PartialEq)]
pub struct Skeleton {
    names: Vec<String>,
    parents: Vec<Option<usize>>,
    offsets: Vec<Vec3>,
    end_sites: Vec<EndSite>,
}

/// The tip of a chain past its last joint (BVH's `End Site`): kept for
/// drawing and written back on export.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndSite {
    /// The joint it ends.
    pub parent: usize,
    /// Its offset from that joint.
    pub offset: Vec3,
}

/// A bone's transform in model space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelTransform {
    /// Rotation from bone space to model space.
    pub rotation: Quat,
    /// The joint's position in model space.
    pub position: Vec3,
}

impl Skeleton {
    /// Builds a skeleton. `parents[i]` is `None` for a root and otherwise must be
    /// less than `i`; names must be non-empty and unique; offsets finite.
    pub fn new(names: Vec<String>, parents: Vec<Option<usize>>, offsets: Vec<Vec3>) -> Result<Self> {
        let n = names.len();
        if n == 0 {
            return Err(Error::NoBones);
        }
        if n > MAX_BONES {
            return Err(Error::TooLarge { what: format!("{n} bones (at most {MAX_BONES})") });
        }
        if parents.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: parents.len() });
        }
        if offsets.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: offsets.len() });
        }
        for (bone, parent) in parents.iter().enumerate() {
            if let Some(p) = *parent {
                if p >= bone {
                    return Err(Error::InvalidHierarchy {
                        bone,
                        reason: format!("parent {p} does not come before it"),
                    });
                }
            }
        }
        for (bone, name) in names.iter().enumerate() {
            if name.is_empty() || name.contains('\0') {
                return Err(Error::InvalidHierarchy { bone, reason: "its name is empty or holds a NUL byte".into() });
            }
            if names[..bone].contains(name) {
                return Err(Error::InvalidHierarchy { bone, reason: format!("the name {name:?} is used twice") });
            }
        }
        for (bone, o) in offsets.iter().enumerate() {
            if !o.is_finite() {
                return Err(Error::NonFinite { what: format!("bone {bone} rest offset") });
            }
        }
        Ok(Skeleton { names, parents, offsets, end_sites: Vec::new() })
    }

    /// The same skeleton with `end_sites` (each `parent` a bone of it, each
    /// offset finite), replacing any it had.
    pub fn with_end_sites(mut self, end_sites: Vec<EndSite>) -> Result<Self> {
        for (i, e) in end_sites.iter().enumerate() {
            if e.parent >= self.bone_count() {
                return Err(Error::IndexOutOfRange {
                    what: "end site parent",
                    index: e.parent,
                    len: self.bone_count(),
                });
            }
            if !e.offset.is_finite() {
                return Err(Error::NonFinite { what: format!("end site {i} offset") });
            }
        }
        self.end_sites = end_sites;
        Ok(self)
    }

    /// The chains' tips past their last joints (empty unless loaded from a
    /// file that has them, or given with [`Skeleton::with_end_sites`]).
    pub fn end_sites(&self) -> &[EndSite] {
        &self.end_sites
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.names.len()
    }

    /// Bone names, in bone order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Parent of each bone; `None` for roots.
    pub fn parents(&self) -> &[Option<usize>] {
        &self.parents
    }

    /// Rest offset of each bone from its parent's joint, in the parent's space.
    pub fn offsets(&self) -> &[Vec3] {
        &self.offsets
    }

    /// Index of the bone called `name`.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Composes local rotations (and translations) up the hierarchy into
    /// model space; rotations are normalised as [`Skeleton::compose_by`]'s.
    ///
    /// `translations[i]`, where given, replaces bone i's rest offset (a root's
    /// animated position); `None` keeps the rest offset. `out` must hold
    /// [`Skeleton::bone_count`] elements.
    pub fn compose(&self, rotations: &[Quat], translations: &[Option<Vec3>], out: &mut [ModelTransform]) -> Result<()> {
        let n = self.bone_count();
        if rotations.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: rotations.len() });
        }
        if !translations.is_empty() && translations.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: translations.len() });
        }
        check_buffer(n, out.len())?;
        for (i, &q) in rotations.iter().enumerate() {
            let local_t = translations.get(i).copied().flatten().unwrap_or(self.offsets[i]);
            self.compose_one(i, q, local_t, out);
        }
        Ok(())
    }

    /// Model-space transforms from the local rotation of each bone, given by
    /// `local` (normalised here); `root`, when given, replaces every root
    /// bone's rest offset. `out` (the caller's buffer, at least
    /// [`Skeleton::bone_count`] long) is all it writes, so nothing is allocated.
    pub fn compose_by(
        &self,
        local: impl Fn(usize) -> Quat,
        root: Option<Vec3>,
        out: &mut [ModelTransform],
    ) -> Result<()> {
        let n = self.bone_count();
        check_buffer(n, out.len())?;
        for i in 0..n {
            self.compose_one(i, local(i), self.local_offset(i, root), out);
        }
        Ok(())
    }

    /// Bone `i`'s translation from its parent: `root` for a root bone when
    /// given, else its rest offset.
    #[inline(always)]
    fn local_offset(&self, i: usize, root: Option<Vec3>) -> Vec3 {
        match (self.parents[i], root) {
            (None, Some(r)) => r,
            _ => self.offsets[i],
        }
    }

    /// Bone `i`'s model transform from its local rotation `q` (normalised
    /// here) and translation `t`, and its parent's, already in `out`. The product of two unit
    /// quaternions is unit to a few ulp, so it is not normalised again (as
    /// ozz-animation's local-to-model job does not): over a chain of bones
    /// the drift grows by about 1e-7 a level.
    #[inline(always)]
    fn compose_one(&self, i: usize, q: Quat, t: Vec3, out: &mut [ModelTransform]) {
        out[i] = self.model_of(i, q, t, |p| out[p]);
    }

    /// [`Skeleton::compose_one`]'s arithmetic, its parent's transform read
    /// through `parent` (so the output may be any layout).
    #[inline(always)]
    fn model_of(&self, i: usize, q: Quat, t: Vec3, parent: impl Fn(usize) -> ModelTransform) -> ModelTransform {
        // unit to within 1e-5 (as every rotation the library makes is) is
        // taken as it is: no square root on the chain from the root down
        let l2 = q.length_squared();
        let q = if (l2 - 1.0).abs() <= 1e-5 {
            q
        } else if l2.is_finite() && l2 >= 1e-12 {
            q.normalize()
        } else {
            // (too long for its square, or so short that it underflows:
            // glam's normalize would divide by zero there)
            normalized(q).unwrap_or(Quat::IDENTITY)
        };
        match self.parents[i] {
            None => ModelTransform { rotation: q, position: t },
            Some(p) => {
                let parent = parent(p);
                ModelTransform { rotation: parent.rotation * q, position: parent.position + parent.rotation * t }
            }
        }
    }

    /// As [`Skeleton::compose_by`] for `bones` only: ascending, and holding
    /// each listed bone's parent (a set closed under parents, as
    /// [`Skeleton::and_ancestors`] makes). Entries of `out` not listed are
    /// not written. A rotation of zero (or denormal) length is
    /// [`Error::ZeroRotation`] (the check is on the path that normalises:
    /// nothing for unit rotations); `out` may then be partly written.
    pub fn compose_subset_by(
        &self,
        bones: &[usize],
        local: impl Fn(usize) -> Quat,
        root: Option<Vec3>,
        out: &mut [ModelTransform],
    ) -> Result<()> {
        check_buffer(self.bone_count(), out.len())?;
        for &i in bones {
            let q = local(i);
            if (q.length_squared() - 1.0).abs() > 1e-5 && normalized(q).is_none() {
                return Err(Error::ZeroRotation { what: format!("bone {i} rotation") });
            }
            self.compose_one(i, q, self.local_offset(i, root), out);
        }
        Ok(())
    }

    /// `bones` and every ancestor of each, ascending (bones past the
    /// skeleton are left out): the set [`Skeleton::compose_subset_by`] takes.
    pub fn and_ancestors(&self, bones: &[usize]) -> Vec<usize> {
        let n = self.bone_count();
        let mut keep = vec![false; n];
        for &b in bones.iter().filter(|&&b| b < n) {
            let mut at = Some(b);
            while let Some(i) = at {
                if keep[i] {
                    break;
                }
                keep[i] = true;
                at = self.parents[i];
            }
        }
        (0..keep.len()).filter(|&i| keep[i]).collect()
    }

    /// Model-space transforms (ozz's local-to-model job) from one local
    /// rotation per bone, into `out` of any layout that converts to and from
    /// [`ModelTransform`] (glam's, or a C struct written in place): the
    /// per-frame call needs no buffer but its output. Root bones sit at `root`
    /// when given, else at their rest offsets. Every rotation must be finite
    /// and non-zero (they are normalised), `root` finite, `out` at least
    /// [`Skeleton::bone_count`] long. Checks everything before it writes: on
    /// an error `out` is as it was. Allocates nothing.
    pub fn model_transforms_from<R, T>(&self, rotations: &[R], root: Option<Vec3>, out: &mut [T]) -> Result<()>
    where
        R: Copy + Into<Quat>,
        T: Copy + From<ModelTransform> + Into<ModelTransform>,
    {
        let n = self.bone_count();
        self.check_rotations(rotations, root)?;
        check_buffer(n, out.len())?;
        for i in 0..n {
            out[i] = T::from(self.model_of(i, rotations[i].into(), self.local_offset(i, root), |p| out[p].into()));
        }
        Ok(())
    }

    /// The checks of [`Skeleton::model_transforms_from`] on its inputs.
    fn check_rotations<R: Copy + Into<Quat>>(&self, rotations: &[R], root: Option<Vec3>) -> Result<()> {
        let n = self.bone_count();
        if rotations.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: rotations.len() });
        }
        if root.is_some_and(|p| !p.is_finite()) {
            return Err(Error::NonFinite { what: "the root position".into() });
        }
        for (bone, &q) in rotations.iter().enumerate() {
            let q: Quat = q.into();
            if !q.is_finite() {
                return Err(Error::NonFinite { what: format!("bone {bone} rotation") });
            }
            if normalized(q).is_none() {
                return Err(Error::ZeroRotation { what: format!("bone {bone} rotation") });
            }
        }
        Ok(())
    }

    /// Joint positions in model space from one local rotation per bone
    /// (`rotations`, any type that converts to a quaternion: glam's or a C
    /// struct, read in place), the root bones at `root` when given, else at
    /// their rest offsets. Every rotation must be finite and non-zero (they are
    /// normalised), `root` finite; `scratch` and `out` hold at least
    /// [`Skeleton::bone_count`] elements. Checks everything before it writes:
    /// on an error `out` is as it was. Allocates nothing.
    pub fn joint_positions_from<R: Copy + Into<Quat>, P: From<Vec3>>(
        &self,
        rotations: &[R],
        root: Option<Vec3>,
        scratch: &mut [ModelTransform],
        out: &mut [P],
    ) -> Result<()> {
        let n = self.bone_count();
        self.check_rotations(rotations, root)?;
        check_buffer(n, out.len())?;
        check_buffer(n, scratch.len())?;
        self.compose_by(|i| rotations[i].into(), root, scratch)?;
        for (o, m) in out.iter_mut().zip(scratch.iter()) {
            *o = m.position.into();
        }
        Ok(())
    }

    /// Joint positions in model space of `clip` at `time` (looping).
    pub fn joint_positions(&self, clip: &Clip, time: f32, out: &mut [Vec3]) -> Result<()> {
        let n = self.bone_count();
        if clip.bone_count() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: clip.bone_count() });
        }
        check_buffer(n, out.len())?;
        let mut rotations = vec![Quat::IDENTITY; n];
        clip.rotations(time, &mut rotations)?;
        let t = clip.loop_time(time);
        let translations: Vec<Option<Vec3>> = (0..n).map(|b| clip.position_at(b, t)).collect();
        let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        self.compose(&rotations, &translations, &mut model)?;
        for (o, m) in out.iter_mut().zip(&model) {
            *o = m.position;
        }
        Ok(())
    }
}
