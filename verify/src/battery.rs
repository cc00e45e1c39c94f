//! One property battery for every elasto-plastic model of the paper's §4
//! (eqs. 48–68): any [`Family`] of [`Model`]s — microplanes on any rule,
//! contact assemblies, $D = 2$ and $3$, and models added later — runs through
//! the same checks on a random law ([`LawSpec`]: both flow rules, $Y \ge 0$,
//! hardening and softening), a random strain path ([`PathSpec`]) and a random
//! rotation of path and directions ([`RotationSpec`]):
//!
//! | check | paper | after |
//! |---|---|---|
//! | consistency: the algorithmic tangent is the derivative of the update, to central differences | eqs. 54–57, 65–67 | every [smooth](check::smooth) step ([`tangent::fd_tangent_error`]) |
//! | symmetry: to rounding under associated flow (except with an open direction and $H \ne 0$: its apex moves with $\Delta\gamma$); under non-associated flow with sliding it is not | eqs. 51–52, 62–63 | every step |
//! | Kuhn–Tucker: $\Phi \le 0$, $\Delta\gamma \ge 0$, $\Phi\,\Delta\gamma = 0$ | eqs. 53, 64 | every step ([`kuhn_tucker::kuhn_tucker_step`]) |
//! | objectivity: rotating path and directions together rotates the stress (every step), the tangent and the branches (smooth steps) | — | every step |
//! | continuum tangent: the zero-step limit in the derived factor order, not in the printed one | eqs. 58, 68 | the last step, if smooth and the limit applies ([`tangent::zero_step_limit`]) |
//! | unloading: a reverse step from a sliding state leaves every sliding direction elastic, with the elastic tangent once all are | eqs. 53, 64 | the last step, if smooth and nothing ever opened |
//!
//! [`check::run_case`] runs one case and returns its figures, or the first
//! failed check with its step and measurement; [`check::Tally`] sums cases per
//! family. With the `battery` feature, `random` gives proptest strategies
//! and quickcheck `Arbitrary` impls of the three inputs, on integer grids so
//! that counterexamples shrink to short, readable numbers (the paths offset
//! by a fixed irrational [`jitter`], so that a grid point never lands exactly
//! on a branch boundary of a symmetric rule).
//!
//! The figures per family (`verify/tests/spec/battery.rs`):
//! `cargo test -p mohr-verify --test spec battery:: -- --nocapture`.
//!
//! [`tangent::fd_tangent_error`]: crate::evidence::tangent::fd_tangent_error
//! [`tangent::zero_step_limit`]: crate::evidence::tangent::zero_step_limit
//! [`kuhn_tucker::kuhn_tucker_step`]: crate::evidence::kuhn_tucker::kuhn_tucker_step

pub mod check;
#[cfg(feature = "battery")]
pub mod random;

use crate::evidence::EvidenceError;
use crate::evidence::cases::{YOUNG, path};
use mohr_core::plasticity::{ContactGroup, Flow, Law, Model};
use mohr_core::tensor::mandel;
use mohr_core::{Dim, MandelDim, MandelVector, Material, NormalTangential, Tensor2, Vector};

/// A random law, in units of the family's stiffnesses so that one
/// specification fits microplanes and contacts alike.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LawSpec {
    /// The flow rule (eqs. 51–52, 62–63).
    pub flow: Flow,
    /// Poisson's ratio in hundredths, $0 \le \nu \le 0.24$: fixes $k_T/k_N = C_T/C_N$ (eq. 44).
    pub nu_percent: u8,
    /// Friction angle in degrees, 10 to 45.
    pub friction_degrees: u8,
    /// Yield stress $Y$ in units of $10^{-4}k_N$, 0 to 10 (tractions are $\sim 10^{-3}k_N$).
    pub yield_tenthousandths: u8,
    /// Hardening modulus $H$ in hundredths of $k_T$, −50 (softening) to 100.
    pub hardening_percent: i8,
}

impl LawSpec {
    /// Poisson's ratio $\nu$.
    pub fn nu(&self) -> f64 {
        f64::from(self.nu_percent) / 100.0
    }

    /// The law with stiffnesses `k` (eqs. 48–50, 59–61): $Y$ and $H$ scaled by $k_N$ and $k_T$.
    ///
    /// # Errors
    /// [`EvidenceError::Law`] for a parameter out of range.
    pub fn law(&self, k: &NormalTangential) -> Result<Law, EvidenceError> {
        Ok(Law::new(
            k.c_n,
            k.c_t,
            f64::from(self.friction_degrees),
            f64::from(self.yield_tenthousandths) * 1e-4 * k.c_n,
            self.flow,
        )?
        .with_hardening(f64::from(self.hardening_percent) / 100.0 * k.c_t)?)
    }
}

/// A random strain path of four steps ([`path`]): pressure and deviator at
/// the first step, then three equal increments, all in hundredths of the
/// units of [`path`] (strains of order $10^{-3}$), each offset by a fixed
/// jitter ([`jitter`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PathSpec<const M: usize> {
    /// Pressure, −50 to 150.
    pub pressure: i16,
    /// Deviator of the first step, each −100 to 100.
    pub deviator: [i16; M],
    /// Increment of the later steps, each −100 to 100.
    pub increment: [i16; M],
}

impl<const M: usize> PathSpec<M> {
    /// The strains of the path, `dim` normal components carrying the pressure.
    pub fn strains(&self, dim: usize) -> Vec<MandelVector<M>> {
        let c = |x: i16, i: usize| f64::from(x) / 100.0 + jitter(i);
        path(
            c(self.pressure, 0),
            std::array::from_fn(|i| c(self.deviator[i], 1 + i)),
            std::array::from_fn(|i| c(self.increment[i], 1 + M + i)),
            dim,
        )
    }
}

/// The offset of the `i`-th field of a [`PathSpec`]: $10^{-2}$ times the
/// fractional part of $(i + 1)\sqrt 2$, less one half — below the grid's
/// step, irrational, so that no grid point (zeros above all, where shrinking
/// leads) puts a direction of a symmetric rule exactly on a branch boundary
/// (e.g. $e_N = 0$ at the apex with $Y = 0$), where the update has neither a
/// derivative nor an unloading branch. Such points have measure zero for
/// continuous data; the grid would hit them.
pub fn jitter(i: usize) -> f64 {
    (((i + 1) as f64 * std::f64::consts::SQRT_2).fract() - 0.5) * 1e-2
}

/// A rotation: 0 is the identity, any other seed
/// [`mohr_quadrature::random_rotation`]`(seed)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RotationSpec {
    /// The seed.
    pub seed: u16,
}

impl RotationSpec {
    /// The rotation $\mathbf Q$; `None` for the identity.
    pub fn matrix<const D: usize>(&self) -> Option<Tensor2<D>> {
        (self.seed != 0).then(|| {
            let q = mohr_quadrature::random_rotation::<D>(u64::from(self.seed));
            Tensor2::<D>::from_fn(|i, j| q[i][j])
        })
    }

    /// $\mathbf Q\mathbf n$ (unchanged, bit for bit, for the identity).
    pub fn vector<const D: usize>(&self, n: Vector<D>) -> Vector<D> {
        self.matrix::<D>().map_or(n, |q| q * n)
    }

    /// $\mathbf Q\boldsymbol\varepsilon\mathbf Q^T$ in Mandel form.
    pub fn strain<const D: usize, const M: usize>(&self, e: &MandelVector<M>) -> MandelVector<M>
    where
        Dim<D>: MandelDim<M>,
    {
        self.matrix::<D>().map_or(*e, |q| {
            let t: Tensor2<D> = mandel::to_tensor2(e);
            mandel::from_tensor2::<D, M>(&(q * t * q.transpose()))
        })
    }
}

/// A family of elasto-plastic models the battery runs: its stiffnesses at a
/// Poisson's ratio, and its model with a law and every direction rotated.
/// Implement it for a new model and the whole battery runs on it.
pub trait Family<const D: usize, const M: usize>
where
    Dim<D>: MandelDim<M>,
{
    /// The family in words, e.g. `"microplanes on bazant-oh:21"`.
    fn label(&self) -> String;

    /// The normal and tangential stiffnesses $(k_N, k_T)$ at Poisson's ratio `nu`.
    ///
    /// # Errors
    /// [`EvidenceError::Material`] outside the admissible range of `nu`.
    fn stiffness(&self, nu: f64) -> Result<NormalTangential, EvidenceError>;

    /// The model with `law`, every direction rotated by `rotation`.
    ///
    /// # Errors
    /// [`EvidenceError`] if the model cannot be built.
    fn model(&self, law: Law, rotation: &RotationSpec) -> Result<Model<D, M>, EvidenceError>;
}

/// Drucker–Prager microplanes (eqs. 59–67) on one of each antipodal pair of a rule,
/// moduli $C_N, C_T$ of $E$ = [`YOUNG`] (eq. 44).
#[derive(Debug, Clone)]
pub struct Microplanes<const D: usize> {
    name: String,
    points: Vec<(Vector<D>, f64)>,
}

impl<const D: usize> Microplanes<D> {
    fn on(name: &str, rule: &mohr_quadrature::Rule<D>) -> Result<Self, EvidenceError> {
        let points = rule
            .directions()?
            .iter()
            .map(|(n, w)| (Vector::<D>::from(*n), w))
            .collect();
        Ok(Self {
            name: name.to_owned(),
            points,
        })
    }

    /// The `(n, w)` pairs of the rule's directions.
    pub fn points(&self) -> &[(Vector<D>, f64)] {
        &self.points
    }
}

impl Microplanes<3> {
    /// On the sphere rule `name`, e.g. `"bazant-oh:21"`.
    ///
    /// # Errors
    /// [`EvidenceError::Quadrature`] for an unknown or non-antipodal rule.
    pub fn sphere(name: &str) -> Result<Self, EvidenceError> {
        Self::on(name, &*mohr_quadrature::sphere(name)?)
    }
}

impl Microplanes<2> {
    /// On the circle rule `name`, e.g. `"circle:12"`.
    ///
    /// # Errors
    /// [`EvidenceError::Quadrature`] for an unknown or non-antipodal rule.
    pub fn circle(name: &str) -> Result<Self, EvidenceError> {
        Self::on(name, &*mohr_quadrature::circle(name)?)
    }
}

impl<const D: usize, const M: usize> Family<D, M> for Microplanes<D>
where
    Dim<D>: MandelDim<M>,
{
    fn label(&self) -> String {
        format!("microplanes on {} (D = {D})", self.name)
    }

    fn stiffness(&self, nu: f64) -> Result<NormalTangential, EvidenceError> {
        Ok(Material::new(YOUNG, nu, 30.0).moduli()?)
    }

    fn model(&self, law: Law, rotation: &RotationSpec) -> Result<Model<D, M>, EvidenceError> {
        let points = self.points.iter().map(|(n, w)| (rotation.vector(*n), *w));
        Ok(Model::microplane(points, law)?)
    }
}

/// Frictional contacts (eqs. 48–57) with unequal branch lengths and
/// multiplicities in a volume, normal stiffness $k_N = 2\cdot10^5$.
#[derive(Debug, Clone)]
pub struct Contacts<const D: usize> {
    name: String,
    contacts: Vec<ContactGroup<D>>,
    volume: f64,
}

/// Normal stiffness of [`Contacts`].
pub const CONTACT_K_N: f64 = 2.0e5;

/// Branch length and multiplicity of the `i`-th contact: $1 + 0.1(i \bmod 3)$, $2 + (i \bmod 5)$.
fn length_multiplicity(i: usize) -> (f64, f64) {
    (1.0 + 0.1 * (i % 3) as f64, 2.0 + (i % 5) as f64)
}

impl Contacts<2> {
    /// `n` contacts at the angles $\pi(i + 0.3)/n$ in a volume of 40.
    pub fn fan(n: usize) -> Self {
        let contacts = (0..n)
            .map(|i| {
                let a = std::f64::consts::PI * (i as f64 + 0.3) / n as f64;
                let (length, multiplicity) = length_multiplicity(i);
                ContactGroup {
                    normal: [a.cos(), a.sin()],
                    length,
                    multiplicity,
                }
            })
            .collect();
        Self {
            name: format!("{n} contacts"),
            contacts,
            volume: 40.0,
        }
    }
}

impl Contacts<3> {
    /// Contacts on one of each antipodal pair of the sphere rule `name`, in a volume of 40.
    ///
    /// # Errors
    /// [`EvidenceError::Quadrature`] for an unknown or non-antipodal rule.
    pub fn sphere(name: &str) -> Result<Self, EvidenceError> {
        let rule = mohr_quadrature::sphere(name)?;
        let contacts = rule
            .directions()?
            .iter()
            .enumerate()
            .map(|(i, (n, _))| {
                let (length, multiplicity) = length_multiplicity(i);
                ContactGroup {
                    normal: *n,
                    length,
                    multiplicity,
                }
            })
            .collect();
        Ok(Self {
            name: format!("contacts on {name}"),
            contacts,
            volume: 40.0,
        })
    }
}

impl<const D: usize, const M: usize> Family<D, M> for Contacts<D>
where
    Dim<D>: MandelDim<M>,
{
    fn label(&self) -> String {
        format!("{} (D = {D})", self.name)
    }

    fn stiffness(&self, nu: f64) -> Result<NormalTangential, EvidenceError> {
        let c = Material::new(YOUNG, nu, 30.0).moduli()?;
        Ok(NormalTangential {
            c_n: CONTACT_K_N,
            c_t: CONTACT_K_N * c.c_t / c.c_n,
        })
    }

    fn model(&self, law: Law, rotation: &RotationSpec) -> Result<Model<D, M>, EvidenceError> {
        let contacts: Vec<ContactGroup<D>> = self
            .contacts
            .iter()
            .map(|c| ContactGroup {
                normal: rotation.vector(Vector::<D>::from(c.normal)).into(),
                ..*c
            })
            .collect();
        Ok(Model::assembly(&contacts, self.volume, law)?)
    }
}
