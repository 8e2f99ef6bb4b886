//! `hexapod eval --perturb` and `hexapod robustness`: evaluations under domain randomisation.
//!
//! A perturbation is a named set (`deploy`, `nominal`) or `key=value` of `[env.randomize]`
//! (e.g. `friction=[0.4,0.6]`); several combine left to right. The robustness table runs one
//! evaluation per perturbation group at each magnitude `m`, every range of the group at
//! `m ×` its `deploy` width (friction: `1 − m·0.6 … 1 + m·0.2` about the model's 1.0).

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use hexapod_env::randomize::RandomizeConfig;
use serde_json::{json, Value};

use crate::cmd_eval::{self, EvalArgs};

/// Parses `--perturb` items into one randomisation config.
pub fn perturbation(items: &[String]) -> Result<RandomizeConfig> {
    let mut table = toml::Table::try_from(RandomizeConfig::default())?;
    for item in items {
        match item.as_str() {
            "nominal" => table = toml::Table::try_from(RandomizeConfig::default())?,
            "deploy" => table = toml::Table::try_from(RandomizeConfig::deploy())?,
            kv => {
                let (k, v) = kv
                    .split_once('=')
                    .with_context(|| format!("--perturb `{kv}`: expected NAME or KEY=VALUE"))?;
                let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {v}"))
                    .with_context(|| format!("--perturb `{kv}`: bad value"))?["v"]
                    .clone();
                table.insert(k.trim().to_string(), value);
            }
        }
    }
    let cfg: RandomizeConfig = table.try_into().context("--perturb: unknown key or wrong type")?;
    cfg.validate().map_err(anyhow::Error::msg)?;
    Ok(cfg)
}

/// The perturbation groups at magnitude `m` (`m = 1`: the `deploy` ranges).
pub fn groups(m: f64) -> Vec<(&'static str, RandomizeConfig)> {
    let d = RandomizeConfig::deploy();
    let off = RandomizeConfig::default;
    vec![
        ("mass", RandomizeConfig { mass_scale: m * d.mass_scale, com_shift_m: m * d.com_shift_m, ..off() }),
        ("friction", RandomizeConfig { friction: [1.0 - m * 0.6, 1.0 + m * 0.2], ..off() }),
        (
            "servo",
            RandomizeConfig {
                servo_gain_scale: m * d.servo_gain_scale,
                damping_scale: m * d.damping_scale,
                ..off()
            },
        ),
        ("backlash", RandomizeConfig { backlash_rad: m * d.backlash_rad, ..off() }),
        ("latency", RandomizeConfig { latency_s: [0.0, m * d.latency_s[1]], ..off() }),
        (
            "imu",
            RandomizeConfig { gyro_noise: m * d.gyro_noise, gyro_bias_walk: m * d.gyro_bias_walk, ..off() },
        ),
        (
            "encoder",
            RandomizeConfig { encoder_noise: m * d.encoder_noise, encoder_step: d.encoder_step, ..off() },
        ),
        (
            "push",
            RandomizeConfig {
                push_force_n: m * d.push_force_n,
                push_interval_s: d.push_interval_s,
                push_duration_s: d.push_duration_s,
                ..off()
            },
        ),
        (
            "deploy",
            RandomizeConfig {
                mass_scale: m * d.mass_scale,
                com_shift_m: m * d.com_shift_m,
                friction: [1.0 - m * 0.6, 1.0 + m * 0.2],
                servo_gain_scale: m * d.servo_gain_scale,
                damping_scale: m * d.damping_scale,
                backlash_rad: m * d.backlash_rad,
                latency_s: [0.0, m * d.latency_s[1]],
                gyro_noise: m * d.gyro_noise,
                gyro_bias_walk: m * d.gyro_bias_walk,
                encoder_noise: m * d.encoder_noise,
                push_force_n: m * d.push_force_n,
                ..d
            },
        ),
    ]
}

fn row(name: &str, m: f64, eval: &Value) -> Value {
    let s = &eval["summary"];
    let n = s["success"]["n"].as_f64().unwrap_or(0.0).max(1.0);
    json!({
        "perturbation": name,
        "magnitude": m,
        "success_rate": s["success"]["sum"].as_f64().map(|v| v / n),
        "falls": s["falls"]["sum"],
        "speed_error_mps": s["speed_error_mps"]["mean"],
        "lateral_deviation_max_m": s["lateral_deviation_max_m"]["mean"],
        "vertical_std_mm": s["vertical_std_mm"]["mean"],
    })
}

/// Draws `<out>/robustness.png|svg` from `LABEL=FILE.json` items (`hexapod robustness` outputs).
pub fn figure(items: &[String], title: &str, out: &std::path::Path) -> Result<Vec<PathBuf>> {
    use hexapod_eval::figures::{render, RobustnessFigure, RobustnessRun};
    let mut runs = Vec::new();
    for item in items {
        let (label, file) =
            item.split_once('=').with_context(|| format!("`{item}`: expected LABEL=FILE.json"))?;
        let text = std::fs::read_to_string(file).with_context(|| format!("cannot read `{file}`"))?;
        runs.push((label.to_string(), RobustnessRun::from_json(&text, file)?));
    }
    let fig = RobustnessFigure { title: title.to_string(), runs };
    fig.validate()?;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create `{}`", out.display()))?;
    Ok(render(&fig, out, "robustness")?)
}

/// Runs the table for one controller (`base` holds the policy, task, episodes and seed).
pub fn run(base: EvalArgs, magnitudes: &[f64], out: Option<PathBuf>) -> Result<Value> {
    if magnitudes.iter().any(|m| !(0.0..=1.5).contains(m)) {
        bail!("--magnitudes must lie in [0, 1.5]");
    }
    let mut rows = vec![row("nominal", 0.0, &cmd_eval::run(base.clone())?)];
    for &m in magnitudes {
        for (name, cfg) in groups(m) {
            eprintln!("robustness: {name} at {m}");
            rows.push(row(name, m, &cmd_eval::run(EvalArgs { perturb: cfg, ..base.clone() })?));
        }
    }
    let v = json!({
        "controller": base.controller, "policy": base.policy, "task": base.task,
        "episodes": base.episodes, "seed": base.seed, "rows": rows,
    });
    if let Some(p) = out {
        crate::fsutil::write_atomic(&p, serde_json::to_string_pretty(&v)?.as_bytes())?;
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perturbations_parse_names_and_keys_and_refuse_typos() {
        assert_eq!(perturbation(&["deploy".into()]).expect("deploy"), RandomizeConfig::deploy());
        let p = perturbation(&["friction=[0.4, 0.6]".into(), "mass_scale=0.1".into()]).expect("keys");
        assert_eq!((p.friction, p.mass_scale), ([0.4, 0.6], 0.1));
        assert!(perturbation(&["frition=[0.4, 0.6]".into()]).is_err());
        assert!(perturbation(&["friction=[0.6, 0.4]".into()]).is_err());
        assert_eq!(
            groups(1.0).last().map(|g| g.1.clone()),
            Some(RandomizeConfig { friction: [0.4, 1.2], ..RandomizeConfig::deploy() })
        );
        groups(0.5).iter().for_each(|(n, c)| assert!(c.validate().is_ok(), "{n}"));
    }
}
