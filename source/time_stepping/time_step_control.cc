#include <dilatant/time_stepping/time_step_control.h>
#include <dilatant/input_error.h>

#include <algorithm>
#include <cmath>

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
                        "Largest time step size; a step is shorter where the "
                        "Courant number of the solid transport asks for it, "
                        "and the last one ends exactly at the end time. Must "
                        "be > 0. Units: s.");
      prm.declare_entry("Maximum Courant number",
                        "0.5",
                        Patterns::Double(0., 1.),
                        "Steps are cut so that the solid moves at most this "
                        "fraction of a cell per step (Courant number of the "
                        "upwind transport of phi, which stays non-negative "
                        "up to 1), and the fluid and the relative velocity "
                        "u_f - u_s at most this fraction of the smallest "
                        "cell (at the largest nodal speeds of the last "
                        "step). Units: none.");
      prm.declare_entry("Maximum step growth",
                        "1.2",
                        Patterns::Double(1.),
                        "A step is at most this factor longer than the "
                        "previous one, so that a step after a short one "
                        "(a cut, a Courant-limited start) does not jump to "
                        "rates the last step has not seen. Units: none.");
      prm.declare_entry("Maximum solid fraction change",
                        "0.05",
                        Patterns::Double(0.),
                        "The step is cut so that phi of a cell changes by "
                        "at most this per step, at the rate of the last "
                        "step. Units: none.");
      prm.declare_entry("Maximum plastic fraction change",
                        "1e-3",
                        Patterns::Double(0.),
                        "With 'Two-phase flow/Dilatancy': the step is cut so "
                        "that phi_pl changes by at most this fraction of "
                        "itself, |delta| |S| dt, at the rates of the last "
                        "step (the contact pressure of the step takes the "
                        "change at those rates, linearised; the limit bounds "
                        "the error of the lagged rate). Units: none.");
      prm.declare_entry("Maximum step cuts",
                        "4",
                        Patterns::Integer(0, 20),
                        "A step whose flow solve fails (Picard iterations "
                        "that do not converge, a solver failure) is repeated "
                        "from its start with half the step size, at most "
                        "this many times; then the run stops after writing "
                        "its last good state.");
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
      max_courant_number = prm.get_double("Maximum Courant number");
      max_step_cuts      = prm.get_integer("Maximum step cuts");
      max_plastic_change = prm.get_double("Maximum plastic fraction change");
      max_solid_fraction_change = prm.get_double("Maximum solid fraction change");
      max_step_growth           = prm.get_double("Maximum step growth");
      require_entry(max_courant_number > 0,
                    "Time stepping/Maximum Courant number",
                    prm.get("Maximum Courant number"),
                    "it must be > 0");
      require_entry(step_size > 0,
                    "Time stepping/Time step",
                    prm.get("Time step"),
                    "it must be > 0 s");
    }
    prm.leave_subsection();
  }



  namespace
  {
    // Round-off in summing steps must not add a sliver of a step at a
    // target time: it grows with the number of steps, i.e. with the
    // target time over the step.
    double
    slack(const double step_size, const double target)
    {
      return 1e-9 * std::max(step_size, std::abs(target));
    }
  } // namespace



  bool
  TimeStepControl::finished(const double time) const
  {
    return time >= end_time - slack(step_size, end_time);
  }



  double
  TimeStepControl::next_step_size(const double time) const
  {
    // Before t = 0 (a settling stage) steps end exactly at t = 0.
    const double target    = time < -1e-9 * step_size ? 0. : end_time;
    const double remaining = target - time;
    // Take the remainder in one step when a full step would leave a sliver.
    return remaining < step_size + slack(step_size, target) ? remaining :
                                                              step_size;
  }
} // namespace dilatant
