//! Into the user's own glTF: a bake added as one new animation to the
//! document its skeleton came from, everything else kept as it was.
//!
//! The document's JSON is edited as text, not re-serialised: the new
//! animation, its accessors and buffer views are appended to their arrays
//! (the arrays made where the document has none), so every other byte of the
//! JSON stays the user's own (meshes, materials, skins, names, extensions,
//! extras, other animations, number formatting). The keys' data goes at the
//! end of a `.glb`'s binary chunk (buffer 0's `byteLength` grows, no byte
//! before it moves) or, in a `.gltf` or a `.glb` without a binary buffer,
//! into a new buffer inlined as a base64 `data:` URI. The container stays
//! the input's.

use std::ops::Range;
use std::path::Path;

use base64::Engine as _;

use super::atomic;
use super::gltf_export::{Document, json_string, sample};
use crate::error::{Error, Result};
use crate::motion::Motion;
use crate::skeleton::Skeleton;

/// What [`insert`] adds to a document: the bake of `motion` on `skeleton`
/// at `rate` Hz from `start` to `end` seconds, bone `b` animating the
/// document's node `nodes[b]` (as [`super::gltf::GltfMotion::nodes`] gives
/// them), as an animation called `name`.
#[derive(Clone, Copy)]
pub struct Bake<'a> {
    /// The skeleton the motion is on (the document's skin, as loaded).
    pub skeleton: &'a Skeleton,
    /// The glTF node each bone animates.
    pub nodes: &'a [usize],
    /// What to bake.
    pub motion: &'a dyn Motion,
    /// First frame's time, seconds.
    pub start: f32,
    /// Last frame's time, seconds (inclusive).
    pub end: f32,
    /// Frames a second.
    pub rate: f32,
    /// The new animation's name: must differ from every animation's in the document.
    pub name: &'a str,
}

fn perr(file: &str, at: impl Into<String>, message: impl Into<String>) -> Error {
    Error::Parse { file: file.to_string(), at: at.into(), message: message.into() }
}

/// The document `data` (`.glb` or `.gltf` bytes, named `file` in errors)
/// with `bake` added as a new animation; see the module's documentation.
pub fn insert(data: &[u8], file: &str, bake: &Bake) -> Result<Vec<u8>> {
    let doc = super::gltf::document(data, file)?;
    let json = doc.as_json();
    let n = bake.skeleton.bone_count();
    if bake.nodes.len() != n {
        return Err(Error::CountMismatch { what: "nodes (one per bone)", expected: n, found: bake.nodes.len() });
    }
    if let Some(&bad) = bake.nodes.iter().find(|&&node| node >= json.nodes.len()) {
        return Err(Error::IndexOutOfRange { what: "node", index: bad, len: json.nodes.len() });
    }
    if json.animations.iter().any(|a| a.name.as_deref() == Some(bake.name)) {
        return Err(Error::InvalidName {
            name: bake.name.to_string(),
            reason: format!("{file} already has an animation of that name"),
        });
    }
    let glb = Glb::split(data, file)?;
    let text = glb.as_ref().map_or(data, |g| g.json);
    // where the keys' data goes: the end of the binary chunk, or a new buffer
    let bin_buffer =
        glb.as_ref().is_some_and(|g| g.bin.is_some()) && json.buffers.first().is_some_and(|b| b.uri.is_none());
    let old_bin = glb.as_ref().and_then(|g| g.bin).unwrap_or(&[]);
    let base = if bin_buffer { old_bin.len().next_multiple_of(4) } else { 0 };
    let mut keys_doc = Document {
        buffer: if bin_buffer { 0 } else { json.buffers.len() },
        base,
        first_view: json.buffer_views.len(),
        first_accessor: json.accessors.len(),
        ..Document::default()
    };
    let frames = sample(bake.skeleton, bake.motion, bake.start, bake.end, bake.rate)?;
    let keys = frames.add_to(&mut keys_doc);
    let animation = keys.animation_json(bake.name, bake.nodes);
    let added = keys_doc.bin;

    let top = Members::of(text, 0, file)?;
    let mut edits = Vec::new();
    top.append(text, "animations", &[animation], &mut edits, file)?;
    top.append(text, "bufferViews", &keys_doc.views, &mut edits, file)?;
    top.append(text, "accessors", &keys_doc.accessors, &mut edits, file)?;
    let new_bin = if bin_buffer {
        let buffers = top.get("buffers").ok_or_else(|| perr(file, "buffers", "missing"))?;
        let first =
            items(text, buffers.clone(), file)?.into_iter().next().ok_or_else(|| perr(file, "buffers", "empty"))?;
        let buffer = Members::of(text, first.start, file)?;
        let len = buffer.get("byteLength").ok_or_else(|| perr(file, "buffer 0", "has no byteLength"))?;
        edits.push((len.clone(), (base + added.len()).to_string()));
        let mut bin = old_bin.to_vec();
        bin.resize(base, 0);
        bin.extend_from_slice(&added);
        Some(bin)
    } else {
        let uri = format!(
            "data:application/octet-stream;base64,{}",
            base64::engine::general_purpose::STANDARD.encode(&added)
        );
        let buffer = format!("{{\"byteLength\":{},\"uri\":{}}}", added.len(), json_string(&uri));
        top.append(text, "buffers", &[buffer], &mut edits, file)?;
        glb.as_ref().and_then(|g| g.bin.map(<[u8]>::to_vec))
    };
    // applied from the end, so each range is still where it was
    edits.sort_by_key(|(r, _)| std::cmp::Reverse(r.start));
    let mut out = text.to_vec();
    for (r, with) in edits {
        out.splice(r, with.into_bytes());
    }
    Ok(match glb {
        None => out,
        Some(g) => g.join(out, new_bin),
    })
}

/// Reads `source`, adds `bake` ([`insert`]) and writes the result to
/// `output` (temporary beside it, synced, renamed: an old file there is
/// untouched on any failure). The output keeps the source's container
/// (`.glb` for a `.glb`); a document that refers to files beside it (a
/// buffer's or an image's URI) must be written into the same folder.
pub fn save_into(source: impl AsRef<Path>, output: impl AsRef<Path>, bake: &Bake) -> Result<()> {
    let (source, output) = (source.as_ref(), output.as_ref());
    let name = source.display().to_string();
    let data = std::fs::read(source).map_err(|e| Error::Io { file: name.clone(), message: e.to_string() })?;
    let io = |message: String| Error::Io { file: output.display().to_string(), message };
    let glb_in = data.starts_with(b"glTF");
    match super::gltf_export::Container::of(output) {
        Some(super::gltf_export::Container::Glb) if glb_in => {}
        Some(super::gltf_export::Container::Gltf) if !glb_in => {}
        Some(_) => {
            return Err(io(format!(
                "{name} is a {} file: write the animation into a {} file",
                if glb_in { ".glb" } else { ".gltf" },
                if glb_in { ".glb" } else { ".gltf" }
            )));
        }
        None => return Err(io("not a .glb or .gltf file name".into())),
    }
    let doc = super::gltf::document(&data, &name)?;
    let json = doc.as_json();
    let external = json
        .buffers
        .iter()
        .filter_map(|b| b.uri.as_deref())
        .chain(json.images.iter().filter_map(|i| i.uri.as_deref()))
        .find(|u| !u.starts_with("data:"));
    if let Some(uri) = external {
        let folder = |p: &Path| {
            let dir = p.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
            dir.canonicalize().ok()
        };
        if folder(source).is_none() || folder(source) != folder(output) {
            return Err(io(format!("{name} refers to {uri:?} beside it: write the output into the same folder")));
        }
    }
    let bytes = insert(&data, &name, bake)?;
    atomic::write_file(output, &bytes)
}

/// The node of each bone of `skeleton` in a document whose skin
/// ([`super::gltf::load_skin`]) is `skin` on `nodes`, bones matched by name:
/// for a motion on a skeleton read from elsewhere (a BVH with the same
/// joint names). Every bone must have a joint of its name.
pub fn nodes_by_name(skeleton: &Skeleton, skin: &Skeleton, nodes: &[usize]) -> Result<Vec<usize>> {
    let mut missing = Vec::new();
    let found: Vec<usize> = skeleton
        .names()
        .iter()
        .filter_map(|name| match skin.find(name) {
            Some(b) => nodes.get(b).copied(),
            None => {
                missing.push(name.clone());
                None
            }
        })
        .collect();
    if !missing.is_empty() {
        return Err(Error::UnmatchedBones { names: missing });
    }
    if found.len() != skeleton.bone_count() {
        return Err(Error::CountMismatch {
            what: "nodes (one per bone)",
            expected: skin.bone_count(),
            found: nodes.len(),
        });
    }
    Ok(found)
}

/// A GLB's parts: the JSON chunk, the binary chunk, and whatever chunks follow.
struct Glb<'a> {
    json: &'a [u8],
    bin: Option<&'a [u8]>,
    rest: &'a [u8],
}

impl<'a> Glb<'a> {
    /// `None` for a `.gltf` (JSON text); the chunks of a `.glb` (already
    /// checked by the reader's [`super::gltf::document`]).
    fn split(data: &'a [u8], file: &str) -> Result<Option<Glb<'a>>> {
        if !data.starts_with(b"glTF") {
            return Ok(None);
        }
        let word = |at: usize| -> Result<usize> {
            data.get(at..at + 4)
                .map(|b| u32::from_le_bytes(b.try_into().unwrap()) as usize)
                .ok_or_else(|| perr(file, "GLB", "truncated chunk header"))
        };
        let total = word(8)?.min(data.len());
        let json_len = word(12)?;
        let json = data.get(20..20 + json_len).ok_or_else(|| perr(file, "GLB JSON chunk", "past the end"))?;
        let mut at = 20 + json_len;
        let mut bin = None;
        if at + 8 <= total && &data[at + 4..at + 8] == b"BIN\0" {
            let len = word(at)?;
            bin = Some(data.get(at + 8..at + 8 + len).ok_or_else(|| perr(file, "GLB BIN chunk", "past the end"))?);
            at += 8 + len;
        }
        Ok(Some(Glb { json, bin, rest: &data[at.min(total)..total] }))
    }

    /// The file again with `json` and `bin` (the chunks after them kept).
    fn join(&self, mut json: Vec<u8>, bin: Option<Vec<u8>>) -> Vec<u8> {
        while json.len() % 4 != 0 {
            json.push(b' ');
        }
        let mut out = Vec::new();
        out.extend_from_slice(b"glTF");
        out.extend_from_slice(&2u32.to_le_bytes());
        out.extend_from_slice(&[0; 4]); // the total, below
        out.extend_from_slice(&(json.len() as u32).to_le_bytes());
        out.extend_from_slice(b"JSON");
        out.extend_from_slice(&json);
        if let Some(mut bin) = bin {
            while bin.len() % 4 != 0 {
                bin.push(0);
            }
            out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
            out.extend_from_slice(b"BIN\0");
            out.extend_from_slice(&bin);
        }
        out.extend_from_slice(self.rest);
        let total = out.len() as u32;
        out[8..12].copy_from_slice(&total.to_le_bytes());
        out
    }
}

/// A JSON object's members as byte ranges of their values, and where its
/// closing brace is. The text has been parsed as JSON already: the scan
/// only has to find where things are.
struct Members {
    list: Vec<(String, Range<usize>)>,
    close: usize,
}

fn ws(t: &[u8], mut i: usize) -> usize {
    while i < t.len() && matches!(t[i], b' ' | b'\t' | b'\n' | b'\r') {
        i += 1;
    }
    i
}

/// The end of the string starting at `t[i] == '"'`.
fn string_end(t: &[u8], mut i: usize) -> Option<usize> {
    i += 1;
    while i < t.len() {
        match t[i] {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
    None
}

/// The end of the value starting at `t[i]`.
fn value_end(t: &[u8], i: usize) -> Option<usize> {
    match *t.get(i)? {
        b'"' => string_end(t, i),
        b'{' | b'[' => {
            let mut depth = 0usize;
            let mut k = i;
            while k < t.len() {
                match t[k] {
                    b'"' => {
                        k = string_end(t, k)?;
                        continue;
                    }
                    b'{' | b'[' => depth += 1,
                    b'}' | b']' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(k + 1);
                        }
                    }
                    _ => {}
                }
                k += 1;
            }
            None
        }
        _ => {
            let mut k = i;
            while k < t.len() && !matches!(t[k], b',' | b'}' | b']' | b' ' | b'\t' | b'\n' | b'\r') {
                k += 1;
            }
            Some(k)
        }
    }
}

/// The ranges of an array's items; `r` is the array's range.
fn items(t: &[u8], r: Range<usize>, file: &str) -> Result<Vec<Range<usize>>> {
    let bad = || perr(file, "JSON", "not an array where one was expected");
    if t.get(r.start) != Some(&b'[') {
        return Err(bad());
    }
    let mut out = Vec::new();
    let mut i = ws(t, r.start + 1);
    while i < r.end && t[i] != b']' {
        let end = value_end(t, i).ok_or_else(bad)?;
        out.push(i..end);
        i = ws(t, end);
        if t.get(i) == Some(&b',') {
            i = ws(t, i + 1);
        }
    }
    Ok(out)
}

impl Members {
    /// The members of the object starting at or after `from` (leading space skipped).
    fn of(t: &[u8], from: usize, file: &str) -> Result<Members> {
        let bad = || perr(file, "JSON", "not an object where one was expected");
        let mut i = ws(t, from);
        if t.get(i) != Some(&b'{') {
            return Err(bad());
        }
        i = ws(t, i + 1);
        let mut list = Vec::new();
        while t.get(i).is_some_and(|&c| c != b'}') {
            let key_end = string_end(t, i).ok_or_else(bad)?;
            let key: String = serde_json::from_slice(&t[i..key_end]).map_err(|_| bad())?;
            i = ws(t, key_end);
            if t.get(i) != Some(&b':') {
                return Err(bad());
            }
            let start = ws(t, i + 1);
            let end = value_end(t, start).ok_or_else(bad)?;
            list.push((key, start..end));
            i = ws(t, end);
            if t.get(i) == Some(&b',') {
                i = ws(t, i + 1);
            }
        }
        if i >= t.len() {
            return Err(bad());
        }
        Ok(Members { list, close: i })
    }

    fn get(&self, key: &str) -> Option<&Range<usize>> {
        self.list.iter().find(|(k, _)| k == key).map(|(_, r)| r)
    }

    /// Edits that append `new` to the array `key` (made if missing).
    fn append(
        &self,
        t: &[u8],
        key: &str,
        new: &[String],
        edits: &mut Vec<(Range<usize>, String)>,
        file: &str,
    ) -> Result<()> {
        if new.is_empty() {
            return Ok(());
        }
        let joined = new.join(",");
        match self.get(key) {
            Some(r) => {
                let has = !items(t, r.clone(), file)?.is_empty();
                let at = r.end - 1; // the closing bracket
                edits.push((at..at, if has { format!(",{joined}") } else { joined }));
            }
            None => {
                let sep = if self.list.is_empty() { "" } else { "," };
                edits.push((self.close..self.close, format!("{sep}{}:[{joined}]", json_string(key))));
            }
        }
        Ok(())
    }
}
