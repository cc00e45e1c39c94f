//! The discrete values of the contact distribution on a rule: every contact
//! assigned to the nearest rule direction (the spherical Voronoi cell of the
//! rule's points), each direction carrying its summed weights.
//!
//! **Antipodal policy.** A contact direction is an axis, $\pm\mathbf n$: the
//! distribution is symmetrised, each contact putting half of its weights at
//! $+\mathbf n$ and half at $-\mathbf n$, and each half goes to the rule point
//! $\mathbf n_d$ with the largest $\mathbf n_d\cdot(\pm\mathbf n)$ (the nearest on the
//! sphere; ties to the lower index). On an antipodal rule the two halves land
//! on opposite points and the binned values are antipodally symmetric; any
//! rule is accepted. Every moment of even order is kept by the symmetrisation.

use super::fabric::Network;
use mohr_quadrature::Rule;

/// The summed values of one rule direction's cell.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Bin {
    /// Contacts in the cell, each counting $\tfrac12$ per end $\pm\mathbf n$.
    pub count: f64,
    /// $\sum\tfrac12\|\mathbf l\|^2k_N/V$ over the ends in the cell.
    pub normal: f64,
    /// $\sum\tfrac12\|\mathbf l\|^2k_T/V$ over the ends in the cell.
    pub tangential: f64,
}

/// The binned distribution: one [`Bin`] per rule point, in the rule's order.
#[derive(Debug, Clone, PartialEq)]
pub struct Binning<const D: usize> {
    /// The rule's name.
    pub rule: String,
    /// The rule's points $\mathbf n_d$.
    pub points: Vec<[f64; D]>,
    /// The rule's weights $w_d$.
    pub weights: Vec<f64>,
    /// The cells' values.
    pub bins: Vec<Bin>,
}

impl<const D: usize> Network<'_, D> {
    /// The contact distribution binned on the Voronoi cells of `rule` (see the
    /// [module docs](self)): one scan of the rule's points per contact, the
    /// nearest point to $+\mathbf n$ and to $-\mathbf n$ (the largest and the smallest
    /// $\mathbf n_d\cdot\mathbf n$) found together.
    pub fn bins(&self, rule: &Rule<D>) -> Binning<D> {
        let points = rule.points().to_vec();
        let mut bins = vec![Bin::default(); points.len()];
        for s in self.samples() {
            let (mut best, mut worst) = ((f64::NEG_INFINITY, 0), (f64::INFINITY, 0));
            for (d, p) in points.iter().enumerate() {
                let dot: f64 = (0..D).map(|i| p[i] * s.n[i]).sum();
                if dot > best.0 {
                    best = (dot, d);
                }
                if dot < worst.0 {
                    worst = (dot, d);
                }
            }
            for d in [best.1, worst.1] {
                let b = &mut bins[d];
                b.count += 0.5;
                b.normal += 0.5 * s.w_n;
                b.tangential += 0.5 * s.w_t;
            }
        }
        Binning {
            rule: rule.meta().name.clone(),
            points,
            weights: rule.weights().to_vec(),
            bins,
        }
    }
}
