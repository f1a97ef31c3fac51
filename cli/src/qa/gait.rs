//! The live gait blend over the corpus (#28 in the quality corpus): the
//! built-in walk and run of each variant as a gait set, driven by seeded
//! speed schedules at 60 and 240 Hz through the one-call frame
//! (`GaitSet::frame_in`), with a style layer on top in some cases and the
//! feet pass after in others. Measured on the frame's output:
//!
//! - a **spike**: a bone turning in one frame more than 1.25 x what its
//!   inputs turn it plus 2e-3 rad (a 60th of a second; scaled with the
//!   frame), measured on the frame without the feet pass (the blend, the
//!   style, the stride warp; a leg the stride warps is an IK's, measured by
//!   its knee below instead): the inputs are the blend's (the faster
//!   cycle's own turn between the cycle times of the two frames, plus the
//!   change of weight times the angle between the cycles), the style
//!   layer's own turn, and what the speed's change of stride scale turns
//!   (this frame at the last frame's scale against it); a composition turns
//!   at most by the sum of its parts' turns, so a bone past it jumps;
//! - non-unit or non-finite rotations, and a phase that does not move on
//!   by the frame's time over the blend's cycle;
//! - with the feet (the same frame with the feet pass, its locks carried on):
//!   planted skate (a foot the blend's contact holds at full weight moving
//!   in the world, where the ground moves at the speed), any ankle below the
//!   cycles' lowest, and the knee's bend and sideways step a 60th of a
//!   second beyond the frame's without the pass (issue #25's knee bounds);
//! - the stride warp's knees: bend and sideways step a 60th of a second
//!   beyond the blend's own (the same bounds).
//!
//! The styles are the built-in poses, turned as the variant turned its
//! clips (a style of another heading turns the body off the direction of
//! travel: the feet then step across it, and cannot stay planted).

use glam::{Quat, Vec3};
use posewarp::gait::{GaitFrame, GaitLocks, GaitSet};
use posewarp::skeleton::ModelTransform;
use posewarp::{Layer, LayerConfig, LiveWalk, builtin};

use super::{Entry, Rng, lib};
use crate::CliError;

/// The speed schedules, by case.
pub const SCHEDULES: [&str; 5] = ["held", "linear ramp up", "smooth ramp down", "jittered 5 % a frame", "steps"];

/// What the gait cases of one variant measured.
#[derive(Default, Clone)]
pub struct GaitFigures {
    /// Cases run.
    pub cases: usize,
    /// Bone-frames measured.
    pub bone_frames: usize,
    /// Bones past their bound in a frame.
    pub spikes: usize,
    /// The largest turn over its bound (1 at the bound).
    pub worst_ratio: f64,
    /// Non-unit or non-finite rotations, and phase steps off the frame's time.
    pub bad: usize,
    /// Planted skate with the feet pass, cm (legs taken as 85 cm).
    pub skate: f64,
    /// Any ankle below the cycles' lowest with the feet pass, cm.
    pub below: f64,
    /// The knee's bend a 60th of a second beyond the frame's without the feet pass, degrees.
    pub knee_bend: f64,
    /// The stride-warped knee's bend a 60th of a second beyond the blend's, degrees.
    pub stride_knee_bend: f64,
    /// The stride-warped knee's sideways step a 60th of a second beyond the blend's, cm.
    pub stride_knee_side: f64,
    /// Knee-frames past either knee bound under the stride warp alone.
    pub stride_over: usize,
    /// Knee-frames past either knee bound with the feet pass (beyond the frame's without it).
    pub feet_over: usize,
    /// Knee-frames measured (each leg, each frame).
    pub knee_frames: usize,
    /// The knee's sideways step a 60th of a second beyond the frame's without the feet pass, cm.
    pub knee_side: f64,
    /// Where the worst ratio was.
    pub worst: String,
}

impl GaitFigures {
    /// Adds `o`'s cases to these.
    pub fn add(&mut self, o: &GaitFigures) {
        self.cases += o.cases;
        self.bone_frames += o.bone_frames;
        self.spikes += o.spikes;
        self.bad += o.bad;
        self.skate = self.skate.max(o.skate);
        self.below = self.below.max(o.below);
        self.knee_bend = self.knee_bend.max(o.knee_bend);
        self.stride_knee_bend = self.stride_knee_bend.max(o.stride_knee_bend);
        self.stride_knee_side = self.stride_knee_side.max(o.stride_knee_side);
        self.stride_over += o.stride_over;
        self.feet_over += o.feet_over;
        self.knee_frames += o.knee_frames;
        self.knee_side = self.knee_side.max(o.knee_side);
        if o.worst_ratio > self.worst_ratio {
            self.worst_ratio = o.worst_ratio;
            self.worst = o.worst.clone();
        }
    }
}

fn turn(a: Quat, b: Quat) -> f64 {
    let d = |q: Quat| glam::DQuat::from_xyzw(f64::from(q.x), f64::from(q.y), f64::from(q.z), f64::from(q.w));
    let (a, b) = (d(a), d(b));
    let b = if a.dot(b) < 0.0 { -b } else { b };
    2.0 * (a - b).length().atan2((a + b).length())
}

/// Leg `leg`'s knee in joints `j`: its bend (radians between thigh and
/// calf) and its offset from the hip-ankle line along the hip-to-hip axis
/// (a knee plane that flips, not a knee coming forward as the leg folds).
fn knee(j: &[Vec3], leg: &posewarp::feet::Leg, legs: &[posewarp::feet::Leg]) -> (f64, Vec3) {
    let (h, k, a) = (j[leg.hip], j[leg.knee], j[leg.ankle]);
    let line = (a - h).normalize_or_zero();
    let off = (k - h) - line * (k - h).dot(line);
    let across = (j[legs[1 % legs.len()].hip] - j[legs[0].hip]).normalize_or_zero();
    let side = if across == Vec3::ZERO { off } else { across * off.dot(across) };
    (f64::from((k - h).angle_between(a - k)), side)
}

/// `cases` gait cases of `walk` and `run` (entries of one variant).
pub fn run(walk: &Entry, run: &Entry, rng: &mut Rng, cases: usize) -> Result<GaitFigures, CliError> {
    let skel = &walk.skeleton;
    let gait = GaitSet::new(skel, &[&walk.clip, &run.clip]).map_err(lib)?;
    let speeds: Vec<f32> = gait.speeds().collect();
    let (slow, fast) = (0.5 * speeds[0], 2.0 * speeds[speeds.len() - 1]);
    let n = skel.bone_count();
    let legs = posewarp::feet::Leg::find(skel);
    let leg_length =
        legs.iter().map(|l| skel.offsets()[l.knee].length() + skel.offsets()[l.ankle].length()).sum::<f32>()
            / legs.len().max(1) as f32;
    let cm = f64::from(85.0 / leg_length);
    let cycles = [&walk.clip, &run.clip];
    // the ground: the cycles' lowest ankle
    let mut floor = f32::INFINITY;
    {
        let (mut rot, mut m, mut j) = (
            vec![Quat::IDENTITY; n],
            vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n],
            vec![Vec3::ZERO; n],
        );
        for c in cycles {
            for k in 0..=(c.duration() * 120.0) as usize {
                let t = k as f32 / 120.0;
                c.rotations(t, &mut rot).map_err(lib)?;
                skel.joint_positions_from(&rot, c.position(0, t).map_err(lib)?, &mut m, &mut j).map_err(lib)?;
                for leg in &legs {
                    floor = floor.min(j[leg.ankle].y);
                }
            }
        }
    }
    let styles = ["stoop", "crouch", "sad", "enthusiastic", "arms_raised"];
    // the legs' bones: where the stride is warped, an IK's (its knee measured as a joint below)
    let mut in_leg = vec![false; n];
    for leg in &legs {
        for b in [Some(leg.hip), Some(leg.knee), Some(leg.ankle), leg.toe].into_iter().flatten() {
            in_leg[b] = true;
        }
    }
    let mut f = GaitFigures::default();
    for case in 0..cases {
        let schedule = case % SCHEDULES.len();
        let with_style = case % 3 != 0;
        let with_feet = case % 2 == 0;
        // (a built-in style turned as the variant turned its clips: a style
        // of another heading would turn the body off the direction of travel)
        let style_pose = builtin::clip(styles[(rng.next() % styles.len() as u64) as usize]).map_err(lib)?;
        let style_pose =
            walk.turn.map_or(style_pose.clone(), |(q, root_only)| super::turned(&style_pose, q, root_only));
        let style_weight = if rng.unit() < 0.5 { 0.5f32 } else { 1.0 };
        let style = if with_style {
            Some(
                Layer::new(LiveWalk::new(&walk.clip).map_err(lib)?, &[&style_pose], LayerConfig::default())
                    .map_err(lib)?,
            )
        } else {
            None
        };
        let held = slow + (fast - slow) * rng.unit();
        let steps: Vec<f32> = (0..16).map(|_| slow + (fast - slow) * rng.unit()).collect();
        let seed = rng.next();
        f.cases += 1;
        let before = (f.spikes, f.skate, f.stride_knee_bend, f.stride_over, f.feet_over);
        f.stride_knee_bend = 0.0;
        for rate in [60.0f32, 240.0] {
            let dt = 1.0 / rate;
            let span = 4.0;
            let mut jitter = Rng(seed);
            let speed_at = |k: usize, jitter: &mut Rng| -> f32 {
                let t = k as f32 * dt;
                let u = t / span;
                match schedule {
                    0 => held,
                    1 => slow + (fast - slow) * u,
                    2 => fast + (slow - fast) * (u * u * (3.0 - 2.0 * u)),
                    3 => {
                        let base = slow + (fast - slow) * (0.5 + 0.5 * (t * 0.7).sin());
                        base * (0.95 + 0.1 * jitter.unit())
                    }
                    _ => steps[((t / 0.5) as usize).min(steps.len() - 1)],
                }
            };
            let mut ctx = gait.context();
            let mut locks = GaitLocks::default();
            // the frame without the feet pass (blend, style, stride), with
            // it, the blend with the style alone, the style's additive, the
            // frame at the last frame's stride scale, each cycle
            let (mut out, mut planted_out, mut bare) =
                (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
            let (mut add, mut kept) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
            let mut cyc = [vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]];
            // last frame: output, the style's additive, each cycle, weights, stride scale
            type Last = (Vec<Quat>, Vec<Quat>, [Vec<Quat>; 2], [f32; 2], f32);
            let mut last: Option<Last> = None;
            let (mut phase, mut travelled) = (0.0f32, 0.0f32);
            let zero = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
            let (mut m, mut j, mut jn, mut jb) =
                (vec![zero; n], vec![Vec3::ZERO; n], vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
            let mut stride_knees: Option<Vec<[(f64, Vec3); 2]>> = None;
            // the knees a frame ago, with the feet pass and without: (bend, sideways) per leg
            let mut knees: Option<Vec<[(f64, Vec3); 2]>> = None;
            let mut planted: Vec<Option<Vec3>> = vec![None; legs.len()];
            let frames = (span * rate) as usize;
            for k in 0..frames {
                let speed = speed_at(k, &mut jitter);
                let style_weights = [style_weight];
                let frame = GaitFrame {
                    phase,
                    dt,
                    speed,
                    ahead: gait.direction(),
                    style: style.as_ref().map(|l| (l, &style_weights[..])),
                };
                let done = gait.frame_in(&frame, &mut ctx, None, &mut out).map_err(lib)?;
                let w = [done.weights[0], done.weights[1]];
                // the blend with the style (no stride warp), and each part
                gait.evaluate_in(phase, &w, &mut ctx, &mut bare).map_err(lib)?;
                if let Some(l) = &style {
                    l.evaluate_additive(gait.cycle_time(0, phase).map_err(lib)?, &style_weights, None, &mut add)
                        .map_err(lib)?;
                    posewarp::layer::apply_additive(&mut bare, &add).map_err(lib)?;
                }
                for (c, clip) in cycles.iter().enumerate() {
                    clip.rotations(gait.cycle_time(c, phase).map_err(lib)?, &mut cyc[c]).map_err(lib)?;
                }
                let bad = |q: &[Quat]| q.iter().any(|q| !q.is_finite() || (q.length() - 1.0).abs() > 1e-5);
                if bad(&out) {
                    f.bad += 1;
                }
                // (at the frame's cadence: the blend's own outside its speeds, quickened or slowed)
                let (play, _) = posewarp::gait::cadence_and_stride(speed / gait.speed(&w).map_err(lib)?);
                let expected = (phase + play * dt / gait.duration(&w).map_err(lib)?).rem_euclid(1.0);
                let off = (done.next_phase - expected).abs();
                if off.min(1.0 - off) > 1e-5 {
                    f.bad += 1;
                }
                // this frame at the last frame's stride scale: what the change of scale turns
                if let Some(&(.., scale)) = last.as_ref() {
                    kept.copy_from_slice(&bare);
                    if scale != 1.0 {
                        gait.stride_warp_in(gait.direction(), scale, &mut ctx, &mut kept, done.root).map_err(lib)?;
                    }
                }
                if let Some((po, pa, pc, pw, last_scale)) = &last {
                    let warped = done.scale != 1.0 || *last_scale != 1.0;
                    for b in 0..n {
                        if warped && in_leg[b] {
                            continue;
                        }
                        f.bone_frames += 1;
                        // (the cycles move and the weights change at once: the two add)
                        let blend = turn(pc[0][b], cyc[0][b]).max(turn(pc[1][b], cyc[1][b]))
                            + f64::from((w[1] - pw[1]).abs()) * turn(cyc[0][b], cyc[1][b]);
                        let styled = if style.is_some() { turn(pa[b], add[b]) } else { 0.0 };
                        // the speed's change of stride scale (an input, as the weights' change is)
                        let rescaled = turn(kept[b], out[b]);
                        let bound = 1.25 * (blend + styled + rescaled) + 2e-3 * 60.0 / f64::from(rate);
                        let got = turn(po[b], out[b]);
                        let ratio = got / bound;
                        if got > bound {
                            f.spikes += 1;
                        }
                        if ratio > f.worst_ratio {
                            f.worst_ratio = ratio;
                            f.worst = format!(
                                "{} ({}), {} at {speed:.2} units/s, style {}, feet {with_feet}, bone {b} ({}) at t = {:.4} ({rate} Hz)",
                                walk.base,
                                walk.variant,
                                SCHEDULES[schedule],
                                if with_style { format!("{style_weight}") } else { "none".into() },
                                skel.names()[b],
                                k as f32 * dt
                            );
                        }
                    }
                }
                // the stride warp's knees against the blend's (every frame: 0 where it does not warp)
                skel.joint_positions_from(&bare, done.root, &mut m, &mut jb).map_err(lib)?;
                skel.joint_positions_from(&out, done.root, &mut m, &mut jn).map_err(lib)?;
                let strided: Vec<[(f64, Vec3); 2]> =
                    legs.iter().map(|leg| [knee(&jn, leg, &legs), knee(&jb, leg, &legs)]).collect();
                if let Some(before) = &stride_knees {
                    f.knee_frames += legs.len();
                    let per = f64::from(rate) / 60.0;
                    for (was, is) in before.iter().zip(&strided) {
                        let bend = ((is[0].0 - was[0].0).abs() - (is[1].0 - was[1].0).abs()).to_degrees();
                        let side = f64::from((is[0].1 - was[0].1).length() - (is[1].1 - was[1].1).length()) * cm;
                        f.stride_knee_bend = f.stride_knee_bend.max(bend * per);
                        f.stride_knee_side = f.stride_knee_side.max(side * per);
                        f.stride_over +=
                            usize::from(bend * per > super::feet::KNEE_BEND || side * per > super::feet::KNEE_SIDE);
                    }
                }
                stride_knees = Some(strided);
                if with_feet {
                    // the same frame with the feet pass (the locks carried on)
                    let planted_done =
                        gait.frame_in(&frame, &mut ctx, Some(&mut locks), &mut planted_out).map_err(lib)?;
                    if bad(&planted_out) {
                        f.bad += 1;
                    }
                    skel.joint_positions_from(&planted_out, planted_done.root, &mut m, &mut j).map_err(lib)?;
                    let now: Vec<[(f64, Vec3); 2]> =
                        legs.iter().map(|leg| [knee(&j, leg, &legs), knee(&jn, leg, &legs)]).collect();
                    if let Some(before) = &knees {
                        for (was, is) in before.iter().zip(&now) {
                            let bend = ((is[0].0 - was[0].0).abs() - (is[1].0 - was[1].0).abs()).to_degrees();
                            let side = f64::from((is[0].1 - was[0].1).length() - (is[1].1 - was[1].1).length()) * cm;
                            // (a 60th of a second's worth)
                            let per = f64::from(rate) / 60.0;
                            f.knee_bend = f.knee_bend.max(bend * per);
                            f.knee_side = f.knee_side.max(side * per);
                            f.feet_over +=
                                usize::from(bend * per > super::feet::KNEE_BEND || side * per > super::feet::KNEE_SIDE);
                        }
                    }
                    knees = Some(now);
                    for (l, leg) in legs.iter().enumerate() {
                        let a = j[leg.ankle];
                        f.below = f.below.max(f64::from(floor - a.y) * cm);
                        let world = (a + gait.direction() * travelled) * Vec3::new(1.0, 0.0, 1.0);
                        let c = gait.contact(l, phase, &w).map_err(lib)?;
                        // (from the second cycle on: the locks are set as contacts begin)
                        if c >= 0.999 && k as f32 * dt > 1.5 {
                            let first = *planted[l].get_or_insert(world);
                            f.skate = f.skate.max(f64::from((world - first).length()) * cm);
                        } else {
                            planted[l] = None;
                        }
                    }
                }
                travelled += speed * dt;
                phase = done.next_phase;
                last = Some((out.clone(), add.clone(), cyc.clone(), w, done.scale));
            }
        }
        if std::env::var_os("PW_QA_DEBUG").is_some() {
            eprintln!(
                "gait case {} ({}) {} style {with_style} feet {with_feet}: over {} {} held {held:.2} fast {fast:.2} slow {slow:.2} spikes {} skate {:.2} stride knee {:.1}; worst so far {:.2}: {}",
                walk.base,
                walk.variant,
                SCHEDULES[schedule],
                f.stride_over - before.3,
                f.feet_over - before.4,
                f.spikes - before.0,
                f.skate.max(before.1),
                f.stride_knee_bend,
                f.worst_ratio,
                f.worst
            );
        }
        f.stride_knee_bend = f.stride_knee_bend.max(before.2);
    }
    Ok(f)
}
