//! The stress (eqs. 57, 67) and algorithmic tangent of a step, the hot loop:
//! directions taken [`LANES`] at a time from cache-line-aligned storage.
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
//! `core/tests/spec/plasticity.rs` checks the two against each other, also on the
//! optimized build in CI.

use super::kernel::{Branch, return_from_trial, trial_lanes};
use super::law::{Law, Laws};
use super::model::Model;
use super::state::{Committed, State};
use super::tangent::Corrections;
use crate::tensor::mandel::{self, Dim, MandelDim, MandelMatrix, MandelVector};
use crate::tensor::tensor2::Vector;
use std::f64::consts::FRAC_1_SQRT_2;

/// The geometry as the hot loop reads it: component `i` of every $\mathbf n_c$,
/// $a_c\mathbf n_c$ and $b_c\mathbf n_c$ contiguous in `n[i]`, `an[i]`, `bn[i]`.
#[derive(Debug, Clone)]
pub(super) struct Lanes<const D: usize> {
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

/// The instruction set a [`Model`]'s update is dispatched to ([`Model::dispatch`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dispatch {
    /// The baseline instruction set of the target (the same bits as [`Dispatch::Simd`]).
    Portable,
    /// A vector level detected at run time by [`pulp`]: on x86-64 the
    /// x86-64-v3 level (AVX2, FMA, BMI1/2, LZCNT).
    Simd,
}

/// Directions updated side by side in [`Model::stress`] and
/// [`Model::stress_tangent`] (one AVX2 register of `f64`; eight were slower
/// there, from register pressure).
const LANES: usize = 4;

impl<const D: usize> Lanes<D> {
    /// The lanes of the directions `list` with scales `scale` ($a_c$, $b_c$).
    pub(super) fn new(list: &[Vector<D>], scale: &[[f64; 2]]) -> Self {
        let times = |k: Option<usize>| -> [Vec<Line>; D] {
            std::array::from_fn(|i| {
                let f = |(n, s): (&Vector<D>, &[f64; 2])| k.map_or(1.0, |k| s[k]) * n[i];
                on_lines(list.iter().zip(scale).map(f))
            })
        };
        Lanes {
            n: times(None),
            an: times(Some(0)),
            bn: times(Some(1)),
        }
    }
}

impl<const D: usize, const M: usize> Model<D, M>
where
    Dim<D>: MandelDim<M>,
{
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

    /// The instruction set this model's updates run on: [`Dispatch::Simd`]
    /// when the CPU offered a vector level at construction (on x86-64 the
    /// x86-64-v3 level), [`Dispatch::Portable`] otherwise or after
    /// [`Model::portable`]. Lets a test of the two paths assert that it
    /// compares two different codes.
    pub fn dispatch(&self) -> Dispatch {
        if matches!(self.arch, pulp::Arch::Scalar) {
            Dispatch::Portable
        } else {
            Dispatch::Simd
        }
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
        self.stress_from(from.committed(), eps, to)
    }

    /// [`Model::stress`] from committed variables borrowed from the caller's
    /// own storage ([`Committed`]): the same stress and new state bit for bit
    /// as from a [`State`] holding the same values.
    ///
    /// # Panics
    /// If `from` or `to` does not have this model's number of directions (a
    /// programming error, not a user input).
    pub fn stress_from(
        &self,
        from: Committed<'_, D>,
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
    /// written into `tangent`. A stress that is not finite (a non-finite or
    /// overflowing strain; [`Model::try_stress_tangent`] refuses those) comes
    /// with an all-NaN tangent, never a finite one.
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
        self.stress_tangent_from(from.committed(), eps, to, tangent)
    }

    /// [`Model::stress_tangent`] from committed variables borrowed from the
    /// caller's own storage ([`Committed`]): the same stress, new state and
    /// tangent bit for bit as from a [`State`] holding the same values.
    ///
    /// # Panics
    /// As [`Model::stress_from`].
    pub fn stress_tangent_from(
        &self,
        from: Committed<'_, D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
        tangent: &mut MandelMatrix<M>,
    ) -> MandelVector<M> {
        let s = self.arch.dispatch(Update::<D, M, true> {
            model: self,
            from,
            eps,
            to,
            tangent: Some(&mut *tangent),
        });
        if !s.iter().all(|x| x.is_finite()) {
            tangent.fill(f64::NAN);
        }
        s
    }

    /// The update with the model's one law, or with its law per direction:
    /// two instances of one code, so that the one-law model pays nothing
    /// for the other.
    #[inline(always)]
    fn update<const TANGENT: bool>(
        &self,
        from: Committed<'_, D>,
        eps: &MandelVector<M>,
        to: &mut State<D>,
        tangent: Option<&mut MandelMatrix<M>>,
    ) -> MandelVector<M> {
        if self.per_direction.is_none() {
            self.update_with::<TANGENT, Law>(from, eps, to, tangent)
        } else {
            self.update_with::<TANGENT, [Law]>(from, eps, to, tangent)
        }
    }

    #[inline(always)]
    fn update_with<const TANGENT: bool, S: LawsOf<D, M> + ?Sized>(
        &self,
        from: Committed<'_, D>,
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
            self.lanes::<LANES, TANGENT, S>(c, &e, from, to, &mut acc, &mut corr);
        }
        // The remainder: one half-width group if it fits (a rule of 23
        // directions = 5·4 + 2 + 1 would otherwise leave 3 one at a time).
        let mut rest = full;
        if n - rest >= LANES / 2 {
            self.lanes::<{ LANES / 2 }, TANGENT, S>(rest, &e, from, to, &mut half, &mut corr);
            rest += LANES / 2;
        }
        for c in rest..n {
            self.lanes::<1, TANGENT, S>(c, &e, from, to, &mut tail, &mut corr);
        }
        if let (Some(c), Some(corr)) = (tangent, corr.as_ref()) {
            corr.finish(c);
        }
        let pairs = <Dim<D> as MandelDim<M>>::PAIRS;
        MandelVector::<M>::from_fn(|k, _| {
            let s = acc[k].iter().sum::<f64>() + half[k].iter().sum::<f64>() + tail[k][0];
            let (i, j) = pairs[k];
            // sym_dyad's 1/√2, applied once to the sum rather than per direction
            // (as mandel::sym_dyad would): fewer roundings, and these bits are the update's.
            if i == j { s } else { FRAC_1_SQRT_2 * s }
        })
    }

    /// The update of the `L` directions from `c` on: the projections (eqs. 4,
    /// 29), the elastic trials and the stress sums for the `L` lanes side by
    /// side (so that they vectorize and their latencies overlap), the rest of
    /// the return map per direction; with `TANGENT`, the inelastic directions'
    /// corrections.
    #[inline(always)]
    fn lanes<const L: usize, const TANGENT: bool, S: LawsOf<D, M> + ?Sized>(
        &self,
        c: usize,
        e: &[[f64; D]; D],
        from: Committed<'_, D>,
        to: &mut State<D>,
        acc: &mut [[f64; L]; M],
        corr: &mut Option<Corrections<D, M>>,
    ) {
        // Read from the model here (not passed in), so that the one-law
        // update keeps the registers it had before per-direction laws existed.
        let laws = S::of(self);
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
        let pl_n0: [f64; L] = lanes_of(from.pl_n, c);
        let gamma0: [f64; L] = lanes_of(from.gamma, c);
        let pl_t0 = &from.pl_t[c * D..(c + L) * D];
        let pl_t0l: [[f64; L]; D] =
            std::array::from_fn(|i| std::array::from_fn(|l| pl_t0[l * D + i]));
        let tr = trial_lanes(laws, c, &e_n, &e_t, &pl_n0, &pl_t0l, &gamma0);
        // The lanes of the new state (sliced once, so that the stores index without checks).
        let out = lanes_mut(to, c, L);
        for l in 0..L {
            let d = c + l;
            let law = laws.at(d);
            let pl_t = Vector::<D>::from_fn(|i, _| pl_t0[l * D + i]);
            let r = return_from_trial(law, &tr.lane(l), pl_n0[l], &pl_t, gamma0[l]);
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
}

/// Where [`Model::update`] finds the laws of a model: its one law, or its
/// slice of one law per direction.
trait LawsOf<const D: usize, const M: usize>: Laws {
    fn of(model: &Model<D, M>) -> &Self;
}

impl<const D: usize, const M: usize> LawsOf<D, M> for Law {
    #[inline(always)]
    fn of(model: &Model<D, M>) -> &Self {
        &model.law
    }
}

impl<const D: usize, const M: usize> LawsOf<D, M> for [Law] {
    #[inline(always)]
    fn of(model: &Model<D, M>) -> &Self {
        model.per_direction.as_deref().unwrap_or_default()
    }
}

/// One call of `Model::update`, inlined into the code that [`pulp`] compiles
/// for each instruction set (see the [module docs](self); the tangent's final
/// sums and nalgebra's rank-one updates stay out of line, built once).
struct Update<'a, const D: usize, const M: usize, const TANGENT: bool> {
    model: &'a Model<D, M>,
    from: Committed<'a, D>,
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
