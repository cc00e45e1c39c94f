//! Polynomials in the components of a direction $\mathbf n \in \mathbb R^D$
//! with exact rational coefficients, and their exact mean over $S^{D-1}$.
//!
//! Products of projection tensors (eq. 5) are expanded into these, then
//! averaged term by term with [`crate::moments`]; $|\mathbf n| = 1$ is never
//! substituted by hand, the sphere moments account for it.

use std::collections::BTreeMap;
use std::ops::{Add, Mul, Sub};

use num_rational::BigRational;
use num_traits::Zero;

use crate::moments::moment;

/// $\sum_a c_a\, n_1^{a_1}\cdots n_D^{a_D}$, keyed by the exponent array $a$
/// (length $D \ge 1$); zero coefficients are never stored.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Poly {
    dim: usize,
    terms: BTreeMap<Vec<u32>, BigRational>,
}

impl Poly {
    /// The constant `c`.
    pub(crate) fn constant(dim: usize, c: BigRational) -> Self {
        let mut terms = BTreeMap::new();
        if !c.is_zero() {
            terms.insert(vec![0; dim], c);
        }
        Self { dim, terms }
    }

    /// The component $n_i$ ($i < D$).
    pub(crate) fn component(dim: usize, i: usize) -> Self {
        let mut exps = vec![0; dim];
        exps[i] = 1;
        Self {
            dim,
            terms: BTreeMap::from([(exps, BigRational::from_integer(1.into()))]),
        }
    }

    /// The zero polynomial.
    pub(crate) fn zero(dim: usize) -> Self {
        Self {
            dim,
            terms: BTreeMap::new(),
        }
    }

    /// $c\,p$.
    pub(crate) fn scale(&self, c: &BigRational) -> Self {
        if c.is_zero() {
            return Self::zero(self.dim);
        }
        Self {
            dim: self.dim,
            terms: self.terms.iter().map(|(e, x)| (e.clone(), x * c)).collect(),
        }
    }

    /// The exact mean $\langle p\rangle$ over $S^{D-1}$.
    pub(crate) fn sphere_mean(&self) -> BigRational {
        self.terms
            .iter()
            .fold(BigRational::zero(), |acc, (e, c)| acc + c * moment(e))
    }

    /// The exact mean $\langle p\,q\rangle$ over $S^{D-1}$ without expanding the product,
    /// $\sum_a p_a\big(\sum_b q_b\,\langle n^{a+b}\rangle\big)$: with $q$'s coefficients small and $p$'s
    /// large, only one large multiplication per term of $p$.
    pub(crate) fn mean_product(&self, q: &Self) -> BigRational {
        self.terms.iter().fold(BigRational::zero(), |acc, (a, pa)| {
            let inner = q.terms.iter().fold(BigRational::zero(), |s, (b, qb)| {
                s + qb * moment(&monomial_product(a, b))
            });
            acc + pa * inner
        })
    }

    fn accumulate(&mut self, exps: Vec<u32>, c: BigRational) {
        let slot = self.terms.entry(exps).or_insert_with(BigRational::zero);
        *slot += c;
        if slot.is_zero() {
            self.terms.retain(|_, v| !v.is_zero());
        }
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, rhs: &Poly) -> Poly {
        let mut out = self.clone();
        for (e, c) in &rhs.terms {
            out.accumulate(e.clone(), c.clone());
        }
        out
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, rhs: &Poly) -> Poly {
        let mut out = self.clone();
        for (e, c) in &rhs.terms {
            out.accumulate(e.clone(), -c);
        }
        out
    }
}

impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, rhs: &Poly) -> Poly {
        let mut out = Poly::zero(self.dim);
        for (ea, ca) in &self.terms {
            for (eb, cb) in &rhs.terms {
                out.accumulate(monomial_product(ea, eb), ca * cb);
            }
        }
        out
    }
}

/// The exponents of $n^a n^b = n^{a+b}$.
fn monomial_product(a: &[u32], b: &[u32]) -> Vec<u32> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::r;

    #[test]
    fn arithmetic_expands_and_cancels() {
        let x = Poly::component(2, 0);
        let y = Poly::component(2, 1);
        // (x + y)(x - y) = x^2 - y^2
        let p = &(&x + &y) * &(&x - &y);
        let q = &(&x * &x) - &(&y * &y);
        assert_eq!(p, q);
        assert_eq!(p.terms.len(), 2);
        // x - x = 0 stores nothing
        assert_eq!(&x - &x, Poly::zero(2));
        assert_eq!(x.scale(&BigRational::zero()), Poly::zero(2));
    }

    #[test]
    fn sphere_mean_uses_the_unit_norm_implicitly() {
        let d = 3;
        let n: Vec<Poly> = (0..d).map(|i| Poly::component(d, i)).collect();
        let norm2 = n.iter().fold(Poly::zero(d), |acc, ni| &acc + &(ni * ni));
        // <|n|^2> = 1, <|n|^4> = 1, <x^2 |n|^2> = <x^2> = 1/3
        assert_eq!(norm2.sphere_mean(), r(1, 1));
        assert_eq!((&norm2 * &norm2).sphere_mean(), r(1, 1));
        assert_eq!((&(&n[0] * &n[0]) * &norm2).sphere_mean(), r(1, 3));
        // <(x + 2)^2> = <x^2> + 4 = 13/3
        let p = &n[0] + &Poly::constant(d, r(2, 1));
        assert_eq!((&p * &p).sphere_mean(), r(13, 3));
        let q = &(&n[1] * &n[1]) - &p;
        assert_eq!(p.mean_product(&q), (&p * &q).sphere_mean());
    }
}
