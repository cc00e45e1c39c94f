//! Table 2 derived, at exact and at rounding states, and with a missing mapping factor.

use mohr_core::plasticity::Flow;
use num_rational::BigRational;

use super::check::check;
use super::state::{frames, state};
use super::*;
use crate::symbolic::{Monomial, Symbol};
use crate::test_util::r;

fn factor(c: BigRational, m: &[(Symbol, i32)]) -> Factor {
    (c, Monomial::new(m.iter().copied()))
}

#[test]
fn the_factors_are_derived_and_reduce_to_one_model() {
    for dim in [2, 3] {
        let t = Table2::derive(dim).unwrap();
        let d = r(dim as i64, 1);
        let a = factor(
            &d / r(4, 1),
            &[(Symbol::V, 1), (Symbol::N, -1), (Symbol::R, -2)],
        );
        assert_eq!(t.mapping, a);
        assert_eq!(
            *t.factor(Row::Kinematics),
            factor(r(2, 1), &[(Symbol::R, 1)])
        );
        // f = k Δl^el = D/2 · V/(N r) · t_σ.
        let law = factor(
            &d / r(2, 1),
            &[(Symbol::V, 1), (Symbol::N, -1), (Symbol::R, -1)],
        );
        assert_eq!(*t.factor(Row::Law), law);
        assert_eq!(*t.factor(Row::Yield), law);
        assert_eq!(*t.factor(Row::Normals), unit());
        assert_eq!(t.h, a);
        assert_eq!(*t.factor(Row::Multiplier), t.gamma_from_flow);
        assert_eq!(*t.factor(Row::Stress), unit());
        assert_eq!(*t.factor(Row::Tangent), unit());
        assert!(t.equivalent, "D = {dim}");
    }
    assert!(Table2::derive(1).is_err());
}

#[test]
fn every_row_holds_exactly_at_rational_norms_and_to_rounding_otherwise() {
    for dim in [2, 3] {
        for flow in [Flow::Associated, Flow::NonAssociated] {
            let exact = StateCheck::exact(dim, flow).unwrap();
            assert_eq!(exact.rows.len(), Row::ALL.len());
            for (row, x) in &exact.rows {
                assert_eq!(*x, 0.0, "D = {dim}, {flow:?}, {row:?}");
            }
            assert_eq!((exact.h, exact.derived_rate), (0.0, 0.0));
            let rounding = StateCheck::rounding(dim, flow).unwrap();
            assert!(
                rounding.worst() <= ROUNDING_TOLERANCE,
                "D = {dim}, {flow:?}: {rounding:?}"
            );
            assert!(rounding.derived_rate <= ROUNDING_TOLERANCE, "{rounding:?}");
            // The rows that go through a square root are not exact in f64 here.
            assert!(rounding.rows.iter().any(|(_, x)| *x > 0.0), "{rounding:?}");
        }
    }
}

#[test]
fn the_printed_factor_order_misses_the_rate_under_non_associated_flow() {
    for dim in [2, 3] {
        assert_eq!(
            StateCheck::exact(dim, Flow::Associated)
                .unwrap()
                .printed_rate,
            0.0
        );
        let non = StateCheck::exact(dim, Flow::NonAssociated).unwrap();
        assert!(non.printed_rate > 1e-3, "D = {dim}: {non:?}");
    }
}

#[test]
fn a_missing_mapping_factor_fails_every_scaled_row() {
    let mut t = Table2::derive(3).unwrap();
    t.mapping = unit();
    let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    let frames = frames::<BigRational>(3, &[r(0, 1), r(1, 2), r(-2, 3), r(3, 1)]);
    let s = state(3, Flow::NonAssociated, r(3, 4), frames, [r(3, 5), r(4, 5)]);
    let bad = check(&t, &s).unwrap();
    // γ̇ = ‖l‖ ν k ε̇ / (ν k μ) does not see the scale of k; h, the forces and
    // everything built on them do.
    for (row, x) in &bad.rows {
        let scaled = matches!(row, Row::Law | Row::Yield | Row::Stress | Row::Tangent);
        assert_eq!(*x > 0.0, scaled, "{row:?}: {x}");
    }
    assert!(bad.h > 0.0);
}

#[test]
fn rational_roots_are_exact_or_refused() {
    assert_eq!(r(9, 16).root(), Some(r(3, 4)));
    assert_eq!(r(2, 1).root(), None);
    assert_eq!(r(-1, 4).root(), None);
    assert_eq!((-1.0f64).root(), None);
}
