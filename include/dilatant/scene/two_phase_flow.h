#ifndef dilatant_scene_two_phase_flow_h
#define dilatant_scene_two_phase_flow_h

#include <dilatant/discretization/flow_coefficients.h>
#include <dilatant/physics/clear_fluid.h>
#include <dilatant/physics/drag.h>
#include <dilatant/physics/granular_rheology.h>
#include <dilatant/scene/granular_state.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <memory>
#include <string>

namespace dilatant
{
  template <int dim>
  class SolidFaceFluxes;

  /** How the time derivative of the momentum equations is discretised. */
  enum class Inertia
  {
    off,  // quasi-static: the momentum balances hold at every instant
    bdf1, // backward Euler
    bdf2  // second-order backward differences (variable step)
  };

  /**
   * The two-phase flow equations of a scene with the solid fraction taken as
   * a given field: materials, drag, gravity, viscosities, inertia and the
   * clear-fluid regularisation. Produces the FlowCoefficients that the flow
   * system assembles. Subsections "Materials", "Drag" and "Two-phase flow".
   */
  template <int dim>
  class TwoPhaseFlow
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** What the coefficients of one nonlinear iterate depend on. */
    struct State
    {
      /** The solid fraction field (ghosted). */
      const dealii::DoFHandler<dim>             *solid_fraction_dofs = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *solid_fraction     = nullptr;
      /** The flow DoFs and the current iterate, u^n and u^{n-1} (ghosted). */
      const dealii::DoFHandler<dim>             *flow_dofs = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *iterate   = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *old       = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *older     = nullptr;
      /** New time t^{n+1} and step size (s). */
      double time      = 0;
      double step_size = 0;
      /**
       * BDF weights: du/dt = (a0 u^{n+1} + a1 u^n + a2 u^{n-1}) / dt;
       * all zero without inertia.
       */
      std::array<double, 3> bdf = {{0, 0, 0}};
      /**
       * The packing law, and phi_pl and p_ss per cell (uniform phi_pl and
       * no p_ss where the scene does not evolve them), for 'Solid pressure
       * = contact pressure'.
       */
      const physics::GranularRheology *rheology = nullptr;
      const GranularState<dim>        *granular = nullptr;
      /**
       * 'Coupling scheme = iterated', passes after the first: the flow of
       * the previous pass (ghosted). The fields above then hold the state
       * that pass ended with, and the contact pressure is linearised about
       * it: p_c = p_c(phi^k) - zeta (mean div u_s - mean div u_s^k).
       */
      const dealii::TrilinosWrappers::MPI::Vector *previous_pass = nullptr;
      /** The solid face fluxes of u^n, for the weight of suspended grains
       *  with the contact pressure (FlowCoefficients::suspended_share). */
      const SolidFaceFluxes<dim> *step_start_fluxes = nullptr;
    };

    /** BDF weights for this step, from the current and previous step sizes. */
    std::array<double, 3>
    bdf_weights(const double       step_size,
                const double       previous_step_size,
                const unsigned int step_number) const;

    /** The coefficient model for @p state (which must outlive it). */
    std::unique_ptr<FlowCoefficientModel<dim>>
    coefficients(const State &state) const;

    /** Whether the coefficients depend on the velocities (Picard needed). */
    bool
    is_nonlinear() const;

    double solid_density           = 2500;
    double fluid_density           = 1010;
    double fluid_kinematic_viscosity = 1.2e-5;
    double gravity                 = 9.81;
    /** Inclination of the bed (radians): x down the slope. */
    double slope_angle = 0;

    /** g (sin theta, -cos theta) (m/s^2). */
    dealii::Tensor<1, dim>
    gravity_vector() const;

    /**
     * The gravity the buoyant weight of the grains, phi (rho_s - rho_f) g,
     * acts with in the solid momentum: g, without its vertical part with
     * 'Solid pressure = lithostatic', whose pressure carries it (m/s^2).
     */
    dealii::Tensor<1, dim>
    weight_gravity() const;

    physics::EngelundDrag             drag;
    physics::ClearFluidRegularization clear_fluid;

    Inertia inertia    = Inertia::off;
    bool    convection = false;
    /** 'Report power budget': the power of each term, every step. */
    bool report_power_budget = false;
    /** Whether phi moves with the solid. */
    bool transport = true;
    /** "none", "lithostatic" or "contact pressure" (see the entry). */
    std::string solid_pressure = "none";
    /**
     * 'Packing surface/Cell pressure gradient = linear profile': the
     * reconstructed solid-pressure gradient places the surface of a packing
     * inside a partly filled neighbour (packing_surface.h).
     */
    bool linear_surface_gradient = false;

    bool
    uses_contact_pressure() const
    {
      return solid_pressure == "contact pressure";
    }

    /** Solid viscosity eta_s(x, y, t) (Pa s), unless frictional. */
    std::shared_ptr<dealii::FunctionParser<dim>> solid_viscosity;
    /** Whether eta_s is the frictional rho_s nu_s(mu(I_v), p_s, |S|). */
    bool frictional_viscosity = false;
    /**
     * 'Nonlinear scheme': how a step treats the frictional viscosity. Picard
     * freezes it at the last iterate, Newton adds its derivatives.
     */
    enum class ViscosityScheme
    {
      picard,
      newton
    };
    ViscosityScheme viscosity_scheme = ViscosityScheme::newton;
    /** 'Newton tangent safety factor': the log slope of the frictional
     *  viscosity in the tangent is bounded below by its negative. */
    double newton_tangent_safety = 1;

    bool
    newton() const
    {
      return frictional_viscosity && viscosity_scheme == ViscosityScheme::newton;
    }

    /** How the nonlinear iterations are named in the log: "Newton" where
     *  the frictional viscosity is linearised by Newton, else "Picard". */
    std::string
    nonlinear_scheme() const
    {
      return newton() ? "Newton" : "Picard";
    }

    /**
     * 'Coupling scheme': whether a step repeats flow and transport until
     * phi and phi_pl at its end change between two passes by at most
     * coupling_tolerance times their change over the step (else one pass).
     */
    bool         iterated_coupling       = false;
    double       coupling_tolerance      = 1e-3;
    unsigned int max_coupling_iterations = 10;
  };
} // namespace dilatant

#endif
