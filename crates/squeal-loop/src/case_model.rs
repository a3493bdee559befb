//! One Monte-Carlo case, resolved to SI: contact laws linearised, wheel shapes transferred
//! to the contact points, rail mobility ready, so that G(ω) costs one small assembly.

use crate::error::{LoopError, Result};
use crate::open_loop::{ContactLaw, ContactMatrix, DOFS_PER_CONTACT, LoopMatrices, assemble};
use contact_fastsim::{
    ContactGeometry, ContactMaterial, Creepage, FastsimParams, FrictionModel, Linearisation,
};
use num_complex::Complex64 as C;
use squeal_frames::{ContactPoint, congruence};
use track_mobility::RailMobilityTable;
use wheel_modal::{ContactModes, WheelModel};

/// One contact of a case, in SI units.
#[derive(Debug, Clone)]
pub struct ContactInput {
    /// Name from the scenario.
    pub name: String,
    /// Position relative to point 0 (m) and contact angle (rad).
    pub point: ContactPoint,
    /// Normal load N0, N.
    pub normal_force_n: f64,
    /// Steady creepages.
    pub creepage: Creepage,
    /// Contact geometry (the wheel's rolling curvature already divided by cos θ).
    pub geometry: ContactGeometry,
    /// Friction law.
    pub friction: FrictionModel,
    /// FASTSIM settings.
    pub fastsim: FastsimParams,
}

/// All inputs of one case, in SI units.
#[derive(Debug, Clone)]
pub struct CaseInput {
    /// Rolling speed V0, m/s.
    pub speed_m_s: f64,
    /// Elastic constants of wheel and rail.
    pub material: ContactMaterial,
    /// The contacts, in scenario order.
    pub contacts: Vec<ContactInput>,
}

/// Y = Y^W + Y^R + Y^C from the parts of [`CaseModel::mobility_parts`].
pub fn total_mobility([w, r, c]: &[ContactMatrix; 3]) -> ContactMatrix {
    let mut y = *w;
    for i in 0..8 {
        for j in 0..8 {
            y[i][j] += r[i][j] + c[i][j];
        }
    }
    y
}

/// A linearised, active contact.
#[derive(Debug, Clone)]
pub struct ActiveContact {
    /// Index of the contact in the scenario.
    pub index: usize,
    /// Geometry of the point.
    pub point: ContactPoint,
    /// The steady state and K, H.
    pub linearisation: Linearisation,
}

/// The model of one case at any frequency.
pub struct CaseModel<'a> {
    active: Vec<ActiveContact>,
    dropped: Vec<usize>,
    laws: Vec<ContactLaw>,
    wheel: ContactModes,
    rail: Option<(&'a RailMobilityTable, [[f64; 6]; 8])>,
}

impl<'a> CaseModel<'a> {
    /// Linearises the contacts (dropping those loaded below `min_normal_force_n`) and
    /// prepares the wheel and rail.
    pub fn new(
        input: &CaseInput,
        wheel: &WheelModel,
        rail: Option<&'a RailMobilityTable>,
        min_normal_force_n: f64,
    ) -> Result<Self> {
        let mut active = Vec::new();
        let mut dropped = Vec::new();
        for (index, c) in input.contacts.iter().enumerate() {
            if c.normal_force_n < min_normal_force_n {
                dropped.push(index);
                continue;
            }
            let path = format!("contacts[{index}]");
            let to_loop = |cause| LoopError::Contact {
                path: path.clone(),
                cause,
            };
            let law = contact_fastsim::ContactLaw::new(
                &c.geometry,
                input.material,
                c.normal_force_n,
                c.friction,
                c.fastsim,
            )
            .map_err(to_loop)?;
            let linearisation = law
                .linearise(&c.creepage, c.normal_force_n, input.speed_m_s)
                .map_err(to_loop)?;
            active.push(ActiveContact {
                index,
                point: c.point,
                linearisation,
            });
        }
        if active.is_empty() {
            return Err(crate::error::invalid(
                "contacts",
                format!("every contact is loaded below the {min_normal_force_n} N threshold"),
            ));
        }
        let points: Vec<ContactPoint> = active.iter().map(|a| a.point).collect();
        let wheel = ContactModes::new(wheel, &points)
            .map_err(crate::error::wheel_error("wheel.modal_model"))?;
        let rail = rail.map(|table| {
            let mut s = [[0.0; 6]; 8];
            for (k, p) in points.iter().enumerate() {
                for (r, row) in p.selector().iter().enumerate() {
                    s[DOFS_PER_CONTACT * k + r] = *row;
                }
            }
            (table, s)
        });
        let laws = active
            .iter()
            .map(|a| ContactLaw {
                k: a.linearisation.k,
                h: a.linearisation.h,
            })
            .collect();
        Ok(Self {
            active,
            dropped,
            laws,
            wheel,
            rail,
        })
    }

    /// The linearised contacts.
    pub fn active(&self) -> &[ActiveContact] {
        &self.active
    }

    /// Scenario indices of the contacts dropped for want of load.
    pub fn dropped(&self) -> &[usize] {
        &self.dropped
    }

    /// The wheel's shapes at the active contacts.
    pub fn wheel(&self) -> &ContactModes {
        &self.wheel
    }

    /// Wheel, rail and contact-spring mobilities at the contacts.
    pub fn mobility_parts(&self, omega: f64) -> Result<[ContactMatrix; 3]> {
        let zero = [[C::new(0.0, 0.0); 8]; 8];
        let mut wheel = zero;
        self.wheel
            .mobility(omega, &mut wheel)
            .map_err(crate::error::wheel_error("wheel.modal_model"))?;
        let rail = match &self.rail {
            None => zero,
            Some((table, s)) => {
                let y0 = table.eval(omega)?;
                congruence(s, &y0, s)
            }
        };
        let mut contact = zero;
        for (k, a) in self.active.iter().enumerate() {
            let n = DOFS_PER_CONTACT * k + 2;
            contact[n][n] = C::new(0.0, omega / a.linearisation.state.hertz.stiffness_n_per_m);
        }
        Ok([wheel, rail, contact])
    }

    /// The total mobility Y = Y^W + Y^R + Y^C.
    pub fn mobility(&self, omega: f64) -> Result<ContactMatrix> {
        Ok(total_mobility(&self.mobility_parts(omega)?))
    }

    /// B, E and G at ω (rad/s); `None` at an exactly singular normal block.
    pub fn open_loop(&self, omega: f64) -> Result<Option<LoopMatrices>> {
        Ok(assemble(&self.mobility(omega)?, &self.laws))
    }

    /// The contact laws in loop order.
    pub fn laws(&self) -> &[ContactLaw] {
        &self.laws
    }

    /// Whether the rail is rigid.
    pub fn rigid_rail(&self) -> bool {
        self.rail.is_none()
    }
}
