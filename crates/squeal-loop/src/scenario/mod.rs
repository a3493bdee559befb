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
    BoundSpec, ConstantFrictionSpec, CreepageSpec, FallingFrictionSpec, FastsimSpec, FrictionSpec,
    GeometrySpec, MaterialSpec, VariantSpec,
};
pub use creep_input::{CreepInput, CreepProblem};
pub use file::{
    AnalysisSpec, ContactShapesSpec, ContactSpec, DampingMultiplier, Drawn, FrequencyRange,
    ModalModelSpec, SCENARIO_SCHEMA, Scenario, ScenarioFile, WheelSpec, case_stream,
};
pub use param::{Compact, Param, Range, normal_quantile};
pub use sampler::{AtQuantiles, Draw, FixedOnly, Nominal, Sampler, Validate};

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
        let (path, message) = tagged_error(text, e.path())
            .unwrap_or_else(|| (e.path().to_string(), e.inner().to_string()));
        let path = if path == "." {
            "(top level)".to_owned()
        } else {
            path
        };
        invalid(path, message)
    })
}

/// The error inside a tagged object (`friction` by its `law`, `track` by its `model`) at
/// `at`, with its path there. Serde reports an error inside an internally tagged enum at
/// the enum itself (it buffers the object before choosing the variant), so the variant's
/// content is read again on its own, as the variant's struct, to name the key.
fn tagged_error(text: &str, at: &serde_path_to_error::Path) -> Option<(String, String)> {
    use serde_path_to_error::Segment;
    let mut value: &serde_json::Value = &serde_json::from_str(text).ok()?;
    let mut last = None;
    for segment in at {
        value = match segment {
            Segment::Seq { index } => value.get(index)?,
            Segment::Map { key } => value.get(key)?,
            Segment::Enum { .. } | Segment::Unknown => return None,
        };
        last = Some(segment);
    }
    let mut content = value.as_object()?.clone();
    let key = match last? {
        Segment::Map { key } => key.as_str(),
        _ => return None,
    };
    fn reread<V: serde::de::DeserializeOwned>(
        content: serde_json::Map<String, serde_json::Value>,
    ) -> Option<serde_path_to_error::Error<serde_json::Error>> {
        serde_path_to_error::deserialize::<_, V>(serde_json::Value::Object(content)).err()
    }
    let tag = match key {
        "friction" => "law",
        "track" => "model",
        _ => return None,
    };
    let e = match (key, content.remove(tag)?.as_str()?) {
        ("friction", "falling") => reread::<FallingFrictionSpec>(content),
        ("friction", "constant") => reread::<ConstantFrictionSpec>(content),
        ("track", "continuous") => reread::<track_mobility::ContinuousConfig<Param>>(content),
        ("track", "embedded") => reread::<track_mobility::EmbeddedConfig<Param>>(content),
        _ => None,
    }?;
    let inner = match e.path().to_string().as_str() {
        "." => at.to_string(),
        p if p.starts_with('[') => format!("{at}{p}"),
        p => format!("{at}.{p}"),
    };
    Some((inner, e.inner().to_string()))
}
