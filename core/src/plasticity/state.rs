//! The per-direction internal variables of a [`Model`](super::Model) (eqs. 48, 59).

use super::kernel::Branch;
use crate::tensor2::Vector;

/// The per-direction internal variables of a model, stored as a structure of
/// arrays (one contiguous array per variable).
#[derive(Debug, Clone, PartialEq)]
pub struct State<const D: usize> {
    /// Plastic normal parts $e^{pl}_N$ (eqs. 48, 59).
    pub pl_n: Vec<f64>,
    /// Plastic tangential parts $\mathbf e^{pl}_T$.
    pub pl_t: Vec<Vector<D>>,
    /// Accumulated plastic multipliers $\gamma$.
    pub gamma: Vec<f64>,
    /// Increments $\Delta\gamma$ of the last step.
    pub dgamma: Vec<f64>,
    /// Openings $g \ge 0$ (zero unless open).
    pub opening: Vec<f64>,
    /// Branch of the last step.
    pub branch: Vec<Branch>,
}

impl<const D: usize> State<D> {
    /// The virgin state of `n` directions.
    pub fn new(n: usize) -> Self {
        Self {
            pl_n: vec![0.0; n],
            pl_t: vec![Vector::<D>::zeros(); n],
            gamma: vec![0.0; n],
            dgamma: vec![0.0; n],
            opening: vec![0.0; n],
            branch: vec![Branch::Elastic; n],
        }
    }

    /// Number of directions.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether there are no directions.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Fractions of directions (by count) that slid and that are open in the last step.
    pub fn fractions(&self) -> (f64, f64) {
        let n = self.len().max(1) as f64;
        let count = |b| self.branch.iter().filter(|&&x| x == b).count() as f64 / n;
        (count(Branch::Sliding), count(Branch::Open))
    }
}
