//! Input checks shared by every figure. Each error names the field (with its index), the
//! value and what is allowed, so that a caller can find the offending number.

use super::axis::Scale;
use crate::error::{Result, reject};

/// A title or label that must say something.
pub(crate) fn text(what: &str, s: &str) -> Result<()> {
    if s.trim().is_empty() {
        reject!("{what} is empty: every figure needs a title and axis labels with units");
    }
    Ok(())
}

/// Non-empty and finite.
pub(crate) fn finite(what: &str, values: &[f64]) -> Result<()> {
    if values.is_empty() {
        reject!("{what} is empty: a figure needs at least one value");
    }
    if let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        reject!("{what}[{i}] = {v}: values must be finite");
    }
    Ok(())
}

/// Non-empty, finite and mapped by `scale` (log axes need > 0, dB axes non-zero).
pub(crate) fn to_plot(what: &str, values: &[f64], scale: Scale) -> Result<Vec<f64>> {
    finite(what, values)?;
    values
        .iter()
        .enumerate()
        .map(|(i, &v)| match scale.to_plot(v) {
            Some(p) => Ok(p),
            None => reject!("{what}[{i}] = {v}: needs {}", scale.requirement()),
        })
        .collect()
}

/// One finite value mapped by `scale`.
pub(crate) fn scalar(what: &str, v: f64, scale: Scale) -> Result<f64> {
    match scale.to_plot(v) {
        Some(p) => Ok(p),
        None if !v.is_finite() => reject!("{what} = {v}: must be finite"),
        None => reject!("{what} = {v}: needs {}", scale.requirement()),
    }
}

/// Two arrays that pair up element by element.
pub(crate) fn same_len(what_a: &str, a: usize, what_b: &str, b: usize) -> Result<()> {
    if a != b {
        reject!("{what_a} has {a} values but {what_b} has {b}: they must pair up one to one");
    }
    Ok(())
}

/// Strictly increasing (axes of grids and time signals).
pub(crate) fn increasing(what: &str, values: &[f64]) -> Result<()> {
    if let Some(i) = (1..values.len()).find(|&i| values[i] <= values[i - 1]) {
        reject!(
            "{what}[{i}] = {} after {what}[{}] = {}: values must increase strictly",
            values[i],
            i - 1,
            values[i - 1]
        );
    }
    Ok(())
}

/// The smallest and largest of non-empty finite values.
pub(crate) fn extent(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_field_index_and_value() {
        let e = finite("series[1] 'normal'.y", &[1.0, f64::NAN])
            .unwrap_err()
            .to_string();
        assert_eq!(e, "series[1] 'normal'.y[1] = NaN: values must be finite");
        let e = finite("x", &[]).unwrap_err().to_string();
        assert!(e.starts_with("x is empty"), "{e}");
        let e = to_plot("f", &[10.0, -5.0], Scale::Log)
            .unwrap_err()
            .to_string();
        assert_eq!(e, "f[1] = -5: needs a value > 0 on a logarithmic axis");
        let e = to_plot("y", &[0.0], Scale::Decibel { reference: 1.0 })
            .unwrap_err()
            .to_string();
        assert!(e.contains("y[0] = 0") && e.contains("non-zero"), "{e}");
        let e = increasing("time_s", &[0.0, 1.0, 1.0])
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("time_s[2] = 1 after time_s[1] = 1"), "{e}");
        let e = same_len("x", 3, "y", 2).unwrap_err().to_string();
        assert!(e.contains("x has 3 values but y has 2"), "{e}");
        assert!(text("title", "  ").is_err());
        assert_eq!(extent([3.0, -1.0, 2.0]), (-1.0, 3.0));
    }
}
