//! Steady-state curving of a two-axle bogie: where both wheelsets run on a curve of
//! constant radius at constant speed, and the load, creepages and creep forces of every
//! contact of every wheel — the contact conditions a squeal study needs (paper Table 1),
//! from the track and the vehicle instead of a multibody model.
//!
//! # Model (details, sources and tests: `docs/curving.md`)
//! Quasi-static equilibrium of a rigid bogie frame and two wheelsets (solid axles or
//! independently rotating wheels) joined by primary lateral and yaw springs, in the frame
//! that follows the curve at the speed V and turns with it:
//! - **Geometry and creepages** from the profiles (`profile_contact::Wheelset::contacts_at`):
//!   every contact of each wheel (tread, flange, flange back on a guard) at the wheelset's
//!   lateral shift, yaw, roll and height.
//! - **Normal contact, elastic**: each contact's normal force from the overlap of the
//!   undeformed profiles, so two-point contact on both wheels (flange and flange back on a
//!   grooved rail's guard) is determinate. By default ([`CurvingParams::default`])
//!   **non-Hertzian**, [`NormalContact::KikPiotrowski`]: Kik and Piotrowski's approximate
//!   method (Vehicle System Dynamics 46, 2008) integrated over each run of overlapping
//!   samples, continuous in the pose through conformal contact (a flange root on a
//!   gauge-corner fillet); with it the paper's 18 m curve converges for every bogie tried.
//! - **Or Hertz** ([`NormalContact::Hertz`], the default until issue 19): at each gap
//!   minimum `N = (delta / c_H)^(3/2)` (Johnson, Contact Mechanics, 1985, Sect. 4.2, eqs.
//!   4.39-4.41); 5-13 times faster on a gentle curve, but on the paper's 18 m curve it
//!   converges at only some design points for the default bogie (docs/curving.md,
//!   Limitations).
//! - **Tangential**: FASTSIM (`contact_fastsim`) on each Hertz patch with constant mu, spin
//!   included, in the contact's tangent plane, resolved into the track frame by the contact
//!   angle.
//! - **Equations**: per wheelset lateral and vertical force, roll and yaw moment, zero torque
//!   about the axle (solid) or on each wheel (independent wheels); the frame's lateral force
//!   (with the cant-deficiency load) and yaw moment.
//! - **Solution**: damped Newton with step limits and a line search, continued from the
//!   straight-track solution in the curve's curvature, cant and rail offsets; converged when
//!   every force residual is within `force_tolerance_n` (N) and every moment residual
//!   within `moment_tolerance_nm` (N m).
//!
//! Signs: track frame x forward, y right, z down (docs/design.md). The curve radius is
//! signed as profile-contact's curvature (positive to the right). The angle of attack is the
//! wheelset's yaw from the local track tangent measured positive when it heads towards the
//! OUTER rail ([`AxleEquilibrium::angle_of_attack_rad`]).
//!
//! # Example
//! ```
//! use curving::*;
//! use profile_contact::{Side, Wheelset};
//!
//! // The derived tram wheel on 60R2, flange backs 1380 mm, r0 = 340 mm.
//! let wheelset = Wheelset::tram_60r2().unwrap();
//! let bogie = Bogie {
//!     wheelsets: WheelsetKind::SolidAxle,
//!     axle_spacing_m: 1.8,
//!     axle_load_n: 80e3,
//!     primary_lateral_stiffness_n_per_m: 5e6,
//!     primary_yaw_stiffness_nm_per_rad: 2e6,
//!     cg_height_m: 0.0,
//! };
//! let op = Operating { speed_m_s: 3.0, friction_coefficient: 0.3, lateral_offset_m: [0.0; 2] };
//! let eq = solve(&wheelset, &bogie, &Curve::straight(), &op, &CurvingParams::default())?;
//! // Straight track, centred: the wheels share the load equally; the normal forces carry
//! // it within the tilt of the tread contacts (1.4 degrees here) and their creep forces.
//! let [l, r] = [Side::Left, Side::Right].map(|s| eq.axles[0].wheel(s).normal_load_n());
//! assert!((l - r).abs() < 1.0 && (l + r - 80e3).abs() < 0.01 * 80e3);
//! assert!(eq.axles[0].lateral_m.abs() < 1e-9 && eq.residual.max_force_n <= CurvingParams::default().force_tolerance_n);
//! # Ok::<(), CurvingError>(())
//! ```

// The unit tests share the integration tests' set-ups (tests/common, which names the crate).
#[cfg(test)]
extern crate self as curving;
#[cfg(test)]
#[path = "../tests/common/mod.rs"]
mod test_common;

mod bogie_system;
mod contact_loads;
mod equilibrium;
mod error;
mod input;
mod kik_piotrowski;
mod newton;
mod solve;

pub use bogie_system::GRAVITY_M_S2;
pub use equilibrium::{AxleEquilibrium, Equilibrium, LoadedContact, Residual, WheelLoads};
pub use error::CurvingError;
pub use input::{
    AXLE_LOAD_N, AXLE_SPACING_M, Bogie, CANT_BASE_M, CANT_M, CG_HEIGHT_M, Curve, CurvingParams,
    FRICTION, LATERAL_STIFFNESS_N_PER_M, MIN_RADIUS_M, NormalContact, Operating,
    PENETRATION_FACTOR, RAIL_OFFSET_M, SPEED_M_S, WheelsetKind, YAW_STIFFNESS_NM_PER_RAD,
};
pub use solve::solve;
