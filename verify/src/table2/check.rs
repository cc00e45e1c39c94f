//! Both columns of Table 2 at a state ([`column()`]), homogenized ([`homogenize`]),
//! and compared row by row ([`check`], [`StateCheck`]).

use mohr_core::plasticity::Flow;
use num_rational::BigRational;

use super::scalar::{Scalar, q};
use super::state::{Direction, State, dot, frames, minus, project, scale, state};
use super::{Factor, Row, Table2};
use crate::ExactError;
use crate::symbolic::Symbol;
use crate::table1::microplane_weight;

/// Largest relative disagreement of a row of [`StateCheck::rounding`]: a few dozen
/// roundings of O(1) data (a square root, a division by $h$, sums over 12 directions).
pub const ROUNDING_TOLERANCE: f64 = 1e-13;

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
pub(super) fn check<T: Scalar>(t2: &Table2, s: &State<T>) -> Result<StateCheck, ExactError> {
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
