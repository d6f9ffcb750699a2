#ifndef dilatant_discretization_dof_cell_h
#define dilatant_discretization_dof_cell_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/tria.h>

namespace dilatant
{
  /**
   * The cell @p cell of the triangulation as a cell of @p dofs (a DoF
   * handler on the same triangulation), to evaluate that handler's fields
   * on it.
   */
  template <int dim>
  typename dealii::DoFHandler<dim>::active_cell_iterator
  dof_cell(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
           const dealii::DoFHandler<dim>                                   &dofs)
  {
    return typename dealii::DoFHandler<dim>::active_cell_iterator(
      &cell->get_triangulation(), cell->level(), cell->index(), &dofs);
  }
} // namespace dilatant

#endif
