//! The gait set's feet over a speed sweep (issue #28's done-when figures):
//! `cargo run --release --example gait_sweep`. The built-in walk and run,
//! each speed held for three blended cycles at 60 Hz, the character moving
//! at the speed the blend's stride gives (`GaitSet::speed`) along the walk's
//! direction of travel; per speed the foot-skating ratio (foot-frames where
//! an ankle within 5 cm of the ground moves faster than 0.5 m/s
//! horizontally, as motion-generation papers count it) and the fastest such
//! foot. No feet pass; outside the cycles' speeds the nearest cycle plays
//! at its own speed, its stride warped (`GaitSet::frame_in`) by the asked
//! speed over its own (within 0.5-2).

use glam::{Quat, Vec3};
use posewarp::builtin;
use posewarp::feet::Leg;
use posewarp::gait::{GaitFrame, GaitSet};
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
    println!("| speed (m/s) | walk weight | stride scale | skating ratio | fastest low foot (m/s) |");
    println!("|---|---|---|---|---|");
    let dt = 1.0 / 60.0;
    for k in 0..=12 {
        let asked = 0.5 * speeds[0] + (2.0 * speeds[1] - 0.5 * speeds[0]) * k as f32 / 12.0;
        let mut w = [0.0f32; 2];
        let duration = gait.weights_for_speed(asked, &mut w).unwrap();
        let moves = asked; // the body at the speed asked for
        // the ground: the lowest ankle over the frames
        let frames = (3.0 * duration / dt) as usize;
        let mut track: Vec<Vec<Vec3>> = vec![Vec::with_capacity(frames); legs.len()];
        let (mut phase, mut scale) = (0.0f32, 1.0);
        for f in 0..frames {
            // the blend at the speed, its stride warped outside the cycles' (GaitSet::frame_in)
            let frame = GaitFrame { phase, dt, speed: moves, ahead, style: None };
            let done = gait.frame_in(&frame, &mut ctx, &mut rot).unwrap();
            skel.joint_positions_from(&rot, done.root, &mut scratch, &mut joints).unwrap();
            let travelled = ahead * moves * f as f32 * dt;
            for (t, leg) in track.iter_mut().zip(&legs) {
                t.push(joints[leg.ankle] + travelled);
            }
            (phase, scale) = (done.next_phase, done.scale);
        }
        let ground = track.iter().flatten().map(|p| p.y).fold(f32::INFINITY, f32::min);
        let (mut low, mut skating, mut fastest) = (0usize, 0usize, 0.0f32);
        for t in &track {
            for p in t.windows(2) {
                if p[1].y <= ground + 0.05 {
                    low += 1;
                    let v = ((p[1] - p[0]) * Vec3::new(1.0, 0.0, 1.0)).length() / dt;
                    fastest = fastest.max(v);
                    if v > 0.5 {
                        skating += 1;
                    }
                }
            }
        }
        let all: usize = track.iter().map(|t| t.len() - 1).sum();
        println!(
            "| {asked:.2} | {:.2} | {:.2} | {:.1} % ({skating} of {all}; {low} low) | {fastest:.2} |",
            w[0],
            scale,
            100.0 * skating as f32 / all as f32
        );
    }
}
