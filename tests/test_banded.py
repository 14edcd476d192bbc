"""The banded SPD factor and solve (cablebend/banded.py) against LAPACK (scipy) and a dense solve.

Validation sources: scipy.linalg.cholesky_banded / cho_solve_banded (LAPACK dpbtrf / dpbtrs)
and numpy.linalg.solve on the same matrix. Tolerance: the factors agree to a few ulps of the
largest entry (the two evaluate the same sums in a different order), and the solution's
residual stays at rounding (1e-13 of |b| for these well-conditioned matrices).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import cho_solve_banded, cholesky_banded

from cablebend import banded

#: Same sums, different order: a few ulps of the largest factor entry.
FACTOR_RTOL = 1e-14
#: Residual of the solve relative to |b| (condition number of these matrices < 1e2).
RESIDUAL_RTOL = 1e-13


def random_spd(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """A random SPD matrix of half-bandwidth 3 (dense) and its upper band form, whose unused
    top-left corner is filled with garbage that must be ignored."""
    rng = np.random.default_rng(seed)
    offsets = np.abs(np.subtract.outer(np.arange(n), np.arange(n)))
    b = np.where(offsets <= 1, rng.normal(size=(n, n)), 0.0)
    dense = np.where(offsets <= 3, b @ b.T, 0.0) + 8.0 * np.eye(n)
    ab = rng.normal(size=(4, n))
    for j in range(n):
        for i in range(max(0, j - 3), j + 1):
            ab[3 + i - j, j] = dense[i, j]
    return dense, ab


@pytest.fixture(params=["numpy-lapack", "python-or-scipy"])
def path(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> str:
    """Both paths: numpy's bundled LAPACK (skipped where numpy has none) and the fallback (the
    pure-Python loops up to SMALL_DOFS, scipy above)."""
    if request.param == "numpy-lapack":
        if banded._numpy_lapack() is None:
            pytest.skip("this numpy bundles no LAPACKE band routines")
    else:
        monkeypatch.setattr(banded, "_LAPACK", [None])
    return str(request.param)


@pytest.mark.usefixtures("path")
@pytest.mark.parametrize("n", [1, 2, 3, 4, 7, 42, banded.SMALL_DOFS, banded.SMALL_DOFS + 1, 600])
def test_factor_and_solve_equal_lapack_and_a_dense_solve(n: int) -> None:
    dense, ab = random_spd(n, n)
    factor = banded.cholesky(ab)
    reference = cholesky_banded(ab)
    for j in range(min(3, n)):  # LAPACK leaves the unused corner as it was
        reference[: 3 - j, j] = 0.0
    assert np.allclose(factor.band, reference, rtol=0.0, atol=FACTOR_RTOL * np.abs(reference).max())
    rhs = np.random.default_rng(n + 1).normal(size=n)
    x = banded.solve(factor, rhs)
    assert np.linalg.norm(dense @ x - rhs) <= RESIDUAL_RTOL * np.linalg.norm(rhs)
    assert np.allclose(x, cho_solve_banded((reference, False), rhs), rtol=1e-12, atol=0.0)


@pytest.mark.usefixtures("path")
@pytest.mark.parametrize("n", [6, banded.SMALL_DOFS + 5])
def test_indefinite_and_non_finite_matrices_raise(n: int) -> None:
    _, ab = random_spd(n, 3)
    bad = ab.copy()
    bad[3, 4] = -1.0  # a negative diagonal entry: not positive definite
    with pytest.raises(np.linalg.LinAlgError):
        banded.cholesky(bad)
    for where in ((3, 2), (2, 4)):  # a NaN on and off the diagonal, both paths
        bad = ab.copy()
        bad[where] = np.nan
        with pytest.raises(np.linalg.LinAlgError):
            banded.cholesky(bad)
    bad = ab.copy()
    bad[3, 1] = np.inf
    with pytest.raises(np.linalg.LinAlgError):
        banded.cholesky(bad)


def test_the_paths_agree_to_rounding(monkeypatch: pytest.MonkeyPatch) -> None:
    """numpy's LAPACK against the pure-Python loops on the same matrices: the same sums in
    another order."""
    if banded._numpy_lapack() is None:
        pytest.skip("this numpy bundles no LAPACKE band routines")
    for n in (5, 40, banded.SMALL_DOFS):
        _, ab = random_spd(n, 11 * n)
        rhs = np.random.default_rng(n).normal(size=n)
        native = banded.cholesky(ab)
        x_native = banded.solve(native, rhs)
        monkeypatch.setattr(banded, "_LAPACK", [None])
        python = banded.cholesky(ab)
        x_python = banded.solve(python, rhs)
        monkeypatch.undo()
        assert np.allclose(native.band, python.band, rtol=0.0, atol=FACTOR_RTOL * np.abs(python.band).max())
        assert np.allclose(x_native, x_python, rtol=1e-12, atol=0.0)


def test_empty_matrix_has_an_empty_factor() -> None:
    assert banded.cholesky(np.zeros((4, 0))).band.shape == (4, 0)


def test_a_small_beam_does_not_import_scipy() -> None:
    """The default beam (20 elements, 40 unknowns) runs without scipy.linalg (its import costs
    more than a default TC cycle's algebra)."""
    from support import imports_module

    code = (
        "from cablebend.conductor import load_conductor\n"
        "from cablebend.section import SectionLaw\n"
        "from cablebend.hysteresis import HysteresisLaw\n"
        "from cablebend.beam import Beam, make_mesh\n"
        "import numpy as np\n"
        "cable = load_conductor('cardinal').to_cable()\n"
        "law = SectionLaw(cable, 0.26 * cable.rated_tensile_strength, 0.5, 'sts')\n"
        "beam = Beam(HysteresisLaw(law), law.tension, make_mesh(1.0, 20, 0.02))\n"
        "beam.run(np.linspace(0.0, 300.0, 5))\n"
    )
    assert not imports_module(code, "scipy.linalg")


def test_a_large_beam_does_not_import_scipy_where_numpy_bundles_lapack() -> None:
    """With numpy's own LAPACK (numpy's wheels) no mesh size needs scipy.linalg."""
    from support import imports_module

    if banded._numpy_lapack() is None:
        pytest.skip("this numpy bundles no LAPACKE band routines")
    code = (
        "from cablebend.beam import Beam, ConstantSection, make_mesh\n"
        "import numpy as np\n"
        "beam = Beam(ConstantSection(1800.0), 28000.0, make_mesh(1.0, 200, 0.02))\n"
        "beam.run(np.linspace(0.0, 300.0, 3))\n"
    )
    assert not imports_module(code, "scipy.linalg")
