#ifndef dilatant_discretization_forcing_term_h
#define dilatant_discretization_forcing_term_h

#include <algorithm>
#include <cmath>

namespace dilatant
{
  /**
   * The forcing term of the next inexact linear solve of the nonlinear
   * iterations ('Two-phase flow/Maximum forcing term'), after an iteration
   * with forcing term @p forcing that changed the residual norm by
   * @p ratio (new / old): Eisenstat and Walker's choice 2 (gamma 0.9,
   * alpha 2), 0.9 ratio², with their safeguard against a sudden fall (not
   * below 0.9 forcing² once that exceeds 0.1), at most @p max_forcing; a
   * ratio that is not finite gives @p max_forcing. Units: none.
   */
  inline double
  next_forcing_term(const double forcing, const double ratio, const double max_forcing)
  {
    if (!std::isfinite(ratio))
      return max_forcing;
    double next = 0.9 * ratio * ratio;
    if (0.9 * forcing * forcing > 0.1)
      next = std::max(next, 0.9 * forcing * forcing);
    return std::min(next, max_forcing);
  }
} // namespace dilatant

#endif
