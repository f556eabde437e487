//! Separation between team members: who gives way, and how.
//!
//! The rule (`docs/scenario-format.md`, `[team]`): members decide in the scenario's order,
//! and a member gives way to every member before it. Each member's command is predicted as
//! the unicycle flies it (turn toward the command by at most the turn limit, then straight
//! at the commanded airspeed, with the wind) and extrapolated in a straight line over a
//! look-ahead of [`LOOK_AHEAD_S`] (at least one step). When that path comes closer than the
//! minimum separation plus [`BUFFER_M`] to the final path of a member before it, the member
//! flies instead the candidate (its command, straight on, or a turn of half or all of its
//! turn limit either way, each at the commanded, minimum or maximum airspeed) that keeps
//! that distance over the look-ahead with the least change; when none does, the one that
//! keeps it over the next step with the most distance over the look-ahead; else the one
//! with the most distance over the next step.

use glam::DVec2;
use standoff_geometry::wrap_angle;
use standoff_guidance::{GuidanceCommand, UavLimits, UavState};

/// How far ahead conflicts are looked for (s; at least one step).
pub(crate) const LOOK_AHEAD_S: f64 = 3.0;

/// Extra distance kept above the minimum separation (m).
pub(crate) const BUFFER_M: f64 = 2.0;

/// One member as the give-way rule sees it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Member {
    /// State at this sample.
    pub state: UavState,
    /// Its limits.
    pub limits: UavLimits,
    /// Still flying.
    pub alive: bool,
}

/// A straight motion `pos + t vel`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Motion {
    /// Position at `t = 0` (m).
    pub pos: DVec2,
    /// Ground velocity (m/s).
    pub vel: DVec2,
}

/// The smallest distance between two straight motions over `t` in `[0, horizon_s]` (m).
pub(crate) fn closest_approach_m(a: Motion, b: Motion, horizon_s: f64) -> f64 {
    let d = b.pos - a.pos;
    let v = b.vel - a.vel;
    let v2 = v.length_squared();
    let t = if v2 > 0.0 {
        (-d.dot(v) / v2).max(0.0).min(horizon_s.max(0.0))
    } else {
        0.0
    };
    (d + t * v).length()
}

/// The motion of `state` flying `cmd` for a step of `dt_s` in `wind_vel` (the unicycle
/// step of `UavState::step`), extrapolated straight on.
pub(crate) fn predicted(
    state: UavState,
    cmd: &GuidanceCommand,
    limits: &UavLimits,
    wind_vel: DVec2,
    dt_s: f64,
) -> Motion {
    let mut next = state;
    next.step(cmd, limits, wind_vel, dt_s);
    Motion {
        pos: state.pos,
        vel: if dt_s > 0.0 {
            (next.pos - state.pos) / dt_s
        } else {
            DVec2::ZERO
        },
    }
}

/// Slack on a reach that prunes pairs: a relative part and an absolute one (m), far above
/// the rounding of the distances it bounds, so a pruned pair is farther than the reach in
/// floating point too.
fn with_slack(reach_m: f64) -> f64 {
    reach_m + 1e-9 * reach_m.abs() + 1e-6
}

/// `order` (a permutation of `0..key.len()`, or anything else, which is reset) sorted by
/// `key` with [`f64::total_cmp`], ties by index. An insertion sort: members move little
/// between samples, so the order of the last sample is nearly sorted and this is O(n)
/// then.
fn sort_by_key(order: &mut Vec<usize>, key: &[f64]) {
    let n = key.len();
    if order.len() != n {
        order.clear();
        order.extend(0..n);
    }
    let before = |a: usize, b: usize| key[a].total_cmp(&key[b]).then(a.cmp(&b)).is_lt();
    for k in 1..n {
        let i = order[k];
        let mut m = k;
        while m > 0 && before(i, order[m - 1]) {
            order[m] = order[m - 1];
            m -= 1;
        }
        order[m] = i;
    }
}

/// One member in the give-way rule's sweep: its position and index.
#[derive(Debug, Clone, Copy)]
struct Placed {
    x: f64,
    y: f64,
    i: usize,
}

/// One member's step in the step separation's sweep: its extent along x and y (m) and its
/// motion.
#[derive(Debug, Clone, Copy)]
struct Swept {
    x_lo: f64,
    x_hi: f64,
    y_lo: f64,
    y_hi: f64,
    motion: Motion,
}

/// Reusable buffers of the give-way rule and of the step separation (nothing is allocated
/// per sample once they have grown to the team's size).
#[derive(Debug, Clone, Default)]
pub(crate) struct Scratch {
    /// The final motion of each member decided so far (scenario order).
    motions: Vec<Motion>,
    /// Each member's position along x (m), the members in the order of it (kept from
    /// sample to sample), those flying in that order, and where each is in it.
    xs: Vec<f64>,
    order: Vec<usize>,
    placed: Vec<Placed>,
    rank: Vec<usize>,
    /// The step separation's: where each member's step starts along x (m), the members in
    /// that order (kept from step to step), and the steps of those flying in that order.
    lo: Vec<f64>,
    step_order: Vec<usize>,
    swept: Vec<Swept>,
}

/// Applies the give-way rule to `cmds` (one per member, in scenario order) and returns how
/// many members gave way. Members that no longer fly are ignored.
///
/// O(n) per sample for members spread out (not O(n^2)): a member is compared only with
/// the members before it whose position along x is within reach, the distance that the
/// two can close over the look-ahead plus the kept distance (members sorted by x, the
/// order kept from sample to sample). Pairs out of reach are farther apart than the kept
/// distance over the whole look-ahead, so the decisions are those of the comparison with
/// every member before: every clearance below the kept distance is the exact minimum.
pub(crate) fn give_way(
    members: &[Member],
    cmds: &mut [GuidanceCommand],
    wind_vel: DVec2,
    dt_s: f64,
    min_separation_m: f64,
    scratch: &mut Scratch,
) -> usize {
    let keep_m = min_separation_m + BUFFER_M;
    let Scratch {
        motions,
        xs,
        order,
        placed,
        rank,
        ..
    } = scratch;
    xs.clear();
    xs.extend(members.iter().map(|m| m.state.pos.x));
    sort_by_key(order, xs);
    placed.clear();
    rank.resize(members.len(), 0);
    for &i in order.iter().filter(|&&i| members[i].alive) {
        rank[i] = placed.len();
        let p = members[i].state.pos;
        placed.push(Placed { x: p.x, y: p.y, i });
    }
    // The fastest airspeed over the ground's wind of the members decided so far (m/s):
    // two motions close at most at the sum of their two.
    let fastest_before = std::cell::Cell::new(0.0f64);
    let airspeed = |m: Motion| (m.vel - wind_vel).length();
    let (placed, rank) = (&*placed, &*rank);
    // Member `i`'s clearance from the members in reach of its x.
    let clearance = |i: usize, motion: Motion, before: &[Motion], horizon_s: f64| {
        let reach =
            with_slack(keep_m + LOOK_AHEAD_S.max(dt_s) * (airspeed(motion) + fastest_before.get()));
        let (x, y) = (motion.pos.x, motion.pos.y);
        let mut c = f64::INFINITY;
        let mut near = |o: &Placed| {
            if o.i < i && (o.y - y).abs() <= reach {
                c = c.min(closest_approach_m(motion, before[o.i], horizon_s));
            }
        };
        for o in placed[..rank[i]].iter().rev() {
            if x - o.x > reach {
                break;
            }
            near(o);
        }
        for o in &placed[rank[i] + 1..] {
            if o.x - x > reach {
                break;
            }
            near(o);
        }
        c
    };
    let decided = |motion: Motion| fastest_before.set(fastest_before.get().max(airspeed(motion)));
    decide(
        members, cmds, wind_vel, dt_s, keep_m, motions, clearance, decided,
    )
}

/// The decisions of the give-way rule, in scenario order, with `clearance(i, motion,
/// before, horizon_s)` the smallest distance of member `i`'s `motion` to the members
/// before it still flying (`before[j]`: member `j`'s final motion) over `[0, horizon_s]`
/// (exact when below `keep_m`, else any value at least `keep_m`), and `decided` told the
/// final motion of each member still flying. Returns how many gave way.
#[allow(clippy::too_many_arguments)]
fn decide(
    members: &[Member],
    cmds: &mut [GuidanceCommand],
    wind_vel: DVec2,
    dt_s: f64,
    keep_m: f64,
    motions: &mut Vec<Motion>,
    clearance: impl Fn(usize, Motion, &[Motion], f64) -> f64,
    decided: impl Fn(Motion),
) -> usize {
    let horizon_s = LOOK_AHEAD_S.max(dt_s);
    let mut gave_way = 0;
    motions.clear();
    for (i, m) in members.iter().enumerate() {
        let mine = predicted(m.state, &cmds[i], &m.limits, wind_vel, dt_s);
        if !m.alive || clearance(i, mine, motions, horizon_s) >= keep_m {
            if m.alive {
                decided(mine);
            }
            motions.push(mine);
            continue;
        }
        let cmd = cmds[i];
        let w = m
            .limits
            .turn_rate_limit_rad_s(m.limits.clamp_speed(cmd.speed_m_s))
            * dt_s;
        let h = m.state.heading_rad;
        let headings = [cmd.heading_rad, h, h + 0.5 * w, h - 0.5 * w, h + w, h - w];
        let speeds = [
            cmd.speed_m_s,
            m.limits.speed_min_m_s,
            m.limits.speed_max_m_s,
        ];
        let mut best: Option<(f64, GuidanceCommand, Motion)> = None;
        for (hi, &heading) in headings.iter().enumerate() {
            for (si, &speed) in speeds.iter().enumerate() {
                let mut cand = cmd;
                cand.heading_rad = wrap_angle(heading);
                cand.speed_m_s = speed;
                let motion = predicted(m.state, &cand, &m.limits, wind_vel, dt_s);
                // Kept over the look-ahead: the least change (candidates are in order of
                // change); else kept over the next step: the most distance ahead; else the
                // most distance over the next step.
                let (c_step, c_ahead) = (
                    clearance(i, motion, motions, dt_s),
                    clearance(i, motion, motions, horizon_s),
                );
                let score = if c_ahead >= keep_m {
                    (hi * speeds.len() + si) as f64
                } else if c_step >= keep_m {
                    1e9 - c_ahead.min(1e8)
                } else {
                    3e9 - c_step.min(1e8)
                };
                if best.is_none_or(|(s, _, _)| score < s) {
                    best = Some((score, cand, motion));
                }
            }
        }
        if let Some((_, cand, motion)) = best {
            cmds[i] = cand;
            decided(motion);
            motions.push(motion);
            gave_way += 1;
        }
    }
    gave_way
}

/// The smallest distance between two members flying during one step of `dt_s`, member `i`
/// from `before[i]` to `after[i]` in a straight line, over the pairs of members for which
/// `flies` holds; `None` when it is not below `below_m` (or no pair is finite).
///
/// Exact (the minimum over every pair, not an estimate): a sweep over the members sorted by
/// where their steps start along x (the order kept from step to step), which stops for a
/// member at the first one whose step lies farther along x than the smallest distance
/// found so far (or `below_m`), and skips pairs as far apart along y. Members whose
/// positions are not finite are left out (their distances are not finite either).
pub(crate) fn min_step_distance_m(
    before: &[DVec2],
    after: &[DVec2],
    flies: impl Fn(usize) -> bool,
    dt_s: f64,
    below_m: f64,
    scratch: &mut Scratch,
) -> Option<f64> {
    let Scratch {
        lo,
        step_order,
        swept,
        ..
    } = scratch;
    lo.clear();
    lo.extend(before.iter().zip(after).map(|(a, b)| a.x.min(b.x)));
    sort_by_key(step_order, lo);
    swept.clear();
    for &i in step_order.iter() {
        let (a, b) = (before[i], after[i]);
        if flies(i) && a.is_finite() && b.is_finite() {
            swept.push(Swept {
                x_lo: lo[i],
                x_hi: a.x.max(b.x),
                y_lo: a.y.min(b.y),
                y_hi: a.y.max(b.y),
                motion: Motion {
                    pos: a,
                    vel: if dt_s > 0.0 {
                        (b - a) / dt_s
                    } else {
                        DVec2::ZERO
                    },
                },
            });
        }
    }
    let mut best = below_m;
    let mut limit = with_slack(best);
    let mut found = None;
    for (k, a) in swept.iter().enumerate() {
        for b in &swept[k + 1..] {
            // Sorted by `x_lo`: every later member starts farther along x.
            if b.x_lo - a.x_hi > limit {
                break;
            }
            if (b.y_lo - a.y_hi).max(a.y_lo - b.y_hi) > limit {
                continue;
            }
            let d = closest_approach_m(a.motion, b.motion, dt_s);
            if d.is_finite() && d < best {
                best = d;
                limit = with_slack(best);
                found = Some(d);
            }
        }
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    use crate::team::tests::band_10_20 as limits;

    #[test]
    fn closest_approach_of_straight_motions() {
        let a = Motion {
            pos: DVec2::ZERO,
            vel: DVec2::X * 10.0,
        };
        let b = Motion {
            pos: DVec2::new(100.0, 5.0),
            vel: DVec2::ZERO,
        };
        assert_relative_eq!(closest_approach_m(a, b, 20.0), 5.0, epsilon = 1e-12);
        // Not within the horizon: the distance at its end.
        assert_relative_eq!(
            closest_approach_m(a, b, 5.0),
            (50f64 * 50.0 + 25.0).sqrt(),
            epsilon = 1e-12
        );
        // Moving apart: now.
        let c = Motion {
            pos: DVec2::new(-10.0, 0.0),
            vel: DVec2::ZERO,
        };
        assert_relative_eq!(closest_approach_m(a, c, 5.0), 10.0, epsilon = 1e-12);
    }

    #[test]
    fn the_later_member_gives_way_head_on() {
        let l = limits();
        let members = [
            Member {
                state: UavState::new(DVec2::ZERO, 0.0, 14.0),
                limits: l,
                alive: true,
            },
            Member {
                state: UavState::new(DVec2::new(60.0, 0.0), std::f64::consts::PI, 14.0),
                limits: l,
                alive: true,
            },
        ];
        let straight = |heading_rad| GuidanceCommand::new(heading_rad, 14.0);
        let mut cmds = [straight(0.0), straight(std::f64::consts::PI)];
        let mut scratch = Scratch::default();
        let n = give_way(&members, &mut cmds, DVec2::ZERO, 1.0, 10.0, &mut scratch);
        assert_eq!(n, 1);
        assert_eq!(cmds[0], straight(0.0), "the first keeps its command");
        assert_ne!(
            cmds[1].heading_rad,
            std::f64::consts::PI,
            "the second turns away"
        );
        // A lost member is not in the way.
        let mut gone = members;
        gone[0].alive = false;
        let mut cmds = [straight(0.0), straight(std::f64::consts::PI)];
        assert_eq!(
            give_way(&gone, &mut cmds, DVec2::ZERO, 1.0, 10.0, &mut scratch),
            0
        );
    }

    /// The give-way rule as first written: every member against every member before it.
    fn give_way_all_pairs(
        members: &[Member],
        cmds: &mut [GuidanceCommand],
        wind_vel: DVec2,
        dt_s: f64,
        min_separation_m: f64,
    ) -> usize {
        let clearance = |_: usize, motion: Motion, before: &[Motion], horizon_s: f64| {
            before
                .iter()
                .zip(members)
                .filter(|(_, o)| o.alive)
                .map(|(o, _)| closest_approach_m(motion, *o, horizon_s))
                .fold(f64::INFINITY, f64::min)
        };
        let keep_m = min_separation_m + BUFFER_M;
        let mut motions = Vec::new();
        decide(
            members,
            cmds,
            wind_vel,
            dt_s,
            keep_m,
            &mut motions,
            clearance,
            |_| {},
        )
    }

    /// `n` members with their commands, from `seed`: within a `box_m` square, so that
    /// many pairs are within reach; a few no longer fly.
    fn random_members(seed: u64, n: usize, box_m: f64) -> (Vec<Member>, Vec<GuidanceCommand>) {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        let l = limits();
        let members: Vec<Member> = (0..n)
            .map(|_| Member {
                state: UavState::new(
                    DVec2::new(rng.random_range(0.0..box_m), rng.random_range(0.0..box_m)),
                    rng.random_range(-3.2..3.2),
                    rng.random_range(10.0..20.0),
                ),
                limits: l,
                alive: rng.random::<f64>() > 0.1,
            })
            .collect();
        let cmds = (0..n)
            .map(|_| GuidanceCommand::new(rng.random_range(-3.2..3.2), rng.random_range(8.0..22.0)))
            .collect();
        (members, cmds)
    }

    proptest::proptest! {
        // A fixed seed: CI tests the same inputs on every run; PROPTEST_RNG_SEED explores others.
        #![proptest_config(proptest::test_runner::Config {
            cases: 64,
            rng_seed: match proptest::test_runner::Config::default().rng_seed {
                proptest::test_runner::RngSeed::Random => {
                    proptest::test_runner::RngSeed::Fixed(0x0017_0064)
                }
                fixed => fixed,
            },
            failure_persistence: None,
            ..proptest::test_runner::Config::default()
        })]

        /// The swept give-way rule decides as the comparison with every member before does,
        /// bit for bit, also with its order kept from an earlier sample.
        #[test]
        fn give_way_in_reach_decides_as_all_pairs(
            seed in proptest::prelude::any::<u64>(),
            n in 2usize..48,
            box_m in 20.0f64..600.0,
            wind in -8.0f64..8.0,
        ) {
            let (members, cmds) = random_members(seed, n, box_m);
            let wind_vel = DVec2::new(wind, 0.5 * wind);
            let mut scratch = Scratch::default();
            // An earlier sample leaves an order behind (members moved since).
            let (earlier, mut c0) = random_members(seed ^ 1, n, box_m);
            give_way(&earlier, &mut c0, wind_vel, 1.0, 10.0, &mut scratch);
            let (mut fast, mut slow) = (cmds.clone(), cmds);
            let a = give_way(&members, &mut fast, wind_vel, 1.0, 10.0, &mut scratch);
            let b = give_way_all_pairs(&members, &mut slow, wind_vel, 1.0, 10.0);
            proptest::prop_assert_eq!(a, b);
            proptest::prop_assert_eq!(fast, slow);
        }

        /// The step separation is the minimum over every pair, bit for bit, whenever it is
        /// below the bound.
        #[test]
        fn step_separation_is_the_minimum_over_every_pair(
            seed in proptest::prelude::any::<u64>(),
            n in 2usize..48,
            box_m in 20.0f64..600.0,
            below in proptest::option::of(1.0f64..80.0),
        ) {
            use rand::{Rng, SeedableRng};
            let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
            let mut p = || DVec2::new(rng.random_range(0.0..box_m), rng.random_range(0.0..box_m));
            let before: Vec<DVec2> = (0..n).map(|_| p()).collect();
            let after: Vec<DVec2> = before.iter().map(|&b| b + 0.05 * (p() - b)).collect();
            let flies = |i: usize| i % 7 != 3;
            let below_m = below.unwrap_or(f64::INFINITY);
            let dt_s = 1.0;
            let m = |i: usize| Motion { pos: before[i], vel: (after[i] - before[i]) / dt_s };
            let mut all = f64::INFINITY;
            for j in 1..n {
                for i in 0..j {
                    if flies(i) && flies(j) {
                        all = all.min(closest_approach_m(m(i), m(j), dt_s));
                    }
                }
            }
            let mut scratch = Scratch::default();
            let swept = min_step_distance_m(&before, &after, flies, dt_s, below_m, &mut scratch);
            proptest::prop_assert_eq!(swept, (all < below_m).then_some(all));
        }
    }
}
