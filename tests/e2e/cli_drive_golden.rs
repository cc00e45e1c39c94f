//! `mohr drive` in 3-D, byte for byte: the summary line and both files of
//! every shipped 3-D path on bazant-oh:21, against the outputs committed in
//! `tests/e2e/golden/drive/` (written by the 3-D-only `mohr drive` before it
//! learned 2-D, so that the 2-D work provably leaves 3-D untouched).
//!
//! To regenerate after an intended change of the 3-D output (say why in the
//! commit): `mohr drive docs/paths/P.toml --rule bazant-oh:21 --out DIR`, the
//! out directory in the summary replaced by `OUT`.

use crate::cli_drive::drive_into;
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn golden(name: &str) -> String {
    let file = root().join("tests/e2e/golden/drive").join(name);
    fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

/// Runs `docs/paths/STEM.toml` into a fresh directory and returns the summary
/// (the directory written as `OUT`) and the directory.
fn run(stem: &str, extra: &[&str]) -> (String, PathBuf) {
    let out = std::env::temp_dir().join(format!("mohr-golden-{stem}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&out);
    let file = root().join("docs/paths").join(format!("{stem}.toml"));
    let o = drive_into(&file, &out, extra);
    assert!(
        o.status.success(),
        "{stem}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let stdout = String::from_utf8(o.stdout).expect("utf-8 summary");
    (stdout.replace(out.to_str().expect("utf-8"), "OUT"), out)
}

fn same(stem: &str, out: &Path, kind: &str) {
    let name = format!("{stem}.{kind}.csv");
    let got = fs::read_to_string(out.join(&name)).expect("written");
    assert!(got == golden(&name), "{name} differs from its golden");
}

/// The rule from `--rule` (uniaxial compression and simple shear name
/// lebedev:59 in the file) and from the default (cyclic shear and triaxial
/// compression name none): every way a 3-D rule is chosen.
#[test]
fn every_shipped_3d_path_writes_its_golden_outputs_byte_for_byte() {
    for (stem, extra) in [
        ("uniaxial-compression", &["--rule", "bazant-oh:21"][..]),
        ("simple-shear", &["--rule", "bazant-oh:21"][..]),
        ("cyclic-shear", &[][..]),
        ("triaxial-compression", &[][..]),
    ] {
        let (summary, out) = run(stem, extra);
        assert_eq!(summary, golden(&format!("{stem}.stdout")), "{stem}");
        same(stem, &out, "history");
        same(stem, &out, "directions");
        let _ = fs::remove_dir_all(&out);
    }
}
