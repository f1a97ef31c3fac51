//! The feet pass over the corpus: what an animator sees of the feet and
//! knees, by forward kinematics of three things at every 60th of a second:
//! the walk itself, the layer's output (the pass's input) and the pass's
//! output. Contacts are the pass's own (found in the walk); everything else
//! is measured on the joints, not read from the pass.

use glam::{Quat, Vec3};
use posewarp::feet::{Feet, FeetConfig, FootLocks, Leg, LegState};
use posewarp::schedule::Ramp;
use posewarp::skeleton::ModelTransform;
use posewarp::{Clip, Form, Layer, LayerConfig, LiveWalk, Schedule};

use super::{Entry, Rng, lib, lower_body};
use crate::CliError;

/// The frame rate the feet are read at.
const RATE: f32 = 60.0;
/// The bounds of issue #25, in centimetres (legs taken as 85 cm) and degrees a frame.
pub const SKATE: f64 = 0.5;
/// Drift over a whole contact, its ramps included.
pub const DRIFT: f64 = 2.0;
/// Float and sinking of a planted foot against the walk's.
pub const FLOAT: f64 = 0.5;
/// Any foot below the ground.
pub const BELOW: f64 = 0.1;
/// The knee's sideways jump a frame beyond its input's.
pub const KNEE_SIDE: f64 = 1.0;
/// The knee's bend a frame beyond its input's.
pub const KNEE_BEND: f64 = 5.0;
/// A foot's speed in the swing after lift-off against the walk's own swing speed.
pub const LIFT_OFF: f64 = 1.1;

/// The kinds of weights a feet case runs at.
pub const KINDS: [&str; 8] = [
    "weight 1",
    "weight 0.5",
    "weight 0.25",
    "smooth ramp 0-1-0",
    "two poses 0.6 + 0.4",
    "upper-body mask",
    "lower-body mask at 0.5",
    "weight 2",
];

/// What the feet cases of one corpus row measured (cm, degrees a frame, ratios).
#[derive(Default, Clone)]
pub struct FeetFigures {
    /// Cases run.
    pub cases: usize,
    /// Cases whose pass could not be built, and why (the first).
    pub not_built: usize,
    /// The first reason a pass was not built.
    pub not_built_why: String,
    /// Foot-frames measured.
    pub foot_frames: usize,
    /// Planted (contact weight 1) horizontal drift, cm.
    pub skate: f64,
    /// Drift over a whole contact, ramps included, cm.
    pub drift: f64,
    /// A planted foot above the walk's, cm.
    pub float: f64,
    /// A planted foot below the walk's, cm.
    pub sink: f64,
    /// Any foot below the ground (its lowest in the whole walk), cm.
    pub below: f64,
    /// The knee's sideways jump beyond its input's, cm a frame.
    pub knee_side: f64,
    /// The knee's bend beyond its input's, degrees a frame.
    pub knee_bend: f64,
    /// A swinging foot's fastest against the walk's fastest in that swing.
    pub lift_off: f64,
    /// The same against the pass's input's (the layer output's) fastest in
    /// that swing: what the pass itself adds.
    pub lift_off_input: f64,
    /// The pelvis lowered below the walk's, cm (reported: no bound yet).
    pub pelvis_drop: f64,
    /// Non-finite or non-unit outputs.
    pub bad: usize,
    /// Where each figure was worst.
    pub worst: Vec<(&'static str, f64, String)>,
}

impl FeetFigures {
    fn keep(&mut self, what: &'static str, value: f64, describe: &dyn Fn() -> String) {
        let slot = match what {
            "skate" => &mut self.skate,
            "drift" => &mut self.drift,
            "float" => &mut self.float,
            "sink" => &mut self.sink,
            "below" => &mut self.below,
            "knee side" => &mut self.knee_side,
            "knee bend" => &mut self.knee_bend,
            "pelvis drop" => &mut self.pelvis_drop,
            "lift-off input" => &mut self.lift_off_input,
            _ => &mut self.lift_off,
        };
        if value > *slot {
            *slot = value;
            self.worst.retain(|w| w.0 != what);
            self.worst.push((what, value, describe()));
        }
    }

    /// Adds another row's figures.
    pub fn add(&mut self, o: &FeetFigures) {
        self.cases += o.cases;
        self.foot_frames += o.foot_frames;
        self.bad += o.bad;
        if self.not_built == 0 && o.not_built > 0 {
            self.not_built_why = o.not_built_why.clone();
        }
        self.not_built += o.not_built;
        for (what, value, why) in &o.worst {
            self.keep(what, *value, &|| why.clone());
        }
    }

    /// Every bound of issue #25 this row exceeds (reported, not all gated).
    pub fn exceeded(&self) -> Vec<String> {
        let checks = [
            ("skate (cm)", self.skate, SKATE),
            ("drift over a contact (cm)", self.drift, DRIFT),
            ("float (cm)", self.float, FLOAT),
            ("sinking planted (cm)", self.sink, FLOAT),
            ("below the ground (cm)", self.below, BELOW),
            ("knee sideways jump (cm a frame)", self.knee_side, KNEE_SIDE),
            ("knee bend added (deg a frame)", self.knee_bend, KNEE_BEND),
            ("lift-off speed / walk's swing", self.lift_off, LIFT_OFF),
            ("lift-off speed / the input's swing", self.lift_off_input, LIFT_OFF),
        ];
        checks.iter().filter(|c| c.1 > c.2).map(|(what, v, bound)| format!("{what} {v:.2} > {bound}")).collect()
    }

    /// What CI gates of this kind of weights (`kind`, an index of [`KINDS`]):
    /// the bounds the pass meets over the whole corpus today (float,
    /// sinking, below the ground), so they cannot regress; the others are reported
    /// (docs/QUALITY.md) and not met. Skate is not gated: it holds at
    /// constant weights except on one contact of 01_03 (leg 1 about 2.1 s,
    /// out of reach), and not under ramps (the locks move with the weight).
    pub fn gate(&self, kind: usize) -> Vec<String> {
        let mut out = Vec::new();
        let mut check = |what: &str, v: f64, bound: f64| {
            if v > bound {
                out.push(format!("{}: {what} {v:.2} > {bound}", KINDS[kind]));
            }
        };
        check("float (cm)", self.float, FLOAT);
        check("sinking planted (cm)", self.sink, FLOAT);
        check("below the ground (cm)", self.below, BELOW);
        if self.bad > 0 {
            out.push(format!("{}: {} non-unit outputs", KINDS[kind], self.bad));
        }
        if self.not_built > 0 {
            out.push(format!("{}: {} passes not built ({})", KINDS[kind], self.not_built, self.not_built_why));
        }
        out
    }
}

/// One contact or swing being followed.
#[derive(Clone, Copy, Default)]
struct Follow {
    /// In a contact (weight above 0) at the last frame.
    on: bool,
    /// The ankle's offset from the walk's (in the world: the walk's planted
    /// foot rolls, its ankle moving with the heel) where the contact's
    /// weight first reached 1, and where the contact began.
    locked: Option<Vec3>,
    began: Vec3,
    /// A swing after a contact began in the frames (so its lift-off is seen).
    swing: bool,
    out_fastest: f64,
    walk_fastest: f64,
    /// The pass's input's (the layer output's) fastest in the swing.
    in_fastest: f64,
}

/// Feet cases over one corpus clip: `cases` of them, poses drawn from `poses`.
pub fn run(
    e: &Entry,
    rng: &mut Rng,
    poses: &[Clip],
    labels: &[String],
    cases: usize,
) -> Result<Vec<FeetFigures>, CliError> {
    let mut by_kind = vec![FeetFigures::default(); KINDS.len()];
    let legs = Leg::find(&e.skeleton);
    if legs.is_empty() {
        return Ok(by_kind);
    }
    let clip = &e.clip;
    let bones = clip.bone_count();
    let off = e.skeleton.offsets();
    let leg_length = legs.iter().map(|l| off[l.knee].length() + off[l.ankle].length()).sum::<f32>() / legs.len() as f32;
    let cm = f64::from(85.0 / leg_length);
    let live = LiveWalk::new(clip).map_err(lib)?;
    let lower = lower_body(&e.skeleton);
    // the ground: each foot's (ankle's and toe's) lowest in the whole walk, at 120 Hz
    let mut ground = vec![[f32::INFINITY; 2]; legs.len()];
    {
        let mut rot = vec![Quat::IDENTITY; bones];
        let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; bones];
        let mut j = vec![Vec3::ZERO; bones];
        for k in 0..=(clip.duration() * 120.0) as usize {
            let t = k as f32 / 120.0;
            clip.rotations(t, &mut rot).map_err(lib)?;
            let root = clip.position(0, t).map_err(lib)?;
            e.skeleton.joint_positions_from(&rot, root, &mut scratch, &mut j).map_err(lib)?;
            for (g, leg) in ground.iter_mut().zip(&legs) {
                g[0] = g[0].min(j[leg.ankle].y);
                g[1] = leg.toe.map_or(f32::INFINITY, |toe| g[1].min(j[toe].y));
            }
        }
    }
    for case in 0..cases {
        let kind = case % KINDS.len();
        let mut one = FeetFigures::default();
        let f = &mut one;
        let form = if (case / KINDS.len()).is_multiple_of(2) == case.is_multiple_of(2) {
            Form::Euler
        } else {
            Form::Quaternion
        };
        let count = if kind == 4 { 2 } else { 1 };
        let picked_at: Vec<usize> = (0..count).map(|_| (rng.next() % poses.len() as u64) as usize).collect();
        let picked: Vec<Clip> = picked_at.iter().map(|&k| poses[k].clone()).collect();
        let names: Vec<&str> = picked_at.iter().map(|&k| labels[k].as_str()).collect();
        let refs: Vec<&Clip> = picked.iter().collect();
        let layer = Layer::new(live.clone(), &refs, LayerConfig { window: None, form }).map_err(lib)?;
        let mask: Option<Vec<f32>> = match kind {
            5 => Some(lower.iter().map(|&l| if l { 0.0 } else { 1.0 }).collect()),
            6 => Some(lower.iter().map(|&l| if l { 1.0 } else { 0.0 }).collect()),
            _ => None,
        };
        let span = clip.duration().clamp(2.0, 8.0);
        let schedule = Schedule { walk1: 0.1 * span, blend1: 0.35 * span, warp: 0.55 * span, blend2: 0.8 * span };
        let weights_at = |t: f32| -> Vec<f32> {
            match kind {
                0 => vec![1.0],
                1 | 6 => vec![0.5],
                2 => vec![0.25],
                3 => vec![schedule.weight_by(Ramp::Smooth, t)],
                4 => vec![0.6, 0.4],
                5 => vec![1.0],
                _ => vec![2.0],
            }
        };
        let describe_case = || {
            format!(
                "{} ({}), pose {names:?}, {}, {:?}, leg length {leg_length:.2}",
                e.base, e.variant, KINDS[kind], form
            )
        };
        let feet = Feet::new(&e.skeleton, clip, &legs, FeetConfig::for_leg_length(leg_length))
            .and_then(|feet| feet.with_footing_masked(&layer, mask.as_deref()));
        let feet = match feet {
            Ok(feet) => feet,
            Err(err) => {
                if f.not_built == 0 {
                    f.not_built_why = format!("{}: {err}", describe_case());
                }
                f.not_built += 1;
                by_kind[kind].add(&one);
                continue;
            }
        };
        f.cases += 1;
        let velocity = feet.root_velocity();
        let frames = (span * RATE) as usize;
        let mut walk_rot = vec![Quat::IDENTITY; bones];
        let (mut before, mut after) = (vec![Quat::IDENTITY; bones], vec![Quat::IDENTITY; bones]);
        let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; bones];
        let mut states = vec![LegState::default(); legs.len()];
        let mut joints = [vec![Vec3::ZERO; bones], vec![Vec3::ZERO; bones], vec![Vec3::ZERO; bones]];
        let mut last: Option<[Vec<Vec3>; 3]> = None;
        let mut walk_joints = Vec::with_capacity(frames + 1);
        for k in 0..=frames {
            let t = k as f32 / RATE;
            clip.rotations(t, &mut walk_rot).map_err(lib)?;
            let root = clip.position(0, t).map_err(lib)?;
            let mut j = vec![Vec3::ZERO; bones];
            e.skeleton.joint_positions_from(&walk_rot, root, &mut scratch, &mut j).map_err(lib)?;
            walk_joints.push(j);
        }
        let mut follow = vec![Follow::default(); legs.len()];
        let mut locks = FootLocks::default();
        for (k, walk_now) in walk_joints.iter().enumerate() {
            let t = k as f32 / RATE;
            let ws = weights_at(t);
            let active = ws.iter().any(|&w| w > 0.0);
            layer.evaluate(t, &ws, mask.as_deref(), &mut before).map_err(lib)?;
            after.copy_from_slice(&before);
            let root0 = clip.position(0, t).map_err(lib)?;
            let mut root = root0.unwrap_or(off[0]);
            // (the held pass, as an engine runs one character frame after
            // frame: at weights that do not change the stateless one exactly)
            feet.apply_held(t, &ws, &mut locks, &mut after, &mut root, &mut scratch, &mut states).map_err(lib)?;
            if after.iter().any(|q| !q.is_finite() || (q.length() - 1.0).abs() > 1e-5) || !root.is_finite() {
                f.bad += 1;
                continue;
            }
            joints[0].copy_from_slice(walk_now);
            e.skeleton.joint_positions_from(&before, root0, &mut scratch, &mut joints[1]).map_err(lib)?;
            e.skeleton.joint_positions_from(&after, Some(root), &mut scratch, &mut joints[2]).map_err(lib)?;
            let dropped = f64::from(root0.unwrap_or(off[0]).y - root.y) * cm;
            f.keep("pelvis drop", dropped, &|| format!("pelvis at t = {t:.3}: {}", describe_case()));
            let flat = |v: Vec3| f64::from((v * Vec3::new(1.0, 0.0, 1.0)).length());
            for (l, leg) in legs.iter().enumerate() {
                f.foot_frames += 1;
                // in the walk's contact (the pass's ramps may lie inside it or beside it)
                let phase = t.rem_euclid(feet.cycle());
                let wrap = |x: f32| x.rem_euclid(feet.cycle());
                let c = feet.contacts(l).iter().any(|k| wrap(phase - k.start) <= wrap(k.end - k.start));
                let debug = std::env::var_os("PW_QA_DEBUG").is_some();
                let at = |what: &str| {
                    // (with PW_QA_DEBUG: where in its step the foot is)
                    let step = if debug {
                        let since =
                            feet.contacts(l).iter().map(|k| wrap(phase - k.start)).fold(f32::INFINITY, f32::min);
                        let ended = feet.contacts(l).iter().map(|k| wrap(phase - k.end)).fold(f32::INFINITY, f32::min);
                        format!(
                            " [{} landed {since:.3} s ago, lifted {ended:.3} s ago]",
                            if c { "planted" } else { "swinging" }
                        )
                    } else {
                        String::new()
                    };
                    format!("{what} of leg {l} at t = {t:.3}{step}: {}", describe_case())
                };
                let c = if c { feet.target(l, t).0.max(f32::MIN_POSITIVE) } else { 0.0 };
                let (walk_ankle, out_ankle) = (joints[0][leg.ankle], joints[2][leg.ankle]);
                // every foot above the ground
                let mut below = f64::from(ground[l][0] - out_ankle.y);
                if let Some(toe) = leg.toe {
                    below = below.max(f64::from(ground[l][1] - joints[2][toe].y));
                }
                f.keep("below", below * cm, &|| at("below the ground"));
                let fl = &mut follow[l];
                if c > 0.0 {
                    if !fl.on {
                        // a contact begins: the swing before it (if seen from its lift-off) ends
                        if fl.swing && fl.walk_fastest > 0.0 {
                            let r = fl.out_fastest / fl.walk_fastest;
                            if fl.in_fastest > 0.0 {
                                let by_pass = fl.out_fastest / fl.in_fastest;
                                f.keep("lift-off input", by_pass, &|| {
                                    at("a swing's fastest foot against the pass's input's")
                                });
                            }
                            f.keep("lift-off", r, &|| at("a swing's fastest foot against the walk's"));
                        }
                        *fl = Follow { on: true, began: out_ankle - walk_ankle, ..Follow::default() };
                    }
                    let fl = &mut follow[l];
                    if !active {
                        // at layer weight 0 the pass is off and the foot is the
                        // walk's own (#25 bounds skate at every weight above 0):
                        // measured again from the last frame before the weight returns
                        (fl.began, fl.locked) = (out_ankle - walk_ankle, None);
                    } else {
                        f.keep("drift", flat(out_ankle - walk_ankle - fl.began) * cm, &|| at("drift over a contact"));
                        if c >= 1.0 {
                            let locked = *fl.locked.get_or_insert(out_ankle - walk_ankle);
                            f.keep("skate", flat(out_ankle - walk_ankle - locked) * cm, &|| at("skate"));
                            let dy = f64::from(out_ankle.y - walk_ankle.y) * cm;
                            f.keep("float", dy, &|| at("float"));
                            f.keep("sink", -dy, &|| at("sinking"));
                        }
                    }
                } else {
                    if fl.on {
                        *fl = Follow { swing: true, ..Follow::default() };
                    }
                    if let (true, Some(prev)) = (fl.swing, &last) {
                        let dt = 1.0 / RATE;
                        let speed = |now: Vec3, was: Vec3| flat(now - was + velocity * dt) * f64::from(RATE);
                        fl.out_fastest = fl.out_fastest.max(speed(out_ankle, prev[2][leg.ankle]));
                        fl.walk_fastest = fl.walk_fastest.max(speed(walk_ankle, prev[0][leg.ankle]));
                        fl.in_fastest = fl.in_fastest.max(speed(joints[1][leg.ankle], prev[1][leg.ankle]));
                    }
                }
                // the knee: its sideways step off the hip-ankle line, and its bend, against the input's
                if let Some(prev) = &last {
                    // sideways: along the pelvis' left-right axis (hip to
                    // hip), so a knee that bends forward as a leg folds is
                    // not a sideways step and a knee plane that flips is
                    let side = |j: &[Vec3]| {
                        let (h, k, a) = (j[leg.hip], j[leg.knee], j[leg.ankle]);
                        let line = (a - h).normalize_or_zero();
                        let off = (k - h) - line * (k - h).dot(line);
                        let across = (j[legs[1 % legs.len()].hip] - j[legs[0].hip]).normalize_or_zero();
                        if across == Vec3::ZERO { off } else { across * off.dot(across) }
                    };
                    let bend = |j: &[Vec3]| {
                        let (h, k, a) = (j[leg.hip], j[leg.knee], j[leg.ankle]);
                        f64::from((k - h).angle_between(a - k))
                    };
                    let step_in = f64::from((side(&joints[1]) - side(&prev[1])).length());
                    let step_out = f64::from((side(&joints[2]) - side(&prev[2])).length());
                    f.keep("knee side", (step_out - step_in) * cm, &|| at("knee sideways"));
                    let bend_in = (bend(&joints[1]) - bend(&prev[1])).abs();
                    let bend_out = (bend(&joints[2]) - bend(&prev[2])).abs();
                    f.keep("knee bend", (bend_out - bend_in).to_degrees(), &|| at("knee bend"));
                }
            }
            last = Some(joints.clone());
        }
        // (what each case measured, for finding the worst ones)
        if std::env::var_os("PW_QA_DEBUG").is_some() {
            eprintln!("feet case {} ({}) {} {form:?} {names:?}: {:?}", e.base, e.variant, KINDS[kind], one.exceeded());
            for w in &one.worst {
                eprintln!("    worst {} {:.2}: {}", w.0, w.1, w.2);
            }
        }
        by_kind[kind].add(&one);
    }
    Ok(by_kind)
}
