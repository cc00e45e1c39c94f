//! The report section on the LAMMPS packings (issue 11): its numbers are
//! finite, and the calibrated model's Voigt tensor equals the network's
//! (eq. 16) to 1e-12 wherever the expansion order is at least 4 and the
//! rule's degree at least K + 4 — computed here, not read back from the text.

use mohr::core::network::{Order, required_degree};
use mohr::report::anisotropic::equivalence::{self, EXACT};
use mohr::report::anisotropic::{self, TITLE};
use mohr_core::network::Calibration;

#[test]
fn equivalence_is_exact_where_the_degree_suffices() {
    let packings = anisotropic::packings().expect("the fixtures parse");
    let rows = equivalence::rows(&packings).expect("the table computes");
    let mut exact = Vec::new();
    for r in &rows {
        let must = match (r.calibration, r.degree) {
            (Calibration::Expansion(o), Some(d)) => o != Order::Two && d >= required_degree(o),
            _ => false,
        };
        assert_eq!(r.exact(), must, "{r:?}");
        match &r.relative {
            Ok(x) => {
                assert!(x.is_finite() && *x >= 0.0, "{r:?}");
                if must {
                    assert!(*x <= EXACT, "identity broken: {r:?}");
                    exact.push((r.fixture, r.calibration));
                }
            }
            Err(e) => assert!(!must, "a refusal where the identity holds: {e} ({r:?})"),
        }
    }
    // Every fixture has exact cells for both K = 4 and K = 6.
    for p in &packings {
        for o in [Order::Four, Order::Six] {
            assert!(
                exact.contains(&(p.stem, Calibration::Expansion(o))),
                "{}: no rule of degree ≥ {} in the table",
                p.stem,
                required_degree(o)
            );
        }
    }
}

#[test]
fn section_numbers_are_finite_and_its_figures_exist() {
    let (section, figures) = anisotropic::section().expect("the section builds");
    assert_eq!(section.title, TITLE);
    let bad: Vec<&str> = section
        .body
        .split(|c: char| !(c.is_alphanumeric() || c == '.'))
        .filter(|t| matches!(t.to_ascii_lowercase().as_str(), "nan" | "inf" | "infinity"))
        .collect();
    assert!(bad.is_empty(), "non-finite numbers in the section: {bad:?}");
    for f in &figures {
        assert!(
            section.body.contains(&format!("]({})", f.name)),
            "{} is not referenced",
            f.name
        );
        assert!(f.svg.starts_with("<svg"), "{} is not an SVG", f.name);
    }
}
