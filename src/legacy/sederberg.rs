//! `CSederberg` (graph.cpp) and `bSpline` as the listing computes them: the
//! legacy mode of the time warp (thesis 6.5, 6.6). The clean version is
//! [`crate::timewarp`]; `docs/LEGACY.md` lists where and why they differ.
//!
//! The original pairs sample `x` of the second signal (`across`, `b`) with
//! sample `y` of the first (`down`, `a`); each node keeps one cost, the least
//! over the move pairs its position allows (so the optimum is not exact); the
//! path is traced back greedily from the last node; the result mixes the
//! first signal shifted about the second's first sample (diagonal moves) with
//! the second's values (runs), and its length depends on the path.
//!
//! Where the original reads past an array, this returns
//! [`Error::LegacyOutOfBounds`] in the same cases.

// The listing's constants (1.5707963, 4.7123889, 6.2831853) are kept as written.
#![allow(clippy::excessive_precision)]

use super::sample_times;
use crate::error::{Error, Result, finite};
use crate::euler::{Channel, Signals};
use crate::limits::MAX_GRID_NODES;
use crate::timewarp::{MAX_LEGACY_TIMEWARP_WORK, TimeWarp, WorkParams, check_work};

/// A point as the original holds one (`MYPOINT`): x time, y value.
pub type Point = (f32, f32);

/// One grid's costs, path and result.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Across points (the second signal) and down points (the first).
    pub across: usize,
    /// Down points.
    pub down: usize,
    /// Each node's cost (`calculateWork`), at `y * across + x`.
    pub costs: Vec<f32>,
    /// The path as `plotPath` records it: from the last node back to (0, 0),
    /// each node as (x across, y down).
    pub path: Vec<(usize, usize)>,
    /// `m_vPathResult`: (time, value) pairs.
    pub result: Vec<Point>,
}

fn oob(what: &str, index: i64, len: usize) -> Error {
    Error::LegacyOutOfBounds { what: format!("{what}: the original reads index {index} of {len}") }
}

/// A double converted to int as the original's x86 build does: out of range
/// (and NaN) gives `i32::MIN`, the "integer indefinite" value.
fn to_int(v: f64) -> i32 {
    if v > i32::MIN as f64 - 1.0 && v < i32::MAX as f64 + 1.0 { v as i32 } else { i32::MIN }
}

/// The power of ten that brings a nonzero `average` to an integer part
/// (`stretchingWork`, `bendingWork2`).
fn scale_of(mut average: f32) -> f32 {
    let mut count = 0;
    let mut int_average = to_int(average as f64);
    if average != 0.0 {
        while int_average == 0 {
            average *= 10.0;
            int_average = to_int(average as f64);
            count += 1;
        }
    }
    if count != 0 { to_int(10f64.powi(count)) as f32 } else { 1.0 }
}

/// `stretchingWork`: `|L0 - L1| / 5` after scaling y by the power of ten of
/// the four points' mean (its own `Ks`, `Cs`, `Es` are unused).
fn stretching_work(a: Point, b: Point, c: Point, d: Point) -> f32 {
    let scale = scale_of((a.1 + b.1 + c.1 + d.1) / 4.0);
    let (ay, by, cy, dy) = (a.1 * scale, b.1 * scale, c.1 * scale, d.1 * scale);
    let len = |dx: f32, dy: f32| ((dx as f64).powi(2) + (dy as f64).powi(2)).sqrt() as f32;
    let l0 = len(a.0 - c.0, ay - cy);
    let l1 = len(b.0 - d.0, by - dy);
    (l0 - l1).abs() / 5.0
}

fn almost_zero(v: f32) -> bool {
    v.abs() <= 0.000001
}

/// The angle `bendingWork2` measures at `b` between `a` and `c` (already
/// centred on `b`), with the listing's quadrant rules and its constants.
fn turn_angle(a: Point, c: Point, ninety: f32, two_seventy: f32) -> f32 {
    let hyp = (a.0 * a.0 + a.1 * a.1).sqrt();
    if almost_zero(hyp) {
        return 3.141592;
    }
    let (cos, sin) = (a.0 / hyp, a.1 / hyp);
    let (x, y) = (cos * c.0 + sin * c.1, -sin * c.0 + cos * c.1);
    if almost_zero(x) {
        if almost_zero(y) {
            3.141592
        } else if y > 0.0 {
            ninety
        } else {
            two_seventy
        }
    } else if x > 0.0 && y >= 0.0 {
        (y / x).atan()
    } else if x < 0.0 {
        (y / x).atan() + 3.141592
    } else {
        6.2831853 - (y / x).atan()
    }
}

/// `bendingWork2`: the difference of the angles the two three-point lines
/// turn through, the second negated when one middle point is a maximum and the
/// other a minimum; y scaled by the power of ten of the six points' mean.
fn bending_work([a, b, c]: [Point; 3], [d, e, f]: [Point; 3], kb: f32, eb: f32) -> f32 {
    let first_max = b.1 > a.1 && b.1 > c.1;
    let first_min = !first_max && b.1 < a.1 && b.1 < c.1;
    let second_max = e.1 > d.1 && e.1 > f.1;
    let second_min = !second_max && e.1 < d.1 && e.1 < f.1;
    let invert = (first_max && second_min) || (first_min && second_max);
    let scale = scale_of((a.1 + b.1 + c.1 + d.1 + e.1 + f.1) / 6.0);
    let s = |p: Point| (p.0, p.1 * scale);
    let (a, b, c, d, e, f) = (s(a), s(b), s(c), s(d), s(e), s(f));
    let first = turn_angle((a.0 - b.0, a.1 - b.1), (c.0 - b.0, c.1 - b.1), 1.7123889, 4.712388);
    let mut second = turn_angle((d.0 - e.0, d.1 - e.1), (f.0 - e.0, f.1 - e.1), 1.5707963, 4.7123889);
    if invert {
        second = -second;
    }
    let x = (first - second).abs();
    kb * if eb == 1.0 { x } else { x.powf(eb) }
}

struct Costs<'a> {
    across: &'a [Point],
    down: &'a [Point],
    n: usize,
    cost: Vec<f32>,
    bend_weight: f32,
    stretch_weight: f32,
    kb: f32,
    eb: f32,
}

type Node = (usize, usize);

impl Costs<'_> {
    fn c(&self, p: Node) -> f32 {
        self.cost[p.1 * self.n + p.0]
    }

    /// Stretching from `p` to `node`, plus `p`'s cost.
    fn st(&self, node: Node, p: Node) -> f32 {
        let (a, d) = (self.across, self.down);
        stretching_work(a[node.0], d[node.1], a[p.0], d[p.1]) * self.stretch_weight + self.c(p)
    }

    /// Stretching from `p` to `node`, bending at `p` with `b` before it, plus `p`'s cost.
    fn sb(&self, node: Node, p: Node, b: Node) -> f32 {
        let (a, d) = (self.across, self.down);
        stretching_work(a[node.0], d[node.1], a[p.0], d[p.1]) * self.stretch_weight
            + bending_work([a[node.0], a[p.0], a[b.0]], [d[node.1], d[p.1], d[b.1]], self.kb, self.eb)
                * self.bend_weight
            + self.c(p)
    }

    /// The first of `options` with the least value, compared with `<` in order.
    fn min(options: &[f32]) -> f32 {
        let mut m = options[0];
        for &o in &options[1..] {
            if o < m {
                m = o;
            }
        }
        m
    }

    /// `calculateWork` for node (x, y); its dead branches (x == across count,
    /// y == down count) are left out.
    fn work(&self, x: usize, y: usize) -> f32 {
        let (n, m) = (self.n, self.down.len());
        if (x, y) == (0, 0) {
            return 2.0;
        }
        if x == 0 && y == m - 1 {
            return (self.c((0, m - 2)) as f64 * 1.1) as f32;
        }
        if x == n - 1 && y == 0 {
            return (self.c((x - 1, 0)) as f64 * 1.1) as f32;
        }
        if x == 0 {
            return if y == 1 { self.st((0, 1), (0, 0)) } else { self.sb((0, y), (0, y - 1), (0, y - 2)) };
        }
        if y == 0 {
            return if x == 1 { self.st((1, 0), (0, 0)) } else { self.sb((x, 0), (x - 1, 0), (x - 2, 0)) };
        }
        let v = (x, y);
        if (x, y) == (1, 1) {
            return self.st(v, (0, 0));
        }
        if (x, y) == (2, 2) {
            return Self::min(&[self.sb(v, (2, 1), (1, 0)), self.sb(v, (1, 1), (0, 0)), self.sb(v, (1, 2), (0, 1))]);
        }
        if y == 1 {
            let back = self.sb(v, (x - 1, 1), (x - 2, 0));
            let diag = self.sb(v, (x - 1, 0), (x - 2, 0));
            return if diag < back { diag } else { back };
        }
        if x == 1 {
            let up = self.sb(v, (1, y - 1), (0, y - 2));
            let diag = self.sb(v, (0, y - 1), (0, y - 2));
            return if up < diag { up } else { diag };
        }
        if y == 2 {
            return Self::min(&[
                self.sb(v, (x - 1, 1), (x - 2, 1)), // diagonalAcross
                self.sb(v, (x - 1, 1), (x - 2, 0)), // diagonalDiagonal
                self.sb(v, (x - 1, 1), (x - 1, 0)), // diagonalUp
                self.sb(v, (x, 1), (x - 1, 0)),     // upDiagonal
                self.sb(v, (x - 1, 2), (x - 2, 2)), // acrossAcross
            ]);
        }
        if x == 2 {
            return Self::min(&[
                self.sb(v, (2, y - 1), (2, y - 2)), // upUp
                self.sb(v, (1, y - 1), (0, y - 1)), // diagonalAcross
                self.sb(v, (1, y - 1), (0, y - 2)), // diagonalDiagonal
                self.sb(v, (1, y - 1), (1, y - 2)), // diagonalUp
                self.sb(v, (2, y - 1), (1, y - 2)), // upDiagonal
                self.sb(v, (1, y), (0, y - 1)),     // acrossDiagonal
            ]);
        }
        Self::min(&[
            self.sb(v, (x, y - 1), (x, y - 2)),         // upUp
            self.sb(v, (x, y - 1), (x - 1, y - 2)),     // upDiagonal
            self.sb(v, (x - 1, y - 1), (x - 1, y - 2)), // diagonalUp
            self.sb(v, (x - 1, y - 1), (x - 2, y - 2)), // diagonalDiagonal
            self.sb(v, (x - 1, y - 1), (x - 2, y - 1)), // diagonalAcross
            self.sb(v, (x - 1, y), (x - 2, y - 1)),     // acrossDiagonal
            self.sb(v, (x - 1, y), (x - 2, y)),         // acrossAcross
        ])
    }
}

/// `plotPath`'s trace back from the last node: the cheapest of the allowed
/// neighbours by node cost, row 1 and column 1 forced towards (1, 1), then
/// (0, 0). Recorded from the last node back.
fn trace_back(cost: &[f32], n: usize, m: usize) -> Vec<(usize, usize)> {
    let c = |x: usize, y: usize| cost[y * n + x];
    let mut path: Vec<(usize, usize)> = Vec::with_capacity(n + m);
    let (mut x, mut y) = (n - 1, m - 1);
    let mut first = true;
    loop {
        // (north: y - 1, west: x - 1)
        let (north, west);
        if first || (x > 1 && y > 1) {
            let (mut up_ok, mut across_ok) = (true, true);
            if let (false, Some(&(px, py))) = (first, path.last()) {
                if px == x && py == y + 1 {
                    across_ok = false;
                }
                if px == x + 1 && py == y {
                    up_ok = false;
                }
            }
            let mut best = c(x - 1, y - 1);
            let (mut nn, mut ww) = (true, true);
            if up_ok && c(x, y - 1) < best {
                best = c(x, y - 1);
                ww = false;
            }
            if across_ok && c(x - 1, y) < best {
                nn = false;
                ww = true;
            }
            (north, west) = (nn, ww);
        } else if x == 1 && y == 1 {
            (north, west) = (true, true);
        } else if x == 1 {
            (north, west) = (true, false);
        } else {
            (north, west) = (false, true);
        }
        first = false;
        path.push((x, y));
        x -= west as usize;
        y -= north as usize;
        if (x, y) == (0, 0) {
            break;
        }
    }
    path.push((0, 0));
    path
}

/// `bSpline` with three control points (order 3, knots 0..=5) at `u`.
fn spline(points: &[Point; 3], u: f32) -> Point {
    fn cox_de_boor(k: i32, d: i32, u: f32) -> f32 {
        // knots are 0, 1, 2, ... (the constructor's 0..d, then one per point)
        let knot = |i: i32| i as f32;
        if d == 1 {
            return if u >= knot(k) && u < knot(k + 1) { 1.0 } else { 0.0 };
        }
        let left = ((u - knot(k)) / (d - 1) as f32) * cox_de_boor(k, d - 1, u);
        let right = ((knot(k + d) - u) / (d - 1) as f32) * cox_de_boor(k + 1, d - 1, u);
        left + right
    }
    let (mut x, mut y) = (0.0f32, 0.0f32);
    for (j, p) in points.iter().enumerate() {
        x += p.0 * cox_de_boor(j as i32, 3, u);
        y += p.1 * cox_de_boor(j as i32, 3, u);
    }
    (x, y)
}

/// `findOptimalPath` after `plotPath`: the result along the recorded path.
fn path_result(path: &[(usize, usize)], across: &[Point], down: &[Point]) -> Result<Vec<Point>> {
    let (n, m) = (across.len(), down.len());
    let size = path.len();
    let at = |k: usize| path[k];
    let is_across = |k: usize| at(k - 1).0 == at(k).0 + 1 && at(k - 1).1 == at(k).1;
    let is_down = |k: usize| at(k - 1).0 == at(k).0 && at(k - 1).1 == at(k).1 + 1;
    let mut out: Vec<Point> = Vec::with_capacity(m + 2);
    let mut pp = 1usize;
    loop {
        let (p1, p2) = (at(size - 1 - pp), at(size - pp));
        if p1.0 == p2.0 + 1 && p1.1 == p2.1 + 1 {
            let mut average = 0.0f32;
            for d in down {
                average += d.1;
            }
            average /= m as f32;
            let shift = across[0].1 - average;
            let y = down.get(p2.0).ok_or_else(|| oob("findOptimalPath m_pDown", p2.0 as i64, m))?.1;
            out.push((across[p2.0].0, y + shift));
            pp += 1;
        } else if is_across(size - pp) {
            let mut fv = vec![across[p2.0]];
            loop {
                fv.push(across[at(size - 1 - pp).0]);
                pp += 1;
                if size == pp || !is_across(size - pp) {
                    break;
                }
            }
            let (mut sx, mut sy) = (0.0f32, 0.0f32);
            for p in &fv {
                sx += p.0;
                sy += p.1;
            }
            out.push((sx / fv.len() as f32, sy / fv.len() as f32));
            pp += 1;
        } else if is_down(size - pp) {
            let x = p2.0;
            if x == 0 {
                return Err(oob("findOptimalPath m_pAcross", -1, n));
            }
            let mut fv = [across[x - 1], across[x], if x + 1 < n { across[x + 1] } else { across[x - 1] }];
            let abort = fv.iter().any(|p| (p.1 as f64) < 0.0000001 && (p.1 as f64) > -0.0000001);
            let mut count = 0;
            if !abort {
                // stops at 10^9 where the original never ends (no positive point)
                let mut scaled = false;
                while !scaled && count < 9 {
                    for p in &fv {
                        if ((p.1 as f64 * 10f64.powi(count)) as f32) > 1.0 {
                            scaled = true;
                        }
                    }
                    if !scaled {
                        count += 1;
                    }
                }
            }
            let scale = to_int(10f64.powi(if abort { 0 } else { count })) as f32;
            for p in fv.iter_mut() {
                p.1 *= scale;
            }
            let mut ups = 1;
            loop {
                pp += 1;
                ups += 1;
                if size == pp || !is_down(size - pp) {
                    break;
                }
            }
            if out.is_empty() {
                return Err(oob("findOptimalPath m_vPathResult", -1, 0));
            }
            let increment = 1.0f32 / (ups + 1) as f32;
            let mut u = 2.0f32;
            for _ in 0..ups {
                let (sx, sy) = spline(&fv, u);
                out.push((sx, sy / scale));
                u += increment;
            }
            pp += 1;
        } else {
            return Err(oob("findOptimalPath: a path step that is no move, at", pp as i64, size));
        }
        if pp >= size - 1 {
            break;
        }
    }
    let last = (across[n - 1].0, (across[n - 1].1 + down[m - 1].1) / 2.0);
    let &(x, y) = out.last().ok_or_else(|| oob("findOptimalPath m_vPathResult", -1, 0))?;
    out.push((x, (y + last.1) / 2.0));
    out.push(last);
    Ok(out)
}

/// One `CSederberg` grid: `down` is the first signal (`a`), `across` the
/// second (`b`). The weights `bend_weight`, `stretch_weight`, `kb` and `eb`
/// come from `params` (the original's are the defaults); `ks`, `es` and `cs`
/// are unused, as in `stretchingWork`.
///
/// Fails for fewer than three points per signal, non-finite input, a grid
/// over [`MAX_GRID_NODES`], and where the original reads
/// past an array ([`Error::LegacyOutOfBounds`]).
pub fn grid(down: &[Point], across: &[Point], params: &WorkParams) -> Result<Grid> {
    let (n, m) = (across.len(), down.len());
    if n < 3 || m < 3 {
        return Err(Error::TooShort { samples: n.min(m), needed: 3 });
    }
    match n.checked_mul(m) {
        Some(x) if x <= MAX_GRID_NODES => {}
        _ => return Err(Error::TooLarge { what: format!("a {m} x {n} time-warp grid") }),
    }
    params.validate()?;
    for (k, p) in down.iter().chain(across).enumerate() {
        finite(p.0, || format!("point {k} time"))?;
        finite(p.1, || format!("point {k} value"))?;
    }
    let mut c = Costs {
        across,
        down,
        n,
        cost: vec![0.0; n * m],
        bend_weight: params.bend_weight,
        stretch_weight: params.stretch_weight,
        kb: params.kb,
        eb: params.eb,
    };
    for y in 0..m {
        for x in 0..n {
            c.cost[y * n + x] = c.work(x, y);
        }
    }
    let path = trace_back(&c.cost, n, m);
    let result = path_result(&path, across, down)?;
    Ok(Grid { across: n, down: m, costs: c.cost, path, result })
}

/// `CSederberg`'s loops over bones and channels for one band: each channel
/// of `a` (down, with its sample times `a_times`) against the same channel of
/// `b` (across, `b_times`). Returns the result on `a`'s samples with `a`'s
/// times (`timeReassignment`) and every grid (at `bone * 3 + channel`), or
/// [`Error::LegacyOutOfBounds`] where a result is shorter than `a` (the
/// original reads past it).
pub fn warp_signals(
    a: &Signals,
    a_times: &[f32],
    b: &Signals,
    b_times: &[f32],
    params: &WorkParams,
) -> Result<(Signals, Vec<Grid>)> {
    if a.bone_count() != b.bone_count() {
        return Err(Error::BoneCountMismatch { expected: a.bone_count(), found: b.bone_count() });
    }
    let (na, nb) = (a.sample_count(), b.sample_count());
    check_work(na, nb, a.bone_count() * 3, MAX_LEGACY_TIMEWARP_WORK)?;
    if a_times.len() != na || b_times.len() != nb {
        return Err(Error::BufferTooSmall { needed: na.max(nb), provided: a_times.len().min(b_times.len()) });
    }
    let mut data = Vec::with_capacity(a.raw().len());
    let mut grids = Vec::with_capacity(a.bone_count() * 3);
    for bone in 0..a.bone_count() {
        for ch in Channel::ALL {
            let down: Vec<Point> = a_times.iter().copied().zip(a.channel(bone, ch).iter().copied()).collect();
            let across: Vec<Point> = b_times.iter().copied().zip(b.channel(bone, ch).iter().copied()).collect();
            let g = grid(&down, &across, params)?;
            if g.result.len() < na {
                return Err(oob("CSederberg m_vPathResult", na as i64 - 1, g.result.len()));
            }
            data.extend(g.result[..na].iter().map(|p| p.1));
            grids.push(g);
        }
    }
    Ok((a.with_raw(data), grids))
}

/// The original's `CSederberg` over every bone and channel, in the clean
/// time warp's terms: `target` is its first signal (`a`, down the side, whose
/// samples and times the result takes) and `source` its second (`b`,
/// across); diagonal moves take the target's value shifted to oscillate
/// about the source's first sample (the listing's built-in pose shift), runs
/// take the source's values. Paths are (target, source) pairs from (0, 0);
/// costs are the last node's. Fails with [`Error::LegacyOutOfBounds`] where
/// the original reads past an array.
pub fn warped_signals(target: &Signals, source: &Signals, params: &WorkParams) -> Result<TimeWarp> {
    let ta = sample_times(target.window())?;
    let tb = sample_times(source.window())?;
    let (warped, grids) = warp_signals(target, &ta, source, &tb, params)?;
    let paths = grids.iter().map(|g| g.path.iter().rev().map(|&(x, y)| (y, x)).collect()).collect();
    let costs = grids.iter().map(|g| *g.costs.last().unwrap_or(&0.0)).collect();
    Ok(TimeWarp { warped, paths, costs })
}

#[cfg(test)]
mod tests {
    use super::*;

    // The trace back's move rule (no up right before an across move, no
    // across right before an up move, looking back) is never reached on the
    // costs calculateWork makes in any input tried (see RECONSTRUCTION.md), so
    // the differential tests cannot show it; these grids force it.
    #[test]
    fn the_trace_back_keeps_the_move_rule() {
        let n = 4;
        let grid = |cells: &[((usize, usize), f32)]| {
            let mut c = vec![10.0f32; n * n];
            for &((x, y), v) in cells {
                c[y * n + x] = v;
            }
            c
        };
        // The last node goes across to (2, 3); there up (2, 2) is cheapest but
        // may not precede an across move: the diagonal (1, 2) is taken.
        let c = grid(&[((2, 3), 1.0), ((2, 2), 2.0), ((1, 2), 3.0)]);
        assert_eq!(trace_back(&c, n, n), [(3, 3), (2, 3), (1, 2), (1, 1), (0, 0)]);
        // The last node goes up to (3, 2); there across (2, 2) is cheapest but
        // may not precede a move down: the diagonal (2, 1) is taken.
        let c = grid(&[((3, 2), 1.0), ((2, 2), 2.0), ((2, 1), 3.0)]);
        assert_eq!(trace_back(&c, n, n), [(3, 3), (3, 2), (2, 1), (1, 1), (0, 0)]);
        // An up move may follow an up move: the cheapest neighbour is taken.
        let c = grid(&[((3, 2), 1.0), ((2, 2), 2.0), ((3, 1), 1.5)]);
        assert_eq!(trace_back(&c, n, n)[..3], [(3, 3), (3, 2), (3, 1)]);
    }

    #[test]
    fn the_spline_is_a_partition_of_unity_on_its_span() {
        let p = [(0.0, 1.0), (1.0, 1.0), (2.0, 1.0)];
        for k in 0..10 {
            let (_, y) = spline(&p, 2.0 + k as f32 / 10.0);
            assert!((y - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn out_of_range_float_to_int_gives_int_min() {
        assert_eq!(to_int(1e10), i32::MIN);
        assert_eq!(to_int(f64::NAN), i32::MIN);
        assert_eq!(to_int(-3.9), -3);
        assert_eq!(scale_of(0.05), 100.0);
        assert_eq!(scale_of(-0.0004), 10000.0);
        assert_eq!(scale_of(1e-11), i32::MIN as f32);
    }
}
