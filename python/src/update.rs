//! The batch material update on NumPy arrays: `Model.update_into` (into the
//! caller's arrays, nothing written on error), `Model.update` (allocating)
//! and `mohr._native_benchmark` (the same update on Rust-owned data, timed
//! in the same process, for `python/bench/throughput.py`).
//!
//! Each point $i$ goes from its committed state `state_in[i]`, read in place
//! from the row, to the total strain `strain[i]` by
//! [`Model::try_stress_tangent_from`] (or [`Model::try_stress_from`] without
//! the tangent): the stress of eqs. 57, 67 and the algorithmic tangent, bit
//! for bit those of the unchecked update, or an error for a strain, stress,
//! state or tangent that is not finite. The points run in parallel (rayon)
//! with the GIL released.

use crate::arrays::{checked, data, data_mut, read, write};
use crate::errors;
use crate::model::{
    AnyModel, PyModel, branch_code, check, committed, load, notation, store, stride,
};
use mohr_core::plasticity::{Model, State};
use mohr_core::tensor::mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
use mohr_core::tensor::notation::Notation;
use numpy::{
    PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::time::Instant;

/// The caller's (or freshly allocated) output rows of `n` points.
pub struct Outputs<'a> {
    /// `(n, nstate)`.
    pub state: &'a mut [f64],
    /// `(n, ntens)`.
    pub stress: &'a mut [f64],
    /// `(n, ntens, ntens)`, or none when the tangent is not wanted.
    pub tangent: Option<&'a mut [f64]>,
    /// `(n, ndir)` branch codes of the step, or none when not wanted.
    pub branch: Option<&'a mut [f64]>,
    /// Whether [`within_bound`] held for every input of the call, so that
    /// the rows need no check of their own ([`point`]).
    pub proven: bool,
}

/// The number of points and read-only views of the checked `strain` and
/// `state_in` arrays.
type Inputs<'py> = (
    usize,
    PyReadonlyArrayDyn<'py, f64>,
    PyReadonlyArrayDyn<'py, f64>,
);

/// What `Model.update` returns: `(stress, tangent, state_out)`.
type Updated<'py> = (
    Bound<'py, PyArrayDyn<f64>>,
    Option<Bound<'py, PyArrayDyn<f64>>>,
    Bound<'py, PyArrayDyn<f64>>,
);

/// Per-thread scratch: the new state of one point and its tangent.
type Scratch<const D: usize, const M: usize> = (State<D>, MandelMatrix<M>);

/// The update of point `i`: strain row `e` (in `notation`), state row
/// `from`; writes the rows `to`, `sigma` and, if given, `c` and the branch
/// codes `br` ([`branch_code`]). An error is `(i, message)`.
///
/// The committed variables are read in place from the row
/// ([`mohr_core::plasticity::Committed`]) and the checked update runs
/// ([`Model::try_stress_tangent_from`], [`Model::try_stress_from`]). With
/// `proven` ([`within_bound`] held for the whole call: every input finite,
/// no step can overflow) the row is not checked again ([`check`]).
#[allow(clippy::too_many_arguments)]
fn point<const D: usize, const M: usize>(
    model: &Model<D, M>,
    notation: Notation,
    i: usize,
    e: &[f64],
    from: &[f64],
    scratch: &mut Scratch<D, M>,
    proven: bool,
    to: &mut [f64],
    sigma: &mut [f64],
    c: Option<&mut [f64]>,
    br: Option<&mut [f64]>,
) -> Result<(), (usize, String)>
where
    Dim<D>: MandelDim<M>,
{
    let (new, tangent) = scratch;
    // Mandel is mohr's own storage: the notation's identity, bit for bit
    // (tensor::notation), copied without the index tables on this hot path.
    let mandel = notation == Notation::Mandel;
    let eps = if mandel {
        MandelVector::<M>::from_column_slice(e)
    } else {
        let mut given = [0.0; M];
        given.copy_from_slice(e);
        notation.strain_to_mandel::<D, M>(&given)
    };
    let n = model.len();
    if !proven {
        check(from).map_err(|b| {
            (
                i,
                format!(
                    "state_in[{i}, {}] = {} is not {}; give a state from Model.initial_state or a previous update",
                    b.column, b.value, b.what
                ),
            )
        })?;
    }
    let from = committed::<D>(from, n);
    // Checked on every path, the proven one too: the bound is a proof on
    // paper, and exit 0 must mean finite numbers. Within the bound a refusal
    // is a defect of the bound, reported as such (the outputs may then be
    // partly written, which the bound exists to prevent).
    let refused = |err| {
        let why = if proven {
            "; this call was within the bound of within_bound, which should have excluded it: \
             outputs may be partly written; please report it"
        } else {
            ""
        };
        (i, format!("strain[{i}]: {err}{why}"))
    };
    let s = match c {
        Some(c) => {
            let s = model
                .try_stress_tangent_from(from, &eps, new, tangent)
                .map_err(refused)?;
            if mandel {
                // Row-major, straight from the column-major storage (no
                // transposed temporary): row a of `c` is entry a of every column.
                for (b, column) in tangent.as_slice().chunks_exact(M).enumerate() {
                    for (a, x) in column.iter().enumerate() {
                        c[a * M + b] = *x;
                    }
                }
            } else {
                for (row, out) in notation
                    .tangent_from_mandel::<D, M>(tangent)
                    .iter()
                    .zip(c.chunks_exact_mut(M))
                {
                    out.copy_from_slice(row);
                }
            }
            s
        }
        None => model.try_stress_from(from, &eps, new).map_err(refused)?,
    };
    if mandel {
        sigma.copy_from_slice(s.as_slice());
    } else {
        sigma.copy_from_slice(&notation.stress_from_mandel::<D, M>(&s));
    }
    store(new, to);
    if let Some(br) = br {
        for (out, b) in br.iter_mut().zip(&new.branch) {
            *out = branch_code(*b);
        }
    }
    Ok(())
}

/// How many rows ahead of the point being updated [`read_ahead`] reads.
const AHEAD: usize = 4;

/// One float of every cache line of row `i + AHEAD` of `state_in` (if there
/// is one), read now so that the row is on its way from memory while point
/// `i` is updated (measured with rows of 1344 bytes, before the state held
/// only what the update reads: `python/bench/throughput.py` wall ratio to
/// native 0.87–0.90 without, 0.90–0.91 with, alternated; not re-measured
/// on the rows of 5 floats per direction). A plain load
/// (`black_box` keeps it), no `unsafe` prefetch intrinsic.
#[inline(always)]
fn read_ahead(state_in: &[f64], nstate: usize, i: usize) {
    let start = (i + AHEAD) * nstate;
    if let Some(row) = state_in.get(start..start + nstate) {
        std::hint::black_box(row.iter().step_by(8).fold(0.0, |t, x| t + x));
    }
}

/// The update of every point into `out`, in parallel; the error of the
/// lowest point that failed (the rows of other points may be written).
pub fn run<const D: usize, const M: usize>(
    model: &Model<D, M>,
    notation: Notation,
    strain: &[f64],
    state_in: &[f64],
    out: Outputs<'_>,
) -> Result<(), String>
where
    Dim<D>: MandelDim<M>,
{
    let n = strain.len() / M;
    let (ndir, proven) = (model.len(), out.proven);
    let first = rows_of(
        model,
        notation,
        proven,
        strain,
        state_in,
        out.state,
        out.stress,
        per_point(out.tangent, M * M, n),
        per_point(out.branch, ndir, n),
    );
    first.map_or(Ok(()), |(_, message)| Err(message))
}

/// The rows of `width` floats of `x`, one per point, or `None` for each of
/// the `n` points (an indexed iterator either way).
fn per_point(
    x: Option<&mut [f64]>,
    width: usize,
    n: usize,
) -> impl IndexedParallelIterator<Item = Option<&mut [f64]>> {
    match x {
        Some(x) => rayon::iter::Either::Left(x.par_chunks_mut(width).map(Some)),
        None => rayon::iter::Either::Right((0..n).into_par_iter().map(|_| None)),
    }
}

/// [`run`] over the rows, the tangent and branch rows given per point (or
/// none): the error of the lowest point that failed.
#[allow(clippy::too_many_arguments)]
fn rows_of<'a, const D: usize, const M: usize>(
    model: &Model<D, M>,
    notation: Notation,
    proven: bool,
    strain: &[f64],
    state_in: &[f64],
    state: &mut [f64],
    stress: &mut [f64],
    tangent: impl IndexedParallelIterator<Item = Option<&'a mut [f64]>>,
    branch: impl IndexedParallelIterator<Item = Option<&'a mut [f64]>>,
) -> Option<(usize, String)>
where
    Dim<D>: MandelDim<M>,
{
    let nstate = model.len() * stride(D);
    let init = || -> Scratch<D, M> { (State::new(model.len()), MandelMatrix::<M>::zeros()) };
    strain
        .par_chunks(M)
        .zip(state_in.par_chunks(nstate))
        .zip(state.par_chunks_mut(nstate))
        .zip(stress.par_chunks_mut(M))
        .zip(tangent)
        .zip(branch)
        .enumerate()
        .map_init(init, |scr, (i, (((((e, f), to), s), c), br))| {
            read_ahead(state_in, nstate, i);
            point(model, notation, i, e, f, scr, proven, to, s, c, br)
        })
        .filter_map(Result::err)
        .min_by_key(|e| e.0)
}

/// The scale $\Lambda \ge 1$ of `model`: the largest of 1, of every constant
/// of every direction's law that the update multiplies by ($k_N$, $k_T$,
/// $\tan\varphi$, $Y_0$, $|H|$, $|\mu_N|$, $h = k_T + \tan\varphi\,k_N\mu_N + H$
/// and $h_0 = h - H$, eqs. 55, 66), of the reciprocals of those it divides by
/// ($1/k_N$, $1/k_T$, $1/\tan\varphi$, $1/h$, $1/h_0$), and of the entries of the
/// elastic tangent (eqs. 16, 47; they bound the weights: $w_c\,k_N/D \le
/// \operatorname{tr}\mathsf C$). Infinite when a divisor is zero (then no call
/// is within [`within_bound`]).
fn scale<const D: usize, const M: usize>(model: &Model<D, M>) -> f64
where
    Dim<D>: MandelDim<M>,
{
    let mut l = 1.0_f64;
    for c in 0..model.len() {
        let law = model.law_of(c);
        let h0 = law.k_t() + law.tan_phi() * law.k_n() * law.mu_n();
        let h = h0 + law.hardening();
        for x in [law.yield_stress(), law.hardening(), law.mu_n()] {
            l = l.max(x.abs());
        }
        for x in [law.k_n(), law.k_t(), law.tan_phi(), h, h0] {
            l = l.max(x.abs()).max(1.0 / x.abs());
        }
    }
    let trace: f64 = (0..M).map(|a| model.elastic_tangent()[(a, a)].abs()).sum();
    model
        .elastic_tangent()
        .iter()
        .fold(l.max(trace * D as f64), |l, x| l.max(x.abs()))
}

/// Whether no step of a call can overflow, so that the outputs may be
/// written directly: every strain and state float is finite (what
/// [`check`] and [`Model::try_stress_tangent_from`] refuse before a step),
/// and with $B = \max(1, \max|\varepsilon|, \max|x|)$ over
/// the strains and the state floats,
/// $$\Lambda^{16}B^2 \le 2^{-40}\,\mathrm{f64::MAX}.$$
///
/// **Why that excludes an overflow** (the only error a step with valid
/// inputs can give, `UpdateError::Overflow`). Every quantity of one
/// direction in one step (eqs. 55–66: its strains $\mathbf n\cdot\boldsymbol\varepsilon$,
/// the trial tractions, $\Phi^{tr}$, $\Delta\gamma = \Phi^{tr}/h$, the apex
/// $\Delta\gamma_a = R/k_T$, $s^a_N = Y/\tan\varphi$, the opening, the new
/// plastic variables, the tangent entries $p, q, r, \beta, \delta$ of
/// `kernel`, each times its weight $w_c \le \Lambda^2$) is a sum of at most
/// $2^9$ terms, each a product of at most 8 of the constants in $\Lambda$ and
/// at most one input float, so its magnitude is at most $2^{9}\Lambda^{8}B$.
/// The only products of two such quantities are squares (the norm $R$ of
/// the tangential trial traction), at most $2^{18}\Lambda^{16}B^2 \le
/// 2^{-22}\,\mathrm{f64::MAX}$; the sums over the directions (eqs. 57, 67)
/// are not squared and add at most a factor `ndir`$\,< 2^{22}$ to quantities
/// below $2^{-11}\sqrt{\mathrm{f64::MAX}}$. Every result is therefore finite,
/// with margins of $2^{22}$ or more for rounding. For E = 30000 this admits
/// inputs up to about $10^{100}$ (`test_errors.py` runs strains of
/// $10^{90}$); calls outside the bound take the scratch path.
fn within_bound(lambda: f64, strain: &[f64], state: &[f64]) -> bool {
    const LIMIT: f64 = f64::MAX / (1_u64 << 40) as f64;
    let l16 = lambda.powi(16);
    if l16.is_nan() || l16 > LIMIT {
        return false;
    }
    // B ≤ √(LIMIT/Λ¹⁶) (≥ 1); a NaN or infinity fails the comparison.
    let max_b = (LIMIT / l16).sqrt();
    // Branch-free folds (vectorized), over blocks of 2¹⁴ floats per task.
    let small = |v: &[f64]| v.iter().fold(true, |ok, x| ok & (x.abs() <= max_b));
    strain.par_chunks(1 << 14).all(small) && state.par_chunks(1 << 14).all(small)
}

/// `dst = src`, in parallel chunks.
fn copy(dst: &mut [f64], src: &[f64]) {
    const CHUNK: usize = 1 << 14;
    dst.par_chunks_mut(CHUNK)
        .zip(src.par_chunks(CHUNK))
        .for_each(|(d, s)| d.copy_from_slice(s));
}

/// The number of rows of `strain`, if it is a 2-D array (else 0: the shape
/// check that follows refuses it).
fn rows(strain: &Bound<'_, PyAny>) -> usize {
    strain
        .cast::<PyUntypedArray>()
        .ok()
        .filter(|a| a.ndim() == 2)
        .map_or(0, |a| a.shape()[0])
}

impl PyModel {
    /// The checked `strain` and `state_in` of `n` points.
    fn inputs<'a, 'py>(
        &self,
        strain: &'a Bound<'py, PyAny>,
        state_in: &'a Bound<'py, PyAny>,
    ) -> PyResult<Inputs<'py>> {
        let (m, ns) = (self.ntens(), self.nstate());
        let n = rows(strain);
        let strain = checked("strain", strain, &[n, m], &format!("(n, ntens) = (n, {m})"))?;
        let state_in = checked(
            "state_in",
            state_in,
            &[n, ns],
            &format!("(n, nstate) = ({n}, {ns}), n from strain"),
        )?;
        Ok((n, read("strain", strain)?, read("state_in", state_in)?))
    }

    /// [`scale`] of the model.
    fn scale(&self) -> f64 {
        match &self.inner {
            AnyModel::Two(model) => scale(model),
            AnyModel::Three(model) => scale(model),
        }
    }

    /// The update on the model's dimension, GIL released.
    fn dispatch(
        &self,
        py: Python<'_>,
        notation: Notation,
        strain: &[f64],
        state_in: &[f64],
        out: Outputs<'_>,
    ) -> Result<(), String> {
        py.detach(|| match &self.inner {
            AnyModel::Two(model) => run(model, notation, strain, state_in, out),
            AnyModel::Three(model) => run(model, notation, strain, state_in, out),
        })
    }
}

#[pymethods]
impl PyModel {
    /// The batch update of `n` points into the caller's arrays: `strain`
    /// `(n, ntens)` total strains in `notation`, from the committed
    /// `state_in` `(n, nstate)` (never written); writes `state_out`
    /// `(n, nstate)`, `stress` `(n, ntens)` and, if given, `tangent`
    /// `(n, ntens, ntens)` (row = stress component) and, if given, `branch`
    /// `(n, ndir)`: the branch of each direction's step (0 elastic, 1
    /// sliding, 2 open). On any error nothing is written: a first pass
    /// checks every strain and state float and bounds their magnitude so that no step can overflow (the
    /// bound of `within_bound`: $\Lambda^{16}B^2 \le 2^{-40}\,$f64::MAX, which
    /// every practical call meets); the points are then updated directly
    /// into the outputs. A call outside the bound (or with an invalid input,
    /// to report its error) is updated into scratch, copied over on success.
    /// `atomic=False` skips the first pass and always writes the outputs
    /// directly; on an error the outputs may then be partly written
    /// (`state_in` never is), which a caller that discards them on an
    /// exception can accept. Either way the committed variables are read
    /// in place from the rows and the checked update runs.
    /// The first pass reads the state once more (84 MB for 10⁵ points × 21
    /// directions): the price of writing nothing on error.
    /// `python/bench/throughput.py` gives the throughput against the native
    /// checked loop (python/README.md).
    #[pyo3(signature = (strain, state_in, state_out, stress, tangent = None, *, branch = None, notation = "mandel", atomic = true))]
    #[allow(clippy::too_many_arguments)]
    fn update_into(
        &self,
        py: Python<'_>,
        strain: &Bound<'_, PyAny>,
        state_in: &Bound<'_, PyAny>,
        state_out: &Bound<'_, PyAny>,
        stress: &Bound<'_, PyAny>,
        tangent: Option<&Bound<'_, PyAny>>,
        branch: Option<&Bound<'_, PyAny>>,
        notation: &str,
        atomic: bool,
    ) -> PyResult<()> {
        let notation = self::notation(notation)?;
        let (m, ns) = (self.ntens(), self.nstate());
        let (n, strain, state_in) = self.inputs(strain, state_in)?;
        let state_out = checked(
            "state_out",
            state_out,
            &[n, ns],
            &format!("(n, nstate) = ({n}, {ns})"),
        )?;
        let stress = checked(
            "stress",
            stress,
            &[n, m],
            &format!("(n, ntens) = ({n}, {m})"),
        )?;
        let tangent = tangent
            .map(|t| {
                let text = format!("(n, ntens, ntens) = ({n}, {m}, {m})");
                checked("tangent", t, &[n, m, m], &text)
            })
            .transpose()?;
        let nd = self.ndir();
        let branch = branch
            .map(|b| checked("branch", b, &[n, nd], &format!("(n, ndir) = ({n}, {nd})")))
            .transpose()?;
        let mut state_out = write("state_out", state_out)?;
        let mut stress = write("stress", stress)?;
        let mut tangent = tangent.map(|t| write("tangent", t)).transpose()?;
        let mut branch = branch.map(|b| write("branch", b)).transpose()?;
        let (state_out, stress) = (data_mut(&mut state_out)?, data_mut(&mut stress)?);
        let tangent = tangent.as_mut().map(data_mut).transpose()?;
        let branch = branch.as_mut().map(data_mut).transpose()?;
        let (strain, state_in) = (data(&strain)?, data(&state_in)?);
        // Direct when nothing can fail once the first row is written
        // (`within_bound`); else into scratch.
        let within = atomic && py.detach(|| within_bound(self.scale(), strain, state_in));
        if within || !atomic {
            let out = Outputs {
                state: state_out,
                stress,
                tangent,
                branch,
                proven: within,
            };
            return self
                .dispatch(py, notation, strain, state_in, out)
                .map_err(errors::value);
        }
        // Outside the bound: into scratch, copied into the caller's arrays
        // only when every point succeeded: nothing is written on error.
        let (ls, lt) = (state_out.len(), stress.len());
        let lc = tangent.as_ref().map_or(0, |t| t.len());
        let lb = branch.as_ref().map_or(0, |b| b.len());
        let mut kept = self.scratch.try_lock().ok();
        let mut own = Vec::new();
        let buffer = match kept.as_deref_mut() {
            Some(v) => v,
            None => &mut own,
        };
        if buffer.len() < ls + lt + lc + lb {
            buffer.resize(ls + lt + lc + lb, 0.0);
        }
        let (s_state, rest) = buffer.split_at_mut(ls);
        let (s_stress, rest) = rest.split_at_mut(lt);
        let (s_tangent, rest) = rest.split_at_mut(lc);
        let s_branch = &mut rest[..lb];
        let out = Outputs {
            state: s_state,
            stress: s_stress,
            tangent: tangent.is_some().then_some(&mut *s_tangent),
            branch: branch.is_some().then_some(&mut *s_branch),
            proven: false,
        };
        self.dispatch(py, notation, strain, state_in, out)
            .map_err(errors::value)?;
        py.detach(|| {
            copy(state_out, s_state);
            copy(stress, s_stress);
            if let Some(t) = tangent {
                copy(t, s_tangent);
            }
            if let Some(b) = branch {
                copy(b, s_branch);
            }
        });
        Ok(())
    }

    /// `update_into` allocating its outputs: returns `(stress, tangent,
    /// state_out)` (`tangent` is `None` when `tangent=False`).
    #[pyo3(signature = (strain, state_in, *, notation = "mandel", tangent = true))]
    fn update<'py>(
        &self,
        py: Python<'py>,
        strain: &Bound<'py, PyAny>,
        state_in: &Bound<'py, PyAny>,
        notation: &str,
        tangent: bool,
    ) -> PyResult<Updated<'py>> {
        let notation = self::notation(notation)?;
        let (m, ns) = (self.ntens(), self.nstate());
        let (n, strain, state_in) = self.inputs(strain, state_in)?;
        let state_out = PyArrayDyn::<f64>::zeros(py, [n, ns].as_slice(), false);
        let stress = PyArrayDyn::<f64>::zeros(py, [n, m].as_slice(), false);
        let tangent = tangent.then(|| PyArrayDyn::<f64>::zeros(py, [n, m, m].as_slice(), false));
        {
            let (mut so, mut s) = (state_out.readwrite(), stress.readwrite());
            let mut t = tangent.as_ref().map(PyArrayMethods::readwrite);
            let out = Outputs {
                state: data_mut(&mut so)?,
                stress: data_mut(&mut s)?,
                tangent: t.as_mut().map(data_mut).transpose()?,
                branch: None,
                proven: false,
            };
            // Fresh arrays: written directly, dropped on error.
            self.dispatch(py, notation, data(&strain)?, data(&state_in)?, out)
                .map_err(errors::value)?;
        }
        Ok((stress, tangent, state_out))
    }
}

/// The CPU seconds all threads of this process have run, from the first
/// field (nanoseconds on a CPU) of `/proc/self/task/*/schedstat` (Linux);
/// NaN where it cannot be read. Robust to other processes on a shared
/// machine, unlike wall time.
pub fn cpu_seconds() -> f64 {
    let Ok(tasks) = std::fs::read_dir("/proc/self/task") else {
        return f64::NAN;
    };
    let ns: u64 = tasks
        .filter_map(Result::ok)
        .filter_map(|t| std::fs::read_to_string(t.path().join("schedstat")).ok())
        .filter_map(|s| {
            s.split_whitespace()
                .next()
                .and_then(|x| x.parse::<u64>().ok())
        })
        .sum();
    ns as f64 * 1e-9
}

/// `(wall, cpu)` seconds of each of `repeat` runs of `f`.
fn times(repeat: usize, mut f: impl FnMut()) -> Vec<(f64, f64)> {
    (0..repeat)
        .map(|_| {
            let (t, c) = (Instant::now(), cpu_seconds());
            f();
            (t.elapsed().as_secs_f64(), cpu_seconds() - c)
        })
        .collect()
}

/// The native batch update on Rust-owned data ([`State`] per point, Mandel
/// strains), timed: the seconds of each of `repeat` runs of
/// [`Model::stress_tangent_batch`] (`checked` false) or of a rayon loop of
/// [`Model::try_stress_tangent`] (`checked` true).
fn native<const D: usize, const M: usize>(
    model: &Model<D, M>,
    strain: &[f64],
    state_in: &[f64],
    repeat: usize,
    checked: bool,
) -> Result<Vec<(f64, f64)>, String>
where
    Dim<D>: MandelDim<M>,
{
    let nstate = model.len() * stride(D);
    let eps: Vec<MandelVector<M>> = strain
        .chunks_exact(M)
        .map(MandelVector::<M>::from_column_slice)
        .collect();
    let from = state_in
        .chunks_exact(nstate)
        .map(|row| {
            let mut s = State::new(model.len());
            load(row, &mut s).map(|()| s)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(|b| {
            format!(
                "state_in column {} = {} is not {}",
                b.column, b.value, b.what
            )
        })?;
    let n = eps.len();
    let mut to = vec![State::new(model.len()); n];
    let mut stress = vec![MandelVector::<M>::zeros(); n];
    let mut tangent = vec![MandelMatrix::<M>::zeros(); n];
    if !checked {
        return Ok(times(repeat, || {
            model.stress_tangent_batch(&from, &eps, &mut to, &mut stress, &mut tangent);
        }));
    }
    let mut failed = false;
    let t = times(repeat, || {
        failed |= (&from, &eps, &mut to, &mut stress, &mut tangent)
            .into_par_iter()
            .map(|(f, e, t, s, c)| model.try_stress_tangent(f, e, t, c).map(|x| *s = x))
            .any(|r| r.is_err());
    });
    if failed {
        return Err("a point of the benchmark failed; give finite strains".to_string());
    }
    Ok(t)
}

/// The native batch update with tangent on Rust-owned data, in this
/// process: `strain` (Mandel) and `state_in` are copied once into mohr's
/// own types ([`State`] per point, [`MandelVector`]), then `repeat` runs of
/// a rayon loop of [`Model::try_stress_tangent`] (`checked`, what
/// `Model.update` calls) or of [`Model::stress_tangent_batch`] (the
/// unchecked update); returns `(wall, cpu)` seconds of each run, the CPU
/// time summed over the process's threads (`mohr._cpu_seconds`).
#[pyfunction]
#[pyo3(name = "_native_benchmark", signature = (model, strain, state_in, repeat = 5, checked = true))]
pub fn native_benchmark(
    py: Python<'_>,
    model: &PyModel,
    strain: &Bound<'_, PyAny>,
    state_in: &Bound<'_, PyAny>,
    repeat: usize,
    checked: bool,
) -> PyResult<Vec<(f64, f64)>> {
    let (_, strain, state_in) = model.inputs(strain, state_in)?;
    let (strain, state_in) = (data(&strain)?, data(&state_in)?);
    py.detach(|| match &model.inner {
        AnyModel::Two(m) => native(m, strain, state_in, repeat, checked),
        AnyModel::Three(m) => native(m, strain, state_in, repeat, checked),
    })
    .map_err(errors::value)
}

/// The CPU seconds all threads of this process have run (Linux
/// `/proc/self/task/*/schedstat`; NaN elsewhere), for timing a call on a
/// shared machine.
#[pyfunction]
#[pyo3(name = "_cpu_seconds")]
pub fn py_cpu_seconds() -> f64 {
    cpu_seconds()
}
