//! The safety margin by which obstacles are inflated before planning.

/// Safety margin (m) to add to every obstacle circle before planning, so that a UAV with
/// speed `speed_m_s`, maximum turn rate `turn_rate_max_rad_s` and sample period `dt_s`,
/// flying the simulator's heading-then-move step along the plan, keeps its flown segments (not
/// only its samples) out of the real obstacle:
///
/// `m = r_d + V dt`, with `r_d = V dt / (2 sin(w dt / 2))` (`w dt` capped at `pi`).
///
/// # Derivation
///
/// Let the real obstacle be a disc of radius `R` about `c`, inflated to `R + m`.
///
/// 1. *Aligned flight.* When the plan's first leg is within `w dt` of the heading, the step
///    flies exactly along it. Every first leg is a tangent to an inflated circle or a line
///    clear of them all, so the flown segment, even when it overshoots the tangent point by
///    up to `V dt`, stays on the tangent line and outside the inflated disc. The discrete
///    chords of an arc are never flown inside the circle either: each step re-aims at the
///    tangent from the current (outside) point, and a heading that lags the tangent while
///    following an arc points *outwards*. So the margin is only spent in transients.
/// 2. *Turn radius.* When the heading must change by more than `w dt` (an obstacle newly
///    known, the goal moved), the UAV turns at the maximum rate. A run of such steps turns
///    `w dt` then moves `V dt`: the sample points are the vertices of a regular polygon with
///    side `V dt` and exterior angle `w dt`, whose circumradius is `r_d` above (`r_d >= V/w`,
///    and `r_d -> V/w` as `dt -> 0`); the flown chords lie inside that circle. The circle
///    passes through the UAV's position `p` with its centre `o` on the side the UAV turns
///    to. If the UAV at distance `D` from `c` heads anywhere into the obstacle and turns
///    away from the centre line (the near side), `|c - o|^2 >= D^2 + r_d^2`, so it never
///    comes closer to `c` than `sqrt(D^2 + r_d^2) - r_d`; this is `>= R` whenever
///    `D >= R + r_d` (because `sqrt((R + r)^2 + r^2) >= R + r`). The same holds for a heading
///    straight at the centre turned either way.
/// 3. *One straight move.* The planner sees the UAV only at samples. When guidance flies the
///    guidance law while the straight line to the goal is clear, or the planning cycle is
///    longer than a sample, the UAV can be up to one straight move `V dt` inside the inflated
///    boundary before a plan takes over; hence the extra `V dt`.
///
/// Wind is not in this formula: in a steady wind of speed `W` the analysis holds in the
/// air-mass frame, where the obstacle drifts at `W`; during a maximum-rate turn of up to half
/// a circle (`pi / w` seconds) it comes at most `W pi / w` closer. Add
/// [`wind_margin_m`] for that.
///
/// The margin keeps *planned* routes far enough from the obstacles; it is not what makes a
/// simulated flight safe. `standoff-sim` flies every command past a guard that keeps a
/// verified escape (a closed holding loop or a clear ray, flown ahead in the exact step
/// model) and so keeps every flown segment out of the known obstacles for any law, planner
/// and wind it can fly against, including the cases below (`docs/obstacles.md`).
///
/// Not covered by the margin alone (documented limits): a heading that must turn *across*
/// the obstacle (towards the far-side tangent) near the inflated boundary, where the
/// max-rate turn swings up to `2 r_d` towards the centre. This happens with an arbitrary initial heading close to an
/// obstacle, an obstacle that becomes known when the UAV is already close, or a reversal of
/// the chosen side (the exact planner's shortest path keeps its side unless the goal jumps;
/// the paper planner's path can jump between routes). The closed-loop property tests (exact
/// planner, random fields, headings and turn rates of 15-60 deg/s, with and without wind,
/// replanning with [`crate::ObstacleField::plan`] and steering by [`crate::Path::course`])
/// start the UAV at least one margin outside the inflated circles with any heading and never
/// enter an obstacle (48 000 runs); started right at the inflated boundary with such a
/// heading, or with the paper planner, a few runs in ten thousand do, and with half the
/// margin many do.
///
/// # Edge cases
/// - `speed_m_s` not positive or NaN: `0` (a UAV that does not move needs no margin).
/// - `dt_s` not positive or NaN: the continuous-time limit `V / w`.
/// - `turn_rate_max_rad_s` not positive or NaN: `f64::INFINITY` (a UAV that cannot turn
///   cannot avoid anything); infinite: `V dt` (heading changes are instant, only the move
///   counts).
/// - Extreme finite values never give NaN: a turn per step `w dt` that underflows to `0`
///   gives the limit `V / w + V dt`; a result beyond `f64::MAX` is `+inf`.
///
/// ```
/// use standoff_obstacles::safety_margin_m;
/// // The paper's UAV: 14 m/s, 30 deg/s, 1 s samples.
/// let m = safety_margin_m(14.0, 30f64.to_radians(), 1.0);
/// let r_d = 14.0 / (2.0 * (15f64.to_radians()).sin());
/// assert!((m - (r_d + 14.0)).abs() < 1e-9);
/// assert!(m > 14.0 / 30f64.to_radians()); // more than the turn radius
/// assert_eq!(safety_margin_m(0.0, 0.5, 1.0), 0.0);
/// ```
pub fn safety_margin_m(speed_m_s: f64, turn_rate_max_rad_s: f64, dt_s: f64) -> f64 {
    if speed_m_s.is_nan() || speed_m_s <= 0.0 {
        return 0.0;
    }
    if turn_rate_max_rad_s.is_nan() || turn_rate_max_rad_s <= 0.0 {
        return f64::INFINITY;
    }
    let v = speed_m_s;
    if dt_s.is_nan() || dt_s <= 0.0 || !dt_s.is_finite() {
        return if turn_rate_max_rad_s.is_finite() {
            v / turn_rate_max_rad_s
        } else {
            0.0
        };
    }
    let step = v * dt_s;
    let turn = turn_rate_max_rad_s * dt_s;
    let r_d = if turn >= std::f64::consts::PI {
        step / 2.0 // a half turn or more in one step: the chord is the diameter
    } else {
        // step / (2 sin(turn / 2)) written as (V / w) (h / sin h), h = turn / 2, so that a
        // turn that underflows to 0 gives the limit V / w, not 0 / 0.
        let h = turn / 2.0;
        let h_over_sin = if h > 0.0 { h / h.sin() } else { 1.0 };
        v / turn_rate_max_rad_s * h_over_sin
    };
    r_d + step
}

/// Extra margin (m) for a steady wind of `wind_speed_m_s`: `W pi / w`, the drift of the
/// obstacle relative to the air mass during a maximum-rate half turn (see
/// [`safety_margin_m`]).
///
/// Edge cases: a wind speed that is not positive or NaN gives `0`; a turn rate that is not
/// positive or NaN gives `f64::INFINITY` (for a positive wind).
///
/// ```
/// use standoff_obstacles::wind_margin_m;
/// let m = wind_margin_m(2.0, 30f64.to_radians());
/// assert!((m - 12.0).abs() < 1e-9); // 2 m/s for the 6 s of a half turn at 30 deg/s
/// assert_eq!(wind_margin_m(0.0, 0.5), 0.0);
/// ```
pub fn wind_margin_m(wind_speed_m_s: f64, turn_rate_max_rad_s: f64) -> f64 {
    if wind_speed_m_s.is_nan() || wind_speed_m_s <= 0.0 {
        return 0.0;
    }
    if turn_rate_max_rad_s.is_nan() || turn_rate_max_rad_s <= 0.0 {
        return f64::INFINITY;
    }
    wind_speed_m_s * std::f64::consts::PI / turn_rate_max_rad_s
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn small_dt_tends_to_turn_radius() {
        let m = safety_margin_m(14.0, 0.5, 1e-6);
        assert_relative_eq!(m, 28.0, max_relative = 1e-6);
        assert_relative_eq!(safety_margin_m(14.0, 0.5, 0.0), 28.0, epsilon = 1e-12);
    }

    #[test]
    fn instant_turns_leave_one_step_plus_half_step() {
        // w dt >= pi: the polygon degenerates to a back-and-forth of side V dt, r_d = V dt / 2.
        assert_relative_eq!(
            safety_margin_m(10.0, f64::INFINITY, 2.0),
            30.0,
            epsilon = 1e-12
        );
        assert_relative_eq!(safety_margin_m(10.0, 100.0, 2.0), 30.0, epsilon = 1e-12);
    }

    #[test]
    fn degenerate_inputs_are_defined() {
        assert_eq!(safety_margin_m(f64::NAN, 0.5, 1.0), 0.0);
        assert_eq!(safety_margin_m(-3.0, 0.5, 1.0), 0.0);
        assert_eq!(safety_margin_m(14.0, 0.0, 1.0), f64::INFINITY);
        assert_eq!(safety_margin_m(14.0, f64::NAN, 1.0), f64::INFINITY);
        assert_relative_eq!(safety_margin_m(14.0, 0.5, f64::NAN), 28.0, epsilon = 1e-12);
    }

    /// The claim of the derivation, checked by flying it: a max-rate turn started at the
    /// inflated boundary, heading straight at the centre, never gets inside the real disc.
    #[test]
    fn max_rate_turn_from_the_boundary_stays_outside() {
        let (v, w, dt) = (14.0, 30f64.to_radians(), 1.0);
        let m = safety_margin_m(v, w, dt) - v * dt; // the turn part alone
        for radius in [1.0, 10.0, 45.0, 500.0] {
            let c = glam::DVec2::ZERO;
            let mut p = glam::DVec2::new(radius + m, 0.0);
            let mut heading = std::f64::consts::PI; // at the centre
            for _ in 0..40 {
                heading += w * dt;
                let next = p + glam::DVec2::from_angle(heading) * v * dt;
                // Closest point of the flown chord to the centre.
                let ab = next - p;
                let t = ((c - p).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                assert!((p + ab * t).length() >= radius - 1e-9, "radius {radius}");
                p = next;
            }
        }
    }

    #[test]
    fn underflowing_turn_per_step_is_not_nan() {
        // w dt underflows to 0 (found by tests/it/no_nan.rs): 0 / 0 before.
        let (v, w, dt) = (
            1.334685083295269e-138,
            2.0024497924970703e-308,
            1.2447749297908633e-308,
        );
        let m = safety_margin_m(v, w, dt);
        assert_relative_eq!(m, v / w, max_relative = 1e-12);
        // Still the closed form for ordinary values, and V dt / 2 + V dt past a half turn.
        assert_relative_eq!(safety_margin_m(10.0, 4.0, 1.0), 15.0, max_relative = 1e-12);
        assert!(safety_margin_m(f64::MAX, 1e-300, f64::MAX).is_infinite());
    }
}
