//! The tensor kernels in D = 3, Mandel fast path against the full-index
//! reference: N:ε, T:ε, C:ε and the assembly of N⊗N.

use criterion::{Criterion, criterion_group, criterion_main};
use mohr_core::tensor::mandel::{self, Projections};
use mohr_core::tensor::projection::{normal, normal_normal, tangential};
use mohr_core::tensor::tensor2::{ddot, symmetric_from};
use mohr_core::{Isotropic, Vector};
use std::hint::black_box;

fn kernels(c: &mut Criterion) {
    let n = Vector::<3>::new(0.48, 0.6, 0.64);
    let e = symmetric_from([
        [1e-3, 2e-4, -3e-4],
        [2e-4, -5e-4, 1e-4],
        [-3e-4, 1e-4, 2e-4],
    ]);
    let em = mandel::from_tensor2::<3, 6>(&e);
    let p = Projections::<3, 6>::new(&n);
    let (nn_full, t_full) = (normal(&n), tangential(&n));
    let iso = Isotropic::from_young_poisson(30_000.0, 0.2).expect("valid constants");
    let (c_full, c_m) = (iso.tensor::<3>(), iso.mandel::<3, 6>());

    let mut g = c.benchmark_group("N:e");
    g.bench_function("mandel", |b| {
        b.iter(|| black_box(&p.normal).dot(black_box(&em)))
    });
    g.bench_function("full", |b| {
        b.iter(|| ddot(black_box(&nn_full), black_box(&e)))
    });
    g.finish();

    let mut g = c.benchmark_group("T:e");
    g.bench_function("mandel", |b| {
        b.iter(|| black_box(&p.tangential) * black_box(&em))
    });
    g.bench_function("full", |b| {
        b.iter(|| black_box(&t_full).ddot(black_box(&e)))
    });
    g.finish();

    let mut g = c.benchmark_group("C:e");
    g.bench_function("mandel", |b| b.iter(|| black_box(&c_m) * black_box(&em)));
    g.bench_function("full", |b| {
        b.iter(|| black_box(&c_full).ddot2(black_box(&e)))
    });
    g.finish();

    let mut g = c.benchmark_group("NxN assembly");
    g.bench_function("mandel", |b| {
        b.iter(|| Projections::<3, 6>::new(black_box(&n)).normal_normal())
    });
    g.bench_function("full", |b| b.iter(|| normal_normal(black_box(&n))));
    g.finish();
}

criterion_group!(benches, kernels);
criterion_main!(benches);
