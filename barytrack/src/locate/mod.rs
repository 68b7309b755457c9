//! Recovering the organism's global path and the foods' global positions.
//!
//! The [`Tracker`] is the common engine: it keeps the set of *known* foods
//! (global position found), evicts foods that disappeared, asks the chosen
//! [`Method`] for a local→global map of the frame, places the organism (the
//! local origin) with it, and locates newly appeared foods with the same map.
//! The four methods differ only in how that map is estimated:
//!
//! - [`Method::Paper`]: barycentric coordinates relative to four reference
//!   foods, kept until one disappears (Bodonyi & Kunkli 2020).
//! - [`Method::BestFour`]: the best-conditioned four among the visible known foods.
//! - [`Method::LeastSquares`]: the least-squares affine map over all visible known foods.
//! - [`Method::Rigid`]: the least-squares rigid motion (Kabsch 1976) over all of them.

pub mod best_four;
pub mod consistency;
pub mod frame_map;
pub mod least_squares;
pub mod paper;
pub mod reference_selection;
pub mod rigid;
pub mod tracker;

pub use frame_map::FrameMap;
pub use tracker::{
    FrameEstimate, LocatedFood, Tracker, TrackerSettings, VisibleKnownFood, DEFAULT_MAX_RESIDUAL,
};

use std::fmt;
use std::str::FromStr;

/// The selectable location methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    Paper,
    BestFour,
    LeastSquares,
    Rigid,
}

impl Method {
    pub const ALL: [Method; 4] = [
        Method::Paper,
        Method::BestFour,
        Method::LeastSquares,
        Method::Rigid,
    ];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Method::Paper => "paper",
            Method::BestFour => "best4",
            Method::LeastSquares => "lstsq",
            Method::Rigid => "rigid",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == text)
            .ok_or_else(|| {
                format!(
                    "method `{}` is not one of paper, best4, lstsq, rigid",
                    crate::error::echo(text)
                )
            })
    }
}

/// What a method returns for one frame.
#[derive(Debug, Clone)]
pub struct MethodSolution {
    pub map: FrameMap,
    /// Condition number of the system that was solved (see each method).
    pub condition: f64,
    /// True when no acceptable reference set existed in this frame.
    pub degenerate: bool,
}

/// Per-method state across frames.
#[derive(Debug, Clone)]
pub enum MethodState {
    Paper(paper::PaperMethod),
    BestFour(best_four::BestFourMethod),
    LeastSquares,
    Rigid,
}

impl MethodState {
    pub fn new(method: Method) -> Self {
        match method {
            Method::Paper => MethodState::Paper(paper::PaperMethod::default()),
            Method::BestFour => MethodState::BestFour(best_four::BestFourMethod::default()),
            Method::LeastSquares => MethodState::LeastSquares,
            Method::Rigid => MethodState::Rigid,
        }
    }

    /// Estimates the frame's map from the visible known foods (at least four),
    /// writing the ids of the foods it used into `references`.
    pub fn solve(
        &mut self,
        visible: &[VisibleKnownFood],
        max_condition: f64,
        references: &mut Vec<u64>,
    ) -> MethodSolution {
        references.clear();
        match self {
            MethodState::Paper(state) => state.solve(visible, max_condition, references),
            MethodState::BestFour(state) => state.solve(visible, max_condition, references),
            MethodState::LeastSquares => {
                references.extend(visible.iter().map(|v| v.item));
                least_squares::solve(visible, max_condition)
            }
            MethodState::Rigid => {
                references.extend(visible.iter().map(|v| v.item));
                rigid::solve(visible, max_condition)
            }
        }
    }
}

#[cfg(test)]
mod tests;
