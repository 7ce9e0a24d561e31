//! SIGINT, SIGTERM and SIGHUP during a run: the first one asks the run to stop after the
//! current step (so every row up to it is written and the instances are freed); a second
//! one ends the process at once, for an FMU stuck inside a call. The supervising process
//! ([`crate::supervise`]) removes the temporary files either way.

use std::sync::atomic::{AtomicI32, Ordering};

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};

/// The first signal received, 0 before any.
static RECEIVED: AtomicI32 = AtomicI32::new(0);

/// Installs the handlers (for the commands whose runs check [`received`]).
pub fn install() -> std::io::Result<()> {
    for signal in [SIGINT, SIGTERM, SIGHUP] {
        let handler = move || {
            if RECEIVED.swap(signal, Ordering::SeqCst) != 0 {
                signal_hook::low_level::exit(128 + signal);
            }
        };
        // SAFETY: the handler only swaps an atomic and calls `_exit`, both async-signal-safe.
        unsafe { signal_hook::low_level::register(signal, handler)? };
    }
    Ok(())
}

/// The signal that asked the process to stop, if one did.
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::Relaxed) {
        0 => None,
        signal => Some(signal),
    }
}

/// `SIGTERM` for 15, and so on: the name a user knows a signal by.
pub fn signal_name(signal: i32) -> String {
    signal_hook::low_level::signal_name(signal).map_or_else(|| format!("signal {signal}"), str::to_owned)
}
