#ifndef dilatant_postprocess_granular_statistics_h
#define dilatant_postprocess_granular_statistics_h

#include <dilatant/postprocess/postprocessor.h>

namespace dilatant
{
  /**
   * The state of the packing: range of phi_pl and the dilatancy rate
   * (with 'Dilatancy'), the largest p_ss (with 'Shear-induced pressure'),
   * the largest contact pressure (with 'Solid pressure = contact pressure').
   */
  template <int dim>
  class GranularStatistics : public Postprocessor<dim>
  {
  public:
    GranularStatistics(const double initial_plastic_fraction, const bool contact_pressure)
      : initial_plastic_fraction(initial_plastic_fraction)
      , contact_pressure(contact_pressure)
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

  private:
    const double initial_plastic_fraction;
    const bool   contact_pressure;
  };
} // namespace dilatant

#endif
