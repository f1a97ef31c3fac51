//! posewarp's C ABI: opaque handles over the core crate [`posewarp`], mirroring
//! the original's roles. This crate builds the staticlib (installed as
//! `libposewarp.a`) and, through cbindgen, `include/posewarp.h`; it validates what C
//! passes, converts, calls the core and converts errors. It holds no logic of its
//! own and is the only place in the project with `unsafe`.
//!
//! | original | handle |
//! |---|---|
//! | `IAnimation` | [`pw_clip`](clip::pw_clip) |
//! | `CWarping` | [`pw_warping`](warping::pw_warping) |
//! | `CMorphData` | [`pw_morph_data`](morph::pw_morph_data) |
//! | the stick-man's bones | [`pw_skeleton`](skeleton::pw_skeleton) |
//!
//! Rules (after rustls-ffi): every fallible function returns a [`pw_status`];
//! results go to out-parameters, written only on success; a failing call sets
//! a thread-local message read with [`pw_last_error`]; every pointer is checked
//! for NULL; values that select something (sources, channels) come in as
//! integers and are checked; `*_free(NULL)` does nothing; every entry point
//! runs inside a panic boundary and reports a panic as [`pw_status::PW_PANIC`].
//!
//! Thread safety (the one rule; the header, `posewarp.hpp` and the port kit
//! repeat it): every handle but `pw_feet_context` is immutable once made, and
//! any number of threads may pass one handle to functions that take it
//! `const`, at once. A `pw_feet_context` is changed by the pass it is given
//! to: one thread at a time. Freeing a handle must not race with its use. The
//! last-error message is per thread. Every handle type is `Send + Sync`
//! (checked when this crate compiles).
#![allow(non_camel_case_types)]
#![warn(missing_docs)]
#![warn(clippy::undocumented_unsafe_blocks)]
// Entry points take raw pointers from C and check them; marking them `unsafe fn`
// would mean nothing to a C caller. The contract is in each function's docs.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char};
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};

use std::sync::OnceLock;

use glam::{Quat, Vec3};
use strum::{EnumIter, FromRepr, IntoEnumIterator};

use posewarp::error::Error;
use posewarp::euler::{Channel, Euler, try_to_euler, try_to_quat};
use posewarp::mode::Mode;
use posewarp::sample::SampleWindow;
use posewarp::schedule::Schedule;
use posewarp::timewarp::WorkParams;
use posewarp::warp::{Method, Source, WarpConfig};

pub mod clip;
pub mod feet;
pub mod gait;
pub mod io;
pub mod job;
pub mod layer;
pub mod morph;
pub mod skeleton;
pub mod timewarp;
pub mod warping;

// The thread-safety rule, held by the compiler: every handle may be sent to
// and shared between threads.
const _: () = {
    const fn shared<T: Send + Sync>() {}
    shared::<clip::pw_clip>();
    shared::<warping::pw_warping>();
    shared::<morph::pw_morph_data>();
    shared::<skeleton::pw_skeleton>();
    shared::<timewarp::pw_timewarp>();
    shared::<layer::pw_live_walk>();
    shared::<layer::pw_layer>();
    shared::<feet::pw_feet>();
    shared::<feet::pw_feet_context>();
    shared::<gait::pw_gait>();
    shared::<gait::pw_gait_context>();
};

/// Major version of the library; kept equal to `Cargo.toml` by a test.
pub const PW_VERSION_MAJOR: u32 = 0;
/// Minor version of the library.
pub const PW_VERSION_MINOR: u32 = 2;
/// Patch version of the library.
pub const PW_VERSION_PATCH: u32 = 0;

/// Most bones a clip or skeleton may have.
pub const PW_MAX_BONES: usize = 4096;
/// Most keys one track may have.
pub const PW_MAX_KEYS_PER_TRACK: usize = 65536;
/// Highest accepted sample rate, in Hz.
pub const PW_MAX_SAMPLE_RATE: f32 = 1000.0;
/// Most samples a window may hold per bone.
pub const PW_MAX_SAMPLES: usize = 1048576;
/// Most samples a bank may hold over all bones (bones x samples).
pub const PW_MAX_BANK_SAMPLES: usize = 16777216;
/// Most grid nodes one time warp of a whole character solves (all bones,
/// channels and bands); larger requests are `PW_TOO_LARGE` before any work.
pub const PW_MAX_TIMEWARP_WORK: usize = 134217728;
/// The same for the legacy mode, whose arithmetic is the original's (slower).
pub const PW_MAX_LEGACY_TIMEWARP_WORK: usize = 16777216;
/// Most bones x samples x bands one filter bank holds (the pass band,
/// smoothing, band signals, the equaliser); larger is `PW_TOO_LARGE`.
pub const PW_MAX_FILTER_WORK: usize = 16777216;
/// Most poses one live layer holds.
pub const PW_MAX_POSES: usize = 16;
/// Most legs one feet pass takes (`pw_feet_new`).
pub const PW_MAX_LEGS: usize = 4;
/// Most keys (frames x bones) one export writes, BVH or glTF.
pub const PW_MAX_EXPORT_KEYS: usize = 16777216;
/// Most deltas an Euler-form layer builds: poses x window samples x bones.
pub const PW_MAX_LAYER_WORK: usize = 4194304;
/// Most work a feet pass's build does: samples of the walk (its length at
/// the feet rate) x bones x (1 + the layer's poses for
/// [`pw_feet_new_for_layer`](crate::feet::pw_feet_new_for_layer)).
pub const PW_MAX_FEET_WORK: usize = 33554432;
/// Most nodes a glTF document may hold.
pub const PW_MAX_GLTF_NODES: usize = 1048576;

/// What a call did. Codes are never reused: new failures get new numbers.
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_status {
    /// Success; out-parameters were written.
    PW_OK = 0,
    /// A handle or pointer argument was NULL.
    PW_NULL_POINTER = 1,
    /// An argument is invalid in a way no other code names (an unknown enum
    /// value, a name that is not UTF-8, a negative key time).
    PW_INVALID_ARGUMENT = 2,
    /// A clip or skeleton with no bones.
    PW_NO_BONES = 3,
    /// A bone with no rotation keys.
    PW_EMPTY_TRACK = 4,
    /// Key times not strictly increasing (unsorted or duplicated).
    PW_UNSORTED_KEYS = 5,
    /// A NaN or infinite key, time or configuration value.
    PW_NON_FINITE = 6,
    /// A rotation key of zero length.
    PW_ZERO_QUATERNION = 7,
    /// Two inputs with different bone counts (walk and pose, skeleton and clip).
    PW_BONE_COUNT_MISMATCH = 8,
    /// A sample rate that is zero, negative, subnormal (under 1.2e-38) or above 1 kHz.
    PW_INVALID_SAMPLE_RATE = 9,
    /// A sampling window whose end is not after its start, or that starts before 0.
    PW_INVALID_WINDOW = 10,
    /// Schedule times out of order or outside the window.
    PW_INVALID_SCHEDULE = 11,
    /// A bone, channel or sample index out of range.
    PW_INDEX_OUT_OF_RANGE = 12,
    /// An output buffer shorter than the data.
    PW_BUFFER_TOO_SMALL = 13,
    /// A size past the documented limits (bones, keys, samples).
    PW_TOO_LARGE = 14,
    /// A skeleton whose parents do not come before their children, or with
    /// empty or duplicate names.
    PW_INVALID_HIERARCHY = 15,
    /// A name the library does not know.
    PW_UNKNOWN_NAME = 16,
    /// The library panicked; this is a bug, please report it with the message.
    PW_PANIC = 17,
    /// A file or buffer that is not valid BVH or glTF; the message names the
    /// file and the line, node or accessor.
    PW_PARSE_ERROR = 18,
    /// A file that could not be opened, read or written.
    PW_IO_ERROR = 19,
    /// Bones of one skeleton with no bone of the same name in the other; the
    /// message lists them.
    PW_UNMATCHED_BONES = 20,
    /// A window too short for what was asked (filtering needs 5 samples).
    PW_WINDOW_TOO_SHORT = 21,
    /// A gain set whose length is not the number of bands.
    PW_GAIN_COUNT_MISMATCH = 22,
    /// A weight or constant that is negative or out of its range.
    PW_INVALID_WEIGHT = 23,
    /// Legacy mode: input on which the original reads past an array, so it has no defined result.
    PW_LEGACY_OUT_OF_BOUNDS = 24,
    /// Memory for data the input sizes could not be had: the call failed
    /// cleanly and the process goes on (nothing aborts on allocation).
    PW_OUT_OF_MEMORY = 25,
    /// An array whose length is not the one its companion sets (one weight
    /// per pose, one bone weight per pose and bone).
    PW_COUNT_MISMATCH = 26,
}

/// Which motion a warping query reads (pass as `uint32_t`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_source {
    /// The walk as sampled over the window (`CWarping::getRotation`).
    PW_SOURCE_SAMPLED = 0,
    /// The warped walk over the window (`get1PassRotation`).
    PW_SOURCE_WARPED = 1,
    /// Walk -> warp -> walk by the schedule (`getBlendedWarpRotation`).
    PW_SOURCE_BLENDED = 2,
    /// The sampled walk's bands, scaled by the band gains and summed
    /// (`getPassBandRotation`; see `pw_warping_with_band_gains`).
    PW_SOURCE_PASS_BAND = 3,
}

/// Which Euler channel a signal query reads (pass as `uint32_t`); the
/// original's `EULER { x, y, z }` order.
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_channel {
    /// x: pitch.
    PW_CHANNEL_PITCH = 0,
    /// y: heading.
    PW_CHANNEL_HEADING = 1,
    /// z: bank.
    PW_CHANNEL_BANK = 2,
}

/// Which bank of a warping to copy out with [`pw_warping_morph_data`](warping::pw_warping_morph_data).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_morph_role {
    /// The sampled walk (`m_Source`).
    PW_MORPH_SOURCE = 0,
    /// The warped result (`m_Result`).
    PW_MORPH_RESULT = 1,
}

/// How a layer's poses shift the walk (pass as `uint32_t`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_layer_form {
    /// Thesis 7.4: the Euler signals shifted (the default).
    PW_FORM_EULER = 0,
    /// Thesis 7.5: one quaternion delta per bone, `ref^-1 * pose`.
    PW_FORM_QUATERNION = 1,
}

/// How a schedule's ramps rise and fall (pass as `uint32_t`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_ramp {
    /// Straight lines (the thesis's; the default).
    PW_RAMP_LINEAR = 0,
    /// Smoothstep: C1, no kink where a ramp starts or ends.
    PW_RAMP_SMOOTH = 1,
}

/// A rotation quaternion, `w` last (glam's and most engines' order).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_quat {
    /// i component.
    pub x: f32,
    /// j component.
    pub y: f32,
    /// k component.
    pub z: f32,
    /// Real component.
    pub w: f32,
}

/// A 3-vector.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_vec3 {
    /// x.
    pub x: f32,
    /// y (up, in the built-in stick-man).
    pub y: f32,
    /// z (forward, in the built-in stick-man).
    pub z: f32,
}

/// Heading, pitch and bank in radians (the original's `EULER`: x pitch, y heading, z bank).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_euler {
    /// Rotation about x.
    pub pitch: f32,
    /// Rotation about y.
    pub heading: f32,
    /// Rotation about z.
    pub bank: f32,
}

/// Where and how often a clip is sampled.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_sample_window {
    /// First sample time in seconds, at or after 0 (default 2.0).
    pub start: f32,
    /// Last sample time in seconds, after `start` (default 6.0).
    pub end: f32,
    /// Samples per second, in [1.2e-38, 1000] (default 15).
    pub rate: f32,
}

/// When the warp blends in and out, in seconds (`getBlendedWarp`'s times).
/// Must satisfy `window.start <= walk1 <= blend1 <= warp <= blend2 <= window.end`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_schedule {
    /// Ramp in starts (default 2.0).
    pub walk1: f32,
    /// Ramp in ends; full warp (default 3.5).
    pub blend1: f32,
    /// Ramp out starts (default 4.5).
    pub warp: f32,
    /// Ramp out ends; walk again (default 6.0).
    pub blend2: f32,
}

/// Everything that shapes a warp. Start from [`pw_warp_config_default`].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_warp_config {
    /// The sampling window and rate.
    pub window: pw_sample_window,
    /// The blend schedule.
    pub schedule: pw_schedule,
    /// Low-pass the warped signal before converting it back
    /// (`calculateResultLowPass`): 0 off, k > 0 low pass k, below the band count.
    pub smoothing: u32,
    /// A `pw_method`: 7.4's shift (0, default) or 7.3's time warp then shift (1).
    pub method: u32,
    /// The time warp's work terms, read by `PW_METHOD_TIMEWARP_SHIFT` and checked
    /// whatever the method (a NaN here is `PW_NON_FINITE` even with the shift).
    pub timewarp: pw_timewarp_params,
}

/// How a warp brings the walk to the pose (pass as `uint32_t`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_method {
    /// Thesis 7.4: shift the walk to oscillate about the pose (default).
    PW_METHOD_SHIFT = 0,
    /// Thesis 7.3: time warp the walk against the pose, then shift (`getMorphedRotation`).
    PW_METHOD_TIMEWARP_SHIFT = 1,
}

/// The time warp's work terms (Sederberg and Greenwood; thesis 6.5.3, eq. 6.6).
/// Start from [`pw_timewarp_params_default`]: bend 5, stretch 1, k_b 0.5, e_b 1, k_s 1, e_s 1, c_s 0.5.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct pw_timewarp_params {
    /// Weight of the bending term.
    pub bend_weight: f32,
    /// Weight of the stretching term.
    pub stretch_weight: f32,
    /// Bending stiffness.
    pub kb: f32,
    /// Bending elasticity.
    pub eb: f32,
    /// Stretching stiffness.
    pub ks: f32,
    /// Stretching elasticity.
    pub es: f32,
    /// Zero-length segment penalty, in [0, 1].
    pub cs: f32,
}

impl From<WorkParams> for pw_timewarp_params {
    fn from(p: WorkParams) -> Self {
        pw_timewarp_params {
            bend_weight: p.bend_weight,
            stretch_weight: p.stretch_weight,
            kb: p.kb,
            eb: p.eb,
            ks: p.ks,
            es: p.es,
            cs: p.cs,
        }
    }
}
impl From<pw_timewarp_params> for WorkParams {
    fn from(p: pw_timewarp_params) -> Self {
        WorkParams {
            bend_weight: p.bend_weight,
            stretch_weight: p.stretch_weight,
            kb: p.kb,
            eb: p.eb,
            ks: p.ks,
            es: p.es,
            cs: p.cs,
        }
    }
}

/// The original's time-warp weights.
#[unsafe(no_mangle)]
pub extern "C" fn pw_timewarp_params_default() -> pw_timewarp_params {
    WorkParams::default().into()
}

/// Clean or legacy arithmetic (pass as `uint32_t`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, FromRepr, EnumIter)]
pub enum pw_mode {
    /// The clean behaviour (default).
    PW_MODE_CLEAN = 0,
    /// The thesis listing's behaviour where it differs.
    PW_MODE_LEGACY = 1,
}

impl From<Quat> for pw_quat {
    fn from(q: Quat) -> Self {
        pw_quat { x: q.x, y: q.y, z: q.z, w: q.w }
    }
}
impl From<pw_quat> for Quat {
    fn from(q: pw_quat) -> Self {
        Quat::from_xyzw(q.x, q.y, q.z, q.w)
    }
}
impl From<Vec3> for pw_vec3 {
    fn from(v: Vec3) -> Self {
        pw_vec3 { x: v.x, y: v.y, z: v.z }
    }
}
impl From<pw_vec3> for Vec3 {
    fn from(v: pw_vec3) -> Self {
        Vec3::new(v.x, v.y, v.z)
    }
}
impl From<Euler> for pw_euler {
    fn from(e: Euler) -> Self {
        pw_euler { pitch: e.pitch, heading: e.heading, bank: e.bank }
    }
}
impl From<SampleWindow> for pw_sample_window {
    fn from(w: SampleWindow) -> Self {
        pw_sample_window { start: w.start, end: w.end, rate: w.rate }
    }
}
impl From<pw_sample_window> for SampleWindow {
    fn from(w: pw_sample_window) -> Self {
        SampleWindow { start: w.start, end: w.end, rate: w.rate }
    }
}
impl From<pw_schedule> for Schedule {
    fn from(s: pw_schedule) -> Self {
        Schedule { walk1: s.walk1, blend1: s.blend1, warp: s.warp, blend2: s.blend2 }
    }
}

impl From<WarpConfig> for pw_warp_config {
    fn from(c: WarpConfig) -> Self {
        let s = c.schedule;
        pw_warp_config {
            window: c.window.into(),
            schedule: pw_schedule { walk1: s.walk1, blend1: s.blend1, warp: s.warp, blend2: s.blend2 },
            smoothing: c.smoothing,
            method: c.method as u32,
            timewarp: c.timewarp.into(),
        }
    }
}

/// An enum C passes as `uint32_t`: one definition (the `#[repr(u32)]`
/// enum, which cbindgen writes into the header), from which the checked
/// decoding and the names in messages come.
pub trait CEnum: Sized + Copy + fmt::Debug + IntoEnumIterator {
    /// The C type's name, for messages.
    const C_NAME: &'static str;
    /// The value with code `v`, if there is one.
    fn from_code(v: u32) -> Option<Self>;
    /// The value's code.
    fn code(self) -> u32;
}

macro_rules! c_enum {
    ($($t:ident),*) => {$(
        impl CEnum for $t {
            const C_NAME: &'static str = stringify!($t);
            fn from_code(v: u32) -> Option<Self> {
                Self::from_repr(v)
            }
            fn code(self) -> u32 {
                self as u32
            }
        }
    )*};
}
c_enum!(pw_status, pw_source, pw_channel, pw_method, pw_mode, pw_morph_role, pw_layer_form, pw_ramp);

/// Decodes a selector C passed as an integer, naming the valid values when it is none of them.
pub(crate) fn decode<E: CEnum>(what: &str, v: u32) -> FfiResult<E> {
    E::from_code(v).ok_or_else(|| {
        let valid: Vec<String> = E::iter().map(|e| format!("{e:?} = {}", e.code())).collect();
        FfiError::Invalid(format!("{what} {v} is not a {} ({})", E::C_NAME, valid.join(", ")))
    })
}

impl From<pw_mode> for Mode {
    fn from(m: pw_mode) -> Mode {
        match m {
            pw_mode::PW_MODE_CLEAN => Mode::Clean,
            pw_mode::PW_MODE_LEGACY => Mode::Legacy,
        }
    }
}

impl From<pw_method> for Method {
    fn from(m: pw_method) -> Method {
        match m {
            pw_method::PW_METHOD_SHIFT => Method::Shift,
            pw_method::PW_METHOD_TIMEWARP_SHIFT => Method::TimeWarpThenShift,
        }
    }
}

impl From<pw_channel> for Channel {
    fn from(c: pw_channel) -> Channel {
        match c {
            pw_channel::PW_CHANNEL_PITCH => Channel::Pitch,
            pw_channel::PW_CHANNEL_HEADING => Channel::Heading,
            pw_channel::PW_CHANNEL_BANK => Channel::Bank,
        }
    }
}

impl From<pw_source> for Source {
    fn from(s: pw_source) -> Source {
        match s {
            pw_source::PW_SOURCE_SAMPLED => Source::Sampled,
            pw_source::PW_SOURCE_WARPED => Source::Warped,
            pw_source::PW_SOURCE_BLENDED => Source::Blended,
            pw_source::PW_SOURCE_PASS_BAND => Source::PassBand,
        }
    }
}

pub(crate) fn mode(v: u32) -> FfiResult<Mode> {
    decode::<pw_mode>("mode", v).map(Mode::from)
}

pub(crate) fn source(v: u32) -> FfiResult<Source> {
    decode::<pw_source>("source", v).map(Source::from)
}

/// A C configuration as a Rust one, checking its enum fields.
pub(crate) fn config_from(c: pw_warp_config) -> FfiResult<WarpConfig> {
    let s = c.schedule;
    Ok(WarpConfig {
        window: c.window.into(),
        schedule: s.into(),
        smoothing: c.smoothing,
        method: decode::<pw_method>("method", c.method)?.into(),
        timewarp: c.timewarp.into(),
    })
}

/// Why an FFI call failed: a core error, or something only the C side can get wrong.
#[derive(Debug)]
pub(crate) enum FfiError {
    Null(&'static str),
    Invalid(String),
    Core(Error),
}

impl From<Error> for FfiError {
    fn from(e: Error) -> Self {
        FfiError::Core(e)
    }
}

pub(crate) type FfiResult<T> = Result<T, FfiError>;

impl FfiError {
    fn status(&self) -> pw_status {
        use pw_status::*;
        match self {
            FfiError::Null(_) => PW_NULL_POINTER,
            FfiError::Invalid(_) => PW_INVALID_ARGUMENT,
            FfiError::Core(e) => match e {
                Error::NoBones => PW_NO_BONES,
                Error::EmptyTrack { .. } => PW_EMPTY_TRACK,
                Error::UnsortedKeys { .. } => PW_UNSORTED_KEYS,
                Error::NegativeKeyTime { .. } => PW_INVALID_ARGUMENT,
                Error::NonFinite { .. } => PW_NON_FINITE,
                Error::ZeroQuaternion { .. } | Error::ZeroRotation { .. } => PW_ZERO_QUATERNION,
                Error::BoneCountMismatch { .. } => PW_BONE_COUNT_MISMATCH,
                Error::InvalidSampleRate { .. } => PW_INVALID_SAMPLE_RATE,
                Error::InvalidWindow { .. } => PW_INVALID_WINDOW,
                Error::InvalidSchedule { .. } => PW_INVALID_SCHEDULE,
                Error::IndexOutOfRange { .. } => PW_INDEX_OUT_OF_RANGE,
                Error::BufferTooSmall { .. } => PW_BUFFER_TOO_SMALL,
                Error::TooLarge { .. } => PW_TOO_LARGE,
                Error::InvalidHierarchy { .. } => PW_INVALID_HIERARCHY,
                Error::UnknownName { .. } => PW_UNKNOWN_NAME,
                Error::Parse { .. } => PW_PARSE_ERROR,
                Error::Io { .. } => PW_IO_ERROR,
                Error::UnmatchedBones { .. } => PW_UNMATCHED_BONES,
                Error::TooShort { .. } => PW_WINDOW_TOO_SHORT,
                Error::GainCount { .. } => PW_GAIN_COUNT_MISMATCH,
                Error::InvalidWeight { .. } => PW_INVALID_WEIGHT,
                Error::LegacyOutOfBounds { .. } => PW_LEGACY_OUT_OF_BOUNDS,
                Error::OutOfMemory { .. } => PW_OUT_OF_MEMORY,
                Error::CountMismatch { .. } => PW_COUNT_MISMATCH,
                Error::InvalidName { .. } => PW_INVALID_ARGUMENT,
            },
        }
    }

    fn message(&self) -> String {
        match self {
            FfiError::Null(what) => format!("{what} is NULL"),
            FfiError::Invalid(m) => m.clone(),
            FfiError::Core(e) => e.to_string(),
        }
    }
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_last_error(function: &str, message: &str) {
    let text = format!("{function}: {message}").replace('\0', " ");
    let c = CString::new(text).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = c);
}

/// The body of every fallible entry point: runs the closure inside the panic
/// boundary and turns its result into a status and, on failure, the thread's
/// last-error message, prefixed with the entry point's own name (taken from
/// the enclosing function, so no name is typed by hand).
macro_rules! entry {
    ($body:expr) => {{
        fn here() {}
        $crate::guard(here, $body)
    }};
}
pub(crate) use entry;

/// The name of the function enclosing the fn item `N` that [`entry!`] declares
/// (`posewarp_ffi::clip::pw_clip_new::here` -> `pw_clip_new`).
fn entry_name<N>() -> &'static str {
    let path = std::any::type_name::<N>();
    let path = path.strip_suffix("::here").unwrap_or(path);
    path.rsplit("::").next().unwrap_or(path)
}

/// [`entry!`]'s boundary: `N` names the entry point, read only on failure.
pub(crate) fn guard<N>(_here: N, f: impl FnOnce() -> FfiResult<()>) -> pw_status {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => pw_status::PW_OK,
        Ok(Err(e)) => {
            set_last_error(entry_name::<N>(), &e.message());
            e.status()
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            set_last_error(entry_name::<N>(), &format!("internal panic: {what}"));
            pw_status::PW_PANIC
        }
    }
}

/// A C handle: an opaque struct owning one core value (after rustls-ffi's
/// castable handles). Made with [`Castable::into_raw`], read with [`borrow`],
/// freed with [`free_handle`]; every handle type goes through these three.
pub(crate) trait Castable: Sized {
    /// The core value the handle owns.
    type Inner;
    /// Wraps a core value.
    fn from_inner(inner: Self::Inner) -> Self;
    /// The core value.
    fn inner(&self) -> &Self::Inner;
    /// The core value, to change (only handles the API lets a call change).
    fn inner_mut(&mut self) -> &mut Self::Inner;
    /// Moves `inner` into a new handle for the caller to free.
    fn into_raw(inner: Self::Inner) -> *mut Self {
        Box::into_raw(Box::new(Self::from_inner(inner)))
    }
}

/// Implements [`Castable`] for handle structs of one field, `inner`.
macro_rules! castable {
    ($($handle:ident => $inner:ty),* $(,)?) => {$(
        impl $crate::Castable for $handle {
            type Inner = $inner;
            fn from_inner(inner: $inner) -> Self {
                $handle { inner }
            }
            fn inner(&self) -> &$inner {
                &self.inner
            }
            fn inner_mut(&mut self) -> &mut $inner {
                &mut self.inner
            }
        }
    )*};
}
pub(crate) use castable;

/// The core value behind a handle, or `PW_NULL_POINTER` naming `what`.
pub(crate) fn borrow<'a, H: Castable + 'a>(p: *const H, what: &'static str) -> FfiResult<&'a H::Inner> {
    borrow_handle(p, what).map(Castable::inner)
}

/// The core value behind a handle the call may change (a per-thread
/// context), or `PW_NULL_POINTER` naming `what`.
pub(crate) fn borrow_mut<'a, H: Castable + 'a>(p: *mut H, what: &'static str) -> FfiResult<&'a mut H::Inner> {
    // SAFETY: as in `borrow_handle`; by the API's contract no other call uses
    // this handle during the call (a context belongs to one thread at a time).
    unsafe { p.as_mut() }.map(Castable::inner_mut).ok_or(FfiError::Null(what))
}

/// The handle itself (for handles that keep C-side data beside the core value).
pub(crate) fn borrow_handle<'a, H: Castable + 'a>(p: *const H, what: &'static str) -> FfiResult<&'a H> {
    // SAFETY: a non-NULL handle pointer is, by the API's contract, one this
    // library returned (`Castable::into_raw`) and that has not been freed; it is only read.
    unsafe { p.as_ref() }.ok_or(FfiError::Null(what))
}

/// Frees a handle made by [`Castable::into_raw`]; NULL is a no-op. Never unwinds into C.
pub(crate) fn free_handle<H: Castable>(p: *mut H) {
    if !p.is_null() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: non-NULL handles passed to `*_free` were made by
            // `into_raw` (Box::into_raw) and are freed once, by the API's contract.
            drop(unsafe { Box::from_raw(p) });
        }));
    }
}

/// Copies a plain input struct the caller passed by pointer, or `PW_NULL_POINTER`.
pub(crate) fn read<T: Copy>(p: *const T, what: &'static str) -> FfiResult<T> {
    // SAFETY: a non-NULL pointer to an input struct points, by the API's
    // contract, to an initialised `T` valid for the call; `T` is plain old data.
    unsafe { p.as_ref() }.copied().ok_or(FfiError::Null(what))
}

/// Checks an out-pointer is non-NULL; write through it with [`write_out`] on success.
pub(crate) fn out_ptr<T>(p: *mut T, what: &'static str) -> FfiResult<*mut T> {
    if p.is_null() { Err(FfiError::Null(what)) } else { Ok(p) }
}

/// Writes a result to an out-pointer already checked by [`out_ptr`].
pub(crate) fn write_out<T>(p: *mut T, value: T) {
    // SAFETY: `p` was checked non-NULL by `out_ptr`; the caller provides
    // memory for one `T` (the API's contract). `write` does not read or drop
    // the old contents, which may be uninitialised.
    unsafe { p.write(value) }
}

/// Borrows `len` elements at `p` as a slice; `len == 0` needs no pointer.
pub(crate) fn slice<'a, T>(p: *const T, len: usize, what: &'static str) -> FfiResult<&'a [T]> {
    if len == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FfiError::Null(what));
    }
    if len.checked_mul(std::mem::size_of::<T>()).is_none_or(|b| b > isize::MAX as usize) {
        return Err(FfiError::Core(Error::TooLarge { what: format!("{what}: {len} elements") }));
    }
    // SAFETY: `p` is non-NULL and, by the API's contract, points to `len`
    // initialised elements that stay valid and unmodified during the call;
    // the byte size was checked to fit `isize`.
    Ok(unsafe { std::slice::from_raw_parts(p, len) })
}

/// Borrows `len` writable elements at `p`; `len == 0` needs no pointer.
pub(crate) fn slice_mut<'a, T>(p: *mut T, len: usize, what: &'static str) -> FfiResult<&'a mut [T]> {
    if len == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FfiError::Null(what));
    }
    if len.checked_mul(std::mem::size_of::<T>()).is_none_or(|b| b > isize::MAX as usize) {
        return Err(FfiError::Core(Error::TooLarge { what: format!("{what}: {len} elements") }));
    }
    // SAFETY: `p` is non-NULL and, by the API's contract, points to `len`
    // elements the caller lets us write, not aliased during the call; every
    // element type used here is plain old data, so any bit pattern the caller
    // left there is a valid value.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, len) })
}

/// The one pattern for output whose length the caller may not know (lists,
/// signals, names): `out` holds `count` elements and `needed` gets the
/// length. `out` NULL with `count` 0 asks the length only; a `count` short of
/// it is `PW_BUFFER_TOO_SMALL`, with nothing written.
pub(crate) fn list_out<T>(
    items: impl ExactSizeIterator<Item = T>,
    out: *mut T,
    count: usize,
    needed: *mut usize,
) -> FfiResult<()> {
    let needed = out_ptr(needed, "needed")?;
    let n = items.len();
    if !(out.is_null() && count == 0) {
        if count < n {
            return Err(Error::BufferTooSmall { needed: n, provided: count }.into());
        }
        for (o, v) in slice_mut(out, n, "out")?.iter_mut().zip(items) {
            *o = v;
        }
    }
    write_out(needed, n);
    Ok(())
}

/// A string by the same pattern as [`list_out`]: its bytes and a NUL, so
/// `needed` counts the NUL (a buffer of `needed` bytes holds it).
pub(crate) fn str_out(s: &str, buf: *mut c_char, len: usize, needed: *mut usize) -> FfiResult<()> {
    let bytes = s.as_bytes();
    let with_nul = (0..bytes.len() + 1).map(|i| bytes.get(i).map_or(0, |&b| b as c_char));
    list_out(with_nul, buf, len, needed)
}

/// The window at `p`, or the original's default (15 Hz over 2.0 .. 6.0 s) for NULL.
pub(crate) fn window_or_default(p: *const pw_sample_window) -> FfiResult<SampleWindow> {
    if p.is_null() { Ok(SampleWindow::default()) } else { Ok(read(p, "window")?.into()) }
}

/// Reads a NUL-terminated UTF-8 string.
pub(crate) fn c_str<'a>(p: *const c_char, what: &'static str) -> FfiResult<&'a str> {
    if p.is_null() {
        return Err(FfiError::Null(what));
    }
    // SAFETY: `p` is non-NULL and, by the API's contract, a NUL-terminated
    // string valid for the call.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str().map_err(|_| FfiError::Invalid(format!("{what} is not valid UTF-8")))
}

pub(crate) fn channel(c: u32) -> FfiResult<Channel> {
    decode::<pw_channel>("channel", c).map(Channel::from)
}

/// The library version, `"MAJOR.MINOR.PATCH"`; a static string, never freed.
#[unsafe(no_mangle)]
pub extern "C" fn pw_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// The name of a status code (`"PW_OK"`, ...), or `"PW_UNKNOWN_STATUS"`; a static string.
#[unsafe(no_mangle)]
pub extern "C" fn pw_status_name(status: u32) -> *const c_char {
    static NAMES: OnceLock<Vec<(u32, CString)>> = OnceLock::new();
    const UNKNOWN: &CStr = c"PW_UNKNOWN_STATUS";
    catch_unwind(|| {
        let names = NAMES.get_or_init(|| {
            pw_status::iter().filter_map(|s| CString::new(format!("{s:?}")).ok().map(|n| (s.code(), n))).collect()
        });
        names.iter().find(|(code, _)| *code == status).map_or(UNKNOWN.as_ptr(), |(_, n)| n.as_ptr())
    })
    .unwrap_or(UNKNOWN.as_ptr())
}

/// Copies this thread's last error message into `buf` (NUL-terminated,
/// truncated to `len - 1` bytes) and returns the message's full length in
/// bytes, not counting the NUL. `buf` may be NULL when `len` is 0, to ask the
/// length. The message is set by a failing call and kept until the next one
/// fails: successful calls leave it alone, so read it right after the status
/// says a call failed (a `PW_OK` does not clear it). Empty before any failure.
#[unsafe(no_mangle)]
pub extern "C" fn pw_last_error(buf: *mut c_char, len: usize) -> usize {
    catch_unwind(|| {
        LAST_ERROR.with(|e| {
            let e = e.borrow();
            let bytes = e.as_bytes();
            if !buf.is_null() && len > 0 {
                let n = bytes.len().min(len - 1);
                // SAFETY: `buf` is non-NULL and the caller provides `len`
                // writable bytes; we write `n + 1 <= len` of them.
                unsafe {
                    std::ptr::copy_nonoverlapping(bytes.as_ptr().cast::<c_char>(), buf, n);
                    *buf.add(n) = 0;
                }
            }
            bytes.len()
        })
    })
    .unwrap_or(0)
}

/// The library's Euler angles of rotation `q` (need not be unit length):
/// `q = Ry(heading) * Rx(pitch) * Rz(bank)` (the listing's order: heading
/// about y, then pitch about x, then bank about z, each in the frame the last
/// left), heading and bank in [-pi, pi], pitch in [-pi/2, pi/2]. In gimbal lock
/// (|sin pitch| within 1e-12 of 1) heading and bank turn about one axis: bank is
/// 0 and heading takes the whole turn. This is the conversion the warp's
/// signals use (before they are made continuous sample to sample).
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`, `PW_ZERO_QUATERNION`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_euler_from_quat(q: pw_quat, out: *mut pw_euler) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        write_out(out, try_to_euler(q.into(), "q")?.into());
        Ok(())
    })
}

/// The unit quaternion `Ry(heading) * Rx(pitch) * Rz(bank)` of `e` (the
/// listing's `convertToQuaternion`; see [`pw_euler_from_quat`]).
///
/// Errors: `PW_NULL_POINTER`, `PW_NON_FINITE`.
#[unsafe(no_mangle)]
pub extern "C" fn pw_quat_from_euler(e: pw_euler, out: *mut pw_quat) -> pw_status {
    entry!(|| {
        let out = out_ptr(out, "out")?;
        write_out(out, try_to_quat(Euler { pitch: e.pitch, heading: e.heading, bank: e.bank }, "e")?.into());
        Ok(())
    })
}

/// The original's configuration: 15 Hz over 2.0 .. 6.0 s, schedule (2.0, 3.5, 4.5, 6.0).
#[unsafe(no_mangle)]
pub extern "C" fn pw_warp_config_default() -> pw_warp_config {
    WarpConfig::default().into()
}

/// The original's sampling window: 15 Hz over 2.0 .. 6.0 s (61 samples).
#[unsafe(no_mangle)]
pub extern "C" fn pw_sample_window_default() -> pw_sample_window {
    SampleWindow::default().into()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pw_test() -> pw_status {
        entry!(|| panic!("boom"))
    }

    #[test]
    fn a_panic_becomes_a_status_and_a_message() {
        let s = pw_test();
        assert_eq!(s, pw_status::PW_PANIC);
        let mut buf = [0 as c_char; 64];
        let n = pw_last_error(buf.as_mut_ptr(), buf.len());
        // SAFETY: pw_last_error NUL-terminated the buffer.
        let msg = unsafe { CStr::from_ptr(buf.as_ptr()) }.to_str().unwrap();
        assert_eq!(msg, "pw_test: internal panic: boom");
        assert_eq!(n, msg.len());
        let mut tiny = [0 as c_char; 4];
        assert_eq!(pw_last_error(tiny.as_mut_ptr(), 4), msg.len());
        // SAFETY: as above.
        let short = unsafe { CStr::from_ptr(tiny.as_ptr()) };
        assert_eq!(short.to_str().unwrap(), "pw_");
    }

    #[test]
    fn limits_in_the_header_are_the_core_limits() {
        use posewarp::feet::MAX_LEGS;
        use posewarp::layer::MAX_POSES as MAX_POSES_CORE;
        use posewarp::limits::*;
        assert_eq!(PW_MAX_BONES, MAX_BONES);
        assert_eq!(PW_MAX_KEYS_PER_TRACK, MAX_KEYS_PER_TRACK);
        assert_eq!(PW_MAX_SAMPLE_RATE, MAX_SAMPLE_RATE);
        assert_eq!(PW_MAX_SAMPLES, MAX_SAMPLES);
        assert_eq!(PW_MAX_BANK_SAMPLES, MAX_BANK_SAMPLES);
        assert_eq!(PW_MAX_TIMEWARP_WORK, MAX_TIMEWARP_WORK);
        assert_eq!(PW_MAX_LEGACY_TIMEWARP_WORK, MAX_LEGACY_TIMEWARP_WORK);
        assert_eq!(PW_MAX_FILTER_WORK, MAX_FILTER_WORK);
        assert_eq!(PW_MAX_POSES, MAX_POSES_CORE);
        assert_eq!(PW_MAX_LEGS, MAX_LEGS);
        assert_eq!(PW_MAX_EXPORT_KEYS, MAX_EXPORT_KEYS);
        assert_eq!(PW_MAX_LAYER_WORK, MAX_LAYER_WORK);
        assert_eq!(PW_MAX_FEET_WORK, MAX_FEET_WORK);
        #[cfg(feature = "io")]
        {
            use posewarp::io::gltf::MAX_NODES;
            assert_eq!(PW_MAX_GLTF_NODES, MAX_NODES);
        }
    }

    #[test]
    fn every_status_has_its_own_name() {
        let mut seen = std::collections::HashSet::new();
        for s in pw_status::iter() {
            // SAFETY: pw_status_name returns a static NUL-terminated string.
            let n = unsafe { CStr::from_ptr(pw_status_name(s.code())) }.to_str().unwrap();
            assert_eq!(n, format!("{s:?}"));
            assert!(seen.insert(n));
        }
        assert_eq!(seen.len(), pw_status::PW_COUNT_MISMATCH as usize + 1, "codes are dense from 0");
        // SAFETY: as above.
        let n = unsafe { CStr::from_ptr(pw_status_name(99)) }.to_str().unwrap();
        assert_eq!(n, "PW_UNKNOWN_STATUS");
    }
}
