// The tank mesh: cell count, boundary ids and their lengths, the outlet
// patch snapped to coarse faces, the column indicator, and the solid volume
// of the initial column as held by the solid-fraction field.
//
// Expected values by hand, tank 0.2 m x 0.08 m, 5 x 2 coarse cells of
// 0.04 m, refined twice: h = 0.01 m, 20 x 8 = 160 cells.
// - Outlet on the right wall, [0, 0.045] m: coarse-face centres on that wall
//   are y = 0.02 and 0.06, so the patch is [0, 0.04] (0.04 m long) and the
//   right wall keeps 0.04 m.
// - Outlet on the bottom, [0.15, 0.2] m: centres 0.02 ... 0.18, only 0.18
//   inside, so the patch is [0.16, 0.2] and the bottom keeps 0.16 m.
// - Column 0.06 m x 0.04 m, phi_0 = 0.6, edges on mesh lines: the volume is
//   exactly 0.6 * 0.06 * 0.04 = 1.44e-3 m^2 (per unit width), at any
//   refinement.
// - Column 0.06 m x 0.042 m: the top edge falls inside the fifth row of
//   cells, which holds the column's share of it (0.2 of each cell), so the
//   field holds the column, 0.6 * 0.06 * 0.042 = 1.512e-3 m^2.

#include <dilatant/discretization/transport_system.h>
#include <dilatant/mesh/tank_geometry.h>
#include <dilatant/scene/initial_state.h>

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <iomanip>
#include <iostream>

using namespace dealii;
using namespace dilatant;

namespace
{
  ParameterHandler &
  parameters(const std::string &text)
  {
    static ParameterHandler prm;
    static bool             declared = false;
    if (!declared)
      {
        TankGeometry<2>::declare_parameters(prm);
        InitialState<2>::declare_parameters(prm);
        declared = true;
      }
    prm.parse_input_from_string(text);
    return prm;
  }

  void
  report(const std::string &title, const std::string &text, const unsigned int n_refinements)
  {
    ParameterHandler &prm = parameters(text);
    TankGeometry<2>   geometry;
    InitialState<2>   state;
    geometry.parse_parameters(prm);
    state.parse_parameters(prm);

    parallel::distributed::Triangulation<2> triangulation(MPI_COMM_WORLD);
    geometry.create_coarse_mesh(triangulation);
    triangulation.refine_global(n_refinements);

    std::cout << "== " << title << '\n'
              << "cells: " << triangulation.n_global_active_cells() << '\n';
    for (const auto &[name, id] : boundary_names())
      {
        double   length = 0;
        Point<2> lowest(1e300, 1e300), highest(-1e300, -1e300);
        for (const auto &cell : triangulation.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->boundary_id() == id)
              {
                length += face->measure();
                for (const unsigned int v : face->vertex_indices())
                  for (unsigned int d = 0; d < 2; ++d)
                    {
                      lowest[d]  = std::min(lowest[d], face->vertex(v)[d]);
                      highest[d] = std::max(highest[d], face->vertex(v)[d]);
                    }
              }
        std::cout << "  boundary " << name << " (id " << int(id) << "): length " << length;
        if (length > 0 && name == "outlet")
          std::cout << ", from (" << lowest << ") to (" << highest << ")";
        std::cout << '\n';
      }

    TransportSystem<2> transport(triangulation);
    transport.setup_dofs();
    transport.set_solid_fraction(
      [&](const BoundingBox<2> &cell) { return state.cell_solid_fraction(geometry, cell); });
    std::cout << "  solid volume: " << std::setprecision(10) << transport.solid_volume()
              << std::setprecision(6) << '\n';
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  report("outlet on the right wall, aligned column",
         "subsection Geometry\n set Column height = 0.04\n"
         " subsection Outlet\n  set Wall = right\n  set Start = 0\n  set End = 0.045\n end\nend\n"
         "subsection Initial state\n set Column solid fraction = 0.6\nend\n",
         2);
  report("same, refined three times (volume unchanged)", "", 3);
  report("outlet on the bottom, column top inside a cell row",
         "subsection Geometry\n set Column height = 0.042\n"
         " subsection Outlet\n  set Wall = bottom\n  set Start = 0.15\n  set End = 0.2\n end\nend\n",
         2);

  // The indicator at and around the column edge (column 0.06 x 0.042).
  ParameterHandler &prm = parameters("");
  TankGeometry<2>   geometry;
  geometry.parse_parameters(prm);
  std::cout << "== column indicator\n";
  for (const Point<2> &p : {Point<2>(0.01, 0.01),
                            Point<2>(0.06, 0.01),
                            Point<2>(0.01, 0.042),
                            Point<2>(0.06, 0.042),
                            Point<2>(0.0600001, 0.01),
                            Point<2>(0.01, 0.05),
                            Point<2>(0, 0)})
    std::cout << "  at (" << p[0] << ", " << p[1] << "): " << geometry.column_indicator(p) << '\n';
}
