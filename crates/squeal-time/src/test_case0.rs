//! Tests' shared simulation: the issue-20 case (case 0 of the built-in 18 m curve inner
//! wheel: all 473 modes, two contacts, continuous track), 50 ms of it (the 20 ms initial
//! window and a 12.5 ms analysis window), simulated once per test binary.

use crate::{RecordedChunk, Simulation, SimulationParams, TimeDomain};
use squeal_loop::Study;
use squeal_loop::scenario::Scenario;
use std::path::Path;
use std::sync::OnceLock;

/// The simulation (made on first use).
pub(crate) fn simulation() -> &'static Simulation {
    static SIM: OnceLock<Simulation> = OnceLock::new();
    SIM.get_or_init(|| simulate_observed(&mut |_| {}))
}

/// The same simulation made again, handing `observe` its chunks
/// ([`TimeDomain::simulate_observed`]).
pub(crate) fn simulate_observed(observe: &mut dyn FnMut(RecordedChunk)) -> Simulation {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/curve18m");
    let scenario = Scenario::from_path(&dir.join("inner.json")).unwrap();
    let (input, _) = scenario.case(0).unwrap();
    let study = Study::new(&scenario).unwrap();
    let model = study.model(&input).unwrap();
    let params = SimulationParams {
        duration_s: 0.05,
        ..SimulationParams::default()
    };
    let td = TimeDomain::new(&scenario, params).unwrap();
    td.simulate_observed(&model, &mut |_, _| true, observe)
        .unwrap()
}
