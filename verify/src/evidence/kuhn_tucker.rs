//! The Kuhn–Tucker conditions (eqs. 53, 64) after a step:
//! $\Phi \le 0$, $\Delta\gamma \ge 0$ and $\Phi\,\Delta\gamma = 0$, the yield
//! function measured in units of the traction scale $k_N\lVert\boldsymbol\varepsilon\rVert$.

use super::{Bound, Measurement};
use mohr_core::plasticity::{Model, State};
use mohr_core::{Dim, MandelDim, MandelVector};

/// Basis of the tolerance on $\Phi$.
pub const PHI_BASIS: &str = "Φ = 0 on the cone in exact arithmetic; the return map's roundings on tractions ~k_N‖ε‖ leave ≲ 1e-13 of it";
/// Basis of the sign of the multiplier.
pub const DGAMMA_BASIS: &str = "a plastic multiplier: zero where a direction stays elastic, the closed-form Φᵗʳ/h > 0 where it slides";

/// The Kuhn–Tucker residuals (eqs. 53, 64) of one step or of a path (the largest over its steps).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KuhnTuckerResiduals {
    /// $\max_c\Phi_c / (k_N\lVert\boldsymbol\varepsilon\rVert)$ (must be $\le 10^{-12}$).
    pub max_phi: Measurement,
    /// $\min_c\Delta\gamma_c$ (must be $\ge 0$).
    pub min_dgamma: Measurement,
    /// $\max_c|\Phi_c| / (k_N\lVert\boldsymbol\varepsilon\rVert)$ over directions with
    /// $\Delta\gamma_c > 0$ (consistency).
    pub max_active_phi: Measurement,
}

impl KuhnTuckerResiduals {
    /// The worst of `self` and `other`.
    #[must_use]
    pub fn worst(self, other: Self) -> Self {
        let max = |a: Measurement, b: Measurement| Measurement {
            value: a.value.max(b.value),
            ..a
        };
        Self {
            max_phi: max(self.max_phi, other.max_phi),
            min_dgamma: Measurement {
                value: self.min_dgamma.value.min(other.min_dgamma.value),
                ..self.min_dgamma
            },
            max_active_phi: max(self.max_active_phi, other.max_active_phi),
        }
    }
}

/// The Kuhn–Tucker residuals (eqs. 53, 64: $\Phi \le 0$, $\Delta\gamma \ge 0$,
/// $\Phi\,\Delta\gamma = 0$) of the step that produced `state` at strain `eps`
/// ([`Model::kuhn_tucker`]); pass another state (e.g. the one before the
/// step) to see that the check fails.
pub fn kuhn_tucker_step<const D: usize, const M: usize>(
    model: &Model<D, M>,
    state: &State<D>,
    eps: &MandelVector<M>,
) -> KuhnTuckerResiduals
where
    Dim<D>: MandelDim<M>,
{
    let kt = model.kuhn_tucker(state, eps);
    let scale = model.law().k_n() * eps.norm();
    let relative = |x: f64| if scale > 0.0 { x / scale } else { x };
    let phi = |value| Measurement {
        value,
        bound: Bound::AtMost,
        tolerance: 1e-12,
        basis: PHI_BASIS,
    };
    KuhnTuckerResiduals {
        max_phi: phi(relative(kt.max_phi)),
        min_dgamma: Measurement {
            value: kt.min_dgamma,
            bound: Bound::AtLeast,
            tolerance: 0.0,
            basis: DGAMMA_BASIS,
        },
        max_active_phi: phi(relative(kt.max_active_phi)),
    }
}

/// The worst Kuhn–Tucker residuals (eqs. 53, 64) after every step of `path`
/// run from the virgin state. `None` for an empty path.
pub fn kuhn_tucker_path<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &[MandelVector<M>],
) -> Option<KuhnTuckerResiduals>
where
    Dim<D>: MandelDim<M>,
{
    let mut from = model.initial_state();
    let mut to = model.initial_state();
    let mut worst: Option<KuhnTuckerResiduals> = None;
    for eps in path {
        model.stress(&from, eps, &mut to);
        let r = kuhn_tucker_step(model, &to, eps);
        worst = Some(worst.map_or(r, |w| w.worst(r)));
        std::mem::swap(&mut from, &mut to);
    }
    worst
}
