//! Vectors and second-order tensors in `D` dimensions, as nalgebra's
//! statically sized types, with the few operations the paper uses.

use nalgebra::{SMatrix, SVector};

/// A vector of $\mathbb R^D$.
pub type Vector<const D: usize> = SVector<f64, D>;

/// A second-order tensor of $\mathbb R^{D\times D}$, general or symmetric.
pub type Tensor2<const D: usize> = SMatrix<f64, D, D>;

/// The Kronecker delta $\delta_{ij}$: 1 if `i == j`, else 0.
#[inline]
pub fn kronecker(i: usize, j: usize) -> f64 {
    f64::from(u8::from(i == j))
}

/// The second-order unit tensor $\mathbf 1$, $1_{ij} = \delta_{ij}$.
pub fn identity<const D: usize>() -> Tensor2<D> {
    Tensor2::<D>::identity()
}

/// The dyadic product $(\mathbf a\otimes\mathbf b)_{ij} = a_i b_j$.
pub fn dyad<const D: usize>(a: &Vector<D>, b: &Vector<D>) -> Tensor2<D> {
    a * b.transpose()
}

/// The symmetric part $(\bullet)^{sym} = [(\bullet) + (\bullet)^T]/2$ (eq. 12).
pub fn sym<const D: usize>(a: &Tensor2<D>) -> Tensor2<D> {
    (a + a.transpose()) * 0.5
}

/// The skew part $[(\bullet) - (\bullet)^T]/2$.
pub fn skew<const D: usize>(a: &Tensor2<D>) -> Tensor2<D> {
    (a - a.transpose()) * 0.5
}

/// The double contraction $\mathbf a:\mathbf b = a_{ij} b_{ij}$.
pub fn ddot<const D: usize>(a: &Tensor2<D>, b: &Tensor2<D>) -> f64 {
    a.component_mul(b).sum()
}

/// Builds a symmetric tensor from any matrix by taking its symmetric part,
/// so that random or parsed input is symmetric by construction.
pub fn symmetric_from<const D: usize>(entries: [[f64; D]; D]) -> Tensor2<D> {
    sym(&Tensor2::<D>::from_fn(|i, j| entries[i][j]))
}
