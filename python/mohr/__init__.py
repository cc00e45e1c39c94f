"""mohr from Python: certified quadrature rules, the elasto-plastic
microplane models of Kuhl, D'Addetta, Herrmann & Ramm (2000, eqs. 59-68) and
their batch material update on NumPy arrays.

    >>> import numpy as np, mohr
    >>> model = mohr.Model.isotropic(dim=3, E=30000.0, nu=0.2, phi=30.0)
    >>> state = model.initial_state(2)
    >>> strain = np.zeros((2, model.ntens)); strain[:, 0] = -1e-4
    >>> stress, tangent, state_new = model.update(strain, state)

State layout: a float64 array (n, nstate), nstate = ndir * (2 + dim); one
block of columns per variable: [pl_n x ndir][pl_t x ndir*dim][gamma x ndir]
(what the next step reads). Model.state_field(state, name) is a view of one
variable; Model.update_into(..., branch=b) writes the branch of each
direction's step (0 elastic, 1 sliding, 2 open) into b (n, ndir).
"""

from ._mohr import Model, Rule, _cpu_seconds, _native_benchmark, drive, homogenize, rules

__all__ = ["Model", "Rule", "drive", "homogenize", "rules"]
