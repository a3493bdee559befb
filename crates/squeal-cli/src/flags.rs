//! Command-line numbers. Every subcommand lets clap read a number with its sign (so that
//! `--cases -1` reaches the range check instead of clap's "unexpected argument" with a wrong
//! tip); whole numbers are read as `i64` and checked here against the same ranges as the
//! files' fields, with the same one-line error naming the flag.

use anyhow::Result;
use squeal_loop::scenario::Range;
use squeal_loop::scenario::ranges::CASES;

/// Case indices: 0-based, below the largest number of cases a scenario may run.
pub const CASE_INDEX: Range = Range::between(0.0, true, CASES.hi, false, "(whole number)");

/// Worker threads: 1 to [`MAX_THREADS`](squeal_loop::MAX_THREADS).
pub const THREADS: Range = Range::between(
    1.0,
    true,
    squeal_loop::MAX_THREADS as f64,
    true,
    "(whole number)",
);

/// Checks a whole-number flag against `range` (whose lower bound is not negative).
pub fn whole(flag: &str, value: i64, range: &Range) -> Result<usize> {
    range.check(flag, value as f64)?;
    Ok(usize::try_from(value)?)
}

/// [`whole`] for an optional flag.
pub fn whole_opt(flag: &str, value: Option<i64>, range: &Range) -> Result<Option<usize>> {
    value.map(|v| whole(flag, v, range)).transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_negative_or_too_large_count_names_the_flag_and_the_range() {
        let e = whole("--cases", -1, &CASES).unwrap_err().to_string();
        assert!(
            e.starts_with("--cases: -1 is outside the allowed range [1, 1e7]"),
            "{e}"
        );
        assert!(whole("--cases", 10_000_001, &CASES).is_err());
        assert_eq!(whole("--cases", 4000, &CASES).unwrap(), 4000);
        assert_eq!(whole_opt("--case", None, &CASE_INDEX).unwrap(), None);
    }
}
