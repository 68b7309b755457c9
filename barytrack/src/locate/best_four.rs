//! Best-conditioned four: among the visible known foods, the set of four whose
//! barycentric system `A = [p1−p4, p2−p4, p3−p4]` has the smallest 2-norm
//! condition number. The search is repeated whenever the set of visible known
//! foods changes (conditioning is invariant under the organism's rigid motion,
//! so it cannot change otherwise except through noise) or the chosen set's
//! condition exceeds the limit.

use crate::locate::paper::barycentric_solution;
use crate::locate::reference_selection::{
    best_conditioned, spread_candidates, MAX_SEARCH_CANDIDATES,
};
use crate::locate::{MethodSolution, VisibleKnownFood};

#[derive(Debug, Clone, Default)]
pub struct BestFourMethod {
    searched_for: Vec<u64>,
    chosen: Option<[u64; 4]>,
    scratch: Vec<u64>,
}

impl BestFourMethod {
    pub fn solve(
        &mut self,
        visible: &[VisibleKnownFood],
        max_condition: f64,
        references: &mut Vec<u64>,
    ) -> MethodSolution {
        self.scratch.clear();
        self.scratch.extend(visible.iter().map(|v| v.item));
        self.scratch.sort_unstable();
        let index_of = |item: u64| visible.iter().position(|v| v.item == item);
        if self.scratch == self.searched_for {
            if let Some(ids) = self.chosen {
                if let [Some(a), Some(b), Some(c), Some(d)] = ids.map(index_of) {
                    let solution = barycentric_solution(visible, [a, b, c, d], max_condition);
                    if !solution.degenerate {
                        references.extend_from_slice(&ids);
                        return solution;
                    }
                }
            }
        }
        let mut by_id: Vec<usize> = (0..visible.len()).collect();
        by_id.sort_by_key(|&i| visible[i].item);
        let pool = spread_candidates(visible, &by_id, MAX_SEARCH_CANDIDATES);
        let (set, _) = best_conditioned(visible, &pool).expect("at least four visible known foods");
        let ids = set.map(|i| visible[i].item);
        self.chosen = Some(ids);
        std::mem::swap(&mut self.searched_for, &mut self.scratch);
        references.extend_from_slice(&ids);
        barycentric_solution(visible, set, max_condition)
    }
}
