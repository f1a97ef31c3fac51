//! `plot`: the thesis's kinds of figure, drawn with plotters to PNG or SVG.
//!
//! - with `--pose`: one Euler channel of a bone over the walk, the warped
//!   walk, and the pose's level (thesis figures 7.9, 7.10);
//! - with `--bands`: the signal and its frequency bands (6.4);
//! - with `--timewarp OTHER`: the time-warp path of OTHER against the file
//!   on the grid of their samples, with the diagonal (6.5);
//! - otherwise: the channel of the walk.
//!
//! The text is drawn in a font embedded in the binary (DejaVu Sans cut to
//! Latin-1 and common punctuation), so a figure needs no system font and
//! looks the same wherever the binary runs.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use posewarp::timewarp::{self, WorkParams};
use posewarp::{Channel, MorphData, SampleWindow, Schedule, WarpConfig, Warping};

use crate::commands::whole;
use crate::load;
use crate::output::check_new;
use crate::{ChannelArg, CliError};

/// The curves' colours, in order: walk, warped walk, pose level, then bands.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// The figures' font: DejaVu Sans (free: the Bitstream Vera license, DejaVu's
/// changes public domain; `cli/assets/DejaVuSans-LICENSE.txt`) cut to
/// Latin-1, general punctuation and a few signs by `tools/font_subset.sh`
/// (28 KB). Characters outside it are drawn as nothing.
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans-subset.ttf");

/// What `plot` takes.
pub struct PlotArgs<'a> {
    pub file: &'a str,
    pub bone: Option<&'a str>,
    pub channel: ChannelArg,
    pub pose: Option<&'a str>,
    pub bands: bool,
    pub timewarp: Option<&'a str>,
    pub output: &'a Path,
    pub force: bool,
}

/// A named curve.
struct Curve {
    label: String,
    points: Vec<(f32, f32)>,
    dashed: bool,
}

/// A figure: title, axes and curves.
struct Figure {
    title: String,
    x: String,
    y: String,
    curves: Vec<Curve>,
}

fn channel(c: ChannelArg) -> (Channel, &'static str) {
    match c {
        ChannelArg::Pitch => (Channel::Pitch, "pitch"),
        ChannelArg::Heading => (Channel::Heading, "heading"),
        ChannelArg::Bank => (Channel::Bank, "bank"),
    }
}

/// `plot FILE ... -o FIG.png|svg`.
pub fn plot(a: &PlotArgs) -> Result<(), CliError> {
    let ext = check_figure(a.output, a.force)?;
    let m = load::motion(a.file)?;
    let (ch, ch_name) = channel(a.channel);
    let window = SampleWindow { rate: 30.0, ..whole(&m.clip) };
    let source = MorphData::from_clip(&m.clip, window).map_err(|e| CliError::input(e.to_string()))?;
    let bone = match a.bone {
        Some(name) => m.skeleton.find(name).ok_or_else(|| {
            CliError::input(format!("--bone {name}: no such bone (the file's: {})", load::list(m.skeleton.names())))
        })?,
        None => most_moving(&source, ch),
    };
    let bone_name = m.skeleton.names()[bone].clone();
    let times: Vec<f32> = (0..source.sample_count()).map(|k| window.time_of(k)).collect();
    let series = |v: &[f32]| times.iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
    let walk_curve = Curve {
        label: format!("walk ({})", m.name),
        points: series(source.signals().channel(bone, ch)),
        dashed: false,
    };
    let figure = if let Some(other) = a.timewarp {
        let o = load::motion(other)?;
        if o.skeleton.bone_count() != m.skeleton.bone_count() {
            return Err(CliError::input(format!("{other}: another skeleton than {}'s", a.file)));
        }
        let ow = SampleWindow { rate: 15.0, ..whole(&o.clip) };
        let target = MorphData::from_clip(&m.clip, SampleWindow { rate: 15.0, ..window })
            .map_err(|e| CliError::input(e.to_string()))?;
        let src = MorphData::from_clip(&o.clip, ow).map_err(|e| CliError::input(e.to_string()))?;
        let tw = timewarp::warp(
            target.signals().channel(bone, ch),
            src.signals().channel(bone, ch),
            1.0 / 15.0,
            &WorkParams::default(),
        )
        .map_err(|e| CliError::input(e.to_string()))?;
        let (n, k) = (target.sample_count() as f32 - 1.0, src.sample_count() as f32 - 1.0);
        Figure {
            title: format!("time warp of {other} onto {}: {bone_name} {ch_name}", m.name),
            x: format!("{} sample (15 Hz)", m.name),
            y: format!("{other} sample (15 Hz)"),
            curves: vec![
                Curve {
                    label: "warp path".into(),
                    points: tw.path.iter().map(|&(i, j)| (i as f32, j as f32)).collect(),
                    dashed: false,
                },
                Curve { label: "no warp (diagonal)".into(), points: vec![(0.0, 0.0), (n, k)], dashed: true },
            ],
        }
    } else if a.bands {
        let bands = source.band_count();
        if bands == 0 {
            return Err(CliError::input(format!("{}: too short for its bands", m.name)));
        }
        let mut curves = vec![Curve { label: "signal".into(), ..walk_curve }];
        for k in 0..bands.min(PALETTE.len() - 1) {
            let v = source.band_signal(bone, k, ch).map_err(|e| CliError::input(e.to_string()))?;
            curves.push(Curve {
                label: format!("band {k}{}", if k == 0 { " (highest)" } else { "" }),
                points: series(v),
                dashed: false,
            });
        }
        Figure {
            title: format!("frequency bands of {bone_name} {ch_name} ({})", m.name),
            x: "time (s)".into(),
            y: format!("{ch_name} (rad)"),
            curves,
        }
    } else if let Some(p) = a.pose {
        let (pm, pose) = load::pose(p)?;
        let (pose, _, _) = load::match_pose(&pose, &pm.skeleton, &m.skeleton)?;
        let schedule = Schedule { walk1: window.start, blend1: window.start, warp: window.end, blend2: window.end };
        let warp = Warping::new(&m.clip, &pose, WarpConfig { window, schedule, ..WarpConfig::default() })
            .map_err(|e| CliError::input(e.to_string()))?;
        let level = warp.pose_eulers()[bone];
        let level = match ch {
            Channel::Pitch => level.pitch,
            Channel::Heading => level.heading,
            Channel::Bank => level.bank,
        };
        Figure {
            title: format!("{bone_name} {ch_name}: the walk warped to oscillate about the pose (7.4)"),
            x: "time (s)".into(),
            y: format!("{ch_name} (rad)"),
            curves: vec![
                walk_curve,
                Curve {
                    label: format!("warped walk ({p})"),
                    points: series(warp.result().signals().channel(bone, ch)),
                    dashed: false,
                },
                Curve {
                    label: "pose".into(),
                    points: vec![(times[0], level), (*times.last().unwrap_or(&0.0), level)],
                    dashed: true,
                },
            ],
        }
    } else {
        Figure {
            title: format!("{bone_name} {ch_name} ({})", m.name),
            x: "time (s)".into(),
            y: format!("{ch_name} (rad)"),
            curves: vec![walk_curve],
        }
    };
    write_figure(a.output, &ext, &figure)?;
    say!("wrote {}: {} ({} curves)", a.output.display(), figure.title, figure.curves.len());
    Ok(())
}

/// Line curves (label, points) drawn into `path` (.png or .svg), through a
/// temporary beside it renamed over it when whole.
pub fn save_lines(
    path: &Path,
    title: &str,
    x: &str,
    y: &str,
    curves: Vec<(String, Vec<(f32, f32)>)>,
    force: bool,
) -> Result<(), CliError> {
    let ext = check_figure(path, force)?;
    let figure = Figure {
        title: title.into(),
        x: x.into(),
        y: y.into(),
        curves: curves.into_iter().map(|(label, points)| Curve { label, points, dashed: false }).collect(),
    };
    write_figure(path, &ext, &figure)
}

/// A figure's path checked before any work: it ends in .png or .svg (the
/// extension returned, lower case) and is new unless `force`.
pub fn check_figure(path: &Path, force: bool) -> Result<String, CliError> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    if ext != "png" && ext != "svg" {
        return Err(CliError::usage(format!("{}: the figure must end in .png or .svg", path.display())));
    }
    check_new(path, force)?;
    Ok(ext)
}

/// Draws `figure` into `path` (1200 x 675; `ext` png or svg) through a
/// temporary beside it, renamed over it when whole.
fn write_figure(path: &Path, ext: &str, figure: &Figure) -> Result<(), CliError> {
    register_font()?;
    let size = (1200, 675);
    let mut failed = None;
    posewarp::io::atomic::replace_file(path, |_, temp| {
        let drawn = if ext == "svg" {
            draw(SVGBackend::new(temp, size).into_drawing_area(), figure)
        } else {
            draw(BitMapBackend::new(temp, size).into_drawing_area(), figure)
        };
        drawn.map_err(|e| std::io::Error::other(failed.insert(e).clone()))
    })
    .map_err(|e| CliError::input(e.to_string()))
}

/// The bone whose `ch` ranges widest.
fn most_moving(m: &MorphData, ch: Channel) -> usize {
    let range = |b: usize| {
        let v = m.signals().channel(b, ch);
        v.iter().copied().fold(f32::NEG_INFINITY, f32::max) - v.iter().copied().fold(f32::INFINITY, f32::min)
    };
    (0..m.bone_count()).max_by(|&a, &b| range(a).total_cmp(&range(b))).unwrap_or(0)
}

/// A tick's label: two decimals at most, and no "-0".
fn tick(v: f32) -> String {
    let s = format!("{:.2}", if v.abs() < 5e-3 { 0.0 } else { v });
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

fn register_font() -> Result<(), CliError> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok { Ok(()) } else { Err(CliError::input("the embedded font could not be read")) }
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, f: &Figure) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let all = f.curves.iter().flat_map(|c| c.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f32::INFINITY, f32::NEG_INFINITY, f32::INFINITY, f32::NEG_INFINITY);
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !(x0.is_finite() && y0.is_finite()) {
        return Err("nothing to draw".into());
    }
    let pad = ((y1 - y0) * 0.08).max(1e-3);
    let (x1, y0, y1) = (x1.max(x0 + 1e-3), y0 - pad, y1 + pad);
    let mut chart = ChartBuilder::on(&root)
        .caption(&f.title, ("sans-serif", 26))
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&f.x)
        .y_desc(&f.y)
        .label_style(("sans-serif", 16))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    for (i, c) in f.curves.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let style = color.stroke_width(3);
        let anno = if c.dashed {
            chart.draw_series(DashedLineSeries::new(c.points.iter().copied(), 12, 8, style)).map_err(e)?
        } else {
            chart.draw_series(LineSeries::new(c.points.iter().copied(), style)).map_err(e)?
        };
        anno.label(c.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3)));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 16))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_font_draws_text_without_any_system_font() {
        // (no font file is read: the figure's text is the binary's own)
        register_font().unwrap();
        let (w, h) = (240u32, 60u32);
        let mut buf = vec![255u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            root.draw(&Text::new("thigh_l pitch 0.5 µs ×2 °", (4, 20), ("sans-serif", 18).into_font().color(&BLACK)))
                .unwrap();
            root.present().unwrap();
        }
        let inked = buf.chunks(3).filter(|p| p[0] < 128).count();
        assert!(inked > 300, "{inked} pixels of text drawn");
    }
}
