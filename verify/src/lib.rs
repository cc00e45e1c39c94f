//! The verification layer of mohr: the paper's fabric identities (eqs. 5–7 of
//! Kuhl, D'Addetta, Herrmann & Ramm 2000) proved in exact rational arithmetic
//! and checked numerically, reusable by the tests of every crate.
//!
//! Means are over the unit sphere $S^{D-1}$ with weights summing to one, so the
//! paper's $\frac{3}{4\pi}\int_\Omega d\Omega$ is $D\langle\cdot\rangle$.
//!
//! | paper | item |
//! |---|---|
//! | moments $\langle n_1^{a_1}\cdots n_D^{a_D}\rangle$ | [`moments::sphere_moment`] |
//! | eq. 5: $\mathcal I$, $\mathbf N = \mathbf n\otimes\mathbf n$, $\mathbf T = \mathbf n\cdot\mathcal I - \mathbf n\otimes\mathbf n\otimes\mathbf n$ | [`tensor::identity_sym`], [`fabric`] |
//! | eq. 6: $D\langle 1\rangle = D$, $D\langle\mathbf n\otimes\mathbf n\rangle = \mathbf 1$, $D\langle\mathbf n^{\otimes 4}\rangle$ | [`fabric::fabric_tensor`] |
//! | eq. 7: $D\langle\mathbf N\otimes\mathbf N\rangle = \frac{D\,\mathcal I^{vol} + 2\,\mathcal I}{D+2}$, $D\langle\mathbf T^T\cdot\mathbf T\rangle = \frac{D(\mathcal I - \mathcal I^{vol})}{D+2}$ | [`fabric::mean_nn`], [`fabric::mean_tt`], [`coefficients::fabric_coefficients`] |
//! | numeric check of any rule against eqs. 6–7 | [`numeric::check_fabric`] |
//! | eqs. 16–22, 38–41: $\mathcal C$, $\lambda$, $\mu$ of both models as exact linear forms | [`table1::model_forms`] |
//! | eqs. 24 vs 43: $k = \frac D4\frac{V}{Nr^2}C$ ($\frac34$ for $D = 3$, $\frac12$ for $D = 2$) | [`table1::mapping_factor`], [`table1::granular_mapped`] |
//! | eqs. 23, 42: $E$, $\nu$; eqs. 24–25, 43–44: inverses | [`table1::model_engineering`], [`table1::inverse`], [`table1::inverse_per_e`] |
//! | Table 1 as Markdown | [`markdown::table1_markdown`], [`Table1::derive`] |
//! | eqs. 48–58 vs 59–68, Table 2: each row's factor under $k = \frac D4\frac{V}{Nr^2}C$, exact and at states | [`Table2::derive`], [`table2::StateCheck`], [`markdown::table2_markdown`] |
//! | §4.3, Figs. 9–11: the elasto-plastic example and the paper's statements on it | [`example43`] |
//! | Fig. 4: $C_N/E$, $C_T/E$ over $\nu$ | [`fig4::fig4_rows`], [`fig4::fig4_csv`] |
//! | V–D–T split (Bažant–Gambarova; Carol–Jirásek–Bažant 2001) | [`vdt::vdt_relations`], [`vdt::vdt_from_lame`] |
//! | eqs. 53–68, Table 2: tangents, Kuhn–Tucker, Newton order as measurements with their tolerances | [`evidence`] |
//! | eq. 16 = eq. 47 calibrated (issue 11): the order-$K$ deviatoric expansion of a rational network reproduces its Voigt tensor exactly for $K \ge 4$ | [`network::voigt_comparison`], [`network::Expansion`], [`network::deviator`], [`network::RationalNetwork`] |
//! | eqs. 47–67 with $C_N(\mathbf n)$, $C_T(\mathbf n)$ calibrated from a network (issue 11): the plastic response against the discrete network, measured | [`plastic::compare`], [`plastic::plastic_convergence_markdown`] |
//! | eqs. 48–68: one property battery for every elasto-plastic model (random laws, paths, rules, rotations) | [`battery`] |
//!
//! The coefficients are derived, never typed in: each entry of a tensor product
//! is expanded into a polynomial in $\mathbf n$, averaged with the exact
//! moments, and the result projected onto $\mathcal I^{vol}$ and $\mathcal I$
//! with an exactly zero residual. For $D = 3$ this gives the paper's
//! $\tfrac35\mathcal I^{vol} + \tfrac25\mathcal I$ and
//! $-\tfrac35\mathcal I^{vol} + \tfrac35\mathcal I$; for $D = 2$,
//! $\tfrac12\mathcal I^{vol} + \tfrac12\mathcal I$ and $-\tfrac12\mathcal I^{vol} + \tfrac12\mathcal I$.
//!
//! ```
//! use mohr_verify::{check_fabric, fabric_coefficients};
//!
//! let c = fabric_coefficients(3)?;
//! assert_eq!((c.ttt.vol.to_string(), c.ttt.sym.to_string()), ("-3/5".into(), "3/5".into()));
//! assert!(c.all_hold());
//!
//! // Eight equally spaced directions integrate the D = 2 fabric exactly.
//! let rule = (0..8).map(|k| {
//!     let t = std::f64::consts::PI * f64::from(k) / 4.0;
//!     ([t.cos(), t.sin()], 0.125)
//! });
//! assert!(check_fabric(rule).max_deviation() < 1e-13);
//! # Ok::<(), mohr_verify::ExactError>(())
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod battery;
pub mod coefficients;
pub mod decimal;
pub mod engineering;
mod error;
pub mod evidence;
pub mod example43;
pub mod fabric;
pub mod fig4;
pub mod markdown;
pub mod moments;
pub mod network;
pub mod numeric;
pub mod plastic;
mod poly;
pub mod ratio;
pub mod symbolic;
pub mod table1;
pub mod table2;
pub mod tensor;
#[cfg(test)]
mod test_util;
pub mod vdt;

pub use coefficients::{
    DerivationCheck, FabricCoefficients, IsotropicPair, IsotropicProjection, fabric_coefficients,
    fabric_coefficients_any_dim, project_isotropic,
};
pub use error::ExactError;
pub use evidence::{Bound, EvidenceError, Measurement};
pub use example43::{Example43, Example43Error};
pub use fabric::{fabric_tensor, mean_nn, mean_tt};
pub use fig4::{Fig4Row, fig4_csv, fig4_rows};
pub use markdown::{Table1, table1_markdown, table2_markdown};
pub use moments::sphere_moment;
pub use numeric::{FabricCheck, MAX_CHECK_DIM, check_fabric, tangential_strain};
pub use table2::Table2;
pub use tensor::{ExactTensor, FullTensor};
pub use vdt::{VdtModuli, VdtRelations, vdt_from_lame, vdt_relations, vdt_to_lame};
