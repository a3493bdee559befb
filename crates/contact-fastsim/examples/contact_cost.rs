//! Runs one contact evaluation path a given number of times, for instruction counts:
//! `valgrind --tool=callgrind target/release/examples/contact_cost PATH COUNT` with PATH
//! `plain` (force), `jacobian` (force + exact Jacobian) or `differences` (force + 4 perturbed
//! forces, what forward differences cost); a run with COUNT 0 gives the start-up to subtract.
//! The state is the paper's tread contact of `benches/contact.rs` (docs/performance.md).

#[path = "../tests/common/mod.rs"]
mod common;

use common::{TREAD_LOAD_N, force_and_four_differences, tread};
use contact_fastsim::*;
use std::hint::black_box;

fn main() -> Result<()> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "plain".to_owned());
    let count: usize = args.next().and_then(|c| c.parse().ok()).unwrap_or(1000);
    let (law, creep) = tread();
    let n = TREAD_LOAD_N;
    let mut sum = 0.0;
    for _ in 0..count {
        sum += match path.as_str() {
            "jacobian" => law.evaluate_with_jacobian(black_box(&creep), n)?.jacobian[1][1],
            "differences" => force_and_four_differences(&law, black_box(&creep), n)?,
            _ => law.evaluate(black_box(&creep), n)?.force.y_n,
        };
    }
    black_box(sum);
    Ok(())
}
