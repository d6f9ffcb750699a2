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

  namespace
  {
    template <int dim>
    typename Probes<dim>::PointList
    parse_points(const std::string &entry, const std::string &text)
    {
      typename Probes<dim>::PointList list;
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
                        "Probes/" + entry,
                        text,
                        "it must be a list of points 'x, y' separated by ';'");
          list.points.push_back(p);
          std::string name = "(";
          for (unsigned int d = 0; d < dim; ++d)
            name += (d > 0 ? ", " : "") + coordinates[d];
          list.names.push_back(name + ")");
        }
      return list;
    }

    // Components [first, first + n) of the ghosted solution at every point,
    // the same on all ranks; n values per point.
    template <int dim>
    std::vector<double>
    point_values(const DoFHandler<dim>               &dof_handler,
                 const TrilinosWrappers::MPI::Vector &solution,
                 const typename Probes<dim>::PointList &list,
                 const std::string                   &entry,
                 const unsigned int                   first,
                 const unsigned int                   n)
    {
      const MPI_Comm       comm = dof_handler.get_communicator();
      const unsigned int   n_points = list.points.size();
      std::vector<double>  sums(n_points * n, 0.);
      std::vector<double>  counts(n_points, 0.);
      const MappingQ1<dim> mapping;
      Vector<double>       value(dof_handler.get_fe().n_components());
      for (unsigned int i = 0; i < n_points; ++i)
        {
          // The rank that owns the cell around the point evaluates it; a
          // point on a cell face may be found by two ranks: average them.
          std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>
            found;
          try
            {
              found = GridTools::find_active_cell_around_point(mapping,
                                                               dof_handler,
                                                               list.points[i]);
            }
          catch (...)
            {
              continue;
            }
          if (found.first.state() != IteratorState::valid ||
              !found.first->is_locally_owned())
            continue;
          const Quadrature<dim> at_point(
            GeometryInfo<dim>::project_to_unit_cell(found.second));
          FEValues<dim> fe_values(mapping, dof_handler.get_fe(), at_point,
                                  update_values);
          fe_values.reinit(found.first);
          std::vector<Vector<double>> values(1, value);
          fe_values.get_function_values(solution, values);
          for (unsigned int c = 0; c < n; ++c)
            sums[i * n + c] += values[0][first + c];
          counts[i] += 1;
        }
      Utilities::MPI::sum(sums, comm, sums);
      Utilities::MPI::sum(counts, comm, counts);
      for (unsigned int i = 0; i < n_points; ++i)
        AssertThrow(counts[i] > 0,
                    ExcMessage("The probe point " + list.names[i] +
                               " of 'Probes/" + entry +
                               "' is outside the tank."));
      for (unsigned int i = 0; i < n_points; ++i)
        for (unsigned int c = 0; c < n; ++c)
          sums[i * n + c] /= counts[i];
      return sums;
    }
  } // namespace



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
    prm.declare_entry("Solid velocity points",
                      "",
                      Patterns::Anything(),
                      "Points where the solid velocity (each component, "
                      "m/s) is recorded in every row of the statistics, as "
                      "'x, y; x, y; ...' (m), each inside the tank. Empty: "
                      "none.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  Probes<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Probes");
    pressure = parse_points<dim>("Pore pressure points",
                                 prm.get("Pore pressure points"));
    velocity = parse_points<dim>("Solid velocity points",
                                 prm.get("Solid velocity points"));
    prm.leave_subsection();
  }



  template <int dim>
  std::string
  Probes<dim>::pressure_column(const unsigned int i) const
  {
    return "Pore pressure at " + pressure.names[i] + " (Pa)";
  }



  template <int dim>
  std::string
  Probes<dim>::velocity_column(const unsigned int i, const unsigned int d) const
  {
    return std::string("Solid velocity ") + "xyz"[d] + " at " +
           velocity.names[i] + " (m/s)";
  }



  template <int dim>
  std::vector<double>
  Probes<dim>::pore_pressure(const DoFHandler<dim>               &dof_handler,
                             const TrilinosWrappers::MPI::Vector &solution) const
  {
    return point_values<dim>(
      dof_handler, solution, pressure, "Pore pressure points", 2 * dim, 1);
  }



  template <int dim>
  std::vector<double>
  Probes<dim>::solid_velocity(const DoFHandler<dim>               &dof_handler,
                              const TrilinosWrappers::MPI::Vector &solution) const
  {
    return point_values<dim>(
      dof_handler, solution, velocity, "Solid velocity points", 0, dim);
  }

  template class Probes<2>;
} // namespace dilatant
