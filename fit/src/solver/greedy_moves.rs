//! Candidate moves of the greedy search: expansion (add a term near the set, raise an
//! exponent in place, the next pure power), reduction (lower an exponent, drop a term)
//! and, at the term budget, replacement of a term by a candidate.
//!
//! Candidates are the admissible monomials within L1 exponent distance `reach` of a term
//! of the set ("neighbours"; under a parity restriction a step in u_0 changes its exponent
//! by 2, the smallest change that keeps the parity), plus the next pure power of each
//! input and the constant. Every list is in a fixed order, so ties resolve by index.

use super::candidate_scoring::SystemScores;
use super::greedy_config::GreedyConfig;
use super::greedy_result::MoveKind;
use super::monomial::{Monomial, INPUT_COUNT};
use super::parity::parity_admits;

/// Where a move's predicted residual is found in [`SystemScores`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ScoreSource {
    /// Drop term `.0` of the set.
    Drop(usize),
    /// Add pool candidate `.0`.
    Add(usize),
    /// Replace term `.0` by pool candidate `.1`.
    Replace(usize, usize),
}

impl ScoreSource {
    /// The predicted (unregularized) residual of this move in one system's scores.
    pub(crate) fn residual(self, scores: &SystemScores, pool_len: usize) -> f64 {
        match self {
            ScoreSource::Drop(term) => scores.drop[term],
            ScoreSource::Add(candidate) => scores.add[candidate],
            ScoreSource::Replace(term, candidate) => scores.replace[term * pool_len + candidate],
        }
    }
}

/// A move to score: what it does and where its prediction is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct CandidateMove {
    pub(crate) kind: MoveKind,
    pub(crate) source: ScoreSource,
}

/// Whether `monomial` respects the exponent bound and the parity restriction.
pub(crate) fn admissible(monomial: &Monomial, config: &GreedyConfig) -> bool {
    monomial.max_exponent() <= config.max_exponent
        && parity_admits(config.parity_in_first_input, monomial)
}

/// The exponent step of `variable` (2 for u_0 under a parity restriction, else 1).
fn step(variable: usize, config: &GreedyConfig) -> i8 {
    if variable == 0 && config.parity_in_first_input.is_some() {
        2
    } else {
        1
    }
}

/// Exponent offsets with 1 ≤ Σ|d_j| ≤ reach, in u_0 scaled by its step.
fn neighbour_offsets(reach: u8, config: &GreedyConfig) -> Vec<[i8; INPUT_COUNT]> {
    let r = reach as i8;
    let mut offsets = Vec::new();
    for a in -r..=r {
        for b in -r..=r {
            for c in -r..=r {
                for d in -r..=r {
                    let distance = a.abs() + b.abs() + c.abs() + d.abs();
                    if distance >= 1 && distance <= r {
                        offsets.push([a * step(0, config), b, c, d]);
                    }
                }
            }
        }
    }
    offsets
}

/// The candidate monomials (not in `set`) within `reach` of the set, plus the next pure
/// power of each input and the constant, admissible and sorted.
pub(crate) fn candidate_pool(set: &[Monomial], reach: u8, config: &GreedyConfig) -> Vec<Monomial> {
    let mut pool = Vec::new();
    for term in set {
        for offset in neighbour_offsets(reach, config) {
            if let Some(candidate) = term.offset(offset, config.max_exponent) {
                pool.push(candidate);
            }
        }
    }
    for variable in 0..INPUT_COUNT {
        let highest = set
            .iter()
            .filter(|m| m.pure_power_variable() == Some(variable))
            .map(|m| m.exponents[variable])
            .max()
            .unwrap_or(0);
        if let Some(next) = (highest + 1..=config.max_exponent)
            .map(|e| Monomial::pure_power(variable, e))
            .find(|m| admissible(m, config))
        {
            pool.push(next);
        }
    }
    pool.push(Monomial::CONSTANT);
    pool.retain(|m| admissible(m, config) && !set.contains(m));
    pool.sort();
    pool.dedup();
    pool
}

/// The candidates new at `reach`: the pool at `reach` without the pool at `reach − 1`
/// (those were scored in the round before, with the same set, and none helped).
pub(crate) fn candidate_ring(set: &[Monomial], reach: u8, config: &GreedyConfig) -> Vec<Monomial> {
    let pool = candidate_pool(set, reach, config);
    if reach <= 1 {
        return pool;
    }
    let inner = candidate_pool(set, reach - 1, config);
    pool.into_iter()
        .filter(|m| inner.binary_search(m).is_err())
        .collect()
}

/// Drop moves, one per term (none for a single-term set).
pub(crate) fn drop_moves(set: &[Monomial]) -> Vec<CandidateMove> {
    if set.len() < 2 {
        return Vec::new();
    }
    set.iter()
        .enumerate()
        .map(|(term, &removed)| CandidateMove {
            kind: MoveKind::DropTerm { removed },
            source: ScoreSource::Drop(term),
        })
        .collect()
}

/// The in-place kind of replacing `term` by `candidate`, if `candidate` is one exponent
/// step up or down from it.
fn in_place_kind(term: Monomial, candidate: Monomial, config: &GreedyConfig) -> Option<MoveKind> {
    for variable in 0..INPUT_COUNT {
        let mut delta = [0i8; INPUT_COUNT];
        delta[variable] = step(variable, config);
        if term.offset(delta, config.max_exponent) == Some(candidate) {
            return Some(MoveKind::RaiseExponent {
                term,
                variable,
                result: candidate,
            });
        }
        delta[variable] = -delta[variable];
        if term.offset(delta, config.max_exponent) == Some(candidate) {
            return Some(MoveKind::LowerExponent {
                term,
                variable,
                result: candidate,
            });
        }
    }
    None
}

/// Moves that may lower Ω: adds (below the budget), in-place raises and lowers, and
/// replacements of any term by any candidate (at the budget).
pub(crate) fn improving_moves(
    set: &[Monomial],
    pool: &[Monomial],
    config: &GreedyConfig,
) -> Vec<CandidateMove> {
    let mut moves = Vec::new();
    let at_budget = set.len() >= config.max_terms;
    if !at_budget {
        moves.extend(
            pool.iter()
                .enumerate()
                .map(|(candidate, &added)| CandidateMove {
                    kind: MoveKind::AddTerm { added },
                    source: ScoreSource::Add(candidate),
                }),
        );
    }
    for (term, &removed) in set.iter().enumerate() {
        for (candidate, &added) in pool.iter().enumerate() {
            let kind = match in_place_kind(removed, added, config) {
                Some(kind) => kind,
                None if at_budget => MoveKind::ReplaceTerm { removed, added },
                None => continue,
            };
            moves.push(CandidateMove {
                kind,
                source: ScoreSource::Replace(term, candidate),
            });
        }
    }
    moves
}

/// The sorted set after `kind`.
pub(crate) fn apply_move(set: &[Monomial], kind: &MoveKind) -> Vec<Monomial> {
    let mut next = set.to_vec();
    let (removed, added) = match *kind {
        MoveKind::AddTerm { added } => (None, Some(added)),
        MoveKind::RaiseExponent { term, result, .. }
        | MoveKind::LowerExponent { term, result, .. } => (Some(term), Some(result)),
        MoveKind::DropTerm { removed } | MoveKind::PruneTerm { removed } => (Some(removed), None),
        MoveKind::ReplaceTerm { removed, added } => (Some(removed), Some(added)),
    };
    if let Some(removed) = removed {
        next.retain(|m| *m != removed);
    }
    if let Some(added) = added {
        next.push(added);
    }
    next.sort();
    next
}

/// Admissible monomials of total degree ≤ `start_max_degree`, sorted.
pub(crate) fn start_candidates(config: &GreedyConfig) -> Vec<Monomial> {
    let top = config
        .start_max_degree
        .min(config.max_exponent.saturating_mul(INPUT_COUNT as u8));
    let mut candidates = Vec::new();
    for a in 0..=top {
        for b in 0..=top - a {
            for c in 0..=top - a - b {
                for d in 0..=top - a - b - c {
                    let monomial = Monomial::new([a, b, c, d]);
                    if admissible(&monomial, config) {
                        candidates.push(monomial);
                    }
                }
            }
        }
    }
    candidates.sort();
    candidates
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::Parity;

    fn m(exponents: [u8; 4]) -> Monomial {
        Monomial::new(exponents)
    }

    #[test]
    fn pool_of_the_constant_at_reach_one_is_the_linear_terms() {
        let config = GreedyConfig::default();
        let pool = candidate_pool(&[Monomial::CONSTANT], 1, &config);
        assert_eq!(
            pool,
            vec![
                m([0, 0, 0, 1]),
                m([0, 0, 1, 0]),
                m([0, 1, 0, 0]),
                m([1, 0, 0, 0])
            ]
        );
    }

    #[test]
    fn pool_includes_next_pure_power_and_constant_and_excludes_set() {
        let config = GreedyConfig::default();
        let set = [m([0, 0, 2, 0]), m([1, 1, 0, 0])];
        let pool = candidate_pool(&set, 1, &config);
        for expected in [
            m([0, 0, 3, 0]),
            m([0, 0, 1, 0]),
            m([2, 1, 0, 0]),
            m([1, 0, 0, 0]),
            Monomial::CONSTANT,
        ] {
            assert!(pool.contains(&expected), "missing {expected}");
        }
        // The next pure powers of inputs absent from the set start at exponent 1.
        assert!(pool.contains(&m([0, 0, 0, 1])));
        assert!(!pool.iter().any(|p| set.contains(p)));
        assert!(pool.windows(2).all(|w| w[0] < w[1]));
        // Reach 2 contains reach 1.
        let wider = candidate_pool(&set, 2, &config);
        assert!(pool.iter().all(|p| wider.contains(p)));
        assert!(wider.contains(&m([0, 0, 4, 0])) && !pool.contains(&m([0, 0, 4, 0])));
        let ring = candidate_ring(&set, 2, &config);
        assert_eq!(ring.len() + pool.len(), wider.len());
        assert!(ring.iter().all(|r| wider.contains(r) && !pool.contains(r)));
        assert_eq!(candidate_ring(&set, 1, &config), pool);
    }

    #[test]
    fn parity_restriction_steps_u0_by_two() {
        let config = GreedyConfig {
            parity_in_first_input: Some(Parity::Odd),
            ..GreedyConfig::default()
        };
        let pool = candidate_pool(&[m([1, 0, 0, 0])], 1, &config);
        assert_eq!(
            pool,
            vec![
                m([1, 0, 0, 1]),
                m([1, 0, 1, 0]),
                m([1, 1, 0, 0]),
                m([3, 0, 0, 0])
            ]
        );
        let moves = improving_moves(&[m([1, 0, 0, 0])], &pool, &config);
        assert!(moves.contains(&CandidateMove {
            kind: MoveKind::RaiseExponent {
                term: m([1, 0, 0, 0]),
                variable: 0,
                result: m([3, 0, 0, 0])
            },
            source: ScoreSource::Replace(0, 3),
        }));
        assert_eq!(
            start_candidates(&config),
            vec![
                m([1, 0, 0, 0]),
                m([1, 0, 0, 1]),
                m([1, 0, 1, 0]),
                m([1, 1, 0, 0])
            ]
        );
    }

    #[test]
    fn replacements_only_at_budget() {
        let set = [m([1, 0, 0, 0]), m([0, 1, 0, 0])];
        let below = GreedyConfig::default();
        let at = GreedyConfig {
            max_terms: 2,
            ..GreedyConfig::default()
        };
        let pool = candidate_pool(&set, 1, &below);
        let count = |moves: &[CandidateMove], f: fn(&MoveKind) -> bool| {
            moves.iter().filter(|c| f(&c.kind)).count()
        };
        let below_moves = improving_moves(&set, &pool, &below);
        let at_moves = improving_moves(&set, &pool, &at);
        assert_eq!(
            count(&below_moves, |k| matches!(k, MoveKind::AddTerm { .. })),
            pool.len()
        );
        assert_eq!(
            count(&below_moves, |k| matches!(k, MoveKind::ReplaceTerm { .. })),
            0
        );
        assert_eq!(
            count(&at_moves, |k| matches!(k, MoveKind::AddTerm { .. })),
            0
        );
        let in_place = count(&at_moves, |k| {
            matches!(
                k,
                MoveKind::RaiseExponent { .. } | MoveKind::LowerExponent { .. }
            )
        });
        assert_eq!(
            in_place,
            count(&below_moves, |k| matches!(
                k,
                MoveKind::RaiseExponent { .. } | MoveKind::LowerExponent { .. }
            ))
        );
        assert_eq!(at_moves.len(), set.len() * pool.len());
    }

    #[test]
    fn apply_move_keeps_the_set_sorted() {
        let set = vec![Monomial::CONSTANT, m([1, 0, 0, 0])];
        let next = apply_move(
            &set,
            &MoveKind::RaiseExponent {
                term: m([1, 0, 0, 0]),
                variable: 2,
                result: m([1, 0, 1, 0]),
            },
        );
        assert_eq!(next, vec![Monomial::CONSTANT, m([1, 0, 1, 0])]);
        let next = apply_move(
            &next,
            &MoveKind::AddTerm {
                added: m([0, 1, 0, 0]),
            },
        );
        assert_eq!(
            next,
            vec![Monomial::CONSTANT, m([0, 1, 0, 0]), m([1, 0, 1, 0])]
        );
        let next = apply_move(
            &next,
            &MoveKind::DropTerm {
                removed: Monomial::CONSTANT,
            },
        );
        assert_eq!(next, vec![m([0, 1, 0, 0]), m([1, 0, 1, 0])]);
    }
}
