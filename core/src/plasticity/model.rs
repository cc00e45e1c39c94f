//! The homogenized elasto-plastic model: a set of directions, each with its
//! projections, kinematic scale and stress weight, all obeying one [`Law`];
//! its stress (eqs. 57, 67), algorithmic tangent and continuum tangent
//! (eqs. 58, 68).
//!
//! Both models of the paper are this one structure (its Table 2):
//!
//! | | kinematics $e = a_c\,(\mathbf N, \mathbf T):\boldsymbol\varepsilon$ | stress $\boldsymbol\sigma = \sum_c b_c\,[\mathbf N s_N + \mathbf T^T\cdot\mathbf s_T]$ |
//! |---|---|---|
//! | contacts (eq. 57) | $a_c = \lVert\mathbf l^c\rVert$ | $b_c = m_c\lVert\mathbf l^c\rVert/V$ ($m_c$ contacts along $\mathbf n^c$) |
//! | microplanes (eq. 67) | $a_c = 1$ | $b_c = D\,w_c$ (the paper's $\tfrac{3}{4\pi}\int d\Omega$) |
//!
//! so the tangent is $\sum_c a_cb_c\,\mathsf P_c^T\mathsf D_c\mathsf P_c$ with
//! $\mathsf P_c = (\mathbf N_c; \mathbf T_c)$ and $\mathsf D_c$ the local
//! tangent of the [kernel](super::kernel); elastic directions contribute the
//! elastic tensor (eqs. 16, 47), precomputed once, so only inelastic
//! directions cost extra.
//!
//! **Speed, and the same bits everywhere.** The update takes four
//! directions side by side (projections, trials and stress sums as short
//! arrays that the compiler vectorizes), the state being stored as a
//! structure of arrays. It is compiled twice: for the baseline instruction
//! set and, on x86-64, for the x86-64-v3 level (AVX2, FMA, BMI1/2), chosen at
//! run time ([`pulp`] detects the CPU once per model). Both run the same IEEE
//! operations (+, −, ×, ÷, √, comparisons, `max` with 0) in the same order —
//! Rust never fuses a multiply and an add on its own — so for finite results
//! they agree bit for bit (only NaN payloads are unspecified by the
//! language); [`Model::portable`] keeps to the baseline, and
//! `core/tests/plasticity.rs` checks the two against each other, also on the
//! optimized build in CI.

use super::kernel::{Branch, LocalTangent, return_from_trial, trial_lanes};
use super::law::Law;
use crate::granular::normal_tangential_parts;
use crate::mandel::{self, Dim, MandelDim, MandelMatrix, MandelVector, Projections};
use crate::tensor2::Tensor2;
use crate::tensor2::Vector;
use mohr_quadrature::Rule;
use nalgebra::Vector3;
use std::f64::consts::FRAC_1_SQRT_2;
use thiserror::Error;

/// A geometry that cannot define a model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeometryError {
    /// No directions at all.
    #[error("the model has no directions; give at least one contact or rule point")]
    Empty,
    /// A direction that is not a unit vector.
    #[error("direction {index} has length {length}, not 1 (to 1e-12); normalize it")]
    NotUnit {
        /// Its position.
        index: usize,
        /// Its Euclidean length.
        length: f64,
    },
    /// A scale or weight that must be positive and finite is not.
    #[error("{what} of direction {index} is {value}; it must be positive and finite")]
    NotPositive {
        /// `"branch length"`, `"multiplicity"`, `"volume"` or `"weight"`.
        what: &'static str,
        /// Its position (0 for the volume).
        index: usize,
        /// The value given.
        value: f64,
    },
}

/// One contact of an assembly (eq. 57): unit normal $\mathbf n^c$, branch
/// length $\lVert\mathbf l^c\rVert$ ($= 2r$ for equal spheres) and multiplicity
/// $m_c$ (number of contacts sharing this normal; need not be an integer when
/// contacts stand for a rule's directions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact<const D: usize> {
    /// Unit normal.
    pub normal: [f64; D],
    /// Branch length $\lVert\mathbf l^c\rVert$.
    pub length: f64,
    /// Multiplicity $m_c$.
    pub multiplicity: f64,
}

/// The per-direction internal variables of a model, stored as a structure of
/// arrays (one contiguous array per variable).
#[derive(Debug, Clone, PartialEq)]
pub struct State<const D: usize> {
    /// Plastic normal parts $e^{pl}_N$ (eqs. 48, 59).
    pub pl_n: Vec<f64>,
    /// Plastic tangential parts $\mathbf e^{pl}_T$.
    pub pl_t: Vec<Vector<D>>,
    /// Accumulated plastic multipliers $\gamma$.
    pub gamma: Vec<f64>,
    /// Increments $\Delta\gamma$ of the last step.
    pub dgamma: Vec<f64>,
    /// Openings $g \ge 0$ (zero unless open).
    pub opening: Vec<f64>,
    /// Branch of the last step.
    pub branch: Vec<Branch>,
}

impl<const D: usize> State<D> {
    /// The virgin state of `n` directions.
    pub fn new(n: usize) -> Self {
        Self {
            pl_n: vec![0.0; n],
            pl_t: vec![Vector::<D>::zeros(); n],
            gamma: vec![0.0; n],
            dgamma: vec![0.0; n],
            opening: vec![0.0; n],
            branch: vec![Branch::Elastic; n],
        }
    }

    /// Number of directions.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// Whether there are no directions.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Fractions of directions (by count) that slid and that are open in the last step.
    pub fn fractions(&self) -> (f64, f64) {
        let n = self.len().max(1) as f64;
        let count = |b| self.branch.iter().filter(|&&x| x == b).count() as f64 / n;
        (count(Branch::Sliding), count(Branch::Open))
    }
}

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

/// Summary of the Kuhn–Tucker conditions (eqs. 53, 64) over all directions
/// after a step, in units of the traction scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KuhnTucker {
    /// $\max_c \Phi_c$ (must be $\le$ tolerance).
    pub max_phi: f64,
    /// $\min_c \Delta\gamma_c$ (must be $\ge 0$).
    pub min_dgamma: f64,
    /// $\max_c |\Phi_c|$ over directions with $\Delta\gamma_c > 0$ (consistency, $\Phi\Delta\gamma = 0$).
    pub max_active_phi: f64,
}

/// A homogenized elasto-plastic model of contacts or microplanes.
#[derive(Debug, Clone)]
pub struct Model<const D: usize, const M: usize> {
    law: Law,
    /// Unit directions $\mathbf n_c$, contiguous.
    dirs: Vec<Vector<D>>,
    /// Kinematic scale $a_c$ and stress weight $b_c$ per direction.
    scale: Vec<[f64; 2]>,
    elastic: MandelMatrix<M>,
    lanes: Lanes<D>,
    /// The instruction set the update is dispatched to, detected once.
    arch: pulp::Arch,
}

/// The geometry as the hot loop reads it: component `i` of every $\mathbf n_c$,
/// $a_c\mathbf n_c$ and $b_c\mathbf n_c$ contiguous in `n[i]`, `an[i]`, `bn[i]`.
#[derive(Debug, Clone)]
struct Lanes<const D: usize> {
    n: [Vec<Line>; D],
    an: [Vec<Line>; D],
    bn: [Vec<Line>; D],
}

/// Eight `f64` on a cache line of their own, so that the vector loads of the
/// lanes never straddle two lines (a `Vec<f64>` is only 16-byte aligned).
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C, align(64))]
struct Line([f64; 8]);

/// `values` on cache-line-aligned storage, zero-padded to whole lines.
fn on_lines(values: impl ExactSizeIterator<Item = f64>) -> Vec<Line> {
    let mut lines = vec![Line([0.0; 8]); values.len().div_ceil(8)];
    for (x, v) in bytemuck::cast_slice_mut::<Line, f64>(&mut lines)
        .iter_mut()
        .zip(values)
    {
        *x = v;
    }
    lines
}

/// Directions updated side by side in [`Model::stress`] and
/// [`Model::stress_tangent`] (one AVX2 register of `f64`; eight were slower
/// there, from register pressure).
const LANES: usize = 4;

fn positive(what: &'static str, index: usize, value: f64) -> Result<f64, GeometryError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(GeometryError::NotPositive { what, index, value })
    }
}

fn unit<const D: usize>(index: usize, n: &[f64; D]) -> Result<Vector<D>, GeometryError> {
    let v = Vector::<D>::from(*n);
    let length = v.norm();
    if (length - 1.0).abs() <= 1e-12 {
        Ok(v)
    } else {
        Err(GeometryError::NotUnit { index, length })
    }
}

impl<const D: usize, const M: usize> Model<D, M>
where
    Dim<D>: MandelDim<M>,
{
    fn build(
        law: Law,
        dirs: impl Iterator<Item = Result<(Vector<D>, f64, f64), GeometryError>>,
    ) -> Result<Self, GeometryError> {
        let mut list = Vec::new();
        let mut scale = Vec::new();
        for d in dirs {
            let (n, a, b) = d?;
            list.push(n);
            scale.push([a, b]);
        }
        if list.is_empty() {
            return Err(GeometryError::Empty);
        }
        let mut elastic = MandelMatrix::<M>::zeros();
        for (n, &[a, b]) in list.iter().zip(&scale) {
            let p = Projections::<D, M>::new(n);
            let w = a * b;
            elastic.ger(w * law.k_n(), &p.normal, &p.normal, 1.0);
            elastic.gemm_tr(w * law.k_t(), &p.tangential, &p.tangential, 1.0);
        }
        let times = |k: Option<usize>| -> [Vec<Line>; D] {
            std::array::from_fn(|i| {
                let f = |(n, s): (&Vector<D>, &[f64; 2])| k.map_or(1.0, |k| s[k]) * n[i];
                on_lines(list.iter().zip(&scale).map(f))
            })
        };
        Ok(Self {
            law,
            lanes: Lanes {
                n: times(None),
                an: times(Some(0)),
                bn: times(Some(1)),
            },
            dirs: list,
            scale,
            elastic,
            arch: pulp::Arch::new(),
        })
    }

    /// Drucker–Prager microplanes on the `(n, w)` pairs of a rule, weights
    /// summing to one (eqs. 59–67): $a_c = 1$, $b_c = D w_c$, the law's
    /// stiffnesses being the microplane moduli $(C_N, C_T)$.
    ///
    /// # Errors
    /// [`GeometryError`] for no points, a non-unit point or a non-positive weight.
    pub fn microplane(
        points: impl IntoIterator<Item = (Vector<D>, f64)>,
        law: Law,
    ) -> Result<Self, GeometryError> {
        Self::build(
            law,
            points.into_iter().enumerate().map(|(i, (n, w))| {
                Ok((
                    unit(i, &n.into())?,
                    1.0,
                    D as f64 * positive("weight", i, w)?,
                ))
            }),
        )
    }

    /// [`Model::microplane`] on the points of `rule`; pass `rule.directions()`
    /// to use one of each antipodal pair.
    ///
    /// # Errors
    /// As [`Model::microplane`].
    pub fn microplane_on_rule(rule: &Rule<D>, law: Law) -> Result<Self, GeometryError> {
        Self::microplane(rule.iter().map(|(n, w)| (Vector::<D>::from(*n), w)), law)
    }

    /// An assembly of frictional contacts in `volume` (eqs. 48–57):
    /// $a_c = \lVert\mathbf l^c\rVert$, $b_c = m_c\lVert\mathbf l^c\rVert/V$, the law's
    /// stiffnesses being the contact stiffnesses $(k_N, k_T)$.
    ///
    /// # Errors
    /// [`GeometryError`] for no contacts, a non-unit normal or a non-positive length,
    /// multiplicity or volume.
    pub fn assembly(contacts: &[Contact<D>], volume: f64, law: Law) -> Result<Self, GeometryError> {
        let v = positive("volume", 0, volume)?;
        Self::build(
            law,
            contacts.iter().enumerate().map(|(i, c)| {
                let l = positive("branch length", i, c.length)?;
                let m = positive("multiplicity", i, c.multiplicity)?;
                Ok((unit(i, &c.normal)?, l, m * l / v))
            }),
        )
    }

    /// An assembly of `contacts` equal spheres of radius `radius` in `volume`,
    /// placed on the points of `rule` with multiplicities $N w_c$ and branch
    /// length $2r$ (eq. 17 with the rule for the integral).
    ///
    /// # Errors
    /// As [`Model::assembly`].
    pub fn assembly_on_rule(
        rule: &Rule<D>,
        contacts: f64,
        radius: f64,
        volume: f64,
        law: Law,
    ) -> Result<Self, GeometryError> {
        let list: Vec<Contact<D>> = rule
            .iter()
            .map(|(n, w)| Contact {
                normal: *n,
                length: 2.0 * radius,
                multiplicity: contacts * w,
            })
            .collect();
        Self::assembly(&list, volume, law)
    }

    /// The same model, its updates kept to the baseline instruction set (no
    /// run-time dispatch to AVX2). The results are the same bit for bit;
    /// this exists to check that, and to time the portable path.
    #[must_use]
    pub fn portable(self) -> Self {
        Self {
            arch: pulp::Arch::Scalar,
            ..self
        }
    }

    /// The law.
    pub fn law(&self) -> &Law {
        &self.law
    }

    /// Number of directions.
    pub fn len(&self) -> usize {
        self.dirs.len()
    }

    /// Whether the model has no directions (never, once built).
    pub fn is_empty(&self) -> bool {
        self.dirs.is_empty()
    }

    /// The unit directions $\mathbf n_c$.
    pub fn directions(&self) -> impl ExactSizeIterator<Item = Vector<D>> + '_ {
        self.dirs.iter().copied()
    }

    /// The virgin state.
    pub fn initial_state(&self) -> State<D> {
        State::new(self.len())
    }

    /// The elastic tensor $\sum_c a_c b_c[k_N\mathbf N\otimes\mathbf N + k_T\mathbf T^T\cdot\mathbf T]$ (eqs. 16, 47).
    pub fn elastic_tangent(&self) -> &MandelMatrix<M> {
        &self.elastic
    }

    /// The stress (eqs. 57, 67) after a step from the committed state `from`
    /// to the total strain `eps` (Mandel), writing the new state into `to`
    /// (same number of directions; no allocation).
    ///
    /// # Panics
    /// If `from` or `to` is not a state of this model ([`Model::initial_state`]
    /// and its updates): a programming error, not a user input.
    pub fn stress(
        &self,
        from: &State<D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
    ) -> MandelVector<M> {
        self.arch.dispatch(Update::<D, M, false> {
            model: self,
            from,
            eps,
            to,
            tangent: None,
        })
    }

    /// The stress and the algorithmic (consistent) tangent
    /// $\partial\boldsymbol\sigma_{n+1}/\partial\boldsymbol\varepsilon_{n+1}$ of the step,
    /// written into `tangent`.
    ///
    /// # Panics
    /// As [`Model::stress`].
    pub fn stress_tangent(
        &self,
        from: &State<D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
        tangent: &mut MandelMatrix<M>,
    ) -> MandelVector<M> {
        self.arch.dispatch(Update::<D, M, true> {
            model: self,
            from,
            eps,
            to,
            tangent: Some(tangent),
        })
    }

    #[inline(always)]
    fn update<const TANGENT: bool>(
        &self,
        from: &State<D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
        mut tangent: Option<&mut MandelMatrix<M>>,
    ) -> MandelVector<M> {
        assert_eq!(from.len(), self.len(), "state from another model");
        assert_eq!(to.len(), self.len(), "state from another model");
        if let Some(c) = tangent.as_deref_mut() {
            c.copy_from(&self.elastic);
        }
        let e = mandel::to_tensor2::<D, M>(eps);
        // Columns of ε (= rows, ε being symmetric) as plain arrays.
        let e: [[f64; D]; D] = std::array::from_fn(|j| std::array::from_fn(|i| e[(i, j)]));
        let n = self.len();
        // σ = sym Σ_c b_c t_c ⊗ n_c with the traction t = s_N n + s_T (eqs. 57, 67),
        // summed per Mandel pair and lane: b t_i n_i on the diagonal, b (t_i n_j + t_j n_i) off it.
        // Stress only: no corrections to zero and carry.
        let mut corr = TANGENT.then(Corrections::<D, M>::new);
        let mut acc = [[0.0; LANES]; M];
        let mut half = [[0.0; LANES / 2]; M];
        let mut tail = [[0.0; 1]; M];
        let full = n / LANES * LANES;
        for c in (0..full).step_by(LANES) {
            self.lanes::<LANES, TANGENT>(c, &e, from, to, &mut acc, &mut corr);
        }
        // The remainder: one half-width group if it fits (a rule of 23
        // directions = 5·4 + 2 + 1 would otherwise leave 3 one at a time).
        let mut rest = full;
        if n - rest >= LANES / 2 {
            self.lanes::<{ LANES / 2 }, TANGENT>(rest, &e, from, to, &mut half, &mut corr);
            rest += LANES / 2;
        }
        for c in rest..n {
            self.lanes::<1, TANGENT>(c, &e, from, to, &mut tail, &mut corr);
        }
        if let (Some(c), Some(corr)) = (tangent, corr.as_ref()) {
            corr.finish(c);
        }
        let pairs = <Dim<D> as MandelDim<M>>::PAIRS;
        MandelVector::<M>::from_fn(|k, _| {
            let s = acc[k].iter().sum::<f64>() + half[k].iter().sum::<f64>() + tail[k][0];
            let (i, j) = pairs[k];
            if i == j { s } else { FRAC_1_SQRT_2 * s }
        })
    }

    /// The update of the `L` directions from `c` on: the projections (eqs. 4,
    /// 29), the elastic trials and the stress sums for the `L` lanes side by
    /// side (so that they vectorize and their latencies overlap), the rest of
    /// the return map per direction; with `TANGENT`, the inelastic directions'
    /// corrections.
    #[inline(always)]
    fn lanes<const L: usize, const TANGENT: bool>(
        &self,
        c: usize,
        e: &[[f64; D]; D],
        from: &State<D>,
        to: &mut State<D>,
        acc: &mut [[f64; L]; M],
        corr: &mut Option<Corrections<D, M>>,
    ) {
        let law = &self.law;
        let g = &self.lanes;
        let nv: [[f64; L]; D] = std::array::from_fn(|i| lanes_of(bytemuck::cast_slice(&g.n[i]), c));
        let an: [[f64; L]; D] =
            std::array::from_fn(|i| lanes_of(bytemuck::cast_slice(&g.an[i]), c));
        // e_N = n·ε·(a n), e_T = ε·(a n) − e_N n (`project` with a folded into n).
        let mut v = [[0.0; L]; D];
        for (ej, anj) in e.iter().zip(&an) {
            for (vi, eij) in v.iter_mut().zip(ej) {
                for (x, y) in vi.iter_mut().zip(anj) {
                    *x += eij * y;
                }
            }
        }
        let mut e_n = [0.0; L];
        for (ni, vi) in nv.iter().zip(&v) {
            for ((x, y), z) in e_n.iter_mut().zip(ni).zip(vi) {
                *x += y * z;
            }
        }
        let mut s_n = [0.0; L];
        let mut s_t = [[0.0; L]; D];
        // The trials of all lanes before any branch, so that their latencies overlap.
        let e_t: [[f64; L]; D] =
            std::array::from_fn(|i| std::array::from_fn(|l| v[i][l] - nv[i][l] * e_n[l]));
        let pl_n0: [f64; L] = lanes_of(&from.pl_n, c);
        let gamma0: [f64; L] = lanes_of(&from.gamma, c);
        let pl_t0 = &from.pl_t[c..c + L];
        let pl_t0l: [[f64; L]; D] = std::array::from_fn(|i| std::array::from_fn(|l| pl_t0[l][i]));
        let tr = trial_lanes(law, &e_n, &e_t, &pl_n0, &pl_t0l, &gamma0);
        // The lanes of the new state (sliced once, so that the stores index without checks).
        let out = lanes_mut(to, c, L);
        for l in 0..L {
            let d = c + l;
            let r = return_from_trial(law, &tr.lane(l), pl_n0[l], &pl_t0[l], gamma0[l]);
            s_n[l] = r.s_n;
            for (x, y) in s_t.iter_mut().zip(r.s_t.iter()) {
                x[l] = *y;
            }
            out.pl_n[l] = r.pl_n;
            out.pl_t[l] = r.pl_t;
            out.gamma[l] = r.gamma;
            out.dgamma[l] = r.dgamma;
            out.opening[l] = r.opening;
            out.branch[l] = r.branch;
            if let Some(corr) = corr
                .as_mut()
                .filter(|_| TANGENT && r.branch != Branch::Elastic)
            {
                let [a, b] = self.scale[d];
                corr.add(&self.dirs[d], a * b, law, r.branch, &r.tangent(law));
            }
        }
        let bn: [[f64; L]; D] =
            std::array::from_fn(|i| lanes_of(bytemuck::cast_slice(&g.bn[i]), c));
        let mut t = [[0.0; L]; D];
        for i in 0..D {
            for l in 0..L {
                t[i][l] = nv[i][l] * s_n[l] + s_t[i][l];
            }
        }
        let pairs = <Dim<D> as MandelDim<M>>::PAIRS;
        for (x, &(i, j)) in acc.iter_mut().zip(pairs.iter()) {
            for l in 0..L {
                x[l] += if i == j {
                    t[i][l] * bn[i][l]
                } else {
                    t[i][l] * bn[j][l] + t[j][l] * bn[i][l]
                };
            }
        }
    }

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
        let law = &self.law;
        let (k_n, k_t, tan_phi, mu_n) = (law.k_n(), law.k_t(), law.tan_phi(), law.mu_n());
        let mut c = self.elastic;
        let e = mandel::to_tensor2::<D, M>(eps);
        let mut corr = Corrections::<D, M>::new();
        for (i, (n, &[a, b])) in self.dirs.iter().zip(&self.scale).enumerate() {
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
                    LocalTangent {
                        p: k_n - k_n * k_n * left_n * right_n / h,
                        q: -k_n * left_n * k_t / h,
                        r: -k_t * k_n * right_n / h,
                        beta: k_t,
                        delta: k_t - k_t * k_t / h,
                        t,
                    }
                }
            };
            corr.add(n, a * b, law, state.branch[i], &local);
        }
        corr.finish(&mut c);
        c
    }

    /// The Kuhn–Tucker conditions (eqs. 53, 64) of the step that produced `state` at strain `eps`.
    pub fn kuhn_tucker(&self, state: &State<D>, eps: &MandelVector<M>) -> KuhnTucker {
        let law = &self.law;
        let mut kt = KuhnTucker {
            max_phi: f64::NEG_INFINITY,
            min_dgamma: f64::INFINITY,
            max_active_phi: 0.0,
        };
        let e = mandel::to_tensor2::<D, M>(eps);
        for (i, (n, &[a, _])) in self.dirs.iter().zip(&self.scale).enumerate() {
            let (e_n, e_t) = project(&e, n, a);
            let s_n = law.k_n() * (e_n - state.pl_n[i] - state.opening[i]);
            let s_t = law.k_t() * (e_t - state.pl_t[i]).norm();
            let phi = law.yield_function(s_n, s_t, state.gamma[i]);
            kt.max_phi = kt.max_phi.max(phi);
            kt.min_dgamma = kt.min_dgamma.min(state.dgamma[i]);
            if state.dgamma[i] > 0.0 {
                kt.max_active_phi = kt.max_active_phi.max(phi.abs());
            }
        }
        kt
    }
}

fn unit_or_zero<const D: usize>(v: Vector<D>) -> Vector<D> {
    let n = v.norm();
    if n > 0.0 { v / n } else { Vector::<D>::zeros() }
}

/// The kinematic measures of direction `n` with scale `a` (eqs. 4, 29):
/// $e_N = a\,\mathbf n\cdot\boldsymbol\varepsilon\cdot\mathbf n$, $\mathbf e_T = a(\boldsymbol\varepsilon\cdot\mathbf n - (\mathbf n\cdot\boldsymbol\varepsilon\cdot\mathbf n)\,\mathbf n)$.
#[inline(always)]
fn project<const D: usize>(e: &Tensor2<D>, n: &Vector<D>, a: f64) -> (f64, Vector<D>) {
    let (e_n, e_t) = normal_tangential_parts(n, &(e * n));
    (a * e_n, e_t * a)
}

/// One call of `Model::update`, inlined into the code that [`pulp`] compiles
/// for each instruction set (see the [module docs](self); the tangent's final
/// sums and nalgebra's rank-one updates stay out of line, built once).
struct Update<'a, const D: usize, const M: usize, const TANGENT: bool> {
    model: &'a Model<D, M>,
    from: &'a State<D>,
    eps: &'a MandelVector<M>,
    to: &'a mut State<D>,
    tangent: Option<&'a mut MandelMatrix<M>>,
}

impl<const D: usize, const M: usize, const TANGENT: bool> pulp::WithSimd
    for Update<'_, D, M, TANGENT>
where
    Dim<D>: MandelDim<M>,
{
    type Output = MandelVector<M>;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> MandelVector<M> {
        self.model
            .update::<TANGENT>(self.from, self.eps, self.to, self.tangent)
    }
}

/// The slices `c..c + len` of the arrays of `s`.
struct StateLanes<'a, const D: usize> {
    pl_n: &'a mut [f64],
    pl_t: &'a mut [Vector<D>],
    gamma: &'a mut [f64],
    dgamma: &'a mut [f64],
    opening: &'a mut [f64],
    branch: &'a mut [Branch],
}

#[inline(always)]
fn lanes_mut<const D: usize>(s: &mut State<D>, c: usize, len: usize) -> StateLanes<'_, D> {
    let r = c..c + len;
    StateLanes {
        pl_n: &mut s.pl_n[r.clone()],
        pl_t: &mut s.pl_t[r.clone()],
        gamma: &mut s.gamma[r.clone()],
        dgamma: &mut s.dgamma[r.clone()],
        opening: &mut s.opening[r.clone()],
        branch: &mut s.branch[r],
    }
}

/// The lanes `c..c + L` of `v`.
#[inline(always)]
fn lanes_of<const L: usize>(v: &[f64], c: usize) -> [f64; L] {
    let s = &v[c..c + L];
    std::array::from_fn(|l| s[l])
}

/// Mandel form of $[\mathbf v\otimes\mathbf n]^{sym}$ ($= \mathbf T^T\cdot\mathbf v$ for $\mathbf v\perp\mathbf n$, eqs. 14, 36).
#[inline(always)]
fn sym_dyad<const D: usize, const M: usize>(v: &Vector<D>, n: &Vector<D>) -> [f64; M]
where
    Dim<D>: MandelDim<M>,
{
    let pairs = <Dim<D> as MandelDim<M>>::PAIRS;
    // A plain array (nalgebra's `from_fn` is not always inlined here).
    std::array::from_fn(|k| {
        let (i, j) = pairs[k];
        if i == j {
            v[i] * n[i]
        } else {
            FRAC_1_SQRT_2 * (v[i] * n[j] + v[j] * n[i])
        }
    })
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
        n3.cross(&Vector3::from_fn(|i, _| if i == k { 1.0 } else { 0.0 }))
            .normalize()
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
struct Corrections<const D: usize, const M: usize> {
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
    fn new() -> Self {
        Self {
            general: [[0.0; M]; M],
            nn: [[0.0; M]; M],
            m2: Tensor2::<D>::zeros(),
            any_open: false,
        }
    }

    #[inline(always)]
    fn add(&mut self, n: &Vector<D>, w: f64, law: &Law, branch: Branch, d: &LocalTangent<D>) {
        let has_t = d.t.norm_squared() > 0.5;
        let nn: [f64; M] = sym_dyad::<D, M>(n, n);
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
                    let u1: [f64; M] = sym_dyad::<D, M>(&d.t, n);
                    self.rank1(&nn.map(|x| x * w * d.q), &u1);
                }
            }
            Branch::Sliding => {
                let (t1, t2) = tangent_basis(n, &d.t);
                let u1: [f64; M] = sym_dyad::<D, M>(&t1, n);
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
                    let u2: [f64; M] = sym_dyad::<D, M>(&t2, n);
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
    fn finish(&self, c: &mut MandelMatrix<M>) {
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
            let d = |x: usize, y: usize| f64::from(u8::from(x == y));
            let sc = |(x, y): (usize, usize)| {
                if x == y {
                    1.0
                } else {
                    std::f64::consts::SQRT_2
                }
            };
            for (a, &(i, j)) in pairs.iter().enumerate() {
                for (b, &(k, l)) in pairs.iter().enumerate() {
                    let v = d(i, k) * m[(j, l)]
                        + d(i, l) * m[(j, k)]
                        + d(j, k) * m[(i, l)]
                        + d(j, l) * m[(i, k)];
                    c[(a, b)] += 0.25 * sc((i, j)) * sc((k, l)) * v;
                }
            }
        }
    }
}
