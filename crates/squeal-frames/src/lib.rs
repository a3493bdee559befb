//! Frames, degree-of-freedom order and rigid transfer for the squeal model.
//!
//! # Model
//! Every crate describes motion in the **wheel frame at the nominal contact point 0**:
//! x forward (rolling direction), y lateral (to the right looking forward), z downward into
//! the rail; right-handed. The rail uses the same global axes. Generalised DOFs at a point are
//! ordered `ux uy uz rx ry rz` ([`POINT_DOF_NAMES`]).
//!
//! Contact frame k is the wheel frame rotated about x by the contact angle θ_k:
//! `x_k = x`, `y_k = (0, cos θ, sin θ)`, `z_k = (0, −sin θ, cos θ)`; positive θ tilts the
//! normal towards −y. The loop keeps, at each contact, DOFs 1 (longitudinal), 2 (lateral),
//! 3 (normal) and 6 (spin about z_k) ([`CONTACT_DOFS`]).
//!
//! A rigid body motion (v, ω) at 0 gives at the point r the velocity `v + ω × r`, so
//! `q(r) = T(r) q(0)` with `T(r) = [[I, −[r×]], [0, I]]`. Expressed in the contact axes,
//! `q_k = A_k T(r_k) q(0)`, `A_k = blockdiag(R_k, R_k)` with the contact axes as the rows of
//! R_k. By duality a force at r_k transfers to 0 through the transpose, hence for a
//! mobility matrix at 0: `Y_kl = A_k T(r_k) Y_0 T(r_l)ᵀ A_lᵀ` (docs/design.md, "The loop", step 1).
//! [`ContactPoint::selector`] is the 4×6 matrix made of rows 1, 2, 3, 6 of `A_k T(r_k)`.
//!
//! Source: the paper's Sect. 3 ("direct and transfer mobilities at these locations are
//! calculated by means of rigid translations and rotations") with the axes of
//! docs/design.md.
//! Assumption: the wheel (or rail) between 0 and the contact point moves as a rigid body.
//!
//! # Example
//! ```
//! use squeal_frames::ContactPoint;
//! // A flange contact 50 mm ahead, 40 mm to the right, 10 mm lower, normal tilted by -68 deg.
//! let p = ContactPoint::new([0.0501, 0.0402, 0.0104], (-68.0f64).to_radians());
//! // A unit lateral velocity at 0 seen in the contact axes: mostly normal at this angle.
//! let q = p.transfer_motion(&[0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
//! assert!((q[2] - (68.0f64).to_radians().sin()).abs() < 1e-12);
//! ```

mod contact_point;
mod transfer;

pub use contact_point::{ContactPoint, Selector};
pub use transfer::{Mat6, congruence, rigid_transfer};

/// Names of the six generalised DOFs at a point, in the project's order.
pub const POINT_DOF_NAMES: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];

/// Indices (into `ux uy uz rx ry rz`) of the contact DOFs the loop keeps:
/// 1 longitudinal, 2 lateral, 3 normal, 6 spin.
pub const CONTACT_DOFS: [usize; 4] = [0, 1, 2, 5];

/// Names of the contact DOFs of a loop with two contacts, as used in files.
pub const LOOP_DOF_NAMES: [&str; 8] = ["x1", "y1", "z1", "s1", "x2", "y2", "z2", "s2"];
