//! Mandel (orthonormal Voigt) storage: a symmetric second-order tensor as a
//! vector of $M = D(D+1)/2$ components, a minor-symmetric fourth-order tensor
//! as an $M\times M$ matrix, with off-diagonal components scaled by $\sqrt2$ so
//! that double contractions become Euclidean products. The size $M$ is tied to
//! $D$ at compile time by [`MandelDim`], implemented for $D=2$ ($M=3$) and
//! $D=3$ ($M=6$) only.
//!
//! Component order: $D=2$: $(11, 22, 12)$; $D=3$: $(11, 22, 33, 23, 13, 12)$.
//!
//! The one place for the Mandel conventions: the $\sqrt2$ scale
//! ([`pair_scale`], [`component_scale`]), the component names and the
//! conversion of single components ([`component_names`], [`to_mandel`],
//! [`from_mandel`]), whole tensors ([`from_tensor2`], [`to_tensor2`],
//! [`from_tensor4`], [`to_tensor4`]), the dyads $\mathbf l\otimes\mathbf l$
//! ([`dyad`]) and $[\mathbf v\otimes\mathbf n]^{sym}$ ([`sym_dyad`]), and the
//! projections of a direction ([`Projections`]).

use crate::tensor::tensor2::{Tensor2, Vector, kronecker as d};
use crate::tensor::tensor4::Tensor4;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::SQRT_2;

/// A symmetric second-order tensor in Mandel storage.
pub type MandelVector<const M: usize> = SVector<f64, M>;
/// A minor-symmetric fourth-order tensor in Mandel storage.
pub type MandelMatrix<const M: usize> = SMatrix<f64, M, M>;

/// The spatial dimension as a type, to attach its Mandel size.
#[derive(Debug, Clone, Copy)]
pub struct Dim<const D: usize>;

mod sealed {
    pub trait Sealed {}
    impl Sealed for super::Dim<2> {}
    impl Sealed for super::Dim<3> {}
}

/// Links the dimension `D` to its Mandel size `M = D(D+1)/2`; sealed, so that
/// a mismatched pair does not compile.
pub trait MandelDim<const M: usize>: sealed::Sealed {
    /// The index pair $(i,j)$, $i\le j$, of each Mandel component.
    const PAIRS: [(usize, usize); M];
}

impl MandelDim<3> for Dim<2> {
    const PAIRS: [(usize, usize); 3] = [(0, 0), (1, 1), (0, 1)];
}

impl MandelDim<6> for Dim<3> {
    const PAIRS: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)];
}

fn pairs<const D: usize, const M: usize>() -> [(usize, usize); M]
where
    Dim<D>: MandelDim<M>,
{
    <Dim<D> as MandelDim<M>>::PAIRS
}

/// The Mandel scale of the index pair $(i, j)$: $1$ on the diagonal, $\sqrt2$ off it.
#[inline]
pub fn pair_scale((i, j): (usize, usize)) -> f64 {
    if i == j { 1.0 } else { SQRT_2 }
}

/// The Mandel scale of component `a` in dimension `D` ([`pair_scale`] of its pair).
#[inline]
pub fn component_scale<const D: usize, const M: usize>(a: usize) -> f64
where
    Dim<D>: MandelDim<M>,
{
    pair_scale(pairs::<D, M>()[a])
}

/// The names of the Mandel components of dimension `D`, in Mandel order, by
/// their tensor indices: `"11"`, `"22"`, `"33"`, `"23"`, `"13"`, `"12"` ($D = 3$).
pub fn component_names<const D: usize, const M: usize>() -> [String; M]
where
    Dim<D>: MandelDim<M>,
{
    pairs::<D, M>().map(|(i, j)| format!("{}{}", i + 1, j + 1))
}

/// The Mandel component `a` of a tensor component value (×√2 off the diagonal).
pub fn to_mandel<const D: usize, const M: usize>(a: usize, value: f64) -> f64
where
    Dim<D>: MandelDim<M>,
{
    value * component_scale::<D, M>(a)
}

/// The tensor component value of Mandel component `a` (÷√2 off the diagonal).
pub fn from_mandel<const D: usize, const M: usize>(a: usize, value: f64) -> f64
where
    Dim<D>: MandelDim<M>,
{
    value / component_scale::<D, M>(a)
}

/// The Mandel vector of $\mathbf l\otimes\mathbf l$: $s_a\,l_il_j$ for the pair $(i, j)$
/// of component $a$ ($\mathbf N = \mathbf n\otimes\mathbf n$ for a unit $\mathbf l$, eq. 5).
#[inline(always)]
pub fn dyad<const D: usize, const M: usize>(l: &Vector<D>) -> MandelVector<M>
where
    Dim<D>: MandelDim<M>,
{
    let p = pairs::<D, M>();
    MandelVector::<M>::from_fn(|a, _| {
        let (i, j) = p[a];
        pair_scale(p[a]) * l[i] * l[j]
    })
}

/// Mandel components of the symmetric part of `t`.
pub fn from_tensor2<const D: usize, const M: usize>(t: &Tensor2<D>) -> MandelVector<M>
where
    Dim<D>: MandelDim<M>,
{
    let p = pairs::<D, M>();
    MandelVector::<M>::from_fn(|a, _| {
        let (i, j) = p[a];
        pair_scale(p[a]) * 0.5 * (t[(i, j)] + t[(j, i)])
    })
}

/// The symmetric tensor with Mandel components `v`.
pub fn to_tensor2<const D: usize, const M: usize>(v: &MandelVector<M>) -> Tensor2<D>
where
    Dim<D>: MandelDim<M>,
{
    let mut t = Tensor2::<D>::zeros();
    for (a, &(i, j)) in pairs::<D, M>().iter().enumerate() {
        let x = v[a] / pair_scale((i, j));
        t[(i, j)] = x;
        t[(j, i)] = x;
    }
    t
}

/// Mandel matrix of a fourth-order tensor, $M_{ab} = s_a s_b C_{ijkl}$ with
/// $s = 1$ on the diagonal pairs and $\sqrt2$ off it. Exact for tensors with
/// minor symmetry (the minor-symmetric part otherwise).
pub fn from_tensor4<const D: usize, const M: usize>(c: &Tensor4<D>) -> MandelMatrix<M>
where
    Dim<D>: MandelDim<M>,
{
    let p = pairs::<D, M>();
    MandelMatrix::<M>::from_fn(|a, b| {
        let ((i, j), (k, l)) = (p[a], p[b]);
        let c = &c.0;
        let avg = 0.25 * (c[i][j][k][l] + c[j][i][k][l] + c[i][j][l][k] + c[j][i][l][k]);
        pair_scale(p[a]) * pair_scale(p[b]) * avg
    })
}

/// The minor-symmetric fourth-order tensor with Mandel matrix `m`.
pub fn to_tensor4<const D: usize, const M: usize>(m: &MandelMatrix<M>) -> Tensor4<D>
where
    Dim<D>: MandelDim<M>,
{
    let p = pairs::<D, M>();
    let index = |i: usize, j: usize| {
        let key = (i.min(j), i.max(j));
        p.iter().position(|&q| q == key).unwrap_or(0)
    };
    Tensor4::from_fn(|i, j, k, l| {
        let (a, b) = (index(i, j), index(k, l));
        m[(a, b)] / (pair_scale(p[a]) * pair_scale(p[b]))
    })
}

/// Mandel form of $[\mathbf v\otimes\mathbf n]^{sym}$ ($= \mathbf T^T\cdot\mathbf v$ for $\mathbf v\perp\mathbf n$, eqs. 14, 36),
/// as a plain array for the models' hot loops: $v_in_i$ on the diagonal,
/// $\tfrac1{\sqrt2}(v_in_j + v_jn_i)$ off it.
#[inline(always)]
pub fn sym_dyad<const D: usize, const M: usize>(v: &Vector<D>, n: &Vector<D>) -> [f64; M]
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
            std::f64::consts::FRAC_1_SQRT_2 * (v[i] * n[j] + v[j] * n[i])
        }
    })
}

/// The projections of one direction in Mandel form, precomputed once per
/// direction for the models' hot loops:
/// $\varepsilon_N = \mathbf N_m\cdot\boldsymbol\varepsilon_m$ and
/// $\boldsymbol\varepsilon_T = \mathsf T_m\,\boldsymbol\varepsilon_m$ (eqs. 4, 29), and
/// back, $[\mathbf v\otimes\mathbf n]^{sym} = \mathbf T^T\cdot\mathbf v \mapsto \mathsf T_m^T\mathbf v$ for $\mathbf v\perp\mathbf n$ (eqs. 14, 36).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projections<const D: usize, const M: usize> {
    /// The unit direction $\mathbf n$.
    pub n: Vector<D>,
    /// $\mathbf N = \mathbf n\otimes\mathbf n$ in Mandel form.
    pub normal: MandelVector<M>,
    /// $\mathbf T$ as the $D\times M$ matrix taking Mandel strain to $\boldsymbol\varepsilon_T$.
    pub tangential: SMatrix<f64, D, M>,
}

impl<const D: usize, const M: usize> Projections<D, M>
where
    Dim<D>: MandelDim<M>,
{
    /// Projections of the unit direction `n` (not normalized here).
    pub fn new(n: &Vector<D>) -> Self {
        let p = pairs::<D, M>();
        let normal = dyad::<D, M>(n);
        // (ε·n)_i = Σ_a E_ia ε_a with E_ia = δ_ij n_j for a = (j,j) and
        // (δ_ij n_k + δ_ik n_j)/√2 for a = (j,k), j < k.
        let en = SMatrix::<f64, D, M>::from_fn(|i, a| {
            let (j, k) = p[a];
            if j == k {
                d(i, j) * n[j]
            } else {
                (d(i, j) * n[k] + d(i, k) * n[j]) / SQRT_2
            }
        });
        let tangential = en - n * normal.transpose();
        Self {
            n: *n,
            normal,
            tangential,
        }
    }

    /// $\mathbf N\otimes\mathbf N$ in Mandel form.
    pub fn normal_normal(&self) -> MandelMatrix<M> {
        self.normal * self.normal.transpose()
    }

    /// $\mathbf T^T\cdot\mathbf T$ in Mandel form.
    pub fn tangential_tangential(&self) -> MandelMatrix<M> {
        self.tangential.transpose() * self.tangential
    }
}
