//! Rigid contact of a wheelset at lateral shift y and yaw psi: its roll and height, and every
//! contact of each wheel.
//!
//! **The contact locus** (Wang 1984; Piotrowski & Chollet, Vehicle System Dynamics 43(6-7),
//! 2005, Sect. 3): the wheel is a surface of revolution and the rail a prismatic surface
//! along x, so at a contact the wheel's normal has no x component. For the wheel's meridian
//! point at axial position s, radius r and profile angle delta (normal
//! `(cos d sin b, -sin d, cos d cos b)` in wheelset axes at the angle b round the wheel from
//! its lowest point), the wheelset turned by roll phi about x and then yaw psi about z
//! (`R = Rz(psi) Rx(phi)`), that condition is
//!
//! `cos psi cos d sin b + sin psi sin phi cos d cos b = -sin psi cos phi sin d`,
//!
//! solved in closed form for b near 0 (no solution: that meridian point cannot touch a
//! prismatic rail, nor can a point whose normal points upwards, cos d <= 0). The points
//! `c + R (r sin b, s, r cos b)` form the contact locus; its vertical gap to the rail
//! `g = z_rail(y) - z` is minimal at a contact (there the common normal lies in the y-z
//! plane), so the 3-D search becomes a search along one curve. Without yaw b = 0 and the
//! locus is the wheel profile itself. For small angles `b = -psi tan d`: the contact point is
//! `r sin b ~ -r psi tan d` AHEAD of the axle's vertical plane (the lead; with the
//! design frame's sign of delta a flange contact of a wheel whose flange approaches its rail
//! leads, as in Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, Sect. 2.4).
//!
//! **Rigid contact:** the wheelset rests on both rails with zero gap at the lowest point of
//! each wheel and no penetration anywhere (no elasticity), at the profile samples: each
//! wheel's lowest gap over its locus samples is zero. The gap is linear in the wheelset's
//! height, so the roll is the root of `g_left(phi) - g_right(phi)`, each the lowest sample
//! gap at a fixed height: a minimum over samples, continuous in phi even where the lowest
//! sample jumps from tread to flange or flange back (not refined between samples, whose
//! correction would jump there), so the bisection within [`ROLL_LIMIT_RAD`] to
//! [`ROLL_TOLERANCE_RAD`], at most [`ROLL_ITERATIONS`] steps (an error otherwise), ends on
//! a root; the height then closes both gaps.
//!
//! **Adaptive locus:** under yaw the locus on a steep face runs round the wheel fast: at
//! `b = asin(-k tan d)` a profile sample's step in d moves it by `r db`, up to 91 mm between
//! two 0.05 mm profile samples on the tram wheel's flange back at 86.7 degrees (y = -7 mm,
//! psi = -10 mrad), and the surface between two such locus points dipped 45.6 um along the
//! normal into the guard below the samples. Where two neighbouring samples' locus points
//! are more than [`LOCUS_SPACING_M`] (0.1 mm, twice the profile sampling) apart, `n - 1`
//! wheel points are inserted between them (each quantity linear between the two samples,
//! as the refinement between samples interpolates), `n = ceil(chord / LOCUS_SPACING_M)`, at
//! most [`LOCUS_INSERTIONS`] a wheel (an error otherwise). Between locus points `d` apart
//! the normal gap dips below them by at most `k d^2 / 8` (k the largest relative normal
//! curvature; 0.6 um for 1/(2 mm)): the surface search of tests/rest_position.rs finds at
//! most 0.1 um. Without yaw (and wherever the chords are short already) nothing is inserted:
//! the locus is the profile's samples, the results bit-identical to the unrefined locus.
//! Every path (the rest roll, [`Wheelset::contacts_at`], [`Wheelset::overlap_runs_at`])
//! searches the same refined locus; its sample indices are the locus's, not the profile's.
//! The exact chord is computed only where a cheap upper bound (`chord_bound_sq`: the
//! locus formula's `asin` bounded by the mean value theorem, no trigonometry) exceeds the
//! spacing, and the locus points computed for it are kept for the gaps: the same refined
//! locus for a fraction of the cost.
//!
//! **Every contact:** each local minimum of the gap along a wheel's locus that is at most
//! the setup's `gap_tolerance` (the lowest one is at 0), two minima being separate contacts
//! only when the gap rises by more than [`SEPARATION_M`] between them (the lower one of a
//! pair that does not is kept). A minimum is refined between samples by a parabola through
//! the gap at its sample and the two neighbours.

use std::borrow::Cow;

use crate::creepage::{Creepage, Motion, creepage};
use crate::error::{GeometryError, check_range};
use crate::wheelset::{PlacedSide, RailInterpolation, Side, WheelPoint, Wheelset, index};

/// Allowed lateral shift of the wheelset, m.
pub const LATERAL_M: [f64; 2] = [-0.05, 0.05];
/// Allowed yaw angle of the wheelset, rad.
pub const YAW_RAD: [f64; 2] = [-0.1, 0.1];
/// The roll is searched within +-this, rad.
pub const ROLL_LIMIT_RAD: f64 = 0.05;
/// Bisection tolerance on the roll, rad.
pub const ROLL_TOLERANCE_RAD: f64 = 1e-12;
/// Cap on the roll bisection.
pub const ROLL_ITERATIONS: usize = 200;
/// Samples beyond each end of an overlap run in [`Wheelset::overlap_runs_at`].
pub const OVERLAP_MARGIN: usize = 2;
/// Rise of the gap between two minima that makes them separate contacts, m (1 um).
pub const SEPARATION_M: f64 = 1e-6;
/// Longest chord between neighbouring points of a yawed wheel's contact locus, m: where two
/// neighbouring wheel samples' locus points lie farther apart, points of the wheel profile
/// between them are inserted (module docs, "Adaptive locus").
pub const LOCUS_SPACING_M: f64 = 0.1e-3;
/// Cap on the points inserted into one wheel's contact locus at one pose.
pub const LOCUS_INSERTIONS: usize = 100_000;

/// Where the wheelset is relative to the centred position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Lateral shift of the wheelset centre, m, track y (to the right).
    pub lateral_m: f64,
    /// Yaw angle about track z (down), rad: positive turns the wheelset's heading to the
    /// right.
    pub yaw_rad: f64,
}

/// Allowed height of the axle centre for [`Wheelset::contacts_at`], m (track z, down: the
/// axle is above the rails).
pub const AXLE_Z_M: [f64; 2] = [-0.8, -0.1];

/// A wheelset held in space: its pose, roll and axle height (the three that rigid contact
/// fixes by itself in [`Wheelset::contacts`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// Lateral shift and yaw.
    pub pose: Pose,
    /// Roll angle about track x, rad (positive lowers the right wheel), within
    /// +-[`ROLL_LIMIT_RAD`].
    pub roll_rad: f64,
    /// Track z of the axle centre, m (down; about minus the rolling radius), within
    /// [`AXLE_Z_M`].
    pub axle_z_m: f64,
}

/// What a contact is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactKind {
    /// Contact angle within 45 degrees of the horizontal.
    Tread,
    /// Steeper, the normal facing the track centre side of the rail (flange face on the
    /// rail's gauge face).
    Flange,
    /// Steeper, the normal facing the field side (flange back on a guard or check rail).
    FlangeBack,
}

impl ContactKind {
    /// `tread`, `flange` or `flange_back`.
    pub fn name(self) -> &'static str {
        match self {
            ContactKind::Tread => "tread",
            ContactKind::Flange => "flange",
            ContactKind::FlangeBack => "flange_back",
        }
    }
}

/// Principal curvatures at a contact, 1/m, convex positive (Hertz's relative curvatures are
/// `A = wheel_rolling / 2` along x, the rail being straight, and
/// `B = (wheel_transverse + rail_transverse) / 2`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curvatures {
    /// The wheel along the rolling direction: `cos(delta_w) / r` (Meusnier's theorem: the
    /// normal curvature of the parallel circle of radius r seen by a normal at delta_w to the
    /// radial direction; do Carmo 1976, Sect. 3-2).
    pub wheel_rolling: f64,
    /// The wheel profile's curvature at the contact.
    pub wheel_transverse: f64,
    /// The rail profile's curvature at the contact.
    pub rail_transverse: f64,
}

/// One contact of one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Tread, flange or flange back.
    pub kind: ContactKind,
    /// The gap at this contact, m (0 at the lowest one).
    pub gap_m: f64,
    /// Lateral position on the rail profile, m, in the profile's own coordinates as read
    /// (before the setup's inclination).
    pub y_rail_m: f64,
    /// Vertical position on the rail profile, m, same coordinates.
    pub z_rail_m: f64,
    /// Lateral position on the wheel profile, m, its own coordinates as read.
    pub y_wheel_m: f64,
    /// Vertical position on the wheel profile, m.
    pub z_wheel_m: f64,
    /// Position in the track frame (x ahead of the track point under the axle centre, y from
    /// the track centre line, z down from the rail origins' level), m.
    pub position_m: [f64; 3],
    /// Contact angle in the frame of docs/design.md (track y to the right): the normal from
    /// the wheel into the rail is `(0, -sin t, cos t)`, rad.
    pub contact_angle_rad: f64,
    /// Distance from the axle to the contact point on the wheel, m.
    pub rolling_radius_m: f64,
    /// Distance of the contact point ahead of the axle's vertical plane along the wheel's
    /// rolling direction, `r sin b`, m.
    pub lead_m: f64,
    /// Principal curvatures for Hertz.
    pub curvatures: Curvatures,
    /// Rigid creepages.
    pub creepage: Creepage,
}

/// The wheelset at rest on the rails in a pose, with the contacts of both wheels.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelsetContacts {
    /// The pose asked for.
    pub pose: Pose,
    /// Roll angle about track x, rad (positive lowers the right wheel).
    pub roll_rad: f64,
    /// Height of the axle centre: its track z (down), m (about minus the rolling radius).
    pub axle_z_m: f64,
    /// The contacts of `[left, right]`, lowest gap first.
    pub wheels: [Vec<Contact>; 2],
}

impl WheelsetContacts {
    /// The contacts of `side`.
    pub fn wheel(&self, side: Side) -> &[Contact] {
        &self.wheels[index(side)]
    }
}

/// One point of a side's contact locus.
#[derive(Debug, Clone, Copy)]
struct LocusPoint {
    /// Side-frame position.
    p: [f64; 3],
    /// Angle round the wheel from its lowest point.
    beta: f64,
}

/// The rotation `Rz(psi) Rx(phi)` and the centre of the wheelset, in a side frame.
#[derive(Debug, Clone, Copy)]
struct SidePose {
    c: [f64; 3],
    r: [[f64; 3]; 3],
    yaw: f64,
    roll: f64,
    /// `sin psi cos phi / hypot(cos psi, sin psi sin phi)` (see `locus_with`).
    k: f64,
    /// `b0 = atan2(sin psi sin phi, cos psi)` and its (cos, sin).
    beta0_rad: f64,
    beta0: (f64, f64),
}

impl SidePose {
    fn new(side: Side, pose: &Pose, roll: f64, axle_z: f64) -> Self {
        let m = side.sign();
        let (yaw, roll) = (m * pose.yaw_rad, m * roll);
        let (cp, sp, cf, sf) = (yaw.cos(), yaw.sin(), roll.cos(), roll.sin());
        Self {
            c: [0.0, m * pose.lateral_m, axle_z],
            r: [
                [cp, -sp * cf, sp * sf],
                [sp, cp * cf, -cp * sf],
                [0.0, sf, cf],
            ],
            yaw,
            roll,
            k: sp * cf / cp.hypot(sp * sf),
            beta0_rad: (sp * sf).atan2(cp),
            beta0: ((sp * sf).atan2(cp).cos(), (sp * sf).atan2(cp).sin()),
        }
    }

    /// The locus point of a wheel meridian point, or `None` if it cannot touch the rail.
    fn locus(&self, w: &WheelPoint) -> Option<LocusPoint> {
        self.locus_with(w, w.delta.cos(), w.delta.tan())
    }

    /// [`SidePose::locus`] with the sample's `cos(delta)` and `tan(delta)` given. The
    /// condition's solution `b = asin(c / rho) - atan2(b', a)` (module docs) divides out
    /// `cos(delta) > 0`: `c / rho = -k tan(delta)` with the pose's
    /// `k = sin psi cos phi / hypot(cos psi, sin psi sin phi)` and
    /// `b0 = atan2(sin psi sin phi, cos psi)`, so the search needs no trigonometry per
    /// sample: `sin b`, `cos b` follow from `x = c / rho` by the difference formulas.
    fn locus_with(&self, w: &WheelPoint, cos_delta: f64, tan_delta: f64) -> Option<LocusPoint> {
        if cos_delta <= 0.0 {
            return None;
        }
        let (beta, sin_b, cos_b) = if self.yaw == 0.0 {
            (0.0, 0.0, 1.0)
        } else {
            let x = -self.k * tan_delta;
            if x.abs() >= 1.0 {
                return None;
            }
            let cx = (1.0 - x * x).sqrt();
            let (c0, s0) = self.beta0;
            (
                x.asin() - self.beta0_rad,
                x * c0 - cx * s0,
                cx * c0 + x * s0,
            )
        };
        let q = [w.r * sin_b, w.s, w.r * cos_b];
        let r = &self.r;
        let p = [0, 1, 2].map(|i| self.c[i] + r[i][0] * q[0] + r[i][1] * q[1] + r[i][2] * q[2]);
        Some(LocusPoint { p, beta })
    }
}

/// A wheel's samples for one pose: the profile's, with points of the wheel profile inserted
/// between two neighbours whose locus points lie more than [`LOCUS_SPACING_M`] apart (module
/// docs, "Adaptive locus"). Borrowed where nothing is inserted (always without yaw).
struct Locus<'a> {
    side: &'a PlacedSide,
    wheel: Cow<'a, [WheelPoint]>,
    /// `[cos, tan]` of each point's profile angle.
    trig: Cow<'a, [[f64; 2]]>,
    /// `[y, z]` of the side-frame locus points [`Locus::new`] computed to measure chords,
    /// reused by [`gap_of`] (NaN where not computed or there is no locus point, which
    /// `locus_with` finds before any trigonometry). Empty without yaw.
    known: Vec<[f64; 2]>,
}

impl<'a> Locus<'a> {
    fn new(side: &'a PlacedSide, sp: &SidePose) -> Result<Self, GeometryError> {
        let mut borrowed = Locus {
            side,
            wheel: Cow::Borrowed(&side.wheel),
            trig: Cow::Borrowed(&side.wheel_trig),
            known: Vec::new(),
        };
        // Without yaw the locus is the profile, its chords at most the profile sampling.
        if sp.yaw == 0.0 {
            return Ok(borrowed);
        }
        let (w, trig) = (&side.wheel, &side.wheel_trig);
        let mut known = vec![UNKNOWN; w.len()];
        let mut point = |k: usize| {
            if known[k][0].is_nan() {
                let [c, t] = trig[k];
                known[k] = sp.locus_with(&w[k], c, t).map(|l| l.p)?;
            }
            Some(known[k])
        };
        // Subdivisions of each interval k..k+1 (1: none); the exact chord only where the
        // cheap bound does not keep it within the spacing.
        let parts: Vec<usize> = (0..w.len() - 1)
            .map(|k| {
                if chord_bound_sq(sp, &w[k], trig[k], &w[k + 1], trig[k + 1])
                    .is_none_or(|b| b < CHORD_BOUND_BELOW * LOCUS_SPACING_M * LOCUS_SPACING_M)
                {
                    return 1;
                }
                match (point(k), point(k + 1)) {
                    (Some(p), Some(q)) => {
                        let d = [0, 1, 2].map(|i| q[i] - p[i]);
                        let chord = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                        ((chord / LOCUS_SPACING_M).ceil() as usize).max(1)
                    }
                    _ => 1,
                }
            })
            .collect();
        let inserted: usize = parts.iter().map(|n| n - 1).sum();
        if inserted == 0 {
            borrowed.known = known.iter().map(|p| [p[1], p[2]]).collect();
            return Ok(borrowed);
        }
        if inserted > LOCUS_INSERTIONS {
            return Err(GeometryError::NoConvergence {
                what: format!(
                    "contact locus refinement ({inserted} points to insert at yaw {:.4} rad, roll {:.4} rad, over the cap)",
                    sp.yaw, sp.roll
                ),
                iterations: LOCUS_INSERTIONS,
            });
        }
        let total = w.len() + inserted;
        let mut wheel = Vec::with_capacity(total);
        let mut refined_trig = Vec::with_capacity(total);
        let mut refined_known = Vec::with_capacity(total);
        let mut push = |p: WheelPoint, t: [f64; 2], l: [f64; 3]| {
            wheel.push(p);
            refined_trig.push(t);
            refined_known.push([l[1], l[2]]);
        };
        for (k, &n) in parts.iter().enumerate() {
            push(w[k], trig[k], known[k]);
            for i in 1..n {
                let p = between(&w[k], &w[k + 1], i as f64 / n as f64);
                push(p, [p.delta.cos(), p.delta.tan()], UNKNOWN);
            }
        }
        let last = w.len() - 1;
        push(w[last], trig[last], known[last]);
        Ok(Locus {
            side,
            wheel: Cow::Owned(wheel),
            trig: Cow::Owned(refined_trig),
            known: refined_known,
        })
    }

    fn len(&self) -> usize {
        self.wheel.len()
    }
}

/// A locus point not computed or absent in [`Locus::new`]'s cache (the locus keeps only its
/// `[y, z]`: with `Option<Option<[f64; 3]>>` for all three the refined locus's vectors cost
/// the 18 m curving example 856 000 page faults, 2.7 s of system time; 103 000 with this,
/// 8 000 before the cache).
const UNKNOWN: [f64; 3] = [f64::NAN; 3];

/// [`chord_bound_sq`] below this fraction of `LOCUS_SPACING_M^2` skips the exact chord: the
/// bound and the chord are each computed with relative rounding errors near 1e-12 (locus
/// points about 1 m from the origin, chords near 0.1 mm), far inside this margin.
const CHORD_BOUND_BELOW: f64 = 1.0 - 1e-6;

/// An upper bound on the squared chord between the locus points of wheel points `a` and `b`
/// (`[cos, tan]` of their profile angles given), `None` where either has no locus point.
///
/// The locus point is `c + R (r sin b, s, r cos b)` with `R` a rotation and
/// `b = asin(x) - b0`, `x = -k tan(delta)` (`SidePose::locus_with`), so the chord is that of
/// `(r sin b, s, r cos b)`: `|chord|^2 = ds^2 + |r_b e^(i b_b) - r_a e^(i b_a)|^2`, and
/// `|r_b e^(i b_b) - r_a e^(i b_a)| <= |dr| + r_a |db|` (the triangle inequality and
/// `|e^(i b_b) - e^(i b_a)| = 2 |sin(db / 2)| <= |db|`). By the mean value theorem,
/// `|db| = |asin(x_b) - asin(x_a)| <= |dx| / sqrt(1 - m^2)` with `m = max(|x_a|, |x_b|)`
/// (`asin'` grows with `|x|`), and `(u + v)^2 <= 2 u^2 + 2 v^2`: the bound is
/// `ds^2 + 2 dr^2 + 2 r_a^2 dx^2 / (1 - m^2)`, a few multiplications and one division, no
/// trigonometry. It is tight where the chord matters: on a steep face `dx` (the change of
/// `tan(delta)` over the sample, `sec^2(delta)` times the profile curvature times the
/// sample spacing, times `k ~ psi`) dominates.
fn chord_bound_sq(
    sp: &SidePose,
    a: &WheelPoint,
    [cos_a, tan_a]: [f64; 2],
    b: &WheelPoint,
    [cos_b, tan_b]: [f64; 2],
) -> Option<f64> {
    let (xa, xb) = (-sp.k * tan_a, -sp.k * tan_b);
    // The same conditions as `locus_with`: no locus point, no chord.
    if cos_a <= 0.0 || cos_b <= 0.0 || xa.abs() >= 1.0 || xb.abs() >= 1.0 {
        return None;
    }
    let m = xa.abs().max(xb.abs());
    let (ds, dr, dx) = (b.s - a.s, b.r - a.r, xb - xa);
    Some(ds * ds + 2.0 * dr * dr + 2.0 * a.r * a.r * dx * dx / (1.0 - m * m))
}

/// The wheel point at the fraction `f` from `a` to `b` (each quantity linear: the profile's
/// chord, error `h^2 kappa / 8`, 6e-9 m for 0.05 mm samples on a 50 mm radius).
fn between(a: &WheelPoint, b: &WheelPoint, f: f64) -> WheelPoint {
    let lerp = |u: f64, v: f64| u + f * (v - u);
    WheelPoint {
        s: lerp(a.s, b.s),
        r: lerp(a.r, b.r),
        delta: lerp(a.delta, b.delta),
        curvature: lerp(a.curvature, b.curvature),
    }
}

/// The gap of every locus point (infinite where there is no locus point or no rail).
fn gaps(locus: &Locus, sp: &SidePose, how: RailInterpolation) -> Vec<f64> {
    let mut hint = 0;
    (0..locus.len())
        .map(|k| gap_of(locus, sp, how, k, &mut hint))
        .collect()
}

/// The gap of locus point `k` (infinite where there is none), the rail interval searched
/// from `hint`.
fn gap_of(locus: &Locus, sp: &SidePose, how: RailInterpolation, k: usize, hint: &mut usize) -> f64 {
    let yz = match locus.known.get(k) {
        Some(&[y, z]) if !y.is_nan() => Some([y, z]),
        _ => {
            let [cos_delta, tan_delta] = locus.trig[k];
            sp.locus_with(&locus.wheel[k], cos_delta, tan_delta)
                .map(|l| [l.p[1], l.p[2]])
        }
    };
    yz.and_then(|[y, z]| locus.side.rail_near(y, how, hint).map(|rail| rail.z - z))
        .unwrap_or(f64::INFINITY)
}

/// Every [`COARSE_STRIDE`]-th sample of the elastic search is evaluated first.
const COARSE_STRIDE: usize = 8;
/// Coarse samples within this of the limit (or next to one without a gap, or on a face
/// steeper than 45 degrees) have their neighbourhood evaluated in full, m. Between two
/// samples 8 apart (0.4 mm) the vertical gap can dip below them by at most
/// `(k_wheel + k_rail) sec^3(delta) (0.4 mm)^2 / 2`: 5.7e-5 m for curvatures up to
/// 1/(4 mm) at 45 degrees; the margin is 3.5 times that.
const COARSE_MARGIN_M: f64 = 2e-4;

/// [`gaps`] where they can be at most `limit`: coarse-to-fine; infinite elsewhere.
fn gaps_below(locus: &Locus, sp: &SidePose, how: RailInterpolation, limit: f64) -> Vec<f64> {
    let n = locus.len();
    let mut g = vec![f64::INFINITY; n];
    let mut hint = 0;
    let coarse: Vec<usize> = (0..n).step_by(COARSE_STRIDE).chain([n - 1]).collect();
    for &k in &coarse {
        g[k] = gap_of(locus, sp, how, k, &mut hint);
    }
    let mut wanted = vec![false; n];
    for (j, &k) in coarse.iter().enumerate() {
        let near_edge = !g[k].is_finite()
            && [j.wrapping_sub(1), j + 1]
                .iter()
                .any(|&i| coarse.get(i).is_some_and(|&c| g[c].is_finite()));
        // The vertical gap's curvature grows as sec^3 of the profile angle: steep faces
        // (flanks, flange backs) are searched in full.
        let steep = locus.trig[k][1].abs() > 1.0;
        if g[k] <= limit + COARSE_MARGIN_M || near_edge || steep {
            let (lo, hi) = (
                k.saturating_sub(COARSE_STRIDE),
                (k + COARSE_STRIDE).min(n - 1),
            );
            wanted[lo..=hi].iter_mut().for_each(|w| *w = true);
        }
    }
    for k in 0..n {
        if wanted[k] && k % COARSE_STRIDE != 0 && k != n - 1 {
            g[k] = gap_of(locus, sp, how, k, &mut hint);
        }
    }
    g
}

/// Parabolic refinement of a discrete minimum at `k`: (fractional offset in [-0.5, 0.5],
/// refined gap).
fn refine(g: &[f64], k: usize) -> (f64, f64) {
    if k == 0 || k + 1 >= g.len() || !g[k - 1].is_finite() || !g[k + 1].is_finite() {
        return (0.0, g[k]);
    }
    let (gm, g0, gp) = (g[k - 1], g[k], g[k + 1]);
    let a = 0.5 * (gp + gm - 2.0 * g0);
    let b = 0.5 * (gp - gm);
    if a <= 0.0 {
        return (0.0, g0);
    }
    let t = (-b / (2.0 * a)).clamp(-0.5, 0.5);
    (t, g0 + b * t + a * t * t)
}

/// The lowest gap over the samples (infinite if none has a gap). Not refined: the minimum
/// over samples is continuous in the pose even where the lowest sample jumps from one part
/// of the profile to another, so the roll bisection on it cannot land on a jump. (The
/// parabola's correction differs between such parts: on a steep flange back, whose gap is
/// V-shaped over three samples, it is a quarter of a millimetre, and the bisection used to
/// stop at that jump with one wheel overlapping its rail by up to half of it.)
fn min_gap(side: &PlacedSide, sp: &SidePose) -> Result<f64, GeometryError> {
    Ok(gaps(&Locus::new(side, sp)?, sp, RailInterpolation::Linear)
        .into_iter()
        .fold(f64::INFINITY, f64::min))
}

/// The ranges of a held wheelset ([`Wheelset::contacts_at`], [`Wheelset::overlap_runs_at`]).
fn check_placement(placement: &Placement, motion: &Motion) -> Result<(), GeometryError> {
    let pose = &placement.pose;
    check_range("lateral_m", pose.lateral_m, LATERAL_M[0], LATERAL_M[1])?;
    check_range("yaw_rad", pose.yaw_rad, YAW_RAD[0], YAW_RAD[1])?;
    check_range(
        "roll_rad",
        placement.roll_rad,
        -ROLL_LIMIT_RAD,
        ROLL_LIMIT_RAD,
    )?;
    check_range("axle_z_m", placement.axle_z_m, AXLE_Z_M[0], AXLE_Z_M[1])?;
    motion.check()
}

impl Wheelset {
    /// The wheelset at rest in `pose` with the contacts of both wheels and their creepages
    /// for `motion`. Errors for a pose out of range or when no rigid contact exists within
    /// the roll limit (e.g. a wheel off its rail).
    pub fn contacts(
        &self,
        pose: &Pose,
        motion: &Motion,
    ) -> Result<WheelsetContacts, GeometryError> {
        check_range("lateral_m", pose.lateral_m, LATERAL_M[0], LATERAL_M[1])?;
        check_range("yaw_rad", pose.yaw_rad, YAW_RAD[0], YAW_RAD[1])?;
        motion.check()?;
        let no_contact = |message: String| GeometryError::NoContact {
            lateral_mm: pose.lateral_m * 1e3,
            yaw_mrad: pose.yaw_rad * 1e3,
            message,
        };
        let difference = |roll: f64| -> Result<f64, GeometryError> {
            let [l, r] = Side::BOTH
                .map(|s| min_gap(&self.sides[index(s)], &SidePose::new(s, pose, roll, 0.0)));
            let (l, r) = (l?, r?);
            if !l.is_finite() || !r.is_finite() {
                let side = if l.is_finite() { "right" } else { "left" };
                return Err(no_contact(format!(
                    "the {side} wheel is not over its rail at roll {roll:.4} rad"
                )));
            }
            Ok(l - r)
        };
        let (mut lo, mut hi) = (-ROLL_LIMIT_RAD, ROLL_LIMIT_RAD);
        let (f_lo, f_hi) = (difference(lo)?, difference(hi)?);
        if f_lo.signum() == f_hi.signum() {
            return Err(no_contact(format!(
                "no roll within +-{ROLL_LIMIT_RAD} rad puts both wheels on their rails"
            )));
        }
        let mut iterations = 0;
        while hi - lo > ROLL_TOLERANCE_RAD {
            iterations += 1;
            if iterations > ROLL_ITERATIONS {
                return Err(GeometryError::NoConvergence {
                    what: "wheelset roll".into(),
                    iterations: ROLL_ITERATIONS,
                });
            }
            let mid = 0.5 * (lo + hi);
            if difference(mid)?.signum() == f_lo.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let roll = 0.5 * (lo + hi);
        let [l, r] =
            Side::BOTH.map(|s| min_gap(&self.sides[index(s)], &SidePose::new(s, pose, roll, 0.0)));
        let axle_z = 0.5 * (l? + r?);
        let [left, right] = Side::BOTH.map(|s| self.side_contacts(s, pose, roll, axle_z, motion));
        Ok(WheelsetContacts {
            pose: *pose,
            roll_rad: roll,
            axle_z_m: axle_z,
            wheels: [left?, right?],
        })
    }

    /// The wheelset held at a given roll and axle height (not resting on the rails): every
    /// local minimum of the gap along each wheel's contact locus that is at most `max_gap_m`
    /// (negative gap: the rigid profiles overlap, an elastic model's penetration), with the
    /// same geometry and creepages as [`Wheelset::contacts`]. An elastic normal contact model
    /// (e.g. the `curving` crate's Hertz law) puts the wheelset here. Errors for a pose or
    /// placement out of range.
    pub fn contacts_at(
        &self,
        placement: &Placement,
        motion: &Motion,
        max_gap_m: f64,
    ) -> Result<WheelsetContacts, GeometryError> {
        let pose = &placement.pose;
        check_placement(placement, motion)?;
        check_range("max_gap_m", max_gap_m, -0.01, 0.01)?;
        let (roll, axle_z) = (placement.roll_rad, placement.axle_z_m);
        let [left, right] = Side::BOTH.map(|s| {
            let mut c = self.side_contacts_below(
                s,
                pose,
                roll,
                axle_z,
                motion,
                |_| max_gap_m,
                RailInterpolation::Hermite,
            )?;
            c.retain(|c| c.gap_m <= max_gap_m);
            Ok::<_, GeometryError>(c)
        });
        Ok(WheelsetContacts {
            pose: *pose,
            roll_rad: roll,
            axle_z_m: axle_z,
            wheels: [left?, right?],
        })
    }

    fn side_contacts(
        &self,
        side: Side,
        pose: &Pose,
        roll: f64,
        axle_z: f64,
        motion: &Motion,
    ) -> Result<Vec<Contact>, GeometryError> {
        // The lowest gap is zero up to the refinement's rounding (~1e-8 m): tolerances count
        // from it.
        let tol = self.setup.gap_tolerance_m;
        let mut contacts = self.side_contacts_below(
            side,
            pose,
            roll,
            axle_z,
            motion,
            |lowest| lowest + tol,
            RailInterpolation::Linear,
        )?;
        if let Some(first) = contacts.first().map(|c| c.gap_m) {
            contacts.retain(|c| c.gap_m - first <= tol);
        }
        Ok(contacts)
    }

    /// The contacts of `side` at the local gap minima up to `limit(lowest gap)`, lowest gap
    /// first.
    fn side_contacts_below(
        &self,
        side: Side,
        pose: &Pose,
        roll: f64,
        axle_z: f64,
        motion: &Motion,
        limit: impl Fn(f64) -> f64,
        how: RailInterpolation,
    ) -> Result<Vec<Contact>, GeometryError> {
        let sp = SidePose::new(side, pose, roll, axle_z);
        let locus = Locus::new(&self.sides[index(side)], &sp)?;
        let (g, limit) = match how {
            RailInterpolation::Linear => {
                let g = gaps(&locus, &sp, how);
                let lowest = g.iter().copied().fold(f64::INFINITY, f64::min);
                let limit = limit(lowest);
                (g, limit)
            }
            // The elastic search's limit does not depend on the lowest gap.
            RailInterpolation::Hermite => {
                let limit = limit(f64::NAN);
                (gaps_below(&locus, &sp, how, limit), limit)
            }
        };
        // Local minima (a plateau counts once, at its first sample).
        let mut minima: Vec<usize> = (0..g.len())
            .filter(|&k| {
                g[k].is_finite()
                    && g[k] <= limit + SEPARATION_M
                    && (k == 0 || g[k] < g[k - 1])
                    && (k + 1 == g.len() || g[k] <= g[k + 1])
            })
            .collect();
        // Merge minima the gap does not rise between by more than SEPARATION_M.
        let mut kept: Vec<usize> = Vec::new();
        for k in minima.drain(..) {
            if let Some(&last) = kept.last() {
                let ridge = g[last..=k].iter().copied().fold(f64::MIN, f64::max);
                if ridge - g[last].max(g[k]) <= SEPARATION_M {
                    if g[k] < g[last]
                        && let Some(l) = kept.last_mut()
                    {
                        *l = k;
                    }
                    continue;
                }
            }
            kept.push(k);
        }
        let mut contacts: Vec<Contact> = kept
            .into_iter()
            .filter_map(|k| self.contact_at(side, &locus, &sp, &g, k, motion, how))
            .collect();
        contacts.sort_by(|a, b| a.gap_m.total_cmp(&b.gap_m));
        Ok(contacts)
    }

    /// The wheelset held as in [`Wheelset::contacts_at`]: for each wheel every run of
    /// consecutive locus samples where the undeformed profiles overlap (gap < 0) with
    /// [`OVERLAP_MARGIN`] samples beyond each end (gap >= 0, where they have a locus point), each sample as a
    /// [`Contact`] at that sample (no refinement between samples), in the order of the wheel
    /// profile. A model that spreads the load over the overlap region (a
    /// non-Hertzian one, e.g. the `curving` crate's Kik-Piotrowski contact) integrates over
    /// these instead of picking minima. Errors for a pose or placement out of range.
    pub fn overlap_runs_at(
        &self,
        placement: &Placement,
        motion: &Motion,
    ) -> Result<[Vec<Vec<Contact>>; 2], GeometryError> {
        check_placement(placement, motion)?;
        let (pose, roll, axle_z) = (&placement.pose, placement.roll_rad, placement.axle_z_m);
        let how = RailInterpolation::Hermite;
        let [left, right] = Side::BOTH.map(|side| {
            let sp = SidePose::new(side, pose, roll, axle_z);
            let locus = Locus::new(&self.sides[index(side)], &sp)?;
            let g = gaps_below(&locus, &sp, how, 0.0);
            let mut runs: Vec<Vec<Contact>> = Vec::new();
            let at = |k: usize| {
                g[k].is_finite()
                    .then(|| self.contact_near(side, &locus, &sp, k, 0.0, g[k], motion, how))
                    .flatten()
            };
            let mut k = 0;
            while k < g.len() {
                if g[k] >= 0.0 {
                    k += 1;
                    continue;
                }
                let start = k;
                while k < g.len() && g[k] < 0.0 {
                    k += 1;
                }
                // The overlap and two samples beyond each end (where the gap is >= 0), so
                // that a model can find the edges between samples and interpolate there
                // with the same neighbours however far the overlap extends.
                let (lo, hi) = (
                    start.saturating_sub(OVERLAP_MARGIN),
                    (k + 1).min(g.len() - 1),
                );
                let run: Vec<Contact> = (lo..=hi).filter_map(at).collect();
                if run.iter().any(|c| c.gap_m < 0.0) {
                    runs.push(run);
                }
            }
            Ok::<_, GeometryError>(runs)
        });
        Ok([left?, right?])
    }

    /// The contact at the refined minimum near sample `k`.
    fn contact_at(
        &self,
        side: Side,
        locus: &Locus,
        sp: &SidePose,
        g: &[f64],
        k: usize,
        motion: &Motion,
        how: RailInterpolation,
    ) -> Option<Contact> {
        let (t, refined_gap) = refine(g, k);
        let refined = self.contact_near(side, locus, sp, k, t, refined_gap, motion, how);
        // The parabola assumes a gap smooth at the sample scale. On a steep face under yaw
        // (a flange back at 80-85 degrees, where the locus runs round the wheel by
        // millimetres a sample) the vertical gap is V-shaped over three samples and the
        // parabola's point can stand off the rail by more than the sample (25 um at y =
        // 6.15 mm, psi = 20 mrad on the tram wheel): the rigid search then reports the
        // sample, the lower of the two.
        match (how, refined) {
            (RailInterpolation::Linear, Some(c)) if c.gap_m > g[k] + SEPARATION_M => {
                self.contact_near(side, locus, sp, k, 0.0, g[k], motion, how)
            }
            (_, refined) => refined,
        }
    }

    /// The contact at the fraction `t` (in [-0.5, 0.5]) of a sample spacing from wheel
    /// sample `k`, its gap `gap` (used by the elastic search).
    #[allow(clippy::too_many_arguments)]
    fn contact_near(
        &self,
        side: Side,
        locus: &Locus,
        sp: &SidePose,
        k: usize,
        t: f64,
        refined_gap: f64,
        motion: &Motion,
        how: RailInterpolation,
    ) -> Option<Contact> {
        let (placed, w) = (locus.side, &locus.wheel);
        let j = if t < 0.0 {
            k - 1
        } else {
            (k + 1).min(w.len() - 1)
        };
        let wp = between(&w[k], &w[j], t.abs());
        let locus = sp.locus(&wp)?;
        let rail = placed.rail_interpolated(locus.p[1], how)?;
        let m = side.sign();
        let theta_side = rail.angle;
        let kind = if theta_side.abs() <= std::f64::consts::FRAC_PI_4 {
            ContactKind::Tread
        } else if theta_side < 0.0 {
            ContactKind::Flange
        } else {
            ContactKind::FlangeBack
        };
        // Back to the rail profile's coordinates as read.
        let inc = self.setup.rail_inclination_rad;
        let (yi, zi) = (locus.p[1] - placed.rail_shift_m, rail.z);
        let position = [locus.p[0], m * locus.p[1], locus.p[2]];
        // The wheelset centre in the track frame (the side frame's y is m times the track's).
        let centre = [0.0, m * sp.c[1], sp.c[2]];
        let angle = m * theta_side;
        let curvatures = Curvatures {
            wheel_rolling: wp.delta.cos() / wp.r,
            wheel_transverse: wp.curvature,
            rail_transverse: rail.curvature,
        };
        Some(Contact {
            kind,
            // The refined parabola's gap is smooth in the pose; the gap at the interpolated
            // wheel point carries the wheel chord's error (h^2 kappa / 8).
            gap_m: match how {
                RailInterpolation::Linear => rail.z - locus.p[2],
                RailInterpolation::Hermite => refined_gap,
            },
            y_rail_m: yi * inc.cos() - zi * inc.sin(),
            z_rail_m: yi * inc.sin() + zi * inc.cos(),
            y_wheel_m: wp.s - placed.wheel_offset_m,
            z_wheel_m: wp.r - self.setup.nominal_rolling_radius_m,
            position_m: position,
            contact_angle_rad: angle,
            rolling_radius_m: wp.r,
            lead_m: wp.r * locus.beta.sin(),
            curvatures,
            creepage: creepage(
                side,
                position,
                centre,
                m * sp.yaw,
                m * sp.roll,
                angle,
                motion,
            ),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::creepage::creepage;

    /// The classic flange-contact result (Wickens 2003, Sect. 2.4): a yawed wheel's lateral
    /// creepage at a contact of angle d is `-psi / cos d` (r = r0, no roll, straight track),
    /// because the contact point leads the axle by `-r psi tan d`. First order in psi: the
    /// neglected terms are `O(psi^2 tan^2 d)` relative, < 1e-6 here.
    #[test]
    fn lateral_creepage_of_a_yawed_flange_contact() {
        let (r0, psi) = (0.46, 1e-4);
        for delta in [-1.2, -0.6, 0.05, 1.1] {
            let pose = Pose {
                lateral_m: 0.0,
                yaw_rad: psi,
            };
            let sp = SidePose::new(Side::Right, &pose, 0.0, -r0);
            let w = WheelPoint {
                s: 0.75,
                r: r0,
                delta,
                curvature: 0.0,
            };
            let l = sp.locus(&w).unwrap();
            assert!((r0 * l.beta.sin() - (-r0 * psi * f64::tan(delta))).abs() < 1e-6 * r0 * psi);
            let c = creepage(
                Side::Right,
                l.p,
                sp.c,
                psi,
                0.0,
                delta,
                &Motion::free_rolling(10.0, 0.0, r0),
            );
            assert!(
                (c.y - (-psi / delta.cos())).abs() < 1e-6 * psi / delta.cos(),
                "{delta}: {}",
                c.y
            );
        }
    }

    /// The elastic search's coarse-to-fine gaps agree with the full evaluation wherever the
    /// full gaps are within the limit (so every contact is found): the tram wheel on 60R2,
    /// shifts across the flangeway, yaws of +-20 mrad, the wheelset 0.1 mm into the rails.
    #[test]
    fn coarse_to_fine_gaps_find_every_overlap() {
        let ws = Wheelset::tram_60r2().unwrap();
        let motion = Motion::free_rolling(3.0, 0.0, 0.34);
        let mut overlaps = 0;
        for y in [-0.008, -0.004, 0.0, 0.003, 0.006, 0.0065, 0.008] {
            for yaw in [-0.02, 0.0, 0.02] {
                let pose = Pose {
                    lateral_m: y,
                    yaw_rad: yaw,
                };
                let rest = ws.contacts(&pose, &motion).unwrap();
                for side in Side::BOTH {
                    let sp = SidePose::new(side, &pose, rest.roll_rad, rest.axle_z_m + 1e-4);
                    let locus = Locus::new(&ws.sides[index(side)], &sp).unwrap();
                    let full = gaps(&locus, &sp, RailInterpolation::Hermite);
                    let coarse = gaps_below(&locus, &sp, RailInterpolation::Hermite, 0.0);
                    for (f, c) in full.iter().zip(&coarse) {
                        if *f <= 0.0 {
                            overlaps += 1;
                            assert_eq!(f.to_bits(), c.to_bits(), "y {y} yaw {yaw} {side:?}");
                        } else {
                            assert!(c.is_infinite() || c.to_bits() == f.to_bits());
                        }
                    }
                }
            }
        }
        assert!(overlaps > 100);
    }

    /// The overlap runs against the minimum search (a second method on the same gaps):
    /// every contact `contacts_at` finds with an overlap lies within half a sample spacing
    /// of an overlapping sample of a run; each run overlaps between its margins and has
    /// `OVERLAP_MARGIN` samples with gap >= 0 at each end (none of these overlaps reaches a
    /// profile's end; tram wheel on 60R2, 0.1 mm into the rails, shifts across the
    /// flangeway, yaws of +-20 mrad).
    #[test]
    fn overlap_runs_hold_every_overlapping_contact() {
        let ws = Wheelset::tram_60r2().unwrap();
        let motion = Motion::free_rolling(3.0, 0.0, 0.34);
        let mut found = 0;
        for y in [-0.006, 0.0, 0.004, 0.0062] {
            for yaw in [-0.02, 0.0, 0.02] {
                let pose = Pose {
                    lateral_m: y,
                    yaw_rad: yaw,
                };
                let rest = ws.contacts(&pose, &motion).unwrap();
                let placement = Placement {
                    pose,
                    roll_rad: rest.roll_rad,
                    axle_z_m: rest.axle_z_m + 1e-4,
                };
                let minima = ws.contacts_at(&placement, &motion, 0.0).unwrap();
                let runs = ws.overlap_runs_at(&placement, &motion).unwrap();
                for side in Side::BOTH {
                    let runs = &runs[index(side)];
                    for run in runs {
                        let n = run.len();
                        assert!(n > 2 * OVERLAP_MARGIN);
                        for (k, c) in run.iter().enumerate() {
                            let margin = k < OVERLAP_MARGIN || k >= n - OVERLAP_MARGIN;
                            assert_eq!(c.gap_m >= 0.0, margin, "y {y} yaw {yaw} {side:?} {k}");
                        }
                    }
                    for c in minima.wheel(side) {
                        found += 1;
                        let near = runs.iter().flatten().any(|s| {
                            (s.y_wheel_m - c.y_wheel_m).abs()
                                <= 0.5 * crate::SAMPLE_SPACING_M + 1e-9
                                && s.gap_m < 0.0
                        });
                        assert!(near, "y {y} yaw {yaw} {side:?}: {c:?}");
                    }
                }
            }
        }
        assert!(found > 20, "{found}");
    }

    /// The cheap chord bound is never below the chord it stands for (so the refined locus
    /// is the one every exact chord gives): every interval of the tram wheel on 60R2 and of
    /// S1002 on UIC60 1:40, both sides, shifts across the flangeway, yaws of +-30 mrad,
    /// rolls of +-20 mrad. The exact chord exceeds the spacing somewhere (the bound is
    /// exercised where it matters), and the bound skips most intervals (it saves work).
    #[test]
    fn chord_bound_is_never_below_the_chord() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
        let profile = |name: &str, kind| {
            crate::Profile::new(&crate::read_profile_file(&dir.join(name), kind).unwrap()).unwrap()
        };
        let manchester = Wheelset::new(
            &profile("MBench_S1002_v3.prw", crate::ProfileKind::Wheel),
            &profile("MBench_UIC60_v3.prr", crate::ProfileKind::Rail),
            &crate::TrackSetup::manchester(),
        )
        .unwrap();
        let (mut long, mut skipped, mut intervals) = (0, 0, 0);
        for ws in [Wheelset::tram_60r2().unwrap(), manchester] {
            for y in [-0.008, 0.0, 0.006] {
                for yaw in [-0.03, -0.01, -0.001, 0.001, 0.01, 0.03] {
                    for roll in [-0.02, 0.0, 0.02] {
                        let pose = Pose {
                            lateral_m: y,
                            yaw_rad: yaw,
                        };
                        for side in Side::BOTH {
                            let sp = SidePose::new(side, &pose, roll, -0.4);
                            let placed = &ws.sides[index(side)];
                            let (w, t) = (&placed.wheel, &placed.wheel_trig);
                            for k in 0..w.len() - 1 {
                                let bound = chord_bound_sq(&sp, &w[k], t[k], &w[k + 1], t[k + 1]);
                                let exact = sp.locus(&w[k]).zip(sp.locus(&w[k + 1]));
                                assert_eq!(bound.is_some(), exact.is_some(), "{k}");
                                let (Some(bound), Some((p, q))) = (bound, exact) else {
                                    continue;
                                };
                                intervals += 1;
                                let chord_sq: f64 = (0..3).map(|i| (q.p[i] - p.p[i]).powi(2)).sum();
                                assert!(
                                    chord_sq <= bound,
                                    "y {y} yaw {yaw} roll {roll} {side:?} {k}: {chord_sq} > {bound}"
                                );
                                long += usize::from(chord_sq > LOCUS_SPACING_M.powi(2));
                                skipped += usize::from(
                                    bound < CHORD_BOUND_BELOW * LOCUS_SPACING_M.powi(2),
                                );
                            }
                        }
                    }
                }
            }
        }
        assert!(long > 100, "{long}");
        assert!(skipped > intervals / 2, "{skipped} of {intervals}");
    }
}
