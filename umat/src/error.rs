//! Everything a call of the UMAT can refuse, each with the value at fault and
//! the fix, and the `PNEWDT` each asks the solver for.

use mohr_core::MaterialError;
use mohr_core::plasticity::UpdateError;
use thiserror::Error;

/// `PNEWDT` for an input that no smaller increment can mend (bad `PROPS`,
/// `NPROPS`, `NSTATV`, `NTENS`, `NDI`/`NSHR`): the next increment would be
/// $10^{-6}$ of this one, below any solver's minimum increment, so the
/// solver stops with its own message after ours.
pub const PNEWDT_STOP: f64 = 1e-6;

/// `PNEWDT` for an increment that cannot be taken (a non-finite strain, a
/// step the return map refuses, [`UpdateError`]): half the increment.
pub const PNEWDT_CUT: f64 = 0.5;

/// A call the UMAT refuses; `STRESS`, `STATEV`, `DDSDDE` and the energies
/// are left as they were.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum UmatError {
    /// `NPROPS` is not 7 or 8.
    #[error(
        "NPROPS = {nprops}: mohr's UMAT takes 7 or 8 properties (E, ν, φ [°], Y, flow, H, rule code[, shear order]); give *USER MATERIAL, CONSTANTS=7 (or 8) with those values"
    )]
    NProps {
        /// The value given.
        nprops: i64,
    },
    /// `NDI`, `NSHR`, `NTENS` that are neither 3-D nor plane strain / axisymmetric.
    #[error(
        "NDI = {ndi}, NSHR = {nshr}, NTENS = {ntens}: mohr's UMAT takes 3-D (3, 3, 6) or plane strain / axisymmetric (3, 1, 4) stress states; plane stress, beams and shells are not supported, use solid elements (C3D*, CPE*, CAX*)"
    )]
    Dimensions {
        /// `NDI`.
        ndi: i64,
        /// `NSHR`.
        nshr: i64,
        /// `NTENS`.
        ntens: i64,
    },
    /// A property of the material out of its range.
    #[error("PROPS({index}) ({}): {error}", .error.field())]
    Material {
        /// Its place, 1-based.
        index: usize,
        /// What is wrong.
        error: MaterialError,
    },
    /// `PROPS(5)` is not 0 or 1.
    #[error(
        "PROPS(5) = {value}: the flow rule is 0 (non-associated) or 1 (associated); give 0 or 1"
    )]
    Flow {
        /// The value given.
        value: f64,
    },
    /// `PROPS(7)` is no rule code.
    #[error(
        "PROPS(7) = {value}: the rule code is 21, 28, 33 or 37 (Bažant–Oh), 61 (icosahedral) or 1000 + p (Lebedev of degree p, e.g. 1017); give one of those"
    )]
    RuleCode {
        /// The value given.
        value: f64,
    },
    /// `PROPS(7)` names a rule that does not exist or cannot carry the model.
    #[error(
        "PROPS(7): the rule {name} cannot be used: {message}; give a rule code of a rule with positive weights (`mohr rules list`), e.g. 21 (bazant-oh:21)"
    )]
    Rule {
        /// The rule's registry name.
        name: String,
        /// Why.
        message: String,
    },
    /// `PROPS(8)` is not 0 or 1.
    #[error(
        "PROPS(8) = {value}: the shear order is 0 (Abaqus: 12, 13, 23) or 1 (Kratos: 12, 23, 13); give 0, 1 or leave it out (NPROPS = 7)"
    )]
    ShearOrder {
        /// The value given.
        value: f64,
    },
    /// `NSTATV` is less than the model needs.
    #[error(
        "NSTATV = {nstatv}: the rule {rule} needs {needed} state variables ({per} per direction × {directions} directions); give *DEPVAR with {needed}"
    )]
    NStatv {
        /// The value given.
        nstatv: i64,
        /// What the model needs.
        needed: usize,
        /// [`crate::STATEV_PER_DIRECTION`].
        per: usize,
        /// Directions of the model.
        directions: usize,
        /// The rule's name.
        rule: String,
    },
    /// A required argument is a null pointer (or not aligned for its type).
    #[error(
        "argument {what} is a null or misaligned pointer; the solver must pass every UMAT argument by reference"
    )]
    Pointer {
        /// The argument's name.
        what: &'static str,
    },
    /// A component of `STRAN + DSTRAN` that is NaN or infinite.
    #[error(
        "the increment is refused: STRAN({component}) + DSTRAN({component}) = {value}; give finite strains (a smaller increment may pass)"
    )]
    Strain {
        /// Its place in `STRAN`, 1-based.
        component: usize,
        /// The sum.
        value: f64,
    },
    /// A committed state variable that is not finite (a state this UMAT
    /// wrote always is): no smaller increment mends it.
    #[error(
        "STATEV({index}) = {value}: the committed state is not finite; give STATEV as this UMAT wrote it (all zero for the virgin state)"
    )]
    Statev {
        /// Its 1-based index.
        index: usize,
        /// The value given.
        value: f64,
    },
    /// The return map refuses the increment.
    #[error("the increment is refused ({error}); a smaller increment may pass")]
    Update {
        /// Why.
        error: UpdateError,
    },
    /// A panic inside the UMAT (a defect of mohr): caught at the boundary.
    #[error("internal error, please report it: {message}")]
    Panic {
        /// The panic's message.
        message: String,
    },
}

impl UmatError {
    /// The `PNEWDT` this error asks for: [`PNEWDT_CUT`] for a refused
    /// increment, [`PNEWDT_STOP`] for everything else.
    pub fn pnewdt(&self) -> f64 {
        match self {
            Self::Update { .. } | Self::Strain { .. } => PNEWDT_CUT,
            _ => PNEWDT_STOP,
        }
    }
}
