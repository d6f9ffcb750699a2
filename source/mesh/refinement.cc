#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>
#include <dilatant/mesh/refinement.h>

#include <cmath>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    /** The deepest level any refinement entry may ask for. */
    constexpr unsigned int deepest_level = 12;
  }

  void
  MeshRefinement::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    {
      prm.declare_entry("Initial global refinement",
                        "2",
                        Patterns::Integer(0, deepest_level),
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
                        "cells differ by at most one level; mesh adaptation "
                        "does not coarsen below it. Units: none.");
      prm.declare_entry("Time steps between mesh adaptation",
                        "0",
                        Patterns::Integer(0),
                        "Adapt the mesh after every this many time steps, by "
                        "the 'Refinement criteria' (0: never; the mesh stays "
                        "as the initial refinement made it). Units: none.");
      prm.declare_entry("Maximum refinement level",
                        std::to_string(deepest_level),
                        Patterns::Integer(0, deepest_level),
                        "Mesh adaptation refines no cell beyond this level "
                        "(0: a coarse cell). Units: none.");
      prm.declare_entry("Maximum number of cells",
                        "0",
                        Patterns::Integer(0),
                        "Mesh adaptation refines fewer cells where the mesh "
                        "would grow beyond this many (0: no limit). Units: none.");
      prm.declare_entry("Refinement buffer",
                        "0",
                        Patterns::Integer(0, 4),
                        "Mesh adaptation also refines this many layers of face "
                        "neighbours around each cell it refines, so that what "
                        "moves between adaptations stays on fine cells. Units: "
                        "none.");
      prm.declare_entry("Initial adaptive refinement",
                        "0",
                        Patterns::Integer(0, deepest_level),
                        "Before the run, adapt the mesh this many times by the "
                        "'Refinement criteria' of the initial state, which is "
                        "then set anew on each new mesh. Units: none.");
      prm.declare_entry("Refinement fraction",
                        "0.3",
                        Patterns::Double(0., 1.),
                        "Mesh adaptation refines this share of the cells, "
                        "those with the largest indicator. Units: none.");
      prm.declare_entry("Coarsening fraction",
                        "0.05",
                        Patterns::Double(0., 1.),
                        "Mesh adaptation coarsens this share of the cells, "
                        "those with the smallest indicator (a family of four "
                        "only if all are flagged). Units: none.");
      prm.declare_entry("Refinement criteria",
                        "packing surface",
                        Patterns::MultipleSelection("packing surface|solid velocity|pore pressure"),
                        "Indicators of mesh adaptation, each normalised by its "
                        "largest value: 'packing surface', the largest jump of "
                        "phi to a face neighbour (the surface and the face of a "
                        "packing); 'solid velocity', Kelly's estimate of u_s (the "
                        "failure line, where u_s is sheared); 'pore pressure', "
                        "Kelly's estimate of p (pore-pressure fronts).");
      prm.declare_entry("Criteria weights",
                        "",
                        Patterns::List(Patterns::Double(0.)),
                        "A weight per criterion, in their order (empty: all 1). "
                        "Units: none.");
      prm.declare_entry("Criteria merge",
                        "max",
                        Patterns::Selection("max|sum"),
                        "How the weighted indicators of one cell are merged.");
    }
    prm.leave_subsection();
  }



  void
  MeshRefinement::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    initial_global_refinement = prm.get_integer("Initial global refinement");
    const std::string minimum_level = prm.get("Minimum refinement level");
    minimum_level_function = parse_function_entry<2>("Mesh refinement/Minimum refinement level",
                                                     minimum_level,
                                                     1,
                                                     false);
    adaptation_interval = prm.get_integer("Time steps between mesh adaptation");
    maximum_level       = prm.get_integer("Maximum refinement level");
    maximum_cells       = prm.get_integer("Maximum number of cells");
    buffer_layers       = prm.get_integer("Refinement buffer");
    initial_adaptations = prm.get_integer("Initial adaptive refinement");
    refinement_fraction = prm.get_double("Refinement fraction");
    coarsening_fraction = prm.get_double("Coarsening fraction");
    criteria            = Utilities::split_string_list(prm.get("Refinement criteria"));
    criteria_weights    = Utilities::string_to_double(
      Utilities::split_string_list(prm.get("Criteria weights")));
    require_entry(criteria_weights.empty() || criteria_weights.size() == criteria.size(),
                  "Mesh refinement/Criteria weights",
                  prm.get("Criteria weights"),
                  "it needs one weight per entry of 'Refinement criteria' (" +
                    std::to_string(criteria.size()) + "), or none");
    if (criteria_weights.empty())
      criteria_weights.assign(criteria.size(), 1.);
    require_entry((adaptation_interval == 0 && initial_adaptations == 0) || !criteria.empty(),
                  "Mesh refinement/Refinement criteria",
                  prm.get("Refinement criteria"),
                  "name at least one criterion when 'Time steps between mesh "
                  "adaptation' or 'Initial adaptive refinement' is above 0");
    require_entry(refinement_fraction + coarsening_fraction <= 1,
                  "Mesh refinement/Coarsening fraction",
                  prm.get("Coarsening fraction"),
                  "'Refinement fraction' and 'Coarsening fraction' must add up to at most 1");
    merge_by_maximum = prm.get("Criteria merge") == "max";
    prm.leave_subsection();
  }



  template <int dim>
  void
  MeshRefinement::refine_initial_mesh(
    parallel::distributed::Triangulation<dim> &triangulation) const
  {
    triangulation.refine_global(initial_global_refinement);
    for (unsigned int pass = 0; pass < deepest_level; ++pass)
      {
        unsigned int flagged = 0;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned() &&
              static_cast<unsigned int>(cell->level()) < minimum_level(cell->center()))
            {
              cell->set_refine_flag();
              ++flagged;
            }
        if (Utilities::MPI::sum(flagged, triangulation.get_communicator()) == 0)
          break;
        triangulation.execute_coarsening_and_refinement();
      }
  }

  template <int dim>
  unsigned int
  MeshRefinement::minimum_level(const Point<dim> &centre) const
  {
    static_assert(dim == 2, "the minimum-level function is parsed in x, y");
    const double level = std::floor(minimum_level_function->value(centre));
    return level <= 0 ? 0 : static_cast<unsigned int>(std::min<double>(level, deepest_level));
  }

  template unsigned int
  MeshRefinement::minimum_level<2>(const Point<2> &) const;
  template void
  MeshRefinement::refine_initial_mesh<2>(parallel::distributed::Triangulation<2> &) const;
} // namespace dilatant
