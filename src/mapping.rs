//! Matching bones between skeletons by name, so a walk and a pose from
//! different files can be warped together.

use crate::clip::Clip;
use crate::error::{Error, Result};
use crate::skeleton::Skeleton;

/// For each bone of a target skeleton, the bone of a source skeleton with the same name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BoneMap {
    /// `source_of[target bone]` is the source bone with its name.
    pub source_of: Vec<usize>,
    /// Source bones no target bone asked for (reported, not an error).
    pub unused: Vec<String>,
}

impl BoneMap {
    /// Matches every bone of `to` with the bone of `from` that has exactly the
    /// same name. Fails with [`Error::UnmatchedBones`] naming every bone of
    /// `to` that has no match: it never guesses.
    pub fn by_name(from: &Skeleton, to: &Skeleton) -> Result<BoneMap> {
        let mut source_of = Vec::with_capacity(to.bone_count());
        let mut missing = Vec::new();
        for name in to.names() {
            match from.find(name) {
                Some(i) => source_of.push(i),
                None => missing.push(name.clone()),
            }
        }
        if !missing.is_empty() {
            return Err(Error::UnmatchedBones { names: missing });
        }
        let unused = from.names().iter().filter(|n| to.find(n).is_none()).cloned().collect();
        Ok(BoneMap { source_of, unused })
    }

    /// `clip` (on the source skeleton) with its tracks reordered onto the target skeleton.
    pub fn apply(&self, clip: &Clip) -> Result<Clip> {
        let n = clip.bone_count();
        if let Some(&bad) = self.source_of.iter().find(|&&i| i >= n) {
            return Err(Error::IndexOutOfRange { what: "bone", index: bad, len: n });
        }
        Clip::new(self.source_of.iter().map(|&i| clip.tracks()[i].clone()).collect())
    }
}
