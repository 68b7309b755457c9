//! Settings of the greedy sparse polynomial search.

use super::parity::Parity;
use super::solver_error::SolverError;
use serde::{Deserialize, Serialize};

/// Largest `max_exponent` accepted (bounds the power tables' size).
pub const MAX_SUPPORTED_EXPONENT: u8 = 15;

/// Settings of [`greedy_fit`](super::greedy_fit). Every field has a default, so a partial
/// TOML/JSON table deserializes; unknown fields are rejected.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GreedyConfig {
    /// Most terms (monomials) in the shared set. Default 8.
    pub max_terms: usize,
    /// Largest exponent of any single input, 0..=15. Default 5.
    pub max_exponent: u8,
    /// Stop once every system's weighted RMSE √ω(θ) is at or under this value, in the
    /// output's unit (e.g. mm for sensor positions). Default 2e-4.
    pub stop_rmse: f64,
    /// An expansion or replacement is accepted only if it lowers Ω to at most
    /// (1 − accept_margin) · Ω (and strictly below Ω). In [0, 1). Default 1e-3.
    pub accept_margin: f64,
    /// A pure term drop (reduction) is accepted if it raises Ω by at most this relative
    /// amount. Must satisfy (1 − accept_margin)(1 + drop_tolerance) < 1 when positive, so
    /// the search cannot cycle. Default 0 (a drop must not raise Ω).
    pub drop_tolerance: f64,
    /// A system whose design matrix has a 2-norm condition number above this limit is
    /// solved with Tikhonov regularization and flagged; candidate columns that would be
    /// this close to dependent score no gain. Default 1e10.
    pub condition_limit: f64,
    /// Tikhonov parameter λ for flagged systems, relative to unit-norm columns. Default 1e-10.
    pub ridge_lambda: f64,
    /// Most scoring rounds of the search. Default 200.
    pub max_iterations: usize,
    /// Restrict every monomial to an odd or even exponent of u_0 = x_p. Default None.
    pub parity_in_first_input: Option<Parity>,
    /// The search starts from the best single admissible monomial of total degree at most
    /// this (0: the constant). Default 2.
    pub start_max_degree: u8,
    /// Candidate monomials lie within this L1 exponent distance of a current term (steps
    /// in u_0 count double under a parity restriction); the search widens from 1 to
    /// max_reach only when no nearer move helps. 1..=3. Default 2.
    pub max_reach: u8,
    /// How many of the best predicted moves are refitted exactly before giving up on a
    /// round. Default 4.
    pub verification_limit: usize,
    /// After convergence, drop terms while every system stays at or under `stop_rmse`
    /// (this may raise Ω). Default false.
    pub prune_when_converged: bool,
}

impl Default for GreedyConfig {
    fn default() -> Self {
        GreedyConfig {
            max_terms: 8,
            max_exponent: 5,
            stop_rmse: 2e-4,
            accept_margin: 1e-3,
            drop_tolerance: 0.0,
            condition_limit: 1e10,
            ridge_lambda: 1e-10,
            max_iterations: 200,
            parity_in_first_input: None,
            start_max_degree: 2,
            max_reach: 2,
            verification_limit: 4,
            prune_when_converged: false,
        }
    }
}

fn invalid(field: &'static str, value: impl ToString, requirement: &'static str) -> SolverError {
    SolverError::InvalidConfig {
        field,
        value: value.to_string(),
        requirement,
    }
}

impl GreedyConfig {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), SolverError> {
        if self.max_terms == 0 {
            return Err(invalid("max_terms", self.max_terms, "must be at least 1"));
        }
        if self.max_exponent > MAX_SUPPORTED_EXPONENT {
            return Err(invalid(
                "max_exponent",
                self.max_exponent,
                "must be at most 15",
            ));
        }
        if !(self.stop_rmse.is_finite() && self.stop_rmse >= 0.0) {
            return Err(invalid(
                "stop_rmse",
                self.stop_rmse,
                "must be finite and >= 0",
            ));
        }
        if !(self.accept_margin >= 0.0 && self.accept_margin < 1.0) {
            return Err(invalid(
                "accept_margin",
                self.accept_margin,
                "must be in [0, 1)",
            ));
        }
        if !(self.drop_tolerance.is_finite() && self.drop_tolerance >= 0.0) {
            return Err(invalid(
                "drop_tolerance",
                self.drop_tolerance,
                "must be finite and >= 0",
            ));
        }
        if self.drop_tolerance > 0.0
            && (1.0 - self.accept_margin) * (1.0 + self.drop_tolerance) >= 1.0
        {
            return Err(invalid(
                "drop_tolerance",
                self.drop_tolerance,
                "must satisfy (1 - accept_margin) * (1 + drop_tolerance) < 1, or the search may cycle",
            ));
        }
        if !(self.condition_limit.is_finite() && self.condition_limit > 1.0) {
            return Err(invalid(
                "condition_limit",
                self.condition_limit,
                "must be finite and > 1",
            ));
        }
        if !(self.ridge_lambda.is_finite() && self.ridge_lambda > 0.0) {
            return Err(invalid(
                "ridge_lambda",
                self.ridge_lambda,
                "must be finite and > 0",
            ));
        }
        if !(1..=3).contains(&self.max_reach) {
            return Err(invalid("max_reach", self.max_reach, "must be 1, 2 or 3"));
        }
        if self.verification_limit == 0 {
            return Err(invalid(
                "verification_limit",
                self.verification_limit,
                "must be at least 1",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_rejected(change: impl FnOnce(&mut GreedyConfig), field: &str) {
        let mut config = GreedyConfig::default();
        change(&mut config);
        match config.validate() {
            Err(SolverError::InvalidConfig { field: f, .. }) => assert_eq!(f, field),
            other => panic!("expected InvalidConfig for {field}, got {other:?}"),
        }
    }

    #[test]
    fn default_is_valid_and_bad_fields_are_named() {
        let default = GreedyConfig::default();
        default.validate().unwrap();
        assert_eq!((default.max_terms, default.max_exponent), (8, 5));
        check_rejected(|c| c.max_terms = 0, "max_terms");
        check_rejected(|c| c.max_exponent = 16, "max_exponent");
        check_rejected(|c| c.stop_rmse = -1.0, "stop_rmse");
        check_rejected(|c| c.stop_rmse = f64::NAN, "stop_rmse");
        check_rejected(|c| c.accept_margin = 1.0, "accept_margin");
        check_rejected(|c| c.drop_tolerance = -0.1, "drop_tolerance");
        check_rejected(
            |c| {
                c.accept_margin = 0.01;
                c.drop_tolerance = 0.02;
            },
            "drop_tolerance",
        );
        check_rejected(|c| c.condition_limit = 0.5, "condition_limit");
        check_rejected(|c| c.ridge_lambda = 0.0, "ridge_lambda");
        check_rejected(|c| c.max_reach = 0, "max_reach");
        check_rejected(|c| c.max_reach = 4, "max_reach");
        check_rejected(|c| c.verification_limit = 0, "verification_limit");
    }

    #[test]
    fn serde_round_trip_and_partial_tables() {
        let config = GreedyConfig {
            max_terms: 5,
            parity_in_first_input: Some(Parity::Odd),
            ..GreedyConfig::default()
        };
        let text = serde_json::to_string(&config).unwrap();
        let back: GreedyConfig = serde_json::from_str(&text).unwrap();
        assert_eq!(back, config);
        let partial: GreedyConfig =
            toml::from_str("max_terms = 6\nparity_in_first_input = \"Even\"").unwrap();
        assert_eq!(partial.max_terms, 6);
        assert_eq!(partial.parity_in_first_input, Some(Parity::Even));
        assert_eq!(partial.max_exponent, 5);
        assert!(serde_json::from_str::<GreedyConfig>("{\"max_term\": 3}").is_err());
    }
}
