#include <dilatant/input_error.h>
#include <dilatant/output/probes.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  Probes<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Probes");
    prm.declare_entry("Pore pressure points",
                      "",
                      Patterns::Anything(),
                      "Points where the excess pore pressure is recorded in "
                      "every row of the statistics, as 'x, y; x, y; ...' "
                      "(m), each inside the tank. Empty: none.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  Probes<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Probes");
    const std::string text = prm.get("Pore pressure points");
    prm.leave_subsection();
    pressure_points.clear();
    names.clear();
    for (const std::string &item : Utilities::split_string_list(text, ';'))
      {
        const auto coordinates = Utilities::split_string_list(item, ',');
        Point<dim> p;
        bool       valid = coordinates.size() == dim;
        for (unsigned int d = 0; valid && d < dim; ++d)
          {
            try
              {
                p[d] = Utilities::string_to_double(coordinates[d]);
              }
            catch (...)
              {
                valid = false;
              }
          }
        require_entry(valid,
                      "Probes/Pore pressure points",
                      text,
                      "it must be a list of points 'x, y' separated by ';'");
        pressure_points.push_back(p);
        std::string name = "(";
        for (unsigned int d = 0; d < dim; ++d)
          name += (d > 0 ? ", " : "") + coordinates[d];
        names.push_back(name + ")");
      }
  }



  template <int dim>
  std::string
  Probes<dim>::column(const unsigned int i) const
  {
    return "Pore pressure at " + names[i] + " (Pa)";
  }



  template <int dim>
  std::vector<double>
  Probes<dim>::pore_pressure(const DoFHandler<dim>               &dof_handler,
                             const TrilinosWrappers::MPI::Vector &solution) const
  {
    const MPI_Comm      comm = dof_handler.get_communicator();
    std::vector<double> sums(pressure_points.size(), 0.);
    std::vector<double> counts(pressure_points.size(), 0.);
    const MappingQ1<dim> mapping;
    const FEValuesExtractors::Scalar pressure(2 * dim);
    for (unsigned int i = 0; i < pressure_points.size(); ++i)
      {
        // The rank that owns the cell around the point evaluates it; a
        // point on a cell face may be found by two ranks: average them.
        std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>
          found;
        try
          {
            found = GridTools::find_active_cell_around_point(mapping,
                                                             dof_handler,
                                                             pressure_points[i]);
          }
        catch (...)
          {
            continue;
          }
        if (found.first.state() != IteratorState::valid ||
            !found.first->is_locally_owned())
          continue;
        const Quadrature<dim> at_point(GeometryInfo<dim>::project_to_unit_cell(
          found.second));
        FEValues<dim> fe_values(mapping, dof_handler.get_fe(), at_point,
                                update_values);
        fe_values.reinit(found.first);
        std::vector<double> value(1);
        fe_values[pressure].get_function_values(solution, value);
        sums[i] += value[0];
        counts[i] += 1;
      }
    Utilities::MPI::sum(sums, comm, sums);
    Utilities::MPI::sum(counts, comm, counts);
    for (unsigned int i = 0; i < sums.size(); ++i)
      AssertThrow(counts[i] > 0,
                  ExcMessage("The probe point " + names[i] +
                             " of 'Probes/Pore pressure points' is outside "
                             "the tank."));
    for (unsigned int i = 0; i < sums.size(); ++i)
      sums[i] /= counts[i];
    return sums;
  }

  template class Probes<2>;
} // namespace dilatant
