//! A crowd's feet in one call (issue #29, item 2): the pass for many
//! characters of one walk, each at its own time, weights and locks, over
//! strided buffers, after a layer's batch.
//!
//! Every character is checked before any is written, so a failure leaves
//! the whole batch as it was; each character's output is then
//! [`Feet::apply_options_in`]'s, bit for bit (the same pass, not checked a
//! second time).

use glam::{Quat, Vec3};

use super::{Feet, FeetContext, FootLocks, LegState, Lock, Under};
use crate::error::{Error, Result};
use crate::math::normalized;

/// Where a batch keeps one character's [`FootLocks`]: the library's own, or a
/// caller's struct read and written in place (the C ABI's `pw_foot_locks`).
pub trait LockSlot {
    /// The locks this slot holds; an error where they are not valid ones.
    fn load(&self) -> Result<FootLocks>;
    /// Keeps `locks`, as the pass left them.
    fn store(&mut self, locks: &FootLocks);
}

impl LockSlot for FootLocks {
    fn load(&self) -> Result<FootLocks> {
        Ok(*self)
    }

    fn store(&mut self, locks: &FootLocks) {
        *self = *locks;
    }
}

/// The inputs and outputs of [`Feet::apply_batch`]: `times.len()`
/// characters of these feet; character `c` at walk time `times[c]`.
///
/// The types are the library's by default; the C ABI's structs work in place
/// (any rotation that converts to and from a quaternion, any root to and from
/// a vector, any lock slot, any state made from a [`LegState`]).
#[derive(Debug)]
pub struct FeetBatch<'a, R = Quat, P = Vec3, L = FootLocks, S = LegState> {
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
        FeetBatch { times, weights, locks: None, rotations, stride, roots, states: None, drops: None }
    }
}

impl<'a, R, P, L, S> FeetBatch<'a, R, P, L, S> {
    /// The same batch carrying each character's locks (the held pass).
    pub fn locks<M>(self, locks: &'a mut [M]) -> FeetBatch<'a, R, P, M, S> {
        let FeetBatch { times, weights, rotations, stride, roots, states, drops, .. } = self;
        FeetBatch { times, weights, locks: Some(locks), rotations, stride, roots, states, drops }
    }

    /// The same batch writing each leg's state.
    pub fn states<T>(self, states: &'a mut [T]) -> FeetBatch<'a, R, P, L, T> {
        let FeetBatch { times, weights, locks, rotations, stride, roots, drops, .. } = self;
        FeetBatch { times, weights, locks, rotations, stride, roots, states: Some(states), drops }
    }

    /// The same batch writing each character's pelvis drop.
    pub fn drops(self, drops: &'a mut [f32]) -> Self {
        FeetBatch { drops: Some(drops), ..self }
    }
}

impl Feet {
    /// The feet pass for a crowd: each character of `batch` as
    /// [`Feet::apply_options_in`] on the walk's floor, with its locks when
    /// the batch carries them, bit for bit, in `ctx`'s buffers (one context
    /// per thread). Every character is checked first (the buffers' sizes,
    /// then each one's time, weights, rotations, root and locks, as the
    /// single call checks them; an error names the character where it can):
    /// on an error nothing is written. Allocates nothing.
    pub fn apply_batch<R, P, L, S>(&self, ctx: &mut FeetContext, batch: FeetBatch<'_, R, P, L, S>) -> Result<()>
    where
        R: Copy + Into<Quat> + From<Quat>,
        P: Copy + Into<Vec3> + From<Vec3>,
        L: LockSlot,
        S: From<LegState>,
    {
        let FeetBatch { times, weights, mut locks, rotations, stride, roots, mut states, mut drops } = batch;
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
        // every character as the single call checks it, before anything is written
        for c in 0..n {
            let row = &rotations[c * stride..c * stride + bones];
            let w = &weights[c * k..(c + 1) * k];
            let root: Vec3 = roots[c].into();
            self.check(true, times[c], w, row, root, ctx.model.len(), ctx.states.len())
                .map_err(|e| of_character(c, e))?;
            // (what the compose refuses: a rotation of no length in the legs' chain)
            for &b in &self.chain {
                let q: Quat = row[b].into();
                if (q.length_squared() - 1.0).abs() > 1e-5 && normalized(q).is_none() {
                    return Err(Error::ZeroRotation { what: format!("character {c}, bone {b} rotation") });
                }
            }
            if let Some(l) = locks.as_deref() {
                l[c].load().map_err(|e| of_character(c, e))?;
            }
        }
        // (everything is checked: from here on nothing fails)
        for c in 0..n {
            let row = &mut rotations[c * stride..c * stride + bones];
            for (q, r) in ctx.local.iter_mut().zip(row.iter()) {
                *q = (*r).into();
            }
            let w = &weights[c * k..(c + 1) * k];
            let (time, root) = (times[c], roots[c].into());
            let (phase, most) = self.phase_and_weight(time, w);
            let mut r = root;
            let mut held = locks.as_deref().map(|l| l[c].load().unwrap_or_default());
            let lock = held.as_mut().map_or(Lock::Walk, Lock::Held);
            let done = self.pass_checked(
                time,
                phase,
                most,
                w,
                Under::Floor,
                lock,
                &mut ctx.local,
                &mut r,
                &mut ctx.model,
                &mut ctx.states,
            );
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
            if let (Some(l), Some(h)) = (locks.as_deref_mut(), held.as_ref()) {
                l[c].store(h);
            }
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

/// `err` said of character `c` of a batch (where it carries a description).
fn of_character(c: usize, err: Error) -> Error {
    match err {
        Error::NonFinite { what } => Error::NonFinite { what: format!("character {c}: {what}") },
        Error::ZeroRotation { what } => Error::ZeroRotation { what: format!("character {c}: {what}") },
        Error::InvalidWeight { what, value } => Error::InvalidWeight { what: format!("character {c}: {what}"), value },
        other => other,
    }
}
