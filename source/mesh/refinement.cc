#include <dilatant/mesh/refinement.h>

namespace dilatant
{
  using namespace dealii;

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
    }
    prm.leave_subsection();
  }



  void
  MeshRefinement::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh refinement");
    initial_global_refinement = prm.get_integer("Initial global refinement");
    prm.leave_subsection();
  }
} // namespace dilatant
