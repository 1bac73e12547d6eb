//! The instance's logger: the importer's callback, the log categories declared in
//! `modelDescription.xml`, and `fmi2SetDebugLogging` (`fmi3SetDebugLogging`).
//!
//! The callback is FMI 2.0's (variadic, with the instance name and a printf format, to which
//! the message is passed as the argument of `"%s"`) or FMI 3.0's (the finished message, no
//! instance name); the categories, their filtering and the messages are the same for both.

use super::status::Status;
use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment};
use super::Standard;
use std::ffi::{c_char, c_int, c_void, CStr, CString};

pub use crate::text::Number;

/// FMI 3.0's `fmi3LogMessageCallback` (environment, status, category, message), spelled out
/// so that this layer does not name the FMI 3.0 one (the same type as
/// `fmi3::types::fmi3LogMessageCallback`).
pub type LogMessageCallback =
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// Log categories (`<LogCategories>` of the model description).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Mode changes, initialization, reset, state save and restore.
    Events = 0,
    /// Messages with status `fmi2Warning`.
    StatusWarning = 1,
    /// Messages with status `fmi2Discard` (a failed step).
    StatusDiscard = 2,
    /// Messages with status `fmi2Error` (always reported).
    StatusError = 3,
    /// Messages with status `fmi2Fatal` (always reported).
    StatusFatal = 4,
    /// Everything, including a trace of every FMI call (the trace only when asked for).
    All = 5,
}

/// Every category with its XML name ([`Category::description`] describes it).
pub const CATEGORIES: [(Category, &str); 6] = [
    (Category::Events, "logEvents"),
    (Category::StatusWarning, "logStatusWarning"),
    (Category::StatusDiscard, "logStatusDiscard"),
    (Category::StatusError, "logStatusError"),
    (Category::StatusFatal, "logStatusFatal"),
    (Category::All, "logAll"),
];

impl Category {
    /// The category's description in `<LogCategories>`, naming the statuses as `standard`
    /// names them (`fmi2Warning`, `fmi3Warning`).
    pub fn description(self, standard: Standard) -> String {
        let status = |name: &str, note: &str| {
            format!("Messages with status {}{name}{note}", standard.prefix())
        };
        match self {
            Category::Events => {
                "Mode changes, initialization, reset, FMU state save/restore".into()
            }
            Category::StatusWarning => status("Warning", ""),
            Category::StatusDiscard => status("Discard", " (failed steps)"),
            Category::StatusError => status("Error", " (always reported)"),
            Category::StatusFatal => status("Fatal", " (always reported)"),
            Category::All => format!(
                "Everything, including a trace of every FMI call (the trace only when \
                 {p}SetDebugLogging asks for it, with no categories or naming logAll: \
                 loggingOn alone leaves it off)",
                p = standard.prefix()
            ),
        }
    }

    /// The category of a message with this status.
    pub fn of_status(status: Status) -> Self {
        match status {
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
            Status::Ok | Status::Pending => Category::Events,
        }
    }

    /// The XML name.
    pub fn name(self) -> &'static str {
        CATEGORIES[self as usize].1
    }

    /// The XML name as a C string (passed to the logger callback without an allocation).
    pub fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::StatusWarning => c"logStatusWarning",
            Category::StatusDiscard => c"logStatusDiscard",
            Category::StatusError => c"logStatusError",
            Category::StatusFatal => c"logStatusFatal",
            Category::All => c"logAll",
        }
    }
}

/// Room for a call trace ("fmi2SetReal called in state stepComplete") built on the stack.
const TRACE_BUFFER: usize = 128;

/// A category `fmi2SetDebugLogging` was given that the FMU does not log under.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown log category \"{name}\" (known: {})", .known.join(", "))]
pub struct UnknownCategory {
    /// The name given.
    pub name: String,
    /// The categories the FMU knows.
    pub known: Vec<&'static str>,
}

/// The importer's logger callback, of either standard.
#[derive(Clone, Copy)]
enum Callback {
    /// No logger was given.
    None,
    /// `fmi2CallbackLogger`.
    Fmi2(fmi2CallbackLogger),
    /// `fmi3LogMessageCallback` (never NULL here).
    Fmi3(unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)),
}

/// Sends messages to the importer's logger callback, filtered by category.
pub struct Logger {
    callback: Callback,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

/// A C string without interior NULs (replaced by spaces).
pub fn c_string(s: &str) -> CString {
    if s.contains('\0') {
        CString::new(s.replace('\0', " ")).unwrap_or_default()
    } else {
        CString::new(s).unwrap_or_default()
    }
}

impl Logger {
    /// A logger for one instance; `logging_on` (`fmi2Instantiate`'s `loggingOn`) enables every
    /// category but the call trace of `logAll` (`Logger::at_instantiation`).
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let callback = callback.map_or(Callback::None, Callback::Fmi2);
        Self::with(callback, env, instance_name, logging_on)
    }

    /// A logger for one FMI 3.0 instance: `fmi3LogMessageCallback` (which takes no instance
    /// name; the name is kept for the messages that quote it) and the `instanceEnvironment`
    /// passed back to it; `logging_on` as in [`Logger::new`].
    pub fn new_fmi3(
        callback: LogMessageCallback,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let callback = callback.map_or(Callback::None, Callback::Fmi3);
        Self::with(callback, env, instance_name, logging_on)
    }

    /// A logger of either standard's callback.
    fn with(callback: Callback, env: *mut c_void, instance_name: &str, logging_on: bool) -> Self {
        Self {
            callback,
            env,
            instance_name: c_string(instance_name),
            enabled: Self::at_instantiation(logging_on),
        }
    }

    /// The categories enabled at instantiation: with `loggingOn` every one but `logAll`, the
    /// trace of every FMI call. FMI 2.0 leaves the categories `loggingOn` enables to the FMU
    /// ("Which LogCategories the FMU sets is unspecified"); importers such as libcosim
    /// instantiate every FMU with `loggingOn`, where the trace's callbacks cost several
    /// microseconds per communication step. `fmi2SetDebugLogging` (`fmi3SetDebugLogging`) with
    /// no categories, "all debug messages", or naming `logAll` switches the trace on.
    fn at_instantiation(logging_on: bool) -> [bool; CATEGORIES.len()] {
        let mut enabled = [logging_on; CATEGORIES.len()];
        enabled[Category::All as usize] = false;
        enabled
    }

    /// Whether messages of this category are passed on. Warnings (a model used in a way that
    /// gives other physics than the importer likely wants), discards (a failed step), errors
    /// and fatal errors always are: they explain a status or a result the importer must act on.
    pub fn enabled(&self, category: Category) -> bool {
        matches!(
            category,
            Category::StatusWarning
                | Category::StatusDiscard
                | Category::StatusError
                | Category::StatusFatal
        ) || self.enabled[category as usize]
            || self.enabled[Category::All as usize]
    }

    /// `fmi2SetDebugLogging`: switch the named categories (all if none are named).
    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[&str],
    ) -> Result<(), UnknownCategory> {
        if categories.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for name in categories {
            match CATEGORIES.iter().find(|(_, n)| n == name) {
                Some((c, _)) => idx.push(*c as usize),
                None => {
                    return Err(UnknownCategory {
                        name: name.to_string(),
                        known: CATEGORIES.iter().map(|(_, n)| *n).collect(),
                    })
                }
            }
        }
        for i in idx {
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Passes a message on if its category is enabled.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        self.send(status, category, &c_string(message));
    }

    /// Calls the importer's callback with a finished message.
    fn send(&self, status: Status, category: Category, message: &CStr) {
        let category = category.c_name();
        match self.callback {
            Callback::None => {}
            // SAFETY: the importer's logger, called with valid NUL-terminated strings; the
            // message is passed as the argument of a "%s" format so that '%' in it is not
            // interpreted.
            Callback::Fmi2(callback) => unsafe {
                callback(
                    self.env,
                    self.instance_name.as_ptr(),
                    status.code(),
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                );
            },
            // SAFETY: the importer's fmi3LogMessageCallback, called with valid NUL-terminated
            // strings (FMI 3.0 passes the message as it is: no format).
            Callback::Fmi3(callback) => unsafe {
                callback(self.env, status.code(), category.as_ptr(), message.as_ptr());
            },
        }
    }

    /// Logs an event message built only when the category is enabled.
    pub fn event(&self, message: impl FnOnce() -> String) {
        if self.enabled(Category::Events) {
            self.log(Status::Ok, Category::Events, &message());
        }
    }

    /// Logs a call trace built only when `logAll` is enabled.
    pub fn trace(&self, message: impl FnOnce() -> String) {
        if self.enabled(Category::All) {
            self.log(Status::Ok, Category::All, &message());
        }
    }

    /// Logs the call trace "`function` called in state `state`" when `logAll` is enabled:
    /// built on the stack, without an allocation (importers such as libcosim instantiate with
    /// `loggingOn`, so this runs for every FMI call of a co-simulation).
    pub fn trace_call(&self, function: &str, state: &str) {
        if !self.enabled(Category::All) {
            return;
        }
        const MIDDLE: &[u8] = b" called in state ";
        let parts = [function.as_bytes(), MIDDLE, state.as_bytes()];
        let len: usize = parts.iter().map(|p| p.len()).sum();
        if len >= TRACE_BUFFER || parts.iter().any(|p| p.contains(&0)) {
            self.log(
                Status::Ok,
                Category::All,
                &format!("{function} called in state {state}"),
            );
            return;
        }
        let mut buffer = [0u8; TRACE_BUFFER];
        let mut at = 0;
        for part in parts {
            buffer[at..at + part.len()].copy_from_slice(part);
            at += part.len();
        }
        // The byte after the message is still 0 (len < TRACE_BUFFER) and the parts hold none.
        if let Ok(message) = CStr::from_bytes_until_nul(&buffer) {
            self.send(Status::Ok, Category::All, message);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_category_is_named_with_the_known_ones() {
        let mut logger = Logger::new(None, std::ptr::null_mut(), "test", false);
        assert_eq!(logger.set_debug_logging(true, &["logEvents"]), Ok(()));
        assert!(logger.enabled(Category::Events));
        let e = logger
            .set_debug_logging(true, &["logEvents", "logNothing"])
            .unwrap_err();
        assert_eq!(e.name, "logNothing");
        assert_eq!(e.known, CATEGORIES.map(|(_, n)| n).to_vec());
        assert_eq!(
            e.to_string(),
            "unknown log category \"logNothing\" (known: logEvents, logStatusWarning, \
             logStatusDiscard, logStatusError, logStatusFatal, logAll)"
        );
    }
}
