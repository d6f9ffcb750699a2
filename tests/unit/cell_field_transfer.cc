// Cell fields through refinement and coarsening
// (TransportSystem::prepare_for_mesh_change, finish_mesh_change): phi and
// a second field on 8 x 8 cells of the unit square are carried through a
// refinement of the left half, then through coarsening it back while the
// upper right quarter is refined. Each field keeps its integral to
// round-off and its bounds; a refined cell's children hold its value, and
// a coarsened cell the mean of its children. Run on 1 and 2 ranks: the
// output holds global quantities only and is the same on both.

#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/transport_system.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace dilatant;

namespace
{
  /** Integral, minimum and maximum of a cell field over the mesh. */
  std::array<double, 3>
  integral_and_bounds(const TransportSystem<2> &transport, const TrilinosWrappers::MPI::Vector &q)
  {
    double integral = 0, low = 1e300, high = -1e300;
    for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double v = cell_value(q, cell);
          integral += v * cell->measure();
          low  = std::min(low, v);
          high = std::max(high, v);
        }
    const MPI_Comm comm = MPI_COMM_WORLD;
    return {{Utilities::MPI::sum(integral, comm),
             Utilities::MPI::min(low, comm),
             Utilities::MPI::max(high, comm)}};
  }

  /** Whether every locally owned cell of a refined region holds the value
   *  @p expected (x, y) of its parent cell's centre, to round-off. */
  bool
  holds_parent_values(const TransportSystem<2>                       &transport,
                      const std::function<bool(const Point<2> &)>    &refined,
                      const std::function<double(const Point<2> &)> &parent_value)
  {
    bool ok = true;
    for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned() && refined(cell->center()))
        ok = ok && std::abs(cell_value(transport.solid_fraction(), cell) -
                            parent_value(cell->parent()->center())) < 1e-14;
    return Utilities::MPI::min(ok ? 1 : 0, MPI_COMM_WORLD) == 1;
  }

  /** Both fields sampled at the cell centres of the current mesh. */
  void
  sample(TransportSystem<2>                             &transport,
         TrilinosWrappers::MPI::Vector                  &second,
         const std::function<double(const Point<2> &)> &phi_at,
         const std::function<double(const Point<2> &)> &second_at)
  {
    transport.set_solid_fraction([&](const BoundingBox<2> &cell) { return phi_at(cell.center()); });
    second = transport.make_field(0);
    TrilinosWrappers::MPI::Vector owned(transport.get_dof_handler().locally_owned_dofs(),
                                        MPI_COMM_WORLD);
    for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        owned[cell_dof(cell)] = second_at(cell->center());
    owned.compress(VectorOperation::insert);
    second = owned;
  }

  /** The mean of @p f over the centres of the four children of a cell of
   *  width @p h centred at @p x. */
  double
  mean_of_children(const std::function<double(const Point<2> &)> &f, const Point<2> &x, const double h)
  {
    double sum = 0;
    for (const double dx : {-h / 4, h / 4})
      for (const double dy : {-h / 4, h / 4})
        sum += f(x + Point<2>(dx, dy));
    return sum / 4;
  }

  void
  report(const char                         *what,
         const TransportSystem<2>           &transport,
         const TrilinosWrappers::MPI::Vector &second,
         const std::array<double, 3>        &phi_before,
         const std::array<double, 3>        &second_before)
  {
    const auto phi_after    = integral_and_bounds(transport, transport.solid_fraction());
    const auto second_after = integral_and_bounds(transport, second);
    const auto line         = [](const char                  *name,
                         const std::array<double, 3> &before,
                         const std::array<double, 3> &after) {
      std::cout << "  " << name << ": integral " << after[0] << ", relative change "
                << (std::abs(after[0] / before[0] - 1) < 1e-14 ? "below" : "above")
                << " 1e-14; range [" << after[1] << ", " << after[2] << "] within ["
                << before[1] << ", " << before[2] << "] to round-off: "
                << (after[1] >= before[1] - 1e-14 && after[2] <= before[2] + 1e-14 ? "yes" : "no")
                << '\n';
    };
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::cout << what << ", " << transport.get_dof_handler().get_triangulation().n_global_active_cells()
                  << " cells:\n";
        line("phi", phi_before, phi_after);
        line("second field", second_before, second_after);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout.precision(10);
  parallel::distributed::Triangulation<2> triangulation(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(triangulation, {8, 8}, Point<2>(0, 0), Point<2>(1, 1));
  TransportSystem<2> transport(triangulation);
  transport.setup_dofs();

  // A layer with a sloping surface (0.6 below, clear fluid above), and a
  // second field varying in both directions.
  const auto phi_at = [](const Point<2> &x) { return x[1] < 0.3 + 0.4 * x[0] ? 0.6 : 0.; };
  const auto second_at = [](const Point<2> &x) { return 0.5 + 0.1 * std::sin(5 * x[0] + 3 * x[1]); };
  TrilinosWrappers::MPI::Vector second;
  sample(transport, second, phi_at, second_at);
  const auto phi_start    = integral_and_bounds(transport, transport.solid_fraction());
  const auto second_start = integral_and_bounds(transport, second);

  // Refine the left half.
  const auto left = [](const Point<2> &x) { return x[0] < 0.5; };
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned() && left(cell->center()))
      cell->set_refine_flag();
  transport.prepare_for_mesh_change({&second});
  triangulation.execute_coarsening_and_refinement();
  transport.finish_mesh_change({&second});
  report("left half refined", transport, second, phi_start, second_start);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "  children hold their parent's phi: "
              << (holds_parent_values(transport, left, phi_at) ? "yes" : "no") << '\n';
  else
    holds_parent_values(transport, left, phi_at);

  // Sample both fields anew on the refined cells, so that the four
  // children of a cell on the layer's surface differ; then coarsen the
  // left half back and refine the upper right quarter.
  sample(transport, second, phi_at, second_at);
  const auto phi_fine    = integral_and_bounds(transport, transport.solid_fraction());
  const auto second_fine = integral_and_bounds(transport, second);
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        if (cell->level() == 1)
          cell->set_coarsen_flag();
        else if (cell->center()[0] > 0.5 && cell->center()[1] > 0.5)
          cell->set_refine_flag();
      }
  transport.prepare_for_mesh_change({&second});
  triangulation.execute_coarsening_and_refinement();
  transport.finish_mesh_change({&second});
  report("left half coarsened, upper right refined", transport, second, phi_fine, second_fine);
  // A coarsened cell holds the mean of its four children.
  bool         means = true;
  unsigned int mixed = 0;
  for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
    if (cell->is_locally_owned() && left(cell->center()))
      {
        const double h = 1. / 8;
        means = means && cell->level() == 0 &&
                std::abs(cell_value(transport.solid_fraction(), cell) -
                         mean_of_children(phi_at, cell->center(), h)) < 1e-14 &&
                std::abs(cell_value(second, cell) - mean_of_children(second_at, cell->center(), h)) <
                  1e-14;
        const double v = cell_value(transport.solid_fraction(), cell);
        mixed += v > 0 && v < 0.6;
      }
  means = Utilities::MPI::min(means ? 1 : 0, MPI_COMM_WORLD) == 1;
  mixed = Utilities::MPI::sum(mixed, MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "  coarsened cells hold the mean of their children: " << (means ? "yes" : "no")
              << " (" << mixed << " of them on the layer's surface, between 0 and 0.6)\n";
}
