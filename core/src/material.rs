//! One elasto-plastic microplane material from its engineering constants:
//! $(E, \nu) \to$ [`Isotropic`] $\to$ [`NormalTangential`] (eqs. 43–44) $\to$ [`Law`]
//! (eqs. 59–63 with $k_N = C_N$, $k_T = C_T$; for contacts the moduli map to
//! stiffnesses by eq. 24), with one error type naming the parameter at fault.
//!
//! [`Material`] is what a user writes, e.g. the `[material]` table of
//! `mohr drive`:
//!
//! ```
//! use mohr_core::Material;
//! use mohr_core::plasticity::Flow;
//!
//! let m: Material = toml::from_str(
//!     "young = 30000.0\npoisson = 0.2\nfriction = 30.0\nflow = \"non-associated\"",
//! )?;
//! assert_eq!(m, Material::new(30000.0, 0.2, 30.0).with_flow(Flow::NonAssociated));
//! let law = m.law()?;
//! assert_eq!(law.k_n(), 30000.0 / (1.0 - 2.0 * 0.2)); // C_N = E/(1 - 2ν), eq. 44
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! **Room for anisotropy.** The elastic part is isotropic today: $E$, $\nu$ and
//! the normal–tangential split. `Material` and [`MaterialError`] are
//! `#[non_exhaustive]`, so that a later issue can add an anisotropic elastic
//! part (e.g. an optional field whose default is this isotropic one, or
//! direction-dependent moduli as in eqs. 37–39) without breaking the callers
//! of [`Material::new`] or the files that deserialise into it.

use crate::elasticity::isotropic::{Isotropic, ModuliError};
use crate::elasticity::moduli::{NormalTangential, SplitError};
use crate::plasticity::{Flow, Law, LawError};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The parameters of an elasto-plastic microplane material (eqs. 44, 59–63):
/// Young's modulus, Poisson's ratio, friction angle, yield stress, flow rule
/// and hardening modulus. Deserialises from a table with the keys `young`,
/// `poisson`, `friction`, `yield` (default 0), `flow` (default
/// `"non-associated"`) and `hardening` (default 0); unknown keys are refused.
///
/// Nothing is checked until [`Material::law`] (or [`Material::moduli`]) builds
/// the law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[non_exhaustive]
pub struct Material {
    /// Young's modulus $E > 0$.
    pub young: f64,
    /// Poisson's ratio, $-1 < \nu < 1/4$ for the normal–tangential split (eq. 44).
    pub poisson: f64,
    /// Friction angle $\varphi$ in degrees, $0° < \varphi < 90°$ (eq. 61).
    pub friction: f64,
    /// Initial yield stress $Y_0 \ge 0$ (key `yield`; 0: Coulomb friction).
    #[serde(default, rename = "yield")]
    pub yield_stress: f64,
    /// The flow rule (eq. 63).
    #[serde(default = "non_associated")]
    pub flow: Flow,
    /// Hardening modulus $H > -C_T$, $Y(\gamma) = \max(Y_0 + H\gamma, 0)$ (0: ideal plasticity).
    #[serde(default)]
    pub hardening: f64,
}

fn non_associated() -> Flow {
    Flow::NonAssociated
}

/// A parameter of [`Material`] outside its admissible range: the value, the
/// range and what to give instead. [`MaterialError::field`] names the
/// parameter as [`Material`] deserialises it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum MaterialError {
    /// Young's modulus is not positive and finite.
    #[error("E = {value} must be positive and finite; give a value > 0")]
    Young {
        /// The value given.
        value: f64,
    },
    /// Young's modulus so large or so small that the squares of the moduli
    /// (norms of the tangent, the driver's stress scale) overflow or
    /// underflow: a matter of units, not of the material's strength.
    #[error(
        "E = {value:e} is outside {min:e} ≤ E ≤ {max:e}, where the squares of the moduli (norms of the tangent) overflow or underflow; give E in other units (e.g. N/mm² instead of Pa)"
    )]
    YoungRange {
        /// The value given.
        value: f64,
        /// The smallest $E$ accepted, [`YOUNG_RANGE`]'s start.
        min: f64,
        /// The largest $E$ accepted, [`YOUNG_RANGE`]'s end.
        max: f64,
    },
    /// Poisson's ratio outside $(-1, 1/2)$: no isotropic elastic material has it.
    #[error(
        "Poisson's ratio ν = {nu} is outside (-1, 1/2), where an isotropic elastic tensor is positive definite; give a value in that open interval"
    )]
    Poisson {
        /// The value given.
        nu: f64,
    },
    /// Poisson's ratio in $(1/4, 1/2)$: elastic, but the normal–tangential
    /// split would need $C_T < 0$ (eqs. 43–44).
    #[error(
        "Poisson's ratio ν = {nu} is outside -1 ≤ ν ≤ 1/4, the range of the normal–tangential split with C_T ≥ 0 (eqs. 23, 42) that the plastic microplane law is built on; give ν ≤ 1/4 (the elastic V–D–T split of `mohr moduli --to vdt` covers -1 < ν < 1/2, the plastic law does not)"
    )]
    PoissonOutsideSplit {
        /// The value given.
        nu: f64,
    },
    /// A parameter of the [`Law`] out of its range (eqs. 60–63): a modulus of
    /// eq. 44 that is not positive as the law's stiffness ($C_T = 0$ at
    /// $\nu = 1/4$, no tangential stiffness for the return map), the friction
    /// angle, the yield stress or the hardening modulus. The message is the
    /// law's, said in the material's terms: a stiffness error gets the way out
    /// for $C_T = 0$, and the hardening bound is $-C_T$, the tangential modulus
    /// of $E$ and $\nu$.
    #[error("{}", law_message(.0))]
    Law(LawError),
}

/// The law's message for a [`Material`]: its stiffnesses are the moduli
/// $C_N$, $C_T$ of eq. 44.
fn law_message(e: &LawError) -> String {
    match e {
        LawError::Stiffness { .. } => format!("{e} (C_T = 0 at ν = 1/4; give ν < 1/4)"),
        LawError::Hardening { value, min } => format!(
            "hardening modulus H = {value} must be finite and > -C_T = {min} (C_T, the tangential microplane modulus of E and ν, eq. 44); softening at or beyond -C_T makes the return map ill-posed"
        ),
        LawError::Friction { .. } | LawError::Yield { .. } => e.to_string(),
    }
}

/// The Young's moduli a [`Material`] accepts: the moduli of eq. 44 are a few
/// times $E$, and their squares (summed over 36 tangent entries) stay finite
/// and normal for $10^{-150} \le E \le 10^{150}$, with a margin of
/// $10^{4}$ on each side.
pub const YOUNG_RANGE: std::ops::RangeInclusive<f64> = 1e-150..=1e150;

impl MaterialError {
    /// The [`Material`] key of the parameter at fault: `"young"`, `"poisson"`,
    /// `"friction"`, `"yield"` or `"hardening"`.
    pub fn field(&self) -> &'static str {
        match self {
            Self::Young { .. } | Self::YoungRange { .. } => "young",
            Self::Poisson { .. }
            | Self::PoissonOutsideSplit { .. }
            | Self::Law(LawError::Stiffness { .. }) => "poisson",
            Self::Law(LawError::Friction { .. }) => "friction",
            Self::Law(LawError::Yield { .. }) => "yield",
            Self::Law(LawError::Hardening { .. }) => "hardening",
        }
    }
}

/// Not a `#[from]`: the law's error is not also a [`source`](std::error::Error::source),
/// since the message already is the law's.
impl From<LawError> for MaterialError {
    fn from(e: LawError) -> Self {
        Self::Law(e)
    }
}

impl Material {
    /// Young's modulus $E$, Poisson's ratio $\nu$ and the friction angle
    /// $\varphi$ in degrees; cohesionless ($Y_0 = 0$), non-associated flow,
    /// no hardening — the §4.3 material with $E = 30000$, $\varphi = 30°$.
    pub fn new(young: f64, poisson: f64, friction_degrees: f64) -> Self {
        Self {
            young,
            poisson,
            friction: friction_degrees,
            yield_stress: 0.0,
            flow: Flow::NonAssociated,
            hardening: 0.0,
        }
    }

    /// The same material with initial yield stress $Y_0$.
    pub fn with_yield(self, yield_stress: f64) -> Self {
        Self {
            yield_stress,
            ..self
        }
    }

    /// The same material with the flow rule `flow`.
    pub fn with_flow(self, flow: Flow) -> Self {
        Self { flow, ..self }
    }

    /// The same material with hardening modulus $H$.
    pub fn with_hardening(self, hardening: f64) -> Self {
        Self { hardening, ..self }
    }

    /// The microplane moduli in $D = 3$ by eq. 44, $C_N = \frac{E}{1-2\nu}$,
    /// $C_T = \frac{E}{1+\nu}\frac{1-4\nu}{1-2\nu}$ (computed as $2\mu + 3\lambda$, $2\mu - 2\lambda$, eq. 43).
    ///
    /// # Errors
    /// [`MaterialError::Young`], [`MaterialError::YoungRange`],
    /// [`MaterialError::Poisson`] or [`MaterialError::PoissonOutsideSplit`].
    pub fn moduli(&self) -> Result<NormalTangential, MaterialError> {
        self.moduli_in::<3>()
    }

    /// The microplane moduli in $D$ dimensions, $C_N = D\lambda + 2\mu$,
    /// $C_T = 2\mu - 2\lambda$ (eq. 43 for $D = 3$, see [`NormalTangential::from_isotropic_in`]).
    ///
    /// # Errors
    /// As [`Material::moduli`].
    pub fn moduli_in<const D: usize>(&self) -> Result<NormalTangential, MaterialError> {
        if self.young > 0.0 && self.young.is_finite() && !YOUNG_RANGE.contains(&self.young) {
            return Err(MaterialError::YoungRange {
                value: self.young,
                min: *YOUNG_RANGE.start(),
                max: *YOUNG_RANGE.end(),
            });
        }
        let iso = Isotropic::from_young_poisson(self.young, self.poisson).map_err(|e| match e {
            ModuliError::PoissonOutOfRange { nu } => MaterialError::Poisson { nu },
            ModuliError::NotPositive { value, .. } | ModuliError::NotFinite { value, .. } => {
                MaterialError::Young { value }
            }
        })?;
        // The only refusal of the N–T split for constants of an isotropic
        // tensor is C_T < 0, i.e. ν > 1/4: name the ν given.
        NormalTangential::from_isotropic_in::<D>(&iso)
            .map_err(|_: SplitError| MaterialError::PoissonOutsideSplit { nu: self.poisson })
    }

    /// The law of a microplane in $D = 3$: the moduli of [`Material::moduli`]
    /// as stiffnesses (eq. 60), $\tan\varphi$, $Y_0$, the flow rule and $H$
    /// (eqs. 61–63), as [`Law::new`] followed by [`Law::with_hardening`].
    ///
    /// # Errors
    /// [`MaterialError`] naming the parameter out of range ([`MaterialError::field`]).
    pub fn law(&self) -> Result<Law, MaterialError> {
        self.law_in::<3>()
    }

    /// The law of a microplane in $D$ dimensions, with the moduli of
    /// [`Material::moduli_in`].
    ///
    /// # Errors
    /// As [`Material::law`].
    pub fn law_in<const D: usize>(&self) -> Result<Law, MaterialError> {
        let c = self.moduli_in::<D>()?;
        Ok(
            Law::new(c.c_n, c.c_t, self.friction, self.yield_stress, self.flow)?
                .with_hardening(self.hardening)?,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The chain written by hand before [`Material`] existed.
    fn by_hand(m: &Material) -> Law {
        let iso = Isotropic::from_young_poisson(m.young, m.poisson).unwrap();
        let c = NormalTangential::from_isotropic(&iso).unwrap();
        Law::new(c.c_n, c.c_t, m.friction, m.yield_stress, m.flow)
            .unwrap()
            .with_hardening(m.hardening)
            .unwrap()
    }

    #[test]
    fn law_is_the_hand_written_chain_bit_for_bit() {
        for nu in [-0.9, 0.0, 0.1, 0.2, 0.2499] {
            for flow in [Flow::Associated, Flow::NonAssociated] {
                let m = Material::new(30000.0, nu, 30.0)
                    .with_yield(2.0)
                    .with_flow(flow)
                    .with_hardening(-10.0);
                let (a, b) = (m.law().unwrap(), by_hand(&m));
                assert_eq!(format!("{a:?}"), format!("{b:?}"), "ν = {nu} {flow:?}");
                assert_eq!(a, b);
                // No hardening: the same as Law::new alone (with_hardening(0) is the identity).
                let m = Material::new(30000.0, nu, 30.0).with_flow(flow);
                let c = m.moduli().unwrap();
                let plain = Law::new(c.c_n, c.c_t, 30.0, 0.0, flow).unwrap();
                assert_eq!(format!("{:?}", m.law().unwrap()), format!("{plain:?}"));
            }
        }
        // D = 2: the moduli of the D-generic split.
        let m = Material::new(7.0, 0.1, 30.0);
        let iso = Isotropic::from_young_poisson(7.0, 0.1).unwrap();
        assert_eq!(
            m.moduli_in::<2>().unwrap(),
            NormalTangential::from_isotropic_in::<2>(&iso).unwrap()
        );
        assert_eq!(
            m.law_in::<2>().unwrap().k_n(),
            m.moduli_in::<2>().unwrap().c_n
        );
    }

    #[test]
    fn each_bad_parameter_is_refused_with_its_value_and_field() {
        let ok = Material::new(30000.0, 0.2, 30.0);
        let cases = [
            (
                Material { young: -1.0, ..ok },
                MaterialError::Young { value: -1.0 },
                "young",
            ),
            (
                Material { poisson: 0.5, ..ok },
                MaterialError::Poisson { nu: 0.5 },
                "poisson",
            ),
            (
                Material {
                    poisson: -1.0,
                    ..ok
                },
                MaterialError::Poisson { nu: -1.0 },
                "poisson",
            ),
            (
                Material { poisson: 0.3, ..ok },
                MaterialError::PoissonOutsideSplit { nu: 0.3 },
                "poisson",
            ),
            (
                Material {
                    poisson: 0.25,
                    ..ok
                },
                MaterialError::Law(LawError::Stiffness {
                    name: "k_T",
                    value: 0.0,
                }),
                "poisson",
            ),
            (
                Material {
                    friction: 95.0,
                    ..ok
                },
                MaterialError::Law(LawError::Friction { degrees: 95.0 }),
                "friction",
            ),
            (
                ok.with_yield(-2.0),
                MaterialError::Law(LawError::Yield { value: -2.0 }),
                "yield",
            ),
        ];
        assert!(ok.law().is_ok());
        for (m, want, field) in cases {
            let e = m.law().expect_err("out of range");
            assert_eq!(e, want);
            assert_eq!(e.field(), field);
        }
        let c_t = ok.moduli().unwrap().c_t;
        let e = ok.with_hardening(-2.0 * c_t).law().unwrap_err();
        assert_eq!(
            e,
            MaterialError::Law(LawError::Hardening {
                value: -2.0 * c_t,
                min: -c_t
            })
        );
        assert_eq!(e.field(), "hardening");
        // ν > 1/4 points to the V–D–T split.
        let e = Material { poisson: 0.3, ..ok }.law().unwrap_err();
        assert!(e.to_string().contains("V–D–T"), "{e}");
        // The law's own messages, with the way out of ν = 1/4 added to a stiffness.
        let law = LawError::Friction { degrees: 95.0 };
        assert_eq!(
            MaterialError::from(law.clone()).to_string(),
            law.to_string()
        );
        let e = Material {
            poisson: 0.25,
            ..ok
        }
        .law()
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "k_T = 0 must be positive and finite; give a stiffness > 0 (C_T = 0 at ν = 1/4; give ν < 1/4)"
        );
        assert!(std::error::Error::source(&e).is_none());
    }

    #[test]
    fn deserialises_with_defaults_and_refuses_unknown_keys() {
        let m: Material = toml::from_str("young = 1.0\npoisson = 0.1\nfriction = 20.0").unwrap();
        assert_eq!(m, Material::new(1.0, 0.1, 20.0));
        let m: Material = toml::from_str(
            "young = 1.0\npoisson = 0.1\nfriction = 20.0\nyield = 3.0\nflow = \"associated\"\nhardening = 5.0",
        )
        .unwrap();
        assert_eq!(
            m,
            Material::new(1.0, 0.1, 20.0)
                .with_yield(3.0)
                .with_flow(Flow::Associated)
                .with_hardening(5.0)
        );
        let back: Material = toml::from_str(&toml::to_string(&m).unwrap()).unwrap();
        assert_eq!(back, m);
        let e =
            toml::from_str::<Material>("young = 1.0\npoisson = 0.1\nfricton = 20.0").unwrap_err();
        assert!(e.message().contains("unknown field `fricton`"), "{e}");
    }
}
