//! Each bad input: a message on stderr naming the value and the fix,
//! PNEWDT lowered (1e-6: stop; 0.5: cut the increment), STRESS, STATEV,
//! DDSDDE and the energies untouched; PNEWDT never raised.

use crate::c_driver::{driver, line, run};
use crate::common::{Io, umat};
use mohr_umat::point::{self, Call, Kinematics};
use mohr_umat::{PNEWDT_CUT, PNEWDT_STOP};

/// The triaxial path's material on bazant-oh:21 (105 state variables).
const PROPS: [f64; 7] = [30000.0, 0.1, 30.0, 2.0, 0.0, 500.0, 21.0];

/// A committed plastic state: ten steps of triaxial-like compression.
fn loaded() -> (Io, Vec<String>) {
    let mut io = Io::new(&PROPS, 105);
    let mut lines = Vec::new();
    for _ in 0..10 {
        io.stran = std::array::from_fn(|a| io.stran[a] + io.dstran[a]);
        io.dstran = [-4e-4, 1e-4, 1e-4, 0.0, 0.0, 0.0];
        lines.push(line(&io));
        umat().call(&mut io);
        assert_eq!(io.pnewdt, 1.0);
    }
    assert!(io.statev.iter().any(|&x| x != 0.0), "plastic");
    io.stran = std::array::from_fn(|a| io.stran[a] + io.dstran[a]);
    io.dstran = [-1e-4, 0.0, 0.0, 0.0, 0.0, 0.0];
    // The energies, to see they are not written.
    (io.sse, io.spd, io.scd) = (1.5, 2.5, 3.5);
    (io, lines)
}

/// The bad inputs: the call, a part of the message, the PNEWDT asked for.
fn cases(base: &Io) -> Vec<(Io, &'static str, f64)> {
    let with = |f: &dyn Fn(&mut Io)| {
        let mut io = base.clone();
        f(&mut io);
        io
    };
    let prop = |i: usize, v: f64| {
        with(&|io: &mut Io| {
            io.props[i - 1] = v;
        })
    };
    vec![
        (
            with(&|io| io.nprops = 6),
            "NPROPS = 6: mohr's UMAT takes 7 or 8",
            PNEWDT_STOP,
        ),
        (
            with(&|io| {
                io.props.extend([0.0, 0.0]);
                io.nprops = 9;
            }),
            "NPROPS = 9",
            PNEWDT_STOP,
        ),
        (
            with(&|io| (io.ndi, io.nshr, io.ntens) = (2, 1, 3)),
            "NDI = 2, NSHR = 1, NTENS = 3: mohr's UMAT takes 3-D (3, 3, 6) or plane strain",
            PNEWDT_STOP,
        ),
        (
            with(&|io| (io.nshr, io.ntens) = (2, 5)),
            "NDI = 3, NSHR = 2, NTENS = 5",
            PNEWDT_STOP,
        ),
        (
            with(&|io| io.nshr = 1),
            "NDI = 3, NSHR = 1, NTENS = 6",
            PNEWDT_STOP,
        ),
        (
            prop(1, -1.0),
            "PROPS(1) (young): E = -1 must be positive",
            PNEWDT_STOP,
        ),
        (prop(1, f64::NAN), "PROPS(1) (young): E = NaN", PNEWDT_STOP),
        (
            prop(2, 0.3),
            "PROPS(2) (poisson): Poisson's ratio ν = 0.3",
            PNEWDT_STOP,
        ),
        (prop(3, 95.0), "PROPS(3) (friction)", PNEWDT_STOP),
        (prop(4, -1.0), "PROPS(4) (yield)", PNEWDT_STOP),
        (
            prop(5, 0.5),
            "PROPS(5) = 0.5: the flow rule is 0 (non-associated) or 1",
            PNEWDT_STOP,
        ),
        (
            prop(6, -1e9),
            "PROPS(6) (hardening): hardening modulus H = -1000000000",
            PNEWDT_STOP,
        ),
        (
            prop(7, 22.0),
            "PROPS(7) = 22: the rule code is 21, 28, 33 or 37",
            PNEWDT_STOP,
        ),
        (
            prop(7, 1018.0),
            "PROPS(7): the rule lebedev:18 cannot be used",
            PNEWDT_STOP,
        ),
        (
            with(&|io| {
                io.props.push(2.0);
                io.nprops = 8;
            }),
            "PROPS(8) = 2: the shear order is 0 (Abaqus: 12, 13, 23) or 1 (Kratos",
            PNEWDT_STOP,
        ),
        (
            with(&|io| io.nstatv = 104),
            "NSTATV = 104: the rule bazant-oh:21 needs 105 state variables (5 per direction × 21 directions); give *DEPVAR with 105",
            PNEWDT_STOP,
        ),
        (with(&|io| io.nstatv = -1), "NSTATV = -1", PNEWDT_STOP),
        (
            with(&|io| io.dstran[3] = f64::NAN),
            "the increment is refused: STRAN(4) + DSTRAN(4) = NaN; give finite strains",
            PNEWDT_CUT,
        ),
        (
            with(&|io| io.dstran[0] = -1e300),
            "the increment is refused (the step to a strain of magnitude 1e300 overflows",
            PNEWDT_CUT,
        ),
    ]
}

fn bits(io: &Io) -> Vec<u64> {
    io.stress
        .iter()
        .chain(&io.ddsdde)
        .chain(&io.statev)
        .chain([&io.sse, &io.spd, &io.scd])
        .map(|x| x.to_bits())
        .collect()
}

#[test]
fn each_bad_input_lowers_pnewdt_and_leaves_the_outputs() {
    let (base, _) = loaded();
    let mut all = cases(&base);
    all.push((
        Io {
            null_props: true,
            ..base.clone()
        },
        "argument PROPS is a null or misaligned pointer",
        PNEWDT_STOP,
    ));
    for (mut io, what, pnewdt) in all {
        let before = bits(&io);
        umat().call(&mut io);
        assert_eq!(io.pnewdt, pnewdt, "{what}");
        assert_eq!(bits(&io), before, "{what}: outputs untouched");
        // PNEWDT is lowered, never raised.
        for (given, want) in [(0.1, pnewdt.min(0.1)), (f64::NAN, pnewdt)] {
            io.pnewdt = given;
            umat().call(&mut io);
            assert_eq!(io.pnewdt, want, "{what}: PNEWDT {given}");
        }
    }
    // The good call from the same base is taken.
    let mut io = base;
    umat().call(&mut io);
    assert_eq!(io.pnewdt, 1.0);
}

/// The messages as a solver's stderr shows them, one per bad call, from a
/// C caller (a process of its own).
#[test]
fn each_bad_input_says_on_stderr_what_is_wrong_and_the_fix() {
    let Some(driver) = driver() else { return };
    let (base, mut lines) = loaded();
    let good = lines.len();
    let cases = cases(&base);
    lines.extend(cases.iter().map(|(io, _, _)| line(io)));
    let (rows, stderr, _) = run(driver, &lines);
    let messages: Vec<&str> = stderr.lines().collect();
    assert_eq!(messages.len(), cases.len(), "{stderr}");
    for (k, ((_, what, pnewdt), message)) in cases.iter().zip(&messages).enumerate() {
        assert!(
            message.starts_with("mohr-umat: element 1, integration point 1: ")
                && message.contains(what),
            "case {k}: {message:?} does not say {what:?}"
        );
        assert!(
            message.ends_with(&format!("PNEWDT = {pnewdt:e}")),
            "{message}"
        );
        let row = &rows[good + k];
        assert_eq!(row[0], *pnewdt, "{message}");
        // STRESS, DDSDDE and STATEV(1..10) as after the last good call.
        assert_eq!(
            row[1..],
            rows[good - 1][1..],
            "{message}: outputs untouched"
        );
    }
    println!("{}", messages.join("\n"));
}

/// The NSTATV the docs give per rule code: 5 per direction.
#[test]
fn nstatv_is_five_per_direction() {
    for (code, needed) in [
        (21.0, 105),
        (28.0, 140),
        (33.0, 165),
        (37.0, 185),
        (61.0, 305),
        (1059.0, 3005),
    ] {
        let mut props = PROPS;
        props[6] = code;
        assert_eq!(
            mohr_umat::point::statev_needed(&props),
            Ok(needed),
            "code {code}"
        );
    }
}

/// A committed state variable that is not finite (the C driver keeps its
/// own STATEV, so this is called in process): named by its 1-based index,
/// PNEWDT lowered to stop, nothing written.
#[test]
fn a_committed_state_that_is_not_finite_is_named() {
    let (base, _) = loaded();
    for (k, bad, text) in [
        (
            30,
            f64::NAN,
            "STATEV(31) = NaN: the committed state is not finite; give STATEV as this UMAT wrote it",
        ),
        (
            104,
            f64::INFINITY,
            "STATEV(105) = inf: the committed state is not finite",
        ),
        (
            0,
            f64::NEG_INFINITY,
            "STATEV(1) = -inf: the committed state is not finite",
        ),
    ] {
        let mut io = base.clone();
        io.statev[k] = bad;
        let before = bits(&io);
        let call = Call {
            stress: &mut io.stress,
            statev: &mut io.statev,
            ddsdde: &mut io.ddsdde,
            stran: &io.stran,
            dstran: &io.dstran,
            props: &io.props,
        };
        let error = point::update(Kinematics::ThreeD, 105, call).expect_err("refused");
        assert!(error.to_string().starts_with(text), "{error}");
        assert_eq!(error.pnewdt(), PNEWDT_STOP);
        assert_eq!(bits(&io), before, "nothing written");
        umat().call(&mut io);
        assert_eq!(io.pnewdt, PNEWDT_STOP);
        assert_eq!(bits(&io), before, "nothing written through umat_ either");
    }
}
