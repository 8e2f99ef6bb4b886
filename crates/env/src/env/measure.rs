//! What a step measures: the torso's state after the physics, the termination flags and every
//! reward term of eq. 14–18 (and the shaping terms), from the simulator's ground truth.

use hexapod_sim::attitude::{body_to_world, relative_to_heading, rpy};
use hexapod_terrain::Obstacle;

use super::HexapodEnv;
use crate::config::VelocityMode;
use crate::detour::{detour_reference, Disc};
use crate::reward::{compute, rim_proximity, RewardInputs, RewardTerms};
use crate::step::StepInfo;

impl HexapodEnv {
    /// Whether a step with these outcomes ends the episode as terminated.
    pub(super) fn ends_episode(&self, fell: bool, in_pit: bool, diverged: bool) -> bool {
        fell || diverged || (self.cfg.termination.pit_entry && in_pit)
    }

    /// Every obstacle's footprint (pit with approach ring, hill base), without allocating.
    fn discs(&self) -> impl Iterator<Item = Disc> + '_ {
        let obs = &self.terrain.obstacles;
        obs.iter().map(|o| Disc { centre: o.centre_m(), radius: o.footprint_radius_m() })
    }

    /// The largest rim proximity of any sole to any pit (the `rim` reward term's raw value).
    fn rim_proximity(&self, feet_xy: &[[f64; 2]; 6]) -> f64 {
        let pits = self.terrain.obstacles.iter().filter_map(|o| match o {
            Obstacle::Pit(p) => Some(p),
            Obstacle::Hill(_) => None,
        });
        pits.flat_map(|p| {
            feet_xy
                .iter()
                .map(move |f| rim_proximity(p.distance(f[0], f[1]), p.rim_radius_m, p.outer_radius_m()))
        })
        .fold(0.0, f64::max)
    }

    /// Torso height above the terrain under it [m].
    pub(super) fn height_above_ground(&self) -> f64 {
        let p = self.sim.torso_pos();
        p[2] - self.terrain.heightmap.height_at_mujoco(p[0], p[1])
    }

    /// Every reward term of the state just reached (torso `quat`, its roll/pitch/yaw `angles`,
    /// its velocity `[forward, lateral]` along the start heading [m/s], its `height` above the
    /// ground [m]), after `action`.
    fn reward_terms(
        &self,
        action: &[f32],
        (quat, angles): ([f64; 4], [f64; 3]),
        heading_vel: [f64; 2],
        height: f64,
        (terminated, rim): (bool, f64),
    ) -> RewardTerms {
        let ep = self.episode.as_ref().expect("reward runs inside an episode");
        let sim = &self.sim;
        let qvel = sim.data().qvel();
        let (vx, vy, vz) = (qvel[0], qvel[1], qvel[2]);
        let [forward, lateral] = heading_vel;
        let pos = sim.torso_pos();
        // v of eq. 15, the heading eq. 16 is taken against, the lateral velocity, the drift, and
        // whether nothing felt deflects the way (cruising). Outside `detour` the drift runs
        // across the direction eq. 15 pays, and only the reference's `deflected` flag is used.
        let r = detour_reference([pos[0], pos[1]], ep.goal, self.discs(), &self.cfg.detour);
        let unfelt = |across: f64| if r.deflected { (0.0, false) } else { (across, true) };
        let (v, heading_ref, lateral, (drift, cruising)) = match self.cfg.velocity {
            VelocityMode::Forward => (forward, ep.yaw0, lateral, unfelt(lateral)),
            VelocityMode::Horizontal => (vx.hypot(vy), ep.yaw0, lateral, (0.0, false)),
            VelocityMode::Goal => {
                let b = (ep.goal[1] - pos[1]).atan2(ep.goal[0] - pos[0]);
                (vx * b.cos() + vy * b.sin(), b, lateral, unfelt(vy * b.cos() - vx * b.sin()))
            }
            VelocityMode::Detour => {
                let (d, h) = (r.velocity, r.heading);
                let across = vy * d[0] - vx * d[1];
                (vx * d[0] + vy * d[1], h[1].atan2(h[0]), across, unfelt(across))
            }
        };
        let w_obstacle = self.cfg.reward.obstacle.unwrap_or_else(|| ep.task.default_obstacle_weight());
        let joint_vel = sim.joint_velocities();
        let x = RewardInputs {
            v,
            v_target: self.cfg.v_target,
            q_w: relative_to_heading(quat, heading_ref)[0],
            roll: angles[0],
            pitch: angles[1],
            vz,
            h_rate: (height - ep.height) / self.dt(),
            v_lat: lateral,
            v_horizontal: vx.hypot(vy),
            rim,
            v_drift: drift,
            cruising,
            action,
            prev_action: &ep.prev_action[..self.act_dim],
            torque: &sim.data().actuator_force()[..18],
            qvel: &joint_vel,
            terminated,
        };
        compute(&self.cfg.reward, w_obstacle, &x)
    }

    pub(super) fn measure(&self, action: &[f32]) -> (StepInfo, f64) {
        let ep = self.episode.as_ref().expect("measure runs inside an episode");
        let sim = &self.sim;
        let (pos, quat) = (sim.torso_pos(), sim.torso_quat());
        let angles = rpy(quat);
        let qvel = sim.data().qvel();
        let (s, c) = ep.yaw0.sin_cos();
        let forward = c * qvel[0] + s * qvel[1];
        let lateral = -s * qvel[0] + c * qvel[1];
        let ground_z = self.terrain.heightmap.height_at_mujoco(pos[0], pos[1]);
        let t = &self.cfg.termination;
        let fell = pos[2] - ground_z < t.min_height
            || angles[0].abs() > t.max_tilt
            || angles[1].abs() > t.max_tilt
            || (t.torso_contact && sim.torso_touches_ground());
        let acc = sim.sensor::<3>(sim.indices().imu_adr[2]);
        let mut feet_xy = [[0.0; 2]; 6];
        for (f, g) in feet_xy.iter_mut().zip(sim.indices().foot_geoms) {
            let p = sim.data().geom_xpos()[g];
            *f = [p[0], p[1]];
        }
        let inside = |x: f64, y: f64| self.terrain.inside_pit(x, y);
        let in_pit = inside(pos[0], pos[1]) || feet_xy.iter().any(|f| inside(f[0], f[1]));
        let diverged = sim.diverged();
        let terminated = self.ends_episode(fell, in_pit, diverged);
        let rim = self.rim_proximity(&feet_xy);
        let terms = self.reward_terms(
            action,
            (quat, angles),
            [forward, lateral],
            pos[2] - ground_z,
            (terminated, rim),
        );
        let info = StepInfo {
            terms,
            t: self.gait_clock().expect("measure runs inside an episode").0,
            forward_speed: forward,
            pos,
            rpy: angles,
            ground_z,
            vert_acc: body_to_world(quat, acc)[2] - 9.81,
            feet_xy,
            joints: sim.joint_angles(),
            fell,
            in_pit,
            diverged,
        };
        (info, terms.total)
    }
}
