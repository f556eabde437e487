//! The simulator loop reproduces Prop. 3: LVFG settles at `asb_lvfg` above the circle,
//! T+LVFG stays between `asb_bound_tlvfg` and the worst entry phase, far below LVFG.

use std::path::Path;

use standoff_guidance::{asb_bound_tlvfg, asb_lvfg};

/// LVFG and T+LVFG side by side around a stationary target, V = 14 m/s, 30 deg/s.
fn scenario(radius_m: f64, dt_s: f64) -> String {
    let uav = |law: &str| {
        format!(
            "[[uavs]]\nname = \"{law}\"\nlaw = \"{law}\"\nposition_m = [300.0, 200.0]\n\
             relative_heading_deg = 90.0\nspeed_m_s = 14.0\nturn_rate_max_deg_s = 30.0\n\
             standoff_radius_m = {radius_m}\n\n"
        )
    };
    format!(
        "[sim]\ndt_s = {dt_s}\nduration_s = 2000.0\n\n[metrics]\nsteady_state_from_s = 1000.0\n\n\
         [target]\nmodel = \"stationary\"\nposition_m = [0.0, 0.0]\n\n{}{}",
        uav("lvfg"),
        uav("tlvfg")
    )
}

#[test]
fn lvfg_settles_at_prop3_ii_and_tlvfg_far_below_it() {
    for radius_m in [30.0, 40.0, 60.0, 100.0] {
        for dt_s in [0.5, 1.0, 2.0] {
            let text = scenario(radius_m, dt_s);
            let s = standoff_sim::parse_scenario(&text, Path::new("prop3.toml")).unwrap();
            let r = standoff_sim::run(&s);
            let lvfg = r.summary.uavs[0].metrics.asb_m.unwrap();
            let tlvfg = r.summary.uavs[1].metrics.asb_m.unwrap();
            let want = asb_lvfg(radius_m, 14.0, dt_s);
            let rel = (lvfg - want).abs() / want;
            assert!(
                rel <= 1e-3,
                "R = {radius_m}, dt = {dt_s}: LVFG {lvfg} vs asb_lvfg {want} (rel {rel:.2e})"
            );
            let bound = asb_bound_tlvfg(radius_m, 14.0, dt_s);
            eprintln!(
                "R {radius_m} dt {dt_s}: lvfg {lvfg:.4} asb_lvfg {want:.4} rel {rel:.1e} \
                 tlvfg {tlvfg:.4} bound {bound:.4}"
            );
            // T+LVFG on the circle flies the tangent from each sample: with `t` the tangent
            // length at one sample and L = V dt, the next sample's tangent length is L - t,
            // so the samples alternate between distances sqrt(R^2 + t^2) and
            // sqrt(R^2 + (L - t)^2). Their mean bias is smallest, Prop. 3(i)'s value, at
            // t = L / 2 and largest, (sqrt(R^2 + L^2) - R) / 2, at t = 0: Prop. 3(i) is the
            // best case over the entry phase, not an upper bound.
            let l = 14.0 * dt_s;
            let worst = 0.5 * ((radius_m * radius_m + l * l).sqrt() - radius_m);
            assert!(
                tlvfg >= bound * (1.0 - 1e-3) && tlvfg <= worst * (1.0 + 1e-3),
                "R = {radius_m}, dt = {dt_s}: T+LVFG {tlvfg} outside [{bound}, {worst}]"
            );
            assert!(
                tlvfg < lvfg / 3.0,
                "R = {radius_m}, dt = {dt_s}: T+LVFG {tlvfg} not below a third of LVFG {lvfg}"
            );
            if radius_m == 40.0 && dt_s == 1.0 {
                // The paper's LVFG number at R = 40 m, dt = 1 s: 6.5 m.
                assert!(
                    (lvfg - 6.545).abs() < 0.01,
                    "LVFG {lvfg} at R = 40 m, dt = 1 s"
                );
            }
        }
    }
}
