//! A UMAT call against the native update it wraps, in one run: the stress
//! and algorithmic tangent of one step of bazant-oh:21 (21 directions) from
//! a committed mixed state (elastic, sliding and open directions), through
//! the exported `umat_` (the shared library loaded with `libloading`, called
//! as the tests call it) and through `Model::try_stress_tangent`.
//!
//! Each UMAT iteration first restores STATEV to the committed state (105
//! values; a solver hands the UMAT the committed state each time too), so
//! that every call takes the same step; the native update reads the
//! committed state and writes another, and needs no restoring.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use mohr_core::tensor::notation::Notation;

#[path = "../tests/umat/common.rs"]
#[allow(dead_code)] // the test helpers the bench does not use
mod common;
#[path = "../tests/umat/step.rs"]
mod step;
use common::{Umat, umat};
use std::hint::black_box;
use step::Step;

fn bench(c: &mut Criterion) {
    let Step {
        model,
        from,
        mut to,
        mut tangent,
        eps,
        committed,
        mut io,
    } = Step::new();
    let (sliding, open) = {
        model
            .try_stress_tangent(&from, &eps, &mut to, &mut tangent)
            .unwrap();
        to.fractions()
    };
    assert!(
        sliding > 0.0 && open > 0.0,
        "a mixed step: {sliding} {open}"
    );
    let lib = umat();
    let linked = Umat::linked();
    let mut io_linked = io.clone();
    let io_batched = io.clone();
    let mut umat = || {
        io.statev.copy_from_slice(&committed);
        lib.call(&mut io);
        (io.stress, io.ddsdde[0], io.pnewdt)
    };
    let mut umat_linked = || {
        io_linked.statev.copy_from_slice(&committed);
        linked.call(&mut io_linked);
        (io_linked.stress, io_linked.ddsdde[0], io_linked.pnewdt)
    };
    let (stress, _, pnewdt) = umat();
    assert_eq!(pnewdt, 1.0);
    // The same step, the same stress.
    let native = model
        .try_stress_tangent(&from, &eps, &mut to, &mut tangent)
        .unwrap();
    assert_eq!(Notation::Abaqus.stress_from_mandel::<3, 6>(&native), stress);
    let mut group = c.benchmark_group("bazant-oh:21-tangent");
    // Alternated in one run, A/B/A/B (the machine's timings drift by ±10 %).
    for round in 1..=2 {
        group.bench_function(format!("native-{round}"), |b| {
            b.iter(|| {
                let s = model
                    .try_stress_tangent(&from, black_box(&eps), &mut to, &mut tangent)
                    .unwrap();
                black_box(s[0] + tangent[(0, 0)])
            })
        });
        group.bench_function(format!("umat-{round}"), |b| b.iter(&mut umat));
        group.bench_function(format!("umat-linked-{round}"), |b| b.iter(&mut umat_linked));
        // The call alone: STATEV restored in the untimed setup of each batch
        // (as a solver copies the committed state long before the call), and
        // the native update from a fresh copy of the committed state likewise.
        group.bench_function(format!("native-batched-{round}"), |b| {
            b.iter_batched_ref(
                || from.clone(),
                |f| {
                    let s = model
                        .try_stress_tangent(f, black_box(&eps), &mut to, &mut tangent)
                        .unwrap();
                    black_box(s[0] + tangent[(0, 0)])
                },
                BatchSize::SmallInput,
            )
        });
        group.bench_function(format!("umat-batched-{round}"), |b| {
            b.iter_batched_ref(
                || {
                    let mut x = io_batched.clone();
                    x.statev.copy_from_slice(&committed);
                    x
                },
                |x| {
                    lib.call(x);
                    (x.stress[0], x.ddsdde[0], x.pnewdt)
                },
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
