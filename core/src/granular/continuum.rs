//! The isotropic continuum limit of an assembly (eqs. 17–25) in $D$ dimensions,
//! and the map between contact stiffnesses and microplane moduli (Table 1).
//!
//! For $N$ contacts of equal radius $r$ ($\mathbf l^c = 2r\,\mathbf n^c$) with isotropically
//! distributed normals, $\sum_c F(\mathbf n^c) \to N\langle F\rangle$ (eq. 17), so eq. 16 becomes
//! $$\mathcal C = \frac{4Nr^2}{DV}\,D\big\langle k_N\mathbf N\otimes\mathbf N + k_T\mathbf T^T\cdot\mathbf T\big\rangle,$$
//! the microplane tensor (eq. 38) with $C = \frac{4Nr^2}{DV}\,k$, i.e.
//! $$k = \frac{DV}{4Nr^2}\,C\qquad(\tfrac{3V}{4Nr^2}\text{ in 3-D: eqs. 24 vs 43}).$$
//! With the fabric identities of [`crate::elasticity::moduli`] (eq. 21 for $D = 3$):
//! $$\mathcal C = \frac{4Nr^2}{(D+2)V}(k_N - k_T)\,\mathcal I^{vol} + \frac{4Nr^2}{D(D+2)V}(2k_N + Dk_T)\,\mathcal I,$$
//! $$\lambda = \frac{4Nr^2}{D(D+2)V}(k_N - k_T),\qquad \mu = \frac{2Nr^2}{D(D+2)V}(2k_N + Dk_T)\quad(\text{eq. 22}).$$
//! **Discs ($D = 2$, $V$ the area):** $\lambda = \frac{Nr^2}{2V}(k_N - k_T)$,
//! $\mu = \frac{Nr^2}{2V}(k_N + k_T)$, $k = \frac{V}{2Nr^2}C$, so
//! $k_N = \frac{V}{2Nr^2}(2\lambda + 2\mu)$, $k_T = \frac{V}{2Nr^2}(2\mu - 2\lambda)$.
//! **Spheres ($D = 3$):** eqs. 21–25 of the paper.

use super::assembly::Assembly;
use super::contact::{Contact, GranularError};
use crate::elasticity::isotropic::Isotropic;
use crate::elasticity::moduli::{NormalTangential, SplitError};
use crate::tensor::mandel::{Dim, MandelDim, MandelMatrix};
use crate::tensor::tensor2::Vector;

/// The contact stiffnesses $(k_N, k_T)$ of eq. 8.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactStiffness {
    /// Normal stiffness $k_N$.
    pub k_n: f64,
    /// Tangential stiffness $k_T$.
    pub k_t: f64,
}

/// $N$ contacts of equal radius $r$ in a volume $V$: the data of the continuum limit (eqs. 17–25).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Packing {
    /// Number of contacts $N$ (a real number, so that it may be a total multiplicity).
    pub contacts: f64,
    /// Particle radius $r$ ($\|\mathbf l\| = 2r$).
    pub radius: f64,
    /// Volume $V$ (area in 2-D).
    pub volume: f64,
}

impl Packing {
    /// The packing of `contacts` contacts of radius `radius` in `volume`.
    ///
    /// # Errors
    /// [`GranularError::BadCount`], [`GranularError::BadRadius`], [`GranularError::BadVolume`].
    pub fn new(contacts: usize, radius: f64, volume: f64) -> Result<Self, GranularError> {
        if contacts == 0 {
            return Err(GranularError::BadCount {
                what: "number of contacts N",
                value: 0,
            });
        }
        if !(radius > 0.0 && radius.is_finite()) {
            return Err(GranularError::BadRadius {
                what: "radius r",
                value: radius,
            });
        }
        if !(volume > 0.0 && volume.is_normal()) {
            return Err(GranularError::BadVolume { volume });
        }
        Ok(Self {
            contacts: contacts as f64,
            radius,
            volume,
        })
    }

    /// The factor $\frac{4Nr^2}{DV}$ with $C = \frac{4Nr^2}{DV}\,k$.
    pub fn modulus_per_stiffness<const D: usize>(&self) -> f64 {
        4.0 * self.contacts * self.radius * self.radius / (D as f64 * self.volume)
    }

    /// The microplane moduli equivalent to contact stiffnesses, $C = \frac{4Nr^2}{DV}k$ (Table 1).
    pub fn to_microplane<const D: usize>(&self, k: &ContactStiffness) -> NormalTangential {
        NormalTangential {
            c_n: k.k_n,
            c_t: k.k_t,
        }
        .scaled(self.modulus_per_stiffness::<D>())
    }

    /// The contact stiffnesses equivalent to microplane moduli, $k = \frac{DV}{4Nr^2}C$
    /// ($\frac{3V}{4Nr^2}$ in 3-D, eqs. 24 vs 43).
    pub fn from_microplane<const D: usize>(&self, c: &NormalTangential) -> ContactStiffness {
        let s = c.scaled(1.0 / self.modulus_per_stiffness::<D>());
        ContactStiffness {
            k_n: s.c_n,
            k_t: s.c_t,
        }
    }

    /// The Lamé constants of the continuum limit (eq. 22, general $D$ in the [module docs](self)).
    /// Young's modulus and Poisson's ratio of eq. 23 are its [`Isotropic::young`] and [`Isotropic::poisson`].
    pub fn isotropic<const D: usize>(&self, k: &ContactStiffness) -> Isotropic {
        self.to_microplane::<D>(k).to_isotropic_in::<D>()
    }

    /// The continuum-limit tensor of eq. 21 in Mandel form.
    pub fn tensor<const D: usize, const M: usize>(&self, k: &ContactStiffness) -> MandelMatrix<M>
    where
        Dim<D>: MandelDim<M>,
    {
        self.isotropic::<D>(k).mandel::<D, M>()
    }

    /// The contact stiffnesses that give the isotropic constants `iso` (eq. 24, general $D$):
    /// $k_N = \frac{DV}{4Nr^2}(D\lambda + 2\mu)$, $k_T = \frac{DV}{4Nr^2}(2\mu - 2\lambda)$.
    ///
    /// # Errors
    /// [`SplitError::PoissonOutsideNt`] outside $-1 \le \nu \le 1/4$ (then $k_T < 0$).
    pub fn stiffness_for<const D: usize>(
        &self,
        iso: &Isotropic,
    ) -> Result<ContactStiffness, SplitError> {
        Ok(self.from_microplane::<D>(&NormalTangential::from_isotropic_in::<D>(iso)?))
    }

    /// The contact stiffnesses for Young's modulus and Poisson's ratio in 3-D (eq. 25):
    /// $k_N = \frac{3V}{4Nr^2}\frac{E}{1-2\nu}$, $k_T = \frac{3V}{4Nr^2}\frac{E}{1+\nu}\frac{1-4\nu}{1-2\nu}$.
    ///
    /// # Errors
    /// [`SplitError::Moduli`] for $E \le 0$ or $\nu \notin(-1, 1/2)$; [`SplitError::PoissonOutsideNt`] for $\nu > 1/4$.
    pub fn stiffness_from_young_poisson(
        &self,
        e: f64,
        nu: f64,
    ) -> Result<ContactStiffness, SplitError> {
        Ok(self.from_microplane::<3>(&NormalTangential::from_young_poisson(e, nu)?))
    }
}

impl<const D: usize> Assembly<D> {
    /// The assembly of Table 1: one contact per rule point $\mathbf n_c$, branch
    /// $\mathbf l_c = 2r\,\mathbf n_c$, with multiplicity $m_c = w_c N$ ($N$ the number of
    /// points) represented as $m_c$ identical contacts in parallel, i.e. the
    /// stiffnesses $m_c\,k$. Its eq. 16 tensor is
    /// $\frac{4r^2N}{V}\sum_c w_c[k_N\mathbf N_c\otimes\mathbf N_c + k_T\mathbf T_c^T\cdot\mathbf T_c]$,
    /// the microplane tensor (eq. 47) of the same rule with $C = \frac{4Nr^2}{DV}k$
    /// ([`Packing::to_microplane`]). Negative weights give negative stiffnesses.
    ///
    /// # Errors
    /// [`GranularError`] for an empty rule, a bad radius or volume, non-finite data.
    pub fn on_rule(
        rule: impl IntoIterator<Item = (Vector<D>, f64)>,
        radius: f64,
        volume: f64,
        k: &ContactStiffness,
    ) -> Result<Self, GranularError> {
        let points: Vec<(Vector<D>, f64)> = rule.into_iter().collect();
        let packing = Packing::new(points.len(), radius, volume)?;
        let contacts = points
            .iter()
            .map(|(n, w)| {
                let m = w * packing.contacts;
                Contact::new(n * (2.0 * radius))?.with_stiffness(m * k.k_n, m * k.k_t)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::new(contacts, volume)
    }
}
