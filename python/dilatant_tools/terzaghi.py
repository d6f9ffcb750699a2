#!/usr/bin/python3
"""Terzaghi's series for the consolidation of a layer under its own buoyant
weight, as used by prm/verification/terzaghi_consolidation.prm and its plot.

Layer 0 <= y <= H on an impermeable bottom, drained at its top, solid
fraction phi, linear contact pressure p_c = M (phi - phi_pl), Engelund drag
beta = alpha phi^3 rho_f nu_f / d^2 (laminar part only). At t = 0 the grains
touch without load, so the pore fluid carries the buoyant weight:
p(z, 0) = gamma z, z = H - y the depth, gamma = (rho_s - rho_f) g phi. Then

    dp/dt = c_v d2p/dz2,  c_v = M phi (1 - phi)^2 / beta,
    p(z, t) = sum_m b_m sin(l_m z) exp(-l_m^2 c_v t),
    l_m = (2m + 1) pi / (2H),  b_m = 2 gamma (-1)^m / (H l_m^2),

the solid velocity u_s = (1 - phi)^2 / beta dp/dy and u_f = -phi u_s /
(1 - phi) (the mixture flux is zero), and above the layer both are zero.

Run with --prm to print the 'Reference solution' entries of the scene.
"""
import math
import sys

# The scene's values (prm/verification/terzaghi_consolidation.prm).
H = 0.05
phi = 0.6
M = 1e6
rho_s, rho_f, g = 2500.0, 1010.0, 9.81
nu_f, d, alpha = 1.2e-5, 225e-6, 780.0
terms = 40

beta = alpha * phi**3 * rho_f * nu_f / d**2
gamma = (rho_s - rho_f) * g * phi
c_v = M * phi * (1 - phi) ** 2 / beta
mobility = (1 - phi) ** 2 / beta  # u_s = mobility * dp/dy


def coefficients():
    for m in range(terms):
        l = (2 * m + 1) * math.pi / (2 * H)
        yield l, 2 * gamma * (-1) ** m / (H * l * l)


def pressure(z, t):
    return sum(b * math.sin(l * z) * math.exp(-l * l * c_v * t)
               for l, b in coefficients())


def solid_velocity(z, t):
    # dp/dy = -dp/dz
    return -mobility * sum(b * l * math.cos(l * z) * math.exp(-l * l * c_v * t)
                           for l, b in coefficients())


def prm_entries():
    z = f"({H} - y)"
    p = " + ".join(f"{b:.12g}*sin({l:.12g}*{z})*exp({-l * l * c_v:.12g}*t)"
                   for l, b in coefficients())
    dpdy = " + ".join(
        f"{-b * l:.12g}*cos({l:.12g}*{z})*exp({-l * l * c_v:.12g}*t)"
        for l, b in coefficients())
    u_s = f"y <= {H} ? {mobility:.12g}*({dpdy}) : 0"
    u_f = f"y <= {H} ? {-phi / (1 - phi) * mobility:.12g}*({dpdy}) : 0"
    print(f"  set Solid velocity = 0; {u_s}")
    print(f"  set Fluid velocity = 0; {u_f}")
    print(f"  set Pore pressure  = y <= {H} ? {p} : 0")


if __name__ == "__main__":
    if "--prm" in sys.argv:
        prm_entries()
    else:
        print(f"beta = {beta:.6g} kg/m^3/s, gamma = {gamma:.6g} Pa/m, "
              f"c_v = {c_v:.6g} m^2/s, H^2/c_v = {H * H / c_v:.6g} s, "
              f"velocity scale {mobility * gamma:.6g} m/s")
