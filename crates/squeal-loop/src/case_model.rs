//! One Monte-Carlo case, resolved to SI: contact laws built and linearised, wheel shapes
//! transferred to the contact points, contact selectors stacked, rail mobility ready, so that
//! G(ω) costs one small assembly. [`CaseModel`] is the one hand-off from a drawn case to any
//! analysis: the frequency-domain loop here and the time domain (`squeal-time`) read
//! everything of the case from it.

use crate::eig_small::SmallMat;
use crate::error::{LoopError, Result};
use crate::open_loop::{
    ContactMatrix, DOFS_PER_CONTACT, LinearisedContact, LoopMatrices, MAX_CONTACTS, assemble,
    assemble_g,
};
use contact_fastsim::{
    ContactGeometry, ContactLaw, ContactMaterial, Creepage, FastsimParams, FrictionModel,
    Linearisation,
};
use num_complex::Complex64 as C;
use squeal_frames::{ContactPoint, congruence};
use track_mobility::{RailFit, RailMobilityTable};
use wheel_modal::{ContactModes, ContactShapes, WheelModalError, WheelModel};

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
    /// How the wheel's mode shapes reach the contacts (`wheel.contact_shapes`).
    pub wheel_shapes: ContactShapes,
    /// The wheel with this case's drawn damping factors (`wheel.damping_multipliers` given
    /// as distributions); `None`: the scenario's wheel.
    pub wheel: Option<WheelModel>,
    /// The rail table of this case's drawn track (`track` keys given as distributions);
    /// `None`: the study's shared table.
    pub rail: Option<RailMobilityTable>,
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

/// An active contact: its nonlinear law and the law's linearisation at the steady state.
#[derive(Debug, Clone)]
pub struct ActiveContact {
    /// Index of the contact in the scenario.
    pub index: usize,
    /// Geometry of the point.
    pub point: ContactPoint,
    /// Hertz and FASTSIM with the friction law (built once per case).
    pub law: ContactLaw<FrictionModel>,
    /// The steady state and K, H.
    pub linearisation: Linearisation,
}

/// The stacked contact selectors S over the loop DOFs: rows `4k..4k+4` are active contact
/// k's [`ContactPoint::selector`], rows past the active contacts are zero.
pub type StackedSelectors = [[f64; 6]; DOFS_PER_CONTACT * MAX_CONTACTS];

/// An elastic rail as a case sees it: tabulated on the frequency axis (the criterion, as the
/// paper) and as a rational fit off it (closed-loop poles at complex frequency).
#[derive(Debug, Clone, Copy)]
pub struct ElasticRail<'a> {
    /// The track models' mobility, tabulated over the band.
    pub table: &'a RailMobilityTable,
    /// Its causal rational fit (error in band: [`RailFit::report`]); none for a drawn track
    /// (one fit per case would cost more than the case), whose cases then have no poles.
    pub fit: Option<&'a RailFit>,
}

/// The model of one case: its drawn input, the wheel at the contacts, the contact laws and
/// the rail; everything an analysis of the case needs.
pub struct CaseModel<'a> {
    input: &'a CaseInput,
    wheel_model: &'a WheelModel,
    active: Vec<ActiveContact>,
    dropped: Vec<usize>,
    linearised: Vec<LinearisedContact>,
    wheel: ContactModes,
    selectors: StackedSelectors,
    rail: Rail<'a>,
}

/// The rail of a [`CaseModel`].
#[derive(Debug, Clone, Copy)]
enum Rail<'a> {
    Rigid,
    Elastic(ElasticRail<'a>),
    /// An elastic rail known by its rational fit alone ([`CaseModel::on_rail_fit`]): what the
    /// time domain integrates, ready before the table.
    FitOnly(&'a RailFit),
}

impl<'a> CaseModel<'a> {
    /// Builds and linearises the contact laws (dropping the contacts loaded below
    /// `min_normal_force_n`) and prepares the wheel and rail.
    pub fn new(
        input: &'a CaseInput,
        wheel: &'a WheelModel,
        rail: Option<ElasticRail<'a>>,
        min_normal_force_n: f64,
    ) -> Result<Self> {
        let rail = rail.map_or(Rail::Rigid, Rail::Elastic);
        Self::with_rail(input, wheel, rail, min_normal_force_n)
    }

    /// [`new`](Self::new) with the rail as the time domain sees it: its rational fit (`None`:
    /// a rigid rail), without the table. Everything but the rail's mobility on the frequency
    /// axis is [`new`](Self::new)'s, bit for bit (the table is not read in the set-up), so
    /// that a simulation can start before the table is built; [`Self::mobility`] and what
    /// uses it (the crossings) are an error on such a model.
    pub fn on_rail_fit(
        input: &'a CaseInput,
        wheel: &'a WheelModel,
        fit: Option<&'a RailFit>,
        min_normal_force_n: f64,
    ) -> Result<Self> {
        let rail = fit.map_or(Rail::Rigid, Rail::FitOnly);
        Self::with_rail(input, wheel, rail, min_normal_force_n)
    }

    fn with_rail(
        input: &'a CaseInput,
        wheel: &'a WheelModel,
        rail: Rail<'a>,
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
            let law = ContactLaw::new(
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
                law,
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
        let wheel_modes =
            ContactModes::with_shapes(wheel, &points, input.wheel_shapes).map_err(|e| {
                // A contact the stored field does not reach is a matter of the method chosen.
                let path = match e {
                    WheelModalError::SectionField { .. } => "wheel.contact_shapes",
                    _ => "wheel.modal_model",
                };
                crate::error::wheel_error(path)(e)
            })?;
        let mut selectors = [[0.0; 6]; DOFS_PER_CONTACT * MAX_CONTACTS];
        for (k, p) in points.iter().enumerate() {
            for (r, row) in p.selector().iter().enumerate() {
                selectors[DOFS_PER_CONTACT * k + r] = *row;
            }
        }
        let linearised = active
            .iter()
            .map(|a| LinearisedContact {
                k: a.linearisation.k,
                h: a.linearisation.h,
            })
            .collect();
        Ok(Self {
            input,
            wheel_model: wheel,
            active,
            dropped,
            linearised,
            wheel: wheel_modes,
            selectors,
            rail,
        })
    }

    /// The drawn input the case was made from.
    pub fn input(&self) -> &'a CaseInput {
        self.input
    }

    /// The wheel's modal model (shapes at point 0).
    pub fn wheel_model(&self) -> &'a WheelModel {
        self.wheel_model
    }

    /// The stacked contact selectors of the active contacts.
    pub fn selectors(&self) -> &StackedSelectors {
        &self.selectors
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
        let mut contact = zero;
        for (n, y) in self.springs(omega) {
            contact[n][n] = y;
        }
        Ok([
            self.wheel_part(omega)?,
            self.rail_part(omega)?.unwrap_or(zero),
            contact,
        ])
    }

    /// The wheel's mobility at the contacts.
    fn wheel_part(&self, omega: f64) -> Result<ContactMatrix> {
        let mut wheel = [[C::new(0.0, 0.0); 8]; 8];
        self.wheel
            .mobility(omega, &mut wheel)
            .map_err(crate::error::wheel_error("wheel.modal_model"))?;
        Ok(wheel)
    }

    /// The rail's mobility at the contacts, none on a rigid rail.
    fn rail_part(&self, omega: f64) -> Result<Option<ContactMatrix>> {
        let table = match self.rail {
            Rail::Rigid => return Ok(None),
            Rail::Elastic(rail) => rail.table,
            Rail::FitOnly(_) => {
                return Err(crate::error::invalid(
                    "track",
                    "the case's model was made from the rail's fit alone (for the time \
                     domain): no rail table for the mobility on the frequency axis",
                ));
            }
        };
        let y0 = table.eval(omega)?;
        Ok(Some(congruence(&self.selectors, &y0, &self.selectors)))
    }

    /// The Hertz springs' mobilities `iω/k_H`: (loop DOF of each active contact's normal, value).
    fn springs(&self, omega: f64) -> impl Iterator<Item = (usize, C)> + '_ {
        self.active.iter().enumerate().map(move |(k, a)| {
            (
                DOFS_PER_CONTACT * k + 2,
                C::new(0.0, omega / a.linearisation.state.hertz.stiffness_n_per_m),
            )
        })
    }

    /// The total mobility Y = Y^W + Y^R + Y^C: the sums of [`total_mobility`] over
    /// [`Self::mobility_parts`], Y^W + (Y^R + Y^C) entry by entry, formed in place (the
    /// three parts cost three matrix copies per evaluation of G).
    pub fn mobility(&self, omega: f64) -> Result<ContactMatrix> {
        let mut y = self.wheel_part(omega)?;
        match self.rail_part(omega)? {
            Some(mut rest) => {
                for (n, c) in self.springs(omega) {
                    rest[n][n] += c;
                }
                for (row, r) in y.iter_mut().zip(&rest) {
                    for (v, w) in row.iter_mut().zip(r) {
                        *v += w;
                    }
                }
            }
            // Y^R = 0: Y^W + (0 + Y^C) is Y^W + Y^C.
            None => {
                for (n, c) in self.springs(omega) {
                    y[n][n] += c;
                }
            }
        }
        Ok(y)
    }

    /// B, E and G at ω (rad/s); `None` at an exactly singular normal block.
    pub fn open_loop(&self, omega: f64) -> Result<Option<LoopMatrices>> {
        Ok(assemble(&self.mobility(omega)?, &self.linearised))
    }

    /// G alone at ω (rad/s) into the leading block of `g` ([`assemble_g`], the bits of
    /// [`Self::open_loop`]'s G); its size, `None` at an exactly singular normal block.
    pub fn open_loop_g(&self, omega: f64, g: &mut SmallMat) -> Result<Option<usize>> {
        let n = 3 * self.linearised.len();
        Ok(assemble_g(&self.mobility(omega)?, &self.linearised, g).then_some(n))
    }

    /// B, E and G continued to complex frequency `s` (1/s): the wheel's modal sum in its
    /// Laplace form ([`ContactModes::mobility_at`]), the Hertz springs `s/k_H`, and the rail
    /// (none when rigid; an elastic one through its rational fit, [`RailFit::mobility_at`],
    /// so that at s = iω this is G(ω) up to the fit's error in band); `None` at an exactly
    /// singular normal block.
    pub fn open_loop_at(&self, s: C) -> Result<Option<LoopMatrices>> {
        Ok(assemble(&self.mobility_at(s)?, &self.linearised))
    }

    /// G alone at complex frequency `s` into the leading block of `g` (the bits of
    /// [`Self::open_loop_at`]'s G, as [`Self::open_loop_g`]); its size, `None` at an exactly
    /// singular normal block.
    pub fn open_loop_g_at(&self, s: C, g: &mut SmallMat) -> Result<Option<usize>> {
        let n = 3 * self.linearised.len();
        Ok(assemble_g(&self.mobility_at(s)?, &self.linearised, g).then_some(n))
    }

    /// The total mobility at the contacts continued to complex frequency `s`
    /// ([`Self::open_loop_at`]).
    fn mobility_at(&self, s: C) -> Result<ContactMatrix> {
        let mut y = [[C::new(0.0, 0.0); 8]; 8];
        self.wheel
            .mobility_at(s, &mut y)
            .map_err(crate::error::wheel_error("wheel.modal_model"))?;
        let fit = match self.rail {
            Rail::Rigid => None,
            Rail::Elastic(rail) => Some(rail.fit.ok_or_else(|| {
                crate::error::invalid(
                    "track",
                    "a drawn track has no rational fit: no closed-loop poles off the frequency axis",
                )
            })?),
            Rail::FitOnly(fit) => Some(fit),
        };
        if let Some(fit) = fit {
            let yr = congruence(&self.selectors, &fit.mobility_at(s), &self.selectors);
            for (row, r) in y.iter_mut().zip(&yr) {
                for (v, w) in row.iter_mut().zip(r) {
                    *v += w;
                }
            }
        }
        for (k, a) in self.active.iter().enumerate() {
            let n = DOFS_PER_CONTACT * k + 2;
            y[n][n] += s / a.linearisation.state.hertz.stiffness_n_per_m;
        }
        Ok(y)
    }

    /// The linearised contact laws in loop order.
    pub fn linearised_laws(&self) -> &[LinearisedContact] {
        &self.linearised
    }

    /// Whether the open loop continues off the frequency axis ([`Self::open_loop_at`]): on a
    /// rigid rail or through the rail's rational fit; not for a drawn track.
    pub fn continues_off_axis(&self) -> bool {
        match self.rail {
            Rail::Elastic(r) => r.fit.is_some(),
            Rail::Rigid | Rail::FitOnly(_) => true,
        }
    }

    /// Whether the rail is rigid.
    pub fn rigid_rail(&self) -> bool {
        matches!(self.rail, Rail::Rigid)
    }
}
