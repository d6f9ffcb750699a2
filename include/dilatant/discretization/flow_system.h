#ifndef dilatant_discretization_flow_system_h
#define dilatant_discretization_flow_system_h

#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>

#include <vector>

namespace dilatant
{
  /**
   * Degrees of freedom of the two-phase flow: solid velocity u_s and fluid
   * velocity u_f in Q2, excess pore pressure p in Q1 (Taylor-Hood), numbered
   * by block [u_s | u_f | p] as the monolithic solver needs them.
   */
  template <int dim>
  class FlowSystem
  {
  public:
    enum Block : unsigned int
    {
      solid_velocity = 0,
      fluid_velocity = 1,
      pore_pressure  = 2
    };

    explicit FlowSystem(const dealii::parallel::distributed::Triangulation<dim>
                          &triangulation);

    /** Distribute and renumber the DoFs, build hanging-node constraints. */
    void
    setup_dofs();

    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }

    /** Number of DoFs in each block, over all ranks. */
    const std::vector<dealii::types::global_dof_index> &
    dofs_per_block() const
    {
      return n_dofs_per_block;
    }

  private:
    dealii::FESystem<dim>                        fe;
    dealii::DoFHandler<dim>                      dof_handler;
    std::vector<dealii::types::global_dof_index> n_dofs_per_block;
    std::vector<dealii::IndexSet>                owned_per_block;
    std::vector<dealii::IndexSet>                relevant_per_block;
    dealii::AffineConstraints<double>            constraints;
  };
} // namespace dilatant

#endif
