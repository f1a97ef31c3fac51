//! A crowd of 10,000 characters of one layer (issue #29), measured side by
//! side in one run and printed as ratios. No figure is asserted. (In the
//! FFI crate: the run-time choice of instructions lives here.)
//!
//! Every character has its own time, two pose weights and (half of them)
//! an upper-body mask; the built-in walk, the crouch and arms raised, 21
//! bones, each form:
//! - single: `Layer::evaluate` once per character;
//! - batch: one batch call for all of them (each character's bones in
//!   lanes of eight), on each instruction path the CPU runs (SSE2, AVX2,
//!   AVX-512: `pw_layer_evaluate_batch`'s dispatch);
//! - floor: the least work for the same outputs in lanes: the batch's
//!   arithmetic (the walk's LERP, the deltas' LERPs, powers and products, the
//!   normalisation) on rows already gathered into lanes, no time search;
//! - ozz-style: per character and bone a cursor into the walk's keys, a
//!   constant additive delta, one LERP by the weight (an ozz-animation
//!   runtime's sampling and additive blending).
//! - and the whole frame with the feet: the batch, then each character's
//!   feet pass (`Feet::apply_held_in`, held locks, its own weights); and
//!   beside it the same frame with the feet of all in one call
//!   (`Feet::apply_batch`, the same outputs).

// (lane loops index several arrays by the lane at once: that is the point)
#![allow(clippy::needless_range_loop)]

#[path = "../../benches/common/timing.rs"]
mod timing;

use std::hint::black_box;

use glam::{Quat, Vec3};
use posewarp::builtin;
use posewarp::feet::{Feet, FeetBatch, FeetConfig, FootLocks, Leg};
use posewarp::layer::{Form, Layer, LayerConfig, LiveWalk, SimdPath};
use posewarp_ffi::feet::feet_batch_on;
use posewarp_ffi::layer::{BatchPath, batch_on, batch_path_available};
use timing::time;

const N: usize = 10_000;

fn d_of(c: &posewarp::Clip) -> f32 {
    c.duration()
}
const LANES: usize = 8;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32) / (1u64 << 24) as f32
    }
}

#[inline(always)]
fn nlerp(a: Quat, b: Quat, f: f32) -> Quat {
    (a + (b - a) * f).normalize()
}

/// The floor's inputs: per group of eight characters and bone, the walk's
/// two rows and each pose's two delta rows already in lanes, and the factors.
struct Floor {
    bones: usize,
    poses: usize,
    /// [group][bone][row 0/1][component][lane]
    walk: Vec<[[[f32; LANES]; 4]; 2]>,
    /// [group][bone][pose][row 0/1][component][lane]
    deltas: Vec<[[[f32; LANES]; 4]; 2]>,
    fk: Vec<[f32; LANES]>,
    fj: Vec<[f32; LANES]>,
    w: Vec<[f32; LANES]>,
}

struct FloorRun<'a>(&'a Floor, &'a mut [[f32; LANES]; 4]);

impl FloorRun<'_> {
    #[inline(never)]
    fn run(self) {
        let (f, sink) = (self.0, self.1);
        let groups = f.fk.len();
        for g in 0..groups {
            for b in 0..f.bones {
                let rows = &f.walk[g * f.bones + b];
                let mut acc = [[0.0f32; LANES]; 4];
                for c in 0..4 {
                    for l in 0..LANES {
                        acc[c][l] = rows[0][c][l] + (rows[1][c][l] - rows[0][c][l]) * f.fk[g][l];
                    }
                }
                for i in 0..f.poses {
                    let r = &f.deltas[(g * f.bones + b) * f.poses + i];
                    let w = &f.w[g * f.poses + i];
                    let mut d = [[0.0f32; LANES]; 4];
                    for c in 0..4 {
                        for l in 0..LANES {
                            d[c][l] = r[0][c][l] + (r[1][c][l] - r[0][c][l]) * f.fj[g][l];
                        }
                    }
                    let mut p = [[0.0f32; LANES]; 4];
                    for l in 0..LANES {
                        let len = (d[0][l] * d[0][l] + d[2][l] * d[2][l]) + (d[1][l] * d[1][l] + d[3][l] * d[3][l]);
                        let s = w[l] / len.sqrt();
                        p[0][l] = d[0][l] * s;
                        p[1][l] = d[1][l] * s;
                        p[2][l] = d[2][l] * s;
                        p[3][l] = d[3][l] * s + (1.0 - w[l]);
                    }
                    let mut o = [[0.0f32; LANES]; 4];
                    for l in 0..LANES {
                        let (lx, ly, lz, lw) = (acc[0][l], acc[1][l], acc[2][l], acc[3][l]);
                        let (rx, ry, rz, rw) = (p[0][l], p[1][l], p[2][l], p[3][l]);
                        o[0][l] = (lx * rw + lw * rx) + (ly * rz - lz * ry);
                        o[1][l] = (lw * ry - lx * rz) + (lz * rx + ly * rw);
                        o[2][l] = (lx * ry + lw * rz) + (lz * rw - ly * rx);
                        o[3][l] = (lw * rw - lx * rx) - (lz * rz + ly * ry);
                    }
                    acc = o;
                }
                for l in 0..LANES {
                    let s = ((acc[0][l] * acc[0][l] + acc[2][l] * acc[2][l])
                        + (acc[1][l] * acc[1][l] + acc[3][l] * acc[3][l]))
                        .sqrt();
                    for c in 0..4 {
                        sink[c][l] = acc[c][l] / s;
                    }
                }
                black_box(&*sink);
            }
        }
    }
}

/// The floor over cache-resident tables, bones in lanes (the batch's own
/// layout): per character its rows and factors found beforehand, then only
/// the arithmetic (the walk's LERP, each pose's delta LERP, power and
/// product, the normalisation) and the output.
struct LaneFloor {
    chunks: usize,
    poses: usize,
    /// [row * chunks + chunk] = x, y, z, w of eight bones
    walk: Vec<[[f32; LANES]; 4]>,
    deltas: Vec<[[f32; LANES]; 4]>,
    rows: usize,
    /// per character: walk rows and factor, delta rows and factor, weights
    at: Vec<At>,
}

/// One character's rows and factors: walk rows and factor, delta rows and factor, weights.
type At = (usize, usize, f32, usize, usize, f32, [f32; 2]);

impl LaneFloor {
    #[inline(never)]
    fn run(&self, out: &mut [Quat], bones: usize) {
        for (c, &(k0, k1, fk, j0, j1, fj, w)) in self.at.iter().enumerate() {
            for k in 0..self.chunks {
                let (a, b) = (&self.walk[k0 * self.chunks + k], &self.walk[k1 * self.chunks + k]);
                let mut acc = [[0.0f32; LANES]; 4];
                for q in 0..4 {
                    for l in 0..LANES {
                        acc[q][l] = a[q][l] + (b[q][l] - a[q][l]) * fk;
                    }
                }
                for (i, &wi) in w.iter().enumerate().take(self.poses) {
                    let (r0, r1) = (
                        &self.deltas[(i * self.rows + j0) * self.chunks + k],
                        &self.deltas[(i * self.rows + j1) * self.chunks + k],
                    );
                    let mut d = [[0.0f32; LANES]; 4];
                    for q in 0..4 {
                        for l in 0..LANES {
                            d[q][l] = r0[q][l] + (r1[q][l] - r0[q][l]) * fj;
                        }
                    }
                    let mut p = [[0.0f32; LANES]; 4];
                    for l in 0..LANES {
                        let len = (d[0][l] * d[0][l] + d[2][l] * d[2][l]) + (d[1][l] * d[1][l] + d[3][l] * d[3][l]);
                        let s = wi / len.sqrt();
                        p[0][l] = d[0][l] * s;
                        p[1][l] = d[1][l] * s;
                        p[2][l] = d[2][l] * s;
                        p[3][l] = d[3][l] * s + (1.0 - wi);
                    }
                    let mut o = [[0.0f32; LANES]; 4];
                    for l in 0..LANES {
                        let (lx, ly, lz, lw) = (acc[0][l], acc[1][l], acc[2][l], acc[3][l]);
                        let (rx, ry, rz, rw) = (p[0][l], p[1][l], p[2][l], p[3][l]);
                        o[0][l] = (lx * rw + lw * rx) + (ly * rz - lz * ry);
                        o[1][l] = (lw * ry - lx * rz) + (lz * rx + ly * rw);
                        o[2][l] = (lx * ry + lw * rz) + (lz * rw - ly * rx);
                        o[3][l] = (lw * rw - lx * rx) - (lz * rz + ly * ry);
                    }
                    acc = o;
                }
                let n = LANES.min(bones - k * LANES);
                for (l, o) in out[c * bones + k * LANES..][..n].iter_mut().enumerate() {
                    let s = ((acc[0][l] * acc[0][l] + acc[2][l] * acc[2][l])
                        + (acc[1][l] * acc[1][l] + acc[3][l] * acc[3][l]))
                        .sqrt();
                    *o = Quat::from_xyzw(acc[0][l] / s, acc[1][l] / s, acc[2][l] / s, acc[3][l] / s);
                }
            }
        }
    }
}

fn main() {
    let walk = builtin::walk();
    let (crouch, arms) = (builtin::clip("crouch").unwrap(), builtin::clip("arms_raised").unwrap());
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let times: Vec<f32> = (0..N).map(|_| rng.next() * 600.0).collect();
    let weights: Vec<f32> = (0..2 * N).map(|_| rng.next()).collect();
    let bones = walk.bone_count();
    // half the crowd: the second pose on the upper body only
    let upper: Vec<f32> = (0..bones).map(|b| if (1..13).contains(&b) { 1.0 } else { 0.0 }).collect();
    let mask: Vec<f32> = (0..N)
        .flat_map(|c| {
            let masked = c % 2 == 0;
            (0..2 * bones).map(move |k| (k, masked))
        })
        .map(|(k, masked)| if masked && k >= bones { upper[k - bones] } else { 1.0 })
        .collect();
    let mut out = vec![Quat::IDENTITY; N * bones];
    let paths: Vec<BatchPath> = [BatchPath::Baseline, BatchPath::Avx2, BatchPath::Avx512]
        .into_iter()
        .filter(|p| batch_path_available(*p))
        .collect();
    println!(
        "a crowd of {N} characters, 21 bones, 2 poses each at its own time and weights, half masked (ns per character; one run, ratios side by side)"
    );
    for form in [Form::Euler, Form::Quaternion] {
        let layer =
            Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch, &arms], LayerConfig { window: None, form }).unwrap();
        layer.prepare_batch();
        let rounds = 9;
        let single = time(rounds, 1, |_| {
            for c in 0..N {
                let row = &mut out[c * bones..(c + 1) * bones];
                layer
                    .evaluate(
                        times[c],
                        &weights[2 * c..2 * c + 2],
                        Some(&mask[c * 2 * bones..(c + 1) * 2 * bones]),
                        row,
                    )
                    .unwrap();
            }
            black_box(&out);
        }) / N as f64;
        let batch: Vec<(BatchPath, f64)> = paths
            .iter()
            .map(|&p| {
                let ns = time(rounds, 1, |_| {
                    batch_on(p, &layer, &times, &weights, Some(&mask), &mut out, bones).unwrap();
                    black_box(&out);
                }) / N as f64;
                (p, ns)
            })
            .collect();
        // the floor: the same arithmetic on rows gathered beforehand (the
        // Euler form's two delta rows; the quaternion form's one row twice)
        let groups = N / LANES;
        let mut f = Floor {
            bones,
            poses: 2,
            walk: vec![[[[0.0; LANES]; 4]; 2]; groups * bones],
            deltas: vec![[[[0.0; LANES]; 4]; 2]; groups * bones * 2],
            fk: vec![[0.0; LANES]; groups],
            fj: vec![[0.0; LANES]; groups],
            w: vec![[0.0; LANES]; groups * 2],
        };
        let mut rot = vec![Quat::IDENTITY; bones];
        let mut add = vec![Quat::IDENTITY; bones];
        for g in 0..groups {
            for l in 0..LANES {
                let c = g * LANES + l;
                walk.rotations(times[c], &mut rot).unwrap();
                layer.evaluate_additive(times[c], &[1.0, 1.0], None, &mut add).unwrap();
                f.fk[g][l] = 0.5;
                f.fj[g][l] = 0.5;
                for i in 0..2 {
                    f.w[g * 2 + i][l] = weights[2 * c + i];
                }
                for b in 0..bones {
                    for r in 0..2 {
                        let q = rot[b].to_array();
                        let d = add[b].to_array();
                        for k in 0..4 {
                            f.walk[g * bones + b][r][k][l] = q[k];
                            for i in 0..2 {
                                f.deltas[(g * bones + b) * 2 + i][r][k][l] = d[k];
                            }
                        }
                    }
                }
            }
        }
        let mut sink = [[0.0f32; LANES]; 4];
        let floor = time(rounds, 1, |_| FloorRun(&f, &mut sink).run()) / (groups * LANES) as f64;
        // the floor over the batch's own layout: tables of the walk's keys and
        // of 64 delta rows a pose (the additive at 64 phases), cache-resident
        let chunks = bones.div_ceil(LANES);
        let key_times: Vec<f32> = walk.tracks()[0].rotations.iter().map(|k| k.time).collect();
        let rows = 64;
        let lay = |qs: &[Quat]| -> Vec<[[f32; LANES]; 4]> {
            let mut t = vec![[[0.0f32; LANES]; 4]; qs.len() / bones * chunks];
            for (i, q) in qs.iter().enumerate() {
                let (r, b) = (i / bones, i % bones);
                for (k, v) in q.to_array().into_iter().enumerate() {
                    t[r * chunks + b / LANES][k][b % LANES] = v;
                }
            }
            t
        };
        let mut walk_rows = Vec::new();
        for &kt in &key_times {
            walk.rotations(kt, &mut rot).unwrap();
            walk_rows.extend_from_slice(&rot);
        }
        let mut delta_rows = Vec::new();
        for i in 0..2 {
            for r in 0..rows {
                let w = if i == 0 { [1.0, 0.0] } else { [0.0, 1.0] };
                layer.evaluate_additive(d_of(&walk) * r as f32 / rows as f32, &w, None, &mut add).unwrap();
                delta_rows.extend_from_slice(&add);
            }
        }
        let lane_floor = LaneFloor {
            chunks,
            poses: 2,
            walk: lay(&walk_rows),
            deltas: lay(&delta_rows),
            rows,
            at: (0..N)
                .map(|c| {
                    let t = posewarp::math::loop_time(times[c], d_of(&walk));
                    let k = key_times.partition_point(|&x| x <= t).clamp(1, key_times.len() - 1) - 1;
                    let fk = (t - key_times[k]) / (key_times[k + 1] - key_times[k]);
                    let u = t / d_of(&walk) * rows as f32;
                    let j = (u as usize).min(rows - 1);
                    (k, k + 1, fk, j, (j + 1) % rows, u - j as f32, [weights[2 * c], weights[2 * c + 1]])
                })
                .collect(),
        };
        let lanes_floor = time(rounds, 1, |_| {
            lane_floor.run(&mut out, bones);
            black_box(&out);
        }) / N as f64;
        // ozz-style: per character and bone a key cursor, one additive delta per pose, LERPs by the weights
        let keys: Vec<Vec<(f32, Quat)>> =
            walk.tracks().iter().map(|t| t.rotations.iter().map(|k| (k.time, k.rotation)).collect()).collect();
        let mut deltas = vec![Quat::IDENTITY; 2 * bones];
        layer.evaluate_additive(0.0, &[1.0, 0.0], None, &mut deltas[..bones]).unwrap();
        layer.evaluate_additive(0.0, &[0.0, 1.0], None, &mut deltas[bones..]).unwrap();
        let mut cursors = vec![0usize; N * bones];
        let d = walk.duration();
        let ozz = time(rounds, 1, |_| {
            for c in 0..N {
                let t = posewarp::math::loop_time(times[c], d);
                let (w0, w1) = (weights[2 * c], weights[2 * c + 1]);
                for b in 0..bones {
                    let k = &keys[b];
                    let cur = &mut cursors[c * bones + b];
                    if k[*cur].0 > t {
                        *cur = 0;
                    }
                    while *cur + 1 < k.len() - 1 && k[*cur + 1].0 <= t {
                        *cur += 1;
                    }
                    let (t0, t1) = (k[*cur].0, k[*cur + 1].0);
                    let (q0, q1) = (k[*cur].1, k[*cur + 1].1);
                    let q1 = if q0.dot(q1) < 0.0 { -q1 } else { q1 };
                    let a = nlerp(q0, q1, ((t - t0) / (t1 - t0)).clamp(0.0, 1.0));
                    let m = mask[c * 2 * bones + bones + b];
                    out[c * bones + b] =
                        a * nlerp(Quat::IDENTITY, deltas[b], w0) * nlerp(Quat::IDENTITY, deltas[bones + b], w1 * m);
                }
            }
            black_box(&out);
        }) / N as f64;
        println!("{form:?} form:");
        println!("  single (evaluate per character)   {single:8.1}");
        for (p, ns) in &batch {
            println!(
                "  batch, {:<9}                  {ns:8.1}   {:.2}x single, {:.2}x the floor",
                format!("{p:?}"),
                ns / single,
                ns / floor
            );
        }
        println!("  floor (lanes, rows gathered)      {floor:8.1}");
        println!(
            "  floor (bones in lanes, rows found beforehand) {lanes_floor:8.1}   batch (best) {:.2}x it",
            batch.iter().map(|b| b.1).fold(f64::INFINITY, f64::min) / lanes_floor
        );
        println!("  ozz-style loop                    {ozz:8.1}");
        let best = batch.iter().map(|b| b.1).fold(f64::INFINITY, f64::min);
        println!(
            "  {N} characters: {:.2} ms a frame with the batch, {:.2} ms one by one",
            best * N as f64 / 1e6,
            single * N as f64 / 1e6
        );
        // the whole frame with the feet: the batch, then each character's
        // feet pass (the layer's footing, held locks, at its own weights;
        // one context reused, as one thread runs a crowd)
        let best_path = batch.iter().min_by(|a, b| a.1.total_cmp(&b.1)).map_or(BatchPath::Baseline, |b| b.0);
        let skel = builtin::skeleton();
        let legs = Leg::find(&skel);
        let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
        let mut ctx = feet.context().unwrap();
        let mut locks = vec![FootLocks::default(); N];
        let rest = skel.offsets()[0];
        let d = walk.duration();
        let roots: Vec<Vec3> = times.iter().map(|&t| walk.position(0, t % d).unwrap().unwrap_or(rest)).collect();
        let frame = time(rounds, 1, |_| {
            batch_on(best_path, &layer, &times, &weights, Some(&mask), &mut out, bones).unwrap();
            for c in 0..N {
                let mut root = roots[c];
                let row = &mut out[c * bones..(c + 1) * bones];
                feet.apply_held_in(&mut ctx, &mut locks[c], times[c], &weights[2 * c..2 * c + 2], row, &mut root)
                    .unwrap();
                black_box(root);
            }
            black_box(&out);
        }) / N as f64;
        println!(
            "  {N} characters with the feet pass: {:.2} ms a frame ({:.0} ns a character: the batch, then each one's feet, {:?})",
            frame * N as f64 / 1e6,
            frame,
            best_path
        );
        // the same frame with the feet in one call (`Feet::apply_batch`, the
        // same outputs bit for bit), side by side: each character's chain
        // composed alone (no lanes), and in lanes of eight characters (SSE2,
        // and AVX2 where the CPU has it: `pw_feet_apply_batch`'s choice)
        let mut batch_locks = vec![FootLocks::default(); N];
        let mut batch_roots = roots.clone();
        let feet_paths: Vec<(&str, Option<BatchPath>)> = [
            ("no lanes", None),
            ("lanes, Baseline", Some(BatchPath::Baseline)),
            ("lanes, Avx2", Some(BatchPath::Avx2)),
        ]
        .into_iter()
        .filter(|(_, p)| p.is_none_or(batch_path_available))
        .collect();
        for (label, path) in feet_paths {
            let in_one = time(rounds, 1, |_| {
                batch_on(best_path, &layer, &times, &weights, Some(&mask), &mut out, bones).unwrap();
                batch_roots.copy_from_slice(&roots);
                let b = FeetBatch::new(&times, &weights, &mut out, bones, &mut batch_roots).locks(&mut batch_locks);
                match path {
                    None => feet.apply_batch_on(SimdPath::Scalar, &mut ctx, b).unwrap(),
                    Some(p) => feet_batch_on(p, &feet, &mut ctx, b).unwrap(),
                }
                black_box(&out);
            }) / N as f64;
            println!(
                "  {N} characters with the feet batch ({label}): {:.2} ms a frame ({:.0} ns a character; {:.2}x the feet one by one)",
                in_one * N as f64 / 1e6,
                in_one,
                in_one / frame
            );
        }
    }
}
