//! The variable table: the one description of an FMU's variables.
//!
//! A model declares its variables once, through [`crate::Declare`], and receives typed handles. The
//! same table then drives the value store, the get/set rules of the state machine, the model
//! description (and through it the packaged HTML documentation) and the GUID, so none of them
//! can drift from the code.

use serde::{Deserialize, Serialize};

pub use fmi_schema::fmi2::{BaseType as VarType, Causality, Initial, Variability};

/// A start value, also fixing the variable's type.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    /// `Real` variable.
    Real(Option<f64>),
    /// `Integer` variable.
    Integer(Option<i32>),
    /// `Boolean` variable.
    Boolean(Option<bool>),
    /// `String` variable.
    String(Option<String>),
}

/// One variable of the table. Its value reference is its position in the table.
#[derive(Clone, Debug)]
pub struct Variable {
    /// Name, unique in the FMU.
    pub name: String,
    /// One line for users.
    pub description: String,
    /// FMI causality.
    pub causality: Causality,
    /// FMI variability.
    pub variability: Variability,
    /// FMI initial, `None` where the standard forbids the attribute (inputs).
    pub initial: Option<Initial>,
    /// Type and start value.
    pub start: Start,
    /// Unit symbol from [`crate::units`], Real only.
    pub unit: Option<&'static str>,
    /// Inclusive range, Real only.
    pub range: Option<(f64, f64)>,
    /// For outputs: the inputs they depend on directly (`None`: none).
    pub depends_on: Vec<u32>,
    /// Slot in the value store of its type.
    pub slot: usize,
}

impl Start {
    /// The FMI base type.
    pub fn var_type(&self) -> VarType {
        match self {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        }
    }

    /// Whether there is no value.
    pub fn is_none(&self) -> bool {
        match self {
            Start::Real(x) => x.is_none(),
            Start::Integer(x) => x.is_none(),
            Start::Boolean(x) => x.is_none(),
            Start::String(x) => x.is_none(),
        }
    }

    /// The same type without a value (the start of a computed variable).
    pub(crate) fn cleared(&self) -> Start {
        match self {
            Start::Real(_) => Start::Real(None),
            Start::Integer(_) => Start::Integer(None),
            Start::Boolean(_) => Start::Boolean(None),
            Start::String(_) => Start::String(None),
        }
    }

    /// Which of the value store's four vectors holds the variable.
    pub(crate) fn store_index(&self) -> usize {
        match self {
            Start::Real(_) => 0,
            Start::Integer(_) => 1,
            Start::Boolean(_) => 2,
            Start::String(_) => 3,
        }
    }
}

impl Variable {
    /// The FMI base type.
    pub fn var_type(&self) -> VarType {
        self.start.var_type()
    }
}

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
        pub struct $name {
            pub(crate) vr: u32,
            pub(crate) slot: u32,
        }
        impl $name {
            /// The FMI value reference.
            pub fn vr(self) -> u32 {
                self.vr
            }
        }
    };
}

handle!(
    /// Handle of a Real variable.
    RealRef
);
handle!(
    /// Handle of an Integer variable.
    IntRef
);
handle!(
    /// Handle of a Boolean variable.
    BoolRef
);
handle!(
    /// Handle of a String variable.
    StrRef
);

/// The finished variable table of one model.
#[derive(Clone, Debug)]
pub struct Table {
    pub(crate) vars: Vec<Variable>,
    pub(crate) counts: [usize; 4],
}

impl Table {
    /// All variables, in value-reference order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable with this value reference.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The variable of that name.
    pub fn by_name(&self, name: &str) -> Option<(u32, &Variable)> {
        self.vars
            .iter()
            .enumerate()
            .find(|(_, v)| v.name == name)
            .map(|(i, v)| (i as u32, v))
    }

    /// Number of slots per type: Real, Integer, Boolean, String.
    pub fn counts(&self) -> [usize; 4] {
        self.counts
    }
}
