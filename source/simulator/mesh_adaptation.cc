#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/simulator/simulator.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/error_estimator.h>

#include <cmath>
#include <iomanip>
#include <limits>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    /** Per cell: the largest jump of phi to a face neighbour (each finer
     *  cell across a face that meets finer cells; across a periodic
     *  boundary too). */
    template <int dim>
    Vector<float>
    packing_surface_indicator(const TransportSystem<dim> &transport)
    {
      const auto   &phi = transport.solid_fraction();
      Vector<float> indicator(transport.get_dof_handler().get_triangulation().n_active_cells());
      for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const double own     = cell_value(phi, cell);
            double       largest = 0;
            for (const unsigned int f : cell->face_indices())
              for (const auto &neighbour : cells_across(cell, f))
                largest = std::max(largest, std::abs(cell_value(phi, neighbour) - own));
            indicator[cell->active_cell_index()] = largest;
          }
      return indicator;
    }

    /** Kelly's estimate of the components of @p mask of a flow solution. */
    template <int dim>
    Vector<float>
    kelly_indicator(const DoFHandler<dim>               &flow_dofs,
                    const TrilinosWrappers::MPI::Vector &ghosted_flow,
                    const ComponentMask                 &mask)
    {
      Vector<float> indicator(flow_dofs.get_triangulation().n_active_cells());
      KellyErrorEstimator<dim>::estimate(flow_dofs,
                                         QGauss<dim - 1>(3),
                                         {},
                                         ghosted_flow,
                                         indicator,
                                         mask,
                                         nullptr,
                                         numbers::invalid_unsigned_int,
                                         flow_dofs.get_triangulation().locally_owned_subdomain());
      return indicator;
    }
  } // namespace



  template <int dim>
  Vector<float>
  Simulator<dim>::refinement_indicators() const
  {
    const DoFHandler<dim>        &flow_dofs = flow_system.get_dof_handler();
    TrilinosWrappers::MPI::Vector ghosted   = flow_system.make_ghosted_vector();
    ghosted                                 = flow_solution;
    const ComponentMask solid_velocity =
      flow_dofs.get_fe().component_mask(FEValuesExtractors::Vector(0));
    const ComponentMask pore_pressure =
      flow_dofs.get_fe().component_mask(FEValuesExtractors::Scalar(2 * dim));

    Vector<float> merged(triangulation.n_active_cells());
    for (unsigned int k = 0; k < mesh_refinement.criteria.size(); ++k)
      {
        const std::string &criterion = mesh_refinement.criteria[k];
        Vector<float>      indicator =
          criterion == "packing surface" ? packing_surface_indicator(transport_system) :
          criterion == "solid velocity"  ? kelly_indicator(flow_dofs, ghosted, solid_velocity) :
                                           kelly_indicator(flow_dofs, ghosted, pore_pressure);
        // Normalised by the largest value over all ranks (ASPECT's merge).
        const double largest = Utilities::MPI::max(double(indicator.linfty_norm()), comm);
        if (largest > 0)
          indicator *= mesh_refinement.criteria_weights[k] / largest;
        for (unsigned int i = 0; i < merged.size(); ++i)
          merged[i] = mesh_refinement.merge_by_maximum ? std::max(merged[i], indicator[i]) :
                                                         merged[i] + indicator[i];
      }
    return merged;
  }



  template <int dim>
  bool
  Simulator<dim>::flag_cells_for_adaptation()
  {
    const Vector<float> indicators = refinement_indicators();
    parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
      triangulation,
      indicators,
      mesh_refinement.refinement_fraction,
      mesh_refinement.coarsening_fraction,
      mesh_refinement.maximum_cells > 0 ? types::global_cell_index(mesh_refinement.maximum_cells) :
                                          std::numeric_limits<types::global_cell_index>::max());
    // Where the refined share of the cells reaches into cells without any
    // indicator (clear fluid around a small column), the threshold is 0 and
    // deal.II flags every cell at it: nothing there to resolve.
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && indicators[cell->active_cell_index()] <= 0)
        cell->clear_refine_flag();
    // The buffer: the face neighbours of cells to be refined are refined
    // too, layer by layer; the flags go through a ghosted cell field so
    // that a neighbour on another rank sees them.
    for (unsigned int layer = 0; layer < mesh_refinement.buffer_layers; ++layer)
      {
        const auto &cell_dofs = transport_system.get_dof_handler();
        TrilinosWrappers::MPI::Vector flagged(cell_dofs.locally_owned_dofs(), comm);
        for (const auto &cell : cell_dofs.active_cell_iterators())
          if (cell->is_locally_owned() && cell->refine_flag_set())
            flagged[cell_dof(cell)] = 1;
        flagged.compress(VectorOperation::insert);
        TrilinosWrappers::MPI::Vector seen = transport_system.make_field(0);
        seen                               = flagged;
        for (const auto &cell : cell_dofs.active_cell_iterators())
          if (cell->is_locally_owned() && !cell->refine_flag_set())
            for (const unsigned int f : cell->face_indices())
              for (const auto &neighbour : cells_across(cell, f))
                if (cell_value(seen, neighbour) > 0)
                  {
                    cell->clear_coarsen_flag();
                    cell->set_refine_flag();
                  }
      }
    // Levels between the minimum-level function and the maximum level.
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const unsigned int level   = cell->level();
          const unsigned int minimum = mesh_refinement.minimum_level(cell->center());
          if (level >= mesh_refinement.maximum_level)
            cell->clear_refine_flag();
          if (level <= minimum)
            cell->clear_coarsen_flag();
          if (level < minimum)
            cell->set_refine_flag();
        }

    triangulation.prepare_coarsening_and_refinement();
    bool changes = false;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && (cell->refine_flag_set() || cell->coarsen_flag_set()))
        changes = true;
    return Utilities::MPI::logical_or(changes, comm);
  }



  template <int dim>
  bool
  Simulator<dim>::adapt_mesh(const double time)
  {
    TimerOutput::Scope scope(timer, "mesh adaptation");
    const double       volume_before = transport_system.solid_volume();
    const unsigned int cells_before  = triangulation.n_global_active_cells();
    if (!flag_cells_for_adaptation())
      {
        // The same mesh: the solutions, the factorisation and BDF stay.
        adaptation_volume_change = 0;
        log << "      mesh adaptation: no cell to refine or coarsen, " << cells_before
            << " cells kept" << std::endl;
        return false;
      }

    // The flow solutions (ghosted, as SolutionTransfer reads them) and the
    // cell fields that exist in this scene.
    TrilinosWrappers::MPI::Vector solution = flow_system.make_ghosted_vector();
    solution                                = flow_solution;
    parallel::distributed::SolutionTransfer<dim, TrilinosWrappers::MPI::Vector> flow_transfer(
      flow_system.get_dof_handler());
    flow_transfer.prepare_for_coarsening_and_refinement({&solution, &flow_old, &flow_older});
    std::vector<TrilinosWrappers::MPI::Vector *> cell_fields;
    for (auto *field : {&granular.phi_pl, &granular.plastic_rate, &granular.p_ss})
      if (field->size() != 0)
        cell_fields.push_back(field);
    for (const auto &postprocessor : postprocessors)
      for (auto *field : postprocessor->kept_cell_fields())
        cell_fields.push_back(field);
    transport_system.prepare_for_mesh_change(
      std::vector<const TrilinosWrappers::MPI::Vector *>(cell_fields.begin(), cell_fields.end()));

    triangulation.execute_coarsening_and_refinement();

    flow_system.setup_dofs(
      [this, time](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
        boundary_conditions.make_flow_constraints(dofs, c, time);
      },
      !boundary_conditions.pressure_is_prescribed());
    std::vector<TrilinosWrappers::MPI::Vector> owned(3, flow_system.make_owned_vector());
    std::vector<TrilinosWrappers::MPI::Vector *> targets{&owned[0], &owned[1], &owned[2]};
    flow_transfer.interpolate(targets);
    // Values at new hanging nodes follow their constraints.
    for (auto &v : owned)
      flow_system.get_constraints().distribute(v);
    flow_solution = owned[0];
    flow_old      = flow_system.make_ghosted_vector();
    flow_old      = owned[1];
    flow_older    = flow_system.make_ghosted_vector();
    flow_older    = owned[2];
    flow_solver.clear();

    transport_system.finish_mesh_change(cell_fields);
    smallest_cell = GridTools::minimal_cell_diameter(triangulation) / std::sqrt(double(dim));

    adaptation_volume_change = (transport_system.solid_volume() - volume_before) / volume_before;
    log << "      mesh adapted: " << cells_before << " -> "
        << triangulation.n_global_active_cells() << " cells, smallest "
        << smallest_cell << " m; solid volume changed by " << std::scientific
        << std::setprecision(2) << adaptation_volume_change << " (relative)"
        << std::defaultfloat << std::setprecision(6) << std::endl;
    return true;
  }

  template class Simulator<2>;
} // namespace dilatant
