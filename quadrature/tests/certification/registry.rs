//! Lookup by name and by degree, typed errors, and the registry table.

use std::borrow::Cow;

use mohr_quadrature::{
    QuadratureError, RuleInfo, circle, circle_by_degree, circle_table, sphere, sphere_by_degree,
    sphere_rules, sphere_table,
};

#[test]
fn built_in_rules_are_served_borrowed_and_once() {
    let a = sphere("lebedev:17").expect("built-in");
    let b = sphere("lebedev:17").expect("built-in");
    let (Cow::Borrowed(a), Cow::Borrowed(b)) = (a, b) else {
        panic!("built-ins must be borrowed")
    };
    assert!(std::ptr::eq(a, b));
    assert_eq!(a.len(), 110);
    assert_eq!(a.meta().degree, Some(17));
    let d = sphere("lebedev:17:directions").expect("antipodal");
    assert!(matches!(d, Cow::Borrowed(_)) && d.len() == 55);
    assert!(std::ptr::eq(d.as_ref(), a.directions().expect("antipodal")));
    assert!(matches!(circle("circle:64"), Ok(Cow::Borrowed(_))));
    assert!(matches!(circle("circle:65"), Ok(Cow::Owned(_))));
}

#[test]
fn every_listed_name_looks_up_its_own_rule() {
    for rule in sphere_rules() {
        let found = sphere(&rule.meta().name).expect("listed names resolve");
        assert!(std::ptr::eq(found.as_ref(), rule), "{}", rule.meta().name);
    }
    for name in [
        "fibonacci:500",
        "montecarlo:1000:seed=7",
        "montecarlo:1000:seed=7:antithetic",
    ] {
        assert_eq!(sphere(name).expect("valid").meta().name, name);
    }
    assert_eq!(sphere("montecarlo:1000:seed=7").expect("valid").len(), 1000);
    assert_eq!(circle("circle:64:directions").expect("even N").len(), 32);
    let rotated = sphere("lebedev:131:rotated=9:directions").expect("valid");
    assert_eq!((rotated.len(), rotated.meta().degree), (2905, Some(131)));
}

#[test]
fn lookup_by_degree_picks_the_fewest_positive_points() {
    // Degree 13 is the 74-point rule with negative weights: skipped for 86 points.
    assert_eq!(
        sphere_by_degree(13).expect("in range").meta().name,
        "lebedev:15"
    );
    assert_eq!(
        sphere_by_degree(25).expect("in range").meta().name,
        "lebedev:29"
    );
    assert_eq!(sphere_by_degree(3).expect("in range").len(), 6);
    for p in 0..=131 {
        let rule = sphere_by_degree(p).expect("in range");
        assert!(
            rule.is_positive() && rule.meta().degree >= Some(p),
            "p = {p}: {}",
            rule.meta().name
        );
        let fewer = sphere_rules()
            .iter()
            .filter(|r| r.is_positive() && r.meta().degree >= Some(p))
            .all(|r| r.len() >= rule.len());
        assert!(fewer, "p = {p}");
    }
    assert_eq!(
        sphere_by_degree(132).map(|r| r.len()),
        Err(QuadratureError::DegreeTooHigh {
            degree: 132,
            sphere: 2,
            max: 131
        })
    );
    assert_eq!(circle_by_degree(9).expect("in range").len(), 10);
}

#[test]
fn bad_names_give_typed_errors_that_say_what_to_do() {
    let unknown = sphere("lebedv:17").expect_err("typo");
    let QuadratureError::UnknownFamily {
        ref valid,
        ref family,
        sphere: 2,
        example,
        ..
    } = unknown
    else {
        panic!("{unknown:?}")
    };
    assert_eq!((family.as_str(), example), ("lebedv", "lebedev:17"));
    for family in ["lebedev", "fibonacci", "montecarlo"] {
        assert!(valid.contains(family), "{valid}");
    }
    assert!(unknown.to_string().contains(example), "{unknown}");
    let err = sphere("lebedev:18").expect_err("no such degree");
    assert!(
        matches!(&err, QuadratureError::BadName { name, reason, .. }
            if name == "lebedev:18" && reason.contains("lebedev:17") && reason.contains("lebedev:131")),
        "{err:?}"
    );
    for bad in [
        "fibonacci:0",
        "fibonacci:x",
        "montecarlo",
        "montecarlo:10:seed=-1",
        "montecarlo:10:sed=1",
        "fibonacci:20000000",
        // Odd N cannot be antipodal; a modifier given twice is ambiguous.
        "montecarlo:5:antithetic",
        "montecarlo:10:seed=1:seed=2",
        "montecarlo:10:antithetic:seed=3:antithetic",
    ] {
        let err = sphere(bad).expect_err(bad);
        assert!(
            matches!(err, QuadratureError::BadName { .. }),
            "{bad}: {err:?}"
        );
    }
    assert!(matches!(
        circle("lebedev:17"),
        Err(QuadratureError::UnknownFamily { .. })
    ));
    assert!(matches!(
        sphere("fibonacci:9:directions"),
        Err(QuadratureError::NotAntipodal { .. })
    ));
    assert!(matches!(
        sphere("lebedev:17:rotated=x"),
        Err(QuadratureError::BadName { .. })
    ));
}

fn table(rows: &[RuleInfo]) -> String {
    let mut s = String::from(
        "name                        | family       | points | directions | degree | positive | min weight\n",
    );
    for r in rows {
        let dirs = r.directions.map_or("-".to_owned(), |d| d.to_string());
        let degree = r.degree.map_or("-".to_owned(), |d| d.to_string());
        s += &format!(
            "{:<27} | {:<12} | {:>6} | {:>10} | {:>6} | {:>8} | {:>11.4e}\n",
            r.name, r.family, r.points, dirs, degree, r.positive, r.min_weight
        );
    }
    s
}

#[test]
fn registry_table_snapshot() {
    insta::assert_snapshot!("sphere_registry", table(&sphere_table()));
    insta::assert_snapshot!("circle_registry", table(&circle_table()));
}
