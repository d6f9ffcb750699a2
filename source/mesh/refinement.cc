#include <dilatant/function_entry.h>
#include <dilatant/mesh/refinement.h>

#include <cmath>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    /** The deepest level a minimum-level function may ask for. */
    constexpr unsigned int deepest_level = 12;
  }

  void
  MeshRefinement::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    {
      prm.declare_entry("Initial global refinement",
                        "2",
                        Patterns::Integer(0, 12),
                        "Number of times every coarse cell is split in four "
                        "before the run: the cell size is the coarse cell "
                        "size / 2^n. Units: none.");
      prm.declare_entry("Minimum refinement level",
                        "0",
                        Patterns::Anything(),
                        "After the global refinement, each cell is split "
                        "again until its level (0: a coarse cell) is at least "
                        "this function of x and y (m) at its centre, rounded "
                        "down, at most 12; e.g. 'x < 0.08 && y < 0.06 ? 4 : 3' "
                        "for cells half as wide around a column. Neighbouring "
                        "cells differ by at most one level. Units: none.");
    }
    prm.leave_subsection();
  }



  void
  MeshRefinement::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    initial_global_refinement = prm.get_integer("Initial global refinement");
    minimum_level_expression  = prm.get("Minimum refinement level");
    parse_function_entry<2>("Mesh refinement/Minimum refinement level",
                            minimum_level_expression,
                            1,
                            false);
    prm.leave_subsection();
  }



  template <int dim>
  void
  MeshRefinement::refine_initial_mesh(
    parallel::distributed::Triangulation<dim> &triangulation) const
  {
    triangulation.refine_global(initial_global_refinement);
    const auto level_at = parse_function_entry<dim>("Mesh refinement/Minimum refinement level",
                                                    minimum_level_expression,
                                                    1,
                                                    false);
    for (unsigned int pass = 0; pass < deepest_level; ++pass)
      {
        unsigned int flagged = 0;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned() &&
              cell->level() < std::min<double>(deepest_level,
                                               std::floor(level_at->value(cell->center()))))
            {
              cell->set_refine_flag();
              ++flagged;
            }
        if (Utilities::MPI::sum(flagged, triangulation.get_communicator()) == 0)
          break;
        triangulation.execute_coarsening_and_refinement();
      }
  }

  template void
  MeshRefinement::refine_initial_mesh<2>(parallel::distributed::Triangulation<2> &) const;
} // namespace dilatant
