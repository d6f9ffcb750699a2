#ifndef dilatant_time_stepping_time_step_control_h
#define dilatant_time_stepping_time_step_control_h

#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /**
   * Length of the simulated interval and the step size. The last step is
   * shortened so that the run ends exactly at the end time.
   */
  class TimeStepControl
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Has the run reached the end time (to round-off)? */
    bool
    finished(const double time) const;

    /** The step to take from @p time. */
    double
    next_step_size(const double time) const;

    double end_time           = 0;
    double step_size          = 0;
    double       max_courant_number = 0.5;
    unsigned int max_step_cuts      = 4;
    double       max_plastic_change = 1e-3;
    double       max_solid_fraction_change = 0.05;
    double       max_step_growth           = 1.2;
  };
} // namespace dilatant

#endif
