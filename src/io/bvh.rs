//! BVH (Biovision hierarchy) import and export.
//!
//! Import reads HIERARCHY (ROOT, JOINT, End Site, OFFSET, CHANNELS of any
//! count and order) and MOTION (Frames, Frame Time, one value per channel per
//! frame) in one pass over the bytes, without building a token list. Rotations
//! are composed in the file's channel order (`Zrotation Xrotation Yrotation`
//! gives `Rz * Rx * Ry`), degrees to radians. Position channels on any joint
//! become position keys; components a joint has no channel for keep its OFFSET.
//!
//! Export writes any [`Motion`] (a clip, a finished warp, a layer) baked at a chosen
//! rate, with `Xposition Yposition Zposition` on bones that have translation
//! keys and `Zrotation Xrotation Yrotation` on every bone.

use std::fmt::Write as _;
use std::path::Path;

use glam::{EulerRot, Quat, Vec3};

use super::atomic;
use crate::clip::{Clip, MAX_BONES, MAX_KEYS_PER_TRACK, PositionKey, RotationKey, Track};
use crate::error::try_vec;
use crate::error::{Error, Result};
use crate::motion::{Motion, export_frames};
use crate::skeleton::Skeleton;

/// Most frames a BVH file may hold (the clip's per-track key limit).
pub const MAX_FRAMES: usize = MAX_KEYS_PER_TRACK;

/// One BVH channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BvhChannel {
    /// Translation along x.
    Xposition,
    /// Translation along y.
    Yposition,
    /// Translation along z.
    Zposition,
    /// Rotation about x, in degrees.
    Xrotation,
    /// Rotation about y, in degrees.
    Yrotation,
    /// Rotation about z, in degrees.
    Zrotation,
}

impl BvhChannel {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "Xposition" => Self::Xposition,
            "Yposition" => Self::Yposition,
            "Zposition" => Self::Zposition,
            "Xrotation" => Self::Xrotation,
            "Yrotation" => Self::Yrotation,
            "Zrotation" => Self::Zrotation,
            _ => return None,
        })
    }
}

/// An `End Site`: the tip of a chain (kept on the [`Skeleton`]).
pub use crate::skeleton::EndSite;

/// A loaded BVH file.
#[derive(Debug, Clone, PartialEq)]
pub struct Bvh {
    /// Joints (ROOT and JOINT, in file order), parents, offsets.
    pub skeleton: Skeleton,
    /// One rotation key per frame per joint; position keys where the file has position channels.
    pub clip: Clip,
    /// Seconds per frame.
    pub frame_time: f32,
    /// Number of frames.
    pub frames: usize,
    /// Each joint's channels, in file order.
    pub channels: Vec<Vec<BvhChannel>>,
    /// Whole frames found after the `Frames:` count, which were not read.
    pub ignored_frames: usize,
}

struct Lexer<'a> {
    data: &'a [u8],
    pos: usize,
    line: usize,
    file: &'a str,
}

impl<'a> Lexer<'a> {
    fn err(&self, line: usize, message: impl Into<String>) -> Error {
        Error::Parse { file: self.file.to_string(), at: format!("line {line}"), message: message.into() }
    }

    /// The next whitespace-separated token and its line, or `None` at the end.
    fn next(&mut self) -> Option<(&'a [u8], usize)> {
        while self.pos < self.data.len() && self.data[self.pos].is_ascii_whitespace() {
            if self.data[self.pos] == b'\n' {
                self.line += 1;
            }
            self.pos += 1;
        }
        if self.pos >= self.data.len() {
            return None;
        }
        let start = self.pos;
        while self.pos < self.data.len() && !self.data[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        Some((&self.data[start..self.pos], self.line))
    }

    fn word(&mut self, what: &str) -> Result<(&'a str, usize)> {
        let line = self.line;
        let (tok, line) =
            self.next().ok_or_else(|| self.err(line, format!("the file ends where {what} was expected")))?;
        let s = std::str::from_utf8(tok).map_err(|_| self.err(line, format!("{what} is not text")))?;
        Ok((s, line))
    }

    /// The rest of the current line, trimmed, as a joint name (which may
    /// hold spaces: `JOINT Left Arm`), and whether it ended with the block's
    /// `{` (some writers put it on the name's line).
    fn name(&mut self) -> Result<(&'a str, bool, usize)> {
        let line = self.line;
        while self.pos < self.data.len() && matches!(self.data[self.pos], b' ' | b'\t') {
            self.pos += 1;
        }
        let start = self.pos;
        while self.pos < self.data.len() && !matches!(self.data[self.pos], b'\n' | b'\r') {
            self.pos += 1;
        }
        let raw = std::str::from_utf8(&self.data[start..self.pos])
            .map_err(|_| self.err(line, "a joint name is not UTF-8"))?;
        let mut name = raw.trim_end();
        let brace = name.ends_with('{');
        if brace {
            name = name[..name.len() - 1].trim_end();
        }
        if name.is_empty() {
            return Err(self.err(line, "a joint has no name"));
        }
        Ok((name, brace, line))
    }

    fn expect(&mut self, want: &str) -> Result<usize> {
        let (s, line) = self.word(want)?;
        if s != want {
            return Err(self.err(line, format!("expected {want:?}, found {s:?}")));
        }
        Ok(line)
    }

    fn number<T: std::str::FromStr>(&mut self, what: &str) -> Result<T> {
        let (s, line) = self.word(what)?;
        s.parse().map_err(|_| self.err(line, format!("{what}: {s:?} is not a number")))
    }

    fn float(&mut self, what: &str) -> Result<f32> {
        let (s, line) = self.word(what)?;
        let v: f32 = s.parse().map_err(|_| self.err(line, format!("{what}: {s:?} is not a number")))?;
        if !v.is_finite() {
            return Err(self.err(line, format!("{what}: {s:?} is not finite")));
        }
        Ok(v)
    }
}

struct Joint {
    name: String,
    parent: Option<usize>,
    offset: Vec3,
    channels: Vec<BvhChannel>,
}

/// Parses BVH text. `file` names the source in error messages.
pub fn parse(data: &[u8], file: &str) -> Result<Bvh> {
    let mut lx = Lexer { data, pos: 0, line: 1, file };
    lx.expect("HIERARCHY")?;
    let mut joints: Vec<Joint> = Vec::new();
    let mut end_sites = Vec::new();
    // Stack of open blocks: Some(joint) for ROOT/JOINT, None for End Site.
    let mut stack: Vec<Option<usize>> = Vec::new();
    loop {
        let (tok, line) = lx.word("ROOT, JOINT, End Site, } or MOTION")?;
        match tok {
            "ROOT" | "JOINT" => {
                if tok == "ROOT" && !stack.is_empty() {
                    return Err(lx.err(line, "ROOT inside another joint"));
                }
                if tok == "JOINT" && stack.is_empty() {
                    return Err(lx.err(line, "JOINT outside any ROOT"));
                }
                if let Some(None) = stack.last() {
                    return Err(lx.err(line, "a joint inside an End Site"));
                }
                if joints.len() >= MAX_BONES {
                    return Err(lx.err(line, format!("more than {MAX_BONES} joints")));
                }
                let (name, brace, _) = lx.name()?;
                let parent = stack.last().copied().flatten();
                if !brace {
                    lx.expect("{")?;
                }
                lx.expect("OFFSET")?;
                let offset = Vec3::new(lx.float("OFFSET x")?, lx.float("OFFSET y")?, lx.float("OFFSET z")?);
                let cl = lx.expect("CHANNELS")?;
                let n: usize = lx.number("the channel count")?;
                if n > 6 {
                    return Err(lx.err(cl, format!("{n} channels: a joint has at most 6")));
                }
                let mut channels = Vec::with_capacity(n);
                for _ in 0..n {
                    let (c, l) = lx.word("a channel name")?;
                    let ch = BvhChannel::parse(c).ok_or_else(|| lx.err(l, format!("unknown channel name {c:?}")))?;
                    if channels.contains(&ch) {
                        return Err(lx.err(l, format!("channel {c} given twice")));
                    }
                    channels.push(ch);
                }
                if joints.iter().any(|j| j.name == name) {
                    return Err(lx.err(line, format!("joint name {name:?} used twice")));
                }
                joints.push(Joint { name: name.to_string(), parent, offset, channels });
                stack.push(Some(joints.len() - 1));
            }
            "End" => {
                lx.expect("Site")?;
                let parent = match stack.last() {
                    Some(Some(j)) => *j,
                    _ => return Err(lx.err(line, "End Site outside a joint")),
                };
                lx.expect("{")?;
                lx.expect("OFFSET")?;
                let offset = Vec3::new(lx.float("OFFSET x")?, lx.float("OFFSET y")?, lx.float("OFFSET z")?);
                lx.expect("}")?;
                end_sites.push(EndSite { parent, offset });
            }
            "}" => {
                if stack.pop().is_none() {
                    return Err(lx.err(line, "a } with no open joint"));
                }
            }
            "MOTION" => {
                if !stack.is_empty() {
                    return Err(lx.err(line, "MOTION before every joint is closed"));
                }
                break;
            }
            other => return Err(lx.err(line, format!("unexpected {other:?} in HIERARCHY"))),
        }
    }
    if joints.is_empty() {
        return Err(lx.err(lx.line, "HIERARCHY has no joints"));
    }
    let fl = lx.expect("Frames:")?;
    let frames: usize = lx.number("the frame count")?;
    if frames == 0 || frames > MAX_FRAMES {
        return Err(lx.err(fl, format!("{frames} frames: between 1 and {MAX_FRAMES} are supported")));
    }
    lx.expect("Frame")?;
    let tl = lx.expect("Time:")?;
    let frame_time = lx.float("Frame Time")?;
    if frame_time <= 0.0 {
        return Err(lx.err(tl, format!("Frame Time {frame_time} is not positive")));
    }
    let per_frame: usize = joints.iter().map(|j| j.channels.len()).sum();
    let total = frames * per_frame;
    // Never trust the header for the allocation: a value takes at least two bytes.
    let mut values = Vec::with_capacity(total.min((data.len() - lx.pos) / 2 + 1));
    for i in 0..total {
        let line = lx.line;
        match lx.next() {
            None => {
                return Err(lx.err(
                    line,
                    format!(
                        "the file ends in frame {} of {frames} (the header claims {frames} frames of {per_frame} values)",
                        i / per_frame.max(1) + 1
                    ),
                ));
            }
            Some((tok, l)) => {
                let v = std::str::from_utf8(tok)
                    .ok()
                    .and_then(|s| s.parse::<f32>().ok())
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| lx.err(l, format!("{:?} is not a finite number", String::from_utf8_lossy(tok))))?;
                values.push(v);
            }
        }
    }
    // Files in the wild carry more rows than their header counts (CMU's
    // Boxing_Toes.bvh has one). Like other readers we follow the header, but
    // only past whole rows of numbers, and we say how many were left.
    let mut extra = 0usize;
    while let Some((tok, l)) = lx.next() {
        let is_number = std::str::from_utf8(tok).ok().and_then(|s| s.parse::<f32>().ok()).is_some_and(f32::is_finite);
        if !is_number {
            return Err(lx.err(l, format!("{:?} after the last frame", String::from_utf8_lossy(tok))));
        }
        extra += 1;
    }
    if per_frame > 0 && extra % per_frame != 0 {
        return Err(lx.err(
            lx.line,
            format!("{extra} values after {frames} frames of {per_frame}: not a whole number of frames"),
        ));
    }
    let mut bvh = build(joints, end_sites, frames, frame_time, &values)?;
    bvh.ignored_frames = extra.checked_div(per_frame).unwrap_or(0);
    Ok(bvh)
}

fn build(joints: Vec<Joint>, end_sites: Vec<EndSite>, frames: usize, frame_time: f32, values: &[f32]) -> Result<Bvh> {
    let per_frame: usize = joints.iter().map(|j| j.channels.len()).sum();
    let mut tracks = try_vec(joints.len(), "BVH tracks")?;
    let mut first = 0;
    for j in &joints {
        let has_pos = j
            .channels
            .iter()
            .any(|c| matches!(c, BvhChannel::Xposition | BvhChannel::Yposition | BvhChannel::Zposition));
        // A joint without channels does not move: one key, not one per frame,
        // so memory follows the values the file really holds (a header with
        // thousands of channel-less joints and many frames costs nothing).
        let keys = if j.channels.is_empty() { 1 } else { frames };
        let mut rotations = try_vec(keys, "BVH rotation keys")?;
        let mut positions = try_vec(if has_pos { keys } else { 0 }, "BVH position keys")?;
        for f in 0..keys {
            let row = &values[f * per_frame + first..f * per_frame + first + j.channels.len()];
            let mut q = Quat::IDENTITY;
            let mut p = j.offset;
            for (c, &v) in j.channels.iter().zip(row) {
                match c {
                    BvhChannel::Xposition => p.x = v,
                    BvhChannel::Yposition => p.y = v,
                    BvhChannel::Zposition => p.z = v,
                    BvhChannel::Xrotation => q *= Quat::from_rotation_x(v.to_radians()),
                    BvhChannel::Yrotation => q *= Quat::from_rotation_y(v.to_radians()),
                    BvhChannel::Zrotation => q *= Quat::from_rotation_z(v.to_radians()),
                }
            }
            let time = f as f32 * frame_time;
            rotations.push(RotationKey { time, rotation: q });
            if has_pos {
                positions.push(PositionKey { time, position: p });
            }
        }
        first += j.channels.len();
        tracks.push(Track { rotations, positions });
    }
    let clip = Clip::new(tracks)?;
    let channels = joints.iter().map(|j| j.channels.clone()).collect();
    let skeleton = Skeleton::new(
        joints.iter().map(|j| j.name.clone()).collect(),
        joints.iter().map(|j| j.parent).collect(),
        joints.iter().map(|j| j.offset).collect(),
    )?
    .with_end_sites(end_sites)?;
    Ok(Bvh { skeleton, clip, frame_time, frames, channels, ignored_frames: 0 })
}

/// Reads and parses a BVH file.
pub fn load(path: impl AsRef<Path>) -> Result<Bvh> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let data = std::fs::read(path).map_err(|e| Error::Io { file: name.clone(), message: e.to_string() })?;
    parse(&data, &name)
}

/// Checks a bone name can be written as a BVH joint name and read back the
/// same: the loader takes the rest of the `JOINT` line (so spaces are kept),
/// which rules out line breaks and other control characters, surrounding
/// whitespace, and a final `{`.
fn check_name(name: &str) -> Result<()> {
    let reason = if name.chars().any(char::is_control) {
        Some("holds a line break, tab or other control character")
    } else if name.trim() != name {
        Some("starts or ends with whitespace")
    } else if name.ends_with('{') {
        Some("ends with '{'")
    } else {
        None
    };
    match reason {
        Some(reason) => Err(Error::InvalidName {
            name: name.to_string(),
            reason: format!("cannot be a BVH joint name: it {reason}"),
        }),
        None => Ok(()),
    }
}

/// Writes `motion` on `skeleton` as BVH text, sampled at `rate` Hz from
/// `start` to `end` seconds inclusive. The skeleton's end sites are written
/// where it has them; a leaf joint without one gets an End Site continuing
/// its own offset.
pub fn write(skeleton: &Skeleton, motion: &dyn Motion, start: f32, end: f32, rate: f32) -> Result<String> {
    let (_, frames) = export_frames(skeleton, motion, start, end, rate, MAX_FRAMES)?;
    let n = skeleton.bone_count();
    // Which bones carry translation: those the motion animates at the start.
    let mut rot = vec![Quat::IDENTITY; n];
    let mut pos = vec![None; n];
    motion.sample(start, &mut rot, &mut pos)?;
    let has_pos: Vec<bool> = pos.iter().map(Option::is_some).collect();

    let mut out = String::with_capacity(64 * n + frames * n * 30);
    out.push_str("HIERARCHY\n");
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut ends_of: Vec<Vec<Vec3>> = vec![Vec::new(); n];
    for (c, p) in skeleton.parents().iter().enumerate() {
        if let Some(p) = p {
            children[*p].push(c);
        }
    }
    for e in skeleton.end_sites() {
        ends_of[e.parent].push(e.offset);
    }
    for name in skeleton.names() {
        check_name(name)?;
    }
    // Depth first with an explicit stack (no recursion on the skeleton's
    // depth, so a deep chain cannot overflow a small thread stack); the
    // channel order in MOTION is the order the hierarchy is written in.
    enum Step {
        Open(usize, usize),
        Close(usize, usize),
    }
    let mut order = Vec::with_capacity(n);
    let mut stack: Vec<Step> =
        (0..n).rev().filter(|&b| skeleton.parents()[b].is_none()).map(|r| Step::Open(r, 0)).collect();
    while let Some(step) = stack.pop() {
        match step {
            Step::Open(b, depth) => {
                let pad = "\t".repeat(depth);
                let kind = if skeleton.parents()[b].is_none() { "ROOT" } else { "JOINT" };
                let o = skeleton.offsets()[b];
                let _ = writeln!(
                    out,
                    "{pad}{kind} {}\n{pad}{{\n{pad}\tOFFSET {:.6} {:.6} {:.6}",
                    skeleton.names()[b],
                    o.x,
                    o.y,
                    o.z
                );
                if has_pos[b] {
                    let _ =
                        writeln!(out, "{pad}\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
                } else {
                    let _ = writeln!(out, "{pad}\tCHANNELS 3 Zrotation Xrotation Yrotation");
                }
                order.push(b);
                stack.push(Step::Close(b, depth));
                stack.extend(children[b].iter().rev().map(|&c| Step::Open(c, depth + 1)));
            }
            Step::Close(b, depth) => {
                let pad = "\t".repeat(depth);
                let o = skeleton.offsets()[b];
                let mut ends = std::mem::take(&mut ends_of[b]);
                if ends.is_empty() && children[b].is_empty() {
                    ends.push(if o.length() > 0.0 { o } else { Vec3::Y });
                }
                for e in ends {
                    let _ = writeln!(
                        out,
                        "{pad}\tEnd Site\n{pad}\t{{\n{pad}\t\tOFFSET {:.6} {:.6} {:.6}\n{pad}\t}}",
                        e.x, e.y, e.z
                    );
                }
                let _ = writeln!(out, "{pad}}}");
            }
        }
    }
    let _ = writeln!(out, "MOTION\nFrames: {frames}\nFrame Time: {:.8}", 1.0 / rate);
    let mut prev = vec![[0.0f32; 3]; n];
    for f in 0..frames {
        let t = start + f as f32 / rate;
        motion.sample(t, &mut rot, &mut pos)?;
        let mut first = true;
        for &b in &order {
            if has_pos[b] {
                let p = pos[b].unwrap_or(skeleton.offsets()[b]);
                for v in [p.x, p.y, p.z] {
                    let _ = write!(out, "{}{:.6}", if first { "" } else { " " }, v);
                    first = false;
                }
            }
            // Rz * Rx * Ry, kept continuous frame to frame for viewers that interpolate.
            let (z, x, y) = rot[b].to_euler(EulerRot::ZXY);
            let mut e = [z.to_degrees(), x.to_degrees(), y.to_degrees()];
            if f > 0 {
                for k in 0..3 {
                    e[k] += 360.0 * ((prev[b][k] - e[k]) / 360.0).round();
                }
            }
            prev[b] = e;
            for v in e {
                let _ = write!(out, "{}{:.6}", if first { "" } else { " " }, v);
                first = false;
            }
        }
        out.push('\n');
    }
    Ok(out)
}

/// Writes `motion` as a BVH file (see [`write()`]).
pub fn save(
    path: impl AsRef<Path>,
    skeleton: &Skeleton,
    motion: &dyn Motion,
    start: f32,
    end: f32,
    rate: f32,
) -> Result<()> {
    let text = write(skeleton, motion, start, end, rate)?;
    let path = path.as_ref();
    atomic::write_file(path, text.as_bytes())
}
