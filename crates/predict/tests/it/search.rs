//! The horizon search's joint plans (eq. J1-J2): without teammates exactly the single-UAV
//! plan; the team's gain never negative and never above the UAV's own score; a branch a
//! teammate already covers is left to it.

use glam::DVec2;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use standoff_predict::{
    HorizonSearch, ParticlePredictor, PredictorConfig, SearchSettings, SearchUav, TargetPrior,
    TeammateView,
};

use crate::common::{motion, street_grid};

/// A lost target's cloud on a 100 m street grid: 200 particles from the junction at
/// (`x`, `y`) blocks, spread for `spread_s` without a look.
fn lost_cloud(x: usize, y: usize, spread_s: usize, seed: u64) -> (ParticlePredictor, Pcg64) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let prior = TargetPrior {
        pos: DVec2::new(100.0 * x as f64, 100.0 * y as f64),
        pos_std_m: 5.0,
        vel: DVec2::ZERO,
        vel_std_m_s: 0.5,
    };
    let config = PredictorConfig {
        particle_count: 200,
        ..PredictorConfig::default()
    };
    let mut pf =
        ParticlePredictor::road(street_grid(6, 100.0), motion(), &prior, &config, &mut rng)
            .unwrap();
    for _ in 0..spread_s {
        pf.predict(1.0, &mut rng);
    }
    (pf, rng)
}

fn searcher(pos: DVec2, heading_rad: f64, pd: f64) -> SearchUav {
    SearchUav {
        pos,
        heading_rad,
        speed_max_m_s: 20.0,
        turn_rate_max_rad_s: 30f64.to_radians(),
        wind_vel: DVec2::new(3.0, -2.0),
        fov_radius_m: 50.0,
        detection_probability: pd,
    }
}

#[test]
fn with_no_teammates_the_joint_plan_is_the_plan_and_its_path_is_kept() {
    let (pf, rng) = lost_cloud(2, 2, 20, 3);
    let uav = searcher(DVec2::new(50.0, 60.0), 0.3, 0.7);
    let mut a = HorizonSearch::new(SearchSettings::default());
    let mut b = a.clone();
    let (mut ra, mut rb) = (rng.clone(), rng);
    for _ in 0..3 {
        let pa = a.plan(&pf, &uav, &mut ra);
        let pb = b.plan_joint(&pf, &uav, &[], &mut rb);
        assert_eq!(pa, pb);
        assert_eq!(a.path(), b.path());
    }
    assert_eq!(a.path().len(), a.steps());
    assert_eq!(a.steps(), 7);
}

#[test]
fn a_branch_a_sure_teammate_already_covers_is_left_to_it() {
    let (pf, rng) = lost_cloud(2, 2, 15, 8);
    let uav = searcher(DVec2::new(200.0, 60.0), 1.2, 0.7);
    let mut own = HorizonSearch::new(SearchSettings::default());
    let solo = own.plan(&pf, &uav, &mut rng.clone()).unwrap();
    // A teammate with a sure sensor flying exactly the UAV's own plan.
    let path = own.path().to_vec();
    let teammate = TeammateView {
        centres: &path,
        fov_radius_m: 50.0,
        detection_probability: 1.0,
    };
    let mut joint = HorizonSearch::new(SearchSettings::default());
    let plan = joint
        .plan_joint(&pf, &uav, &[teammate], &mut rng.clone())
        .unwrap();
    assert!(solo.score > 0.05, "{solo:?}");
    assert!(
        (plan.goal - solo.goal).length() > 50.0,
        "the joint plan takes another branch: {plan:?} against {solo:?}"
    );
    assert!(plan.score > 0.0 && plan.score < solo.score, "{plan:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, rng_seed: proptest::test_runner::RngSeed::Fixed(17), ..ProptestConfig::default() })]

    /// The team's gain (eq. J2) over random clouds, UAVs and teammates: in [0, 1] and never
    /// above the UAV's own score for a fresh search on the same subsample (a view added to a
    /// team can only add the weight the others leave uncovered: the score is submodular).
    #[test]
    fn the_teams_gain_is_never_negative_nor_above_the_own_score(
        x in 1usize..5, y in 1usize..5, spread_s in 0usize..40, seed in any::<u64>(),
        ux in -100.0..600.0f64, uy in -100.0..600.0f64, heading in -3.2..3.2f64,
        pd in 0.1..=1.0f64,
        teammates in prop::collection::vec(
            (prop::collection::vec((-100.0..600.0f64, -100.0..600.0f64), 0..9),
             10.0..80.0f64, 0.0..=1.0f64),
            1..4),
    ) {
        let (pf, rng) = lost_cloud(x, y, spread_s, seed);
        let uav = searcher(DVec2::new(ux, uy), heading, pd);
        let paths: Vec<Vec<DVec2>> = teammates
            .iter()
            .map(|(c, _, _)| c.iter().map(|&(a, b)| DVec2::new(a, b)).collect())
            .collect();
        let views: Vec<TeammateView<'_>> = paths
            .iter()
            .zip(&teammates)
            .map(|(c, &(_, r, p))| TeammateView { centres: c, fov_radius_m: r, detection_probability: p })
            .collect();
        let solo = HorizonSearch::new(SearchSettings::default()).plan(&pf, &uav, &mut rng.clone());
        let mut search = HorizonSearch::new(SearchSettings::default());
        let joint = search.plan_joint(&pf, &uav, &views, &mut rng.clone());
        prop_assert_eq!(solo.is_some(), joint.is_some());
        if let (Some(solo), Some(joint)) = (solo, joint) {
            prop_assert!((0.0..=1.0).contains(&joint.score), "{joint:?}");
            prop_assert!(joint.score <= solo.score + 1e-12, "{joint:?} {solo:?}");
            prop_assert!((0.0..=1.0).contains(&joint.detection_probability));
            prop_assert!(joint.aim.is_finite() && joint.goal.is_finite());
            prop_assert_eq!(search.path().len(), search.steps());
        }
    }
}
