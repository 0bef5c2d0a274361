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

impl Index<RealRef> for Values {
    type Output = f64;
    fn index(&self, h: RealRef) -> &f64 {
        &self.real[h.slot as usize]
    }
}
impl IndexMut<RealRef> for Values {
    fn index_mut(&mut self, h: RealRef) -> &mut f64 {
        &mut self.real[h.slot as usize]
    }
}
impl Index<IntRef> for Values {
    type Output = i32;
    fn index(&self, h: IntRef) -> &i32 {
        &self.integer[h.slot as usize]
    }
}
impl IndexMut<IntRef> for Values {
    fn index_mut(&mut self, h: IntRef) -> &mut i32 {
        &mut self.integer[h.slot as usize]
    }
}
impl Index<BoolRef> for Values {
    type Output = bool;
    fn index(&self, h: BoolRef) -> &bool {
        &self.boolean[h.slot as usize]
    }
}
impl IndexMut<BoolRef> for Values {
    fn index_mut(&mut self, h: BoolRef) -> &mut bool {
        &mut self.boolean[h.slot as usize]
    }
}
