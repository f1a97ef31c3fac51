//! glTF 2.0 import: a skin's joints as the skeleton, an animation as a clip.
//!
//! `.gltf` with external or embedded (`data:`) buffers and `.glb` are read
//! with the `gltf` crate, which parses and validates the document; buffers are
//! resolved here, and every accessor is bounds-checked before it is read.
//!
//! - Skeleton: the joints of skin 0, ordered so parents come first; names from
//!   the nodes (`node<N>` when unnamed); rest offsets from the nodes' translations.
//!   Transforms of non-joint ancestors of the skeleton's roots are not applied:
//!   joints are in the space of the skeleton's root parent.
//! - Clip: per joint, rotation keys from the animation's rotation channel or,
//!   without one, the node's rest rotation as a single key; translation keys from
//!   its translation channel, or none (the rest offset applies). Scale and
//!   morph-weight channels, and channels on nodes outside the skin, are ignored.
//! - Samplers: LINEAR keys are taken as they are. STEP becomes, per key, the key
//!   and a copy of its value just before the next key (1e-4 s, or a tenth of
//!   the gap if shorter), so LERP holds the value. CUBICSPLINE is resampled:
//!   each segment is evaluated at 8 evenly spaced points of its Hermite curve
//!   (rotations normalised), giving LINEAR keys.

use std::collections::HashMap;
use std::path::Path;

use base64::Engine as _;
use glam::{Quat, Vec3};
use gltf::animation::{Interpolation, Property};
use gltf::buffer::Source as BufferSource;
use gltf::json::validation::Checked;

use crate::clip::{Clip, MAX_BONES, MAX_KEYS_PER_TRACK, PositionKey, RotationKey, Track};
use crate::error::{Error, Result};
use crate::math::normalized;
use crate::skeleton::Skeleton;

/// CUBICSPLINE segments are resampled at this many points each.
pub const CUBIC_STEPS: usize = 8;

/// Most nodes a glTF document may hold (the scene graph, not only the skin).
pub const MAX_NODES: usize = 1 << 20;

/// Which animation of a file to load.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnimationRef<'a> {
    /// By position in the file's `animations` array.
    Index(usize),
    /// By its `name`.
    Name(&'a str),
}

/// A skeleton and one of its animations, loaded from glTF.
#[derive(Debug, Clone, PartialEq)]
pub struct GltfMotion {
    /// The skin's joints.
    pub skeleton: Skeleton,
    /// The animation on those joints.
    pub clip: Clip,
    /// The glTF node index of each bone.
    pub nodes: Vec<usize>,
}

struct Doc {
    gltf: gltf::Document,
    buffers: Vec<Vec<u8>>,
    file: String,
}

fn perr(file: &str, at: impl Into<String>, message: impl Into<String>) -> Error {
    Error::Parse { file: file.to_string(), at: at.into(), message: message.into() }
}

/// Parses and validates the document. A GLB's header and chunk lengths are
/// checked here first: the crate subtracts before it compares (gltf 1.4,
/// `binary.rs`), which overflows on a declared length under 12.
fn from_slice(data: &[u8], file: &str) -> Result<gltf::Gltf> {
    if data.starts_with(b"glTF") {
        let word = |at: usize| data.get(at..at + 4).map(|b| u32::from_le_bytes(b.try_into().unwrap()) as usize);
        let total = word(8).ok_or_else(|| perr(file, "GLB header", "shorter than 12 bytes"))?;
        if total < 20 || total > data.len() {
            return Err(perr(file, "GLB header", format!("declares {total} bytes; the data holds {}", data.len())));
        }
        let json_len = word(12).ok_or_else(|| perr(file, "GLB JSON chunk", "missing"))?;
        if json_len > total - 20 {
            return Err(perr(file, "GLB JSON chunk", format!("declares {json_len} bytes, past the end")));
        }
        let bin_at = 20 + json_len;
        if bin_at < total {
            let bin_len = word(bin_at).ok_or_else(|| perr(file, "GLB BIN chunk", "truncated header"))?;
            if bin_at + 8 > total || bin_len > total - bin_at - 8 {
                return Err(perr(file, "GLB BIN chunk", format!("declares {bin_len} bytes, past the end")));
            }
        }
    }
    let g = gltf::Gltf::from_slice_without_validation(data).map_err(|e| perr(file, "document", e.to_string()))?;
    // gltf-json 1.4's mesh validation indexes the accessors with a
    // primitive's POSITION before checking it: check it first.
    let json = g.document.as_json();
    for (m, mesh) in json.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            for (semantic, acc) in &prim.attributes {
                if acc.value() >= json.accessors.len() {
                    return Err(perr(
                        file,
                        format!("mesh {m} primitive {p}"),
                        format!("attribute {semantic:?} names accessor {}, which does not exist", acc.value()),
                    ));
                }
            }
        }
    }
    let gltf::Gltf { document, blob } = g;
    let document =
        gltf::Document::from_json(document.into_json()).map_err(|e| perr(file, "document", e.to_string()))?;
    Ok(gltf::Gltf { document, blob })
}

/// A relative URI reference's path, percent-decoded (RFC 3986, 2.1): every
/// `%XX` becomes its byte, and the bytes must be UTF-8. `None` for a `%` not
/// followed by two hex digits, or bytes that are not UTF-8.
fn percent_decode(uri: &str) -> Option<String> {
    let b = uri.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = |c: u8| (c as char).to_digit(16);
            let (h, l) = (hex(*b.get(i + 1)?)?, hex(*b.get(i + 2)?)?);
            out.push((h * 16 + l) as u8);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

fn open(data: &[u8], file: &str, base_dir: Option<&Path>) -> Result<Doc> {
    let g = from_slice(data, file)?;
    let mut buffers = Vec::new();
    for b in g.document.buffers() {
        let at = format!("buffer {}", b.index());
        let bytes = match b.source() {
            BufferSource::Bin => {
                g.blob.clone().ok_or_else(|| perr(file, &at, "refers to a GLB BIN chunk that is not there"))?
            }
            BufferSource::Uri(uri) if uri.starts_with("data:") => {
                let (_, payload) = uri.split_once(',').ok_or_else(|| perr(file, &at, "malformed data: URI"))?;
                if !uri[..uri.len() - payload.len()].contains(";base64") {
                    return Err(perr(file, &at, "data: URI is not base64"));
                }
                base64::engine::general_purpose::STANDARD
                    .decode(payload)
                    .map_err(|e| perr(file, &at, format!("bad base64 in data: URI: {e}")))?
            }
            BufferSource::Uri(uri) => {
                let dir = base_dir
                    .ok_or_else(|| perr(file, &at, format!("external buffer {uri:?} cannot be loaded from memory")))?;
                let decoded = percent_decode(uri)
                    .ok_or_else(|| perr(file, &at, format!("buffer URI {uri:?} is not valid percent-encoded UTF-8")))?;
                if decoded.split(['/', '\\']).any(|seg| seg == "..")
                    || decoded.starts_with(['/', '\\'])
                    || decoded.contains(':')
                {
                    return Err(perr(file, &at, format!("buffer URI {uri:?} leaves the file's folder")));
                }
                let p = dir.join(&decoded);
                std::fs::read(&p).map_err(|e| perr(file, &at, format!("{}: {e}", p.display())))?
            }
        };
        if bytes.len() < b.length() {
            return Err(perr(file, &at, format!("holds {} bytes but declares {}", bytes.len(), b.length())));
        }
        buffers.push(bytes);
    }
    Ok(Doc { gltf: g.document, buffers, file: file.to_string() })
}

impl Doc {
    /// Checks that every byte `accessor` reads lies inside its view and buffer.
    fn check(&self, a: &gltf::Accessor) -> Result<()> {
        let at = format!("accessor {}", a.index());
        let j = &self.gltf.as_json().accessors[a.index()];
        if !matches!(j.component_type, Checked::Valid(_)) || !matches!(j.type_, Checked::Valid(_)) {
            return Err(perr(&self.file, &at, "unknown componentType or type"));
        }
        if a.sparse().is_some() {
            return Err(perr(&self.file, &at, "sparse accessors are not supported here"));
        }
        let view = a.view().ok_or_else(|| perr(&self.file, &at, "has no bufferView"))?;
        let buf = &self.buffers[view.buffer().index()];
        let view_end = view.offset().checked_add(view.length());
        if view_end.is_none_or(|e| e > buf.len()) {
            return Err(perr(&self.file, &at, format!("bufferView {} runs past its buffer", view.index())));
        }
        let stride = view.stride().unwrap_or(a.size());
        if stride < a.size() {
            return Err(perr(
                &self.file,
                &at,
                format!("byteStride {stride} is less than an element ({} bytes)", a.size()),
            ));
        }
        // the crate reads `count - 1` elements past the first unchecked
        if a.count() == 0 {
            return Err(perr(&self.file, &at, "has no elements (count 0)"));
        }
        {
            let need = (a.count() - 1)
                .checked_mul(stride)
                .and_then(|x| x.checked_add(a.offset()))
                .and_then(|x| x.checked_add(a.size()));
            if need.is_none_or(|n| n > view.length()) {
                return Err(perr(
                    &self.file,
                    &at,
                    format!("{} elements run past bufferView {}", a.count(), view.index()),
                ));
            }
        }
        Ok(())
    }
}

/// Runs a glTF reading step, turning a panic inside the `gltf` crate into an
/// error. (gltf-json 1.4 unwraps invalid items in its validation on some
/// malformed documents, found by our mutation tests; the panic message still
/// reaches the panic hook, but never the caller.)
fn contained<T>(file: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        Err(perr(file, "document", format!("the glTF reader gave up on this file ({what})")))
    })
}

/// Names of the file's animations, in order (`""` for unnamed ones).
pub fn animation_names(data: &[u8], file: &str) -> Result<Vec<String>> {
    contained(file, || {
        let g = from_slice(data, file)?;
        Ok(g.document.animations().map(|a| a.name().unwrap_or("").to_string()).collect())
    })
}

/// The document parsed and validated as this loader reads it (its indices
/// checked), for what edits it ([`super::gltf_insert`]).
pub(crate) fn document(data: &[u8], file: &str) -> Result<gltf::Document> {
    contained(file, || {
        let g = from_slice(data, file)?;
        check_indices(g.document.as_json(), file)?;
        Ok(g.document)
    })
}

/// Reads the file at `path` and loads `animation` (see [`parse`]).
pub fn load(path: impl AsRef<Path>, animation: AnimationRef) -> Result<GltfMotion> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let data = std::fs::read(path).map_err(|e| Error::Io { file: name.clone(), message: e.to_string() })?;
    parse(&data, &name, path.parent(), animation)
}

/// Skin 0 of the file at `path` and each bone's node (see [`parse_skin`]).
pub fn load_skin(path: impl AsRef<Path>) -> Result<(Skeleton, Vec<usize>)> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let data = std::fs::read(path).map_err(|e| Error::Io { file: name.clone(), message: e.to_string() })?;
    parse_skin(&data, &name, path.parent())
}

/// Names of the animations in the file at `path`.
pub fn load_animation_names(path: impl AsRef<Path>) -> Result<Vec<String>> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let data = std::fs::read(path).map_err(|e| Error::Io { file: name.clone(), message: e.to_string() })?;
    animation_names(&data, &name)
}

/// Loads skin 0 and `animation` from glTF or GLB bytes. External buffers are
/// read from `base_dir`; with `None` (a memory buffer) only embedded ones work.
pub fn parse(data: &[u8], file: &str, base_dir: Option<&Path>, animation: AnimationRef) -> Result<GltfMotion> {
    contained(file, || parse_inner(data, file, base_dir, animation))
}

/// Checks every index this loader follows before the crate's accessors
/// follow it with an `unwrap` (gltf-json 1.4 does not validate an animation
/// channel's target node, for one): a bad index is an error here, never a
/// panic inside the crate, whose message would reach the host's stderr.
fn check_indices(json: &gltf::json::Root, f: &str) -> Result<()> {
    let nodes = json.nodes.len();
    let bad = |at: String, what: &str, i: usize, len: usize| {
        Err(perr(f, at, format!("{what} {i} is out of range (there are {len})")))
    };
    for (n, node) in json.nodes.iter().enumerate() {
        for c in node.children.iter().flatten() {
            if c.value() >= nodes {
                return bad(format!("node {n}"), "child node", c.value(), nodes);
            }
        }
    }
    for (k, skin) in json.skins.iter().enumerate() {
        for j in &skin.joints {
            if j.value() >= nodes {
                return bad(format!("skin {k}"), "joint node", j.value(), nodes);
            }
        }
    }
    for (a, anim) in json.animations.iter().enumerate() {
        for (c, ch) in anim.channels.iter().enumerate() {
            if ch.target.node.value() >= nodes {
                return bad(format!("animation {a} channel {c}"), "target node", ch.target.node.value(), nodes);
            }
            if ch.sampler.value() >= anim.samplers.len() {
                return bad(format!("animation {a} channel {c}"), "sampler", ch.sampler.value(), anim.samplers.len());
            }
        }
        for (k, sm) in anim.samplers.iter().enumerate() {
            for acc in [sm.input.value(), sm.output.value()] {
                if acc >= json.accessors.len() {
                    return bad(format!("animation {a} sampler {k}"), "accessor", acc, json.accessors.len());
                }
            }
        }
    }
    Ok(())
}

/// Skin 0 as a skeleton: the skeleton, its bones' nodes (parents first), the
/// bone of each joint node, and the joints' rest transforms.
struct Skin {
    skeleton: Skeleton,
    order: Vec<usize>,
    bone_of: HashMap<usize, usize>,
    rest: Vec<(Vec3, Quat)>,
}

fn skin_of(doc: &Doc) -> Result<Skin> {
    let f = doc.file.as_str();
    let skin = doc.gltf.skins().next().ok_or_else(|| perr(f, "skins", "the file has no skin"))?;
    let joints: Vec<usize> = skin.joints().map(|n| n.index()).collect();
    if joints.is_empty() {
        return Err(perr(f, "skin 0", "has no joints"));
    }
    if joints.len() > MAX_BONES {
        return Err(perr(f, "skin 0", format!("{} joints (at most {MAX_BONES})", joints.len())));
    }
    if doc.gltf.nodes().len() > MAX_NODES {
        return Err(perr(f, "nodes", format!("{} nodes (at most {MAX_NODES})", doc.gltf.nodes().len())));
    }
    // Parent of every node, checking it has at most one.
    let nodes: Vec<gltf::Node> = doc.gltf.nodes().collect();
    let mut parent: Vec<Option<usize>> = vec![None; nodes.len()];
    for n in &nodes {
        for c in n.children() {
            if c.index() == n.index() {
                return Err(perr(f, format!("node {}", n.index()), "is its own child"));
            }
            if let Some(p) = parent[c.index()] {
                return Err(perr(f, format!("node {}", c.index()), format!("has two parents ({p} and {})", n.index())));
            }
            parent[c.index()] = Some(n.index());
        }
    }
    // No cycles, in one pass: walk up from each node until a node already
    // known to reach a root; a node met twice on one walk closes a cycle.
    // Linear in the node count, however deep the chains.
    let mut state = vec![0u8; nodes.len()]; // 0 unseen, 1 on this walk, 2 reaches a root
    let mut walk = Vec::new();
    for start in 0..nodes.len() {
        let mut at = Some(start);
        while let Some(n) = at {
            match state[n] {
                2 => break,
                1 => return Err(perr(f, format!("node {start}"), "its parents form a cycle")),
                _ => {
                    state[n] = 1;
                    walk.push(n);
                    at = parent[n];
                }
            }
        }
        for n in walk.drain(..) {
            state[n] = 2;
        }
    }
    let is_joint: HashMap<usize, ()> = joints.iter().map(|&j| (j, ())).collect();
    if is_joint.len() != joints.len() {
        return Err(perr(f, "skin 0", "lists a joint twice"));
    }
    // Joint parents: the direct parent must be a joint, or the joint is a
    // root with no joint anywhere above it. The nearest joint above each
    // node is found once per node (memoised up the chains): linear time.
    let mut joint_above: Vec<Option<Option<usize>>> = vec![None; nodes.len()];
    let mut nearest_joint_above = |start: usize| -> Option<usize> {
        let mut chain = Vec::new();
        let mut at = parent[start];
        let found = loop {
            match at {
                None => break None,
                Some(p) if is_joint.contains_key(&p) => break Some(p),
                Some(p) => match joint_above[p] {
                    Some(known) => break known,
                    None => {
                        chain.push(p);
                        at = parent[p];
                    }
                },
            }
        };
        for n in chain {
            joint_above[n] = Some(found);
        }
        found
    };
    let mut jparent: HashMap<usize, Option<usize>> = HashMap::new();
    for &j in &joints {
        let jp = match parent[j] {
            Some(p) if is_joint.contains_key(&p) => Some(p),
            Some(p) => {
                if let Some(q) = nearest_joint_above(j) {
                    return Err(perr(
                        f,
                        format!("node {j}"),
                        format!("joint under node {p}, which is not a joint of the skin, below joint {q}"),
                    ));
                }
                None
            }
            None => None,
        };
        jparent.insert(j, jp);
    }
    // Order: depth first from the roots, in skin order, so parents come
    // first; an explicit stack, so a deep chain cannot overflow the stack.
    let mut order: Vec<usize> = Vec::with_capacity(joints.len());
    let mut bone_of: HashMap<usize, usize> = HashMap::new();
    let mut stack: Vec<usize> = Vec::new();
    for &root in joints.iter().filter(|j| jparent[j].is_none()) {
        stack.push(root);
        while let Some(j) = stack.pop() {
            bone_of.insert(j, order.len());
            order.push(j);
            let kids: Vec<usize> =
                nodes[j].children().map(|c| c.index()).filter(|c| jparent.get(c) == Some(&Some(j))).collect();
            stack.extend(kids.into_iter().rev());
        }
    }
    let mut names = Vec::with_capacity(order.len());
    for &j in &order {
        let base =
            nodes[j].name().filter(|n| !n.is_empty() && !n.contains('\0')).map_or(format!("node{j}"), str::to_string);
        let name = if names.contains(&base) { format!("{base}#{j}") } else { base };
        names.push(name);
    }
    let rest: Vec<(Vec3, Quat)> = order
        .iter()
        .map(|&j| {
            let (t, r, _) = nodes[j].transform().decomposed();
            (Vec3::from(t), Quat::from_array(r))
        })
        .collect();
    for (b, (t, r)) in rest.iter().enumerate() {
        if !t.is_finite() || normalized(*r).is_none() {
            return Err(perr(f, format!("node {}", order[b]), "rest transform is not finite or has a zero rotation"));
        }
    }
    let skeleton = Skeleton::new(
        names,
        order.iter().map(|j| jparent[j].map(|p| bone_of[&p])).collect(),
        rest.iter().map(|(t, _)| *t).collect(),
    )?;

    Ok(Skin { skeleton, order, bone_of, rest })
}

/// Skin 0 of the glTF or GLB bytes `data` as a skeleton, with the node of
/// each bone: what an animation for that skeleton targets (the document
/// need have no animation). External buffers are read from `base_dir`, as
/// [`parse`] reads them.
pub fn parse_skin(data: &[u8], file: &str, base_dir: Option<&Path>) -> Result<(Skeleton, Vec<usize>)> {
    contained(file, || {
        let doc = open_checked(data, file, base_dir)?;
        let skin = skin_of(&doc)?;
        Ok((skin.skeleton, skin.order))
    })
}

fn open_checked(data: &[u8], file: &str, base_dir: Option<&Path>) -> Result<Doc> {
    let doc = open(data, file, base_dir)?;
    check_indices(doc.gltf.as_json(), file)?;
    Ok(doc)
}

fn parse_inner(data: &[u8], file: &str, base_dir: Option<&Path>, animation: AnimationRef) -> Result<GltfMotion> {
    let doc = open_checked(data, file, base_dir)?;
    let f = doc.file.as_str();
    let Skin { skeleton, order, bone_of, rest } = skin_of(&doc)?;

    let anim = match animation {
        AnimationRef::Index(i) => doc.gltf.animations().nth(i).ok_or_else(|| Error::IndexOutOfRange {
            what: "animation",
            index: i,
            len: doc.gltf.animations().count(),
        })?,
        AnimationRef::Name(n) => doc
            .gltf
            .animations()
            .find(|a| a.name() == Some(n))
            .ok_or_else(|| Error::UnknownName { name: n.to_string() })?,
    };
    let mut tracks: Vec<Track> =
        rest.iter().map(|(_, r)| Track::constant(normalized(*r).unwrap_or(Quat::IDENTITY))).collect();
    for ch in anim.channels() {
        let node = ch.target().node().index();
        let Some(&bone) = bone_of.get(&node) else {
            continue;
        };
        // Read the checked JSON value: the crate's `property()` unwraps it, and
        // its validation lets an unknown path through.
        let prop = match doc.gltf.as_json().animations[anim.index()].channels[ch.index()].target.path {
            Checked::Valid(p) => p,
            Checked::Invalid => {
                return Err(perr(
                    f,
                    format!("animation {} channel {}", anim.index(), ch.index()),
                    "unknown target path",
                ));
            }
        };
        if !matches!(prop, Property::Rotation | Property::Translation) {
            continue;
        }
        let sampler = ch.sampler();
        let at = format!("animation {} sampler {}", anim.index(), sampler.index());
        doc.check(&sampler.input())?;
        doc.check(&sampler.output())?;
        // The reader reads whatever type the property implies: check the
        // accessors really hold it (the crate only debug-asserts this).
        use gltf::accessor::{DataType as T, Dimensions as D};
        let (input, output) = (sampler.input(), sampler.output());
        if (input.data_type(), input.dimensions()) != (T::F32, D::Scalar) {
            return Err(perr(f, format!("accessor {}", input.index()), "sampler input is not float SCALAR"));
        }
        let out_ok = match prop {
            Property::Rotation => {
                output.dimensions() == D::Vec4
                    && (output.data_type() == T::F32 || (output.normalized() && output.data_type() != T::U32))
            }
            _ => output.dimensions() == D::Vec3 && output.data_type() == T::F32,
        };
        if !out_ok {
            return Err(perr(
                f,
                format!("accessor {}", output.index()),
                format!("{:?} {:?} is not a valid {prop:?} output", output.data_type(), output.dimensions()),
            ));
        }
        let reader = ch.reader(|b| doc.buffers.get(b.index()).map(|v| v.as_slice()));
        let times: Vec<f32> = reader.read_inputs().ok_or_else(|| perr(f, &at, "input is not float seconds"))?.collect();
        for (k, w) in times.windows(2).enumerate() {
            if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
                return Err(perr(
                    f,
                    format!("accessor {}", sampler.input().index()),
                    format!("key {} time is not after key {k}", k + 1),
                ));
            }
        }
        if let Some(bad) = times.iter().position(|t| !t.is_finite() || *t < 0.0) {
            return Err(perr(
                f,
                format!("accessor {}", sampler.input().index()),
                format!("key {bad} time is negative or not finite"),
            ));
        }
        let values: Vec<[f32; 4]> = match reader.read_outputs().ok_or_else(|| perr(f, &at, "output cannot be read"))? {
            gltf::animation::util::ReadOutputs::Rotations(r) => r.into_f32().collect(),
            gltf::animation::util::ReadOutputs::Translations(t) => t.map(|v| [v[0], v[1], v[2], 0.0]).collect(),
            _ => continue,
        };
        let interp = match doc.gltf.as_json().animations[anim.index()].samplers[sampler.index()].interpolation {
            Checked::Valid(i) => i,
            Checked::Invalid => return Err(perr(f, &at, "unknown interpolation")),
        };
        let per_key = if interp == Interpolation::CubicSpline { 3 } else { 1 };
        if values.len() != times.len() * per_key {
            return Err(perr(
                f,
                format!("accessor {}", sampler.output().index()),
                format!("{} values for {} keys ({interp:?} needs {per_key} per key)", values.len(), times.len()),
            ));
        }
        if times.is_empty() {
            return Err(perr(f, &at, "has no keys"));
        }
        if values.iter().flatten().any(|v| !v.is_finite()) {
            return Err(perr(f, format!("accessor {}", sampler.output().index()), "holds a value that is not finite"));
        }
        let keys = resample(&times, &values, interp, prop == Property::Rotation);
        if keys.len() > MAX_KEYS_PER_TRACK {
            return Err(perr(f, &at, format!("{} keys after resampling (at most {MAX_KEYS_PER_TRACK})", keys.len())));
        }
        if prop == Property::Rotation {
            tracks[bone].rotations =
                keys.iter().map(|(t, v)| RotationKey { time: *t, rotation: Quat::from_array(*v) }).collect();
        } else {
            tracks[bone].positions =
                keys.iter().map(|(t, v)| PositionKey { time: *t, position: Vec3::new(v[0], v[1], v[2]) }).collect();
        }
    }
    let clip = Clip::new(tracks).map_err(|e| perr(f, format!("animation {}", anim.index()), e.to_string()))?;
    Ok(GltfMotion { skeleton, clip, nodes: order })
}

/// Turns a sampler's keys into LINEAR keys (see the module docs).
fn resample(times: &[f32], values: &[[f32; 4]], interp: Interpolation, rotation: bool) -> Vec<(f32, [f32; 4])> {
    let n = times.len();
    match interp {
        Interpolation::Linear => times.iter().copied().zip(values.iter().copied()).collect(),
        Interpolation::Step => {
            let mut out = Vec::with_capacity(2 * n);
            for k in 0..n {
                out.push((times[k], values[k]));
                if k + 1 < n {
                    let gap = times[k + 1] - times[k];
                    // 1e-4 s (or a tenth of the gap) before the next key, but
                    // never on it: past 2,048 s, 1e-4 s is under half an f32
                    // step and the subtraction would round back to the key.
                    let just_before = f32::from_bits(times[k + 1].to_bits() - 1);
                    let hold = (times[k + 1] - (1e-4f32).min(gap / 10.0)).min(just_before);
                    if hold > times[k] {
                        out.push((hold, values[k]));
                    }
                }
            }
            out
        }
        Interpolation::CubicSpline => {
            // values: [in-tangent, value, out-tangent] per key.
            let v = |k: usize| Quat::from_array(values[3 * k + 1]);
            let a = |k: usize| Quat::from_array(values[3 * k]);
            let b = |k: usize| Quat::from_array(values[3 * k + 2]);
            let mut out = Vec::with_capacity(n * CUBIC_STEPS);
            for k in 0..n {
                if k + 1 == n {
                    out.push((times[k], values[3 * k + 1]));
                    break;
                }
                let dt = times[k + 1] - times[k];
                for s in 0..CUBIC_STEPS {
                    let u = s as f32 / CUBIC_STEPS as f32;
                    let (u2, u3) = (u * u, u * u * u);
                    let h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
                    let h10 = u3 - 2.0 * u2 + u;
                    let h01 = -2.0 * u3 + 3.0 * u2;
                    let h11 = u3 - u2;
                    let mut p = v(k) * h00 + b(k) * (h10 * dt) + v(k + 1) * h01 + a(k + 1) * (h11 * dt);
                    if rotation {
                        p = normalized(p).unwrap_or(p);
                    }
                    let t = times[k] + u * dt;
                    if s == 0 || t > out.last().map_or(f32::MIN, |l: &(f32, [f32; 4])| l.0) {
                        out.push((t, p.to_array()));
                    }
                }
            }
            out
        }
    }
}
