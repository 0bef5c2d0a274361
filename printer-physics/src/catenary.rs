//! The elastic catenary of one horizontal cable, thesis (3-8)-(3-19), for equal end heights.
//!
//! A cable of unstrained length `l`, axial stiffness `EA` and weight per unstrained length `w`
//! hangs between two points at the same height a horizontal distance `span` apart. Its
//! horizontal tension `H` solves (3-13) with t_z = t_zm = w l / 2:
//!
//! ```text
//! span = H l / EA + (2 H / w) asinh(w l / (2 H))
//! ```
//!
//! The vertical force at each end is `w l / 2` (the end carries half the cable's weight) and the
//! tension at either end, the force the drum sees, is `t = sqrt(H^2 + (w l / 2)^2)`.
//!
//! The right-hand side is increasing and concave in `H`, and `EA (span - l) / l` never exceeds
//! the root, so Newton started there approaches the root monotonically from below; the solver
//! still keeps a bracket and bisects if rounding ever throws an iterate out of it, so it always
//! converges. A cable whose horizontal tension would fall below a threshold `h_min` (or that
//! has no positive solution at all: zero span, or a weightless cable shorter than the span) is
//! reported as [`Catenary::Slack`].
//!
//! All functions are generic over [`RealField`] so that the plant can differentiate them with
//! dual numbers (num-dual): the Newton iteration runs on the dual numbers too, and its last
//! step makes the derivative part exact by the implicit-function theorem.
//!
//! ```
//! use printer_physics::catenary::{solve, CableProperties, Catenary};
//! // The default Dyneema cable: rho 1000 kg/m^3, r 0.01 m, E 60 GPa, g 9.81 m/s^2.
//! let cable = CableProperties::from_material(1000.0, 0.01, 60e9, 9.81);
//! let Catenary::Taut(sol) = solve(7.0, 6.9926, &cable, 100.0) else { panic!("slack") };
//! // Almost a linear spring: H is close to EA (span - l) / l.
//! let spring = cable.ea * (7.0 - 6.9926) / 6.9926;
//! assert!((sol.h - spring).abs() < 1e-3 * spring);
//! ```

use nalgebra::RealField;

/// Converts an `f64` constant into the scalar type.
#[inline(always)]
fn k<T: RealField + Copy>(x: f64) -> T {
    nalgebra::convert(x)
}

/// Axial stiffness and weight of one cable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableProperties {
    /// Axial stiffness EA (N) (the thesis's K_u).
    pub ea: f64,
    /// Weight per unit unstrained length w = rho_u g (N/m).
    pub w: f64,
}

impl CableProperties {
    /// From the material of Table 4-1: density (kg/m^3), radius (m), Young's modulus (Pa) and
    /// gravity (m/s^2). The default Dyneema cable has EA = 1.885e7 N, rho_u = 0.314 kg/m.
    pub fn from_material(rho: f64, radius: f64, modulus: f64, g: f64) -> Self {
        let area = std::f64::consts::PI * radius * radius;
        CableProperties {
            ea: modulus * area,
            w: rho * area * g,
        }
    }
}

/// The solved state of a taut cable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatenarySolution<T> {
    /// Horizontal tension H (N), the same all along the cable.
    pub h: T,
    /// Vertical force at each end, w l / 2 (N).
    pub v: T,
    /// End tension t = sqrt(H^2 + v^2) (N): what the drum sees (t_m of (3-6)).
    pub t: T,
    /// Newton iterations used.
    pub iterations: u32,
}

/// Result of [`solve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Catenary<T> {
    /// The cable is taut: horizontal tension at least the threshold.
    Taut(CatenarySolution<T>),
    /// The cable would carry less than the threshold (or cannot be solved with H > 0): the
    /// caller treats it as carrying no force.
    Slack,
}

impl<T: RealField + Copy> Catenary<T> {
    /// The solution, `None` when slack.
    pub fn taut(self) -> Option<CatenarySolution<T>> {
        match self {
            Catenary::Taut(s) => Some(s),
            Catenary::Slack => None,
        }
    }
}

/// asinh(y) / y, accurate also for small y (limit 1 at y = 0).
///
/// The series serves up to |y| = 1e-2, where the first term left out, 35 y^8 / 1152, is below
/// 4e-18, far under the rounding of the sum: a pre-tensioned cable (y = w l / 2H of order
/// 1e-3) then never takes libm's asinh, whose log1p and hypot cost several times the series.
pub fn asinhc<T: RealField + Copy>(y: T) -> T {
    if y.abs() < k(1e-2) {
        let y2 = y * y;
        T::one() - y2 / k(6.0) + y2 * y2 * k(3.0 / 40.0) - y2 * y2 * y2 * k(5.0 / 112.0)
    } else {
        y.asinh() / y
    }
}

/// sqrt(1 + y^2) - asinh(y) / y, accurate for small y (where it is 2 y^2 / 3).
fn sqrt1p_minus_asinhc<T: RealField + Copy>(y: T) -> T {
    if y.abs() < k(1e-2) {
        let y2 = y * y;
        y2 * k(2.0 / 3.0) - y2 * y2 / k(5.0) + y2 * y2 * y2 * k(3.0 / 28.0)
    } else {
        (T::one() + y * y).sqrt() - asinhc(y)
    }
}

/// asinh(y) / y - 1 / sqrt(1 + y^2), accurate for small y (where it is y^2 / 3).
fn asinhc_minus_rsqrt<T: RealField + Copy>(y: T) -> T {
    if y.abs() < k(1e-2) {
        let y2 = y * y;
        y2 / k(3.0) - y2 * y2 * k(0.3) + y2 * y2 * y2 * k(15.0 / 56.0)
    } else {
        asinhc(y) - T::one() / (T::one() + y * y).sqrt()
    }
}

/// Horizontal span of a cable of unstrained length `l` under horizontal tension `h` (3-13).
pub fn span<T: RealField + Copy>(h: T, l: T, cable: &CableProperties) -> T {
    let a = l * k::<T>(cable.w) / k(2.0);
    h * l / k(cable.ea) + l * asinhc(a / h)
}

/// d span / d H at fixed `l`: the axial compliance (3-16) with equal end heights. Its inverse is
/// the axial stiffness of the cable, which tends to EA / l when H >> w l (3-19).
pub fn compliance<T: RealField + Copy>(h: T, l: T, cable: &CableProperties) -> T {
    let a = l * k::<T>(cable.w) / k(2.0);
    l / k(cable.ea) + l / h * asinhc_minus_rsqrt(a / h)
}

/// Axial stiffness d H / d span at fixed `l` (N/m): the inverse of [`compliance`].
pub fn stiffness<T: RealField + Copy>(h: T, l: T, cable: &CableProperties) -> T {
    T::one() / compliance(h, l, cable)
}

/// Vertical compliance d c_z / d t_z (3-18) with equal end heights: l / EA + l / t.
pub fn vertical_compliance<T: RealField + Copy>(h: T, l: T, cable: &CableProperties) -> T {
    let a = l * k::<T>(cable.w) / k(2.0);
    l / k(cable.ea) + l / (h * h + a * a).sqrt()
}

/// Depth of the lowest point (mid-span) below the chord (m), from (3-9) at s = l / 2:
/// (t - H) / w, written without cancellation as w l^2 / (4 (t + H)).
pub fn sag<T: RealField + Copy>(h: T, l: T, cable: &CableProperties) -> T {
    let w: T = k(cable.w);
    let a = l * w / k(2.0);
    let t = (h * h + a * a).sqrt();
    w * l * l / (k::<T>(4.0) * (t + h))
}

/// Total potential energy of the hanging cable in its equilibrium shape: strain energy plus
/// gravity measured from the chord (J).
///
/// Its partial derivatives are the end forces: d/d span = H and
/// d/d l = -(t + t^2 / (2 EA)) with t the end tension. The drum equation (3-6) uses t alone,
/// so a drum that reels in cable does the extra work t^2 / (2 EA) per metre, which an energy
/// balance of (3-6) must count.
pub fn potential<T: RealField + Copy>(h: T, l: T, cable: &CableProperties) -> T {
    let ea: T = k(cable.ea);
    let w: T = k(cable.w);
    let a = l * w / k(2.0);
    h * h * l / (k::<T>(2.0) * ea)
        - w * w * l * l * l / (k::<T>(24.0) * ea)
        - l / k(2.0) * h * sqrt1p_minus_asinhc(a / h)
}

/// Solves (3-13) for the horizontal tension of a cable with horizontal span `span` and
/// unstrained length `l`; a cable whose horizontal tension would be below `h_min` (> 0) is
/// [`Catenary::Slack`]. Never returns NaN for finite inputs; non-finite or non-positive span or
/// length give `Slack`.
pub fn solve<T: RealField + Copy>(
    span_: T,
    l: T,
    cable: &CableProperties,
    h_min: f64,
) -> Catenary<T> {
    // NaN fails both comparisons and lands here as well.
    let usable = |v: T| v > T::zero() && v < k(f64::MAX);
    if !usable(span_) || !usable(l) {
        return Catenary::Slack;
    }
    let ea: T = k(cable.ea);
    let w: T = k(cable.w);
    let a = l * w / k(2.0);
    let h_min: T = k(h_min.max(f64::MIN_POSITIVE));
    let residual = |h: T| h * l / ea + l * asinhc(a / h) - span_;
    // The taut-spring tension never exceeds the root. Below the threshold, check whether the
    // root is too (the residual is increasing in H): then the cable is slack.
    let spring = ea * (span_ - l) / l;
    if spring < h_min && residual(h_min) >= T::zero() {
        return Catenary::Slack;
    }
    let mut lo = h_min.max(spring);
    let mut hi = ea * span_ / l;
    let mut h = lo;
    let mut iterations = 0;
    // The residual cannot be resolved below the rounding of its largest term.
    let tol = span_ * k(8.0 * f64::EPSILON);
    loop {
        iterations += 1;
        let r = residual(h);
        let d = l / ea + l / h * asinhc_minus_rsqrt(a / h);
        if r.abs() <= tol || iterations >= 200 || hi - lo <= hi * k(4.0 * f64::EPSILON) {
            // Converged: one last Newton step, which also makes the derivative part of dual
            // numbers exact (implicit-function theorem).
            h -= r / d;
            break;
        }
        if r > T::zero() {
            hi = h;
        } else {
            lo = h;
        }
        let next = h - r / d;
        // Newton leaves the bracket only through rounding near the root or from far away.
        h = if next > lo && next < hi {
            next
        } else {
            (lo + hi) / k(2.0)
        };
    }
    let t = (h * h + a * a).sqrt();
    Catenary::Taut(CatenarySolution {
        h,
        v: a,
        t,
        iterations,
    })
}

/// The unstrained length that gives horizontal tension `h` at horizontal span `span`, the
/// inverse of (3-13) in `l` (span is increasing in `l`). Used to find the drum angles of a
/// wanted pre-tension. `None` for non-positive `h` or `span`.
pub fn unstrained_length(span_: f64, h: f64, cable: &CableProperties) -> Option<f64> {
    if !(span_ > 0.0 && h > 0.0 && span_.is_finite() && h.is_finite()) {
        return None;
    }
    // span(l) is increasing and convex-free enough for Newton from the taut-spring guess,
    // safeguarded by a bracket: span(0) = 0 and span(l) >= l (H / EA) - (w l)^2 l / (24 H^2).
    let mut lo = 0.0;
    let mut hi = span_ / (1.0 + h / cable.ea);
    while span(h, hi, cable) < span_ {
        lo = hi;
        hi *= 2.0;
    }
    let mut l = span_ / (1.0 + h / cable.ea);
    for _ in 0..200 {
        let r = span(h, l, cable) - span_;
        if r > 0.0 {
            hi = l;
        } else {
            lo = l;
        }
        let a = l * cable.w / 2.0;
        let d = h / cable.ea + h / (h * h + a * a).sqrt();
        let mut next = l - r / d;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let step = (next - l).abs();
        l = next;
        if step <= 4.0 * f64::EPSILON * l {
            break;
        }
    }
    Some(l)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dyneema() -> CableProperties {
        CableProperties::from_material(1000.0, 0.01, 60e9, 9.81)
    }

    #[test]
    fn the_series_of_asinhc_agrees_with_libm_where_it_serves() {
        // On both sides of the switch at 1e-2 and across the pre-tensioned cables' 1e-3.
        for k in 0..=1000 {
            let y = 1e-4 + f64::from(k) * 1e-5;
            let libm = y.asinh() / y;
            assert!((asinhc(y) - libm).abs() <= 2.0 * f64::EPSILON, "{y}");
        }
    }

    #[test]
    fn material_gives_the_spec_values() {
        let c = dyneema();
        assert!((c.ea - 1.885e7).abs() < 1e4);
        assert!((c.w / 9.81 - 0.314).abs() < 1e-3);
    }

    #[test]
    fn solution_satisfies_3_13_to_rounding() {
        let c = dyneema();
        // (span, length, most iterations): pre-tensioned cables converge at once, nearly slack
        // ones (H of a few hundred newtons) take a few more.
        let cases = [
            (7.0_f64, 6.99_f64, 3),
            (7.0, 6.9926, 3),
            (3.0, 2.9, 3),
            (7.0, 6.9999, 12),
            (9.0, 8.9999999, 25),
        ];
        for (x, l, most) in cases {
            let s = solve(x, l, &c, 1.0).taut().unwrap();
            assert!((span(s.h, l, &c) - x).abs() < 1e-13 * x, "{x} {l}");
            assert!(s.iterations <= most, "{x} {l}: {} iterations", s.iterations);
        }
    }

    #[test]
    fn sagging_cable_shorter_than_span_still_converges() {
        // Span below the unstrained length: a real catenary with small H.
        let c = dyneema();
        let s = solve(6.5_f64, 7.0, &c, 1e-3).taut().unwrap();
        assert!(s.h > 0.0 && s.h < 20.0);
        assert!((span(s.h, 7.0, &c) - 6.5).abs() < 1e-12);
    }

    #[test]
    fn slack_cases_are_reported_not_nan() {
        let c = dyneema();
        assert_eq!(solve(6.5, 7.0, &c, 100.0), Catenary::Slack);
        assert_eq!(solve(0.0, 7.0, &c, 1.0), Catenary::Slack);
        assert_eq!(solve(f64::NAN, 7.0, &c, 1.0), Catenary::Slack);
        assert_eq!(solve(7.0, -1.0, &c, 1.0), Catenary::Slack);
        let weightless = CableProperties { ea: c.ea, w: 0.0 };
        assert_eq!(solve(6.9, 7.0, &weightless, 1e-9), Catenary::Slack);
        let s = solve(7.01, 7.0, &weightless, 1e-9).taut().unwrap();
        assert!((s.h - c.ea * 0.01 / 7.0).abs() < 1e-6);
    }

    #[test]
    fn potential_derivatives_are_the_end_forces() {
        let c = dyneema();
        let (x, l) = (7.0_f64, 6.992_f64);
        let pot = |x: f64, l: f64| {
            let s = solve(x, l, &c, 1.0).taut().unwrap();
            potential(s.h, l, &c)
        };
        let s = solve(x, l, &c, 1.0).taut().unwrap();
        let e = 1e-6;
        let dx = (pot(x + e, l) - pot(x - e, l)) / (2.0 * e);
        let dl = (pot(x, l + e) - pot(x, l - e)) / (2.0 * e);
        assert!((dx - s.h).abs() < 1e-5 * s.h, "{dx} {}", s.h);
        let expect = -(s.t + s.t * s.t / (2.0 * c.ea));
        assert!((dl - expect).abs() < 1e-5 * s.t, "{dl} {expect}");
    }

    #[test]
    fn compliance_matches_the_derivative_and_tends_to_l_over_ea() {
        let c = dyneema();
        let (h, l) = (20_000.0_f64, 7.0_f64);
        let e = 1e-3;
        let num = (span(h + e, l, &c) - span(h - e, l, &c)) / (2.0 * e);
        assert!((compliance(h, l, &c) - num).abs() < 1e-6 * num);
        assert!((stiffness(h, l, &c) * l / c.ea - 1.0).abs() < 1e-3);
        // At low tension the sag adds compliance.
        assert!(stiffness(50.0, l, &c) < 0.5 * c.ea / l);
    }

    #[test]
    fn sag_is_millimetres_at_pretension() {
        let c = dyneema();
        let d = sag(20_000.0_f64, 7.0, &c);
        // Parabolic estimate w l^2 / (8 H).
        let parabola = c.w * 49.0 / (8.0 * 20_000.0);
        assert!((d - parabola).abs() < 1e-6 * parabola);
        assert!(d > 5e-4 && d < 2e-3);
    }

    #[test]
    fn unstrained_length_inverts_the_span() {
        let c = dyneema();
        let l = unstrained_length(7.0003, 20_000.0, &c).unwrap();
        let s = solve(7.0003, l, &c, 1.0).taut().unwrap();
        assert!((s.h - 20_000.0).abs() < 1e-7 * 20_000.0);
    }

    #[test]
    fn dual_numbers_give_the_implicit_derivative() {
        use num_dual::{Dual64, DualStruct};
        let c = dyneema();
        let (x, l) = (7.0_f64, 6.992_f64);
        let s = solve(Dual64::from(x).derivative(), Dual64::from(l), &c, 1.0)
            .taut()
            .unwrap();
        let f = solve(x, l, &c, 1.0).taut().unwrap();
        assert!((s.h.re() - f.h).abs() < 1e-9);
        // dH/dspan = axial stiffness.
        let kx = stiffness(f.h, l, &c);
        assert!((s.h.eps - kx).abs() < 1e-9 * kx, "{} {kx}", s.h.eps);
    }
}
