//! Random isotropic assemblies: contact normals from mohr-quadrature's Monte
//! Carlo rules (i.i.d. uniform on $S^{D-1}$), equal or uniformly distributed
//! radii, one stiffness pair. Their Voigt tensor (eq. 16) tends to the
//! continuum limit (eq. 21) as $N^{-1/2}$: [`ConvergenceStudy`] measures it,
//! for the core's test and for the report alike.

use super::assembly::Assembly;
use super::contact::{Contact, GranularError};
use super::continuum::{ContactStiffness, Packing};
use crate::tensor::mandel::{Dim, MandelDim};
use crate::tensor::tensor2::Vector;
use mohr_quadrature::{QuadratureError, Rule};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The Monte Carlo rule of mohr-quadrature in dimension `D`
/// ([`Rule::monte_carlo`], the rule named `montecarlo:N:seed=S` on the circle
/// or the sphere).
pub trait MonteCarlo<const D: usize> {
    /// `n` i.i.d. uniform directions drawn from `seed`.
    ///
    /// # Errors
    /// The registry's error for `n` outside its range.
    fn directions(n: usize, seed: u64) -> Result<Rule<D>, QuadratureError>;
}

impl MonteCarlo<2> for Dim<2> {
    fn directions(n: usize, seed: u64) -> Result<Rule<2>, QuadratureError> {
        Rule::<2>::monte_carlo(n, seed)
    }
}

impl MonteCarlo<3> for Dim<3> {
    fn directions(n: usize, seed: u64) -> Result<Rule<3>, QuadratureError> {
        Rule::<3>::monte_carlo(n, seed)
    }
}

/// The particle radii of a random assembly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Radii {
    /// Every particle has radius $r$: $\|\mathbf l\| = 2r$.
    Equal(f64),
    /// Radii $r_1, r_2$ i.i.d. uniform in $[\text{min}, \text{max}]$: $\|\mathbf l\| = r_1 + r_2$.
    Uniform {
        /// Smallest radius.
        min: f64,
        /// Largest radius.
        max: f64,
    },
}

impl Radii {
    /// The radius $r_{eff} = \tfrac12\sqrt{\mathbb E\|\mathbf l\|^2}$ that puts the
    /// continuum limit in the equal-radius form of eq. 21: $r$ for equal radii,
    /// $\tfrac12\sqrt{(a+b)^2 + (b-a)^2/6}$ for radii uniform in $[a, b]$.
    pub fn effective(&self) -> f64 {
        match *self {
            Self::Equal(r) => r,
            Self::Uniform { min, max } => {
                0.5 * ((min + max).powi(2) + (max - min).powi(2) / 6.0).sqrt()
            }
        }
    }

    fn check(&self) -> Result<(), GranularError> {
        let positive = |what: &'static str, value: f64| {
            if value > 0.0 && value.is_finite() {
                Ok(())
            } else {
                Err(GranularError::BadRadius { what, value })
            }
        };
        match *self {
            Self::Equal(r) => positive("radius r", r),
            Self::Uniform { min, max } => {
                positive("smallest radius", min)?;
                positive("largest radius", max)?;
                if min <= max {
                    Ok(())
                } else {
                    Err(GranularError::BadRadius {
                        what: "largest radius (must be at least the smallest)",
                        value: max,
                    })
                }
            }
        }
    }
}

/// What to generate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RandomIsotropic {
    /// Number of contacts $N$.
    pub contacts: usize,
    /// The radii.
    pub radii: Radii,
    /// The stiffnesses of every contact.
    pub stiffness: ContactStiffness,
    /// The volume $V$.
    pub volume: f64,
    /// The seed of the direction stream (and, offset, of the radius stream).
    pub seed: u64,
}

impl RandomIsotropic {
    /// The continuum limit this assembly tends to: $N$ contacts of radius
    /// [`Radii::effective`] in $V$ (eqs. 17–21).
    ///
    /// # Errors
    /// As [`Packing::new`].
    pub fn limit(&self) -> Result<Packing, GranularError> {
        Packing::new(self.contacts, self.radii.effective(), self.volume)
    }

    /// Draws the assembly: normals from [`MonteCarlo::directions`]`(N, seed)`,
    /// radii from a ChaCha8 stream seeded with `seed` and stream 1.
    ///
    /// # Errors
    /// [`GranularError`] for a bad count, radius, volume or stiffness.
    pub fn generate<const D: usize>(&self) -> Result<Assembly<D>, GranularError>
    where
        Dim<D>: MonteCarlo<D>,
    {
        self.radii.check()?;
        self.limit()?;
        let rule = <Dim<D> as MonteCarlo<D>>::directions(self.contacts, self.seed)?;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(1);
        let k = self.stiffness;
        let contacts = rule
            .points()
            .iter()
            .map(|n| {
                let length = match self.radii {
                    Radii::Equal(r) => 2.0 * r,
                    Radii::Uniform { min, max } => {
                        rng.random_range(min..=max) + rng.random_range(min..=max)
                    }
                };
                Contact::new(Vector::<D>::from(*n) * length)?.with_stiffness(k.k_n, k.k_t)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Assembly::new(contacts, self.volume)
    }
}

/// The convergence of random isotropic assemblies to their continuum limit:
/// for each size $N$, [`RandomIsotropic`] assemblies of $N$ contacts in
/// $V = N$ from `seeds` seeds (seed `seed_stride·s + N` for $s = 0, 1, \dots$),
/// and the RMS over the seeds of the relative Frobenius error of the Voigt
/// tensor (eq. 16) against the limit (eq. 21),
/// $e_N = \big(\overline{\lVert\mathcal C_N - \mathcal C_\infty\rVert^2/\lVert\mathcal C_\infty\rVert^2}\big)^{1/2}$.
/// The central limit theorem predicts $e_N \propto N^{-1/2}$.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvergenceStudy {
    /// The numbers of contacts $N$.
    pub sizes: Vec<usize>,
    /// Seeds per size.
    pub seeds: u64,
    /// The seed of run $s$ at size $N$ is `seed_stride·s + N`.
    pub seed_stride: u64,
    /// The radii.
    pub radii: Radii,
    /// The stiffnesses of every contact.
    pub stiffness: ContactStiffness,
}

/// The result of a [`ConvergenceStudy`].
#[derive(Debug, Clone, PartialEq)]
pub struct Convergence {
    /// $(N, e_N)$ per size.
    pub points: Vec<(f64, f64)>,
    /// The least-squares slope $b$ of $\ln e_N$ against $\ln N$.
    pub slope: f64,
    /// $S_{xx} = \sum_i(\ln N_i - \overline{\ln N})^2$: the slope's standard
    /// deviation is $\sigma_y/\sqrt{S_{xx}}$ for a noise $\sigma_y$ of $\ln e_N$.
    pub sxx: f64,
}

impl ConvergenceStudy {
    /// Runs the study in dimension `D`.
    ///
    /// # Errors
    /// [`GranularError`] for a bad size, radius or stiffness.
    pub fn run<const D: usize, const M: usize>(&self) -> Result<Convergence, GranularError>
    where
        Dim<D>: MandelDim<M> + MonteCarlo<D>,
    {
        let k = self.stiffness;
        let mut points = Vec::new();
        for &n in &self.sizes {
            let mut ms = 0.0;
            for seed in 0..self.seeds {
                let spec = RandomIsotropic {
                    contacts: n,
                    radii: self.radii,
                    stiffness: k,
                    volume: n as f64,
                    seed: self.seed_stride * seed + n as u64,
                };
                let limit = spec.limit()?.tensor::<D, M>(&k);
                let Some(discrete) = spec.generate::<D>()?.voigt_tensor::<M>() else {
                    unreachable!("`generate` gives every contact the stiffness pair")
                };
                ms += ((discrete - limit).norm() / limit.norm()).powi(2);
            }
            points.push((n as f64, (ms / self.seeds as f64).sqrt()));
        }
        let (xs, ys): (Vec<f64>, Vec<f64>) = points.iter().map(|(n, e)| (n.ln(), e.ln())).unzip();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let (mx, my) = (mean(&xs), mean(&ys));
        let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
        let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
        Ok(Convergence {
            points,
            slope: sxy / sxx,
            sxx,
        })
    }
}
