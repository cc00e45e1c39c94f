//! The tensor core of mohr: tensors generic over the dimension `D`, the
//! projections of the paper's eq. 5, fabric integrals (eqs. 6–7), isotropic
//! elasticity, and the Mandel fast path used by the constitutive models.
//!
//! Conventions: tension positive; means over the unit sphere use weights that
//! sum to one, so the paper's $\frac{3}{4\pi}\int_\Omega d\Omega$ is
//! $D\sum_c w_c$.
//!
//! | paper | item |
//! |---|---|
//! | eq. 4, 29: $\varepsilon_N = \mathbf N:\boldsymbol\varepsilon$, $\boldsymbol\varepsilon_T = \mathbf T:\boldsymbol\varepsilon$ | [`projection`] |
//! | eq. 5: $\mathbf N = \mathbf n\otimes\mathbf n$, $\mathbf T = \mathbf n\cdot\mathcal I - \mathbf n\otimes\mathbf n\otimes\mathbf n$ | [`projection::normal`], [`projection::tangential`] |
//! | eqs. 6–7: fabric integrals | [`fabric`] |
//! | eq. 21, 40: $\mathcal C = 3\lambda\mathcal I^{vol} + 2\mu\mathcal I$ | [`isotropic`] |
//! | eqs. 1–4, 8–9: Voigt contact kinematics and forces | [`granular::Contact`] |
//! | eq. 12: $\boldsymbol\sigma = \frac1V\sum_c[\mathbf f^c\otimes\mathbf l^c]^{sym}$ (sign: [`granular::dem_to_mohr`]) | [`granular::Assembly::stress`] |
//! | eqs. 15–16: Voigt stress and tensor | [`granular::Assembly::voigt_stress`], [`granular::Assembly::homogenize`] |
//! | eqs. 17–25: continuum limit, $k = \frac{DV}{4Nr^2}C$ | [`granular::Packing`] |
//! | eqs. 30, 36, 46–47: elastic microplanes | [`microplane::elastic`] |
//! | eqs. 40–44 and the V–D–T split | [`moduli`] |
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod check;
pub mod dem;
pub mod driver;
pub mod fabric;
pub mod granular;
pub mod isotropic;
pub mod mandel;
pub mod material;
pub mod microplane;
pub mod moduli;
pub mod plasticity;
pub mod projection;
pub mod tensor2;
pub mod tensor3;
pub mod tensor4;

pub use isotropic::{Isotropic, IsotropicFit, ModuliError};
pub use mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
pub use material::{Material, MaterialError};
pub use moduli::{NormalTangential, SplitError};
pub use tensor2::{Tensor2, Vector};
pub use tensor3::Tensor3;
pub use tensor4::Tensor4;
