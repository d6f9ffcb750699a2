// The settled column dp_c/dz = (rho_s - rho_f) g phi(p_c) at fixed phi_pl,
// for the dense Rondon column (phi_pl,0 = 0.609, E = 100 Pa, H = 0.042 m,
// (rho_s - rho_f) g = 1490 * 9.81 = 14616.9 N/m^3).
//
// By hand: phi ~ phi_pl everywhere, so p_c at the bottom ~ 14616.9 * 0.609
// * 0.042 = 373.9 Pa (a little more, phi grows with depth); solving
// 100 x^3 / (0.016 - x)^5 = 374 for x = phi - 0.609: x = 0.00136 gives
// 100 * 2.515e-9 / 6.73e-10 = 374, so phi runs from 0.609 at the top to
// about 0.6104 at the bottom, and the mean lies between, near 0.6100.

#include <dilatant/physics/lithostatic_column.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace dilatant::physics;

int
main()
{
  std::cout << std::setprecision(7);
  const GranularRheology r;

  // The inverse of the contact pressure law: p_c(0.6; 0.58) = 81920 Pa.
  std::cout << "phi at p_c 81920 Pa, phi_pl 0.58: "
            << solid_fraction_at_contact_pressure(r, 81920, 0.58) << '\n'
            << "phi at p_c 0, phi_pl 0.58: "
            << solid_fraction_at_contact_pressure(r, 0, 0.58) << '\n';
  double worst = 0;
  for (const double p : {1e-3, 1., 374., 1e5, 1e9, 1e11})
    {
      const double phi = solid_fraction_at_contact_pressure(r, p, 0.609);
      worst = std::max(worst, std::abs(contact_pressure(r, phi, 0.609) - p) / p);
    }
  std::cout << "round trip p -> phi -> p, 1e-3 to 1e11 Pa: relative error below 1e-9: "
            << (worst < 1e-9 ? "yes" : "NO") << '\n';

  const double      weight = 1490 * 9.81;
  const auto        column = lithostatic_column(r, 0.609, weight, 0.042);
  const std::size_t n      = column.depth.size();
  std::cout << "phi top " << column.solid_fraction.front() << ", bottom "
            << column.solid_fraction.back() << ", p_c bottom "
            << column.contact_pressure.back() << " Pa, mean phi_o "
            << column.mean_solid_fraction() << '\n';

  // The weight of the column rests on its base: p_c(H) = weight int phi dz.
  std::cout << "p_c(H) / (weight H phi_o) - 1 below 1e-5: "
            << (std::abs(column.contact_pressure.back() /
                           (weight * 0.042 * column.mean_solid_fraction()) -
                         1) < 1e-5 ?
                  "yes" :
                  "NO")
            << '\n';

  // Converged: ten times more Runge-Kutta steps change phi by < 1e-8.
  const auto fine = lithostatic_column(r, 0.609, weight, 0.042, 400, 200);
  double     change = 0;
  for (std::size_t i = 0; i < n; ++i)
    change = std::max(change, std::abs(fine.solid_fraction[i] - column.solid_fraction[i]));
  std::cout << "max |phi(20 steps) - phi(200 steps)| below 1e-8: "
            << (change < 1e-8 ? "yes" : "NO") << '\n';

  // Interpolation between samples at mid-depth.
  std::cout << "phi at mid-depth " << column.solid_fraction_at_depth(0.021) << '\n';
}
