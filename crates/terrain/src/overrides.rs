//! `--set key=value` overrides: dotted keys into a kind's parameter tables, values in TOML syntax.
//!
//! The parameters are turned into a TOML table, each override replaces one existing entry (a key that does not
//! exist is an error listing the valid keys at that level), the table is deserialized back with
//! `deny_unknown_fields` after every override (so a badly typed value is blamed on its key) and finally the
//! parameters are validated (so an out-of-range value is named too). Examples: `noise.amplitude_m=0.05`,
//! `pit.depth_m=0.2`, `hill.centre_y_m=[-0.1,0.1]`, `grid.cell_m=0.015`.

use toml::{Table, Value};

use crate::error::{Result, TerrainError};
use crate::spec::{TerrainKind, TerrainSpec};

/// The default parameters of `kind` with `overrides` (each `key=value`) applied, validated.
pub fn spec_with_overrides<S: AsRef<str>>(kind: TerrainKind, overrides: &[S]) -> Result<TerrainSpec> {
    apply_overrides(&TerrainSpec::default_for(kind), overrides)
}

/// `spec` with `overrides` (each `key=value`) applied, validated.
pub fn apply_overrides<S: AsRef<str>>(spec: &TerrainSpec, overrides: &[S]) -> Result<TerrainSpec> {
    let mut table = Table::try_from(spec).map_err(|e| TerrainError::Override {
        key: "-".into(),
        reason: format!("parameters do not serialise to TOML: {e}"),
    })?;
    let mut current = spec.clone();
    for raw in overrides {
        let raw = raw.as_ref();
        let (key, value) = split_override(raw)?;
        set_path(&mut table, key, parse_value(key, value)?)?;
        current = Value::Table(table.clone())
            .try_into()
            .map_err(|e: toml::de::Error| override_error(key, e.message().to_string()))?;
    }
    current.validate()?;
    Ok(current)
}

fn override_error(key: &str, reason: impl Into<String>) -> TerrainError {
    TerrainError::Override { key: key.to_string(), reason: reason.into() }
}

/// `"a.b=1"` → `("a.b", "1")`, both trimmed.
fn split_override(raw: &str) -> Result<(&str, &str)> {
    let (key, value) =
        raw.split_once('=').ok_or_else(|| override_error(raw, "expected key=value, e.g. pit.depth_m=0.2"))?;
    let (key, value) = (key.trim(), value.trim());
    if key.is_empty() || value.is_empty() {
        return Err(override_error(raw, "expected key=value with a non-empty key and value"));
    }
    if key == "kind" {
        return Err(override_error(key, "the kind is chosen with --kind, not --set"));
    }
    Ok((key, value))
}

/// A TOML value: number, boolean, array, quoted string; a bare word is taken as a string.
fn parse_value(key: &str, value: &str) -> Result<Value> {
    match format!("v = {value}").parse::<Table>() {
        Ok(mut t) => t.remove("v").ok_or_else(|| override_error(key, "empty value")),
        Err(_) if value.chars().all(|c| c.is_alphanumeric() || c == '_' || c == '-') => {
            Ok(Value::String(value.to_string()))
        }
        Err(e) => Err(override_error(key, format!("`{value}` is not a TOML value: {}", e.message()))),
    }
}

/// Replaces the existing entry at dotted `key`.
fn set_path(table: &mut Table, key: &str, value: Value) -> Result<()> {
    let parts: Vec<&str> = key.split('.').collect();
    let (last, parents) = parts.split_last().ok_or_else(|| override_error(key, "empty key"))?;
    let mut t = table;
    for (i, part) in parents.iter().enumerate() {
        let here = parts[..i].join(".");
        let valid = valid_keys(t);
        t = match t.get_mut(*part) {
            Some(Value::Table(sub)) => sub,
            Some(_) => {
                return Err(override_error(
                    key,
                    format!("`{}` is a value, not a table", parts[..=i].join(".")),
                ))
            }
            None => return Err(unknown_key(key, &here, valid)),
        };
    }
    match t.get_mut(*last) {
        Some(Value::Table(_)) => Err(override_error(key, "is a table; set one of its fields")),
        Some(slot) => {
            *slot = value;
            Ok(())
        }
        None => Err(unknown_key(key, &parents.join("."), valid_keys(t))),
    }
}

fn valid_keys(t: &Table) -> Vec<String> {
    t.keys().filter(|k| k.as_str() != "kind").cloned().collect()
}

fn unknown_key(key: &str, level: &str, valid: Vec<String>) -> TerrainError {
    let prefix = if level.is_empty() { String::new() } else { format!("{level}.") };
    let list: Vec<String> = valid.iter().map(|k| format!("{prefix}{k}")).collect();
    override_error(key, format!("unknown key; valid here: {}", list.join(", ")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_change_only_their_field() {
        let spec =
            spec_with_overrides(TerrainKind::Pit, &["pit.depth_m=0.3", "base.amplitude_m = 0"]).expect("ok");
        let TerrainSpec::Pit(p) = spec else { panic!("kind changed") };
        assert_eq!(p.pit.depth_m, crate::SeedRange::fixed(0.3));
        assert_eq!(p.base.amplitude_m, 0.0);
        assert_eq!(p.grid, crate::GridParams::default());
        let spec = spec_with_overrides(TerrainKind::Hill, &["hill.centre_y_m=[-0.1, 0.1]"]).expect("ok");
        let TerrainSpec::Hill(h) = spec else { panic!("kind changed") };
        assert_eq!(h.hill.centre_y_m, crate::SeedRange::new(-0.1, 0.1));
    }

    #[test]
    fn unknown_keys_bad_types_and_ranges_name_the_key() {
        let e = spec_with_overrides(TerrainKind::Perlin, &["noise.amplitud_m=0.1"]).expect_err("typo");
        assert!(
            e.to_string().contains("`noise.amplitud_m`") && e.to_string().contains("noise.amplitude_m"),
            "{e}"
        );
        let e = spec_with_overrides(TerrainKind::Perlin, &["pit.depth_m=0.1"]).expect_err("wrong kind");
        assert!(e.to_string().contains("`pit.depth_m`"), "{e}");
        let e = spec_with_overrides(TerrainKind::Perlin, &["noise.octaves=many"]).expect_err("type");
        assert!(e.to_string().contains("`noise.octaves`"), "{e}");
        let e = spec_with_overrides(TerrainKind::Perlin, &["noise.octaves=2.5"]).expect_err("type");
        assert!(e.to_string().contains("`noise.octaves`"), "{e}");
        let e = spec_with_overrides(TerrainKind::Pit, &["pit.depth_m=-1"]).expect_err("range");
        assert!(e.to_string().contains("`pit.depth_m`"), "{e}");
        let e = spec_with_overrides(TerrainKind::Flat, &["grid"]).expect_err("no =");
        assert!(e.to_string().contains("key=value"), "{e}");
        let e = spec_with_overrides(TerrainKind::Flat, &["grid=1"]).expect_err("table");
        assert!(e.to_string().contains("`grid`"), "{e}");
        let e = spec_with_overrides(TerrainKind::Flat, &["kind=pit"]).expect_err("kind");
        assert!(e.to_string().contains("--kind"), "{e}");
    }

    #[test]
    fn toml_spec_round_trips_and_rejects_unknown_fields() {
        for kind in TerrainKind::ALL {
            let spec = TerrainSpec::default_for(kind);
            let text = toml::to_string(&spec).expect("serialises");
            let back: TerrainSpec = toml::from_str(&text).expect("parses");
            assert_eq!(back, spec, "{text}");
        }
        let bad = "kind = \"pit\"\n[pit]\ndepth = 0.2\n";
        assert!(toml::from_str::<TerrainSpec>(bad).is_err());
    }
}
