#ifndef dilatant_simulator_flow_step_report_h
#define dilatant_simulator_flow_step_report_h

#include <dilatant/discretization/flow_nonlinear_solver.h>

namespace dilatant
{
  /** What the flow solves of one time step did, over its coupling passes. */
  struct FlowStepReport : NonlinearSolveReport
  {
    /** Whether the step solved the flow (not at t = 0 with inertia). */
    bool solved = false;
    /** Flow and transport passes of the step, and the last change. */
    unsigned int coupling_passes = 1;
    double       coupling_change = 0;

    /** Add the iterations of a further coupling pass. */
    void
    add_pass(const NonlinearSolveReport &pass)
    {
      nonlinear_iterations += pass.nonlinear_iterations;
      linear_iterations += pass.linear_iterations;
      factorizations += pass.factorizations;
      restarted = restarted || pass.restarted;
    }
  };
} // namespace dilatant

#endif
