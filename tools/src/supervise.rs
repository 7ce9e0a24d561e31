//! Temporary files removed on every exit. `tools` runs its command in a child process (the
//! same executable) whose TMPDIR is a folder of the parent's; when the child ends, however it
//! ends (an error, a signal, an FMU that crashes the process), the parent removes that folder
//! with every `ssp-*` and `fmu-*` unpacked into it. SIGINT, SIGTERM and SIGHUP sent to the
//! parent are passed on to the child, which stops its run cleanly ([`airship_cosim::interrupt`]).

use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::process::{Command, ExitCode};

use anyhow::{Context as _, Result};
use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};

use airship_cosim::interrupt::signal_name;

/// Set in the child's environment: it does the work itself.
const CHILD: &str = "TOOLS_SUPERVISED_CHILD";

/// Whether this process is the child doing the work.
pub fn is_child() -> bool {
    std::env::var_os(CHILD).is_some()
}

/// Runs this command again in a child process and waits for it; returns its exit code
/// (128 + n for a child ended by signal n) once its temporary folder is removed.
pub fn run_in_child() -> Result<ExitCode> {
    let scratch = tempfile::Builder::new()
        .prefix("tools-")
        .tempdir()
        .context("cannot create the temporary folder")?;
    let exe = std::env::current_exe().context("cannot find the tools executable")?;
    // Receive the signals before the child exists, so none is lost in between.
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
    let mut command = Command::new(exe);
    command
        .args(std::env::args_os().skip(1))
        .env(CHILD, "1")
        .env("TMPDIR", scratch.path())
        // Its own process group: a Ctrl-C on the terminal reaches the parent only, and is
        // passed on once.
        .process_group(0);
    // SAFETY: prctl is async-signal-safe; the child is told to stop if the parent dies.
    unsafe {
        command.pre_exec(|| {
            libc::prctl(libc::PR_SET_PDEATHSIG, SIGTERM);
            Ok(())
        });
    }
    let mut child = command.spawn().context("cannot start the tools child process")?;
    let pid = child.id() as libc::pid_t;
    let handle = signals.handle();
    let forwarder = std::thread::spawn(move || {
        for signal in signals.forever() {
            // SAFETY: plain kill(2) on the child's pid; it is not reaped before the handle closes.
            unsafe { libc::kill(pid, signal) };
        }
    });
    let status = child.wait().context("waiting for the tools child process")?;
    handle.close();
    forwarder.join().expect("the signal forwarder does not panic");
    let removed = scratch.close();
    let code = match (status.code(), status.signal()) {
        (Some(code), _) => code,
        (None, Some(signal)) => {
            eprintln!("error: the tools process was ended by {}; its temporary files are removed", signal_name(signal));
            128 + signal
        }
        (None, None) => 1,
    };
    removed.context("cannot remove the temporary folder")?;
    Ok(ExitCode::from(u8::try_from(code).unwrap_or(1)))
}
