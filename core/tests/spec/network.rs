//! The contact distribution of a network and the calibration of anisotropic
//! microplane models from it (issue 11), generic over D = 2 and 3: the
//! traceless projection, eq. 16 in terms of the weighted fabric tensors, the
//! deviatoric expansion reproducing the moments, the identity of the model's
//! and the network's Voigt tensors on every certified rule of degree ≥ K + 4
//! (and its failure below), the order-2 case, the refusal of a negative
//! expansion, the binning and the length distributions.
//!
//! Tolerances. Every identity here is an algebraic identity between sums of
//! O(1) terms (a few thousand contacts, rules of at most 5810 points, weights
//! of either sign but |w| ≤ 1): rounding is a few hundred ulps relative, so
//! 1e-12 leaves a margin of ~10. "Fails" means a relative error above 1e-6,
//! the certificates' INEXACT threshold: a rule that misses degree K + 4
//! misses it by its first non-vanishing moment (≥ 1.1e-2 on the registry),
//! times the network's anisotropy (of order 0.1–1 here).

use mohr_core::Vector;
use mohr_core::granular::{Assembly, Contact, MonteCarlo};
use mohr_core::network::calibration::{from_bins, from_expansion, model_voigt, required_degree};
use mohr_core::network::expansion::coefficient;
use mohr_core::network::symmetric::{SymmetricTensor, multi_indices};
use mohr_core::network::{
    DirectionSource, Expansion, Network, NetworkError, Order, Summary, Weighting,
};
use mohr_core::tensor::mandel::{Dim, MandelDim, MandelMatrix};
use mohr_quadrature::certificate::CIRCLE_GROWTH;
use mohr_quadrature::harmonics::{circle_errors, sphere_errors};
use mohr_quadrature::{Certificate, Rule, circle, circle_rules, sphere, sphere_rules};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const TOL: f64 = 1e-12;
const FAILS: f64 = 1e-6;

fn rel<const M: usize>(a: &MandelMatrix<M>, b: &MandelMatrix<M>) -> f64 {
    (a - b).norm() / b.norm()
}

/// The degree certified by the rules' own certificates (errors to degree 12,
/// enough for K + 4 ≤ 10).
trait Certified<const D: usize> {
    fn rules() -> &'static [Rule<D>];
    fn degree(rule: &Rule<D>) -> usize;
}

impl Certified<2> for Dim<2> {
    fn rules() -> &'static [Rule<2>] {
        circle_rules()
    }
    fn degree(rule: &Rule<2>) -> usize {
        Certificate {
            growth: CIRCLE_GROWTH,
            ..Certificate::from_errors(rule.meta(), circle_errors(rule, 12))
        }
        .measured()
    }
}

impl Certified<3> for Dim<3> {
    fn rules() -> &'static [Rule<3>] {
        sphere_rules()
    }
    fn degree(rule: &Rule<3>) -> usize {
        Certificate::from_errors(rule.meta(), sphere_errors(rule, 12)).measured()
    }
}

/// The seeded anisotropic network of the plastic comparison
/// ([`mohr_verify::plastic::anisotropic_network`]): one generator for both.
fn anisotropic<const D: usize>(contacts: usize, seed: u64) -> Assembly<D>
where
    Dim<D>: MonteCarlo<D>,
{
    mohr_verify::plastic::anisotropic_network::<D>(contacts, seed).expect("valid network")
}

fn random_tensor<const D: usize>(order: usize, rng: &mut ChaCha8Rng) -> SymmetricTensor<D> {
    let n = multi_indices::<D>(order).len();
    SymmetricTensor::from_components(order, (0..n).map(|_| rng.random_range(-1.0..1.0)).collect())
        .expect("right number of components")
}

fn traceless_projection<const D: usize>() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for order in [2, 4, 6] {
        let t = random_tensor::<D>(order, &mut rng);
        let dev = t.deviator();
        assert!(
            dev.trace().norm() <= 1e-14 * t.norm(),
            "D = {D}, k = {order}: traceless"
        );
        let again = dev.deviator();
        let diff: f64 = again
            .components()
            .iter()
            .zip(dev.components())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(diff <= 1e-14 * t.norm(), "D = {D}, k = {order}: idempotent");
        // T − dev T is orthogonal to every traceless tensor.
        let h = random_tensor::<D>(order, &mut rng).deviator();
        let rest = SymmetricTensor::from_components(
            order,
            t.components()
                .iter()
                .zip(dev.components())
                .map(|(a, b)| a - b)
                .collect(),
        )
        .expect("same order");
        assert!(
            rest.dot(&h).expect("same order").abs() <= 1e-14 * t.norm() * h.norm(),
            "D = {D}, k = {order}: orthogonal"
        );
        assert!(
            rest.norm() > 1e-3 * t.norm(),
            "D = {D}, k = {order}: a random tensor has a trace"
        );
    }
    // k = 2: dev A = A − tr(A)/D δ.
    let t = random_tensor::<D>(2, &mut rng);
    let tr = t.trace().components()[0];
    let dev = t.deviator();
    for i in 0..D {
        for j in 0..D {
            let expected =
                t.get(&[i, j]).expect("index") - if i == j { tr / D as f64 } else { 0.0 };
            assert!((dev.get(&[i, j]).expect("index") - expected).abs() <= 1e-15);
        }
    }
}

#[test]
fn the_traceless_projection_is_traceless_idempotent_and_orthogonal() {
    traceless_projection::<2>();
    traceless_projection::<3>();
}

#[test]
fn the_expansion_coefficients_are_those_of_the_sphere_and_the_circle() {
    assert_eq!(
        [
            coefficient(3, 0),
            coefficient(3, 2),
            coefficient(3, 4),
            coefficient(3, 6)
        ],
        [1.0, 7.5, 315.0 / 8.0, 3003.0 / 16.0]
    );
    assert_eq!(
        [coefficient(2, 2), coefficient(2, 4), coefficient(2, 6)],
        [4.0, 16.0, 64.0]
    );
}

/// eq. 16 from the fabric tensors equals the assembly's own Voigt tensor.
fn voigt_from_fabric<const D: usize, const M: usize>()
where
    Dim<D>: MandelDim<M> + MonteCarlo<D>,
{
    let a = anisotropic::<D>(500, 3);
    let network = Network::new(&a).expect("stiffnesses");
    assert_eq!(network.directions(), DirectionSource::Branch);
    let fabric = network.fabric();
    let direct = a.voigt_tensor::<M>().expect("stiffnesses");
    assert!(rel(&fabric.voigt::<M>(), &direct) <= TOL, "D = {D}");
    // The count-weighted fabric: trace one, and the assembly's own.
    let f2 = fabric.count.moment(2).expect("order 2");
    assert!((f2.trace().components()[0] - 1.0).abs() <= 1e-14);
    let h = a.homogenize::<M>();
    for i in 0..D {
        for j in 0..D {
            assert!((f2.get(&[i, j]).expect("index") - h.fabric2[(i, j)]).abs() <= 1e-14);
        }
    }
    assert!((fabric.count.total() - 1.0).abs() <= 1e-14);
}

#[test]
fn eq16_is_the_fabric_expression() {
    voigt_from_fabric::<2, 3>();
    voigt_from_fabric::<3, 6>();
}

/// ⟨f g⟩ by an exact rule equals the network's Σ w g(n) for g = n^α, |α| ≤ K even.
fn expansion_reproduces_moments<const D: usize>(rule: &Rule<D>)
where
    Dim<D>: MonteCarlo<D>,
{
    let a = anisotropic::<D>(400, 11);
    let fabric = Network::new(&a).expect("stiffnesses").fabric();
    for weighting in [Weighting::Count, Weighting::Normal, Weighting::Tangential] {
        let m = fabric.weighted(weighting);
        for order in Order::ALL {
            let f = Expansion::new(m, order);
            for k in (0..=order.degree()).step_by(2) {
                let dk = f.tensor(k).expect("order ≤ K");
                assert!(
                    dk.trace().norm() <= 1e-12 * dk.norm().max(1.0),
                    "traceless D_({k})"
                );
                let exact = m.moment(k).expect("k ≤ 6");
                for (alpha, &want) in multi_indices::<D>(k).iter().zip(exact.components()) {
                    let got: f64 = rule
                        .iter()
                        .map(|(n, w)| {
                            let mono: f64 = (0..D).map(|i| n[i].powi(alpha[i] as i32)).product();
                            w * f.eval(n) * mono
                        })
                        .sum();
                    assert!(
                        (got - want).abs() <= TOL * m.total(),
                        "D = {D}, {weighting}, K = {}, α = {alpha:?}: {got} vs {want}",
                        order.degree()
                    );
                }
            }
        }
    }
}

#[test]
fn the_expansion_reproduces_the_moments_up_to_its_order() {
    // Degree ≥ 2K = 12 integrates f·g exactly.
    expansion_reproduces_moments::<2>(&circle("circle:16").expect("rule"));
    expansion_reproduces_moments::<3>(&sphere("lebedev:13").expect("rule"));
}

/// The identity on every built-in rule, selected by its certified degree;
/// the errors per rule are printed (`--nocapture`) for the closing note.
/// The identity on the network `a` called `label`: the order-4 and order-6
/// calibrations give eq. 16 to [`TOL`] on every built-in rule of degree
/// ≥ K + 4 and miss it by more than [`FAILS`] on every rule below.
fn identity_on<const D: usize, const M: usize>(label: &str, a: &Assembly<D>)
where
    Dim<D>: MandelDim<M> + Certified<D>,
{
    let fabric = Network::new(a).expect("stiffnesses").fabric();
    let network = a.voigt_tensor::<M>().expect("stiffnesses");
    for order in [Order::Four, Order::Six] {
        let need = required_degree(order) as usize;
        let (mut exact, mut inexact) = (0, 0);
        for rule in <Dim<D> as Certified<D>>::rules() {
            let p = <Dim<D> as Certified<D>>::degree(rule);
            let model =
                from_expansion(&fabric, order, rule).expect("a moderate anisotropy stays positive");
            let e = rel(&model_voigt::<D, M>(&model), &network);
            println!(
                "identity D={D} {label} K={} rule={} degree={p} rel={e:.3e}",
                order.degree(),
                rule.meta().name
            );
            if p >= need {
                assert!(
                    e <= TOL,
                    "{label}: {}: degree {p} ≥ {need} but rel {e:e}",
                    rule.meta().name
                );
                exact += 1;
            } else {
                assert!(
                    e > FAILS,
                    "{label}: {}: degree {p} < {need} yet rel {e:e}",
                    rule.meta().name
                );
                inexact += 1;
            }
        }
        assert!(
            exact > 0 && inexact > 0,
            "D = {D}, K = {}: both sides tested",
            order.degree()
        );
    }
}

fn identity<const D: usize, const M: usize>()
where
    Dim<D>: MandelDim<M> + MonteCarlo<D> + Certified<D>,
{
    for seed in [1, 2] {
        identity_on::<D, M>(&format!("seed={seed}"), &anisotropic::<D>(3000, seed));
    }
}

#[test]
fn the_model_voigt_tensor_is_eq16_on_every_rule_of_degree_k_plus_4() {
    identity::<2, 3>();
    identity::<3, 6>();
}

/// The same identity on the LAMMPS packings (`core/tests/fixtures/lammps`),
/// their directions the branch vectors' (those of eq. 16).
#[test]
fn the_model_voigt_tensor_is_eq16_on_the_lammps_packings() {
    for name in crate::lammps::FIXTURES {
        let (data, ..) = crate::lammps::load(name);
        match &data.assembly {
            mohr_core::dem::DemAssembly::Two(a) => identity_on::<2, 3>(name, a),
            mohr_core::dem::DemAssembly::Three(a) => identity_on::<3, 6>(name, a),
        }
    }
}

/// Order 2: exact iff dev F⁽⁴⁾ vanishes for both weightings. A network on
/// the points of an exact rule of degree ≥ 6 with weights w_d(1 + ε h(n_d)),
/// h harmonic of degree 2, has dev F⁽⁴⁾ = 0 (Σ w (1 + εh) H·n⁴ = ⟨(1 + εh)H·n⁴⟩ = 0
/// for traceless H) and an anisotropic F⁽²⁾.
fn order_two<const D: usize, const M: usize>(base: &Rule<D>, fine: &Rule<D>)
where
    Dim<D>: MandelDim<M> + MonteCarlo<D>,
{
    let h = |n: &[f64; D]| n[0] * n[0] - n[1] * n[1] + 2.0 * n[0] * n[1];
    let g = |n: &[f64; D]| n[0] * n[1] + 0.5 * (n[1] * n[1] - n[0] * n[0]);
    let contacts = base
        .iter()
        .map(|(n, w)| {
            let k_n = w * (1.0 + 0.5 * h(n));
            let k_t = 0.4 * w * (1.0 + 0.3 * g(n));
            Contact::new(Vector::<D>::from(*n))
                .and_then(|c| c.with_stiffness(k_n, k_t))
                .expect("valid")
        })
        .collect();
    let a = Assembly::new(contacts, 1.0).expect("valid");
    let fabric = Network::new(&a).expect("stiffnesses").fabric();
    let dev2 = fabric.normal.moment(2).expect("order 2").deviator().norm();
    assert!(dev2 > 1e-2, "anisotropic second moment");
    for m in [&fabric.normal, &fabric.tangential] {
        assert!(m.moment(4).expect("order 4").deviator().norm() <= 1e-14);
    }
    let network = a.voigt_tensor::<M>().expect("stiffnesses");
    let model = from_expansion(&fabric, Order::Two, fine).expect("positive");
    let e = rel(&model_voigt::<D, M>(&model), &network);
    println!(
        "order 2, dev F4 = 0: D={D} rule={} rel={e:.3e}",
        fine.meta().name
    );
    assert!(e <= TOL, "D = {D}: {e:e}");
    // A random network has dev F⁽⁴⁾ ≠ 0: order 2 fails even on a fine rule.
    let random = anisotropic::<D>(3000, 5);
    let fabric = Network::new(&random).expect("stiffnesses").fabric();
    let model = from_expansion(&fabric, Order::Two, fine).expect("positive");
    let e = rel(
        &model_voigt::<D, M>(&model),
        &random.voigt_tensor::<M>().expect("stiffnesses"),
    );
    println!(
        "order 2, random: D={D} rule={} rel={e:.3e}",
        fine.meta().name
    );
    assert!(e > FAILS, "D = {D}: {e:e}");
}

#[test]
fn order_two_is_exact_only_without_a_fourth_order_deviator() {
    order_two::<2, 3>(
        &circle("circle:8").expect("rule"),
        &circle("circle:64").expect("rule"),
    );
    order_two::<3, 6>(
        &sphere("lebedev:7").expect("rule"),
        &sphere("lebedev:29").expect("rule"),
    );
}

/// Contacts all near one axis: the order-2 expansion is negative across it,
/// and refused; the binning is not.
fn negative<const D: usize, const M: usize>(rule: &Rule<D>)
where
    Dim<D>: MandelDim<M>,
{
    let contacts = (0..20)
        .map(|i| {
            let mut l = Vector::<D>::zeros();
            l[0] = 1.0;
            l[1] = 0.01 * (i as f64 - 10.0);
            Contact::new(l)
                .and_then(|c| c.with_stiffness(1.0, 0.5))
                .expect("valid")
        })
        .collect();
    let a = Assembly::new(contacts, 1.0).expect("valid");
    let network = Network::new(&a).expect("stiffnesses");
    let fabric = network.fabric();
    match from_expansion(&fabric, Order::Two, rule) {
        Err(NetworkError::NegativeExpansion {
            order,
            weighting,
            index,
            direction,
            value,
        }) => {
            assert_eq!((order, weighting), (2, Weighting::Normal));
            assert!(value < 0.0);
            assert_eq!(direction.as_slice(), rule.points()[index].as_slice());
            let f = Expansion::new(&fabric.normal, Order::Two);
            assert_eq!(f.eval(&rule.points()[index]), value);
        }
        other => panic!("D = {D}: expected a refusal, got {other:?}"),
    }
    let bins = network.bins(rule);
    let moduli = from_bins(&bins).expect("positive weights");
    assert!(moduli.iter().all(|m| m.c_n >= 0.0 && m.c_t >= 0.0));
}

#[test]
fn a_negative_expansion_is_refused_and_the_binning_is_never_negative() {
    negative::<2, 3>(&circle("circle:32").expect("rule"));
    negative::<3, 6>(&sphere("lebedev:11").expect("rule"));
}

/// Contacts on the points of an antipodal rule: each half-contact lands on
/// its own point, so the binned model is eq. 16 exactly; the cells are
/// antipodally symmetric and sum to the totals.
fn binning<const D: usize, const M: usize>(rule: &Rule<D>)
where
    Dim<D>: MandelDim<M> + MonteCarlo<D>,
{
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let contacts = rule
        .points()
        .iter()
        .map(|n| {
            let l = Vector::<D>::from(*n) * rng.random_range(0.5..1.5);
            Contact::new(l)
                .and_then(|c| {
                    c.with_stiffness(rng.random_range(0.5..1.5), rng.random_range(0.1..0.5))
                })
                .expect("valid")
        })
        .collect();
    let a = Assembly::new(contacts, 2.0).expect("valid");
    let network = Network::new(&a).expect("stiffnesses");
    let bins = network.bins(rule);
    let model = from_bins(&bins).expect("positive weights");
    let e = rel(
        &model_voigt::<D, M>(&model),
        &a.voigt_tensor::<M>().expect("stiffnesses"),
    );
    assert!(e <= TOL, "D = {D}: {e:e}");
    for (i, p) in rule.points().iter().enumerate() {
        let j = rule
            .points()
            .iter()
            .position(|q| (0..D).all(|k| q[k] == -p[k]))
            .expect("antipodal rule");
        assert_eq!(bins.bins[i], bins.bins[j]);
    }
    // A random network: counts and weights are conserved.
    let random = anisotropic::<D>(1000, 4);
    let network = Network::new(&random).expect("stiffnesses");
    let fabric = network.fabric();
    let bins = network.bins(rule);
    let count: f64 = bins.bins.iter().map(|b| b.count).sum();
    let normal: f64 = bins.bins.iter().map(|b| b.normal).sum();
    assert_eq!(count, 1000.0);
    assert!((normal - fabric.normal.total()).abs() <= TOL * normal);
}

#[test]
fn the_binning_keeps_the_weights_and_is_exact_for_contacts_on_the_rule() {
    binning::<2, 3>(&circle("circle:24").expect("rule"));
    binning::<3, 6>(&sphere("bazant-oh:21").expect("rule"));
}

#[test]
fn a_rule_with_a_negative_weight_cannot_bin() {
    let rule = sphere("lebedev:13").expect("rule");
    assert!(
        rule.min_weight() < 0.0,
        "lebedev:13 (74 points) has a negative weight"
    );
    let a = anisotropic::<3>(50, 1);
    let bins = Network::new(&a).expect("stiffnesses").bins(&rule);
    assert!(
        matches!(from_bins(&bins), Err(NetworkError::NonPositiveWeight { weight, .. }) if weight < 0.0)
    );
}

#[test]
fn given_contact_normals_are_checked_and_used() {
    let a = anisotropic::<3>(10, 2);
    let normals: Vec<Vector<3>> = (0..10)
        .map(|i| Vector::<3>::new(0.0, (i as f64).cos(), (i as f64).sin()))
        .collect();
    let network = Network::new(&a)
        .expect("stiffnesses")
        .with_normals(&normals)
        .expect("unit");
    assert_eq!(network.directions(), DirectionSource::ContactNormals);
    // Every normal ⊥ x: the x-x fabric vanishes.
    assert_eq!(
        network
            .fabric()
            .count
            .moment(2)
            .expect("order 2")
            .get(&[0, 0]),
        Some(0.0)
    );
    let mut bad = normals.clone();
    bad[3] *= 1.001;
    assert!(matches!(
        Network::new(&a).expect("stiffnesses").with_normals(&bad),
        Err(NetworkError::NotUnit { index: 3, .. })
    ));
    assert!(matches!(
        Network::new(&a)
            .expect("stiffnesses")
            .with_normals(&normals[1..]),
        Err(NetworkError::NormalCount {
            given: 9,
            contacts: 10
        })
    ));
    let bare = Assembly::new(
        vec![Contact::<3>::new(Vector::<3>::new(1.0, 0.0, 0.0)).expect("valid")],
        1.0,
    )
    .expect("valid");
    assert!(matches!(
        Network::new(&bare),
        Err(NetworkError::MissingStiffness { index: 0 })
    ));
}

#[test]
fn the_length_summary_has_the_textbook_quantiles() {
    let s = Summary::of(&[4.0, 1.0, 3.0, 2.0, 5.0], 2).expect("values");
    assert_eq!((s.count, s.min, s.max, s.mean), (5, 1.0, 5.0, 3.0));
    assert_eq!(s.std, 2.0_f64.sqrt());
    assert_eq!(s.quantiles, [1.2, 2.0, 3.0, 4.0, 4.8]);
    assert_eq!(s.histogram.edges, vec![1.0, 3.0, 5.0]);
    assert_eq!(s.histogram.counts, vec![2, 3]);
    assert!(matches!(
        Summary::of(&[], 3),
        Err(NetworkError::Empty { .. })
    ));
    let a = anisotropic::<2>(100, 1);
    let lengths = Network::new(&a)
        .expect("stiffnesses")
        .branch_lengths(10)
        .expect("values");
    assert_eq!(lengths.histogram.counts.iter().sum::<usize>(), 100);
}

fn read(csv: &str) -> Result<mohr_core::dem::DemData, mohr_core::dem::DemError> {
    let volume = mohr_core::dem::Volume::Given {
        value: 2.0,
        source: "--volume".into(),
    };
    mohr_core::dem::parse(
        mohr_core::dem::Source::new("normals.csv", csv.as_bytes()),
        None::<mohr_core::dem::Source<&[u8]>>,
        &volume,
    )
}

#[test]
fn the_reader_keeps_contact_normals_and_radii_beside_the_contacts() {
    // The LMP fixture columns; normals printed to 7 digits (length 1 − 3e-8).
    let csv = "id1,id2,r1,r2,lx,ly,lz,fx,fy,fz,kn,kt,nx,ny,nz\n\
               1,2,0.5,1.0,1.5,0,0,1,0,0,10,5,0.6,0.8,0\n\
               2,3,1.0,0.25,0,1.25,0,0,1,0,10,5,0,0.6,0.7999999\n";
    let data = read(csv).expect("valid file");
    assert_eq!(data.directions, DirectionSource::ContactNormals);
    assert_eq!(data.contact_radii, Some(vec![[0.5, 1.0], [1.0, 0.25]]));
    let normals = data.normal_vectors::<3>().expect("3-D normals");
    assert!(data.normal_vectors::<2>().is_none());
    assert!(normals.iter().all(|n| (n.norm() - 1.0).abs() <= 1e-15));
    assert_eq!(normals[0], Vector::<3>::new(0.6, 0.8, 0.0));
    let radii = data.radius_summary(2).expect("radii").expect("values");
    assert_eq!((radii.count, radii.min, radii.max), (4, 0.25, 1.0));
    let mohr_core::dem::DemAssembly::Three(a) = &data.assembly else {
        panic!("3-D file")
    };
    let network = Network::new(a)
        .expect("stiffnesses")
        .with_normals(&normals)
        .expect("unit normals");
    assert_eq!(network.directions(), DirectionSource::ContactNormals);
    // The normals, not the branch directions: F⁽²⁾_xy = (0.6·0.8 + 0)/2.
    let f2 = network.fabric().count.moment(2).expect("order 2").clone();
    assert!((f2.get(&[0, 1]).expect("index") - 0.24).abs() <= 1e-15);
    // Without normal columns: branch directions.
    let plain = read("lx,ly,kn,kt,r1,r2\n1,0,1,1,0.5,0.5\n").expect("valid file");
    assert_eq!(plain.directions, DirectionSource::Branch);
    assert_eq!(
        (plain.normals, plain.contact_radii.map(|r| r.len())),
        (None, Some(1))
    );
}

#[test]
fn the_reader_refuses_a_normal_that_is_not_unit() {
    let err = read("lx,ly,nx,ny\n1,0,1,0\n0,1,0,1.00001\n").expect_err("not unit");
    assert!(
        matches!(err.problem(), mohr_core::dem::Problem::NotUnitNormal { .. }),
        "{err}"
    );
    assert_eq!(err.location().line, Some(3));
    assert_eq!(
        err.location()
            .column
            .as_ref()
            .and_then(|c| c.name.as_deref()),
        Some("nx")
    );
    let err = read("lx,ly,nx,ny,nz\n1,0,1,0,0\n").expect_err("2-D with nz");
    assert!(err.to_string().contains("nz"), "{err}");
}

/// The plastic model built from a calibration has the calibration's tensor:
/// `Model::microplane_directional(moduli, law).elastic_tangent()` is
/// `network::model_voigt(&moduli)` (both eq. 47 with direction-dependent
/// moduli; their summation orders differ). Tolerance: each of the two sums
/// N direction terms bounded by $S = \sum_d D\,w_d(C_N + C_T)$ (the entries of
/// $\mathbf N\otimes\mathbf N$ and $\mathbf T^T\mathbf T$ are at most 1), so each entry is within
/// $(N + 8)\,u\,S$ of the exact one ($u$ the unit roundoff; 8 for the products
/// inside a term); twice that, times 2 for margin, bounds the difference.
fn model_tangent_is_model_voigt<const D: usize, const M: usize>(rule: &Rule<D>)
where
    Dim<D>: MandelDim<M> + MonteCarlo<D>,
{
    let law = mohr_core::plasticity::Law::coulomb(
        1.0,
        0.4,
        30.0,
        mohr_core::plasticity::Flow::Associated,
    )
    .expect("law");
    let assembly = anisotropic::<D>(400, 11);
    let network = Network::new(&assembly).expect("stiffnesses");
    for moduli in [
        from_expansion(&network.fabric(), Order::Four, rule).expect("positive"),
        from_bins(&network.bins(rule)).expect("positive weights"),
    ] {
        let model = mohr_core::plasticity::Model::<D, M>::microplane_directional(
            moduli.iter().copied(),
            law,
        )
        .expect("model");
        let voigt = model_voigt::<D, M>(&moduli);
        let s: f64 = moduli
            .iter()
            .map(|p| D as f64 * p.weight * (p.c_n + p.c_t))
            .sum();
        let tol = 4.0 * (moduli.len() + 8) as f64 * f64::EPSILON * s;
        let err = (model.elastic_tangent() - voigt).amax();
        assert!(
            err <= tol,
            "D = {D}, {}: {err:e} > {tol:e}",
            rule.meta().name
        );
        assert!(voigt.amax() > 0.1 * s, "a non-trivial tensor");
    }
}

#[test]
fn the_directional_model_has_the_calibrated_tensor() {
    model_tangent_is_model_voigt::<3, 6>(&sphere("lebedev:9").expect("rule"));
    model_tangent_is_model_voigt::<2, 3>(&circle("circle:16").expect("rule"));
}

/// The Frobenius norm counts every entry of the full tensor (a symmetric
/// tensor of order 2 in 3-D with all six distinct components x has nine
/// entries x: norm 3|x|) and neither overflows nor underflows; the relative
/// deviator of δ (isotropic) is zero at any scale, that of e₁⊗e₁ is
/// ‖e₁⊗e₁ − δ/3‖/1 = √(2/3).
#[test]
fn the_norm_counts_every_entry_and_survives_any_scale() {
    for x in [1.0, 1e200, -1e-200, 1e-310] {
        let t = SymmetricTensor::<3>::from_components(2, vec![x; 6]).expect("six components");
        let n = t.norm();
        assert!(
            (n - 3.0 * x.abs()).abs() <= 4.0 * f64::EPSILON * 3.0 * x.abs(),
            "{x}: {n}"
        );
    }
    let alphas = multi_indices::<3>(2);
    let delta = |s: f64| {
        SymmetricTensor::<3>::from_components(
            2,
            alphas
                .iter()
                .map(|a| if a.contains(&2) { s } else { 0.0 })
                .collect(),
        )
        .expect("six components")
    };
    for s in [1.0, 1e250, 1e-250] {
        assert!(delta(s).relative_deviator() <= 1e-15, "{s}");
    }
    let e1 = SymmetricTensor::<3>::from_components(
        2,
        alphas
            .iter()
            .map(|a| if a[0] == 2 { 1e-300 } else { 0.0 })
            .collect(),
    )
    .expect("six components");
    assert!((e1.relative_deviator() - (2.0f64 / 3.0).sqrt()).abs() <= 1e-15);
}
