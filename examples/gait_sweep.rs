//! The gait set's feet over a speed sweep (issue #28's done-when figures):
//! `cargo run --release --example gait_sweep`. The built-in walk and run,
//! each speed held for three blended cycles at 60 Hz, the character moving
//! at the speed the blend's stride gives (`GaitSet::speed`) along the walk's
//! direction of travel; per speed the foot-skating ratio (foot-frames where
//! an ankle within 5 cm of the ground moves faster than 0.5 m/s
//! horizontally, as motion-generation papers count it) and the fastest such
//! foot, and the planted-foot skate (the largest horizontal slide of an
//! ankle in the world while the blend's contact weight is 1), without and
//! with the feet pass after the blend (`GaitSet::frame_in` with
//! `GaitLocks`). Outside the cycles' speeds the nearest cycle plays at its
//! own speed, its stride warped by the asked speed over its own (within
//! 0.5-2).

use glam::{Quat, Vec3};
use posewarp::builtin;
use posewarp::feet::Leg;
use posewarp::gait::{GaitFrame, GaitLocks, GaitSet};
use posewarp::skeleton::ModelTransform;

fn main() {
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).expect("the built-in cycles align");
    let legs = Leg::find(&skel);
    let ahead = gait.direction();
    let speeds: Vec<f32> = gait.speeds().collect();
    let n = skel.bone_count();
    let (mut ctx, mut rot) = (gait.context(), vec![Quat::IDENTITY; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut joints = vec![Vec3::ZERO; n];
    println!("walk {:.2} m/s, run {:.2} m/s", speeds[0], speeds[1]);
    println!(
        "| speed (m/s) | walk weight | stride scale | skating ratio, no feet pass | with the pass | planted skate (cm), no pass | with the pass |"
    );
    println!("|---|---|---|---|---|---|---|");
    let dt = 1.0 / 60.0;
    for k in 0..=12 {
        let asked = 0.5 * speeds[0] + (2.0 * speeds[1] - 0.5 * speeds[0]) * k as f32 / 12.0;
        let mut w = [0.0f32; 2];
        let duration = gait.weights_for_speed(asked, &mut w).unwrap();
        let mut figures = Vec::new();
        let mut scale = 1.0;
        for plant in [false, true] {
            // three blended cycles after one to settle the locks
            let frames = (4.0 * duration / dt) as usize;
            let first = (duration / dt) as usize;
            let mut track: Vec<Vec<(Vec3, f32)>> = vec![Vec::with_capacity(frames); legs.len()];
            let mut phase = 0.0f32;
            let mut locks = GaitLocks::default();
            for f in 0..frames {
                // the blend at the speed, its cadence and stride warped outside the cycles' (GaitSet::frame_in)
                let frame = GaitFrame { phase, dt, speed: asked, ahead, style: None };
                let done = gait.frame_in(&frame, &mut ctx, plant.then_some(&mut locks), &mut rot).unwrap();
                skel.joint_positions_from(&rot, done.root, &mut scratch, &mut joints).unwrap();
                let travelled = ahead * asked * f as f32 * dt;
                if f >= first {
                    for (l, (t, leg)) in track.iter_mut().zip(&legs).enumerate() {
                        let c = gait.contact(l, phase, &done.weights[..2]).unwrap();
                        t.push((joints[leg.ankle] + travelled, c));
                    }
                }
                (phase, scale) = (done.next_phase, done.scale);
            }
            let ground = track.iter().flatten().map(|p| p.0.y).fold(f32::INFINITY, f32::min);
            let (mut skating, mut skate) = (0usize, 0.0f32);
            for t in &track {
                let mut anchor: Option<Vec3> = None;
                for p in t.windows(2) {
                    let flat = |v: Vec3| (v * Vec3::new(1.0, 0.0, 1.0)).length();
                    if p[1].0.y <= ground + 0.05 && flat(p[1].0 - p[0].0) / dt > 0.5 {
                        skating += 1;
                        if std::env::var_os("DBG").is_some() && plant {
                            eprintln!(
                                "{asked:.2} c {:.2} h {:.3} v {:.2}",
                                p[1].1,
                                p[1].0.y - ground,
                                flat(p[1].0 - p[0].0) / dt
                            );
                        }
                    }
                    if p[1].1 >= 1.0 {
                        let a = *anchor.get_or_insert(p[1].0);
                        skate = skate.max(flat(p[1].0 - a));
                    } else {
                        anchor = None;
                    }
                }
            }
            let all: usize = track.iter().map(|t| t.len() - 1).sum();
            figures.push((100.0 * skating as f32 / all as f32, skating, all, 100.0 * skate));
        }
        let (a, b) = (figures[0], figures[1]);
        println!(
            "| {asked:.2} | {:.2} | {scale:.2} | {:.1} % ({} of {}) | {:.1} % ({} of {}) | {:.2} | {:.2} |",
            w[0], a.0, a.1, a.2, b.0, b.1, b.2, a.3, b.3
        );
    }
}
