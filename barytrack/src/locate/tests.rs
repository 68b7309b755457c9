//! Tracker tests: exact recovery of simulated runs by every method, reference
//! switching, degenerate sets and input errors.

use std::collections::HashMap;

use crate::geometry::{Pose, Vec3};
use crate::io::foods::{FoodFrame, FoodObservation};
use crate::io::truth::TruthFood;
use crate::locate::{FrameEstimate, LocatedFood, Method, TrackerSettings};
use crate::pipeline::locate_frames;
use crate::simulate::{SimulatedFrame, SimulationConfig, Simulator};

struct SimulatedRun {
    frames: Vec<FoodFrame>,
    poses: Vec<Pose>,
    foods: HashMap<u64, TruthFood>,
}

fn simulate(config: SimulationConfig) -> SimulatedRun {
    let mut simulator = Simulator::new(config).unwrap();
    let mut run = SimulatedRun {
        frames: Vec::new(),
        poses: Vec::new(),
        foods: HashMap::new(),
    };
    let mut frame = SimulatedFrame::default();
    while simulator.next_frame(&mut frame) {
        run.frames.push(frame.foods.clone());
        run.poses.push(frame.pose.unwrap());
        for food in &frame.retired {
            run.foods.insert(food.item, *food);
        }
    }
    run
}

struct Errors {
    position: f64,
    angle: f64,
    food: f64,
    switches: usize,
    degenerate: usize,
}

fn errors(run: &SimulatedRun, estimates: &[FrameEstimate], located: &[LocatedFood]) -> Errors {
    let mut e = Errors {
        position: 0.0,
        angle: 0.0,
        food: 0.0,
        switches: 0,
        degenerate: 0,
    };
    for (estimate, truth) in estimates.iter().zip(&run.poses) {
        assert!(estimate.pose.position.iter().all(|v| v.is_finite()));
        e.position = e
            .position
            .max((estimate.pose.position - truth.position).norm());
        e.angle = e
            .angle
            .max(estimate.pose.rotation.angle_to(&truth.rotation));
        e.switches += estimate.reference_switch as usize;
        e.degenerate += estimate.degenerate as usize;
    }
    for food in located {
        e.food = e
            .food
            .max((food.global - run.foods[&food.item].global).norm());
    }
    e
}

#[test]
fn noise_free_runs_with_turnover_are_recovered_to_1e_9_by_every_method() {
    for seed in [1u64, 2, 3] {
        let config = SimulationConfig {
            frames: 1500,
            seed,
            ..SimulationConfig::default()
        };
        let foods_at_once = config.foods;
        let run = simulate(config);
        assert!(
            run.foods.len() >= 2 * foods_at_once,
            "seed {seed}: only {} foods in total: too little turnover",
            run.foods.len()
        );
        let travelled = run.poses.last().unwrap().position.norm();
        assert!(
            travelled > 5.0,
            "seed {seed}: organism moved only {travelled}"
        );
        let turned = run
            .poses
            .iter()
            .map(|p| p.rotation.angle())
            .fold(0.0, f64::max);
        assert!(
            turned > 1.0,
            "seed {seed}: organism turned at most {turned} rad"
        );
        for method in Method::ALL {
            let (estimates, located) =
                locate_frames(&run.frames, method, TrackerSettings::default()).unwrap();
            let e = errors(&run, &estimates, &located);
            assert!(
                e.position < 1e-9,
                "seed {seed} {method}: position error {}",
                e.position
            );
            assert!(
                e.angle < 1e-9,
                "seed {seed} {method}: orientation error {}",
                e.angle
            );
            assert!(e.food < 1e-9, "seed {seed} {method}: food error {}", e.food);
            assert_eq!(e.degenerate, 0, "seed {seed} {method}");
            assert!(
                e.switches >= 10,
                "seed {seed} {method}: only {} reference switches",
                e.switches
            );
            assert_eq!(
                located.len(),
                run.foods.len(),
                "seed {seed} {method}: every food is located"
            );
        }
    }
}

fn frame(number: u64, foods: &[(u64, Vec3)]) -> FoodFrame {
    FoodFrame {
        frame: number,
        first_line: 0,
        observations: foods
            .iter()
            .map(|&(item, local)| FoodObservation {
                item,
                local,
                line: 0,
            })
            .collect(),
    }
}

/// Frames seen from `poses` of the foods `globals` (id, position), only those
/// listed per frame.
fn observe(
    poses: &[Pose],
    globals: &[(u64, Vec3)],
    present: impl Fn(usize, u64) -> bool,
) -> Vec<FoodFrame> {
    poses
        .iter()
        .enumerate()
        .map(|(k, pose)| {
            let foods: Vec<(u64, Vec3)> = globals
                .iter()
                .filter(|(item, _)| present(k, *item))
                .map(|&(item, g)| (item, pose.global_to_body(&g)))
                .collect();
            frame(k as u64, &foods)
        })
        .collect()
}

fn turning_poses(n: usize) -> Vec<Pose> {
    (0..n)
        .map(|k| {
            let t = k as f64;
            Pose {
                rotation: nalgebra::UnitQuaternion::from_euler_angles(
                    0.05 * t,
                    -0.03 * t,
                    0.07 * t,
                ),
                position: Vec3::new(0.2 * t, 0.1 * t.sin(), -0.05 * t),
            }
        })
        .collect()
}

#[test]
fn a_reference_becoming_coplanar_with_the_others_is_avoided_when_another_set_exists() {
    // Items 0..3 are coplanar (z = 0) apart from item 3, which from frame 2 on
    // is replaced (same id is impossible, so: item 3 disappears, item 9
    // appears in the plane). Items 4 and 5 keep a good set available.
    let globals = [
        (0, Vec3::new(1.0, 0.0, 0.0)),
        (1, Vec3::new(0.0, 1.5, 0.0)),
        (2, Vec3::new(-1.0, -0.5, 0.0)),
        (3, Vec3::new(0.2, 0.3, 2.0)),
        (4, Vec3::new(0.5, -2.0, -1.5)),
        (5, Vec3::new(-2.0, 1.0, 1.0)),
        (9, Vec3::new(0.7, 0.7, 0.0)),
    ];
    let poses = turning_poses(8);
    let frames = observe(&poses, &globals, |k, item| match item {
        3 => k < 2,
        4 | 5 => k < 5,
        9 => k >= 1,
        _ => true,
    });
    // From frame 5 only 0, 1, 2 and 9 remain: all in one plane, and the
    // organism (off the plane) cannot be placed by barycentric coordinates.
    for method in Method::ALL {
        let (estimates, _) = locate_frames(&frames, method, TrackerSettings::default()).unwrap();
        for (k, (estimate, truth)) in estimates.iter().zip(&poses).enumerate() {
            let error = (estimate.pose.position - truth.position).norm();
            assert!(
                estimate.pose.position.iter().all(|v| v.is_finite()),
                "{method} frame {k}"
            );
            assert!(
                estimate.condition.is_finite() || estimate.degenerate,
                "{method} frame {k}"
            );
            if k < 5 {
                assert!(
                    !estimate.degenerate,
                    "{method} frame {k}: a good set exists"
                );
                assert!(error < 1e-9, "{method} frame {k}: error {error}");
                if matches!(method, Method::Paper | Method::BestFour) && k >= 2 {
                    let refs: Vec<u64> = estimate.references.clone();
                    let coplanar_only = refs.iter().all(|r| [0, 1, 2, 9].contains(r));
                    assert!(
                        !coplanar_only,
                        "{method} frame {k}: chose the coplanar set {refs:?}"
                    );
                }
            } else if method == Method::Rigid {
                // Coplanar foods still fix a rigid motion.
                assert!(
                    !estimate.degenerate && !estimate.fallback && error < 1e-9,
                    "{method} frame {k}: error {error}"
                );
            } else {
                // Only a coplanar set is left: the affine solve is degenerate
                // and the rigid fit takes over, flagged as such.
                assert!(
                    estimate.fallback && !estimate.degenerate && error < 1e-9,
                    "{method} frame {k}: fallback {} error {error}",
                    estimate.fallback
                );
                assert_eq!(estimate.references, vec![0, 1, 2, 9], "{method} frame {k}");
            }
        }
    }
}

#[test]
fn foods_appearing_in_a_coplanar_frame_are_located_by_the_rigid_fallback() {
    let globals = [
        (0, Vec3::new(1.0, 0.0, 0.0)),
        (1, Vec3::new(0.0, 1.5, 0.0)),
        (2, Vec3::new(-1.0, -0.5, 0.0)),
        (3, Vec3::new(0.7, 0.7, 0.0)),
        (4, Vec3::new(0.5, -2.0, -1.5)),
        (7, Vec3::new(2.0, 2.0, 2.0)),
    ];
    let poses = turning_poses(4);
    // Frame 1: only the coplanar four are known and a new food 7 appears;
    // food 4 is seen in frame 0, hidden in frame 1 (forgotten), then listed
    // again from frame 2 and located afresh.
    let frames = observe(&poses, &globals, |k, item| match item {
        4 => k != 1,
        7 => k >= 1,
        _ => true,
    });
    for method in Method::ALL {
        let (estimates, located) =
            locate_frames(&frames, method, TrackerSettings::default()).unwrap();
        assert!(estimates.iter().all(|e| !e.degenerate), "{method}");
        assert_eq!(
            estimates[1].fallback,
            method != Method::Rigid,
            "{method}: the affine methods fall back in the coplanar frame"
        );
        let food7 = located.iter().find(|f| f.item == 7).unwrap();
        assert_eq!(food7.frame, 1, "{method}");
        assert!((food7.global - globals[5].1).norm() < 1e-9, "{method}");
        let food4 = located.iter().filter(|f| f.item == 4).collect::<Vec<_>>();
        assert_eq!(
            food4.len(),
            2,
            "{method}: a reappearing id is located afresh"
        );
        assert!((food4[1].global - globals[4].1).norm() < 1e-9, "{method}");
        // From frame 2 food 7 is known and off the plane: a good affine set again.
        assert!(!estimates[2].fallback && !estimates[3].fallback, "{method}");
        for (estimate, truth) in estimates.iter().zip(&poses) {
            assert!(
                (estimate.pose.position - truth.position).norm() < 1e-9,
                "{method}"
            );
        }
    }
}

#[test]
fn exactly_collapsed_references_never_give_nan() {
    let same = Vec3::new(1.0, 1.0, 1.0);
    let frames = vec![
        frame(0, &[(0, same), (1, same), (2, same), (3, same), (4, same)]),
        frame(
            1,
            &[
                (0, same),
                (1, same),
                (2, same),
                (3, same),
                (4, same),
                (5, Vec3::new(0.0, 2.0, 0.0)),
            ],
        ),
    ];
    for method in Method::ALL {
        let (estimates, located) =
            locate_frames(&frames, method, TrackerSettings::default()).unwrap();
        assert!(estimates[1].degenerate, "{method}");
        let pose = estimates[1].pose;
        assert!(
            pose.position.iter().all(|v| v.is_finite()),
            "{method}: {:?}",
            pose.position
        );
        assert!(
            pose.rotation.coords.iter().all(|v| v.is_finite()),
            "{method}"
        );
        assert!(!located.iter().any(|f| f.item == 5), "{method}");
    }
}

#[test]
fn fewer_than_four_known_foods_is_an_input_error_naming_the_line() {
    let a = [
        (0, Vec3::x()),
        (1, Vec3::y()),
        (2, Vec3::z()),
        (3, Vec3::new(1.0, 1.0, 1.0)),
    ];
    let mut frames = vec![
        frame(0, &a),
        frame(
            1,
            &[
                (0, Vec3::x()),
                (1, Vec3::y()),
                (2, Vec3::z()),
                (8, Vec3::zeros()),
            ],
        ),
    ];
    frames[1].first_line = 42;
    let error = locate_frames(&frames, Method::Paper, TrackerSettings::default()).unwrap_err();
    assert_eq!(error.line, 42);
    assert!(
        error
            .message
            .contains("frame 1 has 3 known foods [0, 1, 2]"),
        "{}",
        error.message
    );
    let error = locate_frames(
        &[frame(0, &a[..3])],
        Method::Rigid,
        TrackerSettings::default(),
    )
    .unwrap_err();
    assert!(
        error.message.contains("first frame 0 has 3 foods"),
        "{}",
        error.message
    );
}

#[test]
fn paper_method_keeps_its_references_until_one_disappears() {
    let run = simulate(SimulationConfig {
        frames: 400,
        seed: 5,
        ..SimulationConfig::default()
    });
    let (estimates, _) =
        locate_frames(&run.frames, Method::Paper, TrackerSettings::default()).unwrap();
    for k in 2..estimates.len() {
        if estimates[k].reference_switch {
            let previous = &estimates[k - 1].references;
            let visible: Vec<u64> = run.frames[k].observations.iter().map(|o| o.item).collect();
            let lost = previous.iter().any(|r| !visible.contains(r));
            assert!(
                lost,
                "frame {k}: switched from {previous:?} though all were visible"
            );
            let kept = previous.iter().filter(|r| visible.contains(r)).count();
            let still = estimates[k]
                .references
                .iter()
                .filter(|r| previous.contains(r))
                .count();
            assert_eq!(kept, still, "frame {k}: visible references are kept");
        }
    }
}

#[test]
fn paper_diverges_on_long_fast_travel_and_the_consistency_residual_flags_it() {
    // One length unit per frame, 8 foods per frame, one turned over per
    // frame. The paper keeps its references while they are visible, so they
    // are the oldest foods, behind the organism; every new food ahead is
    // placed by extrapolation from them (barycentric weights far outside
    // [0, 1]), and each generation of references multiplies the error of
    // the last: round-off grows geometrically with every frame `ok`.
    let run = crate::simulate::conveyor::conveyor_run(600, 8, 4.0, 5);
    let settings = TrackerSettings::default();
    let error_of = |estimates: &[FrameEstimate]| -> Vec<f64> {
        estimates
            .iter()
            .zip(&run.poses)
            .map(|(e, p)| (e.pose.position - p.position).norm())
            .collect()
    };
    let (paper, _) = locate_frames(&run.frames, Method::Paper, settings).unwrap();
    let error = error_of(&paper);
    let first_over = |limit: f64| error.iter().position(|&e| !(e <= limit));
    let diverged = first_over(1e-4).expect("the paper's method diverges");
    let huge = first_over(1e3).expect("and keeps diverging");
    assert!(
        paper.iter().all(|e| e.condition < 1e3 && !e.degenerate),
        "the condition number does not see it"
    );
    let flagged = paper
        .iter()
        .position(|e| e.inconsistent)
        .expect("the residual flags the divergence");
    let over_one_percent = first_over(1e-2).unwrap();
    assert!(
        flagged <= over_one_percent,
        "flagged at frame {flagged}, error over 1e-2 from frame {over_one_percent}"
    );
    assert!(
        error[..flagged].iter().all(|&e| e < 1e-2),
        "nothing is flagged while the estimate is still good to 1e-2: first at {flagged}"
    );
    assert!(
        paper[over_one_percent..]
            .iter()
            .all(|e| e.inconsistent || e.degenerate),
        "once diverged every frame stays flagged"
    );
    assert!(diverged < huge && huge < 600, "{diverged} {huge}");
    assert!(
        paper[flagged].residual > 1e-3,
        "{}",
        paper[flagged].residual
    );
    // The other methods stay exact on the same run, and none of their frames is flagged.
    for method in [Method::BestFour, Method::LeastSquares, Method::Rigid] {
        let (estimates, _) = locate_frames(&run.frames, method, settings).unwrap();
        let largest = error_of(&estimates).into_iter().fold(0.0, f64::max);
        assert!(largest < 1e-8, "{method}: error {largest}");
        assert!(estimates.iter().all(|e| !e.inconsistent), "{method}");
        assert!(
            estimates.iter().all(|e| e.residual < 1e-9),
            "{method}: residuals stay at round-off"
        );
    }
}

#[test]
fn coplanar_stretches_fall_back_to_the_rigid_fit_and_never_abort() {
    let run = simulate(SimulationConfig {
        frames: 3000,
        speed: 0.2,
        seed: 2,
        coplanar_start: 200,
        coplanar_frames: 2400,
        ..SimulationConfig::default()
    });
    for method in Method::ALL {
        let (estimates, located) = locate_frames(&run.frames, method, TrackerSettings::default())
            .unwrap_or_else(|e| panic!("{method}: {e}"));
        let e = errors(&run, &estimates, &located);
        assert!(
            e.position < 1e-9 && e.food < 1e-9,
            "{method}: {} {}",
            e.position,
            e.food
        );
        assert_eq!(e.degenerate, 0, "{method}");
        assert_eq!(
            located.len(),
            run.foods.len(),
            "{method}: every food is located"
        );
        let fallback = estimates.iter().filter(|e| e.fallback).count();
        if method == Method::Rigid {
            assert_eq!(fallback, 0);
        } else {
            assert!(fallback > 200, "{method}: only {fallback} coplanar frames");
        }
        assert!(estimates.iter().all(|e| !e.inconsistent), "{method}");
    }
}

#[test]
fn the_fast_seed_3_run_that_used_to_run_out_of_known_foods_is_tracked_by_every_method() {
    // `barytrack simulate --frames 20000 --speed 1.0 --seed 3` stopped every
    // method at frame 17,167 with 3 known foods.
    let run = simulate(SimulationConfig {
        frames: 20_000,
        speed: 1.0,
        seed: 3,
        ..SimulationConfig::default()
    });
    for method in Method::ALL {
        let (estimates, located) = locate_frames(&run.frames, method, TrackerSettings::default())
            .unwrap_or_else(|e| panic!("{method}: {e}"));
        assert_eq!(estimates.len(), 20_000, "{method}");
        let e = errors(&run, &estimates, &located);
        // Round-off accumulates over 20,000 units of travel (README: Error analysis).
        assert!(e.position < 1e-4, "{method}: {}", e.position);
        assert_eq!(located.len(), run.foods.len(), "{method}");
    }
}
