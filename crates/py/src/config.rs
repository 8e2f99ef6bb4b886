//! Env config from Python keyword arguments, parsed exactly as a TOML file is.
//!
//! The Python side folds dotted keys (`"reward.speed"`) into nested dicts and sends the result
//! as JSON; here it becomes TOML text and goes through the same `deny_unknown_fields` parser as
//! the `[env]` table of a config file, then through [`EnvConfig::validate`]. So a misspelt key
//! or a value out of range gets the message a TOML file would get.

use hexapod_env::EnvConfig;

/// A config that does not parse or validate; the message names the key.
#[derive(Debug, thiserror::Error)]
#[error("env config: {0}")]
pub struct ConfigError(pub String);

/// JSON → TOML value. JSON `null` means "leave at the default" (TOML has no null), so object
/// entries holding it are dropped; anywhere else it is an error.
fn to_toml(v: &serde_json::Value, key: &str) -> Result<Option<toml::Value>, ConfigError> {
    use serde_json::Value as J;
    Ok(Some(match v {
        J::Null => return Ok(None),
        J::Bool(b) => toml::Value::Boolean(*b),
        J::Number(n) => match n.as_i64() {
            Some(i) => toml::Value::Integer(i),
            None => toml::Value::Float(n.as_f64().ok_or_else(|| bad_number(key, n))?),
        },
        J::String(s) => toml::Value::String(s.clone()),
        J::Array(items) => {
            let mut out = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                let k = format!("{key}[{i}]");
                out.push(to_toml(item, &k)?.ok_or_else(|| ConfigError(format!("`{k}` is None")))?);
            }
            toml::Value::Array(out)
        }
        J::Object(map) => {
            let mut table = toml::map::Map::new();
            for (k, item) in map {
                let dotted = if key.is_empty() { k.clone() } else { format!("{key}.{k}") };
                if let Some(t) = to_toml(item, &dotted)? {
                    table.insert(k.clone(), t);
                }
            }
            toml::Value::Table(table)
        }
    }))
}

fn bad_number(key: &str, n: &serde_json::Number) -> ConfigError {
    ConfigError(format!("`{key}` = {n} is not a number TOML can hold"))
}

/// The TOML text of a JSON object (what a user would have written in the `[env]` table).
pub fn toml_text(json: &str) -> Result<String, ConfigError> {
    let value: serde_json::Value = serde_json::from_str(json).map_err(|e| ConfigError(e.to_string()))?;
    if !value.is_object() {
        return Err(ConfigError("expected a table of settings".into()));
    }
    let table = to_toml(&value, "")?.unwrap_or_else(|| toml::Value::Table(Default::default()));
    toml::to_string(&table).map_err(|e| ConfigError(e.to_string()))
}

/// Parse and validate an env config given as a JSON object of TOML keys.
pub fn env_config_from_json(json: &str) -> Result<EnvConfig, ConfigError> {
    let text = toml_text(json)?;
    let cfg: EnvConfig = toml::from_str(&text).map_err(|e| ConfigError(e.to_string()))?;
    cfg.validate().map_err(|e| ConfigError(e.to_string()))?;
    Ok(cfg)
}

/// The resolved config as JSON (every field, defaults filled in).
pub fn env_config_json(cfg: &EnvConfig) -> String {
    // A struct of plain fields always serialises.
    serde_json::to_string(cfg).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_settings_reach_the_config() {
        let cfg = env_config_from_json(r#"{"task": "avoid-pit", "v_target": 0.3, "reward": {"speed": 5}}"#)
            .expect("valid config");
        assert_eq!(cfg.task, hexapod_env::TaskKind::AvoidPit);
        assert_eq!(cfg.v_target, 0.3);
        assert_eq!(cfg.reward.speed, 5.0);
        assert_eq!(cfg.reward.heading, EnvConfig::default().reward.heading);
    }

    #[test]
    fn an_unknown_key_gets_the_toml_files_message() {
        let err = env_config_from_json(r#"{"reward": {"speeed": 1.0}}"#).expect_err("unknown key");
        // What the same key in a config file's table says (the last line is serde's message).
        let file = toml::from_str::<EnvConfig>("[reward]\nspeeed = 1.0\n").expect_err("unknown key");
        let expected = file.to_string();
        let line = expected.lines().last().expect("a message");
        assert!(line.contains("unknown field `speeed`"), "{expected}");
        assert!(err.to_string().contains(line), "{err}");
    }

    #[test]
    fn an_out_of_range_value_names_the_field() {
        let err = env_config_from_json(r#"{"v_target": 9.0}"#).expect_err("out of range");
        assert!(err.to_string().contains("config field `v_target` = 9"), "{err}");
    }

    #[test]
    fn the_resolved_config_round_trips() {
        let cfg = EnvConfig { v_target: 0.123_456_789, ..EnvConfig::default() };
        assert_eq!(env_config_from_json(&env_config_json(&cfg)).expect("round trip"), cfg);
    }

    #[test]
    fn none_means_the_default_and_non_tables_are_refused() {
        let cfg = env_config_from_json(r#"{"terrain": null}"#).expect("null dropped");
        assert_eq!(cfg.terrain, None);
        assert!(env_config_from_json("[1, 2]").is_err());
        assert!(env_config_from_json(r#"{"spawn_xy": [0.0, null]}"#).is_err());
    }
}
