//! The typed errors of the network statistics and calibrations.

use thiserror::Error;

/// Which weighting of the contacts a statistic uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Each contact $1/N_c$.
    Count,
    /// $\|\mathbf l\|^2k_N/V$ (the normal stiffness).
    Normal,
    /// $\|\mathbf l\|^2k_T/V$ (the tangential stiffness).
    Tangential,
}

impl std::fmt::Display for Weighting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Weighting::Count => "contact-count",
            Weighting::Normal => "normal-stiffness (|l|²k_N/V)",
            Weighting::Tangential => "tangential-stiffness (|l|²k_T/V)",
        })
    }
}

/// Bad input to the network statistics, with the value and the fix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NetworkError {
    /// A contact without stiffnesses.
    #[error(
        "contact {index} has no stiffnesses k_N, k_T; the weighted fabric and the calibration need them for every contact: give the kn,kt columns"
    )]
    MissingStiffness {
        /// Its index (from 0).
        index: usize,
    },
    /// Not one contact normal per contact.
    #[error("{given} contact normals for {contacts} contacts; give one normal per contact")]
    NormalCount {
        /// Normals given.
        given: usize,
        /// Contacts.
        contacts: usize,
    },
    /// A contact normal that is not of unit length.
    #[error(
        "contact normal {index} has length {length}, not 1 within 1e-6; give unit contact normals nx,ny[,nz] (printed with at least 7 significant digits)"
    )]
    NotUnit {
        /// Its index (from 0).
        index: usize,
        /// Its length.
        length: f64,
    },
    /// A truncated expansion negative at a rule direction.
    #[error(
        "the order-{order} expansion of the {weighting} contact distribution is negative, f = {value:e}, at rule point {index}, n = {direction:?}; the calibration refuses rather than clips (clipping breaks the identity with eq. 16): use a higher order, or the binning, which is never negative"
    )]
    NegativeExpansion {
        /// The order of the expansion.
        order: usize,
        /// Which distribution.
        weighting: Weighting,
        /// The rule point (from 0).
        index: usize,
        /// Its direction.
        direction: Vec<f64>,
        /// The value $f(\mathbf n)$.
        value: f64,
    },
    /// A rule weight that is not positive where a division by it is needed.
    #[error(
        "rule `{rule}` has the weight w = {weight:e} at point {index}; the binning divides by D·w: use a rule whose weights are all positive"
    )]
    NonPositiveWeight {
        /// The rule's name.
        rule: String,
        /// The point (from 0).
        index: usize,
        /// Its weight.
        weight: f64,
    },
    /// A distribution of no values, or a histogram of no bins.
    #[error("{what}: give at least one value and one histogram bin")]
    Empty {
        /// What was empty.
        what: &'static str,
    },
}
