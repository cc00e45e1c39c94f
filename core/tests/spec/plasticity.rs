//! The elasto-plastic kernel and models of the paper's §4 (eqs. 48–68): the
//! property battery of `mohr_verify::battery` on the models of this crate,
//! the tension/apex policy, the batch and the vector dispatch. The battery
//! runs here on fixed cases so that CI's optimized run of these tests
//! (`cargo test --release -p mohr-core --test spec plasticity::`) puts the
//! vectorized update through it; on random laws, paths, rules and rotations
//! it runs in `verify/tests/spec/battery.rs`. The finite-difference tangents,
//! their symmetry, the zero-step limit of eqs. 58/68, Kuhn–Tucker and Table 2
//! on the report's cases are measured by `mohr_verify::evidence` and asserted
//! in `verify/tests/spec/evidence.rs`.
//!
//! Tolerances. Identities that hold in exact arithmetic are checked to
//! 1e-12 relative: a few hundred roundings of O(1) data.

use mohr_core::check::rel_err_slice;
use mohr_core::granular::continuum::Packing;
use mohr_core::plasticity::kernel::return_map;
use mohr_core::plasticity::{
    Branch, Committed, ContactGroup, Dispatch, Flow, GeometryError, Law, LawError, Model, Model2,
    Model3, State,
};
use mohr_core::tensor::mandel::{self, MandelMatrix, MandelVector};
use mohr_core::{NormalTangential, Tensor2, Vector};
use mohr_verify::battery::check::run_case;
use mohr_verify::battery::{Contacts, LawSpec, Microplanes, PathSpec, RotationSpec};
use mohr_verify::evidence::cases::{self, branches, mixed_path, run};

fn moduli(nu: f64) -> NormalTangential {
    cases::moduli(nu).unwrap()
}

fn law(flow: Flow, y: f64, h: f64) -> Law {
    cases::law(flow, y, h).unwrap()
}

fn points3(name: &str) -> Vec<(Vector<3>, f64)> {
    cases::points3(name).unwrap()
}

fn microplane(flow: Flow, y: f64, h: f64) -> Model3 {
    cases::microplane(flow, y, h).unwrap()
}

fn assembly2n(flow: Flow, n: usize) -> Model2 {
    cases::assembly2(flow, n).unwrap()
}

/// The battery (consistency, symmetry, Kuhn–Tucker and objectivity after
/// every step; continuum tangent and unloading after the last) on fixed
/// cases of each family of this crate: compression with shear (sliding,
/// nothing open: the unloading and zero-step checks apply) and a path that
/// mixes elastic, sliding and open directions, with and without cohesion and
/// hardening, both flow rules, the identity and a rotation.
#[test]
fn battery_on_fixed_cases_of_every_family() {
    let compressed = PathSpec {
        pressure: 300,
        deviator: [-100, 20, 10, 240, 0, 130],
        increment: [-30, 10, 0, 100, 10, 50],
    };
    let mixed = PathSpec {
        pressure: 30,
        deviator: [-100, 60, 10, 30, -20, 50],
        increment: [-40, 30, 0, 20, 10, -30],
    };
    let in_2d = PathSpec {
        pressure: 50,
        deviator: [-100, 50, 70],
        increment: [-50, 20, 40],
    };
    let sphere = Microplanes::sphere("bazant-oh:21").unwrap();
    let circle = Microplanes::circle("circle:12").unwrap();
    let contacts3 = Contacts::sphere("bazant-oh:37").unwrap();
    let contacts2 = Contacts::fan(16);
    let (mut unloaded, mut limits) = (0, 0);
    for flow in [Flow::Associated, Flow::NonAssociated] {
        for (y, h) in [(0, 0), (3, 5), (3, -5)] {
            let l = LawSpec {
                flow,
                nu_percent: 20,
                friction_degrees: 30,
                yield_tenthousandths: y,
                hardening_percent: h,
            };
            for seed in [0, 11] {
                let r = RotationSpec { seed };
                let what = format!("{l:?}, {r:?}");
                for p in [&compressed, &mixed] {
                    for report in [
                        run_case(&sphere, &l, p, &r),
                        run_case(&contacts3, &l, p, &r),
                    ] {
                        let report = report.unwrap_or_else(|e| panic!("{what}: {e}"));
                        unloaded += usize::from(report.unloaded);
                        limits += usize::from(report.zero_step.is_some());
                    }
                }
                for report in [
                    run_case(&circle, &l, &in_2d, &r),
                    run_case(&contacts2, &l, &in_2d, &r),
                ] {
                    report.unwrap_or_else(|e| panic!("{what}: {e}"));
                }
            }
        }
    }
    // The fixed cases reach the states the last two checks need.
    assert!(
        unloaded > 0 && limits > 0,
        "unloaded {unloaded}, limits {limits}"
    );
}

/// Objectivity on one fixed case, to the tolerance of an exact identity:
/// rotating the strain path and the directions together rotates the stress
/// and the tangent to 1e-12 (the battery checks the same on random states,
/// whose near-apex directions amplify rounding, to its own derived bound).
#[test]
fn rotating_path_and_rule_together_rotates_the_response() {
    let q = nalgebra::Matrix3::from(mohr_quadrature::random_rotation::<3>(11)).transpose();
    let pts = points3("bazant-oh:21");
    let rotated: Vec<_> = pts.iter().map(|(n, w)| (q * n, *w)).collect();
    let rot = |e: &MandelVector<6>| {
        let t: Tensor2<3> = mandel::to_tensor2(e);
        mandel::from_tensor2::<3, 6>(&(q * t * q.transpose()))
    };
    for flow in [Flow::Associated, Flow::NonAssociated] {
        let l = law(flow, 1.0, 500.0);
        let a = Model::microplane(pts.clone(), l).unwrap();
        let b = Model::microplane(rotated.clone(), l).unwrap();
        let (mut fa, mut ta) = (a.initial_state(), a.initial_state());
        let (mut fb, mut tb) = (b.initial_state(), b.initial_state());
        let probe = MandelVector::<6>::from([0.3, -0.1, 0.7, 0.2, -0.5, 0.4]);
        for eps in mixed_path() {
            let (mut ca, mut cb) = (MandelMatrix::<6>::zeros(), MandelMatrix::<6>::zeros());
            let sa = a.stress_tangent(&fa, &eps, &mut ta, &mut ca);
            let sb = b.stress_tangent(&fb, &rot(&eps), &mut tb, &mut cb);
            assert!(rel_err_slice(sb.as_slice(), rot(&sa).as_slice()) < 1e-12);
            let lhs = cb * rot(&probe);
            let rhs = rot(&(ca * probe));
            assert!(rel_err_slice(lhs.as_slice(), rhs.as_slice()) < 1e-12);
            assert_eq!(ta.branch, tb.branch);
            std::mem::swap(&mut fa, &mut ta);
            std::mem::swap(&mut fb, &mut tb);
        }
    }
}

/// The tension policy, directly on one direction (Y = 0, μ_N = 0): sliding
/// in compression; pulled into tension it opens with zero traction (the
/// naive cone formula would reverse the tangential traction); pushed back it
/// re-closes and carries the tangential strain accumulated after re-contact.
#[test]
fn tension_opens_with_zero_traction_and_recloses_in_compression() {
    let l = law(Flow::NonAssociated, 0.0, 0.0);
    let (k_n, k_t) = (l.k_n(), l.k_t());
    let tan = l.tan_phi();
    let zero = Vector::<3>::zeros();
    // 1. Compressed and sheared: slides, ‖s_T‖ = −tanφ s_N.
    let e_t = Vector::<3>::new(0.0, 5e-3, 0.0);
    let r1 = return_map(&l, -1e-3, &e_t, 0.0, &zero, 0.0);
    assert_eq!(r1.branch, Branch::Sliding);
    assert!((r1.s_t.norm() + tan * r1.s_n).abs() < 1e-12 * k_n * 1e-3);
    assert!(r1.s_t[1] > 0.0);
    // 2. Pulled into tension with the same shear strain.
    let r2 = return_map(&l, 0.5e-3, &e_t, r1.pl_n, &r1.pl_t, r1.gamma);
    // The naive cone formula: Δγ = Φ^tr/k_T would give ‖s_T‖ = R − k_T Δγ < 0, a reversal.
    let st_tr = (e_t - r1.pl_t) * k_t;
    let naive = st_tr.norm() - (st_tr.norm() + tan * k_n * 0.5e-3);
    assert!(naive < 0.0);
    assert_eq!(r2.branch, Branch::Open);
    assert_eq!(r2.s_n, 0.0);
    assert_eq!(r2.s_t, zero);
    assert!((r2.opening - (0.5e-3 - r2.pl_n)).abs() < 1e-18);
    assert!(r2.dgamma >= 0.0);
    // 3. Back into compression, tangential strain unchanged: closed, no shear traction,
    //    normal traction from the normal strain, opening gone.
    let r3 = return_map(&l, -0.8e-3, &e_t, r2.pl_n, &r2.pl_t, r2.gamma);
    assert_eq!(r3.branch, Branch::Elastic);
    assert_eq!(r3.opening, 0.0);
    assert!((r3.s_n - k_n * (-0.8e-3)).abs() < 1e-9);
    assert!(r3.s_t.norm() < 1e-9);
    // 4. Shearing after re-contact builds traction from the new tangential strain only.
    let e_t4 = e_t + Vector::<3>::new(1e-5, 0.0, 0.0);
    let r4 = return_map(&l, -0.8e-3, &e_t4, r3.pl_n, &r3.pl_t, r3.gamma);
    assert_eq!(r4.branch, Branch::Elastic);
    assert!((r4.s_t - Vector::<3>::new(k_t * 1e-5, 0.0, 0.0)).norm() < 1e-9);
}

/// With Y > 0 tension is cut off at the apex, s_N = Y/tanφ, s_T = 0, for
/// both flow rules, and the map is continuous into the cone.
#[test]
fn tension_cut_off_at_the_apex_with_cohesion() {
    for flow in [Flow::Associated, Flow::NonAssociated] {
        let l = law(flow, 4.0, 0.0);
        let zero = Vector::<3>::zeros();
        let e_t = Vector::<3>::new(1e-4, -2e-4, 0.5e-4);
        let r = return_map(&l, 2e-3, &e_t, 0.0, &zero, 0.0);
        assert_eq!(r.branch, Branch::Open);
        assert!((r.s_n - 4.0 / l.tan_phi()).abs() < 1e-12);
        assert_eq!(r.s_t, zero);
        assert!(r.opening > 0.0);
        assert!(l.yield_function(r.s_n, 0.0, r.gamma).abs() < 1e-12);
        // Continuity at the apex boundary: approach it from both sides.
        let st = l.k_t() * e_t.norm();
        let boundary = (4.0 / l.tan_phi() + l.k_n() * l.mu_n() * st / l.k_t()) / l.k_n();
        let below = return_map(&l, boundary * (1.0 - 1e-9), &e_t, 0.0, &zero, 0.0);
        let above = return_map(&l, boundary * (1.0 + 1e-9), &e_t, 0.0, &zero, 0.0);
        assert_eq!(below.branch, Branch::Sliding);
        assert_eq!(above.branch, Branch::Open);
        assert!((below.s_n - above.s_n).abs() < 1e-6);
        assert!((below.s_t - above.s_t).norm() < 1e-6);
    }
}

/// A very stiff direction opened far past the apex keeps the apex traction
/// exactly: $s_N = Y/\tan\varphi$ is set, not recovered as
/// $s_N^{slid} - k_N g$, whose two terms of size $k_N e_N \gg Y/\tan\varphi$
/// would cancel to a rounding error of their size (with $k_N = 10^{40}$,
/// $e_N = 10^{-2}$: $\sim 10^{22}$, not $Y/\tan\varphi \approx 5.5$).
#[test]
fn a_very_stiff_open_direction_keeps_the_apex_traction() {
    for flow in [Flow::Associated, Flow::NonAssociated] {
        for k_n in [1e6, 1e20, 1e40] {
            let l = law(flow, 4.0, 0.0)
                .with_stiffnesses(k_n, 0.4 * k_n)
                .unwrap();
            let zero = Vector::<3>::zeros();
            let e_t = Vector::<3>::new(1e-4, -2e-4, 0.5e-4);
            let r = return_map(&l, 1e-2, &e_t, 0.0, &zero, 0.0);
            assert_eq!(r.branch, Branch::Open);
            assert!(r.opening > 0.0);
            let apex = l.yield_at(r.gamma) / l.tan_phi();
            // Y/tanφ as the kernel forms it (Y·(1/tanφ)) vs Y/tanφ: 2 ulp.
            assert!(
                (r.s_n - apex).abs() <= 2.0 * f64::EPSILON * apex,
                "k_N = {k_n:e}: s_N = {:e}, apex {apex:e}",
                r.s_n
            );
            assert_eq!(r.s_t, zero);
        }
    }
}

#[test]
fn bad_parameters_are_refused_with_the_value() {
    let c = moduli(0.2);
    let e = Law::new(c.c_n, c.c_t, 95.0, 0.0, Flow::Associated).unwrap_err();
    assert_eq!(e, LawError::Friction { degrees: 95.0 });
    let e = Law::new(-1.0, c.c_t, 30.0, 0.0, Flow::Associated).unwrap_err();
    assert_eq!(
        e,
        LawError::Stiffness {
            name: "k_N",
            value: -1.0
        }
    );
    let e = Law::new(c.c_n, c.c_t, 30.0, -2.0, Flow::Associated).unwrap_err();
    assert_eq!(e, LawError::Yield { value: -2.0 });
    let e = law(Flow::Associated, 1.0, 0.0)
        .with_hardening(-2.0 * c.c_t)
        .unwrap_err();
    assert_eq!(
        e,
        LawError::Hardening {
            value: -2.0 * c.c_t,
            min: -c.c_t
        }
    );
    let n = Vector::<3>::new(1.0, 1.0, 0.0);
    let e = Model::microplane(vec![(n, 1.0)], law(Flow::Associated, 0.0, 0.0)).unwrap_err();
    assert_eq!(
        e,
        GeometryError::NotUnit {
            index: 0,
            length: n.norm()
        }
    );
}

/// The rayon batch gives, point by point, what the serial update gives.
#[test]
fn batch_update_equals_serial_updates() {
    let m = microplane(Flow::NonAssociated, 1.0, 0.0);
    let p = mixed_path();
    let (from, _) = run(&m, &p);
    let points = 37;
    let eps: Vec<_> = (0..points)
        .map(|i| p[3] * (0.5 + 0.03 * i as f64))
        .collect();
    let froms = vec![from.clone(); points];
    let mut tos = vec![m.initial_state(); points];
    let mut stress = vec![MandelVector::<6>::zeros(); points];
    let mut tangent = vec![MandelMatrix::<6>::zeros(); points];
    m.stress_tangent_batch(&froms, &eps, &mut tos, &mut stress, &mut tangent);
    let mut only = vec![MandelVector::<6>::zeros(); points];
    let mut tos2 = vec![m.initial_state(); points];
    m.stress_batch(&froms, &eps, &mut tos2, &mut only);
    for i in 0..points {
        let mut to = m.initial_state();
        let mut c = MandelMatrix::<6>::zeros();
        let s = m.stress_tangent(&from, &eps[i], &mut to, &mut c);
        assert_eq!(s, stress[i]);
        assert_eq!(s, only[i]);
        assert_eq!(c, tangent[i]);
        assert_eq!(to, tos[i]);
        assert_eq!(to, tos2[i]);
    }
}

/// The elastic tensors of both plastic models are those of the elastic
/// models (eq. 47 for microplanes, eq. 16 for the assembly on a rule).
#[test]
fn elastic_tangents_are_those_of_the_elastic_models() {
    let sphere = mohr_quadrature::sphere("bazant-oh:37").unwrap();
    let rule = sphere.directions().unwrap();
    let pts = points3("bazant-oh:37");
    let c = moduli(0.15);
    let mp = Model::microplane_on_rule(
        rule,
        Law::coulomb(c.c_n, c.c_t, 30.0, Flow::Associated).unwrap(),
    )
    .unwrap();
    let reference = mohr_core::microplane::elastic::homogenize::<3, 6>(pts.clone(), &c);
    assert!(rel_err_slice(mp.elastic_tangent().as_slice(), reference.as_slice()) < 1e-13);
    // The packing that `Assembly::on_rule` builds: N = the number of points.
    let packing = Packing::new(pts.len(), 0.4, 3.0).unwrap();
    let ks = packing.from_microplane::<3>(&c);
    let dem = mohr_core::granular::Assembly::on_rule(pts.clone(), 0.4, 3.0, &ks).unwrap();
    let asm = Model::assembly_on_rule(
        rule,
        &packing,
        Law::coulomb(ks.k_n, ks.k_t, 30.0, Flow::Associated).unwrap(),
    )
    .unwrap();
    let voigt = dem.voigt_tensor::<6>().unwrap();
    assert!(rel_err_slice(asm.elastic_tangent().as_slice(), voigt.as_slice()) < 1e-13);
    assert!(rel_err_slice(asm.elastic_tangent().as_slice(), reference.as_slice()) < 1e-13);
}

/// Every number of a state, as bits (so that -0 and +0, or two NaNs, are told apart).
pub(crate) fn state_bits<const D: usize>(s: &State<D>) -> (Vec<u64>, Vec<Branch>) {
    let mut v: Vec<f64> = Vec::new();
    v.extend(&s.pl_n);
    v.extend(s.pl_t.iter().flat_map(|p| p.iter().copied()));
    v.extend(s.gamma.iter().chain(&s.dgamma).chain(&s.opening));
    (v.iter().map(|x| x.to_bits()).collect(), s.branch.clone())
}

pub(crate) fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|x| x.to_bits()).collect()
}

/// Drives `m` and its [`Model::portable`] copy along `path` side by side,
/// asserting the same bits in stresses, tangents and states after every
/// step; returns the branches seen (elastic, sliding, open).
fn same_bits<const D: usize, const M: usize>(
    m: &Model<D, M>,
    path: &[MandelVector<M>],
) -> [usize; 3]
where
    mohr_core::Dim<D>: mohr_core::MandelDim<M>,
{
    let p = m.clone().portable();
    let (mut a, mut b) = (m.initial_state(), m.initial_state());
    let (mut pa, mut pb) = (m.initial_state(), m.initial_state());
    let mut seen = [0; 3];
    for eps in path {
        let (mut c, mut pc) = (MandelMatrix::<M>::zeros(), MandelMatrix::<M>::zeros());
        let s = m.stress_tangent(&a, eps, &mut b, &mut c);
        let ps = p.stress_tangent(&pa, eps, &mut pb, &mut pc);
        assert_eq!(bits(s.as_slice()), bits(ps.as_slice()));
        assert_eq!(bits(c.as_slice()), bits(pc.as_slice()));
        assert_eq!(state_bits(&b), state_bits(&pb));
        for model in [m, &p] {
            let mut only = m.initial_state();
            let s_only = model.stress(&a, eps, &mut only);
            assert_eq!(bits(s_only.as_slice()), bits(s.as_slice()));
            assert_eq!(state_bits(&only), state_bits(&b));
        }
        // The committed variables borrowed from one flat row (as the Python
        // package's state rows and a UMAT's STATEV hold them): the same bits.
        let n = a.len();
        let row: Vec<f64> = a
            .pl_n
            .iter()
            .chain(a.pl_t.iter().flat_map(|t| t.iter()))
            .chain(&a.gamma)
            .copied()
            .collect();
        let (pl_n, rest) = row.split_at(n);
        let (pl_t, gamma) = rest.split_at(n * D);
        let from = Committed::<D>::new(pl_n, pl_t, gamma).expect("n, nD, n values");
        assert_eq!(from, a.committed());
        let (mut to, mut tc) = (m.initial_state(), MandelMatrix::<M>::zeros());
        let s_from = m.stress_tangent_from(from, eps, &mut to, &mut tc);
        assert_eq!(bits(s_from.as_slice()), bits(s.as_slice()));
        assert_eq!(bits(tc.as_slice()), bits(c.as_slice()));
        assert_eq!(state_bits(&to), state_bits(&b));
        let s_from = m.stress_from(from, eps, &mut to);
        assert_eq!(bits(s_from.as_slice()), bits(s.as_slice()));
        assert_eq!(state_bits(&to), state_bits(&b));
        for (x, y) in seen.iter_mut().zip(branches(&b)) {
            *x += y;
        }
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut pa, &mut pb);
    }
    seen
}

/// The update dispatched at run time to AVX2 (where the CPU has it) and the
/// portable one give the same bits, step after step, stress only and with
/// the tangent, for every kind of law (Coulomb, cohesion, hardening,
/// softening to zero; both flow rules), on 20 to 23 directions in D = 3 and
/// 16 to 19 contacts in D = 2, so that after the full groups of four lanes
/// every remainder (none, 1, 2 = a half group, 3 = a half group and 1) is
/// taken. On a CPU with AVX2 the models must be dispatched to it (else the
/// test would compare the portable code with itself, and fails); on a CPU
/// without it both are the portable code (the test prints what the CPU
/// offers). CI also runs this test on the optimized build.
#[test]
fn vector_dispatch_changes_no_bit() {
    eprintln!("dispatching to {:?}", pulp::Arch::new());
    let probe = microplane(Flow::Associated, 0.0, 0.0);
    assert_eq!(probe.clone().portable().dispatch(), Dispatch::Portable);
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    if std::arch::is_x86_feature_detected!("avx2") {
        // The x86-64-v3 features pulp requires besides AVX2, for the message.
        let missing: Vec<&str> = [
            ("avx", std::arch::is_x86_feature_detected!("avx")),
            ("fma", std::arch::is_x86_feature_detected!("fma")),
            ("bmi1", std::arch::is_x86_feature_detected!("bmi1")),
            ("bmi2", std::arch::is_x86_feature_detected!("bmi2")),
            ("lzcnt", std::arch::is_x86_feature_detected!("lzcnt")),
            ("popcnt", std::arch::is_x86_feature_detected!("popcnt")),
            ("sse4.2", std::arch::is_x86_feature_detected!("sse4.2")),
        ]
        .into_iter()
        .filter_map(|(name, has)| (!has).then_some(name))
        .collect();
        assert_eq!(
            probe.dispatch(),
            Dispatch::Simd,
            "the CPU has AVX2 but the model runs the portable update, so this test would \
             compare the portable code with itself (x86-64-v3 features missing: {missing:?})"
        );
    }
    let m = mixed_path();
    let path3: Vec<MandelVector<6>> = (0..24)
        .map(|k| {
            let t = 0.4 * k as f64;
            m[1] * (2.0 * t.sin()) + m[3] * (0.7 * t).cos()
        })
        .collect();
    let path2: Vec<MandelVector<3>> = (0..24)
        .map(|k| {
            let t = 0.4 * k as f64;
            MandelVector::<3>::from([-1.0 + t.sin(), 0.4 * t.cos(), 0.8 * (1.3 * t).sin()]) * 1e-3
        })
        .collect();
    let mut seen = [0; 3];
    for flow in [Flow::Associated, Flow::NonAssociated] {
        for (y, h) in [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 500.0),
            (1.0, -2000.0),
            (0.0, 800.0),
        ] {
            for n in 20..24 {
                // The first n points of a 55-direction rule: any positive weights do
                // (not summing to one, an assembly with a = 1, b = 3w as a microplane's).
                let points: Vec<ContactGroup<3>> = points3("lebedev:17")
                    .into_iter()
                    .take(n)
                    .map(|(p, w)| ContactGroup {
                        normal: p.into(),
                        length: 1.0,
                        multiplicity: 3.0 * w,
                    })
                    .collect();
                let model = Model::assembly(&points, 1.0, law(flow, y, h)).unwrap();
                let s = same_bits(&model, &path3);
                seen.iter_mut().zip(s).for_each(|(x, y)| *x += y);
            }
        }
        for n in 16..20 {
            let s = same_bits(&assembly2n(flow, n), &path2);
            seen.iter_mut().zip(s).for_each(|(x, y)| *x += y);
        }
    }
    // The paths reach every branch, so every branch was compared.
    assert!(seen.iter().all(|&k| k > 100), "branches seen: {seen:?}");
}
