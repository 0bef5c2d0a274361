//! The importer's logger as the layer's [`LogSink`].
#![allow(unsafe_code)]

use std::ffi::{c_void, CString};

use super::{c_string, FmiStatus, Logger};
use crate::instance::Status;
use crate::model::{LogLevel, LogSink};

/// Forwards log lines to the importer's callback.
pub(crate) struct CallbackSink {
    pub(crate) logger: Option<Logger>,
    pub(crate) env: *mut c_void,
    pub(crate) name: CString,
}

// SAFETY: the importer owns the callback and its environment and guarantees they stay valid
// until fmi2FreeInstance; FMI allows the instance to be used from any (one at a time) thread.
unsafe impl Send for CallbackSink {}

impl LogSink for CallbackSink {
    fn log(&mut self, level: LogLevel, category: &str, message: &str) {
        let Some(logger) = self.logger else { return };
        let status = match level {
            LogLevel::Info => Status::Ok,
            LogLevel::Warning => Status::Warning,
            LogLevel::Error => Status::Error,
            LogLevel::Fatal => Status::Fatal,
        };
        // Importers differ: some printf-format the message (libcosim), some show it raw (fmpy).
        // Passing the text itself with `%` doubled and no variadic arguments suits both.
        let (cat, msg) = (c_string(category), c_string(&message.replace('%', "%%")));
        // SAFETY: the callback comes from the importer; all strings are NUL-terminated and live
        // for the call; the message has no conversion specifiers left, so no argument is read.
        unsafe {
            logger(
                self.env,
                self.name.as_ptr(),
                status as FmiStatus,
                cat.as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}
