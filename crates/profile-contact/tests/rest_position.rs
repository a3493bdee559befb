//! The rigid rest position ([`Wheelset::contacts`]) across the flangeway: at every pose both
//! wheels touch their rails and the profiles overlap nowhere, at the profile samples (the
//! rest position's definition, docs/profile-contact.md "Contact search"). The check is made
//! by a second code path on the same profiles: [`Wheelset::overlap_runs_at`] holds the
//! wheelset at the rest roll, 1 um below and above the rest height, and lists the samples
//! where the profiles overlap (coarse-to-fine, cubic Hermite rail, no bisection).

use profile_contact::{Motion, Placement, Pose, Side, Wheelset};

/// Tolerance on "touching", m. The rest search's chord rail and the check's Hermite rail
/// differ by at most `h^2 kappa / 8` = 2.4e-8 m (0.05 mm samples, 13 mm fillet), vertical
/// 1.4e-7 m on an 80 degree face: 1 um is a margin of 7.
const TOUCH_M: f64 = 1e-6;

/// The derived tram wheel on 60R2, y from -8 to +8 mm in 0.05 mm steps, yaw 0, +-10,
/// +-20 mrad (the flangeway and the yaws the curving model visits). Before the roll
/// bisection ran on the unrefined lowest gap, 282 of these 1605 poses failed (e.g. y =
/// 6.15 mm, yaw 20 mrad: the right flange 80 um into its rail, the left wheel 49 um above).
#[test]
fn both_wheels_touch_and_nothing_overlaps_across_the_flangeway() {
    let ws = Wheelset::tram_60r2().unwrap();
    let motion = Motion::free_rolling(3.0, 0.0, 0.34);
    let mut bad = Vec::new();
    let mut poses = 0;
    for yaw_mrad in [-20.0, -10.0, 0.0, 10.0, 20.0] {
        for step in -160..=160 {
            let pose = Pose {
                lateral_m: step as f64 * 5e-5,
                yaw_rad: yaw_mrad * 1e-3,
            };
            poses += 1;
            let rest = ws.contacts(&pose, &motion).unwrap();
            // Lowered by TOUCH_M each wheel must overlap its rail somewhere; raised by
            // TOUCH_M neither may.
            let runs = |dz: f64| {
                let placement = Placement {
                    pose,
                    roll_rad: rest.roll_rad,
                    axle_z_m: rest.axle_z_m + dz,
                };
                ws.overlap_runs_at(&placement, &motion).unwrap()
            };
            let (lowered, raised) = (runs(TOUCH_M), runs(-TOUCH_M));
            for (i, side) in Side::BOTH.into_iter().enumerate() {
                // The reported lowest contact does not stand off its rail: its gap is the
                // refined one between samples, or the sample's where that is higher (the
                // surface between the locus samples is checked by the test below).
                let Some(c) = rest.wheel(side).first() else {
                    bad.push(format!("{pose:?} {side:?}: no contact"));
                    continue;
                };
                let reported = c.gap_m;
                if lowered[i].is_empty() || !raised[i].is_empty() || reported > TOUCH_M {
                    bad.push(format!(
                        "y {:.2} mm, yaw {yaw_mrad} mrad, {side:?}: {} overlap runs 1 um lower, {} 1 um higher, reported gap {:.2} um",
                        pose.lateral_m * 1e3,
                        lowered[i].len(),
                        raised[i].len(),
                        reported * 1e6
                    ));
                }
            }
        }
    }
    assert_eq!(poses, 5 * 321);
    assert!(
        bad.is_empty(),
        "{} of {poses} poses:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// Tolerance on the surface's lowest point below the locus samples at rest, m along the
/// normal. Between two locus points at most `LOCUS_SPACING_M` (0.1 mm) apart the normal gap
/// dips below their chord by at most `k d^2 / 8`, k the largest relative normal curvature
/// (the wheel's and the rail's transverse ones, at most 1/(2 mm) summed on the tram flange
/// back and guard): 0.6 um; the search's own rail is the same chord as the rest search's.
const DIP_M: f64 = 1e-6;

/// The placed rail of `side` (its side frame), sorted samples (y, z), as the rest search
/// places it (inclined, shifted, overhangs left out).
fn placed_rail(ws: &Wheelset, side: Side) -> Vec<[f64; 2]> {
    let (shift, inc) = (ws.rail_shift_m(side), ws.setup().rail_inclination_rad);
    let mut out: Vec<[f64; 2]> = Vec::new();
    for q in ws.profiles(side)[1].samples() {
        let (y, z) = (
            q.y_m * inc.cos() + q.z_m * inc.sin() + shift,
            q.z_m * inc.cos() - q.y_m * inc.sin(),
        );
        if out.last().is_none_or(|p| y > p[0]) {
            out.push([y, z]);
        }
    }
    out
}

/// The rail's chord height and slope at `y`.
fn rail_at(rail: &[[f64; 2]], y: f64) -> Option<(f64, f64)> {
    if y < rail[0][0] || y > rail[rail.len() - 1][0] {
        return None;
    }
    let i = rail.partition_point(|p| p[0] <= y).clamp(1, rail.len() - 1) - 1;
    let (a, b) = (rail[i], rail[i + 1]);
    let slope = (b[1] - a[1]) / (b[0] - a[0]);
    Some((a[1] + (y - a[0]) * slope, slope))
}

/// Brute force over the wheel surface of `side` held at `rest`'s roll and height, without
/// the contact locus: the wheel profile between its samples at 100 points each (its chord),
/// within 1 mm of each reported contact on the wheel, and every angle round the wheel on a
/// grid of 2 mrad from -0.35 to 0.35 rad, then golden-section search to 1e-10 rad about
/// the grid's lowest point. Returns the lowest normal gap (the vertical one times the cosine
/// of the rail's angle there), m.
fn lowest_normal_gap(ws: &Wheelset, rest: &profile_contact::WheelsetContacts, side: Side) -> f64 {
    let rail = placed_rail(ws, side);
    let m = side.sign();
    let (psi, phi) = (m * rest.pose.yaw_rad, m * rest.roll_rad);
    let (cp, sp, cf, sf) = (psi.cos(), psi.sin(), phi.cos(), phi.sin());
    let (w0, r0) = (ws.wheel_offset_m(side), ws.setup().nominal_rolling_radius_m);
    let yc = m * rest.pose.lateral_m;
    // Normal gap of the wheel point (s, r) at b round the wheel (R = Rz(psi) Rx(phi)).
    let gap = |s: f64, r: f64, b: f64| -> f64 {
        let body = [r * b.sin(), s, r * b.cos()];
        let y = yc + sp * body[0] + cp * cf * body[1] - cp * sf * body[2];
        let z = rest.axle_z_m + sf * body[1] + cf * body[2];
        rail_at(&rail, y).map_or(f64::INFINITY, |(zr, slope)| (zr - z) / slope.hypot(1.0))
    };
    let wheel = ws.profiles(side)[0].samples();
    let near = |y: f64| {
        rest.wheel(side)
            .iter()
            .any(|c| (y - c.y_wheel_m).abs() <= 1e-3)
    };
    let mut lowest = f64::INFINITY;
    for pair in wheel.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        if !near(a.y_m) {
            continue;
        }
        for i in 0..100 {
            let f = i as f64 / 100.0;
            let s = w0 + a.y_m + f * (b.y_m - a.y_m);
            let r = r0 + a.z_m + f * (b.z_m - a.z_m);
            let step = 2e-3;
            let (mut best_b, mut best) = (0.0, f64::INFINITY);
            for k in -175..=175 {
                let g = gap(s, r, k as f64 * step);
                if g < best {
                    (best_b, best) = (k as f64 * step, g);
                }
            }
            let (mut lo, mut hi) = (best_b - step, best_b + step);
            let ratio = 0.5 * (5f64.sqrt() - 1.0);
            while hi - lo > 1e-10 {
                let (u, v) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
                if gap(s, r, u) < gap(s, r, v) {
                    hi = v;
                } else {
                    lo = u;
                }
            }
            lowest = lowest.min(best).min(gap(s, r, 0.5 * (lo + hi)));
        }
    }
    lowest
}

/// At the rest roll and height no point of the wheel surface lies more than [`DIP_M`] along
/// the normal inside its rail (a second method: a search over the surface, no locus), and
/// each wheel touches (its lowest point is within [`DIP_M`] of the rail): the yawed flange
/// backs on the guard, where the locus runs round the wheel by up to 91 mm from one profile
/// sample to the next (y = -7 mm, psi = -10 mrad) and the surface dipped 34 um along the
/// normal below the samples before the locus was refined there, and the flanges.
#[test]
fn the_surface_between_locus_samples_does_not_dip_into_the_rail() {
    let ws = Wheelset::tram_60r2().unwrap();
    let motion = Motion::free_rolling(3.0, 0.0, 0.34);
    let mut bad = Vec::new();
    for (y_mm, yaw_mrad) in [
        (-7.0, -10.0),
        (7.0, 10.0),
        (-8.0, -10.0),
        (-7.0, -20.0),
        (-6.5, -20.0),
        (-8.0, -20.0),
        (6.15, 20.0),
    ] {
        let pose = Pose {
            lateral_m: y_mm * 1e-3,
            yaw_rad: yaw_mrad * 1e-3,
        };
        let rest = ws.contacts(&pose, &motion).unwrap();
        for side in Side::BOTH {
            let lowest = lowest_normal_gap(&ws, &rest, side);
            if lowest.abs() > DIP_M {
                bad.push(format!(
                    "y {y_mm} mm, yaw {yaw_mrad} mrad, {side:?}: lowest normal gap {:.3} um",
                    lowest * 1e6
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
