//! Feet on the ground after the warp (issue 13; thesis 7.3, 7.6): foot
//! contacts found in the walk, a pelvis drop (the positional strand) and a
//! two-bone IK per leg, as a post-process over any bone rotations.
//!
//! The pose warp turns bones and leaves positions alone, so a crouched walk
//! floats and a time-warped one skates. From the walk this module finds when
//! each foot is planted (low and still in the world; for an in-place walk
//! "the world" moves at the root speed estimated from the planted feet) and
//! where. At run time, weighted by the warp's weight and by a C1 ramp at the
//! edges of each contact, it lowers the root so the planted feet reach their
//! height, then turns each leg's thigh and calf so the ankle lands on its
//! locked spot: the knee stays in the plane the warped pose gives it, a soft
//! limit keeps a leg near full stretch from snapping straight, and the
//! ankle keeps its warped orientation. Only the legs' thigh, calf and foot
//! rotations and the root's translation change.

use glam::{Quat, Vec3, Vec4};

use crate::clip::Clip;
use crate::error::{Error, Result, finite, try_vec};
use crate::layer::Layer;
use crate::limits::MAX_FEET_WORK;
use crate::math::{loop_time, normalized, quat_lerp, smoothstep};
use crate::skeleton::{ModelTransform, Skeleton};

/// Most legs one [`Feet`] takes (a quadruped's four).
pub const MAX_LEGS: usize = 4;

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

/// One interval in which a foot is planted, in walk time (seconds, in
/// `[0, cycle)`; `end < start` when it wraps round the cycle's end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// When the foot lands.
    pub start: f32,
    /// When it lifts.
    pub end: f32,
    /// Where the ankle is locked, in the walk's world frame (for an in-place
    /// walk, model space moved on at the root speed): the walk's ankle as it
    /// lands. Its height is the walk's at the time, not this one: a heel
    /// rising at push-off rises.
    pub lock: Vec3,
    /// The IK blends in over this long from `start` (seconds, C1): the
    /// configured ramp, at most a third of the contact; with a layer's
    /// footing ([`Feet::with_footing`]) longer where the IK holds the knee
    /// far from the pose's bend, so the hand-over turns it at most
    /// [`KNEE_RATE`] (up to [`LONGEST_RAMP`] of the contact).
    pub ramp_in: f32,
    /// The IK blends out over this long before `end`, as `ramp_in`.
    pub ramp_out: f32,
}

/// How fast the IK may turn a knee as it takes a leg over from the pose or
/// hands it back (radians per second; 5 degrees per 60th of a second): it
/// adds at most this to the pose's own change, and turns the knee no faster
/// than this or than the pose itself does. [`Feet::with_footing`] lengthens
/// a contact's ramps to keep it so.
pub const KNEE_RATE: f32 = 5.0 * 60.0 * std::f32::consts::PI / 180.0;

/// The longest a ramp becomes, as a share of its contact (two of them
/// leave a fifth of the contact at full weight).
pub const LONGEST_RAMP: f32 = 0.4;

/// Tolerances and the ramp of the feet pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeetConfig {
    /// A foot is low within this height above its lowest point (skeleton
    /// units; default 0.03: 3 cm for a skeleton in metres).
    pub height_tolerance: f32,
    /// A foot is still below this speed in the world (units per second;
    /// default 0.75: a foot in stance moves less even in noisy capture, a
    /// swinging one several times faster).
    pub speed_tolerance: f32,
    /// Gaps shorter than this (seconds; default 0.1) in which a foot stays
    /// low but moves a little are part of the contact around them.
    pub merge_gap: f32,
    /// Contacts shorter than this are ignored (seconds; default 0.05).
    pub min_contact: f32,
    /// The IK blends in over this long at the start of a contact and out
    /// over as long at its end (seconds, smoothstep: C1; default 0.2, at
    /// most a third of the contact). With a layer's footing a ramp grows
    /// where the hand-over would turn a knee faster than [`KNEE_RATE`]
    /// (see [`Contact::ramp_in`]).
    pub ramp: f32,
    /// Rate at which the walk is sampled to find contacts (Hz; default 120).
    pub rate: f32,
    /// During a contact, turn the foot to the walk's own planted orientation
    /// in the character's frame, so its sole lies on the ground as the
    /// walk's does (blended by the contact's ramp); off (the default), the
    /// ankle keeps the warped pose's orientation.
    pub align_sole: bool,
}

impl Default for FeetConfig {
    fn default() -> Self {
        FeetConfig {
            height_tolerance: 0.03,
            speed_tolerance: 0.75,
            merge_gap: 0.1,
            min_contact: 0.05,
            ramp: 0.2,
            rate: 120.0,
            align_sole: false,
        }
    }
}

impl FeetConfig {
    /// The defaults scaled to a skeleton whose legs (hip to ankle) are
    /// `leg_length` long in its own units: the defaults suit the built-in
    /// stick-man's 0.85 m legs, so CMU captures (legs about 14.6 units) get
    /// tolerances about 17 times larger.
    pub fn for_leg_length(leg_length: f32) -> FeetConfig {
        let k = leg_length / 0.85;
        let d = FeetConfig::default();
        FeetConfig { height_tolerance: d.height_tolerance * k, speed_tolerance: d.speed_tolerance * k, ..d }
    }

    /// Every value finite and positive, the rate in [1, 1000] Hz.
    pub fn validate(&self) -> Result<()> {
        let v = [
            ("height_tolerance", self.height_tolerance),
            ("speed_tolerance", self.speed_tolerance),
            ("min_contact", self.min_contact),
            ("merge_gap", self.merge_gap),
            ("ramp", self.ramp),
            ("rate", self.rate),
        ];
        for (n, x) in v {
            finite(x, || format!("feet {n}"))?;
            if x <= 0.0 {
                return Err(Error::InvalidWeight { what: format!("feet {n}"), value: x });
            }
        }
        // below 1 Hz a walk's cycle is stretched to a second of samples or
        // more (found by the layer_feet fuzz target: at 1e-30 Hz contacts and
        // ramps of 1e29 s, and the ramps' hand-over would not end)
        if !(1.0..=1000.0).contains(&self.rate) {
            return Err(Error::InvalidSampleRate { rate: self.rate });
        }
        Ok(())
    }
}

/// What the pass did to one leg at one time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LegState {
    /// The IK ran on this leg (a contact or its ramp, at a non-zero weight).
    pub active: bool,
    /// The target was out of reach: the leg was stretched as far as the
    /// soft limit lets it and the ankle stopped short.
    pub unreachable: bool,
}

/// The buffers one feet pass works in ([`Feet::context`], [`Feet::apply_in`]):
/// the caller's, so the pass allocates nothing and shares nothing between
/// threads (ozz-animation's job context). Use one per thread at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct FeetContext {
    local: Vec<Quat>,
    model: Vec<ModelTransform>,
    states: Vec<LegState>,
}

impl FeetContext {
    /// What the last pass run in this context did, one state per leg.
    pub fn states(&self) -> &[LegState] {
        &self.states
    }
}

/// The feet of one walk: legs, contacts and the walk's root speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Feet {
    skeleton: Skeleton,
    legs: Vec<Leg>,
    contacts: Vec<Vec<Contact>>,
    velocity: Vec3,
    cycle: f32,
    /// Samples of `heights` (and `soles`, `drops`) per second of the cycle.
    samples_per_second: f32,
    config: FeetConfig,
    /// Each leg's ankle height in the walk over one cycle, at `config.rate`:
    /// the planted height a target takes (so a heel rising at push-off rises).
    heights: Vec<Vec<f32>>,
    /// Each leg's knee direction in its thigh's frame (the walk's mean).
    poles: Vec<Vec3>,
    /// Each leg's thigh and calf lengths (hip to knee, knee to ankle) and
    /// their reciprocals.
    lengths: Vec<[f32; 4]>,
    /// With `config.align_sole`: each leg's ankle rotation in model space
    /// over one cycle, as `heights` (empty without).
    soles: Vec<Vec<Quat>>,
    /// With [`Feet::with_footing`]: per leg, contact and pose, how far (in
    /// the ground plane) the pose at full weight moves the foot from the
    /// walk's lock as it lands. Empty without.
    footing: Vec<Vec<Vec<Vec3>>>,
    /// With [`Feet::with_footing`]: per pose, its smoothed pelvis drop over
    /// one cycle at `config.rate` (see `drop_curves`). Empty without.
    drops: Vec<Vec<f32>>,
    /// The walk's root translation over one cycle, as `heights`: the pass
    /// works in the walk's frame and refuses a root far from it.
    roots: Vec<Vec3>,
    /// How far from the walk's root a root may be: ten of its longest legs.
    root_range: f32,
    /// For each set of legs (bit `l` for leg `l`), their bones and the
    /// bones that carry them, ascending: what the pass composes when those
    /// legs are planted (a swinging leg is neither read nor composed).
    chains: Vec<Vec<usize>>,
}

impl Feet {
    /// Finds the contacts of `legs` in `walk` on `skeleton`. Fails for no
    /// legs, more than [`MAX_LEGS`], invalid legs, bad tolerances, and a walk in which no foot is
    /// ever planted.
    pub fn new(skeleton: &Skeleton, walk: &Clip, legs: &[Leg], config: FeetConfig) -> Result<Feet> {
        config.validate()?;
        if legs.is_empty() {
            let tried: Vec<String> = NAMES.iter().map(|(chain, _)| chain.join("/")).collect();
            return Err(Error::UnknownName {
                name: format!(
                    "legs: none given, and none found by name (thigh/calf/foot, any case, any `prefix:`; tried {})",
                    tried.join(", ")
                ),
            });
        }
        if legs.len() > MAX_LEGS {
            return Err(Error::TooLarge { what: format!("{} legs (at most {MAX_LEGS})", legs.len()) });
        }
        if walk.bone_count() != skeleton.bone_count() {
            return Err(Error::BoneCountMismatch { expected: skeleton.bone_count(), found: walk.bone_count() });
        }
        for leg in legs {
            leg.validate(skeleton)?;
        }
        let cycle = walk.duration().max(1.0 / config.rate);
        let n = ((f64::from(cycle) * f64::from(config.rate)).round() as usize).max(2);
        check_work(n, skeleton.bone_count(), 0)?;
        let dt = cycle / n as f32;
        let bones = skeleton.bone_count();
        let mut rot = vec![Quat::IDENTITY; bones];
        let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; bones];
        let mut track: Vec<Vec<Vec3>> = vec![Vec::with_capacity(n); legs.len()];
        let mut soles: Vec<Vec<Quat>> = vec![Vec::new(); if config.align_sole { legs.len() } else { 0 }];
        let mut poles = vec![Vec3::ZERO; legs.len()];
        let mut roots = Vec::with_capacity(n);
        for k in 0..n {
            let t = k as f32 * dt;
            walk.rotations(t, &mut rot)?;
            let root = walk.position(0, t)?;
            roots.push(root.unwrap_or(skeleton.offsets()[0]));
            skeleton.compose_by(|b| rot[b], root, &mut model)?;
            for (l, leg) in legs.iter().enumerate() {
                let (hip, knee, ankle) = (model[leg.hip].position, model[leg.knee].position, model[leg.ankle].position);
                track[l].push(ankle);
                if let Some(s) = soles.get_mut(l) {
                    s.push(model[leg.ankle].rotation);
                }
                // where the knee sits off the hip-ankle line, in the thigh's frame
                let line = (ankle - hip).normalize_or_zero();
                let off = (knee - hip) - line * (knee - hip).dot(line);
                poles[l] += model[leg.hip].rotation.inverse() * off;
            }
        }
        for (l, p) in poles.iter_mut().enumerate() {
            if p.length() < 1e-9 {
                // a walk with straight legs throughout: the knee's rest offset's perpendicular
                let o = skeleton.offsets()[legs[l].knee].normalize_or_zero();
                *p = if o.cross(Vec3::X).length() > 0.1 { o.cross(Vec3::X) } else { o.cross(Vec3::Z) };
            }
            *p = p.normalize();
        }
        // Does the clip travel? Then its own frame is the world.
        let root = |t: f32| walk.position(0, t).ok().flatten().unwrap_or(Vec3::ZERO);
        let travel = (root(cycle) - root(0.0)) * Vec3::new(1.0, 0.0, 1.0);
        // "lowest" is the 2nd percentile of the foot's height: a capture's
        // single-frame dips below the floor do not move the ground
        let low = |l: usize| -> Vec<bool> {
            let mut ys: Vec<f32> = track[l].iter().map(|p| p.y).collect();
            ys.sort_by(f32::total_cmp);
            let lowest = ys[ys.len() / 50];
            track[l].iter().map(|p| p.y <= lowest + config.height_tolerance).collect()
        };
        let lows: Vec<Vec<bool>> = (0..legs.len()).map(low).collect();
        let vel = |l: usize, k: usize| (track[l][(k + 1) % n] - track[l][(k + n - 1) % n]) / (2.0 * dt);
        // In place: the world moves under the feet at minus the planted feet's
        // median horizontal velocity.
        let velocity = if travel.length() > 0.05 * cycle {
            Vec3::ZERO
        } else {
            let mut vs: Vec<(f32, f32)> = Vec::new();
            for (l, low) in lows.iter().enumerate() {
                for (k, _) in low.iter().enumerate().filter(|(_, is_low)| **is_low) {
                    let v = vel(l, k);
                    vs.push((v.x, v.z));
                }
            }
            if vs.is_empty() {
                Vec3::ZERO
            } else {
                let med = |mut a: Vec<f32>| {
                    a.sort_by(f32::total_cmp);
                    a[a.len() / 2]
                };
                Vec3::new(-med(vs.iter().map(|v| v.0).collect()), 0.0, -med(vs.iter().map(|v| v.1).collect()))
            }
        };
        let mut contacts = Vec::with_capacity(legs.len());
        for l in 0..legs.len() {
            let mut planted: Vec<bool> = (0..n)
                .map(|k| {
                    lows[l][k] && ((vel(l, k) + velocity) * Vec3::new(1.0, 0.0, 1.0)).length() < config.speed_tolerance
                })
                .collect();
            merge_gaps(&mut planted, &lows[l], (config.merge_gap / dt) as usize);
            let cyclic = travel.length() <= 0.05 * cycle;
            let mut found =
                runs(&planted, dt, config.min_contact, cyclic, |k| track[l][k] + velocity * (k as f32 * dt));
            for c in &mut found {
                // the ramps lie inside the contact, where the walk's own foot
                // is still near its lock, so the IK takes over and lets go gently
                let ramp = config.ramp.min((c.end - c.start).rem_euclid(cycle) / 3.0);
                (c.ramp_in, c.ramp_out) = (ramp, ramp);
            }
            contacts.push(found);
        }
        if contacts.iter().all(Vec::is_empty) {
            return Err(Error::InvalidWeight {
                what: "no foot contact found in the walk (tolerances too tight?) height_tolerance".into(),
                value: config.height_tolerance,
            });
        }
        let heights = track.iter().map(|t| t.iter().map(|p| p.y).collect()).collect();
        Ok(Feet {
            skeleton: skeleton.clone(),
            legs: legs.to_vec(),
            contacts,
            velocity,
            cycle,
            samples_per_second: n as f32 / cycle,
            config,
            heights,
            poles,
            lengths: legs
                .iter()
                .map(|l| {
                    let (a, b) = (skeleton.offsets()[l.knee].length(), skeleton.offsets()[l.ankle].length());
                    [a, b, 1.0 / a, 1.0 / b]
                })
                .collect(),
            soles,
            footing: Vec::new(),
            drops: Vec::new(),
            roots,
            root_range: 10.0
                * legs
                    .iter()
                    .map(|l| skeleton.offsets()[l.knee].length() + skeleton.offsets()[l.ankle].length())
                    .fold(0.0, f32::max),
            chains: (0..1usize << legs.len())
                .map(|set| {
                    let bones: Vec<usize> = (0..legs.len())
                        .filter(|l| set & (1 << l) != 0)
                        .flat_map(|l| [legs[l].hip, legs[l].knee, legs[l].ankle])
                        .collect();
                    skeleton.and_ancestors(&bones)
                })
                .collect(),
        })
    }

    /// These feet with the footing of `layer`'s poses: each contact's lock
    /// moved, by each pose's weight, to where that pose at full weight puts
    /// the foot as it lands, so the pass keeps the warped walk's own
    /// footsteps and removes only their skate (the knee does not have to
    /// carry the shift's change of footing); the pelvis drop of each pose
    /// precomputed over the cycle; and each contact's ramps lengthened where
    /// the hand-over would turn a knee faster than [`KNEE_RATE`] (it runs
    /// the pass over the ramps, at a cost docs/FEET.md measures). The
    /// layer must be on this walk; then give [`Feet::apply_weights`] the
    /// layer's weights.
    pub fn with_footing(self, layer: &Layer) -> Result<Feet> {
        self.with_footing_masked(layer, None)
    }

    /// As [`Feet::with_footing`] for a layer the engine evaluates with
    /// `bone_weights` (one per pose and bone, as [`Layer::evaluate`] takes
    /// them): the footing, the pelvis drop and the ramps are those of the
    /// masked poses, so a mask that leaves the legs to the walk leaves the
    /// pelvis and the feet where the walk has them.
    pub fn with_footing_masked(mut self, layer: &Layer, bone_weights: Option<&[f32]>) -> Result<Feet> {
        let n = self.skeleton.bone_count();
        if layer.bone_count() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: layer.bone_count() });
        }
        let poses = layer.pose_count();
        if let Some(m) = bone_weights
            && m.len() != poses * n
        {
            return Err(Error::CountMismatch {
                what: "bone weights (poses x bones)",
                expected: poses * n,
                found: m.len(),
            });
        }
        check_work(self.heights[0].len(), n, poses)?;
        let walk = layer.walk().clip();
        let mut rot = vec![Quat::IDENTITY; n];
        let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut footing = Vec::with_capacity(self.legs.len());
        for (l, leg) in self.legs.iter().enumerate() {
            let mut per_contact = Vec::with_capacity(self.contacts[l].len());
            for c in &self.contacts[l] {
                let mut per_pose = Vec::with_capacity(poses);
                for i in 0..poses {
                    layer.evaluate_pose_masked(c.start, i, bone_weights, &mut rot)?;
                    let root = walk.position(0, c.start)?;
                    self.skeleton.compose_by(|b| rot[b], root, &mut model)?;
                    let world = model[leg.ankle].position + self.velocity * c.start;
                    let d = world - c.lock;
                    per_pose.push(Vec3::new(d.x, 0.0, d.z));
                }
                per_contact.push(per_pose);
            }
            footing.push(per_contact);
        }
        self.footing = footing;
        self.drops = self.drop_curves(layer, bone_weights)?;
        self.lengthen_ramps(layer, bone_weights)?;
        Ok(self)
    }

    /// Lengthens each contact's ramps where the hand-over turns a knee
    /// faster than [`KNEE_RATE`] allows: the pass at full weight of each
    /// pose, at 60 fps over each ramp, against the warped leg; a ramp over
    /// the rate grows in proportion (the hand-over's speed goes as one over
    /// the ramp), up to
    /// [`LONGEST_RAMP`] of its contact, for at most four rounds. (A pose
    /// whose legs differ, one bent and one straight, drops the pelvis for
    /// the bent one; the straight one, planted, bends to follow and hands
    /// that bend back as it lifts.)
    fn lengthen_ramps(&mut self, layer: &Layer, mask: Option<&[f32]>) -> Result<()> {
        let n = self.skeleton.bone_count();
        let mut bufs = Buffers {
            warped: vec![Quat::IDENTITY; n],
            fixed: vec![Quat::IDENTITY; n],
            model: vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n],
            states: vec![LegState::default(); self.legs.len()],
        };
        for _ in 0..4 {
            let mut grown = false;
            let mut ramps: Vec<Vec<[f32; 2]>> = Vec::with_capacity(self.legs.len());
            for l in 0..self.legs.len() {
                let mut per_contact = Vec::with_capacity(self.contacts[l].len());
                for c in &self.contacts[l] {
                    let longest = LONGEST_RAMP * (c.end - c.start).rem_euclid(self.cycle);
                    let mut out = [c.ramp_in, c.ramp_out];
                    for (e, ramp) in out.iter_mut().enumerate() {
                        let over = self.hand_over(layer, mask, l, c, e == 1, *ramp, &mut bufs)?;
                        if over > 1.0 && *ramp > 0.0 && *ramp < longest {
                            *ramp = (*ramp * over).min(longest);
                            grown = true;
                        }
                    }
                    per_contact.push(out);
                }
                ramps.push(per_contact);
            }
            for (cs, rs) in self.contacts.iter_mut().zip(ramps) {
                for (c, [a, b]) in cs.iter_mut().zip(rs) {
                    (c.ramp_in, c.ramp_out) = (a, b);
                }
            }
            if !grown {
                break;
            }
            // the drops follow the contacts' weights
            self.drops = self.drop_curves(layer, mask)?;
        }
        Ok(())
    }

    /// How much faster than [`KNEE_RATE`] allows the pass turns leg `l`'s
    /// knee over contact `c`'s ramp of `ramp` seconds at its start (or its
    /// end, `out`), at full weight of each pose of `layer`: the largest ratio
    /// (over 1: too fast) of what it adds to the pose's own change, and of
    /// the change itself where that is faster than the pose's. Sampled at
    /// 240 Hz (a change per 60th of a second is four steps' worth), so the
    /// fastest turn is found whatever the frame's phase. `bufs` are scratch.
    #[allow(clippy::too_many_arguments)]
    fn hand_over(
        &self,
        layer: &Layer,
        mask: Option<&[f32]>,
        l: usize,
        c: &Contact,
        out: bool,
        ramp: f32,
        bufs: &mut Buffers,
    ) -> Result<f32> {
        const STEP: f32 = 1.0 / 240.0;
        let Buffers { warped: rot, fixed, model: scratch, states } = bufs;
        let leg = &self.legs[l];
        let offsets = self.skeleton.offsets();
        // the knee's bend from its local rotation alone (the pelvis drop does not change it)
        let bend = |r: &[Quat]| offsets[leg.knee].angle_between(r[leg.knee] * offsets[leg.ankle]);
        let limit = KNEE_RATE / 60.0;
        let len = (c.end - c.start).rem_euclid(self.cycle);
        let poses = layer.pose_count();
        let mut fastest = 0.0f32;
        for i in 0..poses {
            let weights: Vec<f32> = (0..poses).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
            let mut prev: Option<(f32, f32)> = None;
            // a ramp never outlasts its contact (and the count stays finite)
            let steps = (ramp.min(len) / STEP).ceil() as usize;
            for f in 0..=steps.saturating_add(1) {
                let u = f as f32 * STEP;
                let t = if out { c.start + len - u } else { c.start + u };
                layer.evaluate_pose_masked(t, i, mask, rot)?;
                fixed.copy_from_slice(rot);
                let mut root = layer.walk().clip().position(0, t)?.unwrap_or(Vec3::ZERO);
                self.apply_weights(t, &weights, fixed, &mut root, scratch, states)?;
                let now = (bend(rot), bend(fixed));
                if let Some(p) = prev {
                    // per 60th of a second
                    let (own, with) = (4.0 * (now.0 - p.0), 4.0 * (now.1 - p.1));
                    fastest = fastest.max(((with - own).abs() / limit).max(with.abs() / limit.max(own.abs())));
                }
                prev = Some(now);
            }
        }
        Ok(fastest)
    }

    /// Per pose, the pelvis drop of that pose at full weight over one cycle
    /// (at `config.rate`), smoothed across contact changes: where the
    /// contacts' weights sum to less than 1 (a ramp, a change of feet) the
    /// drop is blended towards the line between the fully planted phases
    /// around it, then low-passed, so the pelvis does not bob as a landing
    /// leg's weight comes in (the knee pops of the runtime mean).
    fn drop_curves(&self, layer: &Layer, mask: Option<&[f32]>) -> Result<Vec<Vec<f32>>> {
        let n = self.skeleton.bone_count();
        let poses = layer.pose_count();
        let walk = layer.walk().clip();
        let samples = self.heights[0].len();
        let dt = self.cycle / samples as f32;
        let mut rot = vec![Quat::IDENTITY; n];
        let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut curves = Vec::with_capacity(poses);
        for i in 0..poses {
            let weights: Vec<f32> = (0..poses).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
            let mut drop = vec![0.0f32; samples];
            let mut cover = vec![0.0f32; samples];
            for k in 0..samples {
                let t = k as f32 * dt;
                layer.evaluate_pose_masked(t, i, mask, &mut rot)?;
                let root = walk.position(0, t)?;
                self.skeleton.compose_by(|b| rot[b], root, &mut model)?;
                let (mut sum, mut cs) = (0.0f32, 0.0f32);
                for l in 0..self.legs.len() {
                    let leg = &self.legs[l];
                    let (c, target) = self.target_weighted(l, t, &weights);
                    sum += c * (model[leg.ankle].position.y - target.y);
                    cs += c;
                }
                drop[k] = if cs > 0.0 { sum / cs } else { 0.0 };
                cover[k] = cs.min(1.0);
            }
            // the line between fully planted phases, cyclic (one pass: a long
            // walk has tens of thousands of samples)
            let full: Vec<usize> = (0..samples).filter(|&k| cover[k] >= 1.0).collect();
            if !full.is_empty() {
                let (first, last) = (full[0] as isize, full[full.len() - 1] as isize);
                let mut at = 0; // the first full sample at or after k
                let line: Vec<f32> = (0..samples)
                    .map(|k| {
                        while at < full.len() && full[at] < k {
                            at += 1;
                        }
                        let next = full.get(at).map_or(first + samples as isize, |&j| j as isize);
                        let prev = match full.get(at) {
                            Some(&j) if j == k => j as isize,
                            _ if at > 0 => full[at - 1] as isize,
                            _ => last - samples as isize,
                        };
                        let (a, b) = (drop[prev.rem_euclid(samples as isize) as usize], drop[next as usize % samples]);
                        let span = (next - prev) as f32;
                        if span <= 0.0 { a } else { a + (b - a) * ((k as isize - prev) as f32 / span) }
                    })
                    .collect();
                for k in 0..samples {
                    drop[k] = cover[k] * drop[k] + (1.0 - cover[k]) * line[k];
                }
            }
            // a cyclic low pass over about a ramp's length, as running sums
            // (no wider than the cycle: a ramp longer than it would index before the ring)
            let radius = ((self.config.ramp / dt) as usize / 2).clamp(1, (samples / 2).max(1));
            let width = 2 * radius + 1;
            let mut sums = vec![0.0f64; samples + width];
            for _ in 0..3 {
                for j in 0..samples + width - 1 {
                    sums[j + 1] = sums[j] + f64::from(drop[(j + samples - radius) % samples]);
                }
                for (k, d) in drop.iter_mut().enumerate() {
                    *d = ((sums[k + width] - sums[k]) / width as f64) as f32;
                }
            }
            curves.push(drop);
        }
        Ok(curves)
    }

    /// The legs.
    pub fn legs(&self) -> &[Leg] {
        &self.legs
    }

    /// Each leg's contacts, in order of their start.
    pub fn contacts(&self, leg: usize) -> &[Contact] {
        &self.contacts[leg]
    }

    /// The walk's root motion per second: zero for a clip whose root
    /// travels (its frame is the world), else estimated from the planted feet.
    pub fn root_velocity(&self) -> Vec3 {
        self.velocity
    }

    /// The walk's cycle (its duration), over which contacts repeat.
    pub fn cycle(&self) -> f32 {
        self.cycle
    }

    /// The skeleton.
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// The contact weight of `leg` at walk time `t` (1 inside a contact,
    /// easing from and to 0 over its first and last `ramp` seconds) and that
    /// contact's target for the ankle in model space at `t`.
    pub fn target(&self, leg: usize, t: f32) -> (f32, Vec3) {
        self.target_weighted(leg, t, &[])
    }

    /// As [`Feet::target`], the lock moved by the footing of each pose at
    /// its weight (see [`Feet::with_footing`]; without it, as `target`).
    pub fn target_weighted(&self, leg: usize, t: f32, weights: &[f32]) -> (f32, Vec3) {
        self.target_at(leg, self.phase(t), weights)
    }

    /// `t` wrapped into the cycle, `[0, cycle)`: as [`loop_time`], with a
    /// truncation in place of its division (a libm call on x86-64's base
    /// instruction set) for times within about 2^23 cycles.
    #[inline]
    fn phase(&self, t: f32) -> f32 {
        if (0.0..self.cycle).contains(&t) {
            return t;
        }
        let x = t / self.cycle;
        if x.abs() >= 8.0e6 {
            return loop_time(t, self.cycle) % self.cycle;
        }
        let k = x as i32 as f32;
        let k = if k > x { k - 1.0 } else { k };
        (t - k * self.cycle).clamp(0.0, self.cycle * (1.0 - f32::EPSILON))
    }

    /// As [`Feet::target_weighted`] at `phase`, already in the cycle.
    #[inline]
    fn target_at(&self, leg: usize, phase: f32, weights: &[f32]) -> (f32, Vec3) {
        // A leg's contacts are disjoint and sorted by start, so the one that
        // can hold `phase` is the last to start at or before it, or (before
        // the first start) the last one, which may wrap round the cycle's end.
        let cs = &self.contacts[leg];
        let k = cs.partition_point(|c| c.start <= phase);
        let Some(ci) = (if k == 0 { cs.len().checked_sub(1) } else { Some(k - 1) }) else {
            return (0.0, Vec3::ZERO);
        };
        let c = &cs[ci];
        // time since the contact started, cyclic, and its length (both
        // differences lie within one cycle: one add wraps them, as
        // rem_euclid would, without its division)
        let wrap = |x: f32| if x < 0.0 { x + self.cycle } else { x };
        let since = wrap(phase - c.start);
        let len = wrap(c.end - c.start);
        if since > len {
            return (0.0, Vec3::ZERO);
        }
        let w = ramp_weight(since, c.ramp_in).min(ramp_weight(len - since, c.ramp_out));
        let mut target = c.lock - self.velocity * (c.start + since);
        if let Some(f) = self.footing.get(leg).and_then(|f| f.get(ci)) {
            for (d, w) in f.iter().zip(weights) {
                target += *d * *w;
            }
        }
        target.y = self.height(leg, phase);
        (w, target)
    }

    /// The foot's model-space rotation for the IK: `warped`, or with
    /// `align_sole` the walk's planted one blended in by the contact weight `c`.
    fn sole(&self, leg: usize, phase: f32, c: f32, warped: Quat) -> Quat {
        let Some(s) = self.soles.get(leg) else { return warped };
        let (k, next, f) = self.sample_at(phase);
        let walk = quat_lerp(s[k], s[next], f);
        quat_lerp(warped, walk, c)
    }

    /// The walk's ankle height of `leg` at `phase`, linearly between samples.
    fn height(&self, leg: usize, phase: f32) -> f32 {
        let h = &self.heights[leg];
        let (k, next, f) = self.sample_at(phase);
        h[k] + (h[next] - h[k]) * f
    }

    /// Where `phase` falls among the cycle's samples (`heights`, `soles`,
    /// `drops`): the sample before it, the one after (cyclic) and the
    /// fraction between them.
    #[inline]
    fn sample_at(&self, phase: f32) -> (usize, usize, f32) {
        let n = self.heights[0].len();
        let x = phase * self.samples_per_second;
        let k = (x as usize).min(n - 1);
        (k, if k + 1 == n { 0 } else { k + 1 }, x - k as f32)
    }

    /// The pass: `local` holds every bone's local rotation at walk time
    /// `time` (the warp's, a layer's, the engine's), `root` the root bone's
    /// translation; both are corrected in place. `weight` is the warp's:
    /// at 0 (or below) the pass does nothing, above 0 it plants the feet
    /// fully (the pelvis drop measured on the weighted pose itself). `scratch` holds
    /// at least a bone count of model transforms (the caller's, so nothing
    /// is allocated; afterwards it holds the model transforms of the planted
    /// legs and the bones that carry them before the IK, lowered by the
    /// pelvis drop, and other entries are not written); `states`, one per leg, says
    /// what happened.
    pub fn apply(
        &self,
        time: f32,
        weight: f32,
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        self.apply_weights(time, &[weight], local, root, scratch, states)
    }

    /// A context for [`Feet::apply_in`]: the buffers one pass needs, sized
    /// for these feet, owned by the caller (one per thread that runs passes).
    pub fn context(&self) -> Result<FeetContext> {
        let n = self.skeleton.bone_count();
        let mut local = try_vec(n, "feet context rotations")?;
        local.resize(n, Quat::IDENTITY);
        let mut model = try_vec(n, "feet context model transforms")?;
        model.resize(n, ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO });
        Ok(FeetContext { local, model, states: vec![LegState::default(); self.legs.len()] })
    }

    /// As [`Feet::apply_weights`] on rotations of any type that converts to and
    /// from a quaternion (glam's, or a C struct read and written in place),
    /// with the buffers of `ctx` (made by [`Feet::context`] for feet of the
    /// same bone and leg counts); `ctx.states()` then says what the pass did.
    /// On an error `rotations` and `root` are as they were. Allocates nothing.
    pub fn apply_in<R: Copy + Into<Quat> + From<Quat>>(
        &self,
        ctx: &mut FeetContext,
        time: f32,
        weights: &[f32],
        rotations: &mut [R],
        root: &mut Vec3,
    ) -> Result<()> {
        let n = self.skeleton.bone_count();
        if rotations.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: rotations.len() });
        }
        if ctx.local.len() != n {
            return Err(Error::CountMismatch { what: "feet context bones", expected: n, found: ctx.local.len() });
        }
        if ctx.states.len() != self.legs.len() {
            return Err(Error::CountMismatch {
                what: "feet context legs",
                expected: self.legs.len(),
                found: ctx.states.len(),
            });
        }
        for (q, r) in ctx.local.iter_mut().zip(rotations.iter()) {
            *q = (*r).into();
        }
        let mut r = *root;
        self.apply_weights(time, weights, &mut ctx.local, &mut r, &mut ctx.model, &mut ctx.states)?;
        for (o, q) in rotations.iter_mut().zip(ctx.local.iter()) {
            *o = R::from(*q);
        }
        *root = r;
        Ok(())
    }

    /// As [`Feet::apply`] after a layer with several poses: `weights` are
    /// the layer's (one per pose: with [`Feet::with_footing`], exactly as
    /// many as the layer has poses, else [`Error::CountMismatch`]). The pass
    /// runs where the largest weight is above 0 and then plants each foot
    /// fully (by its contact's ramp alone: a planted foot stays planted at
    /// weight 0.25 as at 1); with [`Feet::with_footing`] each pose's footing
    /// moves the locks, and its pelvis drop lowers the root, by its weight
    /// (clamped to [0, 1]).
    pub fn apply_weights(
        &self,
        time: f32,
        weights: &[f32],
        local: &mut [Quat],
        root: &mut Vec3,
        scratch: &mut [ModelTransform],
        states: &mut [LegState],
    ) -> Result<()> {
        let time = finite(time, || "time".into())?;
        // feet with a layer's footing read one weight per pose of that layer
        if !self.drops.is_empty() && weights.len() != self.drops.len() {
            return Err(Error::CountMismatch {
                what: "pose weights",
                expected: self.drops.len(),
                found: weights.len(),
            });
        }
        let mut weight = 0.0f32;
        for (i, w) in weights.iter().enumerate() {
            weight = weight.max(finite(*w, || format!("weight {i}"))?);
        }
        let n = self.skeleton.bone_count();
        if local.len() != n {
            return Err(Error::BoneCountMismatch { expected: n, found: local.len() });
        }
        if !root.is_finite() || !all_finite(local) {
            return Err(Error::NonFinite { what: "rotations or root".into() });
        }
        if scratch.len() < n || states.len() < self.legs.len() {
            return Err(Error::BufferTooSmall {
                needed: n.max(self.legs.len()),
                provided: scratch.len().min(states.len()),
            });
        }
        let phase = self.phase(time);
        let away = (*root - self.roots[self.sample_at(phase).0]).abs().max_element();
        if away > self.root_range {
            return Err(Error::InvalidWeight {
                what: format!(
                    "the root's distance from the walk's root at time {time} (the pass works in the walk's frame; at most {})",
                    self.root_range
                ),
                value: away,
            });
        }
        let legs = self.legs.len();
        states[..legs].fill(LegState::default());
        let w = weight.clamp(0.0, 1.0);
        if w == 0.0 {
            return Ok(());
        }
        let (mut targets, mut planted) = ([(0.0f32, Vec3::ZERO); MAX_LEGS], 0usize);
        for (l, t) in targets.iter_mut().enumerate().take(legs) {
            *t = self.target_at(l, phase, weights);
            if t.0 > 0.0 {
                planted |= 1 << l;
            }
        }
        let targets = &targets[..legs];
        // only the planted legs and what carries them: the rest of the body,
        // and a leg in the air, is neither read nor composed
        let chain = &self.chains[planted];
        // what the pass reads must be rotations of any non-zero length (the
        // compose normalises them; a zero one is refused before anything is written)
        self.skeleton.compose_subset_checked(chain, |b| local[b], Some(*root), scratch)?;
        // the pelvis drop: planted ankles down to their targets' height
        let drop = if self.drops.is_empty() || self.drops.len() != weights.len() {
            let (mut sum, mut cs) = (0.0f32, 0.0f32);
            for (leg, &(c, t)) in self.legs.iter().zip(targets).filter(|(_, t)| t.0 > 0.0) {
                sum += c * (scratch[leg.ankle].position.y - t.y);
                cs += c;
            }
            // (most of the time one leg is planted: no division); the
            // geometry is the weighted pose's, so the weight is in it already
            if cs > 1.0 { sum / cs } else { sum }
        } else {
            // the footing's smoothed drop of each pose, by its weight
            let (k, next, f) = self.sample_at(phase);
            weights.iter().zip(&self.drops).map(|(wi, d)| wi.clamp(0.0, 1.0) * (d[k] + (d[next] - d[k]) * f)).sum()
        };
        // and further where a planted leg could not reach its target: the
        // hip comes down until the leg that needs it most can (by its
        // contact weight; the other legs can bend)
        let mut extra = 0.0f32;
        for (l, (leg, &(c, t))) in self.legs.iter().zip(targets).enumerate() {
            if c <= 0.0 {
                continue;
            }
            let hip = scratch[leg.hip].position - Vec3::Y * drop;
            let reach = HIP_REACH * (self.lengths[l][0] + self.lengths[l][1]);
            let (dx2, dy) = (((t - hip) * Vec3::new(1.0, 0.0, 1.0)).length_squared(), hip.y - t.y);
            if dx2 + dy * dy > reach * reach {
                // down until the hip is within reach; past reach horizontally,
                // down to the target's height (continuous where the two meet)
                let down = if dx2 < reach * reach { dy - (reach * reach - dx2).sqrt() } else { dy };
                extra = f32::max(extra, c * down);
            }
        }
        // a root translated down moves every joint down with it: no new composition
        let by = drop + extra;
        if by != 0.0 {
            root.y -= by;
            for &b in chain {
                scratch[b].position.y -= by;
            }
        }
        for (l, (leg, &(c, target))) in self.legs.iter().zip(targets).enumerate() {
            // a planted foot is planted at any weight above 0 (the warped leg
            // at a partial weight lands near the lock as it does at full)
            let k = c;
            if k <= 0.0 {
                continue;
            }
            // solve for the target itself, then blend the leg's rotations by
            // the contact's ramp
            let bones = [leg.hip, leg.knee, leg.ankle];
            // (the caller's, normalised: the blend below reads them)
            let before = bones.map(|b| {
                let q = local[b];
                if (q.length_squared() - 1.0).abs() <= 1e-5 { q } else { normalized(q).unwrap_or(q) }
            });
            let foot = self.sole(l, phase, c, scratch[leg.ankle].rotation);
            let unreachable = self.solve(l, target, foot, local, scratch);
            if k < 1.0 {
                for (b, q0) in bones.into_iter().zip(before) {
                    local[b] = quat_lerp(q0, local[b], k);
                }
            }
            // the legs are independent chains: the next leg's joints are as
            // they were, so no new composition is needed
            states[l] = LegState { active: true, unreachable };
        }
        Ok(())
    }

    /// Two-bone IK of one leg towards `goal` (model space), on the model
    /// transforms in `m`; writes the thigh, calf and foot local rotations.
    /// Returns whether the goal was out of reach.
    ///
    /// Written for latency (it is most of the pass): the bones' lengths are
    /// the skeleton's (a rotation does not change them, so neither they nor
    /// the unit directions along them need a square root), and the calf's
    /// direction after the thigh's turn comes from the unnormalised arc
    /// (one division) while the normalised arc is made beside it. The
    /// results are products of unit quaternions: unit to a few ulp, so not
    /// normalised again.
    fn solve(&self, l: usize, goal: Vec3, foot: Quat, local: &mut [Quat], m: &[ModelTransform]) -> bool {
        let leg = &self.legs[l];
        let [l1, l2, inv1, inv2] = self.lengths[l];
        let (hip, k, a) = (m[leg.hip].position, m[leg.knee].position, m[leg.ankle].position);
        let (thigh_rot, calf_rot) = (m[leg.hip].rotation, m[leg.knee].rotation);
        let to = goal - hip;
        let d0 = to.length();
        if d0 < 1e-6 {
            return false;
        }
        let dir = to * (1.0 / d0);
        // soft limit: past 97 % of the leg's length (or past the warped
        // leg's own reach, if further: a leg the pose holds straight is not
        // bent by it) the reach eases towards full length instead of
        // snapping straight
        let reach = l1 + l2;
        let soft = (SOFT * reach).max((a - hip).length().min(0.995 * reach));
        let d = if d0 > soft { soft + (reach - soft) * (1.0 - (-(d0 - soft) / (reach - soft)).exp()) } else { d0 };
        let d = d.max((l1 - l2).abs() + 1e-5);
        let unreachable = d0 > d + 1e-4;
        // The knee bends where the warped knee bends (its offset from the
        // hip-ankle line), so a pose's knees keep their side; where the
        // warped leg is nearly straight that offset says nothing and the
        // walk's knee direction, turned by the warped thigh, takes over
        // smoothly (it weighs as a bend of about 3 degrees). A knee bent
        // against the walk's direction counts as straight: the offset and
        // the walk's term never cancel, so the bend cannot flip sideways.
        let (kh, ah) = (k - hip, a - hip);
        let line = ah * ah.length_squared().max(1e-12).recip();
        let off = kh - ah * kh.dot(line);
        let walk = thigh_rot * self.poles[l];
        let walk = (walk - ah * walk.dot(line)).normalize_or_zero();
        let p = off + walk * ((-off.dot(walk)).max(0.0) + 0.05 * l1);
        // carried with the leg's axis onto the goal's direction: the knee
        // plane turns with the leg (a projection flips it where the goal
        // lies far off the warped leg's axis)
        let axis = ah * ah.length_squared().max(1e-12).sqrt().recip();
        let p = Arc::new(axis, dir).map_or(p, |arc| arc.rotate(p));
        let pole = (p - dir * p.dot(dir)).try_normalize().unwrap_or_else(|| dir.any_orthonormal_vector());
        let cos_h = ((l1 * l1 + d * d - l2 * l2) * (0.5 * inv1) / d).clamp(-1.0, 1.0);
        let thigh_dir = dir * cos_h + pole * (1.0 - cos_h * cos_h).max(0.0).sqrt();
        // the thigh turns by the shortest arc onto its new direction; the
        // calf, carried by it, then turns onto the reach
        let (from, calf) = (kh * inv1, (a - k) * inv2);
        let (r1, calf_now) = match Arc::new(from, thigh_dir) {
            Some(arc) => (arc.quat(), arc.rotate(calf)),
            None => {
                let r = half_turn(from);
                (r, r * calf)
            }
        };
        let calf_dir = (dir * d - thigh_dir * l1) * inv2;
        let r2 = Arc::new(calf_now, calf_dir).map_or_else(|| half_turn(calf_now), |arc| arc.quat());
        let thigh = r1 * thigh_rot;
        let calf = r2 * (r1 * calf_rot);
        let parent = self.skeleton.parents()[leg.hip].map_or(Quat::IDENTITY, |p| m[p].rotation);
        // The arcs are unit when their vectors are; far from the walk (large
        // pose weights: a big pelvis drop) they drift from unit by a per cent
        // (found by the layer_feet fuzz target), so an output off unit by more
        // than a rounding is normalised (a compare per bone otherwise).
        let unit = |q: Quat| {
            let l2 = q.length_squared();
            if (l2 - 1.0).abs() <= 4e-6 { q } else { q * l2.sqrt().recip() }
        };
        local[leg.hip] = unit(parent.inverse() * thigh);
        local[leg.knee] = unit(thigh.inverse() * calf);
        // the ankle keeps its orientation in model space (the warped one, or
        // the walk's planted one with align_sole)
        local[leg.ankle] = unit(calf.inverse() * foot);
        unreachable
    }
}

/// The shortest rotation from unit `from` to unit `to`, unnormalised: the
/// quaternion `(from x to, 1 + from . to)`, whose squared length is twice
/// its `w` (the half-angle form without its square root).
#[derive(Clone, Copy)]
struct Arc {
    axis: Vec3,
    w: f32,
}

impl Arc {
    /// `None` within 1e-6 of half a turn, where the axis is undefined.
    #[inline(always)]
    fn new(from: Vec3, to: Vec3) -> Option<Arc> {
        let w = 1.0 + from.dot(to);
        (w >= 1e-6).then(|| Arc { axis: from.cross(to), w })
    }

    /// The unit quaternion (as glam's `from_rotation_arc`).
    #[inline(always)]
    fn quat(self) -> Quat {
        let s = 1.0 / (2.0 * self.w).sqrt();
        Quat::from_xyzw(self.axis.x * s, self.axis.y * s, self.axis.z * s, self.w * s)
    }

    /// `v` turned by the arc: v + c x v + c x (c x v) / w, the unit
    /// quaternion's sandwich with its scale folded in (one division, no root).
    #[inline(always)]
    fn rotate(self, v: Vec3) -> Vec3 {
        let cv = self.axis.cross(v);
        v + cv + self.axis.cross(cv) * (1.0 / self.w)
    }
}

/// Half a turn about an axis perpendicular to unit `from`.
fn half_turn(from: Vec3) -> Quat {
    Quat::from_axis_angle(from.any_orthonormal_vector(), std::f32::consts::PI)
}

/// Fills runs of unplanted samples no longer than `gap` that stay low and
/// have planted samples on both sides (cyclic).
fn merge_gaps(planted: &mut [bool], low: &[bool], gap: usize) {
    let n = planted.len();
    if planted.iter().all(|&p| p) || !planted.iter().any(|&p| p) {
        return;
    }
    let start = planted.iter().position(|&p| p).unwrap_or(0);
    let mut k = 0;
    while k < n {
        let i = (start + k) % n;
        if planted[i] {
            k += 1;
            continue;
        }
        let mut len = 0;
        while len < n && !planted[(i + len) % n] {
            len += 1;
        }
        if len <= gap && (0..len).all(|j| low[(i + j) % n]) {
            for j in 0..len {
                planted[(i + j) % n] = true;
            }
        }
        k += len;
    }
}

/// The share of a leg's length past which its reach eases towards full
/// stretch (the soft limit that keeps knees from popping straight).
const SOFT: f32 = 0.97;

/// Where a planted leg cannot reach, the extra pelvis drop brings the hip to
/// this fraction of the leg's length from the target: inside full extension,
/// so the leg stays nearly as straight as the pose has it (a smaller knee
/// change as the IK comes in). The soft limit starts at [`SOFT`] or at the
/// warped leg's own reach, if further, so a leg the pose holds straight
/// reaches its target.
const HIP_REACH: f32 = 0.985;

/// Scratch of [`Feet::hand_over`]: the warped and the fixed rotations, model
/// transforms, leg states.
struct Buffers {
    warped: Vec<Quat>,
    fixed: Vec<Quat>,
    model: Vec<ModelTransform>,
    states: Vec<LegState>,
}

/// Whether every component of every rotation is finite. The fast path sums
/// them (four lanes, four sums in flight: about one add per rotation): a
/// NaN or an infinity makes the sum non-finite, and finite values only do
/// past f32's range, so a finite sum settles it and otherwise each
/// component is looked at (the check runs on every bone each frame).
fn all_finite(q: &[Quat]) -> bool {
    let mut acc = [Vec4::ZERO; 4];
    let chunks = q.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for (a, r) in acc.iter_mut().zip(c) {
            *a += Vec4::from(*r);
        }
    }
    for (a, r) in acc.iter_mut().zip(rest) {
        *a += Vec4::from(*r);
    }
    (acc[0] + acc[1] + acc[2] + acc[3]).is_finite() || q.iter().all(|r| r.is_finite())
}

/// The weight `at` seconds inside a contact's edge with a ramp of `ramp`
/// seconds: smoothstep (C1) up to 1 at the ramp's end.
fn ramp_weight(at: f32, ramp: f32) -> f32 {
    if at < ramp { smoothstep(at / ramp) } else { 1.0 }
}

/// The runs of `true` in a cyclic sequence sampled every `dt`, at least
/// `min` long, as contacts locked where `world(k)` is at their first sample.
fn runs(planted: &[bool], dt: f32, min: f32, cyclic: bool, world: impl Fn(usize) -> Vec3) -> Vec<Contact> {
    let n = planted.len();
    if planted.iter().all(|&p| p) {
        return vec![Contact { start: 0.0, end: (n - 1) as f32 * dt, lock: world(0), ramp_in: 0.0, ramp_out: 0.0 }];
    }
    // cyclic: start from a sample that is not planted, so no run is split by
    // the wrap; a clip that travels does not loop in the world, so its runs
    // stop at its end and start again at 0, each with its own lock
    let first_free = if cyclic { planted.iter().position(|&p| !p).unwrap_or(0) } else { 0 };
    let mut out = Vec::new();
    let mut k = 0;
    while k < n {
        let i = (first_free + k) % n;
        if !planted[i] {
            k += 1;
            continue;
        }
        let mut len = 0;
        while len < n && planted[(i + len) % n] && (cyclic || i + len < n) {
            len += 1;
        }
        if len as f32 * dt >= min {
            let end = (i + len - 1) % n;
            out.push(Contact {
                start: i as f32 * dt,
                end: end as f32 * dt,
                lock: world(i),
                ramp_in: 0.0,
                ramp_out: 0.0,
            });
        }
        k += len;
    }
    out.sort_by(|a, b| a.start.total_cmp(&b.start));
    out
}

/// A build's work (samples of the walk x bones x (1 + poses)) within
/// [`MAX_FEET_WORK`], checked before any is done.
fn check_work(samples: usize, bones: usize, poses: usize) -> Result<()> {
    if samples.saturating_mul(bones).saturating_mul(poses + 1) > MAX_FEET_WORK {
        return Err(Error::TooLarge {
            what: format!(
                "a feet pass over {samples} samples of the walk x {bones} bones x (1 + {poses} poses) (at most {MAX_FEET_WORK})"
            ),
        });
    }
    Ok(())
}
