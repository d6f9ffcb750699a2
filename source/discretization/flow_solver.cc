#include <dilatant/discretization/flow_solver.h>

#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <Amesos_Mumps.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_Vector.h>
#include <Teuchos_ParameterList.hpp>

#include <stdexcept>
#include <string>

namespace dilatant
{
  using namespace dealii;

  /**
   * A MUMPS factorisation that can be applied to many right-hand sides.
   * It keeps its own copy of the matrix: Amesos refers to the matrix during
   * the solves, and the flow system reassembles (or, after refinement,
   * replaces) its matrix while the factorisation is still in use.
   */
  class FlowSolver::Factorization
  {
  public:
    explicit Factorization(const Epetra_CrsMatrix &A)
      : matrix(A)
      , solution(A.DomainMap())
      , right_hand_side(A.RangeMap())
      , problem(&matrix, &solution, &right_hand_side)
    {
      // Amesos is called directly (not through deal.II's SolverDirect) to
      // set the MUMPS workspace: strongly drag-coupled systems pivot a lot
      // and overflow the default estimate (INFOG(1) = -9).
      int workspace_increase = 200; // percent over MUMPS's estimate
      for (unsigned int attempt = 0;; ++attempt)
        {
          mumps = std::make_unique<Amesos_Mumps>(problem);
          Teuchos::ParameterList quiet;
          quiet.set("OutputLevel", 0); // failures are reported below
          mumps->SetParameters(quiet);
          mumps->SetICNTL(14, workspace_increase);
          int error = mumps->SymbolicFactorization();
          if (error == 0)
            error = mumps->NumericFactorization();
          if (error == 0)
            break;
          // -9 and -8 are workspace shortfalls: retry with four times more.
          const int infog1 = mumps->GetINFOG()[0];
          if ((infog1 != -9 && infog1 != -8) || attempt == 3)
            throw std::runtime_error(
              "The MUMPS factorisation of the flow system failed with "
              "INFOG(1) = " +
              std::to_string(infog1) + ".");
          workspace_increase *= 4;
        }
    }

    bool
    fits(const Epetra_CrsMatrix &A) const
    {
      return A.RowMap().SameAs(matrix.RowMap());
    }

    /** Memory MUMPS allocated for the factorisation, all ranks (MB). */
    double
    memory_mb() const
    {
      return mumps->GetINFOG()[21]; // INFOG(22)
    }

    /** dst = (factorised matrix)^-1 src. */
    void
    vmult(TrilinosWrappers::MPI::Vector       &dst,
          const TrilinosWrappers::MPI::Vector &src) const
    {
      right_hand_side = *src.trilinos_vector()(0);
      if (mumps->Solve() != 0)
        throw std::runtime_error("The MUMPS solve of the flow system failed "
                                 "with INFOG(1) = " +
                                 std::to_string(mumps->GetINFOG()[0]) + ".");
      *dst.trilinos_vector()(0) = solution;
    }

  private:
    Epetra_CrsMatrix              matrix;
    mutable Epetra_Vector         solution;
    mutable Epetra_Vector         right_hand_side;
    Epetra_LinearProblem          problem;
    std::unique_ptr<Amesos_Mumps> mumps;
  };



  FlowSolver::FlowSolver()  = default;
  FlowSolver::~FlowSolver() = default;



  void
  FlowSolver::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow solver");
    {
      prm.declare_entry(
        "Method",
        "direct",
        Patterns::Selection(
          "direct|FGMRES with reused factorization|FGMRES with block AMG"),
        "Linear solver of the monolithic (u_s, u_f, p) system. 'direct': "
        "sparse LU factorisation by MUMPS (Trilinos Amesos) of every matrix, "
        "robust for any drag and viscosity contrast. 'FGMRES with reused "
        "factorization': FGMRES preconditioned by the MUMPS factorisation of "
        "an earlier matrix of the Picard iterations and time steps; "
        "refactorised when a solve needs more than 'Refactorization "
        "threshold' iterations or the mesh changed; a solve those factors "
        "have not finished after twice that many goes on with its own, and the "
        "next 2 solves (4, 8, ... 64 after give-ups in a row) factorise their own "
        "matrix at once. 'FGMRES with "
        "block AMG' (experimental): one AMG V-cycle on a block-diagonal "
        "matrix (velocity block; pressure mass + Darcy Laplacian); converges "
        "only for weak drag, see doc/flow_solvers.md.");
      prm.declare_entry("Relative tolerance",
                        "1e-10",
                        Patterns::Double(0., 1.),
                        "FGMRES stops when the l2 norm of the residual is "
                        "below this fraction of that of the right-hand "
                        "side. The momentum rows dominate that norm: at "
                        "1e-8 the pressure of the manufactured solution "
                        "was 10 times less accurate than its "
                        "discretisation error (doc/flow_solvers.md). Units: "
                        "none.");
      prm.declare_entry("Maximum iterations",
                        "200",
                        Patterns::Integer(1),
                        "Most FGMRES iterations of one solve (also the size "
                        "of its Krylov basis).");
      prm.declare_entry("Refactorization threshold",
                        "10",
                        Patterns::Integer(1),
                        "With the reused factorisation: a solve that needs "
                        "more FGMRES iterations than this makes the next "
                        "solve factorise its own matrix.");
    }
    prm.leave_subsection();
  }



  void
  FlowSolver::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow solver");
    method                    = prm.get("Method");
    relative_tolerance        = prm.get_double("Relative tolerance");
    max_iterations            = prm.get_integer("Maximum iterations");
    refactorization_threshold = prm.get_integer("Refactorization threshold");
    prm.leave_subsection();
  }



  bool
  FlowSolver::needs_block_preconditioner() const
  {
    return method == "FGMRES with block AMG";
  }



  void
  FlowSolver::clear()
  {
    factorization.reset();
    refactorize_next           = false;
    fresh_solves_left          = 0;
    fresh_solves_after_give_up = 0;
  }



  namespace
  {
    double
    relative_residual(const TrilinosWrappers::SparseMatrix &A,
                      const TrilinosWrappers::MPI::Vector  &x,
                      const TrilinosWrappers::MPI::Vector  &b)
    {
      TrilinosWrappers::MPI::Vector residual(b);
      A.vmult(residual, x);
      residual -= b;
      const double norm_b = b.l2_norm();
      return norm_b > 0 ? residual.l2_norm() / norm_b : residual.l2_norm();
    }

    /** FGMRES on A x = b to the larger of @p tolerance |b| and
     *  @p residual_target; returns the iteration count or throws. */
    template <typename Preconditioner>
    unsigned int
    fgmres(const TrilinosWrappers::SparseMatrix &A,
           TrilinosWrappers::MPI::Vector        &x,
           const TrilinosWrappers::MPI::Vector  &b,
           const Preconditioner                 &preconditioner,
           const double                          tolerance,
           const unsigned int                    max_iterations,
           const double                          residual_target)
    {
      SolverControl control(max_iterations,
                            std::max(tolerance * b.l2_norm(), residual_target),
                            false,
                            false);
      SolverFGMRES<TrilinosWrappers::MPI::Vector> solver(
        control,
        SolverFGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(
          std::max(max_iterations, 2u)));
      solver.solve(A, x, b, preconditioner);
      return control.last_step();
    }
  } // namespace



  SolverReport
  FlowSolver::solve(const TrilinosWrappers::SparseMatrix   &A,
                    TrilinosWrappers::MPI::Vector          &x,
                    const TrilinosWrappers::MPI::Vector    &b,
                    const TrilinosWrappers::SparseMatrix   *block_preconditioner,
                    const std::vector<std::vector<bool>>   &constant_modes,
                    const double                            residual_target)
  {
    SolverReport report;
    if (method == "direct")
      {
        report.solver = "MUMPS";
        const Factorization lu(A.trilinos_matrix());
        lu.vmult(x, b);
        report.factorised              = true;
        report.factorization_memory_mb = lu.memory_mb();
      }
    else if (method == "FGMRES with reused factorization")
      {
        report.solver = "FGMRES/MUMPS";
        const bool fresh = fresh_solves_left > 0;
        if (fresh)
          --fresh_solves_left;
        if (!factorization || refactorize_next || fresh ||
            !factorization->fits(A.trilinos_matrix()))
          {
            factorization.reset(); // free the old factors first
            factorization = std::make_unique<Factorization>(A.trilinos_matrix());
            report.factorised = true;
            refactorize_next  = false;
          }
        // The factors of an earlier matrix get at most twice the threshold
        // of iterations: where the matrix has drifted too far from them
        // they do not converge at all (2.5 mm Rondon cells), and the solve
        // goes on from its iterate with the factors of its own matrix.
        const unsigned int reused_iterations =
          report.factorised ? max_iterations :
                              std::min(max_iterations, 2 * refactorization_threshold);
        try
          {
            report.iterations = fgmres(A, x, b, *factorization,
                                       relative_tolerance, reused_iterations, residual_target);
          }
        catch (const SolverControl::NoConvergence &)
          {
            if (report.factorised)
              throw std::runtime_error(
                "FGMRES preconditioned by the factorisation of the same "
                "matrix did not converge.");
            // Where the kept factors keep failing (the matrix changes too
            // much from step to step), trying them is wasted work: the
            // next 2, 4, 8, ... (at most 64) solves factorise their own
            // matrix straight away, until kept factors succeed again.
            fresh_solves_after_give_up =
              std::min(64u, std::max(2u, 2 * fresh_solves_after_give_up));
            fresh_solves_left = fresh_solves_after_give_up;
            factorization.reset();
            factorization = std::make_unique<Factorization>(A.trilinos_matrix());
            report.factorised = true;
            report.iterations = reused_iterations +
                                fgmres(A, x, b, *factorization,
                                       relative_tolerance, max_iterations, residual_target);
          }
        if (!report.factorised)
          fresh_solves_after_give_up = 0; // the kept factors did it
        if (report.iterations > refactorization_threshold)
          refactorize_next = true;
        report.factorization_memory_mb = factorization->memory_mb();
      }
    else
      {
        report.solver = "FGMRES/AMG";
        if (block_preconditioner == nullptr)
          throw std::logic_error("The block AMG method needs its matrix.");
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = true;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        data.constant_modes        = constant_modes;
        TrilinosWrappers::PreconditionAMG amg;
        amg.initialize(*block_preconditioner, data);
        try
          {
            report.iterations =
              fgmres(A, x, b, amg, relative_tolerance, max_iterations, residual_target);
          }
        catch (const SolverControl::NoConvergence &e)
          {
            throw std::runtime_error(
              "FGMRES with block AMG did not converge in " +
              std::to_string(e.last_step) + " iterations (residual " +
              std::to_string(e.last_residual) +
              "); this experimental method converges only for weak drag "
              "(doc/flow_solvers.md), use 'direct'.");
          }
      }
    report.relative_residual = relative_residual(A, x, b);
    return report;
  }
} // namespace dilatant
