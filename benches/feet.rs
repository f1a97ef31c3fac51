//! The feet pass (issue 13) against its floor and an ozz-style peer,
//! measured side by side in one run and printed as ratios. No figure is
//! asserted.
//!
//! - floor: the least work that gives the pass's legs: the planted and
//!   lifted legs' chains composed and lowered by the pass's own drop, one
//!   two-bone IK per planted leg at the pass's own targets, blended by the
//!   contact's weight, and one per swinging leg the pass lifts at the ankle
//!   it lifts it to (all read from the pass beforehand, per time); no
//!   contact lookup, drop, lift plan, toe or check;
//! - peer, ozz-style (its foot-IK sample): the whole skeleton to model space
//!   (`LocalToModelJob`), then per planted leg a `TwoBoneIKJob`-shaped
//!   solve (the knee turned about its hinge by the law of cosines, the hip
//!   turned onto the target, the knee plane twisted onto a pole), at the
//!   same targets and drop;
//! - ours: `Feet::apply_weights`, everything included;
//! - on ground: `Feet::probe` then `Feet::apply_on_ground`, the engine's
//!   ground under each foot (bumps of a few cm, looked up beforehand at the
//!   probe's points: the engine's lookup is not ours), everything included;
//! - lookup: `Feet::apply_on_ground_with`, the same grounds handed back by
//!   the lookup inside the pass (one composition instead of two);
//! - held: `Feet::apply_held`, the character's locks carried from call to
//!   call (the times are taken in order of the set, so contacts come and go).
//!
//! On the built-in walk under the crouch at full weight, with the layer's
//! footing, 1,024 times over 1.5 s; split by how many legs are planted. And
//! the builds: `Feet::new` and `Feet::with_footing` on the built-in walk and
//! on CMU 01_01 (assimp-testmodels).

#[path = "common/timing.rs"]
mod timing;

use std::hint::black_box;
use std::time::Instant;

use glam::{Quat, Vec3};
use posewarp::builtin;
use posewarp::feet::{Feet, FeetConfig, FootLocks, Ground, Leg, LegState};
use posewarp::io::bvh;
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::skeleton::{ModelTransform, Skeleton};
use timing::time;

/// What the floor and the peer are given per time: the pass's own drop and
/// each leg's contact weight and target.
#[derive(Clone, Copy)]
struct Frame {
    drop: f32,
    legs: [(f32, Vec3); 2],
    /// Where the pass lifted a swinging leg's ankle to.
    lifted: [Option<Vec3>; 2],
}

/// The least two-bone IK, in the pass's own arithmetic: the bones' lengths
/// given, law of cosines, the knee in the warped knee's plane, the calf
/// turned by the unnormalised arc, the foot kept in model space.
#[inline(always)]
fn floor_ik(skel: &Skeleton, leg: &Leg, [l1, l2]: [f32; 2], goal: Vec3, local: &mut [Quat], m: &[ModelTransform]) {
    let (hip, k, a) = (m[leg.hip].position, m[leg.knee].position, m[leg.ankle].position);
    let to = goal - hip;
    let d0 = to.length();
    let dir = to * (1.0 / d0);
    let d = d0.clamp((l1 - l2).abs() + 1e-5, l1 + l2 - 1e-5);
    let (kh, ah) = (k - hip, a - hip);
    let off = kh - ah * (kh.dot(ah) / ah.length_squared());
    let pole = (off - dir * off.dot(dir)).normalize_or(dir.any_orthonormal_vector());
    let cos_h = ((l1 * l1 + d * d - l2 * l2) * (0.5 / l1) / d).clamp(-1.0, 1.0);
    let thigh_dir = dir * cos_h + pole * (1.0 - cos_h * cos_h).sqrt();
    let (from, calf) = (kh * (1.0 / l1), (a - k) * (1.0 / l2));
    let (c1, w1) = (from.cross(thigh_dir), 1.0 + from.dot(thigh_dir));
    let r1 = Quat::from_xyzw(c1.x, c1.y, c1.z, w1) * (1.0 / (2.0 * w1).sqrt());
    let cv = c1.cross(calf);
    let calf_now = calf + cv + c1.cross(cv) * (1.0 / w1);
    let calf_dir = (dir * d - thigh_dir * l1) * (1.0 / l2);
    let (c2, w2) = (calf_now.cross(calf_dir), 1.0 + calf_now.dot(calf_dir));
    let r2 = Quat::from_xyzw(c2.x, c2.y, c2.z, w2) * (1.0 / (2.0 * w2).sqrt());
    let thigh = r1 * m[leg.hip].rotation;
    let calf = r2 * (r1 * m[leg.knee].rotation);
    let parent = skel.parents()[leg.hip].map_or(Quat::IDENTITY, |p| m[p].rotation);
    local[leg.hip] = parent.inverse() * thigh;
    local[leg.knee] = thigh.inverse() * calf;
    local[leg.ankle] = calf.inverse() * m[leg.ankle].rotation;
}

/// ozz's TwoBoneIKJob in shape: the knee's correction about its hinge from
/// the law of cosines (two arc cosines), the hip's onto the target, a twist
/// of the knee plane onto the pole, then the local rotations.
#[inline(always)]
fn ozz_ik(skel: &Skeleton, leg: &Leg, goal: Vec3, pole: Vec3, local: &mut [Quat], m: &[ModelTransform]) {
    let (s, mid, e) = (m[leg.hip].position, m[leg.knee].position, m[leg.ankle].position);
    let (sm, me, st) = (mid - s, e - mid, goal - s);
    let (l1, l2) = (sm.length(), me.length());
    let st_len = st.length().clamp((l1 - l2).abs() + 1e-5, l1 + l2 - 1e-5);
    // the knee: the current and the wanted angle between its two bones
    let now = (-sm).normalize().dot(me.normalize()).clamp(-1.0, 1.0).acos();
    let want = ((l1 * l1 + l2 * l2 - st_len * st_len) / (2.0 * l1 * l2)).clamp(-1.0, 1.0).acos();
    let hinge = sm.cross(me).normalize_or(pole.cross(sm).normalize_or(Vec3::X));
    let mid_corr = Quat::from_axis_angle(hinge, now - want);
    // the hip: the corrected ankle onto the target, then the plane onto the pole
    let e2 = mid + mid_corr * me;
    let aim = Quat::from_rotation_arc((e2 - s).normalize(), st.normalize());
    let axis = st.normalize();
    let plane = (aim * (mid - s)).reject_from(axis).normalize_or(pole);
    let want_plane = pole.reject_from(axis).normalize_or(plane);
    let twist_angle = plane.cross(want_plane).dot(axis).atan2(plane.dot(want_plane));
    let start_corr = Quat::from_axis_angle(axis, twist_angle) * aim;
    let thigh = start_corr * m[leg.hip].rotation;
    let calf = start_corr * mid_corr * m[leg.knee].rotation;
    let parent = skel.parents()[leg.hip].map_or(Quat::IDENTITY, |p| m[p].rotation);
    local[leg.hip] = (parent.inverse() * thigh).normalize();
    local[leg.knee] = (thigh.inverse() * calf).normalize();
    local[leg.ankle] = (calf.inverse() * m[leg.ankle].rotation).normalize();
}

#[inline(always)]
fn blend(before: [Quat; 3], local: &mut [Quat], bones: [usize; 3], k: f32) {
    if k < 1.0 {
        for (b, q0) in bones.into_iter().zip(before) {
            let q = local[b];
            let q = if q0.dot(q) < 0.0 { -q } else { q };
            local[b] = (q0 + (q - q0) * k).normalize();
        }
    }
}

/// Prints the pass, its floor and the ozz-style peer on `skel`'s `walk`
/// under `layer` at full weight with `feet` (built with its footing), at
/// `count` times over `span` seconds from `from`.
fn measure(title: &str, skel: &Skeleton, walk: &posewarp::Clip, layer: &Layer, feet: &Feet, from: f32, span: f32) {
    let n = skel.bone_count();
    let legs = feet.legs().to_vec();
    let mt = ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO };
    // inputs: the layer's rotations and the walk's root
    let times: Vec<f32> = (0..1024).map(|i| from + span * i as f32 / 1024.0).collect();
    let inputs: Vec<(Vec<Quat>, Vec3)> = times
        .iter()
        .map(|&t| {
            let mut r = vec![Quat::IDENTITY; n];
            layer.evaluate(t, &[1.0], None, &mut r).unwrap();
            (r, walk.position(0, t).unwrap().unwrap_or(Vec3::ZERO))
        })
        .collect();
    // what the pass does at each, for the floor and the peer; and the legs it plants
    let (mut scratch, mut states) = (vec![mt; n], vec![LegState::default(); legs.len()]);
    let mut frames = Vec::with_capacity(times.len());
    let mut groups: [Vec<usize>; 3] = Default::default();
    let mut grounds = Vec::with_capacity(times.len());
    let scale = skel.offsets()[legs[0].knee].length() / 0.425;
    for (i, &t) in times.iter().enumerate() {
        let (r, root) = &inputs[i];
        let mut at = vec![Vec3::ZERO; legs.len()];
        feet.probe(t, &[1.0], r, *root, &mut scratch, &mut at).unwrap();
        let g: Vec<Ground> = at
            .iter()
            .map(|p| {
                let (x, z) = (p.x / scale, p.z / scale);
                let h = 0.03 * (x * 9.0).sin() * (z * 7.0).cos();
                let (dx, dz) = (0.27 * (x * 9.0).cos() * (z * 7.0).cos(), -0.21 * (x * 9.0).sin() * (z * 7.0).sin());
                Ground { height: h * scale, normal: Vec3::new(-dx, 1.0, -dz) }
            })
            .collect();
        grounds.push(g);
        let (mut r, mut root) = inputs[i].clone();
        feet.apply_weights(t, &[1.0], &mut r, &mut root, &mut scratch, &mut states).unwrap();
        let targets = [feet.target_weighted(0, t, &[1.0]), feet.target_weighted(1, t, &[1.0])];
        let mut out = vec![mt; n];
        skel.compose_by(|b| r[b], Some(root), &mut out).unwrap();
        let lifted = [0, 1].map(|l| (targets[l].0 <= 0.0 && states[l].active).then(|| out[legs[l].ankle].position));
        frames.push(Frame { drop: inputs[i].1.y - root.y, legs: targets, lifted });
        groups[targets.iter().filter(|l| l.0 > 0.0).count()].push(i);
    }
    let chains: Vec<Vec<usize>> = (0..4usize)
        .map(|set| {
            let b: Vec<usize> = (0..2)
                .filter(|l| set & (1 << l) != 0)
                .flat_map(|l| [legs[l].hip, legs[l].knee, legs[l].ankle])
                .collect();
            skel.and_ancestors(&b)
        })
        .collect();
    let lengths: Vec<[f32; 2]> =
        legs.iter().map(|l| [skel.offsets()[l.knee].length(), skel.offsets()[l.ankle].length()]).collect();

    let mut buf = vec![Quat::IDENTITY; n];
    let mut at = vec![Vec3::ZERO; legs.len()];
    let mut locks = FootLocks::default();
    let mut run = |which: usize, set: &[usize]| -> f64 {
        let (rounds, iters) = (15, 20_000);
        time(rounds, iters, |k| {
            let i = set[k % set.len()];
            let (input, root0) = &inputs[i];
            buf.copy_from_slice(input);
            let mut root = *root0;
            match which {
                // the copy alone: subtracted from the others
                0 => {}
                1 => feet.apply_weights(times[i], &[1.0], &mut buf, &mut root, &mut scratch, &mut states).unwrap(),
                6 => feet
                    .apply_held(times[i], &[1.0], &mut locks, &mut buf, &mut root, &mut scratch, &mut states)
                    .unwrap(),
                4 => {
                    feet.probe(times[i], &[1.0], &buf, root, &mut scratch, &mut at).unwrap();
                    black_box(&at);
                    let g = &grounds[i];
                    feet.apply_on_ground(times[i], &[1.0], g, &mut buf, &mut root, &mut scratch, &mut states).unwrap()
                }
                5 => {
                    let g = &grounds[i];
                    let mut lookup = |_: &[Vec3], out: &mut [Ground]| out.copy_from_slice(g);
                    feet.apply_on_ground_with(
                        times[i],
                        &[1.0],
                        &mut lookup,
                        &mut buf,
                        &mut root,
                        &mut scratch,
                        &mut states,
                    )
                    .unwrap()
                }
                2 | 3 => {
                    let f = frames[i];
                    let solved = |l: usize| f.legs[l].0 > 0.0 || f.lifted[l].is_some();
                    let planted = solved(0) as usize | (solved(1) as usize) << 1;
                    if which == 2 {
                        skel.compose_subset_by(&chains[planted], |b| buf[b], Some(root), &mut scratch).unwrap();
                        for &b in &chains[planted] {
                            scratch[b].position.y -= f.drop;
                        }
                    } else {
                        skel.compose_by(|b| buf[b], Some(root), &mut scratch).unwrap();
                        for m in scratch.iter_mut() {
                            m.position.y -= f.drop;
                        }
                    }
                    root.y -= f.drop;
                    for (l, leg) in legs.iter().enumerate() {
                        let (c, goal) = f.legs[l];
                        let (c, goal) = match f.lifted[l] {
                            Some(lift) => (1.0, lift),
                            None if c > 0.0 => (c, goal),
                            None => continue,
                        };
                        let bones = [leg.hip, leg.knee, leg.ankle];
                        let before = bones.map(|b| buf[b]);
                        if which == 2 {
                            floor_ik(skel, leg, lengths[l], goal, &mut buf, &scratch);
                        } else {
                            let pole = scratch[leg.hip].rotation * Vec3::Z;
                            ozz_ik(skel, leg, goal, pole, &mut buf, &scratch);
                        }
                        blend(before, &mut buf, bones, c);
                    }
                }
                _ => unreachable!(),
            }
            black_box((&buf, root));
        })
    };
    let all: Vec<usize> = (0..times.len()).collect();
    // warm up (caches, the clock)
    run(1, &all);
    println!("{title} ({n} bones; ns per character, two legs)");
    println!(
        "  {:<24} {:>7} {:>9} {:>7} {:>10} {:>10} {:>7} {:>7}",
        "", "floor", "ozz-style", "ours", "ours/floor", "on ground", "lookup", "held"
    );
    for (name, set) in [
        ("mean over 1,024 times", &all),
        ("no leg planted", &groups[0]),
        ("one leg planted", &groups[1]),
        ("both legs planted", &groups[2]),
    ] {
        if set.is_empty() {
            println!("  {name:<24} (none of the 1,024 times)");
            continue;
        }
        let copy = run(0, set);
        let (ours, floor, peer) = (run(1, set) - copy, run(2, set) - copy, run(3, set) - copy);
        let (ground, lookup, held) = (run(4, set) - copy, run(5, set) - copy, run(6, set) - copy);
        println!(
            "  {name:<24} {floor:>7.0} {peer:>9.0} {ours:>7.0} {:>9.2}x {ground:>10.0} {lookup:>7.0} {held:>7.0}   ({} times; ozz-style {:.2}x ours; lookup {:.2}x ours; held {:.2}x ours)",
            ours / floor,
            set.len(),
            peer / ours,
            lookup / ours,
            held / ours
        );
    }
}

fn main() {
    let (walk, skel) = (builtin::walk(), builtin::skeleton());
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    measure("feet pass, built-in walk under the crouch, with footing", &skel, &walk, &layer, &feet, 2.0, 1.5);

    let cmu =
        bvh::load("/usr/share/assimp/models/BVH/01_01.bvh").expect("CMU 01_01.bvh: install Debian's assimp-testmodels");
    let other = bvh::load("/usr/share/assimp/models/BVH/01_03.bvh").expect("CMU 01_03.bvh");
    let cmu_legs = Leg::find(&cmu.skeleton);
    let len = cmu.skeleton.offsets()[cmu_legs[0].knee].length() + cmu.skeleton.offsets()[cmu_legs[0].ankle].length();
    let cmu_layer =
        Layer::new(LiveWalk::new(&cmu.clip).unwrap(), &[&other.clip.pose_at(10.0).unwrap()], LayerConfig::thesis())
            .unwrap();
    let cfg = FeetConfig::for_leg_length(len);
    let cmu_feet = Feet::new(&cmu.skeleton, &cmu.clip, &cmu_legs, cfg).unwrap().with_footing(&cmu_layer).unwrap();
    measure(
        "feet pass, CMU 01_01 under 01_03 at 10 s, with footing",
        &cmu.skeleton,
        &cmu.clip,
        &cmu_layer,
        &cmu_feet,
        0.0,
        22.0,
    );

    // builds
    let ms = |f: &mut dyn FnMut()| {
        let t = Instant::now();
        f();
        t.elapsed().as_secs_f64() * 1e3
    };
    let b_new = ms(&mut || {
        black_box(Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap());
    });
    let b_foot = ms(&mut || {
        black_box(Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap());
    });
    let c_new = ms(&mut || {
        black_box(Feet::new(&cmu.skeleton, &cmu.clip, &cmu_legs, cfg).unwrap());
    });
    let c_foot = ms(&mut || {
        black_box(Feet::new(&cmu.skeleton, &cmu.clip, &cmu_legs, cfg).unwrap().with_footing(&cmu_layer).unwrap());
    });
    println!(
        "builds (ms): built-in walk (1.1 s) Feet::new {b_new:.2}, with footing {b_foot:.2}; \
         CMU 01_01 (22.9 s) Feet::new {c_new:.2}, with footing {c_foot:.2}"
    );
}
