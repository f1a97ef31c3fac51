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
    let prep = Prepared::new(target, source, dt, params)?;
    let (cost, path) = solve::<1>(&[&prep], params).pop().expect("one lane");
    let warped = warped_signal(&path, source, target.len());
    Ok(TimeWarp { path, cost, warped })
}

/// One signal pair's per-sample terms: segment lengths and turns, and the
/// work of the moves that depend on one signal only.
struct Prepared {
    n: usize,
    m: usize,
    tlen: Vec<f32>,
    slen: Vec<f32>,
    tturn: Vec<f32>,
    sturn: Vec<f32>,
    across_st: Vec<f32>,
    down_st: Vec<f32>,
    across_bend: Vec<f32>,
    down_bend: Vec<f32>,
}

/// `x^e`, known at compile time to be `x` when `UNIT` (e == 1): no branch in
/// the DP's loops, so they vectorise.
#[inline(always)]
fn pow_u<const UNIT: bool>(x: f32, e: f32) -> f32 {
    if UNIT { x } else { x.powf(e) }
}

/// Stretching work of eq. 6.6 between segment lengths `l0` and `l1`.
#[inline(always)]
fn stretch(l0: f32, l1: f32, p: &WorkParams) -> f32 {
    if p.es == 1.0 { stretch_u::<true>(l0, l1, p) } else { stretch_u::<false>(l0, l1, p) }
}

#[inline(always)]
fn stretch_u<const UNIT: bool>(l0: f32, l1: f32, p: &WorkParams) -> f32 {
    let den = (1.0 - p.cs) * l0.min(l1) + p.cs * l0.max(l1);
    let v = p.ks * pow_u::<UNIT>((l1 - l0).abs(), p.es) / den;
    if den <= 0.0 { 0.0 } else { v }
}

impl Prepared {
    fn new(target: &[f32], source: &[f32], dt: f32, params: &WorkParams) -> Result<Prepared> {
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
        // Turn of each signal at sample k, from segment k - 1 to segment k, in
        // (-pi, pi]: one atan2 of their cross and dot products.
        let turns = |seg: &[(f32, f32)], count: usize| -> Vec<f32> {
            (0..count)
                .map(|k| {
                    if k == 0 || k + 1 >= count {
                        return 0.0;
                    }
                    let (a, b) = (seg[k - 1], seg[k]);
                    (a.0 * b.1 - a.1 * b.0).atan2(a.0 * b.0 + a.1 * b.1)
                })
                .collect()
        };
        let tturn = turns(&tseg, n);
        let sturn = turns(&sseg, m);
        let bend_k = params.kb * params.bend_weight;
        let across_st = (0..m)
            .map(|j| if j == 0 { 0.0 } else { stretch(0.0, slen[j - 1], params) * params.stretch_weight })
            .collect();
        let down_st = (0..n)
            .map(|i| if i == 0 { 0.0 } else { stretch(tlen[i - 1], 0.0, params) * params.stretch_weight })
            .collect();
        // (two loops: with one, the compiler calls powf before testing the exponent)
        let bends = |turn: &[f32]| -> Vec<f32> {
            if params.eb == 1.0 {
                turn.iter().map(|t| bend_k * t.abs()).collect()
            } else {
                turn.iter().map(|t| bend_k * t.abs().powf(params.eb)).collect()
            }
        };
        let across_bend = bends(&sturn);
        let down_bend = bends(&tturn);
        Ok(Prepared { n, m, tlen, slen, tturn, sturn, across_st, down_st, across_bend, down_bend })
    }
}

// The DP's three passes over a row of `L` grids side by side. Each is a
// function of its own, with its mins written as compares, so the compiler
// vectorises the innermost loop over the lanes. `row` holds the row's back
// pointers, three per node (diagonal, across, down).

/// Diagonal moves into row i from row i - 1: `prev` holds row i - 1's costs
/// by state (diagonal, across, down); `target` the target's segment length,
/// turn and down bend for row i; `source` the source's segment lengths, turns
/// and across bends along the row.
#[inline(never)]
fn diagonal_row<const L: usize, const UNIT: bool>(
    cd: &mut [[f32; L]],
    row: &mut [[u8; L]],
    prev: [&[[f32; L]]; 3],
    target: [&[f32; L]; 3],
    source: [&[[f32; L]]; 3],
    p: &WorkParams,
) {
    let [pd, pa, pw] = prev;
    let [tl, tt, db] = target;
    let [slen, sturn, abend] = source;
    let (cs, ks, es, sw, bk, eb) = (p.cs, p.ks, p.es, p.stretch_weight, p.kb * p.bend_weight, p.eb);
    let m = cd.len();
    for j in 1..m {
        let (d0, a0, w0, sl, stn, ab) =
            (&pd[j - 1], &pa[j - 1], &pw[j - 1], &slen[j - 1], &sturn[j - 1], &abend[j - 1]);
        let (out, from) = (&mut cd[j], &mut row[j * 3]);
        for k in 0..L {
            let (l0, l1) = (tl[k], sl[k]);
            let (lo, hi) = if l0 < l1 { (l0, l1) } else { (l1, l0) };
            let den = (1.0 - cs) * lo + cs * hi;
            let v = ks * pow_u::<UNIT>((l1 - l0).abs(), es) / den;
            let st = (if den <= 0.0 { 0.0 } else { v }) * sw;
            let dd = d0[k] + bk * pow_u::<UNIT>((tt[k] - stn[k]).abs(), eb);
            let ad = a0[k] + ab[k];
            let wd = w0[k] + db[k];
            let (c, f) = min2(dd, ad, 0, 1);
            let (c, f) = min2(c, wd, f, 2);
            out[k] = c + st;
            from[k] = f;
        }
    }
}

/// Down moves into row i from row i - 1 (`pd`, `pw`: its diagonal and down
/// costs); `dst`, `db`: the down move's stretch and bend for row i.
#[inline(never)]
fn down_row<const L: usize>(
    cw: &mut [[f32; L]],
    row: &mut [[u8; L]],
    pd: &[[f32; L]],
    pw: &[[f32; L]],
    dst: &[f32; L],
    db: &[f32; L],
) {
    for (((out, from), d0), w0) in cw.iter_mut().zip(row.chunks_exact_mut(3)).zip(pd).zip(pw) {
        for k in 0..L {
            let (c, f) = min2(d0[k], w0[k], 0, 2);
            out[k] = c + dst[k] + db[k];
            from[2][k] = f;
        }
    }
}

/// Across moves along row i, from its diagonal costs `cd` (serial in j,
/// parallel over the lanes).
#[inline(never)]
fn across_row<const L: usize>(
    ca: &mut [[f32; L]],
    row: &mut [[u8; L]],
    cd: &[[f32; L]],
    across_st: &[[f32; L]],
    across_bend: &[[f32; L]],
) {
    let mut prev = ca[0];
    for j in 1..ca.len() {
        let (d0, st, ab) = (&cd[j - 1], &across_st[j], &across_bend[j - 1]);
        let from = &mut row[j * 3 + 1];
        for k in 0..L {
            let (c, f) = min2(d0[k], prev[k], 0, 1);
            prev[k] = c + st[k] + ab[k];
            from[k] = f;
        }
        ca[j] = prev;
    }
}

/// Branch-free min with the index of the winner.
#[inline(always)]
fn min2(x: f32, y: f32, a: u8, b: u8) -> (f32, u8) {
    let t = y < x;
    (if t { y } else { x }, if t { b } else { a })
}

/// The exact (node, move) DP for up to `L` grids of one size at once, lane by
/// lane in the innermost loops: the along-the-row dependency of across moves
/// is serial within a grid, so independent grids side by side keep the
/// arithmetic units busy (and the compiler vectorises over the lanes).
/// Returns each grid's least work and path from (0, 0).
///
/// Each move's transitions, written out (6.6's seven pairs): diagonal after
/// diagonal, across or down (both signals may turn); across after diagonal or
/// across (only the source turns); down after diagonal or down (only the
/// target turns).
fn solve<const L: usize>(preps: &[&Prepared], params: &WorkParams) -> Vec<(f32, Vec<(usize, usize)>)> {
    if params.eb == 1.0 && params.es == 1.0 {
        solve_u::<L, true>(preps, params)
    } else {
        solve_u::<L, false>(preps, params)
    }
}

fn solve_u<const L: usize, const UNIT: bool>(
    preps: &[&Prepared],
    params: &WorkParams,
) -> Vec<(f32, Vec<(usize, usize)>)> {
    const INF: f32 = f32::INFINITY;
    let lanes = preps.len();
    assert!(lanes >= 1 && lanes <= L);
    let (n, m) = (preps[0].n, preps[0].m);
    assert!(preps.iter().all(|p| p.n == n && p.m == m));
    // lane-interleaved copies of the per-sample terms (unused lanes repeat lane 0)
    let lane = |k: usize| preps[if k < lanes { k } else { 0 }];
    fn interleave<const L: usize>(lanes: [&[f32]; L]) -> Vec<[f32; L]> {
        let mut out = vec![[0.0f32; L]; lanes[0].len()];
        for (k, v) in lanes.iter().enumerate() {
            for (o, &x) in out.iter_mut().zip(v.iter()) {
                o[k] = x;
            }
        }
        out
    }
    let tlen = interleave::<L>(std::array::from_fn(|k| &lane(k).tlen[..]));
    let slen = interleave::<L>(std::array::from_fn(|k| &lane(k).slen[..]));
    let tturn = interleave::<L>(std::array::from_fn(|k| &lane(k).tturn[..]));
    let sturn = interleave::<L>(std::array::from_fn(|k| &lane(k).sturn[..]));
    let across_st = interleave::<L>(std::array::from_fn(|k| &lane(k).across_st[..]));
    let down_st = interleave::<L>(std::array::from_fn(|k| &lane(k).down_st[..]));
    let across_bend = interleave::<L>(std::array::from_fn(|k| &lane(k).across_bend[..]));
    let down_bend = interleave::<L>(std::array::from_fn(|k| &lane(k).down_bend[..]));
    let sw = params.stretch_weight;

    // Costs by state, one row at a time (diagonal, across, down into the
    // node); back pointers for the whole grid. 3 marks a first move.
    let row_of = || vec![[INF; L]; m];
    let (mut pd, mut pa, mut pw) = (row_of(), row_of(), row_of());
    let (mut cd, mut ca, mut cw) = (row_of(), row_of(), row_of());
    // (zeroed: every entry the trace back reads is written first)
    let mut back = vec![[0u8; L]; n * m * 3];
    // row 0: across moves only
    for j in 1..m {
        for k in 0..L {
            let (c, f) = if j == 1 { (across_st[1][k], 3) } else { min2(pd[j - 1][k], pa[j - 1][k], 0, 1) };
            pa[j][k] = if j == 1 { c } else { c + across_st[j][k] + across_bend[j - 1][k] };
            back[j * 3 + 1][k] = f;
        }
    }
    for i in 1..n {
        let row = &mut back[i * m * 3..(i + 1) * m * 3];
        let (tl, tt, dbend, dst) = (tlen[i - 1], tturn[i - 1], down_bend[i - 1], down_st[i]);
        cd[0] = [INF; L];
        diagonal_row::<L, UNIT>(
            &mut cd,
            row,
            [&pd, &pa, &pw],
            [&tl, &tt, &dbend],
            [&slen, &sturn, &across_bend],
            params,
        );
        down_row(&mut cw, row, &pd, &pw, &dst, &dbend);
        if i == 1 {
            for k in 0..L {
                cd[1][k] = stretch_u::<UNIT>(tl[k], slen[0][k], params) * sw;
                row[3][k] = 3;
                cw[0][k] = down_st[1][k];
                row[2][k] = 3;
            }
        }
        ca[0] = [INF; L];
        across_row(&mut ca, row, &cd, &across_st, &across_bend);
        std::mem::swap(&mut pd, &mut cd);
        std::mem::swap(&mut pa, &mut ca);
        std::mem::swap(&mut pw, &mut cw);
    }
    // the last row is in p*; best move into the last node, then walk back
    (0..lanes)
        .map(|k| {
            let last = [pd[m - 1][k], pa[m - 1][k], pw[m - 1][k]];
            let (mut best, mut mv) = (INF, Move::Diagonal);
            for m2 in Move::ALL {
                if last[m2 as usize] < best {
                    best = last[m2 as usize];
                    mv = m2;
                }
            }
            let mut path = vec![(n - 1, m - 1)];
            let (mut i, mut j) = (n - 1, m - 1);
            while (i, j) != (0, 0) {
                let b = back[(i * m + j) * 3 + mv as usize][k];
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
            (best, path)
        })
        .collect()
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
    let mut preps = Vec::with_capacity(target.bone_count() * 3);
    for bone in 0..target.bone_count() {
        for c in crate::euler::Channel::ALL {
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
        let c = crate::euler::Channel::ALL[k % 3];
        data.extend_from_slice(&warped_signal(&path, source.channel(k / 3, c), n));
        paths.push(path);
        costs.push(cost);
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
    let ta = crate::legacy::sample_times(target.window())?;
    let tb = crate::legacy::sample_times(source.window())?;
    let (warped, grids) = crate::legacy::sederberg::warp_signals(target, &ta, source, &tb, params)?;
    let paths = grids.iter().map(|g| g.path.iter().rev().map(|&(x, y)| (y, x)).collect()).collect();
    let costs = grids.iter().map(|g| *g.costs.last().unwrap_or(&0.0)).collect();
    Ok(WarpedSignals { warped, paths, costs })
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
/// band of `target`, and the warped bands are summed with `gains` (one per band),
/// the lowest band first. Both must be filterable (5 samples or more) with the
/// same band count.
pub fn warp_bands(
    target: &crate::morph::MorphData,
    source: &crate::morph::MorphData,
    gains: &[f32],
    params: &WorkParams,
) -> Result<crate::euler::Signals> {
    warp_bands_with(target, source, gains, params, crate::Mode::Clean)
}

/// As [`warp_bands`], with the arithmetic of `mode`: [`Mode::Legacy`] warps
/// each band with [`warp_signals_with`]'s legacy mode, and with all gains 1
/// the sum is `eulerSumMorphed`'s.
///
/// [`Mode::Legacy`]: crate::Mode::Legacy
pub fn warp_bands_with(
    target: &crate::morph::MorphData,
    source: &crate::morph::MorphData,
    gains: &[f32],
    params: &WorkParams,
    mode: crate::Mode,
) -> Result<crate::euler::Signals> {
    let (tb, sb) = (target.filter_bank()?, source.filter_bank()?);
    if tb.band_count() != sb.band_count() {
        return Err(Error::GainCount { expected: tb.band_count(), found: sb.band_count() });
    }
    crate::filter::check_gains(gains, tb.band_count())?;
    if target.bone_count() != source.bone_count() {
        return Err(Error::BoneCountMismatch { expected: target.bone_count(), found: source.bone_count() });
    }
    let signals = target.signals();
    let mut data = vec![0.0f32; signals.raw().len()];
    for k in (0..gains.len()).rev() {
        let w = warp_signals_with(&tb.band_signals(k)?, &sb.band_signals(k)?, params, mode)?;
        for (o, v) in data.iter_mut().zip(w.warped.raw()) {
            *o += gains[k] * v;
        }
    }
    Ok(signals.with_raw(data))
}
