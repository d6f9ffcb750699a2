#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/input_error.h>
#include <dilatant/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <fstream>
#include <iomanip>

namespace dilatant
{
  using namespace dealii;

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
    std::vector<std::vector<double>> cells;
    for (const auto &cell :
         transport_system.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          flow_values.reinit(dof_cell<dim>(cell, flow_system.get_dof_handler()));
          flow_values.get_function_values(flow, value);
          std::vector<double> row = {cell->center()[dim - 1],
                                     cell_value(transport_system.solid_fraction(), cell)};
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
    double volume = 0;
    for (const auto &cell : transport_system.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned() && (cell->center()[0] > x) == beyond)
        volume += cell_value(transport_system.solid_fraction(), cell) * cell->measure();
    return Utilities::MPI::sum(volume, comm);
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
        contact_pressure = granular.cell_contact_pressure(transport_system, rheology.law);
        data_out.add_data_vector(contact_pressure, "contact_pressure");
      }
    data_out.build_patches(2);
    return field_output.write(data_out, time);
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector
  Simulator<dim>::shown_flow(const TrilinosWrappers::MPI::Vector &solution) const
  {
    TrilinosWrappers::MPI::Vector shown = solution;
    if (!boundary_conditions.pressure_is_prescribed())
      flow_system.set_pressure_mean(shown, 0.);
    return shown;
  }



  template <int dim>
  void
  Simulator<dim>::stop_with_last_good_state(const std::exception &failure,
                                            const unsigned int    cuts)
  {
    std::string saved = last_fields_file;
    if (saved == "-")
      saved = write_fields(last_recorded_time, shown_flow(flow_old));
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      write_statistics_table();
    throw std::runtime_error(
      std::string(failure.what()) +
      (cuts > 0 ? " (after " + std::to_string(cuts) + " step cuts)" : std::string()) +
      " The run stops; the last good state, t = " + format_number(last_recorded_time) +
      " s, is in '" + output_directory + "/" + saved + "' and the statistics.");
  }

  template <int dim>
  void
  Simulator<dim>::write_statistics_table()
  {
    statistics.write(output_directory + "/statistics");
    statistics_table_written = wall_clock.wall_time();
  }

  template class Simulator<2>;
} // namespace dilatant
