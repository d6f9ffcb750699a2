#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/flow_solver.h>
#include <dilatant/output/output_directory.h>
#include <dilatant/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>
#include <dilatant/input_error.h>

#include <algorithm>
#include <fstream>
#include <cmath>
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
    TankGeometry<dim>::declare_parameters(prm);
    MeshRefinement::declare_parameters(prm);
    InitialState<dim>::declare_parameters(prm);
    TimeStepControl::declare_parameters(prm);
    FieldOutput<dim>::declare_parameters(prm);
    BoundaryConditions<dim>::declare_parameters(prm);
    TwoPhaseFlow<dim>::declare_parameters(prm);
    Rheology::declare_parameters(prm);
    FlowSolver::declare_parameters(prm);
    ReferenceSolution<dim>::declare_parameters(prm);
    Probes<dim>::declare_parameters(prm);
    GranularState<dim>::declare_parameters(prm);
  }



  template <int dim>
  Simulator<dim>::Simulator(ParameterHandler &prm,
                            const MPI_Comm    comm,
                            std::ostream     &out)
    : comm(comm)
    , log(out, Utilities::MPI::this_mpi_process(comm) == 0)
    , triangulation(comm)
    , flow_system(triangulation)
    , transport_system(triangulation)
  {
    output_directory = prm.get("Output directory");
    geometry.parse_parameters(prm);
    mesh_refinement.parse_parameters(prm);
    initial_state.parse_parameters(prm);
    time_step_control.parse_parameters(prm);
    field_output.parse_parameters(prm);
    initial_state.check_range(geometry);
    boundary_conditions.parse_parameters(prm, geometry.outlet_wall);
    two_phase_flow.parse_parameters(prm);
    rheology.parse_parameters(prm);
    initial_state.prepare(geometry,
                          rheology.law,
                          (two_phase_flow.solid_density -
                           two_phase_flow.fluid_density) *
                            two_phase_flow.gravity *
                              std::cos(two_phase_flow.slope_angle));
    flow_solver.parse_parameters(prm);
    flow_system.use_contact_pressure(two_phase_flow.uses_contact_pressure());
    if (initial_state.settling_time > 0)
      boundary_conditions.set_gate(geometry.column_length, geometry.tank_height);
    reference_solution.parse_parameters(prm);
    probes.parse_parameters(prm);
    granular.parse_parameters(prm);
    require_entry(!(granular.dilatancy || granular.shear_induced_pressure) ||
                    (two_phase_flow.uses_contact_pressure() &&
                     two_phase_flow.transport),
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

    std::ostringstream prm_text, json_text;
    prm.print_parameters(prm_text, ParameterHandler::PRM);
    prm.print_parameters(json_text, ParameterHandler::JSON);
    expanded_parameters_prm  = prm_text.str();
    expanded_parameters_json = json_text.str();
  }



  template <int dim>
  void
  Simulator<dim>::check_output_directory() const
  {
    dilatant::check_output_directory(output_directory);
  }



  template <int dim>
  void
  Simulator<dim>::setup_mesh_and_fields()
  {
    geometry.create_coarse_mesh(triangulation);
    boundary_conditions.make_periodic(triangulation);
    triangulation.refine_global(mesh_refinement.initial_global_refinement);

    flow_system.setup_dofs(
      [this](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
        boundary_conditions.make_flow_constraints(dofs, c, 0.);
      },
      !boundary_conditions.pressure_is_prescribed());
    flow_solution = flow_system.make_owned_vector();
    flow_old      = flow_system.make_ghosted_vector();
    flow_older    = flow_system.make_ghosted_vector();
    flow_solver.clear();
    smallest_cell = GridTools::minimal_cell_diameter(triangulation) / std::sqrt(double(dim));
    transport_system.setup_dofs();
    if (two_phase_flow.sharp_surface)
      transport_system.set_sharp_surface(two_phase_flow.gravity_vector(),
                                         two_phase_flow.surface_onset_fill);
    transport_system.interpolate_solid_fraction(
      typename InitialState<dim>::SolidFraction(initial_state, geometry));
    initial_solid_fraction = transport_system.solid_fraction();
    granular.initialize(transport_system, initial_state.initial_plastic_fraction);
  }



  template <int dim>
  void
  Simulator<dim>::print_mesh_summary()
  {
    log << "Mesh: " << triangulation.n_global_active_cells() << " cells, "
        << "smallest cell " << GridTools::minimal_cell_diameter(triangulation) /
                                 std::sqrt(double(dim))
        << " m wide" << std::endl;

    const auto &blocks = flow_system.dofs_per_block();
    log << "Flow degrees of freedom: "
        << std::accumulate(blocks.begin(), blocks.end(),
                           types::global_dof_index(0))
        << " (solid velocity " << blocks[0] << ", fluid velocity "
        << blocks[1] << ", pore pressure " << blocks[2] << ")" << std::endl;
    log << "Solid fraction degrees of freedom: "
        << transport_system.get_dof_handler().n_dofs() << std::endl;
    if (initial_state.is_lithostatic())
      {
        // The paper's phi_o and h_o: here the column is dense to its top,
        // so h_o is the column height.
        const auto &column = initial_state.lithostatic_profile();
        log << "Lithostatic column: phi " << column.solid_fraction.front()
            << " at the top to " << column.solid_fraction.back()
            << " at the bottom, contact pressure " << column.contact_pressure.back()
            << " Pa at the bottom; phi_o = " << column.mean_solid_fraction()
            << " over h_o = " << geometry.column_height << " m" << std::endl;
      }

    // Extent of each named boundary, summed over the locally owned cells.
    for (const auto &[name, id] : boundary_names())
      {
        double length = 0;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const auto &face : cell->face_iterators())
              if (face->at_boundary() && face->boundary_id() == id)
                length += face->measure();
        length = Utilities::MPI::sum(length, comm);
        log << "Boundary '" << name << "' (id " << int(id) << "): length "
            << length << " m" << std::endl;
      }
  }



  template <int dim>
  typename Simulator<dim>::FlowStepReport
  Simulator<dim>::solve_flow(const unsigned int step,
                             const double       time,
                             const double       step_size,
                             const double       previous_step_size,
                             const TrilinosWrappers::MPI::Vector *previous_pass)
  {
    const bool pin_pressure = !boundary_conditions.pressure_is_prescribed();
    flow_system.update_constraints(
      [this, time](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
        boundary_conditions.make_flow_constraints(dofs, c, time);
      },
      pin_pressure);
    const AffineConstraints<double> &constraints = flow_system.get_constraints();

    // The first iterate is the last solution with the new boundary values.
    TrilinosWrappers::MPI::Vector iterate = flow_solution;
    constraints.distribute(iterate);
    TrilinosWrappers::MPI::Vector ghosted_iterate =
      flow_system.make_ghosted_vector();
    ghosted_iterate = iterate;

    // The packed reading of the surface cells, from the phi the flow uses.
    granular.update_surface_packing(transport_system, two_phase_flow.gravity_vector());
    typename TwoPhaseFlow<dim>::State state;
    state.solid_fraction_dofs = &transport_system.get_dof_handler();
    state.solid_fraction      = &transport_system.solid_fraction();
    state.flow_dofs           = &flow_system.get_dof_handler();
    state.iterate             = &ghosted_iterate;
    state.old                 = &flow_old;
    state.older               = &flow_older;
    state.time                = time;
    state.step_size           = step_size;
    state.bdf = two_phase_flow.bdf_weights(step_size, previous_step_size, step);
    state.rheology         = &rheology.law;
    state.granular         = &granular;
    state.previous_pass    = previous_pass;

    const bool block_preconditioner = flow_solver.needs_block_preconditioner();
    TrilinosWrappers::MPI::Vector last_iterate;
    const std::vector<std::vector<bool>> constant_modes =
      block_preconditioner ? flow_system.constant_modes() :
                             std::vector<std::vector<bool>>();

    FlowStepReport report;
    report.solved = true;
    const unsigned int max_iterations = two_phase_flow.max_nonlinear_iterations;
    const std::string  scheme =
      two_phase_flow.frictional_viscosity && two_phase_flow.newton ? "Newton" : "Picard";
    // Iterations from the current iterate, each update scaled by damping
    // while the relative residual is above damped_residual: whether they
    // converged within max_iterations; if not, why in failure.
    const auto iterate_flow = [&](const double damping,
                                  const double damped_residual,
                                  std::string &failure) {
      double relative_residual = 1;
      for (unsigned int k = 0;; ++k)
        {
          // Coefficients that do not depend on the velocities need one solve.
          if (k > 0 && !two_phase_flow.is_nonlinear())
            break;
          const auto coefficients = two_phase_flow.coefficients(state);
          flow_system.assemble(*coefficients, block_preconditioner);
          const auto &A = flow_system.get_matrix();
          const auto &b = flow_system.get_rhs();

          // Picard converged when the latest iterate solves the system
          // assembled with it.
          if (k > 0)
            {
              // Rows of constrained DoFs only hold the constraint (their
              // values are set by distribute()): leave them out.
              TrilinosWrappers::MPI::Vector Au(b);
              A.vmult(Au, iterate);
              TrilinosWrappers::MPI::Vector residual(Au);
              residual -= b;
              TrilinosWrappers::MPI::Vector b_free(b);
              constraints.set_zero(residual);
              constraints.set_zero(Au);
              constraints.set_zero(b_free);
              const double scale = std::max(b_free.l2_norm(), Au.l2_norm());
              relative_residual = residual.l2_norm() / scale;
              if (residual.l2_norm() <= two_phase_flow.nonlinear_tolerance * scale)
                break;
              if (k == max_iterations)
                {
                  failure = "the " + scheme + " iterations of the flow at t = " +
                            format_number(time) + " s did not converge in " +
                            std::to_string(max_iterations) +
                            " iterations (relative residual " +
                            format_number(relative_residual) + ")";
                  return false;
                }
            }

          const bool damped = damping < 1 && relative_residual > damped_residual;
          if (damped)
            last_iterate = iterate;
          const SolverReport solve = flow_solver.solve(
            A,
            iterate,
            b,
            block_preconditioner ? &flow_system.get_block_preconditioner() :
                                   nullptr,
            constant_modes);
          if (damped)
            iterate.sadd(damping, 1 - damping, last_iterate);
          constraints.distribute(iterate);
          ghosted_iterate = iterate;
          ++report.nonlinear_iterations;
          report.linear_iterations += solve.iterations;
          report.factorizations += solve.factorised ? 1 : 0;
          report.solver = solve.solver;
          if (!std::isfinite(iterate.l2_norm()))
            {
              failure = "the flow solution at t = " + format_number(time) +
                        " s is not finite";
              return false;
            }
        }
      return true;
    };

    const TrilinosWrappers::MPI::Vector first_iterate = iterate;
    std::string failure;
    bool        converged = iterate_flow(1., 0., failure);
    // The restart is for the plastic law (a frictional viscosity).
    const double damping = two_phase_flow.restart_damping;
    if (!converged && damping < 1 && two_phase_flow.frictional_viscosity)
      {
        iterate         = first_iterate;
        ghosted_iterate = iterate;
        std::string restart_failure;
        converged = iterate_flow(damping,
                                 two_phase_flow.restart_damping_residual,
                                 restart_failure);
        report.restarted = true;
        failure += ", nor when restarted with damped updates: " + restart_failure;
      }
    if (!converged)
      throw std::runtime_error(failure +
                               "; see 'Two-phase flow/Maximum nonlinear "
                               "iterations'" +
                               (report.restarted ? " and 'Restart damping'." : "."));

    flow_solution = iterate;
    return report;
  }



  namespace
  {
    /** Largest |u_s|, |u_f| and |u_f - u_s| at the velocity nodes. */
    struct Speeds
    {
      double solid = 0, fluid = 0, relative = 0;
    };

    template <int dim>
    Speeds
    max_speeds(const DoFHandler<dim>               &dof_handler,
               const TrilinosWrappers::MPI::Vector &solution)
    {
      const Quadrature<dim> nodes(
        dof_handler.get_fe().base_element(0).get_unit_support_points());
      FEValues<dim> fe_values(dof_handler.get_fe(), nodes, update_values);
      std::vector<Tensor<1, dim>>      u_s(nodes.size()), u_f(nodes.size());
      const FEValuesExtractors::Vector solid(0), fluid(dim);
      Speeds                           speeds;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[solid].get_function_values(solution, u_s);
            fe_values[fluid].get_function_values(solution, u_f);
            for (unsigned int q = 0; q < nodes.size(); ++q)
              {
                speeds.solid    = std::max(speeds.solid, u_s[q].norm());
                speeds.fluid    = std::max(speeds.fluid, u_f[q].norm());
                speeds.relative = std::max(speeds.relative, (u_f[q] - u_s[q]).norm());
              }
          }
      const MPI_Comm comm = dof_handler.get_communicator();
      speeds.solid    = Utilities::MPI::max(speeds.solid, comm);
      speeds.fluid    = Utilities::MPI::max(speeds.fluid, comm);
      speeds.relative = Utilities::MPI::max(speeds.relative, comm);
      return speeds;
    }
  } // namespace



  template <int dim>
  void
  Simulator<dim>::write_solid_fraction_rows(const std::string &filename,
                                            const double       time) const
  {
    // (height of the cell centre, phi, u_s, u_f there) of the owned cells,
    // gathered on rank 0.
    TrilinosWrappers::MPI::Vector flow = flow_system.make_ghosted_vector();
    flow = flow_solution;
    const Quadrature<dim> centre(Point<dim>::unit_vector(0) * 0.5 +
                                 (dim > 1 ? Point<dim>::unit_vector(1) * 0.5 :
                                            Point<dim>()));
    FEValues<dim> flow_values(flow_system.get_fe(), centre, update_values);
    std::vector<Vector<double>> value(1, Vector<double>(2 * dim + 1));
    std::vector<std::vector<double>>     cells;
    std::vector<types::global_dof_index> index(1);
    for (const auto &cell :
         transport_system.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(index);
          flow_values.reinit(dof_cell<dim>(cell, flow_system.get_dof_handler()));
          flow_values.get_function_values(flow, value);
          std::vector<double> row = {cell->center()[dim - 1],
                                     transport_system.solid_fraction()[index[0]]};
          for (unsigned int c = 0; c < 2 * dim; ++c)
            row.push_back(value[0][c]);
          cells.push_back(row);
        }
    const auto gathered = Utilities::MPI::gather(comm, cells, 0);
    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::vector<std::vector<double>> all;
    for (const auto &part : gathered)
      all.insert(all.end(), part.begin(), part.end());
    std::sort(all.begin(), all.end());
    std::ofstream out(filename);
    out << "# Solid fraction and velocities per row of cells at t = " << time
        << " s\n# height of the cell centres (m), mean, smallest and largest "
           "phi of the row, number of cells, mean u_s and u_f at the cell "
           "centres (x, y components, m/s)\n"
        << std::setprecision(10);
    const double tolerance = 1e-9 * geometry.tank_height;
    for (std::size_t first = 0; first < all.size();)
      {
        std::size_t         last = first;
        double              sum = 0, low = all[first][1], high = low;
        std::vector<double> velocity(2 * dim, 0.);
        while (last < all.size() && all[last][0] - all[first][0] < tolerance)
          {
            sum += all[last][1];
            low  = std::min(low, all[last][1]);
            high = std::max(high, all[last][1]);
            for (unsigned int c = 0; c < 2 * dim; ++c)
              velocity[c] += all[last][2 + c];
            ++last;
          }
        out << all[first][0] << ' ' << sum / (last - first) << ' ' << low
            << ' ' << high << ' ' << last - first;
        for (const double v : velocity)
          out << ' ' << v / (last - first);
        out << '\n';
        first = last;
      }
  }



  template <int dim>
  double
  Simulator<dim>::solid_volume_beyond(const double x, const bool beyond) const
  {
    double                               volume = 0;
    std::vector<types::global_dof_index> index(1);
    for (const auto &cell :
         transport_system.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned() && (cell->center()[0] > x) == beyond)
        {
          cell->get_dof_indices(index);
          volume += transport_system.solid_fraction()[index[0]] * cell->measure();
        }
    return Utilities::MPI::sum(volume, comm);
  }



  template <int dim>
  Vector<float>
  Simulator<dim>::cell_contact_pressure() const
  {
    Vector<float> p_c(triangulation.n_active_cells());
    std::vector<types::global_dof_index> index(1);
    for (const auto &cell :
         transport_system.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(index);
          p_c[cell->active_cell_index()] = physics::contact_pressure(
            rheology.law,
            transport_system.solid_fraction()[index[0]],
            granular.plastic_fraction(index[0]));
        }
    return p_c;
  }



  template <int dim>
  std::string
  Simulator<dim>::write_fields(const double                         time,
                               const TrilinosWrappers::MPI::Vector &shown)
  {
    DataOut<dim> data_out;
    data_out.attach_triangulation(triangulation);
    data_out.add_data_vector(transport_system.get_dof_handler(),
                             transport_system.solid_fraction(),
                             "solid_fraction");
    if (granular.dilatancy)
      data_out.add_data_vector(transport_system.get_dof_handler(),
                               granular.phi_pl,
                               "plastic_solid_fraction");
    if (granular.shear_induced_pressure)
      data_out.add_data_vector(transport_system.get_dof_handler(),
                               granular.p_ss,
                               "shear_induced_pressure");
    std::vector<std::string> names(dim, "solid_velocity");
    names.insert(names.end(), dim, "fluid_velocity");
    names.push_back("pore_pressure");
    std::vector<DataComponentInterpretation::DataComponentInterpretation>
      interpretation(2 * dim,
                     DataComponentInterpretation::component_is_part_of_vector);
    interpretation.push_back(DataComponentInterpretation::component_is_scalar);
    // As a block vector: deal.II 9.4 cannot make the output copy of a
    // vector whose owned DoFs are not contiguous on 2+ ranks (it hangs
    // in the index-owner exchange); each block's are.
    data_out.add_data_vector(flow_system.get_dof_handler(),
                             flow_system.make_ghosted_block_vector(shown),
                             names,
                             interpretation);
    Vector<float> subdomain(triangulation.n_active_cells());
    subdomain = triangulation.locally_owned_subdomain();
    data_out.add_data_vector(subdomain, "subdomain");
    Vector<float> contact_pressure;
    if (two_phase_flow.uses_contact_pressure())
      {
        contact_pressure = cell_contact_pressure();
        data_out.add_data_vector(contact_pressure, "contact_pressure");
      }
    data_out.build_patches(2);
    return field_output.write(data_out, time);
  }



  template <int dim>
  void
  Simulator<dim>::record_step(const unsigned int    step,
                              const double          time,
                              const double          step_size,
                              const bool            last_step,
                              const FlowStepReport &flow)
  {
    const double solid_volume = transport_system.solid_volume();
    if (step == 0)
      initial_solid_volume = solid_volume;
    double phi_change = 0;

    // The pressure a user sees: zero mean when no boundary sets its level.
    TrilinosWrappers::MPI::Vector shown = flow_solution;
    if (!boundary_conditions.pressure_is_prescribed())
      flow_system.set_pressure_mean(shown, 0.);
    TrilinosWrappers::MPI::Vector flow_fields = flow_system.make_ghosted_vector();
    flow_fields = shown;
    const auto speeds =
      max_speeds(flow_system.get_dof_handler(), flow_fields);
    // For the step-size control of the next step.
    last_fastest_fluid_speed = std::max(speeds.fluid, speeds.relative);

    std::string fields_file = "-";
    if (field_output.due(time, last_step))
      fields_file = write_fields(time, shown);
    last_recorded_time = time;
    last_fields_file   = fields_file;

    const std::vector<double> probe_pressures =
      probes.pore_pressure(flow_system.get_dof_handler(), flow_fields);
    const std::vector<double> probe_velocities =
      probes.solid_velocity(flow_system.get_dof_handler(), flow_fields);

    ReferenceErrors errors;
    if (reference_solution.enabled())
      errors = reference_solution.errors(flow_system.get_dof_handler(),
                                         flow_fields,
                                         time);

    statistics.add("Time step number", static_cast<unsigned long long>(step));
    statistics.add("Time (s)", time);
    statistics.add("Time step size (s)", step_size);
    statistics.add("Number of mesh cells",
                   static_cast<unsigned long long>(
                     triangulation.n_global_active_cells()));
    const auto &blocks = flow_system.dofs_per_block();
    statistics.add("Number of flow degrees of freedom",
                   static_cast<unsigned long long>(std::accumulate(
                     blocks.begin(), blocks.end(), types::global_dof_index(0))));
    statistics.add("Solid volume per unit width (m^2)", solid_volume);
    if (two_phase_flow.transport)
      {
        double change = 0;
        for (const auto i :
             transport_system.get_dof_handler().locally_owned_dofs())
          change = std::max(change,
                            std::abs(transport_system.solid_fraction()[i] -
                                     initial_solid_fraction[i]));
        phi_change = Utilities::MPI::max(change, comm);
        statistics.add("Largest change of phi since t = 0", phi_change);
        statistics.add("Step size limited by", step > 0 ? step_limit : "-");
        statistics.add("Courant number", transport.courant_number);
        statistics.add("Cells with phi set back to its bounds",
                       static_cast<unsigned long long>(transport.limited_cells));
        statistics.add("Solid volume added by setting back (m^2)",
                       transport.limiter_volume);
      }
    statistics.add("Nonlinear iterations",
                   static_cast<unsigned long long>(flow.nonlinear_iterations));
    if (two_phase_flow.iterated_coupling)
      statistics.add("Coupling passes",
                     static_cast<unsigned long long>(flow.coupling_passes));
    statistics.add("Linear solver iterations",
                   static_cast<unsigned long long>(flow.linear_iterations));
    statistics.add("MUMPS factorizations",
                   static_cast<unsigned long long>(flow.factorizations));
    statistics.add("Max solid speed (m/s)", speeds.solid);
    statistics.add("Max fluid speed (m/s)", speeds.fluid);
    for (unsigned int i = 0; i < probe_pressures.size(); ++i)
      statistics.add(probes.pressure_column(i), probe_pressures[i]);
    for (unsigned int i = 0; i < probe_velocities.size(); ++i)
      statistics.add(probes.velocity_column(i / dim, i % dim),
                     probe_velocities[i]);
    if (granular.dilatancy)
      {
        statistics.add("Smallest phi_pl", step > 0 ? granular_sources.min_plastic_fraction :
                                                     initial_state.initial_plastic_fraction);
        statistics.add("Largest phi_pl", step > 0 ? granular_sources.max_plastic_fraction :
                                                    initial_state.initial_plastic_fraction);
        statistics.add("Largest dilatancy rate |delta| |S| (1/s)",
                       granular_sources.max_plastic_rate);
      }
    if (granular.shear_induced_pressure)
      statistics.add("Max shear-induced pressure (Pa)",
                     granular_sources.max_shear_pressure);
    if (two_phase_flow.uses_contact_pressure())
      {
        const Vector<float> p_c = cell_contact_pressure();
        statistics.add("Max contact pressure (Pa)",
                       Utilities::MPI::max(double(p_c.linfty_norm()), comm));
      }
    if (reference_solution.enabled())
      {
        statistics.add("Solid velocity error (scaled)", errors.solid_velocity);
        statistics.add("Fluid velocity error (scaled)", errors.fluid_velocity);
        statistics.add("Pore pressure error (scaled)", errors.pore_pressure);
      }
    statistics.add("Field output file", fields_file);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      statistics.write(output_directory + "/statistics");

    log << "Step " << std::setw(5) << step << std::scientific
        << std::setprecision(6) << "  t = " << time << " s  dt = " << step_size
        << " s  solid volume = " << solid_volume << " m^2 (relative change "
        << std::setprecision(2)
        << (solid_volume - initial_solid_volume) /
             std::max(initial_solid_volume, std::numeric_limits<double>::min())
        << ")" << std::defaultfloat;
    if (fields_file != "-")
      log << "  -> " << fields_file;
    log << std::endl;
    if (flow.solved)
      {
        log << "      flow: " << flow.nonlinear_iterations
            << (two_phase_flow.frictional_viscosity && two_phase_flow.newton ?
                  " Newton, " :
                  " Picard, ")
            << flow.solver;
        if (flow.solver != "MUMPS")
          log << " " << flow.linear_iterations << " iterations";
        log << ", " << flow.factorizations << " factorizations";
        if (flow.restarted)
          log << " (restarted with damped updates)";
        log << std::scientific << std::setprecision(4)
            << "; max |u_s| = " << speeds.solid
            << " m/s, max |u_f| = " << speeds.fluid << " m/s"
            << std::defaultfloat << std::endl;
        if (two_phase_flow.iterated_coupling && step > 0)
          log << "      coupling: " << flow.coupling_passes
              << " passes of flow and transport, last change of phi, phi_pl "
              << "relative to the step's "
              << std::scientific << std::setprecision(2) << flow.coupling_change
              << std::defaultfloat << std::endl;
      }
    if (two_phase_flow.transport && step > 0)
      log << "      transport: Courant number " << std::setprecision(3)
          << transport.courant_number << " (step limited by " << step_limit
          << "), phi set back in " << transport.limited_cells << " cells";
    if (two_phase_flow.transport && step > 0 && transport.limited_cells > 0)
      log << " (solid volume " << transport.limiter_volume << " m^2)";
    if (two_phase_flow.transport && step > 0 &&
        two_phase_flow.uses_contact_pressure())
      log << "; phi changed by at most " << std::scientific
          << std::setprecision(2) << phi_change << " since t = 0"
          << std::defaultfloat;
    if (two_phase_flow.transport && step > 0)
      log << std::setprecision(6) << std::endl;
    if (!probe_pressures.empty() || !probe_velocities.empty())
      {
        log << "      probes:" << std::scientific << std::setprecision(4);
        const auto &pressure_names = probes.pressure_probes().names;
        for (unsigned int i = 0; i < probe_pressures.size(); ++i)
          log << (i > 0 ? "," : "") << " p = " << probe_pressures[i]
              << " Pa at " << pressure_names[i];
        const auto &velocity_names = probes.velocity_probes().names;
        for (unsigned int i = 0; i < velocity_names.size(); ++i)
          {
            log << (i > 0 || !probe_pressures.empty() ? "," : "") << " u_s = (";
            for (unsigned int d = 0; d < dim; ++d)
              log << (d > 0 ? ", " : "") << probe_velocities[i * dim + d];
            log << ") m/s at " << velocity_names[i];
          }
        log << std::defaultfloat << std::endl;
      }
    if ((granular.dilatancy || granular.shear_induced_pressure) && step > 0)
      {
        log << "      granular:" << std::scientific << std::setprecision(4);
        if (granular.dilatancy)
          log << " phi_pl " << granular_sources.min_plastic_fraction << " to "
              << granular_sources.max_plastic_fraction << ", max |delta| |S| = "
              << granular_sources.max_plastic_rate << " 1/s";
        if (granular.shear_induced_pressure)
          log << (granular.dilatancy ? "," : "") << " max p_ss = "
              << granular_sources.max_shear_pressure << " Pa";
        log << std::defaultfloat << std::endl;
      }
    if (reference_solution.enabled())
      log << "      reference: scaled errors u_s " << std::scientific
          << std::setprecision(2) << errors.solid_velocity << ", u_f "
          << errors.fluid_velocity << ", p " << errors.pore_pressure
          << std::defaultfloat << (errors.within_tolerance ? ", within" :
                                                               ", ABOVE")
          << " tolerance " << reference_solution.tolerance;
    if (reference_solution.enabled() &&
        reference_solution.velocity_tolerance != reference_solution.tolerance)
      log << " (velocities " << reference_solution.velocity_tolerance << ")";
    if (reference_solution.enabled())
      log << std::endl;
  }



  template <int dim>
  void
  Simulator<dim>::run()
  {
    check_output_directory();
    create_output_directory(output_directory, comm);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream(output_directory + "/parameters.prm")
          << expanded_parameters_prm;
        std::ofstream(output_directory + "/parameters.json")
          << expanded_parameters_json;
        if (initial_state.is_lithostatic())
          {
            // The initial column as computed, for plots and checks.
            const auto   &column = initial_state.lithostatic_profile();
            std::ofstream profile(output_directory + "/lithostatic_column.txt");
            profile << "# Lithostatic column at phi_pl = "
                    << initial_state.initial_plastic_fraction
                    << "\n# depth below the column top (m), height above the "
                       "bottom (m), solid fraction, contact pressure (Pa)\n"
                    << std::setprecision(10);
            for (std::size_t i = 0; i < column.depth.size(); ++i)
              profile << column.depth[i] << ' '
                      << geometry.column_height - column.depth[i] << ' '
                      << column.solid_fraction[i] << ' '
                      << column.contact_pressure[i] << '\n';
          }
      }
    field_output.initialize(output_directory, comm);

    setup_mesh_and_fields();
    print_mesh_summary();

    // A settling stage runs from t = -(settling time) to the release at 0.
    double       time =
      initial_state.settling_time > 0 ? -initial_state.settling_time : 0.;
    unsigned int step = 0;
    if (time < 0)
      log << "Settling stage: the column settles behind its gate at x = "
          << geometry.column_length << " m (the full tank height) until t = 0."
          << std::endl;
    // Without inertia the flow is an instantaneous balance, defined at
    // t = 0 too; with inertia it starts from rest.
    FlowStepReport flow;
    if (two_phase_flow.inertia == Inertia::off)
      flow = solve_flow(0, time, 0., 0.);
    record_step(step, time, 0., time_step_control.finished(time), flow);

    double previous_step_size = 0;
    while (!time_step_control.finished(time))
      {
        flow_older = flow_old;
        flow_old   = flow_solution;

        // Step size: the nominal one, cut by the Courant number of the
        // solid, growing by at most 1.2 per step.
        double step_size = time_step_control.next_step_size(time);
        step_limit       = "time step";
        if (two_phase_flow.transport)
          {
            const double courant_limited =
              time_step_control.max_courant_number *
              transport_system.stable_step_size(flow_system.get_dof_handler(),
                                                flow_old);
            if (courant_limited < step_size)
              {
                step_size  = courant_limited;
                step_limit = "Courant number";
              }
          }
        if (two_phase_flow.transport)
          {
            // The fluid and the relative velocity cross at most 'Maximum
            // Courant number' of the smallest cell per step, and phi changes
            // by at most 'Maximum solid fraction change' at the rates of the
            // last step.
            const double fastest = last_fastest_fluid_speed;
            if (fastest > 0 &&
                time_step_control.max_courant_number * smallest_cell / fastest <
                  step_size)
              {
                step_size = time_step_control.max_courant_number *
                            smallest_cell / fastest;
                step_limit = "fluid Courant number";
              }
            if (previous_step_size > 0 && transport.max_change > 0 &&
                time_step_control.max_solid_fraction_change *
                    previous_step_size / transport.max_change <
                  step_size)
              {
                step_size = time_step_control.max_solid_fraction_change *
                            previous_step_size / transport.max_change;
                step_limit = "change of phi";
              }
          }
        if (granular.dilatancy && granular_sources.max_plastic_rate > 0 &&
            time_step_control.max_plastic_change /
                granular_sources.max_plastic_rate <
              step_size)
          {
            step_size = time_step_control.max_plastic_change /
                        granular_sources.max_plastic_rate;
            step_limit = "dilatancy";
          }
        if (previous_step_size > 0 && step_size > 1.2 * previous_step_size)
          {
            step_size  = 1.2 * previous_step_size;
            step_limit = "growth";
          }

        // The flow of the step with phi at its start (the contact pressure
        // implicit in it), then phi moved by the new solid velocity; a step
        // that fails is repeated from its start with half the step size, up
        // to 'Maximum step cuts' times.
        const TrilinosWrappers::MPI::Vector phi_at_start =
          transport_system.solid_fraction();
        const TrilinosWrappers::MPI::Vector phi_pl_at_start = granular.phi_pl;
        const TrilinosWrappers::MPI::Vector p_ss_at_start   = granular.p_ss;
        for (unsigned int cut = 0;; ++cut)
          {
            try
              {
                // Passes of flow and transport: one, or until the state at
                // the end of the step settles ('Coupling scheme').
                const bool iterated = two_phase_flow.iterated_coupling;
                TrilinosWrappers::MPI::Vector last_pass_flow;
                TrilinosWrappers::MPI::Vector phi_last_pass, phi_pl_last_pass;
                for (unsigned int pass = 1;; ++pass)
                  {
                    const FlowStepReport pass_report =
                      solve_flow(step + 1, time + step_size, step_size,
                                 previous_step_size,
                                 pass > 1 ? &last_pass_flow : nullptr);
                    if (pass == 1)
                      flow = pass_report;
                    else
                      {
                        flow.nonlinear_iterations += pass_report.nonlinear_iterations;
                        flow.linear_iterations += pass_report.linear_iterations;
                        flow.factorizations += pass_report.factorizations;
                        flow.restarted = flow.restarted || pass_report.restarted;
                      }
                    flow.coupling_passes = pass;
                    if (!two_phase_flow.transport)
                      break;
                    // The state this pass's flow used, for the next pass's
                    // test; the transport starts again from the step's start.
                    if (iterated)
                      {
                        phi_last_pass = transport_system.solid_fraction();
                        if (granular.dilatancy)
                          phi_pl_last_pass = granular.phi_pl;
                        transport_system.set_solid_fraction(phi_at_start);
                        granular.phi_pl = phi_pl_at_start;
                        granular.p_ss   = p_ss_at_start;
                      }
                    TrilinosWrappers::MPI::Vector new_flow =
                      flow_system.make_ghosted_vector();
                    new_flow  = flow_solution;
                    transport = transport_system.advance(
                      flow_system.get_dof_handler(),
                      new_flow,
                      step_size,
                      rheology.law.random_close_packing);
                    // The step size came from the old velocity; the upwind
                    // update is only bounded up to Courant number 1.
                    if (transport.courant_number > 1)
                      throw std::runtime_error(
                        "the Courant number of the new solid velocity is " +
                        format_number(transport.courant_number) +
                        " (above 1)");
                    granular.advect(transport_system,
                                    flow_system.get_dof_handler(),
                                    new_flow,
                                    step_size);
                    granular.update_surface_packing(transport_system,
                                                    two_phase_flow.gravity_vector());
                    granular_sources = granular.apply_sources(
                      transport_system,
                      flow_system.get_dof_handler(),
                      new_flow,
                      rheology.law,
                      two_phase_flow.fluid_density *
                        two_phase_flow.fluid_kinematic_viscosity,
                      step_size);
                    if (!iterated)
                      break;
                    if (pass > 1)
                      {
                        // The change of the end state between two passes,
                        // relative to its change over the step.
                        const auto largest_change =
                          [](TrilinosWrappers::MPI::Vector difference,
                             const TrilinosWrappers::MPI::Vector &other) {
                            difference -= other;
                            return difference.linfty_norm();
                          };
                        double change = largest_change(
                          phi_last_pass, transport_system.solid_fraction());
                        double increment = largest_change(
                          phi_at_start, transport_system.solid_fraction());
                        if (granular.dilatancy)
                          {
                            change = std::max(
                              change,
                              largest_change(phi_pl_last_pass, granular.phi_pl));
                            increment = std::max(
                              increment,
                              largest_change(phi_pl_at_start, granular.phi_pl));
                          }
                        flow.coupling_change =
                          change / std::max(increment, 1e-300);
                        if (change <= two_phase_flow.coupling_tolerance * increment)
                          break;
                      }
                    if (pass == two_phase_flow.max_coupling_iterations)
                      throw std::runtime_error(
                        "the coupling iterations of flow and transport at t = " +
                        format_number(time + step_size) +
                        " s did not converge in " + std::to_string(pass) +
                        " passes (change of phi, phi_pl between the last "
                        "two, relative to the step's " +
                        format_number(flow.coupling_change) +
                        "); see 'Two-phase flow/Maximum coupling iterations'.");
                    last_pass_flow = new_flow;
                  }
                break;
              }
            catch (const std::exception &failure)
              {
                transport_system.set_solid_fraction(phi_at_start);
                granular.phi_pl = phi_pl_at_start;
                granular.p_ss   = p_ss_at_start;
                flow_solution = flow_old;
                if (cut < time_step_control.max_step_cuts)
                  {
                    log << "      step to t = " << time + step_size
                        << " s failed (" << failure.what()
                        << "); repeating it with dt = " << step_size / 2
                        << " s" << std::endl;
                    step_size /= 2;
                    step_limit = "step cut";
                    continue;
                  }
                // Keep the last good state on disk before stopping.
                std::string saved = last_fields_file;
                if (saved == "-")
                  {
                    TrilinosWrappers::MPI::Vector shown = flow_old;
                    if (!boundary_conditions.pressure_is_prescribed())
                      flow_system.set_pressure_mean(shown, 0.);
                    saved = write_fields(last_recorded_time, shown);
                  }
                throw std::runtime_error(
                  std::string(failure.what()) +
                  (cut > 0 ? " (after " + std::to_string(cut) + " step cuts)" :
                             std::string()) +
                  " The run stops; the last good state, t = " +
                  format_number(last_recorded_time) + " s, is in '" +
                  output_directory + "/" + saved + "' and the statistics.");
              }
          }
        const bool released = time < 0 && time + step_size >= -1e-12;
        time += step_size;
        ++step;
        if (released)
          {
            // Exactly t = 0 (the steps of the stage end there). Without the
            // gate other DoFs are constrained: new pattern, new factors.
            time = 0;
            flow_system.rebuild_constraints_and_pattern(
              [this](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
                boundary_conditions.make_flow_constraints(dofs, c, 1.);
              },
              !boundary_conditions.pressure_is_prescribed());
            flow_solver.clear();
            log << "Gate removed at t = 0: solid volume behind it "
                << solid_volume_beyond(geometry.column_length, false)
                << " m^2, beyond it "
                << solid_volume_beyond(geometry.column_length, true) << " m^2"
                << std::endl;
          }
        previous_step_size = step_size;
        record_step(step, time, step_size, time_step_control.finished(time),
                    flow);
      }
    write_solid_fraction_rows(output_directory + "/solid_fraction_rows.txt", time);
    log << "Run finished at t = " << time << " s after " << step
        << " steps; output in '" << output_directory << "'." << std::endl;
  }

  template class Simulator<2>;
} // namespace dilatant
