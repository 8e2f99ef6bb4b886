//! Where the extension finds its shared libraries at run time.
//!
//! - MuJoCo: the pinned library in `third_party/mujoco/lib` (the same directory the `hexapod`
//!   binary links from, fetched by `scripts/fetch-mujoco.sh`). The workspace's rpath entries are
//!   relative to `target/<profile>/`, which says nothing once the extension is installed into a
//!   virtual environment, so the extension carries the directory's absolute path.
//! - libpython, for `cargo test` only: without the `extension-module` feature the test binaries
//!   link the interpreter's library, which a pyenv or venv Python keeps off the loader's path.

use std::path::PathBuf;

fn main() {
    println!("cargo::rerun-if-env-changed=MUJOCO_DYNAMIC_LINK_DIR");
    println!("cargo::rerun-if-env-changed=PYO3_BUILD_EXTENSION_MODULE");
    let mujoco = std::env::var("MUJOCO_DYNAMIC_LINK_DIR").map(PathBuf::from).unwrap_or_default();
    // hexapod-sim's build script already stops with the fetch command when the library is missing.
    if let Ok(dir) = mujoco.canonicalize() {
        println!("cargo::rustc-link-arg=-Wl,-rpath,{}", dir.display());
    }
    let extension = std::env::var_os("CARGO_FEATURE_EXTENSION_MODULE").is_some()
        || std::env::var_os("PYO3_BUILD_EXTENSION_MODULE").is_some();
    if !extension {
        if let Some(lib_dir) = pyo3_build_config::get().lib_dir() {
            println!("cargo::rustc-link-arg=-Wl,-rpath,{lib_dir}");
        }
    }
}
