//! A rigid bogie on a sharp curve: the leading axle's angle of attack lies between L/(2R)
//! and L/(2R) + sigma/L (issue 19; the geometric bounds of a rigid wheelbase in a
//! clearance: Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, ch. 6 — the leading
//! axle flanging at the outer rail, the trailing one anywhere between the rails).
//!
//! For a rigid bogie the leading axle's angle of attack is `L/(2R) + (y_1 - y_2)/L` (its
//! yaw from the local tangent, the frame being tangent to the curve at its centre when both
//! wheelsets are equally far out). The lower bound holds when the leading wheelset is not
//! further in than the trailing one, the upper one when both are within the free lateral
//! play sigma, which is computed from the profiles here: the lateral shifts y_- < 0 < y_+
//! at which the rigid, unyawed wheelset (profile-contact's `Wheelset::contacts`) first
//! touches anywhere but on a tread (flange on a gauge face or flange back on a guard),
//! scanned in 0.05 mm steps; sigma = y_+ - y_-. The elastic solution may pass those shifts
//! by the lateral part of the Hertz approach (about 0.1 mm at the loads here) and the yaw
//! moves the flange contact by its lead; 0.3 mm of margin covers both and is
//! stated in the bound (0.3 mm / 1.8 m = 0.17 mrad).

mod common;

use common::{NORMAL_CONTACTS, curve, operating, params_with, rigid_tram_bogie, tram_wheelset};
use curving::solve;
use profile_contact::{ContactKind, Motion, Pose, Wheelset};

/// First lateral shift (0.05 mm steps in the direction `sign`) with a non-tread contact, m.
fn flange_limit(ws: &Wheelset, sign: f64) -> f64 {
    let motion = Motion::free_rolling(3.0, 0.0, 0.34);
    (1..400)
        .map(|k| sign * k as f64 * 5e-5)
        .find(|&y| {
            let c = ws
                .contacts(
                    &Pose {
                        lateral_m: y,
                        yaw_rad: 0.0,
                    },
                    &motion,
                )
                .unwrap();
            c.wheels
                .iter()
                .flatten()
                .any(|c| c.kind != ContactKind::Tread)
        })
        .unwrap()
}

#[test]
fn leading_angle_of_attack_within_the_rigid_wheelbase_bounds() {
    let ws = tram_wheelset();
    let (y_plus, y_minus) = (flange_limit(&ws, 1.0), flange_limit(&ws, -1.0));
    let sigma = y_plus - y_minus;
    assert!(sigma > 0.005 && sigma < 0.03, "free play {sigma}");
    let bogie = rigid_tram_bogie();
    let l = bogie.axle_spacing_m;
    // With either normal contact (Hertz, the option; Kik-Piotrowski, the default).
    for (radius, normal_contact) in [-50.0, -100.0]
        .into_iter()
        .flat_map(|r| NORMAL_CONTACTS.map(|n| (r, n)))
    {
        let curve = curve(radius);
        let op = operating(3.0, 0.3);
        let eq = solve(&ws, &bogie, &curve, &op, &params_with(normal_contact)).unwrap();
        let aoa = eq.axles[0].angle_of_attack_rad;
        let (lower, upper) = (
            l / (2.0 * radius.abs()),
            l / (2.0 * radius.abs()) + sigma / l,
        );
        let margin = 3e-4 / l;
        assert!(
            aoa >= lower - margin && aoa <= upper + margin,
            "R {radius}, {normal_contact:?}: angle of attack {aoa} outside [{lower}, {upper}]"
        );
        // The leading wheelset runs out towards the outer (here right) rail.
        assert!(eq.axles[0].lateral_m > 0.0);
    }
}
