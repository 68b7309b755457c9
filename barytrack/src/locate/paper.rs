//! The paper's method (Bodonyi & Kunkli, VCIBA 2020): four reference foods
//! with known global positions are kept from frame to frame; in each frame the
//! organism's barycentric coordinates relative to them give its global
//! position. When a reference disappears (or the set becomes degenerate), the
//! references still visible are kept and the missing ones are replaced by
//! other known foods, lowest item id first (the longest-known foods), taking
//! the first set whose condition number is acceptable.

use crate::barycentric::BarycentricFrame;
use crate::locate::reference_selection::{
    best_completion, best_conditioned, spread_candidates, MAX_SEARCH_CANDIDATES,
};
use crate::locate::{FrameMap, MethodSolution, VisibleKnownFood};

#[derive(Debug, Clone, Default)]
pub struct PaperMethod {
    references: Option<[u64; 4]>,
}

impl PaperMethod {
    pub fn solve(
        &mut self,
        visible: &[VisibleKnownFood],
        max_condition: f64,
        references: &mut Vec<u64>,
    ) -> MethodSolution {
        let index_of = |item: u64| visible.iter().position(|v| v.item == item);
        if let Some(current) = self.references {
            let indices = current.map(index_of);
            if let [Some(a), Some(b), Some(c), Some(d)] = indices {
                let solution = barycentric_solution(visible, [a, b, c, d], max_condition);
                if !solution.degenerate {
                    references.extend_from_slice(&current);
                    return solution;
                }
            }
        }
        let kept: Vec<usize> = match self.references {
            Some(current) => current.iter().filter_map(|&item| index_of(item)).collect(),
            None => Vec::new(),
        };
        let mut by_id: Vec<usize> = (0..visible.len()).collect();
        by_id.sort_by_key(|&i| visible[i].item);
        let others: Vec<usize> = by_id
            .iter()
            .copied()
            .filter(|i| !kept.contains(i))
            .collect();
        let completion = if kept.len() < 4 {
            best_completion(
                visible,
                &kept,
                &spread_candidates(visible, &others, MAX_SEARCH_CANDIDATES),
            )
            .filter(|(_, c)| *c <= max_condition)
        } else {
            None
        };
        let chosen = completion.or_else(|| {
            best_conditioned(
                visible,
                &spread_candidates(visible, &by_id, MAX_SEARCH_CANDIDATES),
            )
        });
        let (set, _) = chosen.expect("at least four visible known foods");
        let ids = set.map(|i| visible[i].item);
        self.references = Some(ids);
        references.extend_from_slice(&ids);
        barycentric_solution(visible, set, max_condition)
    }
}

/// The barycentric map of one reference set in this frame.
pub fn barycentric_solution(
    visible: &[VisibleKnownFood],
    set: [usize; 4],
    max_condition: f64,
) -> MethodSolution {
    let frame = BarycentricFrame::new(&set.map(|i| visible[i].local));
    let condition = frame.condition();
    MethodSolution {
        map: FrameMap::Barycentric {
            frame,
            globals: set.map(|i| visible[i].global),
        },
        condition,
        degenerate: crate::geometry::condition_exceeds(condition, max_condition),
    }
}
