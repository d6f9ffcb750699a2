#ifndef dilatant_discretization_raviart_thomas_h
#define dilatant_discretization_raviart_thomas_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

namespace dilatant
{
  /**
   * The lowest-order Raviart-Thomas interpolant Pi v at @p point of a
   * velocity on an axis-parallel rectangular cell, from its outward face
   * fluxes: face_flux(f) = int_f v . n for the faces in deal.II's order
   * (2d and 2d+1 the low and high faces along axis d). Along each axis it
   * is linear between the mean normal speeds of the two faces, so its
   * flux through every face is that of v.
   */
  template <int dim, typename Cell, typename FaceFlux>
  dealii::Tensor<1, dim>
  raviart_thomas_value(const Cell &cell, const FaceFlux &face_flux, const dealii::Point<dim> &point)
  {
    dealii::Tensor<1, dim> value;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const double low   = cell->face(2 * d)->center()[d];
        const double width = cell->face(2 * d + 1)->center()[d] - low;
        const double area  = cell->measure() / width;
        const double xi    = (point[d] - low) / width;
        value[d] = (-face_flux(2 * d) * (1 - xi) + face_flux(2 * d + 1) * xi) / area;
      }
    return value;
  }
} // namespace dilatant

#endif
