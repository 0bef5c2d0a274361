//! Tests of the D-step's scales and of the scaled plant's closed loop.

use super::{closed_loop_responses, mu_rp, scale_plant, static_scales};
use crate::linalg::{sigma_max_c, SplitMix64};
use crate::norm::freq_response;
use crate::ss::{lft_lower, GeneralizedPlant, StateSpace};
use nalgebra::{Complex, DMatrix};

fn cmatrix(rng: &mut SplitMix64, r: usize, c: usize) -> DMatrix<Complex<f64>> {
    DMatrix::from_fn(r, c, |_, _| Complex::new(rng.normal(), rng.normal()))
}

/// `diag(d, I) M diag(d, I)^-1` for the first `d.len()` rows and columns.
fn scaled(m: &DMatrix<Complex<f64>>, d: &[f64]) -> DMatrix<Complex<f64>> {
    let at = |i: usize| d.get(i).copied().unwrap_or(1.0);
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)] * (at(i) / at(j)))
}

fn peak(n: &[DMatrix<Complex<f64>>], d: &[f64]) -> f64 {
    n.iter()
        .map(|m| sigma_max_c(&scaled(m, d)))
        .fold(0.0, f64::max)
}

/// Responses of the coarse problem's shape (2 uncertainty channels, 8 performance outputs,
/// 4 performance inputs) that a common D0 = diag(30, 0.05, I) balances: N = D0^-1 M D0.
fn badly_scaled(seed: u64) -> (Vec<DMatrix<Complex<f64>>>, Vec<f64>, f64) {
    let mut rng = SplitMix64::new(seed);
    let d0 = [30.0, 0.05];
    let inv: Vec<f64> = d0.iter().map(|d| 1.0 / d).collect();
    let m: Vec<_> = (0..6).map(|_| cmatrix(&mut rng, 10, 6)).collect();
    let balanced = peak(&m, &[1.0, 1.0]);
    (
        m.iter().map(|m| scaled(m, &inv)).collect(),
        d0.to_vec(),
        balanced,
    )
}

#[test]
fn constant_scales_lie_between_the_per_frequency_bound_and_the_unscaled_peak() {
    let freqs = [0.1, 0.3, 1.0, 3.0, 10.0, 30.0];
    for seed in [1, 2, 3] {
        let (n, d0, balanced) = badly_scaled(seed);
        let unscaled = peak(&n, &[1.0, 1.0]);
        let per_frequency = n.iter().map(|m| mu_rp(m, 2).unwrap()).fold(0.0, f64::max);
        let sc = static_scales(&freqs, &n, 2, &[1.0, 1.0]);
        // The reported peak is that of the reported scales, evaluated independently.
        let direct = peak(&n, &sc.d);
        assert!(
            (direct - sc.peak).abs() <= 1e-9 * direct,
            "{sc:?} vs {direct}"
        );
        // mu <= per-frequency bound <= constant-D bound <= any one D's peak: the identity
        // and D0 (which gives the balanced responses back).
        assert!(
            sc.peak >= per_frequency * (1.0 - 1e-9),
            "{sc:?} < {per_frequency}"
        );
        assert!(sc.peak <= balanced * (1.0 + 1e-9), "{sc:?} > {balanced}");
        assert!(sc.peak < 0.2 * unscaled, "{sc:?} vs unscaled {unscaled}");
        // The convex search finds the minimum that a grid of d over four decades around
        // D0 sees (0.05 steps in log d), or better.
        let grid_min = (0..=160)
            .flat_map(|i| (0..=160).map(move |j| (i, j)))
            .map(|(i, j)| {
                let d = [
                    d0[0] * (-4.0 + 0.05 * i as f64).exp(),
                    d0[1] * (-4.0 + 0.05 * j as f64).exp(),
                ];
                peak(&n, &d)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            sc.peak <= grid_min * (1.0 + 1e-9),
            "{sc:?} vs grid {grid_min}"
        );
        assert!(freqs.contains(&sc.peak_frequency));
    }
}

#[test]
fn at_one_frequency_the_constant_scales_reach_the_mu_bound() {
    // One frequency: a constant D is a D per frequency, and for three blocks the D-scaled
    // bound is mu itself (Doyle 1982), so golden sections and `mu_upper`'s BFGS (on the
    // padded square matrix) must agree.
    for seed in [4, 5, 6] {
        let (n, _, _) = badly_scaled(seed);
        let sc = static_scales(&[1.0], &n[..1], 2, &[1.0, 1.0]);
        let mu = mu_rp(&n[0], 2).unwrap();
        assert!((sc.peak - mu).abs() <= 1e-5 * mu, "{sc:?} vs {mu}");
    }
}

#[test]
fn the_scaled_plants_closed_loop_is_d_n_d_inverse() {
    let mut rng = SplitMix64::new(7);
    let n = 5;
    let a = rng.matrix(n, n) - DMatrix::identity(n, n) * 3.0;
    let sys = StateSpace::new(a, rng.matrix(n, 5), rng.matrix(5, n), rng.matrix(5, 5)).unwrap();
    // Inputs [u_Delta (2); w (2); u (1)], outputs [y_Delta (2); z (2); y (1)].
    let p = GeneralizedPlant::new(sys, 4, 1, 4, 1).unwrap();
    let k = StateSpace::new(
        DMatrix::from_element(1, 1, -2.0),
        DMatrix::from_element(1, 1, 1.0),
        DMatrix::from_element(1, 1, 0.3),
        DMatrix::from_element(1, 1, 0.1),
    )
    .unwrap();
    let d = [7.0, 0.2];
    let freqs = [0.0, 0.7, 4.0];
    let n0 = closed_loop_responses(&p, &k, &freqs).unwrap();
    let nd = closed_loop_responses(&scale_plant(&p, &d), &k, &freqs).unwrap();
    let cl = lft_lower(&p, &k).unwrap();
    for ((m0, md), &f) in n0.iter().zip(&nd).zip(&freqs) {
        // The frequency-domain LFT is the state-space closed loop's response.
        let state_space = freq_response(&cl, f).unwrap();
        assert!((m0 - &state_space).norm() <= 1e-12 * state_space.norm());
        let expected = scaled(m0, &d);
        assert!((md - &expected).norm() <= 1e-12 * expected.norm());
    }
}
