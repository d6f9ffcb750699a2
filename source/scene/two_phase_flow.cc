#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>
#include <dilatant/scene/packing_surface_options.h>
#include <dilatant/scene/two_phase_flow.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  TwoPhaseFlow<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Materials");
    {
      prm.declare_entry("Solid density",
                        "2500",
                        Patterns::Double(0.),
                        "Density rho_s of the grains. Units: kg/m^3.");
      prm.declare_entry("Fluid density",
                        "1010",
                        Patterns::Double(0.),
                        "Density rho_f of the pore fluid. Units: kg/m^3.");
      prm.declare_entry("Fluid kinematic viscosity",
                        "1.2e-5",
                        Patterns::Double(0.),
                        "Kinematic viscosity nu_f of the pore fluid. The "
                        "fluid phase stress is 2 rho_f (1 - phi) nu_f S(u_f). "
                        "Units: m^2/s.");
      prm.declare_entry("Grain diameter",
                        "225e-6",
                        Patterns::Double(0.),
                        "Mean grain diameter d. Units: m.");
      prm.declare_entry("Gravitational acceleration",
                        "9.81",
                        Patterns::Double(0.),
                        "Magnitude of gravity, which points in -y unless "
                        "'Slope angle' tilts it. Units: m/s^2.");
      prm.declare_entry("Slope angle",
                        "0",
                        Patterns::Double(0., 89.),
                        "Inclination theta of the bed: x runs down the "
                        "slope, y normal to it, and gravity is g (sin theta, "
                        "-cos theta). Units: degrees.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Drag");
    {
      prm.declare_entry("Engelund alpha",
                        "780",
                        Patterns::Double(0.),
                        "Laminar coefficient alpha_E of Engelund's law "
                        "(780 smooth spheres ... 1500 angular grains). "
                        "Units: none.");
      prm.declare_entry("Engelund beta",
                        "1.8",
                        Patterns::Double(0.),
                        "Turbulent coefficient beta_E of Engelund's law "
                        "(1.8 smooth spheres ... 3.6 angular grains). Units: "
                        "none.");
      prm.declare_entry("Stokes drag floor",
                        "true",
                        Patterns::Bool(),
                        "Whether the drag coefficient is at least the Stokes "
                        "drag of isolated grains, 18 phi rho_f nu_f / d^2. "
                        "Engelund's law is a packed-bed law: its laminar term "
                        "falls like phi^3 and lets the grains of a dilute "
                        "cell settle orders of magnitude too fast. The floor "
                        "binds only below phi = sqrt(18 / alpha_E), 0.152 "
                        "for alpha_E = 780.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Two-phase flow");
    {
      prm.declare_entry("Solid viscosity",
                        "1e3",
                        Patterns::Anything(),
                        "Dynamic viscosity eta_s of the solid phase stress "
                        "2 eta_s S(u_s), as a function of x, y (m) and t (s) "
                        "(the granular rheology replaces it). Units: Pa s.");
      prm.declare_entry("Solid viscosity model",
                        "given function",
                        Patterns::Selection("given function|granular rheology"),
                        "'given function': eta_s is 'Solid viscosity'. "
                        "'granular rheology': the frictional viscosity of "
                        "mu(I_v), eta_s = rho_s nu_s with nu_s = mu(I_v) p_s / "
                        "(rho_s sqrt(|S|^2 + lambda_r^2)) (capped), I_v = "
                        "rho_f nu_f |S| / p_s, |S| = sqrt(2 S:S) of the solid "
                        "velocity of the last Picard iterate and p_s the "
                        "contact pressure at the end of the step (needs "
                        "'Solid pressure = contact pressure'); see "
                        "'Granular rheology'.");
      prm.declare_entry("Nonlinear scheme",
                        "Newton",
                        Patterns::Selection("Picard|Newton"),
                        "How the frictional viscosity of 'Solid viscosity "
                        "model = granular rheology' is linearised in the "
                        "nonlinear iterations of a step: 'Picard' freezes "
                        "it at the last iterate (from rest |S| grows by "
                        "about the ratio of shear stress to yield stress "
                        "per iteration: the first steps of a collapse take "
                        "tens of iterations, later ones a few; with "
                        "'Nonlinear tolerance' 1e-2 the Rondon columns' "
                        "series at 1 ms steps lie 2.5-9 % from those of "
                        "0.25 ms steps, "
                        "doc/studies/rondon_nonlinear_scheme.md); "
                        "'Newton' adds its "
                        "derivatives with respect to |S| and to the "
                        "end-of-step solid pressure (drag and convection "
                        "stay Picard): quadratic on the avalanche layer; on "
                        "a 2D collapse from rest it converges only with a "
                        "bounded tangent and a line search ('Newton tangent "
                        "safety factor' 0.9, 'Maximum line search steps' 5), "
                        "and then takes a third to a half of Picard's "
                        "iterations and half to four fifths of its wall "
                        "time at a tolerance of 1e-3 "
                        "(doc/studies/rondon_nonlinear_scheme.md). "
                        "Both iterate to the same convergence test "
                        "('Nonlinear tolerance').");
      prm.declare_entry("Newton tangent safety factor",
                        "1",
                        Patterns::Double(0., 1.),
                        "With 'Nonlinear scheme = Newton': the derivative "
                        "of the frictional viscosity with respect to |S| "
                        "enters the tangent as 2 eta_s (1 + r) along the "
                        "iterate's S (r = d ln eta_s / d ln |S|, near -1 "
                        "where the friction barely depends on I_v), with r "
                        "bounded below by minus this factor, so that the "
                        "tangent stays at least (1 - factor) times the "
                        "Picard one (ASPECT's SPD safety factor, for a "
                        "viscosity that depends on |S| only). 1: the exact "
                        "derivative, quadratic convergence on the avalanche "
                        "layer, where 0.9 does not converge; the Rondon "
                        "columns from rest converge with 0.9 and 'Maximum "
                        "line search steps' 5, not with 1 "
                        "(doc/studies/rondon_nonlinear_scheme.md). Units: "
                        "none.");
      prm.declare_entry("Coupling scheme",
                        "single pass",
                        Patterns::Selection("single pass|iterated"),
                        "How a step couples the flow and the transport of "
                        "phi, phi_pl and p_ss. 'single pass': the flow with "
                        "the closures of the state at the start of the step "
                        "(the contact pressure linearised implicitly about "
                        "it), then the transport with the new solid "
                        "velocity. 'iterated': Picard passes, each flow with "
                        "the closures of the state the last pass ended with "
                        "(the contact pressure linearised about it) and a "
                        "transport from the start of the step, until phi "
                        "and phi_pl at the end of the step change by at "
                        "most 'Coupling tolerance' times their change over "
                        "the step between two passes: the "
                        "closures, the contact pressure included, are then "
                        "those of the end of the step (backward Euler). "
                        "Needs 'Transport solid fraction = true'.");
      prm.declare_entry("Coupling tolerance",
                        "1e-3",
                        Patterns::Double(0.),
                        "'Coupling scheme = iterated': a step has converged "
                        "when the largest change of phi and phi_pl of a cell "
                        "between two passes is at most this times their "
                        "largest change over the step. Must be > 0. Units: "
                        "none.");
      prm.declare_entry("Maximum coupling iterations",
                        "10",
                        Patterns::Integer(1),
                        "'Coupling scheme = iterated': passes per step; a "
                        "step that has not converged after them is cut "
                        "like one whose flow solve fails.");
      prm.declare_entry("Inertia",
                        "off",
                        Patterns::Selection("off|BDF1|BDF2"),
                        "Time derivative of the momentum equations: 'off' "
                        "(quasi-static balance at every instant), 'BDF1' "
                        "(backward Euler) or 'BDF2' (second-order backward "
                        "differences with variable step; BDF1 on the first "
                        "step).");
      prm.declare_entry("Convection",
                        "false",
                        Patterns::Bool(),
                        "Whether the momentum equations carry the convection "
                        "rho phi (u.grad) u of each phase, linearised by "
                        "Picard iterations. Needs Inertia other than 'off'.");
      prm.declare_entry("Report power budget",
                        "false",
                        Patterns::Bool(),
                        "Whether every step reports the power of each term of "
                        "the flow equations on the new solution (statistics "
                        "columns in W per metre of width, and the kinetic "
                        "energy in J/m): the weight, and its part on the solid "
                        "velocity without face flux (u_s - Pi u_s, which moves "
                        "no grains in the transport of phi), in all cells and "
                        "in those without solid pressure; inertia, viscous and "
                        "drag dissipation, pore pressure, the contact pressure "
                        "on face fluxes and without, and the residual of their "
                        "balance; its time is the timing summary's 'power budget'.");
      prm.declare_entry("Solid pressure",
                        "none",
                        Patterns::Selection("none|lithostatic|contact pressure"),
                        "Stress that carries the buoyant weight of the "
                        "grains. 'contact pressure': the contact pressure "
                        "p_c(phi, phi_pl) of 'Granular rheology', per cell, "
                        "linearised implicitly in each step (no elastic "
                        "time-step limit), against the grain weight applied "
                        "through the cell faces (doc/model.md). 'none': the "
                        "weight is carried by drag and viscous stress only. "
                        "'lithostatic': a stand-in for tests of the flow "
                        "alone, the solid pressure of a laterally uniform "
                        "settled bed, whose gradient balances the weight "
                        "normal to the bed, phi (rho_s - rho_f) g cos(theta), "
                        "at every point.");
      prm.declare_entry("Transport solid fraction",
                        "true",
                        Patterns::Bool(),
                        "Whether phi moves with the solid velocity (upwind "
                        "finite volumes, conservative). 'false' keeps the "
                        "initial phi, e.g. to study a flow through a given "
                        "bed; then nothing of the transport is computed.");
      prm.enter_subsection("Clear fluid");
      {
        prm.declare_entry("Residual solid fraction",
                          "1e-3",
                          Patterns::Double(0., 0.1),
                          "phi_res: with inertia on, the solid inertia "
                          "uses max(phi, phi_res), so rho_s phi / dt never "
                          "vanishes. Units: none.");
        prm.declare_entry("Masking solid fraction",
                          "1e-3",
                          Patterns::Double(0., 0.1),
                          "phi_min: below it a masking drag ties u_s to "
                          "u_f, growing linearly to its full value at phi "
                          "= 0. 0 switches the masking off. Units: none.");
        prm.declare_entry("Masking drag coefficient",
                          "1e6",
                          Patterns::Double(0.),
                          "Masking drag at phi = 0. It must exceed "
                          "eta/h^2 of the finest cells for u_s to follow "
                          "u_f. Units: kg m^-3 s^-1.");
        prm.declare_entry("Background solid viscosity",
                          "1e-4",
                          Patterns::Double(0.),
                          "Viscosity added to the solid everywhere, so "
                          "that its momentum equation stays elliptic where "
                          "the solid is dilute but not masked. In clear "
                          "fluid the masked solid moves with the fluid and "
                          "this viscosity adds to the fluid's, so keep it "
                          "well below rho_f nu_f (1.2e-2 Pa s for the "
                          "Rondon fluid). Units: Pa s.");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  TwoPhaseFlow<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Materials");
    solid_density             = prm.get_double("Solid density");
    fluid_density             = prm.get_double("Fluid density");
    fluid_kinematic_viscosity = prm.get_double("Fluid kinematic viscosity");
    drag.grain_diameter       = prm.get_double("Grain diameter");
    gravity                   = prm.get_double("Gravitational acceleration");
    slope_angle = prm.get_double("Slope angle") * numbers::PI / 180;
    require_entry(drag.grain_diameter > 0,
                  "Materials/Grain diameter",
                  prm.get("Grain diameter"),
                  "it must be positive");
    prm.leave_subsection();

    prm.enter_subsection("Drag");
    drag.alpha = prm.get_double("Engelund alpha");
    drag.beta  = prm.get_double("Engelund beta");
    drag.stokes_floor = prm.get_bool("Stokes drag floor");
    prm.leave_subsection();

    prm.enter_subsection("Two-phase flow");
    {
      solid_viscosity = parse_function_entry<dim>(
        "Two-phase flow/Solid viscosity", prm.get("Solid viscosity"), 1, true);

      const std::string inertia_name = prm.get("Inertia");
      inertia    = inertia_name == "off"  ? Inertia::off :
                   inertia_name == "BDF1" ? Inertia::bdf1 :
                                            Inertia::bdf2;
      convection = prm.get_bool("Convection");
      report_power_budget = prm.get_bool("Report power budget");
      require_entry(!convection || inertia != Inertia::off,
                    "Two-phase flow/Convection",
                    prm.get("Convection"),
                    "convection needs inertia: set 'Inertia' to BDF1 or BDF2 "
                    "or 'Convection' to false");
      solid_pressure           = prm.get("Solid pressure");
      frictional_viscosity =
        prm.get("Solid viscosity model") == "granular rheology";
      {
        const std::string scheme = prm.get("Nonlinear scheme");
        viscosity_scheme         = scheme == "Newton" ? ViscosityScheme::newton :
                                                        ViscosityScheme::picard;
      }
      newton_tangent_safety = prm.get_double("Newton tangent safety factor");
      require_entry(!frictional_viscosity || uses_contact_pressure(),
                    "Two-phase flow/Solid viscosity model",
                    prm.get("Solid viscosity model"),
                    "the frictional viscosity needs the solid pressure: set "
                    "'Solid pressure' to 'contact pressure'");
      transport                = prm.get_bool("Transport solid fraction");
      iterated_coupling = prm.get("Coupling scheme") == "iterated";
      coupling_tolerance      = prm.get_double("Coupling tolerance");
      max_coupling_iterations = prm.get_integer("Maximum coupling iterations");
      require_entry(!iterated_coupling || transport,
                    "Two-phase flow/Coupling scheme",
                    prm.get("Coupling scheme"),
                    "an iterated coupling needs 'Transport solid fraction = "
                    "true'");
      require_entry(coupling_tolerance > 0,
                    "Two-phase flow/Coupling tolerance",
                    prm.get("Coupling tolerance"),
                    "it must be > 0");

      prm.enter_subsection("Clear fluid");
      clear_fluid.residual_solid_fraction =
        prm.get_double("Residual solid fraction");
      clear_fluid.masking_solid_fraction =
        prm.get_double("Masking solid fraction");
      clear_fluid.masking_drag = prm.get_double("Masking drag coefficient");
      clear_fluid.background_solid_viscosity =
        prm.get_double("Background solid viscosity");
      prm.leave_subsection();
    }
    prm.leave_subsection();

    linear_surface_gradient =
      PackingSurfaceOptions::parse_parameters(prm).linear_pressure_gradient;
  }



  template <int dim>
  std::array<double, 3>
  TwoPhaseFlow<dim>::bdf_weights(const double       step_size,
                                 const double       previous_step_size,
                                 const unsigned int step_number) const
  {
    if (inertia == Inertia::off)
      return {{0, 0, 0}};
    if (inertia == Inertia::bdf1 || step_number <= 1 || previous_step_size <= 0)
      return {{1, -1, 0}};
    // Variable-step BDF2, omega = dt_n / dt_{n-1}.
    const double omega = step_size / previous_step_size;
    return {{(1 + 2 * omega) / (1 + omega),
             -(1 + omega),
             omega * omega / (1 + omega)}};
  }



  template <int dim>
  Tensor<1, dim>
  TwoPhaseFlow<dim>::gravity_vector() const
  {
    Tensor<1, dim> g;
    g[0]       = gravity * std::sin(slope_angle);
    g[dim - 1] = -gravity * std::cos(slope_angle);
    return g;
  }



  template <int dim>
  Tensor<1, dim>
  TwoPhaseFlow<dim>::weight_gravity() const
  {
    Tensor<1, dim> g = gravity_vector();
    if (solid_pressure == "lithostatic")
      g[dim - 1] = 0;
    return g;
  }



  template <int dim>
  bool
  TwoPhaseFlow<dim>::is_nonlinear() const
  {
    return drag.beta > 0 || convection || frictional_viscosity;
  }



  template class TwoPhaseFlow<2>;
} // namespace dilatant
