//! Plot-space geometry: clipping polylines to the plot frame, and thinning long sampled
//! signals without changing what they look like.
//!
//! plotters draws paths wherever their coordinates fall, also over the axes, so every curve
//! is clipped to the frame first (Liang-Barsky parametric clipping: Y.-D. Liang and B. A.
//! Barsky, "A new concept and method for line clipping", ACM Transactions on Graphics 3(1),
//! 1-22, 1984). A signal with many more samples than pixel columns is reduced to the first,
//! lowest, highest and last sample of each column ("min-max decimation"), which keeps every
//! peak and the envelope exactly while keeping SVG files small.

/// An axis-aligned rectangle in plot space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    /// Left edge.
    pub x0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y0: f64,
    /// Top edge.
    pub y1: f64,
}

impl Rect {
    /// Whether `p` is inside (edges included, with a relative tolerance of 1e-9).
    pub(crate) fn contains(&self, p: (f64, f64)) -> bool {
        let tx = 1e-9 * (self.x1 - self.x0);
        let ty = 1e-9 * (self.y1 - self.y0);
        p.0 >= self.x0 - tx && p.0 <= self.x1 + tx && p.1 >= self.y0 - ty && p.1 <= self.y1 + ty
    }
}

/// The part of the segment `a`-`b` inside `r` (Liang-Barsky), if any.
pub(crate) fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    r: &Rect,
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    // p t <= q for the four edges: left, right, bottom, top.
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    Some((
        if t0 > 0.0 { at(t0) } else { a },
        if t1 < 1.0 { at(t1) } else { b },
    ))
}

/// The pieces of a polyline inside `r`, each a polyline of at least two points (a single
/// point inside is kept as a one-point piece so that a lone sample is not lost).
pub(crate) fn clip_polyline(points: &[(f64, f64)], r: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    if let [only] = points {
        if r.contains(*only) {
            pieces.push(vec![*only]);
        }
        return pieces;
    }
    let mut current: Vec<(f64, f64)> = Vec::new();
    for w in points.windows(2) {
        match clip_segment(w[0], w[1], r) {
            Some((p, q)) => {
                if current.last() != Some(&p) {
                    if current.len() > 1 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(p);
                }
                current.push(q);
            }
            None => {
                if current.len() > 1 {
                    pieces.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        pieces.push(current);
    }
    pieces
}

/// Min-max decimation of a polyline whose x never decreases, onto `columns` equal columns
/// of `[x0, x1]`: per column the first, lowest, highest and last sample, in their order.
/// Polylines with at most `4 * columns` points are returned unchanged.
pub(crate) fn decimate_min_max(
    points: &[(f64, f64)],
    x0: f64,
    x1: f64,
    columns: usize,
) -> Vec<(f64, f64)> {
    if points.len() <= 4 * columns || columns == 0 || x1 <= x0 {
        return points.to_vec();
    }
    let column = |x: f64| (((x - x0) / (x1 - x0)) * columns as f64).floor() as i64;
    let mut out = Vec::with_capacity(4 * columns + 2);
    let mut start = 0;
    while start < points.len() {
        let c = column(points[start].0);
        let mut end = start + 1;
        while end < points.len() && column(points[end].0) == c {
            end += 1;
        }
        let bucket = &points[start..end];
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in bucket.iter().enumerate() {
            if p.1 < bucket[lo].1 {
                lo = i;
            }
            if p.1 > bucket[hi].1 {
                hi = i;
            }
        }
        let mut keep = [0, lo, hi, bucket.len() - 1];
        keep.sort_unstable();
        for (k, &i) in keep.iter().enumerate() {
            if k == 0 || i != keep[k - 1] {
                out.push(bucket[i]);
            }
        }
        start = end;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (64-bit LCG, Knuth's MMIX constants) for test data.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    const R: Rect = Rect {
        x0: -1.0,
        x1: 2.0,
        y0: -0.5,
        y1: 1.5,
    };

    #[test]
    fn clipping_agrees_with_dense_sampling() {
        // Second method: sample each segment at 2001 points; every sample inside the frame
        // must lie on the clipped part and every sample outside must not. The clipped part's
        // parameter interval is exact, so a sample can only be misjudged within one sample
        // spacing (1/2000) of its ends: samples that close to an end are not judged.
        let mut g = Lcg(7);
        for _ in 0..2000 {
            let a = (g.next() * 6.0 - 2.5, g.next() * 4.0 - 1.5);
            let b = (g.next() * 6.0 - 2.5, g.next() * 4.0 - 1.5);
            let clipped = clip_segment(a, b, &R);
            let len2 = (b.0 - a.0).powi(2) + (b.1 - a.1).powi(2);
            let param =
                |p: (f64, f64)| ((p.0 - a.0) * (b.0 - a.0) + (p.1 - a.1) * (b.1 - a.1)) / len2;
            let n = 2000;
            for k in 0..=n {
                let t = k as f64 / n as f64;
                let p = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                let inside = R.contains(p);
                match clipped {
                    Some((p0, p1)) => {
                        assert!(R.contains(p0) && R.contains(p1));
                        let (t0, t1) = (param(p0), param(p1));
                        if (t - t0).abs() < 1.0 / n as f64 || (t - t1).abs() < 1.0 / n as f64 {
                            continue;
                        }
                        assert_eq!(
                            inside,
                            t > t0 && t < t1,
                            "{a:?}-{b:?} t = {t}, clipped {t0}..{t1}"
                        );
                    }
                    None => assert!(!inside, "{a:?}-{b:?} rejected but {p:?} is inside"),
                }
            }
        }
    }

    #[test]
    fn polyline_pieces_split_where_the_curve_leaves() {
        // A zig-zag leaving through the top twice: three pieces, joined where it stays in.
        let pts = [
            (0.0, 0.0),
            (0.5, 1.0),
            (0.7, 2.0),
            (0.9, 1.0),
            (1.1, 2.5),
            (1.3, 1.0),
            (1.5, 0.0),
        ];
        let pieces = clip_polyline(&pts, &R);
        assert_eq!(pieces.len(), 3, "{pieces:?}");
        assert_eq!(pieces[0][0], (0.0, 0.0));
        assert_eq!(pieces[0][1], (0.5, 1.0));
        assert!((pieces[0][2].1 - 1.5).abs() < 1e-12);
        assert_eq!(*pieces[2].last().unwrap(), (1.5, 0.0));
        assert_eq!(pieces[2].len(), 3);
        for p in pieces.iter().flatten() {
            assert!(R.contains(*p));
        }
        assert_eq!(clip_polyline(&[(0.0, 0.0)], &R), vec![vec![(0.0, 0.0)]]);
        assert!(clip_polyline(&[(5.0, 0.0)], &R).is_empty());
    }

    #[test]
    fn decimation_keeps_every_column_extreme() {
        let mut g = Lcg(3);
        let mut y = 0.0;
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                y += g.next() - 0.5;
                (i as f64 * 1e-4, y)
            })
            .collect();
        let (x0, x1, cols) = (0.0, 10.0, 800);
        let d = decimate_min_max(&pts, x0, x1, cols);
        assert!(d.len() <= 4 * cols, "{}", d.len());
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
        // Per column: the same minimum and maximum as the full signal.
        let col = |x: f64| ((x - x0) / (x1 - x0) * cols as f64).floor() as usize;
        let extremes = |p: &[(f64, f64)]| {
            let mut e = vec![(f64::INFINITY, f64::NEG_INFINITY); cols + 1];
            for q in p {
                let c = &mut e[col(q.0)];
                c.0 = c.0.min(q.1);
                c.1 = c.1.max(q.1);
            }
            e
        };
        assert_eq!(extremes(&d), extremes(&pts));
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0), "order kept");
        // Short signals pass through untouched.
        assert_eq!(
            decimate_min_max(&pts[..100], x0, x1, cols),
            pts[..100].to_vec()
        );
    }
}
