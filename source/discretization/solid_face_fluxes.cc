#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/solid_face_fluxes.h>

#include <deal.II/base/quadrature_lib.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  cell_solid_face_fluxes(FEFaceValues<dim>                                   &face_values,
                         const typename DoFHandler<dim>::active_cell_iterator &flow_cell,
                         const TrilinosWrappers::MPI::Vector                  &flow,
                         std::vector<double>                                  &fluxes)
  {
    const FEValuesExtractors::Vector solid(0);
    std::vector<Tensor<1, dim>>      u_s(face_values.n_quadrature_points);
    fluxes.assign(flow_cell->n_faces(), 0.);
    for (const unsigned int f : flow_cell->face_indices())
      {
        face_values.reinit(flow_cell, f);
        face_values[solid].get_function_values(flow, u_s);
        for (unsigned int q = 0; q < u_s.size(); ++q)
          fluxes[f] += (u_s[q] * face_values.normal_vector(q)) * face_values.JxW(q);
      }
  }



  template <int dim>
  SolidFaceFluxes<dim>::SolidFaceFluxes(const DoFHandler<dim>               &cell_dofs,
                                        const DoFHandler<dim>               &flow_dofs,
                                        const TrilinosWrappers::MPI::Vector &flow)
    : values(cell_dofs.get_triangulation().n_active_cells() * faces_per_cell, 0.)
  {
    FEFaceValues<dim>   face_values(flow_dofs.get_fe(),
                                  QGauss<dim - 1>(3),
                                  update_values | update_normal_vectors | update_JxW_values);
    std::vector<double> fluxes;
    for (const auto &cell : cell_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell_solid_face_fluxes(face_values, dof_cell<dim>(cell, flow_dofs), flow, fluxes);
          std::copy(fluxes.begin(),
                    fluxes.end(),
                    values.begin() + cell->active_cell_index() * faces_per_cell);
        }
  }

  template void
  cell_solid_face_fluxes<2>(FEFaceValues<2> &,
                            const DoFHandler<2>::active_cell_iterator &,
                            const TrilinosWrappers::MPI::Vector &,
                            std::vector<double> &);
  template class SolidFaceFluxes<2>;
} // namespace dilatant
