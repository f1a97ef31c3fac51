//! Builds the built-in warp many times (for profilers).
fn main() {
    let walk = posewarp::builtin::walk();
    let pose = posewarp::builtin::clip("stoop").unwrap();
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(200);
    let mut acc = 0.0f32;
    for _ in 0..n {
        let w = posewarp::Warping::new(&walk, &pose, posewarp::WarpConfig::default()).unwrap();
        acc += w.result().signals().channel(1, posewarp::Channel::Pitch)[3];
    }
    println!("{acc}");
}
