"""The algorithmic tangent against central differences of the stress.

Tolerance (from the arithmetic): with a step h on a strain of size |e|, the
central difference has a truncation error of order (h/|e|)^2 |C| on a smooth
branch, and a rounding error of about eps_mach |sigma| / h per entry (two
stresses, each rounded to ~eps_mach |sigma|, divided by 2h), times a factor
of the number of directions summed (ndir). A column whose +-h steps change
the branch of any direction is skipped (the stress has a kink there)."""

import numpy as np
import pytest

import mohr
from conftest import step

EPS = np.finfo(float).eps


@pytest.mark.parametrize(
    "kw",
    [
        dict(dim=3, E=30000.0, nu=0.2, phi=30.0, Y=1.0, H=100.0),
        dict(dim=3, E=30000.0, nu=0.2, phi=30.0, Y=0.5, H=0.0, flow="associated"),
        dict(dim=2, E=30000.0, nu=0.2, phi=25.0, Y=1.0, H=50.0),
    ],
)
@pytest.mark.parametrize("notation", ["mandel", "abaqus"])
def test_tangent_is_the_derivative(kw, notation):
    model = mohr.Model.isotropic(**kw)
    m = model.ntens
    rng = np.random.default_rng(42)
    n = 40
    eps = rng.uniform(-2e-3, 2e-3, (n, m))
    s0 = model.initial_state(n)
    sig, c, s1, branches = step(model, eps, s0, notation=notation)
    assert (branches == 1).any(), "some points must slide"
    h = 1e-9
    checked = 0
    for b in range(m):
        de = np.zeros(m)
        de[b] = h
        sp, _, _, bp = step(model, np.ascontiguousarray(eps + de), s0, notation=notation)
        sm, _, _, bm = step(model, np.ascontiguousarray(eps - de), s0, notation=notation)
        same = (bp == branches).all(axis=1) & (bm == branches).all(axis=1)
        fd = (sp - sm) / (2 * h)
        for i in np.nonzero(same)[0]:
            scale = np.abs(c[i]).max()
            tol = model.ndir * EPS * np.abs(sig[i]).max() / h + scale * (h / np.abs(eps[i]).max()) ** 2
            err = np.abs(fd[i] - c[i, :, b]).max()
            assert err <= tol, (i, b, err, tol)
            checked += 1
    assert checked >= n * m // 2
