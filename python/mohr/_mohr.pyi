"""Typed stub of the compiled module mohr._mohr."""

import os
from typing import Any, Literal, Optional, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

Notation = Literal["mandel", "abaqus", "kratos"]
FloatArray = npt.NDArray[np.float64]

class Certification(TypedDict):
    name: str
    claimed: Optional[int]
    errors: list[float]
    measured: int
    confirms: Optional[bool]

class Rule:
    """A quadrature rule on the circle (dim 2) or the sphere (dim 3), by the
    names of `mohr rules list`, e.g. "bazant-oh:21", "lebedev:17",
    "icosahedral:61", "circle:64"; weights sum to one."""

    def __init__(self, name: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def dim(self) -> int: ...
    @property
    def degree(self) -> Optional[int]: ...
    @property
    def points(self) -> FloatArray:
        """(n, dim) unit points."""
    @property
    def weights(self) -> FloatArray:
        """(n,) weights summing to one."""
    @property
    def directions(self) -> FloatArray:
        """(n/2, dim): one point of each antipodal pair (what a model uses)."""
    @property
    def certification(self) -> Certification:
        """What `mohr rules check NAME` prints; ValueError for a rule too large."""
    def __len__(self) -> int: ...

def rules() -> list[str]:
    """The names of the built-in rules (sphere, then circle)."""

class Model:
    """An elasto-plastic microplane model (eqs. 59-68) in dim 2 (plane
    strain, ntens = 3: 11, 22, 12) or dim 3 (ntens = 6).

    State: float64 (n, nstate), C-contiguous, nstate = ndir * (2 + dim); one
    block of columns per variable, in this order:
    ``[pl_n x ndir][pl_t x ndir*dim][gamma x ndir]`` (plastic normal /
    tangential strain, pl_t direction-major; accumulated plastic
    multiplier): what the next step reads. The branch of a step is an
    output of ``update_into`` (``branch=``); its increment of gamma is
    gamma out minus gamma in. Use ``state_field`` rather than hard-coding
    the columns.
    """

    @staticmethod
    def isotropic(
        *,
        dim: int,
        E: float,
        nu: float,
        phi: float,
        Y: float = 0.0,
        flow: Literal["non-associated", "associated"] = "non-associated",
        H: float = 0.0,
        rule: Optional[str] = None,
    ) -> "Model":
        """E > 0, -1 < nu < 1/4, 0 < phi < 90 degrees, Y >= 0, H > -C_T;
        rule defaults to "bazant-oh:21" (dim 3) or "circle:32" (dim 2)."""
    @staticmethod
    def from_card(
        path: Union[str, os.PathLike[str]],
        *,
        phi: float,
        Y: float = 0.0,
        flow: Literal["non-associated", "associated"] = "non-associated",
        H: float = 0.0,
    ) -> "Model":
        """The anisotropic model of a card `mohr calibrate` writes (eq. 47
        with the card's C_N, C_T per direction); OSError if unreadable."""
    @property
    def dim(self) -> int: ...
    @property
    def ntens(self) -> int: ...
    @property
    def ndir(self) -> int: ...
    @property
    def nstate(self) -> int: ...
    def initial_state(self, n: int) -> FloatArray:
        """(n, nstate) virgin state."""
    def state_field(
        self,
        state: FloatArray,
        name: Literal["pl_n", "pl_t", "gamma"],
    ) -> FloatArray:
        """A view (no copy) of one variable of ``state`` (n, nstate):
        (n, ndir), or (n, ndir, dim) for ``"pl_t"``."""
    def elastic_tangent(self, notation: Notation = "mandel") -> FloatArray:
        """(ntens, ntens), row = stress component."""
    def update_into(
        self,
        strain: FloatArray,
        state_in: FloatArray,
        state_out: FloatArray,
        stress: FloatArray,
        tangent: Optional[FloatArray] = None,
        *,
        branch: Optional[FloatArray] = None,
        notation: Notation = "mandel",
        atomic: bool = True,
    ) -> None:
        """strain (n, ntens) total strain, state_in (n, nstate) committed
        (never written); writes state_out (n, nstate), stress (n, ntens),
        tangent (n, ntens, ntens) if given (row = stress component),
        branch (n, ndir) if given: each direction's branch in the step
        (0 elastic, 1 sliding, 2 open).
        All float64 C-contiguous. On any error nothing is written: a first
        pass checks the inputs and bounds them so that no step can overflow
        (Lambda^16 B^2 <= 2^-40 f64::MAX, Lambda the model's scale, B the
        largest input magnitude; e.g. B up to ~1e100 for E = 3e4), then the
        outputs are written directly; calls outside the bound go into the
        model's scratch, copied over on success. atomic=False skips the
        first pass (which reads the state once more); an error may then
        leave the outputs partly written (state_in never is).
        notation: "mandel" (11,22,33,23,13,12, sqrt2 on shears), "abaqus"
        (11,22,33,12,13,23, engineering shears) or "kratos" (11,22,33,12,23,13)."""
    def update(
        self,
        strain: FloatArray,
        state_in: FloatArray,
        *,
        notation: Notation = "mandel",
        tangent: bool = True,
    ) -> Tuple[FloatArray, Optional[FloatArray], FloatArray]:
        """Allocating form of update_into: (stress, tangent, state_out)."""

def _native_benchmark(
    model: Model, strain: FloatArray, state_in: FloatArray, repeat: int = 5, checked: bool = True
) -> list[tuple[float, float]]:
    """(wall, cpu) seconds of each of `repeat` runs of the native batch update with
    tangent (Mandel strains) on Rust-owned data: try_stress_tangent in a
    rayon loop (checked, what Model.update calls) or stress_tangent_batch."""

def _cpu_seconds() -> float:
    """CPU seconds of all threads of this process (Linux; NaN elsewhere)."""

def homogenize(
    l: FloatArray,
    *,
    f: Optional[FloatArray] = None,
    kn: Optional[FloatArray] = None,
    kt: Optional[FloatArray] = None,
    volume: float,
) -> dict[str, Any]:
    """A DEM network: l (Nc, D) branch vectors, f (Nc, D) forces on particle
    2, kn, kt (Nc,). Keys: dim, contacts, volume, fabric, fabric4, and
    stress (eq. 12), skew_ratio with f; voigt (eq. 16, Mandel),
    nearest_isotropic, anisotropy, microplane with kn, kt."""

def drive(model: Model, path: Union[str, os.PathLike[str]]) -> dict[str, Any]:
    """A load path (file of docs/paths or its TOML text; its material is
    not used) driven through `model` as by `mohr drive`. Keys: strain,
    stress (steps, ntens) Mandel; strain_tensor, stress_tensor (the CSV's
    tensor components), components, step, segment, iterations, substeps,
    residual, sliding, open; directions, gamma, opening."""
