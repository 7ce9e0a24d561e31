//! The logger callback handed to FMUs, and the per-instance sink it writes to.
//!
//! `fmi2CallbackLogger` is C-variadic (printf-style); stable Rust cannot define such a function,
//! so `csrc/fmi2_logger.c` implements it: it formats the message with `vsnprintf` and forwards
//! it to [`tools_fmi2_log_message`]. `componentEnvironment` points to the instance's
//! [`LogSink`], which keeps the most recent messages (so an error can carry the messages logged
//! during the failing call), prints fmi2Warning messages to stderr and can echo all of them.

use std::collections::VecDeque;
use std::ffi::{c_char, c_void, CStr};
use std::fmt;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use fmi2_export::abi::{fmi2ComponentEnvironment, fmi2Status, fmi2String};

use super::error::Status;

extern "C" {
    /// `fmi2CallbackLogger` implemented in `csrc/fmi2_logger.c`.
    pub fn tools_fmi2_logger(
        env: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// How many messages an instance keeps; older ones are dropped so that a chatty FMU on a long
/// run cannot grow the importer's memory.
const KEPT_MESSAGES: usize = 256;

/// One message logged by an FMU.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogMessage {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

impl fmt::Display for LogMessage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "[{}] {} {}: {}",
            self.instance, self.status, self.category, self.message
        )
    }
}

/// A sequence number: messages logged at or after a mark are the ones of the current call.
#[derive(Debug, Clone, Copy)]
pub struct Mark(u64);

/// Where one instance's messages go. Its address is the instance's `componentEnvironment`,
/// so it must not move while the instance lives (the slave keeps it boxed).
pub struct LogSink {
    echo: bool,
    /// Sequence number the next message will get; advanced only under the lock of `recent`,
    /// read without it by [`LogSink::mark`] (before every FMI call, so it must be cheap).
    next: AtomicU64,
    /// The most recent messages with their sequence numbers, oldest first.
    recent: Mutex<VecDeque<(u64, LogMessage)>>,
}

impl LogSink {
    pub fn new(echo: bool) -> LogSink {
        LogSink {
            echo,
            next: AtomicU64::new(0),
            recent: Mutex::new(VecDeque::new()),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, VecDeque<(u64, LogMessage)>> {
        // A poisoned lock only means a panic elsewhere while holding it; the data stays usable.
        self.recent
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    pub fn mark(&self) -> Mark {
        Mark(self.next.load(Ordering::Acquire))
    }

    /// Messages logged since `mark` (those still kept).
    pub fn since(&self, mark: Mark) -> Vec<LogMessage> {
        self.lock()
            .iter()
            .filter(|(seq, _)| *seq >= mark.0)
            .map(|(_, message)| message.clone())
            .collect()
    }

    /// The most recent messages, oldest first.
    #[cfg(test)]
    pub fn recent(&self) -> Vec<LogMessage> {
        self.since(Mark(0))
    }

    fn push(&self, message: LogMessage) {
        // A warning means the FMU did something other than asked and carried on (a command
        // clamped, say): the user hears of it even when nothing else is echoed.
        if self.echo || message.status == Status::Warning {
            eprintln!("{message}");
        }
        let mut recent = self.lock();
        let seq = self.next.fetch_add(1, Ordering::AcqRel);
        if recent.len() == KEPT_MESSAGES {
            recent.pop_front();
        }
        recent.push_back((seq, message));
    }

    pub fn as_environment(&self) -> fmi2ComponentEnvironment {
        self as *const LogSink as *mut c_void
    }
}

/// # Safety
/// `text` is null or a NUL-terminated string valid for the duration of the call.
unsafe fn text(text: *const c_char) -> String {
    if text.is_null() {
        String::new()
    } else {
        CStr::from_ptr(text).to_string_lossy().into_owned()
    }
}

/// Receives every message formatted by `tools_fmi2_logger`. Must not unwind into C: nothing
/// here panics (lossy UTF-8, poison-tolerant lock).
///
/// # Safety
/// `env` is null or the `componentEnvironment` given at instantiation, i.e. a live `LogSink`;
/// the strings are null or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn tools_fmi2_log_message(
    env: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let message = LogMessage {
        instance: text(instance_name),
        status: Status::from_raw(status),
        category: text(category),
        message: text(message),
    };
    match (env as *const LogSink).as_ref() {
        Some(sink) => sink.push(message),
        // An FMU that lost its environment pointer still gets heard.
        None => eprintln!("{message}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::abi::{fmi2Error, fmi2OK};

    #[test]
    fn c_logger_formats_printf_style_and_reaches_the_sink() {
        let sink = LogSink::new(false);
        unsafe {
            tools_fmi2_logger(
                sink.as_environment(),
                c"pipe".as_ptr(),
                fmi2Error,
                c"logStatusError".as_ptr(),
                c"parameter '%s' = %d must be > %.1f".as_ptr(),
                c"cells".as_ptr(),
                -3 as std::ffi::c_int,
                0.5f64,
            );
        }
        let messages = sink.recent();
        assert_eq!(messages.len(), 1);
        assert_eq!(messages[0].instance, "pipe");
        assert_eq!(messages[0].status, Status::Error);
        assert_eq!(messages[0].category, "logStatusError");
        assert_eq!(messages[0].message, "parameter 'cells' = -3 must be > 0.5");
    }

    #[test]
    fn long_messages_are_not_truncated() {
        let sink = LogSink::new(false);
        let long = "x".repeat(5000);
        let long_c = std::ffi::CString::new(long.clone()).unwrap();
        unsafe {
            tools_fmi2_logger(
                sink.as_environment(),
                c"i".as_ptr(),
                fmi2OK,
                c"logInfo".as_ptr(),
                c"%s!".as_ptr(),
                long_c.as_ptr(),
            );
        }
        assert_eq!(sink.recent()[0].message, format!("{long}!"));
    }

    #[test]
    fn since_mark_returns_only_the_messages_of_the_current_call() {
        let sink = LogSink::new(false);
        let log = |text: &str| {
            let text = std::ffi::CString::new(text).unwrap();
            unsafe {
                tools_fmi2_logger(
                    sink.as_environment(),
                    c"i".as_ptr(),
                    fmi2OK,
                    c"logInfo".as_ptr(),
                    c"%s".as_ptr(),
                    text.as_ptr(),
                )
            }
        };
        log("before");
        let mark = sink.mark();
        log("during 1");
        log("during 2");
        let during: Vec<String> = sink.since(mark).into_iter().map(|m| m.message).collect();
        assert_eq!(during, ["during 1", "during 2"]);
    }

    #[test]
    fn only_the_most_recent_messages_are_kept() {
        let sink = LogSink::new(false);
        for i in 0..KEPT_MESSAGES + 10 {
            let text = std::ffi::CString::new(i.to_string()).unwrap();
            unsafe {
                tools_fmi2_logger(
                    sink.as_environment(),
                    c"i".as_ptr(),
                    fmi2OK,
                    c"logInfo".as_ptr(),
                    c"%s".as_ptr(),
                    text.as_ptr(),
                )
            }
        }
        let recent = sink.recent();
        assert_eq!(recent.len(), KEPT_MESSAGES);
        assert_eq!(recent[0].message, "10");
        assert_eq!(
            recent.last().unwrap().message,
            (KEPT_MESSAGES + 9).to_string()
        );
    }
}
