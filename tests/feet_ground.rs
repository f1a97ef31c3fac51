//! The engine's ground (#25): the feet pass on slopes of 10 and 20 degrees
//! up, down and across, steps of 10 and 20 cm up and down and a bumpy
//! height field, every built-in pose on the built-in walk and run at weights
//! 1, 0.5 and a ramp, measured by forward kinematics at 60 Hz the way an
//! engine runs it: probe where the feet will be, look the ground up there,
//! apply. The table this prints is in docs/FEET.md.

use glam::{Quat, Vec3};
use posewarp::builtin;
use posewarp::feet::{Feet, FeetConfig, Ground, Leg, LegState};
use posewarp::layer::{Layer, LayerConfig, LiveWalk};
use posewarp::skeleton::ModelTransform;
use posewarp::{Error, clip::Clip};

/// A ground made in code: height at a world point (metres) and its name.
#[derive(Clone, Copy)]
enum Terrain {
    /// Rising `deg` degrees along the walk's direction turned by `yaw` degrees
    /// (0 up, 180 down, 90 and 270 across).
    Slope { deg: f32, yaw: f32 },
    /// Steps `rise` high, `tread` deep, up (rise > 0) or down the walk's way.
    Stairs { rise: f32, tread: f32 },
    /// Bumps of a few centimetres.
    Bumps,
    /// The walk's own floor, for comparison.
    Flat,
}

impl Terrain {
    fn name(self) -> String {
        match self {
            Terrain::Slope { deg, yaw } => format!("slope {deg} deg, yaw {yaw}"),
            Terrain::Stairs { rise, .. } => {
                format!("steps {} cm {}", (rise.abs() * 100.0).round(), if rise > 0.0 { "up" } else { "down" })
            }
            Terrain::Bumps => "bumps".into(),
            Terrain::Flat => "flat".into(),
        }
    }

    /// The ground's height at world `p`, `forward` the walk's direction on
    /// the floor (unit).
    fn height(self, p: Vec3, forward: Vec3) -> f32 {
        let side = Vec3::new(-forward.z, 0.0, forward.x);
        match self {
            Terrain::Slope { deg, yaw } => {
                let (s, c) = yaw.to_radians().sin_cos();
                deg.to_radians().tan() * p.dot(forward * c + side * s)
            }
            Terrain::Stairs { rise, tread } => rise * (p.dot(forward) / tread).floor(),
            Terrain::Bumps => {
                0.03 * (p.x * std::f32::consts::TAU / 0.7).sin() * (p.z * std::f32::consts::TAU / 0.9).cos()
                    + 0.015 * (p.dot(forward) * std::f32::consts::TAU / 0.37).sin()
            }
            Terrain::Flat => 0.0,
        }
    }

    /// The height the engine puts the character's origin at, under its
    /// root: the ground itself, the stairs' mean slope (an engine's
    /// controller does not jump a step at once).
    fn under_root(self, p: Vec3, forward: Vec3) -> f32 {
        match self {
            Terrain::Stairs { rise, tread } => rise * p.dot(forward) / tread,
            _ => self.height(p, forward),
        }
    }

    fn normal(self, p: Vec3, forward: Vec3) -> Vec3 {
        let e = 1e-3;
        let dx = self.height(p + Vec3::X * e, forward) - self.height(p - Vec3::X * e, forward);
        let dz = self.height(p + Vec3::Z * e, forward) - self.height(p - Vec3::Z * e, forward);
        Vec3::new(-dx, 2.0 * e, -dz).normalize()
    }
}

fn terrains() -> Vec<Terrain> {
    let mut t = vec![Terrain::Flat];
    for deg in [10.0, 20.0] {
        for yaw in [0.0, 180.0, 90.0, 270.0] {
            t.push(Terrain::Slope { deg, yaw });
        }
    }
    for rise in [0.1f32, 0.2] {
        for sign in [1.0, -1.0] {
            t.push(Terrain::Stairs { rise: rise * sign, tread: 0.3 });
        }
    }
    t.push(Terrain::Bumps);
    t
}

#[derive(Debug, Default, Clone, Copy)]
struct Figures {
    /// Largest depth of an ankle below its floor height over the ground the
    /// engine gave (cm).
    below: f32,
    /// The same against the true ground under the ankle where it ends up (cm).
    below_true: f32,
    /// Planted skate at full contact weight, the layer's weight constant (cm).
    skate: f32,
    /// The same with the layer's weight on a ramp (cm; the footing moves
    /// the locks with the weight: a #25 bound not met, reported).
    skate_ramped: f32,
    /// Planted ankle above its target on the ground (cm).
    float: f32,
    /// The knee's bend change in a frame beyond the input's (degrees).
    knee_added: f32,
    /// Frames a planted leg's target was out of reach.
    unreachable: usize,
}

impl Figures {
    fn max(self, o: Figures) -> Figures {
        Figures {
            below: self.below.max(o.below),
            below_true: self.below_true.max(o.below_true),
            skate: self.skate.max(o.skate),
            skate_ramped: self.skate_ramped.max(o.skate_ramped),
            float: self.float.max(o.float),
            knee_added: self.knee_added.max(o.knee_added),
            unreachable: self.unreachable + o.unreachable,
        }
    }
}

fn bend(m: &[ModelTransform], leg: &Leg) -> f32 {
    let (h, k, a) = (m[leg.hip].position, m[leg.knee].position, m[leg.ankle].position);
    (k - h).angle_between(a - k).to_degrees()
}

/// Three cycles of `walk` under `pose` at `weight` (a negative weight: a
/// smooth ramp 0-1-0 over the three cycles) on `terrain`, at 60 Hz.
fn run(walk: &Clip, pose: &str, weight: f32, terrain: Terrain, align_sole: bool) -> Figures {
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let layer =
        Layer::new(LiveWalk::new(walk).unwrap(), &[&builtin::clip(pose).unwrap()], LayerConfig::thesis()).unwrap();
    let config = FeetConfig { align_sole, ..FeetConfig::default() };
    let feet = Feet::new(&skel, walk, &legs, config).unwrap().with_footing(&layer).unwrap();
    let n = skel.bone_count();
    let v = feet.root_velocity();
    let forward = {
        let travel = walk.position(0, walk.duration()).unwrap().unwrap() - walk.position(0, 0.0).unwrap().unwrap();
        let d = if v.length() > 0.0 { v } else { travel };
        Vec3::new(d.x, 0.0, d.z).normalize()
    };
    let mut rot = vec![Quat::IDENTITY; n];
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut input = scratch.clone();
    let mut states = vec![LegState::default(); legs.len()];
    let mut probes = vec![Vec3::ZERO; legs.len()];
    let mut ground = vec![Ground::FLAT; legs.len()];
    let mut anchor: Vec<Option<Vec3>> = vec![None; legs.len()];
    let mut prev: Vec<Option<(f32, f32)>> = vec![None; legs.len()];
    let mut f = Figures::default();
    let frames = (walk.duration() * 180.0) as usize;
    for i in 0..frames {
        let t = i as f32 / 60.0;
        let w = if weight >= 0.0 {
            weight
        } else {
            let u = i as f32 / frames as f32;
            let s = (u * std::f32::consts::TAU).cos();
            0.5 - 0.5 * s
        };
        layer.evaluate(t, &[w], None, &mut rot).unwrap();
        let mut root = walk.position(0, t).unwrap().unwrap();
        skel.compose_by(|b| rot[b], Some(root), &mut input).unwrap();
        feet.probe(t, &[w], &rot, root, &mut scratch, &mut probes).unwrap();
        // the engine's origin stands on the ground under the root
        let origin = root + v * t;
        let base = terrain.under_root(origin, forward);
        for (g, p) in ground.iter_mut().zip(&probes) {
            let world = *p + v * t;
            *g = Ground { height: terrain.height(world, forward) - base, normal: terrain.normal(world, forward) };
        }
        feet.apply_on_ground(t, &[w], &ground, &mut rot, &mut root, &mut scratch, &mut states).unwrap();
        for q in &rot {
            assert!((q.length() - 1.0).abs() < 1e-4, "a rotation of length {} on {}", q.length(), terrain.name());
        }
        skel.compose_by(|b| rot[b], Some(root), &mut scratch).unwrap();
        for (l, leg) in legs.iter().enumerate() {
            let ankle = scratch[leg.ankle].position;
            let floor = feet.floor(l);
            let (c, target) = feet.target_weighted(l, t, &[w]);
            let below = (floor + ground[l].height - ankle.y) * 100.0;
            if std::env::var_os("PW_GROUND_DEBUG").is_some() && below > 0.1 {
                let c = feet.target_weighted(l, t, &[w]).0;
                eprintln!(
                    "{} {pose} w {w:.2} leg {l} t {t:.3} c {c:.2} {:?} ground {:.3} below {below:.2} cm, input ankle {:.3}",
                    terrain.name(),
                    states[l],
                    ground[l].height,
                    input[leg.ankle].position.y - floor
                );
            }
            f.below = f.below.max(below);
            let true_ground = terrain.height(ankle + v * t, forward) - base;
            f.below_true = f.below_true.max((floor + true_ground - ankle.y) * 100.0);
            if c >= 1.0 {
                // (from the walk's own ankle: a planted foot rolls)
                let world = ankle - crate::common::walk_ankles(&skel, walk, t, &legs)[l];
                let a = *anchor[l].get_or_insert(world);
                let skate = ((world - a) * Vec3::new(1.0, 0.0, 1.0)).length() * 100.0;
                if weight >= 0.0 {
                    f.skate = f.skate.max(skate);
                } else {
                    f.skate_ramped = f.skate_ramped.max(skate);
                }
                f.float = f.float.max((ankle.y - (target.y + ground[l].height).max(floor + ground[l].height)) * 100.0);
                if states[l].unreachable {
                    f.unreachable += 1;
                }
            } else {
                anchor[l] = None;
            }
            let now = (bend(&input, leg), bend(&scratch, leg));
            if let Some(p) = prev[l] {
                if std::env::var_os("PW_GROUND_DEBUG").is_some() && (now.1 - p.1).abs() - (now.0 - p.0).abs() > 5.0 {
                    eprintln!(
                        "    knee {pose} w {w} leg {l} t {t:.3} c {c:.2} {:?} in {:.1}->{:.1} out {:.1}->{:.1}",
                        states[l], p.0, now.0, p.1, now.1
                    );
                }
                f.knee_added = f.knee_added.max((now.1 - p.1).abs() - (now.0 - p.0).abs());
            }
            prev[l] = Some(now);
        }
    }
    f
}

#[test]
fn feet_stand_on_the_engines_ground() {
    let clips = [("walk", builtin::walk()), ("run", builtin::run())];
    let weights = [1.0f32, 0.5, -1.0];
    println!(
        "| ground | below given (cm) | below true (cm) | skate (cm) | skate, weight ramped (cm) | float (cm) | knee added (deg/frame) | unreachable frames |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut all = Figures::default();
    for terrain in terrains() {
        let mut worst = Figures::default();
        for (name, walk) in &clips {
            for pose in builtin::POSE_NAMES {
                for &w in &weights {
                    let r = run(walk, pose, w, terrain, false);
                    if std::env::var_os("PW_GROUND_DEBUG").is_some() {
                        eprintln!("  {} {name} {pose} w {w}: {r:?}", terrain.name());
                    }
                    worst = worst.max(r);
                }
            }
        }
        println!(
            "| {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {} |",
            terrain.name(),
            worst.below,
            worst.below_true,
            worst.skate,
            worst.skate_ramped,
            worst.float,
            worst.knee_added,
            worst.unreachable
        );
        all = all.max(worst);
    }
    // every ankle at or above the ground the engine gave, within 1 mm; the
    // planted ones on it and still. (The knee's added bend and the ground
    // under where a foot ends up, not where it was probed, are reported:
    // docs/FEET.md, bounds not met.)
    assert!(all.below <= 0.1, "a foot {:.2} cm below the engine's ground", all.below);
    assert!(all.float <= 0.5, "a planted foot floats {:.2} cm above the engine's ground", all.float);
    assert!(all.skate <= 0.5, "a planted foot skates {:.2} cm on the engine's ground", all.skate);
}

#[test]
fn flat_ground_is_the_walks_floor_with_the_swing_kept_above_it() {
    // Ground::FLAT under every foot plants as the flat pass does; it only
    // adds the swinging feet's lift where a pose puts one below the floor
    let walk = builtin::walk();
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap().with_footing(&layer).unwrap();
    let n = skel.bone_count();
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); legs.len()];
    let flat = vec![Ground::FLAT; legs.len()];
    let mut same_root = 0;
    let frames = (walk.duration() * 60.0) as usize;
    for i in 0..frames {
        let t = i as f32 / 60.0;
        let (mut a, mut b) = (vec![Quat::IDENTITY; n], vec![Quat::IDENTITY; n]);
        layer.evaluate(t, &[1.0], None, &mut a).unwrap();
        b.copy_from_slice(&a);
        let (mut ra, mut rb) = (walk.position(0, t).unwrap().unwrap(), walk.position(0, t).unwrap().unwrap());
        feet.apply_weights(t, &[1.0], &mut a, &mut ra, &mut scratch, &mut states).unwrap();
        feet.apply_on_ground(t, &[1.0], &flat, &mut b, &mut rb, &mut scratch, &mut states).unwrap();
        same_root += usize::from((ra - rb).length() < 1e-6);
        skel.compose_by(|k| b[k], Some(rb), &mut scratch).unwrap();
        for (l, leg) in legs.iter().enumerate() {
            let y = scratch[leg.ankle].position.y;
            assert!(y >= feet.floor(l) - 1e-3, "leg {l} at {t}: ankle {y} below the floor {}", feet.floor(l));
            // a fully planted leg is the flat pass's
            if feet.target_weighted(l, t, &[1.0]).0 >= 1.0 {
                for bone in [leg.hip, leg.knee, leg.ankle] {
                    // (as rotations: the solved legs are unit to a few ulp)
                    let same = a[bone].normalize().dot(b[bone].normalize()).abs() > 1.0 - 1e-6;
                    assert!(same, "leg {l} at {t}: bone {bone} differs: {} {}", a[bone], b[bone]);
                }
            }
        }
    }
    assert_eq!(same_root, frames, "the pelvis drop on flat ground is the flat pass's");
}

#[test]
fn bad_ground_is_refused_before_anything_is_written() {
    let walk = builtin::walk();
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig::default()).unwrap();
    let n = skel.bone_count();
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); legs.len()];
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(0.3, &mut rot).unwrap();
    let root0 = walk.position(0, 0.3).unwrap().unwrap();
    type Refused = fn(&Error) -> bool;
    let cases: Vec<(Vec<Ground>, Refused)> = vec![
        (vec![Ground::FLAT], |e| matches!(e, Error::CountMismatch { .. })),
        (vec![Ground { height: f32::NAN, normal: Vec3::Y }; 2], |e| matches!(e, Error::NonFinite { .. })),
        (vec![Ground { height: 0.0, normal: Vec3::new(0.0, f32::INFINITY, 0.0) }; 2], |e| {
            matches!(e, Error::NonFinite { .. })
        }),
        (vec![Ground { height: 1e30, normal: Vec3::Y }; 2], |e| matches!(e, Error::InvalidWeight { .. })),
        (vec![Ground { height: 0.0, normal: Vec3::ZERO }; 2], |e| matches!(e, Error::InvalidWeight { .. })),
        (vec![Ground { height: 0.0, normal: -Vec3::Y }; 2], |e| matches!(e, Error::InvalidWeight { .. })),
    ];
    for (ground, is) in cases {
        let (mut r, mut root) = (rot.clone(), root0);
        let e = feet.apply_on_ground(0.3, &[1.0], &ground, &mut r, &mut root, &mut scratch, &mut states).unwrap_err();
        assert!(is(&e), "{ground:?}: {e}");
        assert_eq!((r, root), (rot.clone(), root0), "{ground:?}: written on an error");
    }
    // and the probe's own buffers
    let mut out = vec![Vec3::ZERO; 1];
    assert!(matches!(feet.probe(0.3, &[1.0], &rot, root0, &mut scratch, &mut out), Err(Error::BufferTooSmall { .. })));
}

#[test]
fn a_lookup_inside_the_pass_is_the_probe_then_the_pass() {
    // one composition instead of two: the same points, the same answer, bit for bit
    let walk = builtin::walk();
    let skel = builtin::skeleton();
    let legs = Leg::find(&skel);
    let layer =
        Layer::new(LiveWalk::new(&walk).unwrap(), &[&builtin::clip("crouch").unwrap()], LayerConfig::thesis()).unwrap();
    let feet = Feet::new(&skel, &walk, &legs, FeetConfig { align_sole: true, ..FeetConfig::default() })
        .unwrap()
        .with_footing(&layer)
        .unwrap();
    let n = skel.bone_count();
    let mut scratch = vec![ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut states = vec![LegState::default(); legs.len()];
    let ground = |p: &Vec3| Ground {
        height: 0.05 * (p.x * 7.0).sin() + 0.1 * p.z,
        normal: Vec3::new(-0.35 * (p.x * 7.0).cos(), 1.0, -0.1),
    };
    for i in 0..(walk.duration() * 60.0) as usize {
        let t = i as f32 / 60.0;
        let w = [(i % 5) as f32 / 4.0];
        let mut a = vec![Quat::IDENTITY; n];
        layer.evaluate(t, &w, None, &mut a).unwrap();
        let mut b = a.clone();
        let (mut ra, mut rb) = (walk.position(0, t).unwrap().unwrap(), walk.position(0, t).unwrap().unwrap());
        let mut at = vec![Vec3::ZERO; legs.len()];
        feet.probe(t, &w, &a, ra, &mut scratch, &mut at).unwrap();
        let given: Vec<Ground> = at.iter().map(ground).collect();
        feet.apply_on_ground(t, &w, &given, &mut a, &mut ra, &mut scratch, &mut states).unwrap();
        let mut seen = Vec::new();
        let mut lookup = |p: &[Vec3], g: &mut [Ground]| {
            assert!(g.iter().all(|g| *g == Ground::FLAT), "the lookup's buffer starts flat");
            seen = p.to_vec();
            for (g, p) in g.iter_mut().zip(p) {
                *g = ground(p);
            }
        };
        feet.apply_on_ground_with(t, &w, &mut lookup, &mut b, &mut rb, &mut scratch, &mut states).unwrap();
        assert_eq!(seen, at, "at {t}: the lookup is asked where the probe says");
        assert_eq!((a, ra), (b, rb), "at {t}: the same pass");
    }
    // a lookup that gives a bad ground: refused, nothing written
    let mut rot = vec![Quat::IDENTITY; n];
    layer.evaluate(0.3, &[1.0], None, &mut rot).unwrap();
    let (before, root0) = (rot.clone(), walk.position(0, 0.3).unwrap().unwrap());
    let mut root = root0;
    let mut bad = |_: &[Vec3], g: &mut [Ground]| g[1].height = f32::NAN;
    let e = feet.apply_on_ground_with(0.3, &[1.0], &mut bad, &mut rot, &mut root, &mut scratch, &mut states);
    assert!(matches!(e, Err(Error::NonFinite { .. })), "{e:?}");
    assert_eq!((rot, root), (before, root0));
}
