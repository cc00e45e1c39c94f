//! Robustness of the boundaries (issue 10, "Machinery"): for arbitrary inputs
//! the readers — DEM contact CSV text, cell JSON text, load-path TOML and
//! JSON text, quadrature rule names — and the material update of [`Model`]
//! never panic, and every `Ok` they return is finite.
//!
//! Inputs are arbitrary strings, the committed fixtures with random edits
//! (so that most cases get past the header and exercise the rows), and
//! fields drawn from numbers that include ±0, subnormals, ±1e308, ±inf and
//! NaN. The cargo-fuzz targets in `fuzz/` run the same properties for far
//! more executions on a nightly toolchain; this suite is their stable, CI-run
//! counterpart. Case counts: [`CASES`] per property.

use mohr_core::dem::{self, CellVectors, DemAssembly, Source, Volume};
use mohr_core::driver::LoadPath;
use mohr_core::granular::{Assembly, GranularError};
use mohr_core::plasticity::{Flow, Model3, State};
use mohr_core::tensor::mandel::{MandelMatrix, MandelVector};
use mohr_verify::evidence::cases;
use proptest::prelude::*;
use std::path::Path;

/// Cases per property (proptest's default is 256).
const CASES: u32 = 512;

fn fixture(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

const DEM_FIXTURES: [&str; 5] = [
    "tests/fixtures/dem/cubic-lattice.csv",
    "tests/fixtures/dem/square-lattice.csv",
    "tests/fixtures/dem/square-lattice-ids.csv",
    "tests/fixtures/dem/random-discs-contacts.csv",
    "tests/fixtures/dem/square-lattice-positions.csv",
];

const CELL_FIXTURES: [&str; 2] = [
    "tests/fixtures/dem/square-lattice-cell.json",
    "tests/fixtures/dem/random-discs-cell.json",
];

const PATH_FIXTURES: [&str; 4] = [
    "../docs/paths/cyclic-shear.toml",
    "../docs/paths/simple-shear.toml",
    "../docs/paths/triaxial-compression.toml",
    "../docs/paths/uniaxial-compression.toml",
];

/// Numbers as a user or a fuzzer might write them, the awkward ones included.
fn number_text() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|x| x.to_string()),
        (-1.0e3..1.0e3f64).prop_map(|x| x.to_string()),
        prop::sample::select(vec![
            "0",
            "-0",
            "1e308",
            "-1e308",
            "1e309",
            "1e-320",
            "5e-324",
            "inf",
            "-inf",
            "nan",
            "NaN",
            "infinity",
            "+1",
            "1e",
            ".",
            "",
            " ",
            "18446744073709551616",
            "-1",
        ])
        .prop_map(str::to_string),
    ]
}

/// `text` with up to 3 random edits: a byte range replaced by a number, a
/// separator, a newline or arbitrary characters.
fn mutated(text: String) -> impl Strategy<Value = String> {
    let len = text.len().max(1);
    let edit = (
        0..len,
        0..8usize,
        prop_oneof![
            number_text(),
            prop::sample::select(vec![
                ",", "\n", "\r\n", "\"", "\u{feff}", "#", "[", "]", "="
            ])
            .prop_map(str::to_string),
            "\\PC{0,6}",
        ],
    );
    prop::collection::vec(edit, 0..4).prop_map(move |edits| {
        let mut s = text.clone();
        for (at, width, with) in edits {
            let mut at = at.min(s.len());
            while !s.is_char_boundary(at) {
                at -= 1;
            }
            let mut end = (at + width).min(s.len());
            while !s.is_char_boundary(end) {
                end += 1;
            }
            s.replace_range(at..end, &with);
        }
        s
    })
}

/// The load path of a run file of `docs/paths` (its `name` and `segment`s,
/// without the run's `rule` and `[material]`), as TOML.
fn load_path_of(run: &str) -> String {
    let mut table: toml::Table = toml::from_str(run).expect("a run file of docs/paths");
    table.retain(|k, _| k == "name" || k == "segment");
    toml::to_string(&table).expect("a TOML table")
}

fn from_fixtures(names: &'static [&'static str]) -> impl Strategy<Value = String> {
    let texts: Vec<String> = names
        .iter()
        .map(|n| {
            let text = fixture(n);
            if n.ends_with(".toml") {
                load_path_of(&text)
            } else {
                text
            }
        })
        .collect();
    prop_oneof![
        3 => prop::sample::select(texts).prop_flat_map(mutated),
        1 => "\\PC{0,200}",
    ]
}

fn volume() -> impl Strategy<Value = Volume> {
    let given = prop_oneof![
        6 => Just(64.0),
        6 => Just(27.0),
        1 => any::<f64>(),
        1 => Just(f64::NAN),
        1 => Just(0.0),
        1 => Just(1e-300),
    ];
    prop_oneof![
        3 => given.prop_map(|value| Volume::Given {
            value,
            source: "--volume".into(),
        }),
        1 => prop::collection::vec(prop::collection::vec(-10.0..10.0f64, 2..=3), 2..=3).prop_map(
            |vectors| Volume::Cell(CellVectors {
                vectors,
                source: "cell.json".into(),
            })
        ),
    ]
}

fn finite2<const D: usize>(t: &mohr_core::Tensor2<D>) -> bool {
    t.iter().all(|x| x.is_finite())
}

/// The Ok result of the DEM reader is finite: every contact's branch and
/// length, the volume, the radii; the homogenized stress of eq. 12 as well
/// when no input number exceeds 1e100 in magnitude and a given volume is at
/// least 1e-100 (beyond, the sum may overflow: issue 10, finding 4, and
/// [`tiny_volume_gives_a_finite_stress_or_an_error`]).
fn check_dem(contacts: &str, positions: Option<&str>, volume: &Volume) {
    let source = Source::new("contacts.csv", contacts.as_bytes());
    let positions = positions.map(|p| Source::new("positions.csv", p.as_bytes()));
    let Ok(data) = dem::parse(source, positions, volume) else {
        return;
    };
    if let Some(r) = data.radii {
        assert!(r.iter().all(|x| x.is_finite()), "radii {r:?}");
    }
    let moderate = contacts
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter_map(|f| f.parse::<f64>().ok())
        .all(|x| x.abs() <= 1e100)
        && matches!(volume, Volume::Given { value, .. } if *value >= 1e-100);
    match &data.assembly {
        DemAssembly::Two(a) => check_assembly(a, moderate),
        DemAssembly::Three(a) => check_assembly(a, moderate),
    }
}

fn check_assembly<const D: usize>(a: &Assembly<D>, moderate: bool) {
    assert!(a.volume().is_finite() && a.volume() > 0.0);
    for c in a.contacts() {
        assert!(c.branch().iter().all(|x| x.is_finite()) && c.length().is_finite());
    }
    if moderate && let Some(s) = a.stress() {
        assert!(finite2(&s.sym) && finite2(&s.full), "{s:?}");
    }
}

/// The Ok result of a load-path reader resolves to finite targets or to a
/// typed error, in both dimensions.
fn check_path(path: &LoadPath) {
    if let Ok(segments) = path.resolve::<3, 6>() {
        for s in &segments {
            assert!(s.steps > 0 && s.target.iter().all(|x| x.is_finite()));
        }
    }
    if let Ok(segments) = path.resolve::<2, 3>() {
        for s in &segments {
            assert!(s.steps > 0 && s.target.iter().all(|x| x.is_finite()));
        }
    }
}

/// Rule names: the registry's own, the forms of the module docs with
/// counts that stay cheap (a count in the millions is valid and only slow),
/// and arbitrary text.
fn rule_name() -> impl Strategy<Value = String> {
    let mut known: Vec<String> = mohr_quadrature::registry::sphere_table()
        .into_iter()
        .chain(mohr_quadrature::registry::circle_table())
        .map(|r| r.name)
        .collect();
    known.sort();
    let family = prop::sample::select(vec![
        "circle",
        "fibonacci",
        "montecarlo",
        "lebedev",
        "bazant-oh",
        "icosahedral",
        "",
    ]);
    let count = prop_oneof![
        (0..3000u64).prop_map(|n| n.to_string()),
        prop::sample::select(vec!["-1", "0", "x", "", "1e3", "99999999999999999999999"])
            .prop_map(str::to_string),
    ];
    let modifier = prop::sample::select(vec![
        "",
        ":antithetic",
        ":seed=1",
        ":seed=1:seed=2",
        ":seed=",
        ":seed=-1",
        ":directions",
        "::",
    ]);
    prop_oneof![
        prop::sample::select(known),
        (family, count, modifier).prop_map(|(f, n, m)| format!("{f}:{n}{m}")),
        "\\PC{0,24}",
    ]
}

fn check_rule<const D: usize>(rule: &mohr_quadrature::Rule<D>) {
    assert!(!rule.is_empty());
    assert!(rule.points().iter().flatten().all(|x| x.is_finite()));
    assert!(rule.weights().iter().all(|w| w.is_finite()));
}

fn model() -> Model3 {
    cases::microplane(Flow::NonAssociated, 1.0, 0.0).expect("the evidence's microplane model")
}

/// A strain component: ordinary, large, tiny or non-finite.
fn component() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1.0e-2..1.0e-2f64,
        1 => -1.0e3..1.0e3f64,
        1 => any::<f64>(),
        1 => prop::sample::select(vec![
            0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, f64::MIN_POSITIVE,
            5e-324,
        ]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: CASES, ..ProptestConfig::default() })]

    #[test]
    fn dem_reader_never_panics(text in from_fixtures(&DEM_FIXTURES), volume in volume()) {
        check_dem(&text, None, &volume);
    }

    #[test]
    fn dem_reader_with_positions_never_panics(
        contacts in from_fixtures(&DEM_FIXTURES[2..3]),
        positions in from_fixtures(&DEM_FIXTURES[4..5]),
        cell in from_fixtures(&CELL_FIXTURES),
    ) {
        if let Ok(cell) = CellVectors::from_json(&cell, "cell.json") {
            check_dem(&contacts, Some(&positions), &Volume::Cell(cell));
        }
    }

    #[test]
    fn cell_json_never_panics(text in from_fixtures(&CELL_FIXTURES)) {
        if let Ok(cell) = CellVectors::from_json(&text, "cell.json") {
            prop_assert!(cell.vectors.iter().flatten().all(|x| x.is_finite()));
            if let Ok(c) = cell.cell::<2>() {
                prop_assert!(c.volume().is_finite() && c.volume() > 0.0);
            }
            if let Ok(c) = cell.cell::<3>() {
                prop_assert!(c.volume().is_finite() && c.volume() > 0.0);
            }
        }
    }

    #[test]
    fn load_path_toml_never_panics(text in from_fixtures(&PATH_FIXTURES)) {
        if let Ok(path) = LoadPath::from_toml(&text) {
            check_path(&path);
        }
    }

    #[test]
    fn load_path_json_never_panics(text in from_fixtures(&PATH_FIXTURES)) {
        // The fixtures are TOML: as JSON the same path, then edited.
        let json = LoadPath::from_toml(&text)
            .ok()
            .and_then(|p| serde_json::to_string(&p).ok())
            .unwrap_or(text);
        if let Ok(path) = LoadPath::from_json(&json) {
            check_path(&path);
        }
    }

    #[test]
    fn rule_names_never_panic(name in rule_name()) {
        if let Ok(rule) = mohr_quadrature::registry::sphere(&name) {
            check_rule(&rule);
        }
        if let Ok(rule) = mohr_quadrature::registry::circle(&name) {
            check_rule(&rule);
        }
    }

    /// `Model::stress` and `stress_tangent` never panic, whatever the strain;
    /// for a finite strain of magnitude ≤ 1e3 the stress, the tangent and the
    /// new state are finite. (Non-finite strains give non-finite stresses on
    /// the unchecked update: issue 10, finding 3, not asserted here.)
    #[test]
    fn model_update_never_panics(
        first in prop::array::uniform6(component()),
        second in prop::array::uniform6(component()),
    ) {
        let model = model();
        let mut from = model.initial_state();
        let mut to = State::new(model.len());
        let mut tangent = MandelMatrix::<6>::zeros();
        let ordinary = |e: &[f64; 6]| e.iter().all(|x| x.is_finite() && x.abs() <= 1e3);
        let mut all_ordinary = true;
        for eps in [first, second] {
            all_ordinary &= ordinary(&eps);
            let eps = MandelVector::<6>::from(eps);
            let s = model.stress(&from, &eps, &mut to);
            let st = model.stress_tangent(&from, &eps, &mut to, &mut tangent);
            if all_ordinary {
                prop_assert!(s.iter().all(|x| x.is_finite()), "σ = {s:?} at ε = {eps:?}");
                prop_assert!(st.iter().all(|x| x.is_finite()));
                prop_assert!(tangent.iter().all(|x| x.is_finite()));
                let (open, _) = to.fractions();
                prop_assert!(open.is_finite());
            }
            std::mem::swap(&mut from, &mut to);
        }
    }
}

/// Found by `dem_reader_never_panics`: the cubic lattice fixture with the
/// (positive, finite, subnormal) volume 7.79e-309 is read `Ok`, and its stress
/// of eq. 12, Σ f ⊗ l / V, is −inf with a NaN skew ratio. The reader (or
/// `Assembly::new`) must refuse a volume whose stress overflows, naming it.
#[test]
fn tiny_volume_gives_a_finite_stress_or_an_error() {
    let text = fixture("tests/fixtures/dem/cubic-lattice.csv");
    let volume = Volume::Given {
        value: 7.792_312_990_599_005e-309,
        source: "--volume".into(),
    };
    let read = dem::parse(
        Source::new("cubic-lattice.csv", text.as_bytes()),
        None::<Source<&[u8]>>,
        &volume,
    );
    // A subnormal volume is refused (its 1/V overflows), naming the value.
    let Err(err) = read else {
        panic!("a subnormal volume is refused");
    };
    assert!(
        matches!(
            err.problem(),
            mohr_core::dem::Problem::Granular(GranularError::BadVolume { volume })
                if *volume == 7.792_312_990_599_005e-309
        ),
        "{err}"
    );
}
