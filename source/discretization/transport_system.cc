#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/packing_surface.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/physics/granular_rheology.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>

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
  TransportSystem<dim>::set_solid_fraction(
    const std::function<double(const BoundingBox<dim> &)> &cell_mean)
  {
    TrilinosWrappers::MPI::Vector owned(dof_handler.locally_owned_dofs(),
                                        dof_handler.get_communicator());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        owned[cell_dof(cell)] = cell_mean(cell->bounding_box());
    owned.compress(VectorOperation::insert);
    phi = owned;
  }



  template <int dim>
  double
  TransportSystem<dim>::solid_volume() const
  {
    double local = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        local += cell_value(phi, cell) * cell->measure();
    return Utilities::MPI::sum(local, dof_handler.get_communicator());
  }



  namespace
  {
    /**
     * Calls @p visit(face_no, neighbour, flux) for each part of the
     * cell's boundary that one neighbour shares: a face, or a subface
     * where finer cells lie across it; the neighbour is across a periodic
     * boundary too, invalid on the domain boundary.
     */
    template <int dim, typename Iterator, typename Visit>
    void
    for_each_face_part(const Iterator                  &cell,
                       const SolidFaceFluxes<dim>      &solid_fluxes,
                       const ArrayView<const double>   &fluxes,
                       const Visit                     &visit)
    {
      for (const unsigned int f : cell->face_indices())
        {
          const ArrayView<const double> subfaces = solid_fluxes.of_subfaces(cell, f);
          if (subfaces.size() == 0)
            visit(f, cell_across(cell, f), fluxes[f]);
          else
            for (unsigned int sf = 0; sf < subfaces.size(); ++sf)
              visit(f, cell->neighbor_child_on_subface(f, sf), subfaces[sf]);
        }
    }



    /** Calls @p f(cell, fluxes) for every locally owned cell of @p dofs. */
    template <int dim, typename F>
    void
    for_each_cell_fluxes(const DoFHandler<dim>        &dofs,
                         const SolidFaceFluxes<dim>   &solid_fluxes,
                         const F                      &f)
    {
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          f(cell, solid_fluxes.of(cell));
    }
  } // namespace



  template <int dim>
  double
  TransportSystem<dim>::stable_step_size(
    const DoFHandler<dim>               &flow_dofs,
    const TrilinosWrappers::MPI::Vector &flow_solution) const
  {
    // Largest outflow rate per cell volume.
    const SolidFaceFluxes<dim> solid_fluxes(dof_handler, flow_dofs, flow_solution);
    double                     worst = 0;
    for_each_cell_fluxes(dof_handler, solid_fluxes,
                         [&](const auto &cell, const ArrayView<const double> &fluxes) {
                           double outflow = 0;
                           for_each_face_part(cell, solid_fluxes, fluxes,
                                              [&](unsigned int, const auto &, const double flux) {
                                                outflow += std::max(flux, 0.);
                                              });
                           worst = std::max(worst, outflow / cell->measure());
                         });
    worst = Utilities::MPI::max(worst, dof_handler.get_communicator());
    return worst > 0 ? 1 / worst : std::numeric_limits<double>::infinity();
  }



  template <int dim>
  void
  TransportSystem<dim>::set_sharp_surface(const Tensor<1, dim> &down,
                                          const double          onset_fill)
  {
    sharp_surface     = true;
    unit_down         = down / down.norm();
    surface_onset_fill = onset_fill;
  }



  template <int dim>
  std::pair<TrilinosWrappers::MPI::Vector, TrilinosWrappers::MPI::Vector>
  TransportSystem<dim>::surface_outflow_shares() const
  {
    TrilinosWrappers::MPI::Vector owned(dof_handler.locally_owned_dofs(),
                                        dof_handler.get_communicator());
    TrilinosWrappers::MPI::Vector owned_faces(owned);
    const auto value = [&](const auto &cell) { return std::max(cell_value(phi, cell), 0.); };
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          // A cell that is no surface (or whose packing or beyond lies
          // past a wall, the domain boundary or a refinement interface)
          // lets all of its phi out.
          const SurfaceFaces faces = surface_faces(cell, unit_down, value);
          const double       phi_K = value(cell);
          const auto         i     = cell_dof(cell);
          owned_faces[i]           = faces.surface;
          owned[i] =
            faces.surface < 0 ?
              1. :
              surface_outflow_share(phi_K,
                                    physics::packed_solid_fraction(phi_K,
                                                                   faces.packing_value,
                                                                   faces.beyond_value),
                                    faces.beyond_value,
                                    surface_onset_fill);
        }
    owned.compress(VectorOperation::insert);
    owned_faces.compress(VectorOperation::insert);
    std::pair<TrilinosWrappers::MPI::Vector, TrilinosWrappers::MPI::Vector> ghosted{
      make_field(1.), make_field(-1.)};
    ghosted.first  = owned;
    ghosted.second = owned_faces;
    return ghosted;
  }



  template <int dim>
  TransportReport
  TransportSystem<dim>::advance(const DoFHandler<dim>               &flow_dofs,
                                const TrilinosWrappers::MPI::Vector &flow_solution,
                                const double                         dt,
                                const double                         max_solid_fraction)
  {
    return advance(SolidFaceFluxes<dim>(dof_handler, flow_dofs, flow_solution),
                   dt,
                   max_solid_fraction);
  }



  template <int dim>
  TransportReport
  TransportSystem<dim>::advance(const SolidFaceFluxes<dim> &solid_fluxes,
                                const double                dt,
                                const double                max_solid_fraction)
  {
    TransportReport report;
    const MPI_Comm  comm = dof_handler.get_communicator();
    TrilinosWrappers::MPI::Vector next(dof_handler.locally_owned_dofs(), comm);
    const auto [outflow_share, surface_face] =
      sharp_surface ? surface_outflow_shares() :
                      std::pair<TrilinosWrappers::MPI::Vector, TrilinosWrappers::MPI::Vector>();

    for_each_cell_fluxes(
      dof_handler, solid_fluxes,
      [&](const auto &cell, const ArrayView<const double> &fluxes) {
        const auto   i      = cell_dof(cell);
        const double own    = phi[i];
        double       change = 0, outflow = 0;
        // With the sharp surface, what crosses a cell's surface face is
        // the share of the upwind phi that it lets out through it (face
        // 2a+1 of a cell meets face 2a of its neighbour along axis a).
        const int surface = sharp_surface ? int(surface_face[i]) : -1;
        for_each_face_part(
          cell, solid_fluxes, fluxes,
          [&](const unsigned int face_no, const auto &neighbor, const double flux) {
            if (flux >= 0)
              {
                outflow += flux;
                change += flux * own * (int(face_no) == surface ? outflow_share[i] : 1.);
              }
            else if (neighbor.state() == IteratorState::valid)
              {
                // Inflow from the neighbour (across a periodic boundary
                // too); through the domain boundary clear fluid (phi = 0)
                // enters.
                const auto j = cell_dof(neighbor);
                const bool theirs =
                  sharp_surface && int(surface_face[j]) == int(face_no ^ 1u);
                change += flux * phi[j] * (theirs ? outflow_share[j] : 1.);
              }
          });
        const double volume   = cell->measure();
        next[i]               = own - dt * change / volume;
        report.courant_number = std::max(report.courant_number, dt * outflow / volume);
      });
    next.compress(VectorOperation::insert);

    // Bounds: count and set back what leaves [0, phi_max).
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto   i       = cell_dof(cell);
          const double value   = next[i];
          const double bounded = std::min(std::max(value, 0.), max_solid_fraction);
          if (bounded != value)
            {
              ++report.limited_cells;
              report.limiter_volume += (bounded - value) * cell->measure();
              next[i] = bounded;
            }
          report.max_change = std::max(report.max_change, std::abs(bounded - phi[i]));
        }
    next.compress(VectorOperation::insert);
    report.courant_number = Utilities::MPI::max(report.courant_number, comm);
    report.limited_cells  = Utilities::MPI::sum(report.limited_cells, comm);
    report.limiter_volume = Utilities::MPI::sum(report.limiter_volume, comm);
    report.max_change     = Utilities::MPI::max(report.max_change, comm);
    phi                   = next;
    return report;
  }

  template <int dim>
  void
  TransportSystem<dim>::advect(const SolidFaceFluxes<dim>    &solid_fluxes,
                               const double                   dt,
                               TrilinosWrappers::MPI::Vector &q) const
  {
    TrilinosWrappers::MPI::Vector next(dof_handler.locally_owned_dofs(),
                                       dof_handler.get_communicator());
    for_each_cell_fluxes(
      dof_handler, solid_fluxes,
      [&](const auto &cell, const ArrayView<const double> &fluxes) {
        const double own    = cell_value(q, cell);
        double       change = 0;
        for_each_face_part(cell, solid_fluxes, fluxes,
                           [&](unsigned int, const auto &neighbor, const double flux) {
                             if (flux < 0 && neighbor.state() == IteratorState::valid)
                               change += flux * (cell_value(q, neighbor) - own);
                           });
        next[cell_dof(cell)] = own - dt * change / cell->measure();
      });
    next.compress(VectorOperation::insert);
    q = next;
  }



  template <int dim>
  void
  TransportSystem<dim>::prepare_for_mesh_change(
    const std::vector<const TrilinosWrappers::MPI::Vector *> &others)
  {
    std::vector<const TrilinosWrappers::MPI::Vector *> fields{&phi};
    fields.insert(fields.end(), others.begin(), others.end());
    transfer = std::make_unique<
      parallel::distributed::SolutionTransfer<dim, TrilinosWrappers::MPI::Vector>>(dof_handler);
    transfer->prepare_for_coarsening_and_refinement(fields);
  }



  template <int dim>
  void
  TransportSystem<dim>::finish_mesh_change(const std::vector<TrilinosWrappers::MPI::Vector *> &others)
  {
    Assert(transfer, ExcMessage("prepare_for_mesh_change() was not called"));
    setup_dofs();
    // SolutionTransfer writes vectors without ghosts.
    std::vector<TrilinosWrappers::MPI::Vector>   owned(1 + others.size());
    std::vector<TrilinosWrappers::MPI::Vector *> targets;
    for (auto &v : owned)
      {
        v.reinit(dof_handler.locally_owned_dofs(), dof_handler.get_communicator());
        targets.push_back(&v);
      }
    transfer->interpolate(targets);
    transfer.reset();
    phi = owned[0];
    for (unsigned int k = 0; k < others.size(); ++k)
      {
        others[k]->reinit(phi);
        *others[k] = owned[k + 1];
      }
  }



  template <int dim>
  TrilinosWrappers::MPI::Vector
  TransportSystem<dim>::make_field(const double value) const
  {
    TrilinosWrappers::MPI::Vector owned(dof_handler.locally_owned_dofs(),
                                        dof_handler.get_communicator());
    owned = value;
    TrilinosWrappers::MPI::Vector field(phi);
    field = owned;
    return field;
  }

  template class TransportSystem<2>;
} // namespace dilatant
