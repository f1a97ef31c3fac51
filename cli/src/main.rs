//! `posewarp`: the library on the command line, for the people who make
//! motion in files. Exit codes: 0 done, 1 bad input (a file that cannot be
//! read, a pose that matches nothing, an output that exists), 2 bad usage.

/// A line on stdout. A closed stdout (`posewarp ... | head`) is not an
/// error and never a panic: the files are written; what is said is lost.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($t)*);
    }};
}

mod commands;
mod load;
mod output;
mod plot;
mod qa;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

/// A failure with its exit code: 1 bad input, 2 bad usage.
#[derive(Debug)]
pub struct CliError {
    /// The exit code.
    pub code: u8,
    /// What to print.
    pub message: String,
}

impl CliError {
    /// Bad input (exit 1).
    pub fn input(message: impl Into<String>) -> Self {
        CliError { code: 1, message: message.into() }
    }
    /// Bad usage (exit 2).
    pub fn usage(message: impl Into<String>) -> Self {
        CliError { code: 2, message: message.into() }
    }
}

const AFTER_HELP: &str = "\
Motion is a BVH file, a glTF file (.gltf or .glb, FILE#ANIMATION for one of several),
or builtin:NAME (walk, run, and the poses stoop, crouch, arms_raised, sad, enthusiastic).
A pose is builtin:NAME, FILE@SECONDS or FILE.bvh#FRAME.

First commands:
  posewarp info /usr/share/assimp/models/BVH/01_01.bvh
  posewarp warp builtin:walk --pose builtin:crouch --feet -o crouch.glb
  posewarp warp 01_01.bvh --pose 01_03.bvh@10.0 -o warped.bvh
  posewarp plot builtin:walk --pose builtin:stoop --bone thigh_l --channel pitch -o pitch.png
  posewarp crowd builtin:walk --variants 200 --seed 7 -o crowd/

Exit codes: 0 done, 1 bad input (files, poses, existing outputs), 2 bad usage.";

#[derive(Parser)]
#[command(name = "posewarp", version, about = "Pose warping (Maloney 2007) on motion files", after_help = AFTER_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// How the warp shifts the walk.
#[derive(Clone, Copy, ValueEnum)]
pub enum Method {
    /// Thesis 7.4: shift the Euler signals (the default).
    Euler,
    /// Thesis 7.5: one quaternion delta per bone.
    Quat,
}

/// A channel of a bone's Euler signal.
#[derive(Clone, Copy, ValueEnum)]
pub enum ChannelArg {
    /// About x.
    Pitch,
    /// About y.
    Heading,
    /// About z.
    Bank,
}

#[derive(Subcommand)]
enum Command {
    /// The skeleton, clips, duration, rate and foot contacts of a file.
    Info {
        /// Motion to describe.
        file: String,
    },
    /// The pose warp: the walk shifted to oscillate about a pose (thesis 7.4).
    ///
    /// The pose may come from another file with another skeleton: bones are
    /// matched by name; bones of the walk the pose lacks keep the walk's own
    /// motion (and are listed); a pose that matches no bone is an error.
    Warp {
        /// The walk (any cyclic motion).
        walk: String,
        /// The pose: builtin:NAME, FILE@SECONDS or FILE.bvh#FRAME.
        #[arg(long)]
        pose: String,
        /// Where the shift is measured: START,END,HZ (default: the whole walk at 15 Hz).
        #[arg(long, value_name = "S,E,HZ")]
        window: Option<String>,
        /// Blend in and out: walk until A, ramp to full by B, warp until C, walk again at D (seconds).
        #[arg(long, value_name = "A,B,C,D")]
        schedule: Option<String>,
        /// Euler shift (7.4, the default) or quaternion delta (7.5).
        #[arg(long, value_enum, default_value = "euler")]
        method: Method,
        /// How much of the warp: 0 the walk, 1 the warp, above 1 exaggerates, below 0 inverts.
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
        weight: f32,
        /// Warp only these bones and the bones below them.
        #[arg(long, num_args = 1.., value_name = "BONE")]
        mask: Vec<String>,
        /// Keep the feet on the ground (contacts from the walk, pelvis drop, leg IK).
        #[arg(long)]
        feet: bool,
        /// Output frames per second (default: the walk's).
        #[arg(long)]
        rate: Option<f32>,
        /// Output: .bvh, .glb or .gltf. A walk from a glTF file written to the
        /// same container goes back into that file's document: its meshes,
        /// materials, skins and animations kept, the warp added as a new
        /// animation (see --name).
        #[arg(short, long)]
        output: PathBuf,
        /// The new animation's name in the user's glTF (default: the walk's animation's, with " warped").
        #[arg(long)]
        name: Option<String>,
        /// Write the skeleton and the warp alone (a fresh document), not into the walk's glTF.
        #[arg(long)]
        skeleton_only: bool,
        /// Overwrite an existing output.
        #[arg(long)]
        force: bool,
    },
    /// Two motions aligned by a time warp and blended (thesis 6.5, 7.2: walk + run = jog).
    Jog {
        /// The first motion (weight 1).
        a: String,
        /// The second motion (weight 0), whose timing the result starts from.
        b: String,
        /// 0 is B, 1 is A.
        #[arg(long, default_value_t = 0.5)]
        weight: f32,
        /// Output: .bvh, .glb or .gltf.
        #[arg(short, long)]
        output: PathBuf,
        /// Overwrite an existing output.
        #[arg(long)]
        force: bool,
    },
    /// Live gait blending baked: two or more cycles (a walk, a run) aligned
    /// in step, one blended cycle at a speed, the body moving at that speed.
    Gait {
        /// The cycles (at least two, one skeleton), any order: slowest first after.
        #[arg(required = true, num_args = 2..)]
        cycles: Vec<String>,
        /// The speed (skeleton units a second: metres for the built-in clips).
        #[arg(long, allow_hyphen_values = true, required_unless_present = "sweep", conflicts_with = "sweep")]
        speed: Option<f32>,
        /// A sweep instead: LOW,HIGH,COUNT speeds, one file each in the folder
        /// -o names (gait_SPEED.EXT, EXT from --format), and a table of speed,
        /// weights, cycle and stride on stdout.
        #[arg(long, value_name = "LOW,HIGH,N")]
        sweep: Option<String>,
        /// The sweep's file format: bvh, glb or gltf.
        #[arg(long, default_value = "bvh")]
        format: String,
        /// With --sweep: a figure of speed against stride and cycle (.png or .svg).
        #[arg(long)]
        plot: Option<PathBuf>,
        /// Frames per second of the output.
        #[arg(long, default_value_t = 30.0)]
        rate: f32,
        /// The feet pass after the blend: planted feet held where they land
        /// while the character travels at the speed (the cycle baked after a
        /// cycle of run-in, so it loops with its feet planted).
        #[arg(long)]
        feet: bool,
        /// Output: .bvh, .glb or .gltf.
        #[arg(short, long)]
        output: PathBuf,
        /// Overwrite an existing output.
        #[arg(long)]
        force: bool,
    },
    /// The motion equaliser (thesis 6.4): each frequency band scaled by its gain.
    Equalise {
        /// Motion to filter.
        clip: String,
        /// One gain per band, highest frequency first (`info` prints the band count).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, required = true)]
        gains: Vec<f32>,
        /// Output: .bvh, .glb or .gltf.
        #[arg(short, long)]
        output: PathBuf,
        /// Overwrite an existing output.
        #[arg(long)]
        force: bool,
    },
    /// N variants of one motion with random band gains (and pose weights),
    /// deterministic by seed, over the machine's cores (thesis 7.6).
    Crowd {
        /// Motion to vary.
        clip: String,
        /// How many variants.
        #[arg(long)]
        variants: usize,
        /// The seed: the same seed gives the same files.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Each band's gain is drawn from LO,HI.
        #[arg(long, value_name = "LO,HI", default_value = "0.6,1.4")]
        gain_range: String,
        /// Poses each variant leans towards, with a random weight in 0..1 each.
        #[arg(long, num_args = 1..)]
        poses: Vec<String>,
        /// Files to write: bvh, glb or gltf.
        #[arg(long, default_value = "bvh")]
        format: String,
        /// Worker threads (default: every core; at most 256).
        #[arg(long, value_parser = clap::value_parser!(u16).range(1..=256))]
        threads: Option<u16>,
        /// Output folder (made if missing).
        #[arg(short, long)]
        output: PathBuf,
        /// Overwrite existing files in the folder.
        #[arg(long)]
        force: bool,
    },
    /// The live layer measured over the quality corpus (docs/QUALITY.md):
    /// spikes, non-unit outputs, weight 0 against the keys, weight 1
    /// against the warp.
    Qa {
        /// Cases per corpus clip.
        #[arg(long, default_value_t = 12)]
        cases: usize,
        /// Seed of the cases.
        #[arg(long, default_value_t = 24)]
        seed: u64,
        /// Also write the table, with its preamble, to this Markdown file.
        #[arg(long)]
        markdown: Option<PathBuf>,
        /// Exit 1 on any spike or non-unit output.
        #[arg(long)]
        gate: bool,
    },
    /// A figure: a channel of the walk, the warped walk and the pose's level
    /// (7.9, 7.10); or the signal's frequency bands (6.4); or the time-warp
    /// path against another motion on its grid (6.5).
    Plot {
        /// Motion to plot.
        file: String,
        /// The bone (default: the first one that moves most).
        #[arg(long)]
        bone: Option<String>,
        /// The Euler channel.
        #[arg(long, value_enum, default_value = "pitch")]
        channel: ChannelArg,
        /// Warp towards this pose and draw the warped walk and the pose's level.
        #[arg(long)]
        pose: Option<String>,
        /// Draw the signal's frequency bands instead.
        #[arg(long, conflicts_with_all = ["pose", "timewarp"])]
        bands: bool,
        /// Draw the time-warp path of this motion against the file, on its grid.
        #[arg(long, conflicts_with = "pose")]
        timewarp: Option<String>,
        /// Output: .png or .svg.
        #[arg(short, long)]
        output: PathBuf,
        /// Overwrite an existing output.
        #[arg(long)]
        force: bool,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    let r = match cli.command {
        Command::Info { file } => commands::info(&file),
        Command::Warp {
            walk,
            pose,
            window,
            schedule,
            method,
            weight,
            mask,
            feet,
            rate,
            output,
            name,
            skeleton_only,
            force,
        } => commands::warp(&commands::WarpArgs {
            walk: &walk,
            pose: &pose,
            window: window.as_deref(),
            schedule: schedule.as_deref(),
            method,
            weight,
            mask: &mask,
            feet,
            rate,
            output: &output,
            name: name.as_deref(),
            skeleton_only,
            force,
        }),
        Command::Qa { cases, seed, markdown, gate } => qa::qa(cases, seed, markdown.as_deref(), gate),
        Command::Jog { a, b, weight, output, force } => commands::jog(&a, &b, weight, &output, force),
        Command::Gait { cycles, speed, sweep, format, plot, rate, feet, output, force } => match (speed, sweep) {
            (Some(_), _) if plot.is_some() => Err(CliError::usage("--plot goes with --sweep (a figure of the sweep)")),
            (Some(speed), _) => commands::gait(&cycles, speed, rate, feet, &output, force),
            (None, Some(sweep)) => {
                commands::gait_sweep(&cycles, &sweep, &format, plot.as_deref(), rate, feet, &output, force)
            }
            (None, None) => Err(CliError::usage("gait needs --speed or --sweep")),
        },
        Command::Equalise { clip, gains, output, force } => commands::equalise(&clip, &gains, &output, force),
        Command::Crowd { clip, variants, seed, gain_range, poses, format, threads, output, force } => {
            commands::crowd(&commands::CrowdArgs {
                clip: &clip,
                variants,
                seed,
                gain_range: &gain_range,
                poses: &poses,
                format: &format,
                threads: threads.map(usize::from),
                output: &output,
                force,
            })
        }
        Command::Plot { file, bone, channel, pose, bands, timewarp, output, force } => plot::plot(&plot::PlotArgs {
            file: &file,
            bone: bone.as_deref(),
            channel,
            pose: pose.as_deref(),
            bands,
            timewarp: timewarp.as_deref(),
            output: &output,
            force,
        }),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("posewarp: error: {}", e.message);
            ExitCode::from(e.code)
        }
    }
}
