//! Shared by the benches: each prints ratios measured side by side in one run.

use std::time::Instant;

/// Median nanoseconds per call of `f` over `rounds` rounds of `iters` calls.
pub fn time(rounds: usize, iters: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut v: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for i in 0..iters {
                f(i);
            }
            t.elapsed().as_nanos() as f64 / iters as f64
        })
        .collect();
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}
