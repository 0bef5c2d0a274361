//! The printer as designed: the thesis's nominal values (Tables 4-1 to 4-6, with the errata of
//! SPEC 2.1 and 3), the nominal anchors and the pre-tension, each written once.
//!
//! Three crates start from these values: the coarse plant's and the fine plant's parameter
//! defaults, and the controller's nominal model of both. The controller is never told the
//! plant's actual parameters (SPEC 2.5); what it assumes is that the printer was built as
//! designed, so a change here changes the plants' defaults and the controller's model alike.
//! Modelling choices that only a plant makes (its wind model, support structure, crane,
//! integration step, stroke limits) stay with that plant.

use nalgebra::Vector3;

use crate::cable::{split_offsets, NOMINAL_ANCHORS, NOMINAL_HEIGHT};
use crate::catenary::CableProperties;
use crate::platform::Geometry;
use crate::platform_dynamics::Plant;
use crate::platform_energy::Masses;

/// Gravity, m/s^2, along -Z.
pub const GRAVITY: f64 = 9.81;

/// The Stewart-Gough platform's dimensions (SPEC 3; Tables 4-5, 4-6 and (7-3)); field by
/// field in [`Geometry`]. Its base is the printing unit itself: r_A and h_A are the unit's
/// radius and height (Table 4-3), for the coarse stage too.
pub const PLATFORM: Geometry = Geometry {
    r_a: 0.4,
    sigma_a: std::f64::consts::FRAC_PI_3,
    h_a: 1.5,
    r_b: 0.12,
    sigma_b: 0.1 * std::f64::consts::PI,
    h_b: 0.02,
    h_ab: 0.18,
};

/// The cable material of Table 4-1 (Dyneema). Units: kg/m^3, m, Pa.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableMaterial {
    /// Density rho_c, 1000 kg/m^3.
    pub rho_c: f64,
    /// Radius r_c, 0.01 m.
    pub r_c: f64,
    /// Young's modulus E_c, 60 GPa, the already-halved modulus of Table 4-1.
    pub e_c: f64,
}

impl CableMaterial {
    /// Axial stiffness and weight per length of a cable of this material under gravity `g`.
    pub fn properties(&self, g: f64) -> CableProperties {
        CableProperties::from_material(self.rho_c, self.r_c, self.e_c, g)
    }
}

/// A motor drum of Table 4-2. Units: m, kg m^2, N m s/rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drum {
    /// Radius r_m, 0.1 m: Table 4-2 prints 0.01, which agrees with neither I_m nor the
    /// tensions the thesis reports (SPEC 2.1 erratum).
    pub r_m: f64,
    /// Inertia I_m, 1 kg m^2.
    pub i_m: f64,
    /// Friction f_m, 50 N m s/rad.
    pub f_m: f64,
}

/// The coarse stage as designed (SPEC 2.1). Units: kg, m, N m, N, m/s^2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoarseDesign {
    /// Mass of the printing unit m_A, 250 kg (Table 4-3); its radius and height are
    /// [`PLATFORM`]'s r_A and h_A.
    pub m_a: f64,
    /// The four horizontal cables' material.
    pub cable: CableMaterial,
    /// Each of the four drums.
    pub drum: Drum,
    /// Split-point offset c = 0.8 m + r_A, body frame, horizontal, towards each cable's anchor.
    pub c_split: f64,
    /// Split attachment height offset d = 0.3 h_A (the split parts are rigid, SPEC 2.2).
    pub d_split: f64,
    /// Anchors (x, y), numbered clockwise from bottom-left.
    pub anchors: [[f64; 2]; 4],
    /// Height of the anchors and of the unit's centre of mass at the start: the cables run
    /// horizontally.
    pub height: f64,
    /// Reference length l_0 of l = l_0 - r_m phi, 7.00 m: every cable's length at the origin.
    pub l_0: f64,
    /// Pre-tension: the least drum torque of the start equilibrium, 2000 N m (20 kN, 4-4-7).
    pub tau_pre: f64,
    /// Horizontal tension below which a cable counts as slack, 100 N.
    pub slack_tension: f64,
    /// Gravity.
    pub g: f64,
}

/// The coarse stage's nominal values.
pub const COARSE: CoarseDesign = CoarseDesign {
    m_a: 250.0,
    cable: CableMaterial {
        rho_c: 1000.0,
        r_c: 0.01,
        e_c: 60e9,
    },
    drum: Drum {
        r_m: 0.1,
        i_m: 1.0,
        f_m: 50.0,
    },
    c_split: 1.2,
    d_split: 0.45,
    anchors: NOMINAL_ANCHORS,
    height: NOMINAL_HEIGHT,
    l_0: 7.0,
    tau_pre: 2000.0,
    slack_tension: 100.0,
    g: GRAVITY,
};

impl CoarseDesign {
    /// The horizontal cables' axial stiffness and weight per length.
    pub fn cable_properties(&self) -> CableProperties {
        self.cable.properties(self.g)
    }

    /// Body-fixed split-point offsets c_0i (3-25), towards the anchors.
    pub fn split_offsets(&self) -> [Vector3<f64>; 4] {
        split_offsets(&self.anchors, self.c_split)
    }

    /// The anchors a_i at their height.
    pub fn anchor_points(&self) -> [Vector3<f64>; 4] {
        self.anchors.map(|[x, y]| Vector3::new(x, y, self.height))
    }
}

/// Plate B of Table 4-6, which carries the nozzle. Units: kg, kg m^2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plate {
    /// Mass m_B, 4 kg.
    pub m_b: f64,
    /// Principal inertias about X_B, Y_B, Z_B, 1 kg m^2 each.
    pub i_b: [f64; 3],
}

/// One of the platform's six legs, Table 4-4: a fixed part on the base and a moving part on
/// the plate. Units: kg, m, N s/m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// Mass of the fixed part m_1, 0.7 kg.
    pub m_1: f64,
    /// Mass of the moving part m_2, 0.3 kg.
    pub m_2: f64,
    /// Length of the fixed part l_1, 0.3 m; its mass sits at l_1/2 from A_i.
    pub l_1: f64,
    /// Length of the moving part l_2, 0.3 m; its mass sits at l_2/2 from B_i.
    pub l_2: f64,
    /// Damping f_p on the leg's length rate, 50 N s/m.
    pub f_p: f64,
}

/// The fine stage's mechanics as designed (SPEC 3): the fine plant's defaults, the
/// controller's model of the platform, and the shape in which the fine plant hands its own
/// parameters to the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FineDesign {
    /// The platform's dimensions.
    pub geometry: Geometry,
    /// The plate.
    pub plate: Plate,
    /// Each of the six legs.
    pub leg: Leg,
    /// Gravity.
    pub g: f64,
}

/// The fine stage's nominal values.
pub const FINE: FineDesign = FineDesign {
    geometry: PLATFORM,
    plate: Plate {
        m_b: 4.0,
        i_b: [1.0; 3],
    },
    leg: Leg {
        m_1: 0.7,
        m_2: 0.3,
        l_1: 0.3,
        l_2: 0.3,
        f_p: 50.0,
    },
    g: GRAVITY,
};

impl FineDesign {
    /// The inertial data of the energies: each leg's masses at the middle of its part.
    pub fn masses(&self) -> Masses {
        let (plate, leg) = (&self.plate, &self.leg);
        Masses {
            m_b: plate.m_b,
            i_b: Vector3::from(plate.i_b),
            m_1: leg.m_1,
            m_2: leg.m_2,
            c_1: 0.5 * leg.l_1,
            c_2: 0.5 * leg.l_2,
            g: self.g,
        }
    }

    /// The platform as its equations of motion see it.
    pub fn plant(&self) -> Plant {
        Plant {
            masses: self.masses(),
            b0: self.geometry.plate_points_local(),
            f_p: self.leg.f_p,
        }
    }

    /// The mass that moves with the plate: the plate and the legs' moving parts, m_B + 6 m_2.
    pub fn carried_mass(&self) -> f64 {
        self.plate.m_b + 6.0 * self.leg.m_2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_coarse_design_has_spec_2_1s_derived_values() {
        // EA = 1.885e7 N and rho_u = 0.314 kg/m (SPEC 2.1).
        let cable = COARSE.cable_properties();
        assert!((cable.ea - 1.885e7).abs() < 1e4, "{}", cable.ea);
        assert!((cable.w / GRAVITY - 0.314).abs() < 1e-3, "{}", cable.w);
        // c = 0.8 + r_A, d = 0.3 h_A.
        assert!((COARSE.c_split - (0.8 + PLATFORM.r_a)).abs() < 1e-15);
        assert!((COARSE.d_split - 0.3 * PLATFORM.h_a).abs() < 1e-15);
        // Every cable spans l_0 at the origin.
        for (c, a) in COARSE.split_offsets().iter().zip(COARSE.anchor_points()) {
            let centre = Vector3::new(0.0, 0.0, COARSE.height);
            assert!(((centre + c - a).norm() - COARSE.l_0).abs() < 1e-3);
        }
    }

    #[test]
    fn the_fine_design_puts_the_leg_masses_mid_part() {
        let m = FINE.masses();
        assert_eq!((m.c_1, m.c_2), (0.15, 0.15));
        assert!((FINE.carried_mass() - 5.8).abs() < 1e-12);
        assert_eq!(FINE.plant().b0, PLATFORM.plate_points_local());
        assert_eq!(Geometry::default(), PLATFORM);
    }
}
