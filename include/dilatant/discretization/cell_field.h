#ifndef dilatant_discretization_cell_field_h
#define dilatant_discretization_cell_field_h

#include <deal.II/base/types.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dilatant
{
  /**
   * The DoF of @p cell (an active cell of a DoF handler) in a field with one
   * value per cell (FE_DGQ(0): phi, phi_pl, p_ss, ...).
   */
  template <typename Iterator>
  dealii::types::global_dof_index
  cell_dof(const Iterator &cell)
  {
    return cell->dof_index(0);
  }

  /** The value of a field with one value per cell on @p cell. */
  template <typename Iterator>
  double
  cell_value(const dealii::TrilinosWrappers::MPI::Vector &field, const Iterator &cell)
  {
    return field[cell_dof(cell)];
  }
} // namespace dilatant

#endif
