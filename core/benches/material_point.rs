//! One material-point update of the elasto-plastic microplane model, stress
//! only and stress + consistent tangent, for the microplane rules (21, 37,
//! 61 directions) and Lebedev rules up to 5810 points (2905 directions),
//! D = 3; and the rayon batch API on many points. The state updated from is
//! a mixed one (elastic, sliding and open directions) reached by driving the
//! model, so all three branches of the return map are timed.
//!
//! Report per direction: the time of one update divided by the number of
//! directions (criterion's throughput in elements). `stress-portable` times
//! the baseline instruction set ([`Model::portable`]) where the others are
//! dispatched to AVX2 when the CPU has it; the results are the same bits.
//! `stress-checked` times [`Model::try_stress`], the update that refuses
//! non-finite strains and results, against `stress`. The group
//! `update-directional` times the same steps on models whose directions have
//! their own moduli ([`Model::microplane_directional`], moduli varying by a
//! factor of three), against `update`'s one-law models.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use mohr_core::microplane::DirectionalModuli;
use mohr_core::plasticity::{Model, Model3, State3};
use mohr_core::{MandelMatrix, MandelVector, Material};
use std::hint::black_box;

fn model(name: &str) -> Model3 {
    let law = Material::new(30000.0, 0.2, 30.0).law().unwrap();
    let rule = mohr_quadrature::sphere(name).unwrap();
    Model::microplane_on_rule(rule.directions().unwrap(), law).unwrap()
}

/// A committed mixed state and the next strain.
fn state(m: &Model3) -> (State3, MandelVector<6>) {
    let step = MandelVector::<6>::from([-1.0, 0.35, 0.1, 0.3, -0.2, 0.5]) * 1e-4;
    let mut from = m.initial_state();
    let mut to = m.initial_state();
    for k in 1..=10 {
        m.stress(&from, &(step * k as f64), &mut to);
        std::mem::swap(&mut from, &mut to);
    }
    (from, step * 11.0)
}

const RULES: [&str; 7] = [
    "bazant-oh:21",
    "bazant-oh:37",
    "icosahedral:61",
    "lebedev:17",
    "lebedev:41",
    "lebedev:89",
    "lebedev:131",
];

fn update(c: &mut Criterion) {
    let mut g = c.benchmark_group("update");
    for name in RULES {
        let m = model(name);
        let (from, eps) = state(&m);
        let (el, sl, op) = {
            let mut to = m.initial_state();
            m.stress(&from, &eps, &mut to);
            let (s, o) = to.fractions();
            (1.0 - s - o, s, o)
        };
        eprintln!(
            "{name}: {} directions, elastic {el:.2}, sliding {sl:.2}, open {op:.2}",
            m.len()
        );
        g.throughput(Throughput::Elements(m.len() as u64));
        let mut to = m.initial_state();
        g.bench_with_input(BenchmarkId::new("stress", name), &eps, |b, e| {
            b.iter(|| black_box(m.stress(&from, black_box(e), &mut to)))
        });
        if ["bazant-oh:21", "icosahedral:61", "lebedev:131"].contains(&name) {
            // The checked update: the same step plus the finiteness checks of
            // the strain, the stress and the new state.
            g.bench_with_input(BenchmarkId::new("stress-checked", name), &eps, |b, e| {
                b.iter(|| black_box(m.try_stress(&from, black_box(e), &mut to)))
            });
            let p = m.clone().portable();
            g.bench_with_input(BenchmarkId::new("stress-portable", name), &eps, |b, e| {
                b.iter(|| black_box(p.stress(&from, black_box(e), &mut to)))
            });
        }
        let mut c6 = MandelMatrix::<6>::zeros();
        g.bench_with_input(BenchmarkId::new("stress+tangent", name), &eps, |b, e| {
            b.iter(|| black_box(m.stress_tangent(&from, black_box(e), &mut to, &mut c6)))
        });
    }
    g.finish();
}

fn batch(c: &mut Criterion) {
    let points = 512;
    let m = model("icosahedral:61");
    let (s0, e0) = state(&m);
    let from = vec![s0; points];
    let eps: Vec<_> = (0..points).map(|i| e0 * (1.0 + 1e-3 * i as f64)).collect();
    let mut to = vec![m.initial_state(); points];
    let mut stress = vec![MandelVector::<6>::zeros(); points];
    let mut tangent = vec![MandelMatrix::<6>::zeros(); points];
    let mut g = c.benchmark_group("batch-512-points-61-directions");
    g.throughput(Throughput::Elements((points * m.len()) as u64));
    g.bench_function("serial", |b| {
        b.iter(|| {
            for i in 0..points {
                stress[i] = m.stress_tangent(&from[i], &eps[i], &mut to[i], &mut tangent[i]);
            }
        })
    });
    g.bench_function(
        format!("rayon-{}-threads", rayon::current_num_threads()),
        |b| b.iter(|| m.stress_tangent_batch(&from, &eps, &mut to, &mut stress, &mut tangent)),
    );
    g.finish();
}

/// The model of `name` with direction-dependent moduli around the law's.
fn directional_model(name: &str) -> Model3 {
    let law = Material::new(30000.0, 0.2, 30.0).law().unwrap();
    let rule = mohr_quadrature::sphere(name).unwrap();
    let points = rule
        .directions()
        .unwrap()
        .iter()
        .map(|(n, w)| DirectionalModuli {
            normal: *n,
            weight: w,
            c_n: law.k_n() * (0.5 + n[0] * n[0]),
            c_t: law.k_t() * (1.2 - 0.7 * n[1] * n[1]),
        });
    Model::microplane_directional(points, law).unwrap()
}

fn directional(c: &mut Criterion) {
    let mut g = c.benchmark_group("update-directional");
    for name in ["bazant-oh:21", "icosahedral:61", "lebedev:131"] {
        let m = directional_model(name);
        let (from, eps) = state(&m);
        g.throughput(Throughput::Elements(m.len() as u64));
        let mut to = m.initial_state();
        g.bench_with_input(BenchmarkId::new("stress", name), &eps, |b, e| {
            b.iter(|| black_box(m.stress(&from, black_box(e), &mut to)))
        });
        let mut c6 = MandelMatrix::<6>::zeros();
        g.bench_with_input(BenchmarkId::new("stress+tangent", name), &eps, |b, e| {
            b.iter(|| black_box(m.stress_tangent(&from, black_box(e), &mut to, &mut c6)))
        });
    }
    g.finish();
}

criterion_group!(benches, update, batch, directional);
criterion_main!(benches);
