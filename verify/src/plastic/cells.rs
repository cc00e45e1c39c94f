//! The per-direction comparison of the [module docs](super): each contact's two
//! ends $\pm\mathbf n^c$ in the Voronoi cells of a rule's points.

use mohr_core::granular::Assembly;
use mohr_quadrature::Rule;

/// The cells of a rule's points that each contact's ends $+\mathbf n^c$ and
/// $-\mathbf n^c$ fall in: the point of largest, and of smallest,
/// $\mathbf n_d\cdot\mathbf n^c$ (ties to the lower index).
pub(super) struct Cells {
    ends: Vec<[usize; 2]>,
    points: usize,
}

impl Cells {
    /// The cells of the contacts of `assembly` (branch directions, as in
    /// [`mohr_core::plasticity::Model::from_network`]) on `rule`.
    pub(super) fn new<const D: usize>(assembly: &Assembly<D>, rule: &Rule<D>) -> Self {
        let ends = assembly
            .contacts()
            .iter()
            .map(|c| {
                let n = c.normal();
                let (mut plus, mut minus) = ((f64::NEG_INFINITY, 0), (f64::INFINITY, 0));
                for (d, p) in rule.points().iter().enumerate() {
                    let dot: f64 = (0..D).map(|i| p[i] * n[i]).sum();
                    if dot > plus.0 {
                        plus = (dot, d);
                    }
                    if dot < minus.0 {
                        minus = (dot, d);
                    }
                }
                [plus.1, minus.1]
            })
            .collect();
        Self {
            ends,
            points: rule.len(),
        }
    }

    /// $\sum_d|S^m_d - S^d_d| / \sum_cw_c$: the discrete weights `w` of the
    /// contacts flagged in `flags`, half to each end's cell, against the model's
    /// weights `own` of its directions (the rule's points) flagged in `own_flags`.
    pub(super) fn distance(
        &self,
        w: &[f64],
        flags: &[bool],
        own: &[f64],
        own_flags: &[bool],
    ) -> f64 {
        let mut cells: Vec<f64> = own
            .iter()
            .zip(own_flags)
            .map(|(&x, &f)| if f { x } else { 0.0 })
            .collect();
        debug_assert_eq!(cells.len(), self.points);
        for ((&[plus, minus], &x), &f) in self.ends.iter().zip(w).zip(flags) {
            if f {
                cells[plus] -= 0.5 * x;
                cells[minus] -= 0.5 * x;
            }
        }
        let total: f64 = w.iter().sum();
        cells.iter().map(|x| x.abs()).sum::<f64>() / total
    }
}
