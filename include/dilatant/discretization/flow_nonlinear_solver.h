#ifndef dilatant_discretization_flow_nonlinear_solver_h
#define dilatant_discretization_flow_nonlinear_solver_h

#include <dilatant/discretization/flow_solver.h>
#include <dilatant/discretization/flow_system.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <string>

namespace dilatant
{
  /** What the nonlinear iterations of one flow solve did. */
  struct NonlinearSolveReport
  {
    unsigned int nonlinear_iterations = 0;
    unsigned int linear_iterations    = 0;
    unsigned int factorizations       = 0;
    /** The linear solver of the last iteration ("MUMPS", ...). */
    std::string solver;
    /** Whether the iterations were restarted with damped updates. */
    bool restarted = false;
    /** Halvings of updates by the line search (each an assembly). */
    unsigned int line_search_steps = 0;
  };

  /**
   * The nonlinear (Picard or Newton) iterations of the flow system of one
   * time step: assemble with the iterate, test the residual of the iterate
   * in that system, solve for the next iterate. Iterations that do not
   * converge start once more from the first iterate with damped updates
   * (where the caller allows it); Newton updates are shortened by a line
   * search. Entries of subsection "Two-phase flow": 'Maximum nonlinear
   * iterations', 'Nonlinear tolerance', 'Restart damping', 'Restart damping
   * residual', 'Picard relaxation', 'Maximum line search steps', 'Maximum
   * forcing term'.
   */
  template <int dim>
  class FlowNonlinearSolver
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Assembles the flow system with the ghosted iterate. */
    using Assembler = std::function<void(const dealii::TrilinosWrappers::MPI::Vector &)>;

    /** What one solve iterates on, and how. */
    struct Problem
    {
      /** The name of the iterations in messages: "Picard" or "Newton". */
      std::string scheme = "Picard";
      /** Whether the system depends on the iterate (else one solve). */
      bool nonlinear = true;
      /** Whether non-converged iterations restart with damped updates. */
      bool damped_restart = false;
      /** Whether the updates are over-relaxed by 'Picard relaxation'
       *  (Picard iterations on the frictional viscosity). */
      bool relaxed_updates = false;
      /** Whether updates are halved until the residual falls
       *  ('Maximum line search steps'; Newton). */
      bool line_search = false;
      /** The time the step ends at (s), for messages. */
      double time = 0;
      /** If set, times the linear solves ("flow linear solves"). */
      dealii::TimerOutput *timer = nullptr;
    };

    /**
     * Iterate from @p iterate (owned entries; its constrained entries are
     * set by the system's constraints) to the solution of the system that
     * @p assemble builds with it. Throws std::runtime_error, naming the
     * entries to change, if the iterations do not converge or the iterate
     * is not finite; @p iterate is then undefined.
     */
    NonlinearSolveReport
    solve(FlowSystem<dim>                       &system,
          FlowSolver                            &linear_solver,
          const Assembler                       &assemble,
          const Problem                         &problem,
          dealii::TrilinosWrappers::MPI::Vector &iterate) const;

    unsigned int max_iterations           = 20;
    double       tolerance                = 1e-8;
    /**
     * Restarted iterations scale each update by restart_damping while the
     * relative residual exceeds restart_damping_residual (full updates
     * below it). 1: no restart.
     */
    double restart_damping          = 0.5;
    double restart_damping_residual = 0.1;
    /** Factor w of each update, u_k + w (u* - u_k), in the iterations of
     *  a Problem with relaxed_updates but for the damped restart. */
    double picard_relaxation = 1.5;
    /** Most halvings of one update by the line search. */
    unsigned int max_line_search_steps = 0;
    /** Largest forcing term of the inexact linear solves (0: exact). */
    double max_forcing = 0.1;

  private:
    /**
     * Iterations from @p iterate, each update scaled by @p damping while
     * the relative residual is above @p damped_residual, or with
     * @p damping = 1 by picard_relaxation where the Problem asks for it:
     * whether they converged; if not, why in @p failure.
     */
    bool
    iterate_to_convergence(FlowSystem<dim>                       &system,
                           FlowSolver                            &linear_solver,
                           const Assembler                       &assemble,
                           const Problem                         &problem,
                           const double                           damping,
                           const double                           damped_residual,
                           dealii::TrilinosWrappers::MPI::Vector &iterate,
                           NonlinearSolveReport                  &report,
                           std::string                           &failure) const;
  };
} // namespace dilatant

#endif
