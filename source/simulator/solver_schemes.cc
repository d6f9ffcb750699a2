#include <dilatant/discretization/flow_power_budget.h>
#include <dilatant/discretization/solid_face_fluxes.h>
#include <dilatant/input_error.h>
#include <dilatant/simulator/simulator.h>

#include <optional>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  FlowStepReport
  Simulator<dim>::solve_flow(const unsigned int                   step,
                             const double                         time,
                             const double                         step_size,
                             const double                         previous_step_size,
                             const TrilinosWrappers::MPI::Vector *previous_pass)
  {
    flow_system.update_constraints(
      [this, time](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
        boundary_conditions.make_flow_constraints(dofs, c, time);
      },
      !boundary_conditions.pressure_is_prescribed());

    // The packed reading of the surface cells, from the phi the flow uses.
    granular.update_surface_packing(transport_system, two_phase_flow.gravity_vector());
    granular.update_resting_pressure(transport_system,
                                     two_phase_flow.gravity_vector(),
                                     two_phase_flow.solid_density - two_phase_flow.fluid_density,
                                     rheology.law);
    typename TwoPhaseFlow<dim>::State state;
    state.solid_fraction_dofs = &transport_system.get_dof_handler();
    state.solid_fraction      = &transport_system.solid_fraction();
    state.flow_dofs           = &flow_system.get_dof_handler();
    state.old                 = &flow_old;
    state.older               = &flow_older;
    state.time                = time;
    state.step_size           = step_size;
    state.bdf           = two_phase_flow.bdf_weights(step_size,
                                                     bdf_restart ? 0. : previous_step_size,
                                                     step);
    state.rheology      = &rheology.law;
    state.granular      = &granular;
    state.previous_pass = previous_pass;
    // The weight of suspended grains reads the solid fluxes of u^n.
    std::optional<SolidFaceFluxes<dim>> step_start_fluxes;
    if (two_phase_flow.uses_contact_pressure())
      {
        step_start_fluxes.emplace(transport_system.get_dof_handler(),
                                  flow_system.get_dof_handler(),
                                  flow_old);
        state.step_start_fluxes = &*step_start_fluxes;
      }

    const bool block_preconditioner = flow_solver.needs_block_preconditioner();
    const auto assemble = [&](const TrilinosWrappers::MPI::Vector &ghosted_iterate) {
      TimerOutput::Scope scope(timer, "flow assembly");
      state.iterate           = &ghosted_iterate;
      const auto coefficients = two_phase_flow.coefficients(state);
      flow_system.assemble(*coefficients, block_preconditioner);
    };
    typename FlowNonlinearSolver<dim>::Problem problem;
    problem.scheme         = two_phase_flow.nonlinear_scheme();
    problem.nonlinear = two_phase_flow.is_nonlinear();
    // The restart is for the plastic law (a frictional viscosity).
    problem.damped_restart = two_phase_flow.frictional_viscosity;
    problem.relaxed_updates =
      two_phase_flow.frictional_viscosity && !two_phase_flow.newton();
    problem.line_search    = two_phase_flow.newton();
    problem.time           = time;
    problem.timer          = &timer;

    // The first iterate is the last solution with the new boundary values.
    TrilinosWrappers::MPI::Vector iterate = flow_solution;
    FlowStepReport                report;
    static_cast<NonlinearSolveReport &>(report) =
      nonlinear_solver.solve(flow_system, flow_solver, assemble, problem, iterate);
    report.solved = true;
    flow_solution = iterate;
    if (two_phase_flow.report_power_budget)
      {
        // With the coefficients of the solution itself.
        TimerOutput::Scope            scope(timer, "power budget");
        TrilinosWrappers::MPI::Vector ghosted = flow_system.make_ghosted_vector();
        ghosted                               = iterate;
        state.iterate                         = &ghosted;
        report.power = flow_power_budget(flow_system,
                                         *two_phase_flow.coefficients(state),
                                         ghosted,
                                         two_phase_flow.solid_density,
                                         two_phase_flow.fluid_density);
      }
    return report;
  }



  template <int dim>
  FlowStepReport
  Simulator<dim>::advance_step(const unsigned int step,
                               const double       time,
                               const double       step_size,
                               const double       previous_step_size,
                               const CellFields  &start)
  {
    const bool                    iterated = two_phase_flow.iterated_coupling;
    FlowStepReport                flow;
    TrilinosWrappers::MPI::Vector last_pass_flow;
    CellFields                    last_pass;
    for (unsigned int pass = 1;; ++pass)
      {
        const FlowStepReport pass_report = solve_flow(step + 1,
                                                      time + step_size,
                                                      step_size,
                                                      previous_step_size,
                                                      pass > 1 ? &last_pass_flow : nullptr);
        if (pass == 1)
          flow = pass_report;
        else
          {
            flow.add_pass(pass_report);
            flow.power = pass_report.power;
          }
        flow.coupling_passes = pass;
        if (!two_phase_flow.transport)
          break;
        // The state this pass's flow used, for the next pass's test; the
        // transport starts again from the step's start.
        if (iterated)
          {
            last_pass = cell_fields();
            set_cell_fields(start);
          }
        TrilinosWrappers::MPI::Vector new_flow = flow_system.make_ghosted_vector();
        new_flow                               = flow_solution;
        transport_step(new_flow, step_size);
        if (!iterated)
          break;
        if (pass > 1)
          {
            // The change of the end state between two passes, relative to
            // its change over the step.
            const auto largest_change = [](TrilinosWrappers::MPI::Vector        difference,
                                           const TrilinosWrappers::MPI::Vector &other) {
              difference -= other;
              return difference.linfty_norm();
            };
            const auto &phi       = transport_system.solid_fraction();
            double      change    = largest_change(last_pass.phi, phi);
            double      increment = largest_change(start.phi, phi);
            if (granular.dilatancy)
              {
                change    = std::max(change, largest_change(last_pass.phi_pl, granular.phi_pl));
                increment = std::max(increment, largest_change(start.phi_pl, granular.phi_pl));
              }
            flow.coupling_change = change / std::max(increment, 1e-300);
            if (change <= two_phase_flow.coupling_tolerance * increment)
              break;
          }
        if (pass == two_phase_flow.max_coupling_iterations)
          throw std::runtime_error(
            "the coupling iterations of flow and transport at t = " +
            format_number(time + step_size) + " s did not converge in " + std::to_string(pass) +
            " passes (change of phi, phi_pl between the last two, relative to the step's " +
            format_number(flow.coupling_change) +
            "); see 'Two-phase flow/Maximum coupling iterations'.");
        last_pass_flow = new_flow;
      }
    return flow;
  }



  template <int dim>
  void
  Simulator<dim>::transport_step(const TrilinosWrappers::MPI::Vector &new_flow,
                                 const double                         step_size)
  {
    TimerOutput::Scope     scope(timer, "transport");
    const DoFHandler<dim> &flow_dofs = flow_system.get_dof_handler();
    // One computation of the solid face fluxes for phi, phi_pl and p_ss.
    const SolidFaceFluxes<dim> solid_fluxes(transport_system.get_dof_handler(),
                                            flow_dofs,
                                            new_flow);
    transport = transport_system.advance(solid_fluxes,
                                         step_size,
                                         rheology.law.random_close_packing);
    // The step size came from the old velocity; the upwind update is only
    // bounded up to Courant number 1.
    if (transport.courant_number > 1)
      throw std::runtime_error("the Courant number of the new solid velocity is " +
                               format_number(transport.courant_number) + " (above 1)");
    granular.advect(transport_system, solid_fluxes, step_size);
    granular.update_surface_packing(transport_system, two_phase_flow.gravity_vector());
    granular.update_resting_pressure(transport_system,
                                     two_phase_flow.gravity_vector(),
                                     two_phase_flow.solid_density - two_phase_flow.fluid_density,
                                     rheology.law);
    granular_sources = granular.apply_sources(transport_system,
                                              flow_dofs,
                                              new_flow,
                                              rheology.law,
                                              two_phase_flow.fluid_density *
                                                two_phase_flow.fluid_kinematic_viscosity,
                                              step_size);
  }



  template <int dim>
  typename Simulator<dim>::CellFields
  Simulator<dim>::cell_fields() const
  {
    return {transport_system.solid_fraction(), granular.phi_pl, granular.p_ss};
  }



  template <int dim>
  void
  Simulator<dim>::set_cell_fields(const CellFields &fields)
  {
    transport_system.set_solid_fraction(fields.phi);
    granular.phi_pl = fields.phi_pl;
    granular.p_ss   = fields.p_ss;
  }

  template class Simulator<2>;
} // namespace dilatant
