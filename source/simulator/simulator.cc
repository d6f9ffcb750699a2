#include <dilatant/input_error.h>
#include <dilatant/postprocess/deposit_statistics.h>
#include <dilatant/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  Simulator<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Output directory",
                      "results",
                      Patterns::DirectoryName(),
                      "Directory for everything a run writes: the expanded "
                      "parameters (parameters.prm, parameters.json), the "
                      "statistics table, and the field output (fields.pvd "
                      "and fields/). Created with its parents if missing; "
                      "relative paths are relative to the working directory.");
    prm.declare_entry("Report wall time",
                      "true",
                      Patterns::Bool(),
                      "Whether the run reports wall times: after every "
                      "step a progress line in the log (simulated time, "
                      "percent of the end time, wall time so far and the "
                      "time left at the mean rate so far) and a last "
                      "statistics column, the wall time since the start; at "
                      "the end of the run the wall time of each phase (flow "
                      "assembly, flow linear solves, transport, output and "
                      "statistics; deal.II's TimerOutput, min/avg/max over "
                      "the ranks). Test scenes switch it off: wall times "
                      "differ from run to run.");
    TankGeometry<dim>::declare_parameters(prm);
    MeshRefinement::declare_parameters(prm);
    InitialState<dim>::declare_parameters(prm);
    Gate<dim>::declare_parameters(prm);
    TimeStepControl::declare_parameters(prm);
    FieldOutput<dim>::declare_parameters(prm);
    BoundaryConditions<dim>::declare_parameters(prm);
    TwoPhaseFlow<dim>::declare_parameters(prm);
    Rheology::declare_parameters(prm);
    FlowNonlinearSolver<dim>::declare_parameters(prm);
    FlowSolver::declare_parameters(prm);
    ReferenceSolution<dim>::declare_parameters(prm);
    Probes<dim>::declare_parameters(prm);
    GranularState<dim>::declare_parameters(prm);
    PackingSurfaceOptions::declare_parameters(prm);
    DepositStatistics<dim>::declare_parameters(prm);
  }



  template <int dim>
  Simulator<dim>::Simulator(ParameterHandler &prm, const MPI_Comm comm, std::ostream &out)
    : comm(comm)
    , log(out, Utilities::MPI::this_mpi_process(comm) == 0)
    // Without a communicator: its destructor must not synchronise while a
    // failed run unwinds; the summary gathers over comm explicitly.
    , timer(log, TimerOutput::never, TimerOutput::wall_times)
    , triangulation(comm)
    , flow_system(triangulation)
    , transport_system(triangulation)
  {
    output_directory = prm.get("Output directory");
    report_wall_time = prm.get_bool("Report wall time");
    geometry.parse_parameters(prm);
    mesh_refinement.parse_parameters(prm);
    initial_state.parse_parameters(prm);
    gate.parse_parameters(prm, geometry);
    time_step_control.parse_parameters(prm);
    field_output.parse_parameters(prm);
    boundary_conditions.parse_parameters(prm, geometry.outlet_wall);
    two_phase_flow.parse_parameters(prm);
    rheology.parse_parameters(prm);
    initial_state.check_range(geometry, rheology.law);
    initial_state.prepare(geometry,
                          rheology.law,
                          (two_phase_flow.solid_density - two_phase_flow.fluid_density) *
                            two_phase_flow.gravity * std::cos(two_phase_flow.slope_angle));
    nonlinear_solver.parse_parameters(prm);
    flow_solver.parse_parameters(prm);
    flow_system.use_contact_pressure(two_phase_flow.uses_contact_pressure());
    if (gate.present())
      boundary_conditions.set_gate(gate.position, geometry.tank_height);
    reference_solution.parse_parameters(prm);
    probes.parse_parameters(prm);
    granular.parse_parameters(prm);
    packing_surface = PackingSurfaceOptions::parse_parameters(prm);
    require_entry(!packing_surface.sharp_transport || two_phase_flow.transport,
                  "Packing surface/Transport",
                  "sharp surface",
                  "needs 'Two-phase flow/Transport solid fraction = true'");
    require_entry(!packing_surface.sharp_transport || two_phase_flow.gravity > 0,
                  "Packing surface/Transport",
                  "sharp surface",
                  "needs gravity to tell the upper face: set "
                  "'Materials/Gravitational acceleration' above 0");
    require_entry(!(granular.dilatancy || granular.shear_induced_pressure) ||
                    (two_phase_flow.uses_contact_pressure() && two_phase_flow.transport),
                  granular.dilatancy ? "Two-phase flow/Dilatancy" :
                                       "Two-phase flow/Shear-induced pressure",
                  "true",
                  "dilatancy and the shear-induced pressure need 'Solid "
                  "pressure = contact pressure' and 'Transport solid "
                  "fraction = true'");
    for (const auto &[entry, list] :
         {std::pair<const char *, const typename Probes<dim>::PointList *>{
            "Pore pressure points", &probes.pressure_probes()},
          {"Solid velocity points", &probes.velocity_probes()}})
      for (const auto &p : list->points)
        require_entry(p[0] >= 0 && p[0] <= geometry.tank_length && p[1] >= 0 &&
                        p[1] <= geometry.tank_height,
                      std::string("Probes/") + entry,
                      prm.get(std::vector<std::string>{"Probes"}, entry),
                      "every point must lie in the tank [0, " +
                        format_number(geometry.tank_length) + "] x [0, " +
                        format_number(geometry.tank_height) + "] m");
    const DepositSettings deposit = DepositStatistics<dim>::parse_parameters(prm);
    const std::string deposit_entry = deposit.report_front ? "Report front" : "Profile times";
    require_entry(!deposit.enabled() || two_phase_flow.transport,
                  "Deposit/" + deposit_entry,
                  prm.get(std::vector<std::string>{"Deposit"}, deposit_entry),
                  "the deposit needs 'Two-phase flow/Transport solid fraction = true'");
    create_step_size_limits();
    postprocessors = create_postprocessors(two_phase_flow,
                                           granular,
                                           probes,
                                           reference_solution,
                                           initial_state.initial_plastic_fraction,
                                           deposit,
                                           output_directory);

    std::ostringstream prm_text, json_text;
    prm.print_parameters(prm_text, ParameterHandler::PRM);
    prm.print_parameters(json_text, ParameterHandler::JSON);
    expanded_parameters_prm  = prm_text.str();
    expanded_parameters_json = json_text.str();
  }



  template <int dim>
  void
  Simulator<dim>::run()
  {
    wall_clock.restart();
    write_run_files();
    setup_mesh_and_fields();
    // The indicators of the initial state; the state itself is set anew on
    // each new mesh rather than carried to it. A mesh no adaptation changes
    // stays for the rest.
    for (unsigned int k = 0; k < mesh_refinement.initial_adaptations; ++k)
      if (adapt_mesh(gate.start_time()))
        set_initial_state();
      else
        break;
    print_mesh_summary();

    double       time = gate.start_time();
    unsigned int step = 0;
    if (gate.present())
      log << "Settling stage: the column settles behind its gate at x = " << gate.position
          << " m (the full tank height) until t = 0." << std::endl;
    // Without inertia the flow is an instantaneous balance, defined at
    // t = 0 too; with inertia it starts from rest.
    FlowStepReport flow;
    if (two_phase_flow.inertia == Inertia::off)
      flow = solve_flow(0, time, 0., 0.);
    record_step(step, time, 0., flow);

    double previous_step_size = 0;
    while (!time_step_control.finished(time))
      {
        flow_older = flow_old;
        flow_old   = flow_solution;

        const StepSizeLimit limit = choose_step_size(time, previous_step_size);
        double              step_size = limit.step_size;
        step_limit                    = limit.reason;
        flow = take_step(step, time, step_size, previous_step_size);

        const bool released = gate.released_by(time, step_size);
        time += step_size;
        ++step;
        if (released)
          {
            // Exactly t = 0: the steps of the stage end there.
            time = 0;
            release_gate();
          }
        previous_step_size = step_size;
        record_step(step, time, step_size, flow);
        bdf_restart = false;
        if (mesh_refinement.adapt_after(step) && !time_step_control.finished(time))
          // BDF restarts with one BDF1 step on a new mesh.
          bdf_restart = adapt_mesh(time);
      }
    write_solid_fraction_rows(output_directory + "/solid_fraction_rows.txt", time);
    log << "Run finished at t = " << time << " s after " << step << " steps; output in '"
        << output_directory << "'." << std::endl;
    if (report_wall_time)
      timer.print_wall_time_statistics(comm);
  }



  template <int dim>
  StepSizeLimit
  Simulator<dim>::choose_step_size(const double time, const double previous_step_size) const
  {
    const StepStart<dim> start{flow_system,
                               flow_old,
                               transport_system,
                               transport,
                               granular_sources,
                               previous_step_size,
                               smallest_cell};
    return step_size_controller.next_step_size(time_step_control.next_step_size(time), start);
  }



  template <int dim>
  FlowStepReport
  Simulator<dim>::take_step(const unsigned int step,
                            const double       time,
                            double            &step_size,
                            const double       previous_step_size)
  {
    const CellFields start = cell_fields();
    for (unsigned int cut = 0;; ++cut)
      {
        try
          {
            return advance_step(step, time, step_size, previous_step_size, start);
          }
        catch (const std::exception &failure)
          {
            set_cell_fields(start);
            flow_solution = flow_old;
            if (cut == time_step_control.max_step_cuts)
              stop_with_last_good_state(failure, cut);
            log << "      step to t = " << time + step_size << " s failed (" << failure.what()
                << "); repeating it with dt = " << step_size / 2 << " s" << std::endl;
            step_size /= 2;
            step_limit = "step cut";
          }
      }
  }



  template <int dim>
  void
  Simulator<dim>::release_gate()
  {
    flow_system.rebuild_constraints_and_pattern(
      [this](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
        boundary_conditions.make_flow_constraints(dofs, c, 1.);
      },
      !boundary_conditions.pressure_is_prescribed());
    flow_solver.clear();
    log << "Gate removed at t = 0: solid volume behind it "
        << solid_volume_beyond(gate.position, false) << " m^2, beyond it "
        << solid_volume_beyond(gate.position, true) << " m^2" << std::endl;
  }



  template <int dim>
  void
  Simulator<dim>::record_step(const unsigned int    step,
                              const double          time,
                              const double          step_size,
                              const FlowStepReport &flow)
  {
    TimerOutput::Scope                  scope(timer, "output and statistics");
    const TrilinosWrappers::MPI::Vector shown = shown_flow(flow_solution);
    std::string                         fields_file = "-";
    if (field_output.due(time, time_step_control.finished(time)))
      fields_file = write_fields(time, shown);
    last_recorded_time = time;
    last_fields_file   = fields_file;

    const double solid_volume = transport_system.solid_volume();
    if (step == 0)
      initial_solid_volume = solid_volume;
    statistics.add("Time step number", static_cast<unsigned long long>(step));
    statistics.add("Time (s)", time);
    statistics.add("Time step size (s)", step_size);
    statistics.add("Number of mesh cells",
                   static_cast<unsigned long long>(triangulation.n_global_active_cells()));
    const auto &blocks = flow_system.dofs_per_block();
    statistics.add("Number of flow degrees of freedom",
                   static_cast<unsigned long long>(
                     std::accumulate(blocks.begin(), blocks.end(), types::global_dof_index(0))));
    statistics.add("Solid volume per unit width (m^2)", solid_volume);
    if (mesh_refinement.adaptation_interval > 0)
      statistics.add("Solid volume change by the last mesh adaptation (relative)",
                     adaptation_volume_change);

    log << "Step " << std::setw(5) << step << std::scientific << std::setprecision(6)
        << "  t = " << time << " s  dt = " << step_size << " s  solid volume = " << solid_volume
        << " m^2 (relative change " << std::setprecision(2)
        << (solid_volume - initial_solid_volume) /
             std::max(initial_solid_volume, std::numeric_limits<double>::min())
        << ")" << std::defaultfloat;
    if (fields_file != "-")
      log << "  -> " << fields_file;
    log << std::endl;

    TrilinosWrappers::MPI::Vector flow_fields = flow_system.make_ghosted_vector();
    flow_fields                               = shown;
    const std::string     limit               = step > 0 ? step_limit : "-";
    const StepRecord<dim> record{step,
                                 time,
                                 step_size,
                                 flow_system,
                                 flow_fields,
                                 flow,
                                 transport_system,
                                 transport,
                                 limit,
                                 granular,
                                 granular_sources,
                                 rheology.law};
    for (const auto &postprocessor : postprocessors)
      postprocessor->execute(record, statistics, log);
    statistics.add("Field output file", fields_file);
    if (report_wall_time)
      statistics.add("Wall time since the start (s)",
                     Utilities::MPI::max(wall_clock.wall_time(), comm));
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        // The CSV grows by a row; the text table is rewritten whole, so only
        // with a field output, at the end and every 10 s of wall time: a
        // rewrite costs about 2 us per row, some 250 s over a 15,000-step
        // run if it were rewritten every step.
        statistics.write_csv(output_directory + "/statistics.csv");
        if (step == 0 || fields_file != "-" || time_step_control.finished(time) ||
            wall_clock.wall_time() > statistics_table_written + 10)
          write_statistics_table();
      }
    if (report_wall_time && step > 0)
      report_progress(time);
  }



  template <int dim>
  void
  Simulator<dim>::report_progress(const double time) const
  {
    const double start   = gate.start_time();
    const double end     = time_step_control.end_time;
    const double done    = (time - start) / std::max(end - start, 1e-300);
    const double elapsed = Utilities::MPI::max(wall_clock.wall_time(), comm);
    std::ostringstream line;
    line << std::setprecision(4) << "      progress: t = " << time << " s of " << end << " s ("
         << std::fixed << std::setprecision(1) << 100 * done << " %), wall " << elapsed
         << " s, about "
         << (done > 0 ? elapsed * (1 - done) / done : 0.) << " s left";
    log << line.str() << std::endl;
  }

  template class Simulator<2>;
} // namespace dilatant
