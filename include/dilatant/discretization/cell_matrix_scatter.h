#ifndef dilatant_discretization_cell_matrix_scatter_h
#define dilatant_discretization_cell_matrix_scatter_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <vector>

namespace dilatant
{
  /**
   * Where each entry of a cell's local matrix lies in the storage of a
   * Trilinos matrix, for the cells that need nothing else: none of their
   * DoFs constrained, every one a row of this rank. Their local matrix is
   * then added with one addition per entry, where
   * AffineConstraints::distribute_local_to_global looks every entry up in
   * its row (the same sums in the same order: the matrix is the same to the
   * last bit). The positions hold while the matrix keeps its pattern and
   * the constraints their lines: clear() after the pattern changes, and
   * keep_if_same_lines() after the constraints are rebuilt.
   */
  class CellMatrixScatter
  {
  public:
    template <int dim>
    void
    reinit(const dealii::DoFHandler<dim>                &dof_handler,
           const dealii::AffineConstraints<double>      &constraints,
           const dealii::TrilinosWrappers::SparseMatrix &matrix);

    void
    clear();

    /** Clears the positions unless @p constraints constrain the lines they were found with. */
    void
    keep_if_same_lines(const dealii::AffineConstraints<double> &constraints);

    bool
    empty() const
    {
      return first_position.empty();
    }

    /** Whether the cell (its active_cell_index()) has its positions. */
    bool
    covers(const unsigned int active_cell_index) const
    {
      return first_position[active_cell_index] != none;
    }

    /** Adds the local matrix of a covered cell into the matrix's storage. */
    void
    add(const unsigned int active_cell_index, const dealii::FullMatrix<double> &local) const;

  private:
    static constexpr std::size_t none = static_cast<std::size_t>(-1);
    // Per active cell: its first entry in positions (row-major local
    // matrix), or none.
    std::vector<std::size_t> first_position;
    // The value of each local entry in the matrix (nullptr: not in the
    // pattern; the local entry is then zero).
    std::vector<double *> positions;
    unsigned int          n_cell_dofs = 0;
    // The constrained lines the positions were found with.
    std::vector<dealii::types::global_dof_index> constrained_lines;
  };
} // namespace dilatant

#endif
