//! The material-point driver: runs a [`LoadPath`] on a [`Model`] with mixed
//! stress/strain control, solving for the free strain components by Newton's
//! method with the consistent tangent, and records a [`History`].
//!
//! ```
//! use mohr_core::driver::{drive, standard, Options};
//! use mohr_core::plasticity::{Flow, Law, Model};
//! use mohr_core::{Isotropic, NormalTangential, Vector};
//!
//! let c = NormalTangential::from_isotropic(&Isotropic::from_young_poisson(30000.0, 0.2)?)?;
//! let law = Law::new(c.c_n, c.c_t, 30.0, 0.0, Flow::NonAssociated)?;
//! let rule = mohr_quadrature::sphere("bazant-oh:21")?;
//! let model = Model::microplane_on_rule(rule.directions()?, law)?;
//! let path = standard::plane_strain_uniaxial_compression(-1e-3, 10, 0);
//! let history = drive(&model, &path, &Options::default())?;
//! assert_eq!(history.records.len(), 10);
//! println!("{}", history.to_csv());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod distribution;
mod history;
mod newton;
mod path;

pub use distribution::{Distribution, DistributionError, Measure, Peak, angle_to_axis};
pub use history::{History, Record};
pub use newton::{DriveError, Options, drive, drive_into, drive_observed};
pub use path::{
    LoadPath, PathError, Resolved, Segment, component_names, from_mandel, standard, to_mandel,
};

#[doc(no_inline)]
pub use crate::plasticity::Model;
