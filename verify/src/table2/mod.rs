//! Table 2 of the paper, derived: the frictional granular assembly (eqs. 48–58)
//! and the elasto-plastic microplane model (eqs. 59–68) row by row, and the
//! proof that the mapping of eqs. 24/43, $k = \frac{D}{4}\frac{V}{Nr^2}\,C$
//! ([`mapping_factor`]), makes them one model.
//!
//! **Symbolically** ([`Table2::derive`]): every granular quantity of a row is a
//! [`Factor`] $c\,m$ (rational times [`Monomial`]) times the microplane one,
//! composed from three exact pieces — the branch length $\lVert\mathbf l\rVert = 2r$,
//! the mapping $k = a\,C$ and the contact sum $\frac1V\sum_c = \frac NV\langle\cdot\rangle$
//! (eq. 17): $\Delta\mathbf l = 2r\,\mathbf t_\varepsilon$ (also its elastic and plastic
//! parts), $\mathbf f = 2ra\,\mathbf t_\sigma$, $\Phi$ likewise (it is homogeneous of
//! degree one in the force, with $Y = 0$), the normals and flow directions equal,
//! $h_{gran} = a\,h_{mp}$, $\dot\gamma_{gran} = 2r\,\dot\gamma_{mp}$ (from eq. 54 and,
//! independently, from eq. 52), and the stress (eqs. 57, 67) and tangent (eqs. 58, 68)
//! factors reduce to exactly $1$ against the microplane weight $D$.
//!
//! **At states** ([`StateCheck`]): both columns are evaluated by one generic code
//! path ([`Scalar`]) at a state of one contact per direction, and each granular row
//! compared with its factor, evaluated at $(N, r, V)$, times the microplane row.
//! Which identity is which ([`Identity`]):
//! - exact at every rational state — kinematics, split, contact/plane law, stress
//!   (polynomial in the state);
//! - exact at states whose tangential stresses have rational norms, to rounding
//!   otherwise — yield function, normals, flow rule, multiplier, tangent (they go
//!   through $\lVert\boldsymbol\sigma_T\rVert$). [`StateCheck::exact`] takes rational
//!   unit directions with rational orthonormal tangent frames (Cayley rotations) and
//!   tangential strains of rational norm, and $\tan\varphi = 3/4$; every row then
//!   agrees exactly. [`StateCheck::rounding`] takes irrational norms and
//!   $\varphi = 30°$ in `f64`; the rows agree to rounding
//!   ([`ROUNDING_TOLERANCE`]). The models of mohr-core agree step by step to
//!   rounding as well ([`crate::evidence::table2`](mod@crate::evidence::table2)).
//!
//! The same states show the corrected factor order of eqs. 58/68
//! (docs/corrections.md): the tangent with $\boldsymbol\mu$ left and
//! $\boldsymbol\nu$ right reproduces the stress rate of the flow rule exactly; the
//! printed order misses it under non-associated flow ([`StateCheck::printed_rate`]).

mod check;
mod scalar;
mod state;
#[cfg(test)]
mod tests;

use num_rational::BigRational;
use num_traits::One;

use crate::ExactError;
use crate::symbolic::{Monomial, Symbol};
use crate::table1::{
    Model, granular_mapped, granular_weight, mapping_factor, microplane_weight, model_forms,
};

pub use check::{ROUNDING_TOLERANCE, StateCheck};
pub use scalar::Scalar;

/// A rational number times a [`Monomial`], $c\,m$, e.g. $\frac32\frac{V}{Nr}$.
pub type Factor = (BigRational, Monomial);

pub(super) fn times(a: &Factor, b: &Factor) -> Factor {
    (&a.0 * &b.0, a.1.mul(&b.1))
}

pub(super) fn over(a: &Factor, b: &Factor) -> Factor {
    (&a.0 / &b.0, a.1.mul(&b.1.inv()))
}

pub(super) fn unit() -> Factor {
    (BigRational::one(), Monomial::one())
}

/// How an identity of Table 2 holds at a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Identity {
    /// Polynomial in the state: exact in rational arithmetic at every rational state.
    Exact,
    /// Through $\lVert\boldsymbol\sigma_T\rVert$: exact at states whose tangential
    /// stresses have rational norms, to rounding otherwise.
    RationalNorms,
}

/// The rows of Table 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    /// $\Delta\mathbf l = \lVert\mathbf l\rVert\,\mathbf t_\varepsilon$ (eqs. 4, 29).
    Kinematics,
    /// Elastic–plastic split (eqs. 48, 59).
    Split,
    /// Contact / plane law on the elastic part (eqs. 49, 60).
    Law,
    /// Yield function (eqs. 50, 61).
    Yield,
    /// Normals to the yield function and flow directions (eqs. 51, 62).
    Normals,
    /// Flow rule: the plastic increment $\dot\gamma\boldsymbol\mu$ (eqs. 52, 63).
    Flow,
    /// Plastic multiplier and $h$ (eqs. 54–55, 65–66).
    Multiplier,
    /// Homogenized stress (eqs. 57, 67).
    Stress,
    /// Tangent operator (eqs. 58, 68), in the corrected factor order.
    Tangent,
}

impl Row {
    /// All rows, in the table's order.
    pub const ALL: [Row; 9] = [
        Row::Kinematics,
        Row::Split,
        Row::Law,
        Row::Yield,
        Row::Normals,
        Row::Flow,
        Row::Multiplier,
        Row::Stress,
        Row::Tangent,
    ];

    /// The label with the paper's equations.
    pub fn label(self) -> &'static str {
        match self {
            Row::Kinematics => "Kinematics (eqs. 4, 29)",
            Row::Split => "Elastic–plastic split (eqs. 48, 59)",
            Row::Law => "Contact / plane law (eqs. 49, 60)",
            Row::Yield => "Yield function (eqs. 50, 61)",
            Row::Normals => "Normals (eqs. 51, 62)",
            Row::Flow => "Flow rule (eqs. 52, 63)",
            Row::Multiplier => "Multiplier (eqs. 53–55, 64–66)",
            Row::Stress => "Homogenized stress (eqs. 57, 67)",
            Row::Tangent => "Tangent operator (eqs. 58, 68)",
        }
    }

    /// How the row's identity holds (see [`Identity`]).
    pub fn identity(self) -> Identity {
        match self {
            Row::Kinematics | Row::Split | Row::Law | Row::Stress => Identity::Exact,
            _ => Identity::RationalNorms,
        }
    }
}

/// Table 2 derived in dimension $D$: the factor of every row and the verdict.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Table2 {
    /// The dimension $D$.
    pub dim: usize,
    /// $a$ with $k = a\,C$ (eqs. 24 vs 43).
    pub mapping: Factor,
    /// The branch length $\lVert\mathbf l\rVert = 2r$.
    pub branch: Factor,
    /// Per row, the factor $c\,m$ with granular $= c\,m\,\cdot$ microplane (for
    /// [`Row::Multiplier`] that of $\dot\gamma$; for the stress and the tangent
    /// relative to the microplane weight, so $1$ means the same tensor).
    pub factors: Vec<(Row, Factor)>,
    /// $h_{gran} = c\,m\,h_{mp}$ (eq. 55 vs 66).
    pub h: Factor,
    /// $\dot\gamma$ from the flow rule (eq. 52 with $\Delta\mathbf l^{pl} = 2r\,\boldsymbol\varepsilon^{pl}$).
    pub gamma_from_flow: Factor,
    /// Whether the two columns are one model: the stress and tangent factors are
    /// $1$, $\dot\gamma$ of eq. 54 equals that of the flow rule, and the elastic
    /// tensors of Table 1 coincide under the mapping.
    pub equivalent: bool,
}

impl Table2 {
    /// Derives [`Table2`] in dimension `dim` (2 or 3).
    ///
    /// # Errors
    /// As [`mapping_factor`] (e.g. [`ExactError::UnsupportedDim`] for $D < 2$).
    pub fn derive(dim: usize) -> Result<Self, ExactError> {
        let a = mapping_factor(dim)?;
        let branch = (
            BigRational::from_integer(2.into()),
            Monomial::new([(Symbol::R, 1)]),
        );
        let per_volume = (
            BigRational::one(),
            Monomial::new([(Symbol::N, 1), (Symbol::V, -1)]),
        );
        let weight = microplane_weight(dim);
        // Δl = ‖l‖ t_ε, and the state maps as Δl^pl = ‖l‖ ε^pl, so Δl^el = ‖l‖ ε^el.
        let kinematics = branch.clone();
        let split = branch.clone();
        // f = k Δl^el = a C ‖l‖ ε^el.
        let law = times(&a, &split);
        // Φ = ‖f_T‖ − tan φ f_N is homogeneous of degree one in f (Y = 0).
        let yield_fn = law.clone();
        // ν = ∂Φ/∂f: Φ_gran(f) = c Φ_mp(f/c) with c the law's factor.
        let normals = over(&yield_fn, &law);
        // Flow: Δl^pl = γ μ (eq. 52), ε^pl = γ μ (eq. 63), same μ.
        let gamma_from_flow = over(&split, &normals);
        // h = ν k μ (eq. 55) vs ν C μ (eq. 66).
        let h = times(&times(&normals, &a), &normals);
        // γ̇ = ‖l‖/h [ν k ...] : ε̇ (eq. 54) vs 1/h [ν C ...] : ε̇ (eq. 65).
        let gamma = times(&over(&branch, &h), &times(&normals, &a));
        // σ = 1/V Σ ‖l‖ [f ⊗ n]^sym (eq. 57) vs D⟨[t ⊗ n]^sym⟩ (eq. 67).
        let stress = over(&times(&times(&per_volume, &branch), &law), &weight);
        // 1/V Σ ‖l‖²/h [k μ ...] ⊗ [ν k ...] (eq. 58) vs D⟨1/h [C μ ...] ⊗ [ν C ...]⟩ (eq. 68).
        let plastic = over(&times(&times(&a, &normals), &times(&a, &normals)), &h);
        let tangent = over(
            &times(&times(&per_volume, &times(&branch, &branch)), &plastic),
            &weight,
        );
        let elastic = over(&times(&granular_weight(), &a), &weight);
        let flow = times(&gamma_from_flow, &normals);
        let equivalent = stress == unit()
            && tangent == unit()
            && elastic == unit()
            && gamma == gamma_from_flow
            && granular_mapped(dim)? == model_forms(Model::Microplane, dim)?;
        let factors = vec![
            (Row::Kinematics, kinematics),
            (Row::Split, split),
            (Row::Law, law),
            (Row::Yield, yield_fn),
            (Row::Normals, normals),
            (Row::Flow, flow),
            (Row::Multiplier, gamma),
            (Row::Stress, stress),
            (Row::Tangent, tangent),
        ];
        Ok(Self {
            dim,
            mapping: a,
            branch,
            factors,
            h,
            gamma_from_flow,
            equivalent,
        })
    }

    /// The factor of `row`.
    pub fn factor(&self, row: Row) -> &Factor {
        let k = Row::ALL.iter().position(|r| *r == row).unwrap_or(0);
        &self.factors[k].1
    }
}
