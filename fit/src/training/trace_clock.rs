//! Thread-seconds spent tracing training grids, summed over every thread that traced: the
//! "trace" phase of a fit's breakdown (it runs inside the parallel selection and zone
//! loops, so it is counted as work, not as wall time).

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// An accumulator of nanoseconds, shared by the threads that trace one ghost.
#[derive(Debug, Default)]
pub struct TraceClock {
    nanoseconds: AtomicU64,
}

impl TraceClock {
    /// Runs `work` and adds its duration on this thread.
    pub fn time<T>(&self, work: impl FnOnce() -> T) -> T {
        let start = Instant::now();
        let value = work();
        let elapsed = start.elapsed().as_nanos().min(u64::MAX as u128) as u64;
        self.nanoseconds.fetch_add(elapsed, Ordering::Relaxed);
        value
    }

    /// Thread-seconds so far.
    pub fn seconds(&self) -> f64 {
        self.nanoseconds.load(Ordering::Relaxed) as f64 * 1e-9
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_adds_the_duration_of_the_work() {
        let clock = TraceClock::default();
        let value = clock.time(|| {
            std::thread::sleep(std::time::Duration::from_millis(20));
            7
        });
        assert_eq!(value, 7);
        let first = clock.seconds();
        assert!(first >= 0.019, "{first}");
        clock.time(|| std::thread::sleep(std::time::Duration::from_millis(10)));
        assert!(clock.seconds() >= first + 0.009);
    }
}
