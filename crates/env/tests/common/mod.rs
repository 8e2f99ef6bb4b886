//! Helpers shared by the env's integration tests.

use hexapod_env::{EnvConfig, TaskKind};

/// The blind recipe's env (`configs/blind.toml`: brisk tripod prior with steering, privileged
/// slices) on bare perlin ground, without the curriculum.
pub fn blind_walk_config() -> EnvConfig {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs/blind.toml"))
        .expect("configs/blind.toml");
    let table: toml::Table = toml::from_str(&text).expect("TOML");
    let mut cfg: EnvConfig = table["env"].clone().try_into().expect("env table");
    cfg.task = TaskKind::Walk;
    cfg.curriculum = Default::default();
    cfg
}
