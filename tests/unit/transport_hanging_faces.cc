// The finite-volume transport of phi and the advection of a cell field
// (TransportSystem::advance, advect) across hanging faces, against hand
// values: the tank [0, 2] x [0, 1] of two unit cells, the right one
// refined into four cells of 0.5 x 0.5, so that the coarse cell's face
// x = 1 meets two finer cells. Then conservation over ten steps of a
// divergence-free but non-polynomial solid velocity on a mesh refined
// twice around one corner, and the lowest-order Raviart-Thomas interpolant
// of the solid velocity from its face fluxes on that mesh.

#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/raviart_thomas.h>
#include <dilatant/discretization/solid_face_fluxes.h>
#include <dilatant/discretization/transport_system.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace dilatant;

namespace
{
  /** The solid velocity of a flow-like Q2 field (two components) that
   *  interpolates @p velocity and is continuous across hanging faces. */
  TrilinosWrappers::MPI::Vector
  solid_velocity(const DoFHandler<2> &flow_dofs, const Function<2> &velocity)
  {
    AffineConstraints<double> hanging;
    DoFTools::make_hanging_node_constraints(flow_dofs, hanging);
    hanging.close();
    TrilinosWrappers::MPI::Vector flow(flow_dofs.locally_owned_dofs(), MPI_COMM_WORLD);
    VectorTools::interpolate(flow_dofs, velocity, flow);
    hanging.distribute(flow);
    return flow;
  }

  /** A cell field from phi(x, y) at the cell centres. */
  std::function<double(const BoundingBox<2> &)>
  at_centres(const std::function<double(const Point<2> &)> &value)
  {
    return [value](const BoundingBox<2> &cell) { return value(cell.center()); };
  }

  void
  print_cells(const TransportSystem<2> &transport, const TrilinosWrappers::MPI::Vector &field)
  {
    for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
      std::cout << "  (" << cell->center() << "): " << cell_value(field, cell) << '\n';
  }

  /** A Q2 flow-like field (two components) and the transport on a mesh. */
  struct Discretisation
  {
    explicit Discretisation(const parallel::distributed::Triangulation<2> &triangulation)
      : fe(FE_Q<2>(2), 2)
      , flow_dofs(triangulation)
      , transport(triangulation)
    {
      flow_dofs.distribute_dofs(fe);
      transport.setup_dofs();
    }
    const FESystem<2>  fe;
    DoFHandler<2>      flow_dofs;
    TransportSystem<2> transport;
  };

  double
  left_column_phi(const Point<2> &x)
  {
    if (x[0] < 1)
      return 0.6;
    if (x[0] < 1.5)
      return x[1] < 0.5 ? 0.2 : 0.4;
    return 0.5;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout.precision(10);
  {
    parallel::distributed::Triangulation<2> triangulation(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(triangulation,
                                              {2, 1},
                                              Point<2>(0, 0),
                                              Point<2>(2, 1));
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->center()[0] > 1)
        cell->set_refine_flag();
    triangulation.execute_coarsening_and_refinement();
    Discretisation      d(triangulation);
    const auto         &flow_dofs = d.flow_dofs;
    TransportSystem<2> &transport = d.transport;

    // To the right at 0.1 m/s for 1 s: the coarse cell (0.6) loses
    // 0.1 x 1 x 0.6 = 0.06 through x = 1, half to each finer cell beside
    // it (0.03 over 0.25 m^2: 0.12), clear fluid enters at x = 0 (0.54).
    // The volume 0.6 stays.
    {
      const auto flow =
        solid_velocity(flow_dofs, Functions::ConstantFunction<2>(std::vector<double>{0.1, 0}));
      transport.set_solid_fraction(at_centres([](const Point<2> &x) { return x[0] < 1 ? 0.6 : 0.; }));
      const double before = transport.solid_volume();
      transport.advance(flow_dofs, flow, 1., 0.625);
      std::cout << "to the right, phi per cell:\n";
      print_cells(transport, transport.solid_fraction());
      std::cout << "  solid volume " << before << " -> " << transport.solid_volume() << '\n';
    }

    // To the left: the coarse cell receives from each finer cell its own
    // phi, 0.05 x 0.2 + 0.05 x 0.4 = 0.03, and loses 0.06 through x = 0:
    // 0.57. The finer cells beside it: 0.2 + (0.025 - 0.01)/0.25 = 0.26
    // and 0.4 + (0.025 - 0.02)/0.25 = 0.42; the two at the right wall,
    // with clear fluid entering: 0.5 - 0.025/0.25 = 0.4. Volume 1 -> 0.94,
    // the 0.06 that left at x = 0.
    {
      const auto flow =
        solid_velocity(flow_dofs, Functions::ConstantFunction<2>(std::vector<double>{-0.1, 0}));
      transport.set_solid_fraction(at_centres(left_column_phi));
      const double before = transport.solid_volume();
      transport.advance(flow_dofs, flow, 1., 0.625);
      std::cout << "to the left, phi per cell:\n";
      print_cells(transport, transport.solid_fraction());
      std::cout << "  solid volume " << before << " -> " << transport.solid_volume() << '\n';

      // The same field advected (u_s . grad q = 0, upwind): the coarse
      // cell 0.6 - (0.05 (0.6 - 0.2) + 0.05 (0.6 - 0.4)) = 0.57; the finer
      // cells beside it 0.2 + 0.05 (0.5 - 0.2)/0.25 = 0.26 and 0.42; the
      // two at the wall keep 0.5 (nothing enters through the boundary).
      transport.set_solid_fraction(at_centres(left_column_phi));
      TrilinosWrappers::MPI::Vector q = transport.solid_fraction();
      transport.advect(SolidFaceFluxes<2>(transport.get_dof_handler(), flow_dofs, flow), 1., q);
      std::cout << "to the left, advected field per cell:\n";
      print_cells(transport, q);
    }
  }

  // Conservation: the stream function psi = (x (2 - x) y (1 - y))^2 on
  // [0, 2] x [0, 1], u_s = 0.1 (d psi/dy, -d psi/dx), no flux through the
  // walls; 8 x 4 cells, refined twice towards the corner (0, 0). Its Q2
  // interpolant is continuous (hanging nodes constrained) but not
  // divergence-free in every cell, so phi changes cell by cell while the
  // volume may change only by round-off.
  {
    parallel::distributed::Triangulation<2> triangulation(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(triangulation,
                                              {8, 4},
                                              Point<2>(0, 0),
                                              Point<2>(2, 1));
    for (const double radius : {0.8, 0.4})
      {
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->center().norm() < radius)
            cell->set_refine_flag();
        triangulation.execute_coarsening_and_refinement();
      }
    Discretisation      d(triangulation);
    const auto         &flow_dofs = d.flow_dofs;
    TransportSystem<2> &transport = d.transport;
    const FunctionFromFunctionObjects<2> stream_velocity(
      {[](const Point<2> &p) {
         const double x = p[0], y = p[1], a = x * (2 - x), b = y * (1 - y);
         return 0.1 * 2 * a * a * b * (1 - 2 * y);
       },
       [](const Point<2> &p) {
         const double x = p[0], y = p[1], a = x * (2 - x), b = y * (1 - y);
         return -0.1 * 2 * a * (2 - 2 * x) * b * b;
       }});
    const auto flow = solid_velocity(flow_dofs, stream_velocity);
    transport.set_solid_fraction(
      at_centres([](const Point<2> &x) { return 0.3 + 0.2 * std::sin(3 * x[0]) * x[1]; }));
    const double before = transport.solid_volume();
    double       largest_change = 0;
    for (unsigned int step = 0; step < 10; ++step)
      {
        const auto report = transport.advance(flow_dofs, flow, 0.5, 0.625);
        largest_change    = std::max(largest_change, report.max_change);
      }
    const double relative = std::abs(transport.solid_volume() / before - 1);
    std::cout << "stream function, " << triangulation.n_active_cells()
              << " cells (levels 0 to 2): largest change of phi in a step "
              << (largest_change > 1e-4 ? "above" : "below") << " 1e-4; relative change of the "
              << "solid volume after 10 steps " << (relative < 1e-14 ? "below" : "above")
              << " 1e-14\n";

    // Pi v from the face fluxes: exact for a field of its space,
    // (a + b x, c + d y); for any field int_K Pi v = sum_F flux_F (x_F -
    // x_K), which the flow assembly uses.
    const FunctionFromFunctionObjects<2> linear_velocity(
      {[](const Point<2> &p) { return 0.3 + 0.5 * p[0]; },
       [](const Point<2> &p) { return -0.2 + 0.7 * p[1]; }});
    const auto            linear_flow = solid_velocity(flow_dofs, linear_velocity);
    const SolidFaceFluxes<2> linear_fluxes(transport.get_dof_handler(), flow_dofs, linear_flow);
    const SolidFaceFluxes<2> stream_fluxes(transport.get_dof_handler(), flow_dofs, flow);
    const QGauss<2>          gauss(2);
    double                   largest_error = 0, largest_mismatch = 0;
    for (const auto &cell : transport.get_dof_handler().active_cell_iterators())
      {
        const auto linear = [&](const unsigned int f) { return linear_fluxes.of(cell)[f]; };
        const auto stream = [&](const unsigned int f) { return stream_fluxes.of(cell)[f]; };
        Tensor<1, 2> integral, levered;
        for (unsigned int q = 0; q < gauss.size(); ++q)
          {
            const Point<2> x = cell->bounding_box().unit_to_real(gauss.point(q));
            Tensor<1, 2>   exact;
            for (unsigned int d = 0; d < 2; ++d)
              exact[d] = linear_velocity.value(x, d);
            largest_error = std::max(largest_error, (raviart_thomas_value(cell, linear, x) - exact).norm());
            integral += raviart_thomas_value(cell, stream, x) * gauss.weight(q) * cell->measure();
          }
        for (const unsigned int f : cell->face_indices())
          levered += stream(f) * (cell->face(f)->center() - cell->center());
        largest_mismatch = std::max(largest_mismatch, (integral - levered).norm() / cell->measure());
      }
    std::cout << "Raviart-Thomas interpolant on the " << triangulation.n_active_cells()
              << " cells: error for (0.3 + 0.5 x, -0.2 + 0.7 y) "
              << (largest_error < 1e-12 ? "below" : "above")
              << " 1e-12; int_K Pi v - sum_F flux_F (x_F - x_K) of the stream function "
              << (largest_mismatch < 1e-12 ? "below" : "above") << " 1e-12 of |K|\n";
  }
}
