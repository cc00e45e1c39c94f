//! Rule names (`mohr_quadrature::sphere`, `circle`) on arbitrary text: never
//! panic; an `Ok` rule has points and finite points and weights. Names are cut
//! at 32 bytes and counts above 10^5 skipped: a valid `circle:10000000` is only
//! slow, which is issue 10's finding 7, not a crash.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mohr_quadrature::Rule;

fn check<const D: usize>(rule: &Rule<D>) {
    assert!(!rule.is_empty());
    assert!(rule.points().iter().flatten().all(|x| x.is_finite()));
    assert!(rule.weights().iter().all(|w| w.is_finite()));
}

fn cheap(name: &str) -> bool {
    name.len() <= 32
        && name
            .split(|c: char| !c.is_ascii_digit())
            .all(|n| n.len() < 6)
}

fuzz_target!(|name: &str| {
    if !cheap(name) {
        return;
    }
    if let Ok(rule) = mohr_quadrature::sphere(name) {
        check(&rule);
    }
    if let Ok(rule) = mohr_quadrature::circle(name) {
        check(&rule);
    }
});
