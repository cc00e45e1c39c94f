//! The contact distribution of 10⁶ contacts (issue 11, Speed: ≤ 1 s on one
//! core): the weighted fabric tensors of order 0–6 in one pass, and the whole
//! calibration (fabric, order-4 and order-6 expansions at a rule's points,
//! the model's Voigt tensor), plus the Voronoi binning.
//! Run: `cargo bench -p mohr-core --bench network -- --warm-up-time 1 --measurement-time 5`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use mohr_core::granular::{Assembly, ContactStiffness, Radii, RandomIsotropic};
use mohr_core::network::{Network, Order, from_bins, from_expansion, model_voigt};
use mohr_quadrature::sphere;
use std::hint::black_box;

fn assembly(n: usize) -> Assembly<3> {
    RandomIsotropic {
        contacts: n,
        radii: Radii::Uniform { min: 0.5, max: 1.5 },
        stiffness: ContactStiffness { k_n: 1.0, k_t: 0.4 },
        volume: n as f64,
        seed: 1,
    }
    .generate::<3>()
    .expect("valid spec")
}

fn network(c: &mut Criterion) {
    let mut group = c.benchmark_group("network");
    group.sample_size(10);
    let n = 1_000_000;
    let a = assembly(n);
    let rule = sphere("lebedev:17").expect("built-in rule");
    group.throughput(Throughput::Elements(n as u64));
    group.bench_with_input(BenchmarkId::new("fabric", n), &a, |b, a| {
        b.iter(|| Network::new(black_box(a)).expect("stiffnesses").fabric());
    });
    for order in [Order::Four, Order::Six] {
        let id = BenchmarkId::new(format!("calibrate/order{}/lebedev:17", order.degree()), n);
        group.bench_with_input(id, &a, |b, a| {
            b.iter(|| {
                let fabric = Network::new(black_box(a)).expect("stiffnesses").fabric();
                let moduli = from_expansion(&fabric, order, &rule).expect("isotropic: positive");
                model_voigt::<3, 6>(&moduli)
            });
        });
    }
    let bazant = sphere("bazant-oh:21").expect("built-in rule");
    group.bench_with_input(
        BenchmarkId::new("calibrate/bins/bazant-oh:21", n),
        &a,
        |b, a| {
            b.iter(|| {
                let bins = Network::new(black_box(a))
                    .expect("stiffnesses")
                    .bins(&bazant);
                model_voigt::<3, 6>(&from_bins(&bins).expect("positive weights"))
            });
        },
    );
    group.finish();
}

criterion_group!(benches, network);
criterion_main!(benches);
