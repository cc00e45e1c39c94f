//! Verification at a glance: the measurements behind the tests of the
//! elasto-plastic models of the paper's §4 (eqs. 48–68), as library
//! functions that return the figure, the tolerance it must meet and where
//! that tolerance comes from. The tests (`verify/tests/spec/evidence.rs`) assert
//! them and the report prints them — one computation for both.
//!
//! | check | paper | item |
//! |---|---|---|
//! | algorithmic tangent vs central differences | eqs. 54–57, 65–67 | [`tangent::fd_tangent_error`] |
//! | symmetry under associated, asymmetry under non-associated flow | eqs. 51–52, 62–63 | [`tangent::tangent_symmetry`] |
//! | zero-step limit of the algorithmic tangent vs the continuum one, derived and printed factor order | eqs. 58, 68 | [`tangent::zero_step_limit`], [`mohr_core::plasticity::FactorOrder`] |
//! | Newton residuals and the observed order of convergence | §4.3 driver | [`newton::newton_orders`], [`newton::observed_order`] |
//! | contacts on a rule's directions vs Drucker–Prager microplanes with $Y = 0$ | Table 2 | [`table2::table2_agreement`] |
//! | $\Phi \le 0$, $\Delta\gamma \ge 0$, $\Phi\,\Delta\gamma = 0$ after every step | eqs. 53, 64 | [`kuhn_tucker::kuhn_tucker_path`] |
//!
//! The functions are generic over the dimension and take a
//! [`Model`](mohr_core::plasticity::Model); the property battery
//! ([`crate::battery`]) runs them on random laws, paths, rules and rotations
//! of any model family. [`cases`] holds the materials and strain paths of the
//! tests, and [`glance`] runs every check on them, as the report shows them.
//! Everything here is deterministic: fixed paths, no random numbers.

pub mod cases;
pub mod glance;
pub mod kuhn_tucker;
pub mod newton;
pub mod table2;
pub mod tangent;

use thiserror::Error;

/// Which side of its tolerance a figure must lie on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// `value < tolerance`: an error that must be small.
    Below,
    /// `value ≤ tolerance`.
    AtMost,
    /// `value > tolerance`: a difference that must be seen (e.g. the asymmetry
    /// of a non-associated tangent, or the error of the printed factor order).
    Above,
    /// `value ≥ tolerance`.
    AtLeast,
}

impl Bound {
    /// The relation as a symbol, e.g. `"<"`.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Below => "<",
            Self::AtMost => "≤",
            Self::Above => ">",
            Self::AtLeast => "≥",
        }
    }
}

/// One measured figure with the tolerance it must meet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    /// The figure (relative unless the check says otherwise).
    pub value: f64,
    /// The side of [`Measurement::tolerance`] it must lie on.
    pub bound: Bound,
    /// The tolerance.
    pub tolerance: f64,
    /// Where the tolerance comes from, in one sentence.
    pub basis: &'static str,
}

impl Measurement {
    /// Whether the figure meets its tolerance (a NaN never does).
    pub fn holds(&self) -> bool {
        let (v, t) = (self.value, self.tolerance);
        match self.bound {
            Bound::Below => v < t,
            Bound::AtMost => v <= t,
            Bound::Above => v > t,
            Bound::AtLeast => v >= t,
        }
    }
}

/// Why a measurement could not be taken: its setting does not show what it
/// is meant to (the case was chosen badly), or a model could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EvidenceError {
    /// No direction slides at the state, so the plastic part of a tangent is not exercised.
    #[error(
        "no direction slides at the state of {check}; choose a path that reaches the cone (e.g. compression with shear)"
    )]
    NoSliding {
        /// The check.
        check: &'static str,
    },
    /// A step of the zero-step limit changed the set of sliding and open directions.
    #[error(
        "the step t = {t:e} along the path changed the branch set; the zero-step limit needs a smooth neighbourhood: choose a state farther from a branch boundary"
    )]
    BranchSetChanged {
        /// The step length along the path direction.
        t: f64,
    },
    /// A direction is open while the yield stress hardens or softens.
    #[error(
        "direction {index} is open with H = {hardening}: its apex moves with H, which no rate form of the continuum tangent carries; choose a path that opens nothing, or H = 0"
    )]
    OpenWithHardening {
        /// The open direction.
        index: usize,
        /// The hardening modulus.
        hardening: f64,
    },
    /// No plastic step of a driven path took enough iterations above rounding for an order.
    #[error(
        "no plastic step took 3 or more Newton iterations with residuals above {floor:e}; tighten Options::tolerance"
    )]
    NoOrder {
        /// The rounding floor of the residuals.
        floor: f64,
    },
    /// A quadrature rule could not be built.
    #[error(transparent)]
    Quadrature(#[from] mohr_quadrature::QuadratureError),
    /// The material constants are not admissible.
    #[error(transparent)]
    Material(#[from] mohr_core::MaterialError),
    /// A law could not be built.
    #[error(transparent)]
    Law(#[from] mohr_core::plasticity::LawError),
    /// A model could not be built.
    #[error(transparent)]
    Geometry(#[from] mohr_core::plasticity::GeometryError),
    /// A path could not be driven.
    #[error(transparent)]
    Drive(#[from] mohr_core::driver::DriveError),
}
