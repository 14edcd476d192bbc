"""Symmetric positive definite banded systems: Cholesky factor and solve (beam stage helper).

The beam's free-dof tangent stiffness is symmetric with half-bandwidth 3 (each Hermite element
couples 4 consecutive dofs), stored in LAPACK's upper band form ``ab[kd + i - j, j] = K[i, j]``
for max(0, j - kd) <= i <= j (``dpbtrf``, Golub & Van Loan, *Matrix Computations*, 4th ed.,
Algorithm 4.3.5, band Cholesky, O(n kd^2)). The factorisation doubles as the definiteness test:
a pivot that is not positive raises ``numpy.linalg.LinAlgError``.

No more machinery than a mesh needs: up to SMALL_DOFS unknowns the factor and the solve run as
plain Python loops over floats (a few microseconds per row), so a beam run does not import
scipy.linalg, whose import costs about 0.35 s on this machine, more than a whole default TC
cycle's algebra; above it, LAPACK through scipy (imported then). Both give the same factor
to rounding (tested against scipy and a dense solve, benchmarks/bench_banded.py).
"""

from __future__ import annotations

import math

import numpy as np

from cablebend.geometry import FloatArray

#: Half-bandwidth of the beam's stiffness [-].
KD = 3
#: Up to this many unknowns the pure-Python factor and solve run. Measured (this machine,
#: benchmarks/bench_banded.py): about 5 us per unknown against scipy's ~2 us per call plus a
#: 60-100 us call overhead, i.e. 0.2 ms against 0.1 ms at 42 unknowns (the default 20
#: elements) and 0.6 ms at 128; a default run factors about 200 times, so up to 128 unknowns
#: the Python path costs less than scipy.linalg's import.
SMALL_DOFS = 128


def cholesky(ab: FloatArray) -> FloatArray:
    """Upper Cholesky factor U (K = U^T U) of a banded SPD matrix, in the same band form [-].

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
        return np.zeros((KD + 1, 0))
    if n > SMALL_DOFS:
        from scipy.linalg import cholesky_banded

        factor = np.array(cholesky_banded(ab, lower=False, check_finite=False), dtype=np.float64)
        for j in range(KD):  # the unused corner, which LAPACK leaves as it was
            factor[: KD - j, j] = 0.0
        if not np.all(np.isfinite(factor)):  # LAPACK lets NaN and inf through: as the Python path
            raise np.linalg.LinAlgError("the matrix is not finite")
        return factor
    # Three decoupled identity columns before and after make every column interior (no
    # boundary cases): they factor to themselves and couple to nothing.
    pad = [[0.0, 0.0, 0.0, 1.0]] * KD
    body = ab.T.tolist()  # body[j][r] = K[j - KD + r, j]
    for j in range(min(KD, n)):
        body[j][: KD - j] = [0.0] * (KD - j)
    cols = [list(p) for p in pad] + body + [list(p) for p in pad]
    for j in range(KD, n + KD):
        c0, c1, c2, c3 = cols[j]
        pivot = c3 - c0 * c0 - c1 * c1 - c2 * c2
        if not pivot > 0.0 or not math.isfinite(pivot):
            raise np.linalg.LinAlgError(f"{j - KD + 1}-th leading minor not positive definite")
        d = math.sqrt(pivot)
        cols[j][KD] = d
        # Row j of U (Golub & Van Loan Alg. 4.3.5): U[j, j+m] = (K[j, j+m] - sum_k U[k, j] U[k, j+m]) / d
        a, b, e = cols[j + 1], cols[j + 2], cols[j + 3]
        a[2] = (a[2] - c1 * a[0] - c2 * a[1]) / d
        b[1] = (b[1] - c2 * b[0]) / d
        e[0] = e[0] / d
    return np.ascontiguousarray(np.array(cols[KD : n + KD], dtype=np.float64).T)


def solve(factor: FloatArray, rhs: FloatArray) -> FloatArray:
    """x with U^T U x = rhs for the factor of ``cholesky`` (forward, then back substitution) [-].

    ``rhs`` is one vector (n,), the beam's residual."""
    n = factor.shape[1]
    if n > SMALL_DOFS:
        from scipy.linalg import cho_solve_banded

        return np.asarray(cho_solve_banded((factor, False), rhs, check_finite=False), dtype=np.float64)
    cols = factor.T.tolist()
    y = [0.0] * KD + [float(v) for v in rhs] + [0.0] * KD
    for j in range(KD, n + KD):  # U^T y = rhs
        c0, c1, c2, c3 = cols[j - KD]
        y[j] = (y[j] - c0 * y[j - 3] - c1 * y[j - 2] - c2 * y[j - 1]) / c3
    for j in range(n + KD - 1, KD - 1, -1):  # U x = y; the trailing pad is 0
        i = j - KD
        s = y[j]
        if i + 1 < n:
            s -= cols[i + 1][2] * y[j + 1]
        if i + 2 < n:
            s -= cols[i + 2][1] * y[j + 2]
        if i + 3 < n:
            s -= cols[i + 3][0] * y[j + 3]
        y[j] = s / cols[i][KD]
    return np.array(y[KD : n + KD], dtype=np.float64)
