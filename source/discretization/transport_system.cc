#include <dilatant/discretization/transport_system.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

#include <limits>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  TransportSystem<dim>::TransportSystem(
    const parallel::distributed::Triangulation<dim> &triangulation)
    : fe(0)
    , dof_handler(triangulation)
  {}



  template <int dim>
  void
  TransportSystem<dim>::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    phi.reinit(dof_handler.locally_owned_dofs(),
               relevant,
               dof_handler.get_communicator());
  }



  template <int dim>
  void
  TransportSystem<dim>::interpolate_solid_fraction(
    const Function<dim> &solid_fraction)
  {
    TrilinosWrappers::MPI::Vector owned(dof_handler.locally_owned_dofs(),
                                        dof_handler.get_communicator());
    VectorTools::interpolate(dof_handler, solid_fraction, owned);
    phi = owned;
  }



  template <int dim>
  double
  TransportSystem<dim>::solid_volume() const
  {
    double                               local = 0;
    std::vector<types::global_dof_index> index(1);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(index);
          local += phi[index[0]] * cell->measure();
        }
    return Utilities::MPI::sum(local, dof_handler.get_communicator());
  }



  namespace
  {
    /**
     * Calls @p f(cell, face_no, flux) for every face of every locally owned
     * cell, flux = int_f u_s . n (m^2/s in 2D) with n the cell's outward
     * normal. The flow and phi DoF handlers share the triangulation.
     */
    template <int dim, typename F>
    void
    for_each_face_flux(const DoFHandler<dim>               &phi_dofs,
                       const DoFHandler<dim>               &flow_dofs,
                       const TrilinosWrappers::MPI::Vector &flow_solution,
                       const F                             &f)
    {
      const QGauss<dim - 1> quadrature(3);
      FEFaceValues<dim>     face_values(flow_dofs.get_fe(),
                                    quadrature,
                                    update_values | update_normal_vectors |
                                      update_JxW_values);
      std::vector<Tensor<1, dim>>      u_s(quadrature.size());
      const FEValuesExtractors::Vector solid(0);
      for (const auto &cell : phi_dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const typename DoFHandler<dim>::active_cell_iterator flow_cell(
              &cell->get_triangulation(), cell->level(), cell->index(), &flow_dofs);
            for (const unsigned int face_no : cell->face_indices())
              {
                face_values.reinit(flow_cell, face_no);
                face_values[solid].get_function_values(flow_solution, u_s);
                double flux = 0;
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  flux += (u_s[q] * face_values.normal_vector(q)) * face_values.JxW(q);
                f(cell, face_no, flux);
              }
          }
    }
  } // namespace



  template <int dim>
  double
  TransportSystem<dim>::stable_step_size(
    const DoFHandler<dim>               &flow_dofs,
    const TrilinosWrappers::MPI::Vector &flow_solution) const
  {
    // Outflow rate per cell volume, accumulated face by face.
    double                                         worst = 0;
    typename DoFHandler<dim>::active_cell_iterator current;
    bool                                           have_current = false;
    double                                         outflow      = 0;
    const auto finish = [&]() {
      if (have_current)
        worst = std::max(worst, outflow / current->measure());
    };
    for_each_face_flux(dof_handler, flow_dofs, flow_solution,
                       [&](const auto &cell, const unsigned int, const double flux) {
                         if (!have_current || cell != current)
                           {
                             finish();
                             current      = cell;
                             have_current = true;
                             outflow      = 0;
                           }
                         outflow += std::max(flux, 0.);
                       });
    finish();
    worst = Utilities::MPI::max(worst, dof_handler.get_communicator());
    return worst > 0 ? 1 / worst : std::numeric_limits<double>::infinity();
  }



  template <int dim>
  TransportReport
  TransportSystem<dim>::advance(const DoFHandler<dim>               &flow_dofs,
                                const TrilinosWrappers::MPI::Vector &flow_solution,
                                const double                         dt,
                                const double                         max_solid_fraction)
  {
    TransportReport report;
    const MPI_Comm  comm = dof_handler.get_communicator();
    TrilinosWrappers::MPI::Vector next(dof_handler.locally_owned_dofs(), comm);
    std::vector<types::global_dof_index> index(1), neighbor_index(1);

    // Net outflow of phi per cell, and the outflow rate for the Courant number.
    typename DoFHandler<dim>::active_cell_iterator current;
    bool   have_current = false;
    double change = 0, outflow = 0;
    const auto finish = [&]() {
      if (!have_current)
        return;
      const double volume = current->measure();
      current->get_dof_indices(index);
      next[index[0]]        = phi[index[0]] - dt * change / volume;
      report.courant_number = std::max(report.courant_number, dt * outflow / volume);
    };
    for_each_face_flux(
      dof_handler, flow_dofs, flow_solution,
      [&](const auto &cell, const unsigned int face_no, const double flux) {
        if (!have_current || cell != current)
          {
            finish();
            current      = cell;
            have_current = true;
            change = outflow = 0;
          }
        cell->get_dof_indices(index);
        double upwind = phi[index[0]];
        if (flux < 0)
          {
            // Inflow: from the neighbour, or clear fluid from outside.
            upwind = 0;
            if (!cell->at_boundary(face_no))
              {
                AssertThrow(!cell->neighbor(face_no)->has_children(),
                            ExcMessage("Transport on adaptive meshes is not "
                                       "implemented yet."));
                cell->neighbor(face_no)->get_dof_indices(neighbor_index);
                upwind = phi[neighbor_index[0]];
              }
          }
        else
          outflow += flux;
        change += flux * upwind;
      });
    finish();
    next.compress(VectorOperation::insert);

    // Bounds: count and set back what leaves [0, phi_max).
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(index);
          const double value   = next[index[0]];
          const double bounded = std::min(std::max(value, 0.), max_solid_fraction);
          if (bounded != value)
            {
              ++report.limited_cells;
              report.limiter_volume += (bounded - value) * cell->measure();
              next[index[0]] = bounded;
            }
        }
    next.compress(VectorOperation::insert);
    report.courant_number = Utilities::MPI::max(report.courant_number, comm);
    report.limited_cells  = Utilities::MPI::sum(report.limited_cells, comm);
    report.limiter_volume = Utilities::MPI::sum(report.limiter_volume, comm);
    phi                   = next;
    return report;
  }

  template class TransportSystem<2>;
} // namespace dilatant
