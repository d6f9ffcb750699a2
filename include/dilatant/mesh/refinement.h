#ifndef dilatant_mesh_refinement_h
#define dilatant_mesh_refinement_h

#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /** How the mesh is refined: for now the initial uniform refinement. */
  class MeshRefinement
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    unsigned int initial_global_refinement = 0;
  };
} // namespace dilatant

#endif
