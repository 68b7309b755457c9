//! The few complex operations the thin-film reflectance needs.

use std::ops::{Add, Div, Mul, Sub};

/// A complex number re + i·im.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    /// re + i·im.
    pub const fn new(re: f64, im: f64) -> Self {
        Complex { re, im }
    }

    /// A real number.
    pub const fn real(re: f64) -> Self {
        Complex { re, im: 0.0 }
    }

    /// |z|².
    pub fn norm_squared(self) -> f64 {
        self.re * self.re + self.im * self.im
    }

    /// The principal square root (non-negative real part; for a negative real argument,
    /// +i·sqrt(−x), the branch of an evanescent wave decaying forward).
    pub fn sqrt(self) -> Complex {
        let modulus = self.norm_squared().sqrt();
        let re = ((modulus + self.re) * 0.5).max(0.0).sqrt();
        let im_magnitude = ((modulus - self.re) * 0.5).max(0.0).sqrt();
        Complex::new(
            re,
            if self.im < 0.0 {
                -im_magnitude
            } else {
                im_magnitude
            },
        )
    }

    /// e^(i·phase) · exp(−decay) for z = phase + i·decay: exp(i z).
    pub fn exp_i(self) -> Complex {
        let scale = (-self.im).exp();
        Complex::new(scale * self.re.cos(), scale * self.re.sin())
    }
}

impl Add for Complex {
    type Output = Complex;
    fn add(self, o: Complex) -> Complex {
        Complex::new(self.re + o.re, self.im + o.im)
    }
}

impl Sub for Complex {
    type Output = Complex;
    fn sub(self, o: Complex) -> Complex {
        Complex::new(self.re - o.re, self.im - o.im)
    }
}

impl Mul for Complex {
    type Output = Complex;
    fn mul(self, o: Complex) -> Complex {
        Complex::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

impl Mul<f64> for Complex {
    type Output = Complex;
    fn mul(self, s: f64) -> Complex {
        Complex::new(self.re * s, self.im * s)
    }
}

impl Div for Complex {
    type Output = Complex;
    fn div(self, o: Complex) -> Complex {
        let d = o.norm_squared();
        Complex::new(
            (self.re * o.re + self.im * o.im) / d,
            (self.im * o.re - self.re * o.im) / d,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_root_squares_back() {
        for z in [
            Complex::new(3.0, 4.0),
            Complex::new(-2.0, 0.0),
            Complex::new(0.5, -1.5),
        ] {
            let r = z.sqrt();
            let back = r * r;
            assert!((back.re - z.re).abs() < 1e-12 && (back.im - z.im).abs() < 1e-12);
            assert!(r.re >= 0.0);
        }
        assert_eq!(Complex::real(-4.0).sqrt(), Complex::new(0.0, 2.0));
    }
}
