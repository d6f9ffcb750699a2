#include <dilatant/discretization/flow_solver.h>
#include <dilatant/output/output_directory.h>
#include <dilatant/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/data_out.h>

#include <fstream>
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
    FlowSolver::declare_parameters(prm);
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
    triangulation.refine_global(mesh_refinement.initial_global_refinement);

    flow_system.setup_dofs();
    transport_system.setup_dofs();
    transport_system.interpolate_solid_fraction(
      typename InitialState<dim>::SolidFraction(initial_state, geometry));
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
  void
  Simulator<dim>::record_step(const unsigned int step,
                              const double       time,
                              const double       step_size,
                              const bool         last_step)
  {
    const double solid_volume = transport_system.solid_volume();
    if (step == 0)
      initial_solid_volume = solid_volume;

    std::string fields_file = "-";
    if (field_output.due(time, last_step))
      {
        DataOut<dim> data_out;
        data_out.add_data_vector(transport_system.get_dof_handler(),
                                 transport_system.solid_fraction(),
                                 "solid_fraction");
        Vector<float> subdomain(triangulation.n_active_cells());
        subdomain = triangulation.locally_owned_subdomain();
        data_out.attach_triangulation(triangulation);
        data_out.add_data_vector(subdomain, "subdomain");
        data_out.build_patches();
        fields_file = field_output.write(data_out, time);
      }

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
      }
    field_output.initialize(output_directory, comm);

    setup_mesh_and_fields();
    print_mesh_summary();

    double       time = 0;
    unsigned int step = 0;
    record_step(step, time, 0., time_step_control.finished(time));
    while (!time_step_control.finished(time))
      {
        const double step_size = time_step_control.next_step_size(time);
        // The physics of a step (transport, closures, flow) comes here.
        time += step_size;
        ++step;
        record_step(step, time, step_size, time_step_control.finished(time));
      }
    log << "Run finished at t = " << time << " s after " << step
        << " steps; output in '" << output_directory << "'." << std::endl;
  }

  template class Simulator<2>;
} // namespace dilatant
