//! Table 1 of the paper, derived: the elastic granular assembly (eqs. 16–25) and the
//! elastic microplane model (eqs. 38–44) as exact linear forms, and their equivalence.
//!
//! Both constitutive tensors are sums over directions of
//! $x_N\,\mathbf N\otimes\mathbf N + x_T\,\mathbf T^T\cdot\mathbf T$ with a weight $w$:
//! - assembly (eqs. 16–19): $\mathcal C = \frac1V\sum_c\lVert\mathbf l^c\rVert^2[\dots]$ with
//!   $\mathbf l^c = 2r\mathbf n^c$ and $\sum_c F(\mathbf n^c) = N\langle F\rangle$ (eq. 17), so
//!   $w = 4\,N r^2/V$ in every dimension ([`granular_weight`]);
//! - microplane (eq. 38): $\frac{3}{4\pi}\int_\Omega = 3\langle\cdot\rangle$, in general $w = D$.
//!
//! The exact tensors $\langle\mathbf N\otimes\mathbf N\rangle$, $\langle\mathbf T^T\cdot\mathbf T\rangle$
//! ([`mean_nn`], [`mean_tt`]) are projected onto $\mathcal I^{vol}$, $\mathcal I$ and compared
//! with Hooke's law $\mathcal C = D\lambda\,\mathcal I^{vol} + 2\mu\,\mathcal I$ (eqs. 21, 40).
//! For $D = 3$ this yields eqs. 22 and 41,
//! $\lambda = \tfrac{4}{15}\tfrac{Nr^2}{V}[k_N - k_T]$, $\mu = \tfrac{4}{15}\tfrac{Nr^2}{V}[k_N + \tfrac32 k_T]$,
//! $\lambda = \tfrac15[C_N - C_T]$, $\mu = \tfrac15[C_N + \tfrac32C_T]$, which coincide under
//! $k = \frac{D}{4}\frac{V}{Nr^2}\,C$: $\frac34\frac{V}{Nr^2}$ for $D = 3$ (eqs. 24 vs 43),
//! $\frac12\frac{V}{Nr^2}$ for discs, $D = 2$ ([`mapping_factor`]).

use num_rational::BigRational;
use num_traits::{One, Zero};

use crate::engineering::{PerE, engineering_constants};
use crate::fabric::{mean_nn, mean_tt};
use crate::ratio::Ratio;
use crate::symbolic::{LinearForm, Monomial, Symbol};
use crate::{ExactError, IsotropicPair, project_isotropic};

fn int(k: i64) -> BigRational {
    BigRational::from_integer(k.into())
}

/// The two elastic models of Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// The granular assembly of §2: variables $(k_N, k_T)$, prefactor $N r^2/V$.
    Granular,
    /// The microplane model of §3: variables $(C_N, C_T)$.
    Microplane,
}

/// One model's isotropic constitutive tensor and Lamé constants as exact linear forms:
/// $\mathcal C = v\,\mathcal I^{vol} + s\,\mathcal I$ (eqs. 21, 40), $\lambda = v/D$,
/// $\mu = s/2$ (eqs. 22, 41).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelForms {
    /// The model.
    pub model: Model,
    /// The dimension $D$.
    pub dim: usize,
    /// The normal and tangential variables, $(k_N, k_T)$ or $(C_N, C_T)$.
    pub vars: [Symbol; 2],
    /// $v$, the coefficient of $\mathcal I^{vol}$ in $\mathcal C$.
    pub vol: LinearForm,
    /// $s$, the coefficient of $\mathcal I$ in $\mathcal C$.
    pub sym: LinearForm,
    /// $\lambda = v/D$.
    pub lambda: LinearForm,
    /// $\mu = s/2$.
    pub mu: LinearForm,
}

/// The weight $w$ of the assembly's sum, $\mathcal C = w\,[k_N\langle\mathbf N\otimes\mathbf N\rangle +
/// k_T\langle\mathbf T^T\cdot\mathbf T\rangle]$: from eq. 16 with $\lVert\mathbf l\rVert^2 = (2r)^2$
/// (equal radii, $\mathbf l = 2r\mathbf n$) and $\sum_c = N\langle\cdot\rangle$ (eq. 17, means
/// summing to one), $w = 2^2\cdot N r^2/V$ — the same in every $D$ ($V$ is an area for $D = 2$).
/// Returned as (rational, monomial) $= (4, N r^2 V^{-1})$.
pub fn granular_weight() -> (BigRational, Monomial) {
    let branch = (int(2), Monomial::new([(Symbol::R, 1)])); // ‖l‖ = 2 r
    let squared = (&branch.0 * &branch.0, branch.1.mul(&branch.1));
    let sum_over_contacts = Monomial::new([(Symbol::N, 1)]); // Σ_c = N⟨·⟩
    let per_volume = Monomial::new([(Symbol::V, -1)]);
    (
        squared.0,
        squared.1.mul(&sum_over_contacts).mul(&per_volume),
    )
}

/// The microplane weight: $\frac{3}{4\pi}\int_\Omega = 3\langle\cdot\rangle$ (eqs. 6, 38), in general $D$.
pub fn microplane_weight(dim: usize) -> (BigRational, Monomial) {
    (int(dim as i64), Monomial::one())
}

/// The exact forms of `model` in dimension `dim` (Table 1: eqs. 21–22 for the
/// contacts, 40 for the microplanes), derived from [`mean_nn`], [`mean_tt`]
/// and [`project_isotropic`].
///
/// # Errors
/// [`ExactError::UnsupportedDim`] for $D < 2$ or $D^4$ too large for a full tensor.
pub fn model_forms(model: Model, dim: usize) -> Result<ModelForms, ExactError> {
    let ((w, m), vars) = match model {
        Model::Granular => (granular_weight(), [Symbol::K_N, Symbol::K_T]),
        Model::Microplane => (microplane_weight(dim), [Symbol::C_N, Symbol::C_T]),
    };
    let nn = isotropic(&mean_nn(dim)?)?;
    let tt = isotropic(&mean_tt(dim)?)?;
    let form = |a: &BigRational, b: &BigRational| {
        LinearForm::new(m.clone(), [(vars[0], &w * a), (vars[1], &w * b)])
    };
    let vol = form(&nn.vol, &tt.vol);
    let sym = form(&nn.sym, &tt.sym);
    let one = Monomial::one();
    let lambda = vol.scaled(&BigRational::new(1.into(), dim.into()), &one);
    let mu = sym.scaled(&BigRational::new(1.into(), 2.into()), &one);
    Ok(ModelForms {
        model,
        dim,
        vars,
        vol,
        sym,
        lambda,
        mu,
    })
}

/// The coefficients of an exact tensor that must lie in the isotropic span.
fn isotropic(x: &crate::ExactTensor) -> Result<IsotropicPair, ExactError> {
    let p = project_isotropic(x)?;
    if !p.residual.is_zero() {
        return Err(ExactError::NotIsotropic);
    }
    Ok(p.coefficients)
}

/// The factor $f\,m$ with $k = f\,m\,C$ that maps the assembly onto the microplane model,
/// derived as the ratio of the $\lambda$-coefficients of $C_N$ and $k_N$ and checked to be
/// the same for all four coefficients of $\lambda$ and $\mu$: $\frac34\frac{V}{Nr^2}$ for
/// $D = 3$ (eqs. 24 vs 43), $\frac12\frac{V}{Nr^2}$ for $D = 2$, $\frac D4\frac{V}{Nr^2}$ in general.
///
/// # Errors
/// As [`model_forms`]; [`ExactError::NotIsotropic`] if no single factor maps every coefficient.
pub fn mapping_factor(dim: usize) -> Result<(BigRational, Monomial), ExactError> {
    let g = model_forms(Model::Granular, dim)?;
    let c = model_forms(Model::Microplane, dim)?;
    let f = c.lambda.coefficient(Symbol::C_N) / g.lambda.coefficient(Symbol::K_N);
    let m = c.lambda.scale().mul(&g.lambda.scale().inv());
    for (gf, cf) in [(&g.lambda, &c.lambda), (&g.mu, &c.mu)] {
        for (k, cc) in [(Symbol::K_N, Symbol::C_N), (Symbol::K_T, Symbol::C_T)] {
            if gf.coefficient(k) * &f != cf.coefficient(cc) || gf.scale().mul(&m) != *cf.scale() {
                return Err(ExactError::NotIsotropic);
            }
        }
    }
    Ok((f, m))
}

/// The granular forms with $k_N = f m\,C_N$, $k_T = f m\,C_T$ substituted (see [`mapping_factor`]).
///
/// # Errors
/// As [`mapping_factor`].
pub fn granular_mapped(dim: usize) -> Result<ModelForms, ExactError> {
    let g = model_forms(Model::Granular, dim)?;
    let (f, m) = mapping_factor(dim)?;
    let subs = |s: Symbol| {
        let target = match s {
            s if s == Symbol::K_N => Symbol::C_N,
            s if s == Symbol::K_T => Symbol::C_T,
            _ => return None,
        };
        Some(LinearForm::var(target).scaled(&f, &m))
    };
    Ok(ModelForms {
        model: Model::Microplane,
        dim,
        vars: [Symbol::C_N, Symbol::C_T],
        vol: g.vol.substitute(&subs)?,
        sym: g.sym.substitute(&subs)?,
        lambda: g.lambda.substitute(&subs)?,
        mu: g.mu.substitute(&subs)?,
    })
}

/// The inverse relations (eqs. 24, 43): the model's two variables as linear forms in
/// $(\mu, \lambda)$, by inverting the exact $2\times 2$ map
/// $(\lambda, \mu) = m\,M\,(x_N, x_T)$, giving $m^{-1}M^{-1}$. For $D = 3$:
/// $C_N = 2\mu + 3\lambda$, $C_T = 2\mu - 2\lambda$ and $k = \frac34\frac{V}{Nr^2}C$.
///
/// # Errors
/// [`ExactError::MixedPrefactors`] if $\lambda$, $\mu$ have different prefactors;
/// [`ExactError::DivisionByZero`] if $M$ is singular.
pub fn inverse(forms: &ModelForms) -> Result<[LinearForm; 2], ExactError> {
    let (l, u) = (&forms.lambda, &forms.mu);
    if l.scale() != u.scale() {
        return Err(ExactError::MixedPrefactors {
            left: l.scale().to_string(),
            right: u.scale().to_string(),
        });
    }
    let [x, y] = forms.vars;
    let (a, b, c, d) = (
        l.coefficient(x),
        l.coefficient(y),
        u.coefficient(x),
        u.coefficient(y),
    );
    let det = &a * &d - &b * &c;
    if det.is_zero() {
        return Err(ExactError::DivisionByZero {
            symbol: "the determinant of (λ, μ) in the model's moduli",
        });
    }
    let inv_m = l.scale().inv();
    let row = |p: BigRational, q: BigRational| {
        LinearForm::new(
            inv_m.clone(),
            [(Symbol::LAMBDA, p / &det), (Symbol::MU, q / &det)],
        )
    };
    Ok([row(d, -b), row(-c, a)])
}

/// Young's modulus and Poisson's ratio of a model (eqs. 23, 42 for $D = 3$), see
/// [`engineering_constants`].
///
/// # Errors
/// As [`engineering_constants`].
pub fn model_engineering(forms: &ModelForms) -> Result<(Ratio, Ratio), ExactError> {
    engineering_constants(forms.dim, &forms.lambda, &forms.mu)
}

/// The admissible range of $\nu$ of a model with non-negative stiffnesses: $\nu$ at
/// $x_T = 0$ (upper end) and at $x_N = 0$ (lower end, the limit $x_T/x_N\to\infty$), evaluated
/// exactly; $\nu$ is monotone in $x_T/x_N$ in between. For $D = 3$: $-1 \le \nu \le \tfrac14$
/// (below eqs. 23, 42); for $D = 2$: $-1 \le \nu \le \tfrac13$.
///
/// # Errors
/// As [`model_engineering`], or if $\nu$ cannot be evaluated at an end.
pub fn nu_range(forms: &ModelForms) -> Result<(BigRational, BigRational), ExactError> {
    let (_, nu) = model_engineering(forms)?;
    let [x, y] = forms.vars;
    let at = |nx: i64, ny: i64| {
        nu.eval(&|s| match s {
            s if s == x => Some(int(nx)),
            s if s == y => Some(int(ny)),
            _ => Some(BigRational::one()),
        })
    };
    Ok((at(0, 1)?, at(1, 0)?))
}

/// The inverse relations in $(E, \nu)$ (eqs. 25, 44): $x_N/E$ and $x_T/E$ as [`PerE`].
///
/// # Errors
/// As [`inverse`] and [`PerE::of`].
pub fn inverse_per_e(forms: &ModelForms) -> Result<[PerE; 2], ExactError> {
    let [n, t] = inverse(forms)?;
    Ok([PerE::of(forms.dim, &n)?, PerE::of(forms.dim, &t)?])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engineering::lame_from_engineering;
    use crate::test_util::r;
    use proptest::prelude::*;

    /// $N r^2/V$.
    fn nr2v() -> Monomial {
        Monomial::new([(Symbol::N, 1), (Symbol::R, 2), (Symbol::V, -1)])
    }

    fn form(m: &Monomial, pairs: &[(Symbol, BigRational)]) -> LinearForm {
        LinearForm::new(m.clone(), pairs.to_vec())
    }

    /// Values for every symbol of Table 1 (N, r, V, and the moduli).
    fn bind(pairs: &[(Symbol, BigRational)]) -> impl Fn(Symbol) -> Option<BigRational> + '_ {
        move |s| pairs.iter().find(|(t, _)| *t == s).map(|(_, v)| v.clone())
    }

    #[test]
    fn the_assembly_weight_is_four_n_r_squared_over_v() {
        assert_eq!(granular_weight(), (r(4, 1), nr2v()));
        assert_eq!(nr2v().to_string(), "N r²/V");
        assert_eq!(microplane_weight(3), (r(3, 1), Monomial::one()));
    }

    #[test]
    fn granular_forms_are_eqs_21_and_22() {
        let g = model_forms(Model::Granular, 3).unwrap();
        let (kn, kt) = (Symbol::K_N, Symbol::K_T);
        // eq. 21: C = 4Nr²/(5V)[k_N - k_T] I_vol + 4Nr²/(15V)[2k_N + 3k_T] I
        assert_eq!(g.vol, form(&nr2v(), &[(kn, r(4, 5)), (kt, r(-4, 5))]));
        assert_eq!(g.sym, form(&nr2v(), &[(kn, r(8, 15)), (kt, r(12, 15))]));
        // eq. 22: λ = 4Nr²/(15V)[k_N - k_T], μ = 4Nr²/(15V)[k_N + 3/2 k_T]
        assert_eq!(g.lambda, form(&nr2v(), &[(kn, r(4, 15)), (kt, r(-4, 15))]));
        assert_eq!(g.mu, form(&nr2v(), &[(kn, r(4, 15)), (kt, r(6, 15))]));
        assert_eq!(
            g.lambda.latex_factored(),
            r"\tfrac{4}{15}\,\frac{N r^{2}}{V}\,[k_N - k_T]"
        );
        assert_eq!(
            g.mu.latex_factored(),
            r"\tfrac{4}{15}\,\frac{N r^{2}}{V}\,[k_N + \tfrac{3}{2}k_T]"
        );
        assert_eq!(
            g.sym.latex_primitive(),
            r"\tfrac{4}{15}\,\frac{N r^{2}}{V}\,[2k_N + 3k_T]"
        );
    }

    #[test]
    fn microplane_forms_are_eqs_40_and_41() {
        let c = model_forms(Model::Microplane, 3).unwrap();
        let (cn, ct) = (Symbol::C_N, Symbol::C_T);
        let one = Monomial::one();
        assert_eq!(c.vol, form(&one, &[(cn, r(3, 5)), (ct, r(-3, 5))]));
        assert_eq!(c.sym, form(&one, &[(cn, r(2, 5)), (ct, r(3, 5))]));
        assert_eq!(c.lambda, form(&one, &[(cn, r(1, 5)), (ct, r(-1, 5))]));
        assert_eq!(c.mu, form(&one, &[(cn, r(1, 5)), (ct, r(3, 10))]));
        assert_eq!(
            c.mu.latex_factored(),
            r"\tfrac{1}{5}\,[C_N + \tfrac{3}{2}C_T]"
        );
    }

    #[test]
    fn the_models_coincide_under_k_equals_d_over_4_v_over_n_r2_times_c() {
        // D = 3: 3V/(4Nr²) (eqs. 24 vs 43); D = 2: V/(2Nr²); in general D/4.
        assert_eq!(mapping_factor(3).unwrap(), (r(3, 4), nr2v().inv()));
        assert_eq!(mapping_factor(2).unwrap(), (r(1, 2), nr2v().inv()));
        assert_eq!(nr2v().inv().to_string(), "V/(N r²)");
        for dim in 2..=5 {
            assert_eq!(
                mapping_factor(dim).unwrap(),
                (r(dim as i64, 4), nr2v().inv()),
                "D={dim}"
            );
            let mapped = granular_mapped(dim).unwrap();
            let micro = model_forms(Model::Microplane, dim).unwrap();
            assert_eq!(mapped, micro, "D={dim}");
            // Any other factor breaks the equality.
            let g = model_forms(Model::Granular, dim).unwrap();
            let off = g.lambda.substitute(&|s: Symbol| {
                let t = if s == Symbol::K_N {
                    Symbol::C_N
                } else {
                    Symbol::C_T
                };
                Some(LinearForm::var(t).scaled(&r(1, 3), &nr2v().inv()))
            });
            assert_ne!(off.unwrap(), micro.lambda, "D={dim}");
        }
    }

    #[test]
    fn inverses_are_eqs_24_and_43_and_invert_the_forward_map() {
        let (mu, la) = (Symbol::MU, Symbol::LAMBDA);
        let c = model_forms(Model::Microplane, 3).unwrap();
        let [cn, ct] = inverse(&c).unwrap();
        let one = Monomial::one();
        assert_eq!(cn, form(&one, &[(mu, r(2, 1)), (la, r(3, 1))]));
        assert_eq!(ct, form(&one, &[(mu, r(2, 1)), (la, r(-2, 1))]));
        assert_eq!(
            (cn.latex_sum(), ct.latex_sum()),
            (r"2\mu + 3\lambda".into(), r"2\mu - 2\lambda".into())
        );
        let g = model_forms(Model::Granular, 3).unwrap();
        let [kn, kt] = inverse(&g).unwrap();
        let f = r(3, 4);
        assert_eq!(kn, cn.scaled(&f, &nr2v().inv()));
        assert_eq!(kt, ct.scaled(&f, &nr2v().inv()));
        // Substituting the inverse into the forward map gives back λ and μ.
        for (forms, [x, y]) in [(&c, [&cn, &ct]), (&g, [&kn, &kt])] {
            let subs = |s: Symbol| {
                (s == forms.vars[0])
                    .then(|| x.clone())
                    .or_else(|| (s == forms.vars[1]).then(|| y.clone()))
            };
            assert_eq!(forms.lambda.substitute(&subs).unwrap(), LinearForm::var(la));
            assert_eq!(forms.mu.substitute(&subs).unwrap(), LinearForm::var(mu));
        }
    }

    #[test]
    fn engineering_constants_of_the_assembly_map_onto_those_of_the_microplane_model() {
        let g = model_forms(Model::Granular, 3).unwrap();
        let c = model_forms(Model::Microplane, 3).unwrap();
        let (f, m) = mapping_factor(3).unwrap();
        let subs = |s: Symbol| match s {
            s if s == Symbol::K_N => Some(LinearForm::var(Symbol::C_N).scaled(&f, &m)),
            s if s == Symbol::K_T => Some(LinearForm::var(Symbol::C_T).scaled(&f, &m)),
            _ => None,
        };
        let (ge, gnu) = model_engineering(&g).unwrap();
        let (ce, cnu) = model_engineering(&c).unwrap();
        assert_eq!(ge.substitute(&subs).unwrap(), ce);
        assert_eq!(gnu.substitute(&subs).unwrap(), cnu);
        assert_eq!(ce.latex(), r"\frac{C_N\,(2C_N + 3C_T)}{4C_N + C_T}");
        assert_eq!(cnu.latex(), r"\frac{C_N - C_T}{4C_N + C_T}");
        assert_eq!(
            ge.latex(),
            r"\tfrac{4}{3}\,\frac{N r^{2}}{V}\,\frac{k_N\,(2k_N + 3k_T)}{4k_N + k_T}"
        );
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// eqs. 23 and 42 at exact rational sample values.
        #[test]
        fn eqs_23_and_42_hold_at_rational_points(
            kn in 1_i64..1000, kt in 0_i64..1000, den in 1_i64..50,
            n in 1_i64..10_000, rad in 1_i64..100, vol in 1_i64..10_000,
        ) {
            let (kn, kt) = (r(kn, den), r(kt, den));
            let (n, rad, vol) = (r(n, 1), r(rad, 7), r(vol, 3));
            let vals = [(Symbol::K_N, kn.clone()), (Symbol::K_T, kt.clone()), (Symbol::C_N, kn.clone()),
                        (Symbol::C_T, kt.clone()), (Symbol::N, n.clone()), (Symbol::R, rad.clone()), (Symbol::V, vol.clone())];
            let g = model_forms(Model::Granular, 3).unwrap();
            let c = model_forms(Model::Microplane, 3).unwrap();
            let (ge, gnu) = model_engineering(&g).unwrap();
            let (ce, cnu) = model_engineering(&c).unwrap();
            let pre = r(4, 3) * &n * &rad * &rad / &vol;
            let e = (&kn * (r(2, 1) * &kn + r(3, 1) * &kt)) / (r(4, 1) * &kn + &kt);
            let nu = (&kn - &kt) / (r(4, 1) * &kn + &kt);
            prop_assert_eq!(ge.eval(&bind(&vals)).unwrap(), &pre * &e);
            prop_assert_eq!(ce.eval(&bind(&vals)).unwrap(), e);
            prop_assert_eq!(gnu.eval(&bind(&vals)).unwrap(), nu.clone());
            prop_assert_eq!(cnu.eval(&bind(&vals)).unwrap(), nu);
        }
    }

    #[test]
    fn eqs_25_and_44_at_exact_poisson_ratios() {
        let g = model_forms(Model::Granular, 3).unwrap();
        let c = model_forms(Model::Microplane, 3).unwrap();
        let [gkn, gkt] = inverse(&g).unwrap();
        let [pn, pt] = inverse_per_e(&c).unwrap();
        let one = r(1, 1);
        let e = r(30_000, 1);
        let (n, rad, vol) = (r(5000, 1), r(1, 200), r(2, 1));
        let star = r(3, 4) * &vol / (&n * &rad * &rad);
        for nu in [r(-9, 10), r(-1, 2), r(0, 1), r(1, 5), r(1, 4), r(-1, 7)] {
            let cn = &e / (&one - r(2, 1) * &nu);
            let ct = &e / (&one + &nu) * (&one - r(4, 1) * &nu) / (&one - r(2, 1) * &nu);
            let (l, m) = lame_from_engineering(3, &e, &nu).unwrap();
            let vals = [
                (Symbol::LAMBDA, l),
                (Symbol::MU, m),
                (Symbol::N, n.clone()),
                (Symbol::R, rad.clone()),
                (Symbol::V, vol.clone()),
            ];
            assert_eq!(gkn.eval(&bind(&vals)).unwrap(), &star * &cn, "ν={nu}");
            assert_eq!(gkt.eval(&bind(&vals)).unwrap(), &star * &ct, "ν={nu}");
            assert_eq!(
                pn.eval(&nu).unwrap(),
                crate::decimal::Extended::Finite(&cn / &e)
            );
            assert_eq!(
                pt.eval(&nu).unwrap(),
                crate::decimal::Extended::Finite(&ct / &e)
            );
            if nu == r(1, 4) {
                assert!(ct.is_zero());
            }
        }
        assert_eq!(pn.latex(), r"\frac{E}{1 - 2\nu}");
        assert_eq!(pt.latex(), r"\frac{E\,(1 - 4\nu)}{(1 + \nu)(1 - 2\nu)}");
        let [gpn, _] = inverse_per_e(&g).unwrap();
        assert_eq!(
            gpn.latex(),
            r"\tfrac{3}{4}\,\frac{V}{N r^{2}}\,\frac{E}{1 - 2\nu}"
        );
    }

    #[test]
    fn poisson_range_is_minus_one_to_a_quarter_and_a_third_for_discs() {
        let c3 = model_forms(Model::Microplane, 3).unwrap();
        assert_eq!(nu_range(&c3).unwrap(), (r(-1, 1), r(1, 4)));
        let g3 = model_forms(Model::Granular, 3).unwrap();
        assert_eq!(nu_range(&g3).unwrap(), (r(-1, 1), r(1, 4)));
        let c2 = model_forms(Model::Microplane, 2).unwrap();
        assert_eq!(nu_range(&c2).unwrap(), (r(-1, 1), r(1, 3)));
        // D = 2: λ = (C_N - C_T)/4, μ = (C_N + C_T)/4, ν = (C_N - C_T)/(3C_N + C_T).
        let (_, nu2) = model_engineering(&c2).unwrap();
        assert_eq!(nu2.latex(), r"\frac{C_N - C_T}{3C_N + C_T}");
    }

    #[test]
    fn low_dimensions_are_refused() {
        assert!(model_forms(Model::Granular, 1).is_err());
        assert!(mapping_factor(0).is_err());
        assert!(lame_from_engineering(3, &r(1, 1), &r(-1, 1)).is_err());
        assert!(lame_from_engineering(3, &r(1, 1), &r(1, 2)).is_err());
    }
}
