//! The normal and tangential projections of a direction $\mathbf n$ (eq. 5)
//! in full index form, the split of a vector into its normal and tangential
//! parts (eqs. 3–4, 9), and the fourth-order products integrated in eq. 7.

use crate::tensor::tensor2::{Tensor2, Vector, dyad, kronecker as d};
use crate::tensor::tensor3::Tensor3;
use crate::tensor::tensor4::Tensor4;

/// The normal projection $\mathbf N(\mathbf n) = \mathbf n\otimes\mathbf n$ (eq. 5),
/// so that $\varepsilon_N = \mathbf N:\boldsymbol\varepsilon$ (eqs. 4, 29).
pub fn normal<const D: usize>(n: &Vector<D>) -> Tensor2<D> {
    dyad(n, n)
}

/// The tangential projection $\mathbf T(\mathbf n) = \mathbf n\cdot\mathcal I - \mathbf n\otimes\mathbf n\otimes\mathbf n$ (eq. 5),
/// in components $T_{ijk} = \tfrac12(n_j\delta_{ik} + n_k\delta_{ij}) - n_in_jn_k$,
/// so that $\boldsymbol\varepsilon_T = \mathbf T:\boldsymbol\varepsilon = \boldsymbol\varepsilon\cdot\mathbf n - (\mathbf n\cdot\boldsymbol\varepsilon\cdot\mathbf n)\,\mathbf n$ (eqs. 4, 29).
pub fn tangential<const D: usize>(n: &Vector<D>) -> Tensor3<D> {
    Tensor3::from_fn(|i, j, k| 0.5 * (n[j] * d(i, k) + n[k] * d(i, j)) - n[i] * n[j] * n[k])
}

/// The normal strain $\varepsilon_N = \mathbf n\cdot\boldsymbol\varepsilon\cdot\mathbf n$ (eqs. 4, 29), computed directly.
pub fn normal_part<const D: usize>(n: &Vector<D>, e: &Tensor2<D>) -> f64 {
    n.dot(&(e * n))
}

/// The tangential strain vector $\boldsymbol\varepsilon_T = \boldsymbol\varepsilon\cdot\mathbf n - \varepsilon_N\mathbf n$ (eqs. 4, 29), computed directly.
pub fn tangential_part<const D: usize>(n: &Vector<D>, e: &Tensor2<D>) -> Vector<D> {
    let en = e * n;
    en - n * n.dot(&en)
}

/// The normal and tangential parts of a vector on the unit normal `n` (eqs. 3, 9):
/// $a_N = \mathbf a\cdot\mathbf n$, $\mathbf a_T = \mathbf a - a_N\mathbf n$
/// (for $\mathbf a = \boldsymbol\varepsilon\cdot\mathbf n$ these are $\varepsilon_N$ and $\boldsymbol\varepsilon_T$, eqs. 4, 29).
#[inline]
pub fn normal_tangential_parts<const D: usize>(n: &Vector<D>, a: &Vector<D>) -> (f64, Vector<D>) {
    let a_n = a.dot(n);
    (a_n, a - n * a_n)
}

/// $\mathbf N\otimes\mathbf N$, the normal part of the stiffness density (eqs. 16, 38).
pub fn normal_normal<const D: usize>(n: &Vector<D>) -> Tensor4<D> {
    let nn = normal(n);
    Tensor4::dyad(&nn, &nn)
}

/// $\mathbf T^T\cdot\mathbf T$, the tangential part of the stiffness density (eqs. 16, 38),
/// with the paper's transpose $T^T_{ijk} = T_{kij}$.
pub fn tangential_tangential<const D: usize>(n: &Vector<D>) -> Tensor4<D> {
    let t = tangential(n);
    Tensor4::dot3(&t.transpose(), &t)
}
