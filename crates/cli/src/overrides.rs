//! `--set key=value` overrides applied to a typed config: the config is turned into a TOML
//! table, each dotted key is replaced by the value parsed as TOML (bare words fall back to
//! strings), and the table is parsed back with `deny_unknown_fields`, so an unknown key or a
//! value of the wrong type is an error that names the key.

use anyhow::{bail, Context, Result};
use serde::{de::DeserializeOwned, Serialize};
use toml::Value;

/// Apply `key=value` overrides to `base`.
pub fn apply<T: Serialize + DeserializeOwned>(base: &T, sets: &[String]) -> Result<T> {
    let mut table = Value::try_from(base).context("config cannot be represented as TOML")?;
    for set in sets {
        let (key, raw) = set.split_once('=').with_context(|| format!("override `{set}` is not key=value"))?;
        let value = parse_value(raw.trim());
        set_path(&mut table, key.trim(), value).with_context(|| format!("override `{set}`"))?;
        // Parse after each override so that a bad value is blamed on its own key.
        from_table::<T>(&table)
            .with_context(|| format!("override `{set}`: bad value for `{}`", key.trim()))?;
    }
    from_table(&table)
}

fn from_table<T: DeserializeOwned>(table: &Value) -> Result<T> {
    let text = toml::to_string(table).context("config cannot be represented as TOML")?;
    toml::from_str(&text).map_err(|e| anyhow::anyhow!("{}", e.message()))
}

fn parse_value(raw: &str) -> Value {
    toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(raw.to_string()))
}

fn set_path(root: &mut Value, key: &str, value: Value) -> Result<()> {
    let mut node = root;
    let parts: Vec<&str> = key.split('.').collect();
    for (i, part) in parts.iter().enumerate() {
        let Value::Table(t) = node else { bail!("`{}` is not a table", parts[..i].join(".")) };
        if i + 1 == parts.len() {
            // A key absent from the table may be an unset optional field; an unknown one is
            // rejected when the table is parsed back (`deny_unknown_fields`).
            // `1` where a float is expected means 1.0.
            let value = match (t.get(*part), value) {
                (Some(Value::Float(_)), Value::Integer(i)) => Value::Float(i as f64),
                (_, v) => v,
            };
            t.insert(part.to_string(), value);
            return Ok(());
        }
        node = t.get_mut(*part).with_context(|| format!("unknown key `{key}`"))?;
    }
    bail!("empty key")
}

#[cfg(test)]
mod tests {
    use super::*;
    use hexapod_sim::gait::TripodParams;

    #[test]
    fn override_sets_a_field() {
        let p = apply(&TripodParams::default(), &["stride=0.1".into()]).expect("ok");
        assert_eq!(p.stride, 0.1);
    }

    #[test]
    fn unknown_key_and_bad_value_are_named() {
        let e = apply(&TripodParams::default(), &["strid=0.1".into()]).expect_err("unknown key");
        assert!(format!("{e:#}").contains("strid"), "{e:#}");
        let e = apply(&TripodParams::default(), &["stride=fast".into()]).expect_err("bad value");
        assert!(format!("{e:#}").contains("stride"), "{e:#}");
    }
}
