// The per-cell working data of FlowSystem::assemble (flow_assembly.cc):
// the shape functions at the quadrature points, the FE evaluators, the
// coefficients and the local matrices. Included by flow_assembly.cc only.
#ifndef DILATANT_SOURCE_DISCRETIZATION_FLOW_CELL_ASSEMBLY_H
#define DILATANT_SOURCE_DISCRETIZATION_FLOW_CELL_ASSEMBLY_H

#include <dilatant/discretization/flow_system.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

namespace dilatant
{
  namespace flow_assembly_internal
  {
    using namespace dealii;

    /**
     * The shape functions of the flow at one quadrature point; each belongs
     * to one block, and the entries of the other blocks' functions stay the
     * zeros they were made with.
     */
    template <int dim>
    struct PointShapes
    {
      explicit PointShapes(const unsigned int n_dofs)
        : v_s(n_dofs)
        , v_f(n_dofs)
        , e_s(n_dofs)
        , e_f(n_dofs)
        , div_s(n_dofs)
        , div_f(n_dofs)
        , q(n_dofs)
        , grad_q(n_dofs)
        , grad_v_s(n_dofs)
        , grad_v_f(n_dofs)
      {}

      std::vector<Tensor<1, dim>>          v_s, v_f;
      std::vector<SymmetricTensor<2, dim>> e_s, e_f;
      std::vector<double>                  div_s, div_f, q;
      std::vector<Tensor<1, dim>>          grad_q;
      std::vector<Tensor<2, dim>>          grad_v_s, grad_v_f;
    };



    /**
     * What the assembly of one cell works with: the FE evaluators, the
     * coefficients, the shape functions at one quadrature point, the
     * contact pressure's per-cell integrals, and the local matrices.
     */
    template <int dim>
    struct CellAssembly
    {
      CellAssembly(const FiniteElement<dim>                       &fe,
                   const std::array<std::vector<unsigned int>, 3> &shape_functions_of_block,
                   const Quadrature<dim>                          &quadrature)
        : n_q(quadrature.size())
        , n_dofs(fe.n_dofs_per_cell())
        , solid_dofs(shape_functions_of_block[FlowSystem<dim>::solid_velocity])
        , fluid_dofs(shape_functions_of_block[FlowSystem<dim>::fluid_velocity])
        , pressure_dofs(shape_functions_of_block[FlowSystem<dim>::pore_pressure])
        , face_quadrature(3)
        , fe_values(fe,
                    quadrature,
                    update_values | update_gradients | update_quadrature_points |
                      update_JxW_values)
        , fe_face_values(fe,
                         face_quadrature,
                         update_values | update_normal_vectors |
                           update_quadrature_points | update_JxW_values)
        , fe_subface_values(fe,
                            face_quadrature,
                            update_values | update_normal_vectors | update_JxW_values)
        , fe_neighbor_values(fe, quadrature, update_gradients | update_JxW_values)
        , face_phi(face_quadrature.size())
        , matrix(n_dofs, n_dofs)
        , preconditioner(n_dofs, n_dofs)
        , neighbor_matrix(solid_dofs.size(), solid_dofs.size())
        , rhs(n_dofs)
        , dof_indices(n_dofs)
        , neighbor_dof_indices(n_dofs)
        , solid_rows(neighbor_matrix.m())
        , solid_neighbor(neighbor_matrix.m())
        , shapes(n_q, PointShapes<dim>(n_dofs))
        , deviatoric_stress(n_dofs)
        , resistance(n_dofs)
        , newton_projection(n_dofs)
        , pressure_weight(n_dofs)
        , solid_flux(n_dofs)
        , compaction_flux(n_dofs)
        , neighbor_flux(solid_dofs.size())
        , non_flux_part(n_dofs)
        , face_flux_of(GeometryInfo<dim>::faces_per_cell, std::vector<double>(n_dofs))
        , suspended_v_s(n_q, std::vector<Tensor<1, dim>>(n_dofs))
      {
        c.resize(n_q);
      }

      const unsigned int n_q, n_dofs;
      // The local shape functions of each block.
      const std::vector<unsigned int> &solid_dofs, &fluid_dofs, &pressure_dofs;
      const QGauss<dim - 1> face_quadrature;
      FEValues<dim>         fe_values;
      FEFaceValues<dim>     fe_face_values;
      FESubfaceValues<dim>  fe_subface_values;
      FEValues<dim>         fe_neighbor_values;
      std::vector<double>   face_phi;
      FlowCoefficients<dim> c;

      FullMatrix<double>                   matrix, preconditioner, neighbor_matrix;
      Vector<double>                       rhs;
      std::vector<types::global_dof_index> dof_indices, neighbor_dof_indices;
      // The solid entries of the two: rows and columns of neighbor_matrix.
      std::vector<types::global_dof_index> solid_rows, solid_neighbor;

      // The shape functions at each quadrature point, and whether they
      // hold the velocity gradients too (for convection).
      std::vector<PointShapes<dim>> shapes;
      bool                          shapes_read = false, shapes_with_gradients = false;
      // Of each velocity shape function v_j of either phase, with that
      // phase's coefficients: the viscous stress 2 eta dev e(v_j) and the
      // inertia and drag (m + beta) v_j.
      std::vector<SymmetricTensor<2, dim>> deviatoric_stress;
      std::vector<Tensor<1, dim>>          resistance;
      // Newton: S^k : S(v_i) at the point, and int 2 (d eta_s/d p_s)
      // S^k : S(v_i) over the cell.
      std::vector<double> newton_projection, pressure_weight;
      // For the contact pressure: the outward flux of each solid shape
      // function (= the integral of its divergence); the same with each
      // face's flux weighted by its upwind ratio (the cell's change of phi
      // in the transport step, up to -dt phi_K / |K|); the flux on a
      // neighbour; the integral of the part without face flux, v - Pi v.
      std::vector<double>         solid_flux, compaction_flux, neighbor_flux;
      std::vector<Tensor<1, dim>> non_flux_part;
      // Suspended grains: each solid shape function's flux through each
      // face, and v + s (Pi v - v) at the quadrature points, on which the
      // solid's phi grad p and the grains' drag act.
      std::vector<std::vector<double>>         face_flux_of;
      std::vector<std::vector<Tensor<1, dim>>> suspended_v_s;

      const FEValuesExtractors::Vector solid{0}, fluid{dim};
      const FEValuesExtractors::Scalar pressure{2 * dim};
    };
  } // namespace flow_assembly_internal
} // namespace dilatant

#endif
