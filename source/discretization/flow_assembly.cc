// FlowSystem::assemble: the momentum and continuity terms of one cell, the
// contact pressure (cell-wise, with its reconstructed gradient and the
// neighbours' implicit parts) and the boundary part of the continuity.
#include "flow_cell_assembly.h"

#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/raviart_thomas.h>
#include <dilatant/physics/strain_rate.h>

namespace dilatant
{
  using namespace dealii;
  using namespace flow_assembly_internal;

  namespace
  {
    /**
     * Reads the shape functions at every quadrature point of the cell just
     * given to fe_values, unless it is a translation of the cell before
     * (mostly so on our meshes): its shape functions are then the same.
     */
    template <int dim>
    void
    read_shape_functions(CellAssembly<dim> &a)
    {
      const bool gradients = a.c.advection;
      if (a.shapes_read && (a.shapes_with_gradients || !gradients) &&
          a.fe_values.get_cell_similarity() == CellSimilarity::translation)
        return;
      const FEValues<dim> &fv         = a.fe_values;
      const auto           read_phase = [&](const FEValuesExtractors::Vector       &phase,
                                  const std::vector<unsigned int>      &dofs,
                                  const unsigned int                    k,
                                  std::vector<Tensor<1, dim>>          &v,
                                  std::vector<SymmetricTensor<2, dim>> &e,
                                  std::vector<double>                  &div,
                                  std::vector<Tensor<2, dim>>          &grad) {
        for (const unsigned int i : dofs)
          {
            v[i]   = fv[phase].value(i, k);
            e[i]   = fv[phase].symmetric_gradient(i, k);
            div[i] = fv[phase].divergence(i, k);
            if (gradients)
              grad[i] = fv[phase].gradient(i, k);
          }
      };
      for (unsigned int k = 0; k < a.n_q; ++k)
        {
          PointShapes<dim> &s = a.shapes[k];
          read_phase(a.solid, a.solid_dofs, k, s.v_s, s.e_s, s.div_s, s.grad_v_s);
          read_phase(a.fluid, a.fluid_dofs, k, s.v_f, s.e_f, s.div_f, s.grad_v_f);
          for (const unsigned int i : a.pressure_dofs)
            {
              s.q[i]      = fv[a.pressure].value(i, k);
              s.grad_q[i] = fv[a.pressure].gradient(i, k);
            }
        }
      a.shapes_read           = true;
      a.shapes_with_gradients = gradients;
    }



    /**
     * Newton term of a strain-rate dependent solid viscosity at point k:
     * fills a_i = S^k : S(v_i) = e^k : e(v_i) - tr e^k div v_i / 3, adds
     * its right-hand side and the cell integral of its pressure slope, and
     * returns the tangent factor of the matrix (0: no Newton term here).
     */
    template <int dim>
    double
    add_newton_right_hand_side(CellAssembly<dim> &a, const unsigned int k, const double JxW)
    {
      const FlowCoefficients<dim> &c = a.c;
      if (!c.viscosity_tangent)
        return 0;
      const SymmetricTensor<2, dim> &e_k            = c.solid_strain_rate[k];
      const double                   tr_k           = trace(e_k);
      const double                   norm           = physics::deviatoric_square(e_k);
      const double                   pressure_slope =
        c.contact ? c.solid_viscosity_pressure_slope[k] : 0.;
      if (!(norm > 0 && (c.solid_viscosity_slope[k] != 0 || pressure_slope != 0)))
        return 0;
      const PointShapes<dim> &s = a.shapes[k];
      for (unsigned int i = 0; i < a.n_dofs; ++i)
        {
          a.newton_projection[i] = e_k * s.e_s[i] - tr_k * s.div_s[i] / 3;
          a.rhs(i) += 2 * c.solid_viscosity_slope[k] * a.newton_projection[i] * JxW;
          a.pressure_weight[i] += 2 * pressure_slope * a.newton_projection[i] * JxW;
        }
      return 2 * c.solid_viscosity_slope[k] / norm;
    }



    /** One phase's shape functions at a point, with its coefficients. */
    template <int dim>
    struct PhaseShapes
    {
      const std::vector<unsigned int>            &dofs;
      const std::vector<Tensor<1, dim>>          &v;
      const std::vector<SymmetricTensor<2, dim>> &e;
      const std::vector<double>                  &div;
      const std::vector<Tensor<2, dim>>          &grad_v;
      const double                                eta, m;
      // The advecting velocity of Picard convection, or none.
      const Tensor<1, dim> *advection;
    };



    /**
     * The stress and resistance of each of the phase's shape functions
     * (CellAssembly::deviatoric_stress, resistance), so that a pair of them
     * costs one contraction each: 2 eta S(v_j):grad v_i = 2 eta (e(v_j) -
     * div v_j I/3) : e(v_i).
     */
    template <int dim>
    void
    weigh_phase_shapes(CellAssembly<dim> &a, const PhaseShapes<dim> &p, const double beta)
    {
      for (const unsigned int j : p.dofs)
        {
          a.deviatoric_stress[j] =
            2 * p.eta * (p.e[j] - (p.div[j] / 3) * unit_symmetric_tensor<dim>());
          a.resistance[j] = (p.m + beta) * p.v[j];
        }
    }



    /**
     * The grains' drag of a suspended cell at point k between its solid
     * shape functions: beta (ṽ_i . ṽ_j + (2 - s)/s (v_i - ṽ_i).(v_j - ṽ_j)),
     * ṽ = v + s (Pi v - v), i.e. beta (2 - s) s |v - Pi v|^2 holding the
     * rest of v to Pi v (doc/model.md, "Weight of suspended grains").
     */
    template <int dim>
    void
    add_suspended_grain_drag(CellAssembly<dim> &a,
                             const unsigned int k,
                             const double       grain_drag,
                             const double       JxW,
                             const bool         block_preconditioner)
    {
      const double                       share = a.c.suspended_share;
      const double                       hold  = (2 - share) / share;
      const std::vector<Tensor<1, dim>> &v     = a.shapes[k].v_s;
      const std::vector<Tensor<1, dim>> &v_p   = a.suspended_v_s[k];
      for (const unsigned int i : a.solid_dofs)
        for (const unsigned int j : a.solid_dofs)
          {
            const double value =
              grain_drag * (v_p[i] * v_p[j] + hold * ((v[i] - v_p[i]) * (v[j] - v_p[j])));
            a.matrix(i, j) += value * JxW;
            if (block_preconditioner)
              a.preconditioner(i, j) += value * JxW;
          }
    }



    /**
     * The terms of the two momentum equations and of the continuity at the
     * quadrature points of the cell (h: its width, for the preconditioner).
     */
    template <int dim>
    void
    add_volume_terms(CellAssembly<dim> &a, const bool block_preconditioner, const double h)
    {
      const FlowCoefficients<dim> &c = a.c;
      read_shape_functions(a);
      for (unsigned int k = 0; k < a.n_q; ++k)
        {
          const PointShapes<dim> &s = a.shapes[k];

          const double phi   = c.solid_fraction[k];
          const double eta_s = c.solid_viscosity[k];
          const double eta_f = c.fluid_viscosity[k];
          const double beta  = c.drag[k];
          const double m_s   = c.solid_mass[k];
          const double m_f   = c.fluid_mass[k];
          const double JxW   = a.fe_values.JxW(k);

          const double tangent = add_newton_right_hand_side(a, k, JxW);

          // Each shape function has one block (solid, fluid, pressure), so
          // only the pairs of blocks the equations couple are computed; a
          // pair of velocity functions holds the same sum as the full
          // expression would, whose other terms vanish exactly.
          // Velocity pairs of one phase: 2 eta S(u):grad v = 2 eta (e(u):e(v)
          // - div u div v / 3), inertia, drag, Picard convection (a.grad) u . v
          // (solid-solid pairs add the Newton term).
          const PhaseShapes<dim> solid{a.solid_dofs, s.v_s, s.e_s, s.div_s, s.grad_v_s,
                                       eta_s, m_s,
                                       c.advection ? &c.solid_advection[k] : nullptr};
          const PhaseShapes<dim> fluid{a.fluid_dofs, s.v_f, s.e_f, s.div_f, s.grad_v_f,
                                       eta_f, m_f,
                                       c.advection ? &c.fluid_advection[k] : nullptr};
          // In a suspended cell the grains' drag acts on the solid velocity
          // as their weight does: on v + s (Pi v - v), so that the face
          // fluxes carry them at their drag-limited speed; the rest of v is
          // held to Pi v by the same drag ("Weight of suspended grains").
          // The masking drag of clear fluid acts on v.
          const double share          = c.suspended_share;
          const bool   suspended_drag = share > 0;
          const double grain_drag     = suspended_drag ? beta - c.masking_drag[k] : 0.;
          weigh_phase_shapes(a, solid, beta - grain_drag);
          weigh_phase_shapes(a, fluid, beta);
          const auto velocity_pair =
            [&](const PhaseShapes<dim> &p, const unsigned int i, const unsigned int j) {
              const double convection =
                p.advection != nullptr ? (p.grad_v[j] * *p.advection) * p.v[i] : 0.;
              return a.deviatoric_stress[j] * p.e[i] + a.resistance[j] * p.v[i] + convection;
            };
          // The drag between the phases (velocity-pressure pairs below:
          // phi grad p . v_s + (1-phi) grad p . v_f and its adjoint, the
          // mixture continuity -q div(phi u_s + (1-phi) u_f) integrated by
          // parts; boundary term: add_continuity_boundary_terms).
          const std::vector<Tensor<1, dim>> &dragged_v_s =
            suspended_drag ? a.suspended_v_s[k] : s.v_s;
          const auto drag_pair = [&](const unsigned int i, const unsigned int j) {
            return -((beta - grain_drag) * s.v_s[i] + grain_drag * dragged_v_s[i]) * s.v_f[j];
          };
          const auto add = [&](const unsigned int i, const unsigned int j, const double value) {
            a.matrix(i, j) += value * JxW;
          };
          // One phase's velocity block. Without convection it is symmetric:
          // each pair is computed once and written both ways round (the
          // Newton term is added to each entry as it is).
          const auto add_velocity_block = [&](const PhaseShapes<dim> &p,
                                              const double            newton_tangent) {
            const std::vector<unsigned int> &dofs = p.dofs;
            const bool symmetric = p.advection == nullptr;
            const auto add_entry = [&](const unsigned int i, const unsigned int j,
                                       const double value) {
              add(i, j, newton_tangent != 0 ? value + newton_tangent *
                                                       a.newton_projection[j] *
                                                       a.newton_projection[i] :
                                              value);
              if (block_preconditioner)
                a.preconditioner(i, j) += value * JxW;
            };
            for (unsigned int r = 0; r < dofs.size(); ++r)
              for (unsigned int t = symmetric ? r : 0; t < dofs.size(); ++t)
                {
                  const double value = velocity_pair(p, dofs[r], dofs[t]);
                  add_entry(dofs[r], dofs[t], value);
                  if (symmetric && t != r)
                    add_entry(dofs[t], dofs[r], value);
                }
          };
          add_velocity_block(solid, tangent);
          add_velocity_block(fluid, 0.);
          if (suspended_drag)
            add_suspended_grain_drag(a, k, grain_drag, JxW, block_preconditioner);
          for (const unsigned int i : a.solid_dofs)
            {
              for (const unsigned int j : a.fluid_dofs)
                {
                  const double drag = drag_pair(i, j);
                  add(i, j, drag);
                  add(j, i, drag);
                  if (block_preconditioner)
                    {
                      a.preconditioner(i, j) += drag * JxW;
                      a.preconditioner(j, i) += drag * JxW;
                    }
                }
              const Tensor<1, dim> &v_i = c.suspended_share > 0 ? a.suspended_v_s[k][i] : s.v_s[i];
              for (const unsigned int j : a.pressure_dofs)
                {
                  const double coupling = s.grad_q[j] * (phi * v_i);
                  add(i, j, coupling);
                  add(j, i, coupling);
                }
            }
          for (const unsigned int i : a.fluid_dofs)
            for (const unsigned int j : a.pressure_dofs)
              {
                const double coupling = s.grad_q[j] * ((1 - phi) * s.v_f[i]);
                add(i, j, coupling);
                add(j, i, coupling);
              }
          if (block_preconditioner)
            {
              // Pressure block of the preconditioner: a mass matrix and a
              // Darcy Laplacian.
              const double darcy = (1 - phi) * (1 - phi) / (beta + (eta_s + eta_f) / (h * h));
              const double mass  = phi * phi / eta_s + (1 - phi) * (1 - phi) / eta_f;
              for (const unsigned int i : a.pressure_dofs)
                for (const unsigned int j : a.pressure_dofs)
                  a.preconditioner(i, j) +=
                    (mass * s.q[j] * s.q[i] + darcy * (s.grad_q[j] * s.grad_q[i])) * JxW;
            }
          for (unsigned int i = 0; i < a.n_dofs; ++i)
            a.rhs(i) += (c.solid_force[k] * s.v_s[i] + c.fluid_force[k] * s.v_f[i] -
                         c.mass_source[k] * s.q[i]) *
                        JxW;
        }
    }



    /**
     * The cell's fluxes of each solid shape function: through its faces
     * (plain and upwind-weighted, and per face) and the integral of its
     * part without face flux, v - Pi v (int_K Pi v = sum_F flux_F (x_F -
     * x_K), F the faces, or the subfaces of a face that meets finer
     * cells). With suspended grains, also the share of the weight that
     * acts on the face fluxes, each (sub)face's with the phi it carries.
     */
    template <int dim, typename Cell>
    void
    compute_solid_fluxes(CellAssembly<dim> &a, const Cell &cell)
    {
      std::fill(a.solid_flux.begin(), a.solid_flux.end(), 0.);
      std::fill(a.compaction_flux.begin(), a.compaction_flux.end(), 0.);
      std::fill(a.non_flux_part.begin(), a.non_flux_part.end(), Tensor<1, dim>());
      for (unsigned int k = 0; k < a.n_q; ++k)
        for (const unsigned int i : a.solid_dofs)
          a.non_flux_part[i] += a.fe_values[a.solid].value(i, k) * a.fe_values.JxW(k);
      for (auto &f : a.face_flux_of)
        std::fill(f.begin(), f.end(), 0.);
      const FlowCoefficients<dim> &c = a.c;
      const auto add_face_part = [&](const FEFaceValuesBase<dim> &values,
                                     const Tensor<1, dim>         &lever,
                                     const double                  upwind_ratio,
                                     const unsigned int            face_no,
                                     const unsigned int            subface_no) {
        const double weight = c.suspended_share > 0 ?
                                c.suspended_share * c.carried_fraction[face_no][subface_no] *
                                  (c.unit_fraction_weight * lever) :
                                0.;
        for (unsigned int k = 0; k < a.face_quadrature.size(); ++k)
          {
            const Tensor<1, dim> &n   = values.normal_vector(k);
            const double          JxW = values.JxW(k);
            for (const unsigned int i : a.solid_dofs)
              {
                const double flux = (values[a.solid].value(i, k) * n) * JxW;
                a.solid_flux[i] += flux;
                a.face_flux_of[face_no][i] += flux;
                a.compaction_flux[i] += upwind_ratio * flux;
                a.non_flux_part[i] -= flux * lever;
                a.rhs(i) += weight * flux;
              }
          }
      };
      for (const unsigned int face_no : cell->face_indices())
        {
          const double upwind_ratio = a.c.contact_faces[face_no].upwind_ratio;
          // A face that meets finer cells: Pi v by subfaces, each with its
          // own lever, so that the finer cells' levers meet it and a
          // linear pressure has no jump across the face.
          if (!cell->at_boundary(face_no) && cell->neighbor(face_no)->has_children())
            for (unsigned int sf = 0; sf < cell->face(face_no)->n_children(); ++sf)
              {
                a.fe_subface_values.reinit(cell, face_no, sf);
                add_face_part(a.fe_subface_values,
                              cell->face(face_no)->child(sf)->center() - cell->center(),
                              upwind_ratio,
                              face_no,
                              sf);
              }
          else
            {
              a.fe_face_values.reinit(cell, face_no);
              add_face_part(a.fe_face_values,
                            cell->face(face_no)->center() - cell->center(),
                            upwind_ratio,
                            face_no,
                            0);
            }
        }
    }



    /** Suspended grains: v + s (Pi v - v) of each solid shape function at
     *  each quadrature point (compute_solid_fluxes first). */
    template <int dim, typename Cell>
    void
    compute_suspended_velocities(CellAssembly<dim> &a, const Cell &cell)
    {
      const double s = a.c.suspended_share;
      for (const unsigned int i : a.solid_dofs)
        {
          const auto flux = [&](const unsigned int f) { return a.face_flux_of[f][i]; };
          for (unsigned int k = 0; k < a.n_q; ++k)
            {
              const Tensor<1, dim> v  = a.fe_values[a.solid].value(i, k);
              const Tensor<1, dim> pi = raviart_thomas_value(cell, flux, a.fe_values.quadrature_point(k));
              a.suspended_v_s[k][i]   = v + s * (pi - v);
            }
        }
    }



    /**
     * The contact pressure of the cell, cell-wise: grad p_c tested with v_s
     * is -int p_c div v_s + int g.(v_s - Pi v_s), with Pi v_s the
     * lowest-order Raviart-Thomas interpolant of v_s (same face fluxes) and
     * g the reconstructed gradient of p_c. The first part sees every jump
     * of p_c; the second acts on the parts of v_s without face flux. Both
     * use p_c at the end of the step; here the start value and the cell's
     * own implicit change (the neighbours': add_neighbour_contact_terms).
     * For a bed at rest both are exact: p_c jumps between cell centres by
     * the weight between them, and g is the weight.
     */
    template <int dim, typename Cell>
    void
    add_own_contact_terms(CellAssembly<dim> &a, const Cell &cell)
    {
      const FlowCoefficients<dim> &c = a.c;
      const double p_start = c.contact_pressure_start;
      const double zeta_K  = c.contact_bulk_viscosity / cell->measure();
      // g at the start of the step, and the weight of the cell's own
      // implicit change in it.
      Tensor<1, dim> g_start, g_own;
      for (const auto &face : c.contact_neighbours)
        {
          const double neighbor_start =
            face.neighbor_in_contact ? face.neighbor_pressure_start : 0.;
          const double own = face.own_pressure_factor;
          g_start += face.gradient_weight * (neighbor_start - own * p_start);
          g_own += own * face.gradient_weight;
        }
      // Only solid shape functions have fluxes and a Newton pressure weight.
      for (const unsigned int i : a.solid_dofs)
        {
          a.rhs(i) += p_start * a.solid_flux[i] - a.non_flux_part[i] * g_start;
          // Newton: the viscosity's dependence on p_s of the iterate (zero
          // unless viscosity_tangent).
          a.rhs(i) += a.pressure_weight[i] * c.solid_pressure_iterate_change;
          const double row = zeta_K * (a.solid_flux[i] + a.non_flux_part[i] * g_own -
                                       a.pressure_weight[i]);
          if (row != 0)
            for (const unsigned int j : a.solid_dofs)
              a.matrix(i, j) += row * a.compaction_flux[j];
        }
    }



    /**
     * The neighbours' implicit change in the cell's reconstructed gradient:
     * a block coupling the cell's solid rows to each neighbour's solid
     * DoFs, written to @p matrix directly.
     */
    template <int dim, typename Cell, typename Matrix>
    void
    add_neighbour_contact_terms(CellAssembly<dim>               &a,
                                const Cell                      &cell,
                                const AffineConstraints<double> &constraints,
                                Matrix                          &matrix)
    {
      const unsigned int n_solid = a.solid_dofs.size();
      cell->get_dof_indices(a.dof_indices);
      for (unsigned int c = 0; c < n_solid; ++c)
        a.solid_rows[c] = a.dof_indices[a.solid_dofs[c]];
      for (const auto &face : a.c.contact_neighbours)
        {
          if (!face.neighbor_in_contact || face.neighbor_bulk_viscosity == 0 ||
              face.gradient_weight.norm() == 0)
            continue;
          const auto neighbor =
            face.subface_no == numbers::invalid_unsigned_int ?
              cell->neighbor(face.face_no) :
              cell->neighbor_child_on_subface(face.face_no, face.subface_no);
          a.fe_neighbor_values.reinit(neighbor);
          std::fill(a.neighbor_flux.begin(), a.neighbor_flux.end(), 0.);
          for (unsigned int k = 0; k < a.n_q; ++k)
            for (unsigned int c = 0; c < n_solid; ++c)
              a.neighbor_flux[c] +=
                a.fe_neighbor_values[a.solid].divergence(a.solid_dofs[c], k) *
                a.fe_neighbor_values.JxW(k);
          const double zeta_L = face.neighbor_bulk_viscosity / neighbor->measure();
          for (unsigned int r = 0; r < n_solid; ++r)
            {
              const double row = -zeta_L * (a.non_flux_part[a.solid_dofs[r]] *
                                            face.gradient_weight);
              for (unsigned int c = 0; c < n_solid; ++c)
                a.neighbor_matrix(r, c) = row * a.neighbor_flux[c];
            }
          neighbor->get_dof_indices(a.neighbor_dof_indices);
          for (unsigned int c = 0; c < n_solid; ++c)
            a.solid_neighbor[c] = a.neighbor_dof_indices[a.solid_dofs[c]];
          constraints.distribute_local_to_global(a.neighbor_matrix,
                                                 a.solid_rows,
                                                 a.solid_neighbor,
                                                 matrix);
        }
    }



    /**
     * Boundary part of the continuity: -q (phi u_s + (1-phi) u_f).n. It
     * vanishes on walls (u.n = 0) and where p is set (q = 0 there), and
     * carries the flux through prescribed-velocity boundaries. (Periodic
     * faces are interior faces: no boundary term.)
     */
    template <int dim, typename Cell>
    void
    add_continuity_boundary_terms(CellAssembly<dim>                &a,
                                  const Cell                       &cell,
                                  const FlowCoefficientModel<dim> &model)
    {
      for (const unsigned int face_no : cell->face_indices())
        if (cell->face(face_no)->at_boundary() && !cell->has_periodic_neighbor(face_no))
          {
            a.fe_face_values.reinit(cell, face_no);
            model.boundary_solid_fraction(cell,
                                          face_no,
                                          a.fe_face_values.get_quadrature_points(),
                                          a.face_phi);
            for (unsigned int k = 0; k < a.face_quadrature.size(); ++k)
              {
                const Tensor<1, dim> &n   = a.fe_face_values.normal_vector(k);
                const double          JxW = a.fe_face_values.JxW(k);
                const double          phi = a.face_phi[k];
                for (unsigned int i = 0; i < a.n_dofs; ++i)
                  {
                    const double q_i = a.fe_face_values[a.pressure].value(i, k);
                    if (q_i == 0)
                      continue;
                    for (unsigned int j = 0; j < a.n_dofs; ++j)
                      a.matrix(i, j) -=
                        q_i *
                        ((phi * a.fe_face_values[a.solid].value(j, k) +
                          (1 - phi) * a.fe_face_values[a.fluid].value(j, k)) *
                         n) *
                        JxW;
                  }
              }
          }
    }
  } // namespace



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

    if (scatter.empty())
      scatter.reinit(dof_handler, constraints, matrix);
    CellAssembly<dim> a(fe, shape_functions_of_block, FlowSystem<dim>::quadrature());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          a.fe_values.reinit(cell);
          model.evaluate(cell, a.fe_values.get_quadrature_points(), a.c);
          a.matrix = 0;
          a.rhs    = 0;
          std::fill(a.pressure_weight.begin(), a.pressure_weight.end(), 0.);
          a.preconditioner = 0;

          if (a.c.contact)
            compute_solid_fluxes(a, cell);
          if (a.c.suspended_share > 0)
            compute_suspended_velocities(a, cell);
          add_volume_terms(a, block_preconditioner, cell->diameter() / std::sqrt(double(dim)));
          if (a.c.contact)
            {
              Assert(contact_pressure_coupling,
                     ExcMessage("use_contact_pressure() was not called"));
              add_own_contact_terms(a, cell);
              add_neighbour_contact_terms(a, cell, constraints, matrix);
            }
          add_continuity_boundary_terms(a, cell, model);

          cell->get_dof_indices(a.dof_indices);
          if (scatter.covers(cell->active_cell_index()))
            {
              scatter.add(cell->active_cell_index(), a.matrix);
              constraints.distribute_local_to_global(a.rhs, a.dof_indices, rhs);
            }
          else
            constraints.distribute_local_to_global(a.matrix, a.rhs, a.dof_indices, matrix, rhs);
          if (block_preconditioner)
            constraints.distribute_local_to_global(a.preconditioner,
                                                   a.dof_indices,
                                                   preconditioner_matrix);
        }
    if (block_preconditioner)
      preconditioner_matrix.compress(VectorOperation::add);
    matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);
  }

  template void
  FlowSystem<2>::assemble(const FlowCoefficientModel<2> &, const bool);
} // namespace dilatant
