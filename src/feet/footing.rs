//! A layer's footing: where each pose lands the feet, its pelvis drop over
//! the cycle, and the contacts' ramps lengthened to keep the knees' rate.

use glam::{Quat, Vec3};

use super::{Contact, Feet, KNEE_RATE, LONGEST_RAMP, LegState, check_work};
use crate::error::{Error, Result};
use crate::layer::Layer;
use crate::skeleton::ModelTransform;

impl Feet {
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
        let ankles = self.ankle_heights(layer, bone_weights)?;
        self.drops = self.drop_curves(&ankles);
        self.lengthen_ramps(layer, bone_weights, &ankles)?;
        self.lifts = self.lift_curves(&ankles);
        Ok(self)
    }

    /// Lengthens each contact's ramps where the hand-over turns a knee
    /// faster than [`KNEE_RATE`] allows: the pass at full weight of each
    /// pose, at 60 fps over each ramp, against the warped leg; a ramp over
    /// the rate grows in proportion (the hand-over's speed goes as one over
    /// the ramp), the two together up to twice [`LONGEST_RAMP`] of their
    /// contact, for at most four rounds. (A pose
    /// whose legs differ, one bent and one straight, drops the pelvis for
    /// the bent one; the straight one, planted, bends to follow and hands
    /// that bend back as it lifts.)
    fn lengthen_ramps(&mut self, layer: &Layer, mask: Option<&[f32]>, ankles: &[Vec<Vec<f32>>]) -> Result<()> {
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
                    let len = (c.end - c.start).rem_euclid(self.cycle);
                    let mut out = [c.ramp_in, c.ramp_out];
                    for e in 0..2 {
                        // (the two share twice LONGEST_RAMP of the contact: a
                        // ramp the knee needs longer takes what the other
                        // leaves)
                        let longest = (2.0 * LONGEST_RAMP * len - out[1 - e]).max(0.0);
                        let ramp = out[e];
                        let over = self.hand_over(layer, mask, l, c, e == 1, ramp, &mut bufs)?;
                        if over > 1.0 && ramp > 0.0 && ramp < longest {
                            out[e] = (ramp * over).min(longest);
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
            self.drops = self.drop_curves(ankles);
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

/// Scratch of [`Feet::hand_over`]: the warped and the fixed rotations, model
/// transforms, leg states.
struct Buffers {
    warped: Vec<Quat>,
    fixed: Vec<Quat>,
    model: Vec<ModelTransform>,
    states: Vec<LegState>,
}
