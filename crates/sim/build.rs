//! Fail early, with the command that fixes it, when the pinned MuJoCo library is missing.
//! (mujoco-rs's own build script would otherwise stop with a message about
//! MUJOCO_DYNAMIC_LINK_DIR that does not say how to fetch the library.)

use std::path::PathBuf;

fn main() {
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    let dir = std::env::var("MUJOCO_DYNAMIC_LINK_DIR").map(PathBuf::from).unwrap_or_default();
    println!("cargo::rerun-if-changed={}", dir.join("libmujoco.so").display());
    if !dir.join("libmujoco.so").exists() {
        panic!(
            "\n\nThe MuJoCo 3.17.0 library is missing from `{}`.\nFetch it (pinned, checksummed, into the repository) with:\n\n    scripts/fetch-mujoco.sh\n\n",
            dir.display()
        );
    }
}
