#ifndef dilatant_postprocess_power_budget_statistics_h
#define dilatant_postprocess_power_budget_statistics_h

#include <dilatant/postprocess/postprocessor.h>

namespace dilatant
{
  /**
   * The power of each term of the flow equations on the step's solution
   * ('Two-phase flow/Report power budget'; FlowPowerBudget), and the kinetic
   * energy.
   */
  template <int dim>
  class PowerBudgetStatistics : public Postprocessor<dim>
  {
  public:
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;
  };
} // namespace dilatant

#endif
