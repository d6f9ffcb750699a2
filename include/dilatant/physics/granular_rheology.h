#ifndef dilatant_physics_granular_rheology_h
#define dilatant_physics_granular_rheology_h

#include <algorithm>
#include <cmath>

namespace dilatant
{
  namespace physics
  {
    /**
     * Coefficients of the granular rheology and dilatancy law of the paper,
     * with its values for the Rondon beads as defaults, and the guards that
     * keep each closure finite. See doc/model.md, "Granular rheology", for
     * the readings (norm of S, factor 2 of the solid stress).
     */
    struct GranularRheology
    {
      /** mu(I_v) = mu_s + dmu / (I_0 / I_v + 1). */
      double static_friction     = 0.425;
      double friction_increment  = 0.34;
      double reference_viscous_number = 0.004;
      /** phi_c: critical solid fraction of quasi-static shear. */
      double critical_solid_fraction = 0.57;
      /** phi_rcp: random close packing. */
      double random_close_packing = 0.625;
      /** E of the contact pressure law (Pa). */
      double contact_modulus = 100;
      /**
       * Verification only: p_c = M (phi - phi_pl) for phi >= phi_pl instead
       * of the paper's law, with M = linear_contact_modulus (Pa).
       */
      bool   linear_contact_law     = false;
      double linear_contact_modulus = 1e6;
      /** K1 of the dilatancy coefficient, K2 of the p_ss relaxation. */
      double dilatancy_factor  = 40;
      double relaxation_factor = 1;
      /** Guard: |delta| <= delta_max. */
      double max_dilatancy = 0.4;
      /** Guard: nu_s = mu p_s / (rho_s sqrt(|S|^2 + lambda_r^2)) (1/s). */
      double shear_rate_regularization = 1e-6;
      /** Guard: nu_s <= nu_s,max (m^2/s). */
      double max_solid_viscosity = 1e5;
      /** Guard: I_v uses max(p_s, p_floor) (Pa). */
      double pressure_floor = 0.5;
      /**
       * Guard: p_c continues linearly (C1) above phi_rcp - this distance,
       * so it stays finite at and beyond phi_rcp.
       */
      double contact_guard_distance = 5e-3;
      /** Guard: p_inf uses max(|phi_c/phi - 1|, this) ... */
      double shear_pressure_guard = 1e-2;
      /**
       * ... and max(phi, this). At or below this solid fraction the grains
       * form no sheared network: p_ss is 0 and phi_pl does not evolve.
       */
      double network_solid_fraction = 0.3;
      /**
       * Guard: above the network fraction p_ss enters the solid pressure
       * with a weight rising linearly from 0 to 1 over this width of phi,
       * so that p_s has no jump where a cell crosses the network fraction.
       */
      double network_transition_width = 0.1;
      /**
       * Guard: a surface cell whose packing fills less than this part of
       * it (phi / phi_e) holds only a trace of grains: its p_ss enters with
       * a weight falling from the fill f at twice this to 0 at this.
       */
      double surface_fill_threshold = 0.1;
      /** Mixture viscosity: phi_max, and the floor of 1 - phi/phi_max. */
      double mixture_max_packing = 0.625;
      double mixture_guard       = 1e-2;
    };

    /**
     * nu_mix / nu_f = 1 + 2.5 phi / (1 - phi/phi_max), the denominator
     * floored at the guard (so the factor is at most 1 + 2.5 phi / guard).
     */
    inline double
    mixture_viscosity_factor(const GranularRheology &r, const double phi)
    {
      const double gap =
        std::max(1 - phi / r.mixture_max_packing, r.mixture_guard);
      return 1 + 2.5 * phi / gap;
    }

    namespace internal
    {
      // The unguarded law and its derivative, for phi_pl <= phi < phi_rcp.
      inline double
      contact_law(const GranularRheology &r, const double phi, const double phi_pl)
      {
        const double excess = std::max(phi - phi_pl, 0.);
        return r.contact_modulus * excess * excess * excess /
               std::pow(r.random_close_packing - phi, 5);
      }

      inline double
      contact_law_derivative(const GranularRheology &r,
                             const double            phi,
                             const double            phi_pl)
      {
        const double excess = std::max(phi - phi_pl, 0.);
        const double gap    = r.random_close_packing - phi;
        return r.contact_modulus *
               (3 * excess * excess / std::pow(gap, 5) +
                5 * excess * excess * excess / std::pow(gap, 6));
      }
    } // namespace internal

    /**
     * Contact pressure p_c = E (phi - phi_pl)^3 / (phi_rcp - phi)^5 for
     * phi >= phi_pl, else 0 (Pa). Above phi* = phi_rcp - guard it is
     * continued by its tangent at phi*, so it is C1 and finite everywhere.
     */
    inline double
    contact_pressure(const GranularRheology &r, const double phi, const double phi_pl)
    {
      if (r.linear_contact_law)
        return r.linear_contact_modulus * std::max(phi - phi_pl, 0.);
      const double phi_star = r.random_close_packing - r.contact_guard_distance;
      if (phi <= phi_star)
        return internal::contact_law(r, phi, phi_pl);
      return internal::contact_law(r, phi_star, phi_pl) +
             internal::contact_law_derivative(r, phi_star, phi_pl) *
               (phi - phi_star);
    }

    /** d p_c / d phi at fixed phi_pl (Pa), consistent with contact_pressure. */
    inline double
    contact_pressure_derivative(const GranularRheology &r,
                                const double            phi,
                                const double            phi_pl)
    {
      if (r.linear_contact_law)
        return phi >= phi_pl ? r.linear_contact_modulus : 0.;
      const double phi_star = r.random_close_packing - r.contact_guard_distance;
      return internal::contact_law_derivative(r, std::min(phi, phi_star), phi_pl);
    }

    /**
     * d p_c / d phi_pl at fixed phi (Pa), consistent with contact_pressure:
     * -3 E (phi - phi_pl)^2 / (phi_rcp - phi)^5 inside the law, the
     * derivative of its tangent continuation beyond phi*, 0 without
     * contacts.
     */
    inline double
    contact_pressure_plastic_derivative(const GranularRheology &r,
                                        const double            phi,
                                        const double            phi_pl)
    {
      if (r.linear_contact_law)
        return phi >= phi_pl ? -r.linear_contact_modulus : 0.;
      const double phi_star = r.random_close_packing - r.contact_guard_distance;
      const double at       = std::min(phi, phi_star);
      const double excess   = std::max(at - phi_pl, 0.);
      if (excess <= 0)
        return 0.;
      const double gap      = r.random_close_packing - at;
      double       slope    = -3 * r.contact_modulus * excess * excess / std::pow(gap, 5);
      if (phi > phi_star)
        slope -= r.contact_modulus *
                 (6 * excess / std::pow(gap, 5) + 15 * excess * excess / std::pow(gap, 6)) *
                 (phi - phi_star);
      return slope;
    }

    /**
     * The change of p_c by a change @p phi_pl_change of phi_pl at fixed phi,
     * to first order, (d p_c/d phi_pl) phi_pl_change, but no more negative
     * than -p_c: a compacting packing loses its contacts, not more (Pa).
     */
    inline double
    contact_pressure_plastic_change(const GranularRheology &r,
                                    const double            phi,
                                    const double            phi_pl,
                                    const double            phi_pl_change)
    {
      return std::max(contact_pressure_plastic_derivative(r, phi, phi_pl) * phi_pl_change,
                      -contact_pressure(r, phi, phi_pl));
    }

    /**
     * Viscous number I_v = rho_f nu_f |S| / max(p_s, p_floor), with
     * @p fluid_dynamic_viscosity = rho_f nu_f (Pa s) and |S| the shear rate.
     */
    inline double
    viscous_number(const GranularRheology &r,
                   const double            fluid_dynamic_viscosity,
                   const double            shear_rate,
                   const double            solid_pressure)
    {
      return fluid_dynamic_viscosity * shear_rate /
             std::max(solid_pressure, r.pressure_floor);
    }

    /** mu(I_v) = mu_s + dmu / (I_0 / I_v + 1); mu_s at I_v = 0. */
    inline double
    friction_coefficient(const GranularRheology &r, const double viscous_number)
    {
      return r.static_friction + r.friction_increment * viscous_number /
                                   (r.reference_viscous_number + viscous_number);
    }

    /** mu'(I_v) = dmu I_0 / (I_0 + I_v)^2. */
    inline double
    friction_coefficient_derivative(const GranularRheology &r,
                                    const double            viscous_number)
    {
      return r.friction_increment * r.reference_viscous_number /
             std::pow(r.reference_viscous_number + viscous_number, 2);
    }

    /**
     * Frictional kinematic viscosity nu_s = mu p_s / (rho_s sqrt(|S|^2 +
     * lambda_r^2)), at most nu_s,max (m^2/s). The solid stress is
     * 2 rho_s nu_s S, so that |tau_xy| = mu p_s in simple shear.
     */
    inline double
    solid_kinematic_viscosity(const GranularRheology &r,
                              const double            friction,
                              const double            solid_pressure,
                              const double            shear_rate,
                              const double            solid_density)
    {
      const double lambda = r.shear_rate_regularization;
      const double nu     = friction * std::max(solid_pressure, 0.) /
                        (solid_density *
                         std::sqrt(shear_rate * shear_rate + lambda * lambda));
      return std::min(nu, r.max_solid_viscosity);
    }

    /**
     * r = d ln eta_s / d ln |S| of the frictional viscosity eta_s = rho_s
     * nu_s at fixed p_s, for its Newton linearisation:
     *   r = I_v mu'(I_v) / mu - |S|^2 / (|S|^2 + lambda_r^2),
     * mu' = dmu I_0 / (I_0 + I_v)^2; 0 where nu_s is at its cap (or mu = 0).
     */
    inline double
    frictional_viscosity_log_slope(const GranularRheology &r,
                                   const double            viscous_number,
                                   const double            friction,
                                   const double            kinematic_viscosity,
                                   const double            shear_rate)
    {
      if (kinematic_viscosity >= r.max_solid_viscosity || friction <= 0)
        return 0;
      const double slope = friction_coefficient_derivative(r, viscous_number);
      const double lambda = r.shear_rate_regularization;
      return viscous_number * slope / friction -
             shear_rate * shear_rate / (shear_rate * shear_rate + lambda * lambda);
    }

    /**
     * d eta_s / d p_s (s) of the frictional viscosity eta_s = rho_s nu_s at
     * fixed |S|, for its Newton linearisation in the solid pressure p_s of
     * the cell, with I_v read at the pressure of the cell's packing
     * p_e = p_s + (p_e - p_s) (p_e = p_s except in a partly filled surface
     * cell; the difference does not depend on the velocities):
     *   (mu - I_v mu'(I_v) p_s / p_e) / sqrt(|S|^2 + lambda_r^2),
     * mu' = dmu I_0 / (I_0 + I_v)^2, without the I_v term where p_e is
     * below the viscous-number floor (I_v does not depend on p_s there); 0
     * where p_s <= 0 (clamped) or nu_s is at its cap. Inside a packing
     * pass p_e = p_s.
     */
    inline double
    frictional_viscosity_pressure_derivative(const GranularRheology &r,
                                             const double            viscous_number,
                                             const double            friction,
                                             const double            kinematic_viscosity,
                                             const double            solid_pressure,
                                             const double            packing_pressure,
                                             const double            shear_rate)
    {
      if (kinematic_viscosity >= r.max_solid_viscosity || solid_pressure <= 0)
        return 0;
      const double slope = friction_coefficient_derivative(r, viscous_number);
      const double lambda = r.shear_rate_regularization;
      const double d_stress =
        packing_pressure > r.pressure_floor ?
          friction - viscous_number * slope * solid_pressure / packing_pressure :
          friction;
      return d_stress / std::sqrt(shear_rate * shear_rate + lambda * lambda);
    }

    /**
     * Weight of p_ss in the solid pressure p_s = p_c + w p_ss: w = (phi -
     * phi_n) / width clamped to [0, 1], phi_n the network fraction.
     */
    inline double
    network_weight(const GranularRheology &r, const double phi)
    {
      return std::clamp((phi - r.network_solid_fraction) / r.network_transition_width,
                        0.,
                        1.);
    }

    /**
     * The solid fraction phi_e of the packing inside a cell at the surface
     * of a packing, partly filled as the surface passes through it: its
     * grains form the packing below it over part of the cell, clear fluid
     * the rest. From the cell's phi, its packing neighbour's and the one's
     * beyond it (surface_faces(): below and above on a bed, any orientation):
     *   phi_e = phi + s (phi_below - phi)^+,  s = clamp(1 - phi_above / phi, 0, 1),
     * so a cell under clear fluid (phi_above = 0) takes the packing below
     * it, a cell inside a packing (phi_above ~ phi) keeps its own phi, and
     * phi_e is continuous in all three. Without grains phi_e = phi.
     */
    inline double
    packed_solid_fraction(const double phi, const double phi_below, const double phi_above)
    {
      if (!(phi > 0) || !(phi_below > phi))
        return phi;
      return phi + std::clamp(1 - phi_above / phi, 0., 1.) * (phi_below - phi);
    }

    /**
     * The part f = phi / phi_e of a cell that its packing (solid fraction
     * @p packed_fraction, phi_e) fills; 1 inside a packing (phi_e = phi).
     */
    inline double
    packing_fill(const double phi, const double packed_fraction)
    {
      return packed_fraction > phi ? std::max(phi, 0.) / packed_fraction : 1.;
    }

    /**
     * Weight of p_ss in the pressure of the packing of a cell with fill f:
     * w(phi_e) g(f), g(f) = clamp(f / f_t - 1, 0, 1) with f_t the surface
     * fill threshold (a trace of grains above a packing has no p_ss).
     * Inside a packing (phi_e = phi, f = 1) it is the network weight w(phi).
     */
    inline double
    packing_shear_pressure_weight(const GranularRheology &r,
                                  const double            phi,
                                  const double            packed_fraction)
    {
      return network_weight(r, packed_fraction) *
             std::clamp(packing_fill(phi, packed_fraction) / r.surface_fill_threshold - 1,
                        0.,
                        1.);
    }

    /**
     * Weight of p_ss in the mean solid pressure of the cell: the packing's
     * weight times the fill, f w(phi_e) g(f); w(phi) inside a packing.
     */
    inline double
    shear_pressure_weight(const GranularRheology &r,
                          const double            phi,
                          const double            packed_fraction)
    {
      return packing_fill(phi, packed_fraction) *
             packing_shear_pressure_weight(r, phi, packed_fraction);
    }

    /**
     * Solid pressure p_s = p_c(phi, phi_pl) + W p_ss of a cell (Pa, its mean
     * over the cell), W = shear_pressure_weight(phi, phi_e): the one
     * definition the flow and the sources use. Without @p packed_fraction
     * the cell is all packing, W = w(phi).
     */
    inline double
    solid_pressure(const GranularRheology &r,
                   const double            phi,
                   const double            phi_pl,
                   const double            shear_pressure,
                   const double            packed_fraction)
    {
      return contact_pressure(r, phi, phi_pl) +
             shear_pressure_weight(r, phi, packed_fraction) * shear_pressure;
    }

    inline double
    solid_pressure(const GranularRheology &r,
                   const double            phi,
                   const double            phi_pl,
                   const double            shear_pressure)
    {
      return solid_pressure(r, phi, phi_pl, shear_pressure, phi);
    }

    /**
     * The solid pressure of the cell's packing (Pa), the one its viscous
     * number reads: p_c(phi, phi_pl) + w(phi_e) g(f) p_ss, the
     * shear-induced part of the cell's mean over the part f that the
     * packing fills. Inside a packing (f = 1) it is the cell's p_s.
     */
    inline double
    packing_solid_pressure(const GranularRheology &r,
                           const double            phi,
                           const double            phi_pl,
                           const double            shear_pressure,
                           const double            packed_fraction)
    {
      return contact_pressure(r, phi, phi_pl) +
             packing_shear_pressure_weight(r, phi, packed_fraction) * shear_pressure;
    }

    /**
     * 'Packing surface/Cell closures = packed part': p_ss of a surface cell, whose
     * packing is the top of the packing of the cell below it, held to at
     * most the p_ss @p below of that cell in the cell's surface share
     * @p share (s = clamp(1 - phi_above/phi, 0, 1): 1 under clear fluid, 0
     * inside a packing):
     *   (1 - s) p_ss + s min(p_ss, below).
     */
    inline double
    surface_capped_shear_pressure(const double shear_pressure,
                                  const double below,
                                  const double share)
    {
      return (1 - share) * shear_pressure + share * std::min(shear_pressure, below);
    }

    /**
     * 'Packing surface/Cell pressure cap = linear profile': the cap of the p_ss of
     * a surface cell, the packed part of which (the share @p fill f of its
     * height @p height) tops the packing of the cell below (height
     * @p height_below, p_ss @p below at its centre). Under clear fluid the
     * packing's pressure falls linearly to 0 at its surface, a distance
     * h_b/2 + f h above the centre below, and the packed part's mean lies
     * f h/2 below that surface: r = (f h / 2) / (h_b / 2 + f h) (f / (1 +
     * 2 f) for h_b = h). In steady shear p_ss carries the load, so below r
     * is the packed part's share of the weight above the centre below.
     * That holds in the cell's surface share @p share s (1 under clear
     * fluid); where more packing lies on the cell (1 - s) the pressure
     * does not fall to 0 at its top, and only the cell below bounds it:
     *   below ((1 - s) + s r).
     * Without that blend a graded surface (phi falling over several rows)
     * held every row to r of the row below, far under its load.
     */
    inline double
    linear_surface_shear_pressure_cap(const double below,
                                      const double fill,
                                      const double share,
                                      const double height,
                                      const double height_below)
    {
      const double f = std::clamp(fill, 0., 1.);
      const double s = std::clamp(share, 0., 1.);
      const double r = (f * height / 2) / (height_below / 2 + f * height);
      return below * ((1 - s) + s * r);
    }

    /**
     * 'Packing surface/Cell pressure cap = cell weight': the cap of the p_ss of a
     * surface cell (solid fraction @p phi, packed reading @p packed_fraction
     * phi_e, height @p height) on the packing of the cell below (solid
     * fraction @p phi_below, height @p height_below, p_ss @p below at its
     * centre), under the cell above (@p phi_above, @p height_above). The
     * discretisation holds phi constant in a cell, so it spreads the
     * weight of a surface cell's grains over the whole cell, and a column
     * is in balance, with no pore pressure, when every cell's mean solid
     * pressure is the weight above its centre: half its own grains and all
     * above, A. The mean solid pressure of a surface cell is f p_ss (f =
     * phi/phi_e), so in steady shear its p_ss is r of the p_ss below,
     *   r = phi_e (phi h / 2 + A) / (phi (phi_b h_b / 2 + phi h + A))
     * (1/(1 + 2 f) for phi_b = phi_e, h_b = h, A = 0). A = phi_a h_a is all
     * of it only if nothing lies on the cell above, i.e. in the surface
     * share @p share_above s_a of that cell (1 if it is empty); in the rest
     * only the cell below bounds it: below (s_a r + 1 - s_a), r at most 1.
     */
    inline double
    cell_weight_surface_shear_pressure_cap(const double below,
                                           const double phi,
                                           const double packed_fraction,
                                           const double phi_below,
                                           const double phi_above,
                                           const double share_above,
                                           const double height,
                                           const double height_below,
                                           const double height_above)
    {
      if (phi <= 0)
        return below;
      const double s_a   = std::clamp(share_above, 0., 1.);
      const double above = phi_above * height_above;
      const double r     = packed_fraction * (phi * height / 2 + above) /
                       (phi * (phi_below * height_below / 2 + phi * height + above));
      return below * (s_a * std::min(r, 1.) + 1 - s_a);
    }

    /** Equilibrium solid fraction phi_inf = phi_c / (1 + sqrt(I_v)). */
    inline double
    equilibrium_solid_fraction(const GranularRheology &r, const double viscous_number)
    {
      return r.critical_solid_fraction / (1 + std::sqrt(std::max(viscous_number, 0.)));
    }

    /** Dilatancy coefficient delta = K1 (phi - phi_inf), clamped to +-delta_max. */
    inline double
    dilatancy_coefficient(const GranularRheology &r,
                          const double            phi,
                          const double            equilibrium)
    {
      return std::clamp(r.dilatancy_factor * (phi - equilibrium),
                        -r.max_dilatancy,
                        r.max_dilatancy);
    }

    /**
     * Stationary shear-induced pressure p_inf = rho_f nu_f |S| (phi_c/phi -
     * 1)^-2 (Pa), the inverse of phi_inf(I_v); the distance |phi_c/phi - 1|
     * is floored at the guard (p_inf at most rho_f nu_f |S| / guard^2), and
     * phi at network_solid_fraction.
     */
    inline double
    stationary_shear_pressure(const GranularRheology &r,
                              const double            fluid_dynamic_viscosity,
                              const double            shear_rate,
                              const double            phi)
    {
      const double distance =
        std::max(std::abs(r.critical_solid_fraction /
                            std::max(phi, r.network_solid_fraction) -
                          1),
                 r.shear_pressure_guard);
      return fluid_dynamic_viscosity * shear_rate / (distance * distance);
    }

    /**
     * Exact update of d p_ss/dt = -K2 (p_ss - p_inf) |S| over @p dt with
     * p_inf and |S| frozen: p_inf + (p_ss - p_inf) exp(-K2 |S| dt).
     */
    inline double
    relaxed_shear_pressure(const GranularRheology &r,
                           const double            shear_pressure,
                           const double            stationary,
                           const double            shear_rate,
                           const double            dt)
    {
      return stationary + (shear_pressure - stationary) *
                            std::exp(-r.relaxation_factor * shear_rate * dt);
    }

    /**
     * Whether phi_pl evolves in a cell of solid fraction @p phi: only while
     * its grains are in contact, phi >= phi_pl (the reference
     * implementation's delta pos(phi - phi_pl)). Dilatancy is a
     * rearrangement of a contact network; a cell without one keeps its
     * phi_pl, and its grains touch again once they are packed as densely
     * as when they parted. Evolving there, the compaction law raised the
     * phi_pl of sheared suspensions to phi_rcp, where contacts never return.
     */
    inline bool
    plastic_fraction_evolves(const double phi, const double plastic_fraction)
    {
      return phi >= plastic_fraction;
    }

    /**
     * Exact update of d phi_pl/dt = -phi_pl delta |S| over @p dt with delta
     * and |S| frozen: phi_pl exp(-delta |S| dt), at most phi_rcp (no packing
     * has its onset of contacts above random close packing; one step of
     * compaction may carry phi_pl past it).
     */
    inline double
    evolved_plastic_fraction(const GranularRheology &r,
                             const double            plastic_fraction,
                             const double            dilatancy,
                             const double            shear_rate,
                             const double            dt)
    {
      return std::min(plastic_fraction * std::exp(-dilatancy * shear_rate * dt),
                      r.random_close_packing);
    }
  } // namespace physics
} // namespace dilatant

#endif
