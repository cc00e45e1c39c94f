//! The size cap of the inputs read whole ([`mohr::core::input::MAX_FILE`]):
//! the cell sidecar of `mohr homogenize --cell` and the load path of `mohr
//! drive`. An endless input is refused (exit 2) with the file, the bytes read
//! and the fix; a file of exactly the cap is read; one byte more is refused.

use crate::common::mohr;

use mohr::core::input::MAX_FILE;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mohr-caps-{tag}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// The square lattice fixture of the DEM reader (2-D, V = 16).
pub fn lattice() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("core/tests/fixtures/dem/square-lattice.csv")
        .display()
        .to_string()
}

/// `text` padded to `len` bytes with `pad` (a byte that keeps it valid).
fn padded(text: &str, pad: u8, len: u64) -> Vec<u8> {
    let mut bytes = text.as_bytes().to_vec();
    bytes.resize(usize::try_from(len).expect("fits"), pad);
    bytes
}

/// Asserts `o` is the refusal of `file` for its size.
fn refused_for_size(o: &Output, file: &str) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for part in [
        file.to_string(),
        format!("more than {MAX_FILE} bytes"),
        format!("stopped after {}", MAX_FILE + 1),
        "check that the path names the file meant".to_string(),
    ] {
        assert!(err.contains(&part), "`{part}` missing: {err}");
    }
    assert_eq!(err.lines().count(), 1, "one line: {err}");
}

#[test]
fn an_endless_cell_sidecar_is_refused_with_the_bytes_read() {
    let o = mohr(&["homogenize", &lattice(), "--cell", "/dev/zero"]);
    refused_for_size(&o, "/dev/zero");
}

#[test]
fn a_cell_sidecar_of_the_cap_is_read_and_one_byte_more_is_refused() {
    let dir = scratch("cell");
    let json = "{\"cell\": [[4, 0], [0, 4]]}";
    let at = dir.join("at.json");
    fs::write(&at, padded(json, b' ', MAX_FILE)).expect("write");
    let o = mohr(&[
        "homogenize",
        &lattice(),
        "--cell",
        at.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("V = 16 (periodic cell)"),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    let over = dir.join("over.json");
    fs::write(&over, padded(json, b' ', MAX_FILE + 1)).expect("write");
    let over = over.to_str().expect("utf-8");
    refused_for_size(&mohr(&["homogenize", &lattice(), "--cell", over]), over);
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn an_endless_load_path_is_refused_and_writes_nothing() {
    let dir = scratch("endless");
    let out = dir.join("out");
    let o = mohr(&["drive", "/dev/zero", "--out", out.to_str().expect("utf-8")]);
    refused_for_size(&o, "/dev/zero");
    assert!(!out.exists(), "nothing written for a refused input");
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_load_path_of_the_cap_runs_and_one_byte_more_is_refused() {
    let dir = scratch("path");
    let toml = "name = \"padded\"\n\
        [material]\nyoung = 30000.0\npoisson = 0.2\nfriction = 30.0\n\
        [[segment]]\nsteps = 2\nstrain = { \"11\" = -1e-4, \"22\" = 0.0, \"33\" = 0.0, \"12\" = 0.0, \"13\" = 0.0, \"23\" = 0.0 }\n\
        # padding:";
    let out = dir.join("out");
    let out = out.to_str().expect("utf-8");
    let at = dir.join("at.toml");
    fs::write(&at, padded(toml, b' ', MAX_FILE)).expect("write");
    let o = mohr(&["drive", at.to_str().expect("utf-8"), "--out", out]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(Path::new(out).join("at.history.csv").is_file());
    let over = dir.join("over.toml");
    fs::write(&over, padded(toml, b' ', MAX_FILE + 1)).expect("write");
    let over = over.to_str().expect("utf-8");
    refused_for_size(&mohr(&["drive", over, "--out", out]), over);
    assert!(!Path::new(out).join("over.history.csv").exists());
    let _ = fs::remove_dir_all(&dir);
}
