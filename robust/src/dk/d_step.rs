//! The D-step: the constant scales minimizing the grid peak of `sigma_max(D N(jw) D^-1)`, by
//! nested golden-section searches on `log d_i` over an active set of frequencies.

use nalgebra::{Complex, DMatrix};

/// The constant scales of a D-step and the peak they reach on the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticScales {
    /// d_1 .. d_k (the performance block's scale is 1: only ratios matter).
    pub d: Vec<f64>,
    /// `max_w sigma_max(D N(jw) D^-1)` over the grid.
    pub peak: f64,
    /// Grid frequency of that peak (rad/s).
    pub peak_frequency: f64,
}

/// Per frequency, `N^H D^2 N` split as `sum_i d_i^2 r_i^H r_i + R^H R` (rows r_i of the
/// uncertainty outputs, R the rest), so that a trial D costs one small Hermitian eigenproblem.
struct Grams {
    rows: Vec<DMatrix<Complex<f64>>>,
    rest: DMatrix<Complex<f64>>,
}

impl Grams {
    fn new(n: &DMatrix<Complex<f64>>, k: usize) -> Self {
        let rows = (0..k)
            .map(|i| {
                let r = n.rows(i, 1);
                r.adjoint() * r
            })
            .collect();
        let r = n.rows(k, n.nrows() - k);
        Self {
            rows,
            rest: r.adjoint() * r,
        }
    }

    /// `sigma_max(D N D^-1)` at `s = log d`.
    fn sigma(&self, s: &[f64]) -> f64 {
        let mut g = self.rest.clone();
        for (h, &si) in self.rows.iter().zip(s) {
            g += h * Complex::new((2.0 * si).exp(), 0.0);
        }
        let scale = |j: usize| s.get(j).map_or(1.0, |v| (-v).exp());
        for j in 0..g.ncols() {
            for i in 0..g.nrows() {
                g[(i, j)] *= scale(i) * scale(j);
            }
        }
        g.symmetric_eigenvalues().max().max(0.0).sqrt()
    }
}

/// Largest `|log d_i|` searched: the D-step never needs scales beyond 1e6 here (the coarse
/// stage's are within 1e-2 .. 1e2), and a wider bracket only costs golden-section steps.
const LOG_D_MAX: f64 = 13.8;
/// Width of the final golden-section bracket in `log d` (0.1 % in d).
const LOG_D_TOL: f64 = 1e-3;

/// Golden-section search of a convex function on `[lo, hi]`; returns the best point seen.
fn golden<T>(mut f: impl FnMut(f64) -> (f64, T), lo: f64, hi: f64) -> (f64, T) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (lo, hi);
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > LOG_D_TOL {
        if f1.0 <= f2.0 {
            (b, x2) = (x2, x1);
            x1 = b - r * (b - a);
            f2 = std::mem::replace(&mut f1, f(x1));
        } else {
            (a, x1) = (x1, x2);
            x2 = a + r * (b - a);
            f1 = std::mem::replace(&mut f2, f(x2));
        }
    }
    if f1.0 <= f2.0 {
        f1
    } else {
        f2
    }
}

/// Minimizes the convex `f` over the coordinates after `prefix` (nested golden sections);
/// returns the value and the whole argument.
fn nested_min(f: &dyn Fn(&[f64]) -> f64, prefix: &mut Vec<f64>, k: usize) -> (f64, Vec<f64>) {
    if prefix.len() == k {
        return (f(prefix), prefix.clone());
    }
    golden(
        |x| {
            prefix.push(x);
            let r = nested_min(f, prefix, k);
            prefix.pop();
            r
        },
        -LOG_D_MAX,
        LOG_D_MAX,
    )
}

/// Indices of the local maxima of a profile over the grid (ends included).
fn local_maxima(p: &[f64]) -> Vec<usize> {
    (0..p.len())
        .filter(|&i| (i == 0 || p[i] >= p[i - 1]) && (i + 1 == p.len() || p[i] >= p[i + 1]))
        .collect()
}

/// Index and value of the largest entry.
fn argmax(p: &[f64]) -> (usize, f64) {
    p.iter().copied().enumerate().fold(
        (0, f64::NEG_INFINITY),
        |a, (i, v)| if v > a.1 { (i, v) } else { a },
    )
}

/// D-step: the constant scales minimizing the grid peak of `sigma_max(D N(jw) D^-1)` for the
/// closed-loop responses `n` at `freqs`, `k` scalar uncertainty channels first. `start` (the
/// scales of the K-step) and the identity are candidates too, so the result is never above
/// either's peak, however coarse the search.
///
/// Where some channels alone decide the peak (the coarse stage's x and y channels are nearly
/// decoupled at low frequency, and the worse one decides), the others' scales are free in an
/// interval, and the result lies somewhere in it. Tie-breaks were tried and rejected: pulling
/// the free scales towards `start` (penalty 1e-6 per (log d)^2) or to a Frobenius balance made
/// the iteration stall well above the mu it reaches without them, since the next K-step gains
/// only where the free channel's scale has moved too.
///
/// The search runs on an active set of frequencies, the local maxima of the profile at
/// `start`, grown by the full grid's local maxima above the set's minimum until the full grid
/// peaks no higher at the set's minimizer: then that minimizer is the full grid's too (its
/// full-grid peak equals a minimum over fewer frequencies, which cannot exceed the full one).
pub fn static_scales(
    freqs: &[f64],
    n: &[DMatrix<Complex<f64>>],
    k: usize,
    start: &[f64],
) -> StaticScales {
    let grams: Vec<Grams> = n.iter().map(|m| Grams::new(m, k)).collect();
    let profile = |s: &[f64]| grams.iter().map(|g| g.sigma(s)).collect::<Vec<f64>>();
    let s_start: Vec<f64> = start.iter().map(|d| d.ln()).collect();
    let mut active = local_maxima(&profile(&s_start));
    let (mut best, mut s) = loop {
        let set_peak = |s: &[f64]| {
            active
                .iter()
                .map(|&i| grams[i].sigma(s))
                .fold(0.0, f64::max)
        };
        let (v, s) = nested_min(&set_peak, &mut Vec::with_capacity(k), k);
        let full = profile(&s);
        let (_, peak) = argmax(&full);
        if peak <= v * (1.0 + 1e-12) {
            break (peak, s);
        }
        let grown: Vec<usize> = local_maxima(&full)
            .into_iter()
            .filter(|&i| full[i] > v && !active.contains(&i))
            .collect();
        active.extend(grown);
    };
    for candidate in [vec![0.0; k], s_start] {
        let v = argmax(&profile(&candidate)).1;
        if v < best {
            (best, s) = (v, candidate);
        }
    }
    let (i, _) = argmax(&profile(&s));
    StaticScales {
        d: s.iter().map(|v| v.exp()).collect(),
        peak: best,
        peak_frequency: freqs[i],
    }
}
