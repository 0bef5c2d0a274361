//! The two designs, nominal and robust: which weights, names and plot files each uses.

use robust_design::coarse::Weights;
use std::path::{Path, PathBuf};

/// The two designs: which plant, weights and names each uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Variant {
    /// Thesis 5-4-9: (5-21), W_e (5-59), one H-infinity synthesis.
    Nominal,
    /// Thesis 5-4-10: (5-52), W_e (5-67), DK-iteration.
    Robust,
}

impl Variant {
    pub fn weights(self) -> Weights {
        match self {
            Variant::Nominal => Weights::spec(),
            Variant::Robust => Weights::robust(),
        }
    }
    /// The thesis equation of W_e.
    pub fn we_equation(self) -> &'static str {
        match self {
            Variant::Nominal => "(5-59)",
            Variant::Robust => "(5-67)",
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Variant::Nominal => "nominal",
            Variant::Robust => "robust",
        }
    }
    /// A plot's file: the robust variant's are prefixed so they do not overwrite the nominal's.
    pub fn plot(self, dir: &Path, name: &str) -> PathBuf {
        match self {
            Variant::Nominal => dir.join(name),
            Variant::Robust => dir.join(format!("robust_{name}")),
        }
    }
}
