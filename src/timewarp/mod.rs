//! Time warping one signal onto another (thesis 6.5, 6.6; Sederberg and
//! Greenwood's work terms): the cheapest way to bend and stretch one piece of
//! wire onto the other, found by dynamic programming over a grid.
//!
//! Node (i, j) pairs sample i of the *target* (down the side) with sample j of
//! the *source* (across the top). Moves: down (i + 1), across (j + 1),
//! diagonal (both). A down move may not directly follow an across move, nor an
//! across move a down move. Bending work depends on the last two moves (the
//! three points a turn needs), so the DP's state is (node, move into it): the
//! seven allowed move pairs of 6.6 are its transitions, and the optimum is exact
//! (the original keeps one cost per node instead, `docs/LEGACY.md`).

mod dp;

use crate::error::{Error, Result, finite};
use crate::euler::{Channel, Signals};
pub use crate::limits::{MAX_GRID_NODES, MAX_LEGACY_TIMEWARP_WORK, MAX_TIMEWARP_WORK};

use dp::{Prepared, solve};

/// A move on the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Move {
    /// Both signals advance.
    Diagonal = 0,
    /// Only the source advances (several source samples on one target sample).
    Across = 1,
    /// Only the target advances (one source sample held over several target samples).
    Down = 2,
}

impl Move {
    pub(crate) const ALL: [Move; 3] = [Move::Diagonal, Move::Across, Move::Down];

    pub(crate) fn step(self) -> (usize, usize) {
        match self {
            Move::Diagonal => (1, 1),
            Move::Across => (0, 1),
            Move::Down => (1, 0),
        }
    }

    /// The rule of 6.5.2: no across right after down, no down right after across.
    pub fn may_follow(self, previous: Move) -> bool {
        !matches!((previous, self), (Move::Down, Move::Across) | (Move::Across, Move::Down))
    }
}

/// Weights and constants of the work terms. Defaults are the original's
/// (bendWeight 5, stretchWeight 1, k_b 0.5, e_b 1) and eq. 6.6 with
/// k_s 1, e_s 1, c_s 0.5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkParams {
    /// Weight of the bending term.
    pub bend_weight: f32,
    /// Weight of the stretching term.
    pub stretch_weight: f32,
    /// Bending stiffness k_b.
    pub kb: f32,
    /// Bending elasticity e_b.
    pub eb: f32,
    /// Stretching stiffness k_s.
    pub ks: f32,
    /// Stretching elasticity e_s.
    pub es: f32,
    /// Penalty for a zero-length segment, c_s in [0, 1].
    pub cs: f32,
}

impl Default for WorkParams {
    fn default() -> Self {
        WorkParams { bend_weight: 5.0, stretch_weight: 1.0, kb: 0.5, eb: 1.0, ks: 1.0, es: 1.0, cs: 0.5 }
    }
}

impl WorkParams {
    /// Checks every value is finite and not negative, and c_s is at most 1.
    pub fn validate(&self) -> Result<()> {
        let v = [self.bend_weight, self.stretch_weight, self.kb, self.eb, self.ks, self.es, self.cs];
        let names = ["bend_weight", "stretch_weight", "kb", "eb", "ks", "es", "cs"];
        for (x, n) in v.iter().zip(names) {
            finite(*x, || format!("time-warp parameter {n}"))?;
            if *x < 0.0 {
                return Err(Error::InvalidWeight { what: n.to_string(), value: *x });
            }
        }
        if self.cs > 1.0 {
            return Err(Error::InvalidWeight { what: "cs".into(), value: self.cs });
        }
        Ok(())
    }
}

/// The best path and the warped signal, of one signal.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalWarp {
    /// Nodes (target index, source index) from (0, 0) to the last node.
    pub path: Vec<(usize, usize)>,
    /// The path's total work.
    pub cost: f32,
    /// The source warped onto the target's samples: one value per target sample.
    pub warped: Vec<f32>,
}

/// The one y scale applied to both signals before angles and lengths
/// (6.5.3: rotation values are tiny next to the time step). Chosen so the
/// larger signal's value range spans as many units as its duration in samples
/// spans steps: `(samples - 1) * dt / range`, with dt the time step; 1 for flat signals.
///
/// Flat means a range within [`FLAT_RANGE`] of the values' magnitude (at
/// least 1): float rounding, not motion. A channel that only carries the
/// rounding of a bone turning on another channel (a few 1e-8 rad) would
/// otherwise be scaled by 1e8 and its noise aligned.
pub fn scale_for(target: &[f32], source: &[f32], dt: f32) -> f32 {
    let stats =
        |v: &[f32]| v.iter().fold((f32::MAX, f32::MIN, 0.0f32), |(a, b, m), &x| (a.min(x), b.max(x), m.max(x.abs())));
    let ((tlo, thi, tm), (slo, shi, sm)) = (stats(target), stats(source));
    let r = (thi - tlo).max(shi - slo);
    let flat = FLAT_RANGE * tm.max(sm).max(1.0);
    let n = target.len().max(source.len()).max(2) as f32;
    if r > flat { (n - 1.0) * dt / r } else { 1.0 }
}

/// A signal whose values span less than this (relative to their magnitude,
/// at least 1 radian) is flat for the time warp: 1e-6 rad is far below what
/// an animation shows, and some 10 f32 rounding steps at 1 rad.
pub const FLAT_RANGE: f32 = 1e-6;

/// Time warps `source` onto `target`, both sampled every `dt` seconds.
/// Fails for fewer than three samples, non-finite values, bad parameters, or a
/// grid over [`MAX_GRID_NODES`].
pub fn warp(target: &[f32], source: &[f32], dt: f32, params: &WorkParams) -> Result<SignalWarp> {
    let prep = Prepared::new(target, source, dt, params)?;
    let (cost, path) = solve::<1>(&[&prep], params).pop().expect("one lane");
    let warped = warped_signal(&path, source, target.len());
    Ok(SignalWarp { path, cost, warped })
}

/// Refuses, before any work, `grids` grids of `n` x `m` nodes over `budget`.
pub fn check_work(n: usize, m: usize, grids: usize, budget: usize) -> Result<()> {
    let work = n.saturating_mul(m).saturating_mul(grids);
    if work > budget {
        return Err(Error::TooLarge {
            what: format!("a time warp of {grids} grids of {n} x {m} nodes ({work} nodes; at most {budget})"),
        });
    }
    Ok(())
}

/// Builds the source's values on the target's samples from a path (6.6): a
/// target sample met on one node takes that source sample, unless the source
/// sample is held over a run down, whose values come from the quadratic
/// B-spline through the source's neighbouring samples (the listing's `bSpline`
/// with order 3), spread evenly across the run; a target sample met on a run
/// across takes the average of the source samples it covers.
pub fn warped_signal(path: &[(usize, usize)], source: &[f32], n: usize) -> Vec<f32> {
    let m = source.len();
    let mut out = vec![0.0f32; n];
    let mut k = 0;
    while k < path.len() {
        let (i, j) = path[k];
        // nodes with the same target sample: an across run
        let mut end = k;
        while end + 1 < path.len() && path[end + 1].0 == i {
            end += 1;
        }
        if end > k {
            let sum: f32 = path[k..=end].iter().map(|&(_, j)| source[j]).sum();
            out[i] = sum / (end - k + 1) as f32;
            k = end + 1;
            continue;
        }
        // nodes with the same source sample: a down run
        let mut run = k;
        while run + 1 < path.len() && path[run + 1].1 == j && path[run + 1].0 != path[run].0 {
            run += 1;
        }
        if run > k {
            let r = run - k + 1;
            let (p0, p1, p2) = (source[j.saturating_sub(1)], source[j], source[(j + 1).min(m - 1)]);
            for (q, &(ii, _)) in path[k..=run].iter().enumerate() {
                let u = (q as f32 + 0.5) / r as f32;
                out[ii] = 0.5 * (1.0 - u) * (1.0 - u) * p0 + (-u * u + u + 0.5) * p1 + 0.5 * u * u * p2;
            }
            k = run + 1;
            continue;
        }
        out[i] = source[j];
        k += 1;
    }
    out
}

/// Every channel of every bone of `source` time warped onto `target`
/// (`CSederberg`'s nested loops over bones and x, y, z).
#[derive(Debug, Clone, PartialEq)]
pub struct TimeWarp {
    /// The source on the target's samples.
    pub warped: Signals,
    /// One path per bone and channel, at `bone * 3 + channel`.
    pub paths: Vec<Vec<(usize, usize)>>,
    /// Each path's work, at `bone * 3 + channel`.
    pub costs: Vec<f32>,
}

/// Time warps each bone and channel of `source` onto `target`. Both must have
/// the same bone count and at least three samples; the result is on the
/// target's window and sample times (`timeReassignment`).
pub fn warp_signals(target: &Signals, source: &Signals, params: &WorkParams) -> Result<TimeWarp> {
    if target.bone_count() != source.bone_count() {
        return Err(Error::BoneCountMismatch { expected: target.bone_count(), found: source.bone_count() });
    }
    check_work(target.sample_count(), source.sample_count(), target.bone_count() * 3, MAX_TIMEWARP_WORK)?;
    let dt = 1.0 / target.window().rate;
    let mut preps = Vec::with_capacity(target.bone_count() * 3);
    for bone in 0..target.bone_count() {
        for c in Channel::ALL {
            preps.push(Prepared::new(target.channel(bone, c), source.channel(bone, c), dt, params)?);
        }
    }
    const LANES: usize = 8;
    let mut solved = Vec::with_capacity(preps.len());
    for chunk in preps.chunks(LANES) {
        let refs: Vec<&Prepared> = chunk.iter().collect();
        solved.extend(solve::<LANES>(&refs, params));
    }
    let n = target.sample_count();
    let mut data = Vec::with_capacity(target.raw().len());
    let (mut paths, mut costs) = (Vec::with_capacity(solved.len()), Vec::with_capacity(solved.len()));
    for (k, (cost, path)) in solved.into_iter().enumerate() {
        let c = Channel::ALL[k % 3];
        data.extend_from_slice(&warped_signal(&path, source.channel(k / 3, c), n));
        paths.push(path);
        costs.push(cost);
    }
    Ok(TimeWarp { warped: target.with_raw(data), paths, costs })
}
