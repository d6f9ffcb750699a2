#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/discretization/flow_system.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  FlowSystem<dim>::FlowSystem(
    const parallel::distributed::Triangulation<dim> &triangulation)
    : fe(FE_Q<dim>(2), dim, FE_Q<dim>(2), dim, FE_Q<dim>(1), 1)
    , dof_handler(triangulation)
  {
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const unsigned int component = fe.system_to_component_index(i).first;
        shape_functions_of_block[component < dim     ? solid_velocity :
                                 component < 2 * dim ? fluid_velocity :
                                                       pore_pressure]
          .push_back(i);
      }
  }



  template <int dim>
  void
  FlowSystem<dim>::setup_dofs(const ConstraintBuilder &boundary_constraints,
                              const bool               fix_pressure_constant)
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

    owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);

    rebuild_constraints_and_pattern(boundary_constraints, fix_pressure_constant);
    rhs.reinit(owned_dofs, dof_handler.get_communicator());
  }



  template <int dim>
  void
  FlowSystem<dim>::rebuild_constraints_and_pattern(
    const ConstraintBuilder &boundary_constraints,
    const bool               fix_pressure_constant)
  {
    update_constraints(boundary_constraints, fix_pressure_constant);

    // Every component couples with every other. The system has no
    // pressure-pressure entries, but the block preconditioner (same
    // pattern) does; MUMPS skips the explicit zeros cheaply.
    Table<2, DoFTools::Coupling> coupling(2 * dim + 1, 2 * dim + 1);
    for (unsigned int i = 0; i < 2 * dim + 1; ++i)
      for (unsigned int j = 0; j < 2 * dim + 1; ++j)
        coupling[i][j] = DoFTools::always;
    const MPI_Comm comm = dof_handler.get_communicator();
    TrilinosWrappers::SparsityPattern sparsity(owned_dofs,
                                               owned_dofs,
                                               relevant_dofs,
                                               comm);
    DoFTools::make_sparsity_pattern(dof_handler,
                                    coupling,
                                    sparsity,
                                    constraints,
                                    false,
                                    Utilities::MPI::this_mpi_process(comm));
    if (contact_pressure_coupling)
      {
        // The reconstructed contact-pressure gradient couples the solid
        // rows of a cell to the solid DoFs of its face neighbours (interior
        // faces, each finer cell across a face that meets finer cells, as
        // in assemble()); through the constraints, e.g. periodic ones, this
        // reaches beyond face neighbours, so the pattern is built the way
        // the matrix is assembled. Only the solid blocks: every further
        // entry would be an explicit zero that MUMPS factorises as fill.
        const std::vector<unsigned int> &solid = shape_functions_of_block[solid_velocity];
        std::vector<types::global_dof_index> all(fe.n_dofs_per_cell()), own(solid.size()),
          other(solid.size());
        const auto solid_dofs = [&](const auto &c, auto &indices) {
          c->get_dof_indices(all);
          for (unsigned int k = 0; k < indices.size(); ++k)
            indices[k] = all[solid[k]];
        };
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              solid_dofs(cell, own);
              for (const unsigned int f : cell->face_indices())
                if (!cell->at_boundary(f))
                  {
                    for (const auto &neighbour : cells_across(cell, f))
                      {
                        solid_dofs(neighbour, other);
                        constraints.add_entries_local_to_global(own, other, sparsity, false);
                      }
                  }
            }
      }
    sparsity.compress();
    matrix.reinit(sparsity);
    scatter.clear();
    preconditioner_matrix.clear();
  }



  template <int dim>
  void
  FlowSystem<dim>::update_constraints(
    const ConstraintBuilder &boundary_constraints,
    const bool               fix_pressure_constant)
  {
    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    if (boundary_constraints)
      boundary_constraints(dof_handler, constraints);
    if (fix_pressure_constant)
      {
        // The first pressure DoF; the level is set afterwards from the mean.
        const types::global_dof_index first_pressure =
          n_dofs_per_block[0] + n_dofs_per_block[1];
        if (relevant_dofs.is_element(first_pressure) &&
            !constraints.is_constrained(first_pressure))
          constraints.add_line(first_pressure);
      }
    constraints.close();

    // Rebuilt every step with new boundary values, mostly on the same lines.
    scatter.keep_if_same_lines(constraints);

  }



  template <int dim>
  Quadrature<dim>
  FlowSystem<dim>::quadrature()
  {
    return QGauss<dim>(3);
  }



  template <int dim>
  std::vector<std::vector<bool>>
  FlowSystem<dim>::constant_modes() const
  {
    std::vector<std::vector<bool>> modes;
    DoFTools::extract_constant_modes(dof_handler,
                                     ComponentMask(2 * dim + 1, true),
                                     modes);
    return modes;
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector
  FlowSystem<dim>::make_owned_vector() const
  {
    return TrilinosWrappers::MPI::Vector(owned_dofs,
                                         dof_handler.get_communicator());
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector
  FlowSystem<dim>::make_ghosted_vector() const
  {
    return TrilinosWrappers::MPI::Vector(owned_dofs,
                                         relevant_dofs,
                                         dof_handler.get_communicator());
  }



  template <int dim>
  TrilinosWrappers::MPI::BlockVector
  FlowSystem<dim>::make_ghosted_block_vector(
    const TrilinosWrappers::MPI::Vector &v) const
  {
    std::vector<IndexSet> owned(3), relevant(3);
    types::global_dof_index start = 0;
    for (unsigned int b = 0; b < 3; ++b)
      {
        const types::global_dof_index end = start + n_dofs_per_block[b];
        owned[b]    = owned_dofs.get_view(start, end);
        relevant[b] = relevant_dofs.get_view(start, end);
        start       = end;
      }
    const MPI_Comm                     comm = dof_handler.get_communicator();
    TrilinosWrappers::MPI::BlockVector owned_blocks(owned, comm);
    start = 0;
    for (unsigned int b = 0; b < 3; ++b)
      {
        for (const auto i : owned[b])
          owned_blocks.block(b)[i] = v[start + i];
        start += n_dofs_per_block[b];
      }
    owned_blocks.compress(VectorOperation::insert);
    TrilinosWrappers::MPI::BlockVector ghosted(owned, relevant, comm);
    ghosted = owned_blocks;
    return ghosted;
  }



  template <int dim>
  void
  FlowSystem<dim>::set_pressure_mean(TrilinosWrappers::MPI::Vector &solution,
                                     const double                   mean) const
  {
    TrilinosWrappers::MPI::Vector ghosted = make_ghosted_vector();
    ghosted                               = solution;
    const double current = VectorTools::compute_mean_value(
      dof_handler, QGauss<dim>(fe.degree + 1), ghosted, 2 * dim);
    const types::global_dof_index first_pressure =
      n_dofs_per_block[0] + n_dofs_per_block[1];
    for (const auto index : owned_dofs)
      if (index >= first_pressure)
        solution[index] += mean - current;
    solution.compress(VectorOperation::insert);
  }

  template class FlowSystem<2>;
} // namespace dilatant
