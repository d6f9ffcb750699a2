#include <dilatant/output/output_directory.h>
#include <dilatant/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

#include <fstream>
#include <iomanip>
#include <numeric>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  Simulator<dim>::check_output_directory() const
  {
    dilatant::check_output_directory(output_directory);
  }



  template <int dim>
  void
  Simulator<dim>::write_run_files()
  {
    check_output_directory();
    create_output_directory(output_directory, comm);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream(output_directory + "/parameters.prm") << expanded_parameters_prm;
        std::ofstream(output_directory + "/parameters.json") << expanded_parameters_json;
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
              profile << column.depth[i] << ' ' << geometry.column_height - column.depth[i]
                      << ' ' << column.solid_fraction[i] << ' ' << column.contact_pressure[i]
                      << '\n';
          }
      }
    field_output.initialize(output_directory, comm);
  }



  template <int dim>
  void
  Simulator<dim>::setup_mesh_and_fields()
  {
    geometry.create_coarse_mesh(triangulation);
    boundary_conditions.make_periodic(triangulation);
    mesh_refinement.refine_initial_mesh(triangulation);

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
    if (packing_surface.sharp_transport)
      transport_system.set_sharp_surface(two_phase_flow.gravity_vector(),
                                         packing_surface.outflow_onset_fill);
    set_initial_state();
  }



  template <int dim>
  void
  Simulator<dim>::set_initial_state()
  {
    transport_system.set_solid_fraction([this](const BoundingBox<dim> &cell) {
      return initial_state.cell_solid_fraction(geometry, cell);
    });
    granular.initialize(transport_system, initial_state.initial_plastic_fraction);
  }



  template <int dim>
  void
  Simulator<dim>::print_mesh_summary()
  {
    log << "Mesh: " << triangulation.n_global_active_cells() << " cells, "
        << "smallest cell "
        << GridTools::minimal_cell_diameter(triangulation) / std::sqrt(double(dim))
        << " m wide" << std::endl;

    const auto &blocks = flow_system.dofs_per_block();
    log << "Flow degrees of freedom: "
        << std::accumulate(blocks.begin(), blocks.end(), types::global_dof_index(0))
        << " (solid velocity " << blocks[0] << ", fluid velocity " << blocks[1]
        << ", pore pressure " << blocks[2] << ")" << std::endl;
    log << "Solid fraction degrees of freedom: " << transport_system.get_dof_handler().n_dofs()
        << std::endl;
    if (initial_state.is_lithostatic())
      {
        // The paper's phi_o and h_o: here the column is dense to its top,
        // so h_o is the column height.
        const auto &column = initial_state.lithostatic_profile();
        log << "Lithostatic column: phi " << column.solid_fraction.front() << " at the top to "
            << column.solid_fraction.back() << " at the bottom, contact pressure "
            << column.contact_pressure.back()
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
        log << "Boundary '" << name << "' (id " << int(id) << "): length " << length << " m"
            << std::endl;
      }
  }



  template <int dim>
  void
  Simulator<dim>::create_step_size_limits()
  {
    const TimeStepControl &control = time_step_control;
    if (two_phase_flow.transport)
      {
        step_size_controller.add(
          std::make_unique<SolidCourantLimit<dim>>(control.max_courant_number));
        step_size_controller.add(
          std::make_unique<FluidCourantLimit<dim>>(control.max_courant_number));
        step_size_controller.add(
          std::make_unique<SolidFractionChangeLimit<dim>>(control.max_solid_fraction_change));
      }
    if (granular.dilatancy)
      step_size_controller.add(std::make_unique<DilatancyLimit<dim>>(control.max_plastic_change));
    step_size_controller.add(std::make_unique<GrowthLimit<dim>>(control.max_step_growth));
  }



  template class Simulator<2>;
} // namespace dilatant
