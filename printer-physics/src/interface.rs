//! The names of SPEC section 7 that several FMUs declare: the printing unit's pose and rates
//! (coarse outputs; fine and controller inputs) and the plate's (fine outputs; controller
//! inputs). One table, so that an output and the inputs it feeds cannot drift apart in name,
//! unit or meaning; the printer system connects them by name.

/// (name, unit, description) of one variable.
pub type Named = (&'static str, &'static str, &'static str);

/// The printing unit's centre of mass and orientation Q_A = Qz(psi) Qx(phi) Qy(theta) (3-5).
pub const UNIT_POSE: [Named; 6] = [
    ("x_A", "m", "printing unit centre of mass x (global frame)"),
    ("y_A", "m", "printing unit centre of mass y"),
    ("z_A", "m", "printing unit centre of mass z"),
    (
        "phi_A",
        "rad",
        "printing unit angle phi, Q_A = Qz(psi) Qx(phi) Qy(theta) (3-5)",
    ),
    ("theta_A", "rad", "printing unit angle theta"),
    ("psi_A", "rad", "printing unit angle psi"),
];

/// Rates of [`UNIT_POSE`].
pub const UNIT_RATE: [Named; 6] = [
    ("vx_A", "m/s", "printing unit centre of mass velocity x"),
    ("vy_A", "m/s", "printing unit centre of mass velocity y"),
    ("vz_A", "m/s", "printing unit centre of mass velocity z"),
    ("dphi_A", "rad/s", "rate of phi_A"),
    ("dtheta_A", "rad/s", "rate of theta_A"),
    ("dpsi_A", "rad/s", "rate of psi_A"),
];

/// Plate B's centre (the nozzle) and orientation Q_B = Qz(zeta) Qy(beta) Qx(alpha) (3-41).
pub const PLATE_POSE: [Named; 6] = [
    ("x_B", "m", "plate B centre x (global frame): the nozzle"),
    ("y_B", "m", "plate B centre y"),
    ("z_B", "m", "plate B centre z"),
    (
        "alpha_B",
        "rad",
        "plate B angle about X_B, Q_B = Qz(zeta) Qy(beta) Qx(alpha) (3-41)",
    ),
    ("beta_B", "rad", "plate B angle about Y_B"),
    ("zeta_B", "rad", "plate B angle about Z_B"),
];

/// Rates of [`PLATE_POSE`].
pub const PLATE_RATE: [Named; 6] = [
    ("vx_B", "m/s", "plate B velocity x"),
    ("vy_B", "m/s", "plate B velocity y"),
    ("vz_B", "m/s", "plate B velocity z"),
    ("dalpha_B", "rad/s", "rate of alpha_B"),
    ("dbeta_B", "rad/s", "rate of beta_B"),
    ("dzeta_B", "rad/s", "rate of zeta_B"),
];

/// What the laser tracker on the unit reports of [`UNIT_POSE`] (Sensors outputs, controller
/// inputs).
pub const UNIT_POSE_MEAS: [Named; 6] = [
    ("x_A_meas", "m", "x_A as the unit's tracker measures it"),
    ("y_A_meas", "m", "y_A as the unit's tracker measures it"),
    ("z_A_meas", "m", "z_A as the unit's tracker measures it"),
    (
        "phi_A_meas",
        "rad",
        "phi_A as the unit's 6-DoF probe measures it",
    ),
    (
        "theta_A_meas",
        "rad",
        "theta_A as the unit's 6-DoF probe measures it",
    ),
    (
        "psi_A_meas",
        "rad",
        "psi_A as the unit's 6-DoF probe measures it",
    ),
];

/// What the laser tracker on the platform reports of [`PLATE_POSE`].
pub const PLATE_POSE_MEAS: [Named; 6] = [
    (
        "x_B_meas",
        "m",
        "x_B (the nozzle) as the platform's tracker measures it",
    ),
    ("y_B_meas", "m", "y_B as the platform's tracker measures it"),
    ("z_B_meas", "m", "z_B as the platform's tracker measures it"),
    (
        "alpha_B_meas",
        "rad",
        "alpha_B as the platform's 6-DoF probe measures it",
    ),
    (
        "beta_B_meas",
        "rad",
        "beta_B as the platform's 6-DoF probe measures it",
    ),
    (
        "zeta_B_meas",
        "rad",
        "zeta_B as the platform's 6-DoF probe measures it",
    ),
];

/// What the drum encoders report of the drum angles `phi_m_1..4`.
pub const DRUM_ANGLE_MEAS: [Named; 4] = [
    (
        "phi_m_1_meas",
        "rad",
        "drum 1 angle as its encoder counts it",
    ),
    (
        "phi_m_2_meas",
        "rad",
        "drum 2 angle as its encoder counts it",
    ),
    (
        "phi_m_3_meas",
        "rad",
        "drum 3 angle as its encoder counts it",
    ),
    (
        "phi_m_4_meas",
        "rad",
        "drum 4 angle as its encoder counts it",
    ),
];

/// What the load cells report of the cable tensions `tension_1..4`.
pub const TENSION_MEAS: [Named; 4] = [
    (
        "tension_1_meas",
        "N",
        "cable 1 tension as its drum's load cell measures it",
    ),
    (
        "tension_2_meas",
        "N",
        "cable 2 tension as its drum's load cell measures it",
    ),
    (
        "tension_3_meas",
        "N",
        "cable 3 tension as its drum's load cell measures it",
    ),
    (
        "tension_4_meas",
        "N",
        "cable 4 tension as its drum's load cell measures it",
    ),
];
