//! Microplane elastic moduli and their relation to the isotropic constants
//! (eqs. 40–44), for the normal–tangential (N–T) split of the paper and the
//! volumetric–deviatoric–tangential (V–D–T) split that covers the whole
//! admissible range of Poisson's ratio.
//!
//! **N–T** (eq. 30): $\sigma_N = C_N\varepsilon_N$, $\boldsymbol\sigma_T = C_T\boldsymbol\varepsilon_T$.
//! In $D = 3$ (eqs. 41, 43): $\lambda = \tfrac15(C_N - C_T)$, $\mu = \tfrac15(C_N + \tfrac32 C_T)$ and back
//! $C_N = 2\mu + 3\lambda = \frac{E}{1-2\nu}$, $C_T = 2\mu - 2\lambda = \frac{E}{1+\nu}\frac{1-4\nu}{1-2\nu}$ (eq. 44).
//!
//! **General $D$.** With the fabric identities
//! $D\langle\mathbf N\otimes\mathbf N\rangle = \frac{D\,\mathcal I^{vol} + 2\,\mathcal I}{D+2}$ and
//! $D\langle\mathbf T^T\cdot\mathbf T\rangle = \frac{D\,(\mathcal I - \mathcal I^{vol})}{D+2}$
//! the homogenized tensor $D\langle C_N\mathbf N\otimes\mathbf N + C_T\mathbf T^T\cdot\mathbf T\rangle$ is
//! $\frac{D(C_N - C_T)}{D+2}\mathcal I^{vol} + \frac{2C_N + DC_T}{D+2}\mathcal I$; matched with
//! $D\lambda\,\mathcal I^{vol} + 2\mu\,\mathcal I$:
//! $$\lambda = \frac{C_N - C_T}{D+2},\quad \mu = \frac{2C_N + D\,C_T}{2(D+2)},\qquad
//! C_N = D\lambda + 2\mu,\quad C_T = 2\mu - 2\lambda .$$
//! For $D = 2$: $\lambda = \tfrac14(C_N - C_T)$, $\mu = \tfrac14(C_N + C_T)$, $C_N = 2\lambda + 2\mu$.
//! In every $D$, $C_T \ge 0 \Leftrightarrow \lambda \le \mu \Leftrightarrow \nu \le 1/4$
//! ($\nu$ the 3-D Poisson ratio of $(\lambda, \mu)$, see [`crate::elasticity::isotropic`]): the N–T
//! split spans only $-1 \le \nu \le 1/4$ with $C_T \ge 0$, and outside it
//! [`NormalTangential::from_isotropic`] refuses with a typed error pointing to the V–D–T split.
//!
//! **V–D–T** (Bažant & Gambarova 1984; energy-consistent form of Carol, Jirásek &
//! Bažant, IJSS 38, 2001): the normal strain is split into the volumetric part
//! $\varepsilon_V = \tfrac1D\mathbf 1:\boldsymbol\varepsilon$, the same on every plane, and the
//! deviatoric part $\varepsilon_D = \varepsilon_N - \varepsilon_V = (\mathbf N - \tfrac1D\mathbf 1):\boldsymbol\varepsilon$, with
//! $\sigma_V = C_V\varepsilon_V$, $\sigma_D = C_D\varepsilon_D$, $\boldsymbol\sigma_T = C_T\boldsymbol\varepsilon_T$.
//! Since $D\langle(\mathbf N - \tfrac1D\mathbf 1)\otimes(\mathbf N - \tfrac1D\mathbf 1)\rangle = \frac{2}{D+2}\mathcal I^{dev}$,
//! $$\mathcal C = C_V\,\mathcal I^{vol} + \frac{2C_D + D\,C_T}{D+2}\,\mathcal I^{dev},\qquad
//! C_V = DK = D\lambda + 2\mu,\quad 2\mu = \frac{2C_D + D\,C_T}{D+2}.$$
//! One parameter is free; it is fixed by $\eta = C_T/C_D \ge 0$:
//! $C_D = \frac{2(D+2)\mu}{2 + D\eta}$, $C_T = \eta C_D$; in $D = 3$
//! $C_V = \frac{E}{1-2\nu}$, $C_D = \frac{5E}{(2+3\eta)(1+\nu)}$ (Carol et al. 2001, eq. 32).
//! $\eta = 1$ gives $C_D = C_T = 2\mu$. All three moduli are positive for every $-1 < \nu < 1/2$.
//! The N–T split is the V–D–T split with $C_V = C_D = C_N$ ([`VolumetricDeviatoricTangential::from_normal_tangential`]).

use crate::elasticity::isotropic::{Isotropic, ModuliError};
use thiserror::Error;

/// A conversion to microplane moduli that the chosen split cannot represent.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SplitError {
    /// Poisson's ratio outside the N–T range.
    #[error(
        "Poisson's ratio ν = {nu} is outside -1 ≤ ν ≤ 1/4, the range of the normal–tangential split with C_T ≥ 0 (eqs. 23, 42); use the volumetric–deviatoric–tangential (V–D–T) split, which covers -1 < ν < 1/2"
    )]
    PoissonOutsideNt {
        /// The value given.
        nu: f64,
    },
    /// Constants outside the range of positive definite isotropic tensors, which
    /// no split (and no material) can represent.
    #[error(
        "Poisson's ratio ν = {nu} (λ = {lambda}, μ = {mu}) is outside -1 < ν < 1/2, where the volumetric–deviatoric–tangential split has C_V, C_D, C_T > 0 (it needs μ > 0 and K > 0); give constants of a positive definite isotropic tensor"
    )]
    PoissonOutsideVdt {
        /// Poisson's ratio of the constants given.
        nu: f64,
        /// Lamé's first constant given.
        lambda: f64,
        /// The shear modulus given.
        mu: f64,
    },
    /// The free ratio of the V–D–T split is not admissible.
    #[error(
        "the V–D–T ratio η = C_T/C_D = {eta} must be finite and ≥ 0; η = 1 (C_D = C_T = 2μ) is the usual choice"
    )]
    BadRatio {
        /// The value given.
        eta: f64,
    },
    /// A bad engineering constant (E ≤ 0, ν outside (-1, 1/2), …).
    #[error(transparent)]
    Moduli(#[from] ModuliError),
}

/// The microplane moduli $(C_N, C_T)$ of eq. 30, $\sigma_N = C_N\varepsilon_N$, $\boldsymbol\sigma_T = C_T\boldsymbol\varepsilon_T$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalTangential {
    /// Normal modulus $C_N$.
    pub c_n: f64,
    /// Tangential modulus $C_T$.
    pub c_t: f64,
}

impl NormalTangential {
    /// From isotropic constants by eq. 43 ($D = 3$), $C_N = 2\mu + 3\lambda$, $C_T = 2\mu - 2\lambda$.
    ///
    /// # Errors
    /// [`SplitError::PoissonOutsideNt`] when $\nu > 1/4$ (then $C_T < 0$) or $\nu < -1$.
    pub fn from_isotropic(iso: &Isotropic) -> Result<Self, SplitError> {
        Self::from_isotropic_in::<3>(iso)
    }

    /// From isotropic constants in $D$ dimensions, $C_N = D\lambda + 2\mu$, $C_T = 2\mu - 2\lambda$
    /// (eq. 43 for $D = 3$; see the [module docs](self) for the derivation).
    ///
    /// # Errors
    /// [`SplitError::PoissonOutsideNt`] when $\nu > 1/4$ (then $C_T < 0$) or $\nu < -1$.
    pub fn from_isotropic_in<const D: usize>(iso: &Isotropic) -> Result<Self, SplitError> {
        let nu = iso.poisson();
        let c = Self {
            c_n: D as f64 * iso.lambda + 2.0 * iso.mu,
            c_t: 2.0 * iso.mu - 2.0 * iso.lambda,
        };
        // C_T ≥ 0 ⇔ λ ≤ μ ⇔ ν ≤ 1/4 (for μ > 0); test the moduli, not ν, so that
        // rounding at ν = 1/4 does not refuse a representable tensor.
        if c.c_t < -1e-12 * c.c_n.abs() || nu.is_nan() || nu < -1.0 {
            return Err(SplitError::PoissonOutsideNt { nu });
        }
        Ok(c)
    }

    /// From Young's modulus and Poisson's ratio by eq. 44 ($D = 3$):
    /// $C_N = \frac{E}{1-2\nu}$, $C_T = \frac{E}{1+\nu}\frac{1-4\nu}{1-2\nu}$.
    ///
    /// # Errors
    /// [`SplitError::Moduli`] for $E \le 0$ or $\nu \notin (-1, 1/2)$,
    /// [`SplitError::PoissonOutsideNt`] for $1/4 < \nu < 1/2$.
    pub fn from_young_poisson(e: f64, nu: f64) -> Result<Self, SplitError> {
        Self::from_isotropic(&Isotropic::from_young_poisson(e, nu)?)
    }

    /// The isotropic constants of the analytic integral (eq. 41, $D = 3$),
    /// $\lambda = \tfrac15(C_N - C_T)$, $\mu = \tfrac15(C_N + \tfrac32C_T)$.
    pub fn to_isotropic(&self) -> Isotropic {
        self.to_isotropic_in::<3>()
    }

    /// The isotropic constants in $D$ dimensions,
    /// $\lambda = \frac{C_N - C_T}{D+2}$, $\mu = \frac{2C_N + D\,C_T}{2(D+2)}$ (eq. 41 for $D = 3$).
    pub fn to_isotropic_in<const D: usize>(&self) -> Isotropic {
        let d = D as f64;
        Isotropic {
            lambda: (self.c_n - self.c_t) / (d + 2.0),
            mu: (2.0 * self.c_n + d * self.c_t) / (2.0 * (d + 2.0)),
        }
    }

    /// Young's modulus of eq. 42 ($D = 3$), $E = \frac{C_N(2C_N + 3C_T)}{4C_N + C_T}$.
    pub fn young(&self) -> f64 {
        self.c_n * (2.0 * self.c_n + 3.0 * self.c_t) / (4.0 * self.c_n + self.c_t)
    }

    /// Poisson's ratio of eq. 42 ($D = 3$), $\nu = \frac{C_N - C_T}{4C_N + C_T}$.
    pub fn poisson(&self) -> f64 {
        (self.c_n - self.c_t) / (4.0 * self.c_n + self.c_t)
    }

    /// Both moduli multiplied by `s` (e.g. the map to contact stiffnesses, eqs. 24 vs 43).
    pub fn scaled(&self, s: f64) -> Self {
        Self {
            c_n: s * self.c_n,
            c_t: s * self.c_t,
        }
    }
}

/// The microplane moduli $(C_V, C_D, C_T)$ of the V–D–T split (see the [module docs](self)):
/// $\sigma_V = C_V\varepsilon_V$, $\sigma_D = C_D\varepsilon_D$, $\boldsymbol\sigma_T = C_T\boldsymbol\varepsilon_T$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VolumetricDeviatoricTangential {
    /// Volumetric modulus $C_V = DK$.
    pub c_v: f64,
    /// Deviatoric normal modulus $C_D$.
    pub c_d: f64,
    /// Tangential modulus $C_T$.
    pub c_t: f64,
}

impl VolumetricDeviatoricTangential {
    /// From isotropic constants in $D = 3$ with the ratio $\eta = C_T/C_D$; see
    /// [`VolumetricDeviatoricTangential::from_isotropic_in`].
    ///
    /// # Errors
    /// As [`VolumetricDeviatoricTangential::from_isotropic_in`].
    pub fn from_isotropic(iso: &Isotropic, eta: f64) -> Result<Self, SplitError> {
        Self::from_isotropic_in::<3>(iso, eta)
    }

    /// From isotropic constants in $D$ dimensions with the ratio $\eta = C_T/C_D \ge 0$:
    /// $C_V = D\lambda + 2\mu$, $C_D = \frac{2(D+2)\mu}{2 + D\eta}$, $C_T = \eta\,C_D$.
    ///
    /// # Errors
    /// [`SplitError::BadRatio`] for $\eta < 0$ or non-finite;
    /// [`SplitError::PoissonOutsideVdt`] unless $\mu > 0$ and $K > 0$ ($-1 < \nu < 1/2$).
    pub fn from_isotropic_in<const D: usize>(
        iso: &Isotropic,
        eta: f64,
    ) -> Result<Self, SplitError> {
        if !(eta.is_finite() && eta >= 0.0) {
            return Err(SplitError::BadRatio { eta });
        }
        let d = D as f64;
        let c_v = d * iso.lambda + 2.0 * iso.mu;
        if !(iso.mu > 0.0 && c_v > 0.0 && c_v.is_finite() && iso.mu.is_finite()) {
            return Err(SplitError::PoissonOutsideVdt {
                nu: iso.poisson(),
                lambda: iso.lambda,
                mu: iso.mu,
            });
        }
        let c_d = 2.0 * (d + 2.0) * iso.mu / (2.0 + d * eta);
        Ok(Self {
            c_v,
            c_d,
            c_t: eta * c_d,
        })
    }

    /// From Young's modulus and Poisson's ratio in $D = 3$ (Carol, Jirásek & Bažant 2001):
    /// $C_V = \frac{E}{1-2\nu}$, $C_D = \frac{5E}{(2+3\eta)(1+\nu)}$, $C_T = \eta\,C_D$.
    ///
    /// # Errors
    /// [`SplitError::Moduli`] for $E \le 0$ or $\nu \notin (-1, 1/2)$, [`SplitError::BadRatio`] for a bad $\eta$.
    pub fn from_young_poisson(e: f64, nu: f64, eta: f64) -> Result<Self, SplitError> {
        Self::from_isotropic(&Isotropic::from_young_poisson(e, nu)?, eta)
    }

    /// The N–T split as a V–D–T split, $C_V = C_D = C_N$ (then $\sigma_V + \sigma_D = C_N\varepsilon_N$).
    pub fn from_normal_tangential(nt: &NormalTangential) -> Self {
        Self {
            c_v: nt.c_n,
            c_d: nt.c_n,
            c_t: nt.c_t,
        }
    }

    /// The isotropic constants in $D$ dimensions: $K = C_V/D$,
    /// $\mu = \frac{2C_D + D\,C_T}{2(D+2)}$, $\lambda = K - 2\mu/D$.
    pub fn to_isotropic_in<const D: usize>(&self) -> Isotropic {
        let d = D as f64;
        let mu = (2.0 * self.c_d + d * self.c_t) / (2.0 * (d + 2.0));
        Isotropic {
            lambda: (self.c_v - 2.0 * mu) / d,
            mu,
        }
    }

    /// The isotropic constants in $D = 3$.
    pub fn to_isotropic(&self) -> Isotropic {
        self.to_isotropic_in::<3>()
    }
}
