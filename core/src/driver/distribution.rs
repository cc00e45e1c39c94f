//! Where over the directions the inelastic activity of a driven path ends up:
//! the accumulated sliding multiplier $\gamma$ (eqs. 63–65) and the opening $g$
//! of planes that have lost contact (the apex policy of
//! [`crate::plasticity::kernel`]), read off a [`History`] in any dimension.
//!
//! Both measures are strains of the direction: $\gamma$ is the length of the
//! tangential plastic strain ($\lVert\boldsymbol\mu_T\rVert = 1$, $\mu_N = 0$)
//! and $g$ the normal strain by which the plane is open, so their sum
//! ([`Measure::Both`]) is the total inelastic strain of the direction in the
//! $\ell^1$ sense.

use super::history::History;
use crate::tensor::mandel::{Dim, MandelDim, to_tensor2};
use crate::tensor::projection::normal_tangential_parts;
use crate::tensor::tensor2::{Tensor2, Vector};
use mohr_quadrature::Rule;
use thiserror::Error;

/// A per-direction quantity of a [`Distribution`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// The accumulated sliding multiplier $\gamma$.
    Sliding,
    /// The opening $g$.
    Opening,
    /// Sliding and opening together, $\gamma + g$.
    Both,
}

impl Measure {
    /// The three measures, in this order.
    pub const ALL: [Measure; 3] = [Measure::Sliding, Measure::Opening, Measure::Both];

    /// A short label for tables and legends.
    pub fn label(self) -> &'static str {
        match self {
            Measure::Sliding => "sliding γ",
            Measure::Opening => "opening g",
            Measure::Both => "sliding + opening γ + g",
        }
    }
}

/// The direction where a measure is largest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak<const D: usize> {
    /// Index of the direction.
    pub index: usize,
    /// The unit direction.
    pub direction: [f64; D],
    /// The value there.
    pub value: f64,
}

/// The final per-direction state of a driven path with the rule's weights
/// (summing to one over the directions given).
#[derive(Debug, Clone, PartialEq)]
pub struct Distribution<const D: usize> {
    /// Unit directions, one of each antipodal pair.
    pub directions: Vec<[f64; D]>,
    /// Their weights, summing to one.
    pub weights: Vec<f64>,
    /// Final $\gamma$ per direction.
    pub gamma: Vec<f64>,
    /// Final opening $g$ per direction.
    pub opening: Vec<f64>,
}

/// A history and a rule that do not belong together.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum DistributionError {
    /// A history from another rule.
    #[error("the rule has {rule} directions but the history {history}")]
    Mismatch {
        /// Directions of the rule.
        rule: usize,
        /// Directions of the history.
        history: usize,
    },
}

/// The angle in degrees, in $[0°, 90°]$, between the plane normal `n` and the
/// `axis` (both unit): $\arccos|\mathbf n\cdot\mathbf a|$, the same for $\pm\mathbf n$.
pub fn angle_to_axis<const D: usize>(n: &[f64; D], axis: &[f64; D]) -> f64 {
    let c: f64 = n.iter().zip(axis).map(|(a, b)| a * b).sum();
    c.abs().min(1.0).acos().to_degrees()
}

impl<const D: usize> Distribution<D> {
    /// The final state of `history`, driven on the directions of `rule`.
    ///
    /// # Errors
    /// [`DistributionError::Mismatch`] if the rule and the history differ in size.
    pub fn new<const M: usize>(
        history: &History<D, M>,
        rule: &Rule<D>,
    ) -> Result<Self, DistributionError> {
        if rule.len() != history.directions.len() {
            return Err(DistributionError::Mismatch {
                rule: rule.len(),
                history: history.directions.len(),
            });
        }
        Ok(Self {
            directions: history.directions.clone(),
            weights: rule.weights().to_vec(),
            gamma: history.gamma.clone(),
            opening: history.opening.clone(),
        })
    }

    /// The value of `measure` at direction `i`.
    pub fn value(&self, measure: Measure, i: usize) -> f64 {
        match measure {
            Measure::Sliding => self.gamma[i],
            Measure::Opening => self.opening[i],
            Measure::Both => self.gamma[i] + self.opening[i],
        }
    }

    /// The mean of `measure` over the sphere, $\sum_c w_c\,m_c$.
    pub fn mean(&self, measure: Measure) -> f64 {
        (0..self.weights.len())
            .map(|i| self.weights[i] * self.value(measure, i))
            .sum()
    }

    /// The direction of the largest `measure` (the first one on ties).
    ///
    /// # Panics
    /// If the distribution has no directions (a [`Distribution::new`] of a
    /// rule, which has at least one point, never has none).
    pub fn peak(&self, measure: Measure) -> Peak<D> {
        let mut best = 0;
        for i in 1..self.directions.len() {
            if self.value(measure, i) > self.value(measure, best) {
                best = i;
            }
        }
        Peak {
            index: best,
            direction: self.directions[best],
            value: self.value(measure, best),
        }
    }

    /// The index of direction `n` (or of $-\mathbf n$), to 1e-12.
    pub fn find(&self, n: &[f64; D]) -> Option<usize> {
        self.directions.iter().position(|d| {
            let dot: f64 = d.iter().zip(n).map(|(a, b)| a * b).sum();
            (dot.abs() - 1.0).abs() <= 1e-12
        })
    }

    /// The directions within `half_width` degrees of the loading plane
    /// $x_1x_2$ as `(θ, value)`: $\theta = \operatorname{atan2}(n_2, n_1)$ in degrees of
    /// both $\pm\mathbf n$ (so the profile covers the full circle), sorted by $\theta$.
    /// A direction is within the band when its largest out-of-plane component
    /// $\max_{k\ge3}|n_k|$ is at most $\sin(\text{half\_width})$: $|n_3|$ in 3-D;
    /// in 2-D every direction lies in the plane.
    pub fn in_plane(&self, measure: Measure, half_width: f64) -> Vec<(f64, f64)> {
        let band = half_width.to_radians().sin();
        let mut out = Vec::new();
        for (i, n) in self.directions.iter().enumerate() {
            let off_plane = n[2.min(D)..].iter().fold(0.0, |m: f64, x| m.max(x.abs()));
            if off_plane <= band {
                let theta = n[1].atan2(n[0]).to_degrees();
                let v = self.value(measure, i);
                out.push((theta, v));
                out.push((
                    if theta > 0.0 {
                        theta - 180.0
                    } else {
                        theta + 180.0
                    },
                    v,
                ));
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }
}

impl<const D: usize, const M: usize> History<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// The strain tensor after the last step (tensor components; zero for a
    /// history without steps).
    pub fn final_strain(&self) -> Tensor2<D> {
        self.records
            .last()
            .map_or_else(Tensor2::<D>::zeros, |r| to_tensor2::<D, M>(&r.strain))
    }

    /// The final strain vector $\boldsymbol\varepsilon\cdot\mathbf n$ of direction
    /// `n` split as in eq. 29: $(\varepsilon_N, \lVert\boldsymbol\varepsilon_T\rVert)$.
    pub fn strain_split(&self, n: &[f64; D]) -> (f64, f64) {
        let n = Vector::<D>::from(*n);
        let v = self.final_strain() * n;
        let (e_n, e_t) = normal_tangential_parts(&n, &v);
        (e_n, e_t.norm())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::Record;
    use crate::tensor::mandel::{self, MandelVector};

    fn distribution_2d() -> Distribution<2> {
        let s = std::f64::consts::FRAC_1_SQRT_2;
        Distribution {
            directions: vec![[1.0, 0.0], [s, s], [0.0, 1.0], [-s, s]],
            weights: vec![0.25; 4],
            gamma: vec![0.0, 2.0, 1.0, 2.0],
            opening: vec![3.0, 0.0, 0.5, 0.0],
        }
    }

    #[test]
    fn measures_peaks_and_means_in_two_dimensions() {
        let d = distribution_2d();
        assert_eq!(d.mean(Measure::Sliding), 1.25);
        assert_eq!(d.mean(Measure::Both), 2.125);
        // Ties go to the first direction.
        let peak = d.peak(Measure::Sliding);
        assert_eq!((peak.index, peak.value), (1, 2.0));
        assert_eq!(d.peak(Measure::Opening).direction, [1.0, 0.0]);
        assert_eq!(d.peak(Measure::Both).index, 0);
        assert_eq!(d.find(&[0.0, -1.0]), Some(2));
        assert_eq!(d.find(&[0.6, 0.8]), None);
        assert!((angle_to_axis(&[0.0, -1.0], &[1.0, 0.0]) - 90.0).abs() < 1e-12);
        assert!((angle_to_axis(&peak.direction, &[1.0, 0.0]) - 45.0).abs() < 1e-12);
    }

    #[test]
    fn in_plane_covers_the_circle_in_2d_and_a_band_in_3d() {
        // Every 2-D direction lies in the plane: both ±n (θ = 0 pairs with 180°), sorted.
        let profile = distribution_2d().in_plane(Measure::Opening, 0.0);
        let angles: Vec<f64> = profile.iter().map(|p| p.0.round()).collect();
        assert_eq!(
            angles,
            [-135.0, -90.0, -45.0, 0.0, 45.0, 90.0, 135.0, 180.0]
        );
        assert_eq!((profile[3], profile[7]), ((0.0, 3.0), (180.0, 3.0)));
        let (c, s) = (10f64.to_radians().cos(), 10f64.to_radians().sin());
        let d3 = Distribution {
            directions: vec![[1.0, 0.0, 0.0], [c, 0.0, s], [0.0, 0.0, 1.0]],
            weights: vec![1.0 / 3.0; 3],
            gamma: vec![1.0, 2.0, 3.0],
            opening: vec![0.0; 3],
        };
        assert_eq!(d3.in_plane(Measure::Sliding, 6.0).len(), 2);
        assert_eq!(d3.in_plane(Measure::Sliding, 11.0).len(), 4);
    }

    #[test]
    fn a_history_from_another_rule_is_refused() {
        let rule = mohr_quadrature::circle("circle:8:directions").expect("even N");
        let history = History::<2, 3> {
            name: "empty".into(),
            records: Vec::new(),
            directions: vec![[1.0, 0.0]],
            gamma: vec![0.0],
            opening: vec![0.0],
        };
        assert_eq!(
            Distribution::new(&history, &rule),
            Err(DistributionError::Mismatch {
                rule: 4,
                history: 1
            })
        );
        assert_eq!(history.final_strain(), Tensor2::<2>::zeros());
    }

    #[test]
    fn the_strain_split_is_normal_and_tangential() {
        // ε = diag(1, −1) + 2·sym(e1⊗e2)·½: on e1, ε·n = (1, 0.5).
        let mut strain = MandelVector::<3>::zeros();
        strain[0] = 1.0;
        strain[1] = -1.0;
        strain[2] = mandel::to_mandel::<2, 3>(2, 0.5);
        let history = History::<2, 3> {
            name: "one step".into(),
            records: vec![Record {
                step: 1,
                segment: 1,
                strain,
                stress: MandelVector::<3>::zeros(),
                iterations: 1,
                substeps: 1,
                residuals: Vec::new(),
                sliding: 0.0,
                open: 0.0,
            }],
            directions: Vec::new(),
            gamma: Vec::new(),
            opening: Vec::new(),
        };
        let (e_n, e_t) = history.strain_split(&[1.0, 0.0]);
        assert_eq!(e_n, 1.0);
        assert!((e_t - 0.5).abs() < 1e-15, "{e_t}");
        let (e_n, e_t) = history.strain_split(&[0.0, 1.0]);
        assert_eq!(e_n, -1.0);
        assert!((e_t - 0.5).abs() < 1e-15, "{e_t}");
    }
}
