//! The H-infinity controller file, `hinf.json`: one serde type for its writer and its reader.
//!
//! In the plant-controller loop the file is the hand-over from the offline design to the
//! running controller: the robust-design tools (crate `robust-design`, SPEC 5) synthesize the
//! coarse stage's H-infinity controller (5-4) and write it in this format; the controller FMU
//! reads it from its resources at initialization and runs its discrete realization every step.
//! Both sides use [`HinfFile`], so what one writes the other reads. This crate holds only the
//! format: the controller checks the content against the rules below, the design tools fill
//! it.
//!
//! # Format (version 1)
//!
//! One JSON object; matrices are arrays of rows (row-major), every number finite:
//!
//! ```json
//! {
//!   "format": "printer-hinf-controller",
//!   "version": 1,
//!   "description": "free text: plant, weights, who made it and how",
//!   "inputs":  [{"name": "e_x", "unit": "m"}, {"name": "e_y", "unit": "m"}],
//!   "outputs": [{"name": "tau_1", "unit": "N.m"}, {"name": "tau_2", "unit": "N.m"},
//!               {"name": "tau_3", "unit": "N.m"}, {"name": "tau_4", "unit": "N.m"}],
//!   "continuous": {"a": [[...]], "b": [[...]], "c": [[...]], "d": [[...]]},
//!   "discrete": {"sample_time": 0.005, "method": "tustin",
//!                "a": [[...]], "b": [[...]], "c": [[...]], "d": [[...]]},
//!   "design": {"gamma": 0.359, "gamma_optimal": 0.355, "order": 26, "figures": {...}}
//! }
//! ```
//!
//! - Inputs, in this order ([`INPUTS`]): e_x = x_ref - x_A and e_y = y_ref - y_A \[m\], the
//!   coarse tracking error (thesis Fig. 5-10: the controller sees r - y).
//! - Outputs, in this order ([`OUTPUTS`]): the four drum torques [N m] added to the other
//!   coarse terms (cables numbered as SPEC 2.1).
//! - `continuous`: x' = A x + B e, u = C x + D e, the synthesized controller (n states), kept
//!   for analysis and for re-discretization.
//! - `discrete`: `x[k+1] = A x[k] + B e[k]`, `u[k] = C x[k] + D e[k]` at `sample_time` \[s\] (the
//!   communication step); `method` is `"tustin"` or `"zoh"`. This is what runs: the output
//!   uses the error of the same instant (D, direct feedthrough), the state advances in the
//!   step with the error held.
//! - `design`: `gamma` (achieved closed-loop H-infinity norm of the generalized plant),
//!   `gamma_design` (the gamma the synthesis was run at, optional), `gamma_optimal` (the
//!   optimum found, optional), `order` (= n), and `figures`, any JSON object of further design
//!   figures (NS/NP/RS/RP margins, crossover frequencies, ...), kept verbatim for reports.
//!
//! Both realizations must have the same order n; A is n x n, B n x 2, C 4 x n, D 4 x 2.
//!
//! The structs list their fields in alphabetical order, the order in which serde_json writes
//! a JSON object's keys, so that a file read and written again is the same text.

use serde::{Deserialize, Serialize};

/// The `format` tag of the file.
pub const FORMAT: &str = "printer-hinf-controller";
/// The file version of this format.
pub const VERSION: u32 = 1;
/// The controller's inputs (name, unit), in order: the coarse tracking error.
pub const INPUTS: [(&str, &str); 2] = [("e_x", "m"), ("e_y", "m")];
/// The controller's outputs (name, unit), in order: the four drum torques.
pub const OUTPUTS: [(&str, &str); 4] = [
    ("tau_1", "N.m"),
    ("tau_2", "N.m"),
    ("tau_3", "N.m"),
    ("tau_4", "N.m"),
];

/// One signal of the controller's interface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Signal {
    /// Its name.
    pub name: String,
    /// Its unit.
    pub unit: String,
}

impl Signal {
    /// The signals of a (name, unit) list such as [`INPUTS`].
    pub fn list(signals: &[(&str, &str)]) -> Vec<Signal> {
        signals
            .iter()
            .map(|(name, unit)| Signal {
                name: (*name).to_owned(),
                unit: (*unit).to_owned(),
            })
            .collect()
    }
}

/// A realization x' = A x + B u (or x[k+1] = ...), y = C x + D u, as arrays of rows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Realization {
    /// A, n x n.
    pub a: Vec<Vec<f64>>,
    /// B, n x 2.
    pub b: Vec<Vec<f64>>,
    /// C, 4 x n.
    pub c: Vec<Vec<f64>>,
    /// D, 4 x 2.
    pub d: Vec<Vec<f64>>,
}

/// The discretized realization, the one that runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Discrete {
    /// The matrices.
    #[serde(flatten)]
    pub realization: Realization,
    /// `tustin` or `zoh`.
    pub method: String,
    /// Sample time \[s\].
    pub sample_time: f64,
}

/// Design figures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// Further figures, verbatim.
    #[serde(default, skip_serializing_if = "serde_json::Value::is_null")]
    pub figures: serde_json::Value,
    /// The closed-loop norm the written controller achieves. Not finite when it does not
    /// stabilize the plant (a reduction gone wrong); serde_json writes that as `null`, which
    /// no reader accepts.
    pub gamma: f64,
    /// The gamma the synthesis was run at, when known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_design: Option<f64>,
    /// Optimal gamma, when known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_optimal: Option<f64>,
    /// Controller order.
    pub order: usize,
}

/// The whole file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HinfFile {
    /// The synthesized controller.
    pub continuous: Realization,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Figures.
    pub design: Design,
    /// The one that runs.
    pub discrete: Discrete,
    /// Must be [`FORMAT`].
    pub format: String,
    /// [`INPUTS`].
    pub inputs: Vec<Signal>,
    /// [`OUTPUTS`].
    pub outputs: Vec<Signal>,
    /// Must be [`VERSION`].
    pub version: u32,
}

impl HinfFile {
    /// A file of this format and version with the given content and the interface of
    /// [`INPUTS`] and [`OUTPUTS`].
    pub fn new(
        description: String,
        continuous: Realization,
        discrete: Discrete,
        design: Design,
    ) -> Self {
        HinfFile {
            continuous,
            description,
            design,
            discrete,
            format: FORMAT.to_owned(),
            inputs: Signal::list(&INPUTS),
            outputs: Signal::list(&OUTPUTS),
            version: VERSION,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_state() -> HinfFile {
        let realization = Realization {
            a: vec![vec![0.5]],
            b: vec![vec![1.0, 0.0]],
            c: vec![vec![1.0], vec![0.0], vec![0.0], vec![-1.0]],
            d: vec![
                vec![10.0, 0.0],
                vec![0.0, 10.0],
                vec![0.0, 0.0],
                vec![0.0, 0.0],
            ],
        };
        HinfFile::new(
            "test controller".to_owned(),
            realization.clone(),
            Discrete {
                realization,
                method: "zoh".to_owned(),
                sample_time: 0.005,
            },
            Design {
                figures: serde_json::json!({"note": "hand-made", "peak": 1.25e-7}),
                gamma: 0.5,
                gamma_design: None,
                gamma_optimal: Some(0.4999999999999999),
                order: 1,
            },
        )
    }

    #[test]
    fn a_written_file_reads_back_equal_and_writes_the_same_text() {
        let file = one_state();
        let text = serde_json::to_string(&file).unwrap();
        let back: HinfFile = serde_json::from_str(&text).unwrap();
        assert_eq!(back, file);
        assert_eq!(serde_json::to_string(&back).unwrap(), text);
        // Keys in serde_json's order, the optional figure left out, the matrices flattened
        // into `discrete`.
        assert!(text.starts_with("{\"continuous\":{\"a\":[[0.5]]"), "{text}");
        assert!(!text.contains("gamma_design"), "{text}");
        assert!(
            text.contains("\"discrete\":{\"a\":[[0.5]],\"b\":[[1.0,0.0]]"),
            "{text}"
        );
        assert!(text.ends_with("\"version\":1}"), "{text}");
    }

    #[test]
    fn the_interface_is_the_documented_one() {
        let file = one_state();
        let names: Vec<&str> = file.inputs.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(names, ["e_x", "e_y"]);
        assert_eq!(file.outputs.len(), 4);
        let last = &file.outputs[3];
        assert_eq!((last.name.as_str(), last.unit.as_str()), ("tau_4", "N.m"));
        assert_eq!((file.format.as_str(), file.version), (FORMAT, VERSION));
    }

    #[test]
    fn optional_parts_may_be_missing_and_a_missing_gamma_is_refused() {
        let minimal = r#"{"format": "printer-hinf-controller", "version": 1,
            "inputs": [], "outputs": [],
            "continuous": {"a": [], "b": [], "c": [], "d": []},
            "discrete": {"sample_time": 0.005, "method": "tustin", "a": [], "b": [], "c": [], "d": []},
            "design": {"gamma": 1.0, "order": 0}}"#;
        let file: HinfFile = serde_json::from_str(minimal).unwrap();
        assert_eq!(file.description, "");
        assert_eq!(
            (file.design.gamma_optimal, file.design.figures.is_null()),
            (None, true)
        );
        let no_gamma = minimal.replace("\"gamma\": 1.0, ", "");
        let err = serde_json::from_str::<HinfFile>(&no_gamma).unwrap_err();
        assert!(err.to_string().contains("missing field `gamma`"), "{err}");
    }
}
