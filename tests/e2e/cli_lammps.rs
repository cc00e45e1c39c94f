//! `mohr homogenize` reads every LAMMPS fixture (`core/tests/fixtures/lammps/`,
//! made by `tools/lammps/packings.py`): exit 0 in text and JSON, the contact
//! count LAMMPS reported, and the eq. 12 stress of the library (to the last
//! bit, up to the JSON parser's rounding). The comparison with
//! LAMMPS's own stress is `mohr-core`'s `lammps::` test.

use crate::common::mohr;
use mohr_core::dem::{self, CellVectors, DemAssembly, Volume};
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("core/tests/fixtures/lammps")
        .join(name)
}

/// The library's symmetric eq. 12 stress of the fixture, row by row.
fn library_stress(csv: &Path, cell: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(cell).expect("cell sidecar");
    let cell = CellVectors::from_json(&text, &cell.display().to_string()).expect("cell");
    let data = dem::read(csv, None, &Volume::Cell(cell)).expect("fixture reads");
    fn rows<const D: usize>(s: &mohr_core::Tensor2<D>) -> Vec<Vec<f64>> {
        (0..D)
            .map(|i| (0..D).map(|j| s[(i, j)]).collect())
            .collect()
    }
    match &data.assembly {
        DemAssembly::Two(a) => rows(&a.stress().expect("forces").sym),
        DemAssembly::Three(a) => rows(&a.stress().expect("forces").sym),
    }
}

#[test]
fn homogenize_reads_every_lammps_fixture() {
    for (name, dim) in [
        ("spheres-iso", 3),
        ("spheres-tri", 3),
        ("discs-iso", 2),
        ("discs-tri", 2),
    ] {
        let csv = fixture(&format!("{name}-contacts.csv"));
        let cell = fixture(&format!("{name}-cell.json"));
        let lammps: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(fixture(&format!("{name}-lammps.json"))).expect("record"),
        )
        .expect("JSON");
        let args = [
            "homogenize",
            &csv.display().to_string(),
            "--cell",
            &cell.display().to_string(),
        ];
        let text = mohr(&args);
        assert_eq!(
            text.status.code(),
            Some(0),
            "{name}: {}",
            String::from_utf8_lossy(&text.stderr)
        );
        let o = mohr(&[&args[..], &["--format", "json"]].concat());
        assert_eq!(
            o.status.code(),
            Some(0),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON out");
        assert_eq!(v["dim"], dim, "{name}");
        assert_eq!(v["contacts"], lammps["contacts"], "{name}");
        assert_eq!(v["particles"], lammps["particles_with_contacts"], "{name}");
        assert_eq!(v["periodic_cell"], true, "{name}");
        // The CLI prints shortest round-trip floats, but serde_json's default
        // parser (without its `float_roundtrip` feature) may land one ulp off:
        // equal to 2 ulp.
        let ours = library_stress(&csv, &cell);
        for (i, row) in ours.iter().enumerate() {
            for (j, want) in row.iter().enumerate() {
                let got = v["stress"]["sym"][i][j].as_f64().expect("a number");
                assert!(
                    (got - want).abs() <= 2.0 * f64::EPSILON * want.abs(),
                    "{name} σ_{i}{j}: CLI {got:e}, library {want:e}"
                );
            }
        }
    }
}
