#include <dilatant/discretization/flow_speeds.h>
#include <dilatant/time_stepping/step_size_limits.h>

#include <limits>

namespace dilatant
{
  namespace
  {
    constexpr double unlimited = std::numeric_limits<double>::infinity();
  }

  template <int dim>
  StepSizeLimit
  SolidCourantLimit<dim>::limit(const StepStart<dim> &start) const
  {
    return {this->bound *
              start.transport_system.stable_step_size(start.flow_system.get_dof_handler(),
                                                      start.flow),
            "Courant number"};
  }



  template <int dim>
  StepSizeLimit
  FluidCourantLimit<dim>::limit(const StepStart<dim> &start) const
  {
    const FlowSpeeds speeds  = max_speeds(start.flow_system.get_dof_handler(), start.flow);
    const double     fastest = std::max(speeds.fluid, speeds.relative);
    return {fastest > 0 ? this->bound * start.smallest_cell / fastest : unlimited,
            "fluid Courant number"};
  }



  template <int dim>
  StepSizeLimit
  SolidFractionChangeLimit<dim>::limit(const StepStart<dim> &start) const
  {
    const double rate_change = start.last_transport.max_change;
    return {start.previous_step_size > 0 && rate_change > 0 ?
              this->bound * start.previous_step_size / rate_change :
              unlimited,
            "change of phi"};
  }



  template <int dim>
  StepSizeLimit
  DilatancyLimit<dim>::limit(const StepStart<dim> &start) const
  {
    const double rate = start.last_sources.max_plastic_rate;
    return {rate > 0 ? this->bound / rate : unlimited, "dilatancy"};
  }



  template <int dim>
  StepSizeLimit
  GrowthLimit<dim>::limit(const StepStart<dim> &start) const
  {
    return {start.previous_step_size > 0 ? this->bound * start.previous_step_size : unlimited,
            "growth"};
  }



  template <int dim>
  StepSizeLimit
  StepSizeController<dim>::next_step_size(const double nominal, const StepStart<dim> &start) const
  {
    StepSizeLimit chosen{nominal, "time step"};
    for (const auto &limiter : limiters)
      if (StepSizeLimit limit = limiter->limit(start); limit.step_size < chosen.step_size)
        chosen = std::move(limit);
    return chosen;
  }

  template class SolidCourantLimit<2>;
  template class FluidCourantLimit<2>;
  template class SolidFractionChangeLimit<2>;
  template class DilatancyLimit<2>;
  template class GrowthLimit<2>;
  template class StepSizeController<2>;
} // namespace dilatant
