//! One contact of a granular assembly: branch vector, stiffnesses, measured
//! force; its Voigt kinematics (eqs. 1–4) and linear contact law (eqs. 8–9);
//! the sign convention shared with DEM codes; the typed input errors.

use crate::tensor::projection::normal_tangential_parts;
use crate::tensor::tensor2::{Tensor2, Vector};
use mohr_quadrature::QuadratureError;
use std::ops::Neg;
use thiserror::Error;

/// Bad input to the granular model, with the value, the admissible range and the fix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GranularError {
    /// A branch vector of (numerically) zero length.
    #[error(
        "branch vector l has length {length}; two particles in contact must have distinct centres (|l| > 0): check the branch columns, or rebuild l from the particle positions by the minimum-image convention"
    )]
    ZeroBranch {
        /// Its length.
        length: f64,
    },
    /// A NaN or infinite number.
    #[error(
        "{what} = {value} is not a finite number; every coordinate, force and stiffness must be finite"
    )]
    NonFinite {
        /// Which value (e.g. `"branch component"`, `"k_N"`).
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A volume that is not a positive normal number (zero, negative,
    /// subnormal — its reciprocal, the $1/V$ of eq. 12, overflows — infinite or NaN).
    #[error(
        "volume V = {volume} must be positive, finite and at least 2.2250738585072014e-308 (below, 1/V of eq. 12 overflows); give the volume of the assembly (the area in 2-D) or its periodic cell"
    )]
    BadVolume {
        /// The value given.
        volume: f64,
    },
    /// Periodic cell vectors that do not span a volume.
    #[error(
        "the periodic cell vectors span the volume |det h| = {det} (relative {relative:e} of the product of their lengths); give {dim} linearly independent, finite cell vectors"
    )]
    DegenerateCell {
        /// $|\det\mathbf h|$.
        det: f64,
        /// $|\det\mathbf h| / \prod_i|\mathbf h_i|$.
        relative: f64,
        /// The dimension.
        dim: usize,
    },
    /// An assembly without contacts.
    #[error("the assembly has no contacts; give at least one contact")]
    NoContacts,
    /// A count that must be at least one.
    #[error("{what} = {value} must be at least 1")]
    BadCount {
        /// Which count.
        what: &'static str,
        /// The value given.
        value: usize,
    },
    /// A length (radius) that must be positive.
    #[error("{what} = {value} must be positive and finite; give a radius > 0")]
    BadRadius {
        /// Which radius.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The directions of a random assembly could not be drawn.
    #[error(transparent)]
    Quadrature(#[from] QuadratureError),
}

/// **The one sign conversion between DEM data and mohr.** mohr is tension
/// positive (strain, stress, normal force). DEM codes report the contact force
/// *on particle 2* (repulsive under compression, so along $+\mathbf n$) and
/// compression-positive stress $\boldsymbol\sigma^{DEM} = \frac1V\sum_c[\mathbf f_2^c\otimes\mathbf l^c]^{sym}$.
/// The paper's contact force $\mathbf f^c$ (eqs. 8–12) is the force the contact
/// transmits *to particle 1*, $\mathbf f^c = -\mathbf f_2^c$, tension positive
/// ($f_N = \mathbf f^c\cdot\mathbf n < 0$ in compression), and
/// $\boldsymbol\sigma = -\boldsymbol\sigma^{DEM}$. Both conversions are this negation; it
/// is its own inverse, so it also maps mohr's values back to DEM's.
pub fn dem_to_mohr<T: Neg<Output = T>>(x: T) -> T {
    -x
}

fn finite(what: &'static str, value: f64) -> Result<f64, GranularError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GranularError::NonFinite { what, value })
    }
}

pub(crate) fn finite_vector<const D: usize>(
    what: &'static str,
    v: &Vector<D>,
) -> Result<(), GranularError> {
    v.iter().try_for_each(|&x| finite(what, x).map(|_| ()))
}

/// A contact between particle 1 and particle 2 (eqs. 1–9).
///
/// The branch vector $\mathbf l$ points from the centre of particle 1 to that of
/// particle 2; its length $\|\mathbf l\|$ and unit normal $\mathbf n = \mathbf l/\|\mathbf l\|$ are derived.
#[derive(Debug, Clone, Copy)]
pub struct Contact<const D: usize> {
    branch: Vector<D>,
    // Absent values are NaN (never a valid input, all of which are finite):
    // 16 and 8·D bytes instead of 24 and 8·D + 8, less memory traffic in the
    // homogenization loop. The accessors return `Option`s.
    stiffness: [f64; 2],
    force_on_2: Vector<D>,
    ids: Option<[u64; 2]>,
}

impl<const D: usize> PartialEq for Contact<D> {
    /// Equal branch, stiffnesses, force and ids (absent equals absent).
    fn eq(&self, other: &Self) -> bool {
        self.branch == other.branch
            && self.stiffness() == other.stiffness()
            && self.force_on_particle2() == other.force_on_particle2()
            && self.ids == other.ids
    }
}

impl<const D: usize> Contact<D> {
    /// A contact with branch vector `l` (from particle 1 to particle 2).
    ///
    /// # Errors
    /// [`GranularError::NonFinite`] for a NaN/infinite component,
    /// [`GranularError::ZeroBranch`] when $\|\mathbf l\|^2$ is zero or subnormal.
    pub fn new(l: Vector<D>) -> Result<Self, GranularError> {
        finite_vector("branch vector component", &l)?;
        let l2 = l.norm_squared();
        if l2.is_nan() || l2 < f64::MIN_POSITIVE || !l2.is_finite() {
            return Err(GranularError::ZeroBranch { length: l.norm() });
        }
        Ok(Self {
            branch: l,
            stiffness: [f64::NAN; 2],
            force_on_2: Vector::<D>::from_element(f64::NAN),
            ids: None,
        })
    }

    /// With the linear contact stiffnesses $k_N$, $k_T$ of eq. 8. Any finite
    /// values are accepted: a negative stiffness is unphysical (Fig. 4) but is
    /// how a quadrature rule with negative weights maps to contacts (Table 1).
    ///
    /// # Errors
    /// [`GranularError::NonFinite`].
    pub fn with_stiffness(mut self, k_n: f64, k_t: f64) -> Result<Self, GranularError> {
        self.stiffness = [finite("k_N", k_n)?, finite("k_T", k_t)?];
        Ok(self)
    }

    /// With a measured contact force on particle 2, as DEM codes report it
    /// (converted by [`dem_to_mohr`] wherever it is used).
    ///
    /// # Errors
    /// [`GranularError::NonFinite`].
    pub fn with_force_on_particle2(mut self, f: Vector<D>) -> Result<Self, GranularError> {
        finite_vector("force component", &f)?;
        self.force_on_2 = f;
        Ok(self)
    }

    /// With the ids of particle 1 and particle 2.
    pub fn with_ids(mut self, id1: u64, id2: u64) -> Self {
        self.ids = Some([id1, id2]);
        self
    }

    /// The branch vector $\mathbf l^c$.
    pub fn branch(&self) -> &Vector<D> {
        &self.branch
    }

    /// Its length $\|\mathbf l^c\|$.
    pub fn length(&self) -> f64 {
        self.branch.norm()
    }

    /// The unit normal $\mathbf n^c = \mathbf l^c/\|\mathbf l^c\|$.
    pub fn normal(&self) -> Vector<D> {
        self.branch / self.length()
    }

    /// The stiffnesses $(k_N, k_T)$, if given.
    #[inline]
    pub fn stiffness(&self) -> Option<(f64, f64)> {
        let [n, t] = self.stiffness;
        (!n.is_nan()).then_some((n, t))
    }

    /// The measured force on particle 2, as given (DEM convention).
    #[inline]
    pub fn force_on_particle2(&self) -> Option<&Vector<D>> {
        (!self.force_on_2[0].is_nan()).then_some(&self.force_on_2)
    }

    /// The measured force in the paper's (tension-positive) convention,
    /// $\mathbf f^c = -\mathbf f_2^c$ ([`dem_to_mohr`]).
    #[inline]
    pub fn force(&self) -> Option<Vector<D>> {
        self.force_on_particle2().map(|f| dem_to_mohr(*f))
    }

    /// The particle ids `[id1, id2]`, if given.
    pub fn ids(&self) -> Option<[u64; 2]> {
        self.ids
    }

    /// The relative displacement under a uniform strain (eqs. 1–2),
    /// $\Delta\mathbf l^c = \boldsymbol\varepsilon\cdot\mathbf l^c = \|\mathbf l^c\|\,\boldsymbol\varepsilon\cdot\mathbf n^c$.
    pub fn displacement(&self, eps: &Tensor2<D>) -> Vector<D> {
        eps * self.branch
    }

    /// Its normal and tangential parts (eqs. 3–4),
    /// $\Delta l_N^c = \|\mathbf l^c\|\,\mathbf N^c:\boldsymbol\varepsilon$, $\Delta\mathbf l_T^c = \|\mathbf l^c\|\,\mathbf T^c:\boldsymbol\varepsilon$.
    pub fn displacement_parts(&self, eps: &Tensor2<D>) -> (f64, Vector<D>) {
        normal_tangential_parts(&self.normal(), &self.displacement(eps))
    }

    /// The Voigt contact force (eqs. 8–9) in the paper's convention,
    /// $\mathbf f^c = k_N\,\Delta l_N^c\,\mathbf n^c + k_T\,\Delta\mathbf l_T^c$; `None` without stiffnesses.
    pub fn voigt_force(&self, eps: &Tensor2<D>) -> Option<Vector<D>> {
        let (k_n, k_t) = self.stiffness()?;
        let (dl_n, dl_t) = self.displacement_parts(eps);
        Some(self.normal() * (k_n * dl_n) + dl_t * k_t)
    }
}
