//! Why a system's coefficients were computed with Tikhonov regularization instead of the
//! plain least-squares solution.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Reason a system was solved with Tikhonov regularization (or not solved at all).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SystemFlag {
    /// The 2-norm condition number of the weighted design matrix √w·V exceeds
    /// `GreedyConfig::condition_limit`.
    IllConditioned { condition: f64 },
    /// The samples with w > 0 do not determine all terms: fewer samples than terms, or a
    /// numerically rank-deficient design matrix (numerical rank `rank` < `terms`).
    UnderSampled {
        samples: usize,
        terms: usize,
        rank: usize,
    },
    /// No sample has w > 0; all coefficients are zero.
    Empty,
}

impl fmt::Display for SystemFlag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SystemFlag::IllConditioned { condition } => {
                write!(f, "ill-conditioned (condition number {condition:.3e})")
            }
            SystemFlag::UnderSampled {
                samples,
                terms,
                rank,
            } => write!(
                f,
                "under-sampled ({samples} weighted samples, {terms} terms, numerical rank {rank})"
            ),
            SystemFlag::Empty => write!(f, "empty (no sample with positive weight)"),
        }
    }
}
