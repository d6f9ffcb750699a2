// Closures of the granular model, as pure functions, against hand values.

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
}
