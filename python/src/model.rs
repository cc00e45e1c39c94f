//! `mohr.Model`: the homogenized elasto-plastic microplane model (eqs. 59–68)
//! in $D = 2$ or $3$, its sizes and the layout of its state in NumPy.
//!
//! **State layout.** The state of one material point is what the next step
//! reads ([`mohr_core::plasticity::Committed`]): a row of
//! `nstate = ndir·(2 + D)` floats, one contiguous block per variable,
//! `[pl_n × ndir][pl_t × ndir·D][gamma × ndir]`, i.e. $e^{pl}_N$,
//! $\mathbf e^{pl}_T$ (direction-major: the $D$ floats of direction 0, then
//! direction 1, …) and $\gamma$ (the plastic normal and tangential strains,
//! eqs. 48, 59, and the accumulated plastic multiplier), as a UMAT's
//! `STATEV` holds them. A state of `n` points is an `(n, nstate)`
//! C-contiguous float64 array; `Model.state_field` returns a NumPy view of
//! one variable. The branch of each direction's last step (0 elastic, 1
//! sliding, 2 open) is an output of a step, not state: `Model.update_into`
//! writes it into an optional `branch` array `(n, ndir)`; the increment
//! $\Delta\gamma$ is `gamma` out minus `gamma` in. (Rows of 8 floats per
//! direction, 7 in 2-D, that also held $\Delta\gamma$, the opening and the branch made
//! the update read and write 60 % more memory in 3-D, 75 % in 2-D, for
//! nothing it needs.)

use crate::errors;
use crate::rules::find;
use mohr::cli::card::CardError;
use mohr::cli::drive::card_model;
use mohr::cli::rules::AnyRule;
use mohr_core::Material;
use mohr_core::plasticity::{Branch, Committed, Flow, Model, State, all_finite};
use mohr_core::tensor::mandel::{Dim, MandelDim};
use mohr_core::tensor::notation::Notation;
use mohr_quadrature::Rule;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// Rule of a 3-D model when none is given (the CLI's `mohr drive` default):
/// the paper's 42 points (21 directions) of Bažant & Oh.
pub const DEFAULT_RULE: &str = "bazant-oh:21";
/// Rule of a 2-D model when none is given (the CLI's default in 2-D).
pub const DEFAULT_RULE_2D: &str = "circle:32";

/// A model in 2-D (3 Mandel components) or 3-D (6).
pub enum AnyModel {
    /// $D = 2$, plane strain.
    Two(Box<Model<2, 3>>),
    /// $D = 3$.
    Three(Box<Model<3, 6>>),
}

/// Floats of state per direction in $D$ dimensions: $e^{pl}_N$, $\mathbf e^{pl}_T$,
/// $\gamma$.
pub const fn stride(d: usize) -> usize {
    2 + d
}

/// The variables of the state in the order of their blocks in a row, each
/// with its floats per direction (1, or $D$ for `pl_t`).
pub const FIELDS: [&str; 3] = ["pl_n", "pl_t", "gamma"];

/// The block of variable `name` in a row of `ndir` directions in $D$
/// dimensions: its first column and its floats per direction; `None` for
/// a name not in [`FIELDS`].
pub fn field(name: &str, ndir: usize, d: usize) -> Option<(usize, usize)> {
    let k = FIELDS.iter().position(|f| *f == name)?;
    let width = if k == 1 { d } else { 1 };
    let start = match k {
        0 => 0,
        1 => ndir,
        _ => ndir * (d + 1),
    };
    Some((start, width))
}

/// The branch code written into `update_into`'s `branch` (0 elastic, 1 sliding, 2 open).
pub fn branch_code(b: Branch) -> f64 {
    match b {
        Branch::Elastic => 0.0,
        Branch::Sliding => 1.0,
        Branch::Open => 2.0,
    }
}

/// Writes the committed variables of `state` into one row of the layout
/// of the [module docs](self): three slice copies.
pub fn store<const D: usize>(state: &State<D>, row: &mut [f64]) {
    let n = state.len();
    let (pn, rest) = row.split_at_mut(n);
    let (pt, g) = rest.split_at_mut(n * D);
    let committed = state.committed();
    pn.copy_from_slice(committed.pl_n());
    pt.copy_from_slice(committed.pl_t());
    g.copy_from_slice(committed.gamma());
}

/// What is wrong with a stored state: the offending column and value.
pub struct BadState {
    /// Column in the row.
    pub column: usize,
    /// Its value.
    pub value: f64,
    /// Which variable it is.
    pub what: &'static str,
}

/// Checks one row in the layout of the [module docs](self): every float
/// finite (one branch-free pass; the column only on failure).
pub fn check(row: &[f64]) -> Result<(), BadState> {
    if all_finite(row) {
        return Ok(());
    }
    let column = row.iter().position(|x| !x.is_finite()).unwrap_or(0);
    Err(BadState {
        column,
        value: row[column],
        what: "a variable that must be finite",
    })
}

/// The committed variables of one row of `n` directions, borrowed: what
/// the update reads ([`Committed`]).
pub fn committed<const D: usize>(row: &[f64], n: usize) -> Committed<'_, D> {
    let (pl_n, rest) = row.split_at(n);
    let (pl_t, gamma) = rest.split_at(n * D);
    Committed::new(pl_n, pl_t, gamma).expect("a row of n (2 + D) floats")
}

/// Reads one row of the layout of the [module docs](self) into `state`
/// (its other variables left as they are), refusing what [`check`] refuses.
pub fn load<const D: usize>(row: &[f64], state: &mut State<D>) -> Result<(), BadState> {
    check(row)?;
    let n = state.len();
    let (pn, rest) = row.split_at(n);
    let (pt, g) = rest.split_at(n * D);
    state.pl_n.copy_from_slice(pn);
    for (t, v) in state.pl_t.iter_mut().zip(pt.chunks_exact(D)) {
        t.as_mut_slice().copy_from_slice(v);
    }
    state.gamma.copy_from_slice(g);
    Ok(())
}

/// The notation of a name: `"mandel"`, `"abaqus"` or `"kratos"`.
pub fn notation(name: &str) -> PyResult<Notation> {
    match name {
        "mandel" => Ok(Notation::Mandel),
        "abaqus" => Ok(Notation::Abaqus),
        "kratos" => Ok(Notation::Kratos),
        _ => Err(errors::value(format!(
            "notation = {name:?}: give \"mandel\" (11, 22, 33, 23, 13, 12, √2 on shears), \"abaqus\" (11, 22, 33, 12, 13, 23, engineering shears) or \"kratos\" (11, 22, 33, 12, 23, 13)"
        ))),
    }
}

/// The flow rule of a name, with serde's message for the `[material]` table.
fn flow(name: &str) -> PyResult<Flow> {
    match name {
        "non-associated" => Ok(Flow::NonAssociated),
        "associated" => Ok(Flow::Associated),
        _ => Err(errors::value(format!(
            "material.flow: unknown variant `{name}`, expected `associated` or `non-associated`"
        ))),
    }
}

/// The isotropic model of `material` on `rule` (one direction of each
/// antipodal pair), as `mohr drive` builds it.
fn on_rule<const D: usize, const M: usize>(
    rule: &Rule<D>,
    material: &Material,
) -> PyResult<Model<D, M>>
where
    Dim<D>: MandelDim<M>,
{
    let law = material
        .law_in::<D>()
        .map_err(|e| errors::value(format!("material.{}: {e}", e.field())))?;
    let points = rule.directions().unwrap_or(rule);
    Model::microplane_on_rule(points, law)
        .map_err(|e| errors::value(format!("rule {}: {e}", rule.meta().name)))
}

/// An elasto-plastic microplane model (eqs. 59–68) of one material in
/// $D = 2$ (plane strain, 3 components) or $D = 3$ (6 components).
///
/// The state of `n` points is an `(n, nstate)` float64 array, one block of
/// columns per variable: `[pl_n × ndir][pl_t × ndir·D][gamma × ndir]`;
/// `state_field` gives a view of one.
#[pyclass(module = "mohr._mohr", name = "Model", frozen)]
pub struct PyModel {
    /// The model.
    pub inner: AnyModel,
    /// The scratch `update_into` computes into before copying into the
    /// caller's arrays, kept between calls (the largest call's size) so
    /// that a call does not pay the page faults of a fresh allocation;
    /// a call that finds it in use by another thread allocates its own.
    pub scratch: std::sync::Mutex<Vec<f64>>,
}

impl PyModel {
    /// The model `inner` with an empty scratch.
    fn new(inner: AnyModel) -> Self {
        Self {
            inner,
            scratch: std::sync::Mutex::new(Vec::new()),
        }
    }

    /// Number of directions.
    pub fn ndir(&self) -> usize {
        match &self.inner {
            AnyModel::Two(m) => m.len(),
            AnyModel::Three(m) => m.len(),
        }
    }

    /// The dimension $D$.
    pub fn dim(&self) -> usize {
        match &self.inner {
            AnyModel::Two(_) => 2,
            AnyModel::Three(_) => 3,
        }
    }

    /// Components of a strain or stress: 3 in 2-D, 6 in 3-D.
    pub fn ntens(&self) -> usize {
        match &self.inner {
            AnyModel::Two(_) => 3,
            AnyModel::Three(_) => 6,
        }
    }

    /// Floats of state per point.
    pub fn nstate(&self) -> usize {
        self.ndir() * stride(self.dim())
    }
}

/// One row of the virgin state of `model`.
fn virgin<const D: usize, const M: usize>(model: &Model<D, M>) -> Vec<f64>
where
    Dim<D>: MandelDim<M>,
{
    let mut row = vec![0.0; model.len() * stride(D)];
    store(&model.initial_state(), &mut row);
    row
}

#[pymethods]
impl PyModel {
    /// The isotropic model of Young's modulus `E`, Poisson's ratio `nu`
    /// ($-1 < \nu < 1/4$, eq. 44), friction angle `phi` in degrees (eq. 61),
    /// yield stress `Y` $\ge 0$, flow rule `"non-associated"` or
    /// `"associated"` (eq. 63) and hardening modulus `H` $> -C_T$, on the
    /// rule `rule` (default `"bazant-oh:21"` in 3-D, `"circle:32"` in 2-D, as
    /// `mohr drive`).
    #[staticmethod]
    #[pyo3(signature = (*, dim, E, nu, phi, Y = 0.0, flow = "non-associated", H = 0.0, rule = None))]
    #[allow(non_snake_case, clippy::too_many_arguments)]
    fn isotropic(
        dim: usize,
        E: f64,
        nu: f64,
        phi: f64,
        Y: f64,
        flow: &str,
        H: f64,
        rule: Option<&str>,
    ) -> PyResult<Self> {
        let material = Material::new(E, nu, phi)
            .with_yield(Y)
            .with_flow(self::flow(flow)?)
            .with_hardening(H);
        let name = match (rule, dim) {
            (Some(r), _) => r,
            (None, 2) => DEFAULT_RULE_2D,
            (None, _) => DEFAULT_RULE,
        };
        let inner = match (dim, find(name)?) {
            (2, AnyRule::Circle(r)) => AnyModel::Two(Box::new(on_rule(&r, &material)?)),
            (3, AnyRule::Sphere(r)) => AnyModel::Three(Box::new(on_rule(&r, &material)?)),
            (2, AnyRule::Sphere(_)) => {
                return Err(errors::value(format!(
                    "dim = 2, but rule {name} is a rule on the sphere (3-D); give a rule on the circle for 2-D, e.g. {DEFAULT_RULE_2D} (`mohr rules list`), or change `dim`"
                )));
            }
            (3, AnyRule::Circle(_)) => {
                return Err(errors::value(format!(
                    "dim = 3, but rule {name} is a rule on the circle (2-D); give a rule on the sphere for 3-D, e.g. {DEFAULT_RULE} or lebedev:59 (`mohr rules list`), or change `dim`"
                )));
            }
            _ => {
                return Err(errors::value(format!(
                    "dim = {dim}: give 2 (plane strain, a rule on the circle) or 3 (a rule on the sphere)"
                )));
            }
        };
        Ok(Self::new(inner))
    }

    /// The anisotropic model of a material card written by `mohr calibrate`
    /// (TOML: `dim` and one `[[direction]]` table per rule point with `n`,
    /// `w`, `c_n`, `c_t`): eq. 47 with the card's $C_N(\mathbf n_c)$,
    /// $C_T(\mathbf n_c)$, and the friction angle `phi` (degrees), yield
    /// stress `Y`, flow rule and hardening `H` of a path file's `[material]`
    /// table naming the card, as `mohr drive` builds it.
    #[staticmethod]
    #[pyo3(signature = (path, *, phi, Y = 0.0, flow = "non-associated", H = 0.0))]
    #[allow(non_snake_case)]
    fn from_card(path: std::path::PathBuf, phi: f64, Y: f64, flow: &str, H: f64) -> PyResult<Self> {
        let flow = self::flow(flow)?;
        let card = mohr::cli::card::read(&path).map_err(|e| match e {
            CardError::Read { .. } => errors::os(e.to_string()),
            _ => errors::value(e.to_string()),
        })?;
        let usage = |f: mohr::cli::Failure| errors::value(f.message);
        let inner = match card_model::<2, 3>(&path, &card, phi, Y, flow, H) {
            Some(m) => AnyModel::Two(Box::new(m.map_err(usage)?)),
            None => match card_model::<3, 6>(&path, &card, phi, Y, flow, H) {
                Some(m) => AnyModel::Three(Box::new(m.map_err(usage)?)),
                None => {
                    return Err(errors::value(format!(
                        "card {}: dim = {}; give dim = 2 or dim = 3",
                        path.display(),
                        card.dim
                    )));
                }
            },
        };
        Ok(Self::new(inner))
    }

    /// The dimension $D$ (2 or 3).
    #[getter(dim)]
    fn py_dim(&self) -> usize {
        self.dim()
    }

    /// Components of a strain or stress: 3 in 2-D, 6 in 3-D.
    #[getter(ntens)]
    fn py_ntens(&self) -> usize {
        self.ntens()
    }

    /// Number of directions $c$ of the model.
    #[getter(ndir)]
    fn py_ndir(&self) -> usize {
        self.ndir()
    }

    /// Floats of state per point, `ndir·(2 + dim)`.
    #[getter(nstate)]
    fn py_nstate(&self) -> usize {
        self.nstate()
    }

    /// A NumPy view (no copy; writing it writes `state`) of the variable
    /// `name` of a state `(n, nstate)`: `"pl_n"`, `"gamma"` as `(n, ndir)`,
    /// `"pl_t"` as `(n, ndir, dim)`,
    /// so that scripts do not hard-code the layout of the [module docs](self).
    fn state_field<'py>(
        &self,
        state: &Bound<'py, PyAny>,
        name: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (ndir, d, ns) = (self.ndir(), self.dim(), self.nstate());
        let n = state
            .cast::<numpy::PyUntypedArray>()
            .ok()
            .filter(|a| a.ndim() == 2)
            .map_or(0, |a| a.shape()[0]);
        let state = crate::arrays::checked(
            "state",
            state,
            &[n, ns],
            &format!("(n, nstate) = (n, {ns})"),
        )?;
        let (start, width) = field(name, ndir, d).ok_or_else(|| {
            errors::value(format!(
                "state_field: name = {name:?}; give one of {}",
                FIELDS.join(", ")
            ))
        })?;
        let py = state.py();
        let columns = pyo3::types::PySlice::new(
            py,
            isize::try_from(start).unwrap_or(isize::MAX),
            isize::try_from(start + ndir * width).unwrap_or(isize::MAX),
            1,
        );
        let block = state.get_item((pyo3::types::PySlice::full(py), columns))?;
        if width == 1 {
            Ok(block)
        } else {
            block.call_method1("reshape", (n, ndir, width))
        }
    }

    /// The virgin state of `n` points: an `(n, nstate)` float64 array of
    /// zeros (no plastic strain, $\gamma = 0$).
    fn initial_state<'py>(&self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let row = match &self.inner {
            AnyModel::Two(m) => virgin(m),
            AnyModel::Three(m) => virgin(m),
        };
        let nstate = row.len();
        let all: Vec<f64> = std::iter::repeat_n(row, n).flatten().collect();
        PyArray1::from_vec(py, all).reshape([n, nstate])
    }

    /// The elastic tangent (eqs. 16, 47) as an `(ntens, ntens)` array in
    /// `notation` (`"mandel"`, `"abaqus"` or `"kratos"`), row = stress
    /// component, column = strain component.
    #[pyo3(signature = (notation = "mandel"))]
    fn elastic_tangent<'py>(
        &self,
        py: Python<'py>,
        notation: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self::notation(notation)?;
        let (flat, m): (Vec<f64>, usize) = match &self.inner {
            AnyModel::Two(model) => (
                n.tangent_from_mandel::<2, 3>(model.elastic_tangent())
                    .iter()
                    .flatten()
                    .copied()
                    .collect(),
                3,
            ),
            AnyModel::Three(model) => (
                n.tangent_from_mandel::<3, 6>(model.elastic_tangent())
                    .iter()
                    .flatten()
                    .copied()
                    .collect(),
                6,
            ),
        };
        PyArray1::from_vec(py, flat).reshape([m, m])
    }

    fn __repr__(&self) -> String {
        format!(
            "mohr.Model(dim={}, ndir={}, nstate={})",
            self.dim(),
            self.ndir(),
            self.nstate()
        )
    }
}
