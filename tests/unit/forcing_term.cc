// The forcing term of the inexact linear solves (Eisenstat and Walker's
// choice 2): 0.9 ratio^2; not below 0.9 forcing^2 once that exceeds 0.1;
// at most the maximum; the maximum for a ratio that is not finite. Hand
// values:
//   forcing 0.1, ratio 0.2, max 0.1: 0.9 * 0.04 = 0.036 (0.9 * 0.01 <= 0.1)
//   forcing 0.1, ratio 0.5, max 0.1: 0.225, capped: 0.1
//   forcing 0.5, ratio 0.1, max 0.9: 0.009, safeguard 0.9 * 0.25 = 0.225
//   forcing 0.3, ratio 0.1, max 0.9: 0.009 (0.9 * 0.09 = 0.081 <= 0.1)
//   forcing 0.05, ratio inf / nan, max 0.1: 0.1
//   forcing 0, ratio 0.5, max 0 (exact solves): 0

#include <dilatant/discretization/forcing_term.h>

#include <iostream>
#include <limits>

namespace
{
  void
  print(const double forcing, const double ratio, const double max_forcing)
  {
    std::cout << "forcing " << forcing << ", ratio " << ratio << ", max " << max_forcing
              << ": " << dilatant::next_forcing_term(forcing, ratio, max_forcing) << '\n';
  }
} // namespace

int
main()
{
  print(0.1, 0.2, 0.1);
  print(0.1, 0.5, 0.1);
  print(0.5, 0.1, 0.9);
  print(0.3, 0.1, 0.9);
  print(0.05, std::numeric_limits<double>::infinity(), 0.1);
  print(0.05, std::numeric_limits<double>::quiet_NaN(), 0.1);
  print(0., 0.5, 0.);
}
