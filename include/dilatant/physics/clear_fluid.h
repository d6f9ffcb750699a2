#ifndef dilatant_physics_clear_fluid_h
#define dilatant_physics_clear_fluid_h

#include <algorithm>

namespace dilatant
{
  namespace physics
  {
    /**
     * Terms that keep the solid momentum equation well posed where the solid
     * vanishes (phi -> 0). Each vanishes inside the bed, so the granular
     * physics is untouched there; see doc/model.md, "Clear fluid".
     */
    struct ClearFluidRegularization
    {
      /** Below this solid fraction the solid carries residual inertia. */
      double residual_solid_fraction = 1e-3;
      /** Below this solid fraction a masking drag ties u_s to u_f. */
      double masking_solid_fraction = 1e-3;
      /** Masking drag at phi = 0 (kg m^-3 s^-1). */
      double masking_drag = 1e6;
      /** Solid viscosity added everywhere (Pa s). */
      double background_solid_viscosity = 1e-4;
    };

    /**
     * Solid fraction that the solid inertia rho_s phi_i / dt uses:
     * phi_i = phi + max(phi_res - phi, 0), so the solid never has less
     * inertia than a fraction phi_res of grains.
     */
    inline double
    inertial_solid_fraction(const ClearFluidRegularization &r, const double phi)
    {
      return phi + std::max(r.residual_solid_fraction - phi, 0.);
    }

    /**
     * Masking drag beta_m (1 - phi/phi_min)^+ (kg m^-3 s^-1): full at phi = 0,
     * zero from phi = phi_min on, linear in between.
     */
    inline double
    masking_drag_coefficient(const ClearFluidRegularization &r, const double phi)
    {
      if (r.masking_solid_fraction <= 0)
        return 0;
      return r.masking_drag *
             std::max(1 - phi / r.masking_solid_fraction, 0.);
    }
  } // namespace physics
} // namespace dilatant

#endif
