// The 'linear profile' reading of a partly filled surface cell
// (discretization/packing_surface.h) against hand values, and the
// reconstructed gradients it gives on a packing whose pressure falls
// linearly (G = 1 Pa/m, cells of width 1 m) to 0 inside the top cell.

#include <dilatant/discretization/packing_surface.h>
#include <dilatant/physics/granular_rheology.h>

#include <iomanip>
#include <iostream>

using namespace dilatant;

int
main()
{
  std::cout << std::setprecision(6);
  // Largest ratio: h_p / (2 h_p + h_f): 1/3 on a uniform mesh, 1/4 for a
  // partial cell half as wide as the full one, 0.4 for twice as wide.
  std::cout << "largest pressure ratio, widths 1 1: "
            << partial_cell_pressure_ratio(1, 1)
            << ", 1 2: " << partial_cell_pressure_ratio(1, 2)
            << ", 2 1: " << partial_cell_pressure_ratio(2, 1) << '\n';
  // Depth a = r h_p + sqrt((r h_p)^2 + r h_p h_f):
  //   r 0: 0; r 1/8, widths 1 1: 1/8 + sqrt(1/64 + 1/8) = 1/8 + 3/8 = 0.5;
  //   r 1/3: 1/3 + 2/3 = 1 (the far face); r 1/4, widths 1 2:
  //   1/4 + sqrt(1/16 + 1/2) = 1; r 1/12: (1 + sqrt 13)/12 = 0.383796.
  std::cout << "packing depth, r 0: " << packing_depth_in_partial_cell(0, 1, 1)
            << ", r 1/8: " << packing_depth_in_partial_cell(1. / 8, 1, 1)
            << ", r 1/3: " << packing_depth_in_partial_cell(1. / 3, 1, 1)
            << ", r 1/4 widths 1 2: "
            << packing_depth_in_partial_cell(1. / 4, 1, 2)
            << ", r 1/12: " << packing_depth_in_partial_cell(1. / 12, 1, 1) << '\n';
  // Inverse check: the means of the linear profile give back r.
  const double a = packing_depth_in_partial_cell(1. / 12, 1, 1);
  std::cout << "p_partial / p_full of that profile: " << (a * a / 2) / (a + 0.5)
            << " (1/12 = " << 1. / 12 << ")\n";

  // Packing of cells M, K (full) and L (top) along y, surface at a = 0.5
  // inside L: p_M = 2, p_K = 1, p_L = a^2/2 = 0.125 (ratio 1/8 < 1/3).
  // K: the mean of (p_K - p_M)/1 and -p_K/(1/2 + a): (-1 - 1)/2 = -1 = -G.
  // L: -p_K a / (h_L (a + h_K/2)) = -0.5 = -G a / h_L, the mean gradient
  // over L. With the centre differences ('face distance') K would read
  // ((p_K - p_M) + (p_L - p_K))/2 = -0.9375, L -(p_K + p_L)/2 = -0.5625.
  {
    const double p_M = 2, p_K = 1, p_L = 0.125;
    const double depth = packing_depth_in_partial_cell(p_L / p_K, 1, 1);
    const double g_K   = ((p_K - p_M) - p_K / (0.5 + depth)) / 2;
    const double g_L   = -p_K * partial_cell_gradient_weight(depth, 1, 1);
    std::cout << "linear packing, surface in L at " << depth << ": g_K " << g_K
              << ", g_L " << g_L << '\n';
  }
  // Continuity at the largest ratio: p_L = p_K / 3 (surface at L's top
  // face) gives -p_K/(1/2 + 1) = -2/3 for K's face term, the centre
  // difference p_L - p_K = -2/3; and for L -p_K/(1 + 1/2) = -2/3, the mean
  // of (p_L - p_K) and -p_L/(1/2): (-2/3 - 2/3)/2 = -2/3.
  {
    const double p_K = 1, p_L = 1. / 3;
    const double depth = packing_depth_in_partial_cell(p_L / p_K, 1, 1);
    std::cout << "at the largest ratio: K's face term " << -p_K / (0.5 + depth)
              << " (centre difference " << p_L - p_K << "), g_L "
              << -p_K * partial_cell_gradient_weight(depth, 1, 1)
              << " (face-distance mean " << ((p_L - p_K) - p_L / 0.5) / 2 << ")\n";
  }
  // Weight a / (h_p (a + h_f/2)) for a partial cell half as wide as the
  // full one, surface at its far face (a = h_p = 1, h_f = 2): 1/(1 + 1) = 0.5.
  std::cout << "gradient weight, depth 1, widths 1 2: "
            << partial_cell_gradient_weight(1, 1, 2) << '\n';
  // Share of the packing's gradient, 1 - phi_beyond/phi clamped to [0, 1]:
  // clear fluid beyond 1; half as full 0.5; as full 0; fuller (clamped) 0;
  // an empty cell 0.
  std::cout << "surface share, phi 0.4, beyond 0: "
            << partial_cell_surface_share(0, 0.4)
            << ", beyond 0.2: " << partial_cell_surface_share(0.2, 0.4)
            << ", beyond 0.4: " << partial_cell_surface_share(0.4, 0.4)
            << ", beyond 0.5: " << partial_cell_surface_share(0.5, 0.4)
            << ", phi 0: " << partial_cell_surface_share(0.1, 0) << '\n';
  // Sharp surface: the share of phi a cell lets out through its upper
  // face, 1 - s (1 - clamp((f - f_o)/(1 - f_o), 0, 1)), f = phi/phi_e,
  // s = clamp(1 - phi_above/phi, 0, 1), f_o = 0.9:
  // - under clear fluid (s = 1), phi 0.36 of a packing of 0.56: f = 0.643
  //   below f_o, nothing leaves: 0;
  // - the same at phi 0.54: f = 0.96429, r = 0.64286: 0.64286;
  // - phi 0.4 under 0.2 (s = 0.5), phi_e 0.48: f = 0.833, r = 0: 0.5;
  // - a full cell (phi_e = phi): 1; an empty one: 1.
  std::cout << "surface outflow share, phi 0.36 of 0.56 under clear fluid: "
            << surface_outflow_share(0.36, 0.56, 0, 0.9)
            << ", phi 0.54: " << surface_outflow_share(0.54, 0.56, 0, 0.9)
            << ", phi 0.4 of 0.48 under 0.2: " << surface_outflow_share(0.4, 0.48, 0.2, 0.9)
            << ", full: " << surface_outflow_share(0.56, 0.56, 0, 0.9)
            << ", empty: " << surface_outflow_share(0, 0.56, 0, 0.9) << '\n';
  // Inside a lithostatic packing (phi 0.56 between 0.561 below and 0.559
  // above): s = 1/560, phi_e = 0.56 + s 0.001 = 0.5600018, f = 1 - 3.2e-6,
  // r = 1 - 3.2e-5, so 1 - s 3.2e-5 = 1 - 5.7e-8: the upwind cell.
  {
    const double phi_e = physics::packed_solid_fraction(0.56, 0.561, 0.559);
    std::cout << "inside a packing: 1 - share = "
              << 1 - surface_outflow_share(0.56, phi_e, 0.559, 0.9) << '\n';
  }
  // A surface cell resting on a support carries its own grains' weight
  // above its centre: phi 0.2 under clear fluid (s = 1) in a 1 cm cell of
  // Rondon grains, W = (2500 - 1010) 9.81 = 14616.9 Pa/m:
  // 0.5 x 0.2 x 14616.9 x 0.01 = 14.6169 Pa; half covered (s = 0.5)
  // 7.30845 Pa; an empty cell 0. At the top row of a column at rest
  // (phi 0.61, 1.05 cm) it is the lithostatic p_c at its centre,
  // 0.5 x 0.61 x 14616.9 x 0.0105 = 46.8106 Pa.
  {
    const double W = (2500. - 1010.) * 9.81;
    std::cout << "resting surface pressure, phi 0.2, 1 cm, s 1: "
              << resting_surface_pressure(0.2, 1, W, 0.01)
              << ", s 0.5: " << resting_surface_pressure(0.2, 0.5, W, 0.01)
              << ", empty: " << resting_surface_pressure(0, 1, W, 0.01)
              << ", top row phi 0.61, 1.05 cm: "
              << resting_surface_pressure(0.61, 1, W, 0.0105) << '\n';
  }
}
