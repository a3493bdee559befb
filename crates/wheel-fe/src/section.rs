//! The cross-section input: file format `squeal-wheel-section/1` and its validated form.
//!
//! Lengths in the file are in mm (`_mm`), moduli in Pa, densities in kg/m³, angles in
//! degrees, frequencies in Hz; they are converted to SI once, here. Unknown keys are errors
//! reported with their JSON path.
//!
//! ```json
//! { "schema": "squeal-wheel-section/1", "name": "...", "source": "...",
//!   "materials": { "steel": { "young_pa": 2.1e11, "poisson": 0.3, "density_kg_m3": 7850 },
//!                  "rubber": { "shear_modulus_pa": 4e6, "poisson": 0.49,
//!                              "density_kg_m3": 1200, "loss_factor": 0.25 } },
//!   "geometry": { "kind": "resilient_wheel",
//!                 "region_materials": { "tyre": "steel", "rubber": "rubber", "centre": "steel", "hub": "steel" },
//!                 "rolling_radius_mm": 340, ... },
//!   "hub": { "support": "clamped" },
//!   "contact_point": { "r_mm": 340, "z_mm": 58, "axial_sign": 1 },
//!   "mesh": { "element_size_mm": 8, "min_divisions": 2 },
//!   "solve": { "max_hz": 5000, "max_nodal_diameters": 12 },
//!   "damping": { "rule": "loss_factor", "floor": 1e-4 } }
//! ```
//!
//! `geometry` may instead be `{ "kind": "blocks", "regions": [ { "name": "tyre",
//! "material": "steel", "blocks_mm": [ [[r, z], [r, z], [r, z], [r, z]], ... ] } ] }`: each
//! region a list of convex quadrilaterals (r, z) in mm, meeting along whole edges.
//! `hub.support` is `clamped`, `free` or `elastic` (with `radial_pa_per_m`,
//! `circumferential_pa_per_m`, `axial_pa_per_m`: a Winkler foundation on the bore surface;
//! a rigid bore translated by δ along the axle feels 2π r_b L k_z δ).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::assembly::HubSupport;
use crate::damping::DampingRule;
use crate::error::{Result, WheelFeError, check_positive, check_range};
use crate::material::MaterialSpec;
use crate::mesh::{Block, MeshParams, Region};
use crate::parametric::{REGION_NAMES, ResilientWheelDims};

/// The value of the `schema` key of a section file.
pub const SECTION_SCHEMA: &str = "squeal-wheel-section/1";

/// One region given by blocks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionSpec {
    /// Region name.
    pub name: String,
    /// Material name (a key of `materials`).
    pub material: String,
    /// Convex quadrilaterals, corners (r, z) in mm.
    pub blocks_mm: Vec<[[f64; 2]; 4]>,
}

/// The geometry of the section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum GeometrySpec {
    /// Regions made of quadrilateral blocks.
    Blocks {
        /// The regions.
        regions: Vec<RegionSpec>,
    },
    /// A resilient tram wheel from its usual dimensions.
    ResilientWheel(ResilientWheelDims),
}

/// The error inside `geometry`, with its path there. Serde reports an error inside an
/// internally tagged enum at the enum itself (it buffers the object before choosing the
/// variant by `kind`), so the variant's content is read again on its own to name the key.
fn geometry_error(text: &str) -> Option<(String, String)> {
    let file: serde_json::Value = serde_json::from_str(text).ok()?;
    let mut g = file.get("geometry")?.as_object()?.clone();
    let kind = g.remove("kind")?;
    let (prefix, e) = match kind.as_str()? {
        "resilient_wheel" => (
            "geometry",
            serde_path_to_error::deserialize::<_, ResilientWheelDims>(serde_json::Value::Object(g))
                .err()?,
        ),
        "blocks" => (
            "geometry.regions",
            serde_path_to_error::deserialize::<_, Vec<RegionSpec>>(g.remove("regions")?).err()?,
        ),
        _ => return None,
    };
    let path = match e.path().to_string().as_str() {
        "." => prefix.to_owned(),
        p if p.starts_with('[') => format!("{prefix}{p}"),
        p => format!("{prefix}.{p}"),
    };
    Some((path, e.inner().to_string()))
}

/// Support of the hub bore.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "support", rename_all = "snake_case", deny_unknown_fields)]
pub enum HubSpec {
    /// All bore nodes fixed.
    Clamped,
    /// No support (free wheel).
    Free,
    /// Winkler foundation on the bore surface.
    Elastic {
        /// Radial modulus k_r (Pa/m = N/m per m² of bore surface).
        radial_pa_per_m: f64,
        /// Circumferential modulus k_θ (Pa/m).
        circumferential_pa_per_m: f64,
        /// Axial modulus k_z (Pa/m).
        axial_pa_per_m: f64,
    },
}

/// The nominal contact point in the section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactPointSpec {
    /// Radius (mm), on the tread.
    pub r_mm: f64,
    /// Axial position (mm).
    pub z_mm: f64,
    /// +1: the section's z axis is the wheel frame's +y; −1: −y.
    pub axial_sign: f64,
}

/// Mesh size control in the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// Target element size (mm).
    pub element_size_mm: f64,
    /// Minimum elements along any block edge (default 2).
    #[serde(default = "default_min_divisions")]
    pub min_divisions: usize,
}

fn default_min_divisions() -> usize {
    2
}

/// Solution range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolveSpec {
    /// Highest natural frequency kept (Hz).
    pub max_hz: f64,
    /// Highest circumferential harmonic n solved.
    pub max_nodal_diameters: u32,
}

/// A section file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionFile {
    /// Must be [`SECTION_SCHEMA`].
    pub schema: String,
    /// Name of the wheel.
    pub name: String,
    /// Where the data come from.
    pub source: String,
    /// Materials by name.
    pub materials: BTreeMap<String, MaterialSpec>,
    /// Geometry.
    pub geometry: GeometrySpec,
    /// Hub support.
    pub hub: HubSpec,
    /// Nominal contact point.
    pub contact_point: ContactPointSpec,
    /// Mesh control.
    pub mesh: MeshSpec,
    /// Solution range.
    pub solve: SolveSpec,
    /// Damping rule.
    pub damping: DampingRule,
}

/// A validated section in SI units, ready to mesh and solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Name of the wheel.
    pub name: String,
    /// Where the data come from.
    pub source: String,
    /// Regions with their materials.
    pub regions: Vec<Region>,
    /// Blocks (m).
    pub blocks: Vec<Block>,
    /// Hub support.
    pub hub: HubSupport,
    /// Nominal contact point (r, z) in m.
    pub contact_point: [f64; 2],
    /// +1: section z = wheel +y; −1: −y.
    pub axial_sign: f64,
    /// Mesh control (SI).
    pub mesh: MeshParams,
    /// Highest natural frequency kept (Hz).
    pub max_hz: f64,
    /// Highest harmonic solved.
    pub max_nodal_diameters: u32,
    /// Damping rule.
    pub damping: DampingRule,
}

impl SectionFile {
    /// Parse a section file; errors carry the JSON path.
    pub fn from_json_str(text: &str) -> Result<Self> {
        let de = &mut serde_json::Deserializer::from_str(text);
        serde_path_to_error::deserialize(de).map_err(|e| {
            let (path, message) = match geometry_error(text) {
                Some(inner) if e.path().to_string() == "geometry" => inner,
                _ => (e.path().to_string(), e.inner().to_string()),
            };
            WheelFeError::Parse { path, message }
        })
    }

    /// Validate and convert to SI.
    pub fn to_section(&self) -> Result<Section> {
        if self.schema != SECTION_SCHEMA {
            return Err(WheelFeError::Invalid {
                field: "schema".into(),
                message: format!("`{}`: expected `{SECTION_SCHEMA}`", self.schema),
            });
        }
        let material = |region: &str, name: &str, field: &str| -> Result<crate::Material> {
            let spec = self.materials.get(name).ok_or_else(|| WheelFeError::Invalid {
                field: field.to_string(),
                message: format!(
                    "region `{region}` uses material `{name}`, which is not in `materials` (have: {})",
                    self.materials.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            })?;
            spec.to_material(&format!("materials.{name}"))
        };
        let (regions, blocks) = match &self.geometry {
            GeometrySpec::Blocks { regions } => {
                let mut out_r = Vec::new();
                let mut out_b = Vec::new();
                for (i, r) in regions.iter().enumerate() {
                    let m = material(
                        &r.name,
                        &r.material,
                        &format!("geometry.regions[{i}].material"),
                    )?;
                    out_r.push(Region {
                        name: r.name.clone(),
                        material: m,
                    });
                    for b in &r.blocks_mm {
                        out_b.push(Block {
                            region: i,
                            corners: b.map(|p| [p[0] * 1e-3, p[1] * 1e-3]),
                        });
                    }
                }
                (out_r, out_b)
            }
            GeometrySpec::ResilientWheel(dims) => {
                let region_materials = &dims.region_materials;
                for key in region_materials.keys() {
                    if !REGION_NAMES.contains(&key.as_str()) {
                        return Err(WheelFeError::Invalid {
                            field: format!("geometry.region_materials.{key}"),
                            message: format!(
                                "unknown region; the regions are {}",
                                REGION_NAMES.join(", ")
                            ),
                        });
                    }
                }
                let mut out_r = Vec::new();
                for name in REGION_NAMES {
                    let field = format!("geometry.region_materials.{name}");
                    let mat_name =
                        region_materials
                            .get(name)
                            .ok_or_else(|| WheelFeError::Invalid {
                                field: field.clone(),
                                message: "missing: every region needs a material".into(),
                            })?;
                    out_r.push(Region {
                        name: name.to_string(),
                        material: material(name, mat_name, &field)?,
                    });
                }
                (out_r, dims.blocks()?)
            }
        };
        let hub = match &self.hub {
            HubSpec::Clamped => HubSupport::Clamped,
            HubSpec::Free => HubSupport::Free,
            HubSpec::Elastic {
                radial_pa_per_m,
                circumferential_pa_per_m,
                axial_pa_per_m,
            } => {
                let k = |f: &str, v: f64| check_range(&format!("hub.{f}"), v, 0.0, 1e18);
                HubSupport::Elastic {
                    moduli: [
                        k("radial_pa_per_m", *radial_pa_per_m)?,
                        k("circumferential_pa_per_m", *circumferential_pa_per_m)?,
                        k("axial_pa_per_m", *axial_pa_per_m)?,
                    ],
                }
            }
        };
        let cp = &self.contact_point;
        check_positive("contact_point.r_mm", cp.r_mm, 1e4)?;
        check_range("contact_point.z_mm", cp.z_mm, -1e4, 1e4)?;
        if (cp.axial_sign.abs() - 1.0).abs() > 0.0 || !cp.axial_sign.is_finite() {
            return Err(WheelFeError::OutOfRange {
                field: "contact_point.axial_sign".into(),
                value: cp.axial_sign,
                allowed: "+1 or -1".into(),
            });
        }
        let h = check_positive("mesh.element_size_mm", self.mesh.element_size_mm, 1e4)?;
        let max_hz = check_positive("solve.max_hz", self.solve.max_hz, 1e6)?;
        if self.solve.max_nodal_diameters > 100 {
            return Err(WheelFeError::OutOfRange {
                field: "solve.max_nodal_diameters".into(),
                value: self.solve.max_nodal_diameters as f64,
                allowed: "an integer in [0, 100]".into(),
            });
        }
        self.damping.validate()?;
        Ok(Section {
            name: self.name.clone(),
            source: self.source.clone(),
            regions,
            blocks,
            hub,
            contact_point: [cp.r_mm * 1e-3, cp.z_mm * 1e-3],
            axial_sign: cp.axial_sign,
            mesh: MeshParams {
                element_size: h * 1e-3,
                min_divisions: self.mesh.min_divisions,
            },
            max_hz,
            max_nodal_diameters: self.solve.max_nodal_diameters,
            damping: self.damping.clone(),
        })
    }
}

impl Section {
    /// Read and validate a section from JSON text.
    pub fn from_json_str(text: &str) -> Result<Self> {
        SectionFile::from_json_str(text)?.to_section()
    }
}
