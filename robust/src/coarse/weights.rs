//! The design's weights: the thesis's W_e, W_d, W_r, W_y and input weight, and the uncertainty
//! weight W_Delta.

use crate::weights::Tf;

/// The weights of the design.
#[derive(Debug, Clone)]
pub struct Weights {
    /// Performance weight on the error, W_e.
    pub we: Tf,
    /// Disturbance (wind force) weight, W_d.
    pub wd: Tf,
    /// Reference weight, W_r (constant).
    pub wr: f64,
    /// Output weight on G u, W_y.
    pub wy: Tf,
    /// Input weight per N m (needed for D12 to have full column rank, SPEC 5).
    pub wu: f64,
}

impl Weights {
    /// The thesis's weights as printed: W_e (5-59), W_d (5-60), W_r (5-61), W_y (5-62), and the
    /// input weight `wu`.
    pub fn thesis_printed(wu: f64) -> Self {
        Self {
            we: Tf::first_order_power(1.0 / 0.3f64.sqrt(), 5.0, 1.0, 5.0 * 0.01f64.sqrt(), 2),
            wd: Tf::first_order_power(1.0 / 0.02, 20.0, 1.0, 20.0 * 100.0, 1),
            wr: 0.1,
            wy: Tf::first_order_power(1.0 / 0.2f64.sqrt(), 5.0, 1.0, 5.0 * 0.01f64.sqrt(), 2),
            wu,
        }
    }

    /// SPEC section 5's working choice: (5-62) inverted (0.01 at low, 0.2 at high frequency;
    /// as printed it forces gamma > 1 for any tracking controller), input weight 1e-4 / N m.
    pub fn spec() -> Self {
        let mut w = Self::thesis_printed(1e-4);
        w.wy = w.wy.inverse();
        w
    }

    /// The robust design's weights (thesis section 5-4-10): [`Weights::spec`] with the relaxed
    /// performance weight (5-67), `W_e = (s/0.5 + 5) / (s + 5 * 0.08)` (12.5 at low, 2 at high
    /// frequency: a tracking error of 0.08 admitted instead of the 0.01 of (5-59)), the change
    /// the thesis found to lower mu most.
    pub fn robust() -> Self {
        Self {
            we: Tf::first_order_power(1.0 / 0.5, 5.0, 1.0, 5.0 * 0.08, 1),
            ..Self::spec()
        }
    }
}

/// The thesis's uncertainty weight W_Delta (5-45):
/// `(s + 50/sqrt(1/0.95))^2 / (s/sqrt(60) + 50)^2` (0.95 at low, 60 at high frequency).
pub fn w_delta() -> Tf {
    Tf::first_order_power(
        1.0,
        50.0 / (1.0 / 0.95f64).sqrt(),
        1.0 / 60f64.sqrt(),
        50.0,
        2,
    )
}
