"""The batch update: shapes, layouts, notations, determinism."""

import numpy as np
import pytest

import mohr
from conftest import step, strains


def test_sizes_and_initial_state(model3, model2):
    assert (model3.dim, model3.ntens, model3.ndir) == (3, 6, 21)
    assert model3.nstate == 21 * 5
    assert (model2.dim, model2.ntens, model2.ndir) == (2, 3, 16)
    assert model2.nstate == 16 * 4
    s = model3.initial_state(4)
    assert s.shape == (4, model3.nstate) and s.dtype == np.float64
    assert s.flags["C_CONTIGUOUS"] and not s.any()


@pytest.mark.parametrize("fixture", ["model2", "model3"])
def test_update_into_matches_update(fixture, request):
    model = request.getfixturevalue(fixture)
    n = 257
    eps = strains(n, model.ntens)
    s0 = model.initial_state(n)
    stress, tangent, s1 = model.update(eps, s0)
    assert stress.shape == (n, model.ntens)
    assert tangent.shape == (n, model.ntens, model.ntens)
    assert s1.shape == (n, model.nstate)
    out_s = np.empty_like(s0)
    out_sig = np.empty((n, model.ntens))
    out_c = np.empty((n, model.ntens, model.ntens))
    model.update_into(eps, s0, out_s, out_sig, out_c)
    assert np.array_equal(out_s, s1) and np.array_equal(out_sig, stress)
    assert np.array_equal(out_c, tangent)
    assert not s0.any(), "state_in is never written"
    # plastic points exist (the strains reach the yield surface), branch codes valid
    _, _, s1b, branch = step(model, eps, s0)
    assert np.array_equal(s1b, s1)
    assert set(np.unique(branch)) <= {0.0, 1.0, 2.0}
    assert (branch == 1).any() and (branch == 0).any()
    # a direction slid or opened exactly where its gamma grew
    assert np.array_equal(branch > 0, model.state_field(s1, "gamma") > 0)


@pytest.mark.parametrize("fixture, notation", [("model2", "mandel"), ("model3", "mandel"), ("model3", "abaqus")])
def test_the_three_paths_give_the_same_bits_from_a_plastic_state(fixture, notation, request):
    """Within the bound the default update_into reads the committed
    variables in place from the rows and runs the unchecked update (the
    bound excludes what the checks refuse); atomic=False checks each row and
    runs the checked update; update allocates and runs the checked update.
    From a state with sliding and open directions (two steps), with and
    without the tangent, all three agree bit for bit."""
    model = request.getfixturevalue(fixture)
    n, m = 301, model.ntens
    eps = strains(n, m, scale=2e-3, seed=5)
    _, _, s1, b1 = step(model, 0.5 * eps, model.initial_state(n), notation=notation)
    assert (b1 > 0).any(), "a plastic committed state"
    stress, tangent, s2 = model.update(eps, s1, notation=notation)
    stress_only, none, s2b = model.update(eps, s1, notation=notation, tangent=False)
    assert none is None and np.array_equal(stress_only, stress) and np.array_equal(s2b, s2)
    for atomic in (True, False):
        out = (np.empty_like(s1), np.empty((n, m)), np.empty((n, m, m)))
        model.update_into(eps, s1, *out, notation=notation, atomic=atomic)
        assert np.array_equal(out[0], s2) and np.array_equal(out[1], stress)
        assert np.array_equal(out[2], tangent)
        out = (np.empty_like(s1), np.empty((n, m)))
        model.update_into(eps, s1, *out, notation=notation, atomic=atomic)
        assert np.array_equal(out[0], s2) and np.array_equal(out[1], stress)


def test_without_tangent_same_stress(model3):
    eps = strains(50, 6)
    s0 = model3.initial_state(50)
    stress, tangent, s1 = model3.update(eps, s0)
    stress2, none, s2 = model3.update(eps, s0, tangent=False)
    assert none is None
    assert np.array_equal(stress, stress2) and np.array_equal(s1, s2)


def test_elastic_step_is_the_elastic_tangent(model3):
    eps = np.full((3, 6), 1e-9)
    stress, tangent, _ = model3.update(eps, model3.initial_state(3))
    c = model3.elastic_tangent()
    for i in range(3):
        assert np.array_equal(tangent[i], c)
    assert np.allclose(stress, eps @ c.T, rtol=1e-13, atol=0)


def test_notations_agree(model3):
    """Abaqus/Kratos in and out equal the Mandel update converted (eq. of the
    notation module: sigma_a = sigma^M/s, gamma = 2 eps)."""
    r2 = np.sqrt(2.0)
    n = 64
    eps_m = strains(n, 6, seed=3)
    s0 = model3.initial_state(n)
    sig_m, c_m, st_m = model3.update(eps_m, s0)
    # Mandel order 11,22,33,23,13,12 -> Abaqus 11,22,33,12,13,23
    perm = {"abaqus": [0, 1, 2, 5, 4, 3], "kratos": [0, 1, 2, 5, 3, 4]}
    scale = np.array([1, 1, 1, r2, r2, r2])
    for name, p in perm.items():
        # gamma = sqrt2 * eps^M; fancy indexing gives Fortran order: make it C
        eps_v = np.ascontiguousarray((eps_m * scale)[:, p])
        sig_v, c_v, st_v = model3.update(eps_v, s0, notation=name)
        assert np.allclose(sig_v, (sig_m / scale)[:, p], rtol=1e-12, atol=1e-12)
        want_c = (c_m / scale[None, :, None] / scale[None, None, :])[:, p][:, :, p]
        assert np.allclose(c_v, want_c, rtol=1e-12, atol=1e-9)
        assert np.allclose(st_v, st_m, rtol=1e-12, atol=1e-18)


def test_repeatable_bitwise(model3):
    eps = strains(1000, 6, seed=5)
    s0 = model3.initial_state(1000)
    a = model3.update(eps, s0)
    b = model3.update(eps, s0)
    for x, y in zip(a, b):
        assert np.array_equal(x, y)


def test_state_carries_the_plastic_strain(model3):
    """Back to zero total strain from a plastic state leaves a residual stress
    (the plastic strain is read from state_in); from the virgin state, none."""
    eps = np.zeros((1, 6))
    eps[0, 5] = 5e-3  # large shear: sliding
    s0 = model3.initial_state(1)
    _, _, s1, branch = step(model3, eps, s0)
    assert (branch[0] == 1.0).any()
    zero = np.zeros((1, 6))
    sig_virgin, _, _ = model3.update(zero, s0)
    sig_back, _, _ = model3.update(zero, s1)
    assert not sig_virgin.any()
    assert np.abs(sig_back).max() > 1e-3


@pytest.mark.parametrize("fixture", ["model2", "model3"])
def test_state_field_views_cover_the_row_in_blocks(fixture, request):
    """One block of columns per variable, in the documented order; each
    field is a view (writing it writes the state), and the blocks tile the
    row exactly."""
    model = request.getfixturevalue(fixture)
    n, nd, d = 5, model.ndir, model.dim
    s = np.arange(n * model.nstate, dtype=np.float64).reshape(n, model.nstate)
    start = 0
    for name, width in [("pl_n", 1), ("pl_t", d), ("gamma", 1)]:
        f = model.state_field(s, name)
        assert f.shape == ((n, nd) if width == 1 else (n, nd, d))
        assert np.shares_memory(f, s)
        want = s[:, start : start + nd * width].reshape(f.shape)
        assert np.array_equal(f, want)
        start += nd * width
    assert start == model.nstate
    model.state_field(s, "gamma")[2, 3] = -1.0
    assert s[2, nd * (1 + d) + 3] == -1.0
    with pytest.raises(ValueError, match="give one of pl_n, pl_t"):
        model.state_field(s, "plastic")
    with pytest.raises(ValueError, match="shape"):
        model.state_field(s[:, :-1].copy(), "gamma")


def test_plastic_state_lands_in_its_fields(model3):
    """A sliding step writes a positive gamma and a non-zero pl_t where the
    branch says sliding, a zero gamma where it says elastic."""
    eps = np.zeros((1, 6))
    eps[0, 5] = 5e-3
    _, _, s1, branch = step(model3, eps, model3.initial_state(1))
    sliding = branch[0] == 1.0
    gamma = model3.state_field(s1, "gamma")[0]
    pl_t = model3.state_field(s1, "pl_t")[0]
    assert sliding.any()
    elastic = branch[0] == 0.0
    assert (gamma[sliding] > 0).all() and (gamma[elastic] == 0).all()
    assert (np.abs(pl_t[sliding]).max(axis=1) > 0).all()
