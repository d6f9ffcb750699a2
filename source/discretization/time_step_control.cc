#include <dilatant/discretization/time_step_control.h>
#include <dilatant/input_error.h>

#include <algorithm>

namespace dilatant
{
  using namespace dealii;

  void
  TimeStepControl::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    {
      prm.declare_entry("End time",
                        "1",
                        Patterns::Double(0.),
                        "Simulated time after gate removal at which the run "
                        "stops; 0 writes the initial state only. Units: s.");
      prm.declare_entry("Time step",
                        "0.01",
                        Patterns::Double(0.),
                        "Time step size; the last step is shortened to end "
                        "exactly at the end time. Must be > 0. Units: s.");
    }
    prm.leave_subsection();
  }



  void
  TimeStepControl::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    {
      end_time  = prm.get_double("End time");
      step_size = prm.get_double("Time step");
      require_entry(step_size > 0,
                    "Time stepping/Time step",
                    prm.get("Time step"),
                    "it must be > 0 s");
    }
    prm.leave_subsection();
  }



  bool
  TimeStepControl::finished(const double time) const
  {
    // Round-off in summing steps must not add a sliver of a step at the end.
    return time >= end_time - 1e-9 * step_size;
  }



  double
  TimeStepControl::next_step_size(const double time) const
  {
    const double remaining = end_time - time;
    // Take the remainder in one step when a full step would leave a sliver.
    return remaining < step_size * (1 + 1e-9) ? remaining : step_size;
  }
} // namespace dilatant
