//! The evaluator's metrics of each episode a Python user runs: the env records the trace that
//! `hexapod eval` records and scores it with the same function when the episode ends.

use hexapod_env::{HexapodEnv, StepInfo};
use hexapod_eval::{episode_metrics, EvalError, MetricParams, Trace, TraceRow};
use hexapod_train::evaluate::{eval_task, obstacle_of, trace_row};

/// One episode's trace, filled step by step.
#[derive(Debug, Default)]
pub struct Recorder {
    rows: Vec<TraceRow>,
    start_yaw: f64,
    ret: f64,
}

impl Recorder {
    /// Start recording the episode `env` was just reset into.
    pub fn start(&mut self, env: &mut HexapodEnv) {
        self.rows.clear();
        self.rows.reserve(env.max_steps());
        self.start_yaw = hexapod_sim::attitude::rpy(env.sim_mut().torso_quat())[2];
        self.ret = 0.0;
    }

    /// Record one step.
    pub fn record(&mut self, info: &StepInfo, reward: f64) {
        self.rows.push(trace_row(info));
        self.ret += reward;
    }

    /// The episode's metrics as a JSON object (the eval JSON's `episodes` entry) plus `return`
    /// (undiscounted), after the step that ended it (`fell`: it ended as terminated).
    pub fn finish(&mut self, env: &HexapodEnv, fell: bool) -> Result<String, EvalError> {
        let cfg = env.config();
        let trace = Trace {
            dt: env.dt(),
            v_target: cfg.v_target,
            start_yaw: self.start_yaw,
            rows: std::mem::take(&mut self.rows),
            fell,
        };
        let m = episode_metrics(
            &trace,
            &obstacle_of(env.terrain()),
            eval_task(cfg.task),
            &MetricParams::default(),
        );
        self.rows = trace.rows;
        // A struct of numbers and options serialises (a NaN becomes null).
        let mut value = serde_json::to_value(m?).unwrap_or_default();
        if let Some(obj) = value.as_object_mut() {
            obj.insert("return".into(), self.ret.into());
        }
        Ok(value.to_string())
    }
}
