//! Parameters of the simulator. Lengths are in the run's unit (think
//! micrometres), angles in degrees, rates per frame.

/// Simulator settings; [`Default`] gives the documented defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationConfig {
    pub frames: u64,
    pub seed: u64,
    /// Foods present at any time (at least 5).
    pub foods: usize,
    /// Number of sensory cells on the body.
    pub sensors: usize,
    /// Standard deviation of the measurement noise on each local coordinate.
    pub noise: f64,
    /// Distance crawled per frame.
    pub speed: f64,
    /// Largest turn per frame (degrees).
    pub max_turn_degrees: f64,
    /// Probability per frame of starting a tumble (a sharp random turn).
    pub tumble_probability: f64,
    /// New foods appear at a distance in `[spawn_min, spawn_max]` from the organism.
    pub spawn_min: f64,
    pub spawn_max: f64,
    /// A food closer than this is eaten.
    pub eat_distance: f64,
    /// A food farther than this dissolves (drifts out of the field).
    pub vanish_distance: f64,
    pub body_radius: f64,
    pub sensor_range: f64,
    pub sensor_half_angle_degrees: f64,
    /// First frame of the coplanar stretch: foods appearing in
    /// `[coplanar_start, coplanar_start + coplanar_frames)` lie on one
    /// horizontal plane (the global z of the organism at `coplanar_start`).
    pub coplanar_start: u64,
    /// Length of the coplanar stretch in frames (0: none).
    pub coplanar_frames: u64,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        SimulationConfig {
            frames: 2000,
            seed: 1,
            foods: 10,
            sensors: 6,
            noise: 0.0,
            speed: 0.05,
            max_turn_degrees: 4.0,
            tumble_probability: 0.01,
            spawn_min: 2.0,
            spawn_max: 8.0,
            eat_distance: 0.5,
            vanish_distance: 10.0,
            body_radius: 0.3,
            sensor_range: 5.0,
            sensor_half_angle_degrees: 50.0,
            coplanar_start: 0,
            coplanar_frames: 0,
        }
    }
}

impl SimulationConfig {
    /// Checks the settings, naming the first bad one.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("speed", self.speed),
            ("max-turn-degrees", self.max_turn_degrees),
            ("spawn-min", self.spawn_min),
            ("eat-distance", self.eat_distance),
            ("body-radius", self.body_radius),
            ("sensor-range", self.sensor_range),
            ("sensor-half-angle-degrees", self.sensor_half_angle_degrees),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!(
                    "--{name} = {value} must be a positive finite number"
                ));
            }
        }
        if self.frames == 0 {
            return Err("--frames = 0: at least one frame is needed".into());
        }
        if self.foods < 5 {
            return Err(format!(
                "--foods = {}: at least 5 foods per frame are needed",
                self.foods
            ));
        }
        if self.sensors == 0 {
            return Err("--sensors = 0: at least one sensory cell is needed".into());
        }
        if !(self.noise.is_finite() && self.noise >= 0.0) {
            return Err(format!(
                "--noise = {} must be a non-negative finite number",
                self.noise
            ));
        }
        if !(self.tumble_probability >= 0.0 && self.tumble_probability <= 1.0) {
            return Err(format!(
                "--tumble-probability = {} must be in [0, 1]",
                self.tumble_probability
            ));
        }
        if !(self.spawn_max > self.spawn_min && self.vanish_distance > self.spawn_max) {
            return Err(format!(
                "need spawn-min < spawn-max < vanish-distance, got {} < {} < {}",
                self.spawn_min, self.spawn_max, self.vanish_distance
            ));
        }
        if self.eat_distance >= self.spawn_min {
            return Err(format!(
                "--eat-distance = {} must be below --spawn-min = {}",
                self.eat_distance, self.spawn_min
            ));
        }
        if self.sensor_half_angle_degrees > 180.0 {
            return Err(format!(
                "--sensor-half-angle-degrees = {} must be at most 180",
                self.sensor_half_angle_degrees
            ));
        }
        Ok(())
    }

    /// Whether foods appearing in `frame` lie on the coplanar stretch's plane.
    pub fn in_coplanar_stretch(&self, frame: u64) -> bool {
        frame >= self.coplanar_start && frame - self.coplanar_start < self.coplanar_frames
    }

    /// The settings as TOML, kept with the truth for the record.
    pub fn to_toml(&self) -> String {
        format!(
            "# barytrack simulate settings\nframes = {}\nseed = {}\nfoods = {}\nsensors = {}\nnoise = {:?}\nspeed = {:?}\nmax_turn_degrees = {:?}\ntumble_probability = {:?}\nspawn_min = {:?}\nspawn_max = {:?}\neat_distance = {:?}\nvanish_distance = {:?}\nbody_radius = {:?}\nsensor_range = {:?}\nsensor_half_angle_degrees = {:?}\ncoplanar_start = {}\ncoplanar_frames = {}\n",
            self.frames, self.seed, self.foods, self.sensors, self.noise, self.speed, self.max_turn_degrees,
            self.tumble_probability, self.spawn_min, self.spawn_max, self.eat_distance, self.vanish_distance,
            self.body_radius, self.sensor_range, self.sensor_half_angle_degrees,
            self.coplanar_start, self.coplanar_frames
        )
    }
}
