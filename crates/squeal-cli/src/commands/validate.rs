//! `squeal validate SCENARIO`: checks a scenario without running it.

use crate::{scenario_source, stdout};
use anyhow::Result;
use squeal_loop::Study;
use std::fmt::Write as _;

/// Arguments of `squeal validate`.
#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (`-` reads standard input).
    scenario: String,
}

/// Runs the command: every leaf and distribution is checked, the models named are loaded
/// and the nominal case is linearised (so a geometry that makes no Hertz ellipse is caught).
pub fn run(args: &Args) -> Result<()> {
    let source = scenario_source::load(Some(&args.scenario), None, None)?;
    let s = &source.scenario;
    let study = Study::new(s)?;
    let (input, _) = s.nominal()?;
    let model = study.model(&input)?;
    let mut t = String::new();
    let _ = writeln!(t, "{}: valid ({})", s.file.name, source.origin);
    let _ = writeln!(
        t,
        "  cases {}, seed {}, {} to {} Hz",
        s.file.cases, s.file.seed, s.file.frequency_hz.min, s.file.frequency_hz.max
    );
    let _ = writeln!(
        t,
        "  wheel: {} ({} modes)",
        s.wheel.name(),
        s.wheel.modes().len()
    );
    let _ = writeln!(t, "  track: {}", serde_json::to_string(&s.track)?);
    for a in model.active() {
        let c = &input.contacts[a.index];
        let st = &a.linearisation.state;
        let _ = writeln!(
            t,
            "  contact {} (nominal): N0 {:.0} N, semi-axes {:.2} x {:.2} mm, k_H {:.3e} N/m, mu {:.3}",
            c.name,
            c.normal_force_n,
            st.hertz.semi_axis_a_m * 1e3,
            st.hertz.semi_axis_b_m * 1e3,
            st.hertz.stiffness_n_per_m,
            st.mu
        );
    }
    for &k in model.dropped() {
        let _ = writeln!(
            t,
            "  contact {} drops out of the nominal case (load below threshold)",
            input.contacts[k].name
        );
    }
    stdout::emit(&t)
}
