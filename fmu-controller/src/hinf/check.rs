//! The rules of the file format: everything that can be wrong with a controller file is found
//! here, once, at initialization, so that running it can never fail on its content.

use nalgebra::DMatrix;

use hinf_file::{HinfFile, Realization, Signal, FORMAT, INPUTS, OUTPUTS, VERSION};

use super::HinfError;

fn invalid(what: impl Into<String>) -> HinfError {
    HinfError::Invalid(what.into())
}

fn signals(which: &str, found: &[Signal], expected: &[(&str, &str)]) -> Result<(), HinfError> {
    let matches = found.len() == expected.len()
        && found
            .iter()
            .zip(expected)
            .all(|(s, (name, unit))| s.name == *name && s.unit == *unit);
    if matches {
        Ok(())
    } else {
        Err(invalid(format!(
            "{which} must be {expected:?} (name, unit) in this order, found {:?}",
            found
                .iter()
                .map(|s| (s.name.as_str(), s.unit.as_str()))
                .collect::<Vec<_>>()
        )))
    }
}

/// A matrix from arrays of rows of the stated shape, or why not.
fn matrix(name: &str, rows: &[Vec<f64>], shape: (usize, usize)) -> Result<DMatrix<f64>, HinfError> {
    if rows.len() != shape.0 || rows.iter().any(|r| r.len() != shape.1) {
        let lengths: Vec<usize> = rows.iter().map(Vec::len).collect();
        return Err(invalid(format!(
            "{name} must be {} x {}, found {} rows of lengths {lengths:?}",
            shape.0,
            shape.1,
            rows.len()
        )));
    }
    let bad = (0..shape.0)
        .flat_map(|r| (0..shape.1).map(move |c| (r, c)))
        .find(|&(r, c)| !rows[r][c].is_finite());
    if let Some((r, c)) = bad {
        return Err(invalid(format!("{name}[{r}][{c}] is not a finite number")));
    }
    Ok(DMatrix::from_fn(shape.0, shape.1, |r, c| rows[r][c]))
}

/// A, B, C, D of one realization with n states.
pub(super) type Matrices = [DMatrix<f64>; 4];

fn realization(which: &str, r: &Realization) -> Result<Matrices, HinfError> {
    let n = r.a.len();
    Ok([
        matrix(&format!("{which}.a"), &r.a, (n, n))?,
        matrix(&format!("{which}.b"), &r.b, (n, 2))?,
        matrix(&format!("{which}.c"), &r.c, (4, n))?,
        matrix(&format!("{which}.d"), &r.d, (4, 2))?,
    ])
}

/// Checks a parsed file; returns the discrete matrices and the sample time.
pub(super) fn check(file: &HinfFile) -> Result<(Matrices, f64), HinfError> {
    if file.format != FORMAT || file.version != VERSION {
        return Err(invalid(format!(
            "format {:?} version {} is not {FORMAT:?} version {VERSION}",
            file.format, file.version
        )));
    }
    signals("inputs", &file.inputs, &INPUTS)?;
    signals("outputs", &file.outputs, &OUTPUTS)?;
    let continuous = realization("continuous", &file.continuous)?;
    let discrete = realization("discrete", &file.discrete.realization)?;
    let n = discrete[0].nrows();
    if continuous[0].nrows() != n || file.design.order != n {
        return Err(invalid(format!(
            "the orders disagree: continuous {}, discrete {n}, design.order {}",
            continuous[0].nrows(),
            file.design.order
        )));
    }
    let ts = file.discrete.sample_time;
    if !(ts > 0.0 && ts.is_finite()) {
        return Err(invalid(format!(
            "discrete.sample_time = {ts} must be a positive time in s"
        )));
    }
    if !matches!(file.discrete.method.as_str(), "tustin" | "zoh") {
        return Err(invalid(format!(
            "discrete.method = {:?} must be \"tustin\" or \"zoh\"",
            file.discrete.method
        )));
    }
    if !(file.design.gamma > 0.0 && file.design.gamma.is_finite()) {
        return Err(invalid(format!(
            "design.gamma = {} must be positive",
            file.design.gamma
        )));
    }
    Ok((discrete, ts))
}
