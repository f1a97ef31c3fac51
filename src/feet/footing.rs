//! A layer's footing: where each pose lands the feet, its pelvis drop over
//! the cycle, its lifts, and what the pass does to each leg as a contact
//! ends (handed back over the swing).

use glam::{Quat, Vec3};

use super::{Contact, Feet, Leg, LegState, LiftTurns, check_work};
use crate::error::{Error, Result};
use crate::layer::Layer;
use crate::skeleton::ModelTransform;

impl Feet {
    /// These feet with the footing of `layer`'s poses: each contact's lock
    /// moved, by each pose's weight, to where that pose at full weight puts
    /// the foot as it lands, so the pass keeps the warped walk's own
    /// footsteps and removes only their skate (the knee does not have to
    /// carry the shift's change of footing); the pelvis drop of each pose
    /// precomputed over the cycle; no ramps inside the contacts (the foot
    /// is planted over the whole contact) and, per contact and pose, what the
    /// pass does to the leg as the contact ends, for the stateless pass to
    /// hand back over the swing after it (it runs the pass once a contact
    /// and pose). The layer must be on this walk; then give
    /// [`Feet::apply_weights`] the layer's weights.
    pub fn with_footing(self, layer: &Layer) -> Result<Feet> {
        self.with_footing_masked(layer, None)
    }

    /// As [`Feet::with_footing`] for a layer the engine evaluates with
    /// `bone_weights` (one per pose and bone, as [`Layer::evaluate`] takes
    /// them): the footing, the pelvis drop and the hand-back are those of the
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
        let footing = self.per_contact_and_pose(poses, |l, leg, c, i| {
            layer.evaluate_pose_masked(c.start, i, bone_weights, &mut rot)?;
            let root = walk.position(0, c.start)?;
            self.skeleton.compose_by(|b| rot[b], root, &mut model)?;
            // (from the walk's own ankle: a planted foot goes where it goes)
            let d = model[leg.ankle].position - self.lock_at(l, c.start);
            Ok(Vec3::new(d.x, 0.0, d.z))
        })?;
        // the lock is handed back over the swing after its contact, so the
        // foot is planted over the whole of the contact: no ramps
        for cs in &mut self.contacts {
            for c in cs {
                (c.ramp_in, c.ramp_out) = (0.0, 0.0);
            }
        }
        self.footing = footing;
        let ankles = self.ankle_heights(layer, bone_weights)?;
        self.drops = self.drop_curves(&ankles);
        self.lifts = self.lift_curves(&ankles);
        self.lift_turns = self.lift_turns(layer, bone_weights)?;
        Ok(self)
    }

    /// Per leg, contact and pose, what the pass at full weight of the pose
    /// does to the leg as the contact ends (its last sample): the turns on
    /// the pose's leg and the extra pelvis drop, for the stateless pass to
    /// hand back over the swing (the held pass measures its own).
    fn lift_turns(&self, layer: &Layer, mask: Option<&[f32]>) -> Result<Vec<Vec<Vec<LiftTurns>>>> {
        let n = self.skeleton.bone_count();
        let poses = layer.pose_count();
        let (mut pose, mut fixed) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
        let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut states = vec![LegState::default(); self.legs.len()];
        self.per_contact_and_pose(poses, |_, leg, c, i| {
            let weights: Vec<f32> = (0..poses).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
            layer.evaluate_pose_masked(c.end, i, mask, &mut pose)?;
            fixed.copy_from_slice(&pose);
            let root = layer.walk().clip().position(0, c.end)?.unwrap_or(self.skeleton.offsets()[0]);
            let mut lowered = root;
            self.apply_weights(c.end, &weights, &mut fixed, &mut lowered, &mut model, &mut states)?;
            let (k, next, f) = self.sample_at(self.phase(c.end));
            let drop = self.drops[i][k] + (self.drops[i][next] - self.drops[i][k]) * f;
            let turns = [leg.hip, leg.knee, leg.ankle].map(|b| (fixed[b] * pose[b].inverse()).normalize());
            Ok(LiftTurns { turns, extra: (root.y - lowered.y - drop).max(0.0) })
        })
    }

    /// `f(leg index, leg, contact, pose)` for every leg, each of its
    /// contacts and each of `poses` poses, in that nesting.
    fn per_contact_and_pose<T>(
        &self,
        poses: usize,
        mut f: impl FnMut(usize, &Leg, &Contact, usize) -> Result<T>,
    ) -> Result<Vec<Vec<Vec<T>>>> {
        let mut out = Vec::with_capacity(self.legs.len());
        for (l, leg) in self.legs.iter().enumerate() {
            let mut per_contact = Vec::with_capacity(self.contacts[l].len());
            for c in &self.contacts[l] {
                per_contact.push((0..poses).map(|i| f(l, leg, c, i)).collect::<Result<Vec<T>>>()?);
            }
            out.push(per_contact);
        }
        Ok(out)
    }

    /// Per pose, the pelvis drop of that pose at full weight over one cycle
    /// (at `config.rate`), smoothed across contact changes: where the
    /// contacts' weights sum to less than 1 (a ramp, a change of feet) the
    /// drop is blended towards the line between the fully planted phases
    /// around it, then low-passed, so the pelvis does not bob as a landing
    /// leg's weight comes in (the knee pops of the runtime mean).
    fn drop_curves(&self, ankles: &[Vec<Vec<f32>>]) -> Vec<Vec<f32>> {
        let poses = ankles.len();
        let samples = self.heights[0].len();
        let dt = self.cycle / samples as f32;
        let mut curves = Vec::with_capacity(poses);
        for (i, pose) in ankles.iter().enumerate() {
            let weights: Vec<f32> = (0..poses).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
            let mut drop = vec![0.0f32; samples];
            let mut cover = vec![0.0f32; samples];
            for k in 0..samples {
                let t = k as f32 * dt;
                let (mut sum, mut cs) = (0.0f32, 0.0f32);
                for (l, ankle) in pose.iter().enumerate() {
                    let (c, target) = self.target_weighted(l, t, &weights);
                    sum += c * (ankle[k] - target.y);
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
            low_pass(&mut drop, radius, self.cyclic);
            curves.push(drop);
        }
        curves
    }

    /// Per pose of `layer` at full weight (masked by `mask`), per leg, the
    /// ankle's height in model space at each of the cycle's samples (the
    /// walk's root): what the drops and the lifts are made from, computed once.
    fn ankle_heights(&self, layer: &Layer, mask: Option<&[f32]>) -> Result<Vec<Vec<Vec<f32>>>> {
        let n = self.skeleton.bone_count();
        let walk = layer.walk().clip();
        let samples = self.heights[0].len();
        let dt = self.cycle / samples as f32;
        let mut rot = vec![Quat::IDENTITY; n];
        let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
        let mut out = Vec::with_capacity(layer.pose_count());
        for i in 0..layer.pose_count() {
            let mut per_leg = vec![Vec::with_capacity(samples); self.legs.len()];
            for k in 0..samples {
                let t = k as f32 * dt;
                layer.evaluate_pose_masked(t, i, mask, &mut rot)?;
                let root = walk.position(0, t)?;
                self.skeleton.compose_by(|b| rot[b], root, &mut model)?;
                for (h, leg) in per_leg.iter_mut().zip(&self.legs) {
                    h.push(model[leg.ankle].position.y);
                }
            }
            out.push(per_leg);
        }
        Ok(out)
    }
}

impl Feet {
    /// Per pose and leg, the lift that keeps the foot above its floor (the
    /// walk's lowest ankle) where the pelvis drop would put it under, at
    /// full weight over one cycle: the need widened by a max filter over
    /// the low pass's reach and then low-passed, so it rises ahead of the
    /// need, smoothly, and never falls below it.
    fn lift_curves(&self, ankles: &[Vec<Vec<f32>>]) -> Vec<Vec<Vec<f32>>> {
        let poses = ankles.len();
        let samples = self.heights[0].len();
        let dt = self.cycle / samples as f32;
        let radius = ((self.config.ramp / dt) as usize / 2).clamp(1, (samples / 6).max(1));
        let mut out = Vec::with_capacity(poses);
        for (i, pose) in ankles.iter().enumerate() {
            let weights: Vec<f32> = (0..poses).map(|k| if k == i { 1.0 } else { 0.0 }).collect();
            let mut need = vec![vec![0.0f32; samples]; self.legs.len()];
            for (k, &drop) in self.drops[i].iter().enumerate() {
                let t = k as f32 * dt;
                for (l, ankle) in pose.iter().enumerate() {
                    let (c, target) = self.target_weighted(l, t, &weights);
                    if c >= 1.0 {
                        continue;
                    }
                    // the leg is blended from the solved one (at the target's
                    // height) and the pose's, lowered by the drop
                    let floor = self.floors[l];
                    let y = ankle[k] - drop;
                    need[l][k] = (floor - y - c / (1.0 - c) * (target.y - floor)).max(0.0);
                }
            }
            for curve in &mut need {
                widen(curve, (3 * radius).min(samples / 2), self.cyclic);
                low_pass(curve, radius, self.cyclic);
            }
            out.push(need);
        }
        out
    }
}

/// Sample `k` of `n`, `k` counted from `n` before the first: wrapped round
/// for a cyclic walk, held at the ends for one that travels.
#[inline]
fn at(k: usize, n: usize, cyclic: bool) -> usize {
    if cyclic { k % n } else { k.clamp(n, 2 * n - 1) - n }
}

/// `x` replaced by its largest within `reach` samples either side.
fn widen(x: &mut [f32], reach: usize, cyclic: bool) {
    let n = x.len();
    let src = x.to_vec();
    for (k, v) in x.iter_mut().enumerate() {
        *v = (0..=2 * reach).map(|j| src[at(k + n + j - reach, n, cyclic)]).fold(f32::NEG_INFINITY, f32::max);
    }
}

/// Three passes of a box filter `2 * radius + 1` samples wide.
fn low_pass(x: &mut [f32], radius: usize, cyclic: bool) {
    let n = x.len();
    let width = 2 * radius + 1;
    let mut sums = vec![0.0f64; n + width];
    for _ in 0..3 {
        for j in 0..n + width - 1 {
            sums[j + 1] = sums[j] + f64::from(x[at(j + n - radius, n, cyclic)]);
        }
        for (k, v) in x.iter_mut().enumerate() {
            *v = ((sums[k + width] - sums[k]) / width as f64) as f32;
        }
    }
}
