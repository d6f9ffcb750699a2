#include <dilatant/discretization/flow_system.h>

#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  FlowSystem<dim>::FlowSystem(
    const parallel::distributed::Triangulation<dim> &triangulation)
    : fe(FE_Q<dim>(2), dim, FE_Q<dim>(2), dim, FE_Q<dim>(1), 1)
    , dof_handler(triangulation)
  {}



  template <int dim>
  void
  FlowSystem<dim>::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);

    // Components: dim solid velocity, dim fluid velocity, one pressure.
    std::vector<unsigned int> block_of_component(2 * dim + 1);
    for (unsigned int c = 0; c < dim; ++c)
      {
        block_of_component[c]       = solid_velocity;
        block_of_component[dim + c] = fluid_velocity;
      }
    block_of_component[2 * dim] = pore_pressure;
    DoFRenumbering::component_wise(dof_handler, block_of_component);

    n_dofs_per_block =
      DoFTools::count_dofs_per_fe_block(dof_handler, block_of_component);

    const IndexSet owned    = dof_handler.locally_owned_dofs();
    IndexSet       relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    owned_per_block.clear();
    relevant_per_block.clear();
    types::global_dof_index start = 0;
    for (const auto n : n_dofs_per_block)
      {
        owned_per_block.push_back(owned.get_view(start, start + n));
        relevant_per_block.push_back(relevant.get_view(start, start + n));
        start += n;
      }

    constraints.clear();
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    constraints.close();
  }

  template class FlowSystem<2>;
} // namespace dilatant
