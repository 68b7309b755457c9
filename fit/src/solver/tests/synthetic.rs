//! Deterministic synthetic data for the solver tests.

use crate::solver::{FitSystem, Monomial};

/// SplitMix64 pseudo-random numbers (Steele, Lea & Flood 2014).
pub(crate) struct Random(u64);

impl Random {
    pub(crate) fn new(seed: u64) -> Random {
        Random(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [low, high).
    pub(crate) fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    /// Standard normal (Box–Muller).
    pub(crate) fn normal(&mut self) -> f64 {
        let u = 1.0 - self.unit();
        let v = self.unit();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// A point uniform in [−1, 1]⁴.
    pub(crate) fn cube_point(&mut self) -> [f64; 4] {
        [
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
        ]
    }

    /// A lens-like point: (x_p, y_p) uniform in the unit disk, then (x_p, y_p, r_p, 1 − r_p).
    pub(crate) fn pupil_point(&mut self) -> [f64; 4] {
        loop {
            let x = self.uniform(-1.0, 1.0);
            let y = self.uniform(-1.0, 1.0);
            let r = x.hypot(y);
            if r <= 1.0 {
                return [x, y, r, 1.0 - r];
            }
        }
    }
}

pub(crate) fn m(exponents: [u8; 4]) -> Monomial {
    Monomial::new(exponents)
}

/// Σ_k c_k v_k(u).
pub(crate) fn polynomial(monomials: &[Monomial], coefficients: &[f64], u: &[f64; 4]) -> f64 {
    crate::solver::evaluate_polynomial(monomials, coefficients, u)
}

/// `systems` systems of `samples` points uniform in [−1, 1]⁴ whose targets are the
/// polynomial with `monomials` and per-system coefficients from `coefficients(system,
/// term)`, plus Gaussian noise of standard deviation `noise`; unit weights.
pub(crate) fn polynomial_systems(
    seed: u64,
    monomials: &[Monomial],
    coefficients: impl Fn(usize, usize) -> f64,
    systems: usize,
    samples: usize,
    noise: f64,
) -> Vec<FitSystem> {
    let mut random = Random::new(seed);
    (0..systems)
        .map(|system| {
            let c: Vec<f64> = (0..monomials.len())
                .map(|k| coefficients(system, k))
                .collect();
            let inputs: Vec<[f64; 4]> = (0..samples).map(|_| random.cube_point()).collect();
            let targets = inputs
                .iter()
                .map(|u| polynomial(monomials, &c, u) + noise * random.normal())
                .collect();
            FitSystem::unweighted(inputs, targets).unwrap()
        })
        .collect()
}

/// A smooth non-polynomial "ray transfer" per system on lens-like inputs (odd in x_p),
/// with unit weights: no finite monomial set fits it exactly.
pub(crate) fn smooth_systems(seed: u64, systems: usize, samples: usize) -> Vec<FitSystem> {
    let mut random = Random::new(seed);
    (0..systems)
        .map(|system| {
            let angle = system as f64 / systems.max(1) as f64;
            let inputs: Vec<[f64; 4]> = (0..samples).map(|_| random.pupil_point()).collect();
            let targets = inputs
                .iter()
                .map(|u| {
                    let (x, y, r) = (u[0], u[1], u[2]);
                    x * (1.3 + 0.4 * angle) * (1.0 + 0.2 * r * r + 0.05 * (3.0 * y).sin() * angle)
                        / (1.0 + 0.1 * y * angle)
                })
                .collect();
            FitSystem::unweighted(inputs, targets).unwrap()
        })
        .collect()
}

/// Relative difference |a − b| / max(|b|, floor).
pub(crate) fn relative_difference(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}
