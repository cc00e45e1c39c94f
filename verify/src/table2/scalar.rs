//! The numbers Table 2 is evaluated in: exact rationals or `f64` ([`Scalar`]).

use std::ops::Neg;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Num, Signed, ToPrimitive};

/// A number the states of Table 2 are evaluated in: exact [`BigRational`] or `f64`.
pub trait Scalar: Clone + Num + Neg<Output = Self> {
    /// The value of an exact rational.
    fn from_rational(x: &BigRational) -> Self;
    /// $\sqrt x$ if it is representable (for rationals: if $x$ is a rational square).
    fn root(&self) -> Option<Self>;
    /// The value as `f64`.
    fn to_f64(&self) -> f64;
}

impl Scalar for BigRational {
    fn from_rational(x: &BigRational) -> Self {
        x.clone()
    }

    fn root(&self) -> Option<Self> {
        if self.is_negative() {
            return None;
        }
        let (n, d) = (self.numer().sqrt(), self.denom().sqrt());
        let r = BigRational::new(n, d);
        (&r * &r == *self).then_some(r)
    }

    fn to_f64(&self) -> f64 {
        ToPrimitive::to_f64(self).unwrap_or(f64::NAN)
    }
}

impl Scalar for f64 {
    fn from_rational(x: &BigRational) -> Self {
        ToPrimitive::to_f64(x).unwrap_or(f64::NAN)
    }

    fn root(&self) -> Option<Self> {
        (*self >= 0.0).then(|| self.sqrt())
    }

    fn to_f64(&self) -> f64 {
        *self
    }
}

pub(super) fn q<T: Scalar>(n: i64, d: i64) -> T {
    T::from_rational(&BigRational::new(BigInt::from(n), BigInt::from(d)))
}
