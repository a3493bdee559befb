//! Errors as Python exceptions.
//!
//! A [`LoopError`] anywhere in an error's chain (a scenario value out of range, an unknown
//! key, a contact that forms no Hertz ellipse, a wheel model that cannot be read), a range
//! error of the time-domain options ([`TimeError::Invalid`], named as the keyword argument:
//! `duration`, `time_step`, `wheel_radius`, ...) or a feature it does not support, and an
//! error of a wheel section file ([`WheelFeError`]: parse, range, inconsistency, a point
//! outside the section; not a mesh or eigen-solver failure) raise
//! `squeal.ScenarioError`, a subclass of `ValueError`, with the attributes `path` (the JSON
//! path of the offending value, e.g. `contacts[1].normal_force_kn`, or the keyword argument
//! for a bad argument), `message` (what is wrong), and `allowed` (the allowed range as the
//! command line prints it, e.g. `[0, inf) kN`, or `None` when the message names none). Its
//! text is the command line's one-line error. An operating-system error raises `OSError`;
//! anything else `RuntimeError`.

use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use squeal_loop::LoopError;
use squeal_time::TimeError;
use wheel_fe::WheelFeError;

pyo3::create_exception!(
    squeal,
    ScenarioError,
    PyValueError,
    "A scenario or argument outside what squeal accepts: `path` (JSON path or argument name), \
     `message`, `allowed` (the allowed range, or None)."
);

/// The words that precede the allowed range in every range error of `squeal_loop`
/// (`Range::check` and the distributions' support check).
const ALLOWED: &str = "allowed range ";

/// `e` as the Python exception it raises.
pub fn to_py(e: &anyhow::Error) -> PyErr {
    let text = squeal_cli::one_line(e);
    for cause in e.chain() {
        if let Some(loop_error) = cause.downcast_ref::<LoopError>() {
            return loop_error_to_py(loop_error, text);
        }
        if let Some(found) = cause
            .downcast_ref::<TimeError>()
            .and_then(|e| time_error(e, &text))
            .or_else(|| {
                cause
                    .downcast_ref::<WheelFeError>()
                    .and_then(|e| section_error(e, &text))
            })
        {
            let (path, message, allowed, text) = found;
            return scenario_error(path, message, allowed, text);
        }
        if cause.downcast_ref::<std::io::Error>().is_some() {
            return PyOSError::new_err(text);
        }
    }
    PyRuntimeError::new_err(text)
}

/// The keyword argument of a command-line flag (`--tone-tolerance` is `tone_tolerance`),
/// with `text` naming it so; any other path as it is.
fn as_argument(path: &str, text: &str) -> (String, String) {
    match path.strip_prefix("--") {
        Some(flag) => {
            let name = flag.replace('-', "_");
            (name.clone(), text.replacen(path, &name, 1))
        }
        None => (path.to_owned(), text.to_owned()),
    }
}

/// Path, message, allowed range and text of a time-domain error that names its input.
fn time_error(e: &TimeError, text: &str) -> Option<(String, String, Option<String>, String)> {
    match e {
        TimeError::Invalid {
            field,
            value,
            allowed,
        } => {
            let (path, text) = as_argument(field, text);
            let message = format!("{value} is not allowed; allowed: {allowed}");
            Some((path, message, Some(allowed.clone()), text))
        }
        TimeError::Unsupported { field, message } => {
            Some((field.clone(), message.clone(), None, text.to_owned()))
        }
        _ => None,
    }
}

/// Path, message, allowed range and text of a wheel section file's error that names its
/// field.
fn section_error(e: &WheelFeError, text: &str) -> Option<(String, String, Option<String>, String)> {
    let (path, message, allowed) = match e {
        WheelFeError::Parse { path, message } => (path.clone(), message.clone(), None),
        WheelFeError::OutOfRange {
            field,
            value,
            allowed,
        } => (
            field.clone(),
            format!("{value}: allowed {allowed}"),
            Some(allowed.clone()),
        ),
        WheelFeError::Invalid { field, message } => (field.clone(), message.clone(), None),
        WheelFeError::PointOutside { field, .. } => (field.clone(), e.to_string(), None),
        _ => return None,
    };
    Some((path, message, allowed, text.to_owned()))
}

fn loop_error_to_py(e: &LoopError, text: String) -> PyErr {
    let (path, message, text) = match e {
        // A command-line flag's range check, reached through a keyword argument: named as
        // the argument.
        LoopError::Invalid { path, message } => {
            let (path, text) = as_argument(path, &text);
            (path, message.clone(), text)
        }
        LoopError::Contact { path, cause } => (path.clone(), cause.to_string(), text),
        LoopError::Wheel { path, source } => (path.clone(), source.to_string(), text),
        LoopError::Track { source } => ("track".to_owned(), source.to_string(), text),
        LoopError::Io { .. } => return PyOSError::new_err(text),
        _ => return PyRuntimeError::new_err(text),
    };
    let allowed = message
        .split_once(ALLOWED)
        .map(|(_, range)| range.to_owned());
    scenario_error(path, message, allowed, text)
}

fn scenario_error(path: String, message: String, allowed: Option<String>, text: String) -> PyErr {
    Python::attach(|py| {
        let err = ScenarioError::new_err(text);
        let value = err.value(py);
        let set = value
            .setattr("path", path)
            .and_then(|()| value.setattr("message", message))
            .and_then(|()| value.setattr("allowed", allowed));
        match set {
            Ok(()) => err,
            Err(e) => e,
        }
    })
}
