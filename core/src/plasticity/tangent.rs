//! The tangents of a [`Model`] beyond the elastic one: the
//! per-direction corrections of the algorithmic tangent ([`Model::stress_tangent`])
//! and the continuum tangent of eqs. 58 and 68 with its [`FactorOrder`].

use super::kernel::{Branch, LocalTangent, OverH, sliding_factors};
use super::law::Law;
use super::model::{Model, project};
use super::state::State;
use crate::tensor::mandel::{self, Dim, MandelDim, MandelMatrix, MandelVector};
use crate::tensor::tensor2::{Tensor2, Vector, kronecker as d};
use nalgebra::Vector3;

/// How the yield normal and the flow direction are ordered in the dyadic
/// product of the continuum tangent (eqs. 58, 68).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FactorOrder {
    /// $[\mathsf P^T\mathsf C\boldsymbol\mu]\otimes[\boldsymbol\nu\mathsf C\mathsf P]$: flow on the stress side,
    /// yield normal contracted with the strain rate — the derived, correct order.
    Derived,
    /// $[\mathsf P^T\mathsf C\boldsymbol\nu]\otimes[\boldsymbol\mu\mathsf C\mathsf P]$ as printed in eqs. 58 and 68;
    /// the transpose of [`FactorOrder::Derived`], wrong for non-associated flow.
    AsPrinted,
}

impl<const D: usize, const M: usize> Model<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// The continuum tangent of eqs. 58 and 68 at the converged state `state`
    /// reached at strain `eps`: $\mathcal C^{el} - \sum_c a_cb_c\frac1h[\ldots]\otimes[\ldots]$ over
    /// the directions that slid in the last step (open directions keep their
    /// apex tangent), with the factors in the given `order`.
    pub fn continuum_tangent(
        &self,
        state: &State<D>,
        eps: &MandelVector<M>,
        order: FactorOrder,
    ) -> MandelMatrix<M> {
        let mut c = self.elastic;
        let e = mandel::to_tensor2::<D, M>(eps);
        let mut corr = Corrections::<D, M>::new();
        for (i, (n, &[a, b])) in self.dirs.iter().zip(&self.scale).enumerate() {
            let law = self.law_of(i);
            let (k_n, k_t, tan_phi, mu_n) = (law.k_n(), law.k_t(), law.tan_phi(), law.mu_n());
            let local = match state.branch[i] {
                Branch::Elastic => continue,
                // An open direction carries no rate of traction (its apex moves only
                // with H along a sliding direction that a rate form cannot fix).
                Branch::Open => LocalTangent {
                    p: 0.0,
                    q: 0.0,
                    r: 0.0,
                    beta: 0.0,
                    delta: 0.0,
                    t: Vector::<D>::zeros(),
                },
                Branch::Sliding => {
                    let (_, e_t) = project(&e, n, a);
                    let t = unit_or_zero(e_t - state.pl_t[i]);
                    let h = k_t + tan_phi * k_n * mu_n + law.slope_at(state.gamma[i]);
                    // Left factor C·(flow), right factor C·(yield normal), or swapped.
                    let (left_n, right_n) = match order {
                        FactorOrder::Derived => (mu_n, tan_phi),
                        FactorOrder::AsPrinted => (tan_phi, mu_n),
                    };
                    let f = sliding_factors(law, left_n, right_n, OverH::Divide(h));
                    LocalTangent {
                        p: f.p,
                        q: f.q,
                        r: f.r,
                        beta: k_t,
                        delta: f.delta,
                        t,
                    }
                }
            };
            corr.add(n, a * b, law, state.branch[i], &local);
        }
        corr.finish(&mut c);
        c
    }
}

fn unit_or_zero<const D: usize>(v: Vector<D>) -> Vector<D> {
    let n = v.norm();
    if n > 0.0 { v / n } else { Vector::<D>::zeros() }
}

/// An orthonormal basis of the plane normal to `n` whose first vector is
/// `t` when `t` is a unit vector (any basis when `t = 0`); the second is
/// absent in $D = 2$.
#[inline(always)]
fn tangent_basis<const D: usize>(n: &Vector<D>, t: &Vector<D>) -> (Vector<D>, Option<Vector<D>>) {
    let has_t = t.norm_squared() > 0.5;
    if D == 2 {
        let perp = Vector::<D>::from_fn(|i, _| if i == 0 { -n[1] } else { n[0] });
        return (if has_t { *t } else { perp }, None);
    }
    let n3 = Vector3::new(n[0], n[1], n[2]);
    let t1 = if has_t {
        Vector3::new(t[0], t[1], t[2])
    } else {
        // Cross with the axis least aligned with n.
        let k = n3.iamin();
        n3.cross(&Vector3::from_fn(|i, _| d(i, k))).normalize()
    };
    let t2 = n3.cross(&t1);
    let back = |v: Vector3<f64>| {
        let mut o = Vector::<D>::zeros();
        o.iter_mut().zip(v.iter()).for_each(|(x, y)| *x = *y);
        o
    };
    (back(t1), Some(back(t2)))
}

/// The sum over inelastic directions of $w\,\mathsf P^T(\mathsf D - \mathsf C)\mathsf P$,
/// to be added to the elastic tensor, $\mathsf D$ in the five-scalar form.
///
/// With $\mathbf N$ and $\mathbf u_k = [\mathbf t_k\otimes\mathbf n]^{sym}$ for a tangential
/// basis $\mathbf t_1 = \hat{\mathbf t}$, $\mathbf t_2$, $\mathsf T^T\mathsf T = \sum_k\mathbf u_k\mathbf u_k^T$ and a
/// sliding direction adds
/// $(p-k_N)\mathbf N\mathbf N^T + q\,\mathbf N\mathbf u_1^T + r\,\mathbf u_1\mathbf N^T + (\delta-k_T)\mathbf u_1\mathbf u_1^T + (\beta-k_T)\mathbf u_2\mathbf u_2^T$
/// (three rank-1 updates, two for non-associated flow where $q = 0$, $p = k_N$).
/// An open direction removes its elastic part,
/// $-k_N\mathbf N\mathbf N^T - k_T\mathsf T^T\mathsf T + q\,\mathbf N\mathbf u_1^T$, and since
/// $\mathsf T^T\mathsf T = \mathsf L(\mathbf n\otimes\mathbf n) - \mathbf N\mathbf N^T$ with $\mathsf L$ linear
/// ($\boldsymbol\varepsilon:\mathsf L(\mathbf A):\boldsymbol\varepsilon' = \tfrac12\mathrm{tr}[(\boldsymbol\varepsilon\boldsymbol\varepsilon' + \boldsymbol\varepsilon'\boldsymbol\varepsilon)\mathbf A]$),
/// it costs one symmetric rank-1 update and a second-order sum, $\mathsf L$ being
/// applied once at the end.
pub(super) struct Corrections<const D: usize, const M: usize> {
    /// General part, column-major: `general[j][i]` adds to $C_{ij}$.
    general: [[f64; M]; M],
    /// Symmetric part $\sum \alpha\,\mathbf N\mathbf N^T$, upper triangle `nn[b][a]`, $a \le b$.
    nn: [[f64; M]; M],
    /// $\sum \beta\,\mathbf n\otimes\mathbf n$, to which $\mathsf L$ is applied.
    m2: Tensor2<D>,
    any_open: bool,
}

impl<const D: usize, const M: usize> Corrections<D, M>
where
    Dim<D>: MandelDim<M>,
{
    pub(super) fn new() -> Self {
        Self {
            general: [[0.0; M]; M],
            nn: [[0.0; M]; M],
            m2: Tensor2::<D>::zeros(),
            any_open: false,
        }
    }

    #[inline(always)]
    pub(super) fn add(
        &mut self,
        n: &Vector<D>,
        w: f64,
        law: &Law,
        branch: Branch,
        d: &LocalTangent<D>,
    ) {
        let has_t = d.t.norm_squared() > 0.5;
        let nn: [f64; M] = mandel::sym_dyad::<D, M>(n, n);
        match branch {
            Branch::Elastic => {}
            Branch::Open => {
                self.any_open = true;
                let alpha = w * (law.k_t() - law.k_n());
                for (b, col) in self.nn.iter_mut().enumerate() {
                    let s = alpha * nn[b];
                    for (x, na) in col.iter_mut().zip(&nn).take(b + 1) {
                        *x += s * na;
                    }
                }
                self.m2.ger(-w * law.k_t(), n, n, 1.0);
                if has_t && d.q != 0.0 {
                    let u1: [f64; M] = mandel::sym_dyad::<D, M>(&d.t, n);
                    self.rank1(&nn.map(|x| x * w * d.q), &u1);
                }
            }
            Branch::Sliding => {
                let (t1, t2) = tangent_basis(n, &d.t);
                let u1: [f64; M] = mandel::sym_dyad::<D, M>(&t1, n);
                let (q, r) = if has_t { (d.q, d.r) } else { (0.0, 0.0) };
                let (a00, a01, a10, a11) = (
                    w * (d.p - law.k_n()),
                    w * q,
                    w * r,
                    w * (d.delta - law.k_t()),
                );
                if a00 == 0.0 && a01 == 0.0 {
                    // u1 (a10 N + a11 u1)ᵀ.
                    let z: [f64; M] = std::array::from_fn(|k| a10 * nn[k] + a11 * u1[k]);
                    self.rank1(&u1, &z);
                } else {
                    let y0: [f64; M] = std::array::from_fn(|k| a00 * nn[k] + a10 * u1[k]);
                    let y1: [f64; M] = std::array::from_fn(|k| a01 * nn[k] + a11 * u1[k]);
                    self.rank1(&y0, &nn);
                    self.rank1(&y1, &u1);
                }
                if let Some(t2) = t2 {
                    let u2: [f64; M] = mandel::sym_dyad::<D, M>(&t2, n);
                    let s2 = w * (d.beta - law.k_t());
                    self.rank1(&u2.map(|x| x * s2), &u2);
                }
            }
        }
    }

    /// `general += x yᵀ`.
    #[inline(always)]
    fn rank1(&mut self, x: &[f64; M], y: &[f64; M]) {
        for (col, yj) in self.general.iter_mut().zip(y) {
            for (c, xi) in col.iter_mut().zip(x) {
                *c += xi * yj;
            }
        }
    }

    /// Adds the sum to `c`.
    pub(super) fn finish(&self, c: &mut MandelMatrix<M>) {
        for j in 0..M {
            for i in 0..M {
                let s = if i <= j { self.nn[j][i] } else { self.nn[i][j] };
                c[(i, j)] += self.general[j][i] + s;
            }
        }
        if self.any_open {
            // L(m2)_ab = s_a s_b ¼(δ_ik M_jl + δ_il M_jk + δ_jk M_il + δ_jl M_ik).
            let pairs = <Dim<D> as MandelDim<M>>::PAIRS;
            let m = &self.m2;
            for (a, &(i, j)) in pairs.iter().enumerate() {
                for (b, &(k, l)) in pairs.iter().enumerate() {
                    let v = d(i, k) * m[(j, l)]
                        + d(i, l) * m[(j, k)]
                        + d(j, k) * m[(i, l)]
                        + d(j, l) * m[(i, k)];
                    c[(a, b)] += 0.25 * mandel::pair_scale((i, j)) * mandel::pair_scale((k, l)) * v;
                }
            }
        }
    }
}
