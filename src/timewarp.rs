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

use crate::error::{Error, Result};

/// Largest grid solved: target samples x source samples.
pub const MAX_GRID_NODES: usize = 1 << 22;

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
    const ALL: [Move; 3] = [Move::Diagonal, Move::Across, Move::Down];

    fn step(self) -> (usize, usize) {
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
            crate::error::finite(*x, || format!("time-warp parameter {n}"))?;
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

/// The best path and the warped signal.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeWarp {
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
pub fn scale_for(target: &[f32], source: &[f32], dt: f32) -> f32 {
    let range = |v: &[f32]| {
        let (lo, hi) = v.iter().fold((f32::MAX, f32::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        hi - lo
    };
    let r = range(target).max(range(source));
    let n = target.len().max(source.len()).max(2) as f32;
    if r > 1e-9 { (n - 1.0) * dt / r } else { 1.0 }
}

/// Time warps `source` onto `target`, both sampled every `dt` seconds.
/// Fails for fewer than three samples, non-finite values, bad parameters, or a
/// grid over [`MAX_GRID_NODES`].
pub fn warp(target: &[f32], source: &[f32], dt: f32, params: &WorkParams) -> Result<TimeWarp> {
    let (n, m) = (target.len(), source.len());
    if n < 3 || m < 3 {
        return Err(Error::TooShort { samples: n.min(m), needed: 3 });
    }
    match n.checked_mul(m) {
        Some(x) if x <= MAX_GRID_NODES => {}
        _ => {
            return Err(Error::TooLarge {
                what: format!("a {n} x {m} time-warp grid (at most {MAX_GRID_NODES} nodes)"),
            });
        }
    }
    params.validate()?;
    crate::error::finite(dt, || "time step".into())?;
    for (k, &v) in target.iter().chain(source).enumerate() {
        crate::error::finite(v, || format!("signal sample {k}"))?;
    }
    let s = scale_for(target, source, dt);
    // Segment vectors and lengths, precomputed per signal.
    let seg = |v: &[f32], i: usize| (dt, (v[i + 1] - v[i]) * s);
    let tseg: Vec<(f32, f32)> = (0..n - 1).map(|i| seg(target, i)).collect();
    let sseg: Vec<(f32, f32)> = (0..m - 1).map(|j| seg(source, j)).collect();
    let len = |v: (f32, f32)| (v.0 * v.0 + v.1 * v.1).sqrt();
    let tlen: Vec<f32> = tseg.iter().map(|&v| len(v)).collect();
    let slen: Vec<f32> = sseg.iter().map(|&v| len(v)).collect();
    let ang = |v: (f32, f32)| v.1.atan2(v.0);
    let tang: Vec<f32> = tseg.iter().map(|&v| ang(v)).collect();
    let sang: Vec<f32> = sseg.iter().map(|&v| ang(v)).collect();

    // Turn of each signal at sample k (between segments k - 1 and k), wrapped to (-pi, pi].
    let wrap = |d: f32| (d + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI;
    let tturn: Vec<f32> =
        (0..n).map(|k| if k == 0 || k + 1 >= n { 0.0 } else { wrap(tang[k] - tang[k - 1]) }).collect();
    let sturn: Vec<f32> =
        (0..m).map(|k| if k == 0 || k + 1 >= m { 0.0 } else { wrap(sang[k] - sang[k - 1]) }).collect();
    // Work terms with the common exponent 1 taken without powf.
    let pow = |x: f32, e: f32| if e == 1.0 { x } else { x.powf(e) };
    let stretch = |l0: f32, l1: f32| {
        let den = (1.0 - params.cs) * l0.min(l1) + params.cs * l0.max(l1);
        if den <= 0.0 { 0.0 } else { params.ks * pow((l1 - l0).abs(), params.es) / den }
    };
    let bend_k = params.kb * params.bend_weight;

    // Each move's transitions, written out (6.6's seven pairs):
    //   diagonal after diagonal, across or down: both signals may turn;
    //   across after diagonal or across: only the source turns;
    //   down after diagonal or down: only the target turns.
    const INF: f32 = f32::INFINITY;
    let (d_, a_, w_) = (Move::Diagonal as usize, Move::Across as usize, Move::Down as usize);
    let idx = |i: usize, j: usize, mv: usize| (i * m + j) * 3 + mv;
    let mut cost = vec![INF; n * m * 3];
    let mut back = vec![u8::MAX; n * m * 3];
    let across_st: Vec<f32> =
        (0..m).map(|j| if j == 0 { 0.0 } else { stretch(0.0, slen[j - 1]) * params.stretch_weight }).collect();
    let down_st: Vec<f32> =
        (0..n).map(|i| if i == 0 { 0.0 } else { stretch(tlen[i - 1], 0.0) * params.stretch_weight }).collect();
    let across_bend: Vec<f32> = sturn.iter().map(|t| bend_k * pow(t.abs(), params.eb)).collect();
    let down_bend: Vec<f32> = tturn.iter().map(|t| bend_k * pow(t.abs(), params.eb)).collect();
    let min2 = |x: f32, y: f32, a: u8, b: u8| if y < x { (y, b) } else { (x, a) };
    for i in 0..n {
        for j in 0..m {
            if i == 0 && j == 0 {
                continue;
            }
            if i > 0 && j > 0 {
                let st = stretch(tlen[i - 1], slen[j - 1]) * params.stretch_weight;
                let p = idx(i - 1, j - 1, 0);
                let (c, from) = if i == 1 && j == 1 {
                    (st, 3)
                } else {
                    let dd = cost[p + d_] + bend_k * pow((tturn[i - 1] - sturn[j - 1]).abs(), params.eb);
                    let ad = cost[p + a_] + across_bend[j - 1];
                    let wd = cost[p + w_] + down_bend[i - 1];
                    let (c, f) = min2(dd, ad, d_ as u8, a_ as u8);
                    let (c, f) = min2(c, wd, f, w_ as u8);
                    (c + st, f)
                };
                cost[idx(i, j, d_)] = c;
                back[idx(i, j, d_)] = from;
            }
            if j > 0 {
                let p = idx(i, j - 1, 0);
                let (c, from) = if i == 0 && j == 1 {
                    (across_st[j], 3)
                } else {
                    let (c, f) = min2(cost[p + d_], cost[p + a_], d_ as u8, a_ as u8);
                    (c + across_st[j] + across_bend[j - 1], f)
                };
                cost[idx(i, j, a_)] = c;
                back[idx(i, j, a_)] = from;
            }
            if i > 0 {
                let p = idx(i - 1, j, 0);
                let (c, from) = if i == 1 && j == 0 {
                    (down_st[i], 3)
                } else {
                    let (c, f) = min2(cost[p + d_], cost[p + w_], d_ as u8, w_ as u8);
                    (c + down_st[i] + down_bend[i - 1], f)
                };
                cost[idx(i, j, w_)] = c;
                back[idx(i, j, w_)] = from;
            }
        }
    }
    let idx = |i: usize, j: usize, mv: Move| (i * m + j) * 3 + mv as usize;
    // Best move into the last node, then walk back.
    let (mut best, mut mv) = (INF, Move::Diagonal);
    for m2 in Move::ALL {
        let c = cost[idx(n - 1, m - 1, m2)];
        if c < best {
            best = c;
            mv = m2;
        }
    }
    let mut path = vec![(n - 1, m - 1)];
    let (mut i, mut j) = (n - 1, m - 1);
    while (i, j) != (0, 0) {
        let b = back[idx(i, j, mv)];
        let (di, dj) = mv.step();
        i -= di;
        j -= dj;
        path.push((i, j));
        if b == 3 {
            break;
        }
        mv = Move::ALL[b as usize];
    }
    path.reverse();
    let warped = warped_signal(&path, source, n);
    Ok(TimeWarp { path, cost: best, warped })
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
pub struct WarpedSignals {
    /// The source on the target's samples.
    pub warped: crate::euler::Signals,
    /// One path per bone and channel, at `bone * 3 + channel`.
    pub paths: Vec<Vec<(usize, usize)>>,
    /// Each path's work, at `bone * 3 + channel`.
    pub costs: Vec<f32>,
}

/// Time warps each bone and channel of `source` onto `target`. Both must have
/// the same bone count and at least three samples; the result is on the
/// target's window and sample times (`timeReassignment`).
pub fn warp_signals(
    target: &crate::euler::Signals,
    source: &crate::euler::Signals,
    params: &WorkParams,
) -> Result<WarpedSignals> {
    if target.bone_count() != source.bone_count() {
        return Err(Error::BoneCountMismatch { expected: target.bone_count(), found: source.bone_count() });
    }
    let dt = 1.0 / target.window().rate;
    let mut data = Vec::with_capacity(target.raw().len());
    let (mut paths, mut costs) = (Vec::new(), Vec::new());
    for bone in 0..target.bone_count() {
        for c in crate::euler::Channel::ALL {
            let w = warp(target.channel(bone, c), source.channel(bone, c), dt, params)?;
            data.extend_from_slice(&w.warped);
            paths.push(w.path);
            costs.push(w.cost);
        }
    }
    Ok(WarpedSignals { warped: target.with_raw(data), paths, costs })
}

/// As [`warp_signals`], with the arithmetic of `mode`. [`Mode::Legacy`] is
/// the original's `CSederberg` ([`crate::legacy::sederberg`]): `target` is its
/// first signal (`a`, down the side, whose samples and times the result
/// takes) and `source` its second (`b`, across); diagonal moves take the
/// target's value shifted to oscillate about the source's first sample (the
/// listing's built-in pose shift), runs take the source's values. Paths are
/// (target, source) pairs from (0, 0); costs are the last node's. Legacy mode
/// fails with [`Error::LegacyOutOfBounds`] where the original reads past an
/// array.
///
/// [`Mode::Legacy`]: crate::Mode::Legacy
pub fn warp_signals_with(
    target: &crate::euler::Signals,
    source: &crate::euler::Signals,
    params: &WorkParams,
    mode: crate::Mode,
) -> Result<WarpedSignals> {
    if mode == crate::Mode::Clean {
        return warp_signals(target, source, params);
    }
    if target.bone_count() != source.bone_count() {
        return Err(Error::BoneCountMismatch { expected: target.bone_count(), found: source.bone_count() });
    }
    let ta = crate::legacy::sample_times(target.window())?;
    let tb = crate::legacy::sample_times(source.window())?;
    let n = target.sample_count();
    let mut data = Vec::with_capacity(target.raw().len());
    let (mut paths, mut costs) = (Vec::new(), Vec::new());
    for bone in 0..target.bone_count() {
        for c in crate::euler::Channel::ALL {
            let down: Vec<_> = ta.iter().copied().zip(target.channel(bone, c).iter().copied()).collect();
            let across: Vec<_> = tb.iter().copied().zip(source.channel(bone, c).iter().copied()).collect();
            let g = crate::legacy::sederberg::grid(&down, &across, params)?;
            if g.result.len() < n {
                return Err(Error::LegacyOutOfBounds {
                    what: format!("CSederberg copies {n} result points of {}", g.result.len()),
                });
            }
            data.extend(g.result[..n].iter().map(|p| p.1));
            paths.push(g.path.iter().rev().map(|&(x, y)| (y, x)).collect());
            costs.push(*g.costs.last().unwrap_or(&0.0));
        }
    }
    Ok(WarpedSignals { warped: target.with_raw(data), paths, costs })
}

/// The channel with the most motion over both signal sets (largest summed
/// variance): its path sets the timing of a whole-character blend.
pub fn dominant_channel(a: &crate::euler::Signals, b: &crate::euler::Signals) -> (usize, crate::euler::Channel) {
    let var = |v: &[f32]| {
        let m = v.iter().sum::<f32>() / v.len() as f32;
        v.iter().map(|x| (x - m) * (x - m)).sum::<f32>() / v.len() as f32
    };
    let mut best = (0, crate::euler::Channel::Pitch, -1.0f32);
    for bone in 0..a.bone_count().min(b.bone_count()) {
        for c in crate::euler::Channel::ALL {
            let v = var(a.channel(bone, c)) + var(b.channel(bone, c));
            if v > best.2 {
                best = (bone, c, v);
            }
        }
    }
    (best.0, best.1)
}

/// Blends two clips after aligning them (thesis 6.5, 7.2: walk + run -> jog).
///
/// Each clip is sampled over its own window (give each a whole number of
/// cycles, the same number for both, so the blend loops); `a` is time warped
/// onto `b` along the path of their dominant channel, and along that path
/// every channel and the root translation are blended with weight `w` (0 is
/// `b`, 1 is `a`), and so are the sample times. The result is resampled at `b`'s
/// rate and timed from 0; its duration lies between the two windows'.
pub fn blend(
    a: &crate::clip::Clip,
    a_window: crate::sample::SampleWindow,
    b: &crate::clip::Clip,
    b_window: crate::sample::SampleWindow,
    w: f32,
    params: &WorkParams,
) -> Result<crate::clip::Clip> {
    use crate::clip::{PositionKey, RotationKey, Track};
    crate::error::finite(w, || "blend weight".into())?;
    if !(0.0..=1.0).contains(&w) {
        return Err(Error::InvalidWeight { what: "blend weight".into(), value: w });
    }
    if a.bone_count() != b.bone_count() {
        return Err(Error::BoneCountMismatch { expected: b.bone_count(), found: a.bone_count() });
    }
    let ma = crate::morph::MorphData::from_clip(a, a_window)?;
    let mb = crate::morph::MorphData::from_clip(b, b_window)?;
    let (sa, sb) = (ma.signals(), mb.signals());
    let (bone, ch) = dominant_channel(sa, sb);
    let dt = 1.0 / b_window.rate;
    let tw = warp(sb.channel(bone, ch), sa.channel(bone, ch), dt, params)?;
    // Blended time of each path node, then values resampled on a uniform grid.
    let ta = |j: usize| j as f32 / a_window.rate;
    let tb = |i: usize| i as f32 / b_window.rate;
    let times: Vec<f32> = tw.path.iter().map(|&(i, j)| (1.0 - w) * tb(i) + w * ta(j)).collect();
    let duration = *times.last().unwrap_or(&0.0);
    let rate = b_window.rate;
    let n_out = ((duration * rate) as f64 + 1e-4).floor() as usize + 1;
    let lerp_at = |t: f32, value: &dyn Fn(usize) -> f32| -> f32 {
        // times are non-decreasing along the path: find the bracketing nodes
        let hi = times.partition_point(|&x| x <= t).min(times.len() - 1);
        let lo = hi.saturating_sub(1);
        let span = times[hi] - times[lo];
        let f = if span > 0.0 { ((t - times[lo]) / span).clamp(0.0, 1.0) } else { 0.0 };
        value(lo) * (1.0 - f) + value(hi) * f
    };
    let bones = a.bone_count();
    let mut tracks = Vec::with_capacity(bones);
    for bone in 0..bones {
        let mut rotations = Vec::with_capacity(n_out);
        let mut prev = glam::Quat::IDENTITY;
        // channel values along the path, a's made continuous with b's (whole turns)
        let node_euler = |k: usize| {
            let (i, j) = tw.path[k];
            let (eb, ea) = (sb.euler(bone, i), sa.euler(bone, j).nearest_to(sb.euler(bone, i)));
            [
                eb.pitch + w * (ea.pitch - eb.pitch),
                eb.heading + w * (ea.heading - eb.heading),
                eb.bank + w * (ea.bank - eb.bank),
            ]
        };
        let per_node: Vec<[f32; 3]> = (0..tw.path.len()).map(node_euler).collect();
        for s in 0..n_out {
            let t = s as f32 / rate;
            let e = crate::euler::Euler {
                pitch: lerp_at(t, &|k| per_node[k][0]),
                heading: lerp_at(t, &|k| per_node[k][1]),
                bank: lerp_at(t, &|k| per_node[k][2]),
            };
            let mut q = crate::euler::to_quat(e);
            if s > 0 && q.dot(prev) < 0.0 {
                q = -q;
            }
            prev = q;
            rotations.push(RotationKey { time: t, rotation: q });
        }
        let positions = if ma.bank().has_positions(bone) || mb.bank().has_positions(bone) {
            let (pa, pb) = (ma.bank().positions(), mb.bank().positions());
            let (na, nb) = (ma.sample_count(), mb.sample_count());
            let node_pos: Vec<glam::Vec3> =
                tw.path.iter().map(|&(i, j)| pb[bone * nb + i].lerp(pa[bone * na + j], w)).collect();
            (0..n_out)
                .map(|s| {
                    let t = s as f32 / rate;
                    let p = glam::Vec3::new(
                        lerp_at(t, &|k| node_pos[k].x),
                        lerp_at(t, &|k| node_pos[k].y),
                        lerp_at(t, &|k| node_pos[k].z),
                    );
                    PositionKey { time: t, position: p }
                })
                .collect()
        } else {
            Vec::new()
        };
        tracks.push(Track { rotations, positions });
    }
    crate::clip::Clip::new(tracks)
}

/// The filtered case (`CSederberg` over every band, then `eulerSumMorphed`):
/// each band of each bone and channel of `source` is time warped onto the same
/// band of `target`, and the warped bands are summed with `gains` (one per band).
/// Both must be filterable (5 samples or more) with the same band count.
pub fn warp_bands(
    target: &crate::morph::MorphData,
    source: &crate::morph::MorphData,
    gains: &[f32],
    params: &WorkParams,
) -> Result<crate::euler::Signals> {
    let (tb, sb) = (target.filter_bank()?, source.filter_bank()?);
    if tb.band_count() != sb.band_count() {
        return Err(Error::GainCount { expected: tb.band_count(), found: sb.band_count() });
    }
    crate::filter::check_gains(gains, tb.band_count())?;
    if target.bone_count() != source.bone_count() {
        return Err(Error::BoneCountMismatch { expected: target.bone_count(), found: source.bone_count() });
    }
    let dt = 1.0 / target.window().rate;
    let signals = target.signals();
    let n = signals.sample_count();
    let mut data = vec![0.0f32; signals.raw().len()];
    for bone in 0..signals.bone_count() {
        for c in crate::euler::Channel::ALL {
            let out = &mut data[(bone * 3 + c as usize) * n..(bone * 3 + c as usize + 1) * n];
            for (k, &g) in gains.iter().enumerate() {
                let w = warp(tb.band(k, bone, c)?, sb.band(k, bone, c)?, dt, params)?;
                for (o, v) in out.iter_mut().zip(&w.warped) {
                    *o += g * v;
                }
            }
        }
    }
    Ok(signals.with_raw(data))
}
