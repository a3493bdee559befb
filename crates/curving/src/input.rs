//! What the solver is given: the bogie, the curve, the operating point and the numerical
//! settings, each with its allowed ranges (checked before any work).

use crate::error::{CurvingError, check_range};
use contact_fastsim::{ElasticMaterial, FastsimParams};

/// Allowed axle spacing, m.
pub const AXLE_SPACING_M: [f64; 2] = [0.5, 4.0];
/// Allowed axle load (vertical force of one wheelset on its two rails), N.
pub const AXLE_LOAD_N: [f64; 2] = [1e3, 3e5];
/// Allowed primary lateral stiffness per wheelset, N/m.
pub const LATERAL_STIFFNESS_N_PER_M: [f64; 2] = [1e3, 1e10];
/// Allowed primary yaw stiffness per wheelset, N m/rad.
pub const YAW_STIFFNESS_NM_PER_RAD: [f64; 2] = [1e3, 1e11];
/// Allowed height of the lateral load's line of action above the axle centres, m.
pub const CG_HEIGHT_M: [f64; 2] = [0.0, 3.0];
/// Smallest allowed curve radius magnitude, m (profile-contact's curvature range).
pub const MIN_RADIUS_M: f64 = 5.0;
/// Allowed cant (rise of the outer rail), m.
pub const CANT_M: [f64; 2] = [0.0, 0.2];
/// Allowed cant base (lateral distance between the rails' running points), m.
pub const CANT_BASE_M: [f64; 2] = [0.9, 2.0];
/// Allowed speed, m/s (quasi-static rolling: not at rest).
pub const SPEED_M_S: [f64; 2] = [0.1, 100.0];
/// Allowed friction coefficient.
pub const FRICTION: [f64; 2] = [0.01, 1.0];
/// Allowed lateral rail offset (track irregularity), m.
pub const RAIL_OFFSET_M: [f64; 2] = [-0.02, 0.02];

/// How the two wheels of a wheelset turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelsetKind {
    /// Both wheels on one axle: one spin rate, zero net torque on the axle.
    SolidAxle,
    /// Independently rotating wheels: a spin rate per wheel, zero torque on each.
    IndependentWheels,
}

/// A two-axle bogie with a rigid frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bogie {
    /// Solid axles or independently rotating wheels (both wheelsets alike).
    pub wheelsets: WheelsetKind,
    /// Distance between the two axles, m (L).
    pub axle_spacing_m: f64,
    /// Vertical load of one wheelset on its rails on level track at rest, N (the wheelset's
    /// own weight included: it is applied at the axle centre).
    pub axle_load_n: f64,
    /// Primary lateral stiffness between one wheelset and the frame, N/m.
    pub primary_lateral_stiffness_n_per_m: f64,
    /// Primary yaw stiffness between one wheelset and the frame, N m/rad.
    pub primary_yaw_stiffness_nm_per_rad: f64,
    /// Height h of the line of action of the lateral (cant-deficiency) load above the axle
    /// centres, m: each wheelset receives the roll moment `h F_c` of its share F_c of that
    /// load (lateral load transfer; 0 = none). For a car-body centre of gravity at height
    /// H above the rails, H - r0.
    pub cg_height_m: f64,
}

/// A curve of constant radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curve {
    /// Radius, m, signed as profile-contact's curvature: positive for a curve to the right
    /// (centre on the track's +y side), negative to the left; `f64::INFINITY` for straight
    /// track. |R| >= [`MIN_RADIUS_M`].
    pub radius_m: f64,
    /// Cant: the rise of the outer rail over the inner one, m (0 on straight track).
    pub cant_m: f64,
    /// Cant base: lateral distance between the two rails' running points, m (1.5 m for
    /// standard gauge); the cant angle is `asin(cant / base)`.
    pub cant_base_m: f64,
}

impl Curve {
    /// Straight track, no cant.
    pub fn straight() -> Self {
        Self {
            radius_m: f64::INFINITY,
            cant_m: 0.0,
            cant_base_m: 1.5,
        }
    }

    /// Signed curvature 1/R, 1/m (0 on straight track).
    pub fn curvature_per_m(&self) -> f64 {
        if self.radius_m.is_infinite() {
            0.0
        } else {
            1.0 / self.radius_m
        }
    }

    /// Checks the fields.
    pub fn check(&self) -> Result<(), CurvingError> {
        if !(self.radius_m.is_infinite() || self.radius_m.abs() >= MIN_RADIUS_M)
            || self.radius_m.is_nan()
        {
            return Err(CurvingError::OutOfRange {
                field: "curve.radius_m".into(),
                value: self.radius_m,
                range: format!("|R| >= {MIN_RADIUS_M} m, or infinite (straight track)"),
            });
        }
        check_range("curve.cant_m", self.cant_m, CANT_M[0], CANT_M[1])?;
        check_range(
            "curve.cant_base_m",
            self.cant_base_m,
            CANT_BASE_M[0],
            CANT_BASE_M[1],
        )?;
        if self.radius_m.is_infinite() && self.cant_m != 0.0 {
            return Err(CurvingError::OutOfRange {
                field: "curve.cant_m".into(),
                value: self.cant_m,
                range: "0 on straight track (cant has no outer rail to raise)".into(),
            });
        }
        Ok(())
    }
}

/// The operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// Friction coefficient of every contact (constant: the equilibrium does not use a
    /// falling law).
    pub friction_coefficient: f64,
    /// Track irregularity as a lateral offset of both rails under the leading and trailing
    /// axle, m (track y: positive to the right).
    pub lateral_offset_m: [f64; 2],
}

/// Allowed reduction factor eps of Kik and Piotrowski's virtual penetration (the paper uses
/// 0.55; 0.5 makes a circular Hertz contact exact).
pub const PENETRATION_FACTOR: [f64; 2] = [0.3, 0.8];

/// How a contact's normal force follows from the overlap of the undeformed profiles
/// (docs/curving.md, "Normal contact"). The default of [`CurvingParams`] is
/// [`NormalContact::KIK_PIOTROWSKI`]: the method made for non-Hertzian wheel/rail contact,
/// with which the solver converges on the paper's 18 m curve at every design point for
/// every bogie tried (Hertz: not for every bogie).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum NormalContact {
    /// Hertz at each local minimum of the gap (profile-contact's contact search):
    /// `N = (delta / c_H)^(3/2)` from the contact's curvatures (Johnson 1985, Sect. 4.2).
    /// Exact for non-conformal contacts; near-conformal ones (a concave flange root on a
    /// rail fillet) have their curvature floored and jump between minima.
    Hertz,
    /// Kik and Piotrowski's approximate non-Hertzian method over each run of overlapping
    /// samples (Vehicle System Dynamics 46, 2008): continuous in the pose through conformal
    /// contact. `penetration_factor` is the virtual penetration's reduction eps
    /// ([`PENETRATION_FACTOR`]).
    KikPiotrowski {
        /// eps, the paper's 0.55 by default.
        penetration_factor: f64,
    },
}

impl NormalContact {
    /// Kik-Piotrowski with the paper's eps = 0.55.
    pub const KIK_PIOTROWSKI: Self = NormalContact::KikPiotrowski {
        penetration_factor: 0.55,
    };
}

/// Numerical settings and the contact material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvingParams {
    /// Wheel and rail material (both the same).
    pub material: ElasticMaterial,
    /// FASTSIM grid and variant for the creep forces.
    pub fastsim: FastsimParams,
    /// Convergence: every force residual (N) at most this.
    pub force_tolerance_n: f64,
    /// Convergence: every moment residual (N m) at most this.
    pub moment_tolerance_nm: f64,
    /// Cap on Newton iterations in all (continuation steps together).
    pub max_iterations: usize,
    /// Continuation steps from straight track to the curve to begin with (halved on
    /// failure, down to 1/1024 of the curve).
    pub continuation_steps: usize,
    /// Floor of Hertz's transverse relative curvature B, 1/m: a near-conformal contact
    /// (a concave flange root on a rail fillet) is treated as if B were this.
    pub min_relative_curvature_per_m: f64,
    /// The normal contact model, Kik-Piotrowski (eps = 0.55) by default; Hertz's B floor
    /// above applies to [`NormalContact::Hertz`] only.
    pub normal_contact: NormalContact,
}

impl Default for CurvingParams {
    fn default() -> Self {
        Self {
            material: ElasticMaterial::STEEL,
            fastsim: FastsimParams {
                nx: 20,
                ny: 20,
                ..FastsimParams::default()
            },
            force_tolerance_n: 150.0,
            moment_tolerance_nm: 150.0,
            max_iterations: 400,
            continuation_steps: 4,
            min_relative_curvature_per_m: 1.0,
            normal_contact: NormalContact::KIK_PIOTROWSKI,
        }
    }
}

impl Bogie {
    /// Checks the fields.
    pub fn check(&self) -> Result<(), CurvingError> {
        check_range(
            "bogie.axle_spacing_m",
            self.axle_spacing_m,
            AXLE_SPACING_M[0],
            AXLE_SPACING_M[1],
        )?;
        check_range(
            "bogie.axle_load_n",
            self.axle_load_n,
            AXLE_LOAD_N[0],
            AXLE_LOAD_N[1],
        )?;
        check_range(
            "bogie.primary_lateral_stiffness_n_per_m",
            self.primary_lateral_stiffness_n_per_m,
            LATERAL_STIFFNESS_N_PER_M[0],
            LATERAL_STIFFNESS_N_PER_M[1],
        )?;
        check_range(
            "bogie.primary_yaw_stiffness_nm_per_rad",
            self.primary_yaw_stiffness_nm_per_rad,
            YAW_STIFFNESS_NM_PER_RAD[0],
            YAW_STIFFNESS_NM_PER_RAD[1],
        )?;
        check_range(
            "bogie.cg_height_m",
            self.cg_height_m,
            CG_HEIGHT_M[0],
            CG_HEIGHT_M[1],
        )?;
        Ok(())
    }
}

impl Operating {
    /// Checks the fields.
    pub fn check(&self) -> Result<(), CurvingError> {
        check_range(
            "operating.speed_m_s",
            self.speed_m_s,
            SPEED_M_S[0],
            SPEED_M_S[1],
        )?;
        check_range(
            "operating.friction_coefficient",
            self.friction_coefficient,
            FRICTION[0],
            FRICTION[1],
        )?;
        for (i, e) in self.lateral_offset_m.iter().enumerate() {
            check_range(
                &format!("operating.lateral_offset_m[{i}]"),
                *e,
                RAIL_OFFSET_M[0],
                RAIL_OFFSET_M[1],
            )?;
        }
        Ok(())
    }
}

impl CurvingParams {
    /// Checks the fields.
    pub fn check(&self) -> Result<(), CurvingError> {
        let wrap = |e: contact_fastsim::ContactError| CurvingError::OutOfRange {
            field: "params".into(),
            value: f64::NAN,
            range: e.to_string(),
        };
        self.material.validate().map_err(wrap)?;
        self.fastsim.validate().map_err(wrap)?;
        check_range(
            "params.force_tolerance_n",
            self.force_tolerance_n,
            1e-9,
            1e3,
        )?;
        check_range(
            "params.moment_tolerance_nm",
            self.moment_tolerance_nm,
            1e-9,
            1e3,
        )?;
        check_range(
            "params.max_iterations",
            self.max_iterations as f64,
            1.0,
            1e5,
        )?;
        check_range(
            "params.continuation_steps",
            self.continuation_steps as f64,
            1.0,
            1024.0,
        )?;
        check_range(
            "params.min_relative_curvature_per_m",
            self.min_relative_curvature_per_m,
            1e-3,
            1e3,
        )?;
        if let NormalContact::KikPiotrowski { penetration_factor } = self.normal_contact {
            check_range(
                "params.normal_contact.penetration_factor",
                penetration_factor,
                PENETRATION_FACTOR[0],
                PENETRATION_FACTOR[1],
            )?;
        }
        Ok(())
    }
}
