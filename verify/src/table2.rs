//! Table 2 of the paper, derived: the frictional granular assembly (eqs. 48–58)
//! and the elasto-plastic microplane model (eqs. 59–68) row by row, and the
//! proof that the mapping of eqs. 24/43, $k = \frac{D}{4}\frac{V}{Nr^2}\,C$
//! ([`mapping_factor`]), makes them one model.
//!
//! **Symbolically** ([`Table2::derive`]): every granular quantity of a row is a
//! [`Factor`] $c\,m$ (rational times [`Monomial`]) times the microplane one,
//! composed from three exact pieces — the branch length $\lVert\mathbf l\rVert = 2r$,
//! the mapping $k = a\,C$ and the contact sum $\frac1V\sum_c = \frac NV\langle\cdot\rangle$
//! (eq. 17): $\Delta\mathbf l = 2r\,\mathbf t_\varepsilon$ (also its elastic and plastic
//! parts), $\mathbf f = 2ra\,\mathbf t_\sigma$, $\Phi$ likewise (it is homogeneous of
//! degree one in the force, with $Y = 0$), the normals and flow directions equal,
//! $h_{gran} = a\,h_{mp}$, $\dot\gamma_{gran} = 2r\,\dot\gamma_{mp}$ (from eq. 54 and,
//! independently, from eq. 52), and the stress (eqs. 57, 67) and tangent (eqs. 58, 68)
//! factors reduce to exactly $1$ against the microplane weight $D$.
//!
//! **At states** ([`StateCheck`]): both columns are evaluated by one generic code
//! path ([`Scalar`]) at a state of one contact per direction, and each granular row
//! compared with its factor, evaluated at $(N, r, V)$, times the microplane row.
//! Which identity is which ([`Identity`]):
//! - exact at every rational state — kinematics, split, contact/plane law, stress
//!   (polynomial in the state);
//! - exact at states whose tangential stresses have rational norms, to rounding
//!   otherwise — yield function, normals, flow rule, multiplier, tangent (they go
//!   through $\lVert\boldsymbol\sigma_T\rVert$). [`StateCheck::exact`] takes rational
//!   unit directions with rational orthonormal tangent frames (Cayley rotations) and
//!   tangential strains of rational norm, and $\tan\varphi = 3/4$; every row then
//!   agrees exactly. [`StateCheck::rounding`] takes irrational norms and
//!   $\varphi = 30°$ in `f64`; the rows agree to rounding
//!   ([`ROUNDING_TOLERANCE`]). The models of mohr-core agree step by step to
//!   rounding as well ([`crate::evidence::table2`](mod@crate::evidence::table2)).
//!
//! The same states show the corrected factor order of eqs. 58/68
//! (docs/corrections.md): the tangent with $\boldsymbol\mu$ left and
//! $\boldsymbol\nu$ right reproduces the stress rate of the flow rule exactly; the
//! printed order misses it under non-associated flow ([`StateCheck::printed_rate`]).

use std::ops::Neg;

use mohr_core::plasticity::Flow;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Num, One, Signed, ToPrimitive};

use crate::ExactError;
use crate::symbolic::{Monomial, Symbol};
use crate::table1::{
    Model, granular_mapped, granular_weight, mapping_factor, microplane_weight, model_forms,
};

/// A rational number times a [`Monomial`], $c\,m$, e.g. $\frac32\frac{V}{Nr}$.
pub type Factor = (BigRational, Monomial);

fn times(a: &Factor, b: &Factor) -> Factor {
    (&a.0 * &b.0, a.1.mul(&b.1))
}

fn over(a: &Factor, b: &Factor) -> Factor {
    (&a.0 / &b.0, a.1.mul(&b.1.inv()))
}

fn unit() -> Factor {
    (BigRational::one(), Monomial::one())
}

/// How an identity of Table 2 holds at a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Identity {
    /// Polynomial in the state: exact in rational arithmetic at every rational state.
    Exact,
    /// Through $\lVert\boldsymbol\sigma_T\rVert$: exact at states whose tangential
    /// stresses have rational norms, to rounding otherwise.
    RationalNorms,
}

/// The rows of Table 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    /// $\Delta\mathbf l = \lVert\mathbf l\rVert\,\mathbf t_\varepsilon$ (eqs. 4, 29).
    Kinematics,
    /// Elastic–plastic split (eqs. 48, 59).
    Split,
    /// Contact / plane law on the elastic part (eqs. 49, 60).
    Law,
    /// Yield function (eqs. 50, 61).
    Yield,
    /// Normals to the yield function and flow directions (eqs. 51, 62).
    Normals,
    /// Flow rule: the plastic increment $\dot\gamma\boldsymbol\mu$ (eqs. 52, 63).
    Flow,
    /// Plastic multiplier and $h$ (eqs. 54–55, 65–66).
    Multiplier,
    /// Homogenized stress (eqs. 57, 67).
    Stress,
    /// Tangent operator (eqs. 58, 68), in the corrected factor order.
    Tangent,
}

impl Row {
    /// All rows, in the table's order.
    pub const ALL: [Row; 9] = [
        Row::Kinematics,
        Row::Split,
        Row::Law,
        Row::Yield,
        Row::Normals,
        Row::Flow,
        Row::Multiplier,
        Row::Stress,
        Row::Tangent,
    ];

    /// The label with the paper's equations.
    pub fn label(self) -> &'static str {
        match self {
            Row::Kinematics => "Kinematics (eqs. 4, 29)",
            Row::Split => "Elastic–plastic split (eqs. 48, 59)",
            Row::Law => "Contact / plane law (eqs. 49, 60)",
            Row::Yield => "Yield function (eqs. 50, 61)",
            Row::Normals => "Normals (eqs. 51, 62)",
            Row::Flow => "Flow rule (eqs. 52, 63)",
            Row::Multiplier => "Multiplier (eqs. 53–55, 64–66)",
            Row::Stress => "Homogenized stress (eqs. 57, 67)",
            Row::Tangent => "Tangent operator (eqs. 58, 68)",
        }
    }

    /// How the row's identity holds (see [`Identity`]).
    pub fn identity(self) -> Identity {
        match self {
            Row::Kinematics | Row::Split | Row::Law | Row::Stress => Identity::Exact,
            _ => Identity::RationalNorms,
        }
    }
}

/// Table 2 derived in dimension $D$: the factor of every row and the verdict.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Table2 {
    /// The dimension $D$.
    pub dim: usize,
    /// $a$ with $k = a\,C$ (eqs. 24 vs 43).
    pub mapping: Factor,
    /// The branch length $\lVert\mathbf l\rVert = 2r$.
    pub branch: Factor,
    /// Per row, the factor $c\,m$ with granular $= c\,m\,\cdot$ microplane (for
    /// [`Row::Multiplier`] that of $\dot\gamma$; for the stress and the tangent
    /// relative to the microplane weight, so $1$ means the same tensor).
    pub factors: Vec<(Row, Factor)>,
    /// $h_{gran} = c\,m\,h_{mp}$ (eq. 55 vs 66).
    pub h: Factor,
    /// $\dot\gamma$ from the flow rule (eq. 52 with $\Delta\mathbf l^{pl} = 2r\,\boldsymbol\varepsilon^{pl}$).
    pub gamma_from_flow: Factor,
    /// Whether the two columns are one model: the stress and tangent factors are
    /// $1$, $\dot\gamma$ of eq. 54 equals that of the flow rule, and the elastic
    /// tensors of Table 1 coincide under the mapping.
    pub equivalent: bool,
}

impl Table2 {
    /// Derives [`Table2`] in dimension `dim` (2 or 3).
    ///
    /// # Errors
    /// As [`mapping_factor`] (e.g. [`ExactError::UnsupportedDim`] for $D < 2$).
    pub fn derive(dim: usize) -> Result<Self, ExactError> {
        let a = mapping_factor(dim)?;
        let branch = (
            BigRational::from_integer(2.into()),
            Monomial::new([(Symbol::R, 1)]),
        );
        let per_volume = (
            BigRational::one(),
            Monomial::new([(Symbol::N, 1), (Symbol::V, -1)]),
        );
        let weight = microplane_weight(dim);
        // Δl = ‖l‖ t_ε, and the state maps as Δl^pl = ‖l‖ ε^pl, so Δl^el = ‖l‖ ε^el.
        let kinematics = branch.clone();
        let split = branch.clone();
        // f = k Δl^el = a C ‖l‖ ε^el.
        let law = times(&a, &split);
        // Φ = ‖f_T‖ − tan φ f_N is homogeneous of degree one in f (Y = 0).
        let yield_fn = law.clone();
        // ν = ∂Φ/∂f: Φ_gran(f) = c Φ_mp(f/c) with c the law's factor.
        let normals = over(&yield_fn, &law);
        // Flow: Δl^pl = γ μ (eq. 52), ε^pl = γ μ (eq. 63), same μ.
        let gamma_from_flow = over(&split, &normals);
        // h = ν k μ (eq. 55) vs ν C μ (eq. 66).
        let h = times(&times(&normals, &a), &normals);
        // γ̇ = ‖l‖/h [ν k ...] : ε̇ (eq. 54) vs 1/h [ν C ...] : ε̇ (eq. 65).
        let gamma = times(&over(&branch, &h), &times(&normals, &a));
        // σ = 1/V Σ ‖l‖ [f ⊗ n]^sym (eq. 57) vs D⟨[t ⊗ n]^sym⟩ (eq. 67).
        let stress = over(&times(&times(&per_volume, &branch), &law), &weight);
        // 1/V Σ ‖l‖²/h [k μ ...] ⊗ [ν k ...] (eq. 58) vs D⟨1/h [C μ ...] ⊗ [ν C ...]⟩ (eq. 68).
        let plastic = over(&times(&times(&a, &normals), &times(&a, &normals)), &h);
        let tangent = over(
            &times(&times(&per_volume, &times(&branch, &branch)), &plastic),
            &weight,
        );
        let elastic = over(&times(&granular_weight(), &a), &weight);
        let flow = times(&gamma_from_flow, &normals);
        let equivalent = stress == unit()
            && tangent == unit()
            && elastic == unit()
            && gamma == gamma_from_flow
            && granular_mapped(dim)? == model_forms(Model::Microplane, dim)?;
        let factors = vec![
            (Row::Kinematics, kinematics),
            (Row::Split, split),
            (Row::Law, law),
            (Row::Yield, yield_fn),
            (Row::Normals, normals),
            (Row::Flow, flow),
            (Row::Multiplier, gamma),
            (Row::Stress, stress),
            (Row::Tangent, tangent),
        ];
        Ok(Self {
            dim,
            mapping: a,
            branch,
            factors,
            h,
            gamma_from_flow,
            equivalent,
        })
    }

    /// The factor of `row`.
    pub fn factor(&self, row: Row) -> &Factor {
        let k = Row::ALL.iter().position(|r| *r == row).unwrap_or(0);
        &self.factors[k].1
    }
}

/// A number the states of Table 2 are evaluated in: exact [`BigRational`] or `f64`.
pub trait Scalar: Clone + Num + Neg<Output = Self> {
    /// The value of an exact rational.
    fn from_rational(x: &BigRational) -> Self;
    /// $\sqrt x$ if it is representable (for rationals: if $x$ is a rational square).
    fn root(&self) -> Option<Self>;
    /// The value as `f64`.
    fn to_f64(&self) -> f64;
}

impl Scalar for BigRational {
    fn from_rational(x: &BigRational) -> Self {
        x.clone()
    }

    fn root(&self) -> Option<Self> {
        if self.is_negative() {
            return None;
        }
        let (n, d) = (self.numer().sqrt(), self.denom().sqrt());
        let r = BigRational::new(n, d);
        (&r * &r == *self).then_some(r)
    }

    fn to_f64(&self) -> f64 {
        ToPrimitive::to_f64(self).unwrap_or(f64::NAN)
    }
}

impl Scalar for f64 {
    fn from_rational(x: &BigRational) -> Self {
        ToPrimitive::to_f64(x).unwrap_or(f64::NAN)
    }

    fn root(&self) -> Option<Self> {
        (*self >= 0.0).then(|| self.sqrt())
    }

    fn to_f64(&self) -> f64 {
        *self
    }
}

/// Largest relative disagreement of a row of [`StateCheck::rounding`]: a few dozen
/// roundings of O(1) data (a square root, a division by $h$, sums over 12 directions).
pub const ROUNDING_TOLERANCE: f64 = 1e-13;

/// One direction of a state: one contact, one microplane.
#[derive(Debug, Clone)]
struct Direction<T> {
    n: Vec<T>,
    /// $\varepsilon_N^{pl}$, $\boldsymbol\varepsilon_T^{pl}$.
    plastic_n: T,
    plastic_t: Vec<T>,
    /// On the yield surface ($\Phi = 0$), so it slides under the rate.
    sliding: bool,
}

/// A state of both models: material, strain, rate and one contact per direction.
#[derive(Debug, Clone)]
struct State<T> {
    dim: usize,
    c: [T; 2],
    tan_phi: T,
    flow: Flow,
    strain: Vec<Vec<T>>,
    rate: Vec<Vec<T>>,
    dirs: Vec<Direction<T>>,
    /// $(N, r, V)$ as exact values, to evaluate the factors.
    packing: [BigRational; 3],
}

/// The disagreement of the two columns of Table 2 at one state.
#[derive(Debug, Clone, PartialEq)]
pub struct StateCheck {
    /// Per row: $\max|g - c\,m\,p| / \max|c\,m\,p|$ over the row's quantities, with $g$ the
    /// granular and $p$ the microplane value; exactly `0.0` when equal in rational arithmetic.
    pub rows: Vec<(Row, f64)>,
    /// $h_{gran}$ against $a\,h_{mp}$, the same measure.
    pub h: f64,
    /// The tangent in the corrected order applied to the rate, against the stress rate
    /// of the flow rule, $\mathcal C^{el}:\dot{\boldsymbol\varepsilon} - D\langle[\mathbf N C_N\mu_N + \mathbf T^T\cdot C_T\boldsymbol\mu_T]\dot\gamma\rangle$.
    pub derived_rate: f64,
    /// The same with the printed order of eqs. 58/68 (the transpose).
    pub printed_rate: f64,
}

impl StateCheck {
    /// Table 2 at an exact rational state in dimension `dim` (2 or 3) with `flow`:
    /// 12 (3D) or 8 (2D) rational unit directions, tangential elastic strains of
    /// rational norm, $\tan\varphi = 3/4$, $Y = 0$, two thirds of the directions on the
    /// yield surface. Every row agrees exactly (`0.0`).
    ///
    /// # Errors
    /// As [`Table2::derive`]; [`ExactError::OutOfRange`] if a tangential stress of the
    /// state had an irrational norm (a defect of the state, never expected).
    pub fn exact(dim: usize, flow: Flow) -> Result<Self, ExactError> {
        let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let frames = frames::<BigRational>(dim, &[r(0, 1), r(1, 2), r(-2, 3), r(3, 1)]);
        let state = state(dim, flow, r(3, 4), frames, [r(3, 5), r(4, 5)]);
        check(&Table2::derive(dim)?, &state)
    }

    /// Table 2 at a generic state in `f64`: irrational directions and norms,
    /// $\varphi = 30°$. Every row agrees to [`ROUNDING_TOLERANCE`].
    ///
    /// # Errors
    /// As [`StateCheck::exact`].
    pub fn rounding(dim: usize, flow: Flow) -> Result<Self, ExactError> {
        let s2 = std::f64::consts::SQRT_2;
        let frames = frames::<f64>(dim, &[0.3, s2, -0.7, 1.0 / 3.0_f64.sqrt()]);
        let tan_phi = 30f64.to_radians().tan();
        let state = state(dim, flow, tan_phi, frames, [1.0, s2]);
        check(&Table2::derive(dim)?, &state)
    }

    /// The largest row disagreement.
    pub fn worst(&self) -> f64 {
        self.rows.iter().map(|(_, d)| *d).fold(self.h, f64::max)
    }
}

fn q<T: Scalar>(n: i64, d: i64) -> T {
    T::from_rational(&BigRational::new(BigInt::from(n), BigInt::from(d)))
}

/// Orthonormal frames (columns) from parameters: for $D = 3$ the Cayley rotations of
/// $\mathbf w = (p_k, p_{k+1}, p_{k+2})$, rational for rational $\mathbf w$; for $D = 2$ the
/// rotations by $2\arctan p_k$, $\mathbf n = ((1 - p^2), 2p)/(1 + p^2)$.
fn frames<T: Scalar>(dim: usize, params: &[T]) -> Vec<Vec<Vec<T>>> {
    let m = params.len();
    (0..m)
        .map(|k| {
            if dim == 2 {
                let p = params[k].clone();
                let s = T::one() + p.clone() * p.clone();
                let (c, t) = (
                    (T::one() - p.clone() * p.clone()) / s.clone(),
                    (p.clone() + p) / s,
                );
                vec![vec![c.clone(), t.clone()], vec![-t, c]]
            } else {
                let w: Vec<T> = (0..3).map(|i| params[(k + i) % m].clone()).collect();
                let ww = w
                    .iter()
                    .fold(T::zero(), |acc, x| acc + x.clone() * x.clone());
                let s = T::one() + ww.clone();
                // Q = ((1 − w·w) I + 2 w wᵀ + 2 [w]×) / (1 + w·w); column j.
                let cross = |i: usize, j: usize| match (i, j) {
                    (0, 1) => -w[2].clone(),
                    (1, 0) => w[2].clone(),
                    (0, 2) => w[1].clone(),
                    (2, 0) => -w[1].clone(),
                    (1, 2) => -w[0].clone(),
                    (2, 1) => w[0].clone(),
                    _ => T::zero(),
                };
                (0..3)
                    .map(|j| {
                        (0..3)
                            .map(|i| {
                                let diag = if i == j {
                                    T::one() - ww.clone()
                                } else {
                                    T::zero()
                                };
                                let two = T::one() + T::one();
                                (diag
                                    + two.clone() * w[i].clone() * w[j].clone()
                                    + two * cross(i, j))
                                    / s.clone()
                            })
                            .collect()
                    })
                    .collect()
            }
        })
        .collect()
}

fn dot<T: Scalar>(a: &[T], b: &[T]) -> T {
    a.iter()
        .zip(b)
        .fold(T::zero(), |acc, (x, y)| acc + x.clone() * y.clone())
}

fn scale<T: Scalar>(c: &T, a: &[T]) -> Vec<T> {
    a.iter().map(|x| c.clone() * x.clone()).collect()
}

fn minus<T: Scalar>(a: &[T], b: &[T]) -> Vec<T> {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.clone() - y.clone())
        .collect()
}

/// $\boldsymbol\varepsilon\cdot\mathbf n$.
fn apply<T: Scalar>(e: &[Vec<T>], n: &[T]) -> Vec<T> {
    e.iter().map(|row| dot(row, n)).collect()
}

/// $(\varepsilon_N, \boldsymbol\varepsilon_T) = (\mathbf N:\boldsymbol\varepsilon, \mathbf T:\boldsymbol\varepsilon)$ (eq. 29).
fn project<T: Scalar>(e: &[Vec<T>], n: &[T]) -> (T, Vec<T>) {
    let en = apply(e, n);
    let normal = dot(n, &en);
    let tangential = minus(&en, &scale(&normal, n));
    (normal, tangential)
}

/// The state of [`StateCheck::exact`]/[`StateCheck::rounding`]: each frame column a
/// direction, its elastic tangential strain $e_k(\alpha\mathbf t_1 + \beta\mathbf t_2)$
/// along the frame's other columns, the elastic normal strain on the yield surface
/// (or inside it for every third direction), the plastic parts what is left of the strain.
fn state<T: Scalar>(
    dim: usize,
    flow: Flow,
    tan_phi: T,
    frames: Vec<Vec<Vec<T>>>,
    [alpha, beta]: [T; 2],
) -> State<T> {
    let c: [T; 2] = [q(7, 1), q(3, 1)];
    // Small integers over 1000 and 700, symmetrized: a generic strain and rate.
    let strain = symmetric(
        &(0..dim)
            .map(|i| {
                (0..dim)
                    .map(|j| q(((i + 2 * j) % 5) as i64 - 2 + 3 * i64::from(i == j), 1000))
                    .collect()
            })
            .collect::<Vec<Vec<T>>>(),
    );
    let rate = symmetric(
        &(0..dim)
            .map(|i| {
                (0..dim)
                    .map(|j| q((3 * i + j) as i64 % 4 - 1, 700))
                    .collect()
            })
            .collect::<Vec<Vec<T>>>(),
    );
    let mut dirs = Vec::new();
    for frame in &frames {
        for i in 0..dim {
            let k = dirs.len();
            let n = frame[i].clone();
            let t1 = &frame[(i + 1) % dim];
            let tangent: Vec<T> = if dim == 2 {
                scale(&alpha, t1)
            } else {
                let t2 = &frame[(i + 2) % dim];
                scale(&alpha, t1)
                    .iter()
                    .zip(scale(&beta, t2))
                    .map(|(x, y)| x.clone() + y)
                    .collect()
            };
            let e = q::<T>(k as i64 % 4 + 1, 2000);
            let el_t = scale(&e, &tangent);
            let norm = dot(&el_t, &el_t).root().unwrap_or_else(T::zero);
            let sliding = k % 3 != 2;
            let depth: T = if sliding { T::one() } else { q(2, 1) };
            let el_n = -(depth * c[1].clone() * norm) / (tan_phi.clone() * c[0].clone());
            let (en, et) = project(&strain, &n);
            dirs.push(Direction {
                plastic_n: en - el_n,
                plastic_t: minus(&et, &el_t),
                n,
                sliding,
            });
        }
    }
    let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    State {
        dim,
        c,
        tan_phi,
        flow,
        strain,
        rate,
        packing: [r(dirs.len() as i64, 1), r(3, 7), r(11, 2)],
        dirs,
    }
}

fn symmetric<T: Scalar>(a: &[Vec<T>]) -> Vec<Vec<T>> {
    let d = a.len();
    (0..d)
        .map(|i| {
            (0..d)
                .map(|j| (a[i][j].clone() + a[j][i].clone()) / (T::one() + T::one()))
                .collect()
        })
        .collect()
}

/// One column's quantities at one direction.
struct Column<T> {
    /// Kinematics: normal and tangential (displacement or strain).
    kin: Vec<T>,
    /// Elastic part.
    elastic: Vec<T>,
    /// Force or stress, normal then tangential.
    traction: Vec<T>,
    phi: T,
    /// ν_N, ν_T, then μ_N, μ_T.
    normals: Vec<T>,
    h: T,
    gamma: T,
    /// γ̇ (μ_N, μ_T).
    flow: Vec<T>,
    /// [N x_N μ_N + Tᵀ·x_T μ_T] and [ν_N x_N N + ν_T·x_T T] as D×D, and the traction
    /// vector t = t_N n + t_T.
    left: Vec<Vec<T>>,
    right: Vec<Vec<T>>,
    vector: Vec<T>,
}

/// `n x_N + [v ⊗ n]^sym x_T` for v ⊥ n: the tensor $\mathbf N x_N a + \mathbf T^T\cdot x_T\mathbf v$.
fn normal_tangential_tensor<T: Scalar>(n: &[T], a: T, v: &[T]) -> Vec<Vec<T>> {
    let half = T::one() / (T::one() + T::one());
    (0..n.len())
        .map(|i| {
            (0..n.len())
                .map(|j| {
                    a.clone() * n[i].clone() * n[j].clone()
                        + half.clone() * (v[i].clone() * n[j].clone() + v[j].clone() * n[i].clone())
                })
                .collect()
        })
        .collect()
}

/// One column at direction `d`: `length` is $\lVert\mathbf l\rVert$ (1 for the microplanes),
/// `x` the stiffnesses or moduli, the plastic parts scaled by `length`.
fn column<T: Scalar>(s: &State<T>, d: &Direction<T>, length: &T, x: &[T; 2]) -> Option<Column<T>> {
    let (en, et) = project(&s.strain, &d.n);
    let (rn, rt) = project(&s.rate, &d.n);
    let kin_n = length.clone() * en;
    let kin_t = scale(length, &et);
    let el_n = kin_n.clone() - length.clone() * d.plastic_n.clone();
    let el_t = minus(&kin_t, &scale(length, &d.plastic_t));
    let tn = x[0].clone() * el_n.clone();
    let tt = scale(&x[1], &el_t);
    let norm = dot(&tt, &tt).root()?;
    // Tension positive: Φ = ‖t_T‖ + tan φ t_N (Y = 0; docs/corrections.md, eqs. 50, 61).
    let phi = norm.clone() + s.tan_phi.clone() * tn.clone();
    let nu_n = s.tan_phi.clone();
    let nu_t = scale(&(T::one() / norm), &tt);
    let mu_n = match s.flow {
        Flow::Associated => nu_n.clone(),
        Flow::NonAssociated => T::zero(),
    };
    let mu_t = nu_t.clone();
    let h = nu_n.clone() * x[0].clone() * mu_n.clone() + x[1].clone() * dot(&nu_t, &mu_t);
    let drive = nu_n.clone() * x[0].clone() * rn + x[1].clone() * dot(&nu_t, &rt);
    let gamma = if d.sliding {
        length.clone() * drive / h.clone()
    } else {
        T::zero()
    };
    let mut flow = vec![gamma.clone() * mu_n.clone()];
    flow.extend(scale(&gamma, &mu_t));
    let left = normal_tangential_tensor(&d.n, x[0].clone() * mu_n.clone(), &scale(&x[1], &mu_t));
    let right = normal_tangential_tensor(&d.n, x[0].clone() * nu_n.clone(), &scale(&x[1], &nu_t));
    let vector: Vec<T> =
        d.n.iter()
            .zip(&tt)
            .map(|(ni, ti)| tn.clone() * ni.clone() + ti.clone())
            .collect();
    let mut normals = vec![nu_n, mu_n];
    normals.extend(nu_t);
    normals.extend(mu_t);
    Some(Column {
        kin: [vec![kin_n], kin_t].concat(),
        elastic: [vec![el_n], el_t].concat(),
        traction: [vec![tn], tt].concat(),
        phi,
        normals,
        h,
        gamma,
        flow,
        left,
        right,
        vector,
    })
}

/// The homogenized stress and the tangent (corrected and printed order) of one model:
/// weight $w$ per direction on $[\mathbf t\otimes\mathbf n]^{sym}$ times `length`, and
/// $w\,\ell^2$ on the tangent's terms.
struct Homogenized<T> {
    stress: Vec<T>,
    elastic: Vec<T>,
    derived: Vec<T>,
    printed: Vec<T>,
}

fn homogenize<T: Scalar>(
    s: &State<T>,
    cols: &[Column<T>],
    weight: &T,
    length: &T,
    x: &[T; 2],
) -> Homogenized<T> {
    let dim = s.dim;
    let idx = |i: usize, j: usize| i * dim + j;
    let mut stress = vec![T::zero(); dim * dim];
    let mut derived = vec![T::zero(); dim.pow(4)];
    let mut printed = derived.clone();
    let mut elastic = derived.clone();
    let w1 = weight.clone() * length.clone();
    let w2 = w1.clone() * length.clone();
    for (d, col) in s.dirs.iter().zip(cols) {
        let half = T::one() / (T::one() + T::one());
        for i in 0..dim {
            for j in 0..dim {
                let sym = half.clone()
                    * (col.vector[i].clone() * d.n[j].clone()
                        + col.vector[j].clone() * d.n[i].clone());
                stress[idx(i, j)] = stress[idx(i, j)].clone() + w1.clone() * sym;
            }
        }
        // C^el: x_N N ⊗ N + x_T Tᵀ·T, with (Tᵀ·T)_ijkl = Σ_r T_rij T_rkl.
        let t = |r: usize, i: usize, j: usize| {
            let delta = |a: usize, b: usize| if a == b { T::one() } else { T::zero() };
            half.clone() * (d.n[i].clone() * delta(j, r) + d.n[j].clone() * delta(i, r))
                - d.n[r].clone() * d.n[i].clone() * d.n[j].clone()
        };
        for i in 0..dim {
            for j in 0..dim {
                for k in 0..dim {
                    for l in 0..dim {
                        let nn = d.n[i].clone() * d.n[j].clone() * d.n[k].clone() * d.n[l].clone();
                        let tt = (0..dim).fold(T::zero(), |acc, r| acc + t(r, i, j) * t(r, k, l));
                        let el = w2.clone() * (x[0].clone() * nn + x[1].clone() * tt);
                        let el_copy = el.clone();
                        let (mut a, mut b) = (el.clone(), el);
                        if d.sliding {
                            let c = w2.clone() / col.h.clone();
                            a = a - c.clone() * col.left[i][j].clone() * col.right[k][l].clone();
                            b = b - c * col.right[i][j].clone() * col.left[k][l].clone();
                        }
                        let at = idx(i, j) * dim * dim + idx(k, l);
                        elastic[at] = elastic[at].clone() + el_copy;
                        derived[at] = derived[at].clone() + a;
                        printed[at] = printed[at].clone() + b;
                    }
                }
            }
        }
    }
    Homogenized {
        stress,
        elastic,
        derived,
        printed,
    }
}

/// $\max|a - b| / \max|b|$ (0 if both vanish).
fn discrepancy<T: Scalar>(a: &[T], b: &[T]) -> f64 {
    let big = b.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x.clone() - y.clone()).to_f64().abs())
        .fold(0.0, f64::max);
    if diff == 0.0 {
        0.0
    } else {
        diff / big.max(f64::MIN_POSITIVE)
    }
}

/// Both columns at `s`, each granular row against its derived factor times the microplane row.
fn check<T: Scalar>(t2: &Table2, s: &State<T>) -> Result<StateCheck, ExactError> {
    let [n, r, v] = s.packing.clone();
    let values = move |sym: Symbol| match sym {
        Symbol::N => Some(n.clone()),
        Symbol::R => Some(r.clone()),
        Symbol::V => Some(v.clone()),
        _ => None,
    };
    let eval = |f: &Factor| -> Result<T, ExactError> {
        Ok(T::from_rational(&(&f.0 * f.1.eval(&values)?)))
    };
    let a = eval(&t2.mapping)?;
    let length = eval(&t2.branch)?;
    let k = [a.clone() * s.c[0].clone(), a * s.c[1].clone()];
    let irrational = || ExactError::OutOfRange {
        name: "‖σ_T‖",
        value: "an irrational norm".into(),
        allowed: "the rationals",
    };
    let mut gran = Vec::new();
    let mut micro = Vec::new();
    for d in &s.dirs {
        gran.push(column(s, d, &length, &k).ok_or_else(irrational)?);
        micro.push(column(s, d, &T::one(), &s.c).ok_or_else(irrational)?);
    }
    let per_volume = T::one() / T::from_rational(&s.packing[2]);
    let weight = T::from_rational(&microplane_weight(s.dim).0) / q(s.dirs.len() as i64, 1);
    // One contact per direction: 1/V Σ_c (eq. 57); the microplanes' D⟨·⟩ with equal weights.
    let hg = homogenize(s, &gran, &per_volume, &length, &k);
    let hm = homogenize(s, &micro, &weight, &T::one(), &s.c);
    let per_row = |pick: &dyn Fn(&Column<T>) -> Vec<T>, f: &Factor| -> Result<f64, ExactError> {
        let c = eval(f)?;
        let g: Vec<T> = gran.iter().flat_map(pick).collect();
        let m: Vec<T> = micro.iter().flat_map(pick).map(|x| c.clone() * x).collect();
        Ok(discrepancy(&g, &m))
    };
    let mut rows = Vec::new();
    for row in Row::ALL {
        let f = t2.factor(row);
        let d = match row {
            Row::Kinematics => per_row(&|c| c.kin.clone(), f)?,
            Row::Split => per_row(&|c| c.elastic.clone(), f)?,
            Row::Law => per_row(&|c| c.traction.clone(), f)?,
            Row::Yield => per_row(&|c| vec![c.phi.clone()], f)?,
            Row::Normals => per_row(&|c| c.normals.clone(), f)?,
            Row::Flow => per_row(&|c| c.flow.clone(), f)?,
            Row::Multiplier => per_row(&|c| vec![c.gamma.clone()], f)?,
            Row::Stress => {
                let c = eval(f)?;
                discrepancy(&hg.stress, &scale(&c, &hm.stress))
            }
            Row::Tangent => {
                let c = eval(f)?;
                discrepancy(&hg.derived, &scale(&c, &hm.derived))
            }
        };
        rows.push((row, d));
    }
    let h = per_row(&|c| vec![c.h.clone()], &t2.h)?;
    // The stress rate of the flow rule: C^el : ε̇ − D⟨[N C_N μ_N + Tᵀ·C_T μ_T] γ̇⟩.
    let dim = s.dim;
    let rate: Vec<T> = (0..dim * dim)
        .map(|ij| {
            let (i, j) = (ij / dim, ij % dim);
            let elastic = (0..dim * dim).fold(T::zero(), |acc, kl| {
                acc + hm.elastic[ij * dim * dim + kl].clone() * s.rate[kl / dim][kl % dim].clone()
            });
            micro.iter().fold(elastic, |acc, c| {
                acc - weight.clone() * c.left[i][j].clone() * c.gamma.clone()
            })
        })
        .collect();
    let apply4 = |c4: &[T]| -> Vec<T> {
        (0..dim * dim)
            .map(|ij| {
                (0..dim * dim).fold(T::zero(), |acc, kl| {
                    acc + c4[ij * dim * dim + kl].clone() * s.rate[kl / dim][kl % dim].clone()
                })
            })
            .collect()
    };
    Ok(StateCheck {
        rows,
        h,
        derived_rate: discrepancy(&apply4(&hm.derived), &rate),
        printed_rate: discrepancy(&apply4(&hm.printed), &rate),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::r;

    fn factor(c: BigRational, m: &[(Symbol, i32)]) -> Factor {
        (c, Monomial::new(m.iter().copied()))
    }

    #[test]
    fn the_factors_are_derived_and_reduce_to_one_model() {
        for dim in [2, 3] {
            let t = Table2::derive(dim).unwrap();
            let d = r(dim as i64, 1);
            let a = factor(
                &d / r(4, 1),
                &[(Symbol::V, 1), (Symbol::N, -1), (Symbol::R, -2)],
            );
            assert_eq!(t.mapping, a);
            assert_eq!(
                *t.factor(Row::Kinematics),
                factor(r(2, 1), &[(Symbol::R, 1)])
            );
            // f = k Δl^el = D/2 · V/(N r) · t_σ.
            let law = factor(
                &d / r(2, 1),
                &[(Symbol::V, 1), (Symbol::N, -1), (Symbol::R, -1)],
            );
            assert_eq!(*t.factor(Row::Law), law);
            assert_eq!(*t.factor(Row::Yield), law);
            assert_eq!(*t.factor(Row::Normals), unit());
            assert_eq!(t.h, a);
            assert_eq!(*t.factor(Row::Multiplier), t.gamma_from_flow);
            assert_eq!(*t.factor(Row::Stress), unit());
            assert_eq!(*t.factor(Row::Tangent), unit());
            assert!(t.equivalent, "D = {dim}");
        }
        assert!(Table2::derive(1).is_err());
    }

    #[test]
    fn every_row_holds_exactly_at_rational_norms_and_to_rounding_otherwise() {
        for dim in [2, 3] {
            for flow in [Flow::Associated, Flow::NonAssociated] {
                let exact = StateCheck::exact(dim, flow).unwrap();
                assert_eq!(exact.rows.len(), Row::ALL.len());
                for (row, x) in &exact.rows {
                    assert_eq!(*x, 0.0, "D = {dim}, {flow:?}, {row:?}");
                }
                assert_eq!((exact.h, exact.derived_rate), (0.0, 0.0));
                let rounding = StateCheck::rounding(dim, flow).unwrap();
                assert!(
                    rounding.worst() <= ROUNDING_TOLERANCE,
                    "D = {dim}, {flow:?}: {rounding:?}"
                );
                assert!(rounding.derived_rate <= ROUNDING_TOLERANCE, "{rounding:?}");
                // The rows that go through a square root are not exact in f64 here.
                assert!(rounding.rows.iter().any(|(_, x)| *x > 0.0), "{rounding:?}");
            }
        }
    }

    #[test]
    fn the_printed_factor_order_misses_the_rate_under_non_associated_flow() {
        for dim in [2, 3] {
            assert_eq!(
                StateCheck::exact(dim, Flow::Associated)
                    .unwrap()
                    .printed_rate,
                0.0
            );
            let non = StateCheck::exact(dim, Flow::NonAssociated).unwrap();
            assert!(non.printed_rate > 1e-3, "D = {dim}: {non:?}");
        }
    }

    #[test]
    fn a_missing_mapping_factor_fails_every_scaled_row() {
        let mut t = Table2::derive(3).unwrap();
        t.mapping = unit();
        let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let frames = frames::<BigRational>(3, &[r(0, 1), r(1, 2), r(-2, 3), r(3, 1)]);
        let s = state(3, Flow::NonAssociated, r(3, 4), frames, [r(3, 5), r(4, 5)]);
        let bad = check(&t, &s).unwrap();
        // γ̇ = ‖l‖ ν k ε̇ / (ν k μ) does not see the scale of k; h, the forces and
        // everything built on them do.
        for (row, x) in &bad.rows {
            let scaled = matches!(row, Row::Law | Row::Yield | Row::Stress | Row::Tangent);
            assert_eq!(*x > 0.0, scaled, "{row:?}: {x}");
        }
        assert!(bad.h > 0.0);
    }

    #[test]
    fn rational_roots_are_exact_or_refused() {
        assert_eq!(r(9, 16).root(), Some(r(3, 4)));
        assert_eq!(r(2, 1).root(), None);
        assert_eq!(r(-1, 4).root(), None);
        assert_eq!((-1.0f64).root(), None);
    }
}
