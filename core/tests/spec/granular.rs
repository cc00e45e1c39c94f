//! The discrete granular model (eqs. 1–25): the Mandel fast path of eq. 16
//! against the full-index reference, eq. 15 against eq. 16, the stress of
//! eq. 12 and its sign, fabric, coordination, force statistics, the periodic
//! cell, the continuum limit in D = 2 and D = 3, and the typed input errors.
//!
//! Tolerances: the fast path and the reference are algebraically identical
//! sums of O(1) terms over at most a few hundred contacts, so they agree to a
//! small multiple of 2.2e-16 times the number of terms; 1e-13 relative leaves
//! a margin of ~10 for 50 terms. Exact rules (degree ≥ 4, the integrands are
//! quartic in n) reproduce the analytic fabric integrals to the same bound.

use mohr_core::check::{rel_err, rel_err_slice};
use mohr_core::granular::{
    Assembly, Cell, Contact, ContactStiffness, GranularError, Packing, dem_to_mohr,
};
use mohr_core::tensor::mandel::{self, Dim, MandelDim, MandelMatrix};
use mohr_core::tensor::projection::{normal_normal, tangential_tangential};
use mohr_core::tensor::tensor2::symmetric_from;
use mohr_core::{Isotropic, SplitError, Tensor2, Tensor4, Vector};
use mohr_quadrature::Rule;

const TOL: f64 = 1e-13;

/// A deterministic pseudo-random sequence in [-1, 1) (no test depends on its quality).
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

fn random_assembly<const D: usize>(n: usize, seed: u64) -> Assembly<D> {
    let mut s = seed;
    let contacts = (0..n)
        .map(|_| {
            let l = Vector::<D>::from_fn(|_, _| lcg(&mut s)) + Vector::<D>::from_element(0.05);
            let (k_n, k_t) = (1.5 + lcg(&mut s), 0.7 + 0.5 * lcg(&mut s));
            Contact::new(l)
                .and_then(|c| c.with_stiffness(k_n, k_t))
                .expect("valid contact")
        })
        .collect();
    Assembly::new(contacts, 3.7).expect("valid assembly")
}

/// Eq. 16 in full index form, the reference of the fast path.
fn reference_tensor<const D: usize>(a: &Assembly<D>) -> Tensor4<D> {
    let mut c = Tensor4::<D>::zero();
    for contact in a.contacts() {
        let (k_n, k_t) = contact.stiffness().expect("stiffness");
        let n = contact.normal();
        let l2 = contact.length().powi(2);
        c = c + (normal_normal(&n) * k_n + tangential_tangential(&n) * k_t) * l2;
    }
    c * (1.0 / a.volume())
}

fn flat<const M: usize>(m: &MandelMatrix<M>) -> Vec<f64> {
    m.iter().copied().collect()
}

fn fast_path_matches_reference<const D: usize, const M: usize>()
where
    Dim<D>: MandelDim<M>,
{
    for seed in 1..6 {
        let a = random_assembly::<D>(50, seed);
        let fast = a.voigt_tensor::<M>().expect("stiffness given");
        let slow = mandel::from_tensor4::<D, M>(&reference_tensor(&a));
        let r = rel_err_slice(&flat(&fast), &flat(&slow));
        assert!(r < TOL, "D = {D}, seed {seed}: fast path off by {r:e}");
        // eq. 15 = eq. 16 : ε, with the stress summed from the eq. 8 forces by eq. 12
        let eps = symmetric_from::<D>(std::array::from_fn(|i| {
            std::array::from_fn(|j| 0.1 * (i as f64 + 1.0) - 0.07 * j as f64)
        }));
        let from_forces = a.voigt_stress(&eps).expect("stiffness given");
        let from_tensor = mandel::to_tensor2::<D, M>(&(fast * mandel::from_tensor2::<D, M>(&eps)));
        let r = rel_err_slice(from_forces.as_slice(), from_tensor.as_slice());
        assert!(r < TOL, "D = {D}: eq. 15 vs eq. 16 off by {r:e}");
    }
}

#[test]
fn eq16_fast_path_equals_full_index_reference() {
    fast_path_matches_reference::<2, 3>();
    fast_path_matches_reference::<3, 6>();
}

/// The test above must be able to fail: dropping the tangential term is caught.
#[test]
fn a_wrong_voigt_tensor_is_caught() {
    let a = random_assembly::<3>(20, 9);
    let fast = a.voigt_tensor::<6>().expect("stiffness");
    let mut wrong = Tensor4::<3>::zero();
    for c in a.contacts() {
        let (k_n, _) = c.stiffness().expect("stiffness");
        wrong = wrong + normal_normal(&c.normal()) * (k_n * c.length().powi(2) / a.volume());
    }
    let wrong = mandel::from_tensor4::<3, 6>(&wrong);
    assert!(rel_err_slice(&flat(&wrong), &flat(&fast)) > 1e-3);
}

#[test]
fn eq12_stress_sign_symmetry_and_skew_part() {
    // One compressed contact along z: DEM reports the repulsive force on
    // particle 2 along +n; mohr's stress is negative (compression).
    let l = Vector::<3>::new(0.0, 0.0, 2.0);
    let c = Contact::new(l)
        .and_then(|c| c.with_force_on_particle2(Vector::<3>::new(0.0, 0.0, 3.0)))
        .expect("valid");
    assert_eq!(c.force(), Some(Vector::<3>::new(0.0, 0.0, -3.0)));
    let a = Assembly::new(vec![c], 4.0).expect("valid");
    let s = a.stress().expect("forces given");
    assert_eq!(s.sym[(2, 2)], -1.5); // -3 · 2 / 4
    assert_eq!(s.skew_ratio, 0.0);
    assert_eq!(dem_to_mohr(s.sym)[(2, 2)], 1.5); // the DEM code's compression-positive value
    // A purely tangential force makes the sum unsymmetric: f ⊗ l = -e_x ⊗ 2 e_z,
    // whose skew part has the same Frobenius norm as its symmetric part.
    let c = Contact::new(l)
        .and_then(|c| c.with_force_on_particle2(Vector::<3>::new(1.0, 0.0, 0.0)))
        .expect("valid");
    let s = Assembly::new(vec![c], 1.0)
        .expect("valid")
        .stress()
        .expect("forces");
    assert_eq!(s.full[(0, 2)], -2.0);
    assert_eq!(s.sym[(0, 2)], -1.0);
    assert!(rel_err(s.skew_ratio, std::f64::consts::FRAC_1_SQRT_2, 1.0) < 1e-15);
    // Without forces on every contact there is no stress.
    let a = random_assembly::<2>(3, 1);
    assert!(a.stress().is_none() && a.force_stats().is_none());
}

#[test]
fn fabric_coordination_and_force_statistics() {
    let mut contacts = Vec::new();
    // A square of four discs 0..3 with four contacts, forces along ∓n.
    let pairs = [(0, 1), (1, 2), (2, 3), (3, 0)];
    let dirs = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]];
    let f_n = [-2.0, -1.0, -3.0, 1.0]; // mohr's f_N; the last contact is tensile
    for ((&(i, j), d), f) in pairs.iter().zip(dirs).zip(f_n) {
        let n = Vector::<2>::from(d);
        let tangent = Vector::<2>::new(-n[1], n[0]);
        let f_mohr = n * f + tangent * 0.5;
        let c = Contact::new(n * 2.0)
            .and_then(|c| c.with_force_on_particle2(dem_to_mohr(f_mohr)))
            .expect("valid")
            .with_ids(i, j);
        contacts.push(c);
    }
    let a = Assembly::new(contacts, 16.0).expect("valid");
    assert_eq!(a.particles(), Some(4));
    assert_eq!(a.coordination_number(), Some(2.0));
    let a5 = a.clone().with_particles(5).expect("positive");
    assert_eq!(a5.coordination_number(), Some(1.6));
    let h = a.homogenize::<3>();
    // ⟨n⊗n⟩ of the four axis directions is 1/2; ⟨n1^4⟩ = 1/2, ⟨n1^2 n2^2⟩ = 0.
    assert_eq!(h.fabric2, Tensor2::<2>::identity() * 0.5);
    assert_eq!(h.fabric4[(0, 0)], 0.5);
    assert_eq!(h.fabric4[(0, 1)], 0.0);
    assert!(h.voigt.is_none());
    assert_eq!(h.coordination, Some(2.0));
    // absent values compare equal (they are stored as NaN inside)
    let bare = Contact::new(Vector::<2>::new(1.0, 0.0)).expect("valid");
    assert_eq!(bare, bare);
    assert_eq!((bare.stiffness(), bare.force()), (None, None));
    let st = a.force_stats().expect("forces");
    assert_eq!((st.count, st.compressive, st.tensile), (4, 3, 1));
    assert_eq!(
        (st.min_normal, st.max_normal, st.mean_normal),
        (-3.0, 1.0, -1.25)
    );
    let var: f64 = f_n.iter().map(|f| (f + 1.25f64).powi(2)).sum::<f64>() / 4.0;
    assert!(rel_err(st.std_normal, var.sqrt(), 1.0) < 1e-15);
    assert_eq!((st.mean_tangential, st.max_tangential), (0.5, 0.5));
    assert_eq!(st.max_friction_ratio, 0.5); // 0.5 / 1
}

#[test]
fn periodic_cell_volume_and_minimum_image() {
    let cell = Cell::<3>::new([
        Vector::<3>::new(2.0, 0.0, 0.0),
        Vector::<3>::new(1.0, 3.0, 0.0),
        Vector::<3>::new(0.0, 0.0, 4.0),
    ])
    .expect("valid cell");
    assert!(rel_err(cell.volume(), 24.0, 1.0) < 1e-15);
    // x2 - x1 across the periodic boundary: 0.1 h1 + 0.9 h2 - 0.05 h3 → 0.1 h1 - 0.1 h2 - 0.05 h3
    let h = cell.vectors();
    let d = h * Vector::<3>::new(0.1, 0.9, -0.05);
    let l = cell.minimum_image(&d);
    let want = h * Vector::<3>::new(0.1, -0.1, -0.05);
    assert!(rel_err_slice(l.as_slice(), want.as_slice()) < 1e-14);
    let c = Contact::new(l).expect("valid");
    let a = Assembly::periodic(vec![c], cell).expect("valid");
    assert!(rel_err(a.volume(), 24.0, 1.0) < 1e-15);
    let flat = Cell::<2>::new([Vector::<2>::new(1.0, 1.0), Vector::<2>::new(2.0, 2.0)]);
    let err = flat.expect_err("degenerate");
    assert!(matches!(err, GranularError::DegenerateCell { .. }));
    assert!(err.to_string().contains("linearly independent"), "{err}");
}

#[test]
fn bad_input_is_refused_with_value_and_fix() {
    let err = Contact::new(Vector::<3>::zeros()).expect_err("zero branch");
    assert_eq!(err, GranularError::ZeroBranch { length: 0.0 });
    // The message says how to fix it.
    assert!(err.to_string().contains("minimum-image"), "{err}");
    let err = Contact::new(Vector::<2>::new(f64::NAN, 1.0)).expect_err("NaN");
    assert!(
        matches!(err, GranularError::NonFinite { what: "branch vector component", value } if value.is_nan()),
        "{err:?}"
    );
    let c = Contact::new(Vector::<2>::new(1.0, 0.0)).expect("valid");
    let err = c.with_stiffness(f64::INFINITY, 1.0).expect_err("inf");
    assert_eq!(
        err,
        GranularError::NonFinite {
            what: "k_N",
            value: f64::INFINITY
        }
    );
    assert_eq!(
        c.with_force_on_particle2(Vector::<2>::new(0.0, f64::NEG_INFINITY)),
        Err(GranularError::NonFinite {
            what: "force component",
            value: f64::NEG_INFINITY
        })
    );
    for v in [0.0, -1.0, f64::NAN] {
        let err = Assembly::new(vec![c], v).expect_err("bad volume");
        assert!(
            matches!(err, GranularError::BadVolume { volume } if volume.to_bits() == v.to_bits()),
            "{err:?}"
        );
    }
    assert_eq!(
        Assembly::<2>::new(vec![], 1.0),
        Err(GranularError::NoContacts)
    );
    assert_eq!(
        Packing::new(0, 1.0, 1.0),
        Err(GranularError::BadCount {
            what: "number of contacts N",
            value: 0
        })
    );
    assert_eq!(
        Packing::new(5, -1.0, 1.0),
        Err(GranularError::BadRadius {
            what: "radius r",
            value: -1.0
        })
    );
}

fn rule_assembly<const D: usize>(
    rule: &Rule<D>,
    radius: f64,
    volume: f64,
    k: ContactStiffness,
) -> Assembly<D> {
    Assembly::on_rule(
        mohr_core::tensor::fabric::rule_points(rule),
        radius,
        volume,
        &k,
    )
    .expect("valid")
}

/// Eqs. 17–22: contacts on the points of an equal-weight rule exact to degree
/// 4 give the continuum limit exactly; in D = 3 the paper's constants are
/// written out here independently of the library's D-generic ones.
#[test]
fn continuum_limit_d3_matches_the_papers_constants() {
    let (r, v, k) = (0.3, 2.0, ContactStiffness { k_n: 2.0, k_t: 0.5 });
    let p = Packing::new(100, r, v).expect("valid");
    let n = 100.0;
    let lambda = 4.0 * n * r * r / (15.0 * v) * (k.k_n - k.k_t); // eq. 22
    let mu = 4.0 * n * r * r / (15.0 * v) * (k.k_n + 1.5 * k.k_t);
    let iso = p.isotropic::<3>(&k);
    assert!(rel_err(iso.lambda, lambda, 1.0) < 1e-15 && rel_err(iso.mu, mu, 1.0) < 1e-15);
    // eq. 23
    let e =
        4.0 * n * r * r / (3.0 * v) * k.k_n * (2.0 * k.k_n + 3.0 * k.k_t) / (4.0 * k.k_n + k.k_t);
    let nu = (k.k_n - k.k_t) / (4.0 * k.k_n + k.k_t);
    assert!(rel_err(iso.young(), e, 1.0) < 1e-14 && rel_err(iso.poisson(), nu, 1.0) < 1e-14);
    // eqs. 24–25 invert them
    let back = p.stiffness_for::<3>(&iso).expect("in range");
    assert!(rel_err(back.k_n, k.k_n, 1.0) < 1e-14 && rel_err(back.k_t, k.k_t, 1.0) < 1e-14);
    let f = 3.0 * v / (4.0 * n * r * r);
    let k25 = p.stiffness_from_young_poisson(e, nu).expect("in range");
    assert!(rel_err(k25.k_n, f * e / (1.0 - 2.0 * nu), 1.0) < 1e-14);
    assert!(
        rel_err(
            k25.k_t,
            f * e / (1.0 + nu) * (1.0 - 4.0 * nu) / (1.0 - 2.0 * nu),
            1.0
        ) < 1e-14
    );
    // ν > 1/4 has no N–T contact stiffness (Fig. 4)
    let err = p
        .stiffness_for::<3>(&Isotropic::from_young_poisson(1.0, 0.3).expect("valid"))
        .expect_err("ν > 1/4");
    assert!(matches!(err, SplitError::PoissonOutsideNt { .. }));
}

fn rule_limit<const D: usize, const M: usize>(rule: &Rule<D>)
where
    Dim<D>: MandelDim<M>,
{
    let (r, v, k) = (0.25, 3.0, ContactStiffness { k_n: 1.7, k_t: 0.6 });
    let a = rule_assembly(rule, r, v, k);
    let p = Packing::new(rule.len(), r, v).expect("valid");
    let discrete = a.voigt_tensor::<M>().expect("stiffness");
    let limit = p.tensor::<D, M>(&k);
    let e = rel_err_slice(&flat(&discrete), &flat(&limit));
    assert!(
        e < TOL,
        "{}: eq. 16 vs eq. 21 off by {e:e}",
        rule.meta().name
    );
    // and the fabric identities D⟨N⊗N⟩ = (D I_vol + 2I)/(D+2), D⟨TᵀT⟩ = D(I − I_vol)/(D+2)
    let d = D as f64;
    let (nn_rule, tt) = mohr_core::tensor::fabric::projection_means::<D, M>(
        mohr_core::tensor::fabric::rule_points(rule),
    );
    let nn = mandel::from_tensor4::<D, M>(
        &((Tensor4::<D>::vol_identity() * d + Tensor4::<D>::sym_identity() * 2.0)
            * (1.0 / (d * (d + 2.0)))),
    );
    let e = rel_err_slice(&flat(&nn_rule), &flat(&nn));
    assert!(e < TOL, "{}: ⟨N⊗N⟩ off by {e:e}", rule.meta().name);
    let equal = rule.weights().iter().all(|&w| w == rule.weights()[0]);
    if equal {
        // the assembly's own (unweighted) fabric is then the rule's
        let f4 = a.homogenize::<M>().fabric4;
        let e = rel_err_slice(&flat(&f4), &flat(&nn));
        assert!(
            e < TOL,
            "{}: assembly ⟨n⊗n⊗n⊗n⟩ off by {e:e}",
            rule.meta().name
        );
    }
    let tt_exact =
        mandel::from_tensor4::<D, M>(&(Tensor4::<D>::dev_identity() * (1.0 / (d + 2.0))));
    let e = rel_err_slice(&flat(&tt), &flat(&tt_exact));
    assert!(e < TOL, "{}: ⟨TᵀT⟩ off by {e:e}", rule.meta().name);
}

/// The D = 2 disc constants (λ = Nr²(k_N − k_T)/(2V), μ = Nr²(k_N + k_T)/(2V))
/// against a fine circle rule (equally spaced points are exact to degree N−1).
#[test]
fn continuum_limit_d2_discs_against_a_fine_circle_rule() {
    let rule = mohr_quadrature::circle("circle:64").expect("built-in");
    rule_limit::<2, 3>(&rule);
    let (n, r, v, k) = (64.0, 0.25, 3.0, ContactStiffness { k_n: 1.7, k_t: 0.6 });
    let iso = Packing::new(64, r, v).expect("valid").isotropic::<2>(&k);
    assert!(rel_err(iso.lambda, n * r * r * (k.k_n - k.k_t) / (2.0 * v), 1.0) < 1e-15);
    assert!(rel_err(iso.mu, n * r * r * (k.k_n + k.k_t) / (2.0 * v), 1.0) < 1e-15);
    // Equally spaced points integrate cos(mθ) exactly unless N divides m; the
    // quartic fabric has m = 0, 2, 4, so 4 points are not isotropic (3 are):
    // the check can fail.
    let coarse = mohr_quadrature::circle("circle:4").expect("built-in");
    let a = rule_assembly(&coarse, r, v, k);
    let p = Packing::new(4, r, v).expect("valid");
    let e = rel_err_slice(
        &flat(&a.voigt_tensor::<3>().expect("k")),
        &flat(&p.tensor::<2, 3>(&k)),
    );
    assert!(
        e > 1e-3,
        "circle:4 should not reach the continuum limit, off by {e:e}"
    );
}

#[test]
fn continuum_limit_d3_against_a_fine_sphere_rule() {
    rule_limit::<3, 6>(&mohr_quadrature::sphere("lebedev:17").expect("built-in"));
}

/// Eqs. 1–4 and 8–9 per contact: Δl = ε·l, Δl_N = |l| N:ε, Δl_T = |l| T:ε
/// (through the full-index projections), f = k_N Δl_N n + k_T Δl_T.
#[test]
fn eqs1_to_9_contact_kinematics_and_force() {
    use mohr_core::tensor::projection::{normal, tangential};
    use mohr_core::tensor::tensor2::ddot;
    let l = Vector::<3>::new(0.3, -1.2, 0.8);
    let c = Contact::new(l)
        .and_then(|c| c.with_stiffness(2.0, 0.5))
        .expect("valid");
    let eps = symmetric_from::<3>([[0.1, 0.02, -0.03], [0.0, -0.2, 0.05], [0.0, 0.0, 0.07]]);
    let (n, len) = (c.normal(), c.length());
    assert!(rel_err(len, l.norm(), 1.0) < 1e-15 && rel_err(n.norm(), 1.0, 1.0) < 1e-15);
    let dl = c.displacement(&eps);
    assert!(rel_err_slice(dl.as_slice(), (eps * l).as_slice()) < 1e-15);
    let (dl_n, dl_t) = c.displacement_parts(&eps);
    assert!(rel_err(dl_n, len * ddot(&normal(&n), &eps), 1.0) < 1e-14);
    let t = tangential(&n).ddot(&eps) * len;
    assert!(rel_err_slice(dl_t.as_slice(), t.as_slice()) < 1e-14);
    assert!(dl_t.dot(&n).abs() < 1e-15);
    let f = c.voigt_force(&eps).expect("stiffness");
    let want = n * (2.0 * dl_n) + t * 0.5;
    assert!(rel_err_slice(f.as_slice(), want.as_slice()) < 1e-14);
    assert!(Contact::new(l).expect("valid").voigt_force(&eps).is_none());
}
