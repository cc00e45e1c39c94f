//! The periodic-cell sidecar (`CellVectors::from_json`, then `cell::<2>` and
//! `cell::<3>`) on arbitrary text: never panics; `Ok` results are finite.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mohr_core::dem::CellVectors;

fuzz_target!(|text: &str| {
    let Ok(cell) = CellVectors::from_json(text, "cell.json") else {
        return;
    };
    assert!(cell.vectors.iter().flatten().all(|x| x.is_finite()));
    if let Ok(c) = cell.cell::<2>() {
        assert!(c.volume().is_finite() && c.volume() > 0.0);
    }
    if let Ok(c) = cell.cell::<3>() {
        assert!(c.volume().is_finite() && c.volume() > 0.0);
    }
});
