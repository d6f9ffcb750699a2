#include <dilatant/physics/lithostatic_column.h>

#include <algorithm>
#include <cmath>

namespace dilatant
{
  namespace physics
  {
    double
    solid_fraction_at_contact_pressure(const GranularRheology &r,
                                       const double            pressure,
                                       const double            phi_pl)
    {
      if (pressure <= 0)
        return phi_pl;
      // p_c grows without bound above phi_rcp (tangent continuation):
      // widen the bracket until it holds the root.
      double low = phi_pl, high = r.random_close_packing;
      while (contact_pressure(r, high, phi_pl) < pressure)
        high += 2 * (high - low);
      // Bisection down to adjacent doubles.
      for (;;)
        {
          const double mid = 0.5 * (low + high);
          if (mid <= low || mid >= high)
            break;
          if (contact_pressure(r, mid, phi_pl) < pressure)
            low = mid;
          else
            high = mid;
        }
      return 0.5 * (low + high);
    }



    double
    LithostaticColumn::solid_fraction_at_depth(const double z) const
    {
      if (z <= depth.front())
        return solid_fraction.front();
      if (z >= depth.back())
        return solid_fraction.back();
      const auto   upper = std::upper_bound(depth.begin(), depth.end(), z);
      const auto   i     = static_cast<std::size_t>(upper - depth.begin());
      const double w     = (z - depth[i - 1]) / (depth[i] - depth[i - 1]);
      return (1 - w) * solid_fraction[i - 1] + w * solid_fraction[i];
    }



    double
    LithostaticColumn::mean_solid_fraction() const
    {
      // Trapezoidal rule on the samples.
      double integral = 0;
      for (std::size_t i = 1; i < depth.size(); ++i)
        integral += 0.5 * (solid_fraction[i] + solid_fraction[i - 1]) *
                    (depth[i] - depth[i - 1]);
      return integral / (depth.back() - depth.front());
    }



    LithostaticColumn
    lithostatic_column(const GranularRheology &r,
                       const double            phi_pl,
                       const double            buoyant_weight,
                       const double            height,
                       const unsigned int      n_intervals,
                       const unsigned int      n_steps)
    {
      const auto rate = [&](const double p) {
        return buoyant_weight * solid_fraction_at_contact_pressure(r, p, phi_pl);
      };
      LithostaticColumn column;
      double            p  = 0;
      const double      dz = height / (n_intervals * n_steps);
      for (unsigned int i = 0; i <= n_intervals; ++i)
        {
          column.depth.push_back(height * i / n_intervals);
          column.contact_pressure.push_back(p);
          column.solid_fraction.push_back(
            solid_fraction_at_contact_pressure(r, p, phi_pl));
          if (i == n_intervals)
            break;
          for (unsigned int s = 0; s < n_steps; ++s)
            {
              const double k1 = rate(p);
              const double k2 = rate(p + 0.5 * dz * k1);
              const double k3 = rate(p + 0.5 * dz * k2);
              const double k4 = rate(p + dz * k3);
              p += dz * (k1 + 2 * k2 + 2 * k3 + k4) / 6;
            }
        }
      return column;
    }
  } // namespace physics
} // namespace dilatant
