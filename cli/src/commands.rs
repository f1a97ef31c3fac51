//! The subcommands but `plot`: info, warp, jog, equalise, crowd.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use glam::{Quat, Vec3};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use posewarp::compose;
use posewarp::feet::{Feet, FeetConfig, Leg, LegState};
use posewarp::morph::equalise as equalise_clip;
use posewarp::skeleton::{ModelTransform, Skeleton};
use posewarp::timewarp::WorkParams;
use posewarp::{Clip, Form, Layer, LayerConfig, LiveWalk, MorphData, SampleWindow, Schedule};
use rayon::prelude::*;

use crate::load::{self, list};
use crate::output::{self, FnMotion};
use crate::{CliError, Method};

/// Parses `N` comma-separated numbers.
pub fn numbers<const N: usize>(what: &str, s: &str) -> Result<[f32; N], CliError> {
    let v: Vec<f32> = s
        .split(',')
        .map(|x| x.trim().parse::<f32>())
        .collect::<Result<_, _>>()
        .map_err(|_| CliError::usage(format!("{what} takes {N} comma-separated numbers, not {s:?}")))?;
    v.try_into().map_err(|_| CliError::usage(format!("{what} takes {N} comma-separated numbers, not {s:?}")))
}

/// The whole clip at 15 Hz: where the shift and the bands are measured by default.
pub fn whole(clip: &Clip) -> SampleWindow {
    SampleWindow { start: 0.0, end: clip.duration().max(1.0 / 15.0), rate: 15.0 }
}

/// `writeln!` into a String (which cannot fail).
macro_rules! outln {
    ($out:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($arg)*);
    }};
}

/// Writes `text` to stdout; a reader that went away (`| head`) is not an error.
fn print(text: &str) -> Result<(), CliError> {
    use std::io::Write as _;
    match std::io::stdout().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::input(format!("stdout: {e}"))),
        _ => Ok(()),
    }
}

fn lib(e: posewarp::Error) -> CliError {
    CliError::input(e.to_string())
}

/// `info FILE`.
pub fn info(file: &str) -> Result<(), CliError> {
    let mut out = String::new();
    let m = load::motion(file)?;
    let (s, c) = (&m.skeleton, &m.clip);
    outln!(out, "{}", m.name);
    outln!(
        out,
        "  {} bones, {:.3} s, {:.1} frames per second ({} frames)",
        s.bone_count(),
        c.duration(),
        m.rate,
        (c.duration() * m.rate).round() as usize + 1
    );
    if !m.animations.is_empty() {
        outln!(out, "  animations: {}", m.animations.join(", "));
    }
    let window = whole(c);
    if let Ok(md) = MorphData::from_clip(c, window) {
        outln!(
            out,
            "  {} frequency bands over the whole clip at 15 Hz (equalise takes that many gains)",
            md.band_count()
        );
    }
    outln!(out, "  skeleton (bone <- parent):");
    for (b, name) in s.names().iter().enumerate() {
        let parent = s.parents()[b].map_or("-".to_string(), |p| s.names()[p].clone());
        let moves = if c.has_positions(b) { "  (translated)" } else { "" };
        outln!(out, "    {b:3} {name} <- {parent}{moves}");
    }
    let legs = Leg::find(s);
    if legs.is_empty() {
        outln!(out, "  legs: none found by name (thigh/calf/foot, UpLeg/Leg/Foot)");
        return print(&out);
    }
    match feet_for(s, c, &legs) {
        Ok(feet) => {
            let v = feet.root_velocity();
            outln!(
                out,
                "  legs: {} found; root motion {}",
                legs.len(),
                if v == Vec3::ZERO {
                    "from the clip's root".to_string()
                } else {
                    format!("estimated {:.3} per second (in place)", v.length())
                }
            );
            for (l, leg) in legs.iter().enumerate() {
                let spans: Vec<String> =
                    feet.contacts(l).iter().map(|k| format!("{:.2}-{:.2}", k.start, k.end)).collect();
                outln!(out, "    {} planted (s): {}", s.names()[leg.ankle], spans.join(" "));
            }
        }
        Err(e) => outln!(out, "  legs: {} found, contacts: {}", legs.len(), e.message),
    }
    print(&out)
}

fn feet_for(s: &Skeleton, c: &Clip, legs: &[Leg]) -> Result<Feet, CliError> {
    let leg_len = s.offsets()[legs[0].knee].length() + s.offsets()[legs[0].ankle].length();
    Feet::new(s, c, legs, FeetConfig::for_leg_length(leg_len)).map_err(lib)
}

/// What `warp` takes.
pub struct WarpArgs<'a> {
    pub walk: &'a str,
    pub pose: &'a str,
    pub window: Option<&'a str>,
    pub schedule: Option<&'a str>,
    pub method: Method,
    pub weight: f32,
    pub mask: &'a [String],
    pub feet: bool,
    pub rate: Option<f32>,
    pub output: &'a Path,
    pub name: Option<&'a str>,
    pub skeleton_only: bool,
    pub force: bool,
}

/// `warp WALK --pose P ... -o OUT`.
pub fn warp(a: &WarpArgs) -> Result<(), CliError> {
    if !a.weight.is_finite() {
        return Err(CliError::usage("--weight must be a finite number"));
    }
    output::check_new(a.output, a.force)?;
    let walk = load::motion(a.walk)?;
    let (pose_motion, pose) = load::pose(a.pose)?;
    let (s, clip) = (&walk.skeleton, &walk.clip);
    let (pose, mut bone_weights, missing) = load::match_pose(&pose, &pose_motion.skeleton, s)?;
    if !missing.is_empty() {
        eprintln!(
            "posewarp: warning: {} of the walk's {} bones have no bone of that name in the pose and keep the walk's motion: {}",
            missing.len(),
            s.bone_count(),
            missing.join(", ")
        );
    }
    if !a.mask.is_empty() {
        let mut keep = vec![false; s.bone_count()];
        for name in a.mask {
            let b = s.find(name).ok_or_else(|| {
                CliError::input(format!("--mask {name}: no such bone (the walk's: {})", list(s.names())))
            })?;
            keep[b] = true;
        }
        for b in 0..s.bone_count() {
            if let Some(p) = s.parents()[b] {
                keep[b] |= keep[p]; // parents come first
            }
            if !keep[b] {
                bone_weights[b] = 0.0;
            }
        }
    }
    let window = match a.window {
        Some(w) => {
            let [start, end, rate] = numbers::<3>("--window", w)?;
            SampleWindow { start, end, rate }
        }
        None => whole(clip),
    };
    let schedule = match a.schedule {
        Some(sc) => {
            let [walk1, blend1, warp, blend2] = numbers::<4>("--schedule", sc)?;
            let s = Schedule { walk1, blend1, warp, blend2 };
            s.validate_order().map_err(|e| CliError::usage(format!("--schedule: {e}")))?;
            Some(s)
        }
        None => None,
    };
    let form = match a.method {
        Method::Euler => Form::Euler,
        Method::Quat => Form::Quaternion,
    };
    let live = LiveWalk::new(clip).map_err(lib)?;
    let layer = Layer::new(live, &[&pose], LayerConfig { window: Some(window), form }).map_err(lib)?;
    let feet = if a.feet {
        let legs = Leg::find(s);
        if legs.is_empty() {
            return Err(CliError::input(format!(
                "--feet: no legs found by name in {} (thigh/calf/foot, UpLeg/Leg/Foot)",
                walk.name
            )));
        }
        Some(feet_for(s, clip, &legs)?.with_footing(&layer).map_err(lib)?)
    } else {
        None
    };
    let weight_at = |t: f32| a.weight * schedule.map_or(1.0, |s| s.weight(t));
    let n = s.bone_count();
    let motion = FnMotion {
        bones: n,
        f: |t: f32, rot: &mut [Quat], tr: &mut [Option<Vec3>]| {
            let w = weight_at(t);
            layer.evaluate(t, &[w], Some(&bone_weights), rot)?;
            for (b, p) in tr.iter_mut().enumerate() {
                *p = clip.position(b, t)?;
            }
            if let Some(feet) = &feet {
                let mut root = tr[0].unwrap_or(s.offsets()[0]);
                let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
                let mut states = vec![LegState::default(); feet.legs().len()];
                feet.apply_weights(t, &[w], rot, &mut root, &mut scratch, &mut states)?;
                tr[0] = Some(root);
            }
            Ok(())
        },
    };
    let rate = a.rate.unwrap_or(walk.rate);
    let into = walk.gltf.as_ref().filter(|g| !a.skeleton_only && output::same_container(&g.path, a.output));
    if a.name.is_some() && into.is_none() {
        return Err(CliError::usage(
            "--name names the animation added to the walk's own glTF: the walk must come from a glTF file and the output be one of the same kind (.glb or .gltf), without --skeleton-only",
        ));
    }
    let added = match into {
        Some(g) => {
            let name = a.name.map_or_else(|| format!("{} warped", g.animation), str::to_string);
            output::save_into(&g.path, a.output, s, &g.nodes, &motion, clip.duration(), rate, &name, a.force)?;
            format!(", added to {}'s document as \"{name}\"", g.path.display())
        }
        None => {
            output::save(a.output, s, &motion, clip.duration(), rate, a.force)?;
            String::new()
        }
    };
    let warped = bone_weights.iter().filter(|w| **w != 0.0).count();
    say!(
        "wrote {}: {:.2} s at {rate:.1} Hz, {warped} of {n} bones warped{}{added}",
        a.output.display(),
        clip.duration(),
        if feet.is_some() { ", feet on the ground" } else { "" }
    );
    Ok(())
}

/// `jog A B --weight W -o OUT`.
pub fn jog(a: &str, b: &str, weight: f32, out: &Path, force: bool) -> Result<(), CliError> {
    if !(0.0..=1.0).contains(&weight) {
        return Err(CliError::usage("--weight must lie in 0..1"));
    }
    output::check_new(out, force)?;
    let (ma, mb) = (load::motion(a)?, load::motion(b)?);
    if ma.skeleton.bone_count() != mb.skeleton.bone_count() {
        return Err(CliError::input(format!(
            "{a} has {} bones and {b} {}: jog needs one skeleton",
            ma.skeleton.bone_count(),
            mb.skeleton.bone_count()
        )));
    }
    let wa = SampleWindow { rate: 30.0, ..whole(&ma.clip) };
    let wb = SampleWindow { rate: 30.0, ..whole(&mb.clip) };
    let blended = compose::blend(&ma.clip, wa, &mb.clip, wb, weight, &WorkParams::default()).map_err(lib)?;
    output::save(out, &mb.skeleton, &blended, blended.duration(), 30.0, force)?;
    say!("wrote {}: {:.2} s, {weight} of {a} time warped onto {b}", out.display(), blended.duration());
    Ok(())
}

/// `gait CYCLE CYCLE... --speed S -o OUT`: one blended cycle at the speed,
/// the root carried forward at it (the walk's direction of travel).
pub fn gait(cycles: &[String], speed: f32, rate: f32, feet: bool, out: &Path, force: bool) -> Result<(), CliError> {
    let (weights, duration) = gait_bake(cycles, speed, rate, feet, out, force)?;
    let shares: Vec<String> = weights.iter().map(|w| format!("{w:.2}")).collect();
    say!(
        "wrote {}: one cycle of {duration:.3} s at {speed} units/s, weights [{}] (slowest first){}",
        out.display(),
        shares.join(", "),
        if feet { ", feet planted" } else { "" }
    );
    Ok(())
}

/// One blended cycle at `speed` baked into `out` (with the feet pass after
/// the blend when `feet`): its weights and duration.
fn gait_bake(
    cycles: &[String],
    speed: f32,
    rate: f32,
    feet: bool,
    out: &Path,
    force: bool,
) -> Result<(Vec<f32>, f32), CliError> {
    if !speed.is_finite() || speed < 0.0 {
        return Err(CliError::usage("--speed must be a finite number, at least 0"));
    }
    if !(rate.is_finite() && rate > 0.0 && rate <= 1000.0) {
        return Err(CliError::usage("--rate must lie in (0, 1000]"));
    }
    output::check_new(out, force)?;
    let motions = cycles.iter().map(|c| load::motion(c)).collect::<Result<Vec<_>, _>>()?;
    let skeleton = &motions[0].skeleton;
    for (m, name) in motions.iter().zip(cycles).skip(1) {
        if m.skeleton.bone_count() != skeleton.bone_count() {
            return Err(CliError::input(format!(
                "{name} has {} bones and {} {}: a gait needs one skeleton",
                m.skeleton.bone_count(),
                cycles[0],
                skeleton.bone_count()
            )));
        }
    }
    let clips: Vec<&Clip> = motions.iter().map(|m| &m.clip).collect();
    let gait = posewarp::gait::GaitSet::new(skeleton, &clips).map_err(lib)?;
    let mut weights = vec![0.0f32; gait.cycle_count()];
    let natural = gait.weights_for_speed(speed, &mut weights).map_err(lib)?;
    let ahead = gait.direction();
    let wanted = speed / gait.speed(&weights).map_err(lib)?.max(1e-6);
    // outside the cycles' speeds the step quickens (or slows) as the stride
    // lengthens (or shortens): one cycle lasts the blend's over that cadence
    let duration = natural / posewarp::gait::cadence_and_stride(wanted).0;
    let frames = ((duration * rate).round() as usize).max(1) + 1;
    if !(0.25..=4.0).contains(&wanted) {
        say!(
            "the cycles cover {:.2}-{:.2} units/s; cadence and stride reach 0.25-4 times that: {speed} is past it (the feet slide)",
            gait.speeds().next().unwrap_or(0.0),
            gait.speeds().last().unwrap_or(0.0)
        );
    }
    let bones = skeleton.bone_count();
    let (mut ctx, mut rot) = (gait.context(), vec![Quat::IDENTITY; bones]);
    let mut tracks: Vec<posewarp::Track> =
        (0..bones).map(|_| posewarp::Track { rotations: Vec::new(), positions: Vec::new() }).collect();
    let time = |k: usize| (k as f32 / rate).min(duration);
    // with the feet pass: locks carried frame to frame as an engine does,
    // over a cycle of run-in first, so the cycle baked starts with its
    // planted feet where the cycle before left them; its last frame is its
    // first again (one stride on), so the file loops
    let mut locks = feet.then(posewarp::gait::GaitLocks::default);
    let laps = if feet { 2 } else { 1 };
    for lap in 0..laps {
        let keep = lap + 1 == laps;
        for k in 0..frames {
            let t = time(k);
            if feet && k + 1 == frames {
                break; // (the loop's end: the next lap's first frame, or the first frame again)
            }
            let dt = if feet { time(k + 1) - t } else { 0.0 };
            // the blend at the speed, its cadence and stride warped outside the cycles' speeds (#28, 3)
            let frame = posewarp::gait::GaitFrame { phase: t / duration, dt, speed, ahead, style: None };
            let done = gait.frame_in(&frame, &mut ctx, locks.as_mut(), &mut rot).map_err(lib)?;
            if !keep {
                continue;
            }
            for (track, q) in tracks.iter_mut().zip(&rot) {
                track.rotations.push(posewarp::RotationKey { time: t, rotation: *q });
            }
            let root = done.root.unwrap_or(skeleton.offsets()[0]);
            tracks[0].positions.push(posewarp::PositionKey { time: t, position: root + ahead * speed * t });
        }
    }
    if feet {
        // the first frame again, a stride on
        let end = time(frames - 1);
        for track in &mut tracks {
            let first = track.rotations[0].rotation;
            track.rotations.push(posewarp::RotationKey { time: end, rotation: first });
        }
        let first = tracks[0].positions[0].position;
        tracks[0].positions.push(posewarp::PositionKey { time: end, position: first + ahead * speed * end });
    }
    let clip = Clip::new(tracks).map_err(lib)?;
    output::save(out, skeleton, &clip, clip.duration(), rate, force)?;
    Ok((weights, duration))
}

/// `gait CYCLE CYCLE... --sweep LOW,HIGH,N -o DIR`: one baked cycle per
/// speed into `DIR`, and the sweep's table on stdout.
#[allow(clippy::too_many_arguments)]
pub fn gait_sweep(
    cycles: &[String],
    sweep: &str,
    format: &str,
    plot: Option<&Path>,
    rate: f32,
    feet: bool,
    dir: &Path,
    force: bool,
) -> Result<(), CliError> {
    let parts: Vec<&str> = sweep.split(',').collect();
    let bad = || CliError::usage(format!("--sweep takes LOW,HIGH,COUNT (speeds, at least 2 of them): {sweep:?}"));
    let [lo, hi, count] = parts[..] else { return Err(bad()) };
    let (lo, hi): (f32, f32) = (lo.trim().parse().map_err(|_| bad())?, hi.trim().parse().map_err(|_| bad())?);
    let count: usize = count.trim().parse().map_err(|_| bad())?;
    if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && hi > lo && (2..=1000).contains(&count)) {
        return Err(bad());
    }
    if !["bvh", "glb", "gltf"].contains(&format) {
        return Err(CliError::usage(format!("--format takes bvh, glb or gltf, not {format:?}")));
    }
    std::fs::create_dir_all(dir).map_err(|e| CliError::input(format!("cannot make {}: {e}", dir.display())))?;
    if let Some(p) = plot {
        // refused before any work (the extension, an existing file)
        crate::plot::check_figure(p, force)?;
    }
    let (mut strides, mut durations) = (Vec::with_capacity(count), Vec::with_capacity(count));
    println!("| speed | weights (slowest first) | cycle (s) | stride | file |");
    println!("|---|---|---|---|---|");
    for k in 0..count {
        let speed = lo + (hi - lo) * k as f32 / (count - 1) as f32;
        let out = dir.join(format!("gait_{speed:.3}.{format}"));
        let (weights, duration) = gait_bake(cycles, speed, rate, feet, &out, force)?;
        strides.push((speed, speed * duration));
        durations.push((speed, duration));
        let shares: Vec<String> = weights.iter().map(|w| format!("{w:.2}")).collect();
        println!(
            "| {speed:.3} | {} | {duration:.3} | {:.3} | {} |",
            shares.join(", "),
            speed * duration,
            out.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned())
        );
    }
    if let Some(p) = plot {
        crate::plot::save_lines(
            p,
            "gait: stride and cycle against speed",
            "speed (units/s)",
            "stride (units), cycle (s)",
            vec![("stride".into(), strides), ("cycle".into(), durations)],
            force,
        )?;
        say!("wrote {}", p.display());
    }
    Ok(())
}

/// `equalise CLIP --gains ... -o OUT`.
pub fn equalise(clip: &str, gains: &[f32], out: &Path, force: bool) -> Result<(), CliError> {
    output::check_new(out, force)?;
    let m = load::motion(clip)?;
    let eq = equalise_clip(&m.clip, whole(&m.clip), gains).map_err(lib)?;
    output::save(out, &m.skeleton, &eq, eq.duration(), m.rate, force)?;
    say!("wrote {}: {} bands scaled by {gains:?}", out.display(), gains.len());
    Ok(())
}

/// What `crowd` takes.
pub struct CrowdArgs<'a> {
    pub clip: &'a str,
    pub variants: usize,
    pub seed: u64,
    pub gain_range: &'a str,
    pub poses: &'a [String],
    pub format: &'a str,
    pub threads: Option<usize>,
    pub output: &'a Path,
    pub force: bool,
}

/// SplitMix64: a small, fixed generator, so a seed gives the same crowd on
/// every machine and version.
pub struct Rng(u64);

impl Rng {
    /// Variant `k` of seed `seed`: each variant draws from its own stream.
    pub fn new(seed: u64, k: u64) -> Rng {
        let mut r = Rng(seed ^ 0x9E37_79B9_7F4A_7C15u64.wrapping_mul(k + 1));
        r.next();
        r
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * ((self.next() >> 40) as f32 / (1u64 << 24) as f32)
    }
}

/// Most variants one crowd writes.
pub const MAX_VARIANTS: usize = 100_000;

/// Most keys (variants x frames x bones) one crowd writes, checked before
/// any work: about 40 GB of BVH text (docs/LIMITS.md).
pub const MAX_CROWD_KEYS: usize = 1 << 30;

/// `crowd CLIP --variants N --seed S ... -o DIR`.
pub fn crowd(a: &CrowdArgs) -> Result<(), CliError> {
    if a.variants == 0 || a.variants > MAX_VARIANTS {
        return Err(CliError::usage(format!("--variants takes 1 to {MAX_VARIANTS}")));
    }
    if !matches!(a.format, "bvh" | "glb" | "gltf") {
        return Err(CliError::usage("--format takes bvh, glb or gltf"));
    }
    let [lo, hi] = numbers::<2>("--gain-range", a.gain_range)?;
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return Err(CliError::usage("--gain-range takes LO,HI with LO <= HI"));
    }
    let m = load::motion(a.clip)?;
    let (s, clip) = (&m.skeleton, &m.clip);
    let window = whole(clip);
    let md = MorphData::from_clip(clip, window).map_err(lib)?;
    let bands = md.band_count();
    if bands == 0 {
        return Err(CliError::input(format!("{}: too short to filter (15 Hz over {:.2} s)", m.name, clip.duration())));
    }
    let frames = SampleWindow { start: 0.0, end: clip.duration(), rate: m.rate }.validate().map_err(lib)?;
    let per_variant = frames.saturating_mul(s.bone_count());
    if a.variants.saturating_mul(per_variant) > MAX_CROWD_KEYS {
        return Err(CliError::usage(format!(
            "{} variants of {} ({frames} frames x {} bones each) exceed the crowd's {MAX_CROWD_KEYS} keys: at most {} variants of this clip",
            a.variants,
            m.name,
            s.bone_count(),
            MAX_CROWD_KEYS / per_variant.max(1)
        )));
    }
    let mut poses = Vec::new();
    for p in a.poses {
        let (pm, pc) = load::pose(p)?;
        let (pc, _, missing) = load::match_pose(&pc, &pm.skeleton, s)?;
        if !missing.is_empty() {
            eprintln!("posewarp: warning: pose {p}: no match for {}", list(&missing));
        }
        poses.push(pc);
    }
    std::fs::create_dir_all(a.output)
        .map_err(|e| CliError::input(format!("{}: cannot make the folder: {e}", a.output.display())))?;
    let name = |k: usize| a.output.join(format!("variant_{k:05}.{}", a.format));
    let clash = if a.force { None } else { (0..a.variants).find(|&k| name(k).exists()) };
    if let Some(k) = clash {
        return Err(CliError::input(format!("{} exists: give --force to overwrite", name(k).display())));
    }
    let live = LiveWalk::new(clip).map_err(lib)?;
    let layer = if poses.is_empty() {
        None
    } else {
        let refs: Vec<&Clip> = poses.iter().collect();
        Some(Layer::new(live, &refs, LayerConfig { window: Some(window), form: Form::Euler }).map_err(lib)?)
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .build()
        .map_err(|e| CliError::input(format!("cannot start the worker threads: {e}")))?;
    let bar = ProgressBar::with_draw_target(Some(a.variants as u64), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} variants, {elapsed} ({eta} left)")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let done = AtomicUsize::new(0);
    let started = Instant::now();
    let n = s.bone_count();
    let results: Vec<Result<(), CliError>> = pool.install(|| {
        (0..a.variants)
            .into_par_iter()
            .map(|k| {
                let mut rng = Rng::new(a.seed, k as u64);
                let gains: Vec<f32> = (0..bands).map(|_| rng.uniform(lo, hi)).collect();
                let weights: Vec<f32> = poses.iter().map(|_| rng.uniform(0.0, 1.0)).collect();
                let eq = md.bake_equalised(&gains).map_err(lib)?;
                // the layer at every frame time in one batch call (each frame
                // the single call's, bit for bit; a time the writer asks that
                // is not one of these is evaluated alone)
                let times: Vec<f32> = (0..frames + 2).map(|f| f as f32 / m.rate).collect();
                let batch: Option<Vec<Quat>> = match &layer {
                    Some(layer) => {
                        let all: Vec<f32> = times.iter().flat_map(|_| weights.iter().copied()).collect();
                        let mut out = vec![Quat::IDENTITY; times.len() * n];
                        layer.evaluate_batch(&times, &all, None, &mut out, n).map_err(lib)?;
                        Some(out)
                    }
                    None => None,
                };
                let motion = FnMotion {
                    bones: n,
                    f: |t: f32, rot: &mut [Quat], tr: &mut [Option<Vec3>]| {
                        eq.rotations(t, rot)?;
                        if let Some(layer) = &layer {
                            // the pose shift, measured on the walk, on top of the equalised walk
                            let mut walk = vec![Quat::IDENTITY; n];
                            let mut warped = vec![Quat::IDENTITY; n];
                            clip.rotations(t, &mut walk)?;
                            let k = (t * m.rate).round() as usize;
                            match &batch {
                                Some(b) if times.get(k).is_some_and(|x| x.to_bits() == t.to_bits()) => {
                                    warped.copy_from_slice(&b[k * n..(k + 1) * n]);
                                }
                                _ => layer.evaluate(t, &weights, None, &mut warped)?,
                            }
                            for b in 0..n {
                                rot[b] = (rot[b] * (walk[b].inverse() * warped[b])).normalize();
                            }
                        }
                        for (b, p) in tr.iter_mut().enumerate() {
                            *p = clip.position(b, t)?;
                        }
                        Ok(())
                    },
                };
                output::save(&name(k), s, &motion, clip.duration(), m.rate, true)?;
                done.fetch_add(1, Ordering::Relaxed);
                bar.inc(1);
                Ok(())
            })
            .collect()
    });
    bar.finish_and_clear();
    if let Some(Err(e)) = results.into_iter().find(Result::is_err) {
        return Err(e);
    }
    let secs = started.elapsed().as_secs_f32();
    say!(
        "wrote {} variants of {} to {} in {secs:.2} s on {} threads ({bands} band gains in {lo}..{hi}{}; seed {})",
        done.load(Ordering::Relaxed),
        m.name,
        a.output.display(),
        pool.current_num_threads(),
        if poses.is_empty() { String::new() } else { format!(", {} pose weights in 0..1", poses.len()) },
        a.seed
    );
    Ok(())
}
