#ifndef dilatant_postprocess_reference_error_statistics_h
#define dilatant_postprocess_reference_error_statistics_h

#include <dilatant/output/reference_solution.h>
#include <dilatant/postprocess/postprocessor.h>

namespace dilatant
{
  /** Scaled errors against the 'Reference solution' of a verification scene. */
  template <int dim>
  class ReferenceErrorStatistics : public Postprocessor<dim>
  {
  public:
    explicit ReferenceErrorStatistics(const ReferenceSolution<dim> &reference)
      : reference(reference)
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

  private:
    const ReferenceSolution<dim> &reference;
  };
} // namespace dilatant

#endif
