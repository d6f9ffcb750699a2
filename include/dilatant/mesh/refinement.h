#ifndef dilatant_mesh_refinement_h
#define dilatant_mesh_refinement_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

#include <string>

namespace dilatant
{
  /**
   * How the mesh is refined before the run: every coarse cell a number of
   * times, then each cell further until its level reaches a minimum level
   * given as a function of position (ASPECT's 'minimum refinement
   * function'), e.g. finer cells along the face of a column.
   */
  class MeshRefinement
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Refine @p triangulation globally, then to the minimum levels. */
    template <int dim>
    void
    refine_initial_mesh(dealii::parallel::distributed::Triangulation<dim> &triangulation) const;

    unsigned int initial_global_refinement = 0;
    /** 'Minimum refinement level': a function of x and y. */
    std::string minimum_level_expression = "0";
  };
} // namespace dilatant

#endif
