//! The exact layer proves the continuum half of the calibration identity of
//! issue 11 on seeded random rational networks (`mohr_verify::network`): with the
//! order-4 or order-6 deviatoric expansion of the contact distribution, the
//! calibrated model's Voigt tensor equals the network's (eq. 16) entry by entry
//! as rationals, in $D = 2$ and $D = 3$; with order 2 it differs by exactly
//! $\mp\operatorname{dev}\mathbf M_4$, so it is exact if and only if the fourth-order deviators vanish
//! (shown on two symmetric rational networks where they do). No tolerance in
//! these: every comparison is an equality of rationals. The rule half is checked
//! in `f64` on mohr-quadrature's certified rules (degree $K + 4$ passes to a derived
//! rounding bound, degree $K + 3$ fails).
//!
//! Counts: [`NETWORKS`] random networks per dimension and order for the Voigt
//! identity (with 1 to 24 contacts), [`MOMENT_NETWORKS`] per dimension, order and
//! weighting for the moment reproduction.

use mohr_verify::ExactError;
use mohr_verify::network::{
    Expansion, RationalContact, RationalNetwork, Weighting, deviator, is_symmetric,
    kanatani_factor, reproduced_moments, required_rule_degree, stereographic_point,
    top_harmonic_is_present, trace, voigt_comparison,
};
use mohr_verify::tensor::{ExactTensor, FullTensor, delta};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// Random networks per (D, order) in the Voigt identity.
const NETWORKS: u64 = 12;
/// Random networks per (D, order, weighting) in the moment reproduction.
const MOMENT_NETWORKS: u64 = 6;

fn r(p: i64, q: i64) -> BigRational {
    BigRational::new(BigInt::from(p), BigInt::from(q))
}

/// The seeded random network number `s` in dimension `dim`: 1 to 24 contacts.
fn network(dim: usize, s: u64) -> RationalNetwork {
    let seed = 1000 * dim as u64 + s;
    RationalNetwork::random(dim, 1 + (s as usize * 7) % 24, seed).expect("a valid random network")
}

fn negated(t: &ExactTensor) -> ExactTensor {
    t.map(|x| -x)
}

#[test]
fn order_four_and_six_calibrations_reproduce_the_network_voigt_tensor_exactly() {
    let mut proved = 0;
    for dim in [2, 3] {
        for order in [4, 6] {
            for s in 0..NETWORKS {
                let net = network(dim, s);
                let c = voigt_comparison(&net, order).expect("comparison");
                assert!(c.normal.holds(), "normal part, D={dim} K={order} seed {s}");
                assert!(
                    c.tangential.holds(),
                    "tangential part, D={dim} K={order} seed {s}"
                );
                assert_eq!(c.model_voigt(), c.network_voigt());
                assert!(!c.network_voigt().is_zero());
                proved += 1;
            }
        }
    }
    assert_eq!(proved, 2 * 2 * NETWORKS);
}

#[test]
fn order_two_misses_by_exactly_the_fourth_order_deviators() {
    for dim in [2, 3] {
        for s in 0..NETWORKS {
            let net = network(dim, s);
            let c = voigt_comparison(&net, 2).expect("comparison");
            let dev_n = deviator(&net.moment(Weighting::Normal, 4).unwrap()).unwrap();
            let dev_t = deviator(&net.moment(Weighting::Tangential, 4).unwrap()).unwrap();
            // Negative control: a random network is anisotropic at order 4, so order 2 fails ...
            assert!(!dev_n.is_zero() && !dev_t.is_zero(), "D={dim} seed {s}");
            assert!(
                !c.normal.holds() && !c.tangential.holds(),
                "D={dim} seed {s}"
            );
            // ... by exactly -dev M4 (normal) and +dev M4 (tangential).
            assert_eq!(c.normal.defect(), negated(&dev_n), "D={dim} seed {s}");
            assert_eq!(c.tangential.defect(), dev_t, "D={dim} seed {s}");
        }
    }
}

/// Directions of a rational orbit: every signed permutation of `base` (a unit vector), each
/// direction once up to sign, all with the weights `a`, `b`.
fn orbit(base: &[BigRational], a: &BigRational, b: &BigRational) -> Vec<RationalContact> {
    let dim = base.len();
    let mut out: Vec<Vec<BigRational>> = Vec::new();
    let perms: Vec<Vec<usize>> = if dim == 2 {
        vec![vec![0, 1], vec![1, 0]]
    } else {
        vec![
            vec![0, 1, 2],
            vec![0, 2, 1],
            vec![1, 0, 2],
            vec![1, 2, 0],
            vec![2, 0, 1],
            vec![2, 1, 0],
        ]
    };
    for p in &perms {
        for signs in 0..(1_u32 << dim) {
            let n: Vec<BigRational> = (0..dim)
                .map(|i| {
                    let x = base[p[i]].clone();
                    if signs >> i & 1 == 1 { -x } else { x }
                })
                .collect();
            let neg: Vec<BigRational> = n.iter().map(|x| -x).collect();
            if !out.contains(&n) && !out.contains(&neg) {
                out.push(n);
            }
        }
    }
    out.into_iter()
        .map(|normal| RationalContact {
            normal,
            normal_weight: a.clone(),
            tangential_weight: b.clone(),
        })
        .collect()
}

/// A rational network whose 2nd and 4th moments are isotropic: the axes and a rational orbit
/// under the cube's (square's) group, total weights chosen so that the cubic harmonic
/// $\sum_i n_i^4 - \langle\sum_i n_i^4\rangle$ has zero mean. In $D = 3$: axes
/// ($\sum n_i^4 = 1$) and $(1,2,2)/3$ ($\frac{11}{27}$) against $\frac35$ give total weights $13 : 27$;
/// in $D = 2$: axes and $(3,4)/5$ ($\frac{337}{625}$) against $\frac34$ give $527 : 625$ (per direction
/// $\frac{527}{2} : \frac{625}{4}$).
fn isotropic_to_order_four(dim: usize) -> RationalNetwork {
    let (axis_total, orbit_base, orbit_total) = if dim == 3 {
        (r(13, 1), vec![r(1, 3), r(2, 3), r(2, 3)], r(27, 1))
    } else {
        (r(527, 1), vec![r(3, 5), r(4, 5)], r(625, 1))
    };
    let axis_base: Vec<BigRational> = (0..dim)
        .map(|i| if i == 0 { r(1, 1) } else { r(0, 1) })
        .collect();
    let count = |base: &[BigRational]| {
        BigRational::from_integer(orbit(base, &r(1, 1), &r(1, 1)).len().into())
    };
    let axis_w = &axis_total / count(&axis_base);
    let orbit_w = &orbit_total / count(&orbit_base);
    // Different tangential weights (scaled by 3) keep f_T independent of f_N.
    let mut contacts = orbit(&axis_base, &axis_w, &(&axis_w * r(3, 1)));
    contacts.extend(orbit(&orbit_base, &orbit_w, &(&orbit_w * r(3, 1))));
    RationalNetwork::new(dim, contacts, r(7, 2)).expect("a valid symmetric network")
}

#[test]
fn order_two_is_exact_when_the_fourth_order_deviators_vanish() {
    for dim in [2, 3] {
        let net = isotropic_to_order_four(dim);
        for w in [Weighting::Normal, Weighting::Tangential] {
            assert!(
                deviator(&net.moment(w, 2).unwrap()).unwrap().is_zero(),
                "D={dim}"
            );
            assert!(
                deviator(&net.moment(w, 4).unwrap()).unwrap().is_zero(),
                "D={dim}"
            );
        }
        let c = voigt_comparison(&net, 2).expect("comparison");
        assert!(c.holds(), "D={dim}");
        // It is no design of every degree: the next invariant harmonic of its symmetry group
        // (degree 6 of the cube's, degree 8 of the square's) shows in the deviator.
        let next = if dim == 3 { 6 } else { 8 };
        assert!(
            !deviator(&net.moment(Weighting::Normal, next).unwrap())
                .unwrap()
                .is_zero()
        );
        // Dropping one contact breaks the symmetry, and order 2 fails again.
        let mut fewer = net.contacts().to_vec();
        fewer.pop();
        let broken = RationalNetwork::new(dim, fewer, net.volume().clone()).unwrap();
        assert!(!voigt_comparison(&broken, 2).unwrap().holds(), "D={dim}");
        assert!(voigt_comparison(&broken, 4).unwrap().holds(), "D={dim}");
    }
}

#[test]
fn the_expansion_reproduces_every_even_moment_up_to_its_order_and_no_further() {
    let binomial = |n: usize, k: usize| (1..=k).fold(1, |acc, i| acc * (n + 1 - i) / i);
    let mut checked = 0;
    for dim in [2, 3] {
        for order in [2, 4, 6] {
            let expected: usize = (0..=order / 2)
                .map(|j| binomial(2 * j + dim - 1, dim - 1))
                .sum();
            for w in [Weighting::Count, Weighting::Normal, Weighting::Tangential] {
                for s in 0..MOMENT_NETWORKS {
                    let net = network(dim, 100 + s);
                    let pairs = reproduced_moments(&net, w, order).unwrap();
                    assert_eq!(pairs.len(), expected, "D={dim} K={order}");
                    for p in &pairs {
                        assert!(
                            p.holds(),
                            "D={dim} K={order} {w:?} seed {s}: {:?}",
                            p.exponents
                        );
                    }
                    checked += pairs.len();
                    // Negative control: degree K + 2 is not reproduced (some monomial differs).
                    let f = Expansion::of(&net, w, order).unwrap();
                    let higher = net.moment(w, order + 2).unwrap();
                    let mut exps = std::collections::BTreeMap::new();
                    let _ = FullTensor::from_fn(dim, order + 2, |idx| {
                        let mut e = vec![0_u32; dim];
                        idx.iter().for_each(|&i| e[i] += 1);
                        exps.insert(e, higher.get(idx).unwrap().clone());
                    });
                    let differs = exps.iter().any(|(e, m)| f.mean_monomial(e) != *m);
                    assert!(differs, "D={dim} K={order} {w:?} seed {s}");
                }
            }
        }
    }
    println!("moment reproduction: {checked} exact monomial equalities");
}

/// A symmetric rational tensor of order `k` with "random" entries (a function of the multiset
/// of indices only).
fn symmetric(dim: usize, k: usize, salt: i64) -> ExactTensor {
    FullTensor::from_fn(dim, k, |idx| {
        let mut e = vec![0_i64; dim];
        idx.iter().for_each(|&i| e[i] += 1);
        let h = e
            .iter()
            .enumerate()
            .fold(salt, |acc, (i, &a)| acc * 31 + a * (i as i64 + 3));
        r(h % 23 - 11, 1 + h.rem_euclid(5))
    })
    .unwrap()
}

#[test]
fn the_deviator_is_the_symmetric_traceless_orthogonal_projection_for_orders_two_four_six() {
    for dim in [2, 3, 4] {
        for k in [2, 4, 6] {
            for salt in 0..3 {
                let a = symmetric(dim, k, salt);
                let d = deviator(&a).unwrap();
                assert!(is_symmetric(&d), "D={dim} k={k}");
                assert!(trace(&d).unwrap().is_zero(), "traceless, D={dim} k={k}");
                assert_eq!(deviator(&d).unwrap(), d, "idempotent, D={dim} k={k}");
                let rest =
                    FullTensor::from_fn(dim, k, |i| a.get(i).unwrap() - d.get(i).unwrap()).unwrap();
                assert_eq!(
                    rest.inner(&d),
                    Some(BigRational::zero()),
                    "orthogonal, D={dim} k={k}"
                );
                assert!(!d.is_zero(), "D={dim} k={k}");
            }
        }
    }
}

#[test]
fn the_deviator_has_its_closed_forms_for_orders_two_and_four() {
    for dim in [2, 3] {
        let a = symmetric(dim, 2, 5);
        let tr = trace(&a).unwrap().entries()[0].clone();
        let inv_d = r(1, dim as i64);
        let closed = FullTensor::from_fn(dim, 2, |i| {
            a.get(i).unwrap() - delta(i[0], i[1]) * &tr * &inv_d
        })
        .unwrap();
        assert_eq!(deviator(&a).unwrap(), closed, "D={dim}");
        // Order 4: A - 1/(D+4) sum_6 delta A'' + 1/((D+2)(D+4)) sum_3 delta delta A''''
        // (Kanatani's 1/7, 1/35 for D = 3).
        let a = symmetric(dim, 4, 7);
        let t1 = trace(&a).unwrap();
        let t2 = trace(&t1).unwrap().entries()[0].clone();
        let d = dim as i64;
        let closed = FullTensor::from_fn(dim, 4, |i| {
            let (p, q, s, t) = (i[0], i[1], i[2], i[3]);
            let tt = |x: usize, y: usize| t1.get(&[x, y]).unwrap().clone();
            let six = delta(p, q) * tt(s, t)
                + delta(p, s) * tt(q, t)
                + delta(p, t) * tt(q, s)
                + delta(q, s) * tt(p, t)
                + delta(q, t) * tt(p, s)
                + delta(s, t) * tt(p, q);
            let three =
                delta(p, q) * delta(s, t) + delta(p, s) * delta(q, t) + delta(p, t) * delta(q, s);
            a.get(i).unwrap() - six * r(1, d + 4) + three * &t2 * r(1, (d + 2) * (d + 4))
        })
        .unwrap();
        assert_eq!(deviator(&a).unwrap(), closed, "D={dim}");
        // An isotropic tensor has no deviator; a single direction's n^4 has one.
        let iso = FullTensor::from_fn(dim, 4, |i| {
            delta(i[0], i[1]) * delta(i[2], i[3])
                + delta(i[0], i[2]) * delta(i[1], i[3])
                + delta(i[0], i[3]) * delta(i[1], i[2])
        })
        .unwrap();
        assert!(deviator(&iso).unwrap().is_zero());
        let one = RationalNetwork::random(dim, 1, 3).unwrap();
        assert!(
            !deviator(&one.moment(Weighting::Count, 4).unwrap())
                .unwrap()
                .is_zero()
        );
    }
}

#[test]
fn the_rule_degree_order_plus_four_is_needed_not_only_sufficient() {
    // A generic network's integrand f n⊗n⊗n⊗n has a harmonic of degree K + 4 ...
    for dim in [2, 3] {
        for order in [2, 4, 6] {
            for s in 0..2 {
                let f = Expansion::of(&network(dim, 200 + s), Weighting::Normal, order).unwrap();
                assert!(
                    top_harmonic_is_present(&f, [0, 0, 0, 0]).unwrap(),
                    "D={dim} K={order}"
                );
                assert!(
                    top_harmonic_is_present(&f, [0, 1, 0, 1]).unwrap(),
                    "D={dim} K={order}"
                );
            }
        }
        // ... which is absent when D_(K) = 0: the network isotropic to order 4 needs degree 6
        // only, at order 2 and at order 4 alike (there the two expansions coincide).
        let iso = isotropic_to_order_four(dim);
        for order in [2, 4] {
            let f = Expansion::of(&iso, Weighting::Normal, order).unwrap();
            assert!(
                !top_harmonic_is_present(&f, [0, 0, 0, 0]).unwrap(),
                "D={dim} K={order}"
            );
        }
        let f = Expansion::of(&network(dim, 1), Weighting::Normal, 4).unwrap();
        assert!(top_harmonic_is_present(&f, [0, 0, 0, dim]).is_err());
    }
}

#[test]
fn kanatani_factors_and_the_needed_rule_degrees() {
    assert_eq!(kanatani_factor(3, 0), r(1, 1));
    assert_eq!(kanatani_factor(3, 2), r(15, 2));
    assert_eq!(kanatani_factor(3, 4), r(315, 8));
    assert_eq!(kanatani_factor(2, 2), r(4, 1));
    assert_eq!(kanatani_factor(2, 4), r(16, 1));
    assert_eq!([2, 4, 6].map(required_rule_degree), [6, 8, 10]);
}

#[test]
fn the_expansion_coefficients_in_f64_and_its_values() {
    for dim in [2, 3] {
        let net = network(dim, 5);
        let f = Expansion::of(&net, Weighting::Normal, 6).unwrap();
        let coefficients = f.coefficients_f64();
        assert_eq!(
            coefficients.iter().map(|(k, _)| *k).collect::<Vec<_>>(),
            [0, 2, 4, 6]
        );
        for (k, c) in &coefficients {
            assert_eq!(c.len(), dim.pow(*k as u32));
            assert_eq!(*c, f.coefficient(*k).unwrap().to_f64());
        }
        // D_(0) is the total weight over V; the density integrates to it.
        let total = net
            .contacts()
            .iter()
            .fold(BigRational::zero(), |s, c| s + &c.normal_weight)
            / net.volume();
        assert_eq!(
            f.coefficient(0).unwrap().entries(),
            std::slice::from_ref(&total)
        );
        assert_eq!(f.mean_monomial(&[]), total);
        assert!(f.coefficient(3).is_none() && f.coefficient(8).is_none());
        // f at a contact direction, exactly, against the coefficients contracted directly.
        let n = &net.contacts()[0].normal;
        let direct = (0..=3).fold(BigRational::zero(), |acc, j| {
            let d = f.coefficient(2 * j).unwrap();
            let mut sum = BigRational::zero();
            let _ = FullTensor::from_fn(dim, 2 * j, |idx| {
                sum += idx
                    .iter()
                    .fold(d.get(idx).unwrap().clone(), |p, &i| p * &n[i]);
            });
            acc + sum
        });
        assert_eq!(f.value(n).unwrap(), direct);
        assert!(f.value(&n[1..]).is_err());
    }
}

#[test]
fn rational_directions_are_exact_unit_vectors_and_bad_networks_are_refused() {
    assert_eq!(stereographic_point(&[r(1, 2)]), vec![r(4, 5), r(-3, 5)]);
    assert_eq!(
        stereographic_point(&[r(1, 1), r(1, 1)]),
        vec![r(2, 3), r(2, 3), r(1, 3)]
    );
    for dim in [2, 3] {
        let net = network(dim, 3);
        for c in net.contacts() {
            assert!(
                c.normal
                    .iter()
                    .fold(BigRational::zero(), |s, x| s + x * x)
                    .is_one()
            );
        }
        assert_eq!(net, network(dim, 3), "seeded");
        assert_ne!(net, network(dim, 4));
        assert_eq!(net.to_f64().contacts.len(), net.contacts().len());
    }
    let unit = RationalContact {
        normal: vec![r(3, 5), r(4, 5)],
        normal_weight: r(1, 1),
        tangential_weight: r(1, 1),
    };
    let bad_norm = RationalContact {
        normal: vec![r(1, 1), r(1, 1)],
        ..unit.clone()
    };
    let negative = RationalContact {
        normal_weight: r(-1, 1),
        ..unit.clone()
    };
    assert!(matches!(
        RationalNetwork::new(2, vec![bad_norm], r(1, 1)),
        Err(ExactError::OutOfRange { .. })
    ));
    assert!(matches!(
        RationalNetwork::new(2, vec![negative], r(1, 1)),
        Err(ExactError::OutOfRange { .. })
    ));
    assert!(matches!(
        RationalNetwork::new(2, vec![unit.clone()], r(0, 1)),
        Err(ExactError::OutOfRange { .. })
    ));
    assert!(matches!(
        RationalNetwork::new(3, vec![unit.clone()], r(1, 1)),
        Err(ExactError::OutOfRange { .. })
    ));
    assert!(matches!(
        RationalNetwork::new(2, vec![], r(1, 1)),
        Err(ExactError::OutOfRange { .. })
    ));
    assert!(matches!(
        RationalNetwork::new(1, vec![unit.clone()], r(1, 1)),
        Err(ExactError::UnsupportedDim { .. })
    ));
    let net = RationalNetwork::new(2, vec![unit], r(1, 1)).unwrap();
    assert!(matches!(
        Expansion::of(&net, Weighting::Normal, 3),
        Err(ExactError::OutOfRange { .. })
    ));
    assert!(matches!(
        voigt_comparison(&net, 10),
        Err(ExactError::OutOfRange { .. })
    ));
}

/// $f(\mathbf n)$ in `f64` from [`Expansion::coefficients_f64`], and $\sum|\text{terms}|$.
fn f_at(coefficients: &[(usize, Vec<f64>)], n: &[f64]) -> (f64, f64) {
    let d = n.len();
    let (mut value, mut abs) = (0.0, 0.0);
    for (k, c) in coefficients {
        for (flat, x) in c.iter().enumerate() {
            let mut rest = flat;
            let mut p = *x;
            for _ in 0..*k {
                p *= n[rest % d];
                rest /= d;
            }
            value += p;
            abs += p.abs();
        }
    }
    (value, abs)
}

/// The calibrated model's Voigt tensor on a rule, in `f64`:
/// $\sum_r w_r[f_N(\mathbf n_r)\,\mathbf n_r^{\otimes4} + f_T(\mathbf n_r)(\operatorname{sym}(\mathbf n_r\delta\mathbf n_r) - \mathbf n_r^{\otimes4})]$
/// (eq. 47 with $C_{N,T} = f_{N,T}/D$), and $\sum_r w_r(\sum|f_N\text{ terms}| + 2\sum|f_T\text{ terms}|)$.
fn rule_voigt(
    rule: &[(Vec<f64>, f64)],
    f_n: &[(usize, Vec<f64>)],
    f_t: &[(usize, Vec<f64>)],
) -> (Vec<f64>, f64) {
    let d = rule[0].0.len();
    let kd = |a: usize, b: usize| if a == b { 1.0 } else { 0.0 };
    let mut out = vec![0.0; d * d * d * d];
    let mut scale = 0.0;
    for (n, w) in rule {
        let (vn, an) = f_at(f_n, n);
        let (vt, at) = f_at(f_t, n);
        scale += w * (an + 2.0 * at);
        for (flat, slot) in out.iter_mut().enumerate() {
            let (i, j, k, l) = (
                flat / (d * d * d),
                flat / (d * d) % d,
                flat / d % d,
                flat % d,
            );
            let n4 = n[i] * n[j] * n[k] * n[l];
            let sym = 0.25
                * (kd(i, k) * n[j] * n[l]
                    + kd(i, l) * n[j] * n[k]
                    + kd(j, k) * n[i] * n[l]
                    + kd(j, l) * n[i] * n[k]);
            *slot += w * (vn * n4 + vt * (sym - n4));
        }
    }
    (out, scale)
}

/// The rule half in `f64`: on the certified rule of degree $K + 4$ the calibrated model's Voigt
/// tensor is the exact one (the network's for $K \ge 4$, the continuum model's for $K = 2$) to
/// rounding; on a rule of degree $K + 2$ it is not.
///
/// **Tolerance** (derived). $f(\mathbf n_r)$ sums $T = \sum_k D^k$ products of $\le K + 1$ factors
/// and the rule sums $N$ terms of a few more roundings: by Higham's Thm. 4.1 the rounding is at
/// most $(T + K + N + 16)\,\varepsilon\,S$, $S = \sum_r w_r(\sum|f_N\text{ terms}| + 2\sum|f_T\text{ terms}|)$
/// ($|\operatorname{sym}(\mathbf n\delta\mathbf n) - \mathbf n^{\otimes4}| \le 2$). The certificate bounds the rule's
/// error on each harmonic degree by $e_l \le 10^{-14}$ (mean-square-one harmonics; on the
/// circle $\max(10^{-14}, 4l\epsilon) = 10^{-14}$ for $l \le 10$), so on the integrand
/// $g = \sum_l g_l$ it errs by $\le 10^{-14}\sum_l\lVert g_l\rVert_2 \le 10^{-14}\sqrt{K/2 + 3}\,\max|g|$, with
/// $\max|g| \le S_{\max}$, the same sum at the worst point.
#[test]
fn on_a_rule_of_degree_order_plus_four_the_calibrated_model_has_the_network_voigt_tensor() {
    use mohr_quadrature::{circle, circle_by_degree, sphere_by_degree};
    let mut failed = 0;
    for dim in [2_usize, 3] {
        for order in [2_usize, 4, 6] {
            let net = network(dim, 300 + order as u64);
            let f_n = Expansion::of(&net, Weighting::Normal, order).unwrap();
            let f_t = Expansion::of(&net, Weighting::Tangential, order).unwrap();
            let exact = voigt_comparison(&net, order).unwrap();
            let target = if order >= 4 {
                exact.network_voigt().to_f64()
            } else {
                exact.model_voigt().to_f64()
            };
            let degree = required_rule_degree(order) as u32;
            let points = |exact_degree: u32| -> (Vec<(Vec<f64>, f64)>, u32) {
                if dim == 2 {
                    let r = if exact_degree == degree {
                        circle_by_degree(exact_degree).unwrap()
                    } else {
                        circle(&format!("circle:{}", exact_degree + 1)).unwrap()
                    };
                    let d = r.meta().degree.unwrap();
                    (r.iter().map(|(n, w)| (n.to_vec(), w)).collect(), d)
                } else {
                    let r = sphere_by_degree(exact_degree).unwrap();
                    let d = r.meta().degree.unwrap();
                    (r.iter().map(|(n, w)| (n.to_vec(), w)).collect(), d)
                }
            };
            let (fc_n, fc_t) = (f_n.coefficients_f64(), f_t.coefficients_f64());
            let terms: usize = fc_n.iter().map(|(_, c)| c.len()).sum();
            let deviation = |rule: &[(Vec<f64>, f64)]| {
                let (model, scale) = rule_voigt(rule, &fc_n, &fc_t);
                let worst = rule
                    .iter()
                    .map(|(n, _)| f_at(&fc_n, n).1 + 2.0 * f_at(&fc_t, n).1)
                    .fold(0.0_f64, f64::max);
                let dev = model
                    .iter()
                    .zip(&target)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0_f64, f64::max);
                let tol = (terms + order + rule.len() + 16) as f64 * f64::EPSILON * scale
                    + 1e-14 * ((order / 2 + 3) as f64).sqrt() * worst;
                (dev, tol)
            };
            let (good, good_degree) = points(degree);
            assert!(good_degree >= degree);
            let (dev, tol) = deviation(&good);
            println!(
                "D={dim} K={order}: degree {good_degree} ({} points): {dev:.2e} ≤ {tol:.2e}",
                good.len()
            );
            assert!(dev <= tol, "D={dim} K={order}: {dev:e} > {tol:e}");
            // Degree K + 3: on the circle `circle:(K+4)` (an even count: equally spaced odd
            // counts alias only at multiples of N and so are exact on even integrands of twice
            // their degree), on the sphere the smallest rule of degree ≥ K + 3 (odd degrees).
            let (low, low_degree) = points(degree - 1);
            assert!(low_degree < degree, "D={dim} K={order}: no lower rule");
            {
                failed += 1;
                let (dev_low, tol_low) = deviation(&low);
                println!(
                    "D={dim} K={order}: degree {low_degree} ({} points): {dev_low:.2e} (must fail)",
                    low.len()
                );
                assert!(
                    dev_low > 100.0 * tol_low,
                    "D={dim} K={order}: degree {low_degree} passes"
                );
            }
            if dim == 2 {
                // An odd count aliases only at multiples of N: circle:(K+3), certified degree
                // K + 2, is exact on these even integrands of degree K + 4 < 2(K + 3).
                let odd = circle(&format!("circle:{}", order + 3)).unwrap();
                let odd: Vec<(Vec<f64>, f64)> = odd.iter().map(|(n, w)| (n.to_vec(), w)).collect();
                let (dev_odd, tol_odd) = deviation(&odd);
                assert!(dev_odd <= tol_odd, "D=2 K={order} circle:{}", order + 3);
            }
        }
    }
    assert_eq!(failed, 6, "every negative control ran");
}
