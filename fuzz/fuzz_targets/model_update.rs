//! The material update (`Model::stress`, `Model::stress_tangent`) on the
//! `bazant-oh:21` microplanes, fed two steps of arbitrary strains (48 bytes
//! each, any bit pattern: finite, huge, subnormal, ±inf, NaN): never panics;
//! for finite strains of magnitude ≤ 1e3 the stresses, the tangent and the
//! state's fractions are finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mohr_core::Material;
use mohr_core::plasticity::{Model3, State};
use mohr_core::tensor::mandel::{MandelMatrix, MandelVector};
use std::sync::OnceLock;

fn model() -> &'static Model3 {
    static MODEL: OnceLock<Model3> = OnceLock::new();
    MODEL.get_or_init(|| {
        let rule = mohr_quadrature::sphere("bazant-oh:21").expect("a registry rule");
        let law = Material::new(30000.0, 0.2, 30.0)
            .with_yield(1.0)
            .law()
            .expect("the §4.3 material");
        Model3::microplane_on_rule(&rule, law).expect("a valid model")
    })
}

fuzz_target!(|data: &[u8]| {
    let model = model();
    let mut from = model.initial_state();
    let mut to = State::new(model.len());
    let mut tangent = MandelMatrix::<6>::zeros();
    let mut ordinary = true;
    for step in data.chunks_exact(48).take(2) {
        let eps: [f64; 6] = std::array::from_fn(|i| {
            f64::from_le_bytes(step[8 * i..8 * i + 8].try_into().expect("8 bytes"))
        });
        ordinary &= eps.iter().all(|x| x.is_finite() && x.abs() <= 1e3);
        let eps = MandelVector::<6>::from(eps);
        let s = model.stress(&from, &eps, &mut to);
        let st = model.stress_tangent(&from, &eps, &mut to, &mut tangent);
        if ordinary {
            assert!(s.iter().all(|x| x.is_finite()), "σ = {s:?} at ε = {eps:?}");
            assert!(st.iter().all(|x| x.is_finite()));
            assert!(tangent.iter().all(|x| x.is_finite()));
            assert!(to.fractions().0.is_finite());
        }
        std::mem::swap(&mut from, &mut to);
    }
});
