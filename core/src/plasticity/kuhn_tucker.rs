//! The Kuhn–Tucker conditions (eqs. 53, 64) of a step, as a residual check.

use super::model::{Model, project};
use super::state::State;
use crate::tensor::mandel::{self, Dim, MandelDim, MandelVector};

/// Summary of the Kuhn–Tucker conditions (eqs. 53, 64) over all directions
/// after a step, in units of the traction scale. A non-finite state or
/// strain gives NaN fields, which no tolerance test passes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KuhnTucker {
    /// $\max_c \Phi_c$ (must be $\le$ tolerance).
    pub max_phi: f64,
    /// $\min_c \Delta\gamma_c$ (must be $\ge 0$).
    pub min_dgamma: f64,
    /// $\max_c |\Phi_c|$ over directions with $\Delta\gamma_c > 0$ (consistency, $\Phi\Delta\gamma = 0$).
    pub max_active_phi: f64,
}

impl<const D: usize, const M: usize> Model<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// The Kuhn–Tucker conditions (eqs. 53, 64) of the step that produced `state` at strain `eps`.
    pub fn kuhn_tucker(&self, state: &State<D>, eps: &MandelVector<M>) -> KuhnTucker {
        let mut kt = KuhnTucker {
            max_phi: f64::NEG_INFINITY,
            min_dgamma: f64::INFINITY,
            max_active_phi: 0.0,
        };
        let e = mandel::to_tensor2::<D, M>(eps);
        for (i, (n, &[a, _])) in self.dirs.iter().zip(&self.scale).enumerate() {
            let law = self.law_of(i);
            let (e_n, e_t) = project(&e, n, a);
            let s_n = law.k_n() * (e_n - state.pl_n[i] - state.opening[i]);
            let s_t = law.k_t() * (e_t - state.pl_t[i]).norm();
            let phi = law.yield_function(s_n, s_t, state.gamma[i]);
            kt.max_phi = sticky(kt.max_phi, phi, f64::max);
            kt.min_dgamma = sticky(kt.min_dgamma, state.dgamma[i], f64::min);
            if state.dgamma[i] > 0.0 || state.dgamma[i].is_nan() {
                kt.max_active_phi = sticky(kt.max_active_phi, phi.abs(), f64::max);
            }
        }
        kt
    }
}

/// `f(a, b)` (`f64::max` or `f64::min`), but NaN once either is NaN: those
/// drop a NaN, which would report a NaN state's $\Phi$ as $-\infty$, i.e. satisfied.
fn sticky(a: f64, b: f64, f: fn(f64, f64) -> f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        f(a, b)
    }
}
