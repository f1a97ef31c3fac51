//! A crowd in one call: many characters of one layer, each at its own time,
//! weights and mask (issue #29).
//!
//! Each character's bones go through in lanes of eight: the walk's key rows
//! and the deltas are stored a second time bones-in-lanes (x of eight bones,
//! then y, z, w: ozz-animation's SoA layout), so a lane's inputs are plain
//! vector loads, not gathers. The LERPs, powers, products and the
//! normalisation are done lane by lane in exactly the operations and order
//! of [`Layer::evaluate`] (glam's quaternion product and normalisation, no
//! fused multiply-add), so each character's output is the single call's,
//! bit for bit. The compiler vectorises them in the instructions the build
//! targets, or in AVX2 or AVX-512 through [`Layer::evaluate_batch_avx2`] and
//! [`Layer::evaluate_batch_avx512`] (compiled for those; the C ABI picks one
//! at run time: calling them is `unsafe`, which the core has none of). Lanes across characters
//! (each lane a character, its rows gathered) were tried first: the gathers
//! and transposes cost what the lanes saved (1.06-1.27x the single call).
//! Characters the fast loop does not take (a weight past its bound, a walk
//! whose tracks have keys of their own) go through the single call.

// (lane loops index several arrays by the lane at once: that is the point)
#![allow(clippy::needless_range_loop)]

use glam::Quat;

use super::{FAST_WEIGHT, Form, Layer, LiveWalk};
use crate::error::{Error, Result, finite};
use crate::math::loop_time;

/// Bones evaluated together.
const LANES: usize = 8;

/// How a batch runs ([`Layer::evaluate_batch_on`]; the instructions are the
/// build's, or AVX2 / AVX-512 through the functions compiled for them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SimdPath {
    /// Lanes (what [`Layer::evaluate_batch`] runs).
    Auto,
    /// One character at a time ([`Layer::evaluate`] for each).
    Scalar,
    /// Bones in lanes of eight, in the instructions the build targets
    /// (SSE2 on x86-64's baseline; AVX2 or AVX-512 where the build enables
    /// them, `-C target-cpu`).
    Lanes,
}

/// Eight lanes of one component.
type Lane = [f32; LANES];

/// Rows of quaternions (the walk's key rows, a layer's deltas), bones in
/// lanes: row `r`, chunk `k` of eight bones at `r * chunks + k`; bones past
/// the last padded with the identity.
#[derive(Debug, Clone, PartialEq, Default)]
pub(super) struct Lanes {
    chunks: usize,
    /// Per row and chunk: x, y, z and w of its eight bones.
    rows: Vec<[Lane; 4]>,
}

impl Lanes {
    /// `rows` (each `bones` long) in lanes.
    pub(super) fn new(rows: &[Quat], bones: usize) -> Lanes {
        let chunks = bones.div_ceil(LANES);
        let n = rows.len() / bones.max(1);
        let mut out = vec![[[0.0; LANES]; 4]; n * chunks];
        for r in 0..n {
            for k in 0..chunks {
                for l in 0..LANES {
                    let b = k * LANES + l;
                    let q = if b < bones { rows[r * bones + b] } else { Quat::IDENTITY };
                    for (c, v) in q.to_array().into_iter().enumerate() {
                        out[r * chunks + k][c][l] = v;
                    }
                }
            }
        }
        Lanes { chunks, rows: out }
    }

    /// Bytes of the table.
    pub(super) fn bytes(&self) -> usize {
        self.rows.len() * std::mem::size_of::<[Lane; 4]>()
    }

    /// Whether it holds no row.
    pub(super) fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Row `r`'s chunk `k`: its four components.
    #[inline(always)]
    fn quat(&self, r: usize, k: usize) -> Q {
        let [x, y, z, w] = self.rows[r * self.chunks + k];
        Q { x, y, z, w }
    }
}

/// A layer's deltas in lanes, laid out by the first batch call (or
/// [`Layer::prepare_batch`]): a layer never batched does not hold them twice.
#[derive(Debug, Clone, Default)]
pub(super) struct LazyLanes(std::sync::OnceLock<Lanes>);

impl PartialEq for LazyLanes {
    /// Always equal: the lanes are the deltas again, which the layer compares.
    fn eq(&self, _: &LazyLanes) -> bool {
        true
    }
}

impl LazyLanes {
    /// Bytes held (0 before the first batch).
    pub(super) fn bytes(&self) -> usize {
        self.0.get().map_or(0, Lanes::bytes)
    }
}

/// Eight lanes of quaternions, component by component.
#[derive(Clone, Copy)]
struct Q {
    x: Lane,
    y: Lane,
    z: Lane,
    w: Lane,
}

impl Q {
    /// `a + (b - a) * f` in every lane (the layer's LERP).
    #[inline(always)]
    fn lerp(a: &Q, b: &Q, f: f32) -> Q {
        let mut o = *a;
        for l in 0..LANES {
            o.x[l] = a.x[l] + (b.x[l] - a.x[l]) * f;
            o.y[l] = a.y[l] + (b.y[l] - a.y[l]) * f;
            o.z[l] = a.z[l] + (b.z[l] - a.z[l]) * f;
            o.w[l] = a.w[l] + (b.w[l] - a.w[l]) * f;
        }
        o
    }

    /// The dot product with itself, summed as glam sums it: (x + z) + (y + w).
    #[inline(always)]
    fn length_squared(&self) -> Lane {
        let mut o = [0.0; LANES];
        for (l, o) in o.iter_mut().enumerate() {
            *o = (self.x[l] * self.x[l] + self.z[l] * self.z[l]) + (self.y[l] * self.y[l] + self.w[l] * self.w[l]);
        }
        o
    }

    /// `self * r`, each lane's product in the operations and order of
    /// glam's SSE2 quaternion product (rtm's `quat_mul`, no fused multiply-add).
    #[inline(always)]
    fn mul(&self, r: &Q) -> Q {
        let mut o = *self;
        for l in 0..LANES {
            let (lx, ly, lz, lw) = (self.x[l], self.y[l], self.z[l], self.w[l]);
            let (rx, ry, rz, rw) = (r.x[l], r.y[l], r.z[l], r.w[l]);
            o.x[l] = (lx * rw + lw * rx) + (-(lz * ry) + ly * rz);
            o.y[l] = (-(lx * rz) + lw * ry) + (lz * rx + ly * rw);
            o.z[l] = (lx * ry + lw * rz) + (lz * rw + -(ly * rx));
            o.w[l] = (-(lx * rx) + lw * rw) + (-(lz * rz) + -(ly * ry));
        }
        o
    }
}

/// The kernel's inputs, checked: the characters the lanes take.
struct Kernel<'a, R> {
    layer: &'a Layer,
    times: &'a [f32],
    weights: &'a [f32],
    bone_weights: Option<&'a [f32]>,
    /// The first character's index (`times` and `out` start there; the
    /// weights do not).
    first: usize,
    /// Which characters go through the lanes (the others are done already).
    take: &'a dyn Fn(usize) -> bool,
    out: &'a mut [R],
    stride: usize,
}

impl<R: From<Quat>> Kernel<'_, R> {
    #[inline(always)]
    fn run(self) {
        match self.layer.config.form {
            Form::Euler => self.run_form::<true>(),
            Form::Quaternion => self.run_form::<false>(),
        }
    }

    /// The loop for one form (no per-pose dispatch inside).
    #[inline(always)]
    fn run_form<const EULER: bool>(self) {
        let layer = self.layer;
        let walk: &LiveWalk = &layer.walk;
        let (deltas, walk_lanes) = (layer.lanes(), &walk.lanes);
        let (bones, poses, chunks) = (walk.bones, layer.poses, deltas.chunks);
        let rows = layer.phases.len();
        let duration = walk.clip.duration();
        for (k, &time) in self.times.iter().enumerate() {
            let c = self.first + k;
            if !(self.take)(c) {
                continue;
            }
            // (looped once, as the single call does)
            let t = loop_time(time, duration);
            let (k0, k1, fk) = LiveWalk::bracket_in(&walk.times, t);
            let (j0, j1, fj) = if EULER { layer.phase_bracket(t) } else { (0, 0, 0.0) };
            let row = &mut self.out[k * self.stride..k * self.stride + bones];
            for k in 0..chunks {
                let n = LANES.min(bones - k * LANES);
                let mut acc = Q::lerp(&walk_lanes.quat(k0, k), &walk_lanes.quat(k1, k), fk);
                for i in 0..poses {
                    let mut w = [self.weights[c * poses + i]; LANES];
                    if let Some(m) = self.bone_weights {
                        let m = &m[(c * poses + i) * bones + k * LANES..][..n];
                        if let Ok(m) = <&[f32; LANES]>::try_from(m) {
                            for l in 0..LANES {
                                w[l] *= m[l];
                            }
                        } else {
                            for (w, m) in w.iter_mut().zip(m) {
                                *w *= *m;
                            }
                        }
                    }
                    let (d, recip) = if EULER {
                        let d = Q::lerp(&deltas.quat(i * rows + j0, k), &deltas.quat(i * rows + j1, k), fj);
                        let mut recip = d.length_squared();
                        for r in &mut recip {
                            *r = 1.0 / r.sqrt();
                        }
                        (d, recip)
                    } else {
                        (deltas.quat(i, k), [1.0f32; LANES])
                    };
                    // the fast power: d * (w * recip) + identity * (1 - w)
                    let mut p = d;
                    for l in 0..LANES {
                        let s = w[l] * recip[l];
                        let rest = 1.0 - w[l];
                        p.x[l] = d.x[l] * s + 0.0 * rest;
                        p.y[l] = d.y[l] * s + 0.0 * rest;
                        p.z[l] = d.z[l] * s + 0.0 * rest;
                        p.w[l] = d.w[l] * s + rest;
                    }
                    acc = acc.mul(&p);
                }
                // normalised as glam does: divided by the square root of the dot product
                let len = acc.length_squared();
                let mut q = acc;
                for l in 0..LANES {
                    let s = len[l].sqrt();
                    (q.x[l], q.y[l], q.z[l], q.w[l]) = (acc.x[l] / s, acc.y[l] / s, acc.z[l] / s, acc.w[l] / s);
                }
                // (all eight lanes out first: the divisions stay in vectors)
                let mut done = [Quat::IDENTITY; LANES];
                for (l, d) in done.iter_mut().enumerate() {
                    *d = Quat::from_xyzw(q.x[l], q.y[l], q.z[l], q.w[l]);
                }
                for (o, d) in row[k * LANES..k * LANES + n].iter_mut().zip(done) {
                    *o = R::from(d);
                }
            }
        }
    }
}

impl Layer {
    /// Lays the deltas out in lanes for [`Layer::evaluate_batch`] now (the
    /// first batch call does it otherwise: one allocation of about the
    /// deltas' size, then none). Call it when the layer is built, where a
    /// frame must not allocate. Any thread; once.
    pub fn prepare_batch(&self) {
        let _ = self.lanes();
    }

    fn lanes(&self) -> &Lanes {
        self.lanes.0.get_or_init(|| Lanes::new(&self.deltas, self.walk.bones))
    }

    /// A crowd of characters of this layer in one call: character `c` at
    /// walk time `times[c]` with the pose weights `weights[c * poses ..
    /// (c + 1) * poses]` and, when given, the bone weights `bone_weights[c *
    /// poses * bones ..][.. poses * bones]` (each as [`Layer::evaluate`] takes
    /// them), its rotations into `out[c * stride ..][.. bones]` (`stride` at
    /// least the bone count; what lies between is not written). Each
    /// character's rotations are [`Layer::evaluate`]'s, bit for bit; the
    /// bones go through in lanes of eight. Nothing is allocated (but by the first call on a layer
    /// not prepared: [`Layer::prepare_batch`]); on failure nothing is written.
    pub fn evaluate_batch(
        &self,
        times: &[f32],
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [Quat],
        stride: usize,
    ) -> Result<()> {
        self.evaluate_batch_on(SimdPath::Auto, times, weights, bone_weights, out, stride)
    }

    /// As [`Layer::evaluate_batch`] the way `path` names (for tests and
    /// benchmarks).
    pub fn evaluate_batch_on(
        &self,
        path: SimdPath,
        times: &[f32],
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [Quat],
        stride: usize,
    ) -> Result<()> {
        self.evaluate_batch_into(path, times, weights, bone_weights, out, stride)
    }

    /// As [`Layer::evaluate_batch_into`] compiled for AVX2 and FMA (the
    /// lanes in 256-bit vectors). Call it where the CPU has both
    /// (`is_x86_feature_detected!("avx2")` and `("fma")`): the C ABI's
    /// `pw_layer_evaluate_batch` does, at run time. Bit for bit the others.
    ///
    /// # Safety
    ///
    /// A function compiled for instructions the build does not assume: call
    /// it only where the CPU has AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    pub fn evaluate_batch_avx2<R: From<Quat>>(
        &self,
        times: &[f32],
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [R],
        stride: usize,
    ) -> Result<()> {
        self.evaluate_batch_into(SimdPath::Lanes, times, weights, bone_weights, out, stride)
    }

    /// As [`Layer::evaluate_batch_avx2`] for AVX-512 (F): 512-bit vectors.
    ///
    /// # Safety
    ///
    /// Call it only where the CPU has AVX-512F, AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx2,fma")]
    pub fn evaluate_batch_avx512<R: From<Quat>>(
        &self,
        times: &[f32],
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [R],
        stride: usize,
    ) -> Result<()> {
        self.evaluate_batch_into(SimdPath::Lanes, times, weights, bone_weights, out, stride)
    }

    /// As [`Layer::evaluate_batch_on`] into rotations of any type made from
    /// a quaternion (the C ABI's).
    #[inline(always)]
    pub fn evaluate_batch_into<R: From<Quat>>(
        &self,
        path: SimdPath,
        times: &[f32],
        weights: &[f32],
        bone_weights: Option<&[f32]>,
        out: &mut [R],
        stride: usize,
    ) -> Result<()> {
        let (n, poses, bones) = (times.len(), self.poses, self.bone_count());
        if stride < bones {
            return Err(Error::BufferTooSmall { needed: bones, provided: stride });
        }
        let expect = |what: &'static str, expected: usize, found: usize| {
            if expected == found { Ok(()) } else { Err(Error::CountMismatch { what, expected, found }) }
        };
        expect("batch weights (characters x poses)", n.saturating_mul(poses), weights.len())?;
        if let Some(m) = bone_weights {
            expect("batch bone weights (characters x poses x bones)", n.saturating_mul(poses * bones), m.len())?;
        }
        let needed = if n == 0 { 0 } else { (n - 1).saturating_mul(stride).saturating_add(bones) };
        if out.len() < needed {
            return Err(Error::BufferTooSmall { needed, provided: out.len() });
        }
        for (c, t) in times.iter().enumerate() {
            finite(*t, || format!("time of character {c}"))?;
        }
        if let Some(k) = weights.iter().position(|w| !w.is_finite()) {
            return Err(Error::NonFinite { what: format!("weight of character {}, pose {}", k / poses, k % poses) });
        }
        if let Some(m) = bone_weights
            && let Some(k) = m.iter().position(|w| !w.is_finite())
        {
            return Err(Error::NonFinite { what: format!("bone weight {k} of the batch") });
        }
        // (everything is checked: from here on nothing fails)
        let lanes = path != SimdPath::Scalar && !self.walk.lanes.is_empty();
        // the fast loop's characters (the single call's choice exactly: the
        // largest |weight| times the largest |bone weight| within its bound),
        // in blocks of 64 remembered as bits, so nothing is allocated
        for block in (0..n).step_by(64) {
            let end = (block + 64).min(n);
            let mut fast = 0u64;
            for c in block..end {
                let most = largest(&weights[c * poses..(c + 1) * poses]);
                let most_bone = bone_weights.map_or(1.0, |m| largest(&m[c * poses * bones..(c + 1) * poses * bones]));
                if lanes && most * most_bone <= FAST_WEIGHT {
                    fast |= 1 << (c - block);
                } else {
                    let w = &weights[c * poses..(c + 1) * poses];
                    let mask = bone_weights.map(|m| &m[c * poses * bones..(c + 1) * poses * bones]);
                    // (checked above: the single call cannot fail)
                    let row = &mut out[c * stride..c * stride + bones];
                    if self.evaluate_each(times[c], w, mask, |b, q| row[b] = R::from(q)).is_err() {
                        debug_assert!(false, "a checked character failed");
                    }
                }
            }
            if fast != 0 {
                let take = |c: usize| fast & (1 << (c - block)) != 0;
                let out = &mut out[block * stride..];
                let kernel = Kernel {
                    layer: self,
                    first: block,
                    times: &times[block..end],
                    weights,
                    bone_weights,
                    take: &take,
                    out,
                    stride,
                };
                kernel.run();
            }
        }
        Ok(())
    }
}

/// The largest absolute value of finite `v`, lanes of eight at a time (the
/// value `f32::max` folds to, for finite values).
#[inline]
fn largest(v: &[f32]) -> f32 {
    let mut m = [0.0f32; LANES];
    let mut chunks = v.chunks_exact(LANES);
    for c in &mut chunks {
        for l in 0..LANES {
            let a = c[l].abs();
            m[l] = if a > m[l] { a } else { m[l] };
        }
    }
    let mut most = chunks.remainder().iter().fold(0.0f32, |a, x| a.max(x.abs()));
    for x in m {
        most = most.max(x);
    }
    most
}
