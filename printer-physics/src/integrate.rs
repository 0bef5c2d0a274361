//! Integration inside one communication step: classical Runge-Kutta 4 on equal sub-steps, for
//! both plants.
//!
//! A plant never integrates with the raw communication step (its fastest modes would make the
//! result depend on the master's step): [`advance`] splits the step into [`substeps`] of at
//! most the plant's internal step, as equal as possible, so that the result does not depend on
//! where the master puts its step boundaries beyond rounding.
//!
//! The rate function is the plant's hook into every sub-step: it is called at each of the four
//! stages with the stage's time and state, so a plant evaluates its time-varying inputs at the
//! stage times (the coarse stage's wind), watches what happens inside the step (a cable that
//! goes slack at any stage) or stops the step when its equations have no solution (the fine
//! stage at a singular pose: the error is returned at once). A plant whose rate cannot fail
//! uses `E = std::convert::Infallible`.

use nalgebra::SVector;

/// Number of equal sub-steps of at most `max_step` in a step of `h`, at least one.
///
/// The factor 1 - 1e-12 keeps a quotient that rounding made 2.0000000001 from becoming three
/// sub-steps.
pub fn substeps(h: f64, max_step: f64) -> usize {
    ((h / max_step) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

/// One RK4 step of length `h` of y' = rate(t, y) from (`t`, `y`).
pub fn rk4<const M: usize, E>(
    rate: &mut impl FnMut(f64, &SVector<f64, M>) -> Result<SVector<f64, M>, E>,
    t: f64,
    y: &SVector<f64, M>,
    h: f64,
) -> Result<SVector<f64, M>, E> {
    let k1 = rate(t, y)?;
    let k2 = rate(t + 0.5 * h, &(y + k1 * (0.5 * h)))?;
    let k3 = rate(t + 0.5 * h, &(y + k2 * (0.5 * h)))?;
    let k4 = rate(t + h, &(y + k3 * h))?;
    Ok(y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0))
}

/// Advances `y` from `t` over `h` in [`substeps`]`(h, max_step)` equal RK4 steps; the first
/// error of `rate` ends the step.
pub fn advance<const M: usize, E>(
    rate: &mut impl FnMut(f64, &SVector<f64, M>) -> Result<SVector<f64, M>, E>,
    t: f64,
    y: &SVector<f64, M>,
    h: f64,
    max_step: f64,
) -> Result<SVector<f64, M>, E> {
    advance_with(rate, &mut |_, _| {}, t, y, h, max_step)
}

/// [`advance`] with `substep(t, dt)` called before each sub-step: where a plant advances what
/// it holds constant over a sub-step (an actuator's delivered torque), which `rate` then reads.
pub fn advance_with<const M: usize, E>(
    rate: &mut impl FnMut(f64, &SVector<f64, M>) -> Result<SVector<f64, M>, E>,
    substep: &mut impl FnMut(f64, f64),
    t: f64,
    y: &SVector<f64, M>,
    h: f64,
    max_step: f64,
) -> Result<SVector<f64, M>, E> {
    let n = substeps(h, max_step);
    let dt = h / n as f64;
    let mut y = *y;
    for j in 0..n {
        let tj = t + j as f64 * dt;
        substep(tj, dt);
        y = rk4(rate, tj, &y, dt)?;
    }
    Ok(y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;
    use std::convert::Infallible;

    #[test]
    fn a_step_is_split_into_equal_sub_steps_no_longer_than_asked() {
        assert_eq!(substeps(0.005, 5e-4), 10);
        assert_eq!(substeps(0.005, 2.5e-3), 2);
        // 0.005 / (0.005 / 3) is 3.0000000000000004 in floats: still three sub-steps.
        assert_eq!(substeps(0.005, 0.005 / 3.0), 3);
        assert_eq!(substeps(1e-4, 5e-4), 1);
        assert_eq!(substeps(0.0051, 5e-4), 11);
    }

    #[test]
    fn the_oscillator_keeps_its_energy_to_rk4_accuracy() {
        // x'' = -x over one period: RK4's error is of order h^4 per unit time.
        let mut rate = |_t: f64, y: &Vector2<f64>| Ok::<_, Infallible>(Vector2::new(y[1], -y[0]));
        let period = 2.0 * std::f64::consts::PI;
        let Ok(end) = advance(&mut rate, 0.0, &Vector2::new(1.0, 0.0), period, 0.01);
        assert!((end - Vector2::new(1.0, 0.0)).amax() < 1e-8, "{end}");
    }

    #[test]
    fn the_rate_sees_every_stage_time_and_its_error_ends_the_step() {
        let mut times = Vec::new();
        let mut rate = |t: f64, y: &SVector<f64, 1>| {
            times.push(t);
            Ok::<_, Infallible>(*y)
        };
        let Ok(_) = advance(&mut rate, 1.0, &SVector::<f64, 1>::new(1.0), 0.5, 0.25);
        assert_eq!(times, [1.0, 1.125, 1.125, 1.25, 1.25, 1.375, 1.375, 1.5]);
        let mut calls = 0;
        let mut failing = |t: f64, y: &SVector<f64, 1>| {
            calls += 1;
            if t > 1.25 {
                Err("singular")
            } else {
                Ok(*y)
            }
        };
        let result = advance(&mut failing, 1.0, &SVector::<f64, 1>::new(1.0), 0.5, 0.25);
        assert_eq!((result, calls), (Err("singular"), 6));
    }

    #[test]
    fn the_sub_step_hook_runs_before_each_sub_step_with_its_time_and_length() {
        let mut seen = Vec::new();
        let mut rate = |_t: f64, y: &SVector<f64, 1>| Ok::<_, Infallible>(*y);
        let mut hook = |t: f64, dt: f64| seen.push((t, dt));
        let Ok(_) = advance_with(
            &mut rate,
            &mut hook,
            1.0,
            &SVector::<f64, 1>::new(1.0),
            0.5,
            0.25,
        );
        assert_eq!(seen, [(1.0, 0.25), (1.25, 0.25)]);
    }
}
