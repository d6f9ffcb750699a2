#ifndef dilatant_discretization_solid_face_fluxes_h
#define dilatant_discretization_solid_face_fluxes_h

#include <deal.II/base/array_view.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace dilatant
{
  /**
   * int_f u_s . n over face f of @p flow_cell (m^2/s in 2D; n the cell's
   * outward normal), the solid velocity being components 0..dim-1 of the
   * ghosted @p flow. @p face_values: on the flow element, with values,
   * normals and JxW. The one definition of the solid face flux, for the
   * transport and the contact pressure.
   */
  template <int dim>
  void
  cell_solid_face_fluxes(dealii::FEFaceValues<dim>                                   &face_values,
                         const typename dealii::DoFHandler<dim>::active_cell_iterator &flow_cell,
                         const dealii::TrilinosWrappers::MPI::Vector                  &flow,
                         std::vector<double>                                          &fluxes);

  /**
   * The solid face fluxes of every locally owned cell of a solution,
   * computed once and read by the transport of phi, phi_pl and p_ss of a
   * step. The flow and cell-field DoF handlers share the triangulation.
   * Where a face meets finer cells (a hanging face), its flux is also
   * split over its subfaces, one per finer neighbour, so that each
   * neighbour exchanges its own flux: the finer cell's flux through that
   * face is the same integral of the continuous u_s, so the transport
   * stays conservative to round-off.
   */
  template <int dim>
  class SolidFaceFluxes
  {
  public:
    SolidFaceFluxes(const dealii::DoFHandler<dim>               &cell_dofs,
                    const dealii::DoFHandler<dim>               &flow_dofs,
                    const dealii::TrilinosWrappers::MPI::Vector &flow);

    /** The fluxes of the faces of a locally owned active cell. */
    template <typename Iterator>
    dealii::ArrayView<const double>
    of(const Iterator &cell) const
    {
      return {values.data() + cell->active_cell_index() * faces_per_cell, faces_per_cell};
    }

    /** The fluxes through the subfaces of face @p f of a locally owned
     *  active cell, in the order of neighbor_child_on_subface(); empty
     *  unless the face meets finer cells. */
    template <typename Iterator>
    dealii::ArrayView<const double>
    of_subfaces(const Iterator &cell, const unsigned int f) const
    {
      const std::size_t face = cell->active_cell_index() * faces_per_cell + f;
      return {sub_values.data() + face * subfaces_per_face, n_subfaces[face]};
    }

  private:
    static constexpr unsigned int faces_per_cell = 2 * dim;
    static constexpr unsigned int subfaces_per_face =
      dealii::GeometryInfo<dim>::max_children_per_face;
    std::vector<double>        values;
    std::vector<double>        sub_values;
    std::vector<unsigned char> n_subfaces;
  };
} // namespace dilatant

#endif
