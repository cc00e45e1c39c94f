//! Newton's method of the material-point driver with the consistent
//! (algorithmic) tangent: the residuals of each plastic step and the order
//! of convergence they show.

use super::{Bound, EvidenceError, Measurement};
use mohr_core::driver::{History, LoadPath, Options, drive};
use mohr_core::plasticity::Model;
use mohr_core::{Dim, MandelDim};

/// Residuals below this (in units of the stress scale) are at the rounding
/// floor ($\sim 10^{-17}$) and say nothing about the order.
pub const RESIDUAL_FLOOR: f64 = 1e-14;

/// Basis of the order threshold.
pub const ORDER_BASIS: &str = "quadratic convergence (order 2) with the exact tangent once the branch set has settled; an estimate from three residuals still carries the pre-asymptotic constant, and 1.8 tells 2 from 1 with margin";
/// Why the iterations are reported but not bounded: the claim is the order.
pub const ITERATIONS_NOTE: &str = "reported, not bounded: once the branch set has settled, quadratic convergence takes ⌈log₂ 7⌉ = 3 iterations from ~1e-2 to 1e-14, but how many iterations the set of sliding directions takes to settle before that has no a-priori bound, and the driver's own limit (Options::max_iterations = 25, then it cuts the step) holds by construction; the claim is the observed order";

/// The order estimated from the last three residuals at or above `floor`,
/// $p = \ln(r_k/r_{k-1})/\ln(r_{k-1}/r_{k-2})$; `None` with fewer than three.
pub fn observed_order(residuals: &[f64], floor: f64) -> Option<f64> {
    let n = residuals.iter().filter(|&&x| x >= floor).count();
    if n < 3 {
        return None;
    }
    let (a, b, c) = (residuals[n - 3], residuals[n - 2], residuals[n - 1]);
    Some((c / b).ln() / (b / a).ln())
}

/// One plastic step of a driven path.
#[derive(Debug, Clone, PartialEq)]
pub struct PlasticStep {
    /// The step (1-based).
    pub step: usize,
    /// Its Newton residuals, in units of the stress scale.
    pub residuals: Vec<f64>,
    /// Its Newton iterations (reported, not bounded: see [`ITERATIONS_NOTE`]).
    pub iterations: usize,
    /// The observed order (at least 1.8), when three residuals lie above [`RESIDUAL_FLOOR`].
    pub order: Option<Measurement>,
}

/// The plastic steps (a direction slid) of `history`, with their residuals,
/// iterations and observed order (the only measurement: see [`ITERATIONS_NOTE`]).
pub fn newton_orders<const D: usize, const M: usize>(history: &History<D, M>) -> Vec<PlasticStep> {
    history
        .records
        .iter()
        .filter(|r| r.sliding > 0.0)
        .map(|r| PlasticStep {
            step: r.step,
            residuals: r.residuals.clone(),
            iterations: r.iterations,
            order: observed_order(&r.residuals, RESIDUAL_FLOOR).map(|p| Measurement {
                value: p,
                bound: Bound::AtLeast,
                tolerance: 1.8,
                basis: ORDER_BASIS,
            }),
        })
        .collect()
}

/// Drives `path` on `model` with the Newton tolerance at [`RESIDUAL_FLOOR`],
/// so that the iteration runs into its asymptotic range, and returns
/// [`newton_orders`] of the run.
///
/// # Errors
/// [`EvidenceError::Drive`] when the path cannot be driven;
/// [`EvidenceError::NoOrder`] when no plastic step shows an order.
pub fn newton_evidence<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
) -> Result<Vec<PlasticStep>, EvidenceError>
where
    Dim<D>: MandelDim<M>,
{
    let options = Options {
        tolerance: RESIDUAL_FLOOR,
        ..Options::default()
    };
    let steps = newton_orders(&drive(model, path, &options, None)?);
    if steps.iter().all(|s| s.order.is_none()) {
        return Err(EvidenceError::NoOrder {
            floor: RESIDUAL_FLOOR,
        });
    }
    Ok(steps)
}
