//! When and where the walk's feet are planted: the contacts, the root speed
//! of an in-place walk, and what the pass needs of the walk (its feet's
//! heights, knee directions, roots).

use glam::{Quat, Vec3};

use super::{Feet, FeetConfig, Leg, MAX_LEGS, check_work, legs};
use crate::clip::Clip;
use crate::error::{Error, Result};
use crate::skeleton::{ModelTransform, Skeleton};

/// One interval in which a foot is planted, in walk time (seconds, in
/// `[0, cycle)`; `end < start` when it wraps round the cycle's end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// When the foot lands.
    pub start: f32,
    /// When it lifts.
    pub end: f32,
    /// The walk's ankle as the foot lands, in the walk's world frame (for an
    /// in-place walk, model space moved on at the root speed). A planted
    /// ankle then goes where the walk's goes, moved by the footing: a planted
    /// foot rolls (its heel rises about the ball), and an ankle held still
    /// while it rolls slides the ball back.
    pub lock: Vec3,
    /// The IK blends in over this long from `start` (seconds, C1): the
    /// configured ramp, at most a third of the contact; with a layer's
    /// footing ([`Feet::with_footing`]) 0: the foot is planted over the
    /// whole contact and its lock handed back over the swing after it.
    pub ramp_in: f32,
    /// The IK blends out over this long before `end`, as `ramp_in`.
    pub ramp_out: f32,
}

impl Feet {
    /// Finds the contacts of `legs` in `walk` on `skeleton`. Fails for no
    /// legs, more than [`MAX_LEGS`], invalid legs, bad tolerances, and a walk in which no foot is
    /// ever planted.
    pub fn new(skeleton: &Skeleton, walk: &Clip, legs: &[Leg], config: FeetConfig) -> Result<Feet> {
        config.validate()?;
        if legs.is_empty() {
            return Err(Error::UnknownName {
                name: format!(
                    "legs: none given, and none found by name (thigh/calf/foot, any case, any `prefix:`; tried {})",
                    legs::tried()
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
        let mut toe_floors = vec![f32::INFINITY; legs.len()];
        let mut soles: Vec<Vec<Quat>> = vec![Vec::new(); if config.align_sole { legs.len() } else { 0 }];
        let mut poles = vec![Vec3::ZERO; legs.len()];
        let mut roots = Vec::with_capacity(n);
        let mut headings = Vec::with_capacity(n + 1);
        for k in 0..n {
            let t = k as f32 * dt;
            walk.rotations(t, &mut rot)?;
            let root = walk.position(0, t)?;
            roots.push(root.unwrap_or(skeleton.offsets()[0]));
            headings.push(super::motion::heading_of(rot[0]));
            skeleton.compose_by(|b| rot[b], root, &mut model)?;
            for (l, leg) in legs.iter().enumerate() {
                let (hip, knee, ankle) = (model[leg.hip].position, model[leg.knee].position, model[leg.ankle].position);
                track[l].push(ankle);
                if let Some(toe) = leg.toe {
                    toe_floors[l] = toe_floors[l].min(model[toe].position.y);
                }
                if let Some(s) = soles.get_mut(l) {
                    s.push(model[leg.ankle].rotation);
                }
                // where the knee sits off the hip-ankle line, in the thigh's frame
                let line = (ankle - hip).normalize_or_zero();
                let off = (knee - hip) - line * (knee - hip).dot(line);
                poles[l] += model[leg.hip].rotation.inverse() * off;
            }
        }
        // the root at the cycle's end too, for the root motion over whole cycles
        walk.rotations(cycle, &mut rot)?;
        let root_end = walk.position(0, cycle)?.unwrap_or(skeleton.offsets()[0]);
        headings.push(super::motion::heading_of(rot[0]));
        super::motion::unwrap(&mut headings);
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
        let lowest: Vec<f32> = (0..legs.len())
            .map(|l| {
                let mut ys: Vec<f32> = track[l].iter().map(|p| p.y).collect();
                ys.sort_by(f32::total_cmp);
                ys[ys.len() / 50]
            })
            .collect();
        let lows: Vec<Vec<bool>> = (0..legs.len())
            .map(|l| track[l].iter().map(|p| p.y <= lowest[l] + config.height_tolerance).collect())
            .collect();
        // the floor an ankle is kept above on the engine's ground: its very
        // lowest in the walk, so the walk itself never needs a lift
        let floors: Vec<f32> = track.iter().map(|t| t.iter().map(|p| p.y).fold(f32::INFINITY, f32::min)).collect();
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
        let cyclic = travel.length() <= 0.05 * cycle;
        let mut contacts = Vec::with_capacity(legs.len());
        for l in 0..legs.len() {
            let mut planted: Vec<bool> = (0..n)
                .map(|k| {
                    lows[l][k] && ((vel(l, k) + velocity) * Vec3::new(1.0, 0.0, 1.0)).length() < config.speed_tolerance
                })
                .collect();
            merge_gaps(&mut planted, &lows[l], (config.merge_gap / dt) as usize);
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
            cyclic,
            samples_per_second: n as f32 / cycle,
            config,
            heights,
            paths: track.clone(),
            floors,
            toe_floors,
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
            lift_turns: Vec::new(),
            drops: Vec::new(),
            lifts: Vec::new(),
            roots,
            root_end,
            headings,
            root_range: 10.0
                * legs
                    .iter()
                    .map(|l| skeleton.offsets()[l.knee].length() + skeleton.offsets()[l.ankle].length())
                    .fold(0.0, f32::max),
            chain: skeleton.and_ancestors(&legs.iter().flat_map(|l| [l.hip, l.knee, l.ankle]).collect::<Vec<_>>()),
        })
    }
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
