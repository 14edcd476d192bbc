"""Peer benchmark: the StS bending test in cablebend against the same scene in OpenSeesPy.

Scene (the bench_beam.py scene): Cardinal at 26 % RTS, mu = 0.5, StS with the default
cumulative criterion, L = 1 m clamped at x = 0, free end loaded by F, one cycle
0 -> +F -> -F -> +F with STEPS load steps per quarter, F putting the clamp at 5 x the
first-slip curvature; the cablebend mesh graded to the clamp.

The OpenSeesPy model is built to be the same discretisation where OpenSees allows it:

* the same nodes; ``dispBeamColumn`` elements (Hermite cubic in w, like cablebend's) with
  three Gauss–Lobatto points (cablebend's integration rule);
* the section law exactly: the moment–curvature response is a ``Parallel`` uniaxial
  material of one ``ElasticPP`` per wire (stiffness lever_j S_j, yield curvatures
  up_j / S_j and -down_j / S_j in the wire's own senses: the StS return map is a Jenkins
  element, which ElasticPP is) plus an ``Elastic`` EI_min, aggregated with a stiff elastic
  axial response (``section Aggregator``);
* the tension H as a constant axial load at the free end (it keeps its direction), with the
  ``PDelta`` transformation. This is the one difference: OpenSees's P-Delta geometric
  stiffness is that of the element chord (H / h), cablebend's the consistent Hermite one
  (H / 30h [36, 3h, ...]); they converge together as the mesh is refined, and the agreement
  figure printed measures the difference;
* ``BandSPD`` system, Newton on the tangent, ``NormUnbalance`` 1e-9 of F (cablebend's
  residual test is 1e-7 of its load scale).

Both run in this process, interleaved, medians of 7 after one warm-up each; model building
is timed with the run for both. OpenSeesPy is optional (``pip install openseespy``; its
Linux wheel ships libblas.so.3 beside its module but does not find it, so it is preloaded
here); without it the script says so and exits 0.

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_peer.py
"""

from __future__ import annotations

import ctypes
import importlib.util
import math
import os
import statistics
import sys
import time

import numpy as np

from cablebend.beam import Beam, load_path, make_mesh
from cablebend.conductor import load_conductor
from cablebend.hysteresis import HysteresisLaw
from cablebend.section import SectionLaw
from cablebend.tables import STEPS


def opensees() -> object | None:
    spec = importlib.util.find_spec("openseespylinux") if sys.platform.startswith("linux") else None
    if spec is not None and spec.origin is not None:
        blas = os.path.join(os.path.dirname(spec.origin), "lib", "libblas.so.3")
        if os.path.exists(blas):
            ctypes.CDLL(blas, mode=ctypes.RTLD_GLOBAL)
    try:
        import openseespy.opensees as ops
    except (ImportError, RuntimeError) as error:
        print(f"OpenSeesPy not available ({error}); nothing to compare. pip install openseespy")
        return None
    return ops


def scene(elements: int) -> tuple[HysteresisLaw, float, np.ndarray, np.ndarray]:
    cable = load_conductor("cardinal").to_cable()
    tension = 0.26 * cable.rated_tensile_strength
    law = SectionLaw(cable, tension, 0.5, "sts")
    lam = math.sqrt(tension / law.ei_max)
    force = 5.0 * law.first_slip_curvature * law.ei_max * lam / math.tanh(lam)
    mesh = make_mesh(1.0, elements, math.sqrt(law.ei_min / tension))
    return HysteresisLaw(law), tension, mesh.x, load_path(force, 1, STEPS).force


def run_cablebend(elements: int) -> np.ndarray:
    section, tension, _, forces = scene(elements)
    cable_mesh = make_mesh(1.0, elements, math.sqrt(section.ei_min / tension))
    return np.asarray(Beam(section, tension, cable_mesh).run(forces).deflection)


def run_opensees(ops: object, elements: int) -> np.ndarray:
    o: object = ops
    section, tension, x, forces = scene(elements)
    o.wipe()  # type: ignore[attr-defined]
    o.model("basic", "-ndm", 2, "-ndf", 3)  # type: ignore[attr-defined]
    for i, xi in enumerate(x):
        o.node(i + 1, float(xi), 0.0)  # type: ignore[attr-defined]
    o.fix(1, 1, 1, 1)  # type: ignore[attr-defined]
    tags = []
    tag = 1
    for s, up, down, lever in zip(section.stick, section.up, section.down, section.lever, strict=True):
        stiffness = float(lever * s)  # the wire's stick EI [N m^2]
        if stiffness <= 0.0:
            continue
        plus, minus = (up / s, -down / s) if s > 0 else (down / -s, -up / -s)  # yield curvatures [1/m]
        if math.isfinite(plus) and math.isfinite(minus):
            o.uniaxialMaterial("ElasticPP", tag, stiffness, float(plus), float(minus))  # type: ignore[attr-defined]
        else:
            o.uniaxialMaterial("Elastic", tag, stiffness)  # type: ignore[attr-defined]
        tags.append(tag)
        tag += 1
    o.uniaxialMaterial("Elastic", tag, float(section.ei_min))  # type: ignore[attr-defined]
    tags.append(tag)
    moment_tag, axial_tag = tag + 1, tag + 2
    o.uniaxialMaterial("Parallel", moment_tag, *tags)  # type: ignore[attr-defined]
    o.uniaxialMaterial("Elastic", axial_tag, 1e3 * tension)  # type: ignore[attr-defined]
    o.section("Aggregator", 1, axial_tag, "P", moment_tag, "Mz")  # type: ignore[attr-defined]
    o.beamIntegration("Lobatto", 1, 1, 3)  # type: ignore[attr-defined]
    o.geomTransf("PDelta", 1)  # type: ignore[attr-defined]
    for e in range(len(x) - 1):
        o.element("dispBeamColumn", e + 1, e + 1, e + 2, 1, 1)  # type: ignore[attr-defined]
    end = len(x)
    o.timeSeries("Constant", 1)  # type: ignore[attr-defined]
    o.pattern("Plain", 1, 1)  # type: ignore[attr-defined]
    o.load(end, tension, 0.0, 0.0)  # type: ignore[attr-defined]
    o.system("BandSPD")  # type: ignore[attr-defined]
    o.numberer("Plain")  # type: ignore[attr-defined]
    o.constraints("Plain")  # type: ignore[attr-defined]
    o.test("NormDispIncr", 1e-13, 100, int(os.environ.get("OPS_PRINT", "0")))  # type: ignore[attr-defined]
    o.algorithm("NewtonLineSearch")  # type: ignore[attr-defined]
    o.integrator("LoadControl", 1.0)  # type: ignore[attr-defined]
    o.analysis("Static")  # type: ignore[attr-defined]
    if o.analyze(1) != 0:  # type: ignore[attr-defined]
        raise RuntimeError("OpenSees: the tension step did not converge")
    o.loadConst("-time", 0.0)  # type: ignore[attr-defined]
    times = list(range(len(forces) + 1))
    o.timeSeries("Path", 2, "-time", *times, "-values", 0.0, *map(float, forces))  # type: ignore[attr-defined]
    o.pattern("Plain", 2, 2)  # type: ignore[attr-defined]
    o.load(end, 0.0, 1.0, 0.0)  # type: ignore[attr-defined]
    o.integrator("LoadControl", 1.0)  # type: ignore[attr-defined]
    o.analysis("Static")  # type: ignore[attr-defined]
    out = []
    for _ in forces:
        if o.analyze(1) != 0:  # type: ignore[attr-defined]
            raise RuntimeError("OpenSees: a load step did not converge")
        out.append(o.nodeDisp(end, 2))  # type: ignore[attr-defined]
    return np.array(out)


def main() -> None:
    ops = opensees()
    if ops is None:
        return
    print("elements | cablebend StS [ms] | OpenSeesPy [ms] | ratio | max |w_cb - w_ops| / max |w|")
    for elements in (20, 80, 320):
        run_cablebend(elements)
        run_opensees(ops, elements)  # warm-up
        times: dict[str, list[float]] = {"cablebend": [], "opensees": []}
        for _ in range(7):
            for name, action in (("cablebend", run_cablebend), ("opensees", lambda e: run_opensees(ops, e))):
                start = time.perf_counter()
                action(elements)
                times[name].append(time.perf_counter() - start)
        w_cb, w_ops = run_cablebend(elements), run_opensees(ops, elements)
        tc, to = statistics.median(times["cablebend"]), statistics.median(times["opensees"])
        spread = f"({min(times['cablebend']) * 1e3:.0f}-{max(times['cablebend']) * 1e3:.0f} / " \
                 f"{min(times['opensees']) * 1e3:.0f}-{max(times['opensees']) * 1e3:.0f})"  # fmt: skip
        error = float(np.max(np.abs(w_cb - w_ops)) / np.max(np.abs(w_cb)))
        print(f"{elements:8d} | {tc * 1e3:18.1f} | {to * 1e3:15.1f} | {to / tc:5.2f} | {error:.1e}   {spread}")
    print("ratio > 1: cablebend faster. Ranges in brackets: cablebend / OpenSeesPy [ms].")


if __name__ == "__main__":
    main()
