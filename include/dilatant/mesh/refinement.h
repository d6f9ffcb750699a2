#ifndef dilatant_mesh_refinement_h
#define dilatant_mesh_refinement_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

#include <memory>
#include <string>
#include <vector>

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

    /** The smallest level allowed at @p centre ('Minimum refinement level'). */
    template <int dim>
    unsigned int
    minimum_level(const dealii::Point<dim> &centre) const;

    /** Whether the mesh is adapted after step @p step (1, 2, ...). */
    bool
    adapt_after(const unsigned int step) const
    {
      return adaptation_interval > 0 && step % adaptation_interval == 0;
    }

    unsigned int initial_global_refinement = 0;

    /** Mesh adaptation during the run (0: never). */
    unsigned int adaptation_interval = 0;
    unsigned int maximum_level       = 12;
    /** Cell budget of adaptation (0: none). */
    unsigned int maximum_cells = 0;
    /** Layers of face neighbours refined with each refined cell. */
    unsigned int buffer_layers = 0;
    /** Adaptations of the initial state before the run. */
    unsigned int initial_adaptations = 0;
    double       refinement_fraction = 0.3;
    double       coarsening_fraction = 0.05;
    /** The indicators, each with its weight; merged by max (else sum). */
    std::vector<std::string> criteria;
    std::vector<double>      criteria_weights;
    bool                     merge_by_maximum = true;

  private:
    std::shared_ptr<dealii::FunctionParser<2>> minimum_level_function;
  };
} // namespace dilatant

#endif
