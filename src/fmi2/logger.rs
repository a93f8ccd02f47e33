//! Messages to the host's logger callback.
//!
//! Rules (docs/fmu.md, "Logger"): the message is always
//! passed as ("%s", text) because hosts treat it as a printf format; the
//! host's componentEnvironment and our own copy of the instance name are
//! passed back; the category is never NULL and is one of the declared
//! `LogCategories`. Errors and fatal errors are always logged; the other
//! categories follow fmi2SetDebugLogging.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::ffi::CString;

/// The declared log categories, in XML order, with descriptions.
pub const CATEGORIES: [(&str, &str); 8] = [
    ("logEvents", "Initialization, reset, state save and restore"),
    ("logStatusWarning", "Warnings (always sent)"),
    ("logStatusDiscard", "A step that could not be completed"),
    (
        "logOverload",
        "Information (status fmi2OK): the first mesh force beyond the tooth strength of a run, and a summary at fmi2Terminate",
    ),
    (
        "logOperatingMap",
        "Information (status fmi2OK): the operating point left the EHL map's range (once per excursion, at most 3 lines per simulated second, the rest counted at fmi2Terminate; the nearest edge is used)",
    ),
    (
        "logStatusError",
        "Errors: bad arguments, bad parameters, illegal call sequence (always sent)",
    ),
    (
        "logStatusFatal",
        "Fatal errors: an internal failure (panic) of the FMU (always sent)",
    ),
    ("logAll", "All of the above"),
];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(usize)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Discard = 2,
    /// An overload: information, status fmi2OK (docs/hosts.md).
    Overload = 3,
    /// An excursion outside the EHL map: information, status fmi2OK.
    OperatingMap = 4,
    Error = 5,
    Fatal = 6,
}

/// Categories with a switch (Events, Warning, Discard, Overload,
/// OperatingMap, by index); the Warning switch is never read: warnings,
/// errors and fatal errors are always sent (module docs).
const SWITCHABLE: usize = 5;

/// Index of "logAll" in `CATEGORIES`.
const LOG_ALL: usize = CATEGORIES.len() - 1;

impl Category {
    pub fn name(self) -> &'static str {
        CATEGORIES[self as usize].0
    }

    pub fn status(self) -> fmi2Status {
        match self {
            Category::Events => fmi2Status::fmi2OK,
            Category::Warning => fmi2Status::fmi2Warning,
            Category::Discard => fmi2Status::fmi2Discard,
            Category::Overload | Category::OperatingMap => fmi2Status::fmi2OK,
            Category::Error => fmi2Status::fmi2Error,
            Category::Fatal => fmi2Status::fmi2Fatal,
        }
    }
}

/// The logger of one instance.
pub struct Logger {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Enabled flags of the `SWITCHABLE` categories (Warning, Error and
    /// Fatal are always on).
    enabled: [bool; SWITCHABLE],
    /// Category name strings handed to the host, NUL-terminated.
    names: [CString; 7],
}

/// Turns arbitrary text into a C string: interior NULs become spaces.
pub fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Logger {
        Logger {
            callback,
            environment,
            instance_name: c_text(instance_name),
            // Every category of information and the discards follow
            // loggingOn (module docs).
            enabled: [logging_on; SWITCHABLE],
            names: [
                Category::Events,
                Category::Warning,
                Category::Discard,
                Category::Overload,
                Category::OperatingMap,
                Category::Error,
                Category::Fatal,
            ]
            .map(|c| c_text(c.name())),
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        match category {
            Category::Warning | Category::Error | Category::Fatal => true,
            c => self.enabled[c as usize],
        }
    }

    /// fmi2SetDebugLogging: `names` empty = every category; "logAll" = every
    /// category; an unknown name is an error naming it (nothing is changed).
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        let mut indices = Vec::new();
        for n in names {
            match CATEGORIES.iter().position(|(c, _)| c == n) {
                Some(LOG_ALL) => indices.extend(0..SWITCHABLE),
                Some(i) if i < SWITCHABLE => indices.push(i),
                Some(_) => {} // Error and Fatal: always sent.
                None => {
                    return Err(format!(
                        "fmi2SetDebugLogging: unknown log category \"{n}\"; the categories are {}",
                        CATEGORIES.map(|c| c.0).join(", ")
                    ));
                }
            }
        }
        if names.is_empty() {
            indices.extend(0..SWITCHABLE);
        }
        for i in indices {
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Sends `text` to the host if the category is enabled.
    pub fn log(&self, category: Category, text: &str) {
        if !self.is_enabled(category) {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let message = c_text(text);
        // SAFETY: the callback was given by the host for this instance; every
        // pointer passed is a valid NUL-terminated string that lives for the
        // call, and the format "%s" consumes exactly one `char*` vararg.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                category.status(),
                self.names[category as usize].as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_category_is_an_error_and_changes_nothing() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "g", false);
        let err = l
            .set_debug_logging(true, &["logEvents".into(), "nonsense".into()])
            .unwrap_err();
        assert!(err.contains("\"nonsense\""), "{err}");
        assert!(!l.is_enabled(Category::Events));
    }

    #[test]
    fn log_all_and_empty_list_switch_everything() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "g", false);
        l.set_debug_logging(true, &["logAll".into()]).unwrap();
        assert!(l.is_enabled(Category::Events));
        l.set_debug_logging(false, &[]).unwrap();
        assert!(!l.is_enabled(Category::Discard));
        assert!(l.is_enabled(Category::Error), "errors are always sent");
        assert!(l.is_enabled(Category::Warning), "warnings are always sent");
    }

    /// FMI 2.0.4 secs. 2.1.3, 2.1.5 (module docs): with loggingOn = false
    /// every category of information and the discards are off, warnings,
    /// errors and fatal errors on; loggingOn = true turns everything on.
    #[test]
    fn logging_on_false_sends_only_warnings_and_errors() {
        let l = Logger::new(None, std::ptr::null_mut(), "g", false);
        for c in [
            Category::Events,
            Category::Discard,
            Category::Overload,
            Category::OperatingMap,
        ] {
            assert!(!l.is_enabled(c), "{c:?}");
        }
        for c in [Category::Warning, Category::Error, Category::Fatal] {
            assert!(l.is_enabled(c), "{c:?}");
        }
        let l = Logger::new(None, std::ptr::null_mut(), "g", true);
        assert!(l.is_enabled(Category::Events) && l.is_enabled(Category::OperatingMap));
    }
}
