// The closures of the granular rheology and dilatancy law, as pure
// functions, against hand values: inside each law, at its guard and beyond.
// Defaults: the paper's Rondon values (mu_s 0.425, dmu 0.34, I_0 0.004,
// phi_c 0.57, phi_rcp 0.625, E 100 Pa, K1 40, K2 1, delta_max 0.4,
// lambda_r 1e-6 1/s, nu_s,max 1e5 m^2/s, p floor 0.5 Pa) and guards
// (contact 5e-3 below phi_rcp, p_inf distance 1e-2, mixture gap 1e-2).

#include <dilatant/physics/granular_rheology.h>
#include <dilatant/physics/strain_rate.h>

#include <array>
#include <iomanip>
#include <iostream>

using namespace dilatant::physics;

int
main()
{
  std::cout << std::setprecision(6);
  const GranularRheology r;
  const double           eta_f = 1010 * 1.2e-5; // 1.212e-2 Pa s

  // Mixture viscosity factor 1 + 2.5 phi / max(1 - phi/0.625, 0.01):
  //   phi 0.3: 1 + 0.75/0.52 = 2.44231; phi 0.62 (gap 0.008, floored):
  //   1 + 1.55/0.01 = 156; phi 0.7 (beyond phi_max): 1 + 1.75/0.01 = 176.
  for (const double phi : {0., 0.3, 0.62, 0.7})
    std::cout << "mixture viscosity factor, phi " << phi << ": "
              << mixture_viscosity_factor(r, phi) << '\n';

  // Contact pressure E (phi - phi_pl)^3 / (0.625 - phi)^5, phi_pl = 0.58:
  //   phi 0.57 < phi_pl: 0;  phi 0.6: 100 * 8e-6 / 9.765625e-9 = 81920 Pa,
  //   slope 100 (3 * 4e-4 / 9.765625e-9 + 5 * 8e-6 / 2.44140625e-10) = 2.8672e7;
  //   phi 0.62 (the guard phi*): 100 * 6.4e-5 / 3.125e-12 = 2.048e9 Pa,
  //   slope 100 (3 * 1.6e-3 / 3.125e-12 + 5 * 6.4e-5 / 1.5625e-14) = 2.2016e12;
  //   phi 0.63 (beyond phi_rcp, tangent): 2.048e9 + 2.2016e12 * 0.01 = 2.4064e10,
  //   slope unchanged.
  for (const double phi : {0.57, 0.6, 0.62, 0.63})
    std::cout << "contact pressure, phi " << phi << ", phi_pl 0.58: "
              << contact_pressure(r, phi, 0.58) << " Pa, derivative "
              << contact_pressure_derivative(r, phi, 0.58) << " Pa\n";
  // d p_c/d phi_pl at fixed phi, phi_pl = 0.58: phi 0.57: 0;  phi 0.6:
  //   -3 * 100 * 4e-4 / 9.765625e-9 = -1.2288e7 Pa;  phi 0.63 (the tangent
  //   continuation from phi* = 0.62, excess 0.04, gap 0.005): -3 * 100 *
  //   1.6e-3 / 3.125e-12 - 100 (6 * 0.04 / 3.125e-12 + 15 * 1.6e-3 /
  //   1.5625e-14) * 0.01 = -1.536e11 - 1.6128e12 = -1.7664e12 Pa.
  for (const double phi : {0.57, 0.6, 0.63})
    std::cout << "d p_c / d phi_pl, phi " << phi << ", phi_pl 0.58: "
              << contact_pressure_plastic_derivative(r, phi, 0.58) << " Pa\n";
  // Its first-order change of p_c, at most -p_c: phi 0.6, phi_pl 0.58
  //   (p_c 81920 Pa): phi_pl -1e-3 (dilating): +12288 Pa; +1e-3: -12288 Pa;
  //   +1e-2: -122880 -> floored at -81920 Pa (contacts lost); phi 0.57
  //   (no contacts): 0.
  for (const double change : {-1e-3, 1e-3, 1e-2})
    std::cout << "p_c change by phi_pl change " << change << ", phi 0.6: "
              << contact_pressure_plastic_change(r, 0.6, 0.58, change) << " Pa\n";
  std::cout << "p_c change by phi_pl change -1e-3, phi 0.57: "
            << 0. + contact_pressure_plastic_change(r, 0.57, 0.58, -1e-3) << " Pa\n"; // +0, not -0
  // Continuity of the C1 extension at phi*: across [phi* - 1e-12, phi* +
  // 1e-12] p_c changes by slope * 2e-12 = 4.4e0 Pa, 2.15e-9 of p_c: no jump.
  std::cout << "contact pressure jump at phi*: "
            << (contact_pressure(r, 0.62 + 1e-12, 0.58) -
                contact_pressure(r, 0.62 - 1e-12, 0.58)) /
                 contact_pressure(r, 0.62, 0.58)
            << " (relative)\n";

  // Viscous number rho_f nu_f |S| / max(p_s, 0.5): |S| = 1/s:
  //   p_s 100: 1.212e-4;  p_s 0.1 (floored to 0.5): 2.424e-2.
  std::cout << "I_v, p_s 100: " << viscous_number(r, eta_f, 1, 100)
            << ", p_s 0.1: " << viscous_number(r, eta_f, 1, 0.1) << '\n';

  // Friction mu_s + dmu I / (I_0 + I): I 0: 0.425; I 0.004: 0.595;
  //   I 1e6: 0.425 + 0.34 / (1 + 4e-9) = 0.765.
  for (const double I : {0., 0.004, 1e6})
    std::cout << "mu(I_v = " << I << "): " << friction_coefficient(r, I) << '\n';

  // Solid viscosity mu p_s / (rho_s sqrt(|S|^2 + 1e-12)), rho_s = 2500:
  //   mu 0.5, p 100, |S| 1: 0.02 m^2/s;  |S| 0: 50 / 2.5e-3 = 2e4;
  //   p 1e3, |S| 0: 2e5 -> capped at 1e5;  p < 0: 0.
  std::cout << "nu_s, p 100, |S| 1: " << solid_kinematic_viscosity(r, 0.5, 100, 1, 2500)
            << ", |S| 0: " << solid_kinematic_viscosity(r, 0.5, 100, 0, 2500)
            << ", p 1e3, |S| 0: " << solid_kinematic_viscosity(r, 0.5, 1e3, 0, 2500)
            << ", p -1: " << solid_kinematic_viscosity(r, 0.5, -1, 1, 2500) << '\n';
  // Simple shear u = (gamma y, 0): S_xy = gamma/2, |S| = gamma; the stress
  // 2 rho_s nu_s S_xy = mu p_s gamma / sqrt(gamma^2 + lambda^2) = 50 Pa for
  // mu 0.5, p 100, gamma 1: the Coulomb shear stress mu p.
  std::cout << "simple shear stress, mu 0.5, p 100, gamma 1: "
            << 2 * 2500 * solid_kinematic_viscosity(r, 0.5, 100, 1, 2500) * 0.5
            << " Pa\n";

  // Equilibrium fraction 0.57 / (1 + sqrt(I)): I 0: 0.57; I 0.01: 0.518182.
  std::cout << "phi_inf, I 0: " << equilibrium_solid_fraction(r, 0)
            << ", I 0.01: " << equilibrium_solid_fraction(r, 0.01) << '\n';

  // Dilatancy 40 (phi - phi_inf) clamped to +-0.4, phi_inf 0.57:
  //   phi 0.571: 0.04;  phi 0.6: 1.2 -> 0.4;  phi 0.55: -0.8 -> -0.4.
  for (const double phi : {0.571, 0.6, 0.55})
    std::cout << "delta, phi " << phi << ": " << dilatancy_coefficient(r, phi, 0.57)
              << '\n';

  // p_inf = eta_f |S| / max(|0.57/phi - 1|, 0.01)^2, |S| = 1:
  //   phi 0.5: 1.212e-2 / 0.14^2 = 0.618367 Pa;  phi 0.57 (guard): 121.2 Pa;
  //   phi 0.6: 1.212e-2 / 0.05^2 = 4.848 Pa;  phi 0 (phi floored at the
  //   network fraction 0.3): 1.212e-2 / 0.9^2 = 0.014963 Pa.
  for (const double phi : {0.5, 0.57, 0.6, 0.})
    std::cout << "p_inf, phi " << phi << ": "
              << stationary_shear_pressure(r, eta_f, 1, phi) << " Pa\n";

  // Exact relaxation of p_ss: p_ss 0 -> p_inf 10 Pa, K2 |S| dt = 1:
  //   10 (1 - e^-1) = 6.32121 Pa. Plastic fraction 0.6, delta 0.4, |S| 2,
  //   dt 0.5: 0.6 e^-0.4 = 0.402192.
  std::cout << "p_ss after K2 |S| dt = 1: " << relaxed_shear_pressure(r, 0, 10, 2, 0.5)
            << " Pa\n"
            << "phi_pl after delta |S| dt = 0.4: "
            << evolved_plastic_fraction(r, 0.6, 0.4, 2, 0.5) << '\n';
  // Compaction (delta -0.4): 0.6 e^0.4 = 0.895 -> capped at phi_rcp 0.625.
  std::cout << "phi_pl after delta |S| dt = -0.4: "
            << evolved_plastic_fraction(r, 0.6, -0.4, 2, 0.5) << '\n';
  // phi_pl evolves in contact only, phi >= phi_pl: 0.58 against 0.57 (in
  // contact), 0.57 (just touching), 0.56 (parted).
  std::cout << "phi_pl evolves at phi 0.58, 0.57, 0.56 (phi_pl 0.57): "
            << plastic_fraction_evolves(0.58, 0.57) << ' '
            << plastic_fraction_evolves(0.57, 0.57) << ' '
            << plastic_fraction_evolves(0.56, 0.57) << '\n';
  // Network weight of p_ss, (phi - 0.3) / 0.1 in [0, 1]: phi 0.2: 0,
  // 0.35: 0.5, 0.5: 1.
  std::cout << "network weight, phi 0.2: " << network_weight(r, 0.2)
            << ", 0.35: " << network_weight(r, 0.35)
            << ", 0.5: " << network_weight(r, 0.5) << '\n';

  // Packing of a surface cell, phi_e = phi + clamp(1 - phi_above/phi, 0, 1)
  // (phi_below - phi)^+ for (phi, phi_below, phi_above):
  //   (0.36, 0.57, 0)    under clear fluid: the packing below, 0.57;
  //   (0.36, 0.57, 0.18) half clear above: 0.36 + 0.5 * 0.21 = 0.465;
  //   (0.55, 0.56, 0.55) inside a packing: 0.55;
  //   (0.36, 0.57, 0.5)  denser above (s clamped at 0): 0.36;
  //   (0.55, 0.54, 0)    looser below: 0.55;  (0, 0.57, 0) no grains: 0.
  std::cout << "packed solid fraction:";
  for (const auto &[phi, below, above] :
       {std::array<double, 3>{{0.36, 0.57, 0}},
        {{0.36, 0.57, 0.18}},
        {{0.55, 0.56, 0.55}},
        {{0.36, 0.57, 0.5}},
        {{0.55, 0.54, 0}},
        {{0, 0.57, 0}}})
    std::cout << ' ' << packed_solid_fraction(phi, below, above);
  std::cout << '\n';
  // Weights of p_ss with fill f = phi/phi_e, threshold f_t = 0.1 (g(f) =
  // clamp(f/f_t - 1, 0, 1)); (phi, phi_e):
  //   (0.36, 0.57):     f = 0.631579, g = 1: packing weight w(0.57) = 1,
  //                     cell weight 0.631579;
  //   (0.0855, 0.57):   f = 0.15, g = 0.5: 0.5 and 0.075;
  //   (0.114, 0.57):    f = 0.2 = 2 f_t, g = 1: 1 and 0.2;
  //   (0.0456, 0.57):   f = 0.08 < f_t, g = 0: 0 and 0;
  //   (0.01, 0.36):     f = 0.0278 < f_t, a trace: 0 and 0;
  //   (0.35, 0.35):     inside a packing, w(0.35) = 0.5: 0.5 and 0.5.
  std::cout << "p_ss weights (packing, cell):";
  for (const auto &[phi, packed] : {std::array<double, 2>{{0.36, 0.57}},
                                    {{0.0855, 0.57}},
                                    {{0.114, 0.57}},
                                    {{0.0456, 0.57}},
                                    {{0.01, 0.36}},
                                    {{0.35, 0.35}}})
    std::cout << ' ' << packing_shear_pressure_weight(r, phi, packed) << ' '
              << shear_pressure_weight(r, phi, packed) << ';';
  std::cout << '\n';
  // The cell at phi 0.36 without contacts (phi_pl 0.625), p_ss 0.68 Pa,
  // phi_e 0.57: its mean p_s = 0.631579 * 0.68 = 0.429474 Pa, its
  // packing's 0.68 Pa; read at its own phi (w(0.36) = 0.6): 0.408 Pa both.
  std::cout << "surface cell p_s: " << solid_pressure(r, 0.36, 0.625, 0.68, 0.57)
            << " Pa, its packing's: "
            << packing_solid_pressure(r, 0.36, 0.625, 0.68, 0.57) << " Pa, at phi_e = phi: "
            << solid_pressure(r, 0.36, 0.625, 0.68) << ", "
            << packing_solid_pressure(r, 0.36, 0.625, 0.68, 0.36) << " Pa\n";

  // Newton slope r = I mu'(I)/mu - |S|^2/(|S|^2 + lambda^2): at I = I_0 =
  // 0.004, mu = 0.425 + 0.34/2 = 0.595, mu' = 0.34 * 0.004 / 0.008^2 =
  // 21.25, I mu'/mu = 1/7; |S| = 1 >> lambda: r = 1/7 - 1 = -0.857143;
  // |S| = lambda = 1e-6: r = 1/7 - 1/2 = -0.357143; nu at the cap 1e5: 0.
  std::cout << "Newton slope, |S| 1: "
            << frictional_viscosity_log_slope(r, 0.004, 0.595, 1, 1)
            << ", |S| lambda: "
            << frictional_viscosity_log_slope(r, 0.004, 0.595, 1, 1e-6)
            << ", at the cap: "
            << frictional_viscosity_log_slope(r, 0.004, 0.595, 1e5, 1) << '\n';

  // Newton derivative in p_s, d eta_s/d p_s = (mu - I mu') / sqrt(|S|^2 +
  // lambda^2): at I = I_0, |S| = 1, p_s = 10 Pa: 0.595 - 0.004 * 21.25 =
  // 0.51 s; below the I_v pressure floor (p_s = 0.2 Pa) I does not depend
  // on p_s: mu = 0.595 s; p_s = 0 (clamped) and at the cap: 0. And against
  // a central difference of rho_s nu_s(p_s) at |S| = 0.05, p_s = 10 Pa
  // (I = eta_f 0.05 / 10 = 6.06e-5, mu = 0.430074, I mu' = 6.06e-5 * 0.34
  // * 0.004 / 0.0040606^2 = 4.998e-3): both (0.430074 - 0.004998) / 0.05 =
  // 8.50151 s.
  std::cout << "Pressure derivative, p 10: "
            << frictional_viscosity_pressure_derivative(r, 0.004, 0.595, 1, 10, 10, 1)
            << ", p 0.2: "
            << frictional_viscosity_pressure_derivative(r, 0.004, 0.595, 1, 0.2, 0.2, 1)
            << ", p 0: "
            << frictional_viscosity_pressure_derivative(r, 0.004, 0.595, 1, 0, 0, 1)
            << ", at the cap: "
            << frictional_viscosity_pressure_derivative(r, 0.004, 0.595, 1e5, 10, 10, 1)
            << '\n';
  {
    const double rho_s = 2500, S = 0.05, p = 10, dp = 1e-4;
    const auto   eta   = [&](const double q) {
      const double I = viscous_number(r, eta_f, S, q);
      return rho_s * solid_kinematic_viscosity(r, friction_coefficient(r, I), q, S, rho_s);
    };
    const double I = viscous_number(r, eta_f, S, p);
    const double mu = friction_coefficient(r, I);
    std::cout << "Pressure derivative at |S| 0.05: "
              << frictional_viscosity_pressure_derivative(
                   r, I, mu, solid_kinematic_viscosity(r, mu, p, S, rho_s), p, p, S)
              << ", central difference: " << (eta(p + dp) - eta(p - dp)) / (2 * dp)
              << '\n';
  }

  // A surface cell's p_ss held to the cell below's in its surface share s,
  // (1 - s) p_ss + s min(p_ss, below): p_ss 5 over 2 Pa below: s = 1: 2,
  // s = 0.5: 3.5, s = 0 (inside a packing): 5; p_ss 1 under 2: 1.
  std::cout << "surface-capped p_ss, 5 over 2 Pa, s 1, 0.5, 0: "
            << surface_capped_shear_pressure(5, 2, 1) << ", "
            << surface_capped_shear_pressure(5, 2, 0.5) << ", "
            << surface_capped_shear_pressure(5, 2, 0)
            << "; 1 over 2 Pa, s 1: " << surface_capped_shear_pressure(1, 2, 1) << '\n';
  // The linear-profile cap under clear fluid (s = 1), below (f h / 2) /
  // (h_b / 2 + f h), 2 Pa below: h = h_b, f = 0.5: 2 * 0.25 / 1 = 0.5; f = 1
  // (a full cell under clear fluid): 2 * 0.5 / 1.5 = 0.666667 (its centre at
  // 1/3 of the depth of the centre below); f = 0: 0; f = 1.2 clamped to 1:
  // 0.666667; h_b = 2 h, f = 0.5: 2 * 0.25 / 1.5 = 0.333333.
  std::cout << "linear-profile cap, 2 Pa below, s 1, f 0.5, 1, 0, 1.2, and h_b = 2 h at f 0.5: "
            << linear_surface_shear_pressure_cap(2, 0.5, 1, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 1, 1, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 0, 1, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 1.2, 1, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 0.5, 1, 1, 2) << '\n';
  // Blended by the surface share s, below ((1 - s) + s r), f = 1, h = h_b (r
  // = 1/3): s = 0 (grains on the whole top): 2; s = 0.5: 2 (0.5 + 1/6) =
  // 1.333333; s = 0.25: 2 (0.75 + 1/12) = 1.666667; s = 1.5 clamped to 1:
  // 0.666667.
  std::cout << "linear-profile cap, 2 Pa below, f 1, s 0, 0.5, 0.25, 1.5: "
            << linear_surface_shear_pressure_cap(2, 1, 0, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 1, 0.5, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 1, 0.25, 1, 1) << ", "
            << linear_surface_shear_pressure_cap(2, 1, 1.5, 1, 1) << '\n';
  // The cell-weight cap, below (s_a r + 1 - s_a), r = phi_e (phi h / 2 + A)
  // / (phi (phi_b h_b / 2 + phi h + A)), A = phi_a h_a, 2 Pa below, phi_e =
  // phi_b = 0.6, h = h_b = h_a = 1, s_a = 1 unless said: phi = 0.3 (f = 0.5),
  // A = 0: r = 0.09 / 0.18 = 0.5: 1; phi = 0.6 (f = 1): r = 0.18 / 0.54:
  // 0.666667; phi = 0: 2 (no packed part to read); phi = 0.3 under a trace
  // phi_a = 0.03: r = 0.108 / 0.189 = 0.571429: 1.14286; the same with s_a
  // = 0.5: 2 (0.285714 + 0.5) = 1.57143, s_a = 1.5 clamped to 1: 1.14286,
  // s_a = -0.5 clamped to 0: 2; h_b = 2 h, phi = 0.3: r = 0.09 / 0.27:
  // 0.666667; phi_b = 0, phi_a = 0.3: r = 0.27 / 0.18 clamped to 1: 2.
  std::cout << "cell-weight cap, 2 Pa below: phi 0.3, 0.6, 0; trace above, s_a 1, "
               "0.5, 1.5, -0.5; h_b = 2 h; r > 1: "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0.6, 0, 1, 1, 1, 1) << ", "
            << cell_weight_surface_shear_pressure_cap(2, 0.6, 0.6, 0.6, 0, 1, 1, 1, 1) << ", "
            << cell_weight_surface_shear_pressure_cap(2, 0, 0.6, 0.6, 0, 1, 1, 1, 1) << "; "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0.6, 0.03, 1, 1, 1, 1) << ", "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0.6, 0.03, 0.5, 1, 1, 1) << ", "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0.6, 0.03, 1.5, 1, 1, 1) << ", "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0.6, 0.03, -0.5, 1, 1, 1) << "; "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0.6, 0, 1, 1, 2, 1) << "; "
            << cell_weight_surface_shear_pressure_cap(2, 0.3, 0.6, 0, 0.3, 1, 1, 1, 1) << '\n';
  // In a partly filled surface cell I_v reads the packing's pressure p_e =
  // p_s + e (e fixed): at I = I_0 from p_e = 10 Pa with p_s = 5 Pa, |S| = 1:
  // 0.595 - 0.085 * 5 / 10 = 0.5525 s; and against a central difference of
  // rho_s nu_s(mu(I_v(p_s + e)), p_s) at |S| = 0.05, p_s = 4, e = 6 Pa (the
  // I_v term scaled by p_s / p_e = 0.4, I_v as at 10 Pa above: (0.430074 - 0.4 *
  // 0.004998) / 0.05 = 8.56148 s).
  std::cout << "Pressure derivative, p_s 5, packing 10: "
            << frictional_viscosity_pressure_derivative(r, 0.004, 0.595, 1, 5, 10, 1)
            << '\n';
  {
    const double rho_s = 2500, S = 0.05, p = 4, e = 6, dp = 1e-4;
    const auto   eta   = [&](const double q) {
      const double I = viscous_number(r, eta_f, S, q + e);
      return rho_s * solid_kinematic_viscosity(r, friction_coefficient(r, I), q, S, rho_s);
    };
    const double I  = viscous_number(r, eta_f, S, p + e);
    const double mu = friction_coefficient(r, I);
    std::cout << "Pressure derivative at |S| 0.05, p_s 4, packing 10: "
              << frictional_viscosity_pressure_derivative(
                   r, I, mu, solid_kinematic_viscosity(r, mu, p, S, rho_s), p, p + e, S)
              << ", central difference: " << (eta(p + dp) - eta(p - dp)) / (2 * dp)
              << '\n';
  }

  // |S| = sqrt(2 S:S), S the 3-D deviator of e: simple shear u = (2 y, 0)
  // (e_xy = 1): 2 = gamma; plane compaction e_yy = -1: S:S = 1 - 1/3,
  // |S| = sqrt(4/3) = 1.1547.
  dealii::SymmetricTensor<2, 2> shear, compaction;
  shear[0][1]      = 1;
  compaction[1][1] = -1;
  std::cout << "shear rate, simple shear 2: " << shear_rate(shear)
            << ", plane compaction 1: " << shear_rate(compaction) << '\n';
}
