//! The paper's situation (seed paper, Sect. 2 and Table 1): a tram bogie on a sharp curve
//! to the LEFT laid with grooved rail; the inner leading wheel bears on the guard with its
//! flange back while its tread carries most of the load, the outer one runs on its flange
//! root. docs/curving.md compares every Table 1 range with this solution and explains the
//! differences; the test checks only what the model must satisfy, no number from the paper:
//!
//! - the inner (left) leading wheel has a tread contact and a flange-back contact (steeper
//!   than 60 degrees, normal towards the field side: negative angle on the left wheel);
//! - signs of the design frame: the inner tread's contact angle is positive, the outer
//!   wheel's negative; every spin creepage has the sign of `sin(theta)` of its contact
//!   (Kalker's spin of a cone, profile-contact's convention; Table 1 lists them all
//!   positive, as magnitudes);
//! - a contact on a face steeper than the tread leads the axle when the wheelset yaws
//!   towards the outer rail: the flange back's contact is ahead of the axle;
//! - the normal loads of each wheelset carry its axle load (vertical balance) and the
//!   lateral creepage of the leading treads is about minus the angle of attack
//!   (`-psi / cos(theta)`, Wickens 2003, Sect. 2.4).
//!
//! The test runs at 50 m with either normal contact: Hertz (the option) did not converge
//! on the paper's 18 m before profile-contact's adaptive locus and still does not at every
//! design point for every bogie (docs/curving.md, "Limitations": the near-conformal flange
//! root); Kik-Piotrowski (the default) at 18 m is `kik_piotrowski_curve.rs`.

mod common;

use common::{NORMAL_CONTACTS, curve, operating, params_with, rigid_tram_bogie, tram_wheelset};
use curving::{CurvingParams, NormalContact, solve};
use profile_contact::{ContactKind, Side};

#[test]
fn inner_leading_wheel_touches_the_guard_with_its_flange_back() {
    for normal_contact in NORMAL_CONTACTS {
        touches_the_guard(normal_contact);
    }
}

fn touches_the_guard(normal_contact: NormalContact) {
    let ws = tram_wheelset();
    let bogie = rigid_tram_bogie();
    let curve = curve(-50.0);
    let op = operating(3.0, 0.3);
    let eq = solve(&ws, &bogie, &curve, &op, &params_with(normal_contact)).unwrap();
    let lead = &eq.axles[0];
    let inner = &lead.wheel(Side::Left).contacts;
    let outer = &lead.wheel(Side::Right).contacts;
    let tread = inner
        .iter()
        .find(|c| c.contact.kind == ContactKind::Tread)
        .expect("inner tread contact");
    let back = inner
        .iter()
        .find(|c| c.contact.kind == ContactKind::FlangeBack)
        .expect("inner flange-back contact on the guard");
    assert!(back.contact.contact_angle_rad < -60f64.to_radians());
    assert!(back.normal_force_n > 0.0 && back.normal_force_n < tread.normal_force_n);
    assert!(tread.contact.contact_angle_rad > 0.0);
    assert!(outer.iter().all(|c| c.contact.contact_angle_rad < 0.0));
    for c in inner.iter().chain(outer) {
        let s = c.contact.creepage.spin_per_m;
        assert!(s * c.contact.contact_angle_rad.sin() > 0.0, "spin {s}");
    }
    assert!(back.contact.lead_m > 0.01, "lead {}", back.contact.lead_m);
    let aoa = lead.angle_of_attack_rad;
    assert!(aoa > 0.0);
    assert!(
        (tread.contact.creepage.y + aoa / tread.contact.contact_angle_rad.cos()).abs() < 0.1 * aoa
    );
    for a in &eq.axles {
        let vertical: f64 = a
            .wheels
            .iter()
            .flat_map(|w| &w.contacts)
            .map(|c| {
                c.normal_force_n * c.contact.contact_angle_rad.cos()
                    - c.creep_force_n[1] * c.contact.contact_angle_rad.sin()
            })
            .sum();
        assert!(
            (vertical - bogie.axle_load_n).abs()
                <= CurvingParams::default().force_tolerance_n * 1.01
        );
    }
}
