#include <dilatant/discretization/cell_matrix_scatter.h>

#include <Epetra_CrsMatrix.h>

#include <algorithm>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  CellMatrixScatter::reinit(const DoFHandler<dim>                &dof_handler,
                            const AffineConstraints<double>      &constraints,
                            const TrilinosWrappers::SparseMatrix &matrix)
  {
    clear();
    for (const auto &line : constraints.get_lines())
      constrained_lines.push_back(line.index);
    const Epetra_CrsMatrix &storage = matrix.trilinos_matrix();
    const IndexSet          owned   = matrix.locally_owned_range_indices();
    n_cell_dofs                     = dof_handler.get_fe().n_dofs_per_cell();
    first_position.assign(dof_handler.get_triangulation().n_active_cells(), none);

    std::vector<types::global_dof_index> dofs(n_cell_dofs);
    std::vector<int>                     local_columns(n_cell_dofs);
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        cell->get_dof_indices(dofs);
        const bool plain = std::all_of(dofs.begin(), dofs.end(), [&](const auto i) {
          return owned.is_element(i) && !constraints.is_constrained(i);
        });
        if (!plain)
          continue;
        for (unsigned int j = 0; j < n_cell_dofs; ++j)
          local_columns[j] =
            storage.ColMap().LID(static_cast<TrilinosWrappers::types::int_type>(dofs[j]));
        first_position[cell->active_cell_index()] = positions.size();
        for (unsigned int i = 0; i < n_cell_dofs; ++i)
          {
            int     n_entries = 0;
            double *values    = nullptr;
            int    *columns   = nullptr;
            const int error = storage.ExtractMyRowView(
              storage.RowMap().LID(static_cast<TrilinosWrappers::types::int_type>(dofs[i])),
              n_entries,
              values,
              columns);
            AssertThrow(error == 0, ExcMessage("the flow matrix has no local row view"));
            const int *const begin  = columns;
            const int *const end    = columns + n_entries;
            const bool       sorted = std::is_sorted(begin, end);
            for (unsigned int j = 0; j < n_cell_dofs; ++j)
              {
                const int *const at = sorted ? std::lower_bound(begin, end, local_columns[j]) :
                                               std::find(begin, end, local_columns[j]);
                positions.push_back(at != end && *at == local_columns[j] ?
                                      values + (at - begin) :
                                      nullptr);
              }
          }
      }
  }



  void
  CellMatrixScatter::clear()
  {
    first_position.clear();
    positions.clear();
    constrained_lines.clear();
  }



  void
  CellMatrixScatter::keep_if_same_lines(const AffineConstraints<double> &constraints)
  {
    const auto lines = constraints.get_lines();
    if (!std::equal(lines.begin(), lines.end(), constrained_lines.begin(), constrained_lines.end(),
                    [](const auto &line, const auto index) { return line.index == index; }))
      clear();
  }



  void
  CellMatrixScatter::add(const unsigned int active_cell_index, const FullMatrix<double> &local) const
  {
    double *const *entry = positions.data() + first_position[active_cell_index];
    for (unsigned int i = 0; i < n_cell_dofs; ++i)
      for (unsigned int j = 0; j < n_cell_dofs; ++j, ++entry)
        if (*entry != nullptr)
          **entry += local(i, j);
        else
          Assert(local(i, j) == 0, ExcMessage("a local entry outside the matrix's pattern"));
  }

  template void
  CellMatrixScatter::reinit(const DoFHandler<2> &,
                            const AffineConstraints<double> &,
                            const TrilinosWrappers::SparseMatrix &);
} // namespace dilatant
