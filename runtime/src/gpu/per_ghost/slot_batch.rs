//! The grids (ghost × wavelength slots) evaluated and drawn together: as many as the ray
//! buffer holds under the device's storage binding limit.

/// One batch of slots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct SlotBatch {
    /// First slot of the batch.
    pub slot_base: u32,
    /// Slots in the batch.
    pub slot_count: u32,
}

/// The batches of `slots` slots, `batch_slots` at a time (at least 1).
pub(crate) fn slot_batches(slots: u64, batch_slots: u64) -> Vec<SlotBatch> {
    let batch_slots = batch_slots.max(1);
    (0..slots.div_ceil(batch_slots))
        .map(|batch| SlotBatch {
            slot_base: (batch * batch_slots) as u32,
            slot_count: (slots - batch * batch_slots).min(batch_slots) as u32,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_cover_every_slot_once() {
        let batches = slot_batches(9, 2);
        assert_eq!(batches.len(), 5);
        assert_eq!(
            batches[4],
            SlotBatch {
                slot_base: 8,
                slot_count: 1
            }
        );
        assert_eq!(batches.iter().map(|b| b.slot_count).sum::<u32>(), 9);
    }
}
