//! Property tests of the tensor identities of eqs. 4, 5, 7, 14, 29 and 36 and
//! of the Mandel fast path, written once generic over the dimension and run
//! for D = 2 and D = 3, in the project's two styles: proptest (with
//! shrinking strategies) and quickcheck (with hand-written shrinkers).
//!
//! Tolerances: every identity here is an algebraic identity whose two sides
//! are sums of at most D² + 1 products. The standard componentwise bound
//! (Higham, Accuracy and Stability, §3.1) is then |a − b| ≤ γ·s with s the same
//! expression evaluated on the absolute values of the inputs (computed below
//! as `scale`) and γ ≈ (D²+1)·u ≈ 1.1e-15 in the worst case; typical errors
//! are √(D²)·u. We assert the 1e-15 relative to that scale.

use mohr_core::check::rel_err_slice;
use mohr_core::tensor::mandel::{self, Dim, MandelDim, Projections};
use mohr_core::tensor::projection::{
    normal, normal_normal, normal_part, tangential, tangential_part, tangential_tangential,
};
use mohr_core::tensor::tensor2::{ddot, dyad, sym};
use mohr_core::{Isotropic, IsotropicFit, Tensor2, Tensor4, Vector};
use proptest::prelude::*;
use quickcheck::{Arbitrary, Gen, QuickCheck};
use std::f64::consts::SQRT_2;

const TOL: f64 = 1e-15;

fn flat2<const D: usize>(t: &Tensor2<D>) -> Vec<f64> {
    t.iter().copied().collect()
}

fn flat4<const D: usize>(c: &Tensor4<D>) -> Vec<f64> {
    c.0.iter().flatten().flatten().flatten().copied().collect()
}

/// Everything asserted for one sample: unit `n`, symmetric `e`, vector `v`,
/// Lamé pair `(lambda, mu)`. Returns the first failure as a readable message.
fn identities<const D: usize, const M: usize>(
    n: Vector<D>,
    e: Tensor2<D>,
    v: Vector<D>,
    lame: (f64, f64),
) -> Result<(), String>
where
    Dim<D>: MandelDim<M>,
{
    // `scale`: the reference evaluated on absolute values (see the module docs).
    let check = |what: &str, a: &[f64], b: &[f64], scale: f64| {
        let diff = a
            .iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        let r = if scale > 0.0 { diff / scale } else { diff };
        if r <= TOL {
            Ok(())
        } else {
            Err(format!(
                "{what}: error {diff:e} is {r:e} of the scale {scale:e} (> {TOL:e})"
            ))
        }
    };
    let (abs_n, abs_e) = (n.abs(), e.abs());
    let e_scale = abs_n.dot(&(abs_e * abs_n)).max((abs_e * abs_n).max());
    // eq. 4/29: N:ε = n·ε·n
    let n_e = ddot(&normal(&n), &e);
    check("N:e = n.e.n", &[n_e], &[n.dot(&(e * n))], e_scale)?;
    check("N:e = normal_part", &[normal_part(&n, &e)], &[n_e], e_scale)?;
    // eq. 4/29: T:ε = ε·n − (n·ε·n) n, and it is tangential
    let t = tangential(&n);
    let et = t.ddot(&e);
    let direct: Vector<D> = e * n - n * n.dot(&(e * n));
    check(
        "T:e = e.n - (n.e.n) n",
        et.as_slice(),
        direct.as_slice(),
        e_scale,
    )?;
    let tp = tangential_part(&n, &e);
    check(
        "T:e = tangential_part",
        tp.as_slice(),
        et.as_slice(),
        e_scale,
    )?;
    if et.dot(&n).abs() > TOL * e_scale {
        return Err(format!("(T:e).n = {:e} is not 0", et.dot(&n)));
    }
    // eqs. 14/36: [v⊗n]^sym = T^T·v for v ⟂ n
    let vt = v - n * n.dot(&v);
    // v ⟂ n is built as v − (n·v) n: its rounding (of order u·|v|) enters n·v_T in T^T·v_T.
    let v_scale = v.abs().max() * (1.0 + abs_n.sum());
    let lhs = sym(&dyad(&vt, &n));
    let ttv = t.transpose().dot(&vt);
    check("[v x n]^sym = T^T.v", &flat2(&ttv), &flat2(&lhs), v_scale)?;
    // symmetries of the stiffness densities (eqs. 7, 16, 38)
    let (nn, tt) = (normal_normal(&n), tangential_tangential(&n));
    for (name, c) in [("N x N", &nn), ("T^T.T", &tt)] {
        let s = c.max_abs();
        if c.minor_asymmetry() > TOL * s || c.major_asymmetry() > TOL * s {
            return Err(format!("{name} lacks minor or major symmetry: {c:?}"));
        }
    }
    // Mandel round trips and contractions against the full-index forms
    let em = mandel::from_tensor2::<D, M>(&e);
    let e_back = mandel::to_tensor2::<D, M>(&em);
    check(
        "tensor2 round trip",
        &flat2(&e_back),
        &flat2(&e),
        abs_e.max(),
    )?;
    let iso = Isotropic::from_lame(lame.0, lame.1).expect("finite Lamé pair");
    let c_full = iso.tensor::<D>() + nn * 3.0 + tt * 0.7;
    let c_abs = Tensor4::<D>::from_fn(|i, j, k, l| c_full.0[i][j][k][l].abs());
    let c_m = mandel::from_tensor4::<D, M>(&c_full);
    let c_back = mandel::to_tensor4::<D, M>(&c_m);
    check(
        "tensor4 round trip",
        &flat4(&c_back),
        &flat4(&c_full),
        c_abs.max_abs(),
    )?;
    let s_full = mandel::from_tensor2::<D, M>(&c_full.ddot2(&e));
    let ce_scale = c_abs.ddot2(&abs_e).abs().max() * SQRT_2;
    check(
        "C:e Mandel vs full",
        (c_m * em).as_slice(),
        s_full.as_slice(),
        ce_scale,
    )?;
    let iso_m = mandel::from_tensor4::<D, M>(&iso.tensor::<D>());
    let iso_direct = iso.mandel::<D, M>();
    check(
        "iso Mandel",
        iso_direct.as_slice(),
        iso_m.as_slice(),
        iso_m.abs().max(),
    )?;
    let p = Projections::<D, M>::new(&n);
    check("N_m.e_m = N:e", &[p.normal.dot(&em)], &[n_e], e_scale)?;
    check(
        "T_m e_m = T:e",
        (p.tangential * em).as_slice(),
        et.as_slice(),
        e_scale,
    )?;
    let tv = mandel::from_tensor2::<D, M>(&ttv);
    let tv_m = p.tangential.transpose() * vt;
    check(
        "T_m^T v = T^T.v",
        tv_m.as_slice(),
        tv.as_slice(),
        v_scale * SQRT_2,
    )?;
    let nn_m = mandel::from_tensor4::<D, M>(&nn);
    // entries of N⊗N are products of four unit-bounded numbers (times 2 in Mandel)
    check(
        "N x N Mandel",
        p.normal_normal().as_slice(),
        nn_m.as_slice(),
        2.0,
    )?;
    let tt_m = mandel::from_tensor4::<D, M>(&tt);
    // |T| entries are ≤ 2 and T^T·T sums D products: scale 2·D·|T|²_max.
    let tt_direct = p.tangential_tangential();
    check(
        "T^T.T Mandel",
        tt_direct.as_slice(),
        tt_m.as_slice(),
        8.0 * D as f64,
    )?;
    // isotropic construction and extraction are inverse
    let fit = IsotropicFit::of_tensor::<D, M>(&iso.tensor::<D>());
    let back = [fit.iso.lambda, fit.iso.mu];
    // λ is recovered as a difference (α − β)/D: its error is relative to |λ| + |μ|.
    let tol_lame = 8.0 * f64::EPSILON * (lame.0.abs() + lame.1.abs());
    if (back[0] - lame.0).abs() > tol_lame || (back[1] - lame.1).abs() > tol_lame {
        return Err(format!(
            "isotropic extraction gave {back:?}, expected {lame:?}"
        ));
    }
    if fit.distance > 4.0 * f64::EPSILON {
        return Err(format!(
            "isotropic tensor reported at distance {:e}",
            fit.distance
        ));
    }
    let aniso = IsotropicFit::of_tensor::<D, M>(&nn);
    if aniso.distance < 0.1 {
        return Err(format!(
            "N x N (anisotropic) reported at distance {:e}",
            aniso.distance
        ));
    }
    Ok(())
}

fn unit<const D: usize>(raw: [f64; D]) -> Option<Vector<D>> {
    let v = Vector::<D>::from(raw);
    let norm = v.norm();
    (norm > 0.1).then(|| v / norm)
}

fn sym_from<const D: usize>(raw: &[f64]) -> Tensor2<D> {
    sym(&Tensor2::<D>::from_fn(|i, j| raw[i * D + j]))
}

// ---------------------------------------------------------------- proptest

fn coords<const K: usize>() -> impl Strategy<Value = [f64; K]> {
    proptest::array::uniform(-1.0f64..1.0)
}

macro_rules! proptest_dim {
    ($name:ident, $d:literal, $m:literal) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(256))]
            #[test]
            fn $name(
                n in coords::<$d>().prop_filter("direction too short to normalize", |c| unit(*c).is_some()),
                e in proptest::collection::vec(-1.0f64..1.0, $d * $d),
                v in coords::<$d>(),
                lambda in -0.5f64..2.0,
                mu in 0.1f64..2.0,
            ) {
                let n = unit(n).expect("filtered");
                let res = identities::<$d, $m>(n, sym_from::<$d>(&e), Vector::<$d>::from(v), (lambda, mu));
                prop_assert!(res.is_ok(), "{}", res.unwrap_err());
            }
        }
    };
}

proptest_dim!(proptest_identities_d2, 2, 3);
proptest_dim!(proptest_identities_d3, 3, 6);

// -------------------------------------------------------------- quickcheck

/// A sample for quickcheck: raw coordinates in [-1, 1] (direction, strain,
/// vector) and a Lamé pair; shrinking halves entries toward zero one at a time.
#[derive(Debug, Clone)]
struct Sample<const D: usize> {
    n: [f64; D],
    e: Vec<f64>,
    v: [f64; D],
    lame: (f64, f64),
}

fn unit_interval(g: &mut Gen) -> f64 {
    // u32 → [-1, 1]: quickcheck's own f64 includes NaN and infinities.
    f64::from(u32::arbitrary(g)) / f64::from(u32::MAX) * 2.0 - 1.0
}

impl<const D: usize> Arbitrary for Sample<D> {
    fn arbitrary(g: &mut Gen) -> Self {
        Self {
            n: std::array::from_fn(|_| unit_interval(g)),
            e: (0..D * D).map(|_| unit_interval(g)).collect(),
            v: std::array::from_fn(|_| unit_interval(g)),
            lame: (unit_interval(g) + 0.5, 1.05 + 0.95 * unit_interval(g)),
        }
    }

    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        let base = self.clone();
        let total = 2 * D + D * D;
        Box::new((0..total).filter_map(move |k| {
            let mut s = base.clone();
            let slot = if k < D {
                &mut s.n[k]
            } else if k < 2 * D {
                &mut s.v[k - D]
            } else {
                &mut s.e[k - 2 * D]
            };
            if *slot == 0.0 {
                return None;
            }
            *slot = if slot.abs() < 2e-3 {
                0.0
            } else {
                (*slot * 0.5 * 1e3).round() / 1e3
            };
            Some(s)
        }))
    }
}

fn quickcheck_dim<const D: usize, const M: usize>()
where
    Dim<D>: MandelDim<M>,
{
    fn prop<const D: usize, const M: usize>(s: Sample<D>) -> quickcheck::TestResult
    where
        Dim<D>: MandelDim<M>,
    {
        let Some(n) = unit(s.n) else {
            return quickcheck::TestResult::discard();
        };
        match identities::<D, M>(n, sym_from::<D>(&s.e), Vector::<D>::from(s.v), s.lame) {
            Ok(()) => quickcheck::TestResult::passed(),
            Err(msg) => quickcheck::TestResult::error(msg),
        }
    }
    QuickCheck::new()
        .tests(256)
        .min_tests_passed(256)
        .max_tests(10_000)
        .quickcheck(prop::<D, M> as fn(Sample<D>) -> quickcheck::TestResult);
}

#[test]
fn quickcheck_identities_d2() {
    quickcheck_dim::<2, 3>();
}

#[test]
fn quickcheck_identities_d3() {
    quickcheck_dim::<3, 6>();
}

/// The identities above must be able to fail: a wrong projection is caught.
#[test]
fn a_wrong_tangential_projection_is_caught() {
    let n = Vector::<3>::new(0.6, 0.0, 0.8);
    let e = sym_from::<3>(&[0.3, 0.1, -0.2, 0.1, 0.5, 0.4, -0.2, 0.4, -0.7]);
    let wrong: Vector<3> = e * n; // forgetting to remove the normal part
    let right = tangential(&n).ddot(&e);
    assert!(rel_err_slice(wrong.as_slice(), right.as_slice()) > 1e-3);
}

/// The isotropic tensor (eqs. 21, 40) has both minor symmetries and the major
/// one exactly: $\mathcal I$ is the symmetrized unit, not $\delta_{ik}\delta_{jl}$.
#[test]
fn isotropic_tensor_has_minor_and_major_symmetry() {
    let iso = Isotropic::from_young_poisson(30000.0, 0.2).unwrap();
    for a in [
        iso.tensor::<3>().minor_asymmetry(),
        iso.tensor::<3>().major_asymmetry(),
        iso.tensor::<2>().minor_asymmetry(),
        iso.tensor::<2>().major_asymmetry(),
    ] {
        assert_eq!(a, 0.0);
    }
    // The check can fail: the unsymmetrized unit is not minor-symmetric.
    let mut plain = Tensor4::<3>::zero();
    for i in 0..3 {
        for j in 0..3 {
            plain.0[i][j][i][j] = 1.0;
        }
    }
    assert_eq!(plain.minor_asymmetry(), 1.0);
}

/// The numerical fabric tensors (eq. 6) on an exact rule: $\langle\mathbf n\otimes\mathbf n\rangle = \tfrac13\mathbf 1$
/// and $\langle n_in_jn_kn_l\rangle = \tfrac1{15}(\delta_{ij}\delta_{kl} + \delta_{ik}\delta_{jl} + \delta_{il}\delta_{jk})$.
#[test]
fn fabric_tensors_of_an_exact_rule_are_the_isotropic_moments() {
    let rule = mohr_quadrature::sphere("lebedev:17").unwrap();
    let second = mohr_core::tensor::fabric::second(mohr_core::tensor::fabric::rule_points(&rule));
    let fourth = mohr_core::tensor::fabric::fourth(mohr_core::tensor::fabric::rule_points(&rule));
    let d = mohr_core::tensor::tensor2::kronecker;
    for i in 0..3 {
        for j in 0..3 {
            assert!((second[(i, j)] - d(i, j) / 3.0).abs() < 1e-15);
            for k in 0..3 {
                for l in 0..3 {
                    let exact = (d(i, j) * d(k, l) + d(i, k) * d(j, l) + d(i, l) * d(j, k)) / 15.0;
                    assert!(
                        (fourth.0[i][j][k][l] - exact).abs() < 1e-15,
                        "<n{i} n{j} n{k} n{l}> = {}",
                        fourth.0[i][j][k][l]
                    );
                }
            }
        }
    }
}
