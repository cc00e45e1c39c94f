//! Fourth-order tensors in full index form: identities, products and
//! symmetry checks. The reference against which the Mandel fast path is tested.

use crate::tensor::tensor2::{Tensor2, identity, kronecker as d};
use crate::tensor::tensor3::Tensor3;
use std::ops::{Add, Mul, Sub};

/// A fourth-order tensor $C_{ijkl}$ of $\mathbb R^{D^4}$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tensor4<const D: usize>(pub [[[[f64; D]; D]; D]; D]);

impl<const D: usize> Tensor4<D> {
    /// The zero tensor.
    pub fn zero() -> Self {
        Self([[[[0.0; D]; D]; D]; D])
    }

    /// Builds a tensor from its components $C_{ijkl} = f(i,j,k,l)$.
    pub fn from_fn(f: impl Fn(usize, usize, usize, usize) -> f64) -> Self {
        let mut c = Self::zero();
        for i in 0..D {
            for j in 0..D {
                for k in 0..D {
                    for l in 0..D {
                        c.0[i][j][k][l] = f(i, j, k, l);
                    }
                }
            }
        }
        c
    }

    /// The symmetric fourth-order unit $\mathcal I_{ijkl} = \tfrac12(\delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk})$ (eq. 5).
    pub fn sym_identity() -> Self {
        Self::from_fn(|i, j, k, l| 0.5 * (d(i, k) * d(j, l) + d(i, l) * d(j, k)))
    }

    /// The volumetric unit $\mathcal I^{vol} = \tfrac1D\,\mathbf 1\otimes\mathbf 1$ (eq. 6).
    pub fn vol_identity() -> Self {
        let one = identity::<D>();
        Self::dyad(&one, &one) * (1.0 / D as f64)
    }

    /// The deviatoric unit $\mathcal I^{dev} = \mathcal I - \mathcal I^{vol}$.
    pub fn dev_identity() -> Self {
        Self::sym_identity() - Self::vol_identity()
    }

    /// The dyadic product $(\mathbf A\otimes\mathbf B)_{ijkl} = A_{ij}B_{kl}$.
    pub fn dyad(a: &Tensor2<D>, b: &Tensor2<D>) -> Self {
        Self::from_fn(|i, j, k, l| a[(i, j)] * b[(k, l)])
    }

    /// The product $(\mathbf A\cdot\mathbf B)_{ijkl} = A_{ijm}B_{mkl}$ of two
    /// third-order tensors, e.g. $\mathbf T^T\cdot\mathbf T$ (eq. 7, 16).
    pub fn dot3(a: &Tensor3<D>, b: &Tensor3<D>) -> Self {
        Self::from_fn(|i, j, k, l| (0..D).map(|m| a.0[i][j][m] * b.0[m][k][l]).sum())
    }

    /// The double contraction $(\mathcal C:\boldsymbol\varepsilon)_{ij} = C_{ijkl}\varepsilon_{kl}$.
    pub fn ddot2(&self, e: &Tensor2<D>) -> Tensor2<D> {
        Tensor2::<D>::from_fn(|i, j| {
            let mut s = 0.0;
            for k in 0..D {
                for l in 0..D {
                    s += self.0[i][j][k][l] * e[(k, l)];
                }
            }
            s
        })
    }

    /// The double contraction of two fourth-order tensors,
    /// $(\mathcal A:\mathcal B)_{ijkl} = A_{ijmn}B_{mnkl}$.
    pub fn ddot4(&self, b: &Self) -> Self {
        Self::from_fn(|i, j, k, l| {
            let mut s = 0.0;
            for m in 0..D {
                for n in 0..D {
                    s += self.0[i][j][m][n] * b.0[m][n][k][l];
                }
            }
            s
        })
    }

    /// The full contraction $\mathcal A::\mathcal B = A_{ijkl}B_{ijkl}$.
    pub fn dot4(&self, b: &Self) -> f64 {
        let mut s = 0.0;
        self.for_each(|i, j, k, l| s += self.0[i][j][k][l] * b.0[i][j][k][l]);
        s
    }

    /// The Frobenius norm $\sqrt{\mathcal C::\mathcal C}$.
    pub fn norm(&self) -> f64 {
        self.dot4(self).sqrt()
    }

    /// The largest deviation from minor symmetry, $\max|C_{ijkl}-C_{jikl}|$ and $\max|C_{ijkl}-C_{ijlk}|$.
    pub fn minor_asymmetry(&self) -> f64 {
        let mut m: f64 = 0.0;
        self.for_each(|i, j, k, l| {
            let c = self.0[i][j][k][l];
            m = m
                .max((c - self.0[j][i][k][l]).abs())
                .max((c - self.0[i][j][l][k]).abs());
        });
        m
    }

    /// The largest deviation from major symmetry, $\max|C_{ijkl}-C_{klij}|$.
    pub fn major_asymmetry(&self) -> f64 {
        let mut m: f64 = 0.0;
        self.for_each(|i, j, k, l| m = m.max((self.0[i][j][k][l] - self.0[k][l][i][j]).abs()));
        m
    }

    /// The largest component in absolute value.
    pub fn max_abs(&self) -> f64 {
        let mut m: f64 = 0.0;
        self.for_each(|i, j, k, l| m = m.max(self.0[i][j][k][l].abs()));
        m
    }

    fn for_each(&self, mut f: impl FnMut(usize, usize, usize, usize)) {
        for i in 0..D {
            for j in 0..D {
                for k in 0..D {
                    for l in 0..D {
                        f(i, j, k, l);
                    }
                }
            }
        }
    }
}

impl<const D: usize> Add for Tensor4<D> {
    type Output = Self;
    fn add(self, b: Self) -> Self {
        Self::from_fn(|i, j, k, l| self.0[i][j][k][l] + b.0[i][j][k][l])
    }
}

impl<const D: usize> Sub for Tensor4<D> {
    type Output = Self;
    fn sub(self, b: Self) -> Self {
        Self::from_fn(|i, j, k, l| self.0[i][j][k][l] - b.0[i][j][k][l])
    }
}

impl<const D: usize> Mul<f64> for Tensor4<D> {
    type Output = Self;
    fn mul(self, s: f64) -> Self {
        Self::from_fn(|i, j, k, l| self.0[i][j][k][l] * s)
    }
}
