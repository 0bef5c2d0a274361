//! The fine stage's parameter variables: one declaration per field of [`Params`].
//!
//! Names follow the thesis's symbols (SPEC 7: "everything in section 3"); defaults come from
//! `Params::default()`, so the model description and the physics cannot disagree.

use fmi_export::{Declare, RealRef, Values};
use printer_physics::platform::Geometry;
use serde::{Deserialize, Serialize};

use crate::params::Params;

/// Handles of every parameter, in the order of [`Params`] with its [`Geometry`] spelled out:
/// one handle per FMI variable, whether or not the field is nested.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct ParamRefs {
    r_a: RealRef,
    sigma_a: RealRef,
    h_a: RealRef,
    r_b: RealRef,
    sigma_b: RealRef,
    h_b: RealRef,
    h_ab: RealRef,
    m_b: RealRef,
    i_b: [RealRef; 3],
    m_1: RealRef,
    m_2: RealRef,
    l_1: RealRef,
    l_2: RealRef,
    f_p: RealRef,
    g: RealRef,
    leg_length_min: RealRef,
    leg_length_max: RealRef,
    max_substep: RealRef,
}

/// Declares the parameters with their defaults and units.
pub fn declare_params(d: &mut Declare) -> ParamRefs {
    let p = Params::default();
    let mut real = |name: &str, unit: &'static str, start: f64, desc: &str| {
        d.parameter_real(name, unit, start, desc)
    };
    ParamRefs {
        r_a: real(
            "r_A",
            "m",
            p.geometry.r_a,
            "base-plate radius (the printing unit's)",
        ),
        sigma_a: real(
            "sigma_A",
            "rad",
            p.geometry.sigma_a,
            "angle between the two base points of a leg pair",
        ),
        h_a: real(
            "h_A",
            "m",
            p.geometry.h_a,
            "printing-unit height; the base plate is h_A/2 under its centre of mass",
        ),
        r_b: real(
            "r_B",
            "m",
            p.geometry.r_b,
            "moving-plate radius, smaller than r_A",
        ),
        sigma_b: real(
            "sigma_B",
            "rad",
            p.geometry.sigma_b,
            "angle between the two plate points of a leg pair",
        ),
        h_b: real(
            "h_B",
            "m",
            p.geometry.h_b,
            "plate thickness; the legs attach to its upper face",
        ),
        h_ab: real(
            "h_AB",
            "m",
            p.geometry.h_ab,
            "vertical gap between base and plate attachment points at the nominal pose (7-3)",
        ),
        m_b: real("m_B", "kg", p.m_b, "plate mass"),
        i_b: [
            real("I_Bx", "kg.m2", p.i_b[0], "plate inertia about X_B"),
            real("I_By", "kg.m2", p.i_b[1], "plate inertia about Y_B"),
            real("I_Bz", "kg.m2", p.i_b[2], "plate inertia about Z_B"),
        ],
        m_1: real(
            "m_1",
            "kg",
            p.m_1,
            "mass of a leg's fixed part, at l_1/2 from the base point",
        ),
        m_2: real(
            "m_2",
            "kg",
            p.m_2,
            "mass of a leg's moving part, at l_2/2 from the plate point",
        ),
        l_1: real("l_1", "m", p.l_1, "length of a leg's fixed part"),
        l_2: real("l_2", "m", p.l_2, "length of a leg's moving part"),
        f_p: real(
            "f_p",
            "N.s/m",
            p.f_p,
            "leg damping on the leg's extension rate",
        ),
        g: real("g", "m/s2", p.g, "gravity"),
        leg_length_min: real(
            "leg_length_min",
            "m",
            p.leg_length_min,
            "shortest allowed leg",
        ),
        leg_length_max: real(
            "leg_length_max",
            "m",
            p.leg_length_max,
            "longest allowed leg",
        ),
        max_substep: real(
            "max_substep",
            "s",
            p.max_substep,
            "longest internal RK4 step",
        ),
    }
}

impl ParamRefs {
    /// The parameter values currently in `v`.
    pub fn read(&self, v: &Values) -> Params {
        Params {
            geometry: Geometry {
                r_a: v[self.r_a],
                sigma_a: v[self.sigma_a],
                h_a: v[self.h_a],
                r_b: v[self.r_b],
                sigma_b: v[self.sigma_b],
                h_b: v[self.h_b],
                h_ab: v[self.h_ab],
            },
            m_b: v[self.m_b],
            i_b: self.i_b.map(|h| v[h]),
            m_1: v[self.m_1],
            m_2: v[self.m_2],
            l_1: v[self.l_1],
            l_2: v[self.l_2],
            f_p: v[self.f_p],
            g: v[self.g],
            leg_length_min: v[self.leg_length_min],
            leg_length_max: v[self.leg_length_max],
            max_substep: v[self.max_substep],
        }
    }
}
