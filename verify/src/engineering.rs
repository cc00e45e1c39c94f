//! Young's modulus and Poisson's ratio from the Lamé constants and back (eqs. 23, 25,
//! 42, 44), exact, in dimension $D$: the symbolic [`engineering_constants`] of linear
//! forms $\lambda$, $\mu$, the exact [`lame_from_engineering`], and [`PerE`], a modulus
//! divided by $E$ as an exact function of $\nu$ (Fig. 4).
//!
//! In $D$ dimensions, $\boldsymbol\sigma = \lambda\,\mathrm{tr}(\boldsymbol\varepsilon)\mathbf 1 + 2\mu\boldsymbol\varepsilon$
//! has uniaxial stress modulus and lateral contraction
//! $$E = \frac{2\mu\,(D\lambda + 2\mu)}{(D-1)\lambda + 2\mu},\qquad
//!   \nu = \frac{\lambda}{(D-1)\lambda + 2\mu},$$
//! i.e. $E = \mu(3\lambda+2\mu)/(\lambda+\mu)$, $\nu = \lambda/(2(\lambda+\mu))$ for $D = 3$, and the
//! constants of a genuinely two-dimensional medium for $D = 2$ (not plane strain).
//! Inverting, $\mu = \frac{E}{2(1+\nu)}$ and $\lambda = \frac{E\nu}{(1+\nu)(1-(D-1)\nu)}$.

use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use crate::ExactError;
use crate::decimal::Extended;
use crate::ratio::Ratio;
use crate::symbolic::{LinearForm, Monomial, Symbol, content, latex_rational};

fn int(k: i64) -> BigRational {
    BigRational::from_integer(k.into())
}

/// $E$ and $\nu$ as factored [`Ratio`]s of the linear forms `lambda`, `mu` (eqs. 23, 42
/// for $D = 3$); see the module doc for the $D$-dimensional formulas.
///
/// # Errors
/// [`ExactError::MixedPrefactors`] if `lambda` and `mu` have different prefactors;
/// [`ExactError::DivisionByZero`] if $(D-1)\lambda + 2\mu$ is the zero form.
pub fn engineering_constants(
    dim: usize,
    lambda: &LinearForm,
    mu: &LinearForm,
) -> Result<(Ratio, Ratio), ExactError> {
    let d = int(dim as i64);
    let one = Monomial::one();
    let lateral = lambda
        .scaled(&(&d - int(1)), &one)
        .checked_add(&mu.scaled(&int(2), &one))?;
    let bulk = lambda
        .scaled(&d, &one)
        .checked_add(&mu.scaled(&int(2), &one))?;
    let two_mu = mu.scaled(&int(2), &one);
    let e = Ratio::new(&[two_mu, bulk], std::slice::from_ref(&lateral))?;
    let nu = Ratio::new(std::slice::from_ref(lambda), &[lateral])?;
    Ok((e, nu))
}

/// The exact Lamé constants $(\lambda, \mu)$ of $(E, \nu)$ in dimension $D$:
/// $\lambda = \frac{E\nu}{(1+\nu)(1-(D-1)\nu)}$, $\mu = \frac{E}{2(1+\nu)}$.
///
/// # Errors
/// [`ExactError::OutOfRange`] unless $-1 < \nu < 1/(D-1)$, where both are finite;
/// [`ExactError::UnsupportedDim`] for $D < 2$.
pub fn lame_from_engineering(
    dim: usize,
    e: &BigRational,
    nu: &BigRational,
) -> Result<(BigRational, BigRational), ExactError> {
    let upper = upper_nu(dim)?;
    if *nu <= int(-1) || *nu >= upper {
        return Err(ExactError::OutOfRange {
            name: "ν",
            value: nu.to_string(),
            allowed: "-1 < ν < 1/(D-1) (1/2 for D = 3, 1 for D = 2), where λ and μ are finite",
        });
    }
    let plus = int(1) + nu;
    let minus = int(1) - (int(dim as i64) - int(1)) * nu;
    Ok((e * nu / (&plus * minus), e / (int(2) * plus)))
}

/// $1/(D-1)$, the upper end of the admissible $\nu$.
fn upper_nu(dim: usize) -> Result<BigRational, ExactError> {
    if dim < 2 {
        return Err(ExactError::UnsupportedDim {
            dim,
            allowed: "at least 2",
        });
    }
    Ok(BigRational::new(1.into(), (dim - 1).into()))
}

/// A modulus over $E$ as an exact function of $\nu$ in dimension $D$:
/// $$\frac{X}{E} = c\,m\,\frac{p(\nu)}{(1+\nu)^{a}\,(1-(D-1)\nu)^{b}},\qquad a, b \in \{0, 1\},$$
/// with $p$ of degree $\le 1$ sharing no root with the denominator, obtained from a
/// linear form $X = m(c_\mu\mu + c_\lambda\lambda)$ by [`PerE::of`]. For example
/// $C_T/E = (1-4\nu)/((1+\nu)(1-2\nu))$ (eq. 44).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PerE {
    dim: usize,
    coefficient: BigRational,
    scale: Monomial,
    /// $p(\nu) = p_0 + p_1\nu$ with coprime integers, $p_0 > 0$ (or $p_0 = 0 < p_1$); `None` for $p = 1$.
    numerator: Option<[BigRational; 2]>,
    plus: bool,
    minus: bool,
}

impl PerE {
    /// $X/E$ for $X$ = `form`, a linear form in $(\mu, \lambda)$, by substituting
    /// $\mu/E = \frac{1-(D-1)\nu}{2(1+\nu)(1-(D-1)\nu)}$, $\lambda/E = \frac{\nu}{(1+\nu)(1-(D-1)\nu)}$
    /// and cancelling a common root exactly.
    ///
    /// # Errors
    /// [`ExactError::UnsupportedDim`] for $D < 2$; [`ExactError::OutOfRange`] naming the
    /// variable if `form` has one other than $\mu$, $\lambda$.
    pub fn of(dim: usize, form: &LinearForm) -> Result<Self, ExactError> {
        let upper = upper_nu(dim)?;
        if let Some(other) = form
            .variables()
            .find(|s| *s != Symbol::MU && *s != Symbol::LAMBDA)
        {
            return Err(ExactError::OutOfRange {
                name: "variable",
                value: other.plain.into(),
                allowed: "μ and λ",
            });
        }
        let (cm, cl) = (
            form.coefficient(Symbol::MU),
            form.coefficient(Symbol::LAMBDA),
        );
        // p(ν) = c_μ (1 - (D-1)ν)/2 + c_λ ν.
        let half = BigRational::new(1.into(), 2.into());
        let p0 = &cm * &half;
        let p1 = &cl - &cm * &half / &upper;
        let (mut plus, mut minus) = (true, true);
        let mut p = [p0, p1];
        if p[0].is_zero() && p[1].is_zero() {
            (plus, minus) = (false, false);
        } else if p[0] == p[1] {
            // p = p0 (1 + ν)
            plus = false;
            p = [p[0].clone(), BigRational::zero()];
        } else if p[1] == -&p[0] / &upper {
            // p = p0 (1 - (D-1)ν)
            minus = false;
            p = [p[0].clone(), BigRational::zero()];
        }
        let (coefficient, numerator) = if p[1].is_zero() {
            (p[0].clone(), None)
        } else {
            let lead = if p[0].is_zero() { &p[1] } else { &p[0] };
            let c = content(&p);
            let c = if lead.is_negative() { -c } else { c };
            (c.clone(), Some([&p[0] / &c, &p[1] / &c]))
        };
        Ok(Self {
            dim,
            coefficient,
            scale: form.scale().clone(),
            numerator,
            plus,
            minus,
        })
    }

    /// The value at `nu` in $[-1, 1/(D-1)]$; at an end where the denominator vanishes,
    /// the one-sided limit from inside the range, $\pm\infty$ (the numerator never vanishes
    /// there: common roots are cancelled). Requires the prefactor to be 1.
    ///
    /// # Errors
    /// [`ExactError::OutOfRange`] for `nu` outside $[-1, 1/(D-1)]$; [`ExactError::Unbound`]
    /// if the prefactor is symbolic (e.g. $V/(Nr^2)$ of eq. 25).
    pub fn eval(&self, nu: &BigRational) -> Result<Extended, ExactError> {
        let upper = upper_nu(self.dim)?;
        if !self.scale.is_one() {
            return Err(ExactError::Unbound {
                symbol: "the symbolic prefactor (divide it out before evaluating)",
            });
        }
        if *nu < int(-1) || *nu > upper {
            return Err(ExactError::OutOfRange {
                name: "ν",
                value: nu.to_string(),
                allowed: "-1 ≤ ν ≤ 1/(D-1)",
            });
        }
        let p = self
            .numerator
            .as_ref()
            .map_or_else(BigRational::one, |[a, b]| a + b * nu);
        let plus = if self.plus { int(1) + nu } else { int(1) };
        let minus = if self.minus {
            int(1) - nu / &upper
        } else {
            int(1)
        };
        let value = &self.coefficient * p;
        let den = &plus * &minus;
        if !den.is_zero() {
            return Ok(Extended::Finite(value / den));
        }
        // The vanishing factor tends to 0+ from inside; the sign is that of the rest.
        let rest = if plus.is_zero() { minus } else { plus };
        let rest = if rest.is_zero() { int(1) } else { rest };
        Ok(if (value / rest).is_positive() {
            Extended::PlusInfinity
        } else {
            Extended::MinusInfinity
        })
    }

    /// KaTeX, e.g. `\frac{E\,(1 - 4\nu)}{(1 + \nu)(1 - 2\nu)}`, `\tfrac{3}{4}\,\frac{V}{N r^{2}}\,\frac{E}{1 - 2\nu}`.
    pub fn latex(&self) -> String {
        self.latex_with(&BigRational::one(), None)
    }

    /// [`Self::latex`] with an extra rational factor and an extra (KaTeX) denominator factor,
    /// e.g. $\frac{5}{1}$ and `2 + 3\eta` for $C_D$ of the V–D–T split.
    pub fn latex_with(&self, factor: &BigRational, extra_den: Option<&str>) -> String {
        let c = &self.coefficient * factor;
        if !self.scale.is_one() {
            // c m (body): the rational and the prefactor in front, as in eq. 25.
            let unit = Self {
                scale: Monomial::one(),
                coefficient: BigRational::one(),
                ..self.clone()
            };
            let lead = if c.is_one() {
                String::new()
            } else {
                format!(r"{}\,", latex_rational(&c))
            };
            return format!(
                r"{lead}{}\,{}",
                self.scale.latex(),
                unit.latex_with(&BigRational::one(), extra_den)
            );
        }
        let a = c.numer().clone();
        let b = c.denom().clone();
        let sign = if a.is_negative() { "-" } else { "" };
        let a = a.abs();
        let mut num = if a.is_one() {
            "E".to_string()
        } else {
            format!("{a}E")
        };
        if let Some([p0, p1]) = &self.numerator {
            num.push_str(&if p0.is_zero() {
                format!(r"\,{}\nu", coefficient_prefix(p1))
            } else {
                format!(r"\,({p0}{})", signed_term(p1, r"\nu"))
            });
        }
        // Factors of the denominator: (text, is a sum).
        let mut den: Vec<(String, bool)> = Vec::new();
        if !b.is_one() {
            den.push((b.to_string(), false));
        }
        if let Some(extra) = extra_den {
            den.push((extra.to_string(), true));
        }
        if self.plus {
            den.push((r"1 + \nu".into(), true));
        }
        if self.minus {
            let slope = -int(1) / upper_nu(self.dim).unwrap_or_else(|_| int(1));
            den.push((format!("1{}", signed_term(&slope, r"\nu")), true));
        }
        let wrap = den.len() > 1;
        let den: String = den
            .into_iter()
            .map(|(t, sum)| if sum && wrap { format!("({t})") } else { t })
            .collect();
        let body = if den.is_empty() {
            num
        } else {
            format!(r"\frac{{{num}}}{{{den}}}")
        };
        format!("{sign}{body}")
    }
}

/// ` + 4\nu`, ` - \nu` for coefficient 4, -1.
pub(crate) fn signed_term(c: &BigRational, name: &str) -> String {
    let sign = if c.is_negative() { " - " } else { " + " };
    format!("{sign}{}{name}", coefficient_prefix(&c.abs()))
}

/// Nothing for 1, `-` for -1, else the KaTeX rational.
fn coefficient_prefix(c: &BigRational) -> String {
    if c.is_one() {
        String::new()
    } else if (-c).is_one() {
        "-".into()
    } else {
        latex_rational(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::r;

    fn lm() -> (LinearForm, LinearForm) {
        (LinearForm::var(Symbol::LAMBDA), LinearForm::var(Symbol::MU))
    }

    #[test]
    fn engineering_constants_invert_lame_from_engineering_in_two_and_three_dimensions() {
        let (l, m) = lm();
        for dim in [2_usize, 3] {
            let (e_ratio, nu_ratio) = engineering_constants(dim, &l, &m).unwrap();
            for (e, nu) in [
                (r(1, 1), r(0, 1)),
                (r(30_000, 1), r(1, 5)),
                (r(7, 3), r(-9, 10)),
                (r(2, 1), r(49, 100)),
            ] {
                let (lam, mu) = lame_from_engineering(dim, &e, &nu).unwrap();
                let vals = |s: Symbol| match s {
                    s if s == Symbol::LAMBDA => Some(lam.clone()),
                    s if s == Symbol::MU => Some(mu.clone()),
                    _ => None,
                };
                assert_eq!(e_ratio.eval(&vals).unwrap(), e, "D={dim}");
                assert_eq!(nu_ratio.eval(&vals).unwrap(), nu, "D={dim}");
            }
        }
        let (e3, nu3) = engineering_constants(3, &l, &m).unwrap();
        assert_eq!(e3.latex(), r"\frac{\mu\,(2\mu + 3\lambda)}{\mu + \lambda}");
        assert_eq!(nu3.latex(), r"\tfrac{1}{2}\,\frac{\lambda}{\mu + \lambda}");
    }

    #[test]
    fn per_e_cancels_common_roots_and_reports_one_sided_infinities() {
        let (l, m) = lm();
        let one = Monomial::one();
        // C_V = 3λ + 2μ = E/(1 - 2ν): finite at ν = -1, +∞ at ν = 1/2.
        let cv = PerE::of(
            3,
            &l.scaled(&r(3, 1), &one)
                .checked_add(&m.scaled(&r(2, 1), &one))
                .unwrap(),
        )
        .unwrap();
        assert_eq!(cv.eval(&r(-1, 1)).unwrap(), Extended::Finite(r(1, 3)));
        assert_eq!(cv.eval(&r(1, 2)).unwrap(), Extended::PlusInfinity);
        // λ/E = ν/((1+ν)(1-2ν)): -∞ as ν -> -1+, +∞ as ν -> 1/2-.
        let le = PerE::of(3, &l).unwrap();
        assert_eq!(le.latex(), r"\frac{E\,\nu}{(1 + \nu)(1 - 2\nu)}");
        assert_eq!(le.eval(&r(-1, 1)).unwrap(), Extended::MinusInfinity);
        assert_eq!(le.eval(&r(1, 2)).unwrap(), Extended::PlusInfinity);
        assert_eq!(le.eval(&r(1, 4)).unwrap(), Extended::Finite(r(2, 5)));
        // μ/E = 1/(2(1+ν)) in D = 2 (the factor 1 - ν cancels).
        let me = PerE::of(2, &m).unwrap();
        assert_eq!(me.latex(), r"\frac{E}{2(1 + \nu)}");
        assert_eq!(me.eval(&r(1, 1)).unwrap(), Extended::Finite(r(1, 4)));
        assert!(matches!(
            cv.eval(&r(3, 5)),
            Err(ExactError::OutOfRange { .. })
        ));
        assert!(matches!(
            cv.eval(&r(-11, 10)),
            Err(ExactError::OutOfRange { .. })
        ));
        let scaled = PerE::of(3, &l.scaled(&r(1, 1), &Monomial::new([(Symbol::V, 1)]))).unwrap();
        assert!(matches!(
            scaled.eval(&r(0, 1)),
            Err(ExactError::Unbound { .. })
        ));
        assert!(PerE::of(3, &LinearForm::var(Symbol::C_N)).is_err());
    }
}
