//! The elasto-plastic kernel and models of the paper's §4 (eqs. 48–68):
//! unloading, Table 2 as a fact, objectivity, the tension/apex policy, the
//! batch and the vector dispatch. The finite-difference tangents, their
//! symmetry, the zero-step limit of eqs. 58/68 and Kuhn–Tucker after every
//! step are measured by `mohr_verify::evidence` and asserted in
//! `verify/tests/spec/evidence.rs` (and printed by the report).
//!
//! Tolerances. Identities that hold in exact arithmetic (Table 2,
//! objectivity) are checked to 1e-12 relative: a few hundred roundings of
//! O(1) data.

use mohr_core::check::rel_err_slice;
use mohr_core::granular::continuum::Packing;
use mohr_core::plasticity::kernel::return_map;
use mohr_core::plasticity::{
    Branch, ContactGroup, Dispatch, Flow, Law, Model, Model2, Model3, State,
};
use mohr_core::tensor::mandel::{self, MandelMatrix, MandelVector};
use mohr_core::{Material, NormalTangential, Tensor2, Vector};

const E: f64 = 30000.0;

fn moduli(nu: f64) -> NormalTangential {
    Material::new(E, nu, 30.0).moduli().unwrap()
}

fn law(flow: Flow, y: f64, h: f64) -> Law {
    Material::new(E, 0.2, 30.0)
        .with_yield(y)
        .with_flow(flow)
        .with_hardening(h)
        .law()
        .unwrap()
}

fn points3(name: &str) -> Vec<(Vector<3>, f64)> {
    let rule = mohr_quadrature::sphere(name).unwrap();
    let dirs = rule.directions().unwrap();
    dirs.iter()
        .map(|(n, w)| (Vector::<3>::from(*n), w))
        .collect()
}

fn microplane(flow: Flow, y: f64, h: f64) -> Model3 {
    Model::microplane(points3("bazant-oh:21"), law(flow, y, h)).unwrap()
}

/// Contacts of a 2-D assembly on `n` equally spaced directions with unequal
/// branch lengths and multiplicities.
fn assembly2n(flow: Flow, n: usize) -> Model2 {
    let contacts: Vec<ContactGroup<2>> = (0..n)
        .map(|i| {
            let a = std::f64::consts::PI * (i as f64 + 0.3) / n as f64;
            ContactGroup {
                normal: [a.cos(), a.sin()],
                length: 1.0 + 0.1 * (i % 3) as f64,
                multiplicity: 2.0 + (i % 5) as f64,
            }
        })
        .collect();
    let c = Law::coulomb(2.0e5, 6.0e4, 30.0, flow).unwrap();
    Model::assembly(&contacts, 40.0, c).unwrap()
}

/// Runs `path` from the virgin state; returns the states before and after the last step.
fn run<const D: usize, const M: usize>(
    model: &Model<D, M>,
    path: &[MandelVector<M>],
) -> (State<D>, State<D>)
where
    mohr_core::Dim<D>: mohr_core::MandelDim<M>,
{
    let mut from = model.initial_state();
    let mut to = model.initial_state();
    for (k, eps) in path.iter().enumerate() {
        if k > 0 {
            std::mem::swap(&mut from, &mut to);
        }
        model.stress(&from, eps, &mut to);
    }
    (from, to)
}

/// A strain path: pressure `p` and deviator `dev` at the first step, then
/// three increments `inc`, strains of order 1e-3.
fn path<const M: usize>(p: f64, dev: [f64; M], inc: [f64; M], dim: usize) -> Vec<MandelVector<M>> {
    let mut e0 = MandelVector::<M>::from(dev) * 1e-3;
    for i in 0..dim {
        e0[i] -= p * 1e-3;
    }
    let d = MandelVector::<M>::from(inc) * 0.5e-3;
    (0..4).map(|k| e0 + d * k as f64).collect()
}

/// A path that mixes elastic, sliding and open directions in D = 3.
fn mixed_path() -> Vec<MandelVector<6>> {
    path(
        0.3,
        [-1.0, 0.6, 0.1, 0.3, -0.2, 0.5],
        [-0.4, 0.3, 0.0, 0.2, 0.1, -0.3],
        3,
    )
}

fn branches<const D: usize>(s: &State<D>) -> [usize; 3] {
    let count = |b| s.branch.iter().filter(|&&x| x == b).count();
    [
        count(Branch::Elastic),
        count(Branch::Sliding),
        count(Branch::Open),
    ]
}

#[test]
fn unloading_from_a_plastic_state_returns_the_elastic_tangent() {
    // Compression with shear: sliding, no opening.
    let p = path(
        3.0,
        [-1.0, 0.2, 0.1, 2.4, 0.0, 1.3],
        [-0.3, 0.1, 0.0, 1.0, 0.1, 0.5],
        3,
    );
    for flow in [Flow::Associated, Flow::NonAssociated] {
        let m = microplane(flow, 0.0, 0.0);
        let (_, at) = run(&m, &p);
        let [_, sl, op] = branches(&at);
        assert!(sl > 0 && op == 0, "sliding {sl}, open {op}");
        let back = p[3] - (p[3] - p[2]) * 1e-3;
        let mut to = m.initial_state();
        let mut c = MandelMatrix::<6>::zeros();
        m.stress_tangent(&at, &back, &mut to, &mut c);
        assert_eq!(branches(&to), [m.len(), 0, 0]);
        assert_eq!(&c, m.elastic_tangent());
    }
}

/// Table 2 as a fact: contacts on a rule's directions with $k = \frac{3V}{4Nr^2}C$
/// and Drucker–Prager microplanes with $Y = 0$ give the same stress and tangent
/// at every step.
#[test]
fn table_2_assembly_equals_microplanes_step_by_step() {
    let sphere = mohr_quadrature::sphere("bazant-oh:37").unwrap();
    let rule = sphere.directions().unwrap();
    let c = moduli(0.15);
    let r = 0.37;
    for flow in [Flow::Associated, Flow::NonAssociated] {
        let mp = Model::microplane_on_rule(rule, Law::coulomb(c.c_n, c.c_t, 30.0, flow).unwrap())
            .unwrap();
        let packing = Packing {
            contacts: 5000.0,
            radius: r,
            volume: 12.5,
        };
        let ks = packing.from_microplane::<3>(&c);
        let k = Law::coulomb(ks.k_n, ks.k_t, 30.0, flow).unwrap();
        let asm = Model::assembly_on_rule(rule, &packing, k).unwrap();
        let (mut fm, mut tm) = (mp.initial_state(), mp.initial_state());
        let (mut fa, mut ta) = (asm.initial_state(), asm.initial_state());
        let mut seen = [0; 3];
        for eps in mixed_path().into_iter().chain(path(
            0.8,
            [0.3, -0.2, 0.5, -0.4, 0.2, 0.1],
            [0.5, -0.6, 0.1, 0.2, -0.4, 0.3],
            3,
        )) {
            let (mut cm, mut ca) = (MandelMatrix::<6>::zeros(), MandelMatrix::<6>::zeros());
            let sm = mp.stress_tangent(&fm, &eps, &mut tm, &mut cm);
            let sa = asm.stress_tangent(&fa, &eps, &mut ta, &mut ca);
            assert!(rel_err_slice(sa.as_slice(), sm.as_slice()) < 1e-12);
            assert!(rel_err_slice(ca.as_slice(), cm.as_slice()) < 1e-12);
            assert_eq!(ta.branch, tm.branch);
            // The multiplier of a contact is that of its plane times ‖l‖ = 2r.
            for (ga, gm) in ta.gamma.iter().zip(&tm.gamma) {
                assert!((ga - 2.0 * r * gm).abs() <= 1e-12 * (2.0 * r * gm.abs()).max(1e-3));
            }
            let b = branches(&tm);
            (0..3).for_each(|i| seen[i] += b[i]);
            std::mem::swap(&mut fm, &mut tm);
            std::mem::swap(&mut fa, &mut ta);
        }
        assert!(
            seen.iter().all(|&s| s > 0),
            "{flow:?}: branches seen {seen:?}"
        );
    }
}

/// Objectivity: rotating the strain path and the directions together rotates
/// the stress and the tangent.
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

#[test]
fn bad_parameters_are_refused_with_the_value() {
    let c = moduli(0.2);
    let e = Law::new(c.c_n, c.c_t, 95.0, 0.0, Flow::Associated).unwrap_err();
    assert!(e.to_string().contains("95"));
    let e = Law::new(-1.0, c.c_t, 30.0, 0.0, Flow::Associated).unwrap_err();
    assert!(e.to_string().contains("k_N = -1"));
    let e = Law::new(c.c_n, c.c_t, 30.0, -2.0, Flow::Associated).unwrap_err();
    assert!(e.to_string().contains("-2"));
    let e = law(Flow::Associated, 1.0, 0.0)
        .with_hardening(-2.0 * c.c_t)
        .unwrap_err();
    assert!(e.to_string().contains("H ="));
    let bad = vec![(Vector::<3>::new(1.0, 1.0, 0.0), 1.0)];
    let e = Model::microplane(bad, law(Flow::Associated, 0.0, 0.0)).unwrap_err();
    assert!(e.to_string().contains("length"));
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
fn state_bits<const D: usize>(s: &State<D>) -> (Vec<u64>, Vec<Branch>) {
    let mut v: Vec<f64> = Vec::new();
    v.extend(&s.pl_n);
    v.extend(s.pl_t.iter().flat_map(|p| p.iter().copied()));
    v.extend(s.gamma.iter().chain(&s.dgamma).chain(&s.opening));
    (v.iter().map(|x| x.to_bits()).collect(), s.branch.clone())
}

fn bits(x: &[f64]) -> Vec<u64> {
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
