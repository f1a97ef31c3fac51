//! The gait blend per frame (issue #28) against a single layer with feet,
//! and against its floor, measured side by side in one run and printed as
//! ratios. No figure is asserted.
//!
//! - single: the style layer (the crouch on the built-in walk) evaluated,
//!   then the feet pass on it (`Feet::apply_weights`): one character's
//!   frame as the library ran it before gaits;
//! - gait: the built-in walk and run blended 50/50 in step
//!   (`GaitSet::evaluate_in`), the style layer on top as an additive at the
//!   walk's time for the gait's phase (`Layer::evaluate_additive`,
//!   `apply_additive`), then the feet pass after the blend
//!   (`GaitSet::plant_in`: the blend's contacts, held locks);
//! - floor: the least work for the gait's outputs: both clips sampled at
//!   their times (taken beforehand from the time maps), a normalised
//!   weighted sum per bone, the same additive and feet pass.
//!
//! 1,024 phases over a cycle, 21 bones, two legs.

#[path = "common/timing.rs"]
mod timing;

use std::hint::black_box;

use glam::{Quat, Vec3};
use posewarp::builtin;
use posewarp::feet::{Feet, FeetConfig, Leg, LegState};
use posewarp::gait::{GaitLocks, GaitSet};
use posewarp::layer::{Layer, LayerConfig, LiveWalk, apply_additive};
use posewarp::skeleton::ModelTransform;
use timing::time;

fn main() {
    let (skel, walk, run) = (builtin::skeleton(), builtin::walk(), builtin::run());
    let gait = GaitSet::new(&skel, &[&walk, &run]).unwrap();
    let crouch = builtin::clip("crouch").unwrap();
    let layer = Layer::new(LiveWalk::new(&walk).unwrap(), &[&crouch], LayerConfig::default()).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let n = skel.bone_count();
    let weights = [0.5f32, 0.5];
    let phases: Vec<f32> = (0..1024).map(|k| k as f32 / 1024.0).collect();
    let times: Vec<[f32; 2]> =
        phases.iter().map(|&p| [gait.cycle_time(0, p).unwrap(), gait.cycle_time(1, p).unwrap()]).collect();
    let mut ctx = gait.context();
    let (mut out, mut add, mut other) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); legs.len()];
    let rest = skel.offsets()[0];
    let (rounds, iters) = (31, 1024);
    let single = time(rounds, iters, |i| {
        let t = times[i % 1024][0];
        layer.evaluate(t, &[1.0], None, &mut out).unwrap();
        let mut root = rest;
        feet.apply_weights(t, &[1.0], &mut out, &mut root, &mut scratch, &mut states).unwrap();
        black_box(&out);
    });
    // the ground under the character by the next of 1,024 frames a cycle
    let moved = -gait.direction() * (gait.speed(&weights).unwrap() * gait.duration(&weights).unwrap() / 1024.0);
    let mut locks = GaitLocks::default();
    let blended = time(rounds, iters, |i| {
        let (p, t) = (phases[i % 1024], times[i % 1024][0]);
        gait.evaluate_in(p, &weights, &mut ctx, &mut out).unwrap();
        layer.evaluate_additive(t, &[1.0], None, &mut add).unwrap();
        apply_additive(&mut out, &add).unwrap();
        let mut root = rest;
        gait.plant_in(&mut ctx, p, &weights, moved, &mut locks, &mut out, &mut root).unwrap();
        black_box(&out);
    });
    let mut floor_locks = GaitLocks::default();
    let floor = time(rounds, iters, |i| {
        let [ta, tb] = times[i % 1024];
        walk.rotations(ta, &mut out).unwrap();
        run.rotations(tb, &mut other).unwrap();
        for (a, b) in out.iter_mut().zip(&other) {
            let b = if a.dot(*b) < 0.0 { -*b } else { *b };
            *a = (*a * 0.5 + b * 0.5).normalize();
        }
        layer.evaluate_additive(ta, &[1.0], None, &mut add).unwrap();
        apply_additive(&mut out, &add).unwrap();
        let mut root = rest;
        gait.plant_in(&mut ctx, phases[i % 1024], &weights, moved, &mut floor_locks, &mut out, &mut root).unwrap();
        black_box(&out);
    });
    let blend_only = time(rounds, iters, |i| {
        gait.evaluate_in(phases[i % 1024], &weights, &mut ctx, &mut out).unwrap();
        black_box(&out);
    });
    println!(
        "gait blend per frame, built-in walk + run 50/50, crouch style on top, feet after (ns per character, 21 bones)"
    );
    println!("  single layer + feet     {single:8.0}");
    println!("  gait + style + feet     {blended:8.0}   {:.2}x single (the issue's bound: 2x)", blended / single);
    println!("  floor                   {floor:8.0}   gait {:.2}x its floor", blended / floor);
    println!("  the blend alone         {blend_only:8.0}");
}
