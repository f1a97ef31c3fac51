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

    /// The signs of low passes (and their sums) back as quaternions: the
    /// listing's `fillQSignalArray` flips (a sample whose dot product with
    /// the one before is below 1, nearly every one) in legacy mode,
    /// continuous (below 0) in the clean one.
    pub fn low_pass_signs(self) -> Signs {
        if self == Mode::Legacy { Signs::FillQSignal } else { Signs::Continuous }
    }
}

/// The signs Euler signals take back as quaternions (`Signals::to_bank` in the euler stage).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signs {
    /// Each negated where needed so neighbours satisfy `dot >= 0`.
    Continuous,
    /// Each negated where its dot with the one before is below 1, as the
    /// listing's `fillQSignalArray` does (nearly every one).
    FillQSignal,
    /// As the conversion gives them, as the listing's
    /// `calculateResultLowPass` and `fillNonFilteredTimeWarpQDisplayArray` leave them.
    AsConverted,
}
