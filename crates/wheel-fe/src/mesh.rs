//! Structured multi-block mesher for the cross-section: quadratic 9-node quadrilaterals.
//!
//! The section is given as straight-sided convex quadrilateral **blocks** in the (r, z)
//! half-plane (r ≥ 0 radius, z along the wheel axis), each belonging to a named region. Every
//! block is mapped bilinearly onto the unit square and cut into m × k elements (transfinite
//! or "mapped" meshing, e.g. Zienkiewicz, Taylor & Zhu, The Finite Element Method: Its Basis
//! and Fundamentals, 7th ed., §9.2 and §16). Opposite edges of a block get the same number
//! of divisions, and so do edges shared by two blocks; the divisions of each such class of
//! edges is `max(min_divisions, ceil(longest edge / element_size))`, so that a thin part
//! (rubber layer, web) always has at least `min_divisions` (default 2) elements through its
//! thickness. Blocks must meet along whole edges (no T-junctions); this is checked.

use std::collections::HashMap;

use crate::error::{Result, WheelFeError};
use crate::material::Material;

/// A straight-sided convex quadrilateral of the section, corners (r, z) in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// Index into the region list.
    pub region: usize,
    /// Corners (r, z) in m, in either orientation.
    pub corners: [[f64; 2]; 4],
}

/// A named region (tyre, rubber, centre, hub, ...) with its material.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// Name used in files and figures.
    pub name: String,
    /// Material of the region.
    pub material: Material,
}

/// Mesh size control.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshParams {
    /// Target element edge length (m).
    pub element_size: f64,
    /// Minimum number of elements along any block edge (≥ 1; default 2, which puts at
    /// least two elements through every thin part).
    pub min_divisions: usize,
}

impl Default for MeshParams {
    fn default() -> Self {
        Self {
            element_size: 0.008,
            min_divisions: 2,
        }
    }
}

/// A 9-node quadrilateral. Local node order: corners (−1,−1), (1,−1), (1,1), (−1,1),
/// mid-sides (0,−1), (1,0), (0,1), (−1,0), centre (0,0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Element {
    /// Global node indices.
    pub nodes: [usize; 9],
    /// Region index.
    pub region: usize,
}

/// The mesh of a section.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Node coordinates (r, z) in m.
    pub nodes: Vec<[f64; 2]>,
    /// Elements.
    pub elements: Vec<Element>,
    /// Regions (names and materials), indexed by `Element::region`.
    pub regions: Vec<Region>,
    /// Boundary edges as (end, middle, end) node triples, each on exactly one element.
    pub boundary_edges: Vec<[usize; 3]>,
}

/// Local (a, b) grid position (0, 1, 2 along ξ and η) of the 9 local nodes.
pub(crate) const LOCAL_GRID: [(usize, usize); 9] = [
    (0, 0),
    (2, 0),
    (2, 2),
    (0, 2),
    (1, 0),
    (2, 1),
    (1, 2),
    (0, 1),
    (1, 1),
];

/// Local node triples of the four element edges (end, middle, end).
pub(crate) const LOCAL_EDGES: [[usize; 3]; 4] = [[0, 4, 1], [1, 5, 2], [2, 6, 3], [3, 7, 0]];

struct UnionFind(Vec<usize>);
impl UnionFind {
    fn find(&mut self, i: usize) -> usize {
        let mut r = i;
        while self.0[r] != r {
            r = self.0[r];
        }
        let mut j = i;
        while self.0[j] != r {
            let next = self.0[j];
            self.0[j] = r;
            j = next;
        }
        r
    }
    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.0[ra] = rb;
        }
    }
}

/// Merges coincident points within a tolerance (spatial hash, 3 × 3 neighbour cells).
struct PointSet {
    tol: f64,
    points: Vec<[f64; 2]>,
    cells: HashMap<(i64, i64), Vec<usize>>,
}
impl PointSet {
    fn new(tol: f64) -> Self {
        Self {
            tol,
            points: Vec::new(),
            cells: HashMap::new(),
        }
    }
    fn cell(&self, p: [f64; 2]) -> (i64, i64) {
        (
            (p[0] / self.tol).floor() as i64,
            (p[1] / self.tol).floor() as i64,
        )
    }
    fn insert(&mut self, p: [f64; 2]) -> usize {
        let (ci, cj) = self.cell(p);
        for di in -1..=1 {
            for dj in -1..=1 {
                if let Some(list) = self.cells.get(&(ci + di, cj + dj)) {
                    for &k in list {
                        let q = self.points[k];
                        if (q[0] - p[0]).abs() <= self.tol && (q[1] - p[1]).abs() <= self.tol {
                            return k;
                        }
                    }
                }
            }
        }
        let k = self.points.len();
        self.points.push(p);
        self.cells.entry((ci, cj)).or_default().push(k);
        k
    }
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Bilinear map of a block at (ξ, η) ∈ [−1, 1]².
fn bilinear(c: &[[f64; 2]; 4], xi: f64, eta: f64) -> [f64; 2] {
    let n = [
        0.25 * (1.0 - xi) * (1.0 - eta),
        0.25 * (1.0 + xi) * (1.0 - eta),
        0.25 * (1.0 + xi) * (1.0 + eta),
        0.25 * (1.0 - xi) * (1.0 + eta),
    ];
    let mut p = [0.0; 2];
    for i in 0..4 {
        p[0] += n[i] * c[i][0];
        p[1] += n[i] * c[i][1];
    }
    p
}

/// Most elements of a mesh: 20 000 nine-node elements are ~80 000 nodes, 240 000 DOFs per
/// harmonic, a few GB for the factorisation; a wheel section needs a few hundred (0.5 mm
/// elements already resolve the 5 kHz modes of a 680 mm wheel many times over).
pub const MAX_ELEMENTS: usize = 20_000;

/// Refuses two blocks whose interiors overlap (a duplicated block doubles mass and stiffness;
/// a partial overlap leaves a body with its own modes). Convex quadrilaterals are disjoint
/// up to touching iff an edge normal of one of them separates them (separating axis
/// theorem, Gottschalk, Lin & Manocha, SIGGRAPH 1996); `gap` is the touching tolerance.
fn overlap_check(
    oriented: &[[[f64; 2]; 4]],
    blocks: &[Block],
    regions: &[Region],
    gap: f64,
) -> Result<()> {
    let separated = |a: &[[f64; 2]; 4], b: &[[f64; 2]; 4]| {
        [a, b].iter().any(|poly| {
            (0..4).any(|e| {
                let (p, q) = (poly[e], poly[(e + 1) % 4]);
                let len = dist(p, q);
                let n = [(q[1] - p[1]) / len, -(q[0] - p[0]) / len];
                let proj = |c: &[[f64; 2]; 4]| {
                    c.iter()
                        .map(|v| v[0] * n[0] + v[1] * n[1])
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                            (lo.min(x), hi.max(x))
                        })
                };
                let ((alo, ahi), (blo, bhi)) = (proj(a), proj(b));
                ahi <= blo + gap || bhi <= alo + gap
            })
        })
    };
    for i in 0..oriented.len() {
        for j in i + 1..oriented.len() {
            if !separated(&oriented[i], &oriented[j]) {
                return Err(WheelFeError::Mesh {
                    message: format!(
                        "blocks {i} (region `{}`) and {j} (region `{}`) overlap: blocks may only meet along whole edges",
                        regions[blocks[i].region].name, regions[blocks[j].region].name
                    ),
                });
            }
        }
    }
    Ok(())
}

/// Mesh the blocks. `regions` are stored in the mesh as given.
pub fn mesh_blocks(blocks: &[Block], regions: &[Region], params: &MeshParams) -> Result<Mesh> {
    if blocks.is_empty() {
        return Err(WheelFeError::Mesh {
            message: "the section has no blocks".into(),
        });
    }
    if !(params.element_size.is_finite() && params.element_size > 0.0) {
        return Err(WheelFeError::OutOfRange {
            field: "mesh.element_size_mm".into(),
            value: params.element_size * 1e3,
            allowed: "a finite number > 0".into(),
        });
    }
    if params.min_divisions == 0 || params.min_divisions > 1000 {
        return Err(WheelFeError::OutOfRange {
            field: "mesh.min_divisions".into(),
            value: params.min_divisions as f64,
            allowed: "an integer in [1, 1000]".into(),
        });
    }
    // Scale for tolerances: the largest coordinate extent.
    let mut scale: f64 = 0.0;
    for b in blocks {
        for c in &b.corners {
            if !(c[0].is_finite() && c[1].is_finite()) || c[0] < 0.0 {
                return Err(WheelFeError::Mesh {
                    message: format!(
                        "block corner ({} mm, {} mm): coordinates must be finite with r >= 0",
                        c[0] * 1e3,
                        c[1] * 1e3
                    ),
                });
            }
            scale = scale.max(c[0].abs()).max(c[1].abs());
        }
        if b.region >= regions.len() {
            return Err(WheelFeError::Mesh {
                message: format!("block region {} unknown", b.region),
            });
        }
    }
    let tol = 1e-9 * scale.max(1e-3);

    // Orient every block counter-clockwise in (r, z) and check convexity.
    let mut oriented: Vec<[[f64; 2]; 4]> = Vec::with_capacity(blocks.len());
    for (bi, b) in blocks.iter().enumerate() {
        let mut c = b.corners;
        let area2: f64 = (0..4)
            .map(|i| cross([0.0, 0.0], c[i], c[(i + 1) % 4]))
            .sum();
        if area2 < 0.0 {
            c.swap(1, 3);
        }
        for i in 0..4 {
            let turn = cross(c[i], c[(i + 1) % 4], c[(i + 2) % 4]);
            if turn <= 1e-12 * scale * scale {
                return Err(WheelFeError::Mesh {
                    message: format!(
                        "block {bi} (region `{}`) is degenerate or not convex at corner ({:.3} mm, {:.3} mm)",
                        regions[b.region].name,
                        c[(i + 1) % 4][0] * 1e3,
                        c[(i + 1) % 4][1] * 1e3
                    ),
                });
            }
        }
        oriented.push(c);
    }

    overlap_check(&oriented, blocks, regions, 1e3 * tol)?;

    // Corner points and edge classes.
    let mut corners = PointSet::new(tol);
    let corner_ids: Vec<[usize; 4]> = oriented
        .iter()
        .map(|c| {
            [
                corners.insert(c[0]),
                corners.insert(c[1]),
                corners.insert(c[2]),
                corners.insert(c[3]),
            ]
        })
        .collect();
    // T-junction check: no corner strictly inside another block's edge.
    for (bi, ids) in corner_ids.iter().enumerate() {
        for e in 0..4 {
            let (a, b) = (ids[e], ids[(e + 1) % 4]);
            let (pa, pb) = (corners.points[a], corners.points[b]);
            let len = dist(pa, pb);
            for (k, &p) in corners.points.iter().enumerate() {
                if k == a || k == b {
                    continue;
                }
                let t = ((p[0] - pa[0]) * (pb[0] - pa[0]) + (p[1] - pa[1]) * (pb[1] - pa[1]))
                    / (len * len);
                let off = cross(pa, pb, p).abs() / len;
                if t > 0.0 && t < 1.0 && off <= 1e3 * tol {
                    return Err(WheelFeError::Mesh {
                        message: format!(
                            "corner ({:.3} mm, {:.3} mm) lies inside an edge of block {bi} (region `{}`): blocks must meet along whole edges",
                            p[0] * 1e3,
                            p[1] * 1e3,
                            regions[blocks[bi].region].name
                        ),
                    });
                }
            }
        }
    }
    let n_edges = 4 * blocks.len();
    let mut uf = UnionFind((0..n_edges).collect());
    let mut by_key: HashMap<(usize, usize), usize> = HashMap::new();
    for (bi, ids) in corner_ids.iter().enumerate() {
        uf.union(4 * bi, 4 * bi + 2);
        uf.union(4 * bi + 1, 4 * bi + 3);
        for e in 0..4 {
            let (a, b) = (ids[e], ids[(e + 1) % 4]);
            let key = (a.min(b), a.max(b));
            match by_key.get(&key) {
                Some(&other) => uf.union(other, 4 * bi + e),
                None => {
                    by_key.insert(key, 4 * bi + e);
                }
            }
        }
    }
    let mut divisions: HashMap<usize, usize> = HashMap::new();
    for (bi, c) in oriented.iter().enumerate() {
        for e in 0..4 {
            let len = dist(c[e], c[(e + 1) % 4]);
            let d = ((len / params.element_size).ceil() as usize).max(params.min_divisions);
            let root = uf.find(4 * bi + e);
            let entry = divisions.entry(root).or_insert(0);
            *entry = (*entry).max(d);
        }
    }

    let element_count: usize = (0..oriented.len())
        .map(|bi| divisions[&uf.find(4 * bi)].saturating_mul(divisions[&uf.find(4 * bi + 1)]))
        .fold(0, usize::saturating_add);
    if element_count > MAX_ELEMENTS {
        return Err(WheelFeError::OutOfRange {
            field: "mesh.element_size_mm".into(),
            value: params.element_size * 1e3,
            allowed: format!(
                "a size giving at most {MAX_ELEMENTS} elements (this one gives {element_count})"
            ),
        });
    }

    // Nodes and elements.
    let mut nodes = PointSet::new(tol);
    let mut elements = Vec::new();
    for (bi, c) in oriented.iter().enumerate() {
        let m = divisions[&uf.find(4 * bi)];
        let k = divisions[&uf.find(4 * bi + 1)];
        let (ni, nj) = (2 * m + 1, 2 * k + 1);
        let mut grid = vec![0usize; ni * nj];
        for j in 0..nj {
            for i in 0..ni {
                let xi = -1.0 + 2.0 * i as f64 / (ni - 1) as f64;
                let eta = -1.0 + 2.0 * j as f64 / (nj - 1) as f64;
                grid[j * ni + i] = nodes.insert(bilinear(c, xi, eta));
            }
        }
        for ej in 0..k {
            for ei in 0..m {
                let mut en = [0usize; 9];
                for (l, &(a, b)) in LOCAL_GRID.iter().enumerate() {
                    en[l] = grid[(2 * ej + b) * ni + 2 * ei + a];
                }
                elements.push(Element {
                    nodes: en,
                    region: blocks[bi].region,
                });
            }
        }
    }

    // Boundary edges: element edges used once.
    let mut edge_count: HashMap<(usize, usize), (usize, [usize; 3])> = HashMap::new();
    for el in &elements {
        for le in LOCAL_EDGES {
            let tri = [el.nodes[le[0]], el.nodes[le[1]], el.nodes[le[2]]];
            let key = (tri[0].min(tri[2]), tri[0].max(tri[2]));
            edge_count
                .entry(key)
                .and_modify(|e| e.0 += 1)
                .or_insert((1, tri));
        }
    }
    let mut boundary_edges: Vec<[usize; 3]> = edge_count
        .into_values()
        .filter(|(n, _)| *n == 1)
        .map(|(_, t)| t)
        .collect();
    boundary_edges.sort_unstable();

    Ok(Mesh {
        nodes: nodes.points,
        elements,
        regions: regions.to_vec(),
        boundary_edges,
    })
}

impl Mesh {
    /// Smallest radius of the mesh (m): the hub bore, or 0 for a solid disc.
    pub fn min_radius(&self) -> f64 {
        self.nodes
            .iter()
            .map(|p| p[0])
            .fold(f64::INFINITY, f64::min)
    }

    /// Tolerance for geometric comparisons (m).
    pub(crate) fn tolerance(&self) -> f64 {
        let scale = self
            .nodes
            .iter()
            .map(|p| p[0].abs().max(p[1].abs()))
            .fold(1e-3, f64::max);
        1e-9 * scale
    }

    /// Boundary edges lying on the bore r = min radius (empty for a solid disc).
    pub fn bore_edges(&self) -> Vec<[usize; 3]> {
        let r0 = self.min_radius();
        let tol = self.tolerance() * 1e3;
        if r0 <= tol {
            return Vec::new();
        }
        self.boundary_edges
            .iter()
            .copied()
            .filter(|e| e.iter().all(|&n| (self.nodes[n][0] - r0).abs() <= tol))
            .collect()
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }
}
