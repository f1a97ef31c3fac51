//! glTF 2.0 export (`.glb` and `.gltf`): any [`Motion`] baked at a rate on a
//! skeleton, the skeleton written as a skin so Blender, three.js and engines
//! import it as an armature.
//!
//! The document holds one node per bone (its rest offset, or its animated
//! translation at the first frame, and its first frame's rotation), a skin
//! over those joints whose inverse bind matrices are the rest pose's (every
//! bone at its offset, unrotated), a one-triangle mesh bound to the root so
//! the skin has something to deform (importers skip a skin no mesh uses),
//! and one animation: a LINEAR rotation channel per bone and a translation
//! channel per bone the motion translates, keyed at every frame. Rotations
//! are written sign-continuous from frame to frame (the shortest arc each
//! step), so a reader that LERPs components sees the same motion.

use std::fmt::Write as _;
use std::path::Path;

use base64::Engine as _;
use glam::{Mat4, Quat, Vec3};

use super::atomic;
use crate::error::{Error, Result};
use crate::motion::{Motion, export_frames};
use crate::skeleton::Skeleton;

/// Most frames one export writes.
pub const MAX_FRAMES: usize = 1 << 20;

/// The container: binary (`.glb`) or JSON with the buffer inlined as a
/// base64 `data:` URI (`.gltf`, one file).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Container {
    /// `.glb`: a JSON chunk and a binary chunk.
    Glb,
    /// `.gltf`: JSON, the buffer inlined.
    Gltf,
}

impl Container {
    /// By a path's extension (`.glb` or `.gltf`, any case); `None` for others.
    pub fn of(path: &Path) -> Option<Container> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "glb" => Some(Container::Glb),
            "gltf" => Some(Container::Gltf),
            _ => None,
        }
    }
}

/// `motion` on `skeleton` sampled at `rate` Hz from `start` to `end`
/// seconds inclusive (one frame when they are equal), as a glTF document in
/// `container`. `name` names the animation.
pub fn write(
    skeleton: &Skeleton,
    motion: &dyn Motion,
    start: f32,
    end: f32,
    rate: f32,
    name: &str,
    container: Container,
) -> Result<Vec<u8>> {
    let n = skeleton.bone_count();
    let frames = sample(skeleton, motion, start, end, rate)?;
    let mut doc = Document::default();
    let keys = frames.add_to(&mut doc);
    // the rest pose's global transforms, and their inverses for the skin
    let mut rest = vec![Mat4::IDENTITY; n];
    for b in 0..n {
        let local = Mat4::from_translation(skeleton.offsets()[b]);
        rest[b] = match skeleton.parents()[b] {
            Some(p) => rest[p] * local,
            None => local,
        };
    }
    let ibm: Vec<f32> = rest.iter().flat_map(|m| m.inverse().to_cols_array()).collect();
    let ibm_acc = doc.floats(&ibm, "MAT4", false);
    // one small triangle at the root, wholly bound to it
    let r = rest.first().map_or(Vec3::ZERO, |m| m.w_axis.truncate());
    let s = skeleton.offsets().iter().map(|o| o.length()).fold(0.0f32, f32::max).max(1e-3) * 0.1;
    let tri = [r, r + Vec3::new(s, 0.0, 0.0), r + Vec3::new(0.0, 0.0, s)];
    let pos_acc = doc.floats(&tri.iter().flat_map(|p| p.to_array()).collect::<Vec<_>>(), "VEC3", true);
    let joints_acc = doc.u16s(&[0u16; 12], "VEC4");
    let weights_acc = doc.floats(&[1.0, 0.0, 0.0, 0.0].repeat(3), "VEC4", false);

    let mut j = String::from("{\"asset\":{\"version\":\"2.0\",\"generator\":\"posewarp\"},");
    // nodes: the bones, then the mesh's
    j += "\"nodes\":[";
    for b in 0..n {
        if b > 0 {
            j += ",";
        }
        let t = frames.translations[b].first().copied().unwrap_or(skeleton.offsets()[b]);
        let q = frames.rotations[b][0];
        let _ = write!(
            j,
            "{{\"name\":{},\"translation\":[{},{},{}],\"rotation\":[{},{},{},{}]",
            json_string(&skeleton.names()[b]),
            num(t.x),
            num(t.y),
            num(t.z),
            num(q.x),
            num(q.y),
            num(q.z),
            num(q.w)
        );
        let children: Vec<String> =
            (0..n).filter(|&c| skeleton.parents()[c] == Some(b)).map(|c| c.to_string()).collect();
        if !children.is_empty() {
            let _ = write!(j, ",\"children\":[{}]", children.join(","));
        }
        j += "}";
    }
    let _ = write!(j, ",{{\"name\":\"posewarp skin\",\"mesh\":0,\"skin\":0}}],");
    let roots: Vec<String> = (0..n).filter(|&b| skeleton.parents()[b].is_none()).map(|b| b.to_string()).collect();
    let _ = write!(j, "\"scenes\":[{{\"nodes\":[{},{n}]}}],\"scene\":0,", roots.join(","));
    let _ = write!(
        j,
        "\"skins\":[{{\"joints\":[{}],\"inverseBindMatrices\":{ibm_acc}{}}}],",
        (0..n).map(|b| b.to_string()).collect::<Vec<_>>().join(","),
        roots.first().map_or(String::new(), |r| format!(",\"skeleton\":{r}"))
    );
    let _ = write!(
        j,
        "\"meshes\":[{{\"primitives\":[{{\"attributes\":{{\"POSITION\":{pos_acc},\"JOINTS_0\":{joints_acc},\"WEIGHTS_0\":{weights_acc}}}}}]}}],"
    );
    let nodes: Vec<usize> = (0..n).collect();
    let _ = write!(j, "\"animations\":[{}],", keys.animation_json(name, &nodes));
    j += &doc.accessors_json();
    let bin = doc.bin;
    Ok(match container {
        Container::Gltf => {
            let uri = format!(
                "data:application/octet-stream;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(&bin)
            );
            let _ = write!(j, ",\"buffers\":[{{\"byteLength\":{},\"uri\":\"{uri}\"}}]}}", bin.len());
            j.into_bytes()
        }
        Container::Glb => {
            let _ = write!(j, ",\"buffers\":[{{\"byteLength\":{}}}]}}", bin.len());
            glb(j.into_bytes(), bin)
        }
    })
}

/// Writes `motion` to `path` (see [`write()`]); the container by the
/// extension, `.glb` or `.gltf`, anything else refused.
pub fn save(
    path: impl AsRef<Path>,
    skeleton: &Skeleton,
    motion: &dyn Motion,
    start: f32,
    end: f32,
    rate: f32,
    name: &str,
) -> Result<()> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let container = Container::of(path)
        .ok_or_else(|| Error::Io { file: file.clone(), message: "not a .glb or .gltf file name".into() })?;
    let bytes = write(skeleton, motion, start, end, rate, name, container)?;
    atomic::write_file(path, &bytes)
}

/// Every frame of a bake: the times (from 0), each bone's rotations (unit,
/// sign-continuous frame to frame) and translations (empty for a bone that
/// keeps its rest offset).
pub(crate) struct Frames {
    pub(crate) times: Vec<f32>,
    pub(crate) rotations: Vec<Vec<Quat>>,
    pub(crate) translations: Vec<Vec<Vec3>>,
}

/// `motion` on `skeleton` at `rate` Hz from `start` to `end` inclusive.
pub(crate) fn sample(skeleton: &Skeleton, motion: &dyn Motion, start: f32, end: f32, rate: f32) -> Result<Frames> {
    let (window, frames) = export_frames(skeleton, motion, start, end, rate, MAX_FRAMES)?;
    let n = skeleton.bone_count();
    let times: Vec<f32> = (0..frames).map(|k| window.time_of(k).min(end.max(start)) - start).collect();
    // sample every frame
    let mut rot = vec![Quat::IDENTITY; n];
    let mut tr = vec![None; n];
    let mut rotations = vec![Vec::with_capacity(frames); n];
    let mut translations: Vec<Vec<Vec3>> = vec![Vec::new(); n];
    for (k, &t) in times.iter().enumerate() {
        motion.sample(t + start, &mut rot, &mut tr)?;
        for b in 0..n {
            let mut q = rot[b].normalize();
            if !q.is_finite() {
                return Err(Error::NonFinite { what: format!("rotation of bone {b} at {t} s") });
            }
            if let Some(&p) = rotations[b].last() {
                if q.dot(p) < 0.0 {
                    q = -q;
                }
            }
            rotations[b].push(q);
            if k == 0 || !translations[b].is_empty() {
                if let Some(p) = tr[b] {
                    translations[b].push(p);
                }
            }
        }
    }
    for (b, t) in translations.iter_mut().enumerate() {
        if t.len() != frames {
            t.clear(); // a bone translated on some frames only keeps its rest offset
        } else if !t.iter().all(|p| p.is_finite()) {
            return Err(Error::NonFinite { what: format!("translation of bone {b}") });
        }
    }

    Ok(Frames { times, rotations, translations })
}

/// The accessors a bake's frames were written to.
pub(crate) struct Keys {
    time: usize,
    rotation: Vec<usize>,
    translation: Vec<Option<usize>>,
}

impl Frames {
    /// Writes the frames' data to `doc`.
    pub(crate) fn add_to(&self, doc: &mut Document) -> Keys {
        let time = doc.floats(&self.times, "SCALAR", true);
        let rotation = self
            .rotations
            .iter()
            .map(|r| doc.floats(&r.iter().flat_map(|q| q.to_array()).collect::<Vec<_>>(), "VEC4", false))
            .collect();
        let translation = self
            .translations
            .iter()
            .map(|t| {
                (!t.is_empty())
                    .then(|| doc.floats(&t.iter().flat_map(|p| p.to_array()).collect::<Vec<_>>(), "VEC3", false))
            })
            .collect();
        Keys { time, rotation, translation }
    }
}

impl Keys {
    /// One animation named `name`: a LINEAR rotation channel per bone and a
    /// translation channel per translated bone, bone `b` on node `nodes[b]`.
    pub(crate) fn animation_json(&self, name: &str, nodes: &[usize]) -> String {
        let (mut samplers, mut channels) = (Vec::new(), Vec::new());
        let time = self.time;
        for (b, &node) in nodes.iter().enumerate() {
            let tracks = [(Some(self.rotation[b]), "rotation"), (self.translation[b], "translation")];
            for (acc, path) in tracks {
                if let Some(a) = acc {
                    samplers.push(format!("{{\"input\":{time},\"output\":{a},\"interpolation\":\"LINEAR\"}}"));
                    channels.push(format!(
                        "{{\"sampler\":{},\"target\":{{\"node\":{node},\"path\":\"{path}\"}}}}",
                        samplers.len() - 1
                    ));
                }
            }
        }
        format!(
            "{{\"name\":{},\"samplers\":[{}],\"channels\":[{}]}}",
            json_string(name),
            samplers.join(","),
            channels.join(",")
        )
    }
}

/// The binary buffer and the accessors into it, built as data is added.
/// Into a document that has some already (see [`super::gltf_insert`]): the
/// data goes to buffer `buffer` from byte `base`, and the views and
/// accessors are numbered after the document's own.
#[derive(Default)]
pub(crate) struct Document {
    pub(crate) bin: Vec<u8>,
    pub(crate) views: Vec<String>,
    pub(crate) accessors: Vec<String>,
    pub(crate) buffer: usize,
    pub(crate) base: usize,
    pub(crate) first_view: usize,
    pub(crate) first_accessor: usize,
}

impl Document {
    /// Float data of `kind` (`SCALAR`, `VEC3`, ...); `bounds` adds min and max
    /// (required for animation inputs and positions).
    fn floats(&mut self, v: &[f32], kind: &str, bounds: bool) -> usize {
        let width = components(kind);
        let offset = self.bin.len();
        for x in v {
            self.bin.extend_from_slice(&x.to_le_bytes());
        }
        let extra = if bounds {
            let (mut lo, mut hi) = (vec![f32::INFINITY; width], vec![f32::NEG_INFINITY; width]);
            for (i, x) in v.iter().enumerate() {
                lo[i % width] = lo[i % width].min(*x);
                hi[i % width] = hi[i % width].max(*x);
            }
            let list = |a: &[f32]| a.iter().map(|x| num(*x)).collect::<Vec<_>>().join(",");
            format!(",\"min\":[{}],\"max\":[{}]", list(&lo), list(&hi))
        } else {
            String::new()
        };
        self.push(offset, v.len() / width, 5126, kind, &extra)
    }

    /// Unsigned 16-bit data of `kind`.
    fn u16s(&mut self, v: &[u16], kind: &str) -> usize {
        let offset = self.bin.len();
        for x in v {
            self.bin.extend_from_slice(&x.to_le_bytes());
        }
        self.push(offset, v.len() / components(kind), 5123, kind, "")
    }

    fn push(&mut self, offset: usize, count: usize, component: u32, kind: &str, extra: &str) -> usize {
        let len = self.bin.len() - offset;
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        self.views.push(format!(
            "{{\"buffer\":{},\"byteOffset\":{},\"byteLength\":{len}}}",
            self.buffer,
            self.base + offset
        ));
        self.accessors.push(format!(
            "{{\"bufferView\":{},\"componentType\":{component},\"count\":{count},\"type\":\"{kind}\"{extra}}}",
            self.first_view + self.views.len() - 1
        ));
        self.first_accessor + self.accessors.len() - 1
    }

    fn accessors_json(&self) -> String {
        format!("\"bufferViews\":[{}],\"accessors\":[{}]", self.views.join(","), self.accessors.join(","))
    }
}

fn components(kind: &str) -> usize {
    match kind {
        "SCALAR" => 1,
        "VEC3" => 3,
        "VEC4" => 4,
        "MAT4" => 16,
        _ => 1,
    }
}

/// A GLB file: header, JSON chunk (space padded), BIN chunk (zero padded).
pub(crate) fn glb(mut json: Vec<u8>, mut bin: Vec<u8>) -> Vec<u8> {
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

/// A finite float as JSON (the shortest text that reads back the same).
fn num(x: f32) -> String {
    if x.is_finite() { format!("{x:?}") } else { "0".into() }
}

/// `s` as a JSON string literal.
pub(crate) fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
