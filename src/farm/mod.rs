//! Renders past one process: sample ranges written as part files ([`Part`]) and merged exactly.
//!
//! Every random number is a hash of (seed, pixel, sample, dimension), sample `s` uses the photon map of
//! pass `s / 16` and the film sums in fixed point, so the parts of disjoint ranges add up to exactly the
//! film of the whole render. [`merge`] checks that the parts belong to one render and adds them.

mod identity;
mod part;

pub use identity::{hash_files, IdentityError, RenderIdentity};
pub use part::{Part, PartError, PartProblem, FORMAT_VERSION, MAGIC};

use crate::film::SumsError;
use std::ops::Range;
use std::path::PathBuf;

/// Why parts do not merge.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// No part was given.
    #[error("no part to merge")]
    Empty,
    /// A part belongs to another render than the first.
    #[error("{}: another render than {}: {key} is {this} here, {that} there", part.display(), first.display())]
    Identity {
        /// The part that differs.
        part: PathBuf,
        /// The first part.
        first: PathBuf,
        /// The first identity line that differs.
        key: String,
        /// Its value in `part`.
        this: String,
        /// Its value in `first`.
        that: String,
    },
    /// Two parts hold some of the same samples.
    #[error("{}: samples {}..{} overlap samples {}..{} of {}", part.display(), range.start, range.end, other_range.start, other_range.end, other.display())]
    Overlap {
        /// The later part.
        part: PathBuf,
        /// Its range.
        range: Range<u32>,
        /// The part it overlaps.
        other: PathBuf,
        /// That part's range.
        other_range: Range<u32>,
    },
    /// A part's sums do not add to the others'.
    #[error("{}: {source}", part.display())]
    Sums {
        /// The part.
        part: PathBuf,
        /// Why.
        source: SumsError,
    },
}

/// Parts added up.
pub struct Merged {
    /// The sum: the first part's fields, with the film, range statistics, counts and seconds of all.
    pub part: Part,
    /// The ranges held, sorted and disjoint (adjacent ones joined).
    pub ranges: Vec<Range<u32>>,
    /// The samples of `0..spp` no part holds.
    pub gaps: Vec<Range<u32>>,
}

/// Checks that `parts` (with their file names) belong to one render and hold disjoint ranges, and adds
/// them; gaps are reported, not refused.
pub fn merge(parts: Vec<(PathBuf, Part)>) -> Result<Merged, MergeError> {
    let mut order: Vec<usize> = (0..parts.len()).collect();
    order.sort_by_key(|&i| parts[i].1.range.start);
    let Some(&first) = order.first() else { return Err(MergeError::Empty) };
    let (first_path, first_part) = &parts[0];
    for (path, p) in &parts[1..] {
        if let Some((key, this, that)) = p.identity.difference(&first_part.identity) {
            return Err(MergeError::Identity {
                part: path.clone(),
                first: first_path.clone(),
                key: key.into(),
                this: this.into(),
                that: that.into(),
            });
        }
    }
    for w in order.windows(2) {
        let ((pa, a), (pb, b)) = (&parts[w[0]], &parts[w[1]]);
        if b.range.start < a.range.end {
            let (part, other) = (pb.clone(), pa.clone());
            return Err(MergeError::Overlap { part, range: b.range.clone(), other, other_range: a.range.clone() });
        }
    }
    let spp = parts[first].1.spp;
    let mut ranges: Vec<Range<u32>> = Vec::new();
    for &i in &order {
        let r = parts[i].1.range.clone();
        match ranges.last_mut() {
            Some(last) if last.end == r.start => last.end = r.end,
            _ => ranges.push(r),
        }
    }
    let mut gaps = Vec::new();
    let mut at = 0;
    for r in &ranges {
        if r.start > at {
            gaps.push(at..r.start);
        }
        at = r.end;
    }
    if at < spp {
        gaps.push(at..spp);
    }
    let mut sum = parts[first].1.clone();
    for &i in &order[1..] {
        let (path, p) = &parts[i];
        sum.film.try_merge(&p.film).map_err(|source| MergeError::Sums { part: path.clone(), source })?;
        sum.stats.add_counts(&p.stats);
        sum.seconds += p.seconds;
    }
    sum.range = ranges[0].start..ranges[ranges.len() - 1].end;
    Ok(Merged { part: sum, ranges, gaps })
}
