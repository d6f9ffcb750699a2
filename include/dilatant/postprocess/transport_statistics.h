#ifndef dilatant_postprocess_transport_statistics_h
#define dilatant_postprocess_transport_statistics_h

#include <dilatant/postprocess/postprocessor.h>

namespace dilatant
{
  /**
   * The transport of phi: its largest change since t = 0, the step limit,
   * the Courant number and the cells set back to the bounds.
   */
  template <int dim>
  class TransportStatistics : public Postprocessor<dim>
  {
  public:
    /** @p contact_pressure: the log also reports the change of phi. */
    explicit TransportStatistics(const bool contact_pressure)
      : contact_pressure(contact_pressure)
    {}
    void
    execute(const StepRecord<dim> &, Statistics &, dealii::ConditionalOStream &) override;

    std::vector<dealii::TrilinosWrappers::MPI::Vector *>
    kept_cell_fields() override
    {
      if (initial_solid_fraction.size() == 0)
        return {};
      return {&initial_solid_fraction};
    }

  private:
    const bool contact_pressure;
    /** phi of the first recorded step (t = 0, or the start of settling). */
    dealii::TrilinosWrappers::MPI::Vector initial_solid_fraction;
  };
} // namespace dilatant

#endif
