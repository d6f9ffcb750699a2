#ifndef dilatant_discretization_flow_power_budget_h
#define dilatant_discretization_flow_power_budget_h

#include <dilatant/discretization/flow_system.h>

namespace dilatant
{
  /**
   * The power of each term of the flow equations on their solution (W per
   * metre of width in 2D): each term of the weak form with the solution
   * itself as test function, u_s for the solid momentum, u_f for the fluid
   * one, p for the continuity. At a converged solution the terms balance:
   *   weight = inertia + dissipation + pore pressure + contact pressure.
   * The weight is split by what the transport sees: phi moves with the face
   * fluxes of u_s alone (Pi u_s, the lowest-order Raviart-Thomas
   * interpolant), so the weight's work on u_s - Pi u_s lowers no grain.
   */
  struct FlowPowerBudget
  {
    /** int phi (rho_s - rho_f) g . u_s */
    double weight = 0;
    /** The part on u_s - Pi u_s, and that in cells without solid pressure. */
    double weight_without_face_flux = 0, weight_without_face_flux_free = 0;
    /** BDF inertia: the change of the kinetic energy plus its numerical
     *  dissipation, per step size. */
    double inertia = 0;
    /** int 2 eta S:S of each phase; int beta |u_s - u_f|^2. */
    double solid_viscous = 0, fluid_viscous = 0, drag = 0;
    /** int grad p . (phi u_s + (1 - phi) u_f): 0 where the continuity holds. */
    double pore_pressure = 0;
    /** The contact pressure at the end of the step: -sum_K p_c,K int_K div u_s,
     *  and its reconstructed gradient on u_s - Pi u_s. */
    double contact_face_flux = 0, contact_without_face_flux = 0;
    /** int (rho_s phi |u_s|^2 + rho_f (1 - phi) |u_f|^2) / 2 (J per m). */
    double kinetic_energy = 0;

    /** What the terms leave unbalanced (the nonlinear residual's share). */
    double
    residual() const
    {
      return inertia + solid_viscous + fluid_viscous + drag + pore_pressure +
             contact_face_flux + contact_without_face_flux - weight;
    }
  };

  /**
   * The budget of @p solution (ghosted) with the coefficients of @p model,
   * which must be those the solution was computed with; the buoyant weight
   * of the grains is the model's phi FlowCoefficients::unit_fraction_weight.
   * The cells must be rectangles (as for the contact pressure).
   */
  template <int dim>
  FlowPowerBudget
  flow_power_budget(const FlowSystem<dim>                       &system,
                    const FlowCoefficientModel<dim>             &model,
                    const dealii::TrilinosWrappers::MPI::Vector &solution,
                    const double                                 solid_density,
                    const double                                 fluid_density);
} // namespace dilatant

#endif
