//! The library's size limits, in one place at the bottom of the stack so that
//! every stage (and the error messages) can name them without importing the
//! stage that enforces them. The C header repeats them as `PW_MAX_*`.

/// Most bones a clip or skeleton may have.
pub const MAX_BONES: usize = 4096;
/// Most keys one track may have (about 18 minutes of 60 Hz capture).
pub const MAX_KEYS_PER_TRACK: usize = 1 << 16;
/// Highest accepted sample rate, in Hz.
pub const MAX_SAMPLE_RATE: f32 = 1000.0;
/// Most samples one window may hold per bone.
pub const MAX_SAMPLES: usize = 1 << 20;
/// Most samples a bank may hold over all bones (bones x samples).
pub const MAX_BANK_SAMPLES: usize = 1 << 24;
/// Largest time-warp grid solved: target samples x source samples.
pub const MAX_GRID_NODES: usize = 1 << 22;
/// Most grid nodes one time warp of a whole character solves (every bone,
/// channel and, for the filtered case, band); what that costs in memory and
/// time is in docs/LIMITS.md.
pub const MAX_TIMEWARP_WORK: usize = 1 << 27;
/// The same for the legacy mode (`CSederberg`, whose arithmetic costs more a node).
pub const MAX_LEGACY_TIMEWARP_WORK: usize = 1 << 24;
/// Most keys (frames x bones) one export writes, BVH or glTF: about 620 MB
/// of BVH text, a 512 MiB glTF buffer.
pub const MAX_EXPORT_KEYS: usize = 1 << 24;
/// Most deltas a live layer in the Euler form builds: poses x window
/// samples x bones (each pose is a warp over the window).
pub const MAX_LAYER_WORK: usize = 1 << 22;
/// Most work a feet pass's build does: its samples of the walk (the walk's
/// length at the feet rate) x bones x (1 + the layer's poses, for
/// `Feet::with_footing`).
pub const MAX_FEET_WORK: usize = 1 << 25;
/// Most bone-samples times bands one filter bank holds (bones x samples x
/// bands); the memory that bounds is in docs/LIMITS.md.
pub const MAX_FILTER_WORK: usize = 1 << 24;
