//! Factored rational expressions of [`LinearForm`]s, $c\,m\,\prod p_i/\prod q_j$: Young's
//! modulus and Poisson's ratio of both models (eqs. 23, 42) in the paper's form.

use std::fmt;

use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::ExactError;
use crate::symbolic::{LinearForm, Monomial, Symbol, latex_rational};

/// A factored rational expression $c\,m\,\dfrac{\prod_i p_i}{\prod_j q_j}$ with rational
/// $c$, [`Monomial`] $m$ and primitive [`LinearForm`]s $p_i$, $q_j$ (see
/// [`LinearForm::primitive`]), equal factors cancelled. Ratios with the same normalised
/// factors compare equal, which makes e.g. eq. 23 vs eq. 42 an `==`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ratio {
    coefficient: BigRational,
    scale: Monomial,
    numerator: Vec<LinearForm>,
    denominator: Vec<LinearForm>,
}

impl Ratio {
    /// $\prod$ `numerator` $/ \prod$ `denominator`, normalised.
    ///
    /// # Errors
    /// [`ExactError::DivisionByZero`] if a denominator factor is the zero form.
    pub fn new(numerator: &[LinearForm], denominator: &[LinearForm]) -> Result<Self, ExactError> {
        let mut coefficient = BigRational::one();
        let mut scale = Monomial::one();
        let mut take = |forms: &[LinearForm], up: bool| -> Result<Vec<LinearForm>, ExactError> {
            let mut out = Vec::new();
            for form in forms {
                let (c, m, p) = form.primitive();
                if c.is_zero() && !up {
                    return Err(ExactError::DivisionByZero {
                        symbol: "a zero denominator factor",
                    });
                }
                coefficient = if up {
                    &coefficient * &c
                } else {
                    &coefficient / &c
                };
                scale = scale.mul(&if up { m } else { m.inv() });
                if !c.is_zero() {
                    out.push(p);
                }
            }
            Ok(out)
        };
        let mut numerator = take(numerator, true)?;
        let mut denominator = take(denominator, false)?;
        if coefficient.is_zero() {
            return Ok(Self {
                coefficient,
                scale: Monomial::one(),
                numerator: vec![],
                denominator: vec![],
            });
        }
        // Cancel equal factors, then fix the order so that equal ratios compare equal.
        let mut kept = Vec::new();
        for p in numerator.drain(..) {
            match denominator.iter().position(|q| *q == p) {
                Some(k) => {
                    denominator.remove(k);
                }
                None => kept.push(p),
            }
        }
        let key = |f: &LinearForm| (f.variables().count(), f.to_string());
        kept.sort_by_key(key);
        denominator.sort_by_key(key);
        Ok(Self {
            coefficient,
            scale,
            numerator: kept,
            denominator,
        })
    }

    /// The rational coefficient $c$.
    pub fn coefficient(&self) -> &BigRational {
        &self.coefficient
    }

    /// The value at rational `values`.
    ///
    /// # Errors
    /// As [`LinearForm::eval`]; [`ExactError::DivisionByZero`] if the denominator vanishes.
    pub fn eval(
        &self,
        values: &dyn Fn(Symbol) -> Option<BigRational>,
    ) -> Result<BigRational, ExactError> {
        let mut x = &self.coefficient * self.scale.eval(values)?;
        for p in &self.numerator {
            x *= p.eval(values)?;
        }
        for q in &self.denominator {
            let v = q.eval(values)?;
            if v.is_zero() {
                return Err(ExactError::DivisionByZero {
                    symbol: "the denominator",
                });
            }
            x /= v;
        }
        Ok(x)
    }

    /// The ratio with each variable replaced as in [`LinearForm::substitute`].
    ///
    /// # Errors
    /// As [`LinearForm::substitute`] and [`Ratio::new`].
    pub fn substitute(
        &self,
        subs: &dyn Fn(Symbol) -> Option<LinearForm>,
    ) -> Result<Self, ExactError> {
        let map = |fs: &[LinearForm]| {
            fs.iter()
                .map(|f| f.substitute(subs))
                .collect::<Result<Vec<_>, _>>()
        };
        let mut out = Self::new(&map(&self.numerator)?, &map(&self.denominator)?)?;
        if !out.coefficient.is_zero() {
            out.coefficient *= &self.coefficient;
            out.scale = out.scale.mul(&self.scale);
        }
        Ok(out)
    }

    /// KaTeX, e.g. `\tfrac{4}{3}\,\frac{N r^{2}}{V}\,\frac{k_N\,(2k_N + 3k_T)}{4k_N + k_T}`.
    pub fn latex(&self) -> String {
        let factors = |fs: &[LinearForm]| {
            let wrap = fs.len() > 1;
            fs.iter()
                .map(|f| {
                    if wrap && f.variables().count() > 1 {
                        format!("({})", f.latex_sum())
                    } else {
                        f.latex_sum()
                    }
                })
                .collect::<Vec<_>>()
                .join(r"\,")
        };
        let mut parts = Vec::new();
        if !self.coefficient.is_one()
            || (self.scale.is_one() && self.numerator.is_empty() && self.denominator.is_empty())
        {
            parts.push(latex_rational(&self.coefficient));
        }
        if !self.scale.is_one() {
            parts.push(self.scale.latex());
        }
        let num = if self.numerator.is_empty() {
            "1".into()
        } else {
            factors(&self.numerator)
        };
        if self.denominator.is_empty() {
            if !self.numerator.is_empty() {
                parts.push(num);
            }
        } else {
            parts.push(format!(r"\frac{{{num}}}{{{}}}", factors(&self.denominator)));
        }
        parts.join(r"\,")
    }
}

impl fmt::Display for Ratio {
    /// `4/3 · N r²/V · (k_N)(2·k_N + 3·k_T) / (4·k_N + k_T)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let factors = |fs: &[LinearForm]| fs.iter().map(|p| format!("({p})")).collect::<String>();
        write!(f, "{}", self.coefficient)?;
        if !self.scale.is_one() {
            write!(f, " · {}", self.scale)?;
        }
        if !self.numerator.is_empty() {
            write!(f, " · {}", factors(&self.numerator))?;
        }
        if !self.denominator.is_empty() {
            write!(f, " / {}", factors(&self.denominator))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::r;

    #[test]
    fn ratios_cancel_common_factors_and_evaluate() {
        let x = LinearForm::new(
            Monomial::one(),
            [(Symbol::C_N, r(2, 1)), (Symbol::C_T, r(2, 1))],
        );
        let y = LinearForm::new(
            Monomial::one(),
            [(Symbol::C_N, r(1, 3)), (Symbol::C_T, r(1, 3))],
        );
        let z = LinearForm::var(Symbol::C_T);
        // (2C_N + 2C_T) C_T / ((C_N + C_T)/3) = 6 C_T
        let q = Ratio::new(&[x.clone(), z.clone()], std::slice::from_ref(&y)).unwrap();
        assert_eq!(
            q,
            Ratio::new(&[z.scaled(&r(6, 1), &Monomial::one())], &[]).unwrap()
        );
        assert_eq!(q.latex(), r"6\,C_T");
        assert_eq!(q.to_string(), "6 · (C_T)");
        let vals = |s: Symbol| Some(if s == Symbol::C_N { r(1, 1) } else { r(-1, 1) });
        assert_eq!(
            Ratio::new(std::slice::from_ref(&z), std::slice::from_ref(&x))
                .unwrap()
                .eval(&vals),
            Err(ExactError::DivisionByZero {
                symbol: "the denominator"
            })
        );
        assert!(Ratio::new(&[], &[LinearForm::new(Monomial::one(), [])]).is_err());
    }
}
