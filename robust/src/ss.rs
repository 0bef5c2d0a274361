//! State-space systems, partitioned generalized plants, lower LFT and the JSON file formats.
//!
//! # JSON format of a generalized plant
//!
//! ```json
//! { "a": [[..], ..], "b": [[..], ..], "c": [[..], ..], "d": [[..], ..],
//!   "nw": 2, "nu": 1, "nz": 2, "ny": 1 }
//! ```
//! `a` is n x n, `b` is n x (nw+nu), `c` is (nz+ny) x n, `d` is (nz+ny) x (nw+nu), each a
//! row-major array of rows. Inputs are ordered `[w; u]` (exogenous, then control), outputs
//! `[z; y]` (performance, then measurement), as in Zhou-Doyle-Glover (ZDG) "Robust and Optimal
//! Control", eq. (14.1). A matrix with zero rows is written `[]`; its column count follows from
//! the partition sizes, which is why they are stored explicitly.
//!
//! # JSON format of a controller
//!
//! The same `a`, `b`, `c`, `d` fields (inputs y, outputs u, positive feedback `u = K y`, the
//! convention of ZDG ch. 16 and of MATLAB/python-control `hinfsyn`), plus `"ny"` (inputs) and
//! `"nu"` (outputs) and, written by the synthesis, the design figures (see `bin/hinfsyn.rs`).

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Errors building a state-space model from matrices or a file.
#[derive(Debug, Error, PartialEq)]
pub enum ModelError {
    /// Matrix dimensions are inconsistent.
    #[error("dimension mismatch: {0}")]
    Dimension(String),
    /// A nested array is ragged (rows of different lengths).
    #[error("matrix `{0}` has rows of different lengths")]
    Ragged(&'static str),
    /// A matrix entry is NaN or infinite.
    #[error("matrix `{0}` has a non-finite entry")]
    NonFinite(&'static str),
}

/// A continuous-time (or, after discretization, discrete-time) state-space model
/// `x' = A x + B u`, `y = C x + D u`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// State matrix, n x n.
    pub a: DMatrix<f64>,
    /// Input matrix, n x m.
    pub b: DMatrix<f64>,
    /// Output matrix, p x n.
    pub c: DMatrix<f64>,
    /// Feedthrough, p x m.
    pub d: DMatrix<f64>,
}

impl StateSpace {
    /// Builds a model, checking that the four matrices conform.
    pub fn new(
        a: DMatrix<f64>,
        b: DMatrix<f64>,
        c: DMatrix<f64>,
        d: DMatrix<f64>,
    ) -> Result<Self, ModelError> {
        let n = a.nrows();
        if a.ncols() != n || b.nrows() != n || c.ncols() != n {
            return Err(ModelError::Dimension(format!(
                "A {}x{}, B {}x{}, C {}x{}",
                a.nrows(),
                a.ncols(),
                b.nrows(),
                b.ncols(),
                c.nrows(),
                c.ncols()
            )));
        }
        if d.nrows() != c.nrows() || d.ncols() != b.ncols() {
            return Err(ModelError::Dimension(format!(
                "D is {}x{}, expected {}x{}",
                d.nrows(),
                d.ncols(),
                c.nrows(),
                b.ncols()
            )));
        }
        for (name, m) in [("a", &a), ("b", &b), ("c", &c), ("d", &d)] {
            if m.iter().any(|v| !v.is_finite()) {
                return Err(ModelError::NonFinite(name));
            }
        }
        Ok(Self { a, b, c, d })
    }

    /// Number of states.
    pub fn nstates(&self) -> usize {
        self.a.nrows()
    }

    /// Number of inputs.
    pub fn ninputs(&self) -> usize {
        self.b.ncols()
    }

    /// Number of outputs.
    pub fn noutputs(&self) -> usize {
        self.c.nrows()
    }
}

/// A generalized plant P with inputs `[w; u]` and outputs `[z; y]` (ZDG eq. (14.1)).
#[derive(Debug, Clone, PartialEq)]
pub struct GeneralizedPlant {
    /// The whole plant.
    pub sys: StateSpace,
    /// Number of exogenous inputs w.
    pub nw: usize,
    /// Number of control inputs u.
    pub nu: usize,
    /// Number of performance outputs z.
    pub nz: usize,
    /// Number of measurements y.
    pub ny: usize,
}

impl GeneralizedPlant {
    /// Builds a partitioned plant, checking the partition sizes against the matrices.
    pub fn new(
        sys: StateSpace,
        nw: usize,
        nu: usize,
        nz: usize,
        ny: usize,
    ) -> Result<Self, ModelError> {
        if sys.ninputs() != nw + nu || sys.noutputs() != nz + ny {
            return Err(ModelError::Dimension(format!(
                "plant has {} inputs and {} outputs, partitions say nw+nu = {} and nz+ny = {}",
                sys.ninputs(),
                sys.noutputs(),
                nw + nu,
                nz + ny
            )));
        }
        Ok(Self {
            sys,
            nw,
            nu,
            nz,
            ny,
        })
    }

    /// B1 (n x nw).
    pub fn b1(&self) -> DMatrix<f64> {
        self.sys.b.columns(0, self.nw).into_owned()
    }
    /// B2 (n x nu).
    pub fn b2(&self) -> DMatrix<f64> {
        self.sys.b.columns(self.nw, self.nu).into_owned()
    }
    /// C1 (nz x n).
    pub fn c1(&self) -> DMatrix<f64> {
        self.sys.c.rows(0, self.nz).into_owned()
    }
    /// C2 (ny x n).
    pub fn c2(&self) -> DMatrix<f64> {
        self.sys.c.rows(self.nz, self.ny).into_owned()
    }
    /// D11 (nz x nw).
    pub fn d11(&self) -> DMatrix<f64> {
        self.sys.d.view((0, 0), (self.nz, self.nw)).into_owned()
    }
    /// D12 (nz x nu).
    pub fn d12(&self) -> DMatrix<f64> {
        self.sys
            .d
            .view((0, self.nw), (self.nz, self.nu))
            .into_owned()
    }
    /// D21 (ny x nw).
    pub fn d21(&self) -> DMatrix<f64> {
        self.sys
            .d
            .view((self.nz, 0), (self.ny, self.nw))
            .into_owned()
    }
    /// D22 (ny x nu).
    pub fn d22(&self) -> DMatrix<f64> {
        self.sys
            .d
            .view((self.nz, self.nw), (self.ny, self.nu))
            .into_owned()
    }
}

/// Whether controller `k` (inputs y, outputs u) fits the measurement and control channels of
/// `p`.
pub fn fits(p: &GeneralizedPlant, k: &StateSpace) -> Result<(), ModelError> {
    if k.ninputs() != p.ny || k.noutputs() != p.nu {
        return Err(ModelError::Dimension(format!(
            "controller is {}x{} (outputs x inputs), plant needs {}x{}",
            k.noutputs(),
            k.ninputs(),
            p.nu,
            p.ny
        )));
    }
    Ok(())
}

/// Lower linear fractional transformation F_l(P, K): the closed loop from w to z with the
/// controller K (inputs y, outputs u) in positive feedback `u = K y` (ZDG section 10.1).
/// Returns `Dimension` if K does not fit, and `Dimension` too if the loop is ill-posed
/// (I - D_K D22 singular).
pub fn lft_lower(p: &GeneralizedPlant, k: &StateSpace) -> Result<StateSpace, ModelError> {
    fits(p, k)?;
    let (n, nk) = (p.sys.nstates(), k.nstates());
    let (b1, b2, c1, c2) = (p.b1(), p.b2(), p.c1(), p.c2());
    let (d11, d12, d21, d22) = (p.d11(), p.d12(), p.d21(), p.d22());
    // u = M (Dk C2 xp + Ck xk + Dk D21 w), M = (I - Dk D22)^-1.
    let m = (DMatrix::identity(p.nu, p.nu) - &k.d * &d22)
        .try_inverse()
        .ok_or_else(|| ModelError::Dimension("ill-posed loop: I - Dk D22 singular".into()))?;
    let u_xp = &m * &k.d * &c2;
    let u_xk = &m * &k.c;
    let u_w = &m * &k.d * &d21;
    // y = C2 xp + D21 w + D22 u.
    let y_xp = &c2 + &d22 * &u_xp;
    let y_xk = &d22 * &u_xk;
    let y_w = &d21 + &d22 * &u_w;
    let mut a = DMatrix::zeros(n + nk, n + nk);
    a.view_mut((0, 0), (n, n))
        .copy_from(&(&p.sys.a + &b2 * &u_xp));
    a.view_mut((0, n), (n, nk)).copy_from(&(&b2 * &u_xk));
    a.view_mut((n, 0), (nk, n)).copy_from(&(&k.b * &y_xp));
    a.view_mut((n, n), (nk, nk))
        .copy_from(&(&k.a + &k.b * &y_xk));
    let mut b = DMatrix::zeros(n + nk, p.nw);
    b.view_mut((0, 0), (n, p.nw)).copy_from(&(&b1 + &b2 * &u_w));
    b.view_mut((n, 0), (nk, p.nw)).copy_from(&(&k.b * &y_w));
    let mut c = DMatrix::zeros(p.nz, n + nk);
    c.view_mut((0, 0), (p.nz, n))
        .copy_from(&(&c1 + &d12 * &u_xp));
    c.view_mut((0, n), (p.nz, nk)).copy_from(&(&d12 * &u_xk));
    let d = &d11 + &d12 * &u_w;
    StateSpace::new(a, b, c, d)
}

/// The JSON form of a generalized plant (see the module documentation).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlantFile {
    /// A, row-major.
    pub a: Vec<Vec<f64>>,
    /// B = [B1 B2], row-major.
    pub b: Vec<Vec<f64>>,
    /// C = [C1; C2], row-major.
    pub c: Vec<Vec<f64>>,
    /// D = [D11 D12; D21 D22], row-major.
    pub d: Vec<Vec<f64>>,
    /// Number of exogenous inputs.
    pub nw: usize,
    /// Number of control inputs.
    pub nu: usize,
    /// Number of performance outputs.
    pub nz: usize,
    /// Number of measurements.
    pub ny: usize,
}

/// Converts nested rows to a matrix of known shape (needed for zero-row matrices).
pub fn matrix_from_rows(
    name: &'static str,
    rows: &[Vec<f64>],
    nrows: usize,
    ncols: usize,
) -> Result<DMatrix<f64>, ModelError> {
    if rows.len() != nrows {
        return Err(ModelError::Dimension(format!(
            "`{name}` has {} rows, expected {nrows}",
            rows.len()
        )));
    }
    if rows.iter().any(|r| r.len() != ncols) {
        return Err(if rows.iter().all(|r| r.len() == rows[0].len()) {
            ModelError::Dimension(format!("`{name}` rows must have {ncols} entries"))
        } else {
            ModelError::Ragged(name)
        });
    }
    Ok(DMatrix::from_fn(nrows, ncols, |i, j| rows[i][j]))
}

/// Converts a matrix to nested rows (row-major).
pub fn matrix_to_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

impl PlantFile {
    /// Checks the file's matrices and builds the partitioned plant.
    pub fn to_plant(&self) -> Result<GeneralizedPlant, ModelError> {
        let n = self.a.len();
        let (m, p) = (self.nw + self.nu, self.nz + self.ny);
        let sys = StateSpace::new(
            matrix_from_rows("a", &self.a, n, n)?,
            matrix_from_rows("b", &self.b, n, m)?,
            matrix_from_rows("c", &self.c, p, n)?,
            matrix_from_rows("d", &self.d, p, m)?,
        )?;
        GeneralizedPlant::new(sys, self.nw, self.nu, self.nz, self.ny)
    }

    /// The file form of a plant.
    pub fn from_plant(p: &GeneralizedPlant) -> Self {
        Self {
            a: matrix_to_rows(&p.sys.a),
            b: matrix_to_rows(&p.sys.b),
            c: matrix_to_rows(&p.sys.c),
            d: matrix_to_rows(&p.sys.d),
            nw: p.nw,
            nu: p.nu,
            nz: p.nz,
            ny: p.ny,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_round_trip_keeps_zero_row_matrices() {
        // A static plant (no states): z = w + u, y = w.
        let sys = StateSpace::new(
            DMatrix::zeros(0, 0),
            DMatrix::zeros(0, 2),
            DMatrix::zeros(2, 0),
            DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 0.0]),
        )
        .unwrap();
        let p = GeneralizedPlant::new(sys, 1, 1, 1, 1).unwrap();
        let text = serde_json::to_string(&PlantFile::from_plant(&p)).unwrap();
        let back: PlantFile = serde_json::from_str(&text).unwrap();
        assert_eq!(back.to_plant().unwrap(), p);
    }

    #[test]
    fn ragged_and_mis_sized_files_are_refused() {
        let f = PlantFile {
            a: vec![vec![1.0, 2.0], vec![3.0]],
            b: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
            c: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
            d: vec![vec![0.0, 0.0], vec![0.0, 0.0]],
            nw: 1,
            nu: 1,
            nz: 1,
            ny: 1,
        };
        assert_eq!(f.to_plant(), Err(ModelError::Ragged("a")));
        let g = PlantFile {
            a: vec![vec![1.0, 2.0], vec![3.0, 4.0]],
            nw: 2,
            ..f
        };
        assert!(matches!(g.to_plant(), Err(ModelError::Dimension(_))));
    }

    #[test]
    fn lft_of_static_gains_matches_hand_computation() {
        // P: z = w + u, y = w + 0.5 u; K = 2 (positive feedback).
        // u = 2 (w + 0.5 u) => u = 2 w / (1 - 1) is ill-posed; use K = 1: u = w + 0.5u => u = 2w,
        // z = 3 w.
        let p = GeneralizedPlant::new(
            StateSpace::new(
                DMatrix::zeros(0, 0),
                DMatrix::zeros(0, 2),
                DMatrix::zeros(2, 0),
                DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 0.5]),
            )
            .unwrap(),
            1,
            1,
            1,
            1,
        )
        .unwrap();
        let k = |g: f64| {
            StateSpace::new(
                DMatrix::zeros(0, 0),
                DMatrix::zeros(0, 1),
                DMatrix::zeros(1, 0),
                DMatrix::from_element(1, 1, g),
            )
            .unwrap()
        };
        let cl = lft_lower(&p, &k(1.0)).unwrap();
        assert!((cl.d[(0, 0)] - 3.0).abs() < 1e-14);
        assert!(lft_lower(&p, &k(2.0)).is_err());
    }
}
