//! Waypoint models: every waypoint at its time and speed (paper figure 11).

use approx::assert_abs_diff_eq;
use glam::DVec2;
use standoff_targets::{SpeedWaypoints, TargetModel, TimedWaypoints, paper};

use crate::rng;

#[test]
fn timed_waypoints_hit_every_waypoint_on_time() {
    let pts = paper::FIGURE_11_WAYPOINTS;
    let times = paper::FIGURE_11_TIMES_S;
    // Step at 0.1 s: t_i = 10 k steps, so the sample at step 10 t_i is at t_i to rounding.
    let mut target = TimedWaypoints::new(pts, times).unwrap();
    let mut r = rng(0);
    let dt = 0.1;
    let mut step = 0usize;
    for (p, &t) in pts.iter().zip(times.iter()) {
        let k = (t / dt).round() as usize;
        while step < k {
            target.advance(dt, &mut r);
            step += 1;
        }
        assert_abs_diff_eq!(target.elapsed_s(), t, epsilon = 1e-9);
        // Position error at most (speed < 14 m/s) * 1e-9 s.
        assert!(
            target.state().pos.distance(*p) < 14e-9,
            "waypoint at t = {t}"
        );
        // The direct evaluation hits the waypoint exactly.
        assert!(target.state_at(t).pos.distance(*p) < 1e-12);
    }
    // Within 1e-9 s of each t_i the target is within (max speed) * 1e-9 m of the waypoint,
    // i.e. it reaches it at t_i and not earlier or later.
    let max_speed = (0..5)
        .map(|i| pts[i].distance(pts[i + 1]) / (times[i + 1] - times[i]))
        .fold(0.0, f64::max);
    for (p, &t) in pts.iter().zip(times.iter()) {
        for dt in [-1e-9, 1e-9] {
            let d = target.state_at(t + dt).pos.distance(*p);
            assert!(d <= max_speed * 1e-9 * (1.0 + 1e-3), "t = {t}: {d}");
        }
    }
}

#[test]
fn timed_waypoints_speed_is_distance_over_time() {
    let pts = paper::FIGURE_11_WAYPOINTS;
    let times = paper::FIGURE_11_TIMES_S;
    let target = TimedWaypoints::new(pts, times).unwrap();
    for i in 0..5 {
        let mid = 0.5 * (times[i] + times[i + 1]);
        let expected = pts[i].distance(pts[i + 1]) / (times[i + 1] - times[i]);
        assert_abs_diff_eq!(target.state_at(mid).vel.length(), expected, epsilon = 1e-12);
        // Velocity points from waypoint i to i + 1.
        let dir = (pts[i + 1] - pts[i]).normalize();
        assert_abs_diff_eq!(
            target.state_at(mid).vel.normalize().dot(dir),
            1.0,
            epsilon = 1e-12
        );
    }
}

#[test]
fn timed_waypoints_stop_at_the_last() {
    let mut target =
        TimedWaypoints::new(paper::FIGURE_11_WAYPOINTS, paper::FIGURE_11_TIMES_S).unwrap();
    let mut r = rng(0);
    for _ in 0..100 {
        target.advance(1.0, &mut r);
    }
    assert_eq!(target.state().pos, DVec2::new(-300.0, 200.0));
    assert_eq!(target.state().vel, DVec2::ZERO);
}

#[test]
fn speed_waypoints_drive_each_segment_at_its_speed() {
    let pts = paper::FIGURE_11_WAYPOINTS;
    let speeds = paper::FIGURE_11_SPEEDS_M_S;
    let target = SpeedWaypoints::new(pts, speeds).unwrap();
    let arrivals = target.arrival_times_s();
    let mut t = 0.0;
    for i in 0..5 {
        // Arrival time worked out from length / speed.
        assert_abs_diff_eq!(arrivals[i], t, epsilon = 1e-12);
        t += pts[i].distance(pts[i + 1]) / speeds[i];
        // Everywhere inside segment i the speed is speeds[i].
        for frac in [0.01, 0.5, 0.99] {
            let ti = arrivals[i] + frac * (t - arrivals[i]);
            assert_abs_diff_eq!(target.state_at(ti).vel.length(), speeds[i], epsilon = 1e-12);
        }
    }
    assert_abs_diff_eq!(arrivals[5], t, epsilon = 1e-12);
    for (p, &ta) in pts.iter().zip(arrivals) {
        assert!(target.state_at(ta).pos.distance(*p) < 1e-12);
    }
}

#[test]
fn speed_waypoints_stepped_reach_the_end_and_stop() {
    let mut target =
        SpeedWaypoints::new(paper::FIGURE_11_WAYPOINTS, paper::FIGURE_11_SPEEDS_M_S).unwrap();
    let total = *target.arrival_times_s().last().unwrap();
    let mut r = rng(0);
    let steps = (total / 0.5).ceil() as usize + 10;
    let mut last = target.state().pos;
    for _ in 0..steps {
        target.advance(0.5, &mut r);
        let pos = target.state().pos;
        // Never faster than the fastest segment (15 m/s).
        assert!(pos.distance(last) <= 15.0 * 0.5 + 1e-9);
        last = pos;
    }
    assert_eq!(target.state().pos, DVec2::new(-300.0, 200.0));
    assert_eq!(target.state().vel, DVec2::ZERO);
}
