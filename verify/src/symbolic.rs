//! A small exact symbolic algebra for the moduli relations of Table 1:
//! named [`Symbol`]s, [`Monomial`] prefactors such as $N r^2/V$ (eq. 19),
//! and [`LinearForm`]s $m\,(c_1 x_1 + c_2 x_2 + \dots)$ with rational $c_i$; their
//! factored ratios for $E$ and $\nu$ (eqs. 23, 42) are in [`crate::ratio`].
//!
//! Everything is exact ([`BigRational`]); text renders in two flavours,
//! plain (`Display`, e.g. `4/15·k_N`) and KaTeX (`latex`, e.g. `\tfrac{4}{15}k_N`).

use std::collections::BTreeMap;
use std::fmt;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::ExactError;

/// A named quantity: a variable of a linear form ($k_N$, $C_T$, $\lambda$, …) or a
/// factor of a prefactor ($N$, $r$, $V$). Symbols order by `rank`, which fixes
/// the order of terms in every rendering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Symbol {
    /// The position in renderings (lower first).
    pub rank: u8,
    /// The plain-text name, e.g. `k_N`, `μ`.
    pub plain: &'static str,
    /// The KaTeX name, e.g. `k_N`, `\mu`.
    pub latex: &'static str,
}

impl Symbol {
    /// The normal contact stiffness $k_N$ (eq. 8).
    pub const K_N: Self = Self::new(10, "k_N", "k_N");
    /// The tangential contact stiffness $k_T$ (eq. 8).
    pub const K_T: Self = Self::new(11, "k_T", "k_T");
    /// The volumetric microplane modulus $C_V$ of the V–D–T split.
    pub const C_V: Self = Self::new(20, "C_V", "C_V");
    /// The deviatoric microplane modulus $C_D$ of the V–D–T split.
    pub const C_D: Self = Self::new(21, "C_D", "C_D");
    /// The normal microplane modulus $C_N$ (eq. 30).
    pub const C_N: Self = Self::new(22, "C_N", "C_N");
    /// The tangential microplane modulus $C_T$ (eq. 30).
    pub const C_T: Self = Self::new(23, "C_T", "C_T");
    /// The shear modulus (second Lamé constant) $\mu$ (eqs. 21, 40); ranked before
    /// $\lambda$ so that eqs. 24, 43 read as in the paper, $2\mu + 3\lambda$.
    pub const MU: Self = Self::new(30, "μ", r"\mu");
    /// The first Lamé constant $\lambda$ (eqs. 21, 40).
    pub const LAMBDA: Self = Self::new(31, "λ", r"\lambda");
    /// The number of contacts $N$ (eq. 17).
    pub const N: Self = Self::new(40, "N", "N");
    /// The particle radius $r$, $\mathbf l = 2r\mathbf n$ (§2.5).
    pub const R: Self = Self::new(41, "r", "r");
    /// The volume of the assembly $V$ (eq. 11; an area for $D = 2$).
    pub const V: Self = Self::new(42, "V", "V");

    const fn new(rank: u8, plain: &'static str, latex: &'static str) -> Self {
        Self { rank, plain, latex }
    }
}

/// Symbols with (positive) powers.
type Factors = Vec<(Symbol, i32)>;

/// A product of symbols with integer exponents, $\prod_s s^{e_s}$, e.g.
/// $N r^2 V^{-1}$; the empty product is $1$. Zero exponents are never stored.
#[derive(Debug, Clone, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Monomial(BTreeMap<Symbol, i32>);

impl Monomial {
    /// The empty product $1$.
    pub fn one() -> Self {
        Self::default()
    }

    /// $\prod s^{e}$ over the given pairs (repeated symbols multiply).
    pub fn new(factors: impl IntoIterator<Item = (Symbol, i32)>) -> Self {
        factors.into_iter().fold(Self::one(), |acc, (s, e)| {
            acc.mul(&Self(BTreeMap::from([(s, e)])))
        })
    }

    /// Whether this is the empty product.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// The exponent of `s` (zero if absent).
    pub fn exponent(&self, s: Symbol) -> i32 {
        self.0.get(&s).copied().unwrap_or(0)
    }

    /// The product $m\,m'$.
    pub fn mul(&self, other: &Self) -> Self {
        let mut out = self.0.clone();
        for (s, e) in &other.0 {
            *out.entry(*s).or_insert(0) += e;
        }
        out.retain(|_, e| *e != 0);
        Self(out)
    }

    /// The inverse $m^{-1}$.
    pub fn inv(&self) -> Self {
        Self(self.0.iter().map(|(s, e)| (*s, -e)).collect())
    }

    /// The value at rational `values` of the symbols.
    ///
    /// # Errors
    /// [`ExactError::Unbound`] if a symbol has no value; [`ExactError::DivisionByZero`]
    /// if a symbol with a negative exponent is zero.
    pub fn eval(
        &self,
        values: &dyn Fn(Symbol) -> Option<BigRational>,
    ) -> Result<BigRational, ExactError> {
        self.0.iter().try_fold(BigRational::one(), |acc, (s, e)| {
            let x = values(*s).ok_or(ExactError::Unbound { symbol: s.plain })?;
            if *e < 0 && x.is_zero() {
                return Err(ExactError::DivisionByZero { symbol: s.plain });
            }
            Ok(acc * x.pow(*e))
        })
    }

    /// The factors with positive and with negative exponents (as positive powers).
    fn split(&self) -> (Factors, Factors) {
        let up = self
            .0
            .iter()
            .filter(|(_, e)| **e > 0)
            .map(|(s, e)| (*s, *e));
        let down = self
            .0
            .iter()
            .filter(|(_, e)| **e < 0)
            .map(|(s, e)| (*s, -e));
        (up.collect(), down.collect())
    }

    /// KaTeX, e.g. `\frac{N r^{2}}{V}`; `1` for the empty product.
    pub fn latex(&self) -> String {
        let join = |fs: &[(Symbol, i32)]| {
            fs.iter()
                .map(|(s, e)| match e {
                    1 => s.latex.to_string(),
                    _ => format!("{}^{{{e}}}", s.latex),
                })
                .collect::<Vec<_>>()
                .join(" ")
        };
        match self.split() {
            (up, down) if down.is_empty() && up.is_empty() => "1".into(),
            (up, down) if down.is_empty() => join(&up),
            (up, down) if up.is_empty() => format!(r"\frac{{1}}{{{}}}", join(&down)),
            (up, down) => format!(r"\frac{{{}}}{{{}}}", join(&up), join(&down)),
        }
    }
}

impl fmt::Display for Monomial {
    /// `N r²/V`, `V/(N r²)`, `1`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let join = |fs: &[(Symbol, i32)]| {
            fs.iter()
                .map(|(s, e)| format!("{}{}", s.plain, superscript(*e)))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let (up, down) = self.split();
        let num = if up.is_empty() { "1".into() } else { join(&up) };
        match down.len() {
            0 => write!(f, "{num}"),
            1 if down[0].1 == 1 => write!(f, "{num}/{}", join(&down)),
            _ => write!(f, "{num}/({})", join(&down)),
        }
    }
}

/// `²` for 2, nothing for 1.
fn superscript(e: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    if e == 1 {
        return String::new();
    }
    e.to_string()
        .chars()
        .map(|c| c.to_digit(10).map_or('⁻', |d| DIGITS[d as usize]))
        .collect()
}

/// A linear form with a common symbolic prefactor,
/// $m\,(c_1 x_1 + \dots + c_n x_n)$: [`Monomial`] $m$, rational $c_i$, variables $x_i$.
/// Zero coefficients are never stored and the zero form has $m = 1$, so `==` is
/// equality of the forms.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinearForm {
    scale: Monomial,
    coeffs: BTreeMap<Symbol, BigRational>,
}

impl LinearForm {
    /// $m\sum_i c_i x_i$ from `(x_i, c_i)` pairs (repeated variables add).
    pub fn new(scale: Monomial, terms: impl IntoIterator<Item = (Symbol, BigRational)>) -> Self {
        let mut coeffs = BTreeMap::new();
        for (s, c) in terms {
            *coeffs.entry(s).or_insert_with(BigRational::zero) += c;
        }
        coeffs.retain(|_, c: &mut BigRational| !c.is_zero());
        let scale = if coeffs.is_empty() {
            Monomial::one()
        } else {
            scale
        };
        Self { scale, coeffs }
    }

    /// The single variable $x$ (coefficient 1, prefactor 1).
    pub fn var(x: Symbol) -> Self {
        Self::new(Monomial::one(), [(x, BigRational::one())])
    }

    /// The prefactor $m$.
    pub fn scale(&self) -> &Monomial {
        &self.scale
    }

    /// The rational coefficient $c$ of `x` (zero if absent), relative to [`Self::scale`].
    pub fn coefficient(&self, x: Symbol) -> BigRational {
        self.coeffs
            .get(&x)
            .cloned()
            .unwrap_or_else(BigRational::zero)
    }

    /// The variables with a nonzero coefficient, in rank order.
    pub fn variables(&self) -> impl Iterator<Item = Symbol> + '_ {
        self.coeffs.keys().copied()
    }

    /// Whether every coefficient is zero.
    pub fn is_zero(&self) -> bool {
        self.coeffs.is_empty()
    }

    /// $c\,m'\cdot$ the form.
    pub fn scaled(&self, c: &BigRational, m: &Monomial) -> Self {
        let terms = self.coeffs.iter().map(|(s, x)| (*s, x * c));
        Self::new(self.scale.mul(m), terms)
    }

    /// The sum of two forms.
    ///
    /// # Errors
    /// [`ExactError::MixedPrefactors`] if both are nonzero with different prefactors.
    pub fn checked_add(&self, other: &Self) -> Result<Self, ExactError> {
        if self.is_zero() {
            return Ok(other.clone());
        }
        if other.is_zero() {
            return Ok(self.clone());
        }
        if self.scale != other.scale {
            return Err(ExactError::MixedPrefactors {
                left: self.scale.to_string(),
                right: other.scale.to_string(),
            });
        }
        let terms = self.coeffs.iter().chain(&other.coeffs);
        Ok(Self::new(
            self.scale.clone(),
            terms.map(|(s, c)| (*s, c.clone())),
        ))
    }

    /// The form with each variable $x$ replaced by `subs(x)` (a variable without
    /// a replacement stays).
    ///
    /// # Errors
    /// [`ExactError::MixedPrefactors`] if the replaced terms end up with different prefactors.
    pub fn substitute(
        &self,
        subs: &dyn Fn(Symbol) -> Option<LinearForm>,
    ) -> Result<Self, ExactError> {
        self.coeffs
            .iter()
            .try_fold(Self::new(Monomial::one(), []), |acc, (s, c)| {
                let replaced = subs(*s).unwrap_or_else(|| Self::var(*s));
                acc.checked_add(&replaced.scaled(c, &self.scale))
            })
    }

    /// The value at rational `values` of the variables and the prefactor's symbols.
    ///
    /// # Errors
    /// As [`Monomial::eval`], for the variables too.
    pub fn eval(
        &self,
        values: &dyn Fn(Symbol) -> Option<BigRational>,
    ) -> Result<BigRational, ExactError> {
        let sum = self
            .coeffs
            .iter()
            .try_fold(BigRational::zero(), |acc, (s, c)| {
                let x = values(*s).ok_or(ExactError::Unbound { symbol: s.plain })?;
                Ok::<_, ExactError>(acc + c * x)
            })?;
        if sum.is_zero() {
            return Ok(sum);
        }
        Ok(sum * self.scale.eval(values)?)
    }

    /// The form as (content, primitive part): the primitive part has coprime
    /// integer coefficients, a positive leading one and prefactor 1; the content
    /// is the rational factor, the prefactor going with it. The zero form gives content 0.
    pub fn primitive(&self) -> (BigRational, Monomial, Self) {
        let Some(lead) = self.coeffs.values().next() else {
            return (BigRational::zero(), Monomial::one(), self.clone());
        };
        let values: Vec<BigRational> = self.coeffs.values().cloned().collect();
        let mut content = content(&values);
        if lead.is_negative() {
            content = -content;
        }
        let prim = Self::new(
            Monomial::one(),
            self.coeffs.iter().map(|(s, c)| (*s, c / &content)),
        );
        (content, self.scale.clone(), prim)
    }

    /// KaTeX of the bare sum $c_1 x_1 + \dots$ (prefactor not written), e.g. `2\mu - 2\lambda`.
    pub fn latex_sum(&self) -> String {
        self.render_sum(|s| s.latex, latex_rational)
    }

    /// KaTeX in the paper's style: the leading coefficient and the prefactor pulled
    /// out, $c_1\,m\,[x_1 + \tfrac{c_2}{c_1}x_2]$, e.g. `\tfrac{4}{15}\,\frac{N r^{2}}{V}\,[k_N - k_T]`;
    /// a single term renders without brackets.
    pub fn latex_factored(&self) -> String {
        match self.coeffs.values().next() {
            Some(lead) => self.latex_pulled(lead.clone()),
            None => "0".into(),
        }
    }

    /// KaTeX with the content (see [`Self::primitive`]) and the prefactor pulled out,
    /// $c\,m\,(p)$ with $p$ primitive, e.g. `\tfrac{4}{15}\,\frac{N r^{2}}{V}\,[2k_N + 3k_T]` (eq. 21).
    pub fn latex_primitive(&self) -> String {
        match self.primitive() {
            (c, _, _) if c.is_zero() => "0".into(),
            (c, _, _) => self.latex_pulled(c),
        }
    }

    /// `pulled` (nonzero), the prefactor, then the rest in brackets.
    fn latex_pulled(&self, pulled: BigRational) -> String {
        let inner = self.scaled(&pulled.recip(), &Monomial::one());
        let mut parts = Vec::new();
        if (-&pulled).is_one() {
            parts.push("-".to_string());
        } else if !pulled.is_one() {
            parts.push(latex_rational(&pulled));
        }
        if !self.scale.is_one() {
            parts.push(self.scale.latex());
        }
        parts.push(if self.coeffs.len() == 1 {
            inner.latex_sum()
        } else {
            format!("[{}]", inner.latex_sum())
        });
        parts.join(r"\,")
    }

    fn render_sum(
        &self,
        name: impl Fn(&Symbol) -> &str,
        num: impl Fn(&BigRational) -> String,
    ) -> String {
        if self.is_zero() {
            return "0".into();
        }
        let mut out = String::new();
        for (k, (s, c)) in self.coeffs.iter().enumerate() {
            let sign = match (k, c.is_negative()) {
                (0, true) => "-",
                (0, false) => "",
                (_, true) => " - ",
                (_, false) => " + ",
            };
            let abs = c.abs();
            let coeff = if abs.is_one() {
                String::new()
            } else {
                num(&abs)
            };
            out.push_str(&format!("{sign}{coeff}{}", name(s)));
        }
        out
    }
}

impl fmt::Display for LinearForm {
    /// `N r²/V·(4/15·k_N - 4/15·k_T)`, or the bare sum for prefactor 1.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sum = self.render_sum(|s| s.plain, |c| format!("{c}·"));
        if self.scale.is_one() {
            write!(f, "{sum}")
        } else {
            write!(f, "{}·({sum})", self.scale)
        }
    }
}

/// The positive content of nonzero-containing rationals: the gcd of the numerators
/// over the lcm of the denominators, so that each $x_i$/content is a coprime integer;
/// zero if all are zero.
pub(crate) fn content(values: &[BigRational]) -> BigRational {
    let num_gcd = values
        .iter()
        .fold(BigInt::zero(), |g, c| gcd(g, c.numer().clone()));
    let den_lcm = values.iter().fold(BigInt::one(), |l, c| {
        let g = gcd(l.clone(), c.denom().clone());
        l / g * c.denom()
    });
    BigRational::new(num_gcd, den_lcm)
}

/// The non-negative greatest common divisor (Euclid); `gcd(0, 0) = 0`.
fn gcd(mut a: BigInt, mut b: BigInt) -> BigInt {
    while !b.is_zero() {
        let r = &a % &b;
        a = b;
        b = r;
    }
    a.abs()
}

/// KaTeX of a rational: `3`, `-3`, `\tfrac{4}{15}`, `-\tfrac{4}{15}`.
pub fn latex_rational(x: &BigRational) -> String {
    if x.is_integer() {
        return x.numer().to_string();
    }
    let sign = if x.is_negative() { "-" } else { "" };
    format!(r"{sign}\tfrac{{{}}}{{{}}}", x.numer().abs(), x.denom())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::r;

    #[test]
    fn monomials_multiply_cancel_and_render() {
        let m = Monomial::new([(Symbol::N, 1), (Symbol::R, 2), (Symbol::V, -1)]);
        assert_eq!(m.to_string(), "N r²/V");
        assert_eq!(m.latex(), r"\frac{N r^{2}}{V}");
        assert_eq!(m.inv().latex(), r"\frac{V}{N r^{2}}");
        assert!(m.mul(&m.inv()).is_one());
        assert_eq!(Monomial::new([(Symbol::V, -1)]).to_string(), "1/V");
        assert_eq!(Monomial::new([(Symbol::R, -12)]).to_string(), "1/(r¹²)");
        let vals = |s: Symbol| match s {
            s if s == Symbol::N => Some(r(10, 1)),
            s if s == Symbol::R => Some(r(1, 2)),
            s if s == Symbol::V => Some(r(5, 1)),
            _ => None,
        };
        assert_eq!(m.eval(&vals), Ok(r(1, 2)));
        assert_eq!(
            Monomial::new([(Symbol::K_N, 1)]).eval(&vals),
            Err(ExactError::Unbound { symbol: "k_N" })
        );
        assert!(matches!(
            m.eval(&|s| if s == Symbol::V {
                Some(r(0, 1))
            } else {
                Some(r(1, 1))
            }),
            Err(ExactError::DivisionByZero { symbol: "V" })
        ));
    }

    #[test]
    fn forms_add_substitute_and_refuse_mixed_prefactors() {
        let m = Monomial::new([(Symbol::N, 1)]);
        let a = LinearForm::new(m.clone(), [(Symbol::K_N, r(1, 2)), (Symbol::K_T, r(-1, 3))]);
        let b = LinearForm::new(m.clone(), [(Symbol::K_T, r(1, 3))]);
        let sum = a.checked_add(&b).unwrap();
        assert_eq!(sum, LinearForm::new(m.clone(), [(Symbol::K_N, r(1, 2))]));
        assert_eq!(a.to_string(), "N·(1/2·k_N - 1/3·k_T)");
        let zero = a
            .checked_add(&a.scaled(&r(-1, 1), &Monomial::one()))
            .unwrap();
        assert!(zero.is_zero() && zero.scale().is_one());
        let err = a.checked_add(&LinearForm::var(Symbol::K_N)).unwrap_err();
        assert!(matches!(err, ExactError::MixedPrefactors { .. }), "{err}");
        // k_N -> 2 C_N / N cancels the prefactor of that term only: mixed.
        let subs = |s: Symbol| {
            (s == Symbol::K_N).then(|| LinearForm::var(Symbol::C_N).scaled(&r(2, 1), &m.inv()))
        };
        assert!(a.substitute(&subs).is_err());
        assert_eq!(
            b.substitute(&|_| Some(LinearForm::var(Symbol::C_T).scaled(&r(3, 1), &m.inv())))
                .unwrap(),
            LinearForm::var(Symbol::C_T)
        );
    }

    #[test]
    fn primitive_parts_and_latex() {
        let f = LinearForm::new(
            Monomial::one(),
            [(Symbol::MU, r(-4, 15)), (Symbol::LAMBDA, r(6, 5))],
        );
        let (c, m, p) = f.primitive();
        assert_eq!(c, r(-2, 15));
        assert!(m.is_one());
        assert_eq!(
            p,
            LinearForm::new(
                Monomial::one(),
                [(Symbol::MU, r(2, 1)), (Symbol::LAMBDA, r(-9, 1))]
            )
        );
        assert_eq!(f.latex_sum(), r"-\tfrac{4}{15}\mu + \tfrac{6}{5}\lambda");
        assert_eq!(f.latex_primitive(), r"-\tfrac{2}{15}\,[2\mu - 9\lambda]");
        assert_eq!(
            f.latex_factored(),
            r"-\tfrac{4}{15}\,[\mu - \tfrac{9}{2}\lambda]"
        );
        assert_eq!(LinearForm::new(Monomial::one(), []).latex_factored(), "0");
        assert_eq!(latex_rational(&r(-3, 1)), "-3");
    }
}
