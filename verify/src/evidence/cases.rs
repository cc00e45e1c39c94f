//! The materials and strain paths the checks are run on: those of the
//! paper's §4.3 ($E = 30000$, $\varphi = 30°$) on a few rules, with paths of
//! strains of order $10^{-3}$ chosen to mix elastic, sliding and open
//! directions.

use super::EvidenceError;
use crate::battery::{Contacts, Family, Microplanes, RotationSpec};
use mohr_core::plasticity::{Branch, Flow, Law, Model, Model2, Model3, State};
use mohr_core::{Dim, MandelDim, MandelVector, Material, NormalTangential, Vector};

/// Young's modulus of the cases, N/mm² (§4.3).
pub const YOUNG: f64 = 30000.0;
/// Friction angle of the cases, degrees (§4.3).
pub const FRICTION: f64 = 30.0;
/// Rule of the microplane cases.
pub const RULE: &str = "bazant-oh:21";
/// Rule of the Table 2 cases.
pub const TABLE2_RULE: &str = "bazant-oh:37";
/// Rule of the driver cases: with 61 directions at $\nu = 0.2$ some lie in
/// the narrow sliding band of plane-strain compression with $Y = 0$.
pub const DRIVER_RULE: &str = "icosahedral:61";

/// The microplane moduli $(C_N, C_T)$ of $E$ = [`YOUNG`] and Poisson's ratio `nu` (eq. 44).
///
/// # Errors
/// [`EvidenceError::Material`] outside $-1 \le \nu \le 1/4$.
pub fn moduli(nu: f64) -> Result<NormalTangential, EvidenceError> {
    Ok(Material::new(YOUNG, nu, FRICTION).moduli()?)
}

/// The Drucker–Prager law of the microplane cases at $\nu = 0.2$: cohesion
/// `y`, hardening modulus `h` (eqs. 61–63).
///
/// # Errors
/// [`EvidenceError::Law`] for a parameter out of range.
pub fn law(flow: Flow, y: f64, h: f64) -> Result<Law, EvidenceError> {
    Ok(Material::new(YOUNG, 0.2, FRICTION)
        .with_yield(y)
        .with_flow(flow)
        .with_hardening(h)
        .law()?)
}

/// The `(n, w)` pairs of one of each antipodal pair of the sphere rule `name`.
///
/// # Errors
/// [`EvidenceError::Quadrature`] for an unknown rule.
pub fn points3(name: &str) -> Result<Vec<(Vector<3>, f64)>, EvidenceError> {
    Ok(Microplanes::sphere(name)?.points().to_vec())
}

/// Drucker–Prager microplanes on [`RULE`] with [`law`]`(flow, y, h)`.
///
/// # Errors
/// As [`law`] and [`points3`].
pub fn microplane(flow: Flow, y: f64, h: f64) -> Result<Model3, EvidenceError> {
    Ok(Model::microplane(points3(RULE)?, law(flow, y, h)?)?)
}

/// Contacts of a 2-D assembly on `n` equally spaced directions with unequal
/// branch lengths and multiplicities ([`Contacts::fan`]), Coulomb friction ($Y = 0$).
///
/// # Errors
/// As [`law`].
pub fn assembly2(flow: Flow, n: usize) -> Result<Model2, EvidenceError> {
    let c = Law::coulomb(2.0e5, 6.0e4, FRICTION, flow)?;
    Contacts::fan(n).model(c, &RotationSpec::default())
}

/// The driver's model: microplanes on [`DRIVER_RULE`], $\nu = 0.2$, cohesion `y`.
///
/// # Errors
/// As [`law`] and [`points3`].
pub fn driver_model(flow: Flow, y: f64) -> Result<Model3, EvidenceError> {
    Ok(Model::microplane(
        points3(DRIVER_RULE)?,
        law(flow, y, 0.0)?,
    )?)
}

/// A strain path of four steps: pressure `p` and deviator `dev` (times
/// $10^{-3}$) at the first, then three increments `inc` (times $0.5\cdot10^{-3}$);
/// `dim` normal components carry the pressure.
pub fn path<const M: usize>(
    p: f64,
    dev: [f64; M],
    inc: [f64; M],
    dim: usize,
) -> Vec<MandelVector<M>> {
    let mut e0 = MandelVector::<M>::from(dev) * 1e-3;
    for i in 0..dim {
        e0[i] -= p * 1e-3;
    }
    let d = MandelVector::<M>::from(inc) * 0.5e-3;
    (0..4).map(|k| e0 + d * k as f64).collect()
}

/// A path that mixes elastic, sliding and open directions in $D = 3$.
pub fn mixed_path() -> Vec<MandelVector<6>> {
    path(
        0.3,
        [-1.0, 0.6, 0.1, 0.3, -0.2, 0.5],
        [-0.4, 0.3, 0.0, 0.2, 0.1, -0.3],
        3,
    )
}

/// Compression with shear in $D = 3$: directions slide, none opens.
pub fn compressed_path() -> Vec<MandelVector<6>> {
    path(
        3.0,
        [-1.0, 0.2, 0.1, 2.4, 0.0, 1.3],
        [-0.3, 0.1, 0.0, 1.0, 0.1, 0.5],
        3,
    )
}

/// A path in $D = 2$ on which the contacts of [`assembly2`] slide.
pub fn path2() -> Vec<MandelVector<3>> {
    path(0.5, [-1.0, 0.5, 0.7], [-0.5, 0.2, 0.4], 2)
}

/// Runs `path` from the virgin state; returns the states before and after the last step.
pub fn run<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &[MandelVector<M>],
) -> (State<D>, State<D>)
where
    Dim<D>: MandelDim<M>,
{
    let mut from = model.initial_state();
    let mut to = model.initial_state();
    for (k, eps) in path.iter().enumerate() {
        if k > 0 {
            std::mem::swap(&mut from, &mut to);
        }
        model.stress(&from, eps, &mut to);
    }
    (from, to)
}

/// Numbers of elastic, sliding and open directions of a state.
pub fn branches<const D: usize>(s: &State<D>) -> [usize; 3] {
    let count = |b| s.branch.iter().filter(|&&x| x == b).count();
    [
        count(Branch::Elastic),
        count(Branch::Sliding),
        count(Branch::Open),
    ]
}
