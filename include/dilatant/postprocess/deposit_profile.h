#ifndef dilatant_postprocess_deposit_profile_h
#define dilatant_postprocess_deposit_profile_h

#include <array>
#include <vector>

namespace dilatant
{
  /**
   * The height of the phi = @p threshold isoline in a column of cells,
   * given bottom up as (bottom, top, phi) of each cell: the upper crossing
   * of phi interpolated linearly between the cell centres, the top of the
   * highest cell if that cell is at or above the threshold, 0 if no cell is.
   */
  double
  isoline_height(const std::vector<std::array<double, 3>> &cells, const double threshold);
} // namespace dilatant

#endif
