//! Instructions per base step of each path of [`super::baselines`], counted by callgrind on
//! this program's hidden `bench --fly PATH` mode. Each path flies twice, to 1 s and to the
//! given stop time; the difference of the counts over the difference of the base steps leaves
//! out what both runs share (opening the system, loading, initialization, the first second).
//! The count does not change with the load on the machine, where wall time does.

use std::path::Path as FilePath;
use std::process::Command;

use anyhow::{bail, Context as _, Result};

use super::baselines::Path;

/// The stop time of the short run [s].
const SHORT_STOP_S: f64 = 1.0;

/// Instructions (callgrind's Ir) and base steps of one `bench --fly` run under callgrind.
fn counted(ssp: &FilePath, path: Path, stop_s: f64) -> Result<(f64, f64)> {
    let exe = std::env::current_exe()?;
    let name = format!("{path:?}").to_lowercase();
    let output = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
        .arg(&exe)
        .args(["bench", "--ssp"])
        .arg(ssp)
        .args(["--fly", &name, "--fly-stop-time", &stop_s.to_string()])
        .output()
        .context("cannot run valgrind")?;
    let stderr = String::from_utf8_lossy(&output.stderr);
    if !output.status.success() {
        bail!("bench --fly {name} under callgrind failed: {}", stderr.trim());
    }
    let collected = stderr
        .lines()
        .find_map(|l| l.split_once("Collected :").map(|(_, n)| n.trim().parse::<f64>()))
        .with_context(|| format!("no callgrind count in: {stderr}"))??;
    let steps = String::from_utf8_lossy(&output.stdout)
        .trim()
        .parse::<f64>()
        .context("bench --fly prints the base steps it flew")?;
    Ok((collected, steps))
}

/// Instructions per base step of every path of [`Path::ALL`], flying to `stop_s`; None where
/// valgrind is not installed.
pub fn per_base_step(ssp: &FilePath, stop_s: f64) -> Result<Option<Vec<f64>>> {
    if Command::new("valgrind").arg("--version").output().is_err() {
        println!("   (valgrind is not installed: no instruction counts)");
        return Ok(None);
    }
    if stop_s <= SHORT_STOP_S {
        bail!("--instructions-stop-time {stop_s} s: it must be after the {SHORT_STOP_S} s of the short run");
    }
    Path::ALL
        .iter()
        .map(|&path| {
            let (short, short_steps) = counted(ssp, path, SHORT_STOP_S)?;
            let (long, long_steps) = counted(ssp, path, stop_s)?;
            Ok((long - short) / (long_steps - short_steps))
        })
        .collect::<Result<Vec<f64>>>()
        .map(Some)
}
