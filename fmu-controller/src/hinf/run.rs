//! Running the discrete controller: `x[k+1] = A x[k] + B e[k]`,
//! `u[k] = C x[k] + D e[k]`.
//!
//! The matrices are dynamically sized (the order comes from the file) but every buffer is
//! allocated once, in [`Hinf::new`]: the output is a sum of products over the stored
//! matrices, the update a `gemv` into a scratch vector and a swap, so neither allocates.

use nalgebra::{DMatrix, DVector, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use hinf_file::HinfFile;

use super::check::check;
use super::HinfError;

/// A loaded H-infinity controller with its state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hinf {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
    sample_time: f64,
    gamma: f64,
    state: DVector<f64>,
    scratch: DVector<f64>,
}

impl Hinf {
    /// The controller of a parsed file, at rest (zero state), or what is wrong with the file.
    pub fn new(file: &HinfFile) -> Result<Self, HinfError> {
        let ([a, b, c, d], sample_time) = check(file)?;
        let n = a.nrows();
        Ok(Hinf {
            a,
            b,
            c,
            d,
            sample_time,
            gamma: file.design.gamma,
            state: DVector::zeros(n),
            scratch: DVector::zeros(n),
        })
    }

    /// Controller order n.
    pub fn order(&self) -> usize {
        self.state.len()
    }

    /// The achieved gamma of its design.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// Sample time it was discretized for \[s\].
    pub fn sample_time(&self) -> f64 {
        self.sample_time
    }

    /// u = C x + D e: the four torques [N m] for the tracking error `e` \[m\] of this instant.
    pub fn output(&self, e: &Vector2<f64>) -> Vector4<f64> {
        Vector4::from_fn(|i, _| {
            let cx: f64 = (0..self.state.len())
                .map(|j| self.c[(i, j)] * self.state[j])
                .sum();
            cx + self.d[(i, 0)] * e.x + self.d[(i, 1)] * e.y
        })
    }

    /// x <- A x + B e over one step of `h` \[s\], which must be the sample time (to 1e-9
    /// relative): a discrete controller run at another rate is another controller.
    pub fn advance(&mut self, e: &Vector2<f64>, h: f64) -> Result<(), HinfError> {
        if (h - self.sample_time).abs() > 1e-9 * self.sample_time {
            return Err(HinfError::StepMismatch {
                expected: self.sample_time,
                found: h,
            });
        }
        self.scratch.gemv(1.0, &self.a, &self.state, 0.0);
        for j in 0..self.scratch.len() {
            self.scratch[j] += self.b[(j, 0)] * e.x + self.b[(j, 1)] * e.y;
        }
        std::mem::swap(&mut self.state, &mut self.scratch);
        Ok(())
    }
}
