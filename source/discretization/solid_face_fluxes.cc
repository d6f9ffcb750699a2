#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/solid_face_fluxes.h>

#include <deal.II/base/quadrature_lib.h>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    /** int u_s . n over the face (or subface) @p values is set to. */
    template <int dim>
    double
    solid_flux(const FEFaceValuesBase<dim>       &values,
               const TrilinosWrappers::MPI::Vector &flow,
               std::vector<Tensor<1, dim>>         &u_s)
    {
      const FEValuesExtractors::Vector solid(0);
      values[solid].get_function_values(flow, u_s);
      double flux = 0;
      for (unsigned int q = 0; q < u_s.size(); ++q)
        flux += (u_s[q] * values.normal_vector(q)) * values.JxW(q);
      return flux;
    }
  } // namespace



  template <int dim>
  void
  cell_solid_face_fluxes(FEFaceValues<dim>                                   &face_values,
                         const typename DoFHandler<dim>::active_cell_iterator &flow_cell,
                         const TrilinosWrappers::MPI::Vector                  &flow,
                         std::vector<double>                                  &fluxes)
  {
    std::vector<Tensor<1, dim>> u_s(face_values.n_quadrature_points);
    fluxes.assign(flow_cell->n_faces(), 0.);
    for (const unsigned int f : flow_cell->face_indices())
      {
        face_values.reinit(flow_cell, f);
        fluxes[f] = solid_flux(face_values, flow, u_s);
      }
  }



  template <int dim>
  SolidFaceFluxes<dim>::SolidFaceFluxes(const DoFHandler<dim>               &cell_dofs,
                                        const DoFHandler<dim>               &flow_dofs,
                                        const TrilinosWrappers::MPI::Vector &flow)
    : values(cell_dofs.get_triangulation().n_active_cells() * faces_per_cell, 0.)
    , sub_values(values.size() * subfaces_per_face, 0.)
    , n_subfaces(values.size(), 0)
  {
    const QGauss<dim - 1> face_quadrature(3);
    const UpdateFlags     flags = update_values | update_normal_vectors | update_JxW_values;
    FEFaceValues<dim>     face_values(flow_dofs.get_fe(), face_quadrature, flags);
    FESubfaceValues<dim>  subface_values(flow_dofs.get_fe(), face_quadrature, flags);
    std::vector<Tensor<1, dim>> u_s(face_quadrature.size());
    std::vector<double>         fluxes;
    for (const auto &cell : cell_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto flow_cell = dof_cell<dim>(cell, flow_dofs);
          cell_solid_face_fluxes(face_values, flow_cell, flow, fluxes);
          const std::size_t first = cell->active_cell_index() * faces_per_cell;
          std::copy(fluxes.begin(), fluxes.end(), values.begin() + first);
          for (const unsigned int f : cell->face_indices())
            {
              // A face that meets finer cells: a flux per subface.
              const unsigned int n = cells_across(cell, f).size();
              if (n < 2)
                continue;
              n_subfaces[first + f] = n;
              for (unsigned int sf = 0; sf < n; ++sf)
                {
                  subface_values.reinit(flow_cell, f, sf);
                  sub_values[(first + f) * subfaces_per_face + sf] =
                    solid_flux(subface_values, flow, u_s);
                }
            }
        }
  }

  template void
  cell_solid_face_fluxes<2>(FEFaceValues<2> &,
                            const DoFHandler<2>::active_cell_iterator &,
                            const TrilinosWrappers::MPI::Vector &,
                            std::vector<double> &);
  template class SolidFaceFluxes<2>;
} // namespace dilatant
