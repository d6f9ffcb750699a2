#ifndef dilatant_postprocess_postprocessor_h
#define dilatant_postprocess_postprocessor_h

#include <dilatant/discretization/flow_nonlinear_solver.h>
#include <dilatant/discretization/flow_power_budget.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/output/statistics.h>
#include <dilatant/physics/granular_rheology.h>
#include <dilatant/scene/granular_state.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>
#include <vector>

namespace dilatant
{
  template <int dim>
  class TwoPhaseFlow;
  template <int dim>
  class Probes;
  template <int dim>
  class ReferenceSolution;
  struct DepositSettings;

  /** What the flow solves of one time step did, over its coupling passes. */
  struct FlowStepReport : NonlinearSolveReport
  {
    /** Whether the step solved the flow (not at t = 0 with inertia). */
    bool solved = false;
    /** Flow and transport passes of the step, and the last change. */
    unsigned int coupling_passes = 1;
    double       coupling_change = 0;
    /** The power of each term on the solution ('Report power budget'; of
     *  the last pass), 0 without a solve. */
    FlowPowerBudget power;

    /** Add the iterations of a further coupling pass. */
    void
    add_pass(const NonlinearSolveReport &pass)
    {
      nonlinear_iterations += pass.nonlinear_iterations;
      linear_iterations += pass.linear_iterations;
      factorizations += pass.factorizations;
      restarted = restarted || pass.restarted;
      line_search_steps += pass.line_search_steps;
    }
  };
  /** The state after a recorded step, and what the step did. */
  template <int dim>
  struct StepRecord
  {
    unsigned int step;
    double       time;
    double       step_size;
    const FlowSystem<dim> &flow_system;
    /** The flow solution as shown (pressure at zero mean where no boundary
     *  sets its level), ghosted. */
    const dealii::TrilinosWrappers::MPI::Vector &flow;
    const FlowStepReport                        &flow_report;
    const TransportSystem<dim>                  &transport_system;
    const TransportReport                       &transport;
    /** What limited the step size ("-" at step 0). */
    const std::string                           &step_limit;
    const GranularState<dim>                    &granular;
    const GranularSourceReport                  &sources;
    const physics::GranularRheology             &law;
  };

  /**
   * A postprocessor of the time steps: it adds its own columns to the
   * statistics and writes its own lines of the log. The Simulator keeps
   * those the scene needs and runs them in order after every step.
   */
  template <int dim>
  class Postprocessor
  {
  public:
    virtual ~Postprocessor() = default;

    /**
     * Add this postprocessor's values of the step to @p statistics and
     * write its lines (whole lines, or none) to @p log. The log keeps its
     * number format from line to line: a line sets the format it needs.
     */
    virtual void
    execute(const StepRecord<dim>      &record,
            Statistics                 &statistics,
            dealii::ConditionalOStream &log) = 0;

    /**
     * The cell fields (ghosted, the layout of phi) this postprocessor
     * keeps from step to step; they move with the mesh when it is adapted.
     */
    virtual std::vector<dealii::TrilinosWrappers::MPI::Vector *>
    kept_cell_fields()
    {
      return {};
    }
  };
  /**
   * The postprocessors a scene needs, in the order of the log: the flow
   * solve always; the transport with 'Transport solid fraction'; the
   * probes where points are listed; the packing with dilatancy, p_ss or the
   * contact pressure; the reference errors with a 'Reference solution';
   * the power budget with 'Two-phase flow/Report power budget';
   * the deposit front and profiles with 'Deposit/Report front' or
   * 'Deposit/Profile times' (@p deposit: its settings; the profiles go to
   * @p output_directory).
   */
  template <int dim>
  std::vector<std::unique_ptr<Postprocessor<dim>>>
  create_postprocessors(const TwoPhaseFlow<dim>       &flow,
                        const GranularState<dim>      &granular,
                        const Probes<dim>             &probes,
                        const ReferenceSolution<dim>  &reference,
                        const double                   initial_plastic_fraction,
                        const DepositSettings         &deposit,
                        const std::string             &output_directory);
} // namespace dilatant

#endif
