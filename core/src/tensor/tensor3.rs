//! Third-order tensors in full index form, in particular the tangential
//! projection $\mathbf T(\mathbf n)$ of eq. 5.

use crate::tensor::tensor2::{Tensor2, Vector};

/// A third-order tensor $A_{ijk}$ of $\mathbb R^{D\times D\times D}$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tensor3<const D: usize>(pub [[[f64; D]; D]; D]);

impl<const D: usize> Tensor3<D> {
    /// The zero tensor.
    pub fn zero() -> Self {
        Self([[[0.0; D]; D]; D])
    }

    /// Builds a tensor from its components $A_{ijk} = f(i,j,k)$.
    pub fn from_fn(f: impl Fn(usize, usize, usize) -> f64) -> Self {
        let mut a = Self::zero();
        for i in 0..D {
            for j in 0..D {
                for k in 0..D {
                    a.0[i][j][k] = f(i, j, k);
                }
            }
        }
        a
    }

    /// The paper's transpose (note to eq. 7): $A^T_{ijk} = A_{kij}$, so that
    /// $\mathbf T^T = \mathcal I\cdot\mathbf n - \mathbf n\otimes\mathbf n\otimes\mathbf n$.
    pub fn transpose(&self) -> Self {
        Self::from_fn(|i, j, k| self.0[k][i][j])
    }

    /// The double contraction with a second-order tensor,
    /// $(\mathbf A:\boldsymbol\varepsilon)_i = A_{ijk}\varepsilon_{jk}$ (eq. 4, 29).
    pub fn ddot(&self, e: &Tensor2<D>) -> Vector<D> {
        Vector::<D>::from_fn(|i, _| {
            let mut s = 0.0;
            for j in 0..D {
                for k in 0..D {
                    s += self.0[i][j][k] * e[(j, k)];
                }
            }
            s
        })
    }

    /// The single contraction on the last index, $(\mathbf A\cdot\mathbf v)_{ij} = A_{ijk}v_k$
    /// (used as $\mathbf T^T\cdot\mathbf f_T$ in eq. 14 and $\mathbf T^T\cdot\boldsymbol\sigma_T$ in eq. 36).
    pub fn dot(&self, v: &Vector<D>) -> Tensor2<D> {
        Tensor2::<D>::from_fn(|i, j| (0..D).map(|k| self.0[i][j][k] * v[k]).sum())
    }
}
