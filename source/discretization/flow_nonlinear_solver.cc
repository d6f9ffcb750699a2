#include <dilatant/discretization/flow_nonlinear_solver.h>
#include <dilatant/discretization/forcing_term.h>
#include <dilatant/input_error.h>

#include <cmath>
#include <optional>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  FlowNonlinearSolver<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Two-phase flow");
    prm.declare_entry("Maximum nonlinear iterations",
                      "20",
                      Patterns::Integer(1),
                      "Most nonlinear (Picard or Newton) iterations per "
                      "time step (drag depends on |u_f - u_s|, convection "
                      "on u, the frictional viscosity on |S| and p_s). A "
                      "step that does not converge within them is "
                      "restarted once with damped updates ('Restart "
                      "damping', frictional viscosity only), then cut "
                      "('Time stepping/Maximum step cuts'), and finally "
                      "stops the run.");
    prm.declare_entry("Restart damping",
                      "0.5",
                      Patterns::Double(0., 1.),
                      "With the frictional viscosity ('Solid viscosity "
                      "model = granular rheology'): when the nonlinear "
                      "iterations of a step's flow do not converge within 'Maximum nonlinear "
                      "iterations', they start again from the step's "
                      "first iterate and take only this fraction of each "
                      "update while the relative residual (as in "
                      "'Nonlinear tolerance') is above 'Restart damping "
                      "residual', full updates below it; only if these "
                      "fail too is the step cut. Full Newton updates "
                      "overshoot where the plastic viscosity changes "
                      "fast, e.g. in short first steps from rest. 1: no "
                      "restart. Must be > 0. Units: none.");
    prm.declare_entry("Restart damping residual",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "Relative residual below which the restarted "
                      "iterations take full updates ('Restart damping'). "
                      "Units: none.");
    prm.declare_entry("Picard relaxation",
                      "1.5",
                      Patterns::Double(1., 2.),
                      "With 'Nonlinear scheme = Picard' and the frictional "
                      "viscosity: each update of the iterate is taken w "
                      "times, u_k + w (u* - u_k), u* the solution of the "
                      "system assembled with u_k (the damped restart takes "
                      "'Restart damping' instead). From rest Picard "
                      "converges linearly and slowly (a factor of about "
                      "0.975 per iteration on the Rondon columns): on the "
                      "dense column at 5 mm the first three steps take "
                      "118, 87, 54 iterations at w = 1, 92, 68, 42 at 1.3, "
                      "81, 59, 37 at 1.5, 73, 53, 33 at 1.7, and do not "
                      "converge at 2 (doc/studies/rondon_nonlinear_scheme.md). "
                      "1: plain Picard. Must be < 2. Units: none.");
    prm.declare_entry("Maximum line search steps",
                      "0",
                      Patterns::Integer(0),
                      "With 'Nonlinear scheme = Newton': how often an "
                      "update whose residual (in the system assembled with "
                      "the new iterate, l2 norm) is not below (1 - 1e-4 "
                      "a) times the last one is halved, a the fraction of "
                      "the update taken (backtracking with the Armijo "
                      "test); after the last halving the update is taken "
                      "as it is. Each halving costs an assembly, no solve. "
                      "0: full updates, which converge quadratically on "
                      "the avalanche layer (9, 6, 3 iterations in its "
                      "first steps, 20, 6, 3 with 5 halvings); the Rondon "
                      "columns from rest need 5 with 'Newton tangent "
                      "safety factor' 0.9 (doc/studies/rondon_nonlinear_scheme.md). "
                      "Units: none.");
    prm.declare_entry("Maximum forcing term",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "Inexact linear solves in the nonlinear iterations "
                      "(FGMRES methods of 'Flow solver'): the solve of an "
                      "iteration may stop once its residual is below eta "
                      "times the residual of the iterate it starts from "
                      "(l2 norms), eta this value in the first iteration "
                      "and then Eisenstat and Walker's choice 2 (0.9 times "
                      "the square of the last ratio of residuals, "
                      "safeguarded), at most this value; or at 'Flow "
                      "solver/Relative tolerance'. A kept factorisation then "
                      "serves more solves: on the Rondon columns at 1 cm to "
                      "1 s, 0.1 takes a fifth to a third less wall time "
                      "than exact solves with Picard and with Newton "
                      "(a sixth to an eighth of the factorisations); 0.5 "
                      "takes more iterations for no gain (wall time within "
                      "10 % of 0.1) "
                      "(doc/studies/rondon_nonlinear_scheme.md). 0: every "
                      "solve to the relative tolerance. Must be < 1. "
                      "Units: none.");
    prm.declare_entry("Nonlinear tolerance",
                      "1e-8",
                      Patterns::Double(0.),
                      "Picard iterations stop when the residual of the "
                      "latest iterate, in the system assembled with it, "
                      "is below this fraction of max(|b|, |A u|) (l2 "
                      "norms). Units: none.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  FlowNonlinearSolver<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Two-phase flow");
    max_iterations           = prm.get_integer("Maximum nonlinear iterations");
    tolerance                = prm.get_double("Nonlinear tolerance");
    restart_damping          = prm.get_double("Restart damping");
    restart_damping_residual = prm.get_double("Restart damping residual");
    picard_relaxation        = prm.get_double("Picard relaxation");
    max_line_search_steps    = prm.get_integer("Maximum line search steps");
    max_forcing              = prm.get_double("Maximum forcing term");
    require_entry(picard_relaxation < 2,
                  "Two-phase flow/Picard relaxation",
                  prm.get("Picard relaxation"),
                  "must be < 2 (1: plain Picard)");
    require_entry(max_forcing < 1,
                  "Two-phase flow/Maximum forcing term",
                  prm.get("Maximum forcing term"),
                  "must be < 1 (0: exact linear solves)");
    require_entry(restart_damping > 0,
                  "Two-phase flow/Restart damping",
                  prm.get("Restart damping"),
                  "must be > 0 (1: no restart)");
    prm.leave_subsection();
  }



  namespace
  {
    /** The residual of an iterate in the system assembled with it. */
    struct Residual
    {
      /** |A u - b| (l2, the free DoFs). */
      double norm;
      /** max(|b|, |A u|). */
      double scale;

      double
      relative() const
      {
        return norm / scale;
      }
    };

    /**
     * |A u - b| and its ratio to max(|b|, |A u|) over the DoFs that are not
     * constrained (their rows only hold the constraint, whose values
     * distribute() sets).
     */
    Residual
    residual_of(const TrilinosWrappers::SparseMatrix &A,
                const TrilinosWrappers::MPI::Vector  &u,
                const TrilinosWrappers::MPI::Vector  &b,
                const AffineConstraints<double>      &constraints)
    {
      TrilinosWrappers::MPI::Vector Au(b);
      A.vmult(Au, u);
      TrilinosWrappers::MPI::Vector residual(Au);
      residual -= b;
      TrilinosWrappers::MPI::Vector b_free(b);
      constraints.set_zero(residual);
      constraints.set_zero(Au);
      constraints.set_zero(b_free);
      const double norm = residual.l2_norm();
      return {norm, std::max(b_free.l2_norm(), Au.l2_norm())};
    }

    /**
     * Backtracking along an update (Armijo): an iterate whose residual norm
     * is not below (1 - 1e-4 a) times the norm the update started from, a
     * the fraction of the update taken, is moved back to half that
     * fraction, at most @p max_halvings times; the last is kept as it is.
     */
    class LineSearch
    {
    public:
      explicit LineSearch(const unsigned int max_halvings)
        : max_halvings(max_halvings)
      {}

      bool
      active() const
      {
        return max_halvings > 0;
      }

      /** Before a solve: the iterate the update starts from. */
      void
      begin(const TrilinosWrappers::MPI::Vector &iterate)
      {
        if (max_halvings > 0)
          start = iterate;
      }

      /** After the solve: the new iterate, the full update. */
      void
      end(const TrilinosWrappers::MPI::Vector &iterate)
      {
        if (max_halvings == 0)
          return;
        update = iterate;
        update -= start;
        fraction = 1;
        halvings = 0;
      }

      /**
       * Whether @p iterate, of residual norm @p norm, is replaced by a
       * shorter update (whose constrained entries the caller sets).
       */
      bool
      shortens(const double norm, const double start_norm, TrilinosWrappers::MPI::Vector &iterate)
      {
        if (halvings >= max_halvings || norm <= (1 - 1e-4 * fraction) * start_norm)
          return false;
        fraction /= 2;
        ++halvings;
        iterate = start;
        iterate.add(fraction, update);
        return true;
      }

    private:
      const unsigned int            max_halvings;
      TrilinosWrappers::MPI::Vector start, update;
      double                        fraction = 1;
      unsigned int                  halvings = 0;
    };

    /**
     * Constrained rows hold only a diagonal entry, as large as the cell
     * matrices' (a stiff packing's viscosity), and distribute() has given
     * their entries the constraint's values: at a hanging node that is not
     * the row's own solution (0), and its residual, the diagonal times a
     * velocity, can outweigh the rest of the residual by orders of magnitude,
     * leaving FGMRES at a floor of round-off. Each constrained entry of @p x
     * starts at the solution of its own row instead.
     */
    void
    solve_constrained_rows(const TrilinosWrappers::SparseMatrix &A,
                           const TrilinosWrappers::MPI::Vector  &b,
                           const AffineConstraints<double>      &constraints,
                           TrilinosWrappers::MPI::Vector        &x)
    {
      for (const types::global_dof_index i : x.locally_owned_elements())
        if (constraints.is_constrained(i))
          {
            // distribute_local_to_global() gives every constrained row a
            // nonzero diagonal.
            Assert(A.diag_element(i) != 0, ExcInternalError());
            x[i] = b[i] / A.diag_element(i);
          }
      x.compress(VectorOperation::insert);
    }
  } // namespace



  template <int dim>
  bool
  FlowNonlinearSolver<dim>::iterate_to_convergence(
    FlowSystem<dim>               &system,
    FlowSolver                    &linear_solver,
    const Assembler               &assemble,
    const Problem                 &problem,
    const double                   damping,
    const double                   damped_residual,
    TrilinosWrappers::MPI::Vector &iterate,
    NonlinearSolveReport          &report,
    std::string                   &failure) const
  {
    const AffineConstraints<double> &constraints = system.get_constraints();
    const bool block_preconditioner = linear_solver.needs_block_preconditioner();
    const std::vector<std::vector<bool>> constant_modes =
      block_preconditioner ? system.constant_modes() : std::vector<std::vector<bool>>();
    TrilinosWrappers::MPI::Vector ghosted_iterate = system.make_ghosted_vector();
    ghosted_iterate                               = iterate;
    TrilinosWrappers::MPI::Vector last_iterate;
    double                        residual = 1;
    LineSearch search(problem.line_search ? max_line_search_steps : 0);
    // Inexact solves: FGMRES may stop at this fraction of start_norm, the
    // residual norm of the iterate the update starts from.
    const bool inexact    = problem.nonlinear && max_forcing > 0;
    double     forcing    = 0;
    double     start_norm = 0;
    for (unsigned int k = 0;; ++k)
      {
        // A system that does not depend on the iterate needs one solve.
        if (k > 0 && !problem.nonlinear)
          break;
        assemble(ghosted_iterate);
        const auto &A = system.get_matrix();
        const auto &b = system.get_rhs();

        if (k == 0 && (search.active() || inexact))
          {
            start_norm = residual_of(A, iterate, b, constraints).norm;
            forcing    = inexact ? max_forcing : 0.;
          }
        // Converged when the latest iterate solves the system assembled
        // with it.
        if (k > 0)
          {
            const Residual r = residual_of(A, iterate, b, constraints);
            residual         = r.relative();
            if (r.norm <= tolerance * r.scale)
              break;
            // A shorter update is assembled again, without a solve.
            if (search.shortens(r.norm, start_norm, iterate))
              {
                ++report.line_search_steps;
                constraints.distribute(iterate);
                ghosted_iterate = iterate;
                --k;
                continue;
              }
            if (inexact)
              forcing = next_forcing_term(forcing, r.norm / start_norm, max_forcing);
            start_norm = r.norm;
            if (k == max_iterations)
              {
                failure = "the " + problem.scheme + " iterations of the flow at t = " +
                          format_number(problem.time) + " s did not converge in " +
                          std::to_string(max_iterations) +
                          " iterations (relative residual " + format_number(residual) + ")";
                return false;
              }
          }

        // The update's factor: the restart's damping while its residual
        // is large, else the over-relaxation of Picard on the frictional
        // viscosity (from the second iteration, when a residual is known).
        const double factor = damping < 1 ? (residual > damped_residual ? damping : 1.) :
                              problem.relaxed_updates && k > 0 ? picard_relaxation :
                                                                  1.;
        if (factor != 1)
          last_iterate = iterate;
        search.begin(iterate);
        std::optional<TimerOutput::Scope> scope;
        if (problem.timer != nullptr)
          scope.emplace(*problem.timer, "flow linear solves");
        solve_constrained_rows(A, b, constraints, iterate);
        const SolverReport solve = linear_solver.solve(
          A,
          iterate,
          b,
          block_preconditioner ? &system.get_block_preconditioner() : nullptr,
          constant_modes,
          forcing * start_norm);
        scope.reset();
        if (factor != 1)
          iterate.sadd(factor, 1 - factor, last_iterate);
        constraints.distribute(iterate);
        search.end(iterate);
        ghosted_iterate = iterate;
        ++report.nonlinear_iterations;
        report.linear_iterations += solve.iterations;
        report.factorizations += solve.factorised ? 1 : 0;
        report.solver = solve.solver;
        if (!std::isfinite(iterate.l2_norm()))
          {
            failure = "the flow solution at t = " + format_number(problem.time) +
                      " s is not finite";
            return false;
          }
      }
    return true;
  }



  template <int dim>
  NonlinearSolveReport
  FlowNonlinearSolver<dim>::solve(FlowSystem<dim>               &system,
                                  FlowSolver                    &linear_solver,
                                  const Assembler               &assemble,
                                  const Problem                 &problem,
                                  TrilinosWrappers::MPI::Vector &iterate) const
  {
    system.get_constraints().distribute(iterate);
    const TrilinosWrappers::MPI::Vector first_iterate = iterate;
    NonlinearSolveReport                report;
    std::string                         failure;
    bool converged = iterate_to_convergence(
      system, linear_solver, assemble, problem, 1., 0., iterate, report, failure);
    if (!converged && restart_damping < 1 && problem.damped_restart)
      {
        iterate = first_iterate;
        std::string restart_failure;
        converged        = iterate_to_convergence(system,
                                           linear_solver,
                                           assemble,
                                           problem,
                                           restart_damping,
                                           restart_damping_residual,
                                           iterate,
                                           report,
                                           restart_failure);
        report.restarted = true;
        failure += ", nor when restarted with damped updates: " + restart_failure;
      }
    if (!converged)
      throw std::runtime_error(failure +
                               "; see 'Two-phase flow/Maximum nonlinear "
                               "iterations'" +
                               (report.restarted ? " and 'Restart damping'." : "."));
    return report;
  }

  template class FlowNonlinearSolver<2>;
} // namespace dilatant
