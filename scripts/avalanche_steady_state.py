"""The analytic steady flow of the avalanche scenes
(prm/verification/inclined_plane_avalanche.prm, inclined_plane_steady.prm):
mu(I_v) = mu_s + dmu / (1 + I_0 / I_v) = tan(theta) gives I_v; the packing
is phi_inf(I_v) = phi_c / (1 + sqrt(I_v)), the pore pressure 0, and the
velocity the half-parabola u(y) = u_surface (1 - (1 - y/h)^2) with
u_surface = I_v (rho_s - rho_f) g cos(theta) phi h^2 / (2 rho_f nu_f)."""
import math

# The scenes' values (Pailha & Pouliquen's configuration, Montella et al. 2021).
MU_S, DMU, I_0, PHI_C = 0.425, 0.34, 0.004, 0.585
RHO_S, RHO_F, NU_F, G = 2500.0, 1041.0, 9.22e-5, 9.81
THETA = math.radians(25)

TAN_THETA = math.tan(THETA)
VISCOUS_NUMBER = I_0 * (TAN_THETA - MU_S) / (MU_S + DMU - TAN_THETA)
PHI_INF = PHI_C / (1 + math.sqrt(VISCOUS_NUMBER))


def surface_velocity(phi, h):
    """u_surface (m/s) of a layer of solid fraction phi and height h (m)."""
    return (VISCOUS_NUMBER * (RHO_S - RHO_F) * G * math.cos(THETA) * phi * h * h
            / (2 * RHO_F * NU_F))


def steady_layer(solid_volume, width):
    """(h, u_surface) of the steady layer holding solid_volume (m^2) over
    width (m): phi = phi_inf, h = solid_volume / (phi_inf width)."""
    h = solid_volume / width / PHI_INF
    return h, surface_velocity(PHI_INF, h)
