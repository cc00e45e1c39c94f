//! Numeric fabric integrals: means over the unit sphere of products of the
//! direction, from a list of `(n, w)` pairs with weights summing to one
//! (eqs. 6–7 as $\frac{3}{4\pi}\int_\Omega F\,d\Omega \approx D\sum_c w_c F(\mathbf n_c)$).

use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix, Projections};
use crate::tensor::tensor2::{Tensor2, Vector, dyad};
use crate::tensor::tensor4::Tensor4;
use mohr_quadrature::Rule;

/// The `(n, w)` pairs of a quadrature rule as core vectors, the input of every
/// function here and of the microplane homogenization (eq. 45).
pub fn rule_points<const D: usize>(rule: &Rule<D>) -> impl Iterator<Item = (Vector<D>, f64)> + '_ {
    rule.iter().map(|(n, w)| (Vector::<D>::from(*n), w))
}

/// The second-order fabric $\langle\mathbf n\otimes\mathbf n\rangle \approx \sum_c w_c\,\mathbf n_c\otimes\mathbf n_c$ (eq. 6).
pub fn second<const D: usize>(rule: impl IntoIterator<Item = (Vector<D>, f64)>) -> Tensor2<D> {
    rule.into_iter()
        .fold(Tensor2::<D>::zeros(), |acc, (n, w)| acc + dyad(&n, &n) * w)
}

/// The fourth-order fabric $\langle\mathbf n\otimes\mathbf n\otimes\mathbf n\otimes\mathbf n\rangle = \langle\mathbf N\otimes\mathbf N\rangle$ in full index form (eq. 6).
pub fn fourth<const D: usize>(rule: impl IntoIterator<Item = (Vector<D>, f64)>) -> Tensor4<D> {
    let mut c = Tensor4::<D>::zero();
    for (n, w) in rule {
        c = c + crate::tensor::projection::normal_normal(&n) * w;
    }
    c
}

/// The two stiffness densities of eqs. 7, 16 and 38 in Mandel form:
/// $(\langle\mathbf N\otimes\mathbf N\rangle, \langle\mathbf T^T\cdot\mathbf T\rangle)$.
pub fn projection_means<const D: usize, const M: usize>(
    rule: impl IntoIterator<Item = (Vector<D>, f64)>,
) -> (MandelMatrix<M>, MandelMatrix<M>)
where
    Dim<D>: MandelDim<M>,
{
    let (mut nn, mut tt) = (MandelMatrix::<M>::zeros(), MandelMatrix::<M>::zeros());
    for (n, w) in rule {
        let p = Projections::<D, M>::new(&n);
        nn += p.normal_normal() * w;
        tt += p.tangential_tangential() * w;
    }
    (nn, tt)
}
