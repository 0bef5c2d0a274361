//! The closed loop N of the DK-iteration on a frequency grid, and its mu upper bound with a D
//! per frequency.

use super::DkError;
use crate::mu::{mu_upper, MuError};
use crate::norm::{freq_response, NormError};
use crate::ss::{fits, GeneralizedPlant, StateSpace};
use nalgebra::{Complex, DMatrix};

/// The D-scaled mu upper bound (a D per frequency, `mu.rs`) of `n` for `k` scalar blocks and
/// one full performance block. `mu_upper` takes square blocks; the rectangular performance
/// block (performance outputs x remaining inputs) is made square by zero rows or columns,
/// which changes neither mu (only the block's part that meets non-zero entries acts) nor the
/// bound (D restricted to the non-zero part is the same).
pub fn mu_rp(n: &DMatrix<Complex<f64>>, k: usize) -> Result<f64, MuError> {
    let (nz, nw) = (n.nrows() - k, n.ncols() - k);
    let m = k + nz.max(nw);
    let mut padded = DMatrix::zeros(m, m);
    padded.view_mut((0, 0), n.shape()).copy_from(n);
    let mut blocks = vec![1; k];
    blocks.push(nz.max(nw));
    Ok(mu_upper(&padded, &blocks)?.upper)
}

/// Closed-loop frequency responses `N(jw) = P11 + P12 K (I - P22 K)^-1 P21` of `p` with `k`
/// (`u = K y`, as [`crate::ss::lft_lower`]) on the grid, from the responses of P and K: two
/// solves of the plant's and the controller's order instead of one of their sum, a quarter of
/// the work.
pub fn closed_loop_responses(
    p: &GeneralizedPlant,
    k: &StateSpace,
    freqs: &[f64],
) -> Result<Vec<DMatrix<Complex<f64>>>, DkError> {
    fits(p, k)?;
    let (nw, nz) = (p.nw, p.nz);
    freqs
        .iter()
        .map(|&f| {
            let pf = freq_response(&p.sys, f)?;
            let kf = freq_response(k, f)?;
            let p22k = pf.view((nz, nw), (p.ny, p.nu)) * &kf;
            let lhs = DMatrix::identity(p.ny, p.ny) - p22k;
            let y = lhs
                .lu()
                .solve(&pf.view((nz, 0), (p.ny, nw)).into_owned())
                .ok_or(NormError::Singular(f))?;
            Ok(pf.view((0, 0), (nz, nw)) + pf.view((0, nw), (nz, p.nu)) * &kf * y)
        })
        .collect()
}
