//! Elasto-plasticity of directions (the paper's §4): frictional contacts
//! (eqs. 48–58) and Drucker–Prager microplanes (eqs. 59–68) as one model.
//!
//! | paper | item |
//! |---|---|
//! | eqs. 48, 59: $e = e^{el} + e^{pl}$ | [`State`] (plastic parts per direction) |
//! | eqs. 49, 60: $s_N = k_N e^{el}_N$, $\mathbf s_T = k_T\mathbf e^{el}_T$ | [`kernel::return_map`] |
//! | eqs. 50, 61: $\Phi = \lVert\mathbf s_T\rVert - \tan\varphi\,p - Y$ ($p$ compression positive) | [`Law::yield_function`], [`compressive`] |
//! | eqs. 51–52, 62–63: $\boldsymbol\nu$, $\boldsymbol\mu$, associated / non-associated | [`Flow`], [`Law::mu_n`] |
//! | eqs. 53, 64: Kuhn–Tucker | [`Model::kuhn_tucker`] |
//! | eqs. 54–55, 65–66: $\dot\gamma = \frac1h\boldsymbol\nu\mathsf C\mathsf P:\dot{\boldsymbol\varepsilon}$, $h = \boldsymbol\nu\mathsf C\boldsymbol\mu$ | [`kernel`] (closed-form $\Delta\gamma$) |
//! | eq. 57, 67: homogenized stress | [`Model::stress`] |
//! | eq. 58, 68: continuum tangent (factor order corrected) | [`Model::continuum_tangent`], [`FactorOrder`] |
//! | — : algorithmic tangent of the return map | [`Model::stress_tangent`] |
//! | — : the checked update (non-finite strain or result refused) | [`Model::try_stress`], [`Model::try_stress_tangent`], [`UpdateError`] |
//! | eqs. 47, 60 with direction-dependent moduli $C_N(\mathbf n)$, $C_T(\mathbf n)$; eq. 16 with every contact's own $(k_N, k_T)$ | [`Model::microplane_directional`], [`Model::from_network`], [`Law::with_stiffnesses`] |
//! | Table 2: both models are one | [`Model::microplane`], [`Model::assembly_on_rule`]; stiffnesses mapped by [`crate::granular::continuum::Packing::from_microplane`] |
//!
//! Tension positive throughout; the paper's compression-positive normal force
//! enters only through [`compressive`].
//!
//! One job per file: [`law`] (the per-direction law), [`kernel`] (the return
//! map of one direction and its tangent factors), [`model`] (building a
//! [`Model`] from a rule or contact groups), [`state`], the vectorised update
//! ([`Model::stress`], [`Model::stress_tangent`], [`Model::dispatch`]),
//! [`tangent`] (the algorithmic corrections and [`Model::continuum_tangent`]),
//! [`checked`] (the update that refuses non-finite input), [`kuhn_tucker`], and [`batch`] (many material points in parallel).

pub mod batch;
pub mod checked;
pub mod kernel;
pub mod kuhn_tucker;
pub mod law;
pub mod model;
pub mod state;
pub mod tangent;
mod update;

pub use checked::{UpdateError, all_finite, all_finite_in};
pub use kernel::{Branch, LocalTangent, Response};
pub use kuhn_tucker::KuhnTucker;
pub use law::{Flow, Law, LawError, compressive};
pub use model::{ContactGroup, GeometryError, Model};

/// The model in three dimensions (Mandel size 6).
pub type Model3 = Model<3, 6>;
/// The model in two dimensions (Mandel size 3).
pub type Model2 = Model<2, 3>;
/// The state of a [`Model3`].
pub type State3 = State<3>;
/// The state of a [`Model2`].
pub type State2 = State<2>;
pub use state::{Committed, State};
pub use tangent::FactorOrder;
pub use update::Dispatch;
