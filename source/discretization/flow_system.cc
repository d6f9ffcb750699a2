#include <dilatant/discretization/flow_system.h>
#include <dilatant/physics/strain_rate.h>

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
  {}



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
        // The reconstructed contact-pressure gradient couples the rows of
        // a cell to the DoFs of its face neighbours (interior faces, as in
        // assemble()); through the constraints, e.g. periodic ones, this
        // reaches beyond face neighbours, so the pattern is built the way
        // the matrix is assembled.
        std::vector<types::global_dof_index> own(fe.n_dofs_per_cell()),
          other(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(own);
              for (const unsigned int f : cell->face_indices())
                if (!cell->at_boundary(f))
                  {
                    cell->neighbor(f)->get_dof_indices(other);
                    constraints.add_entries_local_to_global(own, other, sparsity, false);
                  }
            }
      }
    sparsity.compress();
    matrix.reinit(sparsity);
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

  }



  template <int dim>
  Quadrature<dim>
  FlowSystem<dim>::quadrature()
  {
    return QGauss<dim>(3);
  }



  template <int dim>
  void
  FlowSystem<dim>::assemble(const FlowCoefficientModel<dim> &model,
                            const bool block_preconditioner)
  {
    matrix = 0;
    rhs    = 0;
    if (block_preconditioner)
      {
        if (preconditioner_matrix.m() != matrix.m())
          preconditioner_matrix.reinit(matrix);
        preconditioner_matrix = 0;
      }

    const Quadrature<dim> quadrature = FlowSystem<dim>::quadrature();
    FEValues<dim>     fe_values(fe,
                            quadrature,
                            update_values | update_gradients |
                              update_quadrature_points | update_JxW_values);
    const unsigned int n_q         = quadrature.size();
    const QGauss<dim - 1> face_quadrature(3);
    FEFaceValues<dim>     fe_face_values(fe,
                                     face_quadrature,
                                     update_values | update_normal_vectors |
                                       update_quadrature_points |
                                       update_JxW_values);
    std::vector<double>   face_phi(face_quadrature.size());
    const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
    // Per cell, for the contact pressure: the outward flux of each solid
    // shape function (= the integral of its divergence), the integral of
    // its part without face flux, v - Pi v, and the same flux on a
    // neighbour.
    std::vector<double>         solid_flux(dofs_per_cell), neighbor_flux(dofs_per_cell);
    // The same with each face's flux weighted by its upwind ratio: the
    // cell's change of phi in the transport step, up to -dt phi_K / |K|.
    std::vector<double>         compaction_flux(dofs_per_cell);
    std::vector<Tensor<1, dim>> non_flux_part(dofs_per_cell);
    FEValues<dim> fe_neighbor_values(fe, quadrature, update_gradients | update_JxW_values);
    FullMatrix<double>                   neighbor_matrix(dofs_per_cell, dofs_per_cell);
    std::vector<types::global_dof_index> neighbor_dof_indices(dofs_per_cell);

    const FEValuesExtractors::Vector solid(0), fluid(dim);
    const FEValuesExtractors::Scalar pressure(2 * dim);

    FullMatrix<double>                   cell_matrix(dofs_per_cell, dofs_per_cell);
    FullMatrix<double> cell_preconditioner(dofs_per_cell, dofs_per_cell);
    Vector<double>                       cell_rhs(dofs_per_cell);
    std::vector<types::global_dof_index> dof_indices(dofs_per_cell);
    FlowCoefficients<dim>                c;
    c.resize(n_q);

    // Shape function values at one quadrature point.
    std::vector<Tensor<1, dim>>          v_s(dofs_per_cell), v_f(dofs_per_cell);
    std::vector<SymmetricTensor<2, dim>> e_s(dofs_per_cell), e_f(dofs_per_cell);
    std::vector<double>                  div_s(dofs_per_cell), div_f(dofs_per_cell);
    std::vector<double>                  q(dofs_per_cell);
    std::vector<Tensor<1, dim>>          grad_q(dofs_per_cell);
    std::vector<double>                  newton_projection(dofs_per_cell);
    // int 2 (d eta_s/d p_s) S^k : S(v_i) over the cell.
    std::vector<double>                  pressure_weight(dofs_per_cell);
    std::vector<Tensor<2, dim>>          grad_v_s(dofs_per_cell),
      grad_v_f(dofs_per_cell);

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          model.evaluate(cell, fe_values.get_quadrature_points(), c);
          cell_matrix = 0;
          cell_rhs    = 0;
          std::fill(pressure_weight.begin(), pressure_weight.end(), 0.);
          cell_preconditioner = 0;
          const double h = cell->diameter() / std::sqrt(double(dim));

          for (unsigned int k = 0; k < n_q; ++k)
            {
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  v_s[i]    = fe_values[solid].value(i, k);
                  v_f[i]    = fe_values[fluid].value(i, k);
                  e_s[i]    = fe_values[solid].symmetric_gradient(i, k);
                  e_f[i]    = fe_values[fluid].symmetric_gradient(i, k);
                  div_s[i]  = fe_values[solid].divergence(i, k);
                  div_f[i]  = fe_values[fluid].divergence(i, k);
                  q[i]      = fe_values[pressure].value(i, k);
                  grad_q[i] = fe_values[pressure].gradient(i, k);
                  if (c.advection)
                    {
                      grad_v_s[i] = fe_values[solid].gradient(i, k);
                      grad_v_f[i] = fe_values[fluid].gradient(i, k);
                    }
                }

              const double          phi      = c.solid_fraction[k];
              const double          eta_s    = c.solid_viscosity[k];
              const double          eta_f    = c.fluid_viscosity[k];
              const double          beta     = c.drag[k];
              const double          m_s      = c.solid_mass[k];
              const double          m_f      = c.fluid_mass[k];
              const double          JxW      = fe_values.JxW(k);

              // Newton term of a strain-rate dependent solid viscosity:
              // a_i = S^k : S(v_i) = e^k : e(v_i) - tr e^k div v_i / 3.
              double tangent = 0;
              if (c.viscosity_tangent)
                {
                  const SymmetricTensor<2, dim> &e_k = c.solid_strain_rate[k];
                  const double tr_k = trace(e_k);
                  const double norm = physics::deviatoric_square(e_k);
                  const double pressure_slope =
                    c.contact ? c.solid_viscosity_pressure_slope[k] : 0.;
                  if (norm > 0 &&
                      (c.solid_viscosity_slope[k] != 0 || pressure_slope != 0))
                    {
                      tangent = 2 * c.solid_viscosity_slope[k] / norm;
                      for (unsigned int i = 0; i < dofs_per_cell; ++i)
                        {
                          newton_projection[i] = e_k * e_s[i] - tr_k * div_s[i] / 3;
                          cell_rhs(i) += 2 * c.solid_viscosity_slope[k] *
                                         newton_projection[i] * JxW;
                          pressure_weight[i] +=
                            2 * pressure_slope * newton_projection[i] * JxW;
                        }
                    }
                }

              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    {
                      // 2 eta S(u):grad v = 2 eta (e(u):e(v) - div u div v / 3)
                      const double viscous =
                        2 * eta_s * (e_s[j] * e_s[i] - div_s[j] * div_s[i] / 3) +
                        2 * eta_f * (e_f[j] * e_f[i] - div_f[j] * div_f[i] / 3);
                      const double inertia =
                        m_s * (v_s[j] * v_s[i]) + m_f * (v_f[j] * v_f[i]);
                      const double drag =
                        beta * ((v_s[j] - v_f[j]) * (v_s[i] - v_f[i]));
                      // phi grad p . v_s + (1-phi) grad p . v_f ...
                      const double pressure_gradient =
                        grad_q[j] * (phi * v_s[i] + (1 - phi) * v_f[i]);
                      // ... and its adjoint, the mixture continuity
                      // -q div(phi u_s + (1-phi) u_f) integrated by parts
                      // (boundary term below).
                      const double continuity =
                        grad_q[i] * (phi * v_s[j] + (1 - phi) * v_f[j]);
                      // Picard convection (a.grad) u . v of each phase.
                      const double convection =
                        c.advection ?
                          (grad_v_s[j] * c.solid_advection[k]) * v_s[i] +
                            (grad_v_f[j] * c.fluid_advection[k]) * v_f[i] :
                          0.;
                      const double newton =
                        tangent != 0 ?
                          tangent * newton_projection[j] * newton_projection[i] :
                          0.;
                      cell_matrix(i, j) +=
                        (viscous + inertia + drag + pressure_gradient +
                         continuity + convection + newton) *
                        JxW;
                      if (block_preconditioner)
                        {
                          const double darcy =
                            (1 - phi) * (1 - phi) /
                            (beta + (eta_s + eta_f) / (h * h));
                          const double mass =
                            phi * phi / eta_s + (1 - phi) * (1 - phi) / eta_f;
                          cell_preconditioner(i, j) +=
                            (viscous + inertia + drag + convection +
                             mass * q[j] * q[i] +
                             darcy * (grad_q[j] * grad_q[i])) *
                            JxW;
                        }
                    }
                  cell_rhs(i) += (c.solid_force[k] * v_s[i] +
                                  c.fluid_force[k] * v_f[i] -
                                  c.mass_source[k] * q[i]) *
                                 JxW;
                }
            }

          // The contact pressure, cell-wise: grad p_c tested with v_s is
          //   -int p_c div v_s + int g.(v_s - Pi v_s),
          // with Pi v_s the lowest-order Raviart-Thomas interpolant of v_s
          // (same face fluxes; int_K Pi v = sum_F flux_F (x_F - x_K)) and g
          // the reconstructed gradient of p_c. The first part sees every
          // jump of p_c; the second acts on the parts of v_s without face
          // flux. Both use p_c at the end of the step, so g couples the
          // cell to its face neighbours. For a bed at rest both are exact:
          // p_c jumps between cell centres by the weight between them, and
          // g is the weight.
          if (c.contact)
            {
              Assert(contact_pressure_coupling,
                     ExcMessage("use_contact_pressure() was not called"));
              std::fill(solid_flux.begin(), solid_flux.end(), 0.);
              std::fill(compaction_flux.begin(), compaction_flux.end(), 0.);
              std::fill(non_flux_part.begin(), non_flux_part.end(), Tensor<1, dim>());
              for (unsigned int k = 0; k < n_q; ++k)
                for (unsigned int i = 0; i < dofs_per_cell; ++i)
                  non_flux_part[i] +=
                    fe_values[solid].value(i, k) * fe_values.JxW(k);
              for (const unsigned int face_no : cell->face_indices())
                {
                  fe_face_values.reinit(cell, face_no);
                  const Tensor<1, dim> lever =
                    cell->face(face_no)->center() - cell->center();
                  const double upwind_ratio = c.contact_faces[face_no].upwind_ratio;
                  for (unsigned int k = 0; k < face_quadrature.size(); ++k)
                    {
                      const Tensor<1, dim> &n   = fe_face_values.normal_vector(k);
                      const double          JxW = fe_face_values.JxW(k);
                      for (unsigned int i = 0; i < dofs_per_cell; ++i)
                        {
                          const double flux =
                            (fe_face_values[solid].value(i, k) * n) * JxW;
                          solid_flux[i] += flux;
                          compaction_flux[i] += upwind_ratio * flux;
                          non_flux_part[i] -= flux * lever;
                        }
                    }
                }

              const double p_start = c.contact_pressure_start;
              const double zeta_K  = c.contact_bulk_viscosity / cell->measure();
              // g at the start of the step, and the weight of the cell's own
              // implicit change in it.
              Tensor<1, dim> g_start, g_own;
              for (const unsigned int f : cell->face_indices())
                {
                  const auto &face = c.contact_faces[f];
                  const double neighbor_start =
                    face.neighbor_in_contact ? face.neighbor_pressure_start : 0.;
                  const double own = face.own_pressure_factor;
                  g_start += face.gradient_weight * (neighbor_start - own * p_start);
                  g_own += own * face.gradient_weight;
                }
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  cell_rhs(i) +=
                    p_start * solid_flux[i] - non_flux_part[i] * g_start;
                  // Newton: the viscosity's dependence on p_s of the
                  // iterate (zero unless viscosity_tangent).
                  cell_rhs(i) +=
                    pressure_weight[i] * c.solid_pressure_iterate_change;
                  const double row =
                    zeta_K * (solid_flux[i] + non_flux_part[i] * g_own -
                              pressure_weight[i]);
                  if (row != 0)
                    for (unsigned int j = 0; j < dofs_per_cell; ++j)
                      cell_matrix(i, j) += row * compaction_flux[j];
                }

              // The neighbours' implicit change in g.
              for (const unsigned int f : cell->face_indices())
                {
                  const auto &face = c.contact_faces[f];
                  if (!face.neighbor_in_contact || face.neighbor_bulk_viscosity == 0 ||
                      face.gradient_weight.norm() == 0)
                    continue;
                  const auto neighbor = cell->neighbor(f);
                  fe_neighbor_values.reinit(neighbor);
                  std::fill(neighbor_flux.begin(), neighbor_flux.end(), 0.);
                  for (unsigned int k = 0; k < n_q; ++k)
                    for (unsigned int j = 0; j < dofs_per_cell; ++j)
                      neighbor_flux[j] += fe_neighbor_values[solid].divergence(j, k) *
                                          fe_neighbor_values.JxW(k);
                  const double zeta_L =
                    face.neighbor_bulk_viscosity / neighbor->measure();
                  for (unsigned int i = 0; i < dofs_per_cell; ++i)
                    {
                      const double row =
                        -zeta_L * (non_flux_part[i] * face.gradient_weight);
                      for (unsigned int j = 0; j < dofs_per_cell; ++j)
                        neighbor_matrix(i, j) = row * neighbor_flux[j];
                    }
                  cell->get_dof_indices(dof_indices);
                  neighbor->get_dof_indices(neighbor_dof_indices);
                  constraints.distribute_local_to_global(neighbor_matrix,
                                                         dof_indices,
                                                         neighbor_dof_indices,
                                                         matrix);
                }
            }

          // Boundary part of the continuity: -q (phi u_s + (1-phi) u_f).n.
          // It vanishes on walls (u.n = 0) and where p is set (q = 0 there),
          // and carries the flux through prescribed-velocity boundaries.
          // (Periodic faces are interior faces: no boundary term.)
          for (const unsigned int face_no : cell->face_indices())
            if (cell->face(face_no)->at_boundary() &&
                !cell->has_periodic_neighbor(face_no))
              {
                fe_face_values.reinit(cell, face_no);
                model.boundary_solid_fraction(
                  cell, face_no, fe_face_values.get_quadrature_points(), face_phi);
                for (unsigned int k = 0; k < face_quadrature.size(); ++k)
                  {
                    const Tensor<1, dim> &n   = fe_face_values.normal_vector(k);
                    const double          JxW = fe_face_values.JxW(k);
                    for (unsigned int i = 0; i < dofs_per_cell; ++i)
                      {
                        const double q_i = fe_face_values[pressure].value(i, k);
                        if (q_i == 0)
                          continue;
                        for (unsigned int j = 0; j < dofs_per_cell; ++j)
                          cell_matrix(i, j) -=
                            q_i *
                            ((face_phi[k] * fe_face_values[solid].value(j, k) +
                              (1 - face_phi[k]) * fe_face_values[fluid].value(j, k)) *
                             n) *
                            JxW;
                      }
                  }
              }

          cell->get_dof_indices(dof_indices);
          constraints.distribute_local_to_global(
            cell_matrix, cell_rhs, dof_indices, matrix, rhs);
          if (block_preconditioner)
            constraints.distribute_local_to_global(cell_preconditioner,
                                                   dof_indices,
                                                   preconditioner_matrix);
        }
    if (block_preconditioner)
      preconditioner_matrix.compress(VectorOperation::add);
    matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);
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
