#include <dilatant/discretization/transport_system.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  TransportSystem<dim>::TransportSystem(
    const parallel::distributed::Triangulation<dim> &triangulation)
    : fe(1)
    , dof_handler(triangulation)
  {}



  template <int dim>
  void
  TransportSystem<dim>::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    constraints.clear();
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    constraints.close();
    phi.reinit(dof_handler.locally_owned_dofs(),
               relevant,
               dof_handler.get_communicator());
  }



  template <int dim>
  void
  TransportSystem<dim>::interpolate_solid_fraction(
    const Function<dim> &solid_fraction)
  {
    TrilinosWrappers::MPI::Vector owned(dof_handler.locally_owned_dofs(),
                                        dof_handler.get_communicator());
    VectorTools::interpolate(dof_handler, solid_fraction, owned);
    constraints.distribute(owned);
    phi = owned;
  }



  template <int dim>
  double
  TransportSystem<dim>::solid_volume() const
  {
    const QGauss<dim> quadrature(fe.degree + 1);
    FEValues<dim>     fe_values(fe, quadrature, update_values | update_JxW_values);
    std::vector<double> phi_values(quadrature.size());
    double              local = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(phi, phi_values);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            local += phi_values[q] * fe_values.JxW(q);
        }
    return Utilities::MPI::sum(local, dof_handler.get_communicator());
  }

  template class TransportSystem<2>;
} // namespace dilatant
