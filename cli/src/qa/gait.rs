//! The live gait blend over the corpus (#28 in the quality corpus): the
//! built-in walk and run of each variant as a gait set, driven by seeded
//! speed schedules at 60 and 240 Hz through the one-call frame
//! (`GaitSet::frame_in`), with a style layer on top in some cases and the
//! feet pass after in others. Measured on the frame's output:
//!
//! - a **spike**: a bone turning in one frame more than 1.25 x what its
//!   inputs turn it plus 2e-3 rad (a 60th of a second; scaled with the
//!   frame): the inputs are the blend's (the faster cycle's own turn between
//!   the cycle times of the two frames, plus the change of weight times the
//!   angle between the cycles), plus the style layer's own turn, plus the
//!   turn of what stride warping and the feet pass change (the output
//!   against the blend with the style, frame to frame); a composition turns
//!   at most by the sum of its parts' turns, so a bone past it jumps;
//! - non-unit or non-finite rotations, and a phase that does not move on
//!   by the frame's time over the blend's cycle;
//! - with the feet: planted skate (a foot the blend's contact holds at full
//!   weight moving in the world, where the ground moves at the speed) and any
//!   ankle below the cycles' lowest.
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
        let before = (f.spikes, f.skate);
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
            let (mut out, mut bare) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
            let mut add = vec![Quat::IDENTITY; n];
            let mut cyc = [vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]];
            // last frame: output, the blend with the style, the style's additive, each cycle, weights
            type Last = (Vec<Quat>, Vec<Quat>, Vec<Quat>, [Vec<Quat>; 2], [f32; 2]);
            let mut last: Option<Last> = None;
            let (mut phase, mut travelled) = (0.0f32, 0.0f32);
            let (mut m, mut j) =
                (vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n], vec![Vec3::ZERO; n]);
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
                let done = gait.frame_in(&frame, &mut ctx, with_feet.then_some(&mut locks), &mut out).map_err(lib)?;
                let w = [done.weights[0], done.weights[1]];
                // the blend with the style and no stride warp or feet, and each part
                gait.evaluate_in(phase, &w, &mut ctx, &mut bare).map_err(lib)?;
                if let Some(l) = &style {
                    l.evaluate_additive(gait.cycle_time(0, phase).map_err(lib)?, &style_weights, None, &mut add)
                        .map_err(lib)?;
                    posewarp::layer::apply_additive(&mut bare, &add).map_err(lib)?;
                }
                for (c, clip) in cycles.iter().enumerate() {
                    clip.rotations(gait.cycle_time(c, phase).map_err(lib)?, &mut cyc[c]).map_err(lib)?;
                }
                if out.iter().any(|q| !q.is_finite() || (q.length() - 1.0).abs() > 1e-5) {
                    f.bad += 1;
                }
                let expected = (phase + dt / gait.duration(&w).map_err(lib)?).rem_euclid(1.0);
                let off = (done.next_phase - expected).abs();
                if off.min(1.0 - off) > 1e-5 {
                    f.bad += 1;
                }
                if let Some((po, pb, pa, pc, pw)) = &last {
                    for b in 0..n {
                        f.bone_frames += 1;
                        // (the cycles move and the weights change at once: the two add)
                        let blend = turn(pc[0][b], cyc[0][b]).max(turn(pc[1][b], cyc[1][b]))
                            + f64::from((w[1] - pw[1]).abs()) * turn(cyc[0][b], cyc[1][b]);
                        let styled = if style.is_some() { turn(pa[b], add[b]) } else { 0.0 };
                        // what stride warping and the feet change, frame to frame
                        let fixed = turn(pb[b].inverse() * po[b], bare[b].inverse() * out[b]);
                        let bound = 1.25 * (blend + styled + fixed) + 2e-3 * 60.0 / f64::from(rate);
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
                if with_feet {
                    skel.joint_positions_from(&out, done.root, &mut m, &mut j).map_err(lib)?;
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
                last = Some((out.clone(), bare.clone(), add.clone(), cyc.clone(), w));
            }
        }
        if std::env::var_os("PW_QA_DEBUG").is_some() {
            eprintln!(
                "gait case {} ({}) {} style {with_style} feet {with_feet}: spikes {} skate {:.2}; worst so far {:.2}: {}",
                walk.base,
                walk.variant,
                SCHEDULES[schedule],
                f.spikes - before.0,
                f.skate.max(before.1),
                f.worst_ratio,
                f.worst
            );
        }
    }
    Ok(f)
}
