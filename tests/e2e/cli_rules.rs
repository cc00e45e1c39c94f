//! End-to-end tests of `mohr rules`: the registry listing, a rule's points
//! and weights in CSV and JSON, the degree check, and one-line errors.

use crate::common::mohr;

use std::process::Output;

fn stdout(o: &Output) -> String {
    assert!(
        o.status.success(),
        "mohr failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn list_shows_every_family_with_its_metadata() {
    let text = stdout(&mohr(&["rules", "list"]));
    for column in [
        "name",
        "directions",
        "points",
        "degree",
        "min weight",
        "positive",
    ] {
        assert!(text.contains(column), "no column `{column}`:\n{text}");
    }
    let row = |name: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no row {name}:\n{text}"))
            .split_whitespace()
            .collect::<Vec<_>>()
    };
    // name, directions, points, degree, min weight, positive
    assert_eq!(row("bazant-oh:37")[..4], ["bazant-oh:37", "37", "74", "11"]);
    assert_eq!(row("lebedev:131")[2..4], ["5810", "131"]);
    assert_eq!(
        row("lebedev:13")[5],
        "no",
        "74-point Lebedev has a negative weight"
    );
    assert_eq!(row("circle:64")[1..4], ["32", "64", "63"]);
}

/// Parses CSV output: the header and the rows as numbers.
fn csv(text: &str) -> (String, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().expect("header").to_string();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or_else(|_| panic!("not a number: {x}")))
                .collect()
        })
        .collect();
    (header, rows)
}

/// The weights, printed at full precision (they parse back bit for bit), sum
/// to one within the certified $10^{-15}$ plus the $(N-1)\varepsilon$ of a
/// plain sum of $N$ positive weights.
fn mass_tolerance(n: usize) -> f64 {
    1e-15 + n as f64 * f64::EPSILON
}

#[test]
fn show_csv_has_one_unit_point_per_row_and_weights_summing_to_one() {
    for (name, header, points) in [
        ("lebedev:17", "x,y,z,w", 110),
        ("bazant-oh:21", "x,y,z,w", 42),
        ("circle:64", "x,y,w", 64),
    ] {
        let (h, rows) = csv(&stdout(&mohr(&["rules", "show", name])));
        assert_eq!(h, header, "{name}");
        assert_eq!(rows.len(), points, "{name}");
        let columns = header.split(',').count();
        let mut sum = 0.0;
        for row in &rows {
            assert_eq!(row.len(), columns, "{name}: {row:?}");
            let (n, w) = row.split_at(columns - 1);
            let norm = n.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm - 1.0).abs() < 1e-15, "{name}: |n| = {norm}");
            sum += w[0];
        }
        assert!(
            (sum - 1.0).abs() <= mass_tolerance(rows.len()),
            "{name}: Σw = {sum}"
        );
    }
}

#[test]
fn show_prints_the_stored_values_bit_for_bit() {
    let (_, rows) = csv(&stdout(&mohr(&["rules", "show", "icosahedral:21"])));
    let weights: Vec<f64> = rows.iter().map(|r| r[3]).collect();
    assert!(weights.contains(&(5.0 / 252.0)) && weights.contains(&(8.0 / 315.0)));
}

#[test]
fn show_json_lists_columns_and_points() {
    let o = mohr(&["rules", "show", "bazant-oh:28", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["name"], "bazant-oh:28");
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["degree"], 11);
    assert_eq!(v["columns"], serde_json::json!(["x", "y", "z", "w"]));
    let points = v["points"].as_array().expect("points");
    assert_eq!(points.len(), 56);
    let sum: f64 = points.iter().filter_map(|p| p[3].as_f64()).sum();
    assert!(
        (sum - 1.0).abs() <= mass_tolerance(points.len()),
        "Σw = {sum}"
    );
}

#[test]
fn check_prints_the_errors_and_the_certified_degree() {
    let text = stdout(&mohr(&["rules", "check", "bazant-oh:37"]));
    assert!(text.contains("certified degree: 11 (confirmed"), "{text}");
    // e_0 … e_13: degree + 2.
    assert!(text.contains("e_13 ") && !text.contains("e_14 "), "{text}");
    let circle = stdout(&mohr(&["rules", "check", "circle:8"]));
    assert!(
        circle.contains("certified degree: 7 (confirmed"),
        "{circle}"
    );
    let random = stdout(&mohr(&["rules", "check", "montecarlo:100:seed=1"]));
    assert!(random.contains("none claimed"), "{random}");
}

#[test]
fn unknown_family_exits_2_with_one_line_listing_the_families() {
    for action in ["show", "check"] {
        let o = mohr(&["rules", action, "bazant:21"]);
        assert_eq!(o.status.code(), Some(2), "{action}");
        assert!(o.stdout.is_empty(), "{action}: wrote to stdout");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
        for family in [
            "unknown rule family `bazant`",
            "lebedev",
            "bazant-oh",
            "montecarlo",
        ] {
            assert!(err.contains(family), "{action}: no `{family}` in {err}");
        }
    }
    let o = mohr(&["rules", "show", "lebedev:4"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("lebedev:5"));
}

/// `circle:410` failed its own certificate (e_378 = 1.07e-14 against a fixed
/// 1e-14); the threshold now grows with the degree, and rules too large for
/// the check, odd antithetic rules and repeated modifiers are refused.
#[test]
fn check_scales_with_the_rule_and_refuses_what_it_cannot_do() {
    let o = mohr(&["rules", "check", "circle:410"]);
    let text = stdout(&o);
    assert!(o.status.success(), "{text}");
    assert!(text.contains("certified degree: 409 (confirmed"), "{text}");
    assert!(text.contains("max(1e-14, 8.88e-16·l)"), "{text}");
    for (name, part) in [
        ("circle:100000", "at most 16785408 (circle:4096)"),
        ("montecarlo:5:antithetic", "N = 5 is odd"),
        ("montecarlo:6:seed=1:seed=2", "`seed=2` is given twice"),
    ] {
        let o = mohr(&["rules", "check", name]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(err.contains(part), "{name}: `{part}` missing in {err}");
    }
}
