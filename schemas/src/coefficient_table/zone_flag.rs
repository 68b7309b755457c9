//! How the fit of one angle zone went.

use serde::{Deserialize, Serialize};

use super::validation_problem::{require, require_finite_in, require_in_range, ValidationProblem};

/// Outcome of fitting one zone of one ghost (all its wavelengths and outputs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ZoneFlag {
    /// Fitted normally.
    Ok,
    /// Fitted from few valid rays; `valid_fraction` in [0, 1] is their share of the grid.
    FewValidSamples {
        /// Valid rays over all rays of the zone.
        valid_fraction: f32,
    },
    /// A least-squares system was ill conditioned; `condition` (≥ 1) is its 2-norm
    /// condition number.
    IllConditioned {
        /// Condition number.
        condition: f32,
    },
    /// Too little data: the coefficients were copied from zone `zone` of the same ghost.
    UsedNeighbour {
        /// Index of the zone whose coefficients were used.
        zone: u16,
    },
    /// Fitted with Tikhonov regularization of weight `lambda` (> 0).
    Regularized {
        /// Regularization weight.
        lambda: f32,
    },
}

impl ZoneFlag {
    /// snake_case name of the variant, as in the JSON summary.
    pub fn name(&self) -> &'static str {
        match self {
            ZoneFlag::Ok => "ok",
            ZoneFlag::FewValidSamples { .. } => "few_valid_samples",
            ZoneFlag::IllConditioned { .. } => "ill_conditioned",
            ZoneFlag::UsedNeighbour { .. } => "used_neighbour",
            ZoneFlag::Regularized { .. } => "regularized",
        }
    }

    /// Checks the payload of the flag of zone `zone` among `zone_count` zones.
    pub fn validate(
        &self,
        zone: usize,
        zone_count: usize,
        field: &str,
    ) -> Result<(), ValidationProblem> {
        match *self {
            ZoneFlag::Ok => Ok(()),
            ZoneFlag::FewValidSamples { valid_fraction } => require_finite_in(
                valid_fraction as f64,
                |value| (0.0..=1.0).contains(&value),
                "[0, 1]",
                || format!("{field}.valid_fraction"),
            ),
            ZoneFlag::IllConditioned { condition } => require_finite_in(
                condition as f64,
                |value| value >= 1.0,
                ">= 1",
                || format!("{field}.condition"),
            ),
            ZoneFlag::UsedNeighbour { zone: neighbour } => {
                require_in_range(
                    (neighbour as usize) < zone_count,
                    neighbour,
                    || format!("a zone index below {zone_count}"),
                    || format!("{field}.zone"),
                )?;
                require(
                    neighbour as usize != zone,
                    || format!("{field}.zone"),
                    || format!("zone {zone} cannot use its own coefficients as a neighbour's"),
                )
            }
            ZoneFlag::Regularized { lambda } => require_finite_in(
                lambda as f64,
                |value| value > 0.0,
                "> 0",
                || format!("{field}.lambda"),
            ),
        }
    }
}
