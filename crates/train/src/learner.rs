//! The three learners behind one interface for the training driver: build from a config,
//! advance a chunk of env steps, checkpoint, export, act for evaluation.

use std::ops::ControlFlow;
use std::path::Path;

use hexapod_env::obs::ObsLayout;
use hexapod_rl::checkpoint::{self, Checkpoint};
use hexapod_rl::{
    ActorArch, OffPolicyTrainer, Policy, Ppo, PpoTrainer, Sac, SacConfig, Td3, Td3Config, TrainEvent,
};

use crate::adapter::RlEnv;
use crate::blind::BlindActor;
use crate::config::{ActorChoice, Algo, TrainConfig};
use crate::guide::{Guide, Guided};
use crate::teacher::ObstacleCols;
use crate::TrainError;

/// Scalars of one update, by name (from the learner's losses struct).
pub type Scalars = Vec<(String, f64)>;

fn scalars(v: &impl serde::Serialize) -> Scalars {
    match serde_json::to_value(v) {
        Ok(serde_json::Value::Object(m)) => {
            m.into_iter().filter_map(|(k, v)| Some((k, v.as_f64()?))).collect()
        }
        _ => Vec::new(),
    }
}

/// A learner and its loop state.
pub enum Learner {
    /// SAC, with the guide of its exploration (`[guide]`) if any.
    Sac(Box<Sac>, Box<OffPolicyTrainer>, Option<Box<Guide>>),
    /// TD3.
    Td3(Box<Td3>, Box<OffPolicyTrainer>),
    /// PPO.
    Ppo(Box<Ppo>, Box<PpoTrainer>),
    /// DAgger: the blind student, its loop, the teacher.
    Dagger(Box<hexapod_rl::Dagger>, Box<hexapod_rl::DaggerTrainer>, Box<crate::teacher::Teacher>),
}

/// The guide of `cfg`'s exploration on `env`'s frame, if `guide.policy` names one (its draws
/// derive from `cfg.seed`, not the reset seed, so a resumed run draws alike); errors name the
/// file and `guide.policy`.
fn guide_of(cfg: &TrainConfig, env: &RlEnv) -> Result<Option<Guide>, TrainError> {
    let Some(path) = cfg.guide.policy.as_ref() else { return Ok(None) };
    cfg.guide.validate().map_err(|reason| TrainError::Config { path: path.clone(), reason })?;
    let policy = crate::distill::load_frame_policy("guide.policy", path, env, &cfg.env.obs)?;
    let Some(cols) = ObstacleCols::of(env.inner().first().layout()) else {
        return Err(TrainError::Config {
            path: path.clone(),
            reason: "guide.policy: the guide acts near obstacles; the frame needs the obstacle slice: set `env.obs.privileged`".into(),
        });
    };
    Ok(Some(Guide::new(policy, cols, cfg.guide.clone(), cfg.seed ^ 0x0067_7569_6465)))
}

fn actor_for(choice: ActorChoice, own: &ActorArch, layout: &ObsLayout) -> ActorArch {
    match choice {
        ActorChoice::Paper => ActorArch::paper(layout.group("torso"), layout.group("legs")),
        // Replaced by the resolved blind actor (`Learner::new`).
        ActorChoice::Config | ActorChoice::Blind => own.clone(),
    }
}

impl Learner {
    /// Build the learner of `cfg.algo` for `env` (resetting it with `seed`).
    /// With `blind` (the resolved blind actor; `env` then carries its window) SAC's actor and
    /// critics are the blind ones.
    pub fn new(
        cfg: &TrainConfig,
        env: &mut RlEnv,
        seed: u64,
        blind: Option<&BlindActor>,
    ) -> Result<Self, TrainError> {
        use hexapod_rl::VecEnv as _;
        let (o, a, t) = (env.obs_dim(), env.act_dim(), cfg.learner_threads);
        let layout = env.inner().first().layout().clone();
        Ok(match cfg.algo {
            Algo::Sac => {
                let mut sc = SacConfig {
                    actor: actor_for(cfg.actor, &cfg.sac.actor, &layout),
                    seed,
                    ..cfg.sac.clone()
                };
                if let Some(b) = blind {
                    sc.actor = b.arch.clone();
                    sc.critic_cols = Some(b.critic_cols.clone());
                    sc.history = b.history.clone();
                }
                let guide = guide_of(cfg, env)?.map(Box::new);
                let trainer = OffPolicyTrainer::new(sc.replay.clone(), env, seed)?;
                Learner::Sac(Box::new(Sac::new(sc, o, a, t)?), Box::new(trainer), guide)
            }
            Algo::Td3 => {
                let tc = Td3Config {
                    actor: actor_for(cfg.actor, &cfg.td3.actor, &layout),
                    seed,
                    ..cfg.td3.clone()
                };
                let trainer = OffPolicyTrainer::new(tc.replay.clone(), env, seed)?;
                Learner::Td3(Box::new(Td3::new(tc, o, a, t)?), Box::new(trainer))
            }
            Algo::Ppo => {
                let pc = hexapod_rl::PpoConfig { seed, ..cfg.ppo.clone() };
                let ppo = Ppo::new(pc, o, a, env.inner().len())?;
                let trainer = PpoTrainer::new(&ppo, env, seed)?;
                Learner::Ppo(Box::new(ppo), Box::new(trainer))
            }
            Algo::Dagger => {
                let (student, trainer, teacher) = crate::distill::build(cfg, env, seed, blind)?;
                Learner::Dagger(student, trainer, teacher)
            }
        })
    }

    /// Env transitions so far.
    pub fn env_steps(&self) -> u64 {
        match self {
            Learner::Sac(_, tr, _) | Learner::Td3(_, tr) => tr.env_steps,
            Learner::Ppo(_, tr) => tr.env_steps,
            Learner::Dagger(_, tr, _) => tr.env_steps,
        }
    }

    /// Where the off-policy loop's time went since this learner was built; `None` for PPO,
    /// whose loop is not split.
    pub fn loop_time(&self) -> Option<hexapod_rl::LoopTime> {
        match self {
            Learner::Sac(_, tr, _) | Learner::Td3(_, tr) => Some(tr.time),
            Learner::Dagger(_, tr, _) => Some(tr.time),
            Learner::Ppo(..) => None,
        }
    }

    /// Env steps the guide of a SAC run has driven since this learner was built (`None`
    /// without a guide).
    pub fn guided_steps(&self) -> Option<u64> {
        match self {
            Learner::Sac(_, _, Some(g)) => Some(g.guided_steps()),
            _ => None,
        }
    }

    /// Gradient steps (SAC/TD3) or iterations (PPO) so far.
    pub fn updates(&self) -> u64 {
        match self {
            Learner::Sac(_, tr, _) | Learner::Td3(_, tr) => tr.updates,
            Learner::Ppo(_, tr) => tr.iterations,
            Learner::Dagger(_, tr, _) => tr.updates,
        }
    }

    /// Advance by about `env_steps` transitions; `on_update` sees (updates, scalars) of every
    /// update; `stop` is polled at every update. Returns Break when stopped.
    pub fn run(
        &mut self,
        env: &mut RlEnv,
        env_steps: u64,
        on_update: &mut dyn FnMut(u64, Scalars),
        stop: &dyn Fn() -> bool,
    ) -> Result<ControlFlow<()>, TrainError> {
        let n = env.inner().len() as u64;
        macro_rules! hook {
            () => {
                &mut |ev: TrainEvent<'_, _>| {
                    if let TrainEvent::Update { updates, losses, .. } = ev {
                        on_update(updates, scalars(losses));
                    }
                    if stop() {
                        ControlFlow::Break(())
                    } else {
                        ControlFlow::Continue(())
                    }
                }
            };
        }
        Ok(match self {
            Learner::Sac(a, tr, None) => tr.run(a.as_mut(), env, env_steps.div_ceil(n), hook!())?,
            Learner::Sac(a, tr, Some(g)) => {
                let mut guided = Guided { agent: a.as_mut(), guide: g.as_mut(), env_steps: tr.env_steps };
                tr.run(&mut guided, env, env_steps.div_ceil(n), hook!())?
            }
            Learner::Td3(a, tr) => tr.run(a.as_mut(), env, env_steps.div_ceil(n), hook!())?,
            Learner::Ppo(p, tr) => {
                let per_iter = (p.cfg.num_steps as u64 * n).max(1);
                tr.run(p.as_mut(), env, env_steps.div_ceil(per_iter).max(1), hook!())?
            }
            Learner::Dagger(s, tr, t) => {
                tr.run(s.as_mut(), t.as_mut(), env, env_steps.div_ceil(n), hook!())?
            }
        })
    }

    /// The deterministic policy (for evaluation).
    pub fn policy(&mut self) -> &mut dyn Policy {
        match self {
            Learner::Sac(a, ..) => a.as_mut(),
            Learner::Td3(a, _) => a.as_mut(),
            Learner::Ppo(p, _) => p.as_mut(),
            Learner::Dagger(s, ..) => s.as_mut(),
        }
    }

    /// Write a checkpoint atomically (agent, optimiser, counters, RNG; replay if asked).
    pub fn save(
        &self,
        path: &Path,
        with_replay: bool,
        meta: Vec<(String, String)>,
    ) -> Result<(), TrainError> {
        let meta = meta.into_iter().collect();
        match self {
            Learner::Sac(a, tr, _) => save_off(path, a.as_ref(), tr, with_replay, meta),
            Learner::Td3(a, tr) => save_off(path, a.as_ref(), tr, with_replay, meta),
            Learner::Ppo(p, tr) => {
                Ok(checkpoint::save(path, &[p.as_ref() as &dyn Checkpoint, tr.as_ref()], meta)?)
            }
            Learner::Dagger(s, tr, _) => {
                Ok(checkpoint::save(path, &[s.as_ref() as &dyn Checkpoint, tr.as_ref()], meta)?)
            }
        }
    }

    /// Restore from a checkpoint written by [`Learner::save`]; returns its metadata.
    pub fn load(&mut self, path: &Path, with_replay: bool) -> Result<Vec<(String, String)>, TrainError> {
        let meta = match self {
            Learner::Sac(a, tr, _) => load_off(path, a.as_mut(), tr, with_replay)?,
            Learner::Td3(a, tr) => load_off(path, a.as_mut(), tr, with_replay)?,
            Learner::Ppo(p, tr) => {
                checkpoint::load(path, &mut [p.as_mut() as &mut dyn Checkpoint, tr.as_mut()])?
            }
            Learner::Dagger(s, tr, _) => {
                checkpoint::load(path, &mut [s.as_mut() as &mut dyn Checkpoint, tr.as_mut()])?
            }
        };
        Ok(meta.into_iter().collect())
    }

    /// Restore only the agent (networks, optimiser, temperature) from another run's checkpoint.
    pub fn load_agent(&mut self, path: &Path) -> Result<(), TrainError> {
        let agent: &mut dyn Checkpoint = match self {
            Learner::Sac(a, ..) => a.as_mut(),
            Learner::Td3(a, _) => a.as_mut(),
            Learner::Ppo(p, _) => p.as_mut(),
            Learner::Dagger(s, ..) => s.as_mut(),
        };
        checkpoint::load(path, &mut [agent])?;
        Ok(())
    }

    /// Starts SAC's actor or the DAgger student from `init`'s policy file (`crate::init_actor`).
    pub fn init_actor(
        &mut self,
        init: &crate::config::InitActor,
        env: &RlEnv,
        obs: &hexapod_env::config::ObsConfig,
    ) -> Result<(), TrainError> {
        match self {
            Learner::Sac(a, ..) => crate::init_actor::apply(a, init, env, obs),
            Learner::Dagger(s, ..) => crate::init_actor::apply_dagger(s, init, env, obs),
            _ => Err(TrainError::Config {
                path: init.policy.clone(),
                reason: "init_actor.policy: only SAC and the DAgger student start from a policy file".into(),
            }),
        }
    }

    /// Export the actor alone with `extra` metadata (action mapping, obs layout).
    pub fn export(&self, path: &Path, extra: serde_json::Value) -> Result<(), TrainError> {
        match self {
            Learner::Sac(a, ..) => a.export_policy(path, extra)?,
            Learner::Td3(a, _) => a.export_policy(path, extra)?,
            Learner::Ppo(p, _) => p.export_policy(path, extra)?,
            Learner::Dagger(s, ..) => s.export_policy(path, extra)?,
        }
        Ok(())
    }
}

fn save_off(
    path: &Path,
    agent: &dyn Checkpoint,
    tr: &OffPolicyTrainer,
    with_replay: bool,
    meta: std::collections::HashMap<String, String>,
) -> Result<(), TrainError> {
    let mut parts: Vec<&dyn Checkpoint> = vec![agent, tr];
    if with_replay {
        parts.push(&tr.replay);
    }
    Ok(checkpoint::save(path, &parts, meta)?)
}

fn load_off(
    path: &Path,
    agent: &mut dyn Checkpoint,
    tr: &mut OffPolicyTrainer,
    with_replay: bool,
) -> Result<std::collections::HashMap<String, String>, TrainError> {
    let meta = checkpoint::load(path, &mut [agent, tr])?;
    if with_replay {
        checkpoint::load(path, &mut [&mut tr.replay])?;
    }
    Ok(meta)
}
