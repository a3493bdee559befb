//! `squeal simulate`'s work beside the stepping (`simulate_and_write_case`, and
//! `run_case_beside` then `write_case`, the Python package's: the stepping from the rail's
//! fit, the rail table built beside it) makes the files of the sequential path (`run_case`
//! then `write_case`, the stepping from the study's model with its table), byte for byte,
//! whatever the number of threads.

#[allow(dead_code)]
mod common;

use common::scratch as temp;
use serde_json::Value;
use squeal_cli::result_set::ResultSet;
use squeal_cli::scenario_source;
use squeal_cli::simulate::{self, Options};
use std::path::Path;

/// 50 ms: the initial window (20 ms) is handed out in the second of five chunks.
fn short() -> Options {
    Options {
        duration_s: 0.05,
        ..Options::default()
    }
}

/// Every file under `dir` but the manifest (which records the command line), as (relative
/// path, bytes), and the manifest's file list.
fn contents(dir: &Path) -> (Vec<(String, Vec<u8>)>, Value) {
    let out = common::files(dir)
        .into_iter()
        .filter(|rel| Path::new(rel).file_name().unwrap() != "manifest.json")
        .map(|rel| {
            let bytes = std::fs::read(dir.join(&rel)).unwrap();
            (rel, bytes)
        })
        .collect();
    let manifest: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    (out, manifest["files"].clone())
}

#[test]
fn the_overlapped_case_writes_the_files_of_the_sequential_one_on_any_number_of_threads() {
    // Case 0 of the built-in 18 m curve (473 modes, two contacts), 50 ms, with figures.
    let source = scenario_source::load(None, None, None).unwrap();
    let setup = simulate::setup(&source, &short()).unwrap();
    // `threads`: None for the sequential path (on 2 threads); `later`: the run beside the
    // stepping, its files written after (the Python package's).
    let run = |dir: &Path, threads: Option<usize>, later: bool| {
        let mut set = source.results(dir, false).unwrap();
        let write = |set: &mut ResultSet| match threads {
            Some(_) if later => {
                let run =
                    simulate::run_case_beside(&source, &setup, Some(0), &mut |_, _| true).unwrap();
                simulate::write_case(set, &setup.report_params, &run, true).unwrap();
            }
            Some(_) => {
                simulate::simulate_and_write_case(
                    set,
                    &source,
                    &setup,
                    Some(0),
                    true,
                    &mut |_, _| true,
                )
                .unwrap();
            }
            None => {
                let run = simulate::run_case(&source, &setup, Some(0), &mut |_, _| true).unwrap();
                simulate::write_case(set, &setup.report_params, &run, true).unwrap();
            }
        };
        let threads = threads.unwrap_or(2);
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| write(&mut set));
        set.finish().unwrap();
        contents(dir)
    };
    let sequential = run(&temp("sequential"), None, false);
    assert!(
        sequential
            .0
            .iter()
            .any(|(p, _)| p == "case-0/time_history.csv")
    );
    for (threads, later) in [(1, false), (3, false), (1, true), (3, true)] {
        let beside = run(
            &temp(&format!("beside-{threads}-{later}")),
            Some(threads),
            later,
        );
        assert_eq!(
            beside.0.iter().map(|(p, _)| p).collect::<Vec<_>>(),
            sequential.0.iter().map(|(p, _)| p).collect::<Vec<_>>()
        );
        for ((path, a), (_, b)) in beside.0.iter().zip(&sequential.0) {
            assert!(
                a == b,
                "{path} differs on {threads} threads (later: {later})"
            );
        }
        assert_eq!(beside.1, sequential.1, "the manifests' file lists");
    }
}

#[test]
fn a_stopped_case_leaves_no_time_history() {
    // Stopped by its progress at the second report (2048 steps, the time history begun):
    // neither the file nor its temporary is left, and the set finishes without it.
    let source = scenario_source::load(None, None, None).unwrap();
    let setup = simulate::setup(&source, &short()).unwrap();
    let dir = temp("stopped");
    let mut set = source.results(&dir, false).unwrap();
    let stopped = simulate::simulate_and_write_case(
        &mut set,
        &source,
        &setup,
        Some(0),
        false,
        &mut |done, _| done < 2048,
    );
    assert!(stopped.is_err());
    assert_eq!(std::fs::read_dir(dir.join("case-0")).unwrap().count(), 0);
    set.finish().unwrap();
    let (files, listed) = contents(&dir);
    assert!(
        files.is_empty(),
        "{:?}",
        files.iter().map(|f| &f.0).collect::<Vec<_>>()
    );
    assert_eq!(listed, serde_json::json!([]));
}
