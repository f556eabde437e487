//! Fast exact weighted coverage: the particle weight inside a disc (eq. 18-19) from per-row
//! prefix sums over a fine grid, with exact point tests only in the cells the disc boundary
//! crosses.
//!
//! # Structure
//!
//! The particles are bucketed by a counting sort into the cells of a grid covering their
//! bounding box, row by row (row-major), and a prefix sum of weight is kept over that order.
//! The cells of one row are then contiguous in the sorted arrays, so the weight of any run of
//! cells in a row is one subtraction of two prefix sums.
//!
//! A query (a disc of centre `c` and radius `r`) visits the rows the disc spans. In each row
//! it computes, from the row's nearest and farthest `y` to `c`, the run of cells that lie
//! entirely inside the disc (added in O(1) by the prefix sums) and the run of cells that
//! meet it at all; only the particles of the cells in between, the ones the disc boundary
//! crosses, are tested one by one. The cost per query is O(rows + particles in boundary
//! cells): it does not grow with the number of particles inside the disc, which matters
//! because the particles concentrate near the target and one field of view often holds
//! most of them. Two shortcuts come first: a disc containing the particles' whole bounding
//! box returns the total weight, a disc missing it returns zero.
//!
//! The grid pitch adapts to the cloud: it is chosen so that a cell would hold about 8
//! particles if the particles filled their bounding box (so a dense cloud straddled by the
//! disc boundary costs few exact tests), but never coarser than the build radius divided by
//! `cells_per_radius` ([`DEFAULT_CELLS_PER_RADIUS`]), and the grid has at most
//! `max(4096, 4 N)` cells.
//!
//! Particles on roads lie on lines, so the cells they occupy hold far more than 8 of them.
//! Every cell with more than 64 particles therefore gets its own sub-grid (about 8
//! particles per sub-cell if they filled it, at most 32 x 32), its particles re-sorted by
//! sub-cell, and a boundary crossing such a cell runs the same row algorithm on the
//! sub-grid. What remains proportional to the particles is the thin band along the circle:
//! particles within about one (sub-)cell of it are tested one by one, so dense roads
//! crossed by the edge of the field of view stay the costly case for a 2-D grid. Road
//! particles on a few edges are better served by [`crate::SegmentCoverageIndex`], which
//! bins them along the edges (the chord of the disc with an edge has two ends, so only the
//! particles of two small bins per edge are tested); [`crate::Planner`] picks it for them.
//!
//! # Exactness
//!
//! A particle counts when `(p - c).length_squared() <= r * r`, exactly the test of
//! [`brute_force_weight_within`]. Cells are classified as "inside" only with a safety margin
//! (cell edges widened by about `1e-9` of the grid's extent, radius squared shrunk by a
//! relative `1e-12`), so every particle of an inside cell passes that test in floating
//! point too; boundary cells are tested with the same expression. The result therefore
//! equals the brute-force sum up to the order of the floating-point additions.

use glam::DVec2;

/// Default coarsest grid resolution: at least this many cells per field-of-view radius.
pub const DEFAULT_CELLS_PER_RADIUS: f64 = 16.0;

/// Cells holding more particles than this get a sub-grid (see the module docs).
const HEAVY_CELL: usize = 64;

/// Target number of particles per sub-cell of a heavy cell.
const PARTICLES_PER_SUBCELL: f64 = 8.0;

/// A sub-grid of `side x side` sub-cells over one heavy cell.
#[derive(Debug, Clone, Copy, Default)]
struct SubGrid {
    x0: f64,
    y0: f64,
    pitch: f64,
    side: usize,
    /// Index of its first entry in `sub_start`.
    first: usize,
    /// The heavy cell it covers (row-major index).
    cell: usize,
}

/// Target number of particles per cell for the density rule of the grid pitch.
const PARTICLES_PER_CELL: f64 = 8.0;

/// Pitch `h` for which a `width x height` box holds about `cells` cells of `h x h`:
/// the positive root of `(width / h + 1)(height / h + 1) = cells`. A box of zero area (all
/// particles on one axis-parallel line or one point) gets the 1-D or a unit answer.
fn pitch_for_cells(width: f64, height: f64, cells: f64) -> f64 {
    let c = cells.max(1.0);
    let area = width * height;
    let perimeter = width + height;
    if area > 0.0 {
        let u =
            (-perimeter + (perimeter * perimeter + 4.0 * area * (c - 1.0)).sqrt()) / (2.0 * area);
        if u > 0.0 { 1.0 / u } else { 2.0 * perimeter }
    } else if perimeter > 0.0 {
        if c > 1.0 {
            perimeter / (c - 1.0)
        } else {
            2.0 * perimeter
        }
    } else {
        1.0
    }
}

/// Relative slack on the squared radius used to classify cells (see the module docs).
pub(crate) const RADIUS_SLACK: f64 = 1e-12;

/// Weighted particles bucketed for fast exact disc queries (see the [module docs](self)).
///
/// Build it once per planning cycle with [`CoverageIndex::build`] (or refill one with
/// [`CoverageIndex::rebuild`] to reuse its buffers), then call
/// [`CoverageIndex::weight_within`] or [`CoverageIndex::fraction_within`] for each candidate.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::coverage_index::{CoverageIndex, brute_force_weight_within};
/// let pts: Vec<DVec2> = (0..1000).map(|i| DVec2::new((i % 37) as f64, (i / 37) as f64)).collect();
/// let w = vec![1.0; pts.len()];
/// let index = CoverageIndex::build(&pts, &w, 10.0);
/// let c = DVec2::new(15.5, 12.0);
/// assert_eq!(index.weight_within(c, 10.0), brute_force_weight_within(&pts, &w, c, 10.0));
/// ```
#[derive(Debug, Clone, Default)]
pub struct CoverageIndex {
    origin: DVec2,
    /// Bounding box and total weight of the particles held.
    bounds: CloudBounds,
    cell_m: f64,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// Margin (m) absorbing rounding in cell membership and cell edges.
    margin_m: f64,
    /// Offset of each cell's first particle in the sorted arrays; `nx * ny + 1` entries.
    cell_start: Vec<u32>,
    /// Particles sorted by cell: `[x, y, weight]` packed, so the scatter of the counting
    /// sort touches one cache line per particle.
    sorted: Vec<[f64; 3]>,
    /// Prefix sums of the sorted weights; `len + 1` entries.
    cum: Vec<f64>,
    /// Scratch: cell of each accepted particle, in input order.
    cell_of: Vec<u32>,
    /// Scratch: input index of each accepted particle.
    accepted: Vec<u32>,
    /// Scratch: next free slot of each cell during the scatter.
    cursor: Vec<u32>,
    /// Number of heavy cells before each cell (row-major); `nx * ny + 1` entries. The
    /// sub-grids of the heavy cells in `from..to` are `subgrids[heavy_before[from]..
    /// heavy_before[to]]`.
    heavy_before: Vec<u32>,
    /// Sub-grids of the heavy cells, in cell order.
    subgrids: Vec<SubGrid>,
    /// Start offsets (into `sorted`) of the sub-cells of every sub-grid, `side^2 + 1` each.
    sub_start: Vec<u32>,
    /// Scratch for sorting a heavy cell.
    scratch_sorted: Vec<[f64; 3]>,
    scratch_ids: Vec<u32>,
    scratch_counts: Vec<u32>,
    total_weight: f64,
}

/// Whether a particle takes part in coverage: finite position and finite positive weight.
/// (`x - x` is `0` exactly for finite `x` and NaN otherwise: fewer instructions than
/// `is_finite`, which matters in the passes over every particle.)
#[inline]
#[allow(clippy::eq_op)] // `x - x` is the point: 0 for finite x, NaN otherwise.
pub(crate) fn usable(p: DVec2, w: f64) -> bool {
    ((p.x - p.x) + (p.y - p.y) == 0.0) & (w > 0.0) & (w < f64::INFINITY)
}

/// One disc query: centre, squared radius and its classification bounds.
struct Query {
    cx: f64,
    cy: f64,
    r2: f64,
    r2_in: f64,
    r2_out: f64,
}

/// Nearest and farthest distance from `v` to the interval `[lo, hi]`.
#[inline]
fn interval_distances(v: f64, lo: f64, hi: f64) -> (f64, f64) {
    let near = if v < lo {
        lo - v
    } else if v > hi {
        v - hi
    } else {
        0.0
    };
    (near, (v - lo).max(hi - v))
}

/// `x.floor()` without the libm call that baseline x86-64 makes of it (no SSE4.1 rounding
/// instruction): exact for `|x| < 2^63`, saturating beyond (the callers clamp the result to
/// the grid anyway), NaN for NaN.
#[inline]
pub(crate) fn floor_fast(x: f64) -> f64 {
    let t = x as i64 as f64;
    if x.is_nan() {
        x
    } else if t > x {
        t - 1.0
    } else {
        t
    }
}

/// `x.ceil()` in the manner of [`floor_fast`].
#[inline]
pub(crate) fn ceil_fast(x: f64) -> f64 {
    -floor_fast(-x)
}

/// The cells of one grid row against a disc: columns `lo..=hi` may meet it, and among them
/// `inner = Some((a, b))` lie entirely inside it.
struct RowRuns {
    lo: usize,
    hi: usize,
    inner: Option<(usize, usize)>,
}

/// Classifies the cells of a row band `[y_lo, y_hi]` (already widened by the margin `e`) of
/// a grid whose `cols` columns start at `x0` with pitch `1 / inv`, from the band's nearest
/// and farthest distance to the centre; `None` when the disc misses the row. Cells count as
/// inside only with their x-range widened by `e` and against `r2_in`, as meeting the disc
/// with `hw_out` widened by `e` and against `r2_out` (see the module docs on exactness).
#[inline]
fn row_runs(
    q: &Query,
    e: f64,
    y_lo: f64,
    y_hi: f64,
    x0: f64,
    inv: f64,
    cols: f64,
) -> Option<RowRuns> {
    let (dy_near, dy_far) = interval_distances(q.cy, y_lo, y_hi);
    let dy_near2 = dy_near * dy_near;
    if dy_near2 > q.r2_out {
        return None;
    }
    let hw_out = (q.r2_out - dy_near2).sqrt() + e;
    let col_lo = floor_fast((q.cx - hw_out - x0) * inv);
    let col_hi = floor_fast((q.cx + hw_out - x0) * inv);
    if col_hi < 0.0 || col_lo >= cols {
        return None;
    }
    let lo = col_lo.max(0.0) as usize;
    let hi = col_hi.min(cols - 1.0) as usize;
    let dy_far2 = dy_far * dy_far;
    let mut inner = None;
    if dy_far2 < q.r2_in {
        let hw_in = (q.r2_in - dy_far2).sqrt();
        // Cells whose widened x-range lies inside [cx - hw_in, cx + hw_in].
        let a = ceil_fast((q.cx - hw_in + e - x0) * inv).max(lo as f64);
        let b = (floor_fast((q.cx + hw_in - e - x0) * inv) - 1.0).min(hi as f64);
        if a <= b {
            inner = Some((a as usize, b as usize));
        }
    }
    Some(RowRuns { lo, hi, inner })
}

/// Sum of the weights `w` of the packed particles `[x, y, w]` with
/// `(x - cx)^2 + (y - cy)^2 <= r2`: the test of [`brute_force_weight_within`], written out.
#[inline]
pub(crate) fn exact_sum(particles: &[[f64; 3]], cx: f64, cy: f64, r2: f64) -> f64 {
    let mut s = 0.0;
    for &[x, y, w] in particles {
        let dx = x - cx;
        let dy = y - cy;
        if dx * dx + dy * dy <= r2 {
            s += w;
        }
    }
    s
}

/// Sum of the weights of the particles with `(p - c).length_squared() <= r * r`, by testing
/// every particle (the N x M reference for [`CoverageIndex`]).
///
/// Particles with a non-finite coordinate or a weight that is not finite and positive are
/// ignored, as in the index. A NaN or negative radius gives `0`.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::coverage_index::brute_force_weight_within;
/// let pts = [DVec2::ZERO, DVec2::new(3.0, 4.0), DVec2::new(6.0, 0.0)];
/// assert_eq!(brute_force_weight_within(&pts, &[1.0, 2.0, 4.0], DVec2::ZERO, 5.0), 3.0);
/// ```
pub fn brute_force_weight_within(
    positions: &[DVec2],
    weights: &[f64],
    center: DVec2,
    radius_m: f64,
) -> f64 {
    if radius_m.is_nan() || radius_m < 0.0 {
        return 0.0;
    }
    let r2 = radius_m * radius_m;
    positions
        .iter()
        .zip(weights)
        .filter(|&(&p, &w)| usable(p, w) && (p - center).length_squared() <= r2)
        .map(|(_, &w)| w)
        .sum()
}

/// Bounding box and total weight of the usable particles (finite position, finite positive
/// weight). Answers, without an index, the disc queries whose disc contains the whole box
/// (the total weight) or misses it (zero), with the same exactness as [`CoverageIndex`].
/// [`crate::Planner`] uses it to skip building the index when every candidate's field of
/// view holds all particles or none, the usual case while the target is tracked.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::coverage_index::CloudBounds;
/// let pts = [DVec2::ZERO, DVec2::new(2.0, 1.0)];
/// let b = CloudBounds::of(&pts, &[0.5, 0.5]);
/// assert_eq!(b.trivial_weight(DVec2::new(1.0, 0.5), 10.0), Some(1.0));
/// assert_eq!(b.trivial_weight(DVec2::new(50.0, 0.0), 10.0), Some(0.0));
/// assert_eq!(b.trivial_weight(DVec2::new(0.0, 0.0), 1.0), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CloudBounds {
    lo: DVec2,
    hi: DVec2,
    count: usize,
    total_weight: f64,
}

impl Default for CloudBounds {
    fn default() -> Self {
        Self {
            lo: DVec2::splat(f64::INFINITY),
            hi: DVec2::splat(f64::NEG_INFINITY),
            count: 0,
            total_weight: 0.0,
        }
    }
}

impl CloudBounds {
    /// Bounds of the usable pairs of `positions` and `weights` (beyond the shorter slice
    /// ignored).
    pub fn of(positions: &[DVec2], weights: &[f64]) -> Self {
        let mut b = Self::default();
        for (&p, &w) in positions.iter().zip(weights) {
            if usable(p, w) {
                b.include(p, w);
            }
        }
        b
    }

    /// Adds one usable particle (the caller checks [`usable`]).
    #[inline]
    pub(crate) fn include(&mut self, p: DVec2, w: f64) {
        // Plain comparisons (p is finite): cheaper than the NaN-aware `min`/`max`.
        self.lo.x = if p.x < self.lo.x { p.x } else { self.lo.x };
        self.lo.y = if p.y < self.lo.y { p.y } else { self.lo.y };
        self.hi.x = if p.x > self.hi.x { p.x } else { self.hi.x };
        self.hi.y = if p.y > self.hi.y { p.y } else { self.hi.y };
        self.count += 1;
        self.total_weight += w;
    }

    /// Number of usable particles.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Their total weight.
    pub fn total_weight(&self) -> f64 {
        self.total_weight
    }

    /// Lower and upper corner of the bounding box (infinite, inverted corners when empty).
    pub fn corners(&self) -> (DVec2, DVec2) {
        (self.lo, self.hi)
    }

    /// The weight within the disc when it follows from the box alone: `Some(total)` when
    /// the disc contains the box, `Some(0)` when it misses it (also for no particles, a NaN
    /// or negative radius, a non-finite centre), `Some(total)` for an infinite radius, and
    /// `None` when the disc boundary crosses the box.
    pub fn trivial_weight(&self, center: DVec2, radius_m: f64) -> Option<f64> {
        if self.count == 0 || radius_m.is_nan() || radius_m < 0.0 || !center.is_finite() {
            return Some(0.0);
        }
        if radius_m.is_infinite() {
            return Some(self.total_weight);
        }
        let r2 = radius_m * radius_m;
        let far = (center - self.lo).abs().max((self.hi - center).abs());
        if far.length_squared() <= r2 * (1.0 - RADIUS_SLACK) {
            return Some(self.total_weight);
        }
        let near = (self.lo - center).max(center - self.hi).max(DVec2::ZERO);
        if near.length_squared() > r2 * (1.0 + RADIUS_SLACK) {
            return Some(0.0);
        }
        None
    }
}

impl CoverageIndex {
    /// Builds the index for discs of radius about `fov_radius_m`, with the default
    /// resolution. Pairs of `positions` and `weights` beyond the shorter slice are ignored,
    /// as are particles with a non-finite coordinate or a weight that is not finite and
    /// positive. A non-finite or non-positive `fov_radius_m` only affects speed (the pitch
    /// then follows the particles' extent), never the results.
    pub fn build(positions: &[DVec2], weights: &[f64], fov_radius_m: f64) -> Self {
        let mut index = Self::default();
        index.rebuild(positions, weights, fov_radius_m, DEFAULT_CELLS_PER_RADIUS);
        index
    }

    /// Refills this index (reusing its buffers) with a grid pitch of at most
    /// `fov_radius_m / cells_per_radius`, finer for dense clouds (see the
    /// [module docs](self)); see [`CoverageIndex::build`]. A non-finite or non-positive
    /// `cells_per_radius` means the default.
    pub fn rebuild(
        &mut self,
        positions: &[DVec2],
        weights: &[f64],
        fov_radius_m: f64,
        cells_per_radius: f64,
    ) {
        let n_in = positions
            .len()
            .min(weights.len())
            .min(u32::MAX as usize - 1);
        self.accepted.clear();
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for i in 0..n_in {
            let (p, w) = (positions[i], weights[i]);
            if usable(p, w) {
                self.accepted.push(i as u32);
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        let n = self.accepted.len();
        self.sorted.clear();
        self.cum.clear();
        self.cell_start.clear();
        self.total_weight = 0.0;
        self.bounds = CloudBounds::default();
        self.heavy_before.clear();
        self.subgrids.clear();
        self.sub_start.clear();
        if n == 0 {
            self.nx = 0;
            self.ny = 0;
            self.cell_start.push(0);
            self.cum.push(0.0);
            return;
        }
        let extent = hi - lo;
        let span = extent.x.max(extent.y);
        let per_radius = if cells_per_radius.is_finite() && cells_per_radius > 0.0 {
            cells_per_radius
        } else {
            DEFAULT_CELLS_PER_RADIUS
        };
        // Pitch: fine enough that a cell holds about PARTICLES_PER_CELL particles if the
        // cloud filled its bounding box, and never coarser than the radius rule.
        let mut cell = pitch_for_cells(extent.x, extent.y, n as f64 / PARTICLES_PER_CELL);
        if fov_radius_m.is_finite() && fov_radius_m > 0.0 {
            cell = cell.min(fov_radius_m / per_radius);
        }
        if !(cell.is_finite() && cell > 0.0) {
            cell = if span > 0.0 { span } else { 1.0 };
        }
        // Never more than max(4096, 4 N) cells.
        let max_cells = (4 * n).max(4096) as f64;
        let cells_for = |c: f64| ((extent.x / c).floor() + 1.0) * ((extent.y / c).floor() + 1.0);
        while cells_for(cell) > max_cells {
            cell *= 1.25;
        }
        let (nx, ny) = (
            (extent.x / cell).floor() as usize + 1,
            (extent.y / cell).floor() as usize + 1,
        );
        self.origin = lo;
        self.cell_m = cell;
        self.inv_cell = 1.0 / cell;
        self.nx = nx;
        self.ny = ny;
        self.margin_m = 1e-9 * (span + cell + lo.abs().max_element() + hi.abs().max_element());

        // Counting sort by cell, row-major.
        let inv = self.inv_cell;
        let cells = nx * ny;
        self.cell_of.clear();
        self.cell_of.extend(self.accepted.iter().map(|&i| {
            let p = positions[i as usize];
            let ix = (((p.x - lo.x) * inv) as usize).min(nx - 1);
            let iy = (((p.y - lo.y) * inv) as usize).min(ny - 1);
            (iy * nx + ix) as u32
        }));
        self.cell_start.resize(cells + 1, 0);
        let counts = &mut self.cell_start[..];
        for &c in &self.cell_of {
            counts[c as usize + 1] += 1;
        }
        for c in 0..cells {
            counts[c + 1] += counts[c];
        }
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.cell_start[..cells]);
        self.sorted.resize(n, [0.0; 3]);
        let sorted = &mut self.sorted[..];
        let cursor = &mut self.cursor[..];
        for (&i, &c) in self.accepted.iter().zip(&self.cell_of) {
            let slot = cursor[c as usize] as usize;
            cursor[c as usize] += 1;
            let p = positions[i as usize];
            sorted[slot] = [p.x, p.y, weights[i as usize]];
        }
        self.build_subgrids(lo, cell);
        self.cum.reserve(n + 1);
        let mut acc = 0.0;
        self.cum.push(0.0);
        for &[_, _, w] in &self.sorted {
            acc += w;
            self.cum.push(acc);
        }
        self.total_weight = acc;
        self.bounds = CloudBounds {
            lo,
            hi,
            count: n,
            total_weight: acc,
        };
    }

    /// Number of particles held (those with finite position and positive weight).
    pub fn len(&self) -> usize {
        self.sorted.len()
    }

    /// Whether the index holds no particle.
    pub fn is_empty(&self) -> bool {
        self.sorted.is_empty()
    }

    /// Total weight of the particles held.
    pub fn total_weight(&self) -> f64 {
        self.total_weight
    }

    /// Grid pitch in m and grid size `(columns, rows)`.
    pub fn grid(&self) -> (f64, usize, usize) {
        (self.cell_m, self.nx, self.ny)
    }

    /// Share of the total weight inside the disc: eq. 19 with weights (`0` for an empty
    /// index).
    pub fn fraction_within(&self, center: DVec2, radius_m: f64) -> f64 {
        if self.total_weight > 0.0 {
            (self.weight_within(center, radius_m) / self.total_weight).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// Sum of the weights of the particles with `(p - center).length_squared() <= r^2`
    /// (eq. 18-19), equal to [`brute_force_weight_within`] up to floating-point summation
    /// order. Any radius works; the index is fastest for radii near the one it was built for.
    /// A NaN or negative radius or a non-finite centre gives `0`; an infinite radius gives
    /// the total weight.
    pub fn weight_within(&self, center: DVec2, radius_m: f64) -> f64 {
        if let Some(w) = self.bounds.trivial_weight(center, radius_m) {
            return w;
        }
        let r2 = radius_m * radius_m;
        let r2_in = r2 * (1.0 - RADIUS_SLACK);
        let r2_out = r2 * (1.0 + RADIUS_SLACK);
        let e = self.margin_m;
        let (ox, oy) = (self.origin.x, self.origin.y);
        let (cx, cy) = (center.x, center.y);
        let (nx, ny) = (self.nx as f64, self.ny as f64);
        let inv = self.inv_cell;
        let cell = self.cell_m;
        let r_out = r2_out.sqrt() + e;

        let row_lo = floor_fast((cy - r_out - oy) * inv);
        let row_hi = floor_fast((cy + r_out - oy) * inv);
        if row_hi < 0.0 || row_lo >= ny {
            return 0.0;
        }
        let j0 = row_lo.max(0.0) as usize;
        let j1 = row_hi.min(ny - 1.0) as usize;

        let q = Query {
            cx,
            cy,
            r2,
            r2_in,
            r2_out,
        };
        let mut sum = 0.0;
        for j in j0..=j1 {
            let y_lo = oy + j as f64 * cell - e;
            let y_hi = oy + (j + 1) as f64 * cell + e;
            let Some(runs) = row_runs(&q, e, y_lo, y_hi, ox, inv, nx) else {
                continue;
            };
            let base = j * self.nx;
            if self.cell_start[base + runs.lo] == self.cell_start[base + runs.hi + 1] {
                continue;
            }
            match runs.inner {
                Some((a, b)) => {
                    let in_start = self.cell_start[base + a] as usize;
                    let in_end = self.cell_start[base + b + 1] as usize;
                    sum += self.cum[in_end] - self.cum[in_start];
                    sum += self.partial_cells(base + runs.lo, base + a, &q);
                    sum += self.partial_cells(base + b + 1, base + runs.hi + 1, &q);
                }
                None => sum += self.partial_cells(base + runs.lo, base + runs.hi + 1, &q),
            }
        }
        sum
    }

    /// Gives every cell with more than [`HEAVY_CELL`] particles a sub-grid, re-sorting its
    /// particles by sub-cell (a permutation within the cell's range).
    fn build_subgrids(&mut self, lo: DVec2, cell: f64) {
        let cells = self.nx * self.ny;
        self.heavy_before.clear();
        self.heavy_before.reserve(cells + 1);
        self.subgrids.clear();
        self.sub_start.clear();
        for c in 0..cells {
            self.heavy_before.push(self.subgrids.len() as u32);
            let (a, b) = (self.cell_start[c] as usize, self.cell_start[c + 1] as usize);
            let count = b - a;
            if count <= HEAVY_CELL {
                continue;
            }
            let side = ((count as f64 / PARTICLES_PER_SUBCELL).sqrt().ceil() as usize).clamp(2, 32);
            let (ix, iy) = (c % self.nx, c / self.nx);
            let x0 = lo.x + ix as f64 * cell;
            let y0 = lo.y + iy as f64 * cell;
            let pitch = cell / side as f64;
            let inv = 1.0 / pitch;
            let subs = side * side;
            self.scratch_ids.clear();
            self.scratch_ids
                .extend(self.sorted[a..b].iter().map(|&[x, y, _]| {
                    // Negative offsets (rounding just below the cell edge) saturate to 0.
                    let sx = (((x - x0) * inv) as usize).min(side - 1);
                    let sy = (((y - y0) * inv) as usize).min(side - 1);
                    (sy * side + sx) as u32
                }));
            self.scratch_counts.clear();
            self.scratch_counts.resize(subs + 1, 0);
            for &k in &self.scratch_ids {
                self.scratch_counts[k as usize + 1] += 1;
            }
            for k in 0..subs {
                self.scratch_counts[k + 1] += self.scratch_counts[k];
            }
            let first = self.sub_start.len();
            self.sub_start
                .extend(self.scratch_counts.iter().map(|&o| (a + o as usize) as u32));
            self.scratch_sorted.clear();
            self.scratch_sorted.resize(count, [0.0; 3]);
            for (p, &k) in self.sorted[a..b].iter().zip(&self.scratch_ids) {
                let slot = &mut self.scratch_counts[k as usize];
                self.scratch_sorted[*slot as usize] = *p;
                *slot += 1;
            }
            self.sorted[a..b].copy_from_slice(&self.scratch_sorted);
            self.subgrids.push(SubGrid {
                x0,
                y0,
                pitch,
                side,
                first,
                cell: c,
            });
        }
        self.heavy_before.push(self.subgrids.len() as u32);
    }

    /// Weight inside the disc of the cells `from..to` (flat cell indices of one row) that
    /// the boundary may cross: light cells tested particle by particle, heavy cells through
    /// their sub-grid.
    #[inline]
    fn partial_cells(&self, from: usize, to: usize, q: &Query) -> f64 {
        let (h0, h1) = (
            self.heavy_before[from] as usize,
            self.heavy_before[to] as usize,
        );
        let mut sum = 0.0;
        let mut light_from = from;
        for g in &self.subgrids[h0..h1] {
            sum += self.exact(
                self.cell_start[light_from] as usize,
                self.cell_start[g.cell] as usize,
                q.cx,
                q.cy,
                q.r2,
            );
            sum += self.subgrid_weight(g, q);
            light_from = g.cell + 1;
        }
        sum + self.exact(
            self.cell_start[light_from] as usize,
            self.cell_start[to] as usize,
            q.cx,
            q.cy,
            q.r2,
        )
    }

    /// Weight inside the disc of one heavy cell: the row algorithm of
    /// [`CoverageIndex::weight_within`] on its sub-grid (sub-cells of a sub-row are
    /// contiguous), exact tests only in the sub-cells the boundary may cross.
    fn subgrid_weight(&self, g: &SubGrid, q: &Query) -> f64 {
        let e = self.margin_m;
        let inv = 1.0 / g.pitch;
        let mut sum = 0.0;
        for sy in 0..g.side {
            let y_lo = g.y0 + sy as f64 * g.pitch - e;
            let y_hi = g.y0 + (sy + 1) as f64 * g.pitch + e;
            let Some(runs) = row_runs(q, e, y_lo, y_hi, g.x0, inv, g.side as f64) else {
                continue;
            };
            let row = g.first + sy * g.side;
            let start = self.sub_start[row + runs.lo] as usize;
            let end = self.sub_start[row + runs.hi + 1] as usize;
            if start == end {
                continue;
            }
            match runs.inner {
                Some((a, b)) => {
                    let in_start = self.sub_start[row + a] as usize;
                    let in_end = self.sub_start[row + b + 1] as usize;
                    sum += self.cum[in_end] - self.cum[in_start];
                    sum += self.exact(start, in_start, q.cx, q.cy, q.r2);
                    sum += self.exact(in_end, end, q.cx, q.cy, q.r2);
                }
                None => sum += self.exact(start, end, q.cx, q.cy, q.r2),
            }
        }
        sum
    }

    /// Exact test of the sorted particles `from..to`.
    #[inline]
    fn exact(&self, from: usize, to: usize, cx: f64, cy: f64, r2: f64) -> f64 {
        exact_sum(&self.sorted[from..to], cx, cy, r2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use rand::{Rng, SeedableRng};
    use rand_pcg::Pcg64;

    fn cloud(n: usize, seed: u64) -> (Vec<DVec2>, Vec<f64>) {
        let mut rng = Pcg64::seed_from_u64(seed);
        let pts = (0..n)
            .map(|_| DVec2::new(rng.random_range(-50.0..50.0), rng.random_range(-20.0..30.0)))
            .collect();
        let w = (0..n).map(|_| rng.random_range(0.0..1.0)).collect();
        (pts, w)
    }

    #[test]
    fn matches_brute_force_on_random_discs() {
        let (pts, w) = cloud(5000, 1);
        let index = CoverageIndex::build(&pts, &w, 12.0);
        let mut rng = Pcg64::seed_from_u64(2);
        for _ in 0..500 {
            let c = DVec2::new(rng.random_range(-70.0..70.0), rng.random_range(-40.0..50.0));
            let r = rng.random_range(0.0..40.0);
            let brute = brute_force_weight_within(&pts, &w, c, r);
            assert_abs_diff_eq!(index.weight_within(c, r), brute, epsilon = 1e-9);
        }
    }

    #[test]
    fn usable_is_finite_position_and_finite_positive_weight() {
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e308,
            f64::MIN_POSITIVE,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for &x in &values {
            for &y in &values {
                for &w in &values {
                    let p = DVec2::new(x, y);
                    let expected = p.is_finite() && w.is_finite() && w > 0.0;
                    assert_eq!(usable(p, w), expected, "{p} {w}");
                }
            }
        }
    }

    #[test]
    fn fast_rounding_matches_std() {
        for x in [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            2.999,
            -2.999,
            1e15 + 0.5,
            -1e15 - 0.5,
            4.5e18,
            -4.5e18,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
        ] {
            assert_eq!(floor_fast(x), x.floor(), "floor {x}");
            assert_eq!(ceil_fast(x), x.ceil(), "ceil {x}");
        }
        assert!(floor_fast(f64::NAN).is_nan());
        assert!(floor_fast(1e300) >= 9.2e18 && floor_fast(-1e300) <= -9.2e18);
    }

    #[test]
    fn heavy_cells_use_sub_grids_and_stay_exact() {
        // Particles dense on two crossing roads: most occupied cells are heavy.
        let mut rng = Pcg64::seed_from_u64(11);
        let pts: Vec<DVec2> = (0..20_000)
            .map(|i| {
                let t: f64 = rng.random_range(-40.0..40.0);
                if i % 2 == 0 {
                    DVec2::new(t, 3.0)
                } else {
                    DVec2::new(-5.0, t)
                }
            })
            .collect();
        let w: Vec<f64> = (0..pts.len()).map(|_| rng.random_range(0.1..1.0)).collect();
        let index = CoverageIndex::build(&pts, &w, 30.0);
        assert!(!index.subgrids.is_empty());
        let total: f64 = w.iter().sum();
        for _ in 0..300 {
            let c = DVec2::new(rng.random_range(-70.0..70.0), rng.random_range(-70.0..70.0));
            let r = rng.random_range(5.0..60.0);
            let brute = brute_force_weight_within(&pts, &w, c, r);
            assert_abs_diff_eq!(index.weight_within(c, r), brute, epsilon = 1e-12 * total);
        }
    }

    #[test]
    fn points_exactly_on_the_circle_count() {
        // Lattice points on circles of integer radius (Pythagorean triples) sit exactly on
        // the boundary; they must count, as in the brute-force test.
        let pts: Vec<DVec2> = (-30..=30)
            .flat_map(|x| (-30..=30).map(move |y| DVec2::new(x as f64, y as f64)))
            .collect();
        let w = vec![1.0; pts.len()];
        for cells in [1.0, 4.0, 16.0, 64.0] {
            let mut index = CoverageIndex::default();
            index.rebuild(&pts, &w, 25.0, cells);
            for r in [5.0, 13.0, 25.0] {
                let brute = brute_force_weight_within(&pts, &w, DVec2::ZERO, r);
                assert_eq!(
                    index.weight_within(DVec2::ZERO, r),
                    brute,
                    "r {r} cells {cells}"
                );
            }
        }
    }

    #[test]
    fn ignores_unusable_particles_like_brute_force() {
        let pts = [
            DVec2::ZERO,
            DVec2::new(f64::NAN, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, 0.0),
        ];
        let w = [1.0, 5.0, -2.0, f64::INFINITY];
        let index = CoverageIndex::build(&pts, &w, 3.0);
        assert_eq!(index.len(), 1);
        assert_eq!(index.weight_within(DVec2::ZERO, 3.0), 1.0);
        assert_eq!(brute_force_weight_within(&pts, &w, DVec2::ZERO, 3.0), 1.0);
    }

    #[test]
    fn degenerate_queries() {
        let (pts, w) = cloud(100, 3);
        let index = CoverageIndex::build(&pts, &w, 10.0);
        assert_eq!(index.weight_within(DVec2::ZERO, f64::NAN), 0.0);
        assert_eq!(index.weight_within(DVec2::ZERO, -1.0), 0.0);
        assert_eq!(index.weight_within(DVec2::new(f64::NAN, 0.0), 5.0), 0.0);
        assert_abs_diff_eq!(
            index.weight_within(DVec2::ZERO, f64::INFINITY),
            w.iter().sum::<f64>(),
            epsilon = 1e-12
        );
        assert_eq!(index.weight_within(DVec2::new(1e6, 0.0), 10.0), 0.0);
        let empty = CoverageIndex::build(&[], &[], 10.0);
        assert_eq!(empty.weight_within(DVec2::ZERO, 10.0), 0.0);
        assert_eq!(empty.fraction_within(DVec2::ZERO, 10.0), 0.0);
    }

    #[test]
    fn coincident_particles_and_zero_radius() {
        let pts = vec![DVec2::new(3.0, 3.0); 10];
        let w = vec![0.1; 10];
        let index = CoverageIndex::build(&pts, &w, 0.0);
        assert_abs_diff_eq!(
            index.weight_within(DVec2::new(3.0, 3.0), 0.0),
            1.0,
            epsilon = 1e-12
        );
        assert_eq!(index.weight_within(DVec2::new(3.0, 3.1), 0.05), 0.0);
        assert_abs_diff_eq!(
            index.fraction_within(DVec2::new(3.0, 3.1), 0.2),
            1.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn grid_is_capped_for_sparse_wide_clouds() {
        let pts = vec![DVec2::ZERO, DVec2::new(1e5, 1e5)];
        let index = CoverageIndex::build(&pts, &[1.0, 1.0], 1.0);
        let (_, nx, ny) = index.grid();
        assert!(nx * ny <= 4096, "{nx} x {ny}");
        assert_eq!(index.weight_within(DVec2::new(1e5, 1e5), 1.0), 1.0);
    }
}
