//! The per-case inputs of the squeal loop, for the NumPy peer in `benches/peer`:
//! `cargo run --release -p squeal-loop --example peer_inputs -- SCENARIO OUT.json [CASES]`.
//!
//! For every case of the scenario (its own `cases`, or CASES): the active contacts' Hertz
//! stiffness and linearised law (K, H), and the wheel's modes at the contacts (ω_m, ζ_m and
//! the contact-frame shapes ψ_m over `[x1 y1 z1 s1 x2 y2 z2 s2]`), exactly as
//! [`squeal_loop::CaseModel`] holds them. With those the peer forms the same open loop G(ω)
//! (wheel modal sum + Hertz springs, rigid rail) that the project scans. A case whose model
//! cannot be formed is written with its error. Only a rigid track and a wheel without
//! residual flexibility are exported (what the peer models).
#![allow(missing_docs)]

use serde_json::{Value, json};
use squeal_loop::Study;
use squeal_loop::scenario::Scenario;
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if !(3..=4).contains(&args.len()) {
        return Err("usage: peer_inputs SCENARIO OUT.json [CASES]".into());
    }
    let path = Path::new(&args[1]);
    let text = std::fs::read_to_string(path)?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let scenario = Scenario::from_json(&text, dir)?;
    let cases = match args.get(3) {
        Some(n) => n.parse::<usize>()?,
        None => scenario.file.cases,
    };
    let study = Study::new(&scenario)?;
    if study.rail().is_some() {
        return Err("the peer models a rigid track only (track.model \"rigid\")".into());
    }
    let mut out = Vec::with_capacity(cases);
    for index in 0..cases {
        let (input, _) = scenario.case(index)?;
        let record = match study.model(&input) {
            Err(e) => json!({ "index": index, "error": e.to_string() }),
            Ok(model) => {
                if model.wheel().residual_flexibility().is_some() {
                    return Err("the peer models the wheel's modes only (no residual)".into());
                }
                let contacts: Vec<Value> = model
                    .active()
                    .iter()
                    .map(|a| {
                        json!({
                            "hertz_stiffness_n_per_m": a.linearisation.state.hertz.stiffness_n_per_m,
                            "k": a.linearisation.k,
                            "h": a.linearisation.h,
                        })
                    })
                    .collect();
                let modes = model.wheel().modes();
                json!({
                    "index": index,
                    "contacts": contacts,
                    "omega_rad_s": modes.iter().map(|m| m.omega_rad_s).collect::<Vec<_>>(),
                    "damping_ratio": modes.iter().map(|m| m.damping_ratio).collect::<Vec<_>>(),
                    "shape": modes.iter().map(|m| m.shape).collect::<Vec<_>>(),
                })
            }
        };
        out.push(record);
    }
    let f = scenario.file.frequency_hz;
    let doc = json!({
        "scenario": args[1],
        "f_min_hz": f.min,
        "f_max_hz": f.max,
        "cases": out,
    });
    std::fs::write(&args[2], serde_json::to_string(&doc)?)?;
    Ok(())
}
