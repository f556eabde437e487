/* fly.c: flies the guidance loop of fig12 wind-2 and fig13 target-5 through the C ABI of
 * standoff-ffi and prints the trajectory; first checks that bad options, null pointers and
 * NaN inputs return error codes. Built and run by crates/ffi/tests/it/main.rs.
 *
 * Output, one line per sample (k = 0 is the start), numbers with 17 significant digits:
 *   traj SCENARIO LAW K X_M Y_M HEADING_RAD AIRSPEED_M_S MODE FEASIBLE
 * then "checks ok N" for the N error checks. Exit status 0 on success, 1 on a failed check.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "standoff.h"

_Static_assert(sizeof(StandoffInput) == 15 * sizeof(double), "StandoffInput is 15 doubles");

static const double PI = 3.14159265358979323846;
static const double TAU = 6.28318530717958647692;

/* Wraps an angle (rad) to (-pi, pi], as standoff_geometry::wrap_angle. */
static double wrap_angle(double a) {
    if (!isfinite(a)) return 0.0;
    if (a > -PI && a <= PI) return a;
    double r = fmod(a, TAU);
    if (r < 0.0) r += TAU;
    return r > PI ? r - TAU : r;
}

static double non_negative(double x) { return x > 0.0 ? x : 0.0; }

/* Speed clamp, as UavLimits::clamp_speed (m/s). */
static double clamp_speed(const StandoffInput *in, double v) {
    double lo = non_negative(in->speed_min_m_s), hi = non_negative(in->speed_max_m_s);
    if (isnan(v)) v = lo;
    if (v < lo) v = lo;
    if (v > hi) v = hi;
    return v;
}

/* Turn-rate limit at airspeed v (rad/s), as UavLimits::turn_rate_limit_rad_s. */
static double turn_rate_limit(const StandoffInput *in, double v) {
    double w = non_negative(in->turn_rate_max_rad_s);
    if (in->min_turn_radius_m > 0.0) {
        double wr = non_negative(v) / in->min_turn_radius_m;
        if (wr < w) w = wr;
    }
    return w;
}

/* The UAV's heading-then-move step, as standoff_guidance::UavState::step: clamp the speed,
 * turn toward the commanded heading by at most the turn limit the short way (an error of
 * exactly pi turns counter-clockwise), wrap, then move dt (V (cos, sin) + wind). */
static void uav_step(StandoffInput *in, const StandoffCommand *cmd) {
    double dt = in->dt_s;
    double v = clamp_speed(in, cmd->airspeed_m_s);
    double max_turn = turn_rate_limit(in, v) * dt;
    double err = wrap_angle(cmd->heading_rad - in->uav_heading_rad);
    if (err < -max_turn) err = -max_turn;
    if (err > max_turn) err = max_turn;
    in->uav_heading_rad = wrap_angle(in->uav_heading_rad + err);
    in->uav_airspeed_m_s = v;
    double vx = v * cos(in->uav_heading_rad) + in->wind_vx_m_s;
    double vy = v * sin(in->uav_heading_rad) + in->wind_vy_m_s;
    in->uav_x_m += dt * vx;
    in->uav_y_m += dt * vy;
}

/* Flies one UAV of a scenario for `steps` samples; returns 0 on success. */
static int fly(const char *scenario, const char *name, uint32_t law_kind, double wind_m_s,
               double wind_toward_deg, double target_m_s, double target_toward_deg, int steps) {
    StandoffOptions opt = {law_kind, 30.0, STANDOFF_DIRECTION_CCW,
                           STANDOFF_INFEASIBLE_RECEDING_HORIZON};
    StandoffLaw *law = NULL;
    if (standoff_law_create(&opt, &law) != STANDOFF_STATUS_OK || law == NULL) {
        fprintf(stderr, "%s %s: create failed\n", scenario, name);
        return 1;
    }
    const double deg = PI / 180.0;
    StandoffInput in;
    memset(&in, 0, sizeof in);
    in.uav_x_m = 100.0;
    in.uav_y_m = 100.0;
    /* Heading away from the target: line of sight to the target plus 180 deg. */
    in.uav_heading_rad = atan2(0.0 - 100.0, 0.0 - 100.0) + 180.0 * deg;
    in.uav_airspeed_m_s = 14.0;
    in.speed_min_m_s = 14.0;
    in.speed_max_m_s = 14.0;
    in.turn_rate_max_rad_s = 30.0 * deg;
    in.min_turn_radius_m = 0.0;
    in.target_vx_m_s = target_m_s * cos(target_toward_deg * deg);
    in.target_vy_m_s = target_m_s * sin(target_toward_deg * deg);
    in.wind_vx_m_s = wind_m_s * cos(wind_toward_deg * deg);
    in.wind_vy_m_s = wind_m_s * sin(wind_toward_deg * deg);
    in.dt_s = 1.0;
    StandoffCommand cmd;
    memset(&cmd, 0, sizeof cmd);
    printf("traj %s %s 0 %.17g %.17g %.17g %.17g 0 1\n", scenario, name, in.uav_x_m,
           in.uav_y_m, in.uav_heading_rad, in.uav_airspeed_m_s);
    for (int k = 1; k <= steps; k++) {
        StandoffStatus st = standoff_law_command(law, &in, &cmd);
        if (st != STANDOFF_STATUS_OK) {
            fprintf(stderr, "%s %s step %d: %s\n", scenario, name, k, standoff_status_name(st));
            standoff_law_destroy(law);
            return 1;
        }
        uav_step(&in, &cmd);
        in.target_x_m += in.dt_s * in.target_vx_m_s;
        in.target_y_m += in.dt_s * in.target_vy_m_s;
        printf("traj %s %s %d %.17g %.17g %.17g %.17g %u %d\n", scenario, name, k, in.uav_x_m,
               in.uav_y_m, in.uav_heading_rad, in.uav_airspeed_m_s, (unsigned)cmd.mode,
               cmd.feasible);
    }
    standoff_law_destroy(law);
    return 0;
}

static int checks = 0, failures = 0;

static void expect(const char *what, StandoffStatus got, StandoffStatus want) {
    checks++;
    if (got != want) {
        failures++;
        fprintf(stderr, "check %s: got %d (%s), want %d (%s)\n", what, (int)got,
                standoff_status_name(got), (int)want, standoff_status_name(want));
    }
}

/* Bad options, null pointers and non-finite inputs give error codes, never a crash. */
static void error_checks(void) {
    StandoffOptions good = {STANDOFF_LAW_TLVFG_PLUS, 30.0, STANDOFF_DIRECTION_CW,
                            STANDOFF_INFEASIBLE_TURN_LIMITED};
    StandoffLaw *law = (StandoffLaw *)&good; /* overwritten with NULL on failure */
    StandoffOptions bad = good;
    bad.radius_m = NAN;
    expect("radius nan", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    checks++;
    if (law != NULL) { failures++; fprintf(stderr, "check: handle not nulled on error\n"); }
    bad = good; bad.radius_m = INFINITY;
    expect("radius inf", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    bad = good; bad.radius_m = 0.0;
    expect("radius 0", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    bad = good; bad.radius_m = -5.0;
    expect("radius < 0", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    bad = good; bad.law = 4;
    expect("law 4", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    bad = good; bad.law = 0xFFFFFFFFu;
    expect("law max", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    bad = good; bad.direction = 2;
    expect("direction 2", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    bad = good; bad.infeasible_orbit = 3;
    expect("infeasible 3", standoff_law_create(&bad, &law), STANDOFF_STATUS_INVALID_OPTIONS);
    expect("null options", standoff_law_create(NULL, &law), STANDOFF_STATUS_NULL_POINTER);
    expect("null out", standoff_law_create(&good, NULL), STANDOFF_STATUS_NULL_POINTER);
    expect("create", standoff_law_create(&good, &law), STANDOFF_STATUS_OK);

    StandoffInput in;
    memset(&in, 0, sizeof in);
    in.uav_x_m = 100.0; in.uav_y_m = 50.0; in.uav_airspeed_m_s = 14.0;
    in.speed_min_m_s = 10.0; in.speed_max_m_s = 20.0; in.turn_rate_max_rad_s = 0.5;
    in.dt_s = 1.0;
    StandoffCommand cmd;
    memset(&cmd, 0, sizeof cmd);
    expect("command", standoff_law_command(law, &in, &cmd), STANDOFF_STATUS_OK);
    checks++;
    if (!(isfinite(cmd.heading_rad) && cmd.airspeed_m_s >= 10.0 && cmd.airspeed_m_s <= 20.0)) {
        failures++; fprintf(stderr, "check: command not finite or out of limits\n");
    }
    expect("null law", standoff_law_command(NULL, &in, &cmd), STANDOFF_STATUS_NULL_POINTER);
    expect("null input", standoff_law_command(law, NULL, &cmd), STANDOFF_STATUS_NULL_POINTER);
    expect("null command", standoff_law_command(law, &in, NULL), STANDOFF_STATUS_NULL_POINTER);
    /* StandoffInput is 15 doubles: poke each in turn through a copy as an array. */
    enum { N_FIELDS = sizeof(StandoffInput) / sizeof(double) };
    double fields[N_FIELDS];
    size_t n = N_FIELDS;
    const double bads[3] = {NAN, INFINITY, -INFINITY};
    for (size_t f = 0; f < n; f++) {
        for (int b = 0; b < 3; b++) {
            StandoffInput broken;
            memcpy(fields, &in, sizeof fields);
            fields[f] = bads[b];
            memcpy(&broken, fields, sizeof broken);
            StandoffCommand before = cmd;
            char what[64];
            snprintf(what, sizeof what, "input field %zu = %g", f, bads[b]);
            expect(what, standoff_law_command(law, &broken, &cmd), STANDOFF_STATUS_INVALID_INPUT);
            checks++;
            if (memcmp(&before, &cmd, sizeof cmd) != 0) {
                failures++; fprintf(stderr, "check %s: command written on error\n", what);
            }
        }
    }
    StandoffInput broken = in;
    broken.dt_s = 0.0;
    expect("dt 0", standoff_law_command(law, &broken, &cmd), STANDOFF_STATUS_INVALID_INPUT);
    broken = in; broken.speed_max_m_s = 5.0;
    expect("speed max < min", standoff_law_command(law, &broken, &cmd),
           STANDOFF_STATUS_INVALID_INPUT);
    broken = in; broken.min_turn_radius_m = -1.0;
    expect("min turn radius < 0", standoff_law_command(law, &broken, &cmd),
           STANDOFF_STATUS_INVALID_INPUT);
    expect("command after errors", standoff_law_command(law, &in, &cmd), STANDOFF_STATUS_OK);
    standoff_law_destroy(law);
    standoff_law_destroy(NULL);
}

int main(void) {
    error_checks();
    if (failures) {
        fprintf(stderr, "%d of %d checks failed\n", failures, checks);
        return 1;
    }
    /* fig12 wind-2: stationary target, wind 2 m/s toward -45 deg, 600 s. */
    if (fly("fig12-wind02", "lvfg", STANDOFF_LAW_LVFG, 2.0, -45.0, 0.0, 0.0, 600)) return 1;
    if (fly("fig12-wind02", "tlvfg", STANDOFF_LAW_TLVFG, 2.0, -45.0, 0.0, 0.0, 600)) return 1;
    if (fly("fig12-wind02", "tlvfg-plus", STANDOFF_LAW_TLVFG_PLUS, 2.0, -45.0, 0.0, 0.0, 600))
        return 1;
    /* fig13 target-5: target 5 m/s toward 18 deg, no wind, 300 s. */
    if (fly("fig13-target05-wind00", "lvfg", STANDOFF_LAW_LVFG, 0.0, -45.0, 5.0, 18.0, 300))
        return 1;
    if (fly("fig13-target05-wind00", "tlvfg", STANDOFF_LAW_TLVFG, 0.0, -45.0, 5.0, 18.0, 300))
        return 1;
    if (fly("fig13-target05-wind00", "tlvfg-plus", STANDOFF_LAW_TLVFG_PLUS, 0.0, -45.0, 5.0,
            18.0, 300))
        return 1;
    printf("checks ok %d\n", checks);
    return 0;
}
