//! `hexapod policy seal|check|average`: the checksum a policy file carries, and weight averaging.

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Subcommand;
use hexapod_rl::average::average_policy_files;
use hexapod_rl::checkpoint::{read_file, TensorReader};
use hexapod_rl::checksum::CHECKSUM_KEY;
use hexapod_rl::seal::seal_file;
use serde_json::{json, Value};

/// Policy file maintenance.
#[derive(Subcommand)]
pub enum PolicyCmd {
    /// Add the checksum to files written before checksums existed; every tensor's bytes are
    /// copied unchanged and compared after the rewrite. A file whose checksum does not match is
    /// refused. Prints JSON (one entry per file).
    Seal {
        /// Policy (or checkpoint) files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Print each file's stored checksum and the checksum of its contents (JSON); exits non-zero
    /// when a stored checksum does not match.
    Check {
        /// Policy (or checkpoint) files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
    /// Write the element-wise mean of the weights of two or more policy files of one run (for
    /// example its last three checkpoints) as a policy file; prints JSON (output and checksum).
    Average {
        /// Policy files, in order (the sum runs in this order).
        #[arg(required = true, num_args = 2..)]
        files: Vec<PathBuf>,
        /// Output policy file.
        #[arg(long)]
        out: PathBuf,
    },
}

fn check(file: &PathBuf) -> Result<Value> {
    let bytes = read_file(file)?;
    let (computed, stored) = match TensorReader::new(&bytes) {
        Ok(r) => (r.digest(), r.metadata().get(CHECKSUM_KEY).cloned()),
        Err(e) => return Ok(json!({ "file": file, "ok": false, "error": e.to_string() })),
    };
    Ok(
        json!({ "file": file, "ok": true, "sealed": stored.is_some(), "stored": stored, "computed": computed }),
    )
}

/// Runs one policy subcommand.
pub fn run(cmd: PolicyCmd) -> Result<()> {
    let mut out = Vec::new();
    match cmd {
        PolicyCmd::Seal { files } => {
            for f in &files {
                let s = seal_file(f)?;
                out.push(json!({ "file": f, "digest": s.digest, "already_sealed": s.already, "tensors_unchanged": s.tensors }));
            }
        }
        PolicyCmd::Check { files } => {
            for f in &files {
                out.push(check(f)?);
            }
        }
        PolicyCmd::Average { files, out: to } => {
            let inputs: Vec<&std::path::Path> = files.iter().map(PathBuf::as_path).collect();
            let digest = average_policy_files(&inputs, &to)?;
            out.push(json!({ "file": to, "ok": true, "digest": digest, "averaged": files }));
        }
    }
    println!("{}", serde_json::to_string_pretty(&out)?);
    if out.iter().any(|v| v["ok"] == false) {
        bail!("a checksum did not match (see `error` above)");
    }
    Ok(())
}
