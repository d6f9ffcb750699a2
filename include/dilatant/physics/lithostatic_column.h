#ifndef dilatant_physics_lithostatic_column_h
#define dilatant_physics_lithostatic_column_h

#include <dilatant/physics/granular_rheology.h>

#include <vector>

namespace dilatant
{
  namespace physics
  {
    /**
     * The solid fraction at which the contact pressure equals @p pressure
     * (Pa) for plastic fraction @p phi_pl: the inverse of contact_pressure,
     * which rises monotonically from 0 at phi_pl. Bisection to round-off.
     */
    double
    solid_fraction_at_contact_pressure(const GranularRheology &r,
                                       const double            pressure,
                                       const double            phi_pl);

    /**
     * A settled granular layer of height H whose buoyant weight rests on
     * its contact pressure at a fixed plastic fraction phi_pl:
     *   dp_c/dz = (rho_s - rho_f) g phi(p_c),  p_c(0) = 0,
     * z the depth below the top. Sampled at @p n_intervals + 1 depths,
     * integrated by the classical Runge-Kutta scheme on @p n_steps
     * substeps per interval.
     */
    struct LithostaticColumn
    {
      /** Depths below the top (m), from 0 to H. */
      std::vector<double> depth;
      std::vector<double> solid_fraction;
      std::vector<double> contact_pressure;

      /** phi at depth z (linear between samples). */
      double
      solid_fraction_at_depth(const double z) const;

      /** phi_o = (1/H) int_0^H phi dz, the paper's mean initial fraction. */
      double
      mean_solid_fraction() const;
    };

    LithostaticColumn
    lithostatic_column(const GranularRheology &r,
                       const double            phi_pl,
                       const double            buoyant_weight,
                       const double            height,
                       const unsigned int      n_intervals = 400,
                       const unsigned int      n_steps     = 20);
  } // namespace physics
} // namespace dilatant

#endif
