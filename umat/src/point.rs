//! One call of the UMAT in safe Rust: the kinematics of `NDI`, `NSHR`,
//! `NTENS`, the model of `PROPS` (built once per thread and properties, then
//! cached), the update from the committed state in `STATEV` to the total
//! strain `STRAN + DSTRAN`, and the outputs.

use crate::STATEV_PER_DIRECTION;
use crate::error::UmatError;
use crate::props::{self, MAX_PROPS, MIN_PROPS, MODEL_PROPS, Props};
use mohr_core::MandelMatrix;
use mohr_core::plasticity::{Committed, Model3, State3, UpdateError, all_finite, all_finite_in};
use mohr_core::tensor::notation::Notation;
use std::cell::RefCell;

/// The stress states the UMAT takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kinematics {
    /// `NDI = 3`, `NSHR = 3`, `NTENS = 6`: components 11, 22, 33 and the
    /// three shears in the order of `PROPS(8)`.
    ThreeD,
    /// `NDI = 3`, `NSHR = 1`, `NTENS = 4` (plane strain, axisymmetric):
    /// components 11, 22, 33, 12, the 3-D model with
    /// $\varepsilon_{13} = \varepsilon_{23} = 0$.
    PlaneStrain,
}

impl Kinematics {
    /// The kinematics of `NDI`, `NSHR`, `NTENS`.
    ///
    /// # Errors
    /// [`UmatError::Dimensions`] for anything but (3, 3, 6) or (3, 1, 4).
    pub fn new(ndi: i32, nshr: i32, ntens: i32) -> Result<Self, UmatError> {
        match (ndi, nshr, ntens) {
            (3, 3, 6) => Ok(Self::ThreeD),
            (3, 1, 4) => Ok(Self::PlaneStrain),
            _ => Err(UmatError::Dimensions {
                ndi: ndi.into(),
                nshr: nshr.into(),
                ntens: ntens.into(),
            }),
        }
    }

    /// `NTENS`.
    pub fn ntens(self) -> usize {
        match self {
            Self::ThreeD => 6,
            Self::PlaneStrain => 4,
        }
    }
}

/// The arrays of one call, as slices of the lengths the UMAT interface
/// gives them: `STRESS`, `STRAN`, `DSTRAN` of `NTENS`, `DDSDDE` of
/// `NTENS²` (column-major), `STATEV` of `NSTATV`, `PROPS` of `NPROPS`.
#[derive(Debug)]
pub struct Call<'a> {
    /// `STRESS`: in, the stress at the start of the increment (not read);
    /// out, at its end.
    pub stress: &'a mut [f64],
    /// `STATEV`: in, the committed state; out, the state at the end.
    pub statev: &'a mut [f64],
    /// `DDSDDE`: out, the algorithmic tangent, column-major.
    pub ddsdde: &'a mut [f64],
    /// `STRAN`: the total strain at the start of the increment (engineering shears).
    pub stran: &'a [f64],
    /// `DSTRAN`: the strain increment (engineering shears).
    pub dstran: &'a [f64],
    /// `PROPS`.
    pub props: &'a [f64],
}

/// How many models one thread keeps (one per distinct `PROPS(1..7)`, i.e.
/// per material of the analysis); past that, the oldest is dropped.
pub const CACHE_SIZE: usize = 16;

/// A model built from `PROPS` and the scratch it updates with.
struct Entry {
    key: [u64; MODEL_PROPS],
    model: Model3,
    to: State3,
    tangent: MandelMatrix<6>,
}

thread_local! {
    /// The models this thread built, keyed by the bits of `PROPS(1..7)`.
    static CACHE: RefCell<Vec<Entry>> = const { RefCell::new(Vec::new()) };
}

/// The bits of the properties that define the model.
fn key(props: &[f64]) -> [u64; MODEL_PROPS] {
    std::array::from_fn(|i| props[i].to_bits())
}

/// The cached entry of `props` (at least [`MODEL_PROPS`] values), built
/// on a miss: only then are `PROPS(1..7)` parsed and checked.
fn entry<'c>(cache: &'c mut Vec<Entry>, props: &[f64]) -> Result<&'c mut Entry, UmatError> {
    // Element by element against the bits of `props` (an array `==` calls
    // memcmp; building the key first costs as much again).
    let same = |e: &Entry| e.key.iter().zip(props).all(|(k, p)| *k == p.to_bits());
    if let Some(i) = cache.iter().position(same) {
        return Ok(&mut cache[i]);
    }
    let k = key(props);
    let model = Props::parse(props)?.model()?;
    if cache.len() == CACHE_SIZE {
        cache.remove(0);
    }
    cache.push(Entry {
        key: k,
        to: model.initial_state(),
        tangent: MandelMatrix::<6>::zeros(),
        model,
    });
    let last = cache.len() - 1;
    Ok(&mut cache[last])
}

/// `NPROPS` checked: 7 or 8.
fn checked_len(props: &[f64]) -> Result<(), UmatError> {
    if (MIN_PROPS..=MAX_PROPS).contains(&props.len()) {
        Ok(())
    } else {
        Err(UmatError::NProps {
            nprops: props.len() as i64,
        })
    }
}

/// The number of state variables the model of `props` needs,
/// [`STATEV_PER_DIRECTION`] × its directions (building and caching it).
///
/// # Errors
/// As [`update`] for bad properties.
pub fn statev_needed(props: &[f64]) -> Result<usize, UmatError> {
    checked_len(props)?;
    CACHE.with_borrow_mut(|cache| entry(cache, props).map(|e| STATEV_PER_DIRECTION * e.model.len()))
}

/// One call: the model of `call.props` updated from the state in
/// `call.statev` to the total strain $\boldsymbol\varepsilon_{n+1}$ =
/// `STRAN + DSTRAN` (the update of [`Model3::try_stress_tangent`]: the
/// stress of eq. 67 and its algorithmic tangent, from the committed
/// variables read in place), written into `STRESS`, `STATEV` and `DDSDDE`
/// once all of it is known finite. `nstatv` is `NSTATV` as given (for the
/// message).
///
/// # Errors
/// [`UmatError`] for bad properties, too few state variables or a refused
/// increment; nothing is written then.
pub fn update(kinematics: Kinematics, nstatv: i32, call: Call<'_>) -> Result<(), UmatError> {
    checked_len(call.props)?;
    let notation = props::notation(call.props)?;
    let ntens = kinematics.ntens();
    CACHE.with_borrow_mut(|cache| {
        let e = entry(cache, call.props)?;
        let n = e.model.len();
        let needed = STATEV_PER_DIRECTION * n;
        if call.statev.len() < needed {
            return Err(UmatError::NStatv {
                nstatv: nstatv.into(),
                needed,
                per: STATEV_PER_DIRECTION,
                directions: n,
                rule: Props::parse(call.props)?.rule.name(),
            });
        }
        // ε_{n+1} in the notation, the out-of-plane shears 0 in plane strain.
        let mut strain = [0.0; 6];
        for ((x, s), d) in strain.iter_mut().zip(call.stran).zip(call.dstran) {
            *x = s + d;
        }
        if let Some(component) = strain.iter().position(|x| !x.is_finite()) {
            return Err(UmatError::Strain {
                component: component + 1,
                value: strain[component],
            });
        }
        // One copy of the conversions per notation, so that the notation
        // is a constant in each and its tables and branches fold away.
        // And per NTENS, so that the output loops have constant bounds.
        match (notation, ntens) {
            (Notation::Abaqus, 6) => step::<6>(Notation::Abaqus, e, &strain, needed, call),
            (Notation::Abaqus, _) => step::<4>(Notation::Abaqus, e, &strain, needed, call),
            (Notation::Kratos, 6) => step::<6>(Notation::Kratos, e, &strain, needed, call),
            (Notation::Kratos, _) => step::<4>(Notation::Kratos, e, &strain, needed, call),
            (Notation::Mandel, 6) => step::<6>(Notation::Mandel, e, &strain, needed, call),
            (Notation::Mandel, _) => step::<4>(Notation::Mandel, e, &strain, needed, call),
        }?;
        Ok(())
    })
}

/// The update of [`update`] past the checks: `strain` (in `notation`) to
/// Mandel, the update from the committed variables read in place from
/// `STATEV` ([`Model3::stress_tangent_from`], the unchecked update: the
/// bits of [`Model3::try_stress_tangent`]), then the checks of what is
/// written — the stress, the new variables of `STATEV` and the tangent
/// finite, else [`UpdateError::Overflow`], as `try_stress_tangent` refuses
/// them — and only then `STRESS`, `DDSDDE`, `STATEV` written. (The
/// increment $\Delta\gamma$ and the opening, which the UMAT does not
/// return, are not checked; `try_stress_tangent` checks them too.)
#[inline(always)]
fn step<const NTENS: usize>(
    notation: Notation,
    e: &mut Entry,
    strain: &[f64; 6],
    needed: usize,
    call: Call<'_>,
) -> Result<(), UmatError> {
    let eps = notation.strain_to_mandel::<3, 6>(strain);
    let n = e.model.len();
    let statev = &mut call.statev[..needed];
    let sigma = {
        let (pl_n, rest) = statev.split_at(n);
        let (pl_t, gamma) = rest.split_at(3 * n);
        let from = Committed::new(pl_n, pl_t, gamma).expect("5n values of STATEV");
        e.model
            .stress_tangent_from(from, &eps, &mut e.to, &mut e.tangent)
    };
    let to = &e.to;
    let written: [&[f64]; 5] = [
        sigma.as_slice(),
        &to.pl_n,
        bytemuck::cast_slice(&to.pl_t),
        &to.gamma,
        e.tangent.as_slice(),
    ];
    // One pass over all; which one failed only on failure: a committed
    // variable that was not finite, else the first result that is not.
    if !all_finite_in(&written) {
        if let Some(k) = statev.iter().position(|x| !x.is_finite()) {
            return Err(UmatError::Statev {
                index: k + 1,
                value: statev[k],
            });
        }
        let what = if !all_finite(written[0]) {
            "stress"
        } else if !all_finite_in(&written[1..4]) {
            "state"
        } else {
            "tangent"
        };
        let max_abs = eps.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        return Err(UmatError::Update {
            error: UpdateError::Overflow { max_abs, what },
        });
    }
    let s = notation.stress_from_mandel::<3, 6>(&sigma);
    call.stress.copy_from_slice(&s[..NTENS]);
    write_tangent::<NTENS>(notation, &e.tangent, call.ddsdde);
    write_state(to, statev);
    Ok(())
}

/// `DDSDDE(a, b)` at offset `a + NTENS·b` (column-major), the leading
/// `NTENS × NTENS` block of the tangent in `notation` (in plane strain the
/// rows and columns 11, 22, 33, 12): the entries of
/// [`Notation::tangent_from_mandel`] bit for bit (the same operations on
/// each entry), written in place, the loops of constant length so that
/// they unroll and the notation's tables fold.
#[inline(always)]
fn write_tangent<const NTENS: usize>(notation: Notation, c: &MandelMatrix<6>, ddsdde: &mut [f64]) {
    let idx = notation.mandel_index::<3, 6>();
    let voigt = notation.is_voigt();
    let shear = |m: usize| mohr_core::tensor::mandel::component_scale::<3, 6>(m) != 1.0;
    let c = c.as_slice();
    for (b, column) in ddsdde[..NTENS * NTENS].chunks_exact_mut(NTENS).enumerate() {
        let mb = idx[b];
        for (a, y) in column.iter_mut().enumerate() {
            let ma = idx[a];
            // Column-major Mandel storage: entry (ma, mb) at ma + 6 mb.
            let mut x = c[ma + 6 * mb];
            if voigt && shear(ma) {
                x = mohr_core::tensor::mandel::from_mandel::<3, 6>(ma, x);
            }
            if voigt && shear(mb) {
                x = 0.5 * mohr_core::tensor::mandel::to_mandel::<3, 6>(mb, x);
            }
            *y = x;
        }
    }
}

/// The committed state of `statev` (the layout of the [crate docs](crate)
/// table: $e^{pl}_N$ of the $n$ directions, then their $\mathbf e^{pl}_T$,
/// three each, then their $\gamma$; $5n$ values) into `s`, a state of $n$
/// directions; the fields the update does not read (`dgamma`, `opening`,
/// `branch`) are left as they are.
///
/// # Panics
/// If `statev` does not have $5n$ values.
pub fn read_state(statev: &[f64], s: &mut State3) {
    let n = s.len();
    assert_eq!(
        statev.len(),
        STATEV_PER_DIRECTION * n,
        "STATEV of {n} directions"
    );
    let (pl_n, rest) = statev.split_at(n);
    let (pl_t, gamma) = rest.split_at(3 * n);
    s.pl_n.copy_from_slice(pl_n);
    // The n 3-vectors as one slice of 3n values: one copy.
    bytemuck::cast_slice_mut::<_, f64>(&mut s.pl_t).copy_from_slice(pl_t);
    s.gamma.copy_from_slice(gamma);
}

/// The state `s` into `statev` (the layout of [`read_state`]).
///
/// # Panics
/// If `statev` does not have $5n$ values for the $n$ directions of `s`.
pub fn write_state(s: &State3, statev: &mut [f64]) {
    let n = s.len();
    assert_eq!(
        statev.len(),
        STATEV_PER_DIRECTION * n,
        "STATEV of {n} directions"
    );
    let (pl_n, rest) = statev.split_at_mut(n);
    let (pl_t, gamma) = rest.split_at_mut(3 * n);
    pl_n.copy_from_slice(&s.pl_n);
    pl_t.copy_from_slice(bytemuck::cast_slice::<_, f64>(&s.pl_t));
    gamma.copy_from_slice(&s.gamma);
}
