//! A deterministic partition of work items into shards, balanced by estimated cost:
//! longest processing time first. Items are taken in decreasing cost (ties: the earlier
//! item first) and each goes to the shard with the least cost so far (ties: the lowest
//! shard index). Every shard computes the same partition from the same costs, so no
//! coordination is needed, and no shard's cost exceeds another's by more than the largest
//! item's cost.

/// The shard of every item: `owners[i]` is the shard (0 to `shard_count` − 1) that runs
/// item `i` of `costs`. `shard_count` 0 is taken as 1.
pub fn partition_by_cost(costs: &[u64], shard_count: usize) -> Vec<usize> {
    let shard_count = shard_count.max(1);
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[b].cmp(&costs[a]).then(a.cmp(&b)));
    let mut loads = vec![0u64; shard_count];
    let mut owners = vec![0usize; costs.len()];
    for item in order {
        let lightest = (0..shard_count)
            .min_by(|&a, &b| loads[a].cmp(&loads[b]).then(a.cmp(&b)))
            .unwrap_or(0);
        owners[item] = lightest;
        loads[lightest] = loads[lightest].saturating_add(costs[item]);
    }
    owners
}

/// The summed cost of each shard under `owners`.
pub fn shard_loads(costs: &[u64], owners: &[usize], shard_count: usize) -> Vec<u64> {
    let mut loads = vec![0u64; shard_count.max(1)];
    for (cost, &owner) in costs.iter().zip(owners) {
        if let Some(load) = loads.get_mut(owner) {
            *load = load.saturating_add(*cost);
        }
    }
    loads
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A seeded spread of costs like a lens library's (ghosts × zones).
    fn library_like_costs(count: usize, seed: u64) -> Vec<u64> {
        let mut state = seed;
        (0..count)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                13 + (state >> 33) % 300
            })
            .collect()
    }

    #[test]
    fn the_partition_is_balanced_within_the_largest_item() {
        for (count, shards, seed) in [(40, 8, 1), (7, 3, 2), (100, 16, 3), (5, 8, 4)] {
            let costs = library_like_costs(count, seed);
            let owners = partition_by_cost(&costs, shards);
            assert!(owners.iter().all(|&o| o < shards));
            let loads = shard_loads(&costs, &owners, shards);
            assert_eq!(loads.iter().sum::<u64>(), costs.iter().sum::<u64>());
            let largest = *costs.iter().max().unwrap();
            let (most, least) = (*loads.iter().max().unwrap(), *loads.iter().min().unwrap());
            assert!(most - least <= largest, "{loads:?} largest {largest}");
            // So the busiest shard is within one item of the mean load.
            let mean = (costs.iter().sum::<u64>()).div_ceil(shards as u64);
            assert!(most <= mean + largest, "{most} against mean {mean}");
        }
    }

    #[test]
    fn the_partition_is_deterministic_with_stable_ties() {
        let costs = [5, 5, 5, 5, 9, 0, 1];
        let owners = partition_by_cost(&costs, 3);
        assert_eq!(owners, partition_by_cost(&costs, 3));
        // 9 → shard 0; the 5s in item order → 1, 2, then the lightest (1, the lower index
        // of the two at 5), then 2; 1 → 0 (9 < 10); 0 → 0 (10 = 10 = 10, lowest index).
        assert_eq!(owners, [1, 2, 1, 2, 0, 0, 0]);
        assert_eq!(shard_loads(&costs, &owners, 3), [10, 10, 10]);
        assert_eq!(partition_by_cost(&costs, 1), vec![0; 7]);
        assert!(partition_by_cost(&[], 4).is_empty());
    }
}
