//! The thesis's original C++ (appendix B), made to compile without the
//! Instinct engine and bridged into Rust with cxx, for the differential tests
//! in the main crate. See `RECONSTRUCTION.md` for what was rebuilt and why.
//!
//! Each entry point runs the original code on fresh objects, under one lock
//! (the original keeps global state and its allocations in one arena), and
//! returns every intermediate array the pipeline makes. The original's
//! out-of-bounds reads are checked in the stand-in and come back as `Err`.

#[cxx::bridge(namespace = "legacy")]
pub mod ffi {
    /// A rotation key: time and quaternion (x, y, z, w).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct RotKey {
        pub time: f32,
        pub x: f32,
        pub y: f32,
        pub z: f32,
        pub w: f32,
    }

    /// A position key.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct PosKey {
        pub time: f32,
        pub x: f32,
        pub y: f32,
        pub z: f32,
    }

    /// An Euler triple in the original's field order: x pitch, y heading, z bank.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Euler3 {
        pub x: f32,
        pub y: f32,
        pub z: f32,
    }

    /// One bone's keys.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Track {
        pub rotations: Vec<RotKey>,
        pub positions: Vec<PosKey>,
    }

    /// A keyframe clip for the stand-in's IAnimation.
    #[derive(Debug, Clone, PartialEq)]
    pub struct ClipData {
        pub tracks: Vec<Track>,
    }

    /// Everything `CWarping::init(walk, pose)` makes. Arrays are bone-major:
    /// `bone * samples + sample` (times 3 for Euler arrays, x y z).
    #[derive(Debug, Clone)]
    pub struct InitOutput {
        pub bones: usize,
        pub samples: usize,
        /// `m_Source.m_pBoneSampleArray` rotations (SampleAnimation).
        pub source_samples: Vec<RotKey>,
        /// `m_Source.m_pBandPassArray[0]` after convertAnimToEulers.
        pub source_euler: Vec<f32>,
        /// `m_BlendedAnim.m_pBandPassArray[0]`: the sampled pose's signals.
        pub pose_euler: Vec<f32>,
        /// `m_Result.m_pBandPassArray[0]` after WarpAnimPose: the shifted signal.
        pub result_euler: Vec<f32>,
        /// `m_Result.m_pSignalArray[1]`: the shifted signal after calculateResultLowPass.
        pub one_pass_euler: Vec<f32>,
        /// `m_pQ1PassDisplayArray`.
        pub one_pass: Vec<RotKey>,
        /// `m_pQBlendedWarpDisplayArray`, `table_len` entries per bone.
        pub blended_table: Vec<RotKey>,
        pub table_len: usize,
        /// `getRotation(bone, time)` for each bone and each of `times`.
        pub get_rotation: Vec<RotKey>,
        /// `getBlendedWarpRotation(bone, time)` for each bone and each of `blended_times`.
        pub blended_rotation: Vec<RotKey>,
        /// `getMorphedRotation(bone, time)` for each bone and each of `times`
        /// (`run_init_timewarp` only).
        pub morphed_rotation: Vec<RotKey>,
    }

    /// What `calculateLowPass` (and `fillQSignalArray`) make of a sampled clip.
    /// Level-major: `((level * bones + bone) * samples + sample) * 3`.
    #[derive(Debug, Clone)]
    pub struct FilterOutput {
        pub bones: usize,
        pub samples: usize,
        pub bands: usize,
        /// `m_pSignalArray[k]`, k < bands (0: calculateLowPass's own Euler conversion).
        pub low_pass: Vec<f32>,
        /// `m_pBandPassArray[k]`.
        pub band_pass: Vec<f32>,
        /// `m_pEDisplayArray`: eulerSumPassBands (the lowest band counted 10 times).
        pub sum: Vec<f32>,
        /// `m_pQDisplayArray`: fillQDisplayArray of the sum.
        pub display: Vec<RotKey>,
        /// `m_pQLowPassArray[k]`: fillQSignalArray, with its dot < 1 flips.
        pub low_pass_quats: Vec<RotKey>,
    }

    /// A point of a signal as `CSederberg` holds it: x time, y value (`MYPOINT`).
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct Point {
        pub x: f32,
        pub y: f32,
    }

    /// One `CSederberg` grid run on its own (`plotPath`, `findOptimalPath`).
    #[derive(Debug, Clone)]
    pub struct GridOutput {
        /// Across points (the second signal, `b`) and down points (the first, `a`).
        pub across: usize,
        pub down: usize,
        /// Each node's cost from `calculateWork`, row-major: `y * across + x`
        /// (y indexes the down signal, x the across signal).
        pub costs: Vec<f32>,
        /// `m_vOptimalPath` as `plotPath` records it: from the last node back to
        /// (0, 0), each as (x across, y down).
        pub path: Vec<Point>,
        /// `m_vPathResult`: the warped signal, (time, value) pairs; its length
        /// depends on the path.
        pub result: Vec<Point>,
        /// What `plotPath` writes to `gridInfo`.
        pub grid_info: String,
    }

    /// Band-pass signals of a `CMorphData` (`m_pBandPassArray`), band-major:
    /// times at `(band * bones + bone) * samples + sample`, Euler values at
    /// that index times 3 (x y z).
    #[derive(Debug, Clone)]
    pub struct BankData {
        pub bones: usize,
        pub samples: usize,
        pub bands: usize,
        pub times: Vec<f32>,
        pub euler: Vec<f32>,
    }

    /// `eulerSumMorphed` after `CSederberg`: the time-warped bands summed
    /// (`m_pEDisplayArray`, bone-major x y z) and `fillMorphedQDisplayArray`.
    #[derive(Debug, Clone)]
    pub struct SumOutput {
        pub bones: usize,
        pub samples: usize,
        pub sum: Vec<f32>,
        pub display: Vec<RotKey>,
    }

    unsafe extern "C++" {
        include!("posewarp-legacy/cpp/bridge.h");

        /// Runs `CWarping::init(walk, pose)` and reads back every stage;
        /// `times` are the query times for getRotation, `blended_times` for
        /// getBlendedWarpRotation (which cannot read walks shorter than 4.07 s).
        fn run_init(walk: &ClipData, pose: &ClipData, times: &[f32], blended_times: &[f32]) -> Result<InitOutput>;

        /// As `run_init`, with the time warp `init` comments out switched on
        /// (`CSederberg(m_Source, m_BlendedAnim, m_Result, ..)` after
        /// WarpAnimPose, then `fillNonFilteredTimeWarpQDisplayArray`): the
        /// thesis's 7.3 method. `result_euler` is the time-warped result.
        fn run_init_timewarp(
            walk: &ClipData,
            pose: &ClipData,
            times: &[f32],
            blended_times: &[f32],
        ) -> Result<InitOutput>;

        /// `run_sederberg`, then `eulerSumMorphed` (and `fillMorphedQDisplayArray`).
        fn run_sederberg_summed(a: &BankData, b: &BankData) -> Result<SumOutput>;

        /// Samples `clip` as init does (2..6 s at 15 Hz), then runs
        /// calculateLowPass and fillQSignalArray on it.
        fn run_filter(clip: &ClipData) -> Result<FilterOutput>;

        /// Runs one `CSederberg` grid: `down` is the first signal (`a`,
        /// `m_pDown`), `across` the second (`b`, `m_pAcross`).
        fn run_sederberg_grid(down: &[Point], across: &[Point]) -> Result<GridOutput>;

        /// Runs the `CSederberg(a, b, result, 2.0, 6.0)` constructor over
        /// every band, channel and bone, and returns `result`'s band passes
        /// (after `timeReassignment`). Fails where the original would read
        /// past its result (a path whose result is shorter than `a`).
        fn run_sederberg(a: &BankData, b: &BankData) -> Result<BankData>;

        /// `CWarping::convertToEuler` (reconstructed).
        fn convert_to_euler(q: RotKey) -> Euler3;

        /// `CWarping::convertToQuaternion`.
        fn convert_to_quaternion(e: Euler3) -> RotKey;
    }
}

pub use ffi::*;
