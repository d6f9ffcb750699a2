// Closures of the granular model, as pure functions, against hand values.

#include <dilatant/physics/clear_fluid.h>
#include <dilatant/physics/drag.h>

#include <iomanip>
#include <iostream>

using namespace dilatant::physics;

int
main()
{
  std::cout << std::setprecision(10);

  // Engelund drag, Rondon beads: d = 225e-6 m, rho_f = 1010 kg/m^3,
  // nu_f = 1.2e-5 m^2/s, alpha_E = 780, beta_E = 1.8. By hand at phi = 0.6:
  //   laminar   780 * 0.6^3 * 1010 * 1.2e-5 / (225e-6)^2 = 4.033536e7
  //   turbulent (|u_r| = 1e-3 m/s) 1.8 * 0.6 * 1010 * 1e-3 / (225e-6 * 0.4)
  //             = 1.212e4
  //   sum 4.034748e7 kg m^-3 s^-1.
  const EngelundDrag rondon{780, 1.8, 225e-6};
  std::cout << "Engelund drag, phi 0.6, |u_r| 0:    "
            << engelund_drag_coefficient(rondon, 0.6, 0, 1010, 1.2e-5) << '\n'
            << "Engelund drag, phi 0.6, |u_r| 1e-3: "
            << engelund_drag_coefficient(rondon, 0.6, 1e-3, 1010, 1.2e-5) << '\n'
            // Clear fluid: no drag at any speed.
            << "Engelund drag, phi 0,   |u_r| 1:    "
            << engelund_drag_coefficient(rondon, 0, 1, 1010, 1.2e-5) << '\n'
            // Laminar part scales as phi^3: (0.3/0.6)^3 = 1/8 of 4.033536e7.
            << "Engelund drag, phi 0.3, |u_r| 0:    "
            << engelund_drag_coefficient(rondon, 0.3, 0, 1010, 1.2e-5) << '\n';

  // The model's drag with the Stokes floor 18 phi rho_f nu_f / d^2: at
  // phi 0.6 Engelund binds (4.033536e7); at phi 0.01 Engelund's laminar
  // term is 780e-6 * 1.212e-2 / 5.0625e-8 = 186.74, the floor 0.18 *
  // 1.212e-2 / 5.0625e-8 = 43093.3; 0 in clear fluid; without the floor
  // 186.74 again.
  EngelundDrag no_floor = rondon;
  no_floor.stokes_floor = false;
  std::cout << "Drag with Stokes floor, phi 0.6: "
            << interphase_drag_coefficient(rondon, 0.6, 0, 1010, 1.2e-5)
            << ", phi 0.01: "
            << interphase_drag_coefficient(rondon, 0.01, 0, 1010, 1.2e-5)
            << ", phi 0: " << interphase_drag_coefficient(rondon, 0, 0, 1010, 1.2e-5)
            << "; without, phi 0.01: "
            << interphase_drag_coefficient(no_floor, 0.01, 0, 1010, 1.2e-5) << '\n';

  // Clear-fluid regularisation with phi_res = phi_min = 1e-3, beta_m = 1e6:
  //   inertial fraction max(phi, 1e-3): 1e-3 at phi 0, 1e-3 at 5e-4, 0.5 at 0.5
  //   masking drag 1e6 (1 - phi/1e-3)^+: 1e6 at 0, 5e5 at 5e-4, 0 at 1e-3, 0 at 0.5
  const ClearFluidRegularization clear{1e-3, 1e-3, 1e6, 1e-4};
  for (const double phi : {0., 5e-4, 1e-3, 0.5})
    std::cout << "Clear fluid, phi " << phi << ": inertial fraction "
              << inertial_solid_fraction(clear, phi) << ", masking drag "
              << masking_drag_coefficient(clear, phi) << '\n';
  // No masking when phi_min = 0 (switched off), even at phi = 0.
  const ClearFluidRegularization unmasked{1e-3, 0, 1e6, 1e-4};
  std::cout << "Masking switched off, phi 0: masking drag "
            << masking_drag_coefficient(unmasked, 0) << '\n';
}
