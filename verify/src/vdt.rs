//! The volumetric–deviatoric–tangential (V–D–T) microplane split (Bažant & Gambarova;
//! energy-consistent form of Carol, Jirásek & Bažant 2001), derived exactly.
//!
//! The normal strain is split as $\varepsilon_N = \varepsilon_V + \varepsilon_D$ with
//! $\varepsilon_V = \mathbf V:\boldsymbol\varepsilon = \mathrm{tr}(\boldsymbol\varepsilon)/D$,
//! $\mathbf V = \tfrac1D\mathbf 1$, and $\varepsilon_D = (\mathbf N - \mathbf V):\boldsymbol\varepsilon$.
//! The free energy $\psi = D\langle\tfrac12C_V\varepsilon_V^2 + \tfrac12C_D\varepsilon_D^2 +
//! \tfrac12C_T\boldsymbol\varepsilon_T\cdot\boldsymbol\varepsilon_T\rangle$ (the paper's
//! $\frac{3}{4\pi}\int_\Omega$ for $D = 3$) gives
//! $$\mathcal C = D\big\langle C_V\,\mathbf V\otimes\mathbf V + C_D\,(\mathbf N-\mathbf V)\otimes(\mathbf N-\mathbf V) +
//!   C_T\,\mathbf T^T\cdot\mathbf T\big\rangle,$$
//! whose exact isotropic projection yields, for $D = 3$,
//! $\lambda = \tfrac13C_V - \tfrac{2}{15}C_D - \tfrac15C_T$, $\mu = \tfrac15C_D + \tfrac{3}{10}C_T$.
//! The deviatoric and tangential terms are both multiples of $\mathcal I - \mathcal I^{vol}$, so
//! only their combination is fixed: with $\eta = C_T/C_D$,
//! $$C_V = 3\lambda + 2\mu = \frac{E}{1-2\nu},\qquad
//!   C_D = \frac{10\mu}{2+3\eta} = \frac{5E}{(2+3\eta)(1+\nu)},\qquad C_T = \eta\,C_D,$$
//! positive for every $-1 < \nu < \tfrac12$ when $\eta \ge 0$. The N–T split is the special
//! case $C_V = C_D = C_N$ (tested). [`vdt_from_lame`] evaluates these exactly — the
//! reference for mohr-core's numerical V–D–T.

use std::fmt;

use num_rational::BigRational;
use num_traits::Zero;

use crate::engineering::{PerE, signed_term};
use crate::fabric::{fabric_tensor, mean_nn, mean_tt};
use crate::symbolic::{LinearForm, Monomial, Symbol, content};
use crate::tensor::{ExactTensor, FullTensor, unit};
use crate::{ExactError, project_isotropic};

/// The exact V–D–T relations in dimension $D$ (see the module doc).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VdtRelations {
    /// The dimension $D$.
    pub dim: usize,
    /// $\lambda$ as a linear form in $(C_V, C_D, C_T)$.
    pub lambda: LinearForm,
    /// $\mu$ as a linear form in $(C_V, C_D, C_T)$.
    pub mu: LinearForm,
    /// $C_V$ as a linear form in $(\mu, \lambda)$ (independent of $\eta$).
    pub c_v: LinearForm,
    /// $n$ in $C_D = n/(a + b\eta)$: a linear form in $(\mu, \lambda)$.
    pub c_d_numerator: LinearForm,
    /// $(a, b)$ in $C_D = n/(a + b\eta)$.
    pub c_d_denominator: [BigRational; 2],
}

/// Exact V–D–T moduli.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VdtModuli {
    /// $C_V$, volumetric.
    pub c_v: BigRational,
    /// $C_D$, deviatoric.
    pub c_d: BigRational,
    /// $C_T$, tangential.
    pub c_t: BigRational,
}

/// $D\langle\cdot\rangle$ of the three V–D–T tensors, projected onto $\mathcal I^{vol}, \mathcal I$.
fn projections(dim: usize) -> Result<[(BigRational, BigRational); 3], ExactError> {
    let d = BigRational::from_integer(dim.into());
    let v = unit(dim)?.map(|x| x / &d); // V = 1/D
    let mean_n = fabric_tensor(dim, 2)?; // <N>
    let nn = mean_nn(dim)?;
    let outer = |a: &ExactTensor, b: &ExactTensor| {
        FullTensor::from_fn(dim, 4, |i| a.at(&[i[0], i[1]]) * b.at(&[i[2], i[3]]))
    };
    let vv = outer(&v, &v)?;
    let (nv, vn) = (outer(&mean_n, &v)?, outer(&v, &mean_n)?);
    // <(N - V)⊗(N - V)> = <N⊗N> - <N>⊗V - V⊗<N> + V⊗V
    let mut k = 0;
    let dd = nn.map(|x| {
        let y = x - &nv.entries()[k] - &vn.entries()[k] + &vv.entries()[k];
        k += 1;
        y
    });
    let mut out = Vec::new();
    for t in [vv, dd, mean_tt(dim)?] {
        let p = project_isotropic(&t.map(|x| x * &d))?;
        if !p.residual.is_zero() {
            return Err(ExactError::NotIsotropic);
        }
        out.push((p.coefficients.vol, p.coefficients.sym));
    }
    let [a, b, c]: [(BigRational, BigRational); 3] =
        out.try_into().map_err(|_| ExactError::NotIsotropic)?;
    Ok([a, b, c])
}

/// Derives [`VdtRelations`] in dimension `dim`.
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for $D < 2$; [`ExactError::NotIsotropic`] if the deviatoric
/// and tangential terms were not proportional (a defect of the derivation).
pub fn vdt_relations(dim: usize) -> Result<VdtRelations, ExactError> {
    let vars = [Symbol::C_V, Symbol::C_D, Symbol::C_T];
    let p = projections(dim)?;
    let d = BigRational::from_integer(dim.into());
    let half = BigRational::new(1.into(), 2.into());
    let lambda = LinearForm::new(
        Monomial::one(),
        vars.iter().zip(&p).map(|(s, (v, _))| (*s, v / &d)),
    );
    let mu = LinearForm::new(
        Monomial::one(),
        vars.iter().zip(&p).map(|(s, (_, w))| (*s, w * &half)),
    );
    let l = |s| lambda.coefficient(s);
    let u = |s| mu.coefficient(s);
    // u_D λ - l_D μ eliminates C_D; it must eliminate C_T too.
    let (ud, ld) = (u(Symbol::C_D), l(Symbol::C_D));
    if &ud * l(Symbol::C_T) - &ld * u(Symbol::C_T) != BigRational::zero() {
        return Err(ExactError::NotIsotropic);
    }
    let scale_v = &ud * l(Symbol::C_V) - &ld * u(Symbol::C_V);
    if scale_v.is_zero() {
        return Err(ExactError::DivisionByZero {
            symbol: "the C_V coefficient",
        });
    }
    let c_v = LinearForm::new(
        Monomial::one(),
        [
            (Symbol::LAMBDA, &ud / &scale_v),
            (Symbol::MU, -&ld / &scale_v),
        ],
    );
    // μ = u_V C_V + (u_D + u_T η) C_D  =>  C_D = (μ - u_V C_V)/(u_D + u_T η).
    let c_d_numerator =
        LinearForm::var(Symbol::MU).checked_add(&c_v.scaled(&-u(Symbol::C_V), &Monomial::one()))?;
    Ok(VdtRelations {
        dim,
        c_d_denominator: [ud, u(Symbol::C_T)],
        lambda,
        mu,
        c_v,
        c_d_numerator,
    })
}

/// The exact $(C_V, C_D, C_T)$ of rational Lamé constants $(\lambda, \mu)$ and ratio
/// $\eta = C_T/C_D$ in dimension `dim`; see the module doc ($D = 3$:
/// $C_V = 3\lambda + 2\mu$, $C_D = 10\mu/(2+3\eta)$, $C_T = \eta C_D$).
///
/// # Errors
/// As [`vdt_relations`]; [`ExactError::OutOfRange`] if $a + b\eta = 0$ ($\eta = -\tfrac23$
/// for $D = 3$), where no $C_D$ exists.
pub fn vdt_from_lame(
    dim: usize,
    lambda: &BigRational,
    mu: &BigRational,
    eta: &BigRational,
) -> Result<VdtModuli, ExactError> {
    let rel = vdt_relations(dim)?;
    let [a, b] = &rel.c_d_denominator;
    let den = a + b * eta;
    if den.is_zero() {
        return Err(ExactError::OutOfRange {
            name: "η = C_T/C_D",
            value: eta.to_string(),
            allowed: "η ≠ -a/b (η ≠ -2/3 for D = 3; η ≥ 0 keeps C_D, C_T ≥ 0)",
        });
    }
    let values = |s: Symbol| match s {
        s if s == Symbol::LAMBDA => Some(lambda.clone()),
        s if s == Symbol::MU => Some(mu.clone()),
        _ => None,
    };
    let c_v = rel.c_v.eval(&values)?;
    let c_d = rel.c_d_numerator.eval(&values)? / den;
    Ok(VdtModuli {
        c_t: eta * &c_d,
        c_v,
        c_d,
    })
}

/// The exact Lamé constants $(\lambda, \mu)$ of V–D–T moduli in dimension `dim`
/// (the forward relations of [`VdtRelations`]).
///
/// # Errors
/// As [`vdt_relations`].
pub fn vdt_to_lame(
    dim: usize,
    moduli: &VdtModuli,
) -> Result<(BigRational, BigRational), ExactError> {
    let rel = vdt_relations(dim)?;
    let values = |s: Symbol| match s {
        s if s == Symbol::C_V => Some(moduli.c_v.clone()),
        s if s == Symbol::C_D => Some(moduli.c_d.clone()),
        s if s == Symbol::C_T => Some(moduli.c_t.clone()),
        _ => None,
    };
    Ok((rel.lambda.eval(&values)?, rel.mu.eval(&values)?))
}

impl VdtRelations {
    /// $C_V/E$ and $C_D/E$ as functions of $\nu$ and $\eta$, in KaTeX: for $D = 3$,
    /// `\frac{E}{1 - 2\nu}` and `\frac{5E}{(2 + 3\eta)(1 + \nu)}`.
    ///
    /// # Errors
    /// As [`PerE::of`].
    pub fn per_e_latex(&self) -> Result<[String; 2], ExactError> {
        let cv = PerE::of(self.dim, &self.c_v)?.latex();
        let [a, b] = &self.c_d_denominator;
        let c = content(&[a.clone(), b.clone()]);
        let eta = format!("{}{}", a / &c, signed_term(&(b / &c), r"\eta"));
        let cd = PerE::of(self.dim, &self.c_d_numerator)?.latex_with(&c.recip(), Some(&eta));
        Ok([cv, cd])
    }
}

impl fmt::Display for VdtRelations {
    /// One relation per line, plain with the $(E, \nu)$ forms in KaTeX.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = self.dim;
        writeln!(
            f,
            "V–D–T split, D = {d}: ψ = {d}⟨½C_V ε_V² + ½C_D ε_D² + ½C_T ε_T·ε_T⟩, ε_V = tr(ε)/{d}, ε_D = ε_N − ε_V"
        )?;
        writeln!(f, "λ = {}", self.lambda)?;
        writeln!(f, "μ = {}", self.mu)?;
        let [a, b] = &self.c_d_denominator;
        let (cv, cd) = match self.per_e_latex() {
            Ok([cv, cd]) => (cv, cd),
            Err(e) => (e.to_string(), String::new()),
        };
        writeln!(f, "C_V = {} = {cv}", self.c_v)?;
        writeln!(f, "C_D = ({}) / ({a} + {b}·η) = {cd}", self.c_d_numerator)?;
        writeln!(
            f,
            "C_T = η·C_D, η = C_T/C_D free (one equation for C_D, C_T)"
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table1::{Model, model_forms};
    use crate::test_util::r;

    #[test]
    fn three_dimensional_relations_are_the_known_ones() {
        let rel = vdt_relations(3).unwrap();
        let form =
            |pairs: &[(Symbol, BigRational)]| LinearForm::new(Monomial::one(), pairs.to_vec());
        assert_eq!(
            rel.lambda,
            form(&[
                (Symbol::C_V, r(1, 3)),
                (Symbol::C_D, r(-2, 15)),
                (Symbol::C_T, r(-1, 5))
            ])
        );
        assert_eq!(
            rel.mu,
            form(&[(Symbol::C_D, r(1, 5)), (Symbol::C_T, r(3, 10))])
        );
        assert_eq!(
            rel.c_v,
            form(&[(Symbol::MU, r(2, 1)), (Symbol::LAMBDA, r(3, 1))])
        );
        assert_eq!(rel.c_d_numerator, form(&[(Symbol::MU, r(1, 1))]));
        assert_eq!(rel.c_d_denominator, [r(1, 5), r(3, 10)]);
        let [cv, cd] = rel.per_e_latex().unwrap();
        assert_eq!(cv, r"\frac{E}{1 - 2\nu}");
        assert_eq!(cd, r"\frac{5E}{(2 + 3\eta)(1 + \nu)}");
    }

    #[test]
    fn normal_tangential_is_the_special_case_cv_equals_cd_equals_cn() {
        for dim in [2, 3] {
            let rel = vdt_relations(dim).unwrap();
            let nt = model_forms(Model::Microplane, dim).unwrap();
            let subs = |s: Symbol| match s {
                s if s == Symbol::C_V || s == Symbol::C_D => Some(LinearForm::var(Symbol::C_N)),
                _ => None,
            };
            assert_eq!(rel.lambda.substitute(&subs).unwrap(), nt.lambda, "D={dim}");
            assert_eq!(rel.mu.substitute(&subs).unwrap(), nt.mu, "D={dim}");
        }
    }

    #[test]
    fn round_trip_and_closed_forms_in_e_and_nu() {
        // E = 1 and ν across (-1, 1/2), beyond the N–T limit 1/4; several η.
        for k in [-19_i64, -10, -1, 0, 4, 5, 6, 8, 9] {
            let nu = r(k, 20);
            let one = r(1, 1);
            let (l, m) = crate::engineering::lame_from_engineering(3, &one, &nu).unwrap();
            for eta in [r(0, 1), r(1, 2), r(1, 1), r(3, 1)] {
                let v = vdt_from_lame(3, &l, &m, &eta).unwrap();
                assert_eq!(v.c_v, &one / (&one - r(2, 1) * &nu), "ν={nu}");
                let cd = r(5, 1) / ((r(2, 1) + r(3, 1) * &eta) * (&one + &nu));
                assert_eq!(v.c_d, cd, "ν={nu} η={eta}");
                assert_eq!(v.c_t, &eta * &cd);
                assert_eq!(vdt_to_lame(3, &v).unwrap(), (l.clone(), m.clone()));
                assert!(v.c_v > r(0, 1) && v.c_d > r(0, 1));
            }
        }
    }

    #[test]
    fn singular_eta_is_a_typed_error() {
        let err = vdt_from_lame(3, &r(1, 1), &r(1, 1), &r(-2, 3)).unwrap_err();
        let ExactError::OutOfRange { name, value, .. } = &err else {
            panic!("{err:?}")
        };
        assert_eq!((*name, value.as_str()), ("η = C_T/C_D", "-2/3"), "{err}");
    }

    #[test]
    fn snapshot_of_the_relations() {
        insta::assert_snapshot!("vdt_d3", vdt_relations(3).unwrap().to_string());
        insta::assert_snapshot!("vdt_d2", vdt_relations(2).unwrap().to_string());
    }
}
