//! The mobilities of a scenario's nominal case (every distribution at its mean) against
//! frequency: what `squeal mobility` writes to `mobility.csv`, shared with the Python
//! package's `mobility`.

use anyhow::Result;
use num_complex::Complex64 as C;
use squeal_frames::{LOOP_DOF_NAMES, Mat6};
use squeal_loop::scenario::{Range, Scenario};
use squeal_loop::{ContactMatrix, Study};
use wheel_modal::PointMobility;

/// The number of frequencies of the grid (`--points`): 2 to 100 000.
pub const POINTS: Range = Range::between(2.0, true, 100_000.0, true, "(whole number)");

/// The mobilities of the nominal case at each frequency.
pub struct Mobilities {
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Names of the loop DOFs of the loaded contacts, in matrix order (`x1 y1 z1 s1 ...`);
    /// the first `dofs.len()` rows and columns of each [`ContactMatrix`] are theirs.
    pub dofs: Vec<&'static str>,
    /// Wheel mobility at the contacts, contact frames.
    pub wheel: Vec<ContactMatrix>,
    /// Rail mobility at the contacts, contact frames.
    pub rail: Vec<ContactMatrix>,
    /// The Hertz springs, i w / k_H on the normal DOFs.
    pub contact: Vec<ContactMatrix>,
    /// wheel + rail + contact (Eq. 3.1).
    pub total: Vec<ContactMatrix>,
    /// The wheel at point 0, wheel frame.
    pub wheel_ref: Vec<Mat6<C>>,
    /// The rail at its reference point, same axes (None for a rigid track).
    pub rail_ref: Option<Vec<Mat6<C>>>,
}

/// The mobilities of the nominal case of `scenario` (whose study is `study`) at
/// `frequencies_hz`, calling `progress` after each frequency.
pub fn nominal(
    scenario: &Scenario,
    study: &Study,
    frequencies_hz: &[f64],
    progress: &dyn Fn(),
) -> Result<Mobilities> {
    let (input, _) = scenario.nominal()?;
    let model = study.model(&input)?;
    let wheel_ref = PointMobility::new(&scenario.wheel);
    let dofs = model
        .active()
        .iter()
        .flat_map(|a| LOOP_DOF_NAMES[4 * a.index..4 * a.index + 4].iter().copied())
        .collect();
    let mut out = Mobilities {
        frequencies_hz: frequencies_hz.to_vec(),
        dofs,
        wheel: Vec::new(),
        rail: Vec::new(),
        contact: Vec::new(),
        total: Vec::new(),
        wheel_ref: Vec::new(),
        rail_ref: study.rail().map(|_| Vec::new()),
    };
    for &f in frequencies_hz {
        let w = 2.0 * std::f64::consts::PI * f;
        let parts = model.mobility_parts(w)?;
        out.total.push(squeal_loop::total_mobility(&parts));
        let [wheel, rail, contact] = parts;
        out.wheel.push(wheel);
        out.rail.push(rail);
        out.contact.push(contact);
        out.wheel_ref.push(wheel_ref.at(w)?);
        if let (Some(table), Some(refs)) = (study.rail(), out.rail_ref.as_mut()) {
            refs.push(table.eval(w)?);
        }
        progress();
    }
    Ok(out)
}
