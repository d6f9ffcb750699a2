#include <dilatant/discretization/flow_speeds.h>
#include <dilatant/postprocess/flow_statistics.h>

#include <iomanip>

namespace dilatant
{
  template <int dim>
  void
  FlowStatistics<dim>::execute(const StepRecord<dim>      &record,
                               Statistics                 &statistics,
                               dealii::ConditionalOStream &log)
  {
    const FlowStepReport &flow = record.flow_report;
    const FlowSpeeds speeds = max_speeds(record.flow_system.get_dof_handler(), record.flow);
    statistics.add("Nonlinear iterations",
                   static_cast<unsigned long long>(flow.nonlinear_iterations));
    if (iterated_coupling)
      statistics.add("Coupling passes", static_cast<unsigned long long>(flow.coupling_passes));
    statistics.add("Linear solver iterations",
                   static_cast<unsigned long long>(flow.linear_iterations));
    statistics.add("MUMPS factorizations", static_cast<unsigned long long>(flow.factorizations));
    statistics.add("Max solid speed (m/s)", speeds.solid);
    statistics.add("Max fluid speed (m/s)", speeds.fluid);

    if (!flow.solved)
      return;
    log << "      flow: " << flow.nonlinear_iterations << " " << scheme << ", " << flow.solver;
    if (flow.solver != "MUMPS")
      log << " " << flow.linear_iterations << " iterations";
    log << ", " << flow.factorizations << " factorizations";
    if (flow.line_search_steps > 0)
      log << ", " << flow.line_search_steps << " line-search halvings";
    if (flow.restarted)
      log << " (restarted with damped updates)";
    log << std::scientific << std::setprecision(4) << "; max |u_s| = " << speeds.solid
        << " m/s, max |u_f| = " << speeds.fluid << " m/s" << std::defaultfloat << std::endl;
    if (iterated_coupling && record.step > 0)
      log << "      coupling: " << flow.coupling_passes
          << " passes of flow and transport, last change of phi, phi_pl "
          << "relative to the step's " << std::scientific << std::setprecision(2)
          << flow.coupling_change << std::defaultfloat << std::endl;
  }

  template class FlowStatistics<2>;
} // namespace dilatant
