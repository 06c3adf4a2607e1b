//! Running a sweep: the rows of a range of lifters computed on every core (rayon) a chunk
//! at a time and written in index order as each chunk completes, so that memory stays
//! bounded whatever the population, the bytes are the same for any thread count, and a stop
//! between chunks leaves a complete CSV of the lifters done.

use std::io::Write;
use std::ops::Range;
use std::str::FromStr;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use super::{Population, Row, Summary, SweepError, What};

/// The lifters computed between two writes: enough to keep every core busy, few enough that
/// a stop is heard within a second or two.
const CHUNK: u64 = 256;

/// A deterministic part of a population: shard K of N (1 ≤ K ≤ N) holds the lifters
/// [⌊(K − 1) n / N⌋, ⌊K n / N⌋), so that the N shards' rows, in order, are the whole's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: u64,
    pub n: u64,
}

impl FromStr for Shard {
    type Err = SweepError;

    fn from_str(text: &str) -> Result<Shard, SweepError> {
        let bad = || SweepError::Shard(text.into());
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n) = (
            k.trim().parse::<u64>().map_err(|_| bad())?,
            n.trim().parse::<u64>().map_err(|_| bad())?,
        );
        if k == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }
}

impl Shard {
    /// The whole population.
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// This shard's lifters of a population of `size`.
    pub fn range(self, size: u64) -> Range<u64> {
        let at = |k: u64| (u128::from(size) * u128::from(k) / u128::from(self.n)) as u64;
        at(self.k - 1)..at(self.k)
    }
}

/// A sweep stopped before its end, after `done` lifters (all written).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Interrupted {
    pub done: u64,
}

/// The rows of the lifters in `range` to `out` as CSV with its header, each into `summary`
/// too; `progress` hears the count done after each chunk. Stops between chunks once `stop`
/// is set; returns the lifters done, or `Interrupted` with them.
pub fn run<W: Write>(
    population: &Population,
    what: What,
    range: Range<u64>,
    out: W,
    stop: &AtomicBool,
    summary: &mut Summary,
    mut progress: impl FnMut(u64),
) -> Result<Result<u64, Interrupted>, std::io::Error> {
    let mut csv = csv::Writer::from_writer(out);
    let io = std::io::Error::other;
    csv.write_record(Row::header(population, what))
        .map_err(io)?;
    csv.flush()?;
    let mut start = range.start;
    while start < range.end {
        if stop.load(Ordering::SeqCst) {
            return Ok(Err(Interrupted {
                done: start - range.start,
            }));
        }
        let end = (start + CHUNK).min(range.end);
        let rows: Vec<Row> = (start..end)
            .into_par_iter()
            .map(|i| Row::compute(population, what, i))
            .collect();
        for row in &rows {
            csv.write_record(row.fields(population, what)).map_err(io)?;
            summary.add(row);
        }
        csv.flush()?;
        start = end;
        progress(start - range.start);
    }
    Ok(Ok(range.end - range.start))
}

#[cfg(test)]
mod tests {
    use super::super::Dimension;
    use super::super::tests::population;
    use super::*;

    #[test]
    fn shards_partition_the_population_in_order() {
        for (size, n) in [(10, 3), (7, 7), (3, 5), (1000, 16)] {
            let mut next = 0;
            for k in 1..=n {
                let r = Shard { k, n }.range(size);
                assert_eq!(r.start, next);
                next = r.end;
            }
            assert_eq!(next, size);
        }
        for bad in ["3/2", "0/0", "0/3", "2", "a/b", "-1/3"] {
            let e = bad.parse::<Shard>().unwrap_err();
            assert!(e.to_string().contains("1 ≤ K ≤ N"), "{bad}: {e}");
        }
        assert_eq!("2/8".parse::<Shard>().unwrap(), Shard { k: 2, n: 8 });
    }

    fn csv_of(
        threads: usize,
        range: Range<u64>,
        stop: bool,
    ) -> (Vec<u8>, Result<u64, Interrupted>) {
        let p = population();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut out = Vec::new();
        let mut summary = Summary::new(&p, What::Thresholds);
        let done = pool.install(|| {
            run(
                &p,
                What::Thresholds,
                range,
                &mut out,
                &AtomicBool::new(stop),
                &mut summary,
                |_| {},
            )
            .unwrap()
        });
        (out, done)
    }

    #[test]
    fn the_bytes_do_not_depend_on_threads_or_shards() {
        let (one, done) = csv_of(1, 0..15, false);
        assert_eq!(done, Ok(15));
        let (two, _) = csv_of(2, 0..15, false);
        assert_eq!(one, two);
        // Shards 1/2 and 2/2, the second without its header, are the whole.
        let (a, _) = csv_of(2, Shard { k: 1, n: 2 }.range(15), false);
        let (b, _) = csv_of(1, Shard { k: 2, n: 2 }.range(15), false);
        let header = b.iter().position(|&c| c == b'\n').unwrap() + 1;
        assert_eq!([a, b[header..].to_vec()].concat(), one);
        assert_eq!(String::from_utf8(one).unwrap().lines().count(), 16);
    }

    #[test]
    fn a_stop_leaves_the_header_and_whole_rows() {
        let (out, done) = csv_of(2, 0..15, true);
        assert_eq!(done, Err(Interrupted { done: 0 }));
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text.lines().count(), 1);
        assert!(text.starts_with("index,body_mass_kg"));
        // A stop heard after the first chunk: that chunk's rows, whole, and no more.
        let p = Population {
            tau1_nm: Some(Dimension::Fixed(200.0)),
            draws: 200,
            ..population()
        };
        let stop = AtomicBool::new(false);
        let mut out = Vec::new();
        let mut summary = Summary::new(&p, What::Lifts);
        let done = run(
            &p,
            What::Lifts,
            0..3000,
            &mut out,
            &stop,
            &mut summary,
            |_| stop.store(true, Ordering::SeqCst),
        )
        .unwrap();
        assert_eq!(done, Err(Interrupted { done: CHUNK }));
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text.lines().count() as u64, CHUNK + 1);
        assert!(text.ends_with('\n'));
        let last = text.lines().last().unwrap();
        assert_eq!(last.split(',').count(), Row::header(&p, What::Lifts).len());
    }
}
