//! The load-path readers (`LoadPath::from_toml`, `LoadPath::from_json`) and
//! `resolve` in 2-D and 3-D on arbitrary text: never panic; a resolved path
//! has steps and finite targets.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mohr_core::driver::LoadPath;

fn check(path: &LoadPath) {
    if let Ok(segments) = path.resolve::<3, 6>() {
        assert!(
            segments
                .iter()
                .all(|s| s.steps > 0 && s.target.iter().all(|x| x.is_finite()))
        );
    }
    if let Ok(segments) = path.resolve::<2, 3>() {
        assert!(
            segments
                .iter()
                .all(|s| s.steps > 0 && s.target.iter().all(|x| x.is_finite()))
        );
    }
    let _ = path.steps();
}

fuzz_target!(|text: &str| {
    if let Ok(path) = LoadPath::from_toml(text) {
        check(&path);
    }
    if let Ok(path) = LoadPath::from_json(text) {
        check(&path);
    }
});
