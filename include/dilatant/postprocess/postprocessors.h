#ifndef dilatant_postprocess_postprocessors_h
#define dilatant_postprocess_postprocessors_h

#include <dilatant/output/probes.h>
#include <dilatant/output/reference_solution.h>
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

  private:
    const bool contact_pressure;
    /** phi of the first recorded step (t = 0, or the start of settling). */
    dealii::TrilinosWrappers::MPI::Vector initial_solid_fraction;
  };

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
