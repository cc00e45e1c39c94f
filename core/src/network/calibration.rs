//! Anisotropic microplane moduli from a contact network, on a rule's points,
//! and the Voigt tensor of the model they define.
//!
//! The model's tensor (eq. 47 with direction-dependent moduli, weights summing to one) is
//! $$\mathcal C_{mp} = D\sum_dw_d\,\big[C_N(\mathbf n_d)\,\mathbf N_d\otimes\mathbf N_d + C_T(\mathbf n_d)\,\mathbf T_d^T\cdot\mathbf T_d\big]$$
//! ([`model_voigt`]). Two calibrations:
//!
//! - **(a) the expansion** ([`from_expansion`]): $C_N(\mathbf n) = f_N(\mathbf n)/D$,
//!   $C_T(\mathbf n) = f_T(\mathbf n)/D$, with $f_N$, $f_T$ the [`Expansion`]s of
//!   order $K$ of the $\|\mathbf l\|^2k_N/V$- and $\|\mathbf l\|^2k_T/V$-weighted distributions;
//! - **(b) the binning** ([`from_bins`]): $C_N(\mathbf n_d) = W_{N,d}/(D\,w_d)$,
//!   $C_T(\mathbf n_d) = W_{T,d}/(D\,w_d)$ with $W_d$ the summed weights of the cell of
//!   $\mathbf n_d$ ([`Binning`]); then $\mathcal C_{mp} = \sum_d[W_{N,d}\mathbf N_d\otimes\mathbf N_d + W_{T,d}\mathbf T_d^T\cdot\mathbf T_d]$,
//!   eq. 16 with every contact moved to its cell's direction.
//!
//! **The identity.** For (a), $\mathcal C_{mp} = \sum_dw_d[f_N\,\mathbf n_d^{\otimes4} + f_T(\operatorname{sym}(\mathbf n_d\boldsymbol\delta\mathbf n_d) - \mathbf n_d^{\otimes4})]$:
//! each component is $\sum_dw_d\,f(\mathbf n_d)\,g(\mathbf n_d)$ with $g$ an even polynomial of degree 4
//! ($\operatorname{sym}(\mathbf n\boldsymbol\delta\mathbf n)$ is of degree 2, $= |\mathbf n|^2\cdot$ degree 2 on the sphere).
//! If the rule integrates degree $K + 4$ exactly ($f$ has degree $K$), the sum is
//! $\langle f\,g\rangle$; and if $K\ge4$ this is $\sum_cw_c\,g(\mathbf n^c)$ ([`super::expansion`];
//! the harmonic parts of $f$ of degree above 4 are orthogonal to $g$). So
//! $$K\ge4,\ \text{rule degree}\ \ge K+4\ (\texttt{required\_degree})\quad\Longrightarrow\quad\mathcal C_{mp} = \mathbf F^{(4)}_N + \operatorname{sym}(\delta_{ik}F^{(2)}_{T,jl}) - \mathbf F^{(4)}_T = \mathcal C\ \text{(eq. 16)},$$
//! exactly, for every network ([`super::fabric`]). For $K = 2$ the $\mathbf n^{\otimes4}$ moments are
//! replaced by their projection on degree $\le 2$: exact if and only if both
//! $\operatorname{dev}\mathbf F^{(4)}_N$ and $\operatorname{dev}\mathbf F^{(4)}_T$ vanish.
//!
//! **Negative values.** A truncated expansion of a strongly anisotropic
//! distribution can be negative at some rule direction, a negative modulus.
//! The policy: **refuse, never clip** ([`NetworkError::NegativeExpansion`], naming
//! the direction, the value and the order; clipping would break the identity).
//! The fix is a higher order, or the binning, whose values are never negative
//! on a rule with positive weights (it refuses others, [`NetworkError::NonPositiveWeight`]).

use super::binning::Binning;
use super::error::{NetworkError, Weighting};
use super::expansion::{Expansion, Order};
use super::fabric::NetworkFabric;
use crate::elasticity::NormalTangential;
use crate::microplane::DirectionalModuli;
use crate::microplane::elastic::homogenize_each;
use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix};
use crate::tensor::tensor2::Vector;
use mohr_quadrature::Rule;

/// How the microplane moduli are obtained from a network: the two
/// calibrations (a) and (b) of the [module docs](self).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Calibration {
    /// (a) The deviatoric expansion of this order at the rule's points ([`from_expansion`]).
    Expansion(Order),
    /// (b) The Voronoi binning on the rule ([`from_bins`]).
    Bins,
}

impl Calibration {
    /// Every calibration: orders 2, 4, 6 and the binning.
    pub const ALL: [Self; 4] = [
        Self::Expansion(Order::Two),
        Self::Expansion(Order::Four),
        Self::Expansion(Order::Six),
        Self::Bins,
    ];

    /// A short label, e.g. `"order 4"` or `"bins"`.
    pub fn label(self) -> String {
        match self {
            Self::Expansion(order) => format!("order {}", order.degree()),
            Self::Bins => "bins".to_string(),
        }
    }

    /// Whether eq. 16 is reproduced exactly on a rule of certified `degree`:
    /// $K \ge 4$ and degree $\ge K + 4$ ([`required_degree`]); never for the
    /// binning, and for $K = 2$ only on networks without a fourth-order
    /// deviator, which this does not know.
    pub fn is_exact_on(self, degree: Option<u32>) -> bool {
        match self {
            Self::Expansion(order) => {
                order.degree() >= 4 && degree.is_some_and(|g| g >= required_degree(order))
            }
            Self::Bins => false,
        }
    }

    /// The moduli of `network` (with its `fabric`, [`super::Network::fabric`])
    /// at the points of `rule`.
    ///
    /// # Errors
    /// As [`from_expansion`] and [`from_bins`].
    pub fn moduli<const D: usize>(
        self,
        network: &super::Network<'_, D>,
        fabric: &NetworkFabric<D>,
        rule: &Rule<D>,
    ) -> Result<Vec<DirectionalModuli<D>>, NetworkError> {
        match self {
            Self::Expansion(order) => from_expansion(fabric, order, rule),
            Self::Bins => from_bins(&network.bins(rule)),
        }
    }
}

/// The degree a rule must integrate exactly for the order-$K$ calibration to
/// reproduce eq. 16: $K + 4$ (see the [module docs](self); it also needs $K \ge 4$).
pub fn required_degree(order: Order) -> u32 {
    order.degree() as u32 + 4
}

/// Calibration (a): the moduli $C_N = f_N/D$, $C_T = f_T/D$ of the order-$K$
/// expansions at the points of `rule`, with its weights.
///
/// # Errors
/// [`NetworkError::NegativeExpansion`] at the first point where $f_N$ or $f_T$ is negative.
pub fn from_expansion<const D: usize>(
    fabric: &NetworkFabric<D>,
    order: Order,
    rule: &Rule<D>,
) -> Result<Vec<DirectionalModuli<D>>, NetworkError> {
    let f_n = Expansion::new(&fabric.normal, order);
    let f_t = Expansion::new(&fabric.tangential, order);
    let d = D as f64;
    rule.iter()
        .enumerate()
        .map(|(index, (n, weight))| {
            let value = |e: &Expansion<D>, weighting| {
                let value = e.eval(n);
                if value < 0.0 {
                    Err(NetworkError::NegativeExpansion {
                        order: order.degree(),
                        weighting,
                        index,
                        direction: n.to_vec(),
                        value,
                    })
                } else {
                    Ok(value / d)
                }
            };
            Ok(DirectionalModuli {
                normal: *n,
                weight,
                c_n: value(&f_n, Weighting::Normal)?,
                c_t: value(&f_t, Weighting::Tangential)?,
            })
        })
        .collect()
}

/// Calibration (b): $C(\mathbf n_d) = W_d/(D\,w_d)$ from the binned weights.
///
/// # Errors
/// [`NetworkError::NonPositiveWeight`] for a rule weight $w_d \le 0$.
pub fn from_bins<const D: usize>(
    binning: &Binning<D>,
) -> Result<Vec<DirectionalModuli<D>>, NetworkError> {
    let d = D as f64;
    binning
        .points
        .iter()
        .zip(&binning.weights)
        .zip(&binning.bins)
        .enumerate()
        .map(|(index, ((n, &weight), b))| {
            if weight > 0.0 {
                Ok(DirectionalModuli {
                    normal: *n,
                    weight,
                    c_n: b.normal / (d * weight),
                    c_t: b.tangential / (d * weight),
                })
            } else {
                Err(NetworkError::NonPositiveWeight {
                    rule: binning.rule.clone(),
                    index,
                    weight,
                })
            }
        })
        .collect()
}

/// The relative difference $\lVert\mathcal C_{mp} - \mathcal C\rVert/\lVert\mathcal C\rVert$
/// (Frobenius, Mandel form) of a calibrated model's tensor `model` from the
/// network's `network` (eq. 16), both divided by the largest magnitude of
/// `network` first so that the squares neither overflow nor underflow (the
/// measure does not depend on the units); 0 when `network` is zero.
pub fn relative_difference<const M: usize>(
    model: &MandelMatrix<M>,
    network: &MandelMatrix<M>,
) -> f64 {
    let s = network.amax();
    if s == 0.0 || !s.is_finite() {
        return if s == 0.0 { 0.0 } else { f64::NAN };
    }
    (model / s - network / s).norm() / (network / s).norm()
}

/// The model's Voigt tensor (eq. 47 with direction-dependent moduli) in Mandel form,
/// $\mathcal C = D\sum_dw_d\,[C_N(\mathbf n_d)\,\mathbf N_d\otimes\mathbf N_d + C_T(\mathbf n_d)\,\mathbf T_d^T\cdot\mathbf T_d]$.
pub fn model_voigt<const D: usize, const M: usize>(
    moduli: &[DirectionalModuli<D>],
) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    homogenize_each(moduli.iter().map(|m| {
        (
            Vector::<D>::from(m.normal),
            m.weight,
            NormalTangential {
                c_n: m.c_n,
                c_t: m.c_t,
            },
        )
    }))
}
