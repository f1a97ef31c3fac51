//! Quaternions to heading/pitch/bank signals and back (thesis 4.6, 6.3).
//!
//! The pair follows Dunn and Parberry (thesis ref. 12): `to_quat` is the
//! listing's `convertToQuaternion` (line 1929), `q = Ry(heading) Rx(pitch) Rz(bank)`,
//! and `to_euler` is its inverse, the form whose bank line survives at line 1915.
//! The thesis's equations 6.1 to 6.3 print the conjugate form.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::{DQuat, Quat};

use crate::error::{Error, Result};
use crate::math::normalized;
pub use crate::mode::Signs;
use crate::sample::{SampleBank, SampleWindow};
use crate::trig;

/// An orientation as heading (about y), pitch (about x) and bank (about z), in radians.
///
/// Field order is the original's `EULER { x, y, z }`: pitch, heading, bank.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Euler {
    /// Rotation about x, applied second.
    pub pitch: f32,
    /// Rotation about y, applied first (outermost).
    pub heading: f32,
    /// Rotation about z, applied last (innermost).
    pub bank: f32,
}

/// One of the three Euler channels of a bone's signal, in the original's x, y, z order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum Channel {
    /// x: pitch.
    Pitch = 0,
    /// y: heading.
    Heading = 1,
    /// z: bank.
    Bank = 2,
}

impl Channel {
    /// The three channels in storage order.
    pub const ALL: [Channel; 3] = [Channel::Pitch, Channel::Heading, Channel::Bank];

    /// The channel with storage index `i` (0 pitch, 1 heading, 2 bank).
    pub fn from_index(i: usize) -> Result<Channel> {
        Channel::ALL.get(i).copied().ok_or(Error::IndexOutOfRange { what: "channel", index: i, len: 3 })
    }
}

/// sin(pitch) beyond which the rotation is treated as gimbal locked.
const GIMBAL_LIMIT: f64 = 1.0 - 1e-12;

impl Euler {
    /// Builds an Euler triple.
    pub const fn new(heading: f32, pitch: f32, bank: f32) -> Self {
        Euler { pitch, heading, bank }
    }

    /// The value of one channel.
    pub fn get(&self, c: Channel) -> f32 {
        match c {
            Channel::Pitch => self.pitch,
            Channel::Heading => self.heading,
            Channel::Bank => self.bank,
        }
    }

    /// The other triple for the same rotation: `(h + pi, pi - p, b + pi)`.
    pub fn alternate(&self) -> Euler {
        let pi = PI as f32;
        Euler { pitch: pi - self.pitch, heading: self.heading + pi, bank: self.bank + pi }
    }

    /// The triple for the same rotation nearest `reference` (sum of absolute
    /// channel differences): each of the two triples is moved by whole turns
    /// per channel towards the reference, and the closer one is kept.
    ///
    /// This is what keeps signals continuous through +-pi and through gimbal
    /// lock, where the canonical triple jumps.
    ///
    /// In gimbal lock (the triple [`to_euler`] gives there: pitch exactly
    /// +-pi/2 in f32, bank 0) only one combination of heading and bank is
    /// fixed (with `q = Ry(h) Rx(p) Rz(b)`: `h - b` at +pi/2, `h + b` at
    /// -pi/2), and the split nearest `reference` is taken, so a sample that
    /// lands exactly in the lock continues its neighbours instead of jumping.
    #[inline]
    pub fn nearest_to(&self, reference: Euler) -> Euler {
        // the common case: a neighbouring sample, each channel within half a turn
        if distance(*self, reference) < PI as f32 && !self.is_locked() {
            return *self;
        }
        self.nearest_far(reference)
    }

    #[cold]
    #[inline(never)]
    fn nearest_far(self, reference: Euler) -> Euler {
        if self.is_locked() {
            return self.lock_split_nearest(reference);
        }
        let a = unwrap_toward(self, reference);
        // The other triple differs by pi in heading and in bank, so it lies at
        // least 2 pi - d away when this one lies d away: no need to look when d < pi.
        if distance(a, reference) < PI as f32 {
            return a;
        }
        let b = unwrap_toward(self.alternate(), reference);
        if distance(a, reference) <= distance(b, reference) { a } else { b }
    }
}

impl Euler {
    /// Whether this is [`to_euler`]'s triple for a rotation in gimbal lock.
    pub fn is_locked(&self) -> bool {
        self.bank == 0.0 && self.pitch.abs() == FRAC_PI_2 as f32
    }

    /// The heading/bank split of a locked triple nearest `r` (least squares
    /// along the line of equal rotations), pitch moved by whole turns to `r`'s.
    fn lock_split_nearest(&self, r: Euler) -> Euler {
        let (h, hr, br) = (self.heading as f64, r.heading as f64, r.bank as f64);
        let pitch = unwrap_angle(self.pitch, r.pitch);
        let (heading, bank) = if self.pitch > 0.0 {
            // h - b = c (any whole turn): c taken nearest the reference's difference
            let c = h + TAU * (((hr - br) - h) / TAU).round();
            ((hr + br + c) / 2.0, (hr + br - c) / 2.0)
        } else {
            let c = h + TAU * (((hr + br) - h) / TAU).round();
            ((c + hr - br) / 2.0, (c - hr + br) / 2.0)
        };
        Euler { pitch, heading: heading as f32, bank: bank as f32 }
    }
}

/// `x` moved by whole turns to within pi of `reference`.
#[inline]
fn unwrap_angle(x: f32, reference: f32) -> f32 {
    let d = reference - x;
    if d.abs() <= PI as f32 {
        return x; // the common case: neighbouring samples are close
    }
    let (x, r) = (x as f64, reference as f64);
    (x + TAU * ((r - x) / TAU).round()) as f32
}

fn unwrap_toward(e: Euler, r: Euler) -> Euler {
    Euler {
        pitch: unwrap_angle(e.pitch, r.pitch),
        heading: unwrap_angle(e.heading, r.heading),
        bank: unwrap_angle(e.bank, r.bank),
    }
}

#[inline]
fn distance(a: Euler, b: Euler) -> f32 {
    (a.pitch - b.pitch).abs() + (a.heading - b.heading).abs() + (a.bank - b.bank).abs()
}

/// [`to_euler`] of a rotation from outside the library: refused with
/// [`Error::NonFinite`] or [`Error::ZeroRotation`] (naming `what`) where `to_euler`
/// has no answer.
pub fn try_to_euler(q: Quat, what: &str) -> Result<Euler> {
    if !q.is_finite() {
        return Err(Error::NonFinite { what: what.into() });
    }
    if normalized(q).is_none() {
        return Err(Error::ZeroRotation { what: what.into() });
    }
    Ok(to_euler(q))
}

/// [`to_quat`] of angles from outside the library: refused with
/// [`Error::NonFinite`] (naming `what`) unless every angle is finite.
pub fn try_to_quat(e: Euler, what: &str) -> Result<Quat> {
    if !(e.pitch.is_finite() && e.heading.is_finite() && e.bank.is_finite()) {
        return Err(Error::NonFinite { what: what.into() });
    }
    Ok(to_quat(e))
}

/// Euler to quaternion: the listing's `convertToQuaternion`,
/// `q = Ry(heading) * Rx(pitch) * Rz(bank)`.
#[inline]
pub fn to_quat(e: Euler) -> Quat {
    // (libm's sine and cosine: as fast here as a polynomial in SSE2 lanes)
    let (sh, ch) = (0.5 * e.heading).sin_cos();
    let (sp, cp) = (0.5 * e.pitch).sin_cos();
    let (sb, cb) = (0.5 * e.bank).sin_cos();
    Quat::from_xyzw(
        ch * sp * cb + sh * cp * sb,
        sh * cp * cb - ch * sp * sb,
        ch * cp * sb - sh * sp * cb,
        ch * cp * cb + sh * sp * sb,
    )
}

/// Quaternion to Euler: the inverse of [`to_quat`], canonical range
/// (heading and bank in [-pi, pi], pitch in [-pi/2, pi/2]).
///
/// Pitches within 60 degrees of level are computed in f32, where f32 is
/// accurate to a few 1e-7 rad; steeper ones in f64, so rotations near gimbal
/// lock keep their accuracy (there heading and bank come from small numbers).
/// In gimbal lock (|sin pitch| within 1e-12 of 1) heading and bank turn about
/// the same axis; bank is set to 0 and heading takes the whole turn (eq. 6.4's case).
/// `q` need not be normalised; it must not be zero.
#[inline]
pub fn to_euler(q: Quat) -> Euler {
    let (e, done) = to_euler_lanes(q.to_array());
    if done { e } else { to_euler_steep(q) }
}

/// [`to_euler`]'s f32 case, branch-free (a row of them runs in lanes);
/// `false` where the pitch is steep or the length does not square in f32.
#[inline(always)]
fn to_euler_lanes([x, y, z, w]: [f32; 4]) -> (Euler, bool) {
    let len2 = (x * x + z * z) + (y * y + w * w);
    let r = 1.0 / len2.sqrt();
    let (x, y, z, w) = (x * r, y * r, z * r, w * r);
    let sp = -2.0 * (y * z - w * x);
    let e = Euler {
        pitch: trig::asin(sp.clamp(-1.0, 1.0)),
        heading: trig::atan2(x * z + w * y, 0.5 - x * x - y * y),
        bank: trig::atan2(x * y + w * z, 0.5 - x * x - z * z),
    };
    (e, len2.is_finite() && sp.abs() < 0.866)
}

/// [`to_euler`] of a steep pitch (in f64) or of a quaternion whose squared
/// length overflows f32 (normalised without squaring first).
#[cold]
fn to_euler_steep(q: Quat) -> Euler {
    if !q.length_squared().is_finite() {
        if let Some(q32) = normalized(q) {
            let (e, done) = to_euler_lanes(q32.to_array());
            if done {
                return e;
            }
        }
    }
    to_euler_f64(q)
}

#[cold]
fn to_euler_f64(q: Quat) -> Euler {
    let q = DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64).normalize();
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let sp = (-2.0 * (y * z - w * x)).clamp(-1.0, 1.0);
    if sp.abs() > GIMBAL_LIMIT {
        let pitch = FRAC_PI_2.copysign(sp);
        let heading = (-x * z + w * y).atan2(0.5 - y * y - z * z);
        Euler { pitch: pitch as f32, heading: heading as f32, bank: 0.0 }
    } else {
        Euler {
            pitch: sp.asin() as f32,
            heading: (x * z + w * y).atan2(0.5 - x * x - y * y) as f32,
            bank: (x * y + w * z).atan2(0.5 - x * x - z * z) as f32,
        }
    }
}

/// How many samples the row conversions take at once: two SSE registers,
/// one AVX one.
const LANES: usize = 8;

/// [`to_euler_lanes`] of `LANES` quaternions (`x, y, z, w` each), as
/// pitch, heading and bank rows and whether each was done.
#[inline(always)]
fn canonical_in_lanes(q: &[[f32; 4]; LANES]) -> ([f32; LANES], [f32; LANES], [f32; LANES], [bool; LANES]) {
    let mut out = ([0.0; LANES], [0.0; LANES], [0.0; LANES], [false; LANES]);
    for (i, q) in q.iter().enumerate() {
        let (e, ok) = to_euler_lanes(*q);
        (out.0[i], out.1[i], out.2[i], out.3[i]) = (e.pitch, e.heading, e.bank, ok);
    }
    out
}

/// Samples exactly in gimbal lock fix only one combination of heading and
/// bank (`h - b` at +pi/2 pitch, `h + b` at -pi/2); the other is free. The
/// forward pass took it from the sample before; here each run of locked
/// samples takes it linearly between the unlocked samples on either side
/// (or from the one side there is), which continues the signal as a tilt of
/// the same keys a hair off the pole would.
fn bridge_locks(row: &mut [Euler], locked: &[bool]) {
    let free = |e: &Euler| if e.pitch > 0.0 { e.heading + e.bank } else { e.heading - e.bank };
    let mut i = 0;
    while i < row.len() {
        if !locked[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < row.len() && locked[i] {
            i += 1;
        }
        let (left, right) = (start.checked_sub(1), (i < row.len()).then_some(i));
        let (sl, sr) = match (left, right) {
            (Some(l), Some(r)) => (free(&row[l]), free(&row[r])),
            (Some(l), None) => (free(&row[l]), free(&row[l])),
            (None, Some(r)) => (free(&row[r]), free(&row[r])),
            (None, None) => continue,
        };
        // sample positions of the two sides (a missing side has sl == sr, so any will do)
        let l = start as f32 - 1.0;
        let span = i as f32 - l;
        for (k, slot) in (start..i).zip(row[start..i].iter_mut()) {
            let e = *slot;
            let f = (k as f32 - l) / span;
            let s = sl + (sr - sl) * f;
            let (h, b) = if e.pitch > 0.0 {
                let c = e.heading - e.bank;
                ((s + c) / 2.0, (s - c) / 2.0)
            } else {
                let c = e.heading + e.bank;
                ((c + s) / 2.0, (c - s) / 2.0)
            };
            *slot = Euler { pitch: e.pitch, heading: h, bank: b };
        }
    }
}

/// Euler signals of every bone: three channels per bone, one value per sample.
///
/// Storage is contiguous, `(bone * 3 + channel) * samples + sample`.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    window: SampleWindow,
    bones: usize,
    samples: usize,
    data: Vec<f32>,
}

impl Signals {
    /// Converts a bank to continuous Euler signals (`convertAnimToEulers`, 6.3.1).
    ///
    /// Each sample takes the Euler triple of its rotation nearest the previous
    /// sample's ([`Euler::nearest_to`]), so no channel jumps by a turn or flips
    /// through gimbal lock. The first sample is canonical.
    pub fn from_bank(bank: &SampleBank) -> Signals {
        let (bones, samples) = (bank.bone_count(), bank.sample_count());
        let mut data = vec![0.0; bones * 3 * samples];
        let mut done = vec![false; samples];
        let mut locked = vec![false; samples];
        let mut row = Vec::new();
        for (bone, channels) in data.chunks_exact_mut(3 * samples.max(1)).enumerate().take(bones) {
            let qs = bank.bone_rotations(bone);
            let (pitch, rest) = channels.split_at_mut(samples);
            let (heading, bank_) = rest.split_at_mut(samples);
            // every sample's canonical triple, LANES at a time
            for (c, chunk) in qs.chunks(LANES).enumerate() {
                let mut q = [[0.0, 0.0, 0.0, 1.0]; LANES];
                for (to, from) in q.iter_mut().zip(chunk) {
                    *to = from.to_array();
                }
                let (p, h, b, ok) = canonical_in_lanes(&q);
                let (at, len) = (c * LANES, chunk.len());
                if len == LANES {
                    // (whole chunks copy LANES values, which compiles to moves, not calls)
                    pitch[at..at + LANES].copy_from_slice(&p);
                    heading[at..at + LANES].copy_from_slice(&h);
                    bank_[at..at + LANES].copy_from_slice(&b);
                    done[at..at + LANES].copy_from_slice(&ok);
                } else {
                    pitch[at..at + len].copy_from_slice(&p[..len]);
                    heading[at..at + len].copy_from_slice(&h[..len]);
                    bank_[at..at + len].copy_from_slice(&b[..len]);
                    done[at..at + len].copy_from_slice(&ok[..len]);
                }
            }
            // steep pitches (in f64, one by one), the only ones that can lock
            let mut any_locked = false;
            for (s, &q) in qs.iter().enumerate() {
                locked[s] = false;
                if !done[s] {
                    let e = to_euler_steep(q);
                    (pitch[s], heading[s], bank_[s]) = (e.pitch, e.heading, e.bank);
                    locked[s] = e.is_locked();
                    any_locked |= locked[s];
                }
            }
            // each triple nearest the one before, in order
            // (Euler::nearest_to with its common case spelled out on the
            // channels, so the loop carries them in registers)
            if samples > 0 {
                // (three floats, not an Euler: a struct went through the stack)
                let (mut pp, mut ph, mut pb) = (pitch[0], heading[0], bank_[0]);
                for ((p, h), b) in pitch.iter_mut().zip(heading.iter_mut()).zip(bank_.iter_mut()).skip(1) {
                    let near = (*p - pp).abs() + (*h - ph).abs() + (*b - pb).abs() < PI as f32;
                    if !(near && !(*b == 0.0 && p.abs() == FRAC_PI_2 as f32)) {
                        let e = Euler { pitch: *p, heading: *h, bank: *b }.nearest_far(Euler {
                            pitch: pp,
                            heading: ph,
                            bank: pb,
                        });
                        (*p, *h, *b) = (e.pitch, e.heading, e.bank);
                    }
                    (pp, ph, pb) = (*p, *h, *b);
                }
            }
            if any_locked {
                row.clear();
                row.extend((0..samples).map(|s| Euler { pitch: pitch[s], heading: heading[s], bank: bank_[s] }));
                bridge_locks(&mut row, &locked);
                for (s, e) in row.iter().enumerate() {
                    (pitch[s], heading[s], bank_[s]) = (e.pitch, e.heading, e.bank);
                }
            }
        }
        Signals { window: bank.window(), bones, samples, data }
    }

    /// Signals with the same shape as `self`, every value transformed by `f(bone, channel, value)`.
    pub fn map(&self, mut f: impl FnMut(usize, Channel, f32) -> f32) -> Signals {
        let mut out = self.clone();
        for bone in 0..self.bones {
            for c in Channel::ALL {
                let base = (bone * 3 + c as usize) * self.samples;
                for v in &mut out.data[base..base + self.samples] {
                    *v = f(bone, c, *v);
                }
            }
        }
        out
    }

    /// Signals from raw values laid out as [`Signals::raw`].
    pub(crate) fn from_raw(window: SampleWindow, bones: usize, samples: usize, data: Vec<f32>) -> Signals {
        debug_assert_eq!(data.len(), bones * 3 * samples);
        Signals { window, bones, samples, data }
    }

    /// All values, `(bone * 3 + channel) * samples + sample`.
    pub fn raw(&self) -> &[f32] {
        &self.data
    }

    /// The window and shape without the values: a template for [`Signals::with_raw`].
    pub(crate) fn shape(&self) -> Signals {
        Signals { window: self.window, bones: self.bones, samples: self.samples, data: Vec::new() }
    }

    /// Signals of the same shape holding `data` (same layout as [`Signals::raw`]).
    pub(crate) fn with_raw(&self, data: Vec<f32>) -> Signals {
        debug_assert_eq!(data.len(), self.bones * 3 * self.samples);
        Signals { window: self.window, bones: self.bones, samples: self.samples, data }
    }

    /// The window the signals were sampled over.
    pub fn window(&self) -> SampleWindow {
        self.window
    }

    /// Number of bones.
    pub fn bone_count(&self) -> usize {
        self.bones
    }

    /// Samples per channel.
    pub fn sample_count(&self) -> usize {
        self.samples
    }

    /// One channel of one bone. Panics if `bone` is out of range.
    pub fn channel(&self, bone: usize, c: Channel) -> &[f32] {
        let base = (bone * 3 + c as usize) * self.samples;
        &self.data[base..base + self.samples]
    }

    /// One channel of one bone, with the bone checked.
    pub fn try_channel(&self, bone: usize, c: Channel) -> Result<&[f32]> {
        if bone >= self.bones {
            return Err(Error::IndexOutOfRange { what: "bone", index: bone, len: self.bones });
        }
        Ok(self.channel(bone, c))
    }

    /// The Euler triple of `bone` at sample `s`.
    pub fn euler(&self, bone: usize, s: usize) -> Euler {
        let at = |c: Channel| self.data[(bone * 3 + c as usize) * self.samples + s];
        Euler { pitch: at(Channel::Pitch), heading: at(Channel::Heading), bank: at(Channel::Bank) }
    }

    /// Mean of each channel of `bone` over the window.
    pub fn mean(&self, bone: usize) -> Euler {
        let mean = |c: Channel| {
            let v = self.channel(bone, c);
            (v.iter().map(|&x| x as f64).sum::<f64>() / v.len() as f64) as f32
        };
        Euler { pitch: mean(Channel::Pitch), heading: mean(Channel::Heading), bank: mean(Channel::Bank) }
    }

    /// Back to quaternions, with the signs `signs` gives them. Positions
    /// are taken from `positions_from`, which must be on the same grid.
    pub fn to_bank(&self, positions_from: &SampleBank, signs: Signs) -> SampleBank {
        let has = (0..self.bones).map(|b| positions_from.has_positions(b)).collect();
        SampleBank::from_parts(self.window, self.bones, self.rotations(signs), positions_from.positions().to_vec(), has)
    }

    /// [`Signals::to_bank`]'s rotations alone (`bone * samples + sample`),
    /// for a caller that needs no positions (a layer's deltas).
    pub(crate) fn rotations(&self, signs: Signs) -> Vec<Quat> {
        let limit = match signs {
            Signs::Continuous => 0.0,
            Signs::FillQSignal => 1.0,
            Signs::AsConverted => f32::NEG_INFINITY,
        };
        let n = self.samples;
        let mut rotations = vec![Quat::IDENTITY; self.bones * n];
        for (row, channels) in rotations.chunks_exact_mut(n.max(1)).zip(self.data.chunks_exact(3 * n.max(1))) {
            let (pitch, rest) = channels.split_at(n);
            let (heading, bank) = rest.split_at(n);
            for (((q, &p), &h), &b) in row.iter_mut().zip(pitch).zip(heading).zip(bank) {
                *q = to_quat(Euler { pitch: p, heading: h, bank: b });
            }
            for s in 1..n {
                if row[s].dot(row[s - 1]) < limit {
                    row[s] = -row[s];
                }
            }
        }
        rotations
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::TestRng;
    use glam::Vec3;

    /// The conversion one sample at a time, as `from_bank` did before it
    /// ran in lanes: the canonical triple, then the one nearest the sample
    /// before, then the locked runs bridged.
    fn one_by_one(rotations: &[Quat]) -> Vec<Euler> {
        let mut row: Vec<Euler> = Vec::new();
        let mut locked = Vec::new();
        for (s, &q) in rotations.iter().enumerate() {
            let mut e = to_euler(q);
            locked.push(e.is_locked());
            if s > 0 {
                e = e.nearest_to(row[s - 1]);
            }
            row.push(e);
        }
        bridge_locks(&mut row, &locked);
        row
    }

    #[test]
    fn signals_in_lanes_are_the_one_by_one_conversion_bit_for_bit() {
        // seeded rows: smooth turns with steep pitches, half-turn jumps,
        // exact gimbal locks, unnormalised and tiny quaternions, rows
        // shorter and longer than the lanes
        let mut rng = TestRng(0x2545_f491_4f6c_dd1d);
        let mut next = move || rng.unit();
        let mut compared = 0;
        for case in 0..200 {
            let samples = [1, 2, 7, 8, 9, 61, 100][case % 7];
            let bones = 3;
            let mut rotations = Vec::new();
            for _ in 0..bones {
                let (h0, p0, b0) = (next() * 20.0 - 10.0, next() * 3.2 - 1.6, next() * 20.0 - 10.0);
                let rate = next() * 0.6;
                for k in 0..samples {
                    let t = k as f32;
                    let e = Euler::new(h0 + rate * t, p0 + 1.7 * (rate * t).sin(), b0 - rate * t);
                    let mut q = to_quat(e);
                    match (next() * 10.0) as u32 {
                        0 => q = -q,
                        1 => q = to_quat(Euler::new(next(), std::f32::consts::FRAC_PI_2, 0.0)),
                        2 => q *= 3.5,
                        3 => q *= 1e-20,
                        _ => {}
                    }
                    rotations.push(q);
                }
            }
            let window = SampleWindow { start: 0.0, end: samples as f32 - 1.0, rate: 1.0 };
            let bank = SampleBank::from_parts(
                window,
                bones,
                rotations.clone(),
                vec![Vec3::ZERO; rotations.len()],
                vec![false; bones],
            );
            let signals = Signals::from_bank(&bank);
            for bone in 0..bones {
                let expect = one_by_one(&rotations[bone * samples..(bone + 1) * samples]);
                for (k, e) in expect.iter().enumerate() {
                    let got = signals.euler(bone, k);
                    assert_eq!(
                        [got.pitch.to_bits(), got.heading.to_bits(), got.bank.to_bits()],
                        [e.pitch.to_bits(), e.heading.to_bits(), e.bank.to_bits()],
                        "case {case} bone {bone} sample {k}: {got:?} against {e:?}"
                    );
                    compared += 1;
                }
            }
        }
        assert!(compared > 10_000);
    }

    #[test]
    fn to_euler_in_f32_is_within_a_few_1e_7_of_f64() {
        // the lanes' polynomials against f64 over the f32 path's whole range
        let mut rng = TestRng(0x9e37_79b9_7f4a_7c15);
        let mut next = move || rng.unit() * 2.0 - 1.0;
        let mut worst = 0.0f32;
        for _ in 0..200_000 {
            let q = Quat::from_xyzw(next(), next(), next(), next());
            if q.length() < 1e-3 {
                continue;
            }
            let (e, done) = to_euler_lanes(q.to_array());
            if !done {
                continue;
            }
            let f = to_euler_f64(q);
            let d = (e.pitch - f.pitch).abs().max((e.heading - f.heading).abs()).max((e.bank - f.bank).abs());
            worst = worst.max(d);
        }
        assert!(worst < 1e-6, "{worst} rad");
    }
}
