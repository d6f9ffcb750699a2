#ifndef dilatant_time_stepping_step_size_limits_h
#define dilatant_time_stepping_step_size_limits_h

#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/scene/granular_state.h>

#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>
#include <vector>

namespace dilatant
{
  /** A step size (s) and what set it, as the statistics name it. */
  struct StepSizeLimit
  {
    double      step_size;
    std::string reason;
  };

  /** What the limits read at the start of a step. */
  template <int dim>
  struct StepStart
  {
    const FlowSystem<dim>      &flow_system;
    /** The flow solution u^n (ghosted). */
    const dealii::TrilinosWrappers::MPI::Vector &flow;
    const TransportSystem<dim> &transport_system;
    /** What the transport and the granular sources of the last step did. */
    const TransportReport      &last_transport;
    const GranularSourceReport &last_sources;
    /** Size of the last step (s), 0 before the first. */
    double previous_step_size;
    /** Width of the smallest cell (m). */
    double smallest_cell;
  };

  /**
   * One limit of the step size, set by one entry of 'Time stepping' (its
   * bound). Each returns the largest step it allows (infinity where it sets
   * none) with its reason.
   */
  template <int dim>
  class StepSizeLimiter
  {
  public:
    explicit StepSizeLimiter(const double bound)
      : bound(bound)
    {}

    virtual ~StepSizeLimiter() = default;

    virtual StepSizeLimit
    limit(const StepStart<dim> &start) const = 0;

  protected:
    const double bound;
  };

  /** The solid crosses at most a fraction (bound: 'Maximum Courant number')
   *  of a cell per step (upwind transport). */
  template <int dim>
  class SolidCourantLimit : public StepSizeLimiter<dim>
  {
  public:
    using StepSizeLimiter<dim>::StepSizeLimiter;
    StepSizeLimit
    limit(const StepStart<dim> &start) const override;
  };

  /** The fluid and the relative velocity cross at most a fraction (bound:
   *  'Maximum Courant number') of the smallest cell per step, at the largest
   *  nodal speeds of u^n. */
  template <int dim>
  class FluidCourantLimit : public StepSizeLimiter<dim>
  {
  public:
    using StepSizeLimiter<dim>::StepSizeLimiter;
    StepSizeLimit
    limit(const StepStart<dim> &start) const override;
  };

  /** phi of a cell changes by at most the bound ('Maximum solid fraction
   *  change') at the last step's rate. */
  template <int dim>
  class SolidFractionChangeLimit : public StepSizeLimiter<dim>
  {
  public:
    using StepSizeLimiter<dim>::StepSizeLimiter;
    StepSizeLimit
    limit(const StepStart<dim> &start) const override;
  };

  /** phi_pl changes by at most the bound ('Maximum plastic fraction
   *  change') times itself at the last step's rate. */
  template <int dim>
  class DilatancyLimit : public StepSizeLimiter<dim>
  {
  public:
    using StepSizeLimiter<dim>::StepSizeLimiter;
    StepSizeLimit
    limit(const StepStart<dim> &start) const override;
  };

  /** A step is at most the bound ('Maximum step growth') times the last one. */
  template <int dim>
  class GrowthLimit : public StepSizeLimiter<dim>
  {
  public:
    using StepSizeLimiter<dim>::StepSizeLimiter;
    StepSizeLimit
    limit(const StepStart<dim> &start) const override;
  };

  /**
   * The step size: the smallest of the nominal step and the limits (the
   * first limit named on a tie).
   */
  template <int dim>
  class StepSizeController
  {
  public:
    void
    add(std::unique_ptr<StepSizeLimiter<dim>> limiter)
    {
      limiters.push_back(std::move(limiter));
    }

    /** @p nominal: the step of 'Time stepping/Time step' from now. */
    StepSizeLimit
    next_step_size(const double nominal, const StepStart<dim> &start) const;

  private:
    std::vector<std::unique_ptr<StepSizeLimiter<dim>>> limiters;
  };
} // namespace dilatant

#endif
