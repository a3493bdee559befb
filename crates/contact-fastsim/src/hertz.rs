//! Hertz's solution for the normal contact of two elastic bodies with an elliptic contact.
//!
//! # Model
//! The undeformed gap near the first point of contact is `h = A x² + B y²`, with A and B the
//! relative principal curvatures: half the sum of both bodies' curvatures in the rolling
//! (x, z) and transverse (y, z) planes. A flat surface has zero curvature, a concave one a
//! negative curvature. With the ellipse's axis ratio `g = b_minor / a_major` and eccentricity
//! `e² = 1 − g²`, Hertz's exact solution (Johnson, Contact Mechanics, 1985, sect. 4.2,
//! eqs. 4.39–4.41) reads
//!
//! ```text
//! A_s / A_l = (K − E) / (E/g² − K)               (A_s: smaller curvature, along the major axis)
//! A + B     = p0 E / (E* b_minor)                 (sum of Johnson's two curvature equations)
//! p0        = 3 N / (2 π a b),  δ = p0 b_minor K / E*,  k_H = dN/dδ = 3 N / (2 δ)
//! ```
//!
//! with K, E the complete elliptic integrals of modulus e. The first equation fixes g, the
//! second the size: `a_major³ = 3 N E / (2 π E* (A + B) g²)`. The sum form avoids the 0/0 of
//! Johnson's separate equations near a circular contact. The major axis lies along the
//! direction of the smaller curvature. Semi-axes scale as N^(1/3) and δ as N^(2/3), so a
//! [`HertzShape`] is solved once and then evaluated at any load.
//!
//! Given semi-axes (instead of radii) fix g and, with the load, the curvatures they imply;
//! those curvatures are then held when the load changes.
//!
//! Assumptions: linear elastic half-spaces (contact small against the radii), frictionless
//! normal problem, smooth quadratic surfaces.

use crate::elliptic::complete_elliptic;
use crate::error::{ContactError, Result, derived, invalid, positive};
use crate::material::ContactMaterial;
use std::f64::consts::PI;

/// Principal radii of curvature of both bodies at the contact, m.
///
/// `None` means flat (infinite radius); a negative radius is concave (e.g. a flange root or a
/// worn rail gauge corner seen from the wheel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrincipalRadii {
    /// Wheel radius of curvature in the rolling plane (x, z), m (> 0).
    pub wheel_rolling_m: f64,
    /// Wheel profile radius in the transverse plane (y, z), m; `None` = straight (conical) profile.
    pub wheel_transverse_m: Option<f64>,
    /// Rail profile radius in the transverse plane, m; `None` = flat.
    pub rail_transverse_m: Option<f64>,
    /// Rail radius in the rolling plane, m; `None` = straight rail.
    pub rail_rolling_m: Option<f64>,
}

/// How the contact ellipse is specified.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactGeometry {
    /// From the principal radii of both bodies.
    Radii(PrincipalRadii),
    /// Semi-axes at the nominal normal load: `a_m` along the rolling direction x, `b_m` lateral.
    SemiAxes {
        /// Semi-axis along the rolling direction, m.
        a_m: f64,
        /// Lateral semi-axis, m.
        b_m: f64,
    },
}

/// The load-independent part of a Hertz solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzShape {
    /// Relative curvature A in the rolling plane, 1/m.
    pub curvature_a_per_m: f64,
    /// Relative curvature B in the transverse plane, 1/m.
    pub curvature_b_per_m: f64,
    /// Axis ratio minor/major, in (0, 1].
    pub axis_ratio: f64,
    /// True when the major axis lies along x (A <= B).
    pub major_along_x: bool,
    /// Complete elliptic integral K(e).
    pub elliptic_k: f64,
    /// Complete elliptic integral E(e).
    pub elliptic_e: f64,
    /// Contact modulus E*, Pa.
    pub contact_modulus_pa: f64,
}

/// A Hertz solution at one normal load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzContact {
    /// Normal load N, newton.
    pub normal_force_n: f64,
    /// Semi-axis along the rolling direction x, m.
    pub semi_axis_a_m: f64,
    /// Lateral semi-axis, m.
    pub semi_axis_b_m: f64,
    /// Approach of distant points δ, m.
    pub approach_m: f64,
    /// Linearised normal stiffness k_H = 3N/(2δ), N/m.
    pub stiffness_n_per_m: f64,
    /// Peak pressure p0 = 3N/(2πab), Pa.
    pub peak_pressure_pa: f64,
}

fn curvature(radius: Option<f64>, field: &str) -> Result<f64> {
    match radius {
        None => Ok(0.0),
        Some(r) if r.is_finite() && r != 0.0 => Ok(1.0 / r),
        Some(r) => Err(invalid(
            field,
            r,
            "non-zero finite radius in m, or null for flat",
        )),
    }
}

/// `(K − E)/(E/g² − K)` and the integrals, for axis ratio g: the curvature ratio A_s/A_l
/// of the ellipse with that axis ratio (rises monotonically from 0 at g → 0 to 1 at g = 1).
fn curvature_ratio(g: f64) -> (f64, f64, f64) {
    let (k, e) = complete_elliptic(g);
    if g >= 1.0 {
        return (1.0, k, e);
    }
    ((k - e) / (e / (g * g) - k), k, e)
}

/// Most bisection steps of [`axis_ratio_for`]: the bracket [ln ratio², 0] is at most 1382
/// wide (ratio ≥ 1e-300), and 2^-80 of that is below the spacing of floats near it, so the
/// bisection stops at float resolution in fewer steps; the cap only guards that argument.
const MAX_BISECTIONS: usize = 200;

/// The axis ratio g whose curvature ratio is `target` (in (0, 1)): bisection in ln g on the
/// monotone ratio; the root lies in [ratio², 1] (near Johnson's asymptote g ≈ ratio^(2/3)).
/// It stops when the bracket is 1e-15 wide or its midpoint is one of its ends (neighbouring
/// floats: an elongated ellipse, ln g < −8, cannot be resolved to 1e-15).
fn axis_ratio_for(target: f64) -> Result<f64> {
    let (mut lo, mut hi) = ((target * target).max(1e-300).ln(), 0.0f64);
    for _ in 0..MAX_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if hi - lo <= 1e-15 || mid <= lo || mid >= hi {
            return Ok(mid.exp());
        }
        if curvature_ratio(mid.exp()).0 < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Err(ContactError::NotConverged {
        what: "Hertz axis ratio (bisection on the curvature ratio of the geometry)",
        iterations: MAX_BISECTIONS,
    })
}

impl HertzShape {
    /// Solves the shape for relative curvatures A, B (1/m) and contact modulus E* (Pa).
    pub fn from_curvatures(a: f64, b: f64, contact_modulus_pa: f64) -> Result<Self> {
        let reason =
            "the surfaces are more conformal than Hertz allows; check the signs of the radii";
        for (field, value) in [
            (
                "geometry.wheel_rolling_radius_m and rail_rolling_radius_m (rolling plane)",
                a,
            ),
            (
                "geometry.wheel_transverse_radius_m and rail_transverse_radius_m (transverse plane)",
                b,
            ),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ContactError::NotHertzian {
                    field: field.to_owned(),
                    value,
                    reason,
                });
            }
        }
        positive(
            "material.contact_modulus_pa",
            contact_modulus_pa,
            "(0, inf) Pa",
        )?;
        let target = a.min(b) / a.max(b);
        let g = if target < 1.0 {
            axis_ratio_for(target)?
        } else {
            1.0
        };
        let (_, k, e) = curvature_ratio(g);
        Ok(Self {
            curvature_a_per_m: a,
            curvature_b_per_m: b,
            axis_ratio: g,
            major_along_x: a <= b,
            elliptic_k: k,
            elliptic_e: e,
            contact_modulus_pa,
        })
    }

    /// The shape for a geometry; `normal_force_n` is the load at which given semi-axes hold.
    pub fn from_geometry(
        geometry: &ContactGeometry,
        material: &ContactMaterial,
        normal_force_n: f64,
    ) -> Result<Self> {
        let e_star = material.contact_modulus_pa;
        match *geometry {
            ContactGeometry::Radii(r) => {
                positive(
                    "geometry.wheel_rolling_radius_m",
                    r.wheel_rolling_m,
                    "(0, inf) m",
                )?;
                let ka = 0.5
                    * (1.0 / r.wheel_rolling_m
                        + curvature(r.rail_rolling_m, "geometry.rail_rolling_radius_m")?);
                let kb = 0.5
                    * (curvature(r.wheel_transverse_m, "geometry.wheel_transverse_radius_m")?
                        + curvature(r.rail_transverse_m, "geometry.rail_transverse_radius_m")?);
                Self::from_curvatures(ka, kb, e_star)
            }
            ContactGeometry::SemiAxes { a_m, b_m } => {
                positive("geometry.semi_axes_mm[0]", a_m, "(0, inf) mm")?;
                positive("geometry.semi_axes_mm[1]", b_m, "(0, inf) mm")?;
                positive("normal_force_n", normal_force_n, "(0, inf) N")?;
                let (major, minor) = (a_m.max(b_m), a_m.min(b_m));
                let g = minor / major;
                let (ratio, k, e) = curvature_ratio(g);
                let p0 = 3.0 * normal_force_n / (2.0 * PI * a_m * b_m);
                let sum = p0 * e / (e_star * minor);
                let small = ratio * sum / (1.0 + ratio);
                let (ka, kb) = if a_m >= b_m {
                    (small, sum - small)
                } else {
                    (sum - small, small)
                };
                Ok(Self {
                    curvature_a_per_m: ka,
                    curvature_b_per_m: kb,
                    axis_ratio: g,
                    major_along_x: a_m >= b_m,
                    elliptic_k: k,
                    elliptic_e: e,
                    contact_modulus_pa: e_star,
                })
            }
        }
    }

    /// The contact at normal load `normal_force_n` (N > 0).
    pub fn at_load(&self, normal_force_n: f64) -> Result<HertzContact> {
        let n = positive("normal_force_n", normal_force_n, "(0, inf) N")?;
        let g = self.axis_ratio;
        let sum = self.curvature_a_per_m + self.curvature_b_per_m;
        let major =
            (3.0 * n * self.elliptic_e / (2.0 * PI * self.contact_modulus_pa * sum * g * g)).cbrt();
        if !(major.is_finite() && major > 0.0) {
            // Name the factor that left the floats: the modulus, the curvatures or the load.
            derived(
                "material.young_pa",
                "2π E* in the Hertz semi-axis",
                2.0 * PI * self.contact_modulus_pa,
            )?;
            derived("geometry", "the curvature sum (A + B) g²", sum * g * g)?;
            derived("normal_force_n", "the Hertz semi-axis", major)?;
        }
        let minor = g * major;
        let (a, b) = if self.major_along_x {
            (major, minor)
        } else {
            (minor, major)
        };
        let p0 = 3.0 * n / (2.0 * PI * a * b);
        let approach = p0 * minor * self.elliptic_k / self.contact_modulus_pa;
        derived(
            "normal_force_n",
            "the Hertz stiffness 3N/(2δ)",
            1.5 * n / approach,
        )?;
        Ok(HertzContact {
            normal_force_n: n,
            semi_axis_a_m: a,
            semi_axis_b_m: b,
            approach_m: approach,
            stiffness_n_per_m: 1.5 * n / approach,
            peak_pressure_pa: p0,
        })
    }
}

/// Hertz contact for a geometry, the combined material and a normal load.
pub fn hertz(
    geometry: &ContactGeometry,
    material: &ContactMaterial,
    normal_force_n: f64,
) -> Result<HertzContact> {
    HertzShape::from_geometry(geometry, material, normal_force_n)?.at_load(normal_force_n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn circular_contact_matches_the_sphere_formulas() {
        // Sphere on flat: a³ = 3NR/(4E*), δ = a²/R (Johnson eq. 4.22-4.23).
        let (r, n, es) = (0.3, 1.0e4, 1.1e11);
        let h = HertzShape::from_curvatures(0.5 / r, 0.5 / r, es)
            .unwrap()
            .at_load(n)
            .unwrap();
        let a = (3.0 * n * r / (4.0 * es)).cbrt();
        assert_relative_eq!(h.semi_axis_a_m, a, max_relative = 1e-12);
        assert_relative_eq!(h.semi_axis_b_m, a, max_relative = 1e-12);
        assert_relative_eq!(h.approach_m, a * a / r, max_relative = 1e-12);
    }

    #[test]
    fn semi_axes_round_trip_through_curvatures() {
        let m = ContactMaterial {
            contact_modulus_pa: 1.15e11,
            shear_modulus_pa: 8e10,
            poisson: 0.28,
        };
        let radii = ContactGeometry::Radii(PrincipalRadii {
            wheel_rolling_m: 0.34,
            wheel_transverse_m: None,
            rail_transverse_m: Some(0.08),
            rail_rolling_m: None,
        });
        let h = hertz(&radii, &m, 2.0e4).unwrap();
        let given = ContactGeometry::SemiAxes {
            a_m: h.semi_axis_a_m,
            b_m: h.semi_axis_b_m,
        };
        let s = HertzShape::from_geometry(&given, &m, 2.0e4).unwrap();
        assert_relative_eq!(s.curvature_a_per_m, 0.5 / 0.34, max_relative = 1e-9);
        assert_relative_eq!(s.curvature_b_per_m, 0.5 / 0.08, max_relative = 1e-9);
        let h2 = s.at_load(2.0e4).unwrap();
        assert_relative_eq!(h2.approach_m, h.approach_m, max_relative = 1e-9);
    }

    #[test]
    fn stiffness_is_the_derivative_of_load_over_approach() {
        let s = HertzShape::from_curvatures(1.47, 6.25, 1.15e11).unwrap();
        let (n, dn) = (2.0e4, 1.0);
        let d = (s.at_load(n + dn).unwrap().approach_m - s.at_load(n - dn).unwrap().approach_m)
            / (2.0 * dn);
        assert_relative_eq!(
            s.at_load(n).unwrap().stiffness_n_per_m,
            1.0 / d,
            max_relative = 1e-7
        );
    }

    #[test]
    fn conformal_surfaces_are_rejected_with_the_plane_named() {
        let m = ContactMaterial {
            contact_modulus_pa: 1.15e11,
            shear_modulus_pa: 8e10,
            poisson: 0.28,
        };
        let g = ContactGeometry::Radii(PrincipalRadii {
            wheel_rolling_m: 0.34,
            wheel_transverse_m: Some(-0.05),
            rail_transverse_m: Some(0.08),
            rail_rolling_m: None,
        });
        let e = hertz(&g, &m, 1e4).unwrap_err();
        assert!(e.to_string().contains("transverse plane"), "{e}");
        let e = hertz(&g, &m, -1.0).unwrap_err();
        assert!(e.to_string().contains("transverse") || e.to_string().contains("normal_force_n"));
    }

    #[test]
    fn elongated_ellipses_end_at_float_resolution() {
        // Issue 12: a ratio below e^-8 (wheel rolling radius 1e6 m, rail transverse radius
        // 1e-300 m) hung the bisection. The axis ratio found must still satisfy its own
        // equation to the float resolution of ln g (Johnson eq. 4.39–4.41 as implemented).
        for target in [1e-6, 1e-12, 1e-100, 1e-300] {
            let start = std::time::Instant::now();
            let s = HertzShape::from_curvatures(target, 1.0, 1.15e11).unwrap();
            assert!(start.elapsed().as_secs_f64() < 0.1);
            let ratio = curvature_ratio(s.axis_ratio).0;
            let next = curvature_ratio(s.axis_ratio * (1.0 + 1e-9)).0;
            // The ratio is monotone: the root lies between g and g (1 + 1e-9) or below it by
            // at most the same relative step.
            let prev = curvature_ratio(s.axis_ratio * (1.0 - 1e-9)).0;
            assert!(
                prev <= target && target <= next,
                "{target}: {prev} {ratio} {next}"
            );
        }
    }

    #[test]
    fn an_overflowing_contact_modulus_names_young_pa() {
        // E = 1e308 Pa is a float, but 2π E* is not: the semi-axes would be 0 and a/b NaN.
        let m = ContactMaterial::same(&crate::ElasticMaterial {
            young_pa: 1e308,
            poisson: 0.28,
        })
        .unwrap();
        let e = HertzShape::from_curvatures(1.47, 6.25, m.contact_modulus_pa)
            .unwrap()
            .at_load(1.0)
            .unwrap_err();
        assert!(e.to_string().starts_with("material.young_pa:"), "{e}");
    }
}
