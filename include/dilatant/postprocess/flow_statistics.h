#ifndef dilatant_postprocess_flow_statistics_h
#define dilatant_postprocess_flow_statistics_h

#include <dilatant/postprocess/postprocessor.h>

namespace dilatant
{
  /**
   * The flow solve: nonlinear and linear iterations, factorisations,
   * coupling passes, the largest solid and fluid speeds.
   */
  template <int dim>
  class FlowStatistics : public Postprocessor<dim>
  {
  public:
    /** @p scheme: "Newton" or "Picard"; @p iterated_coupling: passes. */
    FlowStatistics(const std::string &scheme, const bool iterated_coupling)
      : scheme(scheme)
      , iterated_coupling(iterated_coupling)
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

  private:
    const std::string scheme;
    const bool        iterated_coupling;
  };
} // namespace dilatant

#endif
