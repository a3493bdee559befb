//! Kik and Piotrowski's non-Hertzian normal contact in the bogie equilibrium (docs/curving.md,
//! "Normal contact"): its Hertzian limit on straight track, and the paper's 18 m curve.

mod common;

use common::{
    NORMAL_CONTACTS, cone_wheelset, curve, operating, params_with, rigid_tram_bogie, tram_bogie,
    tram_wheelset,
};
use curving::{Bogie, Curve, CurvingParams, Equilibrium, NormalContact, WheelsetKind, solve};
use profile_contact::ContactKind;

/// Straight track, a 1:40 cone on a 300 mm circular rail head (constant curvatures across
/// the patch: Hertz's geometry exactly): both models carry the same wheel load, so their
/// normal approaches agree within what the methods' loads at equal approach differ by (the
/// unit tests: within 6 % at eps = 0.55, i.e. 3.9 % in approach, `1.06^(2/3)`), and the
/// contact angles within 1 mrad. (On the tram wheel and 60R2 the approaches differ by
/// 5.1 %: the head's curvature changes across the patch, which Hertz, taking it at one
/// point, does not see.)
#[test]
fn straight_track_tread_contacts_agree_with_hertz() {
    let ws = cone_wheelset(0.3);
    let bogie = rigid_tram_bogie();
    let op = operating(3.0, 0.3);
    let solved = NORMAL_CONTACTS
        .map(|n| solve(&ws, &bogie, &Curve::straight(), &op, &params_with(n)).unwrap());
    let [hertz, kp] = [&solved[0], &solved[1]];
    for (h, k) in hertz.axles.iter().zip(&kp.axles) {
        for (wh, wk) in h.wheels.iter().zip(&k.wheels) {
            assert_eq!((wh.contacts.len(), wk.contacts.len()), (1, 1));
            let (ch, ck) = (&wh.contacts[0], &wk.contacts[0]);
            assert_eq!(ck.contact.kind, ContactKind::Tread);
            let e = ck.penetration_m / ch.penetration_m - 1.0;
            assert!(
                e.abs() < 0.039,
                "approach {} against {}",
                ck.penetration_m,
                ch.penetration_m
            );
            assert!((ck.contact.contact_angle_rad - ch.contact.contact_angle_rad).abs() < 1e-3);
            assert!((wk.normal_load_n() / wh.normal_load_n() - 1.0).abs() < 0.01);
        }
    }
}

/// The paper's 18 m curve (to the left) with a rigid tram bogie converges with the
/// non-Hertzian contact (with Hertz only since dip19: docs/curving.md, Limitations): residuals
/// within the tolerances, the leading axle's angle of attack at least L/(2R) (the rigid
/// wheelbase's geometric bound, issue 19; 0.3 mm / L margin as in angle_of_attack_bounds.rs),
/// the leading inner (left) wheel on tread and guard (flange back), which steers the
/// wheelset in the grooved rail.
#[test]
fn the_18_m_curve_converges_with_a_rigid_bogie() {
    let bogie = rigid_tram_bogie();
    let eq = solved_at_18_m(&bogie);
    let l = bogie.axle_spacing_m;
    let lead = &eq.axles[0];
    assert!(
        lead.angle_of_attack_rad >= l / 36.0 - 3e-4 / l,
        "{}",
        lead.angle_of_attack_rad
    );
}

/// `bogie` on the 18 m curve to the left with the default settings (Kik-Piotrowski, the
/// default normal contact since issue 19): converged within the tolerances, the leading
/// inner (left) wheel on tread and guard (flange back), which steers the wheelset in the
/// grooved rail.
fn solved_at_18_m(bogie: &Bogie) -> Equilibrium {
    let p = CurvingParams::default();
    assert_eq!(p.normal_contact, NormalContact::KIK_PIOTROWSKI);
    let eq = solve(
        &tram_wheelset(),
        bogie,
        &curve(-18.0),
        &operating(3.0, 0.3),
        &p,
    )
    .unwrap();
    assert!(eq.residual.max_force_n <= p.force_tolerance_n);
    assert!(eq.residual.max_moment_nm <= p.moment_tolerance_nm);
    let kinds: Vec<_> = eq.axles[0].wheels[0]
        .contacts
        .iter()
        .map(|c| c.contact.kind)
        .collect();
    assert!(kinds.contains(&ContactKind::Tread) && kinds.contains(&ContactKind::FlangeBack));
    eq
}

/// The paper's 18 m curve with the default tram bogie's flexible primary (k_y = 5 MN/m,
/// k_psi = 2 MN m/rad): converges with the non-Hertzian contact (it stopped at 22 % of the
/// curve before the strip interpolant stopped overshooting and the Jacobian's differences
/// were shortened for it; docs/curving.md, Limitations): residuals within the tolerances,
/// the leading inner (left) wheel on tread and guard as in the paper's Table 1, and the
/// leading axle at the larger angle of attack (a bogie's leading axle is the one forced
/// round the curve, the trailing one follows nearer radial).
#[test]
fn the_18_m_curve_converges_with_the_default_bogie() {
    let eq = solved_at_18_m(&tram_bogie(WheelsetKind::SolidAxle));
    let [lead, trail] = &eq.axles;
    assert!(
        lead.angle_of_attack_rad > trail.angle_of_attack_rad,
        "{} {}",
        lead.angle_of_attack_rad,
        trail.angle_of_attack_rad
    );
}
