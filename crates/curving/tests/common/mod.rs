//! Shared set-ups of the curving tests: the tram wheel on 60R2 and a cone on a circular
//! rail head.
#![allow(dead_code)]

use curving::{Bogie, Curve, CurvingParams, NormalContact, Operating, WheelsetKind};
use profile_contact::{Profile, ProfileKind, ProfilePoints, TrackSetup, Wheelset};

/// The derived tram wheel on 60R2 grooved rail, gauge 1435 mm, flange backs 1380 mm,
/// r0 = 340 mm (profile-contact's worked example).
pub fn tram_wheelset() -> Wheelset {
    Wheelset::tram_60r2().unwrap()
}

/// A tram-like bogie (docs/curving.md gives the sources of the values).
pub fn tram_bogie(kind: WheelsetKind) -> Bogie {
    Bogie {
        wheelsets: kind,
        axle_spacing_m: 1.8,
        axle_load_n: 80e3,
        primary_lateral_stiffness_n_per_m: 5e6,
        primary_yaw_stiffness_nm_per_rad: 2e6,
        cg_height_m: 0.0,
    }
}

/// A curve of radius `radius_m` (signed) without cant.
pub fn curve(radius_m: f64) -> Curve {
    Curve {
        radius_m,
        cant_m: 0.0,
        cant_base_m: 1.5,
    }
}

/// The operating point at `speed_m_s` with friction `mu`, no track irregularity.
pub fn operating(speed_m_s: f64, mu: f64) -> Operating {
    Operating {
        speed_m_s,
        friction_coefficient: mu,
        lateral_offset_m: [0.0; 2],
    }
}

/// A rigid bogie: the tram bogie with primary springs of 1e10 N/m and N m/rad.
pub fn rigid_tram_bogie() -> Bogie {
    Bogie {
        primary_lateral_stiffness_n_per_m: 1e10,
        primary_yaw_stiffness_nm_per_rad: 1e10,
        ..tram_bogie(WheelsetKind::SolidAxle)
    }
}

/// Both normal contact models, for the tests that must hold with either: Hertz (the option,
/// the default until issue 19 made Kik-Piotrowski the default) and the default.
pub const NORMAL_CONTACTS: [NormalContact; 2] =
    [NormalContact::Hertz, NormalContact::KIK_PIOTROWSKI];

/// The default settings with the normal contact `normal_contact`.
pub fn params_with(normal_contact: NormalContact) -> CurvingParams {
    CurvingParams {
        normal_contact,
        ..CurvingParams::default()
    }
}

/// Nominal rolling radius of the cone set-up, m.
pub const CONE_R0: f64 = 0.45;
/// Conicity of the cone.
pub const CONE_LAMBDA: f64 = 0.025;

fn sampled(kind: ProfileKind, f: impl Fn(f64) -> f64, half_width: f64) -> Profile {
    Profile::new(&ProfilePoints::sampled(
        "analytic", kind, f, half_width, 400,
    ))
    .unwrap()
}

/// A 1:40 cone (no flange) on a circular rail head of radius `rail_radius_m`, as in
/// profile-contact's analytic tests.
pub fn cone_wheelset(rail_radius_m: f64) -> Wheelset {
    let rr = rail_radius_m;
    let wheel = sampled(ProfileKind::Wheel, |y| -CONE_LAMBDA * y, 0.06);
    let rail = sampled(ProfileKind::Rail, |y| rr - (rr * rr - y * y).sqrt(), 0.04);
    let setup = TrackSetup {
        gauge_m: 1.435,
        gauge_depth_m: 0.002,
        flange_back_distance_m: 1.36,
        nominal_rolling_radius_m: CONE_R0,
        rail_inclination_rad: 0.0,
        gap_tolerance_m: 0.0,
        flange_back_y_m: None,
    };
    Wheelset::new(&wheel, &rail, &setup).unwrap()
}
