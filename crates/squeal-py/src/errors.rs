//! Errors as Python exceptions.
//!
//! A [`LoopError`] anywhere in an error's chain (a scenario value out of range, an unknown
//! key, a contact that forms no Hertz ellipse, a wheel model that cannot be read) raises
//! `squeal.ScenarioError`, a subclass of `ValueError`, with the attributes `path` (the JSON
//! path of the offending value, e.g. `contacts[1].normal_force_kn`, or the keyword argument
//! for a bad argument), `message` (what is wrong), and `allowed` (the allowed range as the
//! command line prints it, e.g. `[0, inf) kN`, or `None` when the message names none). Its
//! text is the command line's one-line error. An operating-system error raises `OSError`;
//! anything else `RuntimeError`.

use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use squeal_loop::LoopError;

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
            return scenario_error(loop_error, text);
        }
        if cause.downcast_ref::<std::io::Error>().is_some() {
            return PyOSError::new_err(text);
        }
    }
    PyRuntimeError::new_err(text)
}

fn scenario_error(e: &LoopError, text: String) -> PyErr {
    let (path, message, text) = match e {
        // A command-line flag's range check, reached through a keyword argument: named as
        // the argument (`--tone-tolerance` as `tone_tolerance`).
        LoopError::Invalid { path, message } => match path.strip_prefix("--") {
            Some(flag) => {
                let name = flag.replace('-', "_");
                let text = text.replacen(path.as_str(), &name, 1);
                (name, message.clone(), text)
            }
            None => (path.clone(), message.clone(), text),
        },
        LoopError::Contact { path, cause } => (path.clone(), cause.to_string(), text),
        LoopError::Wheel { path, source } => (path.clone(), source.to_string(), text),
        LoopError::Track { source } => ("track".to_owned(), source.to_string(), text),
        LoopError::Io { .. } => return PyOSError::new_err(text),
        _ => return PyRuntimeError::new_err(text),
    };
    let allowed = message
        .split_once(ALLOWED)
        .map(|(_, range)| range.to_owned());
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
