//! Clean or legacy arithmetic: where the original's numbers differ from the
//! clean implementation, the legacy mode reproduces the original.

/// Which arithmetic a stage uses where the thesis's listing and the clean
/// implementation differ. Clean is the default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
#[repr(u32)]
pub enum Mode {
    /// The clean behaviour.
    #[default]
    Clean = 0,
    /// The listing's behaviour, for porting and differential tests.
    Legacy = 1,
}

impl Mode {
    /// The mode with integer value `v` (0 clean, 1 legacy).
    pub fn from_u32(v: u32) -> Option<Mode> {
        match v {
            0 => Some(Mode::Clean),
            1 => Some(Mode::Legacy),
            _ => None,
        }
    }

    /// Whether quaternion output negates a sample whose dot product with the
    /// previous one is below 1 (the listing's `fillQSignalArray`, which flips
    /// nearly every sample) instead of below 0.
    pub fn legacy_sign_flips(self) -> bool {
        self == Mode::Legacy
    }
}
