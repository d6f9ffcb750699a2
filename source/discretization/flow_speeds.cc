#include <dilatant/discretization/flow_speeds.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  FlowSpeeds
  max_speeds(const DoFHandler<dim> &flow_dofs, const TrilinosWrappers::MPI::Vector &solution)
  {
    const Quadrature<dim> nodes(flow_dofs.get_fe().base_element(0).get_unit_support_points());
    FEValues<dim>         fe_values(flow_dofs.get_fe(), nodes, update_values);
    std::vector<Tensor<1, dim>>      u_s(nodes.size()), u_f(nodes.size());
    const FEValuesExtractors::Vector solid(0), fluid(dim);
    FlowSpeeds                       speeds;
    for (const auto &cell : flow_dofs.active_cell_iterators())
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
    const MPI_Comm comm = flow_dofs.get_communicator();
    speeds.solid        = Utilities::MPI::max(speeds.solid, comm);
    speeds.fluid        = Utilities::MPI::max(speeds.fluid, comm);
    speeds.relative     = Utilities::MPI::max(speeds.relative, comm);
    return speeds;
  }

  template FlowSpeeds
  max_speeds(const DoFHandler<2> &, const TrilinosWrappers::MPI::Vector &);
} // namespace dilatant
