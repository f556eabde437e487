//! [`Shard`]: one of `count` interleaved, disjoint parts of a sweep's runs.

/// One of `count` disjoint parts of a sweep's runs (`index` from 0): the runs `r` with
/// `r % count == index`.
///
/// Interleaving spreads every grid point's runs over all shards, so a swept key that makes
/// some points much slower than others (a law, a particle count) does not pile the slow
/// runs into one shard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    index: u64,
    count: u64,
}

impl Shard {
    /// The whole sweep: shard 0 of 1.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Shard `index` of `count`; `None` unless `count >= 1` and `index < count`.
    pub fn new(index: u64, count: u64) -> Option<Self> {
        (count >= 1 && index < count).then_some(Self { index, count })
    }

    /// This shard's index, from 0.
    pub fn index(self) -> u64 {
        self.index
    }

    /// The number of shards.
    pub fn count(self) -> u64 {
        self.count
    }

    /// Whether run `run` belongs to this shard (`run % count == index`).
    pub fn holds(self, run: u64) -> bool {
        run % self.count == self.index
    }

    /// How many of `total` runs this shard holds (0 when there are more shards than runs).
    pub fn run_count(self, total: u64) -> u64 {
        total.saturating_sub(self.index).div_ceil(self.count)
    }

    /// The `j`-th run of this shard: `index + j count`.
    pub fn run(self, j: u64) -> u64 {
        self.index + j * self.count
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_runs_interleaved() {
        for total in [0u64, 1, 5, 10, 11] {
            for count in 1..=6 {
                let mut seen = vec![0; total as usize];
                for k in 0..count {
                    let s = Shard::new(k, count).unwrap();
                    for j in 0..s.run_count(total) {
                        let r = s.run(j);
                        assert!(r < total && s.holds(r));
                        seen[r as usize] += 1;
                    }
                }
                assert!(seen.iter().all(|&n| n == 1), "{total} runs, {count} shards");
            }
        }
        let s = Shard::new(1, 3).unwrap();
        assert_eq!(
            (0..s.run_count(8)).map(|j| s.run(j)).collect::<Vec<_>>(),
            [1, 4, 7]
        );
        assert!(Shard::new(3, 3).is_none());
        assert!(Shard::new(0, 0).is_none());
    }
}
