"""Symmetric positive definite banded systems: Cholesky factor and solve (beam stage helper).

The beam's free-dof tangent stiffness is symmetric with half-bandwidth 3 (each Hermite element
couples 4 consecutive dofs), stored in LAPACK's upper band form ``ab[kd + i - j, j] = K[i, j]``
for max(0, j - kd) <= i <= j (``dpbtrf``, Golub & Van Loan, *Matrix Computations*, 4th ed.,
Algorithm 4.3.5, band Cholesky, O(n kd^2)). The factorisation doubles as the definiteness test:
a pivot that is not positive raises ``numpy.linalg.LinAlgError``.

Three paths, the first available one taken, chosen once per process (results agree to
rounding between them; tested against scipy and a dense solve, benchmarks/bench_banded.py):

1. **numpy's own LAPACK.** numpy's wheels bundle OpenBLAS with LAPACKE (``numpy.libs`` /
   ``numpy/.dylibs``); ``dpbtrf`` / ``dpbtrs`` are called from it through ctypes, for any n:
   no scipy import (0.39-0.45 s on this machine) and no Python loop (factor + solve at 40
   unknowns 57 us against the Python path's 78 us, at 128 unknowns 79 against 223 us;
   benchmarks/bench_banded.py part 1b, another job on the other core). Found by the library's file name
   and the LAPACKE symbol names of the numpy wheels (ILP64 ``scipy_LAPACKE_dpbtrf64_`` and
   older spellings); a numpy built against another BLAS has none, and path 2 serves.
2. **Pure Python** up to SMALL_DOFS unknowns: the factor and the solve as plain loops over
   floats (a few microseconds per row), so a small beam still does not import scipy.linalg.
3. **LAPACK through scipy** above SMALL_DOFS (imported then).
"""

from __future__ import annotations

import ctypes
import glob
import math
import os
from typing import Any

import numpy as np

from cablebend.geometry import FloatArray

#: Half-bandwidth of the beam's stiffness [-].
KD = 3
#: Up to this many unknowns the pure-Python factor and solve run. Measured (this machine,
#: benchmarks/bench_banded.py part 1b, another job on the other core): factor + solve 0.14 ms
#: against LAPACK's 0.10 ms at 40 unknowns (the default 20 elements) and 0.36 ms against
#: 0.13 ms at 128; a default run factors about 100 times, so up to 128 unknowns the Python
#: path costs far less than scipy.linalg's import (0.5 s in the same run).
SMALL_DOFS = 128


class Factor:
    """Upper Cholesky factor U (K = U^T U) of a banded SPD matrix, from ``cholesky``.

    Small systems on the Python path keep the four band rows as lists, (a_j, b_j, c_j, d_j) =
    (U[j-3, j], U[j-2, j], U[j-1, j], U[j, j]), which the pure-Python solve reads without
    conversion; the LAPACK paths LAPACK's band array (``lapack``: column-major, from numpy's
    own LAPACK, which solves with it too).
    """

    __slots__ = ("_back", "_band", "_cols", "_lapack")

    def __init__(
        self,
        band: FloatArray | None = None,
        cols: tuple[list[float], ...] | None = None,
        lapack: _Lapack | None = None,
    ) -> None:
        self._band = band
        self._cols = cols
        self._lapack = lapack
        #: Back substitution's row coefficients U[i, i+1], U[i, i+2], U[i, i+3] (0 past the end).
        self._back: tuple[list[float], list[float], list[float]] | None = None
        if cols is not None:
            a, b, c, _ = cols
            self._back = ([*c[1:], 0.0], [*b[2:], 0.0, 0.0], [*a[3:], 0.0, 0.0, 0.0])

    @property
    def band(self) -> FloatArray:
        """U in the upper band form of the matrix, shape (KD + 1, n) [-]."""
        if self._band is None:
            assert self._cols is not None
            self._band = np.array(self._cols, dtype=np.float64).reshape(KD + 1, -1)
        return self._band


def cholesky(ab: FloatArray) -> Factor:
    """Upper Cholesky factor U (K = U^T U) of a banded SPD matrix [-].

    Column j of U from the columns before it (Golub & Van Loan Alg. 4.3.5 with bandwidth 3),
    with (a_j, b_j, c_j, d_j) = (U[j-3, j], U[j-2, j], U[j-1, j], U[j, j]):
    a_j = K[j-3, j] / d_(j-3), b_j = (K[j-2, j] - c_(j-2) a_j) / d_(j-2),
    c_j = (K[j-1, j] - b_(j-1) a_j - c_(j-1) b_j) / d_(j-1), d_j = sqrt(K[j, j] - a_j^2 - b_j^2 - c_j^2).

    Args:
        ab: The matrix in upper band form, shape (KD + 1, n); the unused top-left entries are
            ignored.

    Raises:
        numpy.linalg.LinAlgError: K is not positive definite (a pivot <= 0 or not finite).
    """
    if ab.shape[0] != KD + 1:
        raise ValueError(f"band of {ab.shape[0]} rows, expected {KD + 1}")
    n = ab.shape[1]
    if n == 0:
        return Factor(cols=([], [], [], []))
    lapack = _numpy_lapack()
    if lapack is not None:
        band = np.array(ab, dtype=np.float64, order="F")  # column-major: LAPACK's ab(KD+1, n)
        info = lapack.pbtrf(_COL_MAJOR, b"U", n, KD, band.ctypes.data, KD + 1)
        if info:  # info > 0: the leading minor of that order is not positive definite
            raise np.linalg.LinAlgError(f"{info}-th leading minor not positive definite")
        return _finite(Factor(band=band, lapack=lapack))
    if n > SMALL_DOFS:
        from scipy.linalg import cholesky_banded

        factor = np.array(cholesky_banded(ab, lower=False, check_finite=False), dtype=np.float64)
        return _finite(Factor(band=factor))
    k0, k1, k2, k3 = ab.tolist()  # k_r[j] = K[j - KD + r, j]
    for r, row in enumerate((k0, k1, k2)):  # the unused corner: K[i, j] with i < 0
        row[: KD - r] = [0.0] * min(KD - r, n)
    a_out: list[float] = []
    b_out: list[float] = []
    c_out: list[float] = []
    d_out: list[float] = []
    add_a, add_b, add_c, add_d = a_out.append, b_out.append, c_out.append, d_out.append
    sqrt, inf = math.sqrt, math.inf
    # Rolling values of the three previous columns (identity columns before the first one).
    b1 = c1 = c2 = 0.0
    d1 = d2 = d3 = 1.0
    for j, (e0, e1, e2, e3) in enumerate(zip(k0, k1, k2, k3, strict=True)):
        a = e0 / d3
        b = (e1 - c2 * a) / d2
        c = (e2 - b1 * a - c1 * b) / d1
        pivot = e3 - a * a - b * b - c * c
        if not 0.0 < pivot < inf:  # also NaN
            raise np.linalg.LinAlgError(f"{j + 1}-th leading minor not positive definite")
        d = sqrt(pivot)
        add_a(a)
        add_b(b)
        add_c(c)
        add_d(d)
        d3, d2, d1 = d2, d1, d
        c2, b1, c1 = c1, b, c
    cols = (a_out, b_out, c_out, d_out)
    return Factor(cols=cols)


def solve(factor: Factor, rhs: FloatArray) -> FloatArray:
    """x with U^T U x = rhs for the factor of ``cholesky`` (forward, then back substitution) [-].

    ``rhs`` is one vector (n,), the beam's residual. Forward: y_j = (rhs_j - a_j y_(j-3) -
    b_j y_(j-2) - c_j y_(j-1)) / d_j; back: x_i = (y_i - U[i, i+1] x_(i+1) - U[i, i+2] x_(i+2)
    - U[i, i+3] x_(i+3)) / d_i."""
    if factor._lapack is not None and factor._band is not None:
        n = factor._band.shape[1]
        x = np.array(rhs, dtype=np.float64)  # overwritten by the solution
        factor._lapack.pbtrs(_COL_MAJOR, b"U", n, KD, 1, factor._band.ctypes.data, KD + 1, x.ctypes.data, n)
        return x
    if factor._cols is None or factor._back is None:
        from scipy.linalg import cho_solve_banded

        return np.asarray(cho_solve_banded((factor._band, False), rhs, check_finite=False), dtype=np.float64)
    a_col, b_col, c_col, d_col = factor._cols
    y: list[float] = []
    y1 = y2 = y3 = 0.0
    for a, b, c, d, r in zip(a_col, b_col, c_col, d_col, np.asarray(rhs, dtype=np.float64).tolist(), strict=True):
        v = (r - a * y3 - b * y2 - c * y1) / d
        y.append(v)
        y3, y2, y1 = y2, y1, v
    up1, up2, up3 = factor._back
    x1 = x2 = x3 = 0.0
    for i in range(len(y) - 1, -1, -1):
        v = (y[i] - up1[i] * x1 - up2[i] * x2 - up3[i] * x3) / d_col[i]
        y[i] = v
        x3, x2, x1 = x2, x1, v
    return np.array(y, dtype=np.float64)


def _finite(factor: Factor) -> Factor:
    """A LAPACK factor with its unused corner zeroed (LAPACK leaves it as it was), refused if
    not finite (LAPACK lets NaN and inf through; the Python path refuses them as a pivot)."""
    band = factor._band
    assert band is not None
    for j in range(min(KD, band.shape[1])):
        band[: KD - j, j] = 0.0
    if not np.all(np.isfinite(band)):
        raise np.linalg.LinAlgError("the matrix is not finite")
    return factor


#: LAPACKE's matrix layout code for column-major arrays.
_COL_MAJOR = 102
#: LAPACKE band routines of numpy's bundled OpenBLAS (ILP64 first), with their integer type.
_SYMBOLS = (
    ("scipy_LAPACKE_dpbtrf64_", "scipy_LAPACKE_dpbtrs64_", ctypes.c_int64),
    ("LAPACKE_dpbtrf64_", "LAPACKE_dpbtrs64_", ctypes.c_int64),
    ("scipy_LAPACKE_dpbtrf", "scipy_LAPACKE_dpbtrs", ctypes.c_int32),
    ("LAPACKE_dpbtrf", "LAPACKE_dpbtrs", ctypes.c_int32),
)


class _Lapack:
    """dpbtrf / dpbtrs of one loaded library, argument types declared."""

    def __init__(self, trf: Any, trs: Any, integer: Any) -> None:
        trf.restype = integer
        trf.argtypes = [ctypes.c_int, ctypes.c_char, integer, integer, ctypes.c_void_p, integer]
        trs.restype = integer
        trs.argtypes = [ctypes.c_int, ctypes.c_char, integer, integer, integer, ctypes.c_void_p, integer,
                        ctypes.c_void_p, integer]  # fmt: skip
        self.pbtrf, self.pbtrs = trf, trs


_LAPACK: list[_Lapack | None] = []  # [] before the first look, then [found or None]


def _numpy_lapack() -> _Lapack | None:
    """The band routines of the LAPACK that numpy itself ships and has loaded, or None."""
    if not _LAPACK:
        _LAPACK.append(_find_numpy_lapack())
    return _LAPACK[0]


def _find_numpy_lapack() -> _Lapack | None:
    root = os.path.dirname(np.__file__)
    paths = sorted(
        glob.glob(os.path.join(root + ".libs", "*openblas*")) + glob.glob(os.path.join(root, ".dylibs", "*openblas*"))
    )
    for path in paths:
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for trf, trs, integer in _SYMBOLS:
            if hasattr(lib, trf) and hasattr(lib, trs):
                return _Lapack(getattr(lib, trf), getattr(lib, trs), integer)
    return None
