//! The tangents of the elasto-plastic models: the algorithmic tangent
//! against central differences of the stress, its symmetry under each flow
//! rule, and its zero-step limit against the continuum tangent of eqs. 58
//! and 68 in both factor orders.

use super::cases::branches;
use super::{Bound, EvidenceError, Measurement};
use mohr_core::check::rel_err_slice;
use mohr_core::plasticity::{Branch, FactorOrder, Flow, Model, State};
use mohr_core::{Dim, MandelDim, MandelMatrix, MandelVector};

/// Basis of the finite-difference tolerance.
pub const FD_BASIS: &str = "central differences with h = 1e-6‖ε‖: truncation ~(h/e)² ≲ 1e-8 with e ≳ 1e-2‖ε‖ the smallest trial shear strain, rounding ~u‖σ‖/(h‖C‖) ≈ 1e-10; two orders of margin";
/// Basis of the tolerance of identities that hold in exact arithmetic.
pub const EXACT_BASIS: &str =
    "an identity in exact arithmetic: a few hundred roundings of O(1) data, ≲ 1e-13";
/// Basis of the threshold an asymmetry or a wrong factor order must exceed.
pub const VISIBLE_BASIS: &str = "μ_N = 0 ≠ tanφ makes the two factors of the sliding correction differ by O(1), so the difference is a sizeable fraction of the correction (4e-2 to 1e-1 of the tangent on these paths): a threshold of 1e-2 sits far above rounding and below the effect";
/// Basis of the tolerance of the zero-step limit.
pub const LIMIT_BASIS: &str = "Richardson 2A(t/2) − A(t) at t = 1e-4 of the last increment cancels the O(t) term, leaving O(t²) ≈ 1e-8 of the tangent; two orders of margin";
/// Basis of the check that the printed order is the transpose of the derived one.
pub const TRANSPOSE_BASIS: &str = "the printed order swaps the two factors of each rank-one term: the transpose up to a few roundings";

/// Relative error of the algorithmic tangent `tangent` at the step `from` →
/// `eps` against central differences of the stress with
/// $h = 10^{-6}\lVert\boldsymbol\varepsilon\rVert$: the largest componentwise
/// difference over the largest component of the tangent, the latter floored
/// at $10^{-3}\max|\mathcal C^{el}|$. The floor matters only when (nearly)
/// every direction is open: the tangent is then $\mathcal C^{el}$ minus the
/// elastic contributions, zero up to $\sim u\max|\mathcal C^{el}|$ of
/// rounding, against which a relative error means nothing.
///
/// Pass the tangent of [`Model::stress_tangent`] (see [`fd_tangent_error`]),
/// or another one to see that the check fails.
pub fn fd_error_of<const D: usize, const M: usize>(
    model: &Model<D, M>,
    from: &State<D>,
    eps: &MandelVector<M>,
    tangent: &MandelMatrix<M>,
) -> Measurement
where
    Dim<D>: MandelDim<M>,
{
    let mut to = model.initial_state();
    let h = 1e-6 * eps.norm();
    let mut fd = MandelMatrix::<M>::zeros();
    for j in 0..M {
        let mut ep = *eps;
        let mut em = *eps;
        ep[j] += h;
        em[j] -= h;
        let sp = model.stress(from, &ep, &mut to);
        let sm = model.stress(from, &em, &mut to);
        fd.set_column(j, &((sp - sm) / (2.0 * h)));
    }
    let scale = tangent.amax().max(1e-3 * model.elastic_tangent().amax());
    Measurement {
        value: (fd - tangent).amax() / scale,
        bound: Bound::Below,
        tolerance: 1e-6,
        basis: FD_BASIS,
    }
}

/// [`fd_error_of`] the algorithmic tangent (eqs. 54–57, 65–67 linearised)
/// of the step `from` → `eps`.
pub fn fd_tangent_error<const D: usize, const M: usize>(
    model: &Model<D, M>,
    from: &State<D>,
    eps: &MandelVector<M>,
) -> Measurement
where
    Dim<D>: MandelDim<M>,
{
    let mut to = model.initial_state();
    let mut c = MandelMatrix::<M>::zeros();
    model.stress_tangent(from, eps, &mut to, &mut c);
    fd_error_of(model, from, eps, &c)
}

/// $\lVert\mathsf C - \mathsf C^T\rVert_\infty / \lVert\mathsf C\rVert_\infty$.
pub fn asymmetry<const M: usize>(c: &MandelMatrix<M>) -> f64 {
    rel_err_slice(c.as_slice(), c.transpose().as_slice())
}

/// The asymmetry a tangent must show under the model's flow rule: at most
/// rounding under associated flow (eqs. 51, 62: $\boldsymbol\mu = \boldsymbol\nu$),
/// visible under non-associated flow (eqs. 52, 63).
fn symmetry_measurement(flow: Flow, value: f64) -> Measurement {
    match flow {
        Flow::Associated => Measurement {
            value,
            bound: Bound::AtMost,
            tolerance: 1e-12,
            basis: EXACT_BASIS,
        },
        Flow::NonAssociated => Measurement {
            value,
            bound: Bound::Above,
            tolerance: 1e-2,
            basis: VISIBLE_BASIS,
        },
    }
}

/// The asymmetry of the algorithmic and of the continuum tangent (eqs. 58,
/// 68, derived order) after one step.
#[derive(Debug, Clone, PartialEq)]
pub struct Symmetry {
    /// Asymmetry of the algorithmic tangent.
    pub algorithmic: Measurement,
    /// Asymmetry of the continuum tangent, [`FactorOrder::Derived`].
    pub continuum: Measurement,
    /// Elastic, sliding and open directions after the step.
    pub branches: [usize; 3],
}

/// The symmetry of the tangents at the step `from` → `eps`, each measured
/// against what the model's flow rule demands.
///
/// # Errors
/// [`EvidenceError::NoSliding`] when no direction slides in the step.
pub fn tangent_symmetry<const D: usize, const M: usize>(
    model: &Model<D, M>,
    from: &State<D>,
    eps: &MandelVector<M>,
) -> Result<Symmetry, EvidenceError>
where
    Dim<D>: MandelDim<M>,
{
    let mut to = model.initial_state();
    let mut c = MandelMatrix::<M>::zeros();
    model.stress_tangent(from, eps, &mut to, &mut c);
    let b = branches(&to);
    if b[1] == 0 {
        return Err(EvidenceError::NoSliding { check: "symmetry" });
    }
    let flow = model.law().flow();
    let cont = model.continuum_tangent(&to, eps, FactorOrder::Derived);
    Ok(Symmetry {
        algorithmic: symmetry_measurement(flow, asymmetry(&c)),
        continuum: symmetry_measurement(flow, asymmetry(&cont)),
        branches: b,
    })
}

/// The continuum tangents (eqs. 58, 68) against the zero-step limit of the
/// algorithmic one.
#[derive(Debug, Clone, PartialEq)]
pub struct ZeroStepLimit {
    /// Error of [`FactorOrder::Derived`] against the limit (must be small).
    pub derived: Measurement,
    /// Error of [`FactorOrder::AsPrinted`] against the limit: small under
    /// associated flow, visible under non-associated flow.
    pub printed: Measurement,
    /// The printed order against the transpose of the derived one.
    pub transpose: Measurement,
    /// Elastic, sliding and open directions at the state.
    pub branches: [usize; 3],
}

/// The continuum tangent at the converged state `at` (reached at strain
/// `eps`) against the limit of the algorithmic tangent as the step shrinks
/// to zero along `dir`, by Richardson extrapolation
/// $2\mathsf A(t/2) - \mathsf A(t) = \mathcal C_{tan} + O(t^2)$ at $t = 10^{-4}$,
/// in the derived and in the printed factor order.
///
/// # Errors
/// [`EvidenceError::NoSliding`] when nothing slides at `at`;
/// [`EvidenceError::BranchSetChanged`] when a step of the extrapolation
/// leaves the branch set of `at`; [`EvidenceError::OpenWithHardening`] when
/// a direction is open with $H \ne 0$ (no rate form carries its moving apex).
pub fn zero_step_limit<const D: usize, const M: usize>(
    model: &Model<D, M>,
    at: &State<D>,
    eps: &MandelVector<M>,
    dir: &MandelVector<M>,
) -> Result<ZeroStepLimit, EvidenceError>
where
    Dim<D>: MandelDim<M>,
{
    let b = branches(at);
    if b[1] == 0 {
        return Err(EvidenceError::NoSliding {
            check: "the zero-step limit",
        });
    }
    let hardening = model.law().hardening();
    if hardening != 0.0
        && let Some(index) = at.branch.iter().position(|&x| x == Branch::Open)
    {
        return Err(EvidenceError::OpenWithHardening { index, hardening });
    }
    let tangent = |t: f64| {
        let mut to = model.initial_state();
        let mut c = MandelMatrix::<M>::zeros();
        model.stress_tangent(at, &(eps + dir * t), &mut to, &mut c);
        if to.branch == at.branch {
            Ok(c)
        } else {
            Err(EvidenceError::BranchSetChanged { t })
        }
    };
    let a1 = tangent(1e-4)?;
    let a2 = tangent(0.5e-4)?;
    let limit = a2 * 2.0 - a1;
    let derived = model.continuum_tangent(at, eps, FactorOrder::Derived);
    let printed = model.continuum_tangent(at, eps, FactorOrder::AsPrinted);
    let e_printed = rel_err_slice(printed.as_slice(), limit.as_slice());
    Ok(ZeroStepLimit {
        derived: Measurement {
            value: rel_err_slice(derived.as_slice(), limit.as_slice()),
            bound: Bound::Below,
            tolerance: 1e-6,
            basis: LIMIT_BASIS,
        },
        printed: match model.law().flow() {
            Flow::Associated => Measurement {
                value: e_printed,
                bound: Bound::Below,
                tolerance: 1e-6,
                basis: LIMIT_BASIS,
            },
            Flow::NonAssociated => Measurement {
                value: e_printed,
                bound: Bound::Above,
                tolerance: 1e-2,
                basis: VISIBLE_BASIS,
            },
        },
        transpose: Measurement {
            value: rel_err_slice(printed.as_slice(), derived.transpose().as_slice()),
            bound: Bound::Below,
            tolerance: 1e-14,
            basis: TRANSPOSE_BASIS,
        },
        branches: b,
    })
}
