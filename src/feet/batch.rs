//! A crowd's feet in one call (issue #29, item 2): the pass for many
//! characters of one walk, each at its own time, weights and locks, over
//! strided buffers, after a layer's batch.
//!
//! Every character is checked before any is written, so a failure leaves
//! the whole batch as it was; each character's output is then
//! [`Feet::apply_options_in`]'s, bit for bit (the same pass, not checked a
//! second time). The legs' chain (the legs' bones and what carries them) of
//! eight characters at a time is composed into model space in lanes, one
//! character a lane, in exactly the operations of the single call's
//! composition (glam's SSE2 quaternion product and rotation, no fused
//! multiply-add); the rest of each character's pass is its own.

// (lane loops index several arrays by the lane at once: that is the point)
#![allow(clippy::needless_range_loop)]

use glam::{Quat, Vec3, Vec4};

use super::{Feet, FeetContext, FootLocks, Ground, LegState, Lock, MAX_LEGS, Under};
use crate::error::{Error, Result};
use crate::layer::SimdPath;
use crate::math::normalized;
use crate::skeleton::ModelTransform;

/// Characters composed together.
pub(super) const LANES: usize = 8;

/// One component of eight characters.
type Lane = [f32; LANES];

/// One chain bone's model transform for eight characters: rotation x, y, z,
/// w, then position x, y, z.
pub(super) type ChainLane = [Lane; 7];

/// Where a batch keeps one character's [`FootLocks`]: the library's own, or a
/// caller's struct read and written in place (the C ABI's `pw_foot_locks`).
pub trait LockSlot {
    /// The locks this slot holds; an error where they are not valid ones.
    fn load(&self) -> Result<FootLocks>;
    /// Keeps `locks`, as the pass left them.
    fn store(&mut self, locks: &FootLocks);
    /// `f` on the locks this slot holds (an error where they are not valid
    /// ones), without writing the slot.
    fn inspect<T>(&self, f: impl FnOnce(&FootLocks) -> T) -> Result<T> {
        self.load().map(|l| f(&l))
    }
    /// `f` on the locks of a slot [`LockSlot::inspect`] accepted, kept
    /// afterwards (the library's own locks in place, without a copy).
    fn with<T>(&mut self, f: impl FnOnce(&mut FootLocks) -> T) -> T {
        let mut locks = self.load().unwrap_or_default();
        let out = f(&mut locks);
        self.store(&locks);
        out
    }
}

impl LockSlot for FootLocks {
    fn load(&self) -> Result<FootLocks> {
        Ok(*self)
    }

    fn store(&mut self, locks: &FootLocks) {
        *self = *locks;
    }

    fn inspect<T>(&self, f: impl FnOnce(&FootLocks) -> T) -> Result<T> {
        Ok(f(self))
    }

    fn with<T>(&mut self, f: impl FnOnce(&mut FootLocks) -> T) -> T {
        f(self)
    }
}

/// The inputs and outputs of [`Feet::apply_batch`]: `times.len()`
/// characters of these feet; character `c` at walk time `times[c]`.
///
/// The types are the library's by default; the C ABI's structs work in place
/// (any rotation that converts to and from a quaternion, any root to and from
/// a vector, any lock slot, any state made from a [`LegState`]).
#[derive(Debug)]
pub struct FeetBatch<'a, R = Quat, P = Vec3, L = FootLocks, S = LegState, G = Ground> {
    /// Each character's walk time.
    pub times: &'a [f32],
    /// Each character's weights, the same count for each (one per pose of
    /// the layer the feet were made for, with a footing): character `c`'s
    /// at `weights[c * k..][..k]`, `k` = `weights.len() / times.len()`.
    pub weights: &'a [f32],
    /// Each character's locks, carried from frame to frame (the held pass,
    /// [`Feet::apply_held`]); `None`: the stateless pass ([`Feet::apply_weights`]).
    pub locks: Option<&'a mut [L]>,
    /// Each character's bone rotations, corrected in place: character `c`'s
    /// at `rotations[c * stride..][..bones]`; what lies between is not read
    /// nor written.
    pub rotations: &'a mut [R],
    /// The distance between two characters' rotations (at least the bone count).
    pub stride: usize,
    /// Each character's root translation, corrected in place.
    pub roots: &'a mut [P],
    /// When given, what the pass did to each leg: character `c`'s at
    /// `states[c * legs..][..legs]`.
    pub states: Option<&'a mut [S]>,
    /// When given, how far the pass lowered each character's root
    /// ([`FeetContext::pelvis_drop`]).
    pub drops: Option<&'a mut [f32]>,
    /// When given, the engine's ground under each foot (as
    /// [`Feet::apply_on_ground`] takes it): character `c`'s at
    /// `ground[c * legs..][..legs]`; `None`: the walk's floor.
    pub ground: Option<&'a [G]>,
}

impl<'a, R, P> FeetBatch<'a, R, P> {
    /// A batch of the stateless pass, without states or drops: add them with
    /// [`FeetBatch::locks`], [`FeetBatch::states`] and [`FeetBatch::drops`].
    pub fn new(
        times: &'a [f32],
        weights: &'a [f32],
        rotations: &'a mut [R],
        stride: usize,
        roots: &'a mut [P],
    ) -> Self {
        FeetBatch { times, weights, locks: None, rotations, stride, roots, states: None, drops: None, ground: None }
    }
}

impl<'a, R, P, L, S, G> FeetBatch<'a, R, P, L, S, G> {
    /// The same batch carrying each character's locks (the held pass).
    pub fn locks<M>(self, locks: &'a mut [M]) -> FeetBatch<'a, R, P, M, S, G> {
        let FeetBatch { times, weights, rotations, stride, roots, states, drops, ground, .. } = self;
        FeetBatch { times, weights, locks: Some(locks), rotations, stride, roots, states, drops, ground }
    }

    /// The same batch writing each leg's state.
    pub fn states<T>(self, states: &'a mut [T]) -> FeetBatch<'a, R, P, L, T, G> {
        let FeetBatch { times, weights, locks, rotations, stride, roots, drops, ground, .. } = self;
        FeetBatch { times, weights, locks, rotations, stride, roots, states: Some(states), drops, ground }
    }

    /// The same batch on the engine's ground: one per leg of each character.
    pub fn ground<H>(self, ground: &'a [H]) -> FeetBatch<'a, R, P, L, S, H> {
        let FeetBatch { times, weights, locks, rotations, stride, roots, states, drops, .. } = self;
        FeetBatch { times, weights, locks, rotations, stride, roots, states, drops, ground: Some(ground) }
    }

    /// The same batch writing each character's pelvis drop.
    pub fn drops(self, drops: &'a mut [f32]) -> Self {
        FeetBatch { drops: Some(drops), ..self }
    }
}

impl Feet {
    /// As [`Feet::apply_batch`] the way `path` names: [`SimdPath::Scalar`]
    /// composes each character's chain alone (for tests and benchmarks).
    pub fn apply_batch_on<R, P, L, S, G>(
        &self,
        path: SimdPath,
        ctx: &mut FeetContext,
        batch: FeetBatch<'_, R, P, L, S, G>,
    ) -> Result<()>
    where
        R: Copy + Into<Quat> + From<Quat>,
        P: Copy + Into<Vec3> + From<Vec3>,
        L: LockSlot,
        S: From<LegState>,
        G: Copy + Into<Ground>,
    {
        self.apply_batch_into(path, ctx, batch)
    }

    /// As [`Feet::apply_batch`] compiled for AVX2 and FMA (the lanes in
    /// 256-bit vectors). Call it where the CPU has both: the C ABI's
    /// `pw_feet_apply_batch` does, at run time. Bit for bit the others.
    ///
    /// # Safety
    ///
    /// A function compiled for instructions the build does not assume: call
    /// it only where the CPU has AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    pub fn apply_batch_avx2<R, P, L, S, G>(
        &self,
        ctx: &mut FeetContext,
        batch: FeetBatch<'_, R, P, L, S, G>,
    ) -> Result<()>
    where
        R: Copy + Into<Quat> + From<Quat>,
        P: Copy + Into<Vec3> + From<Vec3>,
        L: LockSlot,
        S: From<LegState>,
        G: Copy + Into<Ground>,
    {
        self.apply_batch_into(SimdPath::Lanes, ctx, batch)
    }

    /// The feet pass for a crowd: each character of `batch` as
    /// [`Feet::apply_options_in`] on the walk's floor (or the engine's ground
    /// the batch carries), with its locks when the batch carries them, bit for bit, in `ctx`'s buffers (one context
    /// per thread). Every character is checked first (the buffers' sizes,
    /// then each one's time, weights, rotations, root and locks, as the
    /// single call checks them; an error names the character where it can):
    /// on an error nothing is written. Allocates nothing.
    pub fn apply_batch<R, P, L, S, G>(&self, ctx: &mut FeetContext, batch: FeetBatch<'_, R, P, L, S, G>) -> Result<()>
    where
        R: Copy + Into<Quat> + From<Quat>,
        P: Copy + Into<Vec3> + From<Vec3>,
        L: LockSlot,
        S: From<LegState>,
        G: Copy + Into<Ground>,
    {
        self.apply_batch_into(SimdPath::Auto, ctx, batch)
    }

    /// The batch, its chains composed as `path` says.
    #[inline(always)]
    fn apply_batch_into<R, P, L, S, G>(
        &self,
        path: SimdPath,
        ctx: &mut FeetContext,
        batch: FeetBatch<'_, R, P, L, S, G>,
    ) -> Result<()>
    where
        R: Copy + Into<Quat> + From<Quat>,
        P: Copy + Into<Vec3> + From<Vec3>,
        L: LockSlot,
        S: From<LegState>,
        G: Copy + Into<Ground>,
    {
        let FeetBatch { times, weights, mut locks, rotations, stride, roots, mut states, mut drops, ground } = batch;
        let (n, bones, legs) = (times.len(), self.skeleton.bone_count(), self.legs.len());
        self.context_fits(ctx, bones)?;
        if stride < bones {
            return Err(Error::BufferTooSmall { needed: bones, provided: stride });
        }
        let needed = if n == 0 { 0 } else { (n - 1).saturating_mul(stride).saturating_add(bones) };
        if rotations.len() < needed {
            return Err(Error::BufferTooSmall { needed, provided: rotations.len() });
        }
        let count = |what: &'static str, expected: usize, found: usize| {
            if expected == found { Ok(()) } else { Err(Error::CountMismatch { what, expected, found }) }
        };
        count("batch roots (one per character)", n, roots.len())?;
        // (each character has as many weights: at least one)
        let k = weights.len().checked_div(n).map_or(0, |k| k.max(1));
        count("batch weights (characters x weights each)", n.saturating_mul(k), weights.len())?;
        if let Some(l) = locks.as_deref() {
            count("batch locks (one per character)", n, l.len())?;
        }
        if let Some(s) = states.as_deref() {
            count("batch leg states (characters x legs)", n.saturating_mul(legs), s.len())?;
        }
        if let Some(d) = drops.as_deref() {
            count("batch pelvis drops (one per character)", n, d.len())?;
        }
        if let Some(g) = ground {
            count("batch grounds (characters x legs)", n.saturating_mul(legs), g.len())?;
        }
        // character c's ground, one per leg, on the stack
        let under = |c: usize| {
            let mut out = [Ground::FLAT; MAX_LEGS];
            if let Some(g) = ground {
                for (o, g) in out.iter_mut().zip(&g[c * legs..(c + 1) * legs]) {
                    *o = (*g).into();
                }
            }
            out
        };
        // every character as the single call checks it, before anything is written
        for c in 0..n {
            let row = &rotations[c * stride..c * stride + bones];
            let w = &weights[c * k..(c + 1) * k];
            let root: Vec3 = roots[c].into();
            let (_, most) = self
                .check(true, times[c], w, row, root, ctx.model.len(), ctx.states.len())
                .map_err(|e| of_character(c, e))?;
            // (and whether, at weight 0, the held pass goes on to finish them)
            let finishing = match locks.as_deref() {
                Some(l) => l[c].inspect(|h| self.check_locks(h).map(|_| self.finishes(h))).and_then(|r| r),
                None => Ok(false),
            }
            .map_err(|e| of_character(c, e))?;
            if ground.is_some() {
                self.check_ground(&under(c)[..legs]).map_err(|e| of_character(c, e))?;
            }
            // (what the compose refuses: a rotation of no length in the legs'
            // chain, where the pass reads it, as the single call)
            if self.reads_chain(most, ground.is_some(), finishing) {
                for &b in &self.chain {
                    let q: Quat = row[b].into();
                    if (q.length_squared() - 1.0).abs() > 1e-5 && normalized(q).is_none() {
                        return Err(Error::ZeroRotation { what: format!("character {c}, bone {b} rotation") });
                    }
                }
            }
        }
        // (everything is checked: from here on nothing fails)
        // (a context of other feet with the same counts may hold another chain's lanes)
        let lanes = path != SimdPath::Scalar && ctx.lanes.len() == self.chain.len();
        let mut composed = [false; LANES];
        for c in 0..n {
            if c % LANES == 0 && lanes {
                composed = self.compose_lanes(&mut ctx.lanes, rotations, stride, roots, c, (c + LANES).min(n));
            }
            let lane = c % LANES;
            if composed[lane] {
                for (j, &b) in self.chain.iter().enumerate() {
                    let m = &ctx.lanes[j];
                    ctx.model[b] = ModelTransform {
                        rotation: Quat::from_xyzw(m[0][lane], m[1][lane], m[2][lane], m[3][lane]),
                        position: Vec3::new(m[4][lane], m[5][lane], m[6][lane]),
                    };
                }
            }
            let row = &mut rotations[c * stride..c * stride + bones];
            for (q, r) in ctx.local.iter_mut().zip(row.iter()) {
                *q = (*r).into();
            }
            let w = &weights[c * k..(c + 1) * k];
            let (time, root) = (times[c], roots[c].into());
            let (phase, most) = self.phase_and_weight(time, w);
            let mut r = root;
            let (local, model, leg_states) = (&mut ctx.local, &mut ctx.model, &mut ctx.states);
            let grounds = under(c);
            let mut run = |lock: Lock<'_>| {
                let on = if ground.is_some() { Under::Given(&grounds[..legs]) } else { Under::Floor };
                self.pass_checked(time, phase, most, w, on, lock, composed[lane], local, &mut r, model, leg_states)
            };
            let done = match locks.as_deref_mut() {
                Some(l) => l[c].with(|h| run(Lock::Held(h))),
                None => run(Lock::Walk),
            };
            if done.is_err() {
                // (the checks above are the pass's own)
                debug_assert!(false, "a checked character failed: {done:?}");
                ctx.states.fill(LegState::default());
                continue;
            }
            for (o, q) in row.iter_mut().zip(ctx.local.iter()) {
                *o = R::from(*q);
            }
            roots[c] = P::from(r);
            ctx.drop = root.y - r.y;
            if let Some(s) = states.as_deref_mut() {
                for (o, v) in s[c * legs..(c + 1) * legs].iter_mut().zip(&ctx.states) {
                    *o = S::from(*v);
                }
            }
            if let Some(d) = drops.as_deref_mut() {
                d[c] = ctx.drop;
            }
        }
        Ok(())
    }
}

impl Feet {
    /// The legs' chains of characters `first..end` (at most [`LANES`]) in
    /// model space, one character a lane, in `lanes` (one entry per chain
    /// bone), exactly as [`crate::skeleton::Skeleton::compose_subset_by`]
    /// composes one: the rotations as they are (a character with one not
    /// unit to within 1e-5 is left to its own pass, which normalises it),
    /// each bone's the parent's times its own, its position the parent's plus
    /// its offset turned by the parent. Returns which lanes it composed.
    #[inline(always)]
    fn compose_lanes<R: Copy + Into<Quat>, P: Copy + Into<Vec3>>(
        &self,
        lanes: &mut [ChainLane],
        rotations: &[R],
        stride: usize,
        roots: &[P],
        first: usize,
        end: usize,
    ) -> [bool; LANES] {
        let mut took = [false; LANES];
        took[..end - first].fill(true);
        let (parents, offsets) = (self.skeleton.parents(), self.skeleton.offsets());
        for (j, &b) in self.chain.iter().enumerate() {
            let (done, rest) = lanes.split_at_mut(j);
            let out = &mut rest[0];
            // this bone's local rotation of each character (lanes past the
            // batch's end the identity)
            let mut q = [[0.0f32; LANES], [0.0; LANES], [0.0; LANES], [1.0; LANES]];
            for l in 0..end - first {
                let [x, y, z, w] = Into::<Quat>::into(rotations[(first + l) * stride + b]).to_array();
                (q[0][l], q[1][l], q[2][l], q[3][l]) = (x, y, z, w);
            }
            // (summed as glam sums a quaternion's length: (x + z) + (y + w))
            for l in 0..LANES {
                let l2 = (q[0][l] * q[0][l] + q[2][l] * q[2][l]) + (q[1][l] * q[1][l] + q[3][l] * q[3][l]);
                took[l] &= (l2 - 1.0).abs() <= 1e-5;
            }
            match parents[b] {
                None => {
                    // a root sits where the character's root is
                    out[..4].copy_from_slice(&q);
                    for l in 0..end - first {
                        let r: Vec3 = roots[first + l].into();
                        (out[4][l], out[5][l], out[6][l]) = (r.x, r.y, r.z);
                    }
                }
                Some(p) => {
                    // (the chain holds every ancestor, ascending: the parent is composed)
                    let Ok(jp) = self.chain[..j].binary_search(&p) else {
                        return [false; LANES];
                    };
                    let m = &done[jp];
                    let t = offsets[b];
                    // four lanes at a time in glam's four-float vectors (each
                    // operation per lane as the scalar one: the same roundings)
                    let (tx, ty, tz) = (Vec4::splat(t.x), Vec4::splat(t.y), Vec4::splat(t.z));
                    for h in (0..LANES).step_by(4) {
                        let at = |a: &Lane| Vec4::from_slice(&a[h..h + 4]);
                        let (lx, ly, lz, lw) = (at(&m[0]), at(&m[1]), at(&m[2]), at(&m[3]));
                        let (rx, ry, rz, rw) = (at(&q[0]), at(&q[1]), at(&q[2]), at(&q[3]));
                        // glam's SSE2 quaternion product (rtm's quat_mul)
                        let ox = (lx * rw + lw * rx) + (-(lz * ry) + ly * rz);
                        let oy = (-(lx * rz) + lw * ry) + (lz * rx + ly * rw);
                        let oz = (lx * ry + lw * rz) + (lz * rw + -(ly * rx));
                        let ow = (-(lx * rx) + lw * rw) + (-(lz * rz) + -(ly * ry));
                        // glam's SSE2 rotation of a vector by the parent (mul_vec3a)
                        let b2 = (lx * lx + ly * ly) + lz * lz;
                        let d = (tx * lx + ty * ly) + tz * lz;
                        let (s, d2, w2) = (lw * lw - b2, d * 2.0, lw * 2.0);
                        let (cx, cy, cz) = (ly * tz - ty * lz, lz * tx - tz * lx, lx * ty - tx * ly);
                        let px = at(&m[4]) + ((tx * s + lx * d2) + cx * w2);
                        let py = at(&m[5]) + ((ty * s + ly * d2) + cy * w2);
                        let pz = at(&m[6]) + ((tz * s + lz * d2) + cz * w2);
                        for (k, v) in [ox, oy, oz, ow, px, py, pz].into_iter().enumerate() {
                            v.write_to_slice(&mut out[k][h..h + 4]);
                        }
                    }
                }
            }
        }
        took
    }
}

/// `err` said of character `c` of a batch (where it carries a description).
fn of_character(c: usize, err: Error) -> Error {
    match err {
        Error::NonFinite { what } => Error::NonFinite { what: format!("character {c}: {what}") },
        Error::ZeroRotation { what } => Error::ZeroRotation { what: format!("character {c}: {what}") },
        Error::InvalidWeight { what, value } => Error::InvalidWeight { what: format!("character {c}: {what}"), value },
        other => other,
    }
}
