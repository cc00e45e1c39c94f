//! The elastic microplane model (eqs. 26–47) and the moduli relations
//! (eqs. 41–44, V–D–T split).
//!
//! Tolerances: a rule exact to degree ≥ 4 integrates the quartic densities
//! N⊗N and TᵀT to rounding; the sums have at most a few hundred O(1) terms,
//! so 1e-13 relative holds with a margin. Closed-form relations are a few
//! flops: 1e-14.

use mohr_core::check::{rel_err, rel_err_slice};
use mohr_core::elasticity::moduli::VolumetricDeviatoricTangential as Vdt;
use mohr_core::microplane::elastic::{
    VdtForm, analytic, analytic_vdt, homogenize, homogenize_directional, homogenize_vdt, stress,
};
use mohr_core::plasticity::LawError;
use mohr_core::tensor::fabric::rule_points;
use mohr_core::tensor::mandel::{Dim, MandelDim, MandelMatrix, MandelVector};
use mohr_core::{Isotropic, Material, MaterialError, ModuliError, NormalTangential, SplitError};
use mohr_quadrature::Rule;

const TOL: f64 = 1e-13;

fn flat<const M: usize>(m: &MandelMatrix<M>) -> Vec<f64> {
    m.iter().copied().collect()
}

fn sphere(name: &str) -> Rule<3> {
    mohr_quadrature::sphere(name)
        .expect("registry")
        .into_owned()
}

fn circle(name: &str) -> Rule<2> {
    mohr_quadrature::circle(name)
        .expect("registry")
        .into_owned()
}

fn rule_equals_analytic<const D: usize, const M: usize>(rule: &Rule<D>, nt: &NormalTangential)
where
    Dim<D>: MandelDim<M>,
{
    let by_rule = homogenize::<D, M>(rule_points(rule), nt);
    let exact = analytic::<D, M>(nt);
    let e = rel_err_slice(&flat(&by_rule), &flat(&exact));
    assert!(
        e < TOL,
        "{}: eq. 47 vs eq. 40 off by {e:e}",
        rule.meta().name
    );
    // the stress of eq. 46 is C : ε
    let eps = MandelVector::<M>::from_fn(|a, _| 0.3 - 0.17 * a as f64);
    let s = stress::<D, M>(rule_points(rule), nt, &eps);
    let e = rel_err_slice(s.as_slice(), (exact * eps).as_slice());
    assert!(e < TOL, "{}: eq. 46 vs C:ε off by {e:e}", rule.meta().name);
}

#[test]
fn eq47_by_fine_rules_equals_eq40() {
    let nt = NormalTangential::from_young_poisson(30_000.0, 0.2).expect("in range");
    rule_equals_analytic::<3, 6>(&sphere("lebedev:17"), &nt);
    rule_equals_analytic::<3, 6>(&sphere("bazant-oh:21"), &nt);
    rule_equals_analytic::<2, 3>(&circle("circle:16"), &nt);
    // A coarse rule is not exact: the check can fail.
    let coarse = homogenize::<3, 6>(rule_points(&sphere("lebedev:3")), &nt);
    assert!(rel_err_slice(&flat(&coarse), &flat(&analytic::<3, 6>(&nt))) > 1e-3);
    // Direction-dependent moduli: a constant function is the isotropic sum.
    let rule = sphere("lebedev:17");
    let a = homogenize_directional::<3, 6>(rule_points(&rule), |_| nt);
    assert_eq!(a, homogenize::<3, 6>(rule_points(&rule), &nt));
    // ... and moduli that vary are taken at each point's own direction:
    // C_N = n_1², C_T = 0 gives C_1111 = 3⟨n_1⁶⟩ = 3/7 and C_2222 = 3⟨n_1²n_2⁴⟩ = 3/35
    // (moduli read at another direction, e.g. n_2, would swap the two).
    let c = homogenize_directional::<3, 6>(rule_points(&rule), |n| NormalTangential {
        c_n: n[0] * n[0],
        c_t: 0.0,
    });
    assert!(
        rel_err(c[(0, 0)], 3.0 / 7.0, 0.0) < 1e-13,
        "C_1111 = {}",
        c[(0, 0)]
    );
    assert!(
        rel_err(c[(1, 1)], 3.0 / 35.0, 0.0) < 1e-13,
        "C_2222 = {}",
        c[(1, 1)]
    );
}

#[test]
fn eqs41_to_44_relations() {
    // eq. 41 in D = 3 and its D-generic form for D = 2
    let nt = NormalTangential { c_n: 5.0, c_t: 2.0 };
    let iso = nt.to_isotropic();
    assert!(rel_err(iso.lambda, 0.6, 1.0) < 1e-15 && rel_err(iso.mu, 1.6, 1.0) < 1e-15);
    let iso2 = nt.to_isotropic_in::<2>();
    assert!(rel_err(iso2.lambda, 0.75, 1.0) < 1e-15 && rel_err(iso2.mu, 1.75, 1.0) < 1e-15);
    // eq. 42 equals the engineering constants of eq. 41
    assert!(rel_err(nt.young(), iso.young(), 1.0) < 1e-14);
    assert!(rel_err(nt.poisson(), iso.poisson(), 1.0) < 1e-14);
    // eqs. 43–44 invert them, in D = 3 and D = 2
    for nu in [-0.9, -0.5, 0.0, 0.1, 0.2, 0.25] {
        let e = 7.0;
        let c = NormalTangential::from_young_poisson(e, nu).expect("in range");
        assert!(rel_err(c.c_n, e / (1.0 - 2.0 * nu), 1.0) < 1e-14);
        let c_t = e / (1.0 + nu) * (1.0 - 4.0 * nu) / (1.0 - 2.0 * nu);
        assert!(rel_err(c.c_t, c_t, 1.0) < 1e-14, "ν = {nu}");
        assert!(rel_err(c.young(), e, 1.0) < 1e-14 && rel_err(c.poisson(), nu, 1.0) < 1e-14);
        let iso = Isotropic::from_young_poisson(e, nu).expect("valid");
        let c2 = Material::new(e, nu, 30.0)
            .moduli_in::<2>()
            .expect("in range");
        let back = c2.to_isotropic_in::<2>();
        assert!(rel_err(back.lambda, iso.lambda, iso.mu) < 1e-14);
        assert!(rel_err(back.mu, iso.mu, 1.0) < 1e-14);
    }
}

#[test]
fn out_of_range_poisson_ratio_points_to_the_vdt_split() {
    let err = NormalTangential::from_young_poisson(1.0, 0.3).expect_err("ν > 1/4");
    let msg = err.to_string();
    // ν as recomputed from (λ, μ): 0.3 to rounding.
    assert!(
        matches!(err, SplitError::PoissonOutsideNt { nu } if (nu - 0.3).abs() < 1e-15),
        "{err:?}"
    );
    assert!(
        msg.contains("-1 ≤ ν ≤ 1/4") && msg.contains("V–D–T"),
        "{msg}"
    );
    // The material refuses it alike, naming the ν given and the same way out.
    let err = Material::new(1.0, 0.3, 30.0).law().expect_err("ν > 1/4");
    assert_eq!(err, MaterialError::PoissonOutsideSplit { nu: 0.3 });
    assert_eq!(err.field(), "poisson");
    assert!(err.to_string().contains("V–D–T"), "{err}");
    // …without suggesting that the plastic law (`mohr drive`) takes that split.
    assert!(
        err.to_string().contains("give ν ≤ 1/4")
            && err.to_string().contains("the plastic law does not"),
        "{err}"
    );
    // E = 1e300 is a matter of units, named as such (the driver blamed the
    // material's strength after its norms overflowed).
    for e in [1e300, 1e-300] {
        let err = Material::new(e, 0.2, 30.0)
            .law()
            .expect_err("E out of range");
        assert!(
            matches!(err, MaterialError::YoungRange { value, .. } if value == e),
            "{err:?}"
        );
        assert_eq!(err.field(), "young");
        assert!(err.to_string().contains("1e-150 ≤ E ≤ 1e150"), "{err}");
    }
    Material::new(1e150, 0.2, 30.0)
        .law()
        .expect("the largest E");
    // The hardening bound of a material is −C_T (the modulus of E, ν), not a contact's −k_T.
    let err = Material::new(1.0, 0.2, 30.0)
        .with_hardening(-10.0)
        .law()
        .expect_err("H < -C_T");
    assert!(
        matches!(err, MaterialError::Law(LawError::Hardening { .. })),
        "{err:?}"
    );
    assert!(
        err.to_string().contains("> -C_T = ") && !err.to_string().contains("k_T"),
        "{err}"
    );
    assert_eq!(
        Material::new(1.0, 0.5, 30.0).moduli(),
        Err(MaterialError::Poisson { nu: 0.5 })
    );
    let err = NormalTangential::from_young_poisson(1.0, 0.5).expect_err("ν = 1/2");
    assert_eq!(
        err,
        SplitError::Moduli(ModuliError::PoissonOutOfRange { nu: 0.5 })
    );
    // The V–D–T split takes ν = 0.3 … 0.49 with positive moduli.
    for nu in [-0.99, -0.5, 0.0, 0.3, 0.45, 0.499] {
        let c = Vdt::from_young_poisson(1.0, nu, 1.0).expect("in range");
        assert!(c.c_v > 0.0 && c.c_d > 0.0 && c.c_t > 0.0, "ν = {nu}: {c:?}");
    }
    let err = Vdt::from_isotropic(&Isotropic::from_lame(1.0, -0.1).expect("finite"), 1.0)
        .expect_err("μ < 0");
    assert!(
        matches!(err, SplitError::PoissonOutsideVdt { lambda, mu, .. } if lambda == 1.0 && mu == -0.1),
        "{err:?}"
    );
    assert!(err.to_string().contains("-1 < ν < 1/2"), "{err}");
    let err = Vdt::from_young_poisson(1.0, 0.2, -1.0).expect_err("η < 0");
    assert_eq!(err, SplitError::BadRatio { eta: -1.0 });
}

fn vdt_relations<const D: usize, const M: usize>(rule: &Rule<D>)
where
    Dim<D>: MandelDim<M>,
{
    for (nu, eta) in [
        (-0.8, 1.0),
        (0.1, 0.5),
        (0.3, 1.0),
        (0.45, 0.2),
        (0.49, 3.0),
        (0.2, 0.0),
    ] {
        let iso = Isotropic::from_young_poisson(11.0, nu).expect("valid");
        let c = Vdt::from_isotropic_in::<D>(&iso, eta).expect("in range");
        // C_V = D K, C_T = η C_D, 2μ = (2 C_D + D C_T)/(D+2)
        let d = D as f64;
        assert!(rel_err(c.c_v, d * iso.bulk::<D>(), 1.0) < 1e-14);
        assert!(rel_err(c.c_t, eta * c.c_d, 1.0) < 1e-14);
        assert!(rel_err((2.0 * c.c_d + d * c.c_t) / (d + 2.0), 2.0 * iso.mu, 1.0) < 1e-14);
        // the homogenized V–D–T tensor by a fine rule is the isotropic target, in both forms
        let target = iso.mandel::<D, M>();
        for form in [VdtForm::EnergyConsistent, VdtForm::BazantGambarova] {
            let by_rule = homogenize_vdt::<D, M>(rule_points(rule), &c, form);
            let e = rel_err_slice(&flat(&by_rule), &flat(&target));
            assert!(
                e < TOL,
                "{} ν = {nu} {form:?}: off by {e:e}",
                rule.meta().name
            );
        }
        let e = rel_err_slice(&flat(&analytic_vdt::<D, M>(&c)), &flat(&target));
        assert!(e < 1e-14, "analytic V–D–T off by {e:e}");
    }
    // The N–T split is the V–D–T split with C_V = C_D = C_N.
    let nt = NormalTangential { c_n: 3.0, c_t: 1.2 };
    let as_vdt = Vdt::from_normal_tangential(&nt);
    let a = homogenize_vdt::<D, M>(rule_points(rule), &as_vdt, VdtForm::EnergyConsistent);
    let b = homogenize::<D, M>(rule_points(rule), &nt);
    assert!(rel_err_slice(&flat(&a), &flat(&b)) < TOL);
}

#[test]
fn vdt_relations_and_homogenization() {
    vdt_relations::<3, 6>(&sphere("lebedev:17"));
    vdt_relations::<2, 3>(&circle("circle:16"));
}

/// The two V–D–T forms differ only through ⟨N⟩ ≠ 1/D: on a Monte Carlo rule
/// the Bažant–Gambarova tensor is not major-symmetric, the energy-consistent one is.
#[test]
fn energy_consistent_form_is_symmetric_on_any_rule() {
    let rule = sphere("montecarlo:20:seed=3");
    let c = Vdt::from_young_poisson(1.0, 0.3, 1.0).expect("in range");
    let ec = homogenize_vdt::<3, 6>(rule_points(&rule), &c, VdtForm::EnergyConsistent);
    let bg = homogenize_vdt::<3, 6>(rule_points(&rule), &c, VdtForm::BazantGambarova);
    let asym = |m: &MandelMatrix<6>| (m - m.transpose()).norm() / m.norm();
    assert!(asym(&ec) < 1e-15, "{:e}", asym(&ec));
    assert!(asym(&bg) > 1e-3, "{:e}", asym(&bg));
    // and they agree on an exact rule (checked above) but not here
    assert!(rel_err_slice(&flat(&ec), &flat(&bg)) > 1e-3);
}
