//! The time warp's dynamic programme (thesis 6.5, 6.6): per-signal terms
//! precomputed once, then the exact (node, move) DP over up to eight grids
//! side by side.

use super::{Move, WorkParams, scale_for};
use crate::error::{Error, Result, finite};
use crate::limits::MAX_GRID_NODES;

/// One signal pair's per-sample terms: segment lengths and turns, and the
/// work of the moves that depend on one signal only.
pub(crate) struct Prepared {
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
    pub(crate) fn new(target: &[f32], source: &[f32], dt: f32, params: &WorkParams) -> Result<Prepared> {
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
        finite(dt, || "time step".into())?;
        for (k, &v) in target.iter().chain(source).enumerate() {
            finite(v, || format!("signal sample {k}"))?;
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
pub(crate) fn solve<const L: usize>(preps: &[&Prepared], params: &WorkParams) -> Vec<(f32, Vec<(usize, usize)>)> {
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
