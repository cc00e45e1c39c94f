//! Isotropic elasticity, $\mathcal C = \lambda\,\mathbf 1\otimes\mathbf 1 + 2\mu\,\mathcal I = D\lambda\,\mathcal I^{vol} + 2\mu\,\mathcal I$
//! (eqs. 21, 40 with $D = 3$), its engineering constants, and the extraction
//! of the nearest isotropic tensor from any fourth-order tensor.
//!
//! In $D = 2$ the tensor is the in-plane (plane-strain) part of the 3-D
//! isotropic tensor with the same $(\lambda,\mu)$: Young's modulus and
//! Poisson's ratio are the 3-D ones. The bulk modulus is the $D$-dimensional
//! one, $\mathcal C:\mathbf 1 = D K\,\mathbf 1$, i.e. $K = \lambda + 2\mu/D$.

use crate::tensor::mandel::{self, Dim, MandelDim, MandelMatrix};
use crate::tensor::tensor2::identity;
use crate::tensor::tensor4::Tensor4;
use thiserror::Error;

/// A bad elastic constant, with the value, the admissible range and the fix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModuliError {
    /// Poisson's ratio outside the range of positive definite isotropic tensors.
    #[error(
        "Poisson's ratio ν = {nu} is outside (-1, 1/2), where an isotropic elastic tensor is positive definite; give a value in that open interval"
    )]
    PoissonOutOfRange {
        /// The value given.
        nu: f64,
    },
    /// A modulus that must be positive is not.
    #[error("{name} = {value} must be positive and finite; give a value > 0")]
    NotPositive {
        /// Which modulus.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A constant that must be a finite number is not (NaN or ±∞).
    #[error("{name} = {value} is not a finite number; give a finite value")]
    NotFinite {
        /// Which constant.
        name: &'static str,
        /// The value given.
        value: f64,
    },
}

/// Isotropic elastic constants stored as the Lamé pair $(\lambda, \mu)$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isotropic {
    /// Lamé's first constant $\lambda$.
    pub lambda: f64,
    /// The shear modulus $\mu$.
    pub mu: f64,
}

fn positive(name: &'static str, value: f64) -> Result<f64, ModuliError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModuliError::NotPositive { name, value })
    }
}

impl Isotropic {
    /// From the Lamé constants $(\lambda, \mu)$, any finite pair (extraction
    /// may yield any pair, also one that is not positive definite).
    ///
    /// # Errors
    /// [`ModuliError::NotFinite`] for a NaN or infinite constant.
    pub fn from_lame(lambda: f64, mu: f64) -> Result<Self, ModuliError> {
        let finite = |name, value: f64| {
            if value.is_finite() {
                Ok(value)
            } else {
                Err(ModuliError::NotFinite { name, value })
            }
        };
        Ok(Self {
            lambda: finite("λ", lambda)?,
            mu: finite("μ", mu)?,
        })
    }

    /// From Young's modulus $E > 0$ and Poisson's ratio $-1 < \nu < 1/2$:
    /// $\lambda = \frac{E\nu}{(1+\nu)(1-2\nu)}$, $\mu = \frac{E}{2(1+\nu)}$.
    pub fn from_young_poisson(e: f64, nu: f64) -> Result<Self, ModuliError> {
        positive("E", e)?;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(ModuliError::PoissonOutOfRange { nu });
        }
        Ok(Self {
            lambda: e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)),
            mu: e / (2.0 * (1.0 + nu)),
        })
    }

    /// From the $D$-dimensional bulk modulus $K > 0$ and shear modulus $G > 0$: $\lambda = K - 2G/D$.
    pub fn from_bulk_shear<const D: usize>(k: f64, g: f64) -> Result<Self, ModuliError> {
        positive("K", k)?;
        positive("G", g)?;
        Ok(Self {
            lambda: k - 2.0 * g / D as f64,
            mu: g,
        })
    }

    /// Young's modulus $E = \mu(3\lambda + 2\mu)/(\lambda + \mu)$.
    pub fn young(&self) -> f64 {
        self.mu * (3.0 * self.lambda + 2.0 * self.mu) / (self.lambda + self.mu)
    }

    /// Poisson's ratio $\nu = \lambda / [2(\lambda + \mu)]$.
    pub fn poisson(&self) -> f64 {
        self.lambda / (2.0 * (self.lambda + self.mu))
    }

    /// The $D$-dimensional bulk modulus $K = \lambda + 2\mu/D$.
    pub fn bulk<const D: usize>(&self) -> f64 {
        self.lambda + 2.0 * self.mu / D as f64
    }

    /// The shear modulus $G = \mu$.
    pub fn shear(&self) -> f64 {
        self.mu
    }

    /// The full-index tensor $\lambda\,\mathbf 1\otimes\mathbf 1 + 2\mu\,\mathcal I$ (eqs. 21, 40).
    pub fn tensor<const D: usize>(&self) -> Tensor4<D> {
        let one = identity::<D>();
        Tensor4::dyad(&one, &one) * self.lambda + Tensor4::sym_identity() * (2.0 * self.mu)
    }

    /// The Mandel matrix of [`Isotropic::tensor`].
    pub fn mandel<const D: usize, const M: usize>(&self) -> MandelMatrix<M>
    where
        Dim<D>: MandelDim<M>,
    {
        let mut m = MandelMatrix::<M>::identity() * (2.0 * self.mu);
        for a in 0..D {
            for b in 0..D {
                m[(a, b)] += self.lambda;
            }
        }
        m
    }
}

/// The isotropic tensor nearest to a given one, and how far it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsotropicFit {
    /// The Frobenius-nearest isotropic constants.
    pub iso: Isotropic,
    /// $\|\mathcal C - \mathcal C^{iso}\| / \|\mathcal C\|$ (Frobenius): zero exactly for an
    /// isotropic tensor, so an anisotropic result is never silently reported as isotropic.
    pub distance: f64,
}

impl IsotropicFit {
    /// Projects a minor-symmetric Mandel matrix on the span of $\mathcal I^{vol}$ and
    /// $\mathcal I^{dev}$ (orthogonal, with norms $1$ and $\sqrt{M-1}$):
    /// $\alpha = \mathcal C::\mathcal I^{vol} = D\lambda + 2\mu$, $\beta = \mathcal C::\mathcal I^{dev}/(M-1) = 2\mu$.
    pub fn of_mandel<const D: usize, const M: usize>(c: &MandelMatrix<M>) -> Self
    where
        Dim<D>: MandelDim<M>,
    {
        let d = D as f64;
        let mut volumetric = 0.0;
        for a in 0..D {
            for b in 0..D {
                volumetric += c[(a, b)];
            }
        }
        let alpha = volumetric / d;
        let beta = (c.trace() - alpha) / (M as f64 - 1.0);
        let iso = Isotropic {
            lambda: (alpha - beta) / d,
            mu: 0.5 * beta,
        };
        let norm = c.norm();
        let distance = if norm == 0.0 {
            0.0
        } else {
            (c - iso.mandel::<D, M>()).norm() / norm
        };
        Self { iso, distance }
    }

    /// The same for a full-index tensor (through its minor-symmetric part).
    pub fn of_tensor<const D: usize, const M: usize>(c: &Tensor4<D>) -> Self
    where
        Dim<D>: MandelDim<M>,
    {
        Self::of_mandel::<D, M>(&mandel::from_tensor4::<D, M>(c))
    }
}
