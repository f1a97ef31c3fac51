//! The one error type every stage returns.

use std::fmt;

use crate::limits::MAX_SAMPLE_RATE;

/// Why a clip, skeleton, window, schedule or query was rejected.
///
/// Each variant names the offending bone, key or value so that the message
/// handed across the C ABI says what to fix.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A clip or skeleton with no bones at all.
    NoBones,
    /// A bone whose track has no rotation keys.
    EmptyTrack {
        /// The bone index.
        bone: usize,
    },
    /// Key times that do not strictly increase.
    UnsortedKeys {
        /// The bone index.
        bone: usize,
        /// The index of the first key whose time is not after the one before it.
        key: usize,
    },
    /// A key time before 0: clips start at time 0.
    NegativeKeyTime {
        /// The bone index.
        bone: usize,
        /// The key index.
        key: usize,
        /// The rejected time.
        time: f32,
    },
    /// A NaN or infinite number where a finite one is required.
    NonFinite {
        /// What held the value, e.g. `"bone 3 rotation key 2"` or `"sample rate"`.
        what: String,
    },
    /// A rotation key whose quaternion has zero (or denormal) length.
    ZeroQuaternion {
        /// The bone index.
        bone: usize,
        /// The key index.
        key: usize,
    },
    /// A rotation passed on its own (not a clip's key) of zero or denormal length.
    ZeroRotation {
        /// What held it, e.g. `"q"` or `"bone 3 rotation"`.
        what: String,
    },
    /// Two inputs that must describe the same skeleton have different bone counts.
    BoneCountMismatch {
        /// Bone count of the first input (the walk, or the skeleton).
        expected: usize,
        /// Bone count of the second input (the pose, or the clip).
        found: usize,
    },
    /// A sample rate that is not positive, or above [`MAX_SAMPLE_RATE`].
    InvalidSampleRate {
        /// The rejected rate in Hz.
        rate: f32,
    },
    /// A sampling window whose end is not after its start, or that starts before time 0.
    InvalidWindow {
        /// Window start in seconds.
        start: f32,
        /// Window end in seconds.
        end: f32,
    },
    /// Schedule times out of order or outside the sampling window.
    InvalidSchedule {
        /// What is wrong with it.
        reason: String,
    },
    /// A bone, channel or sample index past the end.
    IndexOutOfRange {
        /// What was indexed: `"bone"`, `"channel"`, `"sample"`.
        what: &'static str,
        /// The index asked for.
        index: usize,
        /// How many there are.
        len: usize,
    },
    /// A caller buffer shorter than the data it must hold.
    BufferTooSmall {
        /// Elements needed.
        needed: usize,
        /// Elements provided.
        provided: usize,
    },
    /// A size past the library's documented limits (bones, keys, samples).
    TooLarge {
        /// What is too large and the limit.
        what: String,
    },
    /// A skeleton whose parent indices do not describe a tree in order.
    InvalidHierarchy {
        /// The bone whose parent is invalid.
        bone: usize,
        /// Why.
        reason: String,
    },
    /// A name the library does not know (a built-in clip, a bone, an animation).
    UnknownName {
        /// The name asked for.
        name: String,
    },
    /// A file (or memory buffer) that could not be read as what it claims to be.
    Parse {
        /// The file name, or the name given for a memory buffer.
        file: String,
        /// Where: `"line 12"`, `"accessor 5"`, `"node 3"`.
        at: String,
        /// What was wrong there.
        message: String,
    },
    /// A file that could not be opened, read or written.
    Io {
        /// The path.
        file: String,
        /// The operating system's message.
        message: String,
    },
    /// A window with too few samples for what was asked (filtering needs 5).
    TooShort {
        /// Samples in the window.
        samples: usize,
        /// Samples needed.
        needed: usize,
    },
    /// A gain set whose length is not the number of bands.
    GainCount {
        /// The number of bands.
        expected: usize,
        /// The number of gains given.
        found: usize,
    },
    /// A weight or constant that is negative or out of its range.
    InvalidWeight {
        /// Which.
        what: String,
        /// The rejected value.
        value: f32,
    },
    /// Legacy mode only: input on which the original reads past the end of an
    /// array (undefined behaviour there), so it has no defined result.
    LegacyOutOfBounds {
        /// Where and what the original reads.
        what: String,
    },
    /// An array whose length is not the one its companion sets (weights per pose).
    CountMismatch {
        /// What was counted.
        what: &'static str,
        /// The length needed.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// Memory for data whose size the input sets could not be had.
    OutOfMemory {
        /// What was being allocated, and how many elements.
        what: String,
    },
    /// A name that cannot be used where it is going (a BVH joint name with a line break).
    InvalidName {
        /// The name.
        name: String,
        /// Why.
        reason: String,
    },
    /// Bones of one skeleton that have no bone of the same name in the other.
    UnmatchedBones {
        /// The bones with no match, by name.
        names: Vec<String>,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NoBones => write!(f, "no bones: a clip or skeleton needs at least one"),
            Error::EmptyTrack { bone } => write!(f, "bone {bone} has no rotation keys"),
            Error::UnsortedKeys { bone, key } => {
                write!(f, "bone {bone}: key {key} is not strictly after key {} (times must increase)", key - 1)
            }
            Error::NegativeKeyTime { bone, key, time } => {
                write!(f, "bone {bone}: key {key} has negative time {time} (clips start at 0)")
            }
            Error::NonFinite { what } => write!(f, "{what} is NaN or infinite"),
            Error::ZeroQuaternion { bone, key } => {
                write!(f, "bone {bone} rotation key {key} is a zero quaternion (no rotation can be made of it)")
            }
            Error::ZeroRotation { what } => {
                write!(f, "{what} is a zero quaternion (no rotation can be made of it)")
            }
            Error::BoneCountMismatch { expected, found } => {
                write!(f, "bone counts differ: {expected} against {found}")
            }
            Error::InvalidSampleRate { rate } => {
                write!(f, "sample rate {rate} Hz is outside [{:e}, {}] Hz", f32::MIN_POSITIVE, MAX_SAMPLE_RATE)
            }
            Error::InvalidWindow { start, end } => {
                write!(f, "window [{start}, {end}] s is invalid: it must start at or after 0 and end after it starts")
            }
            Error::InvalidSchedule { reason } => write!(f, "invalid blend schedule: {reason}"),
            Error::IndexOutOfRange { what, index, len } => {
                write!(f, "{what} index {index} is out of range (there are {len})")
            }
            Error::BufferTooSmall { needed, provided } => {
                write!(f, "output buffer holds {provided} elements but {needed} are needed")
            }
            Error::TooLarge { what } => write!(f, "too large: {what}"),
            Error::InvalidHierarchy { bone, reason } => {
                write!(f, "bone {bone} has an invalid parent: {reason}")
            }
            Error::UnknownName { name } => write!(f, "unknown name {name:?}"),
            Error::Parse { file, at, message } => write!(f, "{file}: {at}: {message}"),
            Error::Io { file, message } => write!(f, "{file}: {message}"),
            Error::TooShort { samples, needed } => write!(
                f,
                "the window has {samples} samples; filtering needs at least {needed} (a longer window or a higher rate)"
            ),
            Error::InvalidWeight { what, value } => write!(f, "{what} = {value} is out of range"),
            Error::GainCount { expected, found } => {
                write!(f, "{found} gains given for {expected} bands")
            }
            Error::LegacyOutOfBounds { what } => {
                write!(f, "legacy mode: no defined result, {what} (past the end of the array)")
            }
            Error::OutOfMemory { what } => write!(f, "out of memory: {what}"),
            Error::CountMismatch { what, expected, found } => write!(f, "{found} {what} given, {expected} needed"),
            Error::InvalidName { name, reason } => write!(f, "name {name:?} {reason}"),
            Error::UnmatchedBones { names } => write!(
                f,
                "{} bone(s) have no bone of the same name in the other skeleton: {}",
                names.len(),
                names.join(", ")
            ),
        }
    }
}

impl std::error::Error for Error {}

/// Shorthand for results whose error is [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// A vector with room for `n` elements, or [`Error::OutOfMemory`]: for
/// allocations whose size comes from input, so a large request is a status
/// the caller sees, never an abort of the host process.
pub fn try_vec<T>(n: usize, what: &str) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| Error::OutOfMemory { what: format!("{n} {what}") })?;
    Ok(v)
}

/// Checks that `value` is finite, naming it in the error otherwise.
pub fn finite(value: f32, what: impl FnOnce() -> String) -> Result<f32> {
    if value.is_finite() { Ok(value) } else { Err(Error::NonFinite { what: what() }) }
}
