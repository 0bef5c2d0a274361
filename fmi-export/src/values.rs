//! The value store: every variable's current value, one vector per FMI type.
//!
//! The layer owns it so that get/set, the state machine's rules and FMU-state snapshots work the
//! same way for every model; the model reads and writes it through typed handles.

use std::ops::{Index, IndexMut};

use serde::{Deserialize, Serialize};

use crate::fields::{Handles, VarError};
use crate::variable::{BoolRef, IntRef, RealRef, Start, StrRef, Table};

/// Current values of all variables of one instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub(crate) real: Vec<f64>,
    pub(crate) integer: Vec<i32>,
    pub(crate) boolean: Vec<bool>,
    pub(crate) string: Vec<String>,
}

impl Values {
    /// The start values of a table; variables without one start at zero / false / "".
    pub fn from_table(table: &Table) -> Self {
        let [nr, ni, nb, ns] = table.counts();
        let mut v = Values {
            real: vec![0.0; nr],
            integer: vec![0; ni],
            boolean: vec![false; nb],
            string: vec![String::new(); ns],
        };
        for var in table.variables() {
            match &var.start {
                Start::Real(s) => v.real[var.slot] = s.unwrap_or(0.0),
                Start::Integer(s) => v.integer[var.slot] = s.unwrap_or(0),
                Start::Boolean(s) => v.boolean[var.slot] = s.unwrap_or(false),
                Start::String(s) => v.string[var.slot] = s.clone().unwrap_or_default(),
            }
        }
        v
    }

    /// The value the handles of a `#[derive(Variables)]` struct (or a field of it) hold.
    pub fn read<H: Handles>(&self, h: &H) -> Result<H::Value, VarError> {
        h.read(self)
    }

    /// Stores `value` into the variables of the handles.
    pub fn write<H: Handles>(&mut self, h: &H, value: &H::Value) {
        h.write(value, self);
    }

    /// The value of a String variable.
    pub fn string(&self, h: StrRef) -> &str {
        &self.string[h.slot as usize]
    }

    /// Sets a String variable (for models that report a text).
    pub fn set_string(&mut self, h: StrRef, s: &str) {
        let dst = &mut self.string[h.slot as usize];
        dst.clear();
        dst.push_str(s);
    }
}

/// `values[handle]` for a handle type, its value type and its store.
macro_rules! index {
    ($($handle:ty => $value:ty, $store:ident;)*) => {
        $(
            impl Index<$handle> for Values {
                type Output = $value;
                fn index(&self, h: $handle) -> &$value {
                    &self.$store[h.slot as usize]
                }
            }
            impl IndexMut<$handle> for Values {
                fn index_mut(&mut self, h: $handle) -> &mut $value {
                    &mut self.$store[h.slot as usize]
                }
            }
        )*
    };
}

index! {
    RealRef => f64, real;
    IntRef => i32, integer;
    BoolRef => bool, boolean;
}
