#ifndef dilatant_postprocess_probe_values_h
#define dilatant_postprocess_probe_values_h

#include <dilatant/output/probes.h>
#include <dilatant/postprocess/postprocessor.h>

namespace dilatant
{
  /** Pore pressure and solid velocity at the points of 'Probes'. */
  template <int dim>
  class ProbeValues : public Postprocessor<dim>
  {
  public:
    explicit ProbeValues(const Probes<dim> &probes)
      : probes(probes)
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

  private:
    const Probes<dim> &probes;
  };
} // namespace dilatant

#endif
