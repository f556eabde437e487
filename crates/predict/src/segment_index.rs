//! Fast exact weighted coverage for particles on straight segments (road edges): the
//! particle weight inside a disc (eq. 18-19) from per-segment bins of arc length with prefix
//! sums, so a query costs a few operations and the particles of two bins per segment it
//! crosses, whatever the number of particles inside.
//!
//! # Structure
//!
//! Road particles lie on the edges of the road graph: on a line, a 1-D set. A 2-D grid
//! ([`crate::CoverageIndex`]) sees them as dense lines, and wherever a field-of-view
//! boundary crosses a street it must test the many particles of the cells there one by one.
//! This index uses the 1-D structure instead. Each particle names the segment it lies on;
//! it is measured along the segment (`t`, the projection on the segment's direction from
//! its first end point, in `[0, length]`) and across it (`e`, the signed distance from the
//! segment's line, zero up to rounding for road particles). The particles are sorted, by a
//! counting sort, into equal bins of `t` over each segment (about `count /`
//! [`PARTICLES_PER_BIN`] bins for a segment holding `count` particles), segment after
//! segment, and a prefix sum of weight is kept over that order. Building is a pass over
//! every 16th particle (to size the bins), a pass computing every particle's bin, the
//! scatter of the counting sort and the prefix sums; the bins span the whole segment, so no
//! statistics of the particles' `t` are needed.
//!
//! A disc of centre `c` and radius `r` meets the line of a segment in a chord: with `t_c`
//! the projection of `c` and `h` its distance from the line, the particles with
//! `|t - t_c| < sqrt(r^2 - h^2)` (up to the tolerances below) are inside. The bins wholly
//! inside the chord are added in O(1) by the prefix sums; only the particles of the
//! (usually two) bins holding the chord's ends are tested one by one. The cost of a query
//! is O(segments + particles in those end bins), whatever the number of particles inside.
//!
//! The query visits every segment holding particles, so the index suits clouds on a few
//! segments (the hard case of a cloud concentrated on the streets around a junction). With
//! the particles spread over many segments a 2-D grid is the better choice:
//! [`SegmentCoverageIndex::rebuild_limited`] gives up beyond a given number of segments
//! (the planner then uses the grid, see [`crate::Planner`]).
//!
//! # Exactness
//!
//! A particle counts when `(p - c).length_squared() <= r * r`, exactly the test of
//! [`brute_force_weight_within`](crate::coverage_index::brute_force_weight_within), on the
//! particle's stored position. Each segment has a tolerance
//! `m = 1e-9 (1 + largest |end-point coordinate| + length)`, many orders of magnitude above
//! the rounding of `t`, `e`, the bin assignment and the chord. A particle goes into the segment's bins only
//! if `|e| <= m` and `-m <= t <= length + m`; any other one (off its segment, a segment key
//! out of range, a degenerate segment) joins a *loose* list that every query tests one by
//! one, so the result stays exact whatever the caller's keys say (only slower). A bin
//! counts as wholly inside only if every point within `2 m` across the line and within the
//! bin's `t` range widened by `2 m` lies inside the disc of radius squared shrunk by a
//! relative `1e-12` (a slack of at least `m` beyond where its particles can be, in both
//! directions); bins that may meet the disc are found the same way with the radius squared
//! grown by `1e-12`; all others are outside. So every particle of an inside bin passes the
//! exact test in floating point too, and the result equals the brute-force sum up to the
//! order of the floating-point additions.

use glam::DVec2;

use crate::coverage_index::{RADIUS_SLACK, ceil_fast, exact_sum, floor_fast, usable};

/// Average number of particles per bin of arc length (bins cover the whole segment).
pub const PARTICLES_PER_BIN: usize = 2;

/// The bins are sized from every `SAMPLE_STRIDE`-th particle.
const SAMPLE_STRIDE: usize = 16;

/// One segment holding particles, binned along its length.
#[derive(Debug, Clone, Copy)]
struct Group {
    /// The segment's first end point (origin of `t` and `e`).
    origin: DVec2,
    /// Unit direction of the segment.
    dir: DVec2,
    /// Length of the segment, m.
    len: f64,
    /// Tolerance and margin `m`, m (see the module docs).
    tol: f64,
    /// `bins / len`.
    inv_pitch: f64,
    /// Number of bins.
    bins: usize,
    /// Index of its first bin in `bin_start`.
    first_bin: usize,
    /// Estimated number of its particles (from the sample), for sizing the bins.
    count: usize,
}

/// Weighted particles on straight segments, binned along them for fast exact disc queries
/// (see the [module docs](self)).
///
/// Fill it once per planning cycle with [`SegmentCoverageIndex::rebuild`] (its buffers are
/// reused), then call [`SegmentCoverageIndex::weight_within`] or
/// [`SegmentCoverageIndex::fraction_within`] for each candidate.
///
/// ```
/// use glam::DVec2;
/// use standoff_predict::coverage_index::brute_force_weight_within;
/// use standoff_predict::segment_index::SegmentCoverageIndex;
/// // Two crossing streets; particles on them.
/// let lines = [
///     (DVec2::new(-50.0, 0.0), DVec2::new(50.0, 0.0)),
///     (DVec2::new(0.0, -50.0), DVec2::new(0.0, 50.0)),
/// ];
/// let pts: Vec<DVec2> = (0..1000)
///     .map(|i| {
///         let t = (i / 2) as f64 * 0.2 - 50.0;
///         if i % 2 == 0 { DVec2::new(t, 0.0) } else { DVec2::new(0.0, t) }
///     })
///     .collect();
/// let w = vec![1.0; pts.len()];
/// let mut index = SegmentCoverageIndex::default();
/// index.rebuild(&pts, &w, &lines, |i| i % 2);
/// let c = DVec2::new(20.0, -15.0);
/// assert_eq!(index.weight_within(c, 30.0), brute_force_weight_within(&pts, &w, c, 30.0));
/// ```
#[derive(Debug, Clone, Default)]
pub struct SegmentCoverageIndex {
    /// Total weight of the particles held.
    total_weight: f64,
    /// The segments holding particles, in order of first appearance.
    groups: Vec<Group>,
    /// Offset of each bin's first particle in `sorted`; two more entries than bins (the
    /// loose particles follow the last bin).
    bin_start: Vec<u32>,
    /// Particles sorted by segment and bin, loose ones last: `[x, y, weight]`.
    sorted: Vec<[f64; 3]>,
    /// Prefix sums of the sorted weights; `len + 1` entries.
    cum: Vec<f64>,
    /// Scratch: group of each segment key (`u32::MAX`: none yet); one more entry than
    /// segments, for keys out of range.
    group_of_key: Vec<u32>,
    /// Scratch: bin of each input particle ([`SKIP`], [`LOOSE`] or a bin).
    bin_of: Vec<u32>,
    /// Scratch: next free slot of each bin during the scatter.
    cursor: Vec<u32>,
}

/// The group of a segment key seen for the first time.
fn new_group(segment: Option<&(DVec2, DVec2)>) -> Group {
    let mut g = Group {
        origin: DVec2::ZERO,
        dir: DVec2::X,
        len: 0.0,
        // A negative tolerance sends every particle of the group to the loose list.
        tol: -1.0,
        inv_pitch: 0.0,
        bins: 1,
        first_bin: 0,
        count: 0,
    };
    if let Some(&(a, b)) = segment {
        let v = b - a;
        let len = v.length();
        let tol = 1e-9 * (1.0 + a.abs().max_element().max(b.abs().max_element()) + len);
        if a.is_finite() && len.is_finite() && len > 0.0 && tol.is_finite() {
            g.origin = a;
            g.dir = v / len;
            g.len = len;
            g.tol = tol;
        }
    }
    g
}

/// Bin marking a particle that is not usable (not held).
const SKIP: u32 = u32::MAX;

/// Bin marking a loose particle during the build.
const LOOSE: u32 = u32::MAX - 1;

/// The main pass of [`SegmentCoverageIndex::rebuild_limited`] over the particles `range`:
/// writes the bin of each particle to `bin_of[i]` ([`SKIP`] if not usable, [`LOOSE`] if
/// loose, counted in `loose`) and counts it in `counts[bin + 1]`. Stops at, and returns,
/// the first particle whose segment has no group yet. (A free function over disjoint
/// borrows, so that the loop keeps its pointers in registers.)
#[allow(clippy::too_many_arguments)]
#[inline]
fn bin_run(
    positions: &[DVec2],
    weights: &[f64],
    range: std::ops::Range<usize>,
    line_of: &mut impl FnMut(usize) -> usize,
    group_of_key: &[u32],
    groups: &[Group],
    counts: &mut [u32],
    bin_of: &mut [u32],
    loose: &mut u32,
) -> Option<usize> {
    let last_key = group_of_key.len() - 1;
    for i in range {
        let (p, w) = (positions[i], weights[i]);
        if !usable(p, w) {
            bin_of[i] = SKIP;
            continue;
        }
        let g = group_of_key[line_of(i).min(last_key)];
        let Some(grp) = groups.get(g as usize) else {
            return Some(i);
        };
        let d = p - grp.origin;
        let t = grp.dir.dot(d);
        let e = grp.dir.perp_dot(d);
        bin_of[i] = if e.abs() <= grp.tol && t >= -grp.tol && t <= grp.len + grp.tol {
            // Saturating: the (only rounding-) negative offsets go to bin 0.
            let k = ((t * grp.inv_pitch) as i64).clamp(0, grp.bins as i64 - 1) as usize;
            let bin = grp.first_bin + k;
            counts[bin + 1] += 1;
            bin as u32
        } else {
            *loose += 1;
            LOOSE
        };
    }
    None
}

impl SegmentCoverageIndex {
    /// Refills the index (reusing its buffers) with the particles `positions` and `weights`
    /// (pairs beyond the shorter slice ignored, as are particles with a non-finite
    /// coordinate or a weight that is not finite and positive), where particle `i` lies on
    /// the segment `segments[line_of(i)]` (its two end points). `line_of` is called for
    /// every usable particle in index order, and once more for a sample of them first
    /// (every 16th), so it must answer the same for the same `i`.
    ///
    /// The queries are exact whatever `line_of` says: particles off their segment, keys
    /// out of range and degenerate segments (zero length, non-finite end points) only make
    /// them slower (such particles are tested one by one, see the [module docs](self)).
    pub fn rebuild(
        &mut self,
        positions: &[DVec2],
        weights: &[f64],
        segments: &[(DVec2, DVec2)],
        line_of: impl FnMut(usize) -> usize,
    ) {
        self.rebuild_limited(positions, weights, segments, line_of, usize::MAX);
    }

    /// [`SegmentCoverageIndex::rebuild`], but giving up as soon as the particles turn out
    /// to lie on more than `max_segments` segments: it then returns `false` and leaves the
    /// index empty (no particle held, every query `0`). Returns `true` when the index was
    /// built.
    pub fn rebuild_limited(
        &mut self,
        positions: &[DVec2],
        weights: &[f64],
        segments: &[(DVec2, DVec2)],
        mut line_of: impl FnMut(usize) -> usize,
        max_segments: usize,
    ) -> bool {
        let n_in = positions
            .len()
            .min(weights.len())
            .min(u32::MAX as usize - 1);
        self.clear();
        self.group_of_key.clear();
        self.group_of_key.resize(segments.len() + 1, u32::MAX);

        // Sample pass: the segments and their approximate particle counts from every
        // SAMPLE_STRIDE-th particle, to size the bins.
        for i in (0..n_in).step_by(SAMPLE_STRIDE) {
            if usable(positions[i], weights[i]) {
                let key = line_of(i).min(segments.len());
                let Some(g) = self.group_for(key, segments, max_segments) else {
                    self.clear();
                    return false;
                };
                self.groups[g].count += SAMPLE_STRIDE;
            }
        }
        for g in 0..self.groups.len() {
            self.add_bins(g);
        }

        // Main pass: the bin of every usable particle (or loose), counted in `bin_start`
        // (shifted by one); segments missed by the sample get their bins when met.
        let mut loose = 0u32;
        let mut from = 0;
        // Every entry is written by the pass: no need to clear.
        self.bin_of.resize(n_in, SKIP);
        while let Some(i) = bin_run(
            positions,
            weights,
            from..n_in,
            &mut line_of,
            &self.group_of_key,
            &self.groups,
            &mut self.bin_start,
            &mut self.bin_of,
            &mut loose,
        ) {
            let key = line_of(i).min(segments.len());
            let Some(g) = self.group_for(key, segments, max_segments) else {
                self.clear();
                return false;
            };
            self.add_bins(g);
            from = i;
        }
        // The loose particles follow the last bin.
        let loose_bin = self.bin_start.len() - 1;
        self.bin_start.push(loose);
        for b in 0..=loose_bin {
            self.bin_start[b + 1] += self.bin_start[b];
        }

        // Scatter (in input order) and prefix sums.
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.bin_start[..=loose_bin]);
        let n = self.bin_start[loose_bin + 1] as usize;
        // Every slot is written by the scatter: keep the old contents rather than clear.
        self.sorted.resize(n, [0.0; 3]);
        let (cursor, sorted) = (&mut self.cursor[..], &mut self.sorted[..]);
        for (i, &bin) in self.bin_of.iter().enumerate() {
            if bin == SKIP {
                continue;
            }
            let slot = &mut cursor[if bin == LOOSE {
                loose_bin
            } else {
                bin as usize
            }];
            let p = positions[i];
            sorted[*slot as usize] = [p.x, p.y, weights[i]];
            *slot += 1;
        }
        self.cum.reserve(n);
        let mut acc = 0.0;
        for &[_, _, w] in &self.sorted {
            acc += w;
            self.cum.push(acc);
        }
        self.total_weight = acc;
        true
    }

    /// The group of segment `key`, made on first sight; `None` when that would exceed
    /// `max_segments` groups.
    fn group_for(
        &mut self,
        key: usize,
        segments: &[(DVec2, DVec2)],
        max_segments: usize,
    ) -> Option<usize> {
        let g = self.group_of_key[key];
        if g != u32::MAX {
            return Some(g as usize);
        }
        if self.groups.len() >= max_segments {
            return None;
        }
        let g = self.groups.len();
        self.group_of_key[key] = g as u32;
        self.groups.push(new_group(segments.get(key)));
        Some(g)
    }

    /// Gives group `g` its bins at the end of `bin_start`: about one per
    /// [`PARTICLES_PER_BIN`] of its (estimated) particles, at least one.
    fn add_bins(&mut self, g: usize) {
        let first_bin = self.bin_start.len() - 1;
        let grp = &mut self.groups[g];
        grp.first_bin = first_bin;
        grp.bins = grp.count.div_ceil(PARTICLES_PER_BIN).max(1);
        grp.inv_pitch = if grp.len > 0.0 {
            grp.bins as f64 / grp.len
        } else {
            0.0
        };
        self.bin_start.resize(first_bin + grp.bins + 1, 0);
    }

    /// Empties the index.
    fn clear(&mut self) {
        self.total_weight = 0.0;
        self.groups.clear();
        self.bin_start.clear();
        self.bin_start.push(0);
        self.cum.clear();
        self.cum.push(0.0);
    }

    /// Number of particles held (those with finite position and positive weight).
    pub fn len(&self) -> usize {
        self.cum.len().saturating_sub(1)
    }

    /// Whether the index holds no particle.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of segments holding particles.
    pub fn segment_count(&self) -> usize {
        self.groups.len()
    }

    /// Number of loose particles (off their segment, see the [module docs](self)), tested
    /// one by one in every query.
    pub fn loose_count(&self) -> usize {
        self.len() - self.loose_start()
    }

    /// Offset of the first loose particle in `sorted` (they follow the last bin).
    fn loose_start(&self) -> usize {
        match self.bin_start.len() {
            0 | 1 => self.len(),
            k => self.bin_start[k - 2] as usize,
        }
    }

    /// Total weight of the particles held.
    pub fn total_weight(&self) -> f64 {
        self.total_weight
    }

    /// Share of the total weight inside the disc: eq. 19 with weights (`0` for an empty
    /// index).
    pub fn fraction_within(&self, center: DVec2, radius_m: f64) -> f64 {
        let total = self.total_weight;
        if total > 0.0 {
            (self.weight_within(center, radius_m) / total).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// Sum of the weights of the particles with `(p - center).length_squared() <= r^2`
    /// (eq. 18-19), equal to
    /// [`brute_force_weight_within`](crate::coverage_index::brute_force_weight_within) up
    /// to floating-point summation order. A NaN or negative radius or a non-finite centre
    /// gives `0`; an infinite radius gives the total weight.
    pub fn weight_within(&self, center: DVec2, radius_m: f64) -> f64 {
        if self.is_empty() || radius_m.is_nan() || radius_m < 0.0 || !center.is_finite() {
            return 0.0;
        }
        if radius_m.is_infinite() {
            return self.total_weight;
        }
        let r2 = radius_m * radius_m;
        let r2_in = r2 * (1.0 - RADIUS_SLACK);
        let r2_out = r2 * (1.0 + RADIUS_SLACK);
        let (cx, cy) = (center.x, center.y);
        let mut sum = exact_sum(&self.sorted[self.loose_start()..], cx, cy, r2);
        for g in &self.groups {
            let m = g.tol;
            if m < 0.0 {
                continue;
            }
            let d = center - g.origin;
            let tc = g.dir.dot(d);
            let h = g.dir.perp_dot(d).abs();
            // Nearest possible distance across the line: the chord's outer half-width.
            let near = (h - 2.0 * m).max(0.0);
            let near2 = near * near;
            if near2 > r2_out {
                continue;
            }
            // Bins whose t range widened by 2 m meets [tc - w_out, tc + w_out].
            let w_out = (r2_out - near2).sqrt() + 2.0 * m;
            let inv = g.inv_pitch;
            let bins = g.bins as f64;
            let k_lo = floor_fast((tc - w_out) * inv);
            let k_hi = floor_fast((tc + w_out) * inv);
            if k_hi < 0.0 || k_lo >= bins {
                continue;
            }
            let lo = k_lo.max(0.0) as usize;
            let hi = k_hi.min(bins - 1.0) as usize;
            let from = self.bin_start[g.first_bin + lo] as usize;
            let to = self.bin_start[g.first_bin + hi + 1] as usize;
            if from == to {
                continue;
            }
            // Farthest possible distance across the line: the chord's inner half-width.
            let far = h + 2.0 * m;
            let far2 = far * far;
            if far2 < r2_in {
                // Bins whose t range widened by 2 m lies inside [tc - w_in, tc + w_in].
                let w_in = (r2_in - far2).sqrt() - 2.0 * m;
                let a = ceil_fast((tc - w_in) * inv).max(lo as f64);
                let b = (floor_fast((tc + w_in) * inv) - 1.0).min(hi as f64);
                if a <= b {
                    let in_from = self.bin_start[g.first_bin + a as usize] as usize;
                    let in_to = self.bin_start[g.first_bin + b as usize + 1] as usize;
                    sum += self.cum[in_to] - self.cum[in_from];
                    sum += exact_sum(&self.sorted[from..in_from], cx, cy, r2);
                    sum += exact_sum(&self.sorted[in_to..to], cx, cy, r2);
                    continue;
                }
            }
            sum += exact_sum(&self.sorted[from..to], cx, cy, r2);
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage_index::brute_force_weight_within;
    use approx::assert_abs_diff_eq;
    use rand::{Rng, SeedableRng};
    use rand_pcg::Pcg64;

    /// Segments, particle positions, weights and segment keys.
    type RoadCloud = (Vec<(DVec2, DVec2)>, Vec<DVec2>, Vec<f64>, Vec<usize>);

    /// A star of `k` segments from `hub`, particles on them (lerp, as road particles).
    fn star(k: usize, n: usize, hub: DVec2, seed: u64) -> RoadCloud {
        let mut rng = Pcg64::seed_from_u64(seed);
        let segs: Vec<(DVec2, DVec2)> = (0..k)
            .map(|j| {
                let a = j as f64 * std::f64::consts::TAU / k as f64 + 0.3;
                (hub, hub + 100.0 * DVec2::new(a.cos(), a.sin()))
            })
            .collect();
        let mut pts = Vec::new();
        let mut keys = Vec::new();
        for _ in 0..n {
            let j = rng.random_range(0..k);
            let s: f64 = rng.random_range(0.0..0.5);
            pts.push(segs[j].0.lerp(segs[j].1, s));
            keys.push(j);
        }
        let w = (0..n).map(|_| rng.random_range(0.01..1.0)).collect();
        (segs, pts, w, keys)
    }

    #[test]
    fn matches_brute_force_around_a_junction() {
        let hub = DVec2::new(300.0, 300.0);
        let (segs, pts, w, keys) = star(4, 20_000, hub, 1);
        let mut index = SegmentCoverageIndex::default();
        index.rebuild(&pts, &w, &segs, |i| keys[i]);
        assert_eq!(index.segment_count(), 4);
        let total: f64 = w.iter().sum();
        let mut rng = Pcg64::seed_from_u64(2);
        for _ in 0..500 {
            let c = hub
                + DVec2::new(
                    rng.random_range(-120.0..120.0),
                    rng.random_range(-120.0..120.0),
                );
            let r = rng.random_range(1.0..100.0);
            let brute = brute_force_weight_within(&pts, &w, c, r);
            assert_abs_diff_eq!(index.weight_within(c, r), brute, epsilon = 1e-12 * total);
        }
    }

    #[test]
    fn points_exactly_on_the_circle_count() {
        // Integer points on the axes and a Pythagorean circle: (3, 4) at distance 5.
        let segs = [(DVec2::new(-10.0, 4.0), DVec2::new(10.0, 4.0))];
        let pts: Vec<DVec2> = (-10..=10).map(|x| DVec2::new(x as f64, 4.0)).collect();
        let w = vec![1.0; pts.len()];
        let mut index = SegmentCoverageIndex::default();
        index.rebuild(&pts, &w, &segs, |_| 0);
        for r in [4.0, 5.0, 4.999_999_999, 5.000_000_001] {
            let brute = brute_force_weight_within(&pts, &w, DVec2::ZERO, r);
            assert_eq!(index.weight_within(DVec2::ZERO, r), brute, "r {r}");
        }
        assert_eq!(index.weight_within(DVec2::ZERO, 5.0), 7.0);
    }

    #[test]
    fn wrong_keys_and_off_line_particles_stay_exact() {
        let (segs, mut pts, w, keys) = star(3, 3000, DVec2::ZERO, 4);
        // Some particles off their segment, some keys out of range, one degenerate segment.
        for p in pts.iter_mut().step_by(17) {
            *p += DVec2::new(3.0, -2.0);
        }
        let mut segs = segs;
        segs.push((DVec2::new(5.0, 5.0), DVec2::new(5.0, 5.0)));
        let key = |i: usize| match i % 11 {
            0 => 99,
            1 => 3,
            _ => keys[i],
        };
        let mut index = SegmentCoverageIndex::default();
        index.rebuild(&pts, &w, &segs, key);
        let total: f64 = w.iter().sum();
        let mut rng = Pcg64::seed_from_u64(5);
        for _ in 0..300 {
            let c = DVec2::new(rng.random_range(-80.0..80.0), rng.random_range(-80.0..80.0));
            let r = rng.random_range(0.5..70.0);
            let brute = brute_force_weight_within(&pts, &w, c, r);
            assert_abs_diff_eq!(index.weight_within(c, r), brute, epsilon = 1e-12 * total);
        }
    }

    #[test]
    fn limit_on_segments() {
        let (segs, pts, w, keys) = star(5, 500, DVec2::ZERO, 6);
        let mut index = SegmentCoverageIndex::default();
        assert!(!index.rebuild_limited(&pts, &w, &segs, |i| keys[i], 4));
        assert!(index.is_empty());
        assert_eq!(index.weight_within(DVec2::ZERO, 50.0), 0.0);
        assert!(index.rebuild_limited(&pts, &w, &segs, |i| keys[i], 5));
        assert_eq!(index.len(), 500);
        assert_abs_diff_eq!(
            index.fraction_within(DVec2::ZERO, 1e3),
            1.0,
            epsilon = 1e-12
        );
    }

    #[test]
    fn degenerate_input() {
        let segs = [(DVec2::ZERO, DVec2::X)];
        let pts = [
            DVec2::ZERO,
            DVec2::new(f64::NAN, 0.0),
            DVec2::new(0.5, 0.0),
            DVec2::new(1.0, 0.0),
        ];
        let w = [1.0, 5.0, -2.0, f64::INFINITY];
        let mut index = SegmentCoverageIndex::default();
        assert!(index.is_empty());
        assert_eq!(
            (index.len(), index.loose_count(), index.segment_count()),
            (0, 0, 0)
        );
        assert_eq!(index.weight_within(DVec2::ZERO, 3.0), 0.0);
        index.rebuild(&pts, &w, &segs, |_| 0);
        assert_eq!(index.len(), 1);
        assert_eq!(index.weight_within(DVec2::ZERO, 3.0), 1.0);
        assert_eq!(index.weight_within(DVec2::ZERO, f64::NAN), 0.0);
        assert_eq!(index.weight_within(DVec2::ZERO, -1.0), 0.0);
        assert_eq!(index.weight_within(DVec2::new(f64::NAN, 0.0), 1.0), 0.0);
        assert_eq!(index.weight_within(DVec2::ZERO, f64::INFINITY), 1.0);
        index.rebuild(&[], &[], &segs, |_| 0);
        assert!(index.is_empty());
        assert_eq!(index.fraction_within(DVec2::ZERO, 10.0), 0.0);
        // Coincident particles (zero arc-length range) and huge coordinates.
        let pile = vec![DVec2::new(2.0, 0.0); 50];
        index.rebuild(&pile, &[0.02; 50], &segs, |_| 0);
        assert_abs_diff_eq!(
            index.weight_within(DVec2::new(2.0, 1.0), 1.0),
            1.0,
            epsilon = 1e-12
        );
        assert_eq!(index.weight_within(DVec2::new(2.0, 1.0), 0.999), 0.0);
        let far = [DVec2::new(1e300, 0.0), DVec2::new(-1e300, 1.0)];
        let far_segs = [(DVec2::new(-1e308, 0.0), DVec2::new(1e308, 0.0))];
        index.rebuild(&far, &[1.0, 1.0], &far_segs, |_| 0);
        assert_eq!(index.weight_within(DVec2::new(1e300, 0.0), 1.0), 1.0);
        for (c, r) in [(DVec2::ZERO, 1e300), (DVec2::new(-1e300, 0.0), 2.0)] {
            let brute = brute_force_weight_within(&far, &[1.0, 1.0], c, r);
            assert_eq!(index.weight_within(c, r), brute, "{c} {r}");
        }
    }
}
