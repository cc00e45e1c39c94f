//! Anisotropic models on the one kernel (issue 11, point 3): microplanes with
//! direction-dependent moduli ([`Model::microplane_directional`]) and the
//! discrete model of a network whose contacts have their own stiffnesses
//! ([`Model::from_network`]), in D = 2 and 3.
//!
//! Tolerances. Bit-identical where the same operations run in the same
//! order (constant moduli against [`Model::microplane`], shared stiffnesses
//! against [`Model::assembly`]). Elastic tensors computed by two codes (the
//! model's sum over directions against [`Assembly::voigt_tensor`], eq. 16)
//! differ by the roundings of two sums of $n$ terms: each entry is
//! $\sum_c t_c$ with $t_c$ formed with at most 8 roundings in either code and
//! summed in a different order, so they differ by at most
//! $2(n + 8)\,u\sum_c|t_c|$; with $|t_c| \le 2\,a_cb_c(k_N^c + k_T^c)$ (the
//! Mandel entries of $\mathbf N\otimes\mathbf N$ and $\mathbf T^T\mathbf T$ are at
//! most 1 and 2 in magnitude) the bound used is
//! $4(n + 8)\,u\sum_c a_cb_c(k_N^c + k_T^c) / \max|\mathcal C|$ relative.
//! The finite-difference and Kuhn–Tucker tolerances are those of
//! `mohr_verify::evidence` (their bases are printed on failure).

use crate::plasticity::{bits, state_bits};
use mohr_core::granular::{Assembly, Contact};
use mohr_core::microplane::DirectionalModuli;
use mohr_core::plasticity::{
    Branch, ContactGroup, FactorOrder, Flow, GeometryError, Law, LawError, Model, State,
    UpdateError,
};
use mohr_core::tensor::projection::normal_tangential_parts;
use mohr_core::{Dim, MandelDim, MandelMatrix, MandelVector, Tensor2, Vector};
use mohr_quadrature::Rule;
use mohr_verify::battery::check::smooth;
use mohr_verify::evidence::cases;
use mohr_verify::evidence::kuhn_tucker::kuhn_tucker_step;
use mohr_verify::evidence::tangent::fd_tangent_error;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The laws of the tests: Coulomb, cohesion, hardening and softening, both flow rules.
fn laws() -> Vec<Law> {
    let mut v = Vec::new();
    for flow in [Flow::Associated, Flow::NonAssociated] {
        for (y, h) in [(0.0, 0.0), (1.0, 0.0), (1.0, 500.0), (1.0, -2000.0)] {
            v.push(cases::law(flow, y, h).unwrap());
        }
    }
    v
}

fn sphere() -> Rule<3> {
    mohr_quadrature::sphere("bazant-oh:21")
        .unwrap()
        .directions()
        .unwrap()
        .clone()
}

fn circle() -> Rule<2> {
    mohr_quadrature::circle("circle:12").unwrap().into_owned()
}

/// `k` steps along $\boldsymbol\varepsilon(t) = 2\sin t\,\mathbf a + \cos(0.7t)\,\mathbf b$:
/// compression, shear, unloading and tension, so every branch is taken.
fn cyclic<const M: usize>(a: [f64; M], b: [f64; M], k: usize) -> Vec<MandelVector<M>> {
    let (a, b) = (MandelVector::<M>::from(a), MandelVector::<M>::from(b));
    (0..k)
        .map(|i| {
            let t = 0.4 * i as f64;
            (a * (2.0 * t.sin()) + b * (0.7 * t).cos()) * 1e-3
        })
        .collect()
}

fn path3() -> Vec<MandelVector<6>> {
    cyclic(
        [-1.0, 0.6, 0.1, 0.3, -0.2, 0.5],
        [-0.7, -0.2, -0.4, 0.2, 0.1, -0.3],
        24,
    )
}

fn path2() -> Vec<MandelVector<3>> {
    cyclic([-1.0, 0.5, 0.7], [-0.6, -0.3, 0.4], 24)
}

/// Moduli that vary by a factor of three over the directions, positive.
fn anisotropic<const D: usize>(rule: &Rule<D>, law: &Law) -> Vec<DirectionalModuli<D>> {
    rule.iter()
        .map(|(n, w)| DirectionalModuli {
            normal: *n,
            weight: w,
            c_n: law.k_n() * (0.5 + n[0] * n[0]),
            c_t: law.k_t() * (1.2 - 0.7 * n[1] * n[1]),
        })
        .collect()
}

/// The same moduli at every direction: the law's.
fn constant<const D: usize>(rule: &Rule<D>, law: &Law) -> Vec<DirectionalModuli<D>> {
    rule.iter()
        .map(|(n, w)| DirectionalModuli {
            normal: *n,
            weight: w,
            c_n: law.k_n(),
            c_t: law.k_t(),
        })
        .collect()
}

/// Drives `a` and `b` along `path` side by side and asserts the same bits
/// in the elastic tensor and, after every step, in the stress, the
/// algorithmic and continuum tangents, the state and the Kuhn–Tucker
/// figures; returns the branches seen (elastic, sliding, open).
fn same_bits<const D: usize, const M: usize>(
    a: &Model<D, M>,
    b: &Model<D, M>,
    path: &[MandelVector<M>],
) -> [usize; 3]
where
    Dim<D>: MandelDim<M>,
{
    assert_eq!(
        bits(a.elastic_tangent().as_slice()),
        bits(b.elastic_tangent().as_slice())
    );
    let (mut fa, mut ta) = (a.initial_state(), a.initial_state());
    let (mut fb, mut tb) = (b.initial_state(), b.initial_state());
    let mut seen = [0; 3];
    for eps in path {
        let (mut ca, mut cb) = (MandelMatrix::<M>::zeros(), MandelMatrix::<M>::zeros());
        let sa = a.stress_tangent(&fa, eps, &mut ta, &mut ca);
        let sb = b.stress_tangent(&fb, eps, &mut tb, &mut cb);
        assert_eq!(bits(sa.as_slice()), bits(sb.as_slice()));
        assert_eq!(bits(ca.as_slice()), bits(cb.as_slice()));
        assert_eq!(state_bits(&ta), state_bits(&tb));
        let mut only = b.initial_state();
        assert_eq!(
            bits(b.stress(&fb, eps, &mut only).as_slice()),
            bits(sb.as_slice())
        );
        assert_eq!(state_bits(&only), state_bits(&tb));
        for order in [FactorOrder::Derived, FactorOrder::AsPrinted] {
            assert_eq!(
                bits(a.continuum_tangent(&ta, eps, order).as_slice()),
                bits(b.continuum_tangent(&tb, eps, order).as_slice())
            );
        }
        assert_eq!(a.kuhn_tucker(&ta, eps), b.kuhn_tucker(&tb, eps));
        for (x, y) in seen.iter_mut().zip(cases::branches(&tb)) {
            *x += y;
        }
        std::mem::swap(&mut fa, &mut ta);
        std::mem::swap(&mut fb, &mut tb);
    }
    seen
}

/// The generic part of [`constant_moduli_give_the_bits_of_the_isotropic_model`].
fn constant_moduli<const D: usize, const M: usize>(
    rule: &Rule<D>,
    path: &[MandelVector<M>],
) -> [usize; 3]
where
    Dim<D>: MandelDim<M>,
{
    let mut seen = [0; 3];
    for law in laws() {
        let iso = Model::<D, M>::microplane_on_rule(rule, law).unwrap();
        let dir = Model::<D, M>::microplane_directional(constant(rule, &law), law).unwrap();
        assert!(dir.is_directional() && !iso.is_directional());
        for (x, y) in seen.iter_mut().zip(same_bits(&iso, &dir, path)) {
            *x += y;
        }
    }
    seen
}

/// A directional model whose moduli are the law's at every direction runs
/// the per-direction update (its laws read from a slice, not the one law)
/// and gives [`Model::microplane`]'s bits: elastic tensor, stresses,
/// algorithmic and continuum tangents, states, Kuhn–Tucker figures, every
/// step, every law, on paths through all three branches, D = 2 and 3: the
/// same IEEE operations in the same order.
#[test]
fn constant_moduli_give_the_bits_of_the_isotropic_model() {
    for seen in [
        constant_moduli(&sphere(), &path3()),
        constant_moduli(&circle(), &path2()),
    ] {
        assert!(seen.iter().all(|&k| k > 0), "branches seen {seen:?}");
    }
}

/// The generic part of [`anisotropic_tangent_is_consistent_and_kuhn_tucker_holds`]:
/// the number of steps checked against finite differences and the branches seen.
fn consistent<const D: usize, const M: usize>(
    rule: &Rule<D>,
    path: &[MandelVector<M>],
) -> (usize, [usize; 3])
where
    Dim<D>: MandelDim<M>,
{
    let (mut checked, mut seen) = (0, [0; 3]);
    for law in laws() {
        let m = Model::<D, M>::microplane_directional(anisotropic(rule, &law), law).unwrap();
        let (mut from, mut to) = (m.initial_state(), m.initial_state());
        let mut wrong = 0.0_f64;
        for eps in path {
            if smooth(&m, &from, eps) {
                let fd = fd_tangent_error(&m, &from, eps);
                assert!(fd.holds(), "{law:?} at {eps}: {fd:?}");
                checked += 1;
            }
            m.stress(&from, eps, &mut to);
            let kt = kuhn_tucker_step(&m, &to, eps);
            for r in [kt.max_phi, kt.min_dgamma, kt.max_active_phi] {
                assert!(r.holds(), "{law:?} at {eps}: {r:?}");
            }
            wrong = wrong.max(own_kuhn_tucker(&m, &to, eps));
            for (x, y) in seen.iter_mut().zip(cases::branches(&to)) {
                *x += y;
            }
            std::mem::swap(&mut from, &mut to);
        }
        assert!(
            wrong > 1e-6,
            "{law:?}: the law's moduli satisfy it too ({wrong:e})"
        );
    }
    (checked, seen)
}

/// Kuhn–Tucker (eqs. 53, 64) direction by direction with the direction's own
/// moduli, computed here from the state: $\Phi_c \le 10^{-12}\,C_N^c\lVert\boldsymbol\varepsilon\rVert$
/// (the tolerance of `kuhn_tucker_step` on the direction's scale),
/// $\Delta\gamma_c \ge 0$, $|\Phi_c| \le$ the same where $\Delta\gamma_c > 0$.
/// Returns the largest $|\Phi_c|/(C_N^c\lVert\boldsymbol\varepsilon\rVert)$ of a sliding direction
/// evaluated with the moduli of the law instead (one law for all), which
/// must be far from zero for the check to see the difference.
fn own_kuhn_tucker<const D: usize, const M: usize>(
    m: &Model<D, M>,
    s: &State<D>,
    eps: &MandelVector<M>,
) -> f64
where
    Dim<D>: MandelDim<M>,
{
    let e: Tensor2<D> = mohr_core::tensor::mandel::to_tensor2::<D, M>(eps);
    let mut wrong = 0.0_f64;
    for (c, n) in m.directions().enumerate() {
        let (e_n, e_t) = normal_tangential_parts(&n, &(e * n));
        let phi = |law: &Law| {
            let s_n = law.k_n() * (e_n - s.pl_n[c] - s.opening[c]);
            let s_t = law.k_t() * (e_t - s.pl_t[c]).norm();
            law.yield_function(s_n, s_t, s.gamma[c])
        };
        let own = m.law_of(c);
        let tol = 1e-12 * own.k_n() * eps.norm();
        let p = phi(own);
        assert!(p <= tol, "direction {c}: Φ = {p:e} > {tol:e}");
        assert!(s.dgamma[c] >= 0.0, "direction {c}: Δγ = {}", s.dgamma[c]);
        if s.dgamma[c] > 0.0 {
            assert!(p.abs() <= tol, "direction {c}: |Φ| = {p:e} with Δγ > 0");
            if s.branch[c] == Branch::Sliding {
                wrong = wrong.max(phi(m.law()).abs() / (own.k_n() * eps.norm()));
            }
        }
    }
    wrong
}

/// The algorithmic tangent of an anisotropic model matches central
/// differences of its stress wherever the update is smooth on the FD scale,
/// and Kuhn–Tucker holds after every step, for the whole model and for each
/// direction with its own moduli, every law, D = 2 and 3.
#[test]
fn anisotropic_tangent_is_consistent_and_kuhn_tucker_holds() {
    for (checked, seen) in [
        consistent(&sphere(), &path3()),
        consistent(&circle(), &path2()),
    ] {
        assert!(checked > 40, "only {checked} steps smooth");
        assert!(seen.iter().all(|&k| k > 0), "branches seen {seen:?}");
    }
}

/// The anisotropic elastic tensor (eq. 47 with direction-dependent moduli)
/// is the Voigt tensor (eq. 16) of the network with one contact of length
/// $l_c$ per direction and stiffnesses $k^c = D w_c C^c V/l_c^2$
/// (so that $l_c^2k^c/V = D w_c C^c$), computed by the granular code, to the
/// derived bound of the module docs; the directional model's moduli really
/// vary (it differs from the isotropic tensor).
fn elastic_is_eq_47<const D: usize, const M: usize>(rule: &Rule<D>)
where
    Dim<D>: MandelDim<M>,
{
    let law = cases::law(Flow::Associated, 0.0, 0.0).unwrap();
    let points = anisotropic(rule, &law);
    let m = Model::<D, M>::microplane_directional(points.clone(), law).unwrap();
    let volume = 2.5;
    let contacts: Vec<Contact<D>> = points
        .iter()
        .enumerate()
        .map(|(c, p)| {
            let l = 0.5 + 0.1 * c as f64;
            let k = D as f64 * p.weight * volume / (l * l);
            Contact::new(Vector::<D>::from(p.normal) * l)
                .unwrap()
                .with_stiffness(k * p.c_n, k * p.c_t)
                .unwrap()
        })
        .collect();
    let voigt = Assembly::new(contacts, volume)
        .unwrap()
        .voigt_tensor::<M>()
        .unwrap();
    let sum: f64 = points
        .iter()
        .map(|p| D as f64 * p.weight * (p.c_n + p.c_t))
        .sum();
    let tol = 4.0 * (points.len() + 8) as f64 * f64::EPSILON * sum / voigt.amax();
    let err = (m.elastic_tangent() - voigt).amax() / voigt.amax();
    assert!(err <= tol, "{err:e} > {tol:e}");
    let iso = Model::<D, M>::microplane_on_rule(rule, law).unwrap();
    assert!((m.elastic_tangent() - iso.elastic_tangent()).amax() > 0.01 * voigt.amax());
}

#[test]
fn anisotropic_elastic_tensor_is_eq_47() {
    elastic_is_eq_47::<3, 6>(&sphere());
    elastic_is_eq_47::<2, 3>(&circle());
}

/// A random polydisperse network of `n` contacts in $D$ dimensions (branch
/// lengths 0.5 to 1.5) with stiffnesses `k(rng)` per contact.
fn network<const D: usize>(
    n: usize,
    seed: u64,
    mut k: impl FnMut(&mut ChaCha8Rng) -> (f64, f64),
) -> Assembly<D> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let contacts = (0..n)
        .map(|_| {
            let l = loop {
                let v = Vector::<D>::from_fn(|_, _| rng.random_range(-1.0..1.0));
                let r = v.norm();
                if r > 0.1 && r <= 1.0 {
                    break v * (rng.random_range(0.5..1.5) / r);
                }
            };
            let (k_n, k_t) = k(&mut rng);
            Contact::new(l).unwrap().with_stiffness(k_n, k_t).unwrap()
        })
        .collect();
    Assembly::new(contacts, 7.0).unwrap()
}

/// The generic part of [`networks_with_shared_or_own_stiffnesses`].
fn networks<const D: usize, const M: usize>(path: &[MandelVector<M>]) -> [usize; 3]
where
    Dim<D>: MandelDim<M>,
{
    let mut seen = [0; 3];
    for (i, law) in laws().into_iter().enumerate() {
        let seed = 40 + i as u64;
        // Shared stiffnesses: Model::assembly of the same groups, bit for bit.
        let a = network::<D>(60, seed, |_| (law.k_n(), law.k_t()));
        let groups: Vec<ContactGroup<D>> = a
            .contacts()
            .iter()
            .map(|c| ContactGroup {
                normal: c.normal().into(),
                length: c.length(),
                multiplicity: 1.0,
            })
            .collect();
        let net = Model::<D, M>::from_network(&a, law).unwrap();
        let asm = Model::<D, M>::assembly(&groups, a.volume(), law).unwrap();
        assert!(net.is_directional());
        for (x, y) in seen.iter_mut().zip(same_bits(&asm, &net, path)) {
            *x += y;
        }
        // Own stiffnesses: the elastic tangent is eq. 16 with each contact's.
        for b in [
            a,
            network::<D>(300, seed, |r| {
                (
                    law.k_n() * r.random_range(0.3..3.0),
                    law.k_t() * r.random_range(0.3..3.0),
                )
            }),
        ] {
            let net = Model::<D, M>::from_network(&b, law).unwrap();
            let voigt = b.voigt_tensor::<M>().unwrap();
            let sum: f64 = b
                .contacts()
                .iter()
                .map(|c| {
                    let (k_n, k_t) = c.stiffness().unwrap();
                    c.length() * (c.length() / b.volume()) * (k_n + k_t)
                })
                .sum();
            let tol = 4.0 * (b.contacts().len() + 8) as f64 * f64::EPSILON * sum / voigt.amax();
            let err = (net.elastic_tangent() - voigt).amax() / voigt.amax();
            assert!(err <= tol, "{err:e} > {tol:e}");
            for (c, contact) in b.contacts().iter().enumerate() {
                let law_c = net.law_of(c);
                assert_eq!((law_c.k_n(), law_c.k_t()), contact.stiffness().unwrap());
                assert_eq!(law_c.tan_phi(), law.tan_phi());
            }
        }
    }
    seen
}

/// [`Model::from_network`]: with every contact's stiffnesses equal to the
/// law's it is [`Model::assembly`] of the same contacts bit for bit, along
/// paths through every branch; with their own (random, a factor of ten
/// apart) its elastic tangent is the Voigt tensor of eq. 16
/// ([`Assembly::voigt_tensor`]) to the derived bound, and each contact
/// carries its own law.
#[test]
fn networks_with_shared_or_own_stiffnesses() {
    for seen in [networks::<3, 6>(&path3()), networks::<2, 3>(&path2())] {
        assert!(seen.iter().all(|&k| k > 0), "branches seen {seen:?}");
    }
}

/// Moduli that make no law are refused with the direction and the law's
/// error; so are contacts without stiffnesses or with stiffnesses a law
/// cannot take, and weights that do not sum to one (the check of
/// [`Model::microplane`]).
#[test]
fn invalid_moduli_are_refused_naming_the_direction() {
    let rule = sphere();
    let law = cases::law(Flow::Associated, 1.0, -2000.0).unwrap();
    let good = anisotropic(&rule, &law);
    for (c_n, c_t, name) in [
        (0.0, 1.0e4, "k_N"),
        (-1.0e4, 1.0e4, "k_N"),
        (f64::NAN, 1.0e4, "k_N"),
        (f64::INFINITY, 1.0e4, "k_N"),
        (1.0e4, 0.0, "k_T"),
        (1.0e4, f64::NEG_INFINITY, "k_T"),
        (1.0e4, 2000.0, "H"),
        (1.0e4, 1500.0, "H"),
    ] {
        let mut points = good.clone();
        points[5].c_n = c_n;
        points[5].c_t = c_t;
        let e = Model::<3, 6>::microplane_directional(points, law).expect_err(name);
        match (&e, name) {
            (
                GeometryError::Moduli {
                    index: 5,
                    error: LawError::Stiffness { name: got, .. },
                },
                _,
            ) => assert_eq!(*got, name, "{e}"),
            (
                GeometryError::Moduli {
                    index: 5,
                    error: LawError::Hardening { min, .. },
                },
                "H",
            ) => assert_eq!(*min, -c_t, "{e}"),
            _ => panic!("{name}: {e}"),
        }
        assert!(e.to_string().starts_with("direction 5: "), "{e}");
    }
    let mut points = good.clone();
    points[3].weight *= 1.5;
    let n = points.len();
    assert!(matches!(
        Model::<3, 6>::microplane_directional(points, law),
        Err(GeometryError::WeightSum { points, .. }) if points == n
    ));
    let mut points = good;
    points[2].normal = points[2].normal.map(|x| 1.1 * x);
    assert!(matches!(
        Model::<3, 6>::microplane_directional(points, law),
        Err(GeometryError::NotUnit { index: 2, .. })
    ));
    assert!(matches!(
        Model::<3, 6>::microplane_directional(Vec::new(), law),
        Err(GeometryError::Empty)
    ));
    // Contacts: one without stiffnesses, one with a negative k_T (a rule
    // with negative weights mapped to contacts, Table 1).
    let a = network::<3>(20, 1, |_| (1.0e4, 5.0e3));
    let mut contacts = a.contacts().to_vec();
    contacts[7] = Contact::new(*contacts[7].branch()).unwrap();
    let bare = Assembly::new(contacts.clone(), a.volume()).unwrap();
    let e = Model::<3, 6>::from_network(&bare, law).expect_err("no stiffness");
    assert_eq!(e, GeometryError::NoStiffness { index: 7 });
    contacts[7] = contacts[7].with_stiffness(1.0e4, -5.0e3).unwrap();
    let negative = Assembly::new(contacts, a.volume()).unwrap();
    let e = Model::<3, 6>::from_network(&negative, law).expect_err("k_T < 0");
    assert!(
        matches!(
            e,
            GeometryError::Moduli {
                index: 7,
                error: LawError::Stiffness { name: "k_T", .. }
            }
        ),
        "{e}"
    );
}

/// The checked update works on an anisotropic model: finite strains give
/// the unchecked bits, a NaN strain is refused without a step.
#[test]
fn checked_update_of_an_anisotropic_model() {
    let law = cases::law(Flow::NonAssociated, 1.0, 500.0).unwrap();
    let rule = sphere();
    let m = Model::<3, 6>::microplane_directional(anisotropic(&rule, &law), law).unwrap();
    let (mut from, mut a, mut b) = (m.initial_state(), m.initial_state(), m.initial_state());
    for eps in path3() {
        let (mut ca, mut cb) = (MandelMatrix::<6>::zeros(), MandelMatrix::<6>::zeros());
        let sa = m.stress_tangent(&from, &eps, &mut a, &mut ca);
        let sb = m.try_stress_tangent(&from, &eps, &mut b, &mut cb).unwrap();
        assert_eq!(bits(sa.as_slice()), bits(sb.as_slice()));
        assert_eq!(bits(ca.as_slice()), bits(cb.as_slice()));
        assert_eq!(state_bits(&a), state_bits(&b));
        let s = m.try_stress(&from, &eps, &mut b).unwrap();
        assert_eq!(bits(s.as_slice()), bits(sa.as_slice()));
        let mut nan = eps;
        nan[4] = f64::NAN;
        let mut c = m.initial_state();
        assert!(matches!(
            m.try_stress(&a, &nan, &mut c),
            Err(UpdateError::NonFiniteStrain { component: 4, .. })
        ));
        assert_eq!(c, a);
        std::mem::swap(&mut from, &mut a);
    }
}
