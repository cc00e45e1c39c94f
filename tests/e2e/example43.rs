//! The paper's statements on its §4.3 example (Figs. 10–11), checked on the
//! run: which hold for sliding γ alone, which only once the opening g of
//! planes in tension is counted, and the reason (the named directions are
//! principal tension directions, where the tangential strain vanishes).

use mohr::core::driver::{Measure, angle_to_axis};
use mohr::verify::example43::{ANGLE_TOLERANCE, Example43, FINE_RULE, LOAD_AXIS, POISSON, Problem};
use std::sync::OnceLock;

fn example() -> &'static Example43 {
    static EX: OnceLock<Example43> = OnceLock::new();
    EX.get_or_init(|| Example43::run().expect("the §4.3 example runs"))
}

#[test]
fn uniaxial_compression_opening_peaks_perpendicular_to_the_load_sliding_does_not() {
    let ex = example();
    let opening = ex.verdict(Problem::UniaxialCompression, Measure::Opening);
    assert!(opening.location_holds, "{opening:?}");
    for a in opening.peak_angles {
        // e2 is a point of the rule: the peak is exactly perpendicular.
        assert!((a - 90.0).abs() < 1e-9, "{opening:?}");
    }
    let sliding = ex.verdict(Problem::UniaxialCompression, Measure::Sliding);
    assert!(!sliding.location_holds, "{sliding:?}");
    for a in sliding.peak_angles {
        // Sliding peaks on planes inclined to the load, outside the friction cone
        // (φ = 30°) and away from the tensile principal direction.
        assert!(a > 30.0 && a < 90.0 - ANGLE_TOLERANCE, "{sliding:?}");
    }
    let both = ex.verdict(Problem::UniaxialCompression, Measure::Both);
    assert!(!both.location_holds, "{both:?}");
}

#[test]
fn simple_shear_opening_peaks_at_45_degrees_sliding_on_the_shear_planes() {
    let ex = example();
    let opening = ex.verdict(Problem::SimpleShear, Measure::Opening);
    assert!(opening.location_holds, "{opening:?}");
    for a in opening.peak_angles {
        assert!((a - 45.0).abs() < 1e-9, "{opening:?}");
    }
    let sliding = ex.verdict(Problem::SimpleShear, Measure::Sliding);
    assert!(!sliding.location_holds, "{sliding:?}");
    for a in sliding.peak_angles {
        // Normals along x1 or x2: the planes on which the shear acts.
        assert!(a.min(90.0 - a) < 1e-9, "{sliding:?}");
    }
    let both = ex.verdict(Problem::SimpleShear, Measure::Both);
    assert!(!both.location_holds, "{both:?}");
}

#[test]
fn growth_with_poisson_holds_in_compression_for_every_measure_not_in_shear() {
    let ex = example();
    for m in Measure::ALL {
        let v = ex.verdict(Problem::UniaxialCompression, m);
        assert!(v.growth_holds, "{v:?}");
    }
    // Strain-controlled shear: sliding shrinks with ν (C_N/C_T grows, friction holds more),
    // the opening is fixed by the strain (g = ε_N on every plane in tension).
    let s = ex.verdict(Problem::SimpleShear, Measure::Sliding);
    assert!(
        !s.growth_holds && s.means[0] > s.means[1] && s.means[1] > s.means[2],
        "{s:?}"
    );
    let o = ex.verdict(Problem::SimpleShear, Measure::Opening);
    assert!(!o.growth_holds, "{o:?}");
    for k in 1..3 {
        // Same strain on every plane for every ν: equal up to rounding of the sums.
        assert!(
            (o.means[k] - o.means[0]).abs() <= 1e-12 * o.means[0],
            "{o:?}"
        );
    }
    let b = ex.verdict(Problem::SimpleShear, Measure::Both);
    assert!(!b.growth_holds, "{b:?}");
}

#[test]
fn the_named_directions_carry_no_tangential_strain_so_they_cannot_slide() {
    let ex = example();
    let s = std::f64::consts::FRAC_1_SQRT_2;
    for c in &ex.cases {
        let n = match c.problem {
            Problem::UniaxialCompression => [0.0, 1.0, 0.0],
            Problem::SimpleShear => [s, s, 0.0],
        };
        let (e_n, e_t) = c.history.strain_split(&n);
        let i = c
            .distribution
            .find(&n)
            .expect("the direction is a rule point");
        let strain = c.history.final_strain();
        let scale = strain.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        // Tension, no tangential strain, hence no sliding and an opening of ε_N.
        assert!(
            e_n > 0.0 && e_t <= 1e-14 * scale,
            "{:?} ν={}: {e_n} {e_t}",
            c.problem,
            c.nu
        );
        assert!(c.distribution.gamma[i] <= 1e-14 * scale, "{:?}", c.problem);
        assert!(
            (c.distribution.opening[i] - e_n).abs() <= 1e-12 * e_n,
            "{:?}: g = {} vs ε_N = {e_n}",
            c.problem,
            c.distribution.opening[i]
        );
        assert!(
            (angle_to_axis(&n, &LOAD_AXIS)
                - if c.problem == Problem::SimpleShear {
                    45.0
                } else {
                    90.0
                })
            .abs()
                < 1e-9
        );
    }
}

#[test]
fn with_zero_yield_stress_the_response_is_proportional() {
    // Y = 0: the model is positively homogeneous of degree one, so the stress of
    // step k is k/n of the final one, to rounding.
    for c in &example().cases {
        let recs = &c.history.records;
        let last = recs.last().expect("steps").stress;
        let n = recs.len() as f64;
        for (k, r) in recs.iter().enumerate() {
            let d = (r.stress - last * ((k + 1) as f64 / n)).norm();
            assert!(
                d <= 1e-12 * last.norm(),
                "{:?} ν={} step {k}: {d}",
                c.problem,
                c.nu
            );
        }
    }
    assert_eq!(example().cases.len(), 2 * POISSON.len());
}

#[test]
fn the_verdicts_are_the_same_on_a_five_times_finer_rule() {
    let fine = Example43::run_on(FINE_RULE).expect("the fine rule runs");
    for problem in Problem::ALL {
        for m in Measure::ALL {
            let (a, b) = (example().verdict(problem, m), fine.verdict(problem, m));
            assert_eq!(
                (a.location_holds, a.growth_holds),
                (b.location_holds, b.growth_holds),
                "{problem:?} {m:?}: {a:?} vs {b:?}"
            );
        }
    }
}
