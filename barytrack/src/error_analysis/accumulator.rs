//! Running error statistics of one method, in bounded memory.

/// Keeps a curve of at most `2 * LIMIT` points by merging neighbours: each
/// kept point is the largest `y` over a bucket of consecutive `x` values.
#[derive(Debug, Clone, Default)]
pub struct Decimator {
    points: Vec<(f64, f64)>,
    bucket: u64,
    pending: Option<(f64, f64)>,
    in_bucket: u64,
}

const LIMIT: usize = 2048;

impl Decimator {
    pub fn push(&mut self, x: f64, y: f64) {
        if self.bucket == 0 {
            self.bucket = 1;
        }
        self.pending = Some(match self.pending {
            Some((px, py)) => (px, py.max(y)),
            None => (x, y),
        });
        self.in_bucket += 1;
        if self.in_bucket >= self.bucket {
            self.points.extend(self.pending.take());
            self.in_bucket = 0;
        }
        if self.points.len() >= 2 * LIMIT {
            self.points = self
                .points
                .chunks(2)
                .map(|c| {
                    (
                        c[0].0,
                        c.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max),
                    )
                })
                .collect();
            self.bucket *= 2;
        }
    }

    pub fn points(&self) -> Vec<(f64, f64)> {
        let mut out = self.points.clone();
        out.extend(self.pending);
        out
    }
}

/// Error statistics of one method over one run.
#[derive(Debug, Clone, Default)]
pub struct ErrorAccumulator {
    frames: u64,
    sum_squared_position: f64,
    max_position: f64,
    last_position: f64,
    sum_squared_angle: f64,
    max_angle: f64,
    switches: u64,
    degenerate: u64,
    fallback: u64,
    inconsistent: u64,
    first_inconsistent: Option<u64>,
    regression: [f64; 5],
    jump_at_switch: (f64, u64),
    step_elsewhere: (f64, u64),
    previous_error: Option<f64>,
    food_sum_squared: f64,
    food_max: f64,
    foods: u64,
    pub per_frame: Decimator,
    pub per_switch: Decimator,
}

/// Summary of one method's errors (lengths in the run's unit, angles in degrees).
#[derive(Debug, Clone, PartialEq)]
pub struct MethodErrors {
    pub frames: u64,
    pub rms_position: f64,
    pub max_position: f64,
    pub final_position: f64,
    pub rms_angle_degrees: f64,
    pub max_angle_degrees: f64,
    pub foods: u64,
    pub rms_food: f64,
    pub max_food: f64,
    pub switches: u64,
    pub degenerate_frames: u64,
    /// Frames solved by the rigid fallback.
    pub fallback_frames: u64,
    /// Frames flagged `inconsistent`, and the first of them.
    pub inconsistent_frames: u64,
    pub first_inconsistent_frame: Option<u64>,
    /// Least-squares slope of the position error against the number of
    /// reference switches so far: the drift each switch adds.
    pub drift_per_switch: f64,
    /// Mean change of the position error from the previous frame, at frames
    /// with a reference switch and at the others.
    pub mean_jump_at_switch: f64,
    pub mean_step_elsewhere: f64,
}

impl ErrorAccumulator {
    /// Adds one frame's position error, orientation error (radians) and
    /// whether its references changed.
    pub fn add_frame(
        &mut self,
        frame: u64,
        position_error: f64,
        angle_error: f64,
        switch: bool,
        degenerate: bool,
    ) {
        self.frames += 1;
        self.sum_squared_position += position_error * position_error;
        self.max_position = self.max_position.max(position_error);
        self.last_position = position_error;
        self.sum_squared_angle += angle_error * angle_error;
        self.max_angle = self.max_angle.max(angle_error);
        self.switches += switch as u64;
        self.degenerate += degenerate as u64;
        let s = self.switches as f64;
        let r = &mut self.regression;
        r[0] += 1.0;
        r[1] += s;
        r[2] += position_error;
        r[3] += s * s;
        r[4] += s * position_error;
        if let Some(previous) = self.previous_error {
            let step = (position_error - previous).abs();
            let slot = if switch {
                &mut self.jump_at_switch
            } else {
                &mut self.step_elsewhere
            };
            slot.0 += step;
            slot.1 += 1;
        }
        self.previous_error = Some(position_error);
        self.per_frame.push(frame as f64, position_error);
        if switch {
            self.per_switch.push(s, position_error);
        }
    }

    /// Counts a frame's fallback and consistency flags.
    pub fn add_flags(&mut self, frame: u64, fallback: bool, inconsistent: bool) {
        self.fallback += fallback as u64;
        self.inconsistent += inconsistent as u64;
        if inconsistent {
            self.first_inconsistent.get_or_insert(frame);
        }
    }

    pub fn add_food(&mut self, error: f64) {
        self.foods += 1;
        self.food_sum_squared += error * error;
        self.food_max = self.food_max.max(error);
    }

    pub fn summary(&self) -> MethodErrors {
        let n = self.frames.max(1) as f64;
        let r = &self.regression;
        let denominator = r[0] * r[3] - r[1] * r[1];
        let slope = if denominator > 0.0 {
            (r[0] * r[4] - r[1] * r[2]) / denominator
        } else {
            0.0
        };
        let mean = |(sum, count): (f64, u64)| if count > 0 { sum / count as f64 } else { 0.0 };
        MethodErrors {
            frames: self.frames,
            rms_position: (self.sum_squared_position / n).sqrt(),
            max_position: self.max_position,
            final_position: self.last_position,
            rms_angle_degrees: (self.sum_squared_angle / n).sqrt().to_degrees(),
            max_angle_degrees: self.max_angle.to_degrees(),
            foods: self.foods,
            rms_food: if self.foods > 0 {
                (self.food_sum_squared / self.foods as f64).sqrt()
            } else {
                0.0
            },
            max_food: self.food_max,
            switches: self.switches,
            degenerate_frames: self.degenerate,
            fallback_frames: self.fallback,
            inconsistent_frames: self.inconsistent,
            first_inconsistent_frame: self.first_inconsistent,
            drift_per_switch: slope,
            mean_jump_at_switch: mean(self.jump_at_switch),
            mean_step_elsewhere: mean(self.step_elsewhere),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_a_known_sequence() {
        let mut a = ErrorAccumulator::default();
        // Error grows by 0.5 at each switch (every other frame) and is flat otherwise.
        for k in 0..10u64 {
            let switches_after = k.div_ceil(2);
            a.add_frame(k, 0.5 * switches_after as f64, 0.0, k % 2 == 1, false);
        }
        let s = a.summary();
        assert_eq!(s.switches, 5);
        assert!(
            (s.drift_per_switch - 0.5).abs() < 1e-12,
            "{}",
            s.drift_per_switch
        );
        assert!((s.mean_jump_at_switch - 0.5).abs() < 1e-12);
        assert_eq!(s.mean_step_elsewhere, 0.0);
        assert_eq!(s.max_position, 2.5);
        assert_eq!(s.final_position, 2.5);
    }

    #[test]
    fn decimation_keeps_the_maximum_and_bounds_the_size() {
        let mut d = Decimator::default();
        for k in 0..100_000u64 {
            d.push(
                k as f64,
                if k == 77_777 {
                    5.0
                } else {
                    (k % 7) as f64 * 0.1
                },
            );
        }
        let points = d.points();
        assert!(points.len() <= 2 * LIMIT + 1, "{}", points.len());
        assert!(points.iter().any(|p| p.1 == 5.0));
        assert!(points.windows(2).all(|w| w[0].0 < w[1].0));
    }
}
