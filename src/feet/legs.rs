//! Finding a skeleton's legs by name, and checking a leg's chain.

use crate::error::{Error, Result};
use crate::skeleton::Skeleton;

/// A leg: the bones whose joints are the hip, the knee and the ankle (thigh,
/// calf, foot), and optionally the toe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Leg {
    /// The thigh bone (its joint is the hip).
    pub hip: usize,
    /// The calf bone (its joint is the knee).
    pub knee: usize,
    /// The foot bone (its joint is the ankle).
    pub ankle: usize,
    /// The toe bone, if any.
    pub toe: Option<usize>,
}

/// Name sets tried by [`Leg::find`], left then right: the built-in
/// stick-man, CMU-style BVH, and common game rigs (with or without a
/// `mixamorig:`-style prefix, in any case).
/// Leg chains by bone name (lower case, any `prefix:` dropped): thigh, calf,
/// foot, then the toe names that may follow. Left and right of each
/// convention; the first chain found of a side wins.
const NAMES: &[([&str; 3], &[&str])] = &[
    // Unreal, and the built-in stick-man
    (["thigh_l", "calf_l", "foot_l"], &["toe_l", "ball_l"]),
    (["thigh_r", "calf_r", "foot_r"], &["toe_r", "ball_r"]),
    // CMU BVH, Mixamo (`mixamorig:`)
    (["leftupleg", "leftleg", "leftfoot"], &["lefttoebase", "lefttoe"]),
    (["rightupleg", "rightleg", "rightfoot"], &["righttoebase", "righttoe"]),
    (["l_thigh", "l_calf", "l_foot"], &["l_toe"]),
    (["r_thigh", "r_calf", "r_foot"], &["r_toe"]),
    // CMU ASF: lhipjoint runs from the pelvis to the hip; the thigh is lfemur
    (["lfemur", "ltibia", "lfoot"], &["ltoes"]),
    (["rfemur", "rtibia", "rfoot"], &["rtoes"]),
    // Unity humanoid
    (["leftupperleg", "leftlowerleg", "leftfoot"], &["lefttoes"]),
    (["rightupperleg", "rightlowerleg", "rightfoot"], &["righttoes"]),
    // Blender rigify (deform bones) and metarig
    (["def-thigh.l", "def-shin.l", "def-foot.l"], &["def-toe.l"]),
    (["def-thigh.r", "def-shin.r", "def-foot.r"], &["def-toe.r"]),
    (["thigh.l", "shin.l", "foot.l"], &["toe.l"]),
    (["thigh.r", "shin.r", "foot.r"], &["toe.r"]),
    // Vicon / MotionBuilder
    (["lefthip", "leftknee", "leftankle"], &["lefttoes", "lefttoe"]),
    (["righthip", "rightknee", "rightankle"], &["righttoes", "righttoe"]),
];

impl Leg {
    /// Checks the chain: hip -> knee -> ankle (-> toe) parent to child, every
    /// bone of the skeleton, the knee and ankle not at their parent's joint.
    pub fn validate(&self, skeleton: &Skeleton) -> Result<()> {
        let n = skeleton.bone_count();
        for b in [Some(self.hip), Some(self.knee), Some(self.ankle), self.toe].into_iter().flatten() {
            if b >= n {
                return Err(Error::IndexOutOfRange { what: "leg bone", index: b, len: n });
            }
        }
        let chain = [(self.hip, Some(self.knee)), (self.knee, Some(self.ankle)), (self.ankle, self.toe)];
        for (parent, child) in chain {
            let Some(c) = child else { continue };
            if skeleton.parents()[c] != Some(parent) {
                return Err(Error::InvalidHierarchy {
                    bone: c,
                    reason: format!(
                        "a leg needs {} as its parent, but it is {:?}",
                        skeleton.names()[parent],
                        skeleton.parents()[c]
                    ),
                });
            }
        }
        for b in [self.knee, self.ankle] {
            if skeleton.offsets()[b].length() < 1e-6 {
                return Err(Error::InvalidHierarchy { bone: b, reason: "a leg bone of zero length".into() });
            }
        }
        Ok(())
    }

    /// The legs of `skeleton` found by name (see `NAMES`), left first.
    /// Empty when none is found.
    pub fn find(skeleton: &Skeleton) -> Vec<Leg> {
        let lower: Vec<String> =
            skeleton.names().iter().map(|n| n.rsplit(':').next().unwrap_or(n).to_lowercase()).collect();
        let at = |name: &str| lower.iter().position(|n| n == name);
        let mut legs = Vec::new();
        for (chain, toes) in NAMES {
            if let (Some(hip), Some(knee), Some(ankle)) = (at(chain[0]), at(chain[1]), at(chain[2])) {
                let toe = toes.iter().find_map(|t| at(t));
                let leg = Leg { hip, knee, ankle, toe };
                let leg = if leg.validate(skeleton).is_ok() { leg } else { Leg { toe: None, ..leg } };
                let known = legs.iter().any(|l: &Leg| (l.hip, l.knee, l.ankle) == (hip, knee, ankle));
                if leg.validate(skeleton).is_ok() && !known {
                    legs.push(leg);
                }
            }
        }
        legs
    }
}

/// The chains [`Leg::find`] tries, for a message that says so.
pub(super) fn tried() -> String {
    NAMES.iter().map(|(chain, _)| chain.join("/")).collect::<Vec<_>>().join(", ")
}
