//! `posewarp qa`: the live layer measured over a corpus built from what we
//! have (built-in and CMU clips, variants made in code, seeded poses,
//! weights, ramps, masks, both forms, 1 to 16 poses), against an oracle
//! that does not read the layer: the walk's own keys and the thesis warp
//! (`Warping`, the sampled and shifted signals). docs/QUALITY.md is its
//! `--markdown` output; `--gate` fails on any spike or non-unit output.

use std::fmt::Write as _;
use std::path::Path;

use glam::{DQuat, Quat, Vec3};
use posewarp::feet::Leg;
use posewarp::schedule::Ramp;
use posewarp::skeleton::ModelTransform;
use posewarp::{
    Clip, Form, Layer, LayerConfig, LiveWalk, PositionKey, RotationKey, SampleWindow, Schedule, Skeleton, Source,
    Track, WarpConfig, Warping, builtin,
};

use crate::CliError;

mod feet;
mod gait;

/// CMU captures in Debian's assimp-testmodels.
const CMU: &str = "/usr/share/assimp/models/BVH";
/// Pose weights the corpus draws from.
const WEIGHTS: [f32; 6] = [-1.0, 0.0, 0.25, 0.5, 1.0, 2.0];
/// Pose counts the corpus cycles through.
const POSE_COUNTS: [usize; 5] = [1, 1, 2, 4, 16];
/// Frame rates the outputs are read at.
const RATES: [f32; 2] = [60.0, 240.0];
/// Rate the oracle's deltas are read at over the window (their fastest turn a step).
const ORACLE_RATE: f32 = 120.0;
/// Spike margin: a frame's turn may exceed the inputs' fastest by this factor
/// (the LERP power turns at most |w| times its delta for |w| <= 2, and the
/// layer's phase rows and the oracle's samples interpolate differently) ...
const SPIKE_FACTOR: f64 = 1.25;
/// ... plus this much per 60th of a second (f32 rounding of small turns).
const SPIKE_FLOOR: f64 = 2e-3;
/// The same floor for a joint's step, in metres per 60th of a second.
const POSITION_FLOOR: f64 = 1e-3;

/// A clip of the corpus.
struct Entry {
    base: &'static str,
    variant: String,
    skeleton: Skeleton,
    clip: Clip,
    /// How the variant turned its clip (`turned`'s turn and root-only), if it did.
    turn: Option<(Quat, bool)>,
}

/// Seeded generator (xorshift64*), the same sequence on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn pick<T: Copy>(&mut self, from: &[T]) -> T {
        from[(self.next() % from.len() as u64) as usize]
    }
}

/// What one corpus row measured.
#[derive(Default, Clone)]
struct Figures {
    cases: usize,
    bone_frames: usize,
    spikes: usize,
    worst_ratio: f64,
    worst: String,
    non_unit: usize,
    zero_weight_ulps: u32,
    full_weight_error: f64,
    forms_apart: f64,
    /// The layer as an additive pose on the clip sampled by the engine, against the layer (rad).
    additive_error: f64,
    /// The layer by phase (the engine's clock) against the layer by time (rad).
    phase_error: f64,
    position_spikes: usize,
    worst_position_ratio: f64,
    fastest_joint: f64,
    bad_positions: usize,
}

impl Figures {
    fn add(&mut self, o: &Figures) {
        self.cases += o.cases;
        self.bone_frames += o.bone_frames;
        self.spikes += o.spikes;
        self.non_unit += o.non_unit;
        self.zero_weight_ulps = self.zero_weight_ulps.max(o.zero_weight_ulps);
        self.full_weight_error = self.full_weight_error.max(o.full_weight_error);
        self.forms_apart = self.forms_apart.max(o.forms_apart);
        self.additive_error = self.additive_error.max(o.additive_error);
        self.phase_error = self.phase_error.max(o.phase_error);
        self.position_spikes += o.position_spikes;
        self.worst_position_ratio = self.worst_position_ratio.max(o.worst_position_ratio);
        self.fastest_joint = self.fastest_joint.max(o.fastest_joint);
        self.bad_positions += o.bad_positions;
        if o.worst_ratio > self.worst_ratio {
            self.worst_ratio = o.worst_ratio;
            self.worst = o.worst.clone();
        }
    }
}

/// Angle between two rotations, in f64 (atan2: exact near zero, where acos is not).
fn angle(a: Quat, b: Quat) -> f64 {
    let d = DQuat::from_xyzw(a.x as f64, a.y as f64, a.z as f64, a.w as f64).conjugate()
        * DQuat::from_xyzw(b.x as f64, b.y as f64, b.z as f64, b.w as f64);
    2.0 * (d.xyz().length()).atan2(d.w.abs())
}

fn ulps(a: f32, b: f32) -> u32 {
    if a == b {
        return 0;
    }
    let (x, y) = (a.to_bits() as i32, b.to_bits() as i32);
    if (x < 0) != (y < 0) {
        return u32::MAX;
    }
    x.abs_diff(y)
}

/// The clip read at `rate` Hz over its length: keys at k / rate, and one at
/// its end (a cycle stays a cycle: with the count rounded down, a 1.1 s walk
/// at 23 Hz ended at 1.087 s, and its loop jumped by 13 ms of motion).
fn resampled(clip: &Clip, rate: f32) -> Clip {
    let d = clip.duration();
    let n = ((d * rate).ceil() as usize).max(1);
    let times: Vec<f32> = (0..=n).map(|k| (k as f32 / rate).min(d)).collect();
    let tracks = (0..clip.bone_count())
        .map(|b| Track {
            rotations: dedup(&times).map(|t| RotationKey { time: t, rotation: clip.rotation(b, t).unwrap() }).collect(),
            positions: if clip.has_positions(b) {
                dedup(&times)
                    .map(|t| PositionKey { time: t, position: clip.position(b, t).unwrap().unwrap_or(Vec3::ZERO) })
                    .collect()
            } else {
                Vec::new()
            },
        })
        .collect();
    Clip::new(tracks).unwrap()
}

fn dedup(times: &[f32]) -> impl Iterator<Item = f32> + '_ {
    times.iter().enumerate().filter(|(k, t)| *k == 0 || **t > times[k - 1]).map(|(_, t)| *t)
}

/// Each track with its rotation keys pre-multiplied by `q` (`root_only`: the root's, and its path turned).
fn turned(clip: &Clip, q: Quat, root_only: bool) -> Clip {
    let tracks = clip
        .tracks()
        .iter()
        .enumerate()
        .map(|(b, t)| {
            if root_only && b != 0 {
                return t.clone();
            }
            Track {
                rotations: t.rotations.iter().map(|k| RotationKey { time: k.time, rotation: q * k.rotation }).collect(),
                positions: t
                    .positions
                    .iter()
                    .map(|k| PositionKey { time: k.time, position: if b == 0 { q * k.position } else { k.position } })
                    .collect(),
            }
        })
        .collect();
    Clip::new(tracks).unwrap()
}

/// Bone `b` keeps every `1 + b % 3`-th key (and the last): tracks whose keys fall at different times.
fn unshared(clip: &Clip) -> Clip {
    let tracks = clip
        .tracks()
        .iter()
        .enumerate()
        .map(|(b, t)| {
            let step = 1 + b % 3;
            let n = t.rotations.len();
            Track {
                rotations: t
                    .rotations
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| k % step == 0 || *k + 1 == n)
                    .map(|(_, k)| *k)
                    .collect(),
                positions: t.positions.clone(),
            }
        })
        .collect();
    Clip::new(tracks).unwrap()
}

fn corpus() -> Result<Vec<Entry>, CliError> {
    let mut bases: Vec<(&'static str, Skeleton, Clip)> =
        vec![("walk", builtin::skeleton(), builtin::walk()), ("run", builtin::skeleton(), builtin::run())];
    for name in ["01_01", "01_03", "Boxing_Toes"] {
        let path = Path::new(CMU).join(format!("{name}.bvh"));
        let b = posewarp::io::bvh::load(&path).map_err(|e| {
            CliError::input(format!(
                "{e} (the corpus needs Debian's assimp-testmodels: apt-get install assimp-testmodels)"
            ))
        })?;
        // CMU's BVH conversions open with the skeleton's rest pose (the root
        // unturned, every joint at zero but the thighs' 17 degrees), a frame
        // the performer is not in: the walk an engine loops starts at the
        // motion's first frame, so the corpus does too (in the step out of
        // it every joint moves at once: 01_03's hips turn 100 degrees)
        let first = if name.starts_with("01_") { b.frame_time } else { 0.0 };
        // the first 12 s keep the corpus quick
        let short = b.clip.range(first, first + 12.0).map_err(lib)?;
        bases.push((name, b.skeleton, short));
    }
    let mut out = Vec::new();
    for (base, skeleton, clip) in bases {
        let mut add = |variant: String, clip: Clip, turn: Option<(Quat, bool)>| {
            out.push(Entry { base, variant, skeleton: skeleton.clone(), clip, turn })
        };
        add("as is".into(), clip.clone(), None);
        for (variant, q, root_only) in [
            ("root yawed 90 deg", Quat::from_rotation_y(std::f32::consts::FRAC_PI_2), true),
            ("every track yawed 40 deg", Quat::from_rotation_y(40f32.to_radians()), false),
        ] {
            add(variant.into(), turned(&clip, q, root_only), Some((q, root_only)));
        }
        for rate in [23.0, 24.0, 30.0, 60.0, 120.0] {
            add(format!("resampled {rate} Hz"), resampled(&clip, rate), None);
        }
        add("keys at different times".into(), unshared(&clip), None);
    }
    Ok(out)
}

/// Leg bone names of other conventions: hip (thigh), knee (calf), ankle
/// (foot), toe, for the left side; the right side swaps the marks.
const CONVENTIONS: [(&str, [&str; 4], [&str; 4]); 6] = [
    ("CMU ASF", ["lfemur", "ltibia", "lfoot", "ltoes"], ["rfemur", "rtibia", "rfoot", "rtoes"]),
    (
        "Mixamo",
        ["mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:LeftToeBase"],
        ["mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:RightToeBase"],
    ),
    ("Unreal", ["thigh_l", "calf_l", "foot_l", "ball_l"], ["thigh_r", "calf_r", "foot_r", "ball_r"]),
    (
        "Unity humanoid",
        ["LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToes"],
        ["RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToes"],
    ),
    (
        "Blender rigify",
        ["DEF-thigh.L", "DEF-shin.L", "DEF-foot.L", "DEF-toe.L"],
        ["DEF-thigh.R", "DEF-shin.R", "DEF-foot.R", "DEF-toe.R"],
    ),
    ("Blender metarig", ["thigh.L", "shin.L", "foot.L", "toe.L"], ["thigh.R", "shin.R", "foot.R", "toe.R"]),
];

/// Per base skeleton and naming convention: are the same legs found by name
/// once the leg bones carry that convention's names?
fn legs_by_name(corpus: &[Entry]) -> Vec<(String, String, String)> {
    let mut rows = Vec::new();
    let mut seen: Vec<&str> = Vec::new();
    for e in corpus {
        if seen.contains(&e.base) {
            continue;
        }
        seen.push(e.base);
        let legs = Leg::find(&e.skeleton);
        for (name, left, right) in CONVENTIONS {
            let mut names = e.skeleton.names().to_vec();
            if legs.len() == 2 {
                for (leg, marks) in legs.iter().zip([left, right]) {
                    let bones = [Some(leg.hip), Some(leg.knee), Some(leg.ankle), leg.toe];
                    for (b, m) in bones.iter().zip(marks) {
                        if let Some(b) = b {
                            names[*b] = m.to_string();
                        }
                    }
                }
            }
            let renamed = Skeleton::new(names, e.skeleton.parents().to_vec(), e.skeleton.offsets().to_vec());
            let verdict = match renamed {
                Ok(r) if legs.len() == 2 => {
                    let found = Leg::find(&r);
                    let same = |a: &Leg, b: &Leg| (a.hip, a.knee, a.ankle) == (b.hip, b.knee, b.ankle);
                    if found.len() == 2 && found.iter().zip(&legs).all(|(a, b)| same(a, b)) {
                        "both legs".to_string()
                    } else if found.is_empty() {
                        "no leg found".to_string()
                    } else {
                        format!("{} leg(s), not the same bones", found.len())
                    }
                }
                Ok(_) => format!("the base has {} legs", legs.len()),
                Err(err) => err.to_string(),
            };
            rows.push((e.base.to_string(), name.to_string(), verdict));
        }
    }
    rows
}

fn lib(e: posewarp::Error) -> CliError {
    CliError::input(e.to_string())
}

/// Bones below a hip (legs), by name.
fn lower_body(s: &Skeleton) -> Vec<bool> {
    let leg = |n: &str| {
        let n = n.to_ascii_lowercase();
        ["leg", "thigh", "calf", "foot", "toe", "knee", "shin", "hip_"].iter().any(|k| n.contains(k))
    };
    s.names().iter().map(|n| leg(n)).collect()
}

/// One layer case over one clip.
fn run_case(e: &Entry, rng: &mut Rng, poses_of_clip: &[Clip], case: usize) -> Result<Figures, CliError> {
    let clip = &e.clip;
    let bones = clip.bone_count();
    let count = POSE_COUNTS[case % POSE_COUNTS.len()];
    let form = if case.is_multiple_of(2) { Form::Euler } else { Form::Quaternion };
    let picked_at: Vec<usize> = (0..count).map(|_| (rng.next() % poses_of_clip.len() as u64) as usize).collect();
    let picked: Vec<Clip> = picked_at.iter().map(|&k| poses_of_clip[k].clone()).collect();
    let weights: Vec<f32> = (0..count).map(|_| rng.pick(&WEIGHTS)).collect();
    let ramp = [None, Some(Ramp::Linear), Some(Ramp::Smooth)][case % 3];
    let lower = lower_body(&e.skeleton);
    let mask_kind = case / 3 % 4;
    let mask: Option<Vec<f32>> = match mask_kind {
        0 => None,
        1 => Some((0..count).flat_map(|_| lower.iter().map(|&l| if l { 0.0 } else { 1.0 })).collect()),
        2 => Some((0..count).flat_map(|_| lower.iter().map(|&l| if l { 1.0 } else { 0.0 })).collect()),
        _ => Some((0..count * bones).map(|_| rng.unit()).collect()),
    };
    // the original's window, or the library's default: the whole walk
    let chosen = if case % 4 < 2 { Some(SampleWindow::default()) } else { None };
    let refs: Vec<&Clip> = picked.iter().collect();
    let live = LiveWalk::new(clip).map_err(lib)?;
    let layer = Layer::new(live, &refs, LayerConfig { window: chosen, form }).map_err(lib)?;
    let window = layer.window();
    // the oracle's deltas: per pose, the thesis warp over the window (Euler), or none (quaternion: constant)
    let warps: Vec<Option<Warping>> = picked
        .iter()
        .map(|p| match form {
            Form::Euler => {
                let schedule =
                    Schedule { walk1: window.start, blend1: window.start, warp: window.end, blend2: window.end };
                Warping::new(clip, p, WarpConfig { window, schedule, ..WarpConfig::default() }).map(Some)
            }
            Form::Quaternion => Ok(None),
        })
        .collect::<Result<_, _>>()
        .map_err(lib)?;
    let span = clip.duration().clamp(2.0, 8.0);
    let schedule = Schedule { walk1: 0.1 * span, blend1: 0.3 * span, warp: 0.6 * span, blend2: 0.8 * span };
    let weight_at = |i: usize, b: usize, t: f32| {
        let ramped = ramp.map_or(1.0, |r| schedule.weight_by(r, t));
        weights[i] * ramped * mask.as_ref().map_or(1.0, |m| m[i * bones + b])
    };
    let mut f = Figures { cases: 1, ..Figures::default() };
    let describe = |b: usize, t: f32, rate: f32| {
        format!(
            "{} ({}), {} pose(s) w {:?}, {:?}, ramp {:?}, mask {}, window {}..{}, bone {b} ({}) at t = {t:.4} ({rate} Hz)",
            e.base,
            e.variant,
            count,
            weights,
            form,
            ramp,
            ["none", "upper", "lower", "fractional"][mask_kind],
            window.start,
            window.end,
            e.skeleton.names()[b],
        )
    };
    // each distinct pose's delta (the oracle's), over the window at ORACLE_RATE:
    // its fastest turn a frame and its largest angle, per bone
    let mut fine: Vec<(Vec<f64>, Vec<f64>)> = Vec::with_capacity(count);
    for i in 0..count {
        if let Some(j) = (0..i).find(|&j| picked_at[j] == picked_at[i]) {
            fine.push(fine[j].clone());
            continue;
        }
        let (mut rate_of, mut angle_of) = (vec![0.0f64; bones], vec![0.0f64; bones]);
        let dt = 1.0 / ORACLE_RATE;
        let n = ((window.end - window.start) * ORACLE_RATE) as usize;
        for b in 0..bones {
            // quaternion form: ref^-1 * pose, ref the walk's hemisphere mean over the window (constant)
            let constant = match &warps[i] {
                Some(_) => Quat::IDENTITY,
                None => {
                    posewarp::layer::mean_rotation(clip, b, window).map_err(lib)?.inverse()
                        * picked[i].rotation(b, 0.0).map_err(lib)?
                }
            };
            let delta = |t: f32| -> Result<Quat, CliError> {
                Ok(match &warps[i] {
                    Some(w) => {
                        clip.rotation(b, t).map_err(lib)?.inverse() * w.rotation(Source::Warped, b, t).map_err(lib)?
                    }
                    None => constant,
                })
            };
            let mut last = delta(window.start)?;
            angle_of[b] = angle(Quat::IDENTITY, last);
            if warps[i].is_some() {
                for k in 1..=n {
                    let d = delta(window.start + k as f32 * dt)?;
                    rate_of[b] = rate_of[b].max(angle(last, d));
                    angle_of[b] = angle_of[b].max(angle(Quat::IDENTITY, d));
                    last = d;
                }
            }
        }
        fine.push((rate_of, angle_of));
    }
    let mut out = vec![Quat::IDENTITY; bones];
    let mut prev = vec![Quat::IDENTITY; bones];
    let (mut additive, mut engine) = (vec![Quat::IDENTITY; bones], vec![Quat::IDENTITY; bones]);
    let mut by_phase = vec![Quat::IDENTITY; bones];
    let (parents, offsets) = (e.skeleton.parents(), e.skeleton.offsets());
    let mut model = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; bones];
    let (mut joints, mut prev_joints) = (vec![Vec3::ZERO; bones], vec![Vec3::ZERO; bones]);
    for &rate in &RATES {
        let dt = 1.0 / rate;
        let (t0, frames) =
            if rate == 60.0 { (0.0, (span * rate) as usize) } else { (rng.unit() * clip.duration(), 240) };
        let times: Vec<f32> = (0..=frames).map(|k| t0 + k as f32 * dt).collect();
        // the inputs' fastest turn per bone over the frames: the walk's, each delta's, the ramps'
        let mut walk_rate = vec![0.0f64; bones];
        let mut delta_rate = vec![vec![0.0f64; bones]; count];
        let mut delta_angle = vec![vec![0.0f64; bones]; count];
        let mut weight_rate = vec![vec![0.0f64; bones]; count];
        let mut weight_most = vec![vec![0.0f64; bones]; count];
        // the walk at every frame, all bones at once
        let mut walk_at = vec![Quat::IDENTITY; times.len() * bones];
        for (k, &t) in times.iter().enumerate() {
            clip.rotations(t, &mut walk_at[k * bones..(k + 1) * bones]).map_err(lib)?;
        }
        for b in 0..bones {
            for k in 1..times.len() {
                walk_rate[b] = walk_rate[b].max(angle(walk_at[(k - 1) * bones + b], walk_at[k * bones + b]));
            }
            for i in 0..count {
                for w in times.windows(2) {
                    let (x, y) = (weight_at(i, b, w[0]) as f64, weight_at(i, b, w[1]) as f64);
                    weight_rate[i][b] = weight_rate[i][b].max((x - y).abs());
                    weight_most[i][b] = weight_most[i][b].max(x.abs()).max(y.abs());
                }
                // a frame at `rate` spans ORACLE_RATE / rate of the oracle's steps (at
                // least one: a 240 Hz frame turns no faster than the 120 Hz step it lies in)
                delta_rate[i][b] = fine[i].0[b] * (ORACLE_RATE / rate).max(1.0) as f64;
                delta_angle[i][b] = fine[i].1[b];
            }
        }
        let floor = SPIKE_FLOOR * 60.0 / rate as f64;
        // each bone's rotation bound, and from them each joint's: a joint moves
        // at most, for every bone above it, that bone's turn times its reach
        // (the offsets between them)
        let rot_bound: Vec<f64> = (0..bones)
            .map(|b| {
                walk_rate[b]
                    + (0..count)
                        .map(|i| weight_most[i][b] * delta_rate[i][b] + weight_rate[i][b] * delta_angle[i][b])
                        .sum::<f64>()
            })
            .collect();
        // in place (the root at its rest offset): the loop's wrap moves a
        // travelling root by a stride in one frame, which is the clip's, not a pop
        let root_step = 0.0f64;
        let pos_bound: Vec<f64> = (0..bones)
            .map(|j| {
                let (mut bound, mut reach, mut at) = (root_step, 0.0f64, j);
                while let Some(p) = parents[at] {
                    reach += offsets[at].length() as f64;
                    bound += rot_bound[p] * reach;
                    at = p;
                }
                bound
            })
            .collect();
        let pos_floor = POSITION_FLOOR * 60.0 / rate as f64;
        for (k, &t) in times.iter().enumerate() {
            let ws: Vec<f32> =
                (0..count).map(|i| weights[i] * ramp.map_or(1.0, |r| schedule.weight_by(r, t))).collect();
            layer.evaluate(t, &ws, mask.as_deref(), &mut out).map_err(lib)?;
            // the layer in the engine's graph: its additive on the clip as the engine samples it
            layer.evaluate_additive(t, &ws, mask.as_deref(), &mut additive).map_err(lib)?;
            clip.rotations(t, &mut engine).map_err(lib)?;
            posewarp::layer::apply_additive(&mut engine, &additive).map_err(lib)?;
            for (a, b) in engine.iter().zip(&out) {
                f.additive_error = f.additive_error.max(angle(*a, *b));
            }
            // and by phase, the engine's own clock: the same frames
            let phase = layer.phase_of_time(t).map_err(lib)?;
            layer.evaluate_phase(phase, &ws, mask.as_deref(), &mut by_phase).map_err(lib)?;
            for (a, b) in by_phase.iter().zip(&out) {
                f.phase_error = f.phase_error.max(angle(*a, *b));
            }
            // forward kinematics: what a person sees
            e.skeleton.joint_positions_from(&out, None, &mut model, &mut joints).map_err(lib)?;
            for j in 0..bones {
                if !joints[j].is_finite() {
                    f.bad_positions += 1;
                } else if k > 0 {
                    let step = (joints[j] - prev_joints[j]).length() as f64;
                    let ratio = step / (SPIKE_FACTOR * pos_bound[j] + pos_floor);
                    if ratio > 1.0 {
                        f.position_spikes += 1;
                    }
                    f.worst_position_ratio = f.worst_position_ratio.max(ratio);
                    // a capture that does not loop jumps at its wrap: the clip's own, not the layer's
                    if clip.loop_time(times[k - 1]) <= clip.loop_time(t) {
                        f.fastest_joint = f.fastest_joint.max(step * rate as f64);
                    }
                }
            }
            prev_joints.copy_from_slice(&joints);
            for b in 0..bones {
                let q = out[b];
                if !q.is_finite() || (q.length() - 1.0).abs() > 1e-5 {
                    f.non_unit += 1;
                }
                if k > 0 {
                    let turn = angle(prev[b], q);
                    let bound = rot_bound[b];
                    let ratio = turn / (SPIKE_FACTOR * bound + floor);
                    if ratio > 1.0 {
                        f.spikes += 1;
                    }
                    if ratio > f.worst_ratio {
                        f.worst_ratio = ratio;
                        f.worst = format!(
                            "{:.3} rad in a frame against a bound of {:.3}: {}",
                            turn,
                            SPIKE_FACTOR * bound + floor,
                            describe(b, t, rate)
                        );
                    }
                }
                f.bone_frames += 1;
            }
            prev.copy_from_slice(&out);
        }
    }
    // weight 0 is the walk's keys; full weight at the window's samples is the warp
    let zero = vec![0.0; count];
    for t in clip.tracks()[bones / 2].rotations.iter().map(|k| k.time).take(50) {
        layer.evaluate(t, &zero, None, &mut out).map_err(lib)?;
        for (b, q) in out.iter().enumerate() {
            let w = clip.rotation(b, t).map_err(lib)?;
            let s = if w.dot(*q) < 0.0 { -w } else { w };
            for (x, y) in [(q.x, s.x), (q.y, s.y), (q.z, s.z), (q.w, s.w)] {
                f.zero_weight_ulps = f.zero_weight_ulps.max(ulps(x, y));
            }
        }
    }
    if let (Form::Euler, Some(w)) = (form, &warps[0]) {
        let mut one = vec![0.0; count];
        one[0] = 1.0;
        for k in 0..window.validate().map_err(lib)? {
            let t = window.time_of(k);
            layer.evaluate(t, &one, None, &mut out).map_err(lib)?;
            for (b, q) in out.iter().enumerate() {
                let err = angle(*q, w.rotation(Source::Warped, b, t).map_err(lib)?);
                if err > 1e-4 && std::env::var_os("PW_QA_DEBUG").is_some() {
                    eprintln!("weight 1 vs warp {err:.2e}: {}", describe(b, t, window.rate));
                }
                f.full_weight_error = f.full_weight_error.max(err);
            }
        }
    }
    Ok(f)
}

type Rows = Vec<(String, String, Figures, feet::FeetFigures)>;

/// The gait cases of each variant whose walk and run are both in the corpus.
fn measure_gait(cases: usize, seed: u64) -> Result<Vec<(String, gait::GaitFigures)>, CliError> {
    let corpus = corpus()?;
    let mut out = Vec::new();
    for (n, w) in corpus.iter().enumerate().filter(|(_, e)| e.base == "walk") {
        let Some(r) = corpus.iter().find(|e| e.base == "run" && e.variant == w.variant) else { continue };
        let mut rng = Rng(seed ^ 0x5851_f42d_4c95_7f2d ^ (n as u64).wrapping_mul(0x9e37_79b9));
        out.push((w.variant.clone(), gait::run(w, r, &mut rng, cases)?));
    }
    Ok(out)
}

/// Runs the corpus: one row per clip and variant, and the feet by kind of weights.
fn measure(cases_per_clip: usize, seed: u64) -> Result<(Rows, Vec<feet::FeetFigures>), CliError> {
    let mut rows = Vec::new();
    let mut kinds = vec![feet::FeetFigures::default(); feet::KINDS.len()];
    let only = std::env::var("PW_QA_ONLY").ok();
    for (n, e) in corpus()?.iter().enumerate() {
        if only.as_ref().is_some_and(|o| !format!("{} ({})", e.base, e.variant).contains(o.as_str())) {
            continue;
        }
        let mut rng = Rng(seed ^ (0x9e37_79b9_7f4a_7c15u64.wrapping_mul(n as u64 + 1)));
        let mut poses: Vec<Clip> = Vec::new();
        let mut labels: Vec<String> = Vec::new();
        if e.skeleton == builtin::skeleton() {
            for p in ["stoop", "crouch", "arms_raised", "sad", "enthusiastic"] {
                poses.push(builtin::clip(p).map_err(lib)?);
                labels.push(p.to_string());
            }
        }
        let builtins = poses.len();
        for _ in 0..12 {
            let at = rng.unit() * e.clip.duration();
            poses.push(e.clip.pose_at(at).map_err(lib)?);
            labels.push(format!("frame at {at:.3} s"));
        }
        // and frames whose root heads about a half turn from the walk's, banked:
        // deltas near a half turn, where the sign of a stored delta matters
        for heading in [177f32, 180.0, -178.0] {
            let frame = e.clip.pose_at(rng.unit() * e.clip.duration()).map_err(lib)?;
            let turn = Quat::from_rotation_y(heading.to_radians()) * Quat::from_rotation_z(40f32.to_radians());
            poses.push(turned(&frame, turn, true));
        }
        let mut row = Figures::default();
        // how far the two forms part at full weight (default window), over a cycle at 60 Hz
        let live = LiveWalk::new(&e.clip).map_err(lib)?;
        for p in poses.iter().take(3) {
            let layers = [Form::Euler, Form::Quaternion]
                .map(|form| Layer::new(live.clone(), &[p], LayerConfig { window: None, form }));
            let [Ok(a), Ok(b)] = layers else { continue };
            let n = e.clip.bone_count();
            let (mut qa, mut qb) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
            for k in 0..(e.clip.duration().clamp(1.0, 8.0) * 60.0) as usize {
                let t = k as f32 / 60.0;
                a.evaluate(t, &[1.0], None, &mut qa).map_err(lib)?;
                b.evaluate(t, &[1.0], None, &mut qb).map_err(lib)?;
                for (x, y) in qa.iter().zip(&qb) {
                    row.forms_apart = row.forms_apart.max(angle(*x, *y));
                }
            }
        }
        for case in 0..cases_per_clip {
            row.add(&run_case(e, &mut rng, &poses, case)?);
        }
        // the feet: every kind of weight at least once (the half-turned frames left out: a body
        // banked 40 degrees has no footing to keep)
        // (the feet see the built-in poses turned as the variant turned its
        // clip, as its own frames are: an unturned pose turns the body a
        // quarter turn off the way the ground moves under it, and its planted
        // feet slide across it at the walk's speed before any pass)
        let feet_poses: Vec<Clip> = poses[..poses.len() - 3]
            .iter()
            .enumerate()
            .map(|(k, p)| match e.turn {
                Some((q, root_only)) if k < builtins => turned(p, q, root_only),
                _ => p.clone(),
            })
            .collect();
        let by_kind = feet::run(e, &mut rng, &feet_poses, &labels, cases_per_clip.max(8))?;
        let mut feet = feet::FeetFigures::default();
        for (k, f) in by_kind.iter().enumerate() {
            feet.add(f);
            kinds[k].add(f);
        }
        rows.push((e.base.to_string(), e.variant.clone(), row, feet));
    }
    Ok((rows, kinds))
}

/// `posewarp qa [--cases N] [--seed S] [--markdown FILE] [--gate]`.
pub fn qa(cases: usize, seed: u64, markdown: Option<&Path>, gate: bool) -> Result<(), CliError> {
    if cases == 0 || cases > 1000 {
        return Err(CliError::usage("--cases takes 1 to 1000"));
    }
    let (rows, kinds) = measure(cases, seed)?;
    let (mut total, mut feet_total) = (Figures::default(), feet::FeetFigures::default());
    for (_, _, f, ft) in &rows {
        total.add(f);
        feet_total.add(ft);
    }
    let mut md = String::new();
    let _ = writeln!(
        md,
        "| clip | variant | cases | bone-frames | spikes | worst turn / bound | non-unit | weight 0 vs keys (ulp) | weight 1 vs warp (rad) | Euler vs quaternion (rad) | joint spikes | worst joint step / bound | fastest joint (units/s) | additive vs layer (rad) | by phase vs by time (rad) |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let all = ("all".to_string(), String::new(), total.clone(), feet_total.clone());
    for (base, variant, f, _) in rows.iter().chain(std::iter::once(&all)) {
        let _ = writeln!(
            md,
            "| {base} | {variant} | {} | {} | {} | {:.2} | {} | {} | {:.1e} | {:.3} | {} | {:.2} | {:.2} | {:.1e} | {:.1e} |",
            f.cases,
            f.bone_frames,
            f.spikes,
            f.worst_ratio,
            f.non_unit,
            f.zero_weight_ulps,
            f.full_weight_error,
            f.forms_apart,
            f.position_spikes,
            f.worst_position_ratio,
            f.fastest_joint,
            f.additive_error,
            f.phase_error
        );
    }
    let _ = writeln!(md, "\nWorst case: {}", total.worst);
    let _ = writeln!(
        md,
        "\nThe feet pass (cm with legs taken as 85 cm; degrees a frame; at 60 Hz):\n\n| clip | variant | cases | foot-frames | skate | drift over a contact | float | sinking | below the ground | knee sideways (cm/frame) | knee bend (deg/frame) | lift-off / walk's swing | lift-off / input's swing | not built | non-unit |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (base, variant, _, f) in rows.iter().chain(std::iter::once(&all)) {
        let _ = writeln!(
            md,
            "| {base} | {variant} | {} | {} | {} | {} | {} |",
            f.cases,
            f.foot_frames,
            feet_cells(f),
            f.not_built,
            f.bad
        );
    }
    let _ = writeln!(md, "\nThe feet pass by kind of weights, over the whole corpus:\n");
    let _ = writeln!(
        md,
        "| weights | cases | skate | drift over a contact | float | sinking | below the ground | knee sideways | knee bend | lift-off / walk's swing | lift-off / input's swing | pelvis drop |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (name, f) in feet::KINDS.iter().zip(&kinds) {
        let _ = writeln!(md, "| {name} | {} | {} | {:.1} |", f.cases, feet_cells(f), f.pelvis_drop);
    }
    if std::env::var_os("PW_QA_DEBUG").is_some() {
        for (name, f) in feet::KINDS.iter().zip(&kinds) {
            for (what, value, why) in &f.worst {
                eprintln!("[{name}] {what} {value:.2}: {why}");
            }
        }
    }
    let _ = writeln!(md, "\nWhere each feet figure is worst:\n");
    let mut worst = feet_total.worst.clone();
    worst.sort_by(|a, b| a.0.cmp(b.0));
    for (what, value, why) in &worst {
        let _ = writeln!(md, "- {what} {value:.2}: {why}");
    }
    let feet_failures: Vec<String> = kinds.iter().enumerate().flat_map(|(k, f)| f.gate(k)).collect();
    let not_met = feet_total.exceeded();
    if !not_met.is_empty() {
        let _ = writeln!(
            md,
            "\nBounds of issue #25 not met over the corpus (reported, not gated): {}.",
            not_met.join("; ")
        );
    }
    let legs = legs_by_name(&corpus()?);
    let _ = writeln!(md, "\nLegs found by name (the feet pass's `Leg::find`), the leg bones renamed:\n");
    let _ = writeln!(md, "| clip | convention | found |");
    let _ = writeln!(md, "|---|---|---|");
    for (base, conv, verdict) in &legs {
        let _ = writeln!(md, "| {base} | {conv} | {verdict} |");
    }
    let missed = legs.iter().filter(|r| r.2 != "both legs").count();
    let gaits = measure_gait(cases.max(gait::SCHEDULES.len()), seed)?;
    let mut gait_total = gait::GaitFigures::default();
    let _ = writeln!(
        md,
        "\nThe live gait blend (the built-in walk and run of each variant as a gait set; speeds from half the walk's to twice the run's on seeded schedules: {}; a style on top in two cases of three, the feet pass after in every other; 60 and 240 Hz; skate and below the ground in cm with the feet pass):\n",
        gait::SCHEDULES.join(", ")
    );
    let _ = writeln!(
        md,
        "| variant | cases | bone-frames | spikes | worst turn / bound | non-unit or phase off | stride: knee bend added (deg a 60th s) | stride: knee sideways added (cm a 60th s) | feet: planted skate (cm) | feet: below the ground (cm) | feet: knee bend added (deg a 60th s) | feet: knee sideways added (cm a 60th s) |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    let row = |label: &str, g: &gait::GaitFigures| {
        format!(
            "| {label} | {} | {} | {} | {:.2} | {} | {:.1} | {:.2} | {:.2} | {:.2} | {:.1} | {:.2} |",
            g.cases,
            g.bone_frames,
            g.spikes,
            g.worst_ratio,
            g.bad,
            g.stride_knee_bend,
            g.stride_knee_side,
            g.skate,
            g.below,
            g.knee_bend,
            g.knee_side
        )
    };
    for (variant, g) in &gaits {
        gait_total.add(g);
        let _ = writeln!(md, "{}", row(variant, g));
    }
    let g = &gait_total;
    let _ = writeln!(md, "{}\n\nWorst gait turn against its bound: {}", row("all", g), g.worst);
    let _ = writeln!(
        md,
        "\nThe gait's legs over the corpus (reported, not gated), against issue #28's skate and issue #25's bounds: the stride warp's knees bend {:.1} degrees a frame beyond the blend's (at most {}) and step {:.2} cm a frame sideways (at most {}); with the feet pass, planted skate {:.2} cm (at most {}), below the ground {:.2} cm (at most {}), knee bend added {:.1} degrees a frame (at most {}), knee sideways {:.2} cm a frame (at most {}). Of {} knee-frames, {} pass a knee bound under the stride warp and {} with the feet pass.",
        g.stride_knee_bend,
        feet::KNEE_BEND,
        g.stride_knee_side,
        feet::KNEE_SIDE,
        g.skate,
        feet::SKATE,
        g.below,
        feet::BELOW,
        g.knee_bend,
        feet::KNEE_BEND,
        g.knee_side,
        feet::KNEE_SIDE,
        g.knee_frames,
        g.stride_over,
        g.feet_over
    );
    say!("{md}");
    if let Some(path) = markdown {
        let doc = format!(
            "{}\n{md}",
            QUALITY_HEAD.replace("{cases}", &cases.to_string()).replace("{seed}", &seed.to_string())
        );
        posewarp::io::atomic::write_file(path, doc.as_bytes()).map_err(lib)?;
    }
    let (spikes, bad) = (total.spikes + total.position_spikes, total.non_unit + total.bad_positions);
    let additive = total.additive_error > ADDITIVE_BOUND;
    // (the gait's feet are reported, not gated, as the layer's feet bounds are)
    let gait_failed = gait_total.spikes + gait_total.bad > 0;
    if gate && (spikes > 0 || bad > 0 || missed > 0 || !feet_failures.is_empty() || additive || gait_failed) {
        return Err(CliError::input(format!(
            "qa gate: {spikes} spikes (rotations and joints) and {bad} non-unit rotations or non-finite joints over {} bone-frames, {missed} rig conventions whose legs are not found (all must be 0); the additive on the engine's walk {:.1e} rad from the layer (at most {ADDITIVE_BOUND:e}); the gait: {} spikes, {} non-unit or phase steps off (both must be 0); feet bounds exceeded: {}",
            total.bone_frames,
            gait_total.spikes,
            gait_total.bad,
            total.additive_error,
            if feet_failures.is_empty() { "none".to_string() } else { feet_failures.join(", ") }
        )));
    }
    Ok(())
}

/// How far the layer as an additive pose on the engine's own sampled walk
/// may be from the layer (issue #27).
const ADDITIVE_BOUND: f64 = 1e-5;

const QUALITY_HEAD: &str = "# Quality over the corpus

Regenerated by `cargo run -p posewarp-cli -- qa --cases {cases} --seed {seed} --markdown docs/QUALITY.md`
(CI runs the same corpus at 6 cases a clip with `--gate`,
`the_quality_gate_holds_over_the_corpus` in `cli/tests/cli.rs`: any spike,
non-unit output or additive off the layer fails it). One machine-independent run: the figures are
counts and angles, the same on every machine for a seed.

The corpus: the built-in walk and run and CMU 01_01, 01_03 and Boxing_Toes
(their first 12 s; 01_01's and 01_03's from their second frame, the first
being the skeleton's rest pose), each as is, with the root yawed 90 degrees, with every
track yawed 40 degrees, resampled to 23, 24, 30, 60 and 120 Hz, and with
tracks keyed at different times. Per clip, a seeded generator draws the
poses (the built-in ones where the skeleton is the built-in one, 12
frames of the clip, and 3 frames with the root turned 177, 180 and -178
degrees in heading and banked 40 degrees) and the cases: 1, 2, 4 or 16 poses, weights from
-1, 0, 0.25, 0.5, 1, 2, constant or ramped (linear, smooth), no mask, upper
body, lower body or fractional per-bone weights, Euler and quaternion form,
the original's window (2 to 6 s) or the layer's default (the whole walk). Each case is read at 60 Hz over up to
8 s and at 240 Hz over a second.

- **spike**: a bone turning, between two frames, more than 1.25 x the
  fastest of its inputs plus 2e-3 rad per 60th of a second; the inputs are
  the walk's own turn, each pose's delta (the thesis warp's, its fastest
  turn a 120 Hz step over the window; a 240 Hz frame is taken to turn no
  faster than the step it lies in) times its weight, and each ramp's change of weight times the
  delta's angle. The factor covers the LERP power (it turns at most |w|
  times its delta for |w| <= 2) and the layer's phase rows against the
  oracle's samples.
- **non-unit**: an output NaN, zero or more than 1e-5 off unit length.
- **joint spikes**: by forward kinematics of the outputs in place (the root
  at its rest offset: the loop's wrap moves a travelling root by a stride),
  a joint moving between two frames more than 1.25 x its bound plus 1 mm per
  60th of a second; the bound is, for every bone above the joint, that
  bone's rotation bound (as for the spike) times its reach (the offsets
  between them). **fastest joint** is the fastest any joint moved relative
  to the root, in the skeleton's units a second (metres for the built-in
  clips, centimetres-like for the captures), the loop's wrap aside.
- **weight 0 vs keys**: the layer at weight 0 at the walk's key times against
  the keys, in ulps (0 is bit for bit).
- **weight 1 vs warp**: the Euler form at full weight of its first pose at
  the window's samples against the thesis warp.
- **Euler vs quaternion**: the largest angle between the two forms of one
  pose at full weight (3 poses a clip, the default window, 60 Hz over up to
  8 s): where it is large the choice of form matters (see docs/GUIDE.md).
- **additive vs layer**: every 60 Hz frame of every case, the layer as an
  additive pose (`evaluate_additive`) put on the clip as an engine samples
  it (`Clip::rotations`, `apply_additive`), against the layer's own
  evaluation: the largest angle (gated at 1e-5 rad).
- **the gait** (the last table): the built-in walk and run of each
  variant as a live gait set (issue #28), driven through the one-call
  frame (`GaitSet::frame_in`) at 60 and 240 Hz over 4 s by seeded speed
  schedules from half the walk's speed to twice the run's (held, a linear
  ramp up, a smooth ramp down, a wandering speed jittered 5 % a frame,
  steps every half second), a built-in style (turned as the variant
  turned its clips) on top at 0.5 or 1 in two cases of three, and the
  same frame with the feet pass after (locks carried frame to frame) in
  every other. A **spike** there is a bone of the frame without the feet
  pass turning in a frame more than 1.25 x the sum of what turns it plus
  2e-3 rad a 60th of a second: the blend's inputs (the faster cycle's own
  turn between the two frames' cycle times, plus the change of weight
  times the angle between the cycles), the style's additive's turn, and
  what the speed's change of stride scale turns (a composition turns by at
  most the sum of its parts'); legs the stride warps are an IK's and are
  measured by their knees instead. Non-unit outputs and phase steps other
  than the frame's time over the blend's cycle are counted with them; both
  are gated. Reported, not gated: the stride warp's knees (bend and
  sideways step a 60th of a second beyond the blend's own) and, with the
  feet pass, **planted skate** (a foot the blend's contact holds at full
  weight moving in the world, the ground moving at the speed, from the
  second cycle on), **below the ground** (any ankle under the cycles'
  lowest) and the knees beyond the frame's without the pass, against
  issue #25's knee bounds.
- **by phase vs by time**: the same frames read by phase
  (`evaluate_phase(phase_of_time(t))`, an engine's own clock) against the
  layer by time; reported, not gated. Up to 4e-5 rad on the 12 s captures:
  the phase's round trip through f32 moves the time by an ulp, which a bone
  turning fast turns through. 2.4e-2 on the walk resampled at 24 Hz: at a
  whole number of cycles the time reads the clip's last key and the phase
  its first, and that resampled clip's last pose is not its first (a
  clip that does not close its loop).

Before issue #24's fixes the same corpus (6 cases a clip) found 70 spikes
(the hips of 01_01 turning 2.05 rad in a 240th of a second under 16 poses,
where the inputs allow 0.23: delta rows of opposite signs), weight 0 off the
keys by whole values on tracks keyed at different times (they were resampled
at 120 Hz) and by 2 ulps elsewhere (the walk's keys were stored normalised
twice).

The legs table renames each clip's leg bones to the conventions of other
rigs (CMU ASF, Mixamo, Unreal, Unity humanoid, Blender rigify and metarig)
and asks the feet pass's `Leg::find` for them; the gate fails on any it
misses. Before this table existed, Unity, rigify, metarig and Vicon names
(Boxing_Toes's `LeftHip`) found no leg, and CMU ASF names found the wrong
bones (`lhipjoint` taken for the thigh).

A layer's default window is the whole walk: the original's window (2 to 6
s) leaves the rest of a long capture's loop to a LERP between its ends, up
to 1.2 rad off the whole-walk warp on 01_01 (`tests/layer.rs`). The forms'
column says where the choice of form matters (docs/GUIDE.md reads it).

The feet pass (issue #25) is measured on every clip with legs found by
name, at 60 Hz over up to 8 s, in at least 8 cases a clip (one of each kind
of weights in the table by kind): a live layer (whole walk, both forms) with
one of the clip's poses (the built-in ones and the seeded frames, not the
half-turned ones), the feet built with the layer's footing under the same
mask (`Feet::with_footing_masked`). By forward kinematics of the walk, the
layer's output and the pass's output (the held pass, `Feet::apply_held`,
as an engine runs a character frame after frame): **skate** (a planted
ankle's drift in the ground plane, from the walk's own ankle, while its
contact weight is 1: a planted foot rolls, its heel rising about the ball,
and the walk's ankle moves with it), **drift over a contact** (the same
over the walk's whole contact, from its first frame, any hand-over
included), both where the layer's weight is above 0 (at 0 the foot is the
walk's own: measured again from the last frame before the weight returns,
so a snap as it returns counts), **float** and **sinking** (a planted ankle above or below the
walk's at that time), **below the ground** (any ankle or toe below its
lowest in the whole walk), the knee's **sideways** step (its offset from
the hip-ankle line along the hip-to-hip axis: a knee plane that flips, not
a knee that comes forward as the leg folds) and its **bend** a frame, each
beyond the layer output's own, **lift-off** (a swinging foot's fastest
against the walk's fastest in the same swing, the issue's bound; and
against the pass's input's, the layer output's, fastest in that swing:
what the pass itself adds), and in the table by kind the
largest **pelvis drop** (the root lowered below the walk's; reported, no
bound). Centimetres take the legs as 85 cm. CI gates float, sinking and
below the ground for every kind and no non-unit output (met over the whole
corpus); the other bounds are reported as not met (the line under the feet
tables).

With a layer's footing the pass plants a foot over the whole of the walk's
contact and hands its lock back over the swing after it (2026-12-25;
docs/FEET.md): what the lock did to the leg as the foot lifted (the
thigh's, calf's and foot's turns on the pose's, and the pelvis' extra
drop) is undone over the swing's first 80 % of its time, and the foot comes
down to the walk's height over the swing's last 40 % before it lands where
it is. The same corpus with the ramps inside the contacts that it
replaced (by this table's definitions): drift over a contact over 2 cm in
498 of the 540 cases (up to 140 cm), skate over 0.5 cm in 365; with the
hand-back over the swing, 36 and 45 (most on 01_03, whose poses turn the
body off the capture's path: a lock out of reach slides). What it costs:
the knee's added bend over 5 degrees a frame in 181 cases (147 before),
its sideways step over 1 cm in 133 (120), lift-off over 1.1 times the
walk's swing in 244 (217) and over 1.1 times the input's in 144 (1): a
swing that catches up a lock's gap X over a swing of length D is about
X / D faster than the pose's (Boxing_Toes' shuffles, whose swings are
short, most of them). Under the smooth ramp the held pass keeps the lock
a contact landed on; the stateless pass (`Feet::apply_weights`) moves it
with each pose's footing at the frame's weights, and hands back the
footing's prediction of the turns (exact at one pose's full weight only).
At weight 0 the held pass finishes the locks it holds before it is off.

CMU 01_01 and 01_03 open with the skeleton's rest pose (the root unturned,
every joint at zero but the thighs'), a frame the performer is not in, and
step out of it in a 120th of a second (01_03's hips turn 100 degrees):
since 2026-12-25 the corpus takes them from their second frame, as an
engine would loop them. The counts above are before; over the same seed
after, cases past issue #25's bounds: knee sideways 133 -> 121, knee bend
181 -> 177, skate 45 -> 36, drift 36 -> 31, lift-off against the walk's
swing 244 -> 249 and the input's 144 -> 145 (the poses drawn from the
clips move by a frame, so cases differ throughout; 49 of the 133 knee
cases had been the step out of the rest pose). The layer's table moved
too (no spike before or after): its fastest joint fell from 3,186 to
1,703 units a second (that step), and the two forms' largest gap went
from 1.61 to 1.69 rad (other poses). Still over 1 cm a frame:
01_03's swinging legs folded by the lock's hand-back, whose plane turns
as the input's knee swings across, and the crouch extrapolated to weight
2, which folds the built-in leg to 179 degrees: the hip and ankle nearly
meet and the line the knee's step is measured from turns freely (its
39.8 cm is that line's, not a knee's).

Before the lift of 2026-12-20 the same corpus (12 cases a clip) had feet
below the ground in 494 of its 540 feet cases, by up to 81 cm (the pelvis
drop put swinging legs under the floor, and where a planted leg could not
reach, the extra drop took the hip down to the ankle's height); now in
none (0.01 cm at most). Knee bend over 5 degrees a frame: 219 cases then,
178 now; the knee's sideways step over 1 cm a frame: 93 then, 125 now
(a lifted leg is folded further, so a turn of its plane moves the knee
further); skate over 0.5 cm: 84 then, 107 now (the capped drop: a lock out
of reach slides), 32 with the held pass and skate measured where the
weight is above 0. Measured with this table's definitions (the knee's
sideways step was, until then, its step off the hip-ankle line in any
direction, bending included: 408 cases over 1 cm; the ground was the walk's
lowest over the frames measured, not the whole walk).

The lift's band (2026-12-20, later): the plan rises ahead of the need, so
it lifted feet far above the floor, and on a leg the pose had folded (the
crouch on the run) the knee flipped sideways, 17 cm in a frame; a planned
lift now raises a foot to at most 0.3 of the leg's length over the floor
(smoothly). Knee sideways over 1 cm a frame: 123 cases before, 120 after
(its worst 37.8 cm to 19.8), knee bend over 5 degrees: 183 to 178, nothing
else changed. Of the 120, 49 are 01_03's first frame, a T-pose the capture
steps out of in one frame (the output's knee moves further than the
layer's there).

The hip's reach (the same day): a planted leg the pose holds straighter
than 0.985 of its length was bent by an extra pelvis drop, also in the
first frame a weight came back from 0 (Boxing_Toes under the smooth ramp:
the knee 15.4 degrees in a frame, in every pose); the hip may now be as far
from the lock as the pose's own leg reaches. Knee bend over 5 degrees a
frame 178 -> 180 cases (Boxing_Toes' ramps 18 -> 7, the built-in walk at
weight 1 up by 8, each under 6.6), knee sideways 120 -> 117, skate 32 -> 31
(its worst, an unreachable 01_03 contact, 25.4 -> 26.8 cm).

Before issue #25's first fixes the same corpus (8 cases a clip) measured,
at weight 0.5: skate 27.0 cm, sinking 8.1 cm (the pass blended the solved
leg with the warped one by contact weight x layer weight); with an
upper-body mask the footing was the unmasked pose's.
";

/// The feet figures both feet tables show, skate to lift-off, as cells.
fn feet_cells(f: &feet::FeetFigures) -> String {
    format!(
        "{:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {:.2} | {:.2}",
        f.skate, f.drift, f.float, f.sink, f.below, f.knee_side, f.knee_bend, f.lift_off, f.lift_off_input
    )
}
