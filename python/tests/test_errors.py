"""Bad input: refused with a message naming the argument and the fix, and
nothing written into the caller's arrays."""

import numpy as np
import pytest

import mohr
from conftest import strains

N = 8


def outputs(model, n=N, fill=7.0):
    return (
        np.full((n, model.nstate), fill),
        np.full((n, model.ntens), fill),
        np.full((n, model.ntens, model.ntens), fill),
    )


def untouched(arrays, fill=7.0):
    return all((a == fill).all() for a in arrays)


@pytest.fixture
def good(model3):
    return strains(N, 6, seed=11), model3.initial_state(N)


@pytest.mark.parametrize(
    "make, kind, words",
    [
        (lambda e: e.astype(np.float32), TypeError, "dtype float32"),
        (lambda e: (e * 1e6).astype(np.int64), TypeError, "dtype int64"),
        (lambda e: np.asfortranarray(e), TypeError, "Fortran-ordered"),
        (lambda e: np.repeat(e, 2, axis=1)[:, ::2], TypeError, "not contiguous"),
        (lambda e: np.repeat(e, 2, axis=0)[::2], TypeError, "not contiguous"),
        (lambda e: e.tolist(), TypeError, "not a NumPy array"),
        (lambda e: e[:, :5].copy(), ValueError, "shape (8, 5)"),
        (lambda e: e.reshape(-1).copy(), ValueError, "shape (48,)"),
    ],
)
def test_bad_strain_refused(model3, good, make, kind, words):
    eps, s0 = good
    out = outputs(model3)
    with pytest.raises(kind, match="strain") as err:
        model3.update_into(make(eps), s0, *out)
    assert words in str(err.value)
    assert "np.ascontiguousarray" in str(err.value) or "expected" in str(err.value)
    assert untouched(out)
    with pytest.raises(kind):
        model3.update(make(eps), s0)


def test_fortran_order_would_be_read_wrong_without_the_check(model3, good):
    """The reason for the check: the same values in Fortran order are a
    different buffer; C-ordered copies give the C result."""
    eps, s0 = good
    f = np.asfortranarray(eps)
    assert not np.array_equal(f.ravel(order="K"), eps.ravel())
    a = model3.update(np.ascontiguousarray(f), s0)[0]
    b = model3.update(eps, s0)[0]
    assert np.array_equal(a, b)


@pytest.mark.parametrize(
    "which, make, kind, words",
    [
        ("state_in", lambda a: a[:, :-1].copy(), ValueError, "state_in has shape"),
        ("state_in", lambda a: a[:-1].copy(), ValueError, "state_in has shape"),
        ("state_in", lambda a: np.asfortranarray(a), TypeError, "state_in is Fortran-ordered"),
        ("state_out", lambda a: a.astype(np.float32), TypeError, "state_out has dtype"),
        ("state_out", lambda a: a[:, :-1].copy(), ValueError, "state_out has shape"),
        ("stress", lambda a: a.T.copy(), ValueError, "stress has shape"),
        ("stress", lambda a: np.asfortranarray(a), TypeError, "stress is Fortran-ordered"),
        ("tangent", lambda a: a[:, :, :5].copy(), ValueError, "tangent has shape"),
        ("tangent", lambda a: np.transpose(a, (0, 2, 1)), TypeError, "tangent is not contiguous"),
    ],
)
def test_bad_state_and_outputs_refused(model3, good, which, make, kind, words):
    eps, s0 = good
    so, sig, c = outputs(model3)
    args = {"state_in": s0, "state_out": so, "stress": sig, "tangent": c}
    args[which] = make(args[which])
    with pytest.raises(kind) as err:
        model3.update_into(eps, args["state_in"], args["state_out"], args["stress"], args["tangent"])
    assert words in str(err.value), str(err.value)
    assert untouched([so, sig, c])


def test_read_only_and_aliased_outputs_refused(model3, good):
    eps, s0 = good
    so, sig, c = outputs(model3)
    sig.flags.writeable = False
    with pytest.raises(ValueError, match="stress cannot be written"):
        model3.update_into(eps, s0, so, sig, c)
    assert untouched([so, sig, c])
    sig.flags.writeable = True
    s_in = s0.copy()
    with pytest.raises(ValueError, match="state_out cannot be written"):
        model3.update_into(eps, s_in, s_in, sig, c)
    assert not s_in.any()
    assert untouched([so, sig, c])


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_strain_writes_nothing(model3, good, bad):
    eps, s0 = good
    eps = eps.copy()
    eps[N - 1, 2] = bad  # the last point: the others were computed
    out = outputs(model3)
    with pytest.raises(ValueError, match=r"strain\[7\]: strain component 2 \(Mandel\) is") as err:
        model3.update_into(eps, s0, *out)
    assert "give a finite strain" in str(err.value)
    assert untouched(out)
    assert not s0.any()


def test_overflow_writes_nothing(model3, good):
    eps, s0 = good
    eps = eps.copy()
    eps[3] = 1e305
    out = outputs(model3)
    with pytest.raises(ValueError, match=r"strain\[3\]: the step to a strain of magnitude 1e305 overflows"):
        model3.update_into(eps, s0, *out)
    assert untouched(out)


def test_the_lowest_failing_point_is_named(model3, good):
    eps, s0 = good
    eps = eps.copy()
    eps[5, 0] = np.nan
    eps[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"^strain\[2\]"):
        model3.update(eps, s0)


@pytest.mark.parametrize(
    "col, value, words",
    # columns: pl_n 0..20, pl_t 21..83, gamma 84..104 (21 directions)
    [(0, np.nan, "must be finite"), (9, np.inf, "must be finite"), (50, -np.inf, "must be finite"), (104, np.nan, "must be finite")],
)
def test_bad_state_values_refused(model3, good, col, value, words):
    eps, s0 = good
    s0 = s0.copy()
    s0[4, col] = value
    out = outputs(model3)
    with pytest.raises(ValueError, match=rf"state_in\[4, {col}\]") as err:
        model3.update_into(eps, s0, *out)
    assert words in str(err.value)
    assert untouched(out)


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(nu=0.3), "material.poisson"),
        (dict(nu=-1.0), "material.poisson"),
        (dict(E=-1.0), "material.young"),
        (dict(E=np.nan), "material.young"),
        (dict(phi=95.0), "material.friction"),
        (dict(phi=0.0), "material.friction"),
        (dict(Y=-1.0), "material.yield"),
        (dict(H=-1e9), "material.hardening"),
        (dict(flow="dilatant"), "material.flow: unknown variant `dilatant`"),
        (dict(rule="lebedev:4"), "lebedev"),
        (dict(rule="circle:32"), "dim = 3, but rule circle:32 is a rule on the circle"),
        (dict(dim=2, rule="bazant-oh:21"), "dim = 2, but rule bazant-oh:21 is a rule on the sphere"),
        (dict(dim=4), "dim = 4: give 2"),
    ],
)
def test_out_of_range_parameters(kwargs, words):
    args = dict(dim=3, E=30000.0, nu=0.2, phi=30.0)
    args.update(kwargs)
    with pytest.raises(ValueError) as err:
        mohr.Model.isotropic(**args)
    assert words in str(err.value), str(err.value)


def test_notation_refused(model3, good):
    eps, s0 = good
    with pytest.raises(ValueError, match='notation = "voigt"'):
        model3.update(eps, s0, notation="voigt")


def test_message_matches_the_cli(tmp_path):
    """The exception text is the CLI's (`mohr drive` on the same material),
    without the `mohr: FILE: ` prefix."""
    import subprocess

    from test_drive import PATHS, mohr_binary

    with pytest.raises(ValueError) as err:
        mohr.Model.isotropic(dim=3, E=30000.0, nu=0.3, phi=30.0)
    text = str(err.value)
    assert text.startswith("material.poisson: ")
    binary = mohr_binary()
    if binary is None:
        pytest.skip("no mohr binary: build it (cargo build --bin mohr) or set MOHR_BIN")
    bad = tmp_path / "bad.toml"
    bad.write_text((PATHS / "simple-shear.toml").read_text().replace("poisson = 0.2", "poisson = 0.3"))
    run = subprocess.run([binary, "drive", str(bad), "--out", str(tmp_path)], capture_output=True, text=True)
    assert run.returncode == 2
    assert run.stderr.strip() == f"mohr: {bad}: {text}"


def test_atomic_false_writes_directly_and_gives_the_same_bits(model3, good):
    eps, s0 = good
    a = outputs(model3)
    b = outputs(model3)
    model3.update_into(eps, s0, *a)
    model3.update_into(eps, s0, *b, atomic=False)
    for x, y in zip(a, b):
        assert np.array_equal(x, y)
    bad = eps.copy()
    bad[0, 0] = np.nan
    with pytest.raises(ValueError, match=r"strain\[0\]"):
        model3.update_into(bad, s0, *outputs(model3), atomic=False)
    assert not s0.any()


def test_large_strains_within_the_bound_are_written_directly_and_finite(model3, good):
    """The default call writes the outputs directly when every input is at
    most the bound of update.rs `within_bound` (for this model about 1e100):
    no step may then overflow, or the outputs would be half-written. Strains
    of 1e90 (and a plastic state carried from them) stay finite and equal
    the allocating update's bits."""
    eps, s0 = good
    big = eps * 1e90 / np.abs(eps).max()
    stress, tangent, s1 = model3.update(big, s0)
    out = outputs(model3)
    model3.update_into(big, s0, *out)
    assert all(np.isfinite(a).all() for a in (stress, tangent, s1))
    assert np.array_equal(out[0], s1) and np.array_equal(out[1], stress) and np.array_equal(out[2], tangent)
    assert (model3.state_field(s1, "gamma") > 1e80).any()
    model3.update_into(big, s1, *out)  # from the large plastic state: still within the bound
    assert all(np.isfinite(a).all() for a in out)


def test_a_model_outside_the_bound_still_writes_nothing_on_error(good):
    """E = 1e20 makes the scale Lambda > 1e19 > (2^-40 f64::MAX)^(1/16)
    (about 4.7e18): no call is within the bound, every call takes the
    scratch path, which gives the same bits and leaves the outputs
    untouched on an error."""
    eps, s0 = good
    ref = mohr.Model.isotropic(dim=3, E=30000.0, nu=0.2, phi=30.0, Y=1.0, H=100.0)
    soft = mohr.Model.isotropic(dim=3, E=1e20, nu=0.2, phi=30.0, Y=1.0, H=100.0)
    for model in (ref, soft):
        stress, tangent, s1 = model.update(eps, s0)
        out = outputs(model)
        model.update_into(eps, s0, *out)
        assert np.array_equal(out[0], s1) and np.array_equal(out[1], stress) and np.array_equal(out[2], tangent)
    bad = eps.copy()
    bad[3] = 1e290
    out = outputs(soft)
    with pytest.raises(ValueError, match="overflows"):
        soft.update_into(bad, s0, *out)
    assert untouched(out)


def test_branch_output_checked_and_written_only_on_success(model3, good):
    """The optional branch output (n, ndir): refused with the shape it needs,
    untouched on an error like every output, and on the scratch path (a
    model outside the bound) the same codes as on the direct path."""
    eps, s0 = good
    out = outputs(model3)
    with pytest.raises(ValueError, match=r"branch has shape .* \(n, ndir\) = \(%d, 21\)" % N):
        model3.update_into(eps, s0, *out, branch=np.zeros((N, 20)))
    br = np.full((N, model3.ndir), 7.0)
    bad = eps.copy()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"strain\[2\]"):
        model3.update_into(bad, s0, *out, branch=br)
    assert untouched(out) and untouched([br])
    model3.update_into(eps, s0, *out, branch=br)
    assert set(np.unique(br)) <= {0.0, 1.0, 2.0} and (br == 1.0).any()
    soft = mohr.Model.isotropic(dim=3, E=1e20, nu=0.2, phi=30.0, Y=1.0, H=100.0)
    a, b = np.full((N, 21), 7.0), np.full((N, 21), 7.0)
    big = eps * 1e15
    soft.update_into(big, s0, *outputs(soft), branch=a)
    soft.update_into(big, s0, *outputs(soft), branch=b, atomic=False)
    assert np.array_equal(a, b) and (a == 1.0).any()
