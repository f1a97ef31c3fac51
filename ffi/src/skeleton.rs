//! `pw_skeleton`: bone names, parents and rest offsets, and local-to-model composition.

use std::ffi::c_char;

use super::*;
use posewarp::builtin;
use posewarp::limits::MAX_BONES;
use posewarp::skeleton::{ModelTransform, Skeleton};

/// A bone hierarchy. Opaque; free with [`pw_skeleton_free`].
pub struct pw_skeleton {
    inner: Skeleton,
}
castable!(pw_skeleton => Skeleton);

fn check_bone(s: &Skeleton, bone: usize) -> FfiResult<()> {
    if bone < s.bone_count() {
        Ok(())
    } else {
        Err(Error::IndexOutOfRange { what: "bone", index: bone, len: s.bone_count() }.into())
    }
}

/// The built-in stick-man's skeleton (21 bones, y up, facing +z).
/// Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_builtin(out: *mut *mut pw_skeleton) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        write_out(out, pw_skeleton::into_raw(builtin::skeleton()));
        Ok(())
    })
}

/// Makes a skeleton of `count` bones: UTF-8 names (non-empty, unique),
/// parents (-1 for a root, otherwise an index below the bone's own) and rest
/// offsets from the parent's joint. Inputs are copied.
///
/// Errors: `PW_NULL_POINTER`, `PW_NO_BONES`, `PW_TOO_LARGE`, `PW_INVALID_ARGUMENT`
/// (a name not UTF-8), `PW_INVALID_HIERARCHY`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_new(
    names: *const *const c_char,
    parents: *const i32,
    offsets: *const pw_vec3,
    count: usize,
    out: *mut *mut pw_skeleton,
) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        if count > MAX_BONES {
            return Err(Error::TooLarge { what: format!("{count} bones") }.into());
        }
        let n = slice(names, count, "names")?;
        let p = slice(parents, count, "parents")?;
        let o = slice(offsets, count, "offsets")?;
        let names = n.iter().map(|&s| c_str(s, "a bone name").map(str::to_string)).collect::<FfiResult<Vec<_>>>()?;
        let parents = p
            .iter()
            .enumerate()
            .map(|(bone, &v)| match v {
                -1 => Ok(None),
                v if v >= 0 => Ok(Some(v as usize)),
                v => Err(Error::InvalidHierarchy { bone, reason: format!("parent {v} is neither -1 nor an index") }),
            })
            .collect::<Result<Vec<_>, _>>()?;
        let offsets = o.iter().map(|&v| v.into()).collect();
        write_out(out, pw_skeleton::into_raw(Skeleton::new(names, parents, offsets)?));
        Ok(())
    })
}

/// Frees a skeleton; NULL is a no-op. Names it returned become invalid.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_free(skeleton: *mut pw_skeleton) {
    free_handle(skeleton);
}

/// Number of bones. Errors: `PW_NULL_POINTER`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_bone_count(skeleton: *const pw_skeleton, out: *mut usize) -> pw_status {
    entry!(|| {
        let s = borrow(skeleton, "skeleton")?;
        write_out(out_ptr(out, "out")?, s.bone_count());
        Ok(())
    })
}

/// The name of `bone`, copied NUL-terminated into `buf` (`len` bytes);
/// `needed` gets its size in bytes with the NUL. `buf` NULL with `len` 0 asks
/// the size only.
/// Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`, `PW_BUFFER_TOO_SMALL`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_bone_name(
    skeleton: *const pw_skeleton,
    bone: usize,
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
) -> pw_status {
    entry!(|| {
        let s = borrow(skeleton, "skeleton")?;
        check_bone(s, bone)?;
        str_out(&s.names()[bone], buf, len, needed)
    })
}

/// The index of the bone called `name`. Errors: `PW_NULL_POINTER`,
/// `PW_INVALID_ARGUMENT` (not UTF-8), `PW_UNKNOWN_NAME`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_find_bone(
    skeleton: *const pw_skeleton,
    name: *const c_char,
    out: *mut usize,
) -> pw_status {
    entry!(|| {
        let s = borrow(skeleton, "skeleton")?;
        let out = out_ptr(out, "out")?;
        let name = c_str(name, "name")?;
        let i = s.find(name).ok_or_else(|| Error::UnknownName { name: name.to_string() })?;
        write_out(out, i);
        Ok(())
    })
}

/// The parent of `bone`, or -1 for a root. Errors: `PW_NULL_POINTER`, `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_parent(skeleton: *const pw_skeleton, bone: usize, out: *mut i32) -> pw_status {
    entry!(|| {
        let s = borrow(skeleton, "skeleton")?;
        let out = out_ptr(out, "out")?;
        check_bone(s, bone)?;
        write_out(out, s.parents()[bone].map_or(-1, |p| p as i32));
        Ok(())
    })
}

/// The rest offset of `bone` from its parent's joint. Errors: `PW_NULL_POINTER`,
/// `PW_INDEX_OUT_OF_RANGE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_rest_offset(skeleton: *const pw_skeleton, bone: usize, out: *mut pw_vec3) -> pw_status {
    entry!(|| {
        let s = borrow(skeleton, "skeleton")?;
        let out = out_ptr(out, "out")?;
        check_bone(s, bone)?;
        write_out(out, s.offsets()[bone].into());
        Ok(())
    })
}

/// A bone's transform in model space.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_transform {
    /// Rotation from bone space to model space.
    pub rotation: pw_quat,
    /// The joint's position in model space.
    pub position: pw_vec3,
}

impl From<ModelTransform> for pw_transform {
    fn from(m: ModelTransform) -> Self {
        pw_transform { rotation: m.rotation.into(), position: m.position.into() }
    }
}
impl From<pw_transform> for ModelTransform {
    fn from(t: pw_transform) -> Self {
        ModelTransform { rotation: t.rotation.into(), position: t.position.into() }
    }
}

/// Model-space transforms (`multiplyBonesUsingParents`; ozz's local-to-model
/// job) from `count` local rotations: every bone's rotation and joint
/// position into `out[0 .. bone count]` (`out_count` its length).
/// `root_position`, when not NULL, replaces the rest offset of every root
/// bone (pass the animated pelvis position). The per-frame call: it needs no
/// buffer but `out`, allocates nothing and locks nothing.
///
/// Errors: `PW_NULL_POINTER`, `PW_BONE_COUNT_MISMATCH` (`count`), `PW_BUFFER_TOO_SMALL`,
/// `PW_NON_FINITE`, `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_skeleton_model_transforms(
    skeleton: *const pw_skeleton,
    rotations: *const pw_quat,
    count: usize,
    root_position: *const pw_vec3,
    out: *mut pw_transform,
    out_count: usize,
) -> pw_status {
    entry!(|| {
        let s = borrow(skeleton, "skeleton")?;
        let r = slice(rotations, count, "rotations")?;
        let root = if root_position.is_null() { None } else { Some(read(root_position, "root_position")?.into()) };
        let out = slice_mut(out, out_count, "out")?;
        Ok(s.model_transforms_from(r, root, out)?)
    })
}
