//! Newton's method on the free strain components of one step, with
//! automatic step cutting, and the loop over a path.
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
//! driver stops with [`DriveError::Diverged`], keeping the steps done.

use super::history::{History, Record};
use super::path::{LoadPath, PathError};
use crate::mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
use crate::plasticity::{Branch, Model, State};
use nalgebra::{DMatrix, DVector};
use thiserror::Error;

/// Controls of the Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Convergence when $\lVert\mathbf r\rVert \le$ `tolerance` × stress scale, the scale
    /// being the largest of $\lVert\boldsymbol\sigma\rVert$, the prescribed stresses and
    /// $\max|\mathcal C^{el}|\,\lVert\boldsymbol\varepsilon\rVert$.
    pub tolerance: f64,
    /// Newton iterations allowed per (sub-)step.
    pub max_iterations: usize,
    /// Halvings allowed per step (at most $2^{\text{max\_cuts}}$ sub-steps).
    pub max_cuts: u32,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 25,
            max_cuts: 8,
        }
    }
}

/// Why a path could not be driven to its end.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DriveError {
    /// The path itself is invalid.
    #[error(transparent)]
    Path(#[from] PathError),
    /// Newton's method failed at a step even after cutting it.
    #[error(
        "step {step} (segment {segment}) did not converge: relative residual {residual:e} after cutting it into {substeps} sub-steps of {iterations} Newton iterations each; the material cannot carry the prescribed stresses there (e.g. a stress-controlled component beyond the strength), or raise Options::max_cuts / max_iterations"
    )]
    Diverged {
        /// The failing step (1-based).
        step: usize,
        /// Its segment (1-based).
        segment: usize,
        /// The smallest relative residual reached in the last attempt (may be NaN or ∞).
        residual: f64,
        /// Sub-steps of the last attempt.
        substeps: usize,
        /// Iterations allowed per sub-step.
        iterations: usize,
    },
}

struct Solved<const M: usize> {
    eps: MandelVector<M>,
    sigma: MandelVector<M>,
    iterations: usize,
    residuals: Vec<f64>,
}

/// Newton's method for one (sub-)step from the committed state `from`.
#[allow(clippy::too_many_arguments)]
fn newton<const D: usize, const M: usize>(
    model: &Model<D, M>,
    from: &State<D>,
    to: &mut State<D>,
    guess: &MandelVector<M>,
    stress_controlled: &[bool; M],
    target: &MandelVector<M>,
    options: &Options,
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
    let mut residuals = Vec::new();
    let mut best = f64::INFINITY;
    let mut c = MandelMatrix::<M>::zeros();
    for it in 0..=options.max_iterations {
        let sigma = model.stress_tangent(from, &eps, to, &mut c);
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
        best = best.min(rel);
        if rel <= options.tolerance {
            return Ok(Solved {
                eps,
                sigma,
                iterations: it,
                residuals,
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
        // nalgebra's LU needs a typenum dimension; M is a const generic here,
        // so solve on the dynamic copy (M ≤ 6, outside the material's hot loop).
        let j = DMatrix::from_column_slice(M, M, c.as_slice());
        match j.lu().solve(&DVector::from_column_slice((-r).as_slice())) {
            Some(d) if d.iter().all(|x| x.is_finite()) => {
                eps += MandelVector::<M>::from_column_slice(d.as_slice());
            }
            _ => return Err(best),
        }
    }
    Err(best)
}

/// Runs `path` on `model` from the virgin state, appending one record per
/// converged step to `history` (created by [`History`]'s fields or by [`drive`]);
/// on failure the steps done stay in `history` and the final per-direction
/// state is that of the last converged step.
///
/// # Errors
/// [`DriveError::Path`] for an invalid path (nothing is run),
/// [`DriveError::Diverged`] naming the step that could not be solved.
pub fn drive_into<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
    options: &Options,
    history: &mut History<D, M>,
) -> Result<(), DriveError>
where
    Dim<D>: MandelDim<M>,
{
    drive_observed(model, path, options, history, &mut |_| {})
}

/// [`drive_into`], calling `on_step` with each converged step's record as it
/// is appended (e.g. to advance a progress bar over [`LoadPath::steps`]).
///
/// # Errors
/// As [`drive_into`].
pub fn drive_observed<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
    options: &Options,
    history: &mut History<D, M>,
    on_step: &mut dyn FnMut(&Record<M>),
) -> Result<(), DriveError>
where
    Dim<D>: MandelDim<M>,
{
    let segments = path.resolve::<D, M>()?;
    let mut committed = model.initial_state();
    let mut trial = model.initial_state();
    let mut step_start = model.initial_state();
    let (mut eps, mut sigma) = (MandelVector::<M>::zeros(), MandelVector::<M>::zeros());
    let mut step = 0;
    let finish = |history: &mut History<D, M>, s: &State<D>| {
        history.gamma.clone_from(&s.gamma);
        history.opening.clone_from(&s.opening);
    };
    for (si, seg) in segments.iter().enumerate() {
        let value = |e: &MandelVector<M>, s: &MandelVector<M>| {
            MandelVector::<M>::from_fn(|a, _| if seg.stress_controlled[a] { s[a] } else { e[a] })
        };
        let start = value(&eps, &sigma);
        // Predictor for the free components: the previous step's strain
        // increment within the segment (none at its start, where the
        // loading may turn).
        let mut increment = MandelVector::<M>::zeros();
        for k in 1..=seg.steps {
            step += 1;
            let target = start + (seg.target - start) * (k as f64 / seg.steps as f64);
            step_start.clone_from(&committed);
            let (eps0, sigma0) = (eps, sigma);
            let mut substeps = 1usize;
            let mut cuts = 0;
            let outcome = loop {
                let from_value = value(&eps0, &sigma0);
                let mut iterations = 0;
                let mut result = Ok(Vec::new());
                for j in 1..=substeps {
                    let t = from_value + (target - from_value) * (j as f64 / substeps as f64);
                    let guess = eps + increment / substeps as f64;
                    match newton(
                        model,
                        &committed,
                        &mut trial,
                        &guess,
                        &seg.stress_controlled,
                        &t,
                        options,
                    ) {
                        Ok(s) => {
                            std::mem::swap(&mut committed, &mut trial);
                            eps = s.eps;
                            sigma = s.sigma;
                            iterations += s.iterations;
                            result = Ok(s.residuals);
                        }
                        Err(best) => {
                            result = Err(best);
                            break;
                        }
                    }
                }
                match result {
                    Ok(residuals) => break Ok((iterations, residuals)),
                    Err(_) if cuts < options.max_cuts => {
                        cuts += 1;
                        substeps *= 2;
                        committed.clone_from(&step_start);
                        (eps, sigma) = (eps0, sigma0);
                    }
                    Err(best) => break Err(best),
                }
            };
            match outcome {
                Ok((iterations, residuals)) => {
                    increment = eps - eps0;
                    // Open here means an opening g > 0, not the branch: a plane that
                    // reached the apex exactly (g = 0) counts as neither.
                    let (sliding, _) = committed.fractions();
                    let open = committed.opening.iter().filter(|&&g| g > 0.0).count() as f64
                        / committed.len() as f64;
                    debug_assert!(
                        committed.branch.iter().all(|b| *b != Branch::Open) || open > 0.0
                    );
                    history.records.push(Record {
                        step,
                        segment: si + 1,
                        strain: eps,
                        stress: sigma,
                        iterations,
                        substeps,
                        residuals,
                        sliding,
                        open,
                    });
                    if let Some(record) = history.records.last() {
                        on_step(record);
                    }
                }
                Err(residual) => {
                    committed.clone_from(&step_start);
                    finish(history, &committed);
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
    finish(history, &committed);
    Ok(())
}

/// Runs `path` on `model` and returns its [`History`]: the entry point for
/// the CLI and the report (`mohr drive`).
///
/// # Errors
/// As [`drive_into`]; use that to keep the steps done before a failure.
pub fn drive<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &LoadPath,
    options: &Options,
) -> Result<History<D, M>, DriveError>
where
    Dim<D>: MandelDim<M>,
{
    let mut history = History::empty(model, &path.name);
    drive_into(model, path, options, &mut history)?;
    Ok(history)
}

impl<const D: usize, const M: usize> History<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// An empty history for `model`, to be filled by [`drive_into`].
    pub fn empty(model: &Model<D, M>, name: &str) -> Self {
        Self {
            name: name.to_string(),
            records: Vec::new(),
            directions: model.directions().map(|n| n.into()).collect(),
            gamma: vec![0.0; model.len()],
            opening: vec![0.0; model.len()],
        }
    }
}
