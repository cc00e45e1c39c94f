//! Newton's method on the free strain components of one step
//! ([`newton`]), automatic step cutting ([`step_with_cuts`]), and the loop
//! over a path ([`stream`], which hands each step to a sink, and [`drive`],
//! which keeps them in a [`History`]).
//!
//! In a step with target $\mathbf y$ (strain where strain controlled, stress
//! where stress controlled) the unknown is the strain $\boldsymbol\varepsilon$; the
//! residual is $r_a = \sigma_a(\boldsymbol\varepsilon) - y_a$ on stress-controlled
//! components and $0$ on the others (whose strain is set to its target), and
//! the Newton matrix is the consistent tangent with the rows of
//! strain-controlled components replaced by unit rows. With the exact
//! (algorithmic) tangent the convergence is quadratic once the set of sliding
//! and open directions has settled. A step that does not converge — too many
//! iterations, a singular matrix, a non-finite residual — is cut into 2, 4, 8…
//! sub-steps from the last converged state; when the cuts are used up the
//! driver stops with [`DriveError::Diverged`] (an [`Observer`] has seen the
//! steps done). Nothing allocates per Newton iteration: the states, the
//! residual buffer and the linear solve's storage are reused or on the stack.
//!
//! A step is converged only when the prescribed stresses are met in a stress
//! scale fixed by the material and the path ([`stress_scale`]), besides the
//! scale of the current state: the latter grows with the strain, so on its
//! own it would accept a state that runs away from stresses it cannot carry
//! (a mean tension on a cohesionless material).

use super::history::{History, Record};
use super::options::{Options, OptionsError};
use super::path::{LoadPath, PathError, Resolved};
use super::scale::{least_stiffness, path_scale};
use crate::plasticity::{Model, State};
use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
use nalgebra::{Const, DMatrix, DVector, DimMin, SMatrix, SVector};
use std::ops::ControlFlow;
use thiserror::Error;

#[cfg(doc)]
use super::stress_scale;

/// Why a path could not be driven to its end.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DriveError {
    /// The path itself is invalid.
    #[error(transparent)]
    Path(#[from] PathError),
    /// The options are out of range (nothing is run).
    #[error(transparent)]
    Options(#[from] OptionsError),
    /// The sink of [`stream`] asked to stop after `step`.
    #[error("stopped after step {step} at the caller's request")]
    Stopped {
        /// The last step done (0: none).
        step: usize,
    },
    /// Newton's method failed at a step even after cutting it.
    #[error(
        "step {step} (segment {segment}) did not converge: relative residual {residual:e} after cutting it into {substeps} sub-steps of {iterations} Newton iterations each; the material cannot carry the prescribed stresses there (e.g. a stress-controlled component beyond the strength), or raise Options::max_cuts / max_iterations"
    )]
    Diverged {
        /// The failing step (1-based).
        step: usize,
        /// Its segment (1-based).
        segment: usize,
        /// The smallest relative residual reached in the last attempt, the larger
        /// of its values in the two scales of [`Options::tolerance`] (may be NaN or ∞).
        residual: f64,
        /// Sub-steps of the last attempt.
        substeps: usize,
        /// Iterations allowed per sub-step.
        iterations: usize,
    },
}

/// A converged (sub-)step of [`newton`]; its residuals are in the caller's scratch.
struct Solved<const M: usize> {
    eps: MandelVector<M>,
    sigma: MandelVector<M>,
    iterations: usize,
}

/// Solves $\mathbf J\,\mathbf d = \mathbf b$ by nalgebra's LU with partial
/// pivoting, on stack storage: no allocation per Newton iteration. `None` if
/// the matrix is singular.
fn solve<const M: usize>(j: &MandelMatrix<M>, b: &MandelVector<M>) -> Option<MandelVector<M>> {
    // nalgebra's LU needs a dimension it can take the minimum of (a typenum
    // one); the Mandel sizes are 3 (D = 2) and 6 (D = 3). The factorization
    // is the same generic code on every storage, so the bits are those of a
    // dynamic matrix (checked in this module's tests).
    fn fixed<const N: usize>(j: &[f64], b: &[f64]) -> Option<SVector<f64, N>>
    where
        Const<N>: DimMin<Const<N>, Output = Const<N>>,
    {
        SMatrix::<f64, N, N>::from_column_slice(j)
            .lu()
            .solve(&SVector::<f64, N>::from_column_slice(b))
    }
    let d = |x: &[f64]| MandelVector::<M>::from_column_slice(x);
    match M {
        3 => fixed::<3>(j.as_slice(), b.as_slice()).map(|x| d(x.as_slice())),
        6 => fixed::<6>(j.as_slice(), b.as_slice()).map(|x| d(x.as_slice())),
        // No other Mandel size exists today; a new one would work, allocating.
        _ => DMatrix::from_column_slice(M, M, j.as_slice())
            .lu()
            .solve(&DVector::from_column_slice(b.as_slice()))
            .map(|x| d(x.as_slice())),
    }
}

/// Newton's method for one (sub-)step from the committed state `from`; the
/// relative residual of each iteration (in the current state's scale) goes
/// into `residuals` (cleared first; its capacity of `max_iterations + 1` is
/// never exceeded, so nothing allocates). Converged when the residual is
/// within the tolerance in that scale and in the path's fixed `path_scale`.
/// `Err` carries the smallest residual reached, the larger of the two.
#[allow(clippy::too_many_arguments)]
fn newton<const D: usize, const M: usize>(
    model: &Model<D, M>,
    from: &State<D>,
    to: &mut State<D>,
    guess: &MandelVector<M>,
    stress_controlled: &[bool; M],
    target: &MandelVector<M>,
    path_scale: f64,
    options: &Options,
    residuals: &mut Vec<f64>,
) -> Result<Solved<M>, f64>
where
    Dim<D>: MandelDim<M>,
{
    let c_max = model.elastic_tangent().amax();
    let mut eps = *guess;
    let mut prescribed = 0.0f64;
    for a in 0..M {
        if stress_controlled[a] {
            prescribed = prescribed.max(target[a].abs());
        } else {
            eps[a] = target[a];
        }
    }
    residuals.clear();
    let mut best = f64::INFINITY;
    let mut c = MandelMatrix::<M>::zeros();
    for it in 0..=options.max_iterations {
        let sigma = model.stress_tangent(from, &eps, to, &mut c);
        if sigma.iter().any(|x| !x.is_finite()) {
            // An overflowing stress (a strain beyond the range of the
            // moduli) is no solution, whatever the residual on the
            // stress-controlled components says: a path with none used to
            // end `Ok` with NaN stresses.
            return Err(f64::INFINITY);
        }
        let mut r = MandelVector::<M>::zeros();
        for a in 0..M {
            if stress_controlled[a] {
                r[a] = sigma[a] - target[a];
            }
        }
        let scale = sigma.amax().max(prescribed).max(c_max * eps.amax());
        let rel = if scale > 0.0 {
            r.amax() / scale
        } else {
            r.amax()
        };
        residuals.push(rel);
        if !rel.is_finite() {
            return Err(rel);
        }
        let met = if path_scale > 0.0 {
            r.amax() / path_scale
        } else {
            r.amax()
        };
        let worst = rel.max(met);
        best = best.min(worst);
        if worst <= options.tolerance {
            return Ok(Solved {
                eps,
                sigma,
                iterations: it,
            });
        }
        if it == options.max_iterations {
            break;
        }
        for a in 0..M {
            if !stress_controlled[a] {
                c.row_mut(a).fill(0.0);
                c[(a, a)] = 1.0;
            }
        }
        match solve(&c, &(-r)) {
            // Only the free components move: the solve's rounding would
            // otherwise shift a strain-controlled one off its target (its
            // unit row and zero residual make its increment zero only in
            // exact arithmetic).
            Some(d) if d.iter().all(|x| x.is_finite()) => {
                for a in 0..M {
                    if stress_controlled[a] {
                        eps[a] += d[a];
                    }
                }
            }
            _ => return Err(best),
        }
    }
    Err(best)
}

/// The driver's material point between steps: the committed per-direction
/// state with its strain and stress, and the scratch every step reuses.
struct Point<const D: usize, const M: usize> {
    committed: State<D>,
    trial: State<D>,
    step_start: State<D>,
    eps: MandelVector<M>,
    sigma: MandelVector<M>,
    residuals: Vec<f64>,
}

/// A step that converged: Newton iterations summed over its sub-steps, and
/// their number.
struct Converged {
    iterations: usize,
    substeps: usize,
}

/// A step that did not converge with the cuts allowed: the smallest residual
/// of the last attempt, and its number of sub-steps.
struct Failed {
    residual: f64,
    substeps: usize,
}

/// The components a segment controls: stress where stress controlled, strain elsewhere.
fn controlled<const M: usize>(
    seg: &Resolved<M>,
    eps: &MandelVector<M>,
    sigma: &MandelVector<M>,
) -> MandelVector<M> {
    MandelVector::<M>::from_fn(|a, _| {
        if seg.stress_controlled[a] {
            sigma[a]
        } else {
            eps[a]
        }
    })
}

/// One step of segment `seg` from `point` to `target`, predicting the free
/// components by `increment`: solved by [`newton`], cut into 2, 4, 8… equal
/// sub-steps from the step's start while it fails and cuts remain. On success
/// `point` is at the end of the step and `point.residuals` holds the last
/// sub-step's residuals; on failure `point` is back at the step's start.
fn step_with_cuts<const D: usize, const M: usize>(
    model: &Model<D, M>,
    point: &mut Point<D, M>,
    seg: &Resolved<M>,
    target: &MandelVector<M>,
    increment: &MandelVector<M>,
    path_scale: f64,
    options: &Options,
) -> Result<Converged, Failed>
where
    Dim<D>: MandelDim<M>,
{
    point.step_start.clone_from(&point.committed);
    let (eps0, sigma0) = (point.eps, point.sigma);
    let from_value = controlled(seg, &eps0, &sigma0);
    let mut substeps = 1usize;
    let mut cuts = 0;
    loop {
        let mut iterations = 0;
        let mut failed = None;
        for j in 1..=substeps {
            let t = from_value + (target - from_value) * (j as f64 / substeps as f64);
            let guess = point.eps + increment / substeps as f64;
            match newton(
                model,
                &point.committed,
                &mut point.trial,
                &guess,
                &seg.stress_controlled,
                &t,
                path_scale,
                options,
                &mut point.residuals,
            ) {
                Ok(s) => {
                    std::mem::swap(&mut point.committed, &mut point.trial);
                    point.eps = s.eps;
                    point.sigma = s.sigma;
                    iterations += s.iterations;
                }
                Err(best) => {
                    failed = Some(best);
                    break;
                }
            }
        }
        let Some(residual) = failed else {
            return Ok(Converged {
                iterations,
                substeps,
            });
        };
        point.committed.clone_from(&point.step_start);
        (point.eps, point.sigma) = (eps0, sigma0);
        if cuts == options.max_cuts {
            return Err(Failed { residual, substeps });
        }
        // At most Options::MAX_CUTS (checked): no overflow.
        cuts += 1;
        substeps = substeps.saturating_mul(2);
    }
}

/// The per-step observer of [`drive`]: called with each converged step's
/// record and the per-direction state the step ends in.
pub type Observer<'a, const D: usize, const M: usize> = &'a mut dyn FnMut(&Record<M>, &State<D>);

/// The per-step sink of [`stream`]: called with each converged step's record
/// and the per-direction state the step ends in; [`ControlFlow::Break`] stops
/// the run (with [`DriveError::Stopped`]).
pub type Sink<'a, const D: usize, const M: usize> =
    &'a mut dyn FnMut(&Record<M>, &State<D>) -> ControlFlow<()>;

/// Runs `path` on `model` from the virgin state, handing each converged step
/// to `sink` as it converges instead of keeping it: memory stays bounded
/// whatever the number of steps (`mohr drive` streams its CSV this way).
/// Returns the [`History`] of the final per-direction state without its
/// records (they went to `sink`). [`drive`] is this with a sink that keeps
/// the records; the steps are bit for bit the same.
///
/// # Errors
/// As [`drive`], and [`DriveError::Stopped`] when `sink` breaks.
pub fn stream<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
    options: &Options,
    sink: Sink<'_, D, M>,
) -> Result<History<D, M>, DriveError>
where
    Dim<D>: MandelDim<M>,
{
    options.check()?;
    let segments = path.resolve::<D, M>()?;
    let scale = path_scale(&segments, least_stiffness(model));
    let mut history = History::empty(model, &path.name);
    let mut point = Point {
        committed: model.initial_state(),
        trial: model.initial_state(),
        step_start: model.initial_state(),
        eps: MandelVector::<M>::zeros(),
        sigma: MandelVector::<M>::zeros(),
        residuals: Vec::with_capacity(options.max_iterations + 1),
    };
    let mut step = 0;
    for (si, seg) in segments.iter().enumerate() {
        let start = controlled(seg, &point.eps, &point.sigma);
        // Predictor for the free components: the previous step's strain
        // increment within the segment (none at its start, where the
        // loading may turn).
        let mut increment = MandelVector::<M>::zeros();
        for k in 1..=seg.steps {
            step += 1;
            let target = start + (seg.target - start) * (k as f64 / seg.steps as f64);
            let eps0 = point.eps;
            match step_with_cuts(model, &mut point, seg, &target, &increment, scale, options) {
                Ok(Converged {
                    iterations,
                    substeps,
                }) => {
                    increment = point.eps - eps0;
                    let (sliding, open) = point.committed.fractions();
                    let record = Record {
                        step,
                        segment: si + 1,
                        strain: point.eps,
                        stress: point.sigma,
                        iterations,
                        substeps,
                        residuals: point.residuals.clone(),
                        sliding,
                        open,
                    };
                    history.set_final_state(&point.committed);
                    if sink(&record, &point.committed).is_break() {
                        return Err(DriveError::Stopped { step });
                    }
                }
                Err(Failed { residual, substeps }) => {
                    return Err(DriveError::Diverged {
                        step,
                        segment: si + 1,
                        residual,
                        substeps,
                        iterations: options.max_iterations,
                    });
                }
            }
        }
    }
    Ok(history)
}

/// How far, relative to $\max(|y|, |y_0|)$, a strain-controlled tensor
/// component can be from its target $y$ at the end of its segment (started
/// at $y_0$): $3\,\epsilon_{\text{mach}}$. The step's target is
/// $\mathrm{fl}(y_0 + \mathrm{fl}(y - y_0))$ in Mandel components, within
/// $u(|y_0| + 2|y|)$ of $y$ ($u = \epsilon_{\text{mach}}/2$, the unit
/// roundoff), and the $\sqrt2$ of the shear components, on the way in and
/// the way out, adds $2u|y|$: at most $5u\max(|y|, |y_0|)$ in all, so $6u$
/// leaves a margin. The diagonal components have no scaling; a path's first
/// segment ($y_0 = 0$) meets its targets exactly in Mandel components.
pub const STRAIN_ROUNDING: f64 = 3.0 * f64::EPSILON;

/// Runs `path` on `model` from the virgin state and returns its [`History`]:
/// the one entry point of the driver (`mohr drive`, the §4.3 study, the
/// report; [`stream`] is the same run without keeping the records). `observer`, if given, is called after each converged step with
/// its record and the per-direction state it ends in, e.g. to advance a
/// progress bar over [`LoadPath::steps`] or, with [`History::push`], to keep
/// the steps done before a failure.
///
/// # Contract
/// `Ok` means every step converged: each strain-controlled component equals
/// its target (to the rounding of the linear interpolation and of the Mandel
/// scaling, [`STRAIN_ROUNDING`]), and each stress-controlled one is met to
/// [`Options::tolerance`] × [`stress_scale`], a scale fixed by the material
/// and the path (so a state that runs away from stresses it cannot carry is
/// never accepted). Anything else is an `Err`; no partial `Ok`.
///
/// # Errors
/// [`DriveError::Options`] for options out of range and [`DriveError::Path`]
/// for an invalid path (nothing is run); [`DriveError::Diverged`] naming the
/// step that could not be solved even after cutting it — among others when
/// the material cannot carry the prescribed stresses there, e.g. a mean
/// tension on a cohesionless material — (the observer has seen every step
/// before it).
pub fn drive<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
    options: &Options,
    mut observer: Option<Observer<'_, D, M>>,
) -> Result<History<D, M>, DriveError>
where
    Dim<D>: MandelDim<M>,
{
    let mut records = Vec::new();
    let mut history = stream(model, path, options, &mut |record, state| {
        if let Some(observe) = observer.as_deref_mut() {
            observe(record, state);
        }
        records.push(record.clone());
        ControlFlow::Continue(())
    })?;
    history.records = records;
    Ok(history)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The LU of a dynamic matrix, as the driver solved before [`solve`].
    fn dynamic<const M: usize>(j: &MandelMatrix<M>, b: &MandelVector<M>) -> Option<Vec<f64>> {
        DMatrix::from_column_slice(M, M, j.as_slice())
            .lu()
            .solve(&DVector::from_column_slice(b.as_slice()))
            .map(|x| x.as_slice().to_vec())
    }

    fn same_bits<const M: usize>(seed: u64) {
        let mut state = seed;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for case in 0..500 {
            let mut j = MandelMatrix::<M>::from_fn(|_, _| next() * 1e4);
            let b = MandelVector::<M>::from_fn(|_, _| next());
            match case % 5 {
                // the Newton matrix: unit rows for strain-controlled components
                1 => {
                    j.row_mut(case % M).fill(0.0);
                    j[(case % M, case % M)] = 1.0;
                }
                // a zero column: singular
                2 => j.column_mut(case % M).fill(0.0),
                // ties in the pivot search
                3 => j.column_mut(0).fill(0.5),
                _ => {}
            }
            let ours = solve(&j, &b).map(|x| x.as_slice().to_vec());
            let theirs = dynamic(&j, &b);
            let bits = |v: &Option<Vec<f64>>| {
                v.as_ref()
                    .map(|x| x.iter().map(|y| y.to_bits()).collect::<Vec<_>>())
            };
            assert_eq!(bits(&ours), bits(&theirs), "M = {M}, case {case}: {j}");
        }
    }

    #[test]
    fn stack_lu_solves_bit_for_bit_as_the_dynamic_one() {
        same_bits::<3>(1);
        same_bits::<6>(2);
    }
}
