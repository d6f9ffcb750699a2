#ifndef dilatant_physics_drag_h
#define dilatant_physics_drag_h

#include <algorithm>

namespace dilatant
{
  namespace physics
  {
    /** Coefficients of Engelund's permeability law. */
    struct EngelundDrag
    {
      /** Laminar coefficient alpha_E (780 smooth spheres ... 1500 angular). */
      double alpha = 780;
      /** Turbulent coefficient beta_E (1.8 smooth spheres ... 3.6 angular). */
      double beta = 1.8;
      /** Mean grain diameter d (m). */
      double grain_diameter = 225e-6;
      /**
       * Whether beta is at least the Stokes drag of isolated grains,
       * 18 phi rho_f nu_f / d^2 (see interphase_drag_coefficient).
       */
      bool stokes_floor = true;
    };

    /**
     * Drag coefficient beta (kg m^-3 s^-1) multiplying (u_f - u_s) per unit
     * volume, for solid fraction @p phi and relative speed @p relative_speed
     * |u_f - u_s| (m/s). The laminar and the turbulent resistances of
     * Engelund's law add as drag coefficients (see doc/model.md, "Drag"):
     *   beta = alpha_E phi^3 rho_f nu_f / d^2
     *        + beta_E phi rho_f |u_r| / (d (1 - phi)).
     * Valid for 0 <= phi < 1; beta = 0 in clear fluid.
     */
    inline double
    engelund_drag_coefficient(const EngelundDrag &law,
                              const double        phi,
                              const double        relative_speed,
                              const double        fluid_density,
                              const double        fluid_kinematic_viscosity)
    {
      const double d = law.grain_diameter;
      return law.alpha * phi * phi * phi * fluid_density *
               fluid_kinematic_viscosity / (d * d) +
             law.beta * phi * fluid_density * relative_speed / (d * (1 - phi));
    }

    /**
     * Stokes drag of isolated grains per unit volume, 18 phi rho_f nu_f /
     * d^2 (kg m^-3 s^-1): the dilute limit of the drag.
     */
    inline double
    stokes_drag_coefficient(const EngelundDrag &law,
                            const double        phi,
                            const double        fluid_density,
                            const double        fluid_kinematic_viscosity)
    {
      const double d = law.grain_diameter;
      return 18 * phi * fluid_density * fluid_kinematic_viscosity / (d * d);
    }

    /**
     * The drag coefficient of the model: Engelund's law, and with
     * stokes_floor at least the Stokes drag. Engelund's laminar term, a
     * packed-bed law, falls like phi^3 and would let the grains of a dilute
     * cell settle orders of magnitude faster than isolated grains; the floor
     * binds only below phi = sqrt(18 / alpha_E) (0.152 for alpha_E = 780).
     */
    inline double
    interphase_drag_coefficient(const EngelundDrag &law,
                                const double        phi,
                                const double        relative_speed,
                                const double        fluid_density,
                                const double        fluid_kinematic_viscosity)
    {
      const double engelund = engelund_drag_coefficient(
        law, phi, relative_speed, fluid_density, fluid_kinematic_viscosity);
      if (!law.stokes_floor)
        return engelund;
      return std::max(engelund,
                      stokes_drag_coefficient(law, phi, fluid_density,
                                              fluid_kinematic_viscosity));
    }
  } // namespace physics
} // namespace dilatant

#endif
