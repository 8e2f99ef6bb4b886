//! How much of the walk's vertical std a blind robot can remove: the evaluator's metric is the
//! spread of `z − ground(torso)`, the torso's height above the ground point under it. A body
//! that feels only its feet can at best hold a steady height above the plane through its six
//! footholds; what is left is the gap between that plane and the ground under the torso, which
//! relief smaller than the leg span opens. Per episode this prints the detrended std [mm] of
//! the metric, of the height above the foot plane, and of the gap (docs/experiments/walk.md, EXP-walk-06).
//! With a fourth argument `rows` it prints per step the torso height, the ground under it and the
//! ground under each foot and the feet's (x, y) [m], for fitting other estimators (scripts/height-floor.py).
//! `cargo run --release -p hexapod-train --example height_probe -- POLICY.safetensors|tripod|prior SEED EPISODES [rows]`
//! (`prior`: the gait prior with a zero residual; `HEXAPOD_FOLLOW=0.01` adds terrain following).

use hexapod_env::gait_prior::GaitPriorConfig;
use hexapod_env::terrain_follow::plane_at;
use hexapod_env::{EnvConfig, TaskKind};
use hexapod_eval::stats::{detrend_linear, std_pop};
use hexapod_rl::export::ExportedPolicy;
use hexapod_sim::gait::TripodParams;
use hexapod_train::evaluate::{evaluate, Episode, PolicyController, PriorController, TripodController};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: height_probe POLICY.safetensors|tripod|prior SEED EPISODES [rows]";
    let who = args.get(1).ok_or(usage)?;
    let seed: u64 = args.get(2).ok_or(usage)?.parse()?;
    let episodes: usize = args.get(3).ok_or(usage)?.parse()?;
    // HEXAPOD_FOLLOW=<max lift, m> turns terrain following on (the prior and policies only).
    let follow: Option<f64> = std::env::var("HEXAPOD_FOLLOW").ok().map(|v| v.parse()).transpose()?;
    let with_follow = |mut cfg: EnvConfig| {
        if let Some(m) = follow {
            cfg.gait_prior.terrain_follow = true;
            cfg.gait_prior.follow_max_lift = m;
        }
        cfg
    };
    let eps = match who.as_str() {
        "tripod" => {
            let cfg = EnvConfig { task: TaskKind::Walk, ..EnvConfig::default() };
            evaluate(&cfg, &mut TripodController::new(TripodParams::fast()), seed, episodes)?.1
        }
        "prior" => {
            let gait_prior = GaitPriorConfig { enabled: true, ..Default::default() };
            let cfg = with_follow(EnvConfig { task: TaskKind::Walk, gait_prior, ..EnvConfig::default() });
            evaluate(&cfg, &mut PriorController { name: "prior".into() }, seed, episodes)?.1
        }
        _ => {
            let mut policy = ExportedPolicy::load(std::path::Path::new(who))?;
            let env = policy.meta.extra.get("env").ok_or("policy records no env config")?.clone();
            let cfg = with_follow(EnvConfig { task: TaskKind::Walk, ..serde_json::from_value(env)? });
            let mut ctrl = PolicyController { policy: &mut policy, name: "policy".into() };
            evaluate(&cfg, &mut ctrl, seed, episodes)?.1
        }
    };
    if args.get(4).map(String::as_str) == Some("rows") {
        print_rows(&eps);
        return Ok(());
    }
    println!("ep,metric_mm,above_foot_plane_mm,plane_gap_mm,above_foot_mean_mm,mean_gap_mm");
    let mut sums = [0.0; 5];
    for (k, ep) in eps.iter().enumerate() {
        let s = spreads(ep);
        for (a, b) in sums.iter_mut().zip(s) {
            *a += b / eps.len() as f64;
        }
        println!("{k},{:.2},{:.2},{:.2},{:.2},{:.2}", s[0], s[1], s[2], s[3], s[4]);
    }
    println!("mean,{:.2},{:.2},{:.2},{:.2},{:.2}", sums[0], sums[1], sums[2], sums[3], sums[4]);
    Ok(())
}

/// Per step: episode, time [s], torso (x, y, z), ground under the torso and under each foot, feet (x, y) [m].
fn print_rows(eps: &[Episode]) {
    println!("ep,t,x,y,z,gc,g0,g1,g2,g3,g4,g5,fx0,fy0,fx1,fy1,fx2,fy2,fx3,fy3,fx4,fy4,fx5,fy5");
    for (k, ep) in eps.iter().enumerate() {
        let hm = &ep.terrain.heightmap;
        for r in &ep.trace.rows {
            let g: Vec<String> =
                r.feet_xy.iter().map(|f| format!("{:.6}", hm.height_at_mujoco(f[0], f[1]))).collect();
            let f: Vec<String> = r.feet_xy.iter().map(|f| format!("{:.5},{:.5}", f[0], f[1])).collect();
            let (p, gz) = (r.pos, r.ground_z);
            println!(
                "{k},{:.2},{:.5},{:.5},{:.6},{gz:.6},{},{}",
                r.t,
                p[0],
                p[1],
                p[2],
                g.join(","),
                f.join(",")
            );
        }
    }
}

/// Detrended std [mm] of: z − g(torso), z − plane(torso), plane(torso) − g(torso),
/// z − mean g(feet), mean g(feet) − g(torso).
fn spreads(ep: &Episode) -> [f64; 5] {
    let hm = &ep.terrain.heightmap;
    let mut cols: [Vec<f64>; 5] = Default::default();
    let t: Vec<f64> = ep.trace.rows.iter().map(|r| r.t).collect();
    for r in &ep.trace.rows {
        let g: Vec<[f64; 3]> =
            r.feet_xy.iter().map(|f| [f[0], f[1], hm.height_at_mujoco(f[0], f[1])]).collect();
        let plane = plane_at(&g, r.pos).unwrap_or(f64::NAN);
        let mean = g.iter().map(|p| p[2]).sum::<f64>() / g.len() as f64;
        let z = r.pos[2];
        let vals = [z - r.ground_z, z - plane, plane - r.ground_z, z - mean, mean - r.ground_z];
        for (c, v) in cols.iter_mut().zip(vals) {
            c.push(v);
        }
    }
    cols.map(|c| 1000.0 * std_pop(&detrend_linear(&t, &c)))
}
