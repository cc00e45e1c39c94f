//! The one error type of the exact layer.

use thiserror::Error;

/// Why a computation of the exact layer (exact moments, fabric tensors,
/// symbolic forms, Table 1, the V–D–T relations, the numeric fabric check) was refused.
///
/// Every variant names the offending value, what is allowed, and the fix.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ExactError {
    /// The dimension `D` of the sphere $S^{D-1}$ is outside what the caller supports.
    #[error(
        "dimension {dim} is not supported here: allowed values are {allowed}; choose one of them"
    )]
    UnsupportedDim {
        /// The dimension that was asked for.
        dim: usize,
        /// The allowed values, in words (e.g. `"2 or 3"`).
        allowed: &'static str,
    },
    /// A full-index tensor would have more entries than [`MAX_ENTRIES`](crate::tensor::MAX_ENTRIES).
    #[error(
        "a tensor of order {order} in dimension {dim} has more than {max} entries; lower the order or the dimension"
    )]
    TooLarge {
        /// The dimension that was asked for.
        dim: usize,
        /// The order that was asked for.
        order: usize,
        /// The largest number of entries allowed.
        max: usize,
    },
    /// A tensor of the wrong order was passed (e.g. a 2nd-order tensor to a 4th-order projection).
    #[error(
        "expected a tensor of order {expected}, got one of order {found}; pass a tensor of order {expected}"
    )]
    WrongOrder {
        /// The order the operation needs.
        expected: usize,
        /// The order that was passed.
        found: usize,
    },
    /// A symbol was evaluated without a value.
    #[error("symbol {symbol} has no value; bind it in the evaluation")]
    Unbound {
        /// The symbol's plain name.
        symbol: &'static str,
    },
    /// An exact evaluation or inversion would divide by zero.
    #[error("division by zero in {symbol}; choose values at which it does not vanish")]
    DivisionByZero {
        /// What vanished (a symbol's name or a description).
        symbol: &'static str,
    },
    /// Two linear forms with different symbolic prefactors were combined.
    #[error(
        "cannot add a form with prefactor {left} to one with prefactor {right}; bring them to a common prefactor first"
    )]
    MixedPrefactors {
        /// The left prefactor.
        left: String,
        /// The right prefactor.
        right: String,
    },
    /// A parameter lies outside the range where a relation is defined.
    #[error("{name} = {value} is outside {allowed}; choose a value inside it")]
    OutOfRange {
        /// The parameter, e.g. `"ν"`.
        name: &'static str,
        /// Its value, as written.
        value: String,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// An exact tensor that should be isotropic has a nonzero anisotropic residual
    /// (a defect of the derivation, never expected).
    #[error(
        "an exact tensor expected to be isotropic has an anisotropic residual; this is a defect of the derivation, please report it"
    )]
    NotIsotropic,
}
