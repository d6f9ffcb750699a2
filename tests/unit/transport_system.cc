// The explicit finite-volume transport of phi (TransportSystem::advance)
// against hand values, on a column of four unit cells moved upwards at
// u_s = (0, 0.1) m/s for dt = 1 s (Courant number 0.1), gravity down:
// a packing of 0.56 in the two lower rows, a partly filled surface cell
// above it and clear fluid at the top. The sharp surface is read in any
// orientation: with gravity along x the packing lies beside the surface
// cell, and the result is the same; with gravity up there is no surface
// (grains do not rest under a packing) and the result is upwind.

#include <dilatant/discretization/transport_system.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <iostream>

using namespace dealii;
using namespace dilatant;

namespace
{
  /** phi by row: 0.56, 0.56, @p surface, 0 (rows of height 1 from y = 0). */
  std::function<double(const BoundingBox<2> &)>
  column(const double surface)
  {
    return [surface](const BoundingBox<2> &cell) {
      const double rows[4] = {0.56, 0.56, surface, 0};
      return rows[static_cast<int>(cell.center()[1])];
    };
  }

  void
  step(TransportSystem<2>                  &transport,
       const DoFHandler<2>                 &flow_dofs,
       const TrilinosWrappers::MPI::Vector &flow,
       const double                         surface,
       const char                          *what)
  {
    transport.set_solid_fraction(column(surface));
    const double before = transport.solid_volume();
    transport.advance(flow_dofs, flow, 1., 0.625);
    std::cout << what << ": phi by row";
    std::vector<types::global_dof_index> index(1);
    for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
      {
        cell->get_dof_indices(index);
        std::cout << ' ' << transport.solid_fraction()[index[0]];
      }
    std::cout << "; solid volume " << before << " -> " << transport.solid_volume()
              << '\n';
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  parallel::distributed::Triangulation<2> triangulation(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(triangulation,
                                            {1, 4},
                                            Point<2>(0, 0),
                                            Point<2>(1, 4));
  // The solid velocity as the first two components of a Q2 field.
  const FESystem<2> fe(FE_Q<2>(2), 2);
  DoFHandler<2>     flow_dofs(triangulation);
  flow_dofs.distribute_dofs(fe);
  TrilinosWrappers::MPI::Vector flow(flow_dofs.locally_owned_dofs(), MPI_COMM_WORLD);
  VectorTools::interpolate(flow_dofs,
                           Functions::ConstantFunction<2>(std::vector<double>{0, 0.1}),
                           flow);

  TransportSystem<2> transport(triangulation);
  transport.setup_dofs();
  // Upwind (cells in the order bottom to top): each face carries 0.1 of
  // the phi below it, clear fluid enters at the bottom:
  // 0.56 - 0.056 = 0.504; 0.56; 0.28 + 0.056 - 0.028 = 0.308; 0.028 of
  // grains leaked into the clear fluid, 0.3 cells above the surface of
  // the packing (at y = 2.5). Volume 1.4 both.
  step(transport, flow_dofs, flow, 0.28, "upwind, surface cell 0.28");
  // Sharp surface, onset fill 0.9. Row 3 (0.28 under clear fluid, a
  // packing of 0.56 below: fill 0.5) lets nothing out: 0.28 + 0.056 =
  // 0.336, the surface risen by 0.1; the clear fluid stays clear. Row 2
  // (0.56 under 0.28: s = 0.5, but phi_e = phi, full) is upwind: 0.56.
  transport.set_sharp_surface(Tensor<1, 2>({0., -1.}), 0.9);
  step(transport, flow_dofs, flow, 0.28, "sharp, surface cell 0.28");
  // Fill 0.532/0.56 = 0.95: half of it leaves (r = 0.5), 0.0266; the
  // cell gets 0.532 + 0.056 - 0.0266 = 0.5614 and the top 0.0266.
  step(transport, flow_dofs, flow, 0.532, "sharp, surface cell 0.532");
  // A full surface cell (0.56 over 0.56) lets all out, as upwind:
  // 0.504, 0.56, 0.56, 0.056.
  step(transport, flow_dofs, flow, 0.56, "sharp, surface cell 0.56");
  // Gravity along +x: the cells' faces below and above are the walls, the
  // packing lies beside row 3 (its neighbour at lower y), its surface
  // face is the one to row 4: as with gravity down, 0.504 0.56 0.336 0.
  transport.set_sharp_surface(Tensor<1, 2>({1., 0.}), 0.9);
  step(transport, flow_dofs, flow, 0.28, "sharp, gravity along x, surface cell 0.28");
  // Gravity up: the denser neighbour of row 3 is above it (along gravity
  // below it lies row 4, clear fluid): no surface, upwind as the first line.
  transport.set_sharp_surface(Tensor<1, 2>({0., 1.}), 0.9);
  step(transport, flow_dofs, flow, 0.28, "sharp, gravity up, surface cell 0.28");
}
