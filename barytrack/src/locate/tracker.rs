//! The tracking engine shared by all methods.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::geometry::{Pose, Vec3};
use crate::io::foods::{FoodFrame, FoodObservation};
use crate::locate::consistency::{consistency_residual, local_spread};
use crate::locate::{rigid, Method, MethodSolution, MethodState};

/// Settings common to all methods.
#[derive(Debug, Clone, Copy)]
pub struct TrackerSettings {
    /// Reference sets whose condition number exceeds this are degenerate:
    /// avoided when another set exists, flagged when none does.
    pub max_condition: f64,
    /// A frame whose consistency residual exceeds this fraction of the
    /// visible known foods' spread (RMS distance from their centroid, in the
    /// body frame) is flagged `inconsistent` (dimensionless).
    pub max_residual: f64,
}

/// Default of [`TrackerSettings::max_residual`]: 1e-3 of the foods' spread.
pub const DEFAULT_MAX_RESIDUAL: f64 = 1e-3;

impl Default for TrackerSettings {
    fn default() -> Self {
        TrackerSettings {
            max_condition: 1e6,
            max_residual: DEFAULT_MAX_RESIDUAL,
        }
    }
}

/// A food whose global position is known, as seen in the current frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VisibleKnownFood {
    pub item: u64,
    /// Position in the current body frame.
    pub local: Vec3,
    /// Known global position.
    pub global: Vec3,
}

/// The estimate for one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameEstimate {
    pub frame: u64,
    pub pose: Pose,
    /// Condition number of the solved system (1 in the first frame).
    pub condition: f64,
    /// Item ids of the foods the estimate rests on (empty in the first frame).
    pub references: Vec<u64>,
    /// No acceptable reference set existed, not even for the rigid fallback;
    /// the pose is a finite best effort and no new food was located in this frame.
    pub degenerate: bool,
    /// The method's own set was degenerate (coplanar foods for the affine
    /// methods) and the frame was solved by the rigid fit over all visible
    /// known foods instead (status `degenerate-fallback`).
    pub fallback: bool,
    /// Consistency residual (length unit): the largest distance between a
    /// visible known food's known global position and where this frame's map
    /// puts it, over the foods the estimate does not rest on; over all
    /// visible known foods when it rests on all of them (lstsq, rigid,
    /// fallback). 0 in the first frame.
    pub residual: f64,
    /// The residual exceeds `max_residual` times the foods' spread.
    pub inconsistent: bool,
    /// The first frame, which defines the global frame.
    pub first_frame: bool,
    /// The references differ from the previous frame's.
    pub reference_switch: bool,
}

impl Default for FrameEstimate {
    fn default() -> Self {
        FrameEstimate {
            frame: 0,
            pose: Pose::identity(),
            condition: 1.0,
            references: Vec::new(),
            degenerate: false,
            fallback: false,
            residual: 0.0,
            inconsistent: false,
            first_frame: true,
            reference_switch: false,
        }
    }
}

/// A food located for the first time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocatedFood {
    pub item: u64,
    /// Frame in which it was located.
    pub frame: u64,
    pub global: Vec3,
    /// Condition number of the system that located it.
    pub condition: f64,
}

#[derive(Debug, Clone, Copy)]
struct KnownFood {
    global: Vec3,
    stamp: u64,
}

/// Streams frames through one method. Memory is bounded by the number of
/// foods present at once: a food that disappears is forgotten, and one that
/// reappears under the same id is located afresh.
pub struct Tracker {
    method: MethodState,
    settings: TrackerSettings,
    source: PathBuf,
    known: HashMap<u64, KnownFood>,
    frames_processed: u64,
    visible: Vec<VisibleKnownFood>,
    unknown: Vec<FoodObservation>,
    previous_references: Vec<u64>,
}

impl Tracker {
    /// `source` names the foods file in error messages.
    pub fn new(method: Method, settings: TrackerSettings, source: &Path) -> Self {
        Tracker {
            method: MethodState::new(method),
            settings,
            source: source.to_path_buf(),
            known: HashMap::new(),
            frames_processed: 0,
            visible: Vec::new(),
            unknown: Vec::new(),
            previous_references: Vec::new(),
        }
    }

    /// Number of foods currently known.
    pub fn known_count(&self) -> usize {
        self.known.len()
    }

    /// Processes one frame: fills `estimate` and appends newly located foods
    /// to `located`. Fails when fewer than four known foods are visible.
    /// When the method's set is degenerate but the rigid fit over all visible
    /// known foods is not (coplanar foods), the rigid fit places the organism
    /// and the new foods (`fallback`).
    pub fn process(
        &mut self,
        frame: &FoodFrame,
        estimate: &mut FrameEstimate,
        located: &mut Vec<LocatedFood>,
    ) -> Result<(), InputError> {
        self.frames_processed += 1;
        let stamp = self.frames_processed;
        estimate.frame = frame.frame;
        estimate.first_frame = stamp == 1;
        if stamp == 1 {
            return self.start(frame, estimate, located);
        }
        self.visible.clear();
        self.unknown.clear();
        for observation in &frame.observations {
            match self.known.get_mut(&observation.item) {
                Some(known) => {
                    known.stamp = stamp;
                    self.visible.push(VisibleKnownFood {
                        item: observation.item,
                        local: observation.local,
                        global: known.global,
                    });
                }
                None => self.unknown.push(*observation),
            }
        }
        if self.known.len() > self.visible.len() {
            self.known.retain(|_, k| k.stamp == stamp);
        }
        if self.visible.len() < 4 {
            let mut ids: Vec<u64> = self.visible.iter().map(|v| v.item).collect();
            ids.sort_unstable();
            return Err(InputError::new(
                &self.source,
                frame.first_line,
                format!(
                    "frame {} has {} known foods {:?}; at least 4 foods located in earlier frames must be visible",
                    frame.frame,
                    self.visible.len(),
                    ids
                ),
            ));
        }
        let mut solution = self.method.solve(
            &self.visible,
            self.settings.max_condition,
            &mut estimate.references,
        );
        estimate.fallback = false;
        if solution.degenerate && !matches!(self.method, MethodState::Rigid) {
            let rigid_solution = rigid::solve(&self.visible, self.settings.max_condition);
            if !rigid_solution.degenerate {
                solution = rigid_solution;
                estimate.fallback = true;
                estimate.references.clear();
                estimate
                    .references
                    .extend(self.visible.iter().map(|v| v.item));
            }
        }
        self.check_consistency(&solution, estimate);
        estimate.pose = Pose {
            rotation: solution.map.orientation(),
            position: solution.map.to_global(&Vec3::zeros()),
        };
        estimate.condition = solution.condition;
        estimate.degenerate = solution.degenerate;
        estimate.reference_switch = estimate.references != self.previous_references;
        self.previous_references.clone_from(&estimate.references);
        if !solution.degenerate {
            for observation in &self.unknown {
                let global = solution.map.to_global(&observation.local);
                self.known
                    .insert(observation.item, KnownFood { global, stamp });
                located.push(LocatedFood {
                    item: observation.item,
                    frame: frame.frame,
                    global,
                    condition: solution.condition,
                });
            }
        }
        Ok(())
    }

    /// Fills the estimate's consistency residual and flag.
    fn check_consistency(&self, solution: &MethodSolution, estimate: &mut FrameEstimate) {
        estimate.residual =
            consistency_residual(&solution.map, &self.visible, &estimate.references);
        let spread = local_spread(&self.visible);
        estimate.inconsistent = !(estimate.residual <= self.settings.max_residual * spread);
    }

    /// The first frame defines the global frame: every food's global position
    /// is its local one.
    fn start(
        &mut self,
        frame: &FoodFrame,
        estimate: &mut FrameEstimate,
        located: &mut Vec<LocatedFood>,
    ) -> Result<(), InputError> {
        if frame.observations.len() < 4 {
            return Err(InputError::new(
                &self.source,
                frame.first_line,
                format!(
                    "first frame {} has {} foods; at least 4 are needed",
                    frame.frame,
                    frame.observations.len()
                ),
            ));
        }
        for observation in &frame.observations {
            self.known.insert(
                observation.item,
                KnownFood {
                    global: observation.local,
                    stamp: 1,
                },
            );
            located.push(LocatedFood {
                item: observation.item,
                frame: frame.frame,
                global: observation.local,
                condition: 1.0,
            });
        }
        estimate.pose = Pose::identity();
        estimate.condition = 1.0;
        estimate.references.clear();
        estimate.degenerate = false;
        estimate.fallback = false;
        estimate.residual = 0.0;
        estimate.inconsistent = false;
        estimate.reference_switch = false;
        self.previous_references.clear();
        Ok(())
    }
}
