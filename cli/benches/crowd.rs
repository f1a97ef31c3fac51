//! The crowd's parallel speed-up: the same crowd on one worker thread and on
//! every core, side by side in one run (medians of 3, alternating), printed
//! as a ratio. `cargo bench -p posewarp-cli --bench crowd`.
use std::process::Command;
use std::time::Instant;

fn crowd(threads: usize, dir: &std::path::Path) -> f64 {
    let bin = env!("CARGO_BIN_EXE_posewarp");
    let clip = "/usr/share/assimp/models/BVH/01_01.bvh";
    assert!(std::path::Path::new(clip).exists(), "{clip} is missing: install Debian's assimp-testmodels");
    let t = Instant::now();
    let out = Command::new(bin)
        .args(["crowd", clip, "--variants", "16", "--seed", "1", "--force", "--threads", &threads.to_string(), "-o"])
        .arg(dir)
        .output()
        .expect("run posewarp");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    t.elapsed().as_secs_f64()
}

fn main() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let dir = std::env::temp_dir().join(format!("posewarp-crowd-bench-{}", std::process::id()));
    let (mut one, mut all) = (Vec::new(), Vec::new());
    for _ in 0..3 {
        one.push(crowd(1, &dir));
        all.push(crowd(cores, &dir));
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (a, b) = (median(&mut one), median(&mut all));
    println!("crowd: 16 variants of CMU 01_01 (22.9 s at 120 Hz, equalised, written as BVH)");
    println!("  1 thread      {a:8.3} s");
    println!("  {cores} threads     {b:8.3} s");
    println!("  speed-up      {:8.2}x on {cores} cores", a / b);
    let _ = std::fs::remove_dir_all(&dir);
}
