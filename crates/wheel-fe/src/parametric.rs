//! The usual dimensions of a resilient tram wheel, turned into section blocks.
//!
//! Section coordinates: r radius, z along the axle from the tyre's field-side face (z = 0)
//! to the back face of the flange (z = W, the flange side). The layout, from the axle out:
//!
//! * **hub**: a ring between the bore radius and the hub radius, width `hub_width`, centred
//!   on the web;
//! * **centre**: a web of constant thickness from the hub radius to the rim, then a rim of
//!   radial depth `rim_depth` under the rubber, as wide as the tyre;
//! * **rubber**: a layer of constant thickness `rubber_thickness` between the rim and the
//!   tyre, cylindrical for `rubber_angle = 0`, otherwise V-shaped with its two halves inclined
//!   by ± `rubber_angle` to the axle (apex on the mid-plane of the tyre, pointing to the axle,
//!   as in the V-shaped rubber elements of SAB V60 / Bochum 84 type wheels);
//! * **tyre**: steel from the rubber to the tread at the rolling radius R, with a rectangular
//!   flange of height `flange_height` and thickness `flange_thickness` at z = W.
//!
//! The web is centred on the tyre mid-plane z = W/2 (the V apex). The tread is taken
//! cylindrical (the conicity of a tram profile, 1:40 or so, changes the section by a fraction
//! of a millimetre), the flange rectangular (its root radius and taper neglected).

use serde::{Deserialize, Serialize};

use crate::error::{Result, WheelFeError, check_range};
use crate::mesh::Block;

/// Dimensions of a resilient tram wheel (mm, degrees), as in a wheel drawing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResilientWheelDims {
    /// Material name of each of the regions `tyre`, `rubber`, `centre`, `hub`.
    pub region_materials: std::collections::BTreeMap<String, String>,
    /// Rolling radius R (radius of the tread at the nominal contact point), mm.
    pub rolling_radius_mm: f64,
    /// Width W of the tyre, field face to flange back, mm.
    pub tyre_width_mm: f64,
    /// Radial depth of the tyre under the tread at its side faces, mm.
    pub tyre_depth_mm: f64,
    /// Flange height above the tread, mm.
    pub flange_height_mm: f64,
    /// Flange thickness (axial), mm.
    pub flange_thickness_mm: f64,
    /// Thickness of the rubber layer, normal to the layer, mm.
    pub rubber_thickness_mm: f64,
    /// Inclination of each half of the V-shaped rubber layer to the axle, degrees
    /// (0: cylindrical layer).
    pub rubber_angle_deg: f64,
    /// Radial depth of the wheel-centre rim under the deepest point of the rubber, mm.
    pub rim_depth_mm: f64,
    /// Axial thickness of the web, mm.
    pub web_thickness_mm: f64,
    /// Outer radius of the hub (where the web starts), mm.
    pub hub_radius_mm: f64,
    /// Bore radius of the hub, mm.
    pub hub_bore_radius_mm: f64,
    /// Axial width of the hub, mm.
    pub hub_width_mm: f64,
}

/// Indices of the four regions in the order the blocks use them.
pub const REGION_NAMES: [&str; 4] = ["tyre", "rubber", "centre", "hub"];

fn err(field: &str, value: f64, allowed: String) -> WheelFeError {
    WheelFeError::OutOfRange {
        field: format!("geometry.{field}"),
        value,
        allowed,
    }
}

impl ResilientWheelDims {
    /// Check every dimension and their mutual consistency; return the blocks (m) with
    /// region indices into [`REGION_NAMES`].
    pub fn blocks(&self) -> Result<Vec<Block>> {
        // Below 0.5 mm a part of a wheel is thinner than any element can follow (and its
        // neighbours' checks would blame them instead).
        let g = |f: &str, v: f64| check_range(&format!("geometry.{f}"), v, 0.5, 5000.0);
        let rr = g("rolling_radius_mm", self.rolling_radius_mm)?;
        let w = g("tyre_width_mm", self.tyre_width_mm)?;
        let td = g("tyre_depth_mm", self.tyre_depth_mm)?;
        let fh = g("flange_height_mm", self.flange_height_mm)?;
        let ft = g("flange_thickness_mm", self.flange_thickness_mm)?;
        let rt = g("rubber_thickness_mm", self.rubber_thickness_mm)?;
        let alpha = check_range(
            "geometry.rubber_angle_deg",
            self.rubber_angle_deg,
            0.0,
            45.0,
        )?
        .to_radians();
        let rd = g("rim_depth_mm", self.rim_depth_mm)?;
        let wt = g("web_thickness_mm", self.web_thickness_mm)?;
        let rh = g("hub_radius_mm", self.hub_radius_mm)?;
        let rb = g("hub_bore_radius_mm", self.hub_bore_radius_mm)?;
        let hw = g("hub_width_mm", self.hub_width_mm)?;

        let cm = 0.5 * w;
        let wl = cm - 0.5 * wt;
        let wr = cm + 0.5 * wt;
        let c1 = w - ft;
        if wr >= c1 {
            return Err(err(
                "flange_thickness_mm",
                ft,
                format!(
                    "< (tyre_width - web_thickness)/2 = {} mm (the flange must not reach over the web)",
                    cm - 0.5 * wt
                ),
            ));
        }
        let v_depth = alpha.tan() * cm;
        if v_depth >= td {
            return Err(err(
                "rubber_angle_deg",
                self.rubber_angle_deg,
                format!(
                    "< {:.3} deg (the V of the rubber must stay inside the tyre depth)",
                    (td / cm).atan().to_degrees()
                ),
            ));
        }
        let r_ti = rr - td;
        let radial_rubber = rt / alpha.cos();
        let r_rim_in = r_ti - v_depth - radial_rubber - rd;
        if r_rim_in <= rh {
            return Err(err(
                "hub_radius_mm",
                rh,
                format!("< {r_rim_in:.3} mm (the rim's inner radius; the web needs room)"),
            ));
        }
        if rb >= rh {
            return Err(err(
                "hub_bore_radius_mm",
                rb,
                format!("< hub_radius_mm = {rh} mm"),
            ));
        }
        if hw < wt {
            return Err(err(
                "hub_width_mm",
                hw,
                format!(">= web_thickness_mm = {wt} mm"),
            ));
        }
        let f = |z: f64| alpha.tan() * (cm - (z - cm).abs());
        let bore = |z: f64| r_ti - f(z);
        let inner = |z: f64| bore(z) - radial_rubber;

        let mm = |p: [f64; 2]| [p[0] * 1e-3, p[1] * 1e-3];
        let quad = |region: usize, c: [[f64; 2]; 4]| Block {
            region,
            corners: c.map(mm),
        };
        let mut blocks = Vec::new();
        let columns = [0.0, wl, cm, wr, c1, w];
        for win in columns.windows(2) {
            let (za, zb) = (win[0], win[1]);
            blocks.push(quad(
                0,
                [[bore(za), za], [bore(zb), zb], [rr, zb], [rr, za]],
            ));
            blocks.push(quad(
                1,
                [
                    [inner(za), za],
                    [inner(zb), zb],
                    [bore(zb), zb],
                    [bore(za), za],
                ],
            ));
            blocks.push(quad(
                2,
                [
                    [r_rim_in, za],
                    [r_rim_in, zb],
                    [inner(zb), zb],
                    [inner(za), za],
                ],
            ));
        }
        blocks.push(quad(0, [[rr, c1], [rr, w], [rr + fh, w], [rr + fh, c1]]));
        for (za, zb) in [(wl, cm), (cm, wr)] {
            blocks.push(quad(
                2,
                [[rh, za], [rh, zb], [r_rim_in, zb], [r_rim_in, za]],
            ));
        }
        let (h0, h1) = (cm - 0.5 * hw, cm + 0.5 * hw);
        let mut hub_cols = vec![(wl, cm), (cm, wr)];
        if wl - h0 > 1e-9 * rr {
            hub_cols.push((h0, wl));
            hub_cols.push((wr, h1));
        }
        for (za, zb) in hub_cols {
            blocks.push(quad(3, [[rb, za], [rb, zb], [rh, zb], [rh, za]]));
        }
        Ok(blocks)
    }
}
