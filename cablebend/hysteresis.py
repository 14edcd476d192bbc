"""Path-dependent section state: StS and TC hysteresis along any curvature history.

Pipeline stage 4. SI units: curvature [1/m], moment [N m], tension [N]. The interface is one
pure function of a committed state and new curvatures, vectorised over many sections:

    update = law.update(state, kappa_new)   # -> moment, tangent, trial state
    state = update.state                    # commit only when the caller accepts it

A trial update never mutates the committed state (all arrays are replaced, not written).
Readings and their justification: docs/hysteresis.md; notes/physics.md §8.

* **StS wire** = elastic–perfectly-plastic element in its tension increment Delta T:
  stiffness S = E A R sin(phi) cos^2(beta) per unit curvature, limits -t_down <= Delta T <= t_up.
  The limits are the wire's own first-loading slip tensions in the two senses of bending,
  |S| kappa_s(phi) and |S| kappa_s(-phi), taken from the monotonic law (either criterion), so
  the first-loading branch is the ``ei`` law exactly in both senses. At every reversal the
  wire re-sticks; a clipped trial is the exact return map, so slip onsets inside a step are
  located exactly and the state does not depend on the step size.
* **Compatible TC wire** (layers >= 2, the default): the series wire–contact element of
  ``cablebend.series`` (Mindlin virgin curves with per-sense capacities, Mindlin–Deresiewicz
  branches, Masing memory, gross slip), driven by t = S kappa; admissible on any path
  (docs/hysteresis.md §2, docs/model.md §6).
* **TC wire, paper reading** (layers >= 2, ``--tc-reading paper``): Delta T = c + S kappa - sgn(S) F mu p(kappa) h with
  F = E A sin(beta) D / R (Eqs. (15)–(18)), p the pressure per radian of Eqs. (6)/(13) and h
  the normalised Mindlin–Deresiewicz contact displacement, a function of the load ratio
  y = b + G (kappa - kappa_ref) / (mu p(kappa)) (Eq. (14) over mu P; b = kappa_ref = 0 until
  the first gross slip, then the slip point of the last re-stick). h follows the
  virgin curve h = sgn(y)(1 - (1 - |y|)^(2/3)) and, from a reversal point (y_r, h_r) in the
  direction d, the Mindlin–Deresiewicz branch h = h_r + 2 d (1 - (1 - |y - y_r|/2)^(2/3));
  a stack of reversal points per contact gives Masing's memory rule (a branch that passes
  the reversal point it started inside closes, nested loops included). At |y| = 1 on the
  envelope the wire slips grossly and keeps its tension (the ``ei`` law's frozen T_elast);
  on reversal it re-sticks with its base at the slip point. For constant p this is exact
  Mindlin–Deresiewicz; with p following the tensions it is the same law in the normalised
  load ratio, which reduces to the monotonic TC law on first loading (docs/hysteresis.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, fields, replace

import numpy as np
from numpy.typing import NDArray

from cablebend import series
from cablebend.geometry import FloatArray
from cablebend.section import SectionLaw, WireSet

IntArray = NDArray[np.int64]

#: Initial depth of the per-contact stack of reversal points; grows on demand.
STACK_DEPTH = 8
#: The same for the series elements of the compatible TC: a symmetric cycle needs 2; nested
#: loops grow it (a reversal copies the stack, so a shallow one is cheaper).
SERIES_STACK_DEPTH = 2
#: Sections per block of a large compatible-TC update: a block's (rows x contacts) temporaries
#: (512 x 28 doubles, 115 kB each) stay in cache. Measured at 10 000 x 61 (series.step alone):
#: 8.2 us per section whole, 5.1 at 512 rows, 5.6 at 256 and 1024, 7.4 at 128 (issue 10).
SERIES_BLOCK = 512
#: Sections per update when the points of branches of few sections run as sections
#: (``one_step_each``): one call's state and temporaries stay bounded (a few MB).
BRANCH_SECTIONS = 4096
#: Relative rounding floor of a loop-area sum (1600 terms of ~1e-16 relative error each,
#: with a wide margin): smaller |energies| are elastic loops, reported as 0 [-].
ENERGY_ROUNDING = 1e-11
#: A pressure below this fraction of the pressure at rest counts as vanished [-].
PRESSURE_FLOOR = 1e-12
#: Smallest 1 - u in the Mindlin derivative (2/3)(1 - u)^(-1/3): keeps the tangent finite.
_TINY = 1e-300


@dataclass(frozen=True)
class SectionState:
    """Committed state of ``n`` sections (arrays are never modified in place).

    Attributes:
        kappa: Curvature of each section (n,) [1/m].
        delta: Tension increment Delta T of every wire (n, W) [N].
        y: Load ratio of each compliant contact (n, C) [-]; this and the fields up to ``depth``
            belong to the TC paper reading (C = 0 for the compatible TC, whose contacts are
            ``contacts``).
        h: Normalised Mindlin displacement (n, C) [-].
        base: b, the load ratio at the last re-stick (0 before any gross slip) (n, C) [-].
        kappa_ref: Curvature of the last re-stick (0 before any gross slip) (n, C) [1/m].
        offset: c in Delta T = c + S kappa - sgn(S) F mu p h (n, C) [N].
        pressure: p at the committed curvature (n, C) [N/rad].
        branch_p: Constant pressure normalising y on a branch that starts at a gross-slip
            point (calibrated so that the opposite slip is reached at the wire's fixed slip
            level); 0 where y uses the current p(kappa) (n, C) [N/rad].
        slip: 0 stuck / micro-slip, +1 or -1 gross slip in that sense (n, C).
        direction: Sense of the last curvature change, 0 before any (n,).
        stack_y: Reversal points y_r (n, C, depth) [-]; stack_h: their h_r [-].
        depth: Number of reversal points in use (n, C).
        full_stick: StS sections that have never left full stick (n,) bool; they are
            evaluated by the closed-form linear law M = EI_max kappa. None: all True.
        contacts: Series-element state of the compliant wires (compatible TC), else None; for
            more than 2 x SERIES_BLOCK sections after the first update, a tuple of the states
            of consecutive row blocks of SERIES_BLOCK sections (``series.stack_rows`` joins them).
    """

    kappa: FloatArray
    delta: FloatArray
    y: FloatArray
    h: FloatArray
    base: FloatArray
    kappa_ref: FloatArray
    offset: FloatArray
    pressure: FloatArray
    branch_p: FloatArray
    slip: IntArray
    direction: IntArray
    stack_y: FloatArray
    stack_h: FloatArray
    depth: IntArray
    full_stick: np.ndarray | None = None
    contacts: series.ContactState | tuple[series.ContactState, ...] | None = None


@dataclass(frozen=True)
class SectionUpdate:
    """Result of a trial update: moment, tangent stiffness and the trial state.

    Attributes:
        moment: M of each section (n,) [N m].
        tangent: dM/dkappa for continued motion in the same sense (n,) [N m^2].
        state: The trial state (commit it by using it as the next committed state).
    """

    moment: FloatArray
    tangent: FloatArray
    state: SectionState


def _return_map(
    trial: FloatArray, stick: FloatArray, up: FloatArray, down: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Elastic-perfectly-plastic return map of StS wires (exact for any step): the trial
    tension increment clipped to [-down, up] [N], and d(Delta T)/dkappa, S inside the limits
    and 0 at them [N m]. ``stick``, ``up``, ``down`` per wire (broadcast over the sections)."""
    low = -down
    # The slope as stick x (inside the limits): a product with the mask, not np.where, which
    # costs about twice as much on the beam's (sections, wires) arrays (issue 10).
    return np.minimum(np.maximum(trial, low), up), stick * ((trial < up) & (trial > low))


def _columns(index: IntArray) -> IntArray | slice:
    """``index`` (increasing column numbers) as a slice when it is a contiguous range: selecting
    columns by a slice is a view, by an index array a gather (issue 10)."""
    if index.size and index[-1] - index[0] + 1 == index.size:
        return slice(int(index[0]), int(index[-1]) + 1)
    return index


def _evolve(state: SectionState, **changes: object) -> SectionState:
    """``dataclasses.replace`` for the hot path: a copy of ``state`` with ``changes``, without
    replace's per-field introspection (SectionState has no __post_init__ or validation)."""
    new = object.__new__(SectionState)
    new.__dict__.update(state.__dict__, **changes)
    return new


def _g(u: FloatArray) -> FloatArray:
    """Mindlin virgin shape 1 - (1 - u)^(2/3), u in [0, 1], without cancellation at small u [-]."""
    with np.errstate(divide="ignore"):
        return np.asarray(-np.expm1((2.0 / 3.0) * np.log1p(-np.clip(u, 0.0, 1.0))), dtype=np.float64)


def _dg(u: FloatArray) -> FloatArray:
    """Derivative (2/3)(1 - u)^(-1/3) of the Mindlin shape [-]."""
    return (2.0 / 3.0) * np.maximum(1.0 - u, _TINY) ** (-1.0 / 3.0)


class HysteresisLaw:
    """The path-dependent version of a :class:`SectionLaw` (StS, TC compatible, TC paper).

    Args:
        law: The monotonic section law whose wires and constants are reused.
    """

    def __init__(self, law: SectionLaw, group: bool = True) -> None:
        self.law = law
        #: Compatible TC: run one series element per group of wires that share a history
        #: (``_group_series``); False runs one per wire (the reference of tests and benchmarks).
        self.group = group
        #: Compatible TC: the compliant wires are series wire–contact elements (series.py).
        self.series = law.model == "tc" and law.options.tc_reading == "compatible"
        wires, mirror = law.wires, law.mirror
        self.ei_min = law.ei_min
        self.ei_max = law.ei_max
        self.stick = wires.stick
        self.lever = wires.lever
        compliant = wires.compliant if law.model == "tc" else np.zeros_like(wires.compliant)
        self.compliant = compliant
        self.plain = ~compliant
        #: Column selections of the plain and compliant wires: slices where the columns are
        #: contiguous (the usual layer order: a view, not a gather, on the hot path).
        self._plain_cols = _columns(np.flatnonzero(self.plain))
        self._plain_count = int(np.count_nonzero(self.plain))
        stick_abs = np.abs(wires.stick)
        with np.errstate(invalid="ignore"):
            up_first = np.where(stick_abs > 0.0, stick_abs * wires.onset, np.inf)
            up_mirror = np.where(stick_abs > 0.0, stick_abs * mirror.onset, np.inf)
        positive = wires.stick > 0.0
        #: StS limits: Delta T <= up, Delta T >= -down [N].
        self.up = np.where(positive, up_first, up_mirror)
        self.down = np.where(positive, up_mirror, up_first)
        with np.errstate(divide="ignore", invalid="ignore"):
            reach = np.where(stick_abs > 0.0, np.minimum(self.up, self.down) / stick_abs, np.inf)
        #: |kappa| below which a section that never slipped is still in full stick [1/m].
        self.stick_limit = float(np.min(reach[self.plain])) if self.plain.any() else math.inf
        self.mu = law.mu
        idx = np.flatnonzero(compliant)
        self.idx = idx
        self._compliant_cols = _columns(idx)
        self.c_stick = wires.stick[idx]
        self.c_sign = np.sign(wires.stick[idx])
        self.c_grad = wires.gradient[idx]
        self.c_relief = wires.relief[idx]
        self.c_lever = wires.lever[idx]
        #: Series-element capacities in the two senses of Delta T and their c (series.py) [N], [-].
        self.c_up = self.up[idx]
        self.c_down = self.down[idx]
        self.c_series = wires.series_c[idx]
        self._group_series()
        self._plus = self._own_frozen(wires, idx)
        level_plus, level_minus = law.frozen_levels() if not self.series else (np.zeros(wires.onset.size),) * 2
        #: Own onsets of the monotonic law for kappa > 0 / kappa < 0 [1/m].
        self.onset_plus = wires.onset[idx]
        self.onset_minus = mirror.onset[idx]
        #: Wires with no tension gradient (cos(phi) = 0): y never moves.
        self.flat = wires.gradient[idx] == 0.0
        #: Tension increment a compliant wire keeps in gross slip for kappa > 0 / kappa < 0 [N].
        self.level_plus = level_plus[idx]
        self.level_minus = level_minus[idx]
        finite = np.concatenate([wires.onset[np.isfinite(wires.onset)], mirror.onset[np.isfinite(mirror.onset)], [0.0]])
        #: Search span for a branch's slip level [1/m].
        self._span = 2.0 * float(np.max(finite)) + 1.0
        self._minus = self._own_frozen(mirror, idx)

    def _group_series(self) -> None:
        """Series elements that share one history (compatible TC; no more model than a section
        needs, issue 10).

        The element of a wire is set by its stick stiffness S, its capacities (Lambda_up,
        Lambda_down) and its c (series.py); in one section every wire sees t = S kappa. Two
        wires with equal (S, Lambda_up, Lambda_down, c) therefore carry identical states
        forever (the wires at phi and pi - phi of a layer: sin phi and every capacity term
        agree), and a wire with (-S, Lambda_down, Lambda_up, c) carries the negated state, the
        element being odd under (t, f, Lambda_up, Lambda_down) -> (-t, -f, Lambda_down,
        Lambda_up) (series.step only ever compares d (t - t_r) and d (f - f_r) with the
        capacity of the sense d; negation is exact in floating point). So one element runs per
        group of the key (|S|, oriented capacities, c), rounded to 12 significant digits: the
        members' keys differ by rounding of their angles (measured up to 9.7e-15 relative on the
        shipped conductors), so results change by that order (tested against ``group=False``:
        2.0e-14 of EI_max at most in the tangent). Cardinal: 54 compliant
        wires, 28 groups (14 with symmetrised capacities).

        Sets s_stick (|S| >= 0), s_up, s_down, s_c per group and, per compliant wire, s_of (its
        group) and s_sign (sgn S, +1 for S = 0) [N m], [N], [N], [-], [-], [-]. Wires with
        S = 0 (on the neutral axis, e.g. ``--phase-deg 0``) form an inert group.
        """
        sign = np.where(self.c_stick < 0.0, -1.0, 1.0)
        key = np.stack([np.abs(self.c_stick), np.where(sign > 0.0, self.c_up, self.c_down),
                        np.where(sign > 0.0, self.c_down, self.c_up), self.c_series], axis=1)  # fmt: skip
        if self.group and key.size:
            rounded = np.array([[float(f"{v:.12g}") for v in row] for row in key.tolist()])
            _, first, of = np.unique(rounded, axis=0, return_index=True, return_inverse=True)
        else:
            first, of = np.arange(key.shape[0]), np.arange(key.shape[0])
        self.s_of = np.asarray(of).ravel()
        self.s_sign = sign
        self.s_stick, self.s_up, self.s_down, self.s_c = (np.ascontiguousarray(key[first, i]) for i in range(4))
        #: 1 for a group that moves with the section, 0 for the inert one (S = 0).
        self._s_moves = (self.s_stick > 0.0).astype(np.int64)
        #: Group -> wire matrices: f @ _s_tension is sgn(S_j) f_(group of j), rate @ _s_slope
        #: is S_j rate_(group of j). One nonzero per column, so each product is the single
        #: rounded f sgn(S_j) or rate S_j plus exact zeros: the same values as a gather and a
        #: multiply, written by one matmul straight into the wires' columns (issue 10: a
        #: gather, a product and a strided assignment cost 3-4x as much on 512-row blocks).
        wires = np.arange(self.s_of.size)
        self._s_tension = np.zeros((self.s_stick.size, self.s_of.size))
        self._s_tension[self.s_of, wires] = self.s_sign
        self._s_slope = np.zeros((self.s_stick.size, self.s_of.size))
        self._s_slope[self.s_of, wires] = self.c_stick
        # A wire on the neutral axis (S = 0) never moves (d = 0) and has infinite capacities;
        # any finite ones serve (series.step then forms no 0 x inf for it).
        inert = self.s_stick == 0.0
        self.s_up = np.where(inert, 1.0, self.s_up)
        self.s_down = np.where(inert, 1.0, self.s_down)

    @staticmethod
    def _own_frozen(wires: WireSet, idx: IntArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """Pressure constants (p0, slope, coef, breaks) with the wire's own tension term frozen
        at its own onset, as the outer layers' terms are at theirs: after gross slip the wire
        keeps T_slip, "the last value of T_stick before the onset" (TC paper, after Eq. (13)).
        Below the onset this is the pressure of the monotonic law unchanged."""
        coef = np.concatenate([wires.p_coef[idx], wires.p_slope[idx][:, None]], axis=1)
        breaks = np.concatenate([wires.p_break[idx], wires.onset[idx][:, None]], axis=1)
        return wires.p0[idx], np.zeros(idx.size), coef, breaks

    # ------------------------------------------------------------------ state
    def symmetrised(self) -> HysteresisLaw:
        """A copy whose slip capacities in the two senses are both their mean (up + down) / 2.

        The stabilised symmetric cycle of an element of capacities (up, down) - a Jenkins
        element, or the series Mindlin-Iwan element, a set of them - has the ranges of a
        symmetric element of capacity (up + down) / 2: it shakes down to elastic when its range
        fits in up + down and slips between both limits otherwise, only shifted by a mean
        (the range rule behind Masing's hypothesis). A beam of such sections under one load
        parameter is then Masing: its cyclic amplitudes are the virgin response of this copy
        (used by ``stress.clamp_sweep``; docs/stress.md, "Masing sweep"). An infinite capacity
        in one sense gives an infinite mean: the element never slips in the cycle.

        Raises:
            ValueError: for the TC paper reading (its branch pressures are not a capacity pair).
        """
        import copy

        if self.law.model == "tc" and not self.series:
            raise ValueError("the TC paper reading has no symmetrised form")
        twin = copy.copy(self)
        mean = 0.5 * (self.up + self.down)
        twin.up = mean
        twin.down = mean
        twin.c_up = mean[self.idx]
        twin.c_down = mean[self.idx]
        twin._group_series()
        stick_abs = np.abs(self.stick)
        with np.errstate(divide="ignore", invalid="ignore"):
            reach = np.where(stick_abs > 0.0, mean / stick_abs, np.inf)
        twin.stick_limit = float(np.min(reach[self.plain])) if self.plain.any() else math.inf
        return twin

    def initial_state(self, sections: int) -> SectionState:
        """Unbent sections (kappa = 0, all wires at T_0, virgin contacts). The compatible TC
        keeps its contacts in ``contacts``: its paper-reading contact fields are (n, 0)."""
        n, w = sections, self.stick.size
        c = 0 if self.series else self.idx.size
        zeros = np.zeros((n, c))
        return SectionState(
            kappa=np.zeros(n), delta=np.zeros((n, w)), y=zeros, h=zeros, base=zeros, kappa_ref=zeros, offset=zeros,
            pressure=np.broadcast_to(self._plus[0][None, :c], (n, c)).copy(), branch_p=zeros,
            slip=np.zeros((n, c), dtype=np.int64), direction=np.zeros(n, dtype=np.int64),
            stack_y=np.zeros((n, c, STACK_DEPTH)), stack_h=np.zeros((n, c, STACK_DEPTH)),
            depth=np.zeros((n, c), dtype=np.int64),
            contacts=series.rest_state(n, self.s_stick.size, SERIES_STACK_DEPTH) if self.series else None,
        )  # fmt: skip

    # ------------------------------------------------------------------ pressure
    def _pressure(self, kappa: FloatArray, cols: IntArray | None) -> tuple[FloatArray, FloatArray]:
        """Pressure per radian p and dp/dkappa of contacts ``cols`` at curvatures ``kappa`` [N/rad].

        p(kappa) is the pressure of the monotonic law (Eqs. (6)/(13)) for kappa >= 0 and that of
        the mirror wire at |kappa| for kappa < 0 (section.SectionLaw.mirror). ``cols`` gives
        the contact of each entry; ``None`` means kappa has shape (n, C), one column per contact.
        """
        k = np.abs(kappa)
        neg = kappa < 0.0
        values = []
        for p0, slope, coef, brk in (self._plus, self._minus):
            if cols is not None:
                p0, slope, coef, brk = p0[cols], slope[cols], coef[cols], brk[cols]
            p = p0 + slope * k
            dp = slope + np.zeros_like(k)
            for m in range(coef.shape[-1]):  # outer layers (at most N - 1 terms)
                cm, bm = coef[..., m], brk[..., m]
                p = p + cm * np.minimum(k, bm)
                dp = dp + np.where(k < bm, cm, 0.0)
            values.append((p, dp))
        p = np.where(neg, values[1][0], values[0][0])
        dp = np.where(neg, -values[1][1], values[0][1])
        return p, dp

    def _load_ratio(
        self, kappa: FloatArray, cols: IntArray | None, base: FloatArray, kappa_ref: FloatArray, branch_p: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """y = b + G (kappa - kappa_ref) / (mu p), dy/dkappa, p and dp/dkappa [-], [m], [N/rad].

        p is the current pressure p(kappa), or the constant ``branch_p`` where that is > 0.
        Where the pressure has vanished (p <= 0) the ratio is infinite: the contact slides.
        """
        p, dp = self._pressure(kappa, cols)
        grad = self.c_grad if cols is None else self.c_grad[cols]
        arm = kappa - kappa_ref
        fixed = branch_p > 0.0
        p_used = np.where(fixed, branch_p, p)
        dp_used = np.where(fixed, 0.0, dp)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(p_used > 0.0, grad * arm / (self.mu * p_used), np.sign(arm) * np.inf)
            ratio = np.where(arm == 0.0, 0.0, ratio)
            dy = np.where(p_used > 0.0, grad * (p_used - arm * dp_used) / (self.mu * p_used * p_used), 0.0)
        return base + ratio, dy, p, dp

    def _crossing(
        self, k0: FloatArray, k1: FloatArray, cols: IntArray, g: Callable[[FloatArray], FloatArray]
    ) -> FloatArray:
        """First curvature from k0 towards k1 where g(kappa) >= 0, exactly [1/m].

        Every g used here is piecewise linear in kappa with kinks only where the pressure p
        has them (at 0 and at the outer layers' onsets, on either side), so g is evaluated at
        every kink inside the step and the root is the linear interpolation on the segment
        where it changes sign: exact to rounding, whatever the step size. Returns k1 where g
        stays negative.
        """
        m = k0.size
        brk_plus = self._plus[3][cols]
        brk_minus = self._minus[3][cols]
        lo, hi = np.minimum(k0, k1), np.maximum(k0, k1)
        candidates = np.concatenate([k0[:, None], k1[:, None], np.zeros((m, 1)), brk_plus, -brk_minus], axis=1)
        inside = (candidates >= lo[:, None]) & (candidates <= hi[:, None]) & np.isfinite(candidates)
        candidates = np.sort(np.where(inside, candidates, k1[:, None]), axis=1)
        candidates = np.where((k1 < k0)[:, None], candidates[:, ::-1], candidates)  # in the sense of motion
        values = g(candidates)
        beyond = values >= 0.0
        first = np.where(beyond.any(axis=1), np.argmax(beyond, axis=1), candidates.shape[1] - 1)
        prev = np.maximum(first - 1, 0)
        rows = np.arange(m)
        ka, kb = candidates[rows, prev], candidates[rows, first]
        ga, gb = values[rows, prev], values[rows, first]
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.where(gb != ga, ka - ga * (kb - ka) / (gb - ga), kb)
        root = np.where(first == 0, ka, root)
        return np.asarray(np.clip(np.where(np.isfinite(root), root, kb), lo, hi), dtype=np.float64)

    def _slip_onset(
        self,
        k0: FloatArray,
        k1: FloatArray,
        cols: IntArray,
        base: FloatArray,
        kappa_ref: FloatArray,
        branch_p: FloatArray,
        target: FloatArray,
    ) -> FloatArray:
        """Curvature in [k0, k1] where the load ratio y reaches ``target`` (+-1) [1/m].

        y = target  <=>  g = sign(t) G (kappa - kappa_ref) - mu |t - b| p(kappa) = 0 (y - t has the
        sign of g for p > 0, and g >= 0 wherever the pressure has vanished). With a constant
        branch pressure y is linear in kappa and the root is closed-form.
        """
        with np.errstate(divide="ignore", invalid="ignore"):
            linear = kappa_ref + (target - base) * self.mu * branch_p / self.c_grad[cols]
        lo, hi = np.minimum(k0, k1), np.maximum(k0, k1)
        linear = np.clip(np.where(np.isfinite(linear), linear, k1), lo, hi)
        general = self._slip_onset_general(k0, k1, cols, base, kappa_ref, target)
        return np.where(branch_p > 0.0, linear, general)

    def _slip_onset_general(
        self,
        k0: FloatArray,
        k1: FloatArray,
        cols: IntArray,
        base: FloatArray,
        kappa_ref: FloatArray,
        target: FloatArray,
    ) -> FloatArray:
        """:meth:`_slip_onset` for y normalised by the current pressure p(kappa) [1/m]."""
        grad = self.c_grad[cols][:, None]
        scale = (self.mu * np.abs(target - base))[:, None]
        sense = np.sign(target)[:, None]
        ref = kappa_ref[:, None]

        def g(kappa: FloatArray) -> FloatArray:
            p, _ = self._pressure(kappa, cols[:, None])
            return np.asarray(sense * grad * (kappa - ref) - scale * p, dtype=np.float64)

        return self._crossing(k0, k1, cols, g)

    def _level_reach(
        self,
        k_r: FloatArray,
        cols: IntArray,
        offset: FloatArray,
        sense: FloatArray,
        level: FloatArray,
        h: FloatArray | None = None,
    ) -> FloatArray:
        """Curvature beyond k_r (in ``sense``) where offset + S kappa - sgn(S) F mu p(kappa) h
        reaches ``level``, with h = ``sense`` (full slip) unless given; nan if never [1/m]."""
        stick = self.c_stick[cols][:, None]
        mu_f = (self.mu * self.c_relief[cols] * self.c_sign[cols])[:, None]
        sign = (np.sign(self.c_stick[cols]) * sense)[:, None]
        off, lev = offset[:, None], level[:, None]
        disp = (sense if h is None else h)[:, None]

        def g(kappa: FloatArray) -> FloatArray:
            p, _ = self._pressure(kappa, cols[:, None])
            return np.asarray(sign * (off + stick * kappa - mu_f * p * disp - lev), dtype=np.float64)

        far = k_r + sense * self._span
        root = self._crossing(k_r, far, cols, g)
        reached = g(root[:, None])[:, 0] >= -1e-9 * (np.abs(level) + 1.0)
        return np.where(reached & np.isfinite(level), root, np.nan)

    def _pressure_return(self, k0: FloatArray, k1: FloatArray, cols: IntArray) -> FloatArray:
        """Curvature in [k0, k1] where a vanished pressure becomes positive again [1/m].

        "Positive" means above PRESSURE_FLOOR times the pressure at rest: a pressure frozen
        at exactly zero (a wire that slipped when its contact load vanished) is a plateau,
        and the contact comes back where the plateau ends, not at its start.
        """
        floor = (PRESSURE_FLOOR * np.abs(self._plus[0][cols]))[:, None]

        def g(kappa: FloatArray) -> FloatArray:
            p, _ = self._pressure(kappa, cols[:, None])
            return np.asarray(p - floor, dtype=np.float64)

        return self._crossing(k0, k1, cols, g)

    # ------------------------------------------------------------------ update
    def update(self, state: SectionState, kappa_new: FloatArray) -> SectionUpdate:
        """Trial update of every section from its committed state to ``kappa_new``.

        Args:
            state: Committed state (not modified).
            kappa_new: New curvature of each section, shape (n,) [1/m].
        """
        k1 = np.asarray(kappa_new, dtype=np.float64)
        k0 = state.kappa
        dk = k1 - k0
        sense = np.sign(dk).astype(np.int64)
        moving = sense != 0
        direction = np.where(moving, sense, state.direction)

        if self.idx.size == 0:
            return self._update_sts(state, k1, dk, direction)
        if self.series:
            return self._update_with_series(state, k1, dk, sense, moving, direction)
        # StS wires: elastic-perfectly-plastic return map (exact for any step).
        delta, slope = _return_map(state.delta + self.stick[None, :] * dk[:, None], self.stick, self.up, self.down)
        delta = np.where(self.plain[None, :], delta, state.delta)
        slope = np.where(self.plain[None, :], slope, 0.0)

        d_c, s_c, new = self._update_contacts(state, k0, k1, sense, moving)
        delta[:, self.idx] = d_c
        slope[:, self.idx] = s_c
        moment = self.ei_min * k1 + delta @ self.lever
        tangent = self.ei_min + slope @ self.lever
        final = replace(new, kappa=k1, delta=delta, direction=direction)
        return SectionUpdate(moment, tangent, final)

    def _update_sts(self, state: SectionState, k1: FloatArray, dk: FloatArray, direction: IntArray) -> SectionUpdate:
        """StS update. No more model than a section needs: a section that has never left full
        stick and stays below the first-slip curvature follows the closed-form linear law
        M = EI_max kappa (every wire at Delta T = S kappa); only the others run the wire-by-wire
        elastic–perfectly-plastic return map (benchmarks/bench_hysteresis.py: what it saves).
        When fewer than half the sections are linear, all run the return map on full arrays
        (it gives the linear ones the same numbers to 1e-15; gathering rows would cost more)."""
        n = k1.size
        previous = np.ones(n, dtype=bool) if state.full_stick is None else state.full_stick
        linear = previous & (np.abs(k1) < self.stick_limit)
        if np.count_nonzero(linear) * 2 < n:  # mostly slipping: full arrays beat gathering rows
            # A section in full stick so far holds Delta T = S kappa to rounding already (set by
            # either path), so the committed Delta T is the start for every section.
            delta, slope = _return_map(state.delta + self.stick[None, :] * dk[:, None], self.stick, self.up, self.down)
            moment = self.ei_min * k1 + delta @ self.lever
            tangent = self.ei_min + slope @ self.lever
            return SectionUpdate(moment, tangent, _evolve(state, kappa=k1, delta=delta, direction=direction,
                                                          full_stick=linear))  # fmt: skip
        delta = self.stick[None, :] * k1[:, None]
        moment = self.law.ei_max * k1
        tangent = np.full(n, self.law.ei_max)
        rows = np.flatnonzero(~linear)
        if rows.size:
            start = state.delta[rows]  # Delta T = S kappa to rounding where still in full stick, as above
            clipped, slope = _return_map(start + self.stick[None, :] * dk[rows, None], self.stick, self.up, self.down)
            delta[rows] = clipped
            moment[rows] = self.ei_min * k1[rows] + clipped @ self.lever
            tangent[rows] = self.ei_min + slope @ self.lever
        final = _evolve(state, kappa=k1, delta=delta, direction=direction, full_stick=linear)
        return SectionUpdate(moment, tangent, final)

    def _update_with_series(
        self, state: SectionState, k1: FloatArray, dk: FloatArray, sense: IntArray, moving: np.ndarray,
        direction: IntArray,
    ) -> SectionUpdate:  # fmt: skip
        """Compatible TC update: the plain wires' elastic-perfectly-plastic return map on their
        own columns, the compliant ones' series elements (``_update_series``); lean by
        construction (issue 10: one pass per quantity, no whole-width selections).

        More than 2 x SERIES_BLOCK sections run in blocks of SERIES_BLOCK rows, so that the
        temporaries stay in cache: every quantity of a section depends on that section's own
        values only, so the blocks give the same numbers to the bit (tested). Their contacts
        stay a tuple of row blocks (``SectionState.contacts``; ``series.stack_rows`` joins
        them)."""
        n = k1.size
        delta = np.empty((n, self.stick.size))
        slope = np.empty((n, self.stick.size))
        moment = np.empty(n)
        tangent = np.empty(n)
        contacts = state.contacts
        assert contacts is not None
        # One block of all rows, or blocks of SERIES_BLOCK rows; a blocked trial keeps its contacts
        # as the tuple of row blocks (no concatenation: on 10 000 sections it cost as much as a
        # third of the update), which the next update reads block by block.
        spans = [slice(a, min(a + SERIES_BLOCK, n)) for a in range(0, n, SERIES_BLOCK)] if n > 2 * SERIES_BLOCK else []
        if isinstance(contacts, tuple) and [b.f.shape[0] for b in contacts] != [r.stop - r.start for r in spans]:
            contacts = series.stack_rows(contacts)  # blocked by another SERIES_BLOCK
        if isinstance(contacts, tuple):
            blocks = contacts
        else:
            blocks = tuple(series.row_block(contacts, r) for r in spans) if spans else (contacts,)
        parts = tuple(
            self._series_rows(
                state.delta[r], block, state.direction[r], k1[r], dk[r], sense[r], moving[r], delta[r], slope[r],
                moment[r], tangent[r],
            )
            for r, block in zip(spans or [slice(None)], blocks, strict=True)
        )  # fmt: skip
        trial = parts if spans else parts[0]
        final = _evolve(state, kappa=k1, delta=delta, direction=direction, contacts=trial)
        return SectionUpdate(moment, tangent, final)

    def _series_rows(
        self, delta0: FloatArray, contacts: series.ContactState, last: IntArray, k1: FloatArray, dk: FloatArray,
        sense: IntArray, moving: np.ndarray, delta: FloatArray, slope: FloatArray, moment: FloatArray,
        tangent: FloatArray,
    ) -> series.ContactState:  # fmt: skip
        """``_update_with_series`` for one block of sections: writes Delta T, its slope, M and
        dM/dkappa into the given rows (views) [N], [N m], [N m], [N m^2]; returns the contacts."""
        plain = self._plain_cols
        if self._plain_count:
            stick = self.stick[plain]
            trial = delta0[:, plain] + stick[None, :] * dk[:, None]
            delta[:, plain], slope[:, plain] = _return_map(trial, stick, self.up[plain], self.down[plain])
        contacts = self._update_series(contacts, last, k1, sense, moving, delta, slope)
        np.add(self.ei_min * k1, delta @ self.lever, out=moment)
        np.add(self.ei_min, slope @ self.lever, out=tangent)
        return contacts

    def _update_series(
        self, contacts: series.ContactState, last: IntArray, k1: FloatArray, sense: IntArray, moving: np.ndarray,
        delta: FloatArray, slope: FloatArray,
    ) -> series.ContactState:  # fmt: skip
        """Compatible TC: series wire–contact elements (series.step); writes the compliant
        wires' Delta T and d(Delta T)/dkappa into the columns of ``delta`` and ``slope`` [N],
        [N m] and returns the trial contact state. ``last``: each section's committed direction.

        One element per group of wires that share a history (``_group_series``): a group's
        imposed stick increment is t = |S| kappa, so its sense of motion is the section's (0
        for S = 0: inert); wire j of the group carries Delta T_j = sgn(S_j) f and
        d(Delta T_j)/dkappa = S_j df/dt. A section that does not move keeps its state and gets
        the tangent of continued motion in its last sense.
        """
        if np.count_nonzero(moving) == moving.size:  # the common case: no selections
            d = self._s_moves[None, :] * sense[:, None]
            t1 = self.s_stick[None, :] * k1[:, None]
        else:
            last = np.where(last != 0, last, 1)
            d = self._s_moves[None, :] * np.where(moving, sense, last)[:, None]
            t1 = np.where(moving[:, None], self.s_stick[None, :] * k1[:, None], contacts.t)
        f, rate, trial = series.step(contacts, t1, d, self.s_up, self.s_down, self.s_c)
        keep = ~moving[:, None]
        if np.count_nonzero(keep):
            trial = series.keep_rows(keep, contacts, trial)
            f = trial.f
        cols = self._compliant_cols
        if isinstance(cols, slice):  # contiguous columns: the products land in place
            np.matmul(f, self._s_tension, out=delta[:, cols])
            np.matmul(rate, self._s_slope, out=slope[:, cols])
        else:
            delta[:, cols] = f @ self._s_tension
            slope[:, cols] = rate @ self._s_slope
        return trial

    def _update_contacts(
        self, state: SectionState, k0: FloatArray, k1: FloatArray, sense: IntArray, moving: np.ndarray
    ) -> tuple[FloatArray, FloatArray, SectionState]:
        """Mindlin–Deresiewicz update of the compliant wires; returns Delta T, slope, state.

        Order of events inside a step, each located exactly: a contact without pressure at
        the start re-sticks, fresh, where the pressure returns; a contact in gross slip whose
        sense reverses re-sticks with its base at the slip point; a stuck contact that
        reverses pushes a reversal point; loops the new point passes are closed (Masing);
        a contact on the envelope that reaches |y| = 1 slips grossly and keeps its tension.
        """
        n, c = state.y.shape
        delta0 = state.delta[:, self.idx]
        if self.mu == 0.0:  # frictionless: every wire slips at once and carries nothing
            return delta0, np.zeros((n, c)), state
        mu_f = self.mu * self.c_relief[None, :] * self.c_sign[None, :]  # sgn(S) F mu
        stick_c = self.c_stick[None, :]
        # Sense of motion; a section that does not move is evaluated for continued motion in
        # its last sense (its state is kept unchanged, only the tangent uses d).
        last = np.where(state.direction != 0, state.direction, 1)
        d = np.broadcast_to(np.where(moving, sense, last)[:, None].astype(np.float64), (n, c))
        mov = np.broadcast_to(moving[:, None], (n, c))
        k0c = np.broadcast_to(k0[:, None], (n, c))
        k1c = np.broadcast_to(k1[:, None], (n, c))
        slip, base, kref, offset, depth = state.slip, state.base, state.kappa_ref, state.offset, state.depth
        branch_p = state.branch_p
        stack_y, stack_h = state.stack_y.copy(), state.stack_h.copy()
        y0, h0 = state.y, state.h
        start = k0c  # where the contact's motion in this step begins

        # 1. No pressure at the start: the wire is slack, it re-sticks (virgin contact) where
        #    the pressure returns inside the step, or stays as it is.
        slack = mov & (state.pressure <= PRESSURE_FLOOR * np.abs(self._plus[0])[None, :])
        revive = np.zeros((n, c), dtype=bool)
        if slack.any():
            r, q = np.nonzero(slack)
            k_back = self._pressure_return(k0c[r, q], k1c[r, q], q)
            p_end, _ = self._pressure(k1c[r, q], q)
            back = p_end > PRESSURE_FLOOR * np.abs(self._plus[0][q])
            revive[r[back], q[back]] = True
            k_p = np.zeros((n, c))
            k_p[r, q] = k_back
            offset = np.where(revive, delta0 - stick_c * k_p, offset)
            base = np.where(revive, 0.0, base)
            kref = np.where(revive, k_p, kref)
            y0 = np.where(revive, 0.0, y0)
            h0 = np.where(revive, 0.0, h0)
            depth = np.where(revive, 0, depth)
            branch_p = np.where(revive, 0.0, branch_p)
            start = np.where(revive, k_p, start)
            slip = np.where(revive, 0, np.where(slack, d.astype(np.int64), slip))
        # 2. Gross slip reversed: re-stick with the base at the slip point.
        restick = mov & ~slack & (slip != 0) & (slip == -d)
        if restick.any():
            s_f = slip.astype(np.float64)
            offset = np.where(restick, delta0 - stick_c * k0c + mu_f * state.pressure * s_f, offset)
            base = np.where(restick, s_f, base)
            kref = np.where(restick, k0c, kref)
            y0 = np.where(restick, s_f, y0)
            h0 = np.where(restick, s_f, h0)
            stack_y[..., 0] = np.where(restick, s_f, stack_y[..., 0])
            stack_h[..., 0] = np.where(restick, s_f, stack_h[..., 0])
            depth = np.where(restick, 1, depth)
            slip = np.where(restick, 0, slip)
            # Calibrate the branch so that the opposite gross slip comes at the wire's fixed
            # slip level in that sense (no drift of the frozen tensions from cycle to cycle).
            r, q = np.nonzero(restick)
            sense_rq = d[r, q]
            level = np.where(sense_rq > 0.0, self.level_plus[q], self.level_minus[q])
            k_star = self._level_reach(k0c[r, q], q, offset[r, q], sense_rq, level)
            span = np.abs(k_star - k0c[r, q])
            with np.errstate(invalid="ignore"):
                calibrated = np.where(np.isfinite(span), self.c_grad[q] * span / (2.0 * self.mu), 0.0)
            branch_p = branch_p.copy()
            # Where the wire never slips in that sense, normalise by the pressure at the
            # re-stick: a constant keeps y monotone in kappa along the branch (Masing memory).
            fallback = np.maximum(state.pressure[r, q], 1e-300)
            branch_p[r, q] = np.where(span == 0.0, 1e-300, np.where(calibrated > 0.0, calibrated, fallback))
        stuck = slip == 0
        # 3. A stuck contact that changes sense pushes its reversal point.
        was = state.direction[:, None]
        reverse = mov & stuck & ~restick & ~revive & (was == -d) & (was != 0)
        if reverse.any():
            if int(depth.max()) + 1 > stack_y.shape[2]:
                grow = stack_y.shape[2]
                stack_y = np.concatenate([stack_y, np.zeros((n, c, grow))], axis=2)
                stack_h = np.concatenate([stack_h, np.zeros((n, c, grow))], axis=2)
            rows, cc = np.nonzero(reverse)
            stack_y[rows, cc, depth[rows, cc]] = y0[rows, cc]
            stack_h[rows, cc, depth[rows, cc]] = h0[rows, cc]
            depth = np.where(reverse, depth + 1, depth)

        y1, dy1, p1, dp1 = self._load_ratio(k1c, None, base, kref, branch_p)
        # 4. Masing memory rule: close every loop the new point passes.
        for _ in range(stack_y.shape[2] + 1):
            top2 = np.take_along_axis(stack_y, np.maximum(depth - 2, 0)[..., None], axis=2)[..., 0]
            bound = np.where(depth >= 2, top2, -stack_y[..., 0])
            passes = mov & stuck & (depth >= 1) & (d * (y1 - bound) >= 0.0)
            if not passes.any():
                break
            depth = np.where(passes, np.where(depth >= 2, depth - 2, 0), depth)
        top = np.maximum(depth - 1, 0)[..., None]
        y_r = np.take_along_axis(stack_y, top, axis=2)[..., 0]
        h_r = np.take_along_axis(stack_h, top, axis=2)[..., 0]
        on_branch = depth >= 1
        u_branch = np.clip(np.abs(y1 - y_r) / 2.0, 0.0, 1.0)
        u_virgin = np.minimum(np.abs(y1), 1.0)
        h1 = np.where(on_branch, h_r + 2.0 * d * _g(u_branch), np.sign(y1) * _g(u_virgin))
        dh = np.where(on_branch, _dg(u_branch), _dg(u_virgin))
        with np.errstate(invalid="ignore"):
            delta1 = offset + stick_c * k1c - mu_f * p1 * h1
            slope1 = stick_c - mu_f * (dp1 * h1 + p1 * dh * dy1)
        # 5. Gross slip, located exactly inside the step, Delta T frozen there:
        #    - on the envelope where |y| reaches 1;
        #    - a pristine contact (monotonic from kappa = 0, never reversed) at its own onset of
        #      the monotonic law, which also covers onsets set by the pressure or the wire's
        #      own tension vanishing; it then keeps the monotonic law's frozen value exactly;
        #    - a wire with no tension gradient (cos(phi) = 0, y never moves) where its
        #      tension reaches its slip level in the sense of motion.
        new_slip = slip.copy()
        level_d = np.where(d > 0.0, self.level_plus[None, :], self.level_minus[None, :])
        own_d = np.where(d > 0.0, self.onset_plus[None, :], self.onset_minus[None, :])
        pristine = stuck & (depth == 0) & (base == 0.0) & (kref == 0.0) & (branch_p == 0.0)
        by_y = mov & stuck & ~on_branch & (np.abs(y1) >= 1.0)
        by_own = mov & pristine & (d * k1c >= own_d)
        toward = np.sign(self.c_stick)[None, :] * d
        by_level = mov & stuck & ~pristine & self.flat[None, :] & (toward * (delta1 - level_d) >= 0.0)
        onset = by_y | by_own | by_level
        if onset.any():
            r, q = np.nonzero(onset)
            sense_rq = d[r, q]
            far = np.full(r.size, np.inf)
            k_y = far.copy()
            yr = by_y[r, q]
            if yr.any():
                target = np.sign(y1[r, q][yr])
                k_y[yr] = self._slip_onset(
                    start[r, q][yr], k1c[r, q][yr], q[yr], base[r, q][yr], kref[r, q][yr], branch_p[r, q][yr], target
                )
            k_own = np.where(by_own[r, q], sense_rq * own_d[r, q], far * sense_rq)
            k_lvl = far * sense_rq
            lr = by_level[r, q]
            if lr.any():
                k_lvl[lr] = self._level_reach(
                    start[r, q][lr], q[lr], offset[r, q][lr], sense_rq[lr], level_d[r, q][lr], h=h1[r, q][lr]
                )
            k_y = np.where(np.isfinite(k_y), k_y, far * sense_rq)
            stack = np.stack([k_y, k_own, k_lvl], axis=1)
            choice = np.argmin(stack * sense_rq[:, None], axis=1)
            k_star = stack[np.arange(r.size), choice]
            p_star, _ = self._pressure(k_star, q)
            formula = offset[r, q] + self.c_stick[q] * k_star - mu_f[0, q] * p_star * np.sign(y1[r, q])
            delta1 = delta1.copy()
            delta1[r, q] = np.where(choice == 0, formula, level_d[r, q])
            new_slip[r, q] = sense_rq.astype(np.int64)
        sliding = ~stuck  # in gross slip (or slack) in the sense of motion: tension kept
        delta1 = np.where(sliding, delta0, delta1)
        slipping = new_slip != 0
        y1 = np.where(slipping, new_slip.astype(np.float64), y1)
        h1 = np.where(slipping, new_slip.astype(np.float64), h1)
        slope1 = np.where(slipping, 0.0, slope1)
        # A section that does not move keeps its contact state exactly.
        keep = ~mov
        trial = replace(
            state,
            y=np.where(keep, state.y, y1), h=np.where(keep, state.h, h1),
            base=np.where(keep, state.base, base), kappa_ref=np.where(keep, state.kappa_ref, kref),
            offset=np.where(keep, state.offset, offset), pressure=np.where(keep, state.pressure, p1),
            branch_p=np.where(keep, state.branch_p, branch_p),
            slip=np.where(keep, state.slip, new_slip), stack_y=stack_y, stack_h=stack_h,
            depth=np.where(keep, state.depth, depth),
        )  # fmt: skip
        return np.where(keep, delta0, delta1), slope1, trial


@dataclass(frozen=True)
class CyclePath:
    """A cyclic curvature history, one column per section.

    Attributes:
        kappa: Curvatures (steps + 1, n), row 0 the start (kappa = 0) [1/m].
        cycle: Cycle number of each row (0 for the start and the ramp to the mean) [-].
        step: Step number within the whole history [-].
        closed: Per cycle c >= 1, the (first, last) row of its closed part
            mean+K -> mean-K -> mean+K.
    """

    kappa: FloatArray
    cycle: IntArray
    step: IntArray
    closed: tuple[tuple[int, int], ...]


def cycle_path(amplitude: FloatArray, mean: FloatArray, cycles: int, points_per_cycle: int) -> CyclePath:
    """The loading path of ``cablebend loop``: cycle 1 is mean -> mean+K -> mean-K -> mean+K,
    each later cycle mean+K -> mean-K -> mean+K; a ramp 0 -> mean (cycle 0) precedes a
    non-zero mean. ``points_per_cycle`` (a multiple of 4) steps per full cycle.

    Args:
        amplitude: K per section (n,) [1/m].
        mean: Mean curvature per section (n,) [1/m].
        cycles: Number of cycles, >= 1.
        points_per_cycle: Steps per cycle, a multiple of 4.
    """
    quarter = points_per_cycle // 4
    half = 2 * quarter
    t: list[float] = [0.0]
    cyc: list[int] = [0]
    ramp = bool(np.any(mean != 0.0))
    phase_rows: list[tuple[float, float]] = []  # (mean weight, amplitude weight)
    phase_rows.append((0.0, 0.0))
    if ramp:
        for i in range(1, quarter + 1):
            phase_rows.append((i / quarter, 0.0))
            cyc.append(0)
    for i in range(1, quarter + 1):
        phase_rows.append((1.0, i / quarter))
        cyc.append(1)
    closed = []
    for c in range(1, cycles + 1):
        first = len(phase_rows) - 1
        for i in range(1, half + 1):
            phase_rows.append((1.0, 1.0 - 2.0 * i / half))
            cyc.append(c)
        for i in range(1, half + 1):
            phase_rows.append((1.0, -1.0 + 2.0 * i / half))
            cyc.append(c)
        closed.append((first, len(phase_rows) - 1))
    weights = np.array(phase_rows)
    kappa = weights[:, :1] * mean[None, :] + weights[:, 1:] * amplitude[None, :]
    del t
    return CyclePath(kappa, np.array(cyc), np.arange(len(phase_rows)), tuple(closed))


@dataclass(frozen=True)
class History:
    """Moments and tangents of n sections along a curvature history.

    Attributes:
        kappa: (steps + 1, n) [1/m]; moment: (steps + 1, n) [N m]; tangent: [N m^2].
        state: The final committed state.
    """

    kappa: FloatArray
    moment: FloatArray
    tangent: FloatArray
    state: SectionState | None = None


def run_history(law: HysteresisLaw, kappa: FloatArray, state: SectionState | None = None) -> History:
    """Drive sections through the rows of ``kappa``, committing every step. Returns moment and
    tangent at every row.

    Args:
        law: The section law.
        kappa: (steps, n) curvatures [1/m]; from the unbent state, row 0 must be 0.
        state: Committed state to continue from (None: unbent), so that a long history can run
            in blocks with the memory of one block (``history_blocks``), the same numbers.
    """
    steps, n = kappa.shape
    if state is None:
        state = law.initial_state(n)
    moment = np.zeros((steps, n))
    tangent = np.zeros((steps, n))
    for i in range(steps):
        result = law.update(state, kappa[i])
        moment[i], tangent[i], state = result.moment, result.tangent, result.state
    return History(kappa, moment, tangent, state)


def history_blocks(law: HysteresisLaw, kappa: FloatArray, block: int) -> Iterator[History]:
    """``run_history`` of the rows of ``kappa`` in consecutive blocks of at most ``block``
    rows, each continuing from the state the previous one committed (memory of one block)."""
    state = None
    for start in range(0, kappa.shape[0], block):
        part = run_history(law, kappa[start : start + block], state)
        state = part.state
        yield part


def loop_energy(history: History, rows: tuple[int, int]) -> FloatArray:
    """Energy dissipated per unit length in one closed cycle, the loop area ∮ M dkappa [J/m].

    Trapezoidal rule on the committed states between ``rows`` (inclusive); the states are
    exact at every row, so the error is that of the quadrature only, O(step^2).
    """
    a, b = rows
    k = history.kappa[a : b + 1]
    m = history.moment[a : b + 1]
    terms = 0.5 * (m[1:] + m[:-1]) * np.diff(k, axis=0)
    energy = np.sum(terms, axis=0)
    # An elastic loop has zero area; its computed sum is rounding noise of either sign.
    # Below ENERGY_ROUNDING of the summed |terms| the energy is reported as 0 (never < 0).
    floor = ENERGY_ROUNDING * np.sum(np.abs(terms), axis=0)
    return np.asarray(np.where(np.abs(energy) <= floor, 0.0, energy), dtype=np.float64)


def take_sections(state: SectionState, index: IntArray | slice) -> SectionState:
    """The committed states of the sections ``index`` (an index array may take a section
    several times: copies; a slice: views)."""
    contacts = state.contacts
    if isinstance(contacts, tuple):
        contacts = series.stack_rows(contacts)
    if contacts is not None:
        contacts = series.row_block(contacts, index)
    taken = {f.name: getattr(state, f.name) for f in fields(SectionState) if f.name != "contacts"}
    taken = {name: None if value is None else value[index] for name, value in taken.items()}
    return SectionState(**taken, contacts=contacts)


def one_step_each(law: HysteresisLaw, state: SectionState, kappa: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Every point of ``kappa`` (m, n) reached in one step from the committed state of its
    section (column): M and dM/dkappa along monotone branches in a few vectorised updates
    [N m], [N m^2].

    A step's result does not depend on its length: the path inside it is monotone, and the
    reversal bookkeeping, the loops it closes, its return to the virgin curve and its slip
    events are all decided by where the new curvature lies (``series.step``; the paper
    reading's events are located exactly in the step, ``HysteresisLaw._update_contacts``). So
    the m points of a branch from a committed state are m independent sections of one update,
    the same numbers to rounding as m sequential updates (tests/test_hysteresis.py). Few
    sections (n < BRANCH_SECTIONS, where an update's cost is numpy's per-call overhead) run
    BRANCH_SECTIONS // n points per update on one tiled copy of their states; more run one
    update of the n committed states per point (no copy, the cost of a sequential step).

    Args:
        law: The section law.
        state: Committed state of n sections.
        kappa: Curvatures (m, n) [1/m]; each is reached in its own sense from its section's
            committed curvature (a point on the other side of it is a reversal from it).
    """
    kappa = np.asarray(kappa, dtype=np.float64)
    m, n = kappa.shape
    per_call = max(1, min(m, BRANCH_SECTIONS // n))
    if per_call > 1:  # point p of section i at row p * n + i of one tiled copy
        state = take_sections(state, np.tile(np.arange(n), per_call))
    moment, tangent = np.empty((m, n)), np.empty((m, n))
    for first in range(0, m, per_call):
        points = slice(first, min(first + per_call, m))
        count = points.stop - points.start
        rows = state if count == per_call else take_sections(state, slice(0, count * n))
        update = law.update(rows, kappa[points].ravel())
        moment[points], tangent[points] = update.moment.reshape(count, n), update.tangent.reshape(count, n)
    return moment, tangent


def cycle_energies(
    law: HysteresisLaw, amplitudes: FloatArray, cycles: int, points_per_cycle: int, wanted: tuple[int, ...]
) -> tuple[FloatArray, SectionState]:
    """``loop_energy`` of the closed cycles ``wanted`` (numbers from 1) of ``cycle_path(K, 0,
    cycles, points_per_cycle)``, one section per amplitude, without the sequential history [J/m].

    The states at +K and -K are exact after one step each (0 -> K, then -K, K, ... : two steps
    a cycle), and each half of a wanted cycle is a branch from them (``one_step_each``): the
    same rows, trapezoidal rule and rounding floor as ``loop_energy`` on ``run_history``, equal
    to it to rounding (tests/test_hysteresis.py), at a cost of the wanted cycles' points as
    sections of a few updates instead of cycles x points_per_cycle sequential updates.

    Args:
        law: The section law.
        amplitudes: K per section (n,) [1/m].
        cycles, points_per_cycle: As ``cycle_path``.
        wanted: Cycle numbers whose energies are returned, in that order.

    Returns:
        The energies (len(wanted), n) [J/m], NaN where a moment of that loop is not finite, and
        the state after the last cycle (at +K).
    """
    if not all(1 <= number <= cycles for number in wanted):
        raise ValueError(f"wanted cycles {wanted} outside 1 ... {cycles}")
    amplitudes = np.asarray(amplitudes, dtype=np.float64)
    n = amplitudes.size
    path = cycle_path(amplitudes, np.zeros(n), cycles, points_per_cycle)
    start = law.update(law.initial_state(n), amplitudes)  # at +K: the first row of cycle 1
    state, peak = start.state, start.moment
    energies = np.zeros((len(wanted), n))
    for number, (first, last) in enumerate(path.closed, start=1):
        kappa = path.kappa[first : last + 1]
        half = (last - first) // 2
        down = _branch(law, state, kappa[1 : half + 1]) if number in wanted else None
        state = law.update(state, -amplitudes).state  # at -K, the middle row (the state at +K let go)
        if down is not None:
            moment = np.concatenate([peak[None, :], down, _branch(law, state, kappa[half + 1 :])])
            history = History(kappa, moment, np.zeros_like(moment))
            energy = loop_energy(history, (0, kappa.shape[0] - 1))
            # A non-finite moment anywhere on the loop is a NaN energy (never a rounded-off 0).
            energies[wanted.index(number)] = np.where(np.all(np.isfinite(moment), axis=0), energy, np.nan)
        back = law.update(state, amplitudes)  # at +K, the last row
        state, peak = back.state, back.moment
    return energies, state


def _branch(law: HysteresisLaw, state: SectionState, kappa: FloatArray) -> FloatArray:
    """M along the branch ``kappa`` (m, n) that reverses from the committed ``state`` [N m]:
    its first point by one update (the reversal, once per section), the others by
    ``one_step_each`` from there (continued motion: no reversal bookkeeping per point)."""
    first = law.update(state, kappa[0])
    rest, _ = one_step_each(law, first.state, kappa[1:])
    return np.concatenate([first.moment[None, :], rest])


def cycle_energy(law: HysteresisLaw, amplitude: float, points_per_cycle: int) -> float:
    """``cycle_energies`` of cycle 2 of two at one amplitude K [1/m] (the reference of
    ``cablebend bench``'s loop scenes) [J/m]."""
    energies, _ = cycle_energies(law, np.array([amplitude]), 2, points_per_cycle, (2,))
    return float(energies[0, 0])


def masing_departure(law: HysteresisLaw, amplitude: float, points_per_cycle: int = 1600) -> float:
    """Largest departure from Masing's rule on the first unloading from +K, over the peak [-].

    Masing: M = M_r - 2 M_virgin((K - kappa) / 2) on the branch from the reversal point
    (K, M_r) (notes/physics.md §8). Exact for elements with equal, fixed slip limits.
    """
    path = cycle_path(np.array([amplitude]), np.zeros(1), 1, points_per_cycle)
    result = run_history(law, path.kappa)
    a, b = path.closed[0]
    half = a + (b - a) // 2
    kappa = result.kappa[a : half + 1, 0]
    moment = result.moment[a : half + 1, 0]
    virgin = law.law.evaluate((amplitude - kappa) / 2.0).moment
    return float(np.max(np.abs(moment - (moment[0] - 2.0 * virgin))) / abs(moment[0]))
