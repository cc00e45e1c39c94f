//! The material-point driver: runs a [`LoadPath`] on a [`Model`] with mixed
//! stress/strain control, solving for the free strain components by Newton's
//! method with the consistent tangent, and records a [`History`].
//!
//! ```
//! use mohr_core::Material;
//! use mohr_core::driver::{drive, standard, Options};
//! use mohr_core::plasticity::Model;
//!
//! // E = 30000, ν = 0.2, φ = 30°; Y = 0 and non-associated flow by default.
//! let law = Material::new(30000.0, 0.2, 30.0).law()?;
//! let rule = mohr_quadrature::sphere("bazant-oh:21")?;
//! let model = Model::microplane_on_rule(rule.directions()?, law)?;
//! let path = standard::plane_strain_uniaxial_compression(-1e-3, 10, 0);
//! let mut sliding = Vec::new();
//! let history = drive(
//!     &model,
//!     &path,
//!     &Options::default(),
//!     Some(&mut |record, _state| sliding.push(record.sliding)),
//! )?;
//! assert_eq!(history.records.len(), 10);
//! assert_eq!(sliding.len(), 10);
//! println!("{}", history.to_csv());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod distribution;
mod history;
mod newton;
mod options;
mod path;
mod scale;

pub use distribution::{Distribution, DistributionError, Measure, Peak, angle_to_axis};
pub use history::{History, Record};
pub use newton::{DriveError, Observer, STRAIN_ROUNDING, Sink, drive, stream};
pub use options::{Options, OptionsError};
pub use path::{LoadPath, PathError, Resolved, Segment, standard};
pub use scale::stress_scale;

#[doc(no_inline)]
pub use crate::plasticity::Model;
