//! Certified quadrature rules on the circle $S^1$ and the sphere $S^2$.
//!
//! Every rule stores unit points and weights summing to one (a mean over the
//! sphere, the paper's eq. 45 divided by $|S^{D-1}|$). Its degree of exactness
//! is certified by the test suite (`tests/certification/`) with a
//! [`Certificate`]: every spherical harmonic of degree $1\le l\le p$ integrates
//! to zero within $10^{-14}$ and degree $p+1$ does not.
//!
//! ```
//! let rule = mohr_quadrature::sphere("lebedev:17").unwrap();
//! // ⟨n_x² n_y²⟩ = 1/15 over the sphere.
//! let m = rule.integrate(|n| n[0] * n[0] * n[1] * n[1]);
//! assert!((m - 1.0 / 15.0).abs() < 1e-15);
//! // Microplane integrands are even in n: use the 55 directions of the 110 points.
//! assert_eq!(rule.directions().unwrap().len(), 55);
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod accumulate;
pub mod certificate;
mod circle;
pub mod error;
mod fibonacci;
pub mod harmonics;
mod icosahedral;
pub mod lebedev;
pub mod microplane;
pub mod octahedral;
pub mod random;
mod refine;
pub mod registry;
pub mod rule;

pub use accumulate::Accumulate;
pub use certificate::{Certificate, CertificateError};
pub use error::QuadratureError;
pub use octahedral::OctOrbit;
pub use random::random_rotation;
pub use registry::{
    RuleInfo, circle, circle_by_degree, circle_rules, circle_table, sphere, sphere_by_degree,
    sphere_rules, sphere_table,
};
pub use rule::{Meta, Rule};
