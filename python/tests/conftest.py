import numpy as np
import pytest

import mohr


@pytest.fixture(scope="session")
def model3():
    return mohr.Model.isotropic(dim=3, E=30000.0, nu=0.2, phi=30.0, Y=1.0, H=100.0)


@pytest.fixture(scope="session")
def model2():
    return mohr.Model.isotropic(dim=2, E=30000.0, nu=0.2, phi=30.0, Y=1.0)


def step(model, eps, state_in, notation="mandel"):
    """update_into with every output: (stress, tangent, state_out, branch),
    branch (n, ndir) the branch of each direction's step (0 elastic, 1
    sliding, 2 open)."""
    n, m = eps.shape
    out = (np.empty((n, model.nstate)), np.empty((n, m)), np.empty((n, m, m)), np.empty((n, model.ndir)))
    model.update_into(eps, state_in, out[0], out[1], out[2], branch=out[3], notation=notation)
    return out[1], out[2], out[0], out[3]


def strains(n, ntens, scale=1e-3, seed=0):
    """Random total strains of magnitude ~scale (elastic and plastic points)."""
    return np.random.default_rng(seed).uniform(-scale, scale, (n, ntens))
