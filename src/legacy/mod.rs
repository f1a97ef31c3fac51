//! The original's arithmetic, where it differs from the clean pipeline
//! (selected by [`Mode::Legacy`](crate::mode::Mode::Legacy)). Each function
//! names the listing's function it reproduces; `docs/LEGACY.md` lists what
//! differs and why.

// The original's own constants (1.570796, 3.14159265) and its index loops are kept as written.
#![allow(clippy::approx_constant, clippy::needless_range_loop)]

pub mod sederberg;

use glam::Quat;

use crate::clip::Clip;
use crate::error::{Error, Result};
use crate::euler::{Channel, Euler, Signals};
use crate::math::quat_lerp;
use crate::sample::{SampleBank, SampleWindow};
use crate::schedule::Schedule;

/// The sample times the original stores (`SampleAnimation`): the window's
/// start plus `j * (1 / rate)` in f32, not looped.
pub fn sample_times(window: SampleWindow) -> Result<Vec<f32>> {
    let n = window.validate()?;
    let step = 1.0 / window.rate;
    Ok((0..n).map(|j| window.start + j as f32 * step).collect())
}

/// `convertToEuler` as reconstructed (Dunn and Parberry, f32, gimbal lock
/// where |sin pitch| > 0.9999, pitch then set to +-pi/2 times sin pitch).
pub fn to_euler(q: Quat) -> Euler {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let sp = -2.0 * (y * z - w * x);
    if sp.abs() > 0.9999 {
        Euler { pitch: 1.570796 * sp, heading: (-x * z + w * y).atan2(0.5 - y * y - z * z), bank: 0.0 }
    } else {
        Euler {
            pitch: sp.asin(),
            heading: (x * z + w * y).atan2(0.5 - x * x - y * y),
            bank: (x * y + w * z).atan2(0.5 - x * x - z * z),
        }
    }
}

fn almost_zero(v: f32, eps: f32) -> bool {
    (v - 0.0).abs() <= eps
}

/// Which of the listing's two Euler conversions of a sampled bank.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Conversion {
    /// `convertAnimToEulers`: negate past 1.65 rad against the previous
    /// sample, then hold the previous sample past 1.65 rad, zero below 5e-6,
    /// and rewrite the bank of bones 21 and 28 from bone 1 (skeletons of 29+ bones).
    AnimToEulers,
    /// `calculateLowPass`'s own conversion: negate past 5.6 rad and hold past
    /// 3.14 rad, against a "previous" value it only updates when it holds.
    LowPass,
}

/// The listing's Euler signals of `bank` (see [`Conversion`]).
pub fn signals(bank: &SampleBank, conversion: Conversion) -> Signals {
    let (bones, n) = (bank.bone_count(), bank.sample_count());
    let mut e = vec![Euler::default(); bones * n];
    for bone in 0..bones {
        let rot = bank.bone_rotations(bone);
        let row = &mut e[bone * n..(bone + 1) * n];
        match conversion {
            Conversion::AnimToEulers => anim_to_eulers(rot, row),
            Conversion::LowPass => low_pass_conversion(rot, row),
        }
    }
    if conversion == Conversion::AnimToEulers && bones > 28 {
        for j in 0..n {
            let deviation = 1.571153f32 - e[n + j].bank;
            e[21 * n + j].bank = 3.141_592_7 + deviation;
            e[28 * n + j].bank = 3.141_592_7 + deviation;
        }
    }
    let mut data = vec![0.0f32; bones * 3 * n];
    for bone in 0..bones {
        for j in 0..n {
            let v = e[bone * n + j];
            data[(bone * 3) * n + j] = v.pitch;
            data[(bone * 3 + 1) * n + j] = v.heading;
            data[(bone * 3 + 2) * n + j] = v.bank;
        }
    }
    Signals::from_raw(bank.window(), bones, n, data)
}

/// One channel's accessors, so the three channels run the same code.
fn get(e: &Euler, c: usize) -> f32 {
    [e.pitch, e.heading, e.bank][c]
}
fn set(e: &mut Euler, c: usize, v: f32) {
    match c {
        0 => e.pitch = v,
        1 => e.heading = v,
        _ => e.bank = v,
    }
}

/// Both conversions' first pass: zero values within `eps` of 0, then negate a
/// value more than `limit` from `previous` (which the first sample sets).
fn negate_jumps(e: &mut Euler, previous: &mut [f32; 3], first: bool, eps: [f32; 3], limit: f32) {
    for c in 0..3 {
        let mut v = get(e, c);
        if almost_zero(v, eps[c]) {
            v = 0.0;
        }
        if first {
            previous[c] = v;
        } else if (v - previous[c]).abs() > limit {
            v = -v;
        }
        set(e, c, v);
    }
}

fn anim_to_eulers(rot: &[Quat], e: &mut [Euler]) {
    let mut previous = [0.0f32; 3];
    for j in 0..rot.len() {
        e[j] = to_euler(rot[j]);
        // first pass: negate a value that jumps from the previous one
        negate_jumps(&mut e[j], &mut previous, j == 0, [0.000001; 3], 1.65);
        // second pass: hold the previous sample where it still jumps; zero the tiny
        for c in 0..3 {
            let v = get(&e[j], c);
            if j == 0 {
                previous[c] = v;
            } else {
                previous[c] = get(&e[j - 1], c);
                if (previous[c] - v).abs() > 1.65 {
                    set(&mut e[j], c, previous[c]);
                    previous[c] = v;
                }
            }
            let now = get(&e[j], c);
            if now < 0.000005 && now > -0.000005 {
                set(&mut e[j], c, 0.0);
            }
        }
    }
}

fn low_pass_conversion(rot: &[Quat], e: &mut [Euler]) {
    let mut previous = [0.0f32; 3];
    let eps = [0.000001f32, 0.000001, 0.00001];
    for j in 0..rot.len() {
        e[j] = to_euler(rot[j]);
        negate_jumps(&mut e[j], &mut previous, j == 0, eps, 5.6);
        for c in 0..3 {
            let v = get(&e[j], c);
            if j == 0 {
                previous[c] = v;
            } else if (previous[c] - v).abs() > 3.14 {
                set(&mut e[j], c, previous[c]);
                previous[c] = v;
            }
        }
    }
}

/// The mean of each channel as `WarpAnimPose` sums it: in f32, in order.
pub fn mean(s: &Signals, bone: usize) -> Euler {
    let m = |c| {
        let v = s.channel(bone, c);
        let mut sum = 0.0f32;
        for &x in v {
            sum += x;
        }
        sum / v.len() as f32
    };
    Euler { pitch: m(Channel::Pitch), heading: m(Channel::Heading), bank: m(Channel::Bank) }
}

/// `getBlendedWarp`'s table: the blended rotations baked at the sampling rate
/// from time 0 over the walk's duration, times accumulated in f32 as the
/// original's loop does.
#[derive(Debug, Clone, PartialEq)]
pub struct BlendTable {
    times: Vec<f32>,
    rotations: Vec<Quat>,
    /// `m_Source.m_noSamples`: how far the original's search reaches.
    search_len: usize,
}

impl BlendTable {
    /// Bakes the table. `source` is the sampled walk (`getRotation`), `result`
    /// the warp (`get1PassRotation`).
    pub(crate) fn new(walk: &Clip, source: &SampleBank, result: &SampleBank, s: &Schedule) -> Self {
        let rate = source.window().rate;
        let length = walk.duration();
        let step = 1.0 / rate;
        let mut times = Vec::new();
        let mut t = 0.0f32;
        while t < length {
            times.push(t);
            t += step;
        }
        let bones = walk.bone_count();
        let mut rotations = Vec::with_capacity(bones * times.len());
        for bone in 0..bones {
            for &t in &times {
                let warp = || result.rotation_located(bone, result.locate(t));
                let live = || walk.rotation_at(bone, t);
                let q = if t < s.walk1 {
                    source.rotation_located(bone, source.locate(t))
                } else if t < s.blend1 {
                    quat_lerp(live(), warp(), (t - s.walk1) / (s.blend1 - s.walk1))
                } else if t < s.warp {
                    warp()
                } else if t < s.blend2 {
                    quat_lerp(live(), warp(), 1.0 - (t - s.warp) / (s.blend2 - s.warp))
                } else {
                    live()
                };
                rotations.push(q);
            }
        }
        BlendTable { times, rotations, search_len: source.sample_count() }
    }

    /// Entries per bone.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether the table is empty (a walk of duration 0).
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Whether `getBlendedWarpRotation` at `time` reads only entries the
    /// table has: it replays the original's index sequence (the search over
    /// the first `m_Source.m_noSamples` entries, the entry 0 it reads at
    /// either end, then `low` and `low + 1`) and fails with
    /// [`Error::LegacyOutOfBounds`] at the first outside (`time <= 0`
    /// reads entry -1; a table shorter than the search, a walk under about
    /// 4.07 s, is read past its end).
    pub fn check_read(&self, time: f32) -> Result<()> {
        let n = self.times.len() as isize;
        let entry = |i: isize| -> Result<f32> {
            if (0..n).contains(&i) {
                Ok(self.times[i as usize])
            } else {
                Err(Error::LegacyOutOfBounds {
                    what: format!("getBlendedWarpRotation at {time}: the original reads entry {i} of a table of {n}"),
                })
            }
        };
        let (mut low, mut high) = (-1isize, self.search_len as isize);
        loop {
            let element = (high - low) / 2;
            if element <= 0 {
                break;
            }
            if entry(low + element)? < time {
                low += element;
            } else {
                high = low + element;
            }
        }
        if low == -1 || high == self.search_len as isize {
            entry(0)?;
        }
        entry(low + 1)?;
        entry(low)?;
        Ok(())
    }

    /// Every entry of `bone`: (time, rotation), in the order the original
    /// bakes them.
    pub fn entries(&self, bone: usize) -> impl ExactSizeIterator<Item = (f32, Quat)> + '_ {
        let n = self.times.len();
        self.times.iter().copied().zip(self.rotations[bone * n..(bone + 1) * n].iter().copied())
    }

    /// `getBlendedWarpRotation`: a binary search over the first
    /// `m_Source.m_noSamples` entries, then QuatLerp, including its
    /// extrapolation past the last searched entry. Where the original reads
    /// outside the table (see [`BlendTable::check_read`], which the
    /// warp's reads call first) the nearest entry is read instead.
    pub fn rotation(&self, bone: usize, time: f32) -> Quat {
        let n = self.times.len();
        if n == 0 {
            return Quat::IDENTITY;
        }
        let row = &self.rotations[bone * n..(bone + 1) * n];
        let at = |i: isize| i.clamp(0, n as isize - 1) as usize;
        let (mut low, mut high) = (-1isize, self.search_len as isize);
        loop {
            let element = (high - low) / 2;
            if element <= 0 {
                break;
            }
            if self.times[at(low + element)] < time {
                low += element;
            } else {
                high = low + element;
            }
        }
        let (lo, hi) = (at(low), at(low + 1));
        let len = self.times[hi] - self.times[lo];
        let f = if len > 0.0 { (time - self.times[lo]) / len } else { 0.0 };
        quat_lerp(row[lo], row[hi], f)
    }
}
