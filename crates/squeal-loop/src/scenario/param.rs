//! Numeric leaves of a scenario: a number or a distribution.
//!
//! `1.5`, `{"U": [lo, hi]}` (uniform), `{"N": [mean, sd]}` (normal), `{"LN": [mu, sigma]}`
//! (log-normal: ln x is normal with mean mu and standard deviation sigma).

use super::ranges::SUPPORT_SIGMAS;
use crate::error::{Result, invalid};
use rand::{Rng, RngExt};
use rand_distr::{Distribution, LogNormal, Normal};
use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::ser::{SerializeMap, Serializer};
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::fmt;

/// A number or a distribution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Param {
    /// A fixed value.
    Value(f64),
    /// Uniform on [lo, hi].
    Uniform(f64, f64),
    /// Normal with mean and standard deviation.
    Normal(f64, f64),
    /// Log-normal: ln x ~ N(mu, sigma).
    LogNormal(f64, f64),
}

/// A number as a message shows it: plain between 1e-4 and 1e7, else in exponent form
/// (`1e308`, not three hundred digits).
#[derive(Debug, Clone, Copy)]
pub struct Compact(pub f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e7).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// The allowed range of a leaf, with its unit, used both for fixed values, the support of
/// distributions and each drawn value.
#[derive(Debug, Clone, Copy)]
pub struct Range {
    /// Lower bound.
    pub lo: f64,
    /// Whether the lower bound is allowed.
    pub lo_closed: bool,
    /// Upper bound.
    pub hi: f64,
    /// Whether the upper bound is allowed.
    pub hi_closed: bool,
    /// Unit shown in messages.
    pub unit: &'static str,
}

impl Range {
    /// (−inf, inf).
    pub const fn any(unit: &'static str) -> Self {
        Self {
            lo: f64::NEG_INFINITY,
            lo_closed: false,
            hi: f64::INFINITY,
            hi_closed: false,
            unit,
        }
    }
    /// (0, inf).
    pub const fn positive(unit: &'static str) -> Self {
        Self {
            lo: 0.0,
            lo_closed: false,
            hi: f64::INFINITY,
            hi_closed: false,
            unit,
        }
    }
    /// [0, inf).
    pub const fn non_negative(unit: &'static str) -> Self {
        Self {
            lo: 0.0,
            lo_closed: true,
            hi: f64::INFINITY,
            hi_closed: false,
            unit,
        }
    }
    /// [lo, hi] / [lo, hi) / … with explicit closedness.
    pub const fn between(
        lo: f64,
        lo_closed: bool,
        hi: f64,
        hi_closed: bool,
        unit: &'static str,
    ) -> Self {
        Self {
            lo,
            lo_closed,
            hi,
            hi_closed,
            unit,
        }
    }

    /// Whether `v` is finite and inside.
    pub fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.lo_closed {
                v >= self.lo
            } else {
                v > self.lo
            })
            && (if self.hi_closed {
                v <= self.hi
            } else {
                v < self.hi
            })
    }

    /// `[0, inf) kN`-style text.
    pub fn describe(&self) -> String {
        let num = |v: f64| Compact(v).to_string();
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        format!(
            "{}{}, {}{}{}",
            if self.lo_closed { "[" } else { "(" },
            num(self.lo),
            num(self.hi),
            if self.hi_closed { "]" } else { ")" },
            unit
        )
    }

    /// Checks a value, naming `path` on failure.
    pub fn check(&self, path: &str, v: f64) -> Result<f64> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(invalid(
                path,
                format!(
                    "{} is outside the allowed range {}",
                    Compact(v),
                    self.describe()
                ),
            ))
        }
    }
}

impl Param {
    /// The mean of the distribution (the value itself for a fixed value).
    pub fn mean(&self) -> f64 {
        match *self {
            Self::Value(v) | Self::Normal(v, _) => v,
            Self::Uniform(lo, hi) => 0.5 * (lo + hi),
            Self::LogNormal(mu, sigma) => (mu + 0.5 * sigma * sigma).exp(),
        }
    }

    /// The fixed value, or an error for a distribution (commands that take numbers only).
    pub fn fixed(&self, path: &str) -> Result<f64> {
        match *self {
            Self::Value(v) => Ok(v),
            _ => Err(invalid(
                path,
                "a number is required here, not a distribution",
            )),
        }
    }

    /// Checks the value or the distribution's parameters and support against `range`.
    pub fn validate(&self, path: &str, range: &Range) -> Result<()> {
        match *self {
            Self::Value(v) => range.check(path, v).map(|_| ()),
            Self::Uniform(lo, hi) => {
                range.check(&format!("{path}.U[0]"), lo)?;
                range.check(&format!("{path}.U[1]"), hi)?;
                if lo > hi {
                    return Err(invalid(
                        format!("{path}.U"),
                        format!("lower limit {lo} exceeds upper limit {hi}"),
                    ));
                }
                Ok(())
            }
            Self::Normal(mean, sd) => {
                range.check(&format!("{path}.N[0]"), mean)?;
                Range::non_negative(range.unit).check(&format!("{path}.N[1]"), sd)?;
                let k = SUPPORT_SIGMAS;
                support(path, "N", range, mean - k * sd, mean + k * sd)
            }
            Self::LogNormal(mu, sigma) => {
                Range::any("").check(&format!("{path}.LN[0]"), mu)?;
                Range::non_negative("").check(&format!("{path}.LN[1]"), sigma)?;
                let k = SUPPORT_SIGMAS;
                support(
                    path,
                    "LN",
                    range,
                    (mu - k * sigma).exp(),
                    (mu + k * sigma).exp(),
                )
            }
        }
    }

    /// The value at quantile `u` in [0, 1] (the inverse of the distribution function: how a
    /// sampling design such as Saltelli's places its points); the value itself for a fixed
    /// value. A normal or log-normal quantile is held within [`SUPPORT_SIGMAS`] standard
    /// deviations (the support that [`Param::validate`] checks), so that u = 0 gives a
    /// finite value.
    pub fn quantile(&self, u: f64) -> f64 {
        let z = || normal_quantile(u).clamp(-SUPPORT_SIGMAS, SUPPORT_SIGMAS);
        match *self {
            Self::Value(v) => v,
            Self::Uniform(lo, hi) => lo + (hi - lo) * u,
            Self::Normal(mean, sd) => mean + sd * z(),
            Self::LogNormal(mu, sigma) => (mu + sigma * z()).exp(),
        }
    }

    /// A draw from the distribution (the value itself for a fixed value).
    pub fn draw<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        match *self {
            Self::Value(v) => v,
            Self::Uniform(lo, hi) => lo + (hi - lo) * rng.random::<f64>(),
            Self::Normal(mean, sd) => Normal::new(mean, sd).map_or(mean, |d| d.sample(rng)),
            Self::LogNormal(mu, sigma) => {
                LogNormal::new(mu, sigma).map_or(mu.exp(), |d| d.sample(rng))
            }
        }
    }
}

/// The standard normal quantile Φ⁻¹(p) (−inf at 0, +inf at 1, NaN outside [0, 1]): Acklam's
/// rational approximations (P. J. Acklam, "An algorithm for computing the inverse normal
/// cumulative distribution function", 2003; relative error below 1.15e-9 over (0, 1)), a
/// central one for 0.02425 <= p <= 0.97575 and one in sqrt(-2 ln p) for each tail.
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.383_577_518_672_69e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    const LOW: f64 = 0.02425;
    if !(0.0..=1.0).contains(&p) {
        return f64::NAN;
    }
    if p <= 0.0 {
        return f64::NEG_INFINITY;
    }
    if p >= 1.0 {
        return f64::INFINITY;
    }
    let tail = |q: f64| {
        let q = (-2.0 * q.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < LOW {
        tail(p)
    } else if p > 1.0 - LOW {
        -tail(1.0 - p)
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

/// Checks that a distribution's draws, within [`SUPPORT_SIGMAS`] standard deviations, stay
/// inside `range` (an unbounded normal otherwise draws e.g. negative speeds now and then).
fn support(path: &str, key: &str, range: &Range, lo: f64, hi: f64) -> Result<()> {
    if range.contains(lo) && range.contains(hi) {
        return Ok(());
    }
    Err(invalid(
        format!("{path}.{key}"),
        format!(
            "draws reach [{lo:.6}, {hi:.6}] within {SUPPORT_SIGMAS} standard deviations, \
             outside the allowed range {}",
            range.describe()
        ),
    ))
}

impl Serialize for Param {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let (key, a, b) = match *self {
            Self::Value(v) => return s.serialize_f64(v),
            Self::Uniform(a, b) => ("U", a, b),
            Self::Normal(a, b) => ("N", a, b),
            Self::LogNormal(a, b) => ("LN", a, b),
        };
        let mut m = s.serialize_map(Some(1))?;
        m.serialize_entry(key, &[a, b])?;
        m.end()
    }
}

impl<'de> Deserialize<'de> for Param {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Param;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str(r#"a number or a distribution {"U": [lo, hi]}, {"N": [mean, sd]} or {"LN": [mu, sigma]}"#)
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> std::result::Result<Param, E> {
                Ok(Param::Value(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> std::result::Result<Param, E> {
                Ok(Param::Value(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> std::result::Result<Param, E> {
                Ok(Param::Value(v as f64))
            }
            fn visit_map<A: MapAccess<'de>>(
                self,
                mut map: A,
            ) -> std::result::Result<Param, A::Error> {
                let key: String = map
                    .next_key()?
                    .ok_or_else(|| de::Error::custom("empty distribution object"))?;
                let [a, b]: [f64; 2] = map.next_value()?;
                if let Some(extra) = map.next_key::<String>()? {
                    return Err(de::Error::custom(format!(
                        "a distribution has one key; unexpected `{extra}`"
                    )));
                }
                match key.as_str() {
                    "U" => Ok(Param::Uniform(a, b)),
                    "N" => Ok(Param::Normal(a, b)),
                    "LN" => Ok(Param::LogNormal(a, b)),
                    other => Err(de::Error::custom(format!(
                        "unknown distribution `{other}`, expected U, N or LN"
                    ))),
                }
            }
        }
        d.deserialize_any(V)
    }
}

impl JsonSchema for Param {
    fn schema_name() -> Cow<'static, str> {
        "Param".into()
    }
    fn json_schema(_: &mut SchemaGenerator) -> Schema {
        let pair = json_schema!({ "type": "array", "items": { "type": "number" }, "minItems": 2, "maxItems": 2 });
        json_schema!({
            "description": "A number, or a distribution: {\"U\": [lo, hi]} uniform, {\"N\": [mean, sd]} normal, {\"LN\": [mu, sigma]} log-normal.",
            "oneOf": [
                { "type": "number" },
                { "type": "object", "properties": { "U": pair }, "required": ["U"], "additionalProperties": false },
                { "type": "object", "properties": { "N": pair }, "required": ["N"], "additionalProperties": false },
                { "type": "object", "properties": { "LN": pair }, "required": ["LN"], "additionalProperties": false }
            ]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn parses_numbers_and_distributions_and_round_trips() {
        for text in [
            "2.5",
            "3",
            r#"{"U":[1.9,3.6]}"#,
            r#"{"N":[20.0,1.5]}"#,
            r#"{"LN":[0.0,0.1]}"#,
        ] {
            let p: Param = serde_json::from_str(text).unwrap();
            let back: Param = serde_json::from_str(&serde_json::to_string(&p).unwrap()).unwrap();
            assert_eq!(p, back);
        }
        for bad in [
            r#"{"V":[1,2]}"#,
            r#"{"U":[1]}"#,
            r#"{"U":[1,2],"N":[1,2]}"#,
            r#""x""#,
        ] {
            assert!(serde_json::from_str::<Param>(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn uniform_draws_stay_in_range_with_the_right_mean() {
        let p = Param::Uniform(17.0, 25.0);
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(3);
        let draws: Vec<f64> = (0..20_000).map(|_| p.draw(&mut rng)).collect();
        assert!(draws.iter().all(|v| (17.0..=25.0).contains(v)));
        let mean = draws.iter().sum::<f64>() / draws.len() as f64;
        // Standard error of the mean: (8/√12)/√20000 = 0.016; 5 sigma.
        assert!((mean - 21.0).abs() < 0.08, "{mean}");
    }

    #[test]
    // The quantiles of the ends, the centre and a uniform are exact in floating point.
    #[allow(clippy::float_cmp)]
    fn the_normal_quantile_inverts_the_distribution_of_normal_draws() {
        // Second method: the fraction of 200000 standard normal draws below Φ⁻¹(p) is p
        // (binomial standard error sqrt(p (1 - p) / n) <= 1.1e-3; 5 of them).
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(11);
        let mut z: Vec<f64> = (0..200_000)
            .map(|_| Normal::new(0.0, 1.0).unwrap().sample(&mut rng))
            .collect();
        z.sort_by(f64::total_cmp);
        for p in [0.001, 0.01, 0.02425, 0.1, 0.3, 0.5, 0.8, 0.97575, 0.995] {
            let q = normal_quantile(p);
            let below = z.partition_point(|&v| v < q) as f64 / z.len() as f64;
            let se = (p * (1.0 - p) / z.len() as f64).sqrt();
            assert!((below - p).abs() < 5.0 * se, "p {p}: {below}");
            // Symmetry Φ⁻¹(1 - p) = -Φ⁻¹(p), within twice the stated error (at p = 0.02425
            // one side takes the central formula and the other a tail).
            let asym = (normal_quantile(1.0 - p) + q).abs();
            assert!(asym < 2.3e-9 * q.abs().max(1.0), "p {p}: {asym}");
        }
        assert_eq!(normal_quantile(0.5), 0.0);
        assert_eq!(normal_quantile(0.0), f64::NEG_INFINITY);
        assert!(normal_quantile(1.5).is_nan());
        // The quantile of a distribution stays inside the support that validate checks.
        let ln = Param::LogNormal(0.0, 0.5);
        assert_eq!(ln.quantile(0.0), (-SUPPORT_SIGMAS * 0.5).exp());
        assert_eq!(Param::Uniform(2.0, 4.0).quantile(0.25), 2.5);
        assert_eq!(Param::Value(3.0).quantile(0.9), 3.0);
    }

    #[test]
    fn ranges_name_the_path_and_the_range() {
        let r = Range::non_negative("kN");
        let e = Param::Value(-3.0)
            .validate("contacts[0].normal_force_kn", &r)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "contacts[0].normal_force_kn: -3 is outside the allowed range [0, inf) kN"
        );
        let e = Param::Uniform(5.0, 1.0).validate("x", &r).unwrap_err();
        assert!(e.to_string().contains("x.U"));
        assert!(
            Param::LogNormal(0.0, 1.0)
                .validate("x", &Range::between(0.0, true, 1.0, false, ""))
                .is_err()
        );
    }
}
