//! The discrete granular model (paper §2): linear-elastic contacts under
//! Voigt's hypothesis.
//!
#![doc = include_str!("doc.md")]

pub mod assembly;
pub mod contact;
pub mod continuum;
pub mod random;
pub mod voigt;

pub use assembly::{Assembly, Cell, ForceStats, ForceStress};
pub use contact::{Contact, GranularError, dem_to_mohr};
pub use continuum::{ContactStiffness, Packing};
pub use random::{Convergence, ConvergenceStudy, MonteCarlo, Radii, RandomIsotropic};
pub use voigt::Homogenized;
