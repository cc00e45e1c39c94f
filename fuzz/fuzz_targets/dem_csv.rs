//! The DEM contact reader (`mohr_core::dem::parse`) on arbitrary bytes: never
//! panics; an `Ok` assembly has a finite, positive volume and finite contacts.
//! The first byte picks the volume (a number or a periodic cell) and whether
//! the rest is split at the first `\0` into a contact and a positions file.
#![no_main]

use libfuzzer_sys::fuzz_target;
use mohr_core::dem::{self, CellVectors, DemAssembly, Source, Volume};

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let volume = match mode % 4 {
        0 => Volume::Given {
            value: 64.0,
            source: "--volume".into(),
        },
        1 => Volume::Given {
            value: 1e-300,
            source: "--volume".into(),
        },
        2 => Volume::Cell(CellVectors {
            vectors: vec![vec![4.0, 0.0], vec![0.0, 4.0]],
            source: "cell".into(),
        }),
        _ => Volume::Cell(CellVectors {
            vectors: vec![
                vec![3.0, 0.0, 0.0],
                vec![0.0, 3.0, 0.0],
                vec![0.0, 0.0, 3.0],
            ],
            source: "cell".into(),
        }),
    };
    let (contacts, positions) = match (mode & 4 != 0)
        .then(|| rest.iter().position(|&b| b == 0))
        .flatten()
    {
        Some(cut) => (&rest[..cut], Some(&rest[cut + 1..])),
        None => (rest, None),
    };
    let positions = positions.map(|p| Source::new("positions.csv", p));
    let Ok(read) = dem::parse(Source::new("contacts.csv", contacts), positions, &volume) else {
        return;
    };
    if let Some(r) = read.radii {
        assert!(r.iter().all(|x| x.is_finite()), "radii {r:?}");
    }
    match &read.assembly {
        DemAssembly::Two(a) => {
            assert!(a.volume().is_finite() && a.volume() > 0.0);
            assert!(a.contacts().iter().all(|c| c.length().is_finite()));
        }
        DemAssembly::Three(a) => {
            assert!(a.volume().is_finite() && a.volume() > 0.0);
            assert!(a.contacts().iter().all(|c| c.length().is_finite()));
        }
    }
});
