//! mohr's elasto-plastic microplane model (Drucker–Prager microplanes, eqs.
//! 59–68 of Kuhl et al. 2000) as an Abaqus **UMAT**: a shared library
//! (`libmohr_umat.so`) exporting `umat_`, the subroutine `UMAT` as gfortran
//! names it, for Abaqus-compatible finite-element codes (CalculiX, Kratos'
//! `SmallStrainUMAT3DLaw`, …). The same function is in the rlib, for Rust
//! callers, tests and benches ([`umat_`]).
//!
//! A call updates from the committed state in `STATEV` to the total strain
//! $\boldsymbol\varepsilon_{n+1} = $ `STRAN + DSTRAN` with the update of
//! [`Model::try_stress_tangent`](mohr_core::plasticity::Model::try_stress_tangent)
//! — the stress of eq. 67 and its algorithmic (consistent) tangent
//! $\partial\boldsymbol\sigma_{n+1}/\partial\boldsymbol\varepsilon_{n+1}$ —
//! exactly the update `mohr drive` makes at each converged step, on the
//! model it builds for the same material and rule: the committed variables
//! read in place from `STATEV`
//! ([`Model::stress_tangent_from`](mohr_core::plasticity::Model::stress_tangent_from),
//! the same bits), and everything the UMAT writes (the stress, the new
//! `STATEV` variables, `DDSDDE`) checked finite before anything is written.
//! (`try_stress_tangent` also checks the step's $\Delta\gamma$ and opening,
//! which the UMAT does not return: a step whose opening alone overflowed
//! would be taken here and refused by `mohr drive`.)
//!
//! # `PROPS` (`*USER MATERIAL, CONSTANTS=7` or `8`)
//! | | property | range |
//! |---|---|---|
//! | 1 | Young's modulus $E$ | $> 0$ |
//! | 2 | Poisson's ratio $\nu$ | $-1 < \nu < 1/4$ (eq. 44) |
//! | 3 | friction angle $\varphi$ in degrees | $0 < \varphi < 90$ (eq. 61) |
//! | 4 | initial yield stress $Y_0$ | $\ge 0$ |
//! | 5 | flow rule (eq. 63) | 0 non-associated, 1 associated |
//! | 6 | hardening modulus $H$, $Y(\gamma) = \max(Y_0 + H\gamma, 0)$ | $> -C_T$ |
//! | 7 | rule code | 21, 28, 33, 37: `bazant-oh:N`; 61: `icosahedral:61`; $1000 + p$: `lebedev:p` |
//! | 8 | shear order of `STRESS`, `STRAN`, `DSTRAN`, `DDSDDE` (optional, default 0) | 0 Abaqus (12, 13, 23), 1 Kratos (12, 23, 13) |
//!
//! Properties 1–6 are the keys `young`, `poisson`, `friction`, `yield`,
//! `flow`, `hardening` of `mohr drive`'s `[material]` table
//! ([`mohr_core::Material`]); the rule is used with one direction of each
//! antipodal pair, as `mohr drive --rule NAME` does. A Lebedev rule with
//! negative weights is refused (the microplane model needs positive ones).
//!
//! # `STATEV` (`*DEPVAR`): 5 per direction
//! `NSTATV` must be at least $5\,n$ for a rule of $n$ directions (one of
//! each antipodal pair: $N/2$ for a rule of $N$ points): 105 for code 21,
//! 140 for 28, 165 for 33, 185 for 37, 305 for 61, 3005 for `lebedev:59`
//! (1059). The directions $c = 0, \dots, n-1$, in the order of the rule's
//! [`directions`](mohr_quadrature::Rule::directions), hold, one block per
//! variable ([`point::read_state`], [`point::write_state`]; `STATEV(k)` is 1-based):
//!
//! | `STATEV(k)` | variable |
//! |---|---|
//! | $k = c + 1$ | plastic normal strain $e^{pl}_N$ of direction $c$ (eq. 59) |
//! | $k = n + 3c + i$, $i = 1, 2, 3$ | plastic tangential strain $\mathbf e^{pl}_T$ of direction $c$, global component $i$ |
//! | $k = 4n + c + 1$ | accumulated plastic multiplier $\gamma$ of direction $c$ |
//!
//! the variables the return map reads (the rest of
//! [`State`](mohr_core::plasticity::State) — the last increment's
//! $\Delta\gamma$, opening and branch — is an output of each step, not
//! needed to continue). All zero is the virgin state. Entries past $5n$ are
//! neither read nor written.
//!
//! # Conventions
//! Tension positive. `STRESS`, `STRAN`, `DSTRAN` in the order 11, 22, 33,
//! 12, 13, 23 (`PROPS(8) = 0`) or 11, 22, 33, 12, 23, 13 (`PROPS(8) = 1`),
//! engineering shear strains $\gamma_{ij} = 2\varepsilon_{ij}$;
//! `DDSDDE(a, b)` $= \partial\sigma_a/\partial\varepsilon_b$ (with
//! $\varepsilon_b$ the stored component, i.e. $\gamma$ for a shear),
//! column-major: `DDSDDE(a, b)` at offset `(a - 1) + NTENS (b - 1)`. All
//! through [`mohr_core::tensor::notation::Notation`]. The tangent is the
//! algorithmic one, unsymmetric under non-associated flow.
//!
//! **Plane strain / axisymmetric** (`NDI = 3`, `NSHR = 1`, `NTENS = 4`:
//! 11, 22, 33, 12): the 3-D model with $\varepsilon_{13} = \varepsilon_{23} = 0$
//! (zero by the element's kinematics); `STRESS` and `DDSDDE` are the rows
//! and columns 11, 22, 33, 12 of the 3-D ones. $\sigma_{13}$, $\sigma_{23}$
//! are not returned. For a rule mapped onto itself (up to the sign of each
//! direction) by the reflection $x_3 \to -x_3$ they vanish identically: the
//! reflection maps the strain history, hence every direction's state, onto
//! itself, so the stress is reflection-invariant, and $\sigma_{13}$,
//! $\sigma_{23}$ change sign under it. The rules of codes 21, 28, 33, 37 and
//! the Lebedev rules have that symmetry (octahedral); they then are zero to
//! rounding (the tests measure them). The 4 × 4 block is the exact tangent
//! of the in-plane problem, since $\varepsilon_{13}$, $\varepsilon_{23}$
//! cannot vary.
//!
//! # Errors
//! A call the UMAT cannot serve writes one line on stderr (element, point,
//! the value at fault and the fix; at most [`MAX_MESSAGES`] per process),
//! leaves `STRESS`, `STATEV` and `DDSDDE` as they were and lowers `PNEWDT`
//! (never raises it):
//! - bad `PROPS`, `NPROPS`, `NSTATV`, `NTENS` / `NDI` / `NSHR`, a null
//!   pointer, a committed `STATEV` value that is not finite: [`PNEWDT_STOP`]
//!   ($10^{-6}$), so the solver stops: no smaller increment mends them;
//! - an increment the return map refuses (a non-finite strain, a step
//!   whose stress, state or tangent overflows: [`UpdateError`](mohr_core::plasticity::UpdateError)):
//!   [`PNEWDT_CUT`] (0.5), asking for a smaller increment;
//! - a panic (a defect) is caught at the boundary and reported as a stop.
//!
//! # Energies
//! `SSE`, `SPD`, `SCD` are not written (they keep what the solver passes,
//! normally 0): the UMAT computes no energies. Nor are `RPL`, `DDSDDT`,
//! `DRPLDE`, `DRPLDT` (no thermal coupling).
//!
//! # Speed
//! The model of a set of `PROPS(1..7)` is built once per thread and kept
//! ([`point::CACHE_SIZE`] materials per thread, keyed by the bits of the
//! properties); a call allocates nothing (callgrind: the same `malloc`
//! count for 1000 and 2000 calls), reads the committed variables in place
//! from `STATEV`, checks everything it will write in one vectorized pass
//! ([`all_finite_in`](mohr_core::plasticity::all_finite_in)), then writes
//! `STRESS`, `DDSDDE` and the new state (three slice copies into `STATEV`),
//! the conversions compiled once per notation and `NTENS` so that their
//! tables and loop bounds are constants.
//!
//! Measured on one step of `bazant-oh:21` with the tangent from a mixed
//! committed state (elastic, sliding and open directions), the step
//! `umat/benches/umat.rs` times:
//! - **instructions** (deterministic; `valgrind --tool=callgrind` on
//!   `examples/overhead.rs`, the 2000-call run minus the 1000-call run):
//!   `umat_` 5168 a call against 4749 for the native checked update
//!   [`Model::try_stress_tangent`](mohr_core::plasticity::Model::try_stress_tangent),
//!   **+8.8 %**. The checks are part of both (about 850 instructions of
//!   the native one, about 540 of the call's, which checks fewer values);
//!   the unchecked update alone is 3894, and `umat_` is +33 % over that.
//!   With the harness's copy of the committed `STATEV` before each call
//!   (105 values, which a solver makes too, elsewhere) a loop iteration
//!   costs 5401 against 4768, +13 %. The previous version cost 6686 against
//!   5536 (+21 %): it copied `STATEV` into a state before the update,
//!   converted the tangent through a temporary, and the native checks were
//!   early-exit loops (5557 → 4749 for the native update).
//! - **time** (criterion, `cargo bench -p mohr-umat`, variants alternated
//!   in one run; medians): on this shared 2-core VM the medians of one
//!   variant drifted by up to 70 % between rounds of the same run, so the
//!   instruction counts are the measure. In the one run whose rounds agreed
//!   (native 510–517 ns in both), of an intermediate build of this call
//!   path (its native checks 50 instructions dearer), the call with the
//!   `STATEV` copy in the untimed set-up (`umat-batched`) took 531–538 ns
//!   against 511–512 ns for the native update from a fresh copy of the
//!   committed state (`native-batched`), +4…5 %, and with the copy timed
//!   (`umat`) 534–536 ns against 510–517 ns (`native`).

#![deny(unsafe_code)]

pub mod error;
#[allow(unsafe_code)]
mod ffi;
pub mod point;
pub mod props;

pub use error::{PNEWDT_CUT, PNEWDT_STOP, UmatError};
pub use ffi::{MAX_MESSAGES, message, umat_};

/// State variables per direction: $e^{pl}_N$, $\mathbf e^{pl}_T$ (3), $\gamma$.
pub const STATEV_PER_DIRECTION: usize = 5;
