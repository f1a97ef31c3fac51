//! Clip construction, interpolation and looping; skeleton composition; sampling.

use crate::common;

use common::angle_between;
use glam::{Quat, Vec3};
use posewarp::{Clip, Error, PositionKey, RotationKey, SampleBank, SampleWindow, Skeleton, Track};

fn rk(time: f32, rotation: Quat) -> RotationKey {
    RotationKey { time, rotation }
}

fn track(keys: Vec<RotationKey>) -> Track {
    Track { rotations: keys, positions: vec![] }
}

#[test]
fn construction_rejects_bad_input() {
    assert_eq!(Clip::new(vec![]), Err(Error::NoBones));
    assert_eq!(Clip::new(vec![track(vec![])]), Err(Error::EmptyTrack { bone: 0 }));
    let q = Quat::IDENTITY;
    assert_eq!(
        Clip::new(vec![track(vec![rk(0.0, q)]), track(vec![rk(0.0, q), rk(0.0, q)])]),
        Err(Error::UnsortedKeys { bone: 1, key: 1 })
    );
    assert_eq!(Clip::new(vec![track(vec![rk(1.0, q), rk(0.5, q)])]), Err(Error::UnsortedKeys { bone: 0, key: 1 }));
    assert!(matches!(Clip::new(vec![track(vec![rk(f32::NAN, q)])]), Err(Error::NonFinite { .. })));
    assert!(matches!(
        Clip::new(vec![track(vec![rk(0.0, Quat::from_xyzw(f32::INFINITY, 0.0, 0.0, 1.0))])]),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(
        Clip::new(vec![track(vec![rk(0.0, Quat::from_xyzw(0.0, 0.0, 0.0, 0.0))])]),
        Err(Error::ZeroQuaternion { bone: 0, key: 0 })
    );
    assert!(matches!(Clip::new(vec![track(vec![rk(-1.0, q)])]), Err(Error::NegativeKeyTime { .. })));
    let bad_pos = Track {
        rotations: vec![rk(0.0, q)],
        positions: vec![PositionKey { time: 0.0, position: Vec3::new(0.0, f32::NAN, 0.0) }],
    };
    assert!(matches!(Clip::new(vec![bad_pos]), Err(Error::NonFinite { .. })));
    let too_many = vec![track(vec![rk(0.0, q)]); posewarp::clip::MAX_BONES + 1];
    assert!(matches!(Clip::new(too_many), Err(Error::TooLarge { .. })));
}

#[test]
fn keys_are_normalised_and_interpolated_by_shortest_arc_lerp() {
    let a = Quat::from_rotation_x(0.2);
    let b = -Quat::from_rotation_x(0.6); // the same rotation as +, other hemisphere
    let clip = Clip::new(vec![track(vec![rk(0.0, a * 3.0), rk(1.0, b)])]).unwrap();
    assert!((clip.tracks()[0].rotations[0].rotation.length() - 1.0).abs() < 1e-6);
    let mid = clip.rotation_clamped(0, 0.5).unwrap();
    // LERP of 0.2 and 0.6 about x at 1/2 is the rotation by 0.4 (symmetric case).
    assert!(angle_between(mid, Quat::from_rotation_x(0.4)) < 1e-5, "took the long way round");
    // clamped at the ends
    assert!(angle_between(clip.rotation_clamped(0, -3.0).unwrap(), a) < 1e-6);
    assert!(angle_between(clip.rotation_clamped(0, 9.0).unwrap(), b) < 1e-6);
    // positions interpolate linearly
    let p = Clip::new(vec![Track {
        rotations: vec![rk(0.0, a)],
        positions: vec![
            PositionKey { time: 0.0, position: Vec3::ZERO },
            PositionKey { time: 2.0, position: Vec3::new(2.0, 4.0, -2.0) },
        ],
    }])
    .unwrap();
    assert_eq!(p.position_clamped(0, 0.5).unwrap(), Some(Vec3::new(0.5, 1.0, -0.5)));
    assert_eq!(clip.position(0, 0.5).unwrap(), None);
}

#[test]
fn time_loops_like_set_time() {
    let clip = posewarp::builtin::walk();
    assert!((clip.duration() - 1.1).abs() < 1e-6);
    for &t in &[0.05f32, 0.4, 0.93] {
        for k in [1.0f32, 3.0, 7.0] {
            for bone in 0..clip.bone_count() {
                let a = clip.rotation(bone, t).unwrap();
                let b = clip.rotation(bone, t + k * 1.1).unwrap();
                assert!(angle_between(a, b) < 1e-4, "t {t} + {k} cycles, bone {bone}");
            }
        }
    }
    assert_eq!(posewarp::math::loop_time(-0.25, 1.0), 0.75);
    assert_eq!(posewarp::math::loop_time(5.0, 0.0), 0.0);
    assert!(matches!(clip.rotation(0, f32::NAN), Err(Error::NonFinite { .. })));
    assert!(matches!(clip.rotation(99, 0.0), Err(Error::IndexOutOfRange { .. })));
}

#[test]
fn sampling_fills_the_window_with_the_looping_clip() {
    let clip = posewarp::builtin::walk();
    let bank = SampleBank::sample(&clip, SampleWindow::default()).unwrap();
    assert_eq!(bank.sample_count(), 61);
    assert_eq!(bank.bone_count(), 21);
    assert_eq!(bank.rotations().len(), 21 * 61);
    for s in 0..61 {
        let t = 2.0 + s as f32 / 15.0;
        assert!((bank.time_of(s) - t).abs() < 1e-5);
        for bone in 0..21 {
            let q = bank.bone_rotations(bone)[s];
            assert!(angle_between(q, clip.rotation(bone, t).unwrap()) < 1e-5);
            if s > 0 {
                assert!(q.dot(bank.bone_rotations(bone)[s - 1]) >= 0.0, "sign continuity");
            }
        }
    }
    let w = |start, end, rate| SampleWindow { start, end, rate }.validate();
    assert_eq!(w(0.0, 1.0, 30.0), Ok(31));
    assert_eq!(w(2.0, 6.0, 15.0), Ok(61));
    assert!(w(0.0, 1.0, 0.0).is_err());
    assert!(w(-1.0, 1.0, 10.0).is_err());
}

#[test]
fn skeleton_composes_local_to_model() {
    let names = ["root", "a", "b"].map(String::from).to_vec();
    let skel = Skeleton::new(
        names,
        vec![None, Some(0), Some(1)],
        vec![Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)],
    )
    .unwrap();
    // root turns +90 degrees about z: its children's +y offsets point to -x.
    let rots = [Quat::from_rotation_z(std::f32::consts::FRAC_PI_2), Quat::IDENTITY, Quat::IDENTITY];
    let mut out = [posewarp::skeleton::ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; 3];
    skel.compose(&rots, &[], &mut out).unwrap();
    assert!((out[0].position - Vec3::new(0.0, 1.0, 0.0)).length() < 1e-6);
    assert!((out[1].position - Vec3::new(-1.0, 1.0, 0.0)).length() < 1e-6);
    assert!((out[2].position - Vec3::new(-2.0, 1.0, 0.0)).length() < 1e-6);
    // rejected hierarchies
    let n3 = || ["a", "b", "c"].map(String::from).to_vec();
    assert!(matches!(
        Skeleton::new(n3(), vec![None, Some(2), Some(1)], vec![Vec3::ZERO; 3]),
        Err(Error::InvalidHierarchy { bone: 1, .. })
    ));
    assert!(matches!(
        Skeleton::new(n3(), vec![None, Some(1), None], vec![Vec3::ZERO; 3]),
        Err(Error::InvalidHierarchy { bone: 1, .. })
    ));
    assert!(matches!(
        Skeleton::new(["a", "a"].map(String::from).to_vec(), vec![None, Some(0)], vec![Vec3::ZERO; 2]),
        Err(Error::InvalidHierarchy { bone: 1, .. })
    ));
    assert_eq!(Skeleton::new(vec![], vec![], vec![]), Err(Error::NoBones));
}

#[test]
fn the_built_in_walk_is_a_plausible_gait() {
    let skel = posewarp::builtin::skeleton();
    let walk = posewarp::builtin::walk();
    let (toe_l, toe_r, head) = (skel.find("toe_l").unwrap(), skel.find("toe_r").unwrap(), skel.find("head").unwrap());
    let mut joints = vec![Vec3::ZERO; skel.bone_count()];
    let (mut min_lz, mut max_lz, mut lead_changes, mut last_lead) = (f32::MAX, f32::MIN, 0, 0.0f32);
    for k in 0..=220 {
        let t = k as f32 * 0.005;
        skel.joint_positions(&walk, t, &mut joints).unwrap();
        // feet near the ground, head well above it
        assert!(joints[toe_l].y > -0.1 && joints[toe_l].y < 0.35, "t {t}: toe at {}", joints[toe_l].y);
        assert!(joints[head].y > 1.4, "t {t}: head at {}", joints[head].y);
        min_lz = min_lz.min(joints[toe_l].z);
        max_lz = max_lz.max(joints[toe_l].z);
        let lead = joints[toe_l].z - joints[toe_r].z;
        if lead * last_lead < 0.0 {
            lead_changes += 1;
        }
        if lead != 0.0 {
            last_lead = lead;
        }
    }
    assert!(max_lz - min_lz > 0.4, "a stride of {} m", max_lz - min_lz);
    assert_eq!(lead_changes, 2, "each foot leads once per cycle");
    for name in posewarp::builtin::POSE_NAMES.iter().chain(&posewarp::builtin::CLIP_NAMES) {
        assert_eq!(posewarp::builtin::clip(name).unwrap().bone_count(), skel.bone_count());
    }
    assert!(matches!(posewarp::builtin::clip("moonwalk"), Err(Error::UnknownName { .. })));
}

#[test]
fn all_bones_reads_match_per_bone_reads_with_and_without_shared_key_times() {
    let a = |x: f32| Quat::from_rotation_x(x);
    // shared times
    let shared = Clip::new(vec![
        track(vec![rk(0.0, a(0.0)), rk(0.5, a(0.4)), rk(1.0, a(0.1))]),
        track(vec![rk(0.0, a(1.0)), rk(0.5, a(0.2)), rk(1.0, a(0.7))]),
    ])
    .unwrap();
    // own times per track
    let own = Clip::new(vec![
        track(vec![rk(0.0, a(0.0)), rk(0.3, a(0.4)), rk(1.0, a(0.1))]),
        track(vec![rk(0.1, a(1.0)), rk(0.9, a(0.7))]),
    ])
    .unwrap();
    for clip in [&shared, &own] {
        let mut out = [Quat::IDENTITY; 2];
        for k in 0..=40 {
            let t = k as f32 * 0.06 - 0.3;
            clip.rotations(t, &mut out).unwrap();
            for (b, q) in out.iter().enumerate() {
                assert_eq!(*q, clip.rotation(b, t).unwrap(), "t {t} bone {b}");
            }
        }
    }
    // and the warp over a clip with its own key times samples the same way
    let pose = Clip::pose(&[a(0.3), a(-0.2)]).unwrap();
    let cfg = posewarp::WarpConfig {
        window: SampleWindow { start: 0.0, end: 2.0, rate: 20.0 },
        schedule: posewarp::Schedule { walk1: 0.0, blend1: 0.5, warp: 1.5, blend2: 2.0 },

        ..Default::default()
    };
    let warp = posewarp::Warping::new(&own, &pose, cfg).unwrap();
    for s in 0..41 {
        let t = s as f32 / 20.0;
        for b in 0..2 {
            let got = warp.rotation(posewarp::Source::Sampled, b, t).unwrap();
            assert!(angle_between(got, own.rotation(b, t).unwrap()) < 1e-5);
        }
    }
}

#[test]
fn joint_positions_from_caller_rotations_check_before_writing() {
    let skel = posewarp::builtin::skeleton();
    let walk = posewarp::builtin::walk();
    let n = skel.bone_count();
    let mut rot = vec![Quat::IDENTITY; n];
    walk.rotations(0.4, &mut rot).unwrap();
    let root = walk.position(0, 0.4).unwrap();
    let mut scratch = vec![posewarp::skeleton::ModelTransform { rotation: Quat::IDENTITY, position: Vec3::ZERO }; n];
    let mut got = vec![Vec3::ZERO; n];
    skel.joint_positions_from(&rot, root, &mut scratch, &mut got).unwrap();
    let mut want = vec![Vec3::ZERO; n];
    skel.joint_positions(&walk, 0.4, &mut want).unwrap();
    for (g, w) in got.iter().zip(&want) {
        assert!((*g - *w).length() < 1e-5, "{g} vs {w}");
    }
    let before = got.clone();
    rot[5] = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);
    assert!(matches!(skel.joint_positions_from(&rot, root, &mut scratch, &mut got), Err(Error::ZeroRotation { .. })));
    rot[5] = Quat::IDENTITY;
    assert!(matches!(
        skel.joint_positions_from(&rot[..n - 1], root, &mut scratch, &mut got),
        Err(Error::BoneCountMismatch { .. })
    ));
    assert!(matches!(
        skel.joint_positions_from(&rot, Some(Vec3::NAN), &mut scratch, &mut got),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(got, before, "nothing written on failure");
}

#[test]
fn end_sites_live_on_the_skeleton_and_are_checked() {
    use posewarp::skeleton::EndSite;
    let skel = posewarp::builtin::skeleton();
    let n = skel.bone_count();
    let s = skel.clone().with_end_sites(vec![EndSite { parent: n - 1, offset: Vec3::Y }]).unwrap();
    assert_eq!(s.end_sites(), &[EndSite { parent: n - 1, offset: Vec3::Y }]);
    assert!(matches!(
        skel.clone().with_end_sites(vec![EndSite { parent: n, offset: Vec3::Y }]),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        skel.with_end_sites(vec![EndSite { parent: 0, offset: Vec3::NAN }]),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn a_schedule_at_the_limits_of_f32_gives_a_weight_in_0_1() {
    // (#23, 7) the ramps' differences overflow f32: the weight was NaN
    let s = posewarp::Schedule { walk1: -3.4e38, blend1: 1.4e37, warp: 3.7e37, blend2: 3.4e38 };
    for t in [-3.0e38, -1.0e38, 0.0, 7.7e36, 2.0e37, 1.0e38, 3.3e38] {
        for ramp in [posewarp::schedule::Ramp::Linear, posewarp::schedule::Ramp::Smooth] {
            let w = s.checked_weight(ramp, t).unwrap();
            assert!((0.0..=1.0).contains(&w), "weight {w} at {t}");
        }
    }
    assert!(s.checked_weight(posewarp::schedule::Ramp::Linear, f32::NAN).is_err());
}
