//! The coarse stage's plants: the generalized plant (5-21), the uncertain plant (5-52), and the
//! torque-to-position model G.

use super::Weights;
use crate::ss::{GeneralizedPlant, ModelError, StateSpace};
use crate::weights::Tf;
use fmu_coarse::linearize::LinearModel;
use nalgebra::DMatrix;

/// The generalized plant (5-21) plus z3 = w_u u, for a linear model of the coarse stage.
/// Inputs `[d; r; u]` (2 + 2 + 4), outputs `[z1; z2; z3; e]` (2 + 2 + 4 + 2).
pub fn generalized_plant(lm: &LinearModel, w: &Weights) -> Result<GeneralizedPlant, ModelError> {
    build_plant(lm, w, None)
}

/// The uncertain generalized plant (5-52) plus z3 = w_u u: the plant (5-21) with the
/// output-multiplicative uncertainty channel of (5-42) opened, for DK-iteration.
/// Inputs `[u_Delta; d; r; u]` (2 + 2 + 2 + 4), outputs `[y_Delta; z1; z2; z3; e]`
/// (2 + 2 + 2 + 4 + 2).
///
/// The perturbation enters at the plant output, `y = G u + G_d W_d d + u_Delta`, so
/// `e = W_r r - G_d W_d d - u_Delta - G u` (the argument of T and S in (5-46)-(5-51)), and
/// `y_Delta = W_Delta G u` ((5-50): `W_Delta G K (I + G K)^-1 (..)` is `W_Delta` times the
/// torque path's output `G u`). Closing `u_Delta = Delta y_Delta` gives `G_p = (I + W_Delta
/// Delta) G` of (5-42). The wind path G_d W_d d is not perturbed: the bound (5-44) that
/// W_Delta covers measures how the grid plants' torque path G_p differs from G, nothing else.
/// With the controller `u = K e` the closed loop is N of (5-52) (plus the z3 row).
pub fn uncertain_plant(
    lm: &LinearModel,
    w: &Weights,
    w_delta: &Tf,
) -> Result<GeneralizedPlant, ModelError> {
    build_plant(lm, w, Some(w_delta))
}

/// Both plants: (5-21) without, (5-52) with the uncertainty channel (one code path, so that
/// the robust design's plant is the nominal one plus the channel and nothing else).
fn build_plant(
    lm: &LinearModel,
    w: &Weights,
    w_delta: Option<&Tf>,
) -> Result<GeneralizedPlant, ModelError> {
    let n = lm.a.nrows();
    let (wd, we, wy) = (w.wd.to_ss(2), w.we.to_ss(2), w.wy.to_ss(2));
    // Without the channel, an empty weight: no states and no outputs, of the 2 plant outputs.
    let wdel = w_delta.map_or_else(
        || StateSpace {
            a: DMatrix::zeros(0, 0),
            b: DMatrix::zeros(0, 2),
            c: DMatrix::zeros(0, 0),
            d: DMatrix::zeros(0, 2),
        },
        |t| t.to_ss(2),
    );
    let k = wdel.noutputs();
    let (nd, ne, ny, nl) = (wd.nstates(), we.nstates(), wy.nstates(), wdel.nstates());
    // States: x_u (G driven by u), x_d (G_d driven by W_d d), W_d, W_e, W_y, W_Delta.
    let (ou, od, owd, owe, owy) = (0, n, 2 * n, 2 * n + nd, 2 * n + nd + ne);
    let owl = owy + ny;
    let ns = owl + nl;
    // Inputs [u_Delta; d; r; u], outputs [y_Delta; z1; z2; z3; e]; u_Delta, y_Delta have k.
    let (iw_d, iw_r, iu) = (k, k + 2, k + 4);
    let (nin, nout) = (k + 8, k + 10);
    let (oz1, oz2, oz3, oe) = (k, k + 2, k + 4, k + 8);
    let mut a = DMatrix::zeros(ns, ns);
    let mut b = DMatrix::zeros(ns, nin);
    let mut c = DMatrix::zeros(nout, ns);
    let mut d = DMatrix::zeros(nout, nin);
    let cg = &lm.c;
    a.view_mut((ou, ou), (n, n)).copy_from(&lm.a);
    b.view_mut((ou, iu), (n, 4)).copy_from(&lm.b);
    a.view_mut((od, od), (n, n)).copy_from(&lm.a);
    a.view_mut((od, owd), (n, nd)).copy_from(&(&lm.b_d * &wd.c));
    b.view_mut((od, iw_d), (n, 2)).copy_from(&(&lm.b_d * &wd.d));
    a.view_mut((owd, owd), (nd, nd)).copy_from(&wd.a);
    b.view_mut((owd, iw_d), (nd, 2)).copy_from(&wd.b);
    // e = W_r r - C x_d - C x_u - u_Delta.
    let mut ce = DMatrix::zeros(2, ns);
    ce.view_mut((0, ou), (2, n)).copy_from(&(-cg));
    ce.view_mut((0, od), (2, n)).copy_from(&(-cg));
    let mut de = DMatrix::zeros(2, nin);
    de.view_mut((0, iw_r), (2, 2)).fill_with_identity();
    de *= w.wr;
    de.view_mut((0, 0), (2, k))
        .copy_from(&(-DMatrix::<f64>::identity(2, k)));
    a.view_mut((owe, 0), (ne, ns)).copy_from(&(&we.b * &ce));
    // C x terms of e have no W_e columns, so the W_e block is still zero here.
    a.view_mut((owe, owe), (ne, ne)).copy_from(&we.a);
    b.view_mut((owe, 0), (ne, nin)).copy_from(&(&we.b * &de));
    a.view_mut((owy, ou), (ny, n)).copy_from(&(&wy.b * cg));
    a.view_mut((owy, owy), (ny, ny)).copy_from(&wy.a);
    // y_Delta = W_Delta C x_u (5-50).
    a.view_mut((owl, ou), (nl, n)).copy_from(&(&wdel.b * cg));
    a.view_mut((owl, owl), (nl, nl)).copy_from(&wdel.a);
    c.view_mut((0, ou), (k, n)).copy_from(&(&wdel.d * cg));
    c.view_mut((0, owl), (k, nl)).copy_from(&wdel.c);
    // z1 = W_y C x_u.
    c.view_mut((oz1, ou), (2, n)).copy_from(&(&wy.d * cg));
    c.view_mut((oz1, owy), (2, ny)).copy_from(&wy.c);
    // z2 = W_e e.
    c.view_mut((oz2, 0), (2, ns)).copy_from(&(&we.d * &ce));
    c.view_mut((oz2, owe), (2, ne)).copy_from(&we.c);
    d.view_mut((oz2, 0), (2, nin)).copy_from(&(&we.d * &de));
    // z3 = w_u u.
    d.view_mut((oz3, iu), (4, 4)).fill_with_identity();
    d.view_mut((oz3, iu), (4, 4)).scale_mut(w.wu);
    // e.
    c.view_mut((oe, 0), (2, ns)).copy_from(&ce);
    d.view_mut((oe, 0), (2, nin)).copy_from(&de);
    GeneralizedPlant::new(StateSpace::new(a, b, c, d)?, k + 4, 4, k + 8, 2)
}

/// The coarse plant's torque-to-position model G (D = 0) of a linear model.
pub fn plant_model(lm: &LinearModel) -> StateSpace {
    StateSpace {
        a: lm.a.clone(),
        b: lm.b.clone(),
        c: lm.c.clone(),
        d: DMatrix::zeros(lm.c.nrows(), lm.b.ncols()),
    }
}
