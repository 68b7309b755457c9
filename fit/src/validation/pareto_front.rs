//! The Pareto front of (cost, error) points: a point is on the front when no other point is
//! at most as costly and at most as wrong, and strictly better in one of the two.

/// For each point `(cost, error)`, whether it is on the Pareto front (both minimized).
/// Points with a non-finite coordinate are never on the front.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(cost, error)| {
            cost.is_finite()
                && error.is_finite()
                && !points.iter().any(|&(c, e)| {
                    c.is_finite()
                        && e.is_finite()
                        && c <= cost
                        && e <= error
                        && (c < cost || e < error)
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dominated_points_are_off_the_front() {
        let points = [
            (1.0, 10.0),
            (2.0, 5.0),
            (3.0, 6.0),
            (4.0, 1.0),
            (4.0, 1.0),
            (f64::NAN, 0.0),
        ];
        assert_eq!(
            pareto_front(&points),
            vec![true, true, false, true, true, false]
        );
    }
}
