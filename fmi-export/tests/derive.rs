//! `#[derive(Variables)]` end to end: the table it declares, the values it reads and writes,
//! and the declaration mistakes it reports.

use fmi_export::{
    Causality, Choice, Declare, DeclareError, Handles, Start, Table, Values, VarType, Variability,
    Variables,
};

/// Another crate's struct (as `printer_physics::platform::Geometry` is for the fine stage).
mod foreign {
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Plate {
        pub radius: f64,
        pub thickness: f64,
    }

    impl Default for Plate {
        fn default() -> Self {
            Plate {
                radius: 0.3,
                thickness: 0.02,
            }
        }
    }
}

#[derive(Variables)]
#[fmi(parameter, remote = foreign::Plate)]
struct PlateParams {
    #[fmi(name = "r_P", unit = "m", description = "plate radius")]
    radius: f64,
    #[fmi(name = "h_P", unit = "m", description = "plate thickness")]
    thickness: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
enum Mode {
    #[default]
    Off,
    On,
}

impl Choice for Mode {
    const CHOICES: &'static str = "off, on";
    fn name(&self) -> &'static str {
        match self {
            Mode::Off => "off",
            Mode::On => "on",
        }
    }
    fn parse(text: &str) -> Option<Self> {
        match text {
            "off" => Some(Mode::Off),
            "on" => Some(Mode::On),
            _ => None,
        }
    }
}

const AXES: [&str; 2] = ["x", "psi"];
const POSE: [(&str, &str, &str); 2] = [("x_U", "m", "unit x"), ("psi_U", "rad", "unit yaw")];

#[derive(Clone, Debug, PartialEq, Variables)]
#[fmi(parameter)]
struct Params {
    #[fmi(unit = "m/s", min = 0.0, max = 1.0, description = "speed")]
    speed: f64,
    #[fmi(suffixes = AXES, units = ["N/m", "N.m/rad"], description = "gain for {i}")]
    kp: [f64; 2],
    #[fmi(choice, description = "switch")]
    mode: Mode,
    #[fmi(description = "seed")]
    seed: i32,
    #[fmi(tunable, description = "enable")]
    enable: bool,
    #[fmi(description = "track")]
    track: String,
    #[fmi(with = PlateParams)]
    plate: foreign::Plate,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            speed: 0.1,
            kp: [500.0, 80.0],
            mode: Mode::On,
            seed: 7,
            enable: true,
            track: "spiral".into(),
            plate: foreign::Plate::default(),
        }
    }
}

#[derive(Clone, Debug, Default, PartialEq, Variables)]
#[fmi(input)]
struct Inputs {
    #[fmi(table = POSE)]
    pose: [f64; 2],
    #[fmi(unit = "N.m", description = "drum {i} torque")]
    tau: [f64; 3],
}

#[derive(Clone, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
struct Offset {
    #[fmi(name = "dx_hat", unit = "m", description = "offset x of anchor {i}")]
    dx: f64,
    #[fmi(name = "dy_hat", unit = "m", description = "offset y of anchor {i}")]
    dy: f64,
}

#[derive(Clone, Debug, Default, PartialEq, Variables)]
#[fmi(output)]
struct Outputs {
    #[fmi(unit = "m", description = "error", depends = ["x_U", "tau"])]
    error: f64,
    #[fmi(names = ["F_x", "F_y"], unit = "N", description = "force")]
    force: [f64; 2],
    #[fmi(description = "slack")]
    slack: bool,
    offset: [Offset; 2],
    #[fmi(calculated_parameter, unit = "s", description = "duration")]
    duration: f64,
}

struct Refs {
    inputs: InputsRefs,
    outputs: OutputsRefs,
    params: ParamsRefs,
}

fn declare() -> (Refs, Table) {
    let mut d = Declare::new();
    let inputs = d.group::<Inputs>();
    let outputs = d.group::<Outputs>();
    let params = d.group::<Params>();
    let table = d.finish().expect("a valid table");
    let refs = Refs {
        inputs,
        outputs,
        params,
    };
    (refs, table)
}

fn names(t: &Table) -> Vec<&str> {
    t.variables().iter().map(|v| v.name.as_str()).collect()
}

#[test]
fn each_field_becomes_its_variables_in_field_order() {
    let (_, t) = declare();
    assert_eq!(
        names(&t),
        [
            "x_U", "psi_U", "tau_1", "tau_2", "tau_3", "error", "F_x", "F_y", "slack", "dx_hat_1",
            "dy_hat_1", "dx_hat_2", "dy_hat_2", "duration", "speed", "kp_x", "kp_psi", "mode",
            "seed", "enable", "track", "r_P", "h_P",
        ]
    );
    let var = |n: &str| t.by_name(n).unwrap().1;
    assert_eq!(
        (var("psi_U").unit, var("psi_U").description.as_str()),
        (Some("rad"), "unit yaw")
    );
    assert_eq!(var("tau_3").description, "drum 3 torque");
    assert_eq!(var("kp_psi").unit, Some("N.m/rad"));
    assert_eq!(var("kp_psi").description, "gain for psi");
    assert_eq!(var("dy_hat_2").description, "offset y of anchor 2");
    assert_eq!(var("slack").var_type(), VarType::Boolean);
    assert_eq!(var("slack").variability, Variability::Discrete);
    assert_eq!(var("duration").causality, Causality::CalculatedParameter);
    assert_eq!(var("duration").start, Start::Real(None));
    assert_eq!(var("enable").variability, Variability::Tunable);
    assert_eq!(var("speed").range, Some((0.0, 1.0)));
    assert_eq!(var("mode").start, Start::String(Some("on".into())));
    assert_eq!(var("h_P").start, Start::Real(Some(0.02)));
    assert_eq!(var("tau_2").start, Start::Real(Some(0.0)));
    // `depends` names a variable (x_U) or an input field (tau: all three).
    assert_eq!(var("error").depends_on, vec![0, 2, 3, 4]);
    assert!(var("F_x").depends_on.is_empty());
}

#[test]
fn the_values_read_back_as_the_structs_and_write_through() {
    let (refs, t) = declare();
    let mut v = Values::from_table(&t);
    assert_eq!(v.read(&refs.params), Ok(Params::default()));
    let out = Outputs {
        error: 0.5,
        force: [1.0, -2.0],
        slack: true,
        offset: [Offset { dx: 0.1, dy: 0.2 }, Offset { dx: 0.3, dy: 0.4 }],
        duration: 12.0,
    };
    v.write(&refs.outputs, &out);
    assert_eq!(v.read(&refs.outputs), Ok(out));
    assert_eq!(v[refs.outputs.offset[1].dy], 0.4);
    let mut inputs = v.read(&refs.inputs).unwrap();
    inputs.tau[2] = 3.0;
    refs.inputs.write(&inputs, &mut v);
    assert_eq!(v[refs.inputs.tau[2]], 3.0);
}

#[test]
fn a_bad_choice_or_a_value_outside_its_range_is_reported_by_name() {
    let (refs, t) = declare();
    let mut v = Values::from_table(&t);
    let p = Params {
        track: "circle".into(),
        ..Params::default()
    };
    v.write(&refs.params, &p);
    assert_eq!(v.read(&refs.params).unwrap().track, "circle");
    v.set_string(refs.params.mode.text(), "sideways");
    assert_eq!(
        v.read(&refs.params).unwrap_err().to_string(),
        "parameter mode: `sideways` is not one of off, on"
    );
    v.set_string(refs.params.mode.text(), "off");
    v[refs.params.speed] = 2.0;
    assert_eq!(
        v.read(&refs.params).unwrap_err().to_string(),
        "parameter speed: 2 is outside its range [0, 1]"
    );
}

fn first_error<G: Variables>() -> DeclareError {
    let mut d = Declare::new();
    let _ = d.group::<Inputs>();
    let _ = d.group::<G>();
    d.finish().expect_err("a declaration mistake")
}

#[derive(Clone, Debug, Default, Variables)]
#[fmi(output)]
struct UnknownDependency {
    #[fmi(unit = "m", depends = ["x_A"])]
    y: f64,
}

#[derive(Clone, Debug, Default, Variables)]
#[fmi(input)]
struct Duplicate {
    #[fmi(name = "x_U", unit = "m")]
    x: f64,
}

#[derive(Clone, Debug, Variables)]
#[fmi(parameter)]
struct StartOutsideRange {
    #[fmi(unit = "m", min = 0.0, max = 1.0)]
    x: f64,
}

impl Default for StartOutsideRange {
    fn default() -> Self {
        StartOutsideRange { x: 2.0 }
    }
}

#[derive(Clone, Debug, Default, Variables)]
#[fmi(parameter)]
struct Misdeclared {
    #[fmi(unit = "m")]
    flag: bool,
}

#[derive(Clone, Debug, Default, Variables)]
#[fmi(input)]
struct ShortList {
    #[fmi(names = ["a", "b"], unit = "m")]
    three: [f64; 3],
}

#[test]
fn declaration_mistakes_name_the_variable() {
    assert_eq!(
        first_error::<UnknownDependency>().to_string(),
        "variable `y`: depends on `x_A`, which names no input declared before it"
    );
    assert_eq!(
        first_error::<Duplicate>(),
        DeclareError::Duplicate("x_U".into())
    );
    assert_eq!(
        first_error::<StartOutsideRange>(),
        DeclareError::BadRange("x".into())
    );
    assert_eq!(
        first_error::<Misdeclared>().to_string(),
        "variable `flag`: only a Real has a unit"
    );
    assert!(first_error::<ShortList>()
        .to_string()
        .starts_with("variable `three`"));
}
