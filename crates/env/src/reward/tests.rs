use super::*;

#[test]
fn speed_reward_at_target_and_rest() {
    let vt = 0.4;
    assert!((speed_reward(vt, vt) - (1.0 - 1.0 / (vt + 1.0))).abs() < 1e-12);
    assert!(speed_reward(0.0, vt).abs() < 1e-12);
    assert!(speed_reward(0.9, vt) < 0.0);
}

#[test]
fn heading_penalty_hand_values() {
    assert_eq!(heading_penalty(1.0), 0.0);
    assert_eq!(heading_penalty(-1.0), 0.0);
    // 90° yaw: q_w = cos(45°) → √2·π/4.
    let qw = std::f64::consts::FRAC_PI_4.cos();
    assert!((heading_penalty(qw) - std::f64::consts::SQRT_2 * std::f64::consts::FRAC_PI_4).abs() < 1e-12);
}

#[test]
fn obstacle_penalty_hand_value() {
    assert!((obstacle_penalty(0.1, 0.2) - (0.8f64.powi(2) + 0.3f64.powi(2))).abs() < 1e-12);
}

#[test]
fn walk_and_avoid_totals() {
    assert!((walk_reward(10.0, 0.2, 0.7, 0.5) - 1.65).abs() < 1e-12);
    assert!((avoid_reward(1.65, 0.4) - 1.25).abs() < 1e-12);
}

#[test]
fn shaping_terms_hand_values() {
    assert!((action_rate_penalty(&[1.0, 0.5], &[0.0, 0.0]) - 1.25).abs() < 1e-12);
    assert!((power_penalty(&[2.0, -1.0], &[1.0, 3.0]) - 5.0).abs() < 1e-12);
    assert_eq!(vertical_velocity_penalty(-0.3), 0.09);
    assert!((height_rate_penalty(-0.02) - 4e-4).abs() < 1e-15);
    assert_eq!(lateral_velocity_penalty(0.5), 0.25);
    assert_eq!((termination_penalty(true), termination_penalty(false)), (1.0, 0.0));
    assert_eq!((stall_penalty(0.0, 0.4), stall_penalty(0.1, 0.4), stall_penalty(0.5, 0.4)), (1.0, 0.75, 0.0));
}

#[test]
fn rim_proximity_across_the_approach_ring() {
    // Ring from the rim at 0.3 m to its outer edge at 0.55 m.
    let p = |d| rim_proximity(d, 0.3, 0.55);
    assert_eq!((p(0.8), p(0.55), p(0.3), p(0.1)), (0.0, 0.0, 1.0, 1.0));
    assert!((p(0.425) - 0.5).abs() < 1e-12);
    assert!((p(0.5) - 0.2).abs() < 1e-12);
    // A cliff (no ring): 1 inside the rim, 0 outside.
    assert_eq!((rim_proximity(0.29, 0.3, 0.3), rim_proximity(0.31, 0.3, 0.3)), (1.0, 0.0));
}

#[test]
fn total_is_the_sum_of_weighted_terms_on_random_states() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let w = RewardWeights {
        action_rate: 0.3,
        power: 0.01,
        vertical_velocity: 2.0,
        height_rate: 3.0,
        lateral_velocity: 1.5,
        termination: 50.0,
        stall: 2.0,
        rim: 4.0,
        drift: 30.0,
        cruise: 0.7,
        ..Default::default()
    };
    for _ in 0..1000 {
        let a: Vec<f32> = (0..18).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let p: Vec<f32> = (0..18).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let tq: Vec<f64> = (0..18).map(|_| rng.gen_range(-3.0..3.0)).collect();
        let qv: Vec<f64> = (0..18).map(|_| rng.gen_range(-5.0..5.0)).collect();
        let x = RewardInputs {
            v: rng.gen_range(-1.0..1.0),
            v_target: 0.4,
            q_w: rng.gen_range(-1.0..1.0),
            roll: rng.gen_range(-1.0..1.0),
            pitch: rng.gen_range(-1.0..1.0),
            vz: rng.gen_range(-1.0..1.0),
            h_rate: rng.gen_range(-0.5..0.5),
            v_lat: rng.gen_range(-1.0..1.0),
            v_horizontal: rng.gen_range(0.0..1.0),
            rim: rng.gen_range(0.0..1.0),
            v_drift: rng.gen_range(-0.5..0.5),
            cruising: rng.gen_bool(0.5),
            action: &a,
            prev_action: &p,
            torque: &tq,
            qvel: &qv,
            terminated: rng.gen_bool(0.1),
        };
        let t = compute(&w, rng.gen_range(0.0..2.0), &x);
        let sum: f64 = t.named().iter().map(|(_, v)| v).sum();
        assert!((t.total - sum).abs() < 1e-9, "{t:?}");
    }
}

#[test]
fn drift_is_charged_only_through_its_input() {
    let w = RewardWeights { drift: 30.0, ..Default::default() };
    let x = RewardInputs { v_target: 0.4, q_w: 1.0, v_lat: 0.1, v_drift: 0.1, ..Default::default() };
    let t = compute(&w, 0.0, &x);
    assert!((t.drift_raw - 0.01).abs() < 1e-15 && (t.drift + 0.3).abs() < 1e-12, "{t:?}");
    // Deflected by a felt obstacle (v_drift = 0): the same sideways velocity is free.
    let t = compute(&w, 0.0, &RewardInputs { v_drift: 0.0, ..x });
    assert_eq!((t.drift_raw, t.drift), (0.0, 0.0));
}

#[test]
fn cruise_charges_a_slow_walk_only_before_anything_is_felt() {
    let w = RewardWeights { stall: 0.5, cruise: 0.5, ..Default::default() };
    let x = RewardInputs { v_target: 0.4, q_w: 1.0, v_horizontal: 0.3, cruising: true, ..Default::default() };
    let t = compute(&w, 0.0, &x);
    // 1 − 0.3/0.4 = 0.25 for both terms: stall + cruise = 1.0 × 0.25.
    assert!((t.cruise_raw - 0.25).abs() < 1e-12 && (t.cruise + 0.125).abs() < 1e-12, "{t:?}");
    assert!((t.stall + t.cruise + 0.25).abs() < 1e-12, "{t:?}");
    // A felt obstacle deflects the way: only `stall` charges the same slow walk.
    let t = compute(&w, 0.0, &RewardInputs { cruising: false, ..x });
    assert_eq!((t.cruise_raw, t.cruise), (0.0, 0.0));
    assert!((t.stall + 0.125).abs() < 1e-12, "{t:?}");
    assert_eq!(cruise_penalty(0.5, 0.4, true), 0.0);
}

#[test]
fn default_weights_are_the_papers_reward() {
    let w = RewardWeights::default();
    let x = RewardInputs { v: 0.3, v_target: 0.4, q_w: 0.99, roll: 0.1, pitch: -0.05, ..Default::default() };
    let t = compute(&w, 1.0, &x);
    let r_t = walk_reward(10.0, speed_reward(0.3, 0.4), 0.7, heading_penalty(0.99));
    assert!((t.total - avoid_reward(r_t, obstacle_penalty(0.1, -0.05))).abs() < 1e-12);
}
