"""Symbols used in the code and the docs, with units (rendered to docs/nomenclature.md)."""

from __future__ import annotations

#: (symbol, code name, meaning, SI unit)
NOMENCLATURE: tuple[tuple[str, str, str, str], ...] = (
    ("i", "layer", "layer index, 0 = core ... N = outer", "-"),
    ("n_i", "wire_count", "wires in layer i", "-"),
    ("d_i, r_i", "wire_diameter", "wire diameter, radius", "m"),
    ("A_i", "wire_area", "wire cross-section pi d^2 / 4", "m^2"),
    ("E_i, G_i, nu_i", "youngs_modulus, shear_modulus, poisson_ratio", "elastic constants of the wire", "Pa, Pa, -"),
    ("beta_i", "lay_angle", "lay angle from the cable axis", "rad"),
    ("R_i", "lay_radius", "radius of the wire axes", "m"),
    ("phi_ij", "phi", "angle of wire j of layer i from the neutral axis", "rad"),
    ("H", "tension", "cable tension", "N"),
    ("T_0i", "initial_tension", "wire tension at zero curvature, Eq. (1)", "N"),
    ("Delta T", "delta", "wire tension increment T - T_0", "N"),
    (
        "p_i, P_0i",
        "pressure_per_radian, contact_force",
        "radial pressure per radian of wire path; contact force",
        "N/rad, N",
    ),
    (
        "npc, Delta phi_i",
        "contacts_per_lay_length, contact_angle",
        "contacts per lay length, Eq. (4); 2 pi / npc",
        "-, rad",
    ),
    ("A_cp, B_cp", "a_cp, b_cp", "Hertz relative-curvature constants, Eqs. (9)-(10)", "1/m"),
    ("a, b", "semi_axis_a, semi_axis_b", "contact ellipse semi-axes", "m"),
    ("R_cY", "bearing_yield", "bearing yield strength of a contact pair", "Pa"),
    ("eta", "eta", "elliptical Mindlin factor", "-"),
    ("D", "mindlin_constant", "delta u = D mu P (1 - (1 - Q/(mu P))^(2/3)), Eq. (15)", "m/N"),
    ("Q, mu", "-, mu", "tangential contact force, Eq. (14); friction coefficient", "N, -"),
    ("kappa, kappa_s", "curvature, onset", "cable curvature; a wire's gross-slip onset curvature", "1/m"),
    ("M", "moment", "bending moment of the section", "N m"),
    ("EI_min, EI_max", "ei_min, ei_max", "stiffness bounds, Eqs. (11), (19)", "N m^2"),
    ("S, G", "stick, gradient", "E A R sin(phi) cos^2(beta); E A R cos^2(beta) |cos(phi)|", "N m"),
    ("y, h", "y, h", "contact load ratio Q/(mu P); normalised Mindlin displacement", "-"),
    ("t+, t-", "up, down", "StS slip levels of Delta T in the two senses", "N"),
    (
        "t, f, u",
        "t, f, -",
        "series element: imposed stick increment S kappa, wire tension increment, relief t - f",
        "N",
    ),
    ("Lambda_up, Lambda_down", "c_up, c_down", "series-element capacities (gross-slip Delta T) in the two senses", "N"),
    ("c, lambda", "series_c, compliance_scale", "relief at gross slip per unit capacity; compliance scale", "-, -"),
    ("k Delta phi", "smear / 1.5", "compatible-reading relief factor c_lin E A sin(beta) Delta phi / R", "-"),
    ("Y_b, x, p", "yb, x, -", "bending amplitude (peak to peak) at x from the clamp; sqrt(T / EI)", "m, m, 1/m"),
    ("K, sigma_a", "ps_factor, -", "Poffenberger-Swart factor; idealised outer-wire stress amplitude", "Pa/m, Pa"),
    ("F, L, L2", "force, length, span_beyond", "transverse load, its distance from the clamp, span beyond", "N, m, m"),
    ("w, lambda", "deflection, -", "transverse deflection; sqrt(H / EI)", "m, 1/m"),
    ("E (energy)", "energy_j_per_m", "energy dissipated per cycle and unit length, loop area", "J/m"),
)


def render() -> str:
    """The markdown table of docs/nomenclature.md."""
    lines = [
        "# Nomenclature",
        "",
        'Generated from `cablebend/nomenclature.py` (`python -c "from cablebend.nomenclature import render; '
        'print(render())" > docs/nomenclature.md`); a test checks it is current. SI inside the code; units '
        "appear in TOML keys and CSV headers at the edges.",
        "",
        "| symbol | code name | meaning | unit |",
        "|---|---|---|---|",
    ]
    lines += [f"| {s} | `{c}` | {m} | {u} |" for s, c, m, u in NOMENCLATURE]
    return "\n".join(lines) + "\n"
