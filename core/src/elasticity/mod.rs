//! Linear elasticity of the homogenized material: the isotropic tensor and
//! its engineering constants (eqs. 21, 40), and the microplane moduli with
//! their relation to those constants (eqs. 40–44, the V–D–T split).
//!
//! | paper | item |
//! |---|---|
//! | eq. 21, 40: $\mathcal C = 3\lambda\mathcal I^{vol} + 2\mu\mathcal I$ | [`isotropic`] |
//! | eqs. 40–44 and the V–D–T split | [`moduli`] |

pub mod isotropic;
pub mod moduli;

pub use isotropic::{Isotropic, IsotropicFit, ModuliError};
pub use moduli::{NormalTangential, SplitError};
