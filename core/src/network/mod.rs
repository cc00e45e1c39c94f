//! The contact distribution of a granular network and the calibration of
//! anisotropic microplane models from it (issue 11; the paper's closing
//! "discrete values of a contact distribution function"), generic over $D = 2, 3$.
//!
//! | job | module | math |
//! |---|---|---|
//! | symmetric tensors of any order, traceless parts | [`symmetric`] | harmonic projection |
//! | weighted fabric tensors of order 0–6; eq. 16 in terms of them | [`fabric`] | $\mathbf F^{(k)}_w = \sum_cw_c(\mathbf n^c)^{\otimes k}$ |
//! | the deviatoric expansion (Kanatani's third kind) | [`expansion`] | $\mathbf D_{(k)} = \frac{D(D+2)\cdots(D+2k-2)}{k!}\operatorname{dev}\mathbf F^{(k)}$ |
//! | discrete values on a rule (Voronoi cells) | [`binning`] | $W_d = \sum_{c\in\text{cell }d}w_c$ |
//! | moduli $C_N(\mathbf n_d)$, $C_T(\mathbf n_d)$; the model's Voigt tensor; the identity | [`calibration`] | eqs. 16, 47 |
//! | branch-length and radius distributions | [`statistics`] | |
//! | errors | [`error`] | |
//!
//! ```
//! use mohr_core::granular::{ContactStiffness, Radii, RandomIsotropic};
//! use mohr_core::network::{calibration, Network, Order};
//! use mohr_quadrature::sphere;
//!
//! let assembly = RandomIsotropic {
//!     contacts: 500,
//!     radii: Radii::Uniform { min: 0.5, max: 1.0 },
//!     stiffness: ContactStiffness { k_n: 1.0, k_t: 0.4 },
//!     volume: 500.0,
//!     seed: 1,
//! }
//! .generate::<3>()?;
//! let network = Network::new(&assembly)?;
//! let fabric = network.fabric();
//! // Order 4 on a rule of degree ≥ 4 + 4 (lebedev:9): the model's tensor is eq. 16.
//! let rule = sphere("lebedev:9")?;
//! let moduli = calibration::from_expansion(&fabric, Order::Four, &rule)?;
//! let model = calibration::model_voigt::<3, 6>(&moduli);
//! let voigt = assembly.voigt_tensor::<6>().expect("every contact has stiffnesses");
//! assert!((model - voigt).norm() <= 1e-12 * voigt.norm());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod binning;
pub mod calibration;
pub mod error;
pub mod expansion;
pub mod fabric;
pub mod statistics;
pub mod symmetric;

pub use binning::{Bin, Binning};
pub use calibration::{
    Calibration, from_bins, from_expansion, model_voigt, relative_difference, required_degree,
};
pub use error::{NetworkError, Weighting};
pub use expansion::{Expansion, Order};
pub use fabric::{DirectionSource, Moments, Network, NetworkFabric};
pub use statistics::{Histogram, Summary};
pub use symmetric::SymmetricTensor;
