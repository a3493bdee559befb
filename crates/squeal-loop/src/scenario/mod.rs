//! Scenario files: read once, checked with JSON paths, converted to SI once.
//!
//! Every numeric leaf may be a number or a distribution ([`Param`]). Unknown keys are
//! errors. Values are checked against their allowed ranges when a case is resolved (and the
//! supports of distributions when a file is validated), with messages that name the JSON
//! path, the value and the range.

mod contact;
mod creep_input;
mod file;
mod param;
pub mod ranges;
mod sampler;

pub use contact::{
    BoundSpec, CreepageSpec, FastsimSpec, FrictionSpec, GeometrySpec, MaterialSpec, VariantSpec,
};
pub use creep_input::{CreepInput, CreepProblem};
pub use file::{
    AnalysisSpec, ContactShapesSpec, ContactSpec, DampingMultiplier, Drawn, FrequencyRange,
    ModalModelSpec, SCENARIO_SCHEMA, Scenario, ScenarioFile, WheelSpec, case_stream,
};
pub use param::{Compact, Param, Range};
pub use sampler::{Draw, FixedOnly, Nominal, Sampler, Validate};

use crate::error::{Result, invalid};

/// The JSON Schema of the scenario format, every numeric leaf with its allowed range.
pub fn scenario_schema() -> schemars::Schema {
    let mut s = schemars::schema_for!(ScenarioFile);
    ranges::annotate(&mut s);
    s
}

/// The JSON Schema of `squeal creep`'s input, every numeric leaf with its allowed range.
pub fn creep_schema() -> schemars::Schema {
    let mut s = schemars::schema_for!(CreepInput);
    ranges::annotate(&mut s);
    s
}

/// Parses JSON into `T`, naming the JSON path of any unknown key or wrong type.
pub(crate) fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T> {
    let de = &mut serde_json::Deserializer::from_str(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." {
            "(top level)".to_owned()
        } else {
            path
        };
        invalid(path, e.into_inner().to_string())
    })
}
