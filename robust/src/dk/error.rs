//! The DK-iteration's error.

use crate::hinf::SynthesisError;
use crate::mu::MuError;
use crate::norm::NormError;
use crate::ss::ModelError;
use thiserror::Error;

/// Why a DK-iteration failed.
#[derive(Debug, Error)]
pub enum DkError {
    /// More uncertainty channels than exogenous inputs or performance outputs.
    #[error("{k} uncertainty channels, but the plant has {nw} exogenous inputs and {nz} performance outputs")]
    Structure {
        /// Uncertainty channels.
        k: usize,
        /// Exogenous inputs.
        nw: usize,
        /// Performance outputs.
        nz: usize,
    },
    /// A K-step failed.
    #[error("K-step: {0}")]
    Synthesis(#[from] SynthesisError),
    /// The closed loop could not be formed.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A frequency response failed.
    #[error(transparent)]
    Norm(#[from] NormError),
    /// A mu bound failed.
    #[error(transparent)]
    Mu(#[from] MuError),
}
