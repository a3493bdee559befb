//! The loads of one wheelset's contacts: normal force from the penetration (Hertz), creep
//! force and spin moment (FASTSIM), and their resultant on the wheelset.
//!
//! **Normal contact** (elastic, Hertz): the undeformed profiles overlap by the vertical gap
//! `g < 0` at a contact; the normal approach is `delta = -g cos(theta)` (the overlap measured
//! along the contact normal, which makes the angle theta with the vertical). Hertz's approach
//! grows as `N^(2/3)` for the contact's fixed relative curvatures `A = k_rolling / 2`,
//! `B = (k_wheel + k_rail) / 2` (Johnson, Contact Mechanics, 1985, Sect. 4.2, eqs. 4.39-4.41;
//! `contact_fastsim::HertzShape`), so `delta = c_H N^(2/3)` with `c_H` the approach at 1 N,
//! and `N = (delta / c_H)^(3/2)`.
//!
//! **Or non-Hertzian** (`NormalContact::KikPiotrowski`, the default of `CurvingParams`): one
//! contact per run of overlapping samples, its load, patch and mean contact from
//! `kik_piotrowski.rs`.
//!
//! **Tangential contact**: FASTSIM on the Hertz patch at N with constant mu
//! (`contact_fastsim::fastsim`), on the rigid creepages of profile-contact; force on the wheel
//! `F = Fx e_x + Fy y_k - N z_k` and moment `Mz z_k` (contact frame of docs/design.md:
//! `y_k = (0, cos t, sin t)`, `z_k = (0, -sin t, cos t)`).

use crate::equilibrium::{LoadedContact, WheelLoads};
use crate::error::CurvingError;
use crate::input::NormalContact;
use crate::kik_piotrowski;
use contact_fastsim::{
    ContactMaterial, Creepage, FastsimParams, HertzShape, Patch, creep_coefficients, fastsim,
};
use profile_contact::{Contact, ContactKind, Motion, Placement, Side, Wheelset};

/// Normal forces below this are no contact (N): the patch of a grazing touch is too small
/// for FASTSIM to resolve and carries nothing.
const MIN_NORMAL_FORCE_N: f64 = 1e-3;

/// Everything a contact's loads need besides its geometry.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ContactModel {
    pub material: ContactMaterial,
    pub fastsim: FastsimParams,
    pub mu: f64,
    pub min_relative_curvature_per_m: f64,
    pub normal: NormalContact,
}

/// The contacts' resultant on one wheelset.
#[derive(Debug, Clone)]
pub(crate) struct WheelsetLoads {
    /// Force on the wheelset, track frame, N.
    pub force_n: [f64; 3],
    /// Moment about the wheelset centre, track frame, N m.
    pub moment_nm: [f64; 3],
    /// Torque of each wheel's contacts about the axle `[left, right]`, N m.
    pub axle_torque_nm: [f64; 2],
    /// Every loaded contact.
    pub wheels: [WheelLoads; 2],
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Force on the wheel in the track frame and moment about `centre` of a loaded contact.
pub(crate) fn contact_wrench(c: &LoadedContact, centre: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (ct, st) = (
        c.contact.contact_angle_rad.cos(),
        c.contact.contact_angle_rad.sin(),
    );
    let [fx, fy] = c.creep_force_n;
    let n = c.normal_force_n;
    let f = [fx, fy * ct + n * st, fy * st - n * ct];
    let p = c.contact.position_m;
    let r = [0, 1, 2].map(|i| p[i] - centre[i]);
    let m = cross(r, f);
    let zk = [0.0, -st, ct];
    (f, [0, 1, 2].map(|i| m[i] + c.spin_moment_nm * zk[i]))
}

/// The axle direction `Rz(yaw) Rx(roll) e_y`.
pub(crate) fn axle_direction(yaw: f64, roll: f64) -> [f64; 3] {
    [-yaw.sin() * roll.cos(), yaw.cos() * roll.cos(), roll.sin()]
}

impl ContactModel {
    /// The loads of one contact by Hertz (`None`: it carries no load).
    pub fn load(
        &self,
        contact: &Contact,
    ) -> Result<Option<LoadedContact>, contact_fastsim::ContactError> {
        let penetration = -contact.gap_m * contact.contact_angle_rad.cos();
        if penetration <= 0.0 {
            return Ok(None);
        }
        let k = &contact.curvatures;
        let shape = HertzShape::from_curvatures(
            0.5 * k.wheel_rolling,
            (0.5 * (k.wheel_transverse + k.rail_transverse)).max(self.min_relative_curvature_per_m),
            self.material.contact_modulus_pa,
        )?;
        let c_h = shape.at_load(1.0)?.approach_m;
        let n = (penetration / c_h).powf(1.5);
        if n < MIN_NORMAL_FORCE_N {
            return Ok(None);
        }
        let hertz = shape.at_load(n)?;
        self.tangential(
            contact,
            n,
            penetration,
            [hertz.semi_axis_a_m, hertz.semi_axis_b_m],
        )
        .map(Some)
    }

    /// The loads of a contact of normal force `n` on the elliptical patch `semi_axes_m`:
    /// FASTSIM's creep force and spin moment.
    fn tangential(
        &self,
        contact: &Contact,
        n: f64,
        penetration: f64,
        semi_axes_m: [f64; 2],
    ) -> Result<LoadedContact, contact_fastsim::ContactError> {
        let [a, b] = semi_axes_m;
        let patch = Patch {
            a_m: a,
            b_m: b,
            shear_modulus_pa: self.material.shear_modulus_pa,
            coefficients: creep_coefficients(a / b, self.material.poisson)?,
            normal_force_n: n,
            mu: self.mu,
        };
        let creep = Creepage {
            x: contact.creepage.x,
            y: contact.creepage.y,
            spin_per_m: contact.creepage.spin_per_m,
        };
        creep.validate()?;
        let f = fastsim(&patch, &creep, &self.fastsim);
        Ok(LoadedContact {
            contact: *contact,
            penetration_m: penetration,
            normal_force_n: n,
            creep_force_n: [f.x_n, f.y_n],
            spin_moment_nm: f.spin_moment_nm,
            semi_axes_m,
        })
    }

    /// The loaded contacts of one wheel: Hertz at each contact of profile-contact's search,
    /// or Kik-Piotrowski over each run of overlapping samples.
    fn wheel_contacts(
        &self,
        wheelset: &Wheelset,
        placement: &Placement,
        motion: &Motion,
        axle: &'static str,
    ) -> Result<[Vec<LoadedContact>; 2], CurvingError> {
        let geometry = |source| CurvingError::Geometry { axle, source };
        let contact_error = |side: Side, kind: ContactKind| {
            move |source| CurvingError::Contact {
                axle,
                side: side.name(),
                kind: kind.name(),
                source,
            }
        };
        let mut out = [Vec::new(), Vec::new()];
        match self.normal {
            NormalContact::Hertz => {
                let contacts = wheelset
                    .contacts_at(placement, motion, 0.0)
                    .map_err(geometry)?;
                for (w, side) in Side::BOTH.into_iter().enumerate() {
                    for c in contacts.wheel(side) {
                        if let Some(l) = self.load(c).map_err(contact_error(side, c.kind))? {
                            out[w].push(l);
                        }
                    }
                }
            }
            NormalContact::KikPiotrowski { penetration_factor } => {
                let runs = wheelset
                    .overlap_runs_at(placement, motion)
                    .map_err(geometry)?;
                for (w, side) in Side::BOTH.into_iter().enumerate() {
                    for run in &runs[w] {
                        let strip = kik_piotrowski::strip_of(run);
                        let Some(kp) = kik_piotrowski::patch(
                            &strip,
                            penetration_factor,
                            self.material.contact_modulus_pa,
                        ) else {
                            continue;
                        };
                        if kp.normal_force_n < MIN_NORMAL_FORCE_N {
                            continue;
                        }
                        let c = kik_piotrowski::mean_contact(side, run, &kp);
                        let l = self
                            .tangential(&c, kp.normal_force_n, kp.penetration_m, kp.semi_axes_m)
                            .map_err(contact_error(side, c.kind))?;
                        out[w].push(l);
                    }
                }
                // Deepest first, as the Hertz search reports them.
                for w in &mut out {
                    w.sort_by(|a, b| b.penetration_m.total_cmp(&a.penetration_m));
                }
            }
        }
        Ok(out)
    }

    /// Every contact of `wheelset` at `placement` with its loads, and their resultant.
    pub fn wheelset_loads(
        &self,
        wheelset: &Wheelset,
        placement: &Placement,
        motion: &Motion,
        axle: &'static str,
    ) -> Result<WheelsetLoads, CurvingError> {
        let loaded = self.wheel_contacts(wheelset, placement, motion, axle)?;
        let centre = [0.0, placement.pose.lateral_m, placement.axle_z_m];
        let a = axle_direction(placement.pose.yaw_rad, placement.roll_rad);
        let mut out = WheelsetLoads {
            force_n: [0.0; 3],
            moment_nm: [0.0; 3],
            axle_torque_nm: [0.0; 2],
            wheels: [WheelLoads::default(), WheelLoads::default()],
        };
        for (w, contacts) in loaded.into_iter().enumerate() {
            for loaded in contacts {
                let (f, m) = contact_wrench(&loaded, centre);
                for i in 0..3 {
                    out.force_n[i] += f[i];
                    out.moment_nm[i] += m[i];
                }
                out.axle_torque_nm[w] += (0..3).map(|i| a[i] * m[i]).sum::<f64>();
                out.wheels[w].contacts.push(loaded);
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::CurvingParams;
    use profile_contact::Pose;

    use crate::test_common as common;

    /// The contact model of the curving defaults with Kik-Piotrowski's normal contact, mu 0.3.
    fn kik_piotrowski_model() -> ContactModel {
        let p = CurvingParams::default();
        ContactModel {
            material: contact_fastsim::ContactMaterial::same(&p.material).unwrap(),
            fastsim: p.fastsim,
            mu: 0.3,
            min_relative_curvature_per_m: p.min_relative_curvature_per_m,
            normal: NormalContact::KIK_PIOTROWSKI,
        }
    }

    /// The outer wheel's concave flange root coming onto 60R2's gauge-corner fillet (the
    /// region where the Hertz model's contacts jump between gap minima on the way to the
    /// 18 m curve): the tram wheelset at 20 mrad yaw held 20 um below its rigid rest at
    /// 6.0 mm, moved out from 6.0 to 6.1 mm in 0.25 um steps (the right wheel's load rises
    /// from about 3 to 39 kN on the root). Continuity measure: the largest change of the
    /// right wheel's normal load between neighbouring steps against the median change (a
    /// load growing as delta^1.5 changes by at most about 3 times the median here; a jump
    /// would be far above), below 5; and the largest change of its load-weighted contact
    /// angle below 0.5 mrad (a switch between minima moves it by tens of mrad).
    #[test]
    fn root_on_fillet_scan_is_continuous() {
        let ws = common::tram_wheelset();
        let motion = Motion::free_rolling(3.0, -1.0 / 18.0, 0.34);
        let yaw = 0.02;
        let pose = |y: f64| Pose {
            lateral_m: y,
            yaw_rad: yaw,
        };
        let rest = ws.contacts(&pose(0.006), &motion).unwrap();
        let model = kik_piotrowski_model();
        let rows: Vec<[f64; 2]> = (0..=400)
            .map(|i| {
                let pl = Placement {
                    pose: pose(0.006 + i as f64 * 2.5e-7),
                    roll_rad: rest.roll_rad,
                    axle_z_m: rest.axle_z_m + 2e-5,
                };
                let w = &model
                    .wheelset_loads(&ws, &pl, &motion, "test")
                    .unwrap()
                    .wheels[1];
                let n = w.normal_load_n();
                let moment: f64 = w
                    .contacts
                    .iter()
                    .map(|c| c.normal_force_n * c.contact.contact_angle_rad)
                    .sum();
                [n, moment / n]
            })
            .collect();
        assert!(
            rows[0][0] > 1e3 && rows[400][0] > 3e4,
            "{:?}",
            [rows[0], rows[400]]
        );
        let steps =
            |j: usize| -> Vec<f64> { rows.windows(2).map(|w| (w[1][j] - w[0][j]).abs()).collect() };
        let mut load = steps(0);
        let largest = load.iter().copied().fold(0.0, f64::max);
        load.sort_by(f64::total_cmp);
        assert!(
            largest < 5.0 * load[load.len() / 2],
            "{largest} {}",
            load[load.len() / 2]
        );
        let angle = steps(1).into_iter().fold(0.0, f64::max);
        assert!(angle < 5e-4, "{angle}");
    }
    /// The leading wheelset where the default tram bogie's continuation to the 18 m curve
    /// stopped (22 % of the curve, issue 19: 6.18 mm out, 19.3 mrad yaw), moved out by
    /// 20 um in 0.1 um steps from 6.1364 mm, across the point where the inner wheel's
    /// flange back comes onto the guard (a run of overlap appearing; at 6.1464 mm on the
    /// adaptive locus, 31 um earlier than on the samples alone). Continuity measure: the
    /// largest change of the wheelset's lateral force between neighbouring steps against
    /// the median change, below 20 (the flange back's contact adds its stiffness, measured
    /// 3.0 times the median step; the interpolant's overshoot made it appear with 21 kN:
    /// 744 times).
    #[test]
    fn guard_onset_scan_is_continuous() {
        let ws = common::tram_wheelset();
        let s = 0.2236;
        let motion = Motion {
            speed_m_s: 3.0,
            curvature_per_m: -s / 18.0,
            spin_rate_rad_s: [3.0 * (1.0 - 0.007145) / 0.34; 2],
        };
        let model = kik_piotrowski_model();
        let scan: Vec<(f64, bool)> = (0..=200)
            .map(|i| {
                let pl = Placement {
                    pose: Pose {
                        lateral_m: 6.1364e-3 + i as f64 * 1e-7,
                        yaw_rad: 0.019275,
                    },
                    roll_rad: -0.0013021,
                    axle_z_m: -0.3411815,
                };
                let l = model.wheelset_loads(&ws, &pl, &motion, "test").unwrap();
                let on_guard = l.wheels[0]
                    .contacts
                    .iter()
                    .any(|c| c.contact.kind == ContactKind::FlangeBack);
                (l.force_n[1], on_guard)
            })
            .collect();
        assert!(!scan[0].1 && scan[200].1, "the scan misses the onset");
        let mut steps: Vec<f64> = scan.windows(2).map(|w| (w[1].0 - w[0].0).abs()).collect();
        let largest = steps.iter().copied().fold(0.0, f64::max);
        steps.sort_by(f64::total_cmp);
        let median = steps[steps.len() / 2];
        assert!(
            largest < 20.0 * median,
            "{largest} against the median {median}"
        );
    }
}
