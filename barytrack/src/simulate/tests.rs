use super::*;

fn run(config: SimulationConfig) -> Vec<SimulatedFrame> {
    let mut simulator = Simulator::new(config).unwrap();
    let mut frames = Vec::new();
    let mut frame = SimulatedFrame::default();
    while simulator.next_frame(&mut frame) {
        frames.push(frame.clone());
    }
    frames
}

#[test]
fn simulation_starts_at_the_origin_and_keeps_enough_foods() {
    let config = SimulationConfig {
        frames: 600,
        ..SimulationConfig::default()
    };
    let frames = run(config.clone());
    assert_eq!(frames.len(), 600);
    assert_eq!(frames[0].pose.unwrap(), Pose::identity());
    for frame in &frames {
        assert_eq!(frame.foods.observations.len(), config.foods);
        assert!(frame
            .foods
            .observations
            .windows(2)
            .all(|w| w[0].item < w[1].item));
    }
    let detections: usize = frames.iter().map(|f| f.detections.len()).sum();
    assert!(detections > 100, "only {detections} detections");
    let retired: usize = frames.iter().map(|f| f.retired.len()).sum();
    let last_item = frames
        .last()
        .unwrap()
        .foods
        .observations
        .last()
        .unwrap()
        .item as usize;
    assert_eq!(retired, last_item + 1, "every food is retired exactly once");
}

#[test]
fn same_seed_gives_the_same_run_and_noise_only_moves_observations() {
    let a = run(SimulationConfig {
        frames: 200,
        seed: 9,
        ..SimulationConfig::default()
    });
    let b = run(SimulationConfig {
        frames: 200,
        seed: 9,
        ..SimulationConfig::default()
    });
    let noisy = run(SimulationConfig {
        frames: 200,
        seed: 9,
        noise: 0.01,
        ..SimulationConfig::default()
    });
    let mut largest: f64 = 0.0;
    for ((x, y), z) in a.iter().zip(&b).zip(&noisy) {
        assert_eq!(x.foods, y.foods);
        assert_eq!(x.detections, y.detections);
        assert_eq!(x.pose, z.pose);
        assert_eq!(
            x.detections, z.detections,
            "detections use the exact positions"
        );
        for (p, q) in x.foods.observations.iter().zip(&z.foods.observations) {
            largest = largest.max((p.local - q.local).norm());
        }
    }
    assert!(largest > 0.01 && largest < 0.1, "{largest}");
}

#[test]
fn detection_follows_range_and_cone() {
    let sensor = crate::io::organism::SensoryCell {
        id: 0,
        position: crate::geometry::Vec3::new(0.3, 0.0, 0.0),
        direction: crate::geometry::Vec3::x(),
        range: Some(2.0),
        half_angle: 30f64.to_radians(),
    };
    let v = crate::geometry::Vec3::new;
    let cases = [
        (v(1.3, 0.0, 0.0), true),
        (v(2.4, 0.0, 0.0), false),
        (v(1.3, 0.5, 0.0), true),
        (v(1.3, 0.7, 0.0), false),
        (v(-1.0, 0.0, 0.0), false),
    ];
    for (food, expected) in cases {
        assert_eq!(sensing::detects(&sensor, &food), expected, "{food:?}");
    }
}

#[test]
fn bad_settings_are_rejected_with_the_option_name() {
    let cases = [
        (
            SimulationConfig {
                foods: 4,
                ..SimulationConfig::default()
            },
            "--foods = 4",
        ),
        (
            SimulationConfig {
                noise: f64::NAN,
                ..SimulationConfig::default()
            },
            "--noise = NaN",
        ),
        (
            SimulationConfig {
                spawn_max: 1.0,
                ..SimulationConfig::default()
            },
            "spawn-min < spawn-max",
        ),
        (
            SimulationConfig {
                frames: 0,
                ..SimulationConfig::default()
            },
            "--frames = 0",
        ),
    ];
    for (config, expected) in cases {
        let message = config.validate().unwrap_err();
        assert!(message.contains(expected), "{message}");
    }
}

/// Foods of `frame` that were already listed in `previous`.
fn carried_over(previous: &SimulatedFrame, frame: &SimulatedFrame) -> usize {
    frame
        .foods
        .observations
        .iter()
        .filter(|o| previous.foods.observations.iter().any(|p| p.item == o.item))
        .count()
}

#[test]
fn every_frame_carries_at_least_four_foods_over_even_on_fast_travel() {
    // `simulate --frames 20000 --speed 1.0 --seed 3` used to lose 7 of its
    // 10 foods at once at frame 17,167.
    let config = SimulationConfig {
        frames: 20_000,
        speed: 1.0,
        seed: 3,
        ..SimulationConfig::default()
    };
    let mut simulator = Simulator::new(config.clone()).unwrap();
    let mut previous = SimulatedFrame::default();
    let mut frame = SimulatedFrame::default();
    let mut fewest = usize::MAX;
    let mut reprieves = 0;
    let mut frames = 0;
    while simulator.next_frame(&mut frame) {
        if frames > 0 {
            let carried = carried_over(&previous, &frame);
            fewest = fewest.min(carried);
            reprieves += (carried == food_field::MIN_CARRIED_FOODS) as usize;
        }
        assert_eq!(frame.foods.observations.len(), config.foods);
        std::mem::swap(&mut previous, &mut frame);
        frames += 1;
    }
    assert_eq!(frames, 20_000);
    assert!(
        fewest >= food_field::MIN_CARRIED_FOODS,
        "a frame carried {fewest} foods over"
    );
    assert!(reprieves > 0, "the fast run never came close to the limit");
}

#[test]
fn foods_of_the_coplanar_stretch_lie_on_one_plane() {
    let config = SimulationConfig {
        frames: 1500,
        speed: 0.2,
        coplanar_start: 300,
        coplanar_frames: 1000,
        ..SimulationConfig::default()
    };
    let mut simulator = Simulator::new(config).unwrap();
    let mut frame = SimulatedFrame::default();
    let mut truth = Vec::new();
    while simulator.next_frame(&mut frame) {
        truth.extend(frame.retired.iter().copied());
    }
    let inside: Vec<f64> = truth
        .iter()
        .filter(|f| (300..1300).contains(&f.first_frame))
        .map(|f| f.global.z)
        .collect();
    assert!(
        inside.len() > 20,
        "only {} foods in the stretch",
        inside.len()
    );
    assert!(inside.iter().all(|z| *z == inside[0]), "{inside:?}");
    let outside = truth
        .iter()
        .filter(|f| f.first_frame >= 1300 || f.first_frame < 300);
    assert!(outside.filter(|f| f.global.z != inside[0]).count() > 5);
}
