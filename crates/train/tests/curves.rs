//! Fig. 8's curve labels name the setup a run trained in, so runs of different setups never share
//! a band as if they were seeds of one.

use std::path::Path;

use hexapod_train::artifacts::read_training_curve;
use hexapod_train::TrainConfig;

fn label_of(config: &str, tag: &str) -> Option<String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs").join(config);
    let cfg = TrainConfig::load(&path).expect("config");
    let dir = std::env::temp_dir().join(format!("hexapod-curve-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    std::fs::write(dir.join("config.toml"), cfg.to_toml().expect("toml")).expect("config.toml");
    std::fs::write(
        dir.join("scalars.csv"),
        "step,wall_time_s,tag,value\n500,1.0,charts/episode_return,12.5\n",
    )
    .expect("csv");
    let out = read_training_curve(&dir).expect("curve").map(|(label, curve)| {
        assert_eq!(curve.points, vec![(500.0, 12.5)]);
        label
    });
    let _ = std::fs::remove_dir_all(&dir);
    out
}

#[test]
fn curve_labels_name_the_setup() {
    assert_eq!(label_of("sac_walk.toml", "paper").as_deref(), Some("SAC"));
    assert_eq!(label_of("sac_walk_prior.toml", "prior").as_deref(), Some("SAC + gait prior"));
    assert_eq!(
        label_of("sac_walk_follow.toml", "follow").as_deref(),
        Some("SAC + gait prior + terrain following")
    );
    assert_eq!(label_of("sac_pit_short.toml", "pit"), None, "Fig. 8 compares walk runs only");
}
