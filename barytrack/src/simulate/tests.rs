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
