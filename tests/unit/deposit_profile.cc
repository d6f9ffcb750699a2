// The deposit height of a column of cells (postprocess/deposit_profile.h):
// the upper crossing of the phi = threshold isoline, phi linear between the
// cell centres, against hand values. Cells 1 m high, threshold 0.25.

#include <dilatant/postprocess/deposit_profile.h>

#include <iomanip>
#include <iostream>

using namespace dilatant;

namespace
{
  std::vector<std::array<double, 3>>
  column(const std::vector<double> &phi)
  {
    std::vector<std::array<double, 3>> cells;
    for (unsigned int k = 0; k < phi.size(); ++k)
      cells.push_back({{double(k), k + 1., phi[k]}});
    return cells;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(6);
  // A packing of 0.6 whose top cell holds half a cell of it (0.3) under
  // clear fluid: 2.5 + (0.3 - 0.25) / 0.3 = 2.66667.
  std::cout << "surface in the third cell: " << isoline_height(column({0.6, 0.6, 0.3, 0}), 0.25)
            << '\n';
  // Full to the top of the domain: the top of the highest cell, 3.
  std::cout << "full column: " << isoline_height(column({0.6, 0.6, 0.6}), 0.25) << '\n';
  // Below the threshold everywhere: 0.
  std::cout << "sparse column: " << isoline_height(column({0.2, 0.1}), 0.25) << '\n';
  // Grains in suspension above a thin layer: the upper crossing, in the
  // third cell, 2.5 + 0.05 / 0.3 = 2.66667, not the layer's 0.5 + 0.35 / 0.5.
  std::cout << "suspension above a layer: " << isoline_height(column({0.6, 0.1, 0.3, 0}), 0.25)
            << '\n';
  // One cell of 0.5 on the bed: 0.5 + 0.25 / 0.5 = 1.
  std::cout << "one cell on the bed: " << isoline_height(column({0.5, 0}), 0.25) << '\n';
}
