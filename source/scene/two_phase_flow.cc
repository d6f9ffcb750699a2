#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/packing_surface.h>
#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>
#include <dilatant/physics/strain_rate.h>
#include <dilatant/scene/two_phase_flow.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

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
                        "it at the last iterate (from rest |S| grows only "
                        "by tan(theta)/mu_s per iteration, so it can take "
                        "hundreds of iterations); 'Newton' adds its "
                        "derivatives with respect to |S| and to the "
                        "end-of-step solid pressure (drag and convection "
                        "stay Picard). The convergence test is the same.");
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
      prm.declare_entry("Surface cell pressure gradient",
                        "face distance",
                        Patterns::Selection("face distance|linear profile"),
                        "With 'Solid pressure = contact pressure': how the "
                        "solid-pressure gradient reconstructed in a cell "
                        "reads a face neighbour that holds only the top of "
                        "the cell's packing. 'face distance': a neighbour "
                        "with solid pressure counts as a full cell (centre "
                        "difference), one without as the surface of the "
                        "packing at the shared face; the switch between the "
                        "two jumps by a factor 2 as soon as the neighbour's "
                        "pressure turns positive. 'linear profile': a "
                        "neighbour with less than h_n/(2 h_n + h) of the "
                        "cell's pressure (1/3 on a uniform mesh; h, h_n the "
                        "widths of the cell and the neighbour along the "
                        "axis) holds the surface inside it, where a pressure "
                        "falling linearly to 0 gives both cell means; the "
                        "neighbour's own gradient is then that of the "
                        "packing over the part of it the packing fills, in "
                        "the share 1 - phi_beyond/phi_n (phi_beyond of its "
                        "neighbour on the far side), the rest its centre "
                        "differences. Continuous in the pressures, equal to "
                        "the centre difference from that ratio on, and "
                        "exact for a packing at rest. Experimental: it "
                        "changes neither the loose avalanche's late pore "
                        "pressure nor, with 'Surface cell closures = packed "
                        "part', the Newton failures of the dense ones "
                        "(doc/model.md, \"Contact pressure\").");
      prm.declare_entry("Transport solid fraction",
                        "true",
                        Patterns::Bool(),
                        "Whether phi moves with the solid velocity (upwind "
                        "finite volumes, conservative). 'false' keeps the "
                        "initial phi, e.g. to study a flow through a given "
                        "bed; then nothing of the transport is computed.");
      prm.declare_entry("Surface transport",
                        "upwind",
                        Patterns::Selection("upwind|sharp surface"),
                        "How phi crosses the upper face of a cell (the face "
                        "most nearly against gravity). 'upwind': with the "
                        "cell's mean phi, so a packing rising through a cell "
                        "leaks grains into the clear fluid above long before "
                        "its surface reaches that face. 'sharp surface': a "
                        "cell under sparser grains holds its phi as a "
                        "packing of phi_e at its bottom (phi_e as in "
                        "'Surface cell closures = packed part') and lets "
                        "out only the share 1 - s (1 - r) of it, s = "
                        "clamp(1 - phi_above/phi, 0, 1), r rising from 0 at "
                        "the fill phi/phi_e = 'Surface outflow onset fill' "
                        "to 1 when full: a cell inside a packing (s ~ 0) is "
                        "the upwind cell. Conservative; needs 'Transport "
                        "solid fraction' and gravity; the avalanche "
                        "scene's (doc/model.md, 'Transport of phi').");
      prm.declare_entry("Surface outflow onset fill",
                        "0.9",
                        Patterns::Double(0., 0.999),
                        "'Surface transport = sharp surface': the fill "
                        "phi/phi_e of a surface cell from which its grains "
                        "begin to leave through its upper face (all of them "
                        "at fill 1). Units: none.");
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
      require_entry(!convection || inertia != Inertia::off,
                    "Two-phase flow/Convection",
                    prm.get("Convection"),
                    "convection needs inertia: set 'Inertia' to BDF1 or BDF2 "
                    "or 'Convection' to false");
      solid_pressure           = prm.get("Solid pressure");
      linear_surface_gradient =
        prm.get("Surface cell pressure gradient") == "linear profile";
      frictional_viscosity =
        prm.get("Solid viscosity model") == "granular rheology";
      newton = prm.get("Nonlinear scheme") == "Newton";
      require_entry(!frictional_viscosity || uses_contact_pressure(),
                    "Two-phase flow/Solid viscosity model",
                    prm.get("Solid viscosity model"),
                    "the frictional viscosity needs the solid pressure: set "
                    "'Solid pressure' to 'contact pressure'");
      transport                = prm.get_bool("Transport solid fraction");
      sharp_surface            = prm.get("Surface transport") == "sharp surface";
      surface_onset_fill       = prm.get_double("Surface outflow onset fill");
      require_entry(!sharp_surface || transport,
                    "Two-phase flow/Surface transport",
                    prm.get("Surface transport"),
                    "needs 'Transport solid fraction = true'");
      require_entry(!sharp_surface || gravity > 0,
                    "Two-phase flow/Surface transport",
                    prm.get("Surface transport"),
                    "needs gravity to tell the upper face: set "
                    "'Materials/Gravitational acceleration' above 0");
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
  bool
  TwoPhaseFlow<dim>::is_nonlinear() const
  {
    return drag.beta > 0 || convection || frictional_viscosity;
  }



  namespace
  {
    template <int dim>
    class Coefficients : public FlowCoefficientModel<dim>
    {
    public:
      Coefficients(const TwoPhaseFlow<dim>                   &flow,
                   const typename TwoPhaseFlow<dim>::State &state)
        : flow(flow)
        , state(state)
        , quadrature(FlowSystem<dim>::quadrature())
        , phi_values(state.solid_fraction_dofs->get_fe(), quadrature, update_values)
        , phi_face_values(state.solid_fraction_dofs->get_fe(),
                          QGauss<dim - 1>(3),
                          update_values)
        , flow_values(state.flow_dofs->get_fe(), quadrature, update_values)
        , flow_values_gradients(state.flow_dofs->get_fe(),
                                quadrature,
                                update_gradients | update_JxW_values)
        , flow_face_values(state.flow_dofs->get_fe(),
                           QGauss<dim - 1>(3),
                           update_values | update_normal_vectors | update_JxW_values)
        , strain_rate(quadrature.size())
        , divergence(quadrature.size())
        , phi(quadrature.size())
        , u_s(quadrature.size())
        , u_f(quadrature.size())
        , u_s_old(quadrature.size())
        , u_f_old(quadrature.size())
        , u_s_older(quadrature.size())
        , u_f_older(quadrature.size())
      {
        flow.solid_viscosity->set_time(state.time);
      }

      void
      evaluate(const typename Triangulation<dim>::active_cell_iterator &cell,
               const std::vector<Point<dim>> &points,
               FlowCoefficients<dim>         &c) const override
      {
        AssertDimension(points.size(), quadrature.size());
        const auto phi_cell = dof_cell<dim>(cell, *state.solid_fraction_dofs);
        phi_values.reinit(phi_cell);
        phi_values.get_function_values(*state.solid_fraction, phi);

        const auto flow_cell = dof_cell<dim>(cell, *state.flow_dofs);
        flow_values.reinit(flow_cell);
        const FEValuesExtractors::Vector solid(0), fluid(dim);
        flow_values[solid].get_function_values(*state.iterate, u_s);
        flow_values[fluid].get_function_values(*state.iterate, u_f);
        const bool inertia = flow.inertia != Inertia::off;
        if (inertia)
          {
            flow_values[solid].get_function_values(*state.old, u_s_old);
            flow_values[fluid].get_function_values(*state.old, u_f_old);
            flow_values[solid].get_function_values(*state.older, u_s_older);
            flow_values[fluid].get_function_values(*state.older, u_f_older);
          }

        const double rho_s = flow.solid_density, rho_f = flow.fluid_density;
        const double nu_f  = flow.fluid_kinematic_viscosity;
        const auto  &a     = state.bdf;
        const Tensor<1, dim> down = flow.gravity_vector();

        c.advection = flow.convection;
        const bool newton = flow.frictional_viscosity && flow.newton;
        c.viscosity_tangent = newton;
        c.contact   = flow.uses_contact_pressure();
        if (c.contact)
          contact_pressure(phi_cell, state.step_size, c);
        // The frictional viscosity: |S| of the iterate, p_s = p_c at the end
        // of the step as the iterate compacts the cell.
        double solid_pressure = 0, packing_pressure = 0;
        if (flow.frictional_viscosity)
          {
            flow_values_gradients.reinit(flow_cell);
            flow_values_gradients[solid].get_function_symmetric_gradients(
              *state.iterate, strain_rate);
            // The iterate's compaction rate: its cell-mean divergence, or
            // with upwind ratios (passes after the first) its weighted face
            // fluxes, computed with the ratios.
            double compaction = 0;
            if (c.contact && upwind_weighted)
              {
                for (const unsigned int f : phi_cell->face_indices())
                  compaction += c.contact_faces[f].upwind_ratio * fluxes[f];
                compaction /= phi_cell->measure();
              }
            else
              {
                double volume = 0;
                for (unsigned int q = 0; q < points.size(); ++q)
                  {
                    compaction += trace(strain_rate[q]) * flow_values_gradients.JxW(q);
                    volume += flow_values_gradients.JxW(q);
                  }
                compaction /= volume;
              }
            c.solid_pressure_iterate_change = -c.contact_bulk_viscosity * compaction;
            solid_pressure = std::max(
              c.contact_pressure_start + c.solid_pressure_iterate_change, 0.);
            packing_pressure =
              c.contact ? std::max(solid_pressure + packing_pressure_excess, 0.) :
                          solid_pressure;
          }
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            // The Q1 interpolant of a field in [0, phi_rcp) stays in it.
            const double phi_q = std::max(phi[q], 0.);
            c.solid_fraction[q]          = phi_q;

            if (flow.frictional_viscosity)
              {
                const auto &law = *state.rheology;
                const double shear_rate = physics::shear_rate(strain_rate[q]);
                const double I          = physics::viscous_number(
                  law, rho_f * nu_f, shear_rate, packing_pressure);
                const double friction = physics::friction_coefficient(law, I);
                const double nu = physics::solid_kinematic_viscosity(
                  law, friction, solid_pressure, shear_rate, rho_s);
                c.solid_viscosity[q] =
                  rho_s * nu + flow.clear_fluid.background_solid_viscosity;
                if (newton)
                  {
                    const double r = physics::frictional_viscosity_log_slope(
                      law, I, friction, nu, shear_rate);
                    c.solid_viscosity_slope[q] = rho_s * nu * r;
                    c.solid_strain_rate[q]     = strain_rate[q];
                    c.solid_viscosity_pressure_slope[q] =
                      physics::frictional_viscosity_pressure_derivative(
                        law, I, friction, nu, solid_pressure, packing_pressure, shear_rate);
                  }
              }
            else
              c.solid_viscosity[q] =
                flow.solid_viscosity->value(points[q]) +
                flow.clear_fluid.background_solid_viscosity;
            c.fluid_viscosity[q] = rho_f * nu_f * (1 - phi_q);

            const double relative_speed = (u_f[q] - u_s[q]).norm();
            c.drag[q] =
              physics::interphase_drag_coefficient(
                flow.drag, phi_q, relative_speed, rho_f, nu_f) +
              physics::masking_drag_coefficient(flow.clear_fluid, phi_q);

            // Buoyant weight of the grains (p is the excess pore pressure).
            c.solid_force[q] = phi_q * (rho_s - rho_f) * down;
            if (flow.solid_pressure == "lithostatic")
              c.solid_force[q][dim - 1] -= phi_q * (rho_s - rho_f) * down[dim - 1];
            c.fluid_force[q] = Tensor<1, dim>();
            c.mass_source[q] = 0;
            c.solid_mass[q] = c.fluid_mass[q] = 0;
            if (inertia)
              {
                const double phi_i =
                  physics::inertial_solid_fraction(flow.clear_fluid, phi_q);
                const double dt  = state.step_size;
                const double m_s = rho_s * phi_i / dt;
                const double m_f = rho_f * (1 - phi_q) / dt;
                c.solid_mass[q]  = a[0] * m_s;
                c.fluid_mass[q]  = a[0] * m_f;
                c.solid_force[q] -= m_s * (a[1] * u_s_old[q] + a[2] * u_s_older[q]);
                c.fluid_force[q] -= m_f * (a[1] * u_f_old[q] + a[2] * u_f_older[q]);
                if (flow.convection)
                  {
                    c.solid_advection[q] = rho_s * phi_i * u_s[q];
                    c.fluid_advection[q] = rho_f * (1 - phi_q) * u_f[q];
                  }
              }
          }
      }

      void
      boundary_solid_fraction(
        const typename Triangulation<dim>::active_cell_iterator &cell,
        const unsigned int                                      face_no,
        [[maybe_unused]] const std::vector<Point<dim>>         &points,
        std::vector<double> &solid_fraction) const override
      {
        const auto phi_cell = dof_cell<dim>(cell, *state.solid_fraction_dofs);
        phi_face_values.reinit(phi_cell, face_no);
        AssertDimension(points.size(), phi_face_values.n_quadrature_points);
        phi_face_values.get_function_values(*state.solid_fraction, solid_fraction);
        for (double &phi : solid_fraction)
          phi = std::max(phi, 0.);
      }

    private:
      /** int_f u_s . n over each face f of the cell, u_s of @p flow_vector. */
      void
      face_fluxes(const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
                  const TrilinosWrappers::MPI::Vector                  &flow_vector,
                  std::vector<double>                                  &fluxes) const
      {
        const auto flow_cell = dof_cell<dim>(phi_cell, *state.flow_dofs);
        const FEValuesExtractors::Vector solid(0);
        fluxes.assign(phi_cell->n_faces(), 0.);
        face_u_s.resize(flow_face_values.n_quadrature_points);
        for (const unsigned int f : phi_cell->face_indices())
          {
            flow_face_values.reinit(flow_cell, f);
            flow_face_values[solid].get_function_values(flow_vector, face_u_s);
            for (unsigned int q = 0; q < face_u_s.size(); ++q)
              fluxes[f] += face_u_s[q] * flow_face_values.normal_vector(q) *
                           flow_face_values.JxW(q);
          }
      }

      /**
       * The solid pressure p_c(phi^n, phi_pl) + p_ss of the cell, its bulk
       * viscosity dt phi dp_c/dphi, and the weights of the reconstructed
       * gradient: per axis the mean of the differences to the face
       * neighbours over their centre distance; towards a neighbour without
       * solid pressure the difference is taken over the distance to the
       * shared face, the surface of the packing; wall faces are left out.
       * With 'linear profile' a neighbour with little pressure holds the
       * surface inside it, and a cell with little pressure next to a
       * packing takes that packing's gradient (packing_surface.h).
       * The cells must be rectangles (the tank meshes are).
       */
      void
      contact_pressure(const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
                       const double           step_size,
                       FlowCoefficients<dim> &c) const
      {
        const auto &law = *state.rheology;
        Assert(state.granular != nullptr, ExcInternalError());
        // phi, phi_pl, p_ss of a cell and phi_e, the solid fraction of its
        // packing (that of the packed part of a surface cell).
        struct Packing
        {
          double phi, phi_pl, p_ss, phi_e;
        };
        const auto value = [&](const auto &some_cell) {
          const auto   i   = cell_dof(some_cell);
          const double phi = std::max(double((*state.solid_fraction)[i]), 0.);
          return Packing{phi,
                         state.granular->plastic_fraction(i),
                         state.granular->shear_pressure(i),
                         state.granular->packed_fraction(i, phi)};
        };
        const auto bulk_viscosity = [&](const Packing &k) {
          return step_size * k.phi *
                 physics::contact_pressure_derivative(law, k.phi, k.phi_pl);
        };
        // The solid pressure p_c + W p_ss at the start of the step (W the
        // network weight, times the fill in a surface cell; the sources
        // keep p_ss at 0 where the grains form no network).
        const auto pressure = [&](const Packing &k) {
          return physics::solid_pressure(law, k.phi, k.phi_pl, k.p_ss, k.phi_e);
        };
        // Passes after the first linearise about the state the last pass
        // ended with: p_c(phi^k) + zeta mean div u_s^k is the start value.
        const auto mean_divergence = [&](const auto &some_cell) {
          if (state.previous_pass == nullptr)
            return 0.;
          flow_values_gradients.reinit(dof_cell<dim>(some_cell, *state.flow_dofs));
          const FEValuesExtractors::Vector solid(0);
          flow_values_gradients[solid].get_function_divergences(
            *state.previous_pass, divergence);
          double integral = 0, volume = 0;
          for (unsigned int q = 0; q < divergence.size(); ++q)
            {
              integral += divergence[q] * flow_values_gradients.JxW(q);
              volume += flow_values_gradients.JxW(q);
            }
          return integral / volume;
        };
        const Packing own = value(phi_cell);
        const double  p_c = pressure(own);
        // The viscous number reads the pressure of the cell's packing.
        packing_pressure_excess =
          physics::packing_solid_pressure(law, own.phi, own.phi_pl, own.p_ss, own.phi_e) -
          p_c;
        c.contact_bulk_viscosity = bulk_viscosity(own);

        const unsigned int n_faces = phi_cell->n_faces();
        c.contact_faces.assign(n_faces, typename FlowCoefficients<dim>::ContactFace());
        // Passes after the first: upwind ratios by the iterate's face
        // fluxes, as the transport step will take them (solid entering
        // from a neighbour, across a periodic boundary too, brings its
        // phi; through the domain boundary none). The fixed point of the
        // passes does not depend on them, only how fast they reach it: at
        // the surface of a packing the own-cell weights let each pass see
        // the surface cell empty anew (31 passes instead of 8 in
        // tests/app/coupled_lithostatic_rest). The first pass (and the
        // single pass) keeps the own-cell weights: linearised about the
        // start of the step, the emptying surface cell would turn into
        // tension (a rigid translation does not compact the packing).
        // 'fluxes' keeps the iterate's face fluxes for evaluate().
        upwind_weighted =
          state.previous_pass != nullptr && c.contact_bulk_viscosity > 0;
        if (upwind_weighted)
          {
            face_fluxes(phi_cell, *state.iterate, fluxes);
            for (const unsigned int f : phi_cell->face_indices())
              if (fluxes[f] < 0)
                {
                  const auto   across = cell_across(phi_cell, f);
                  const double upwind =
                    across.state() == IteratorState::valid ? value(across).phi : 0.;
                  c.contact_faces[f].upwind_ratio = upwind / own.phi;
                }
          }
        c.contact_pressure_start = p_c;
        if (upwind_weighted)
          {
            face_fluxes(phi_cell, *state.previous_pass, previous_fluxes);
            double compaction = 0;
            for (const unsigned int f : phi_cell->face_indices())
              compaction += c.contact_faces[f].upwind_ratio * previous_fluxes[f];
            c.contact_pressure_start +=
              c.contact_bulk_viscosity * compaction / phi_cell->measure();
          }
        // Cells without solid pressure (no contacts, no p_ss) get no g.
        if (p_c <= 0)
          return;
        std::vector<unsigned int>   axis_of_face(n_faces, 0);
        std::vector<double>         length(n_faces, 0.);
        std::array<unsigned int, 3> count = {{0, 0, 0}};
        // 'linear profile': per axis, the face towards the packing of which
        // this cell holds only the top, its weight, and that packing's p_s.
        constexpr unsigned int      none = numbers::invalid_unsigned_int;
        std::array<unsigned int, 3> partial_face = {{none, none, none}};
        std::array<double, 3>       partial_weight = {{0, 0, 0}};
        std::array<double, 3>       packing_pressure = {{0, 0, 0}};
        for (const unsigned int f : phi_cell->face_indices())
          if (!phi_cell->at_boundary(f))
            {
              const auto neighbor = phi_cell->neighbor(f);
              AssertThrow(!neighbor->has_children(),
                          ExcMessage("The contact pressure needs a mesh "
                                     "without hanging nodes."));
              auto                &face          = c.contact_faces[f];
              const Packing        other         = value(neighbor);
              const double         p_neighbor    = pressure(other);
              const Tensor<1, dim> centre_offset = neighbor->center() - phi_cell->center();
              const Tensor<1, dim> face_offset =
                phi_cell->face(f)->center() - phi_cell->center();
              unsigned int axis = 0;
              for (unsigned int d = 1; d < dim; ++d)
                if (std::abs(centre_offset[d]) > std::abs(centre_offset[axis]))
                  axis = d;
              axis_of_face[f] = axis;
              ++count[axis];
              // Widths along the axis, and the side of the neighbour.
              const double h_own      = 2 * std::abs(face_offset[axis]);
              const double h_neighbor = 2 * std::abs(centre_offset[axis]) - h_own;
              const double side       = centre_offset[axis] > 0 ? 1. : -1.;
              const bool   linear     = flow.linear_surface_gradient;
              if (p_neighbor <= 0)
                // The surface of the packing at the shared face.
                length[f] = face_offset[axis];
              else if (linear &&
                       p_neighbor <
                         partial_cell_pressure_ratio(h_neighbor, h_own) * p_c)
                // The surface inside the neighbour.
                length[f] = side * (h_own / 2 + packing_depth_in_partial_cell(
                                                  p_neighbor / p_c, h_neighbor, h_own));
              else
                {
                  face.neighbor_in_contact     = true;
                  face.neighbor_bulk_viscosity = bulk_viscosity(other);
                  face.neighbor_pressure_start =
                    p_neighbor +
                    face.neighbor_bulk_viscosity * mean_divergence(neighbor);
                  length[f] = centre_offset[axis];
                  if (linear &&
                      p_c < partial_cell_pressure_ratio(h_own, h_neighbor) * p_neighbor &&
                      p_neighbor > packing_pressure[axis])
                    {
                      // This cell holds the top of the neighbour's packing,
                      // to the depth a: its mean gradient is the packing's
                      // G = p_n / (a + h_n / 2) over a of its width.
                      const double a = packing_depth_in_partial_cell(p_c / p_neighbor,
                                                                     h_own,
                                                                     h_neighbor);
                      partial_face[axis]     = f;
                      partial_weight[axis] =
                        side * partial_cell_gradient_weight(a, h_own, h_neighbor);
                      packing_pressure[axis] = p_neighbor;
                    }
                }
            }
        // The share of the packing's gradient in the axis's g: 1 where
        // clear fluid lies beyond the cell (phi 0 on the side away from the
        // packing, or the domain boundary), falling to 0 where that side
        // is as full as the cell (then the cell is not the top and the
        // centre differences hold), like s of the packed reading.
        const auto surface_share = [&](const unsigned int towards_packing) {
          const unsigned int beyond = towards_packing ^ 1; // the opposite face
          const auto   across     = cell_across(phi_cell, beyond);
          const double phi_beyond =
            across.state() == IteratorState::valid ? value(across).phi : 0.;
          return partial_cell_surface_share(phi_beyond, own.phi);
        };
        std::array<double, 3> share = {{0, 0, 0}};
        for (unsigned int d = 0; d < dim; ++d)
          if (partial_face[d] != none)
            share[d] = surface_share(partial_face[d]);
        for (const unsigned int f : phi_cell->face_indices())
          {
            auto              &face = c.contact_faces[f];
            const unsigned int axis = axis_of_face[f];
            const double centre_weight = length[f] != 0 ? 1. / (length[f] * count[axis]) : 0.;
            face.gradient_weight[axis] = (1 - share[axis]) * centre_weight;
            if (f == partial_face[axis])
              {
                face.gradient_weight[axis] += share[axis] * partial_weight[axis];
                face.own_pressure_factor =
                  (1 - share[axis]) * centre_weight / face.gradient_weight[axis];
              }
          }
      }

      const TwoPhaseFlow<dim>                  &flow;
      const typename TwoPhaseFlow<dim>::State state;
      const Quadrature<dim>                     quadrature;
      mutable FEValues<dim>                     phi_values;
      mutable FEFaceValues<dim>                 phi_face_values;
      mutable FEValues<dim>                     flow_values;
      mutable FEValues<dim>                     flow_values_gradients;
      mutable FEFaceValues<dim>                 flow_face_values;
      mutable std::vector<Tensor<1, dim>>       face_u_s;
      mutable std::vector<SymmetricTensor<2, dim>> strain_rate;
      mutable std::vector<double>               divergence, fluxes, previous_fluxes;
      // Whether this cell's contact faces carry upwind ratios.
      mutable bool                              upwind_weighted = false;
      // p_s inside the cell's packing minus the cell's p_s (0 except in a
      // partly filled surface cell), from contact_pressure() for evaluate().
      mutable double                            packing_pressure_excess = 0;
      mutable std::vector<double>               phi;
      mutable std::vector<Tensor<1, dim>>       u_s, u_f, u_s_old, u_f_old,
        u_s_older, u_f_older;
    };
  } // namespace



  template <int dim>
  std::unique_ptr<FlowCoefficientModel<dim>>
  TwoPhaseFlow<dim>::coefficients(const State &state) const
  {
    return std::make_unique<Coefficients<dim>>(*this, state);
  }

  template class TwoPhaseFlow<2>;
} // namespace dilatant
