#ifndef dilatant_scene_rheology_h
#define dilatant_scene_rheology_h

#include <dilatant/physics/granular_rheology.h>

#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /**
   * The coefficients and guards of the granular rheology and dilatancy law
   * (physics::GranularRheology) from subsection "Granular rheology".
   */
  class Rheology
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse; throws InputError for contradicting entries. */
    void
    parse_parameters(dealii::ParameterHandler &prm);

    physics::GranularRheology law;
  };
} // namespace dilatant

#endif
