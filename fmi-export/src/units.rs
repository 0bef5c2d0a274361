//! The units the printer's FMUs use, with their SI base-unit exponents.
//!
//! FMI 2.0 importers check a variable's `unit` against the model description's
//! `UnitDefinitions`; declaring the exponents lets a tool convert or check dimensions.

/// A unit and its exponents of kg, m, s, rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// Symbol as used in `unit="..."`.
    pub name: &'static str,
    /// Exponent of the kilogram.
    pub kg: i32,
    /// Exponent of the metre.
    pub m: i32,
    /// Exponent of the second.
    pub s: i32,
    /// Exponent of the radian.
    pub rad: i32,
}

const fn u(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
    Unit {
        name,
        kg,
        m,
        s,
        rad,
    }
}

/// Every unit a variable may carry.
pub const UNITS: &[Unit] = &[
    u("1", 0, 0, 0, 0),
    u("m", 0, 1, 0, 0),
    u("m2", 0, 2, 0, 0),
    u("m3", 0, 3, 0, 0),
    u("m/s", 0, 1, -1, 0),
    u("m/s2", 0, 1, -2, 0),
    u("rad", 0, 0, 0, 1),
    u("rad/s", 0, 0, -1, 1),
    u("rad/s2", 0, 0, -2, 1),
    u("s", 0, 0, 1, 0),
    u("1/s", 0, 0, -1, 0),
    u("Hz", 0, 0, -1, 0),
    u("kg", 1, 0, 0, 0),
    u("kg.m2", 1, 2, 0, 0),
    u("kg/m", 1, -1, 0, 0),
    u("kg/m3", 1, -3, 0, 0),
    u("N", 1, 1, -2, 0),
    u("N.m", 1, 2, -2, 0),
    u("N.m/s", 1, 2, -3, 0),
    u("N/s", 1, 1, -3, 0),
    u("N/m", 1, 0, -2, 0),
    u("N.s/m", 1, 0, -1, 0),
    u("N.m.s/rad", 1, 2, -1, -1),
    u("N.m/rad", 1, 2, -2, -1),
    u("Pa", 1, -1, -2, 0),
    u("J", 1, 2, -2, 0),
    u("W", 1, 2, -3, 0),
];

/// The unit of that symbol.
pub fn lookup(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
