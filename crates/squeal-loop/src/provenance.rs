//! What every result file records first: its format, the scenario it was made from (name,
//! file and SHA-256 of the text read), the program version and the seed. A reader checks
//! the hash to know that a result belongs to a scenario (e.g. `simulate --from-sweep`).

use schemars::JsonSchema;
use serde::{Deserialize, Deserializer, Serialize};
use sha2::{Digest, Sha256};

/// The provenance fields that open every result file, in this key order.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct Provenance {
    /// Format and version of the file, e.g. `squeal-sweep-summary/1`.
    pub schema: String,
    /// The scenario's `name`.
    pub scenario: String,
    /// Where the scenario was read from: a file name, `-` (standard input), or
    /// `built-in: ...`.
    pub scenario_file: String,
    /// Lower-case hex SHA-256 of the scenario text as read.
    pub scenario_sha256: String,
    /// Version of the program that wrote the file.
    pub version: String,
    /// Seed of the case draws.
    pub seed: u64,
}

impl Provenance {
    /// The record of a result of format `schema` made from the scenario named
    /// `scenario`, read from `scenario_file` as `text`, by program `version` with `seed`.
    pub fn new(
        schema: &str,
        scenario: &str,
        scenario_file: &str,
        text: &[u8],
        version: &str,
        seed: u64,
    ) -> Self {
        Self {
            schema: schema.to_owned(),
            scenario: scenario.to_owned(),
            scenario_file: scenario_file.to_owned(),
            scenario_sha256: sha256_hex(text),
            version: version.to_owned(),
            seed,
        }
    }

    /// The provenance of the result file `text`, which must be of format `schema`; a
    /// missing or ill-typed field is an error naming it. (Read on its own because the
    /// result types flatten it in, and serde reports errors in flattened fields without
    /// their name.)
    pub fn from_json(text: &str, schema: &str) -> crate::Result<Self> {
        let provenance: Self = crate::scenario::parse_json(text)?;
        provenance.expect_schema(schema)?;
        Ok(provenance)
    }

    /// An error unless this record is of format `schema`.
    fn expect_schema(&self, schema: &str) -> crate::Result<()> {
        if self.schema == schema {
            Ok(())
        } else {
            Err(crate::error::invalid(
                "schema",
                format!("`{}` found, `{schema}` expected", self.schema),
            ))
        }
    }
}

/// Lower-case hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// `bytes` in lower-case hex (a digest as the result files write it).
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Reads a field that every result file writes, possibly as `null`, with
/// `#[serde(deserialize_with = "nullable")]`: a missing key is then an error naming it, where
/// serde would quietly read `None`.
pub fn nullable<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    d: D,
) -> std::result::Result<Option<T>, D::Error> {
    Option::deserialize(d)
}
