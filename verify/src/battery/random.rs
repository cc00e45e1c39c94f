//! Random inputs of the battery (feature `battery`): proptest strategies and
//! quickcheck `Arbitrary` impls of [`LawSpec`], [`PathSpec`] and
//! [`RotationSpec`]. Every field is a small integer, so a counterexample
//! shrinks (towards zero: associated flow, $\nu = 0$, $\varphi = 10°$,
//! $Y = H = 0$, a path of pure pressure, the identity) to something one can
//! read and replay.

use super::{LawSpec, PathSpec, RotationSpec};
use mohr_core::plasticity::Flow;
use proptest::prelude::*;
use quickcheck::{Arbitrary, Gen};

/// Lowest friction angle drawn, degrees.
const FRICTION_MIN: u8 = 10;

fn flow_of(non_associated: bool) -> Flow {
    if non_associated {
        Flow::NonAssociated
    } else {
        Flow::Associated
    }
}

type LawFields = (bool, u8, u8, u8, i8);

impl LawSpec {
    fn from_fields((non, nu, phi, y, h): LawFields) -> Self {
        Self {
            flow: flow_of(non),
            nu_percent: nu,
            friction_degrees: FRICTION_MIN + phi,
            yield_tenthousandths: y,
            hardening_percent: h,
        }
    }

    fn fields(&self) -> LawFields {
        (
            self.flow == Flow::NonAssociated,
            self.nu_percent,
            self.friction_degrees - FRICTION_MIN,
            self.yield_tenthousandths,
            self.hardening_percent,
        )
    }
}

/// Laws of both flow rules, $0 \le \nu \le 0.24$, $10° \le \varphi \le 45°$,
/// $0 \le Y \le 10^{-3}k_N$, $-0.5k_T \le H \le k_T$; $Y = 0$ and $H = 0$
/// each a quarter of the time.
pub fn law() -> impl Strategy<Value = LawSpec> {
    (
        any::<bool>(),
        0u8..=24,
        0u8..=35,
        prop_oneof![Just(0u8), 0u8..=10],
        prop_oneof![Just(0i8), -50i8..=100],
    )
        .prop_map(LawSpec::from_fields)
}

/// Paths with pressure $-0.5$ to $1.5$ and every deviator and increment
/// component in $[-1, 1]$ (in the units of [`crate::evidence::cases::path`]).
pub fn path<const M: usize>() -> impl Strategy<Value = PathSpec<M>> {
    (
        -50i16..=150,
        proptest::collection::vec(-100i16..=100, 2 * M),
    )
        .prop_map(|(p, v)| PathSpec::from_fields(p, &v))
}

/// The identity or one of 1000 random rotations.
pub fn rotation() -> impl Strategy<Value = RotationSpec> {
    (0u16..=1000).prop_map(|seed| RotationSpec { seed })
}

impl<const M: usize> PathSpec<M> {
    fn from_fields(pressure: i16, v: &[i16]) -> Self {
        Self {
            pressure,
            deviator: std::array::from_fn(|i| v[i]),
            increment: std::array::from_fn(|i| v[M + i]),
        }
    }
}

/// A uniform draw from `lo..=hi` (quickcheck's integers are not ranged).
fn ranged(g: &mut Gen, lo: i32, hi: i32) -> i32 {
    lo + (u32::arbitrary(g) % (hi - lo + 1) as u32) as i32
}

fn cut<T: TryFrom<i32> + Default>(x: i32) -> T {
    T::try_from(x).unwrap_or_default()
}

impl Arbitrary for LawSpec {
    fn arbitrary(g: &mut Gen) -> Self {
        let maybe_zero = |g: &mut Gen, lo, hi| {
            if bool::arbitrary(g) && bool::arbitrary(g) {
                0
            } else {
                ranged(g, lo, hi)
            }
        };
        Self::from_fields((
            bool::arbitrary(g),
            cut(ranged(g, 0, 24)),
            cut(ranged(g, 0, 35)),
            cut(maybe_zero(g, 0, 10)),
            cut(maybe_zero(g, -50, 100)),
        ))
    }

    /// Each field towards zero (integers shrink towards zero, so they stay in range).
    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        Box::new(self.fields().shrink().map(Self::from_fields))
    }
}

impl<const M: usize> Arbitrary for PathSpec<M> {
    fn arbitrary(g: &mut Gen) -> Self {
        let v: Vec<i16> = (0..2 * M).map(|_| cut(ranged(g, -100, 100))).collect();
        Self::from_fields(cut(ranged(g, -50, 150)), &v)
    }

    /// Each component towards zero, the pressure too.
    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        let v: Vec<i16> = self
            .deviator
            .iter()
            .chain(&self.increment)
            .copied()
            .collect();
        let n = v.len();
        Box::new(
            (self.pressure, v)
                .shrink()
                .filter(move |(_, v)| v.len() == n)
                .map(|(p, v)| Self::from_fields(p, &v)),
        )
    }
}

impl Arbitrary for RotationSpec {
    fn arbitrary(g: &mut Gen) -> Self {
        Self {
            seed: cut(ranged(g, 0, 1000)),
        }
    }

    /// Towards the identity.
    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        Box::new(self.seed.shrink().map(|seed| Self { seed }))
    }
}
