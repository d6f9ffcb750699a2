#include <dilatant/discretization/flow_solver.h>

#include <Amesos_Mumps.h>
#include <Epetra_LinearProblem.h>
#include <Teuchos_ParameterList.hpp>

#include <stdexcept>
#include <string>

namespace dilatant
{
  using namespace dealii;

  void
  FlowSolver::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow solver");
    {
      prm.declare_entry("Method",
                        "direct",
                        Patterns::Selection("direct"),
                        "Linear solver of the monolithic (u_s, u_f, p) "
                        "system. 'direct': sparse LU factorisation by MUMPS "
                        "(Trilinos Amesos), robust for any drag and viscosity "
                        "contrast.");
    }
    prm.leave_subsection();
  }



  void
  FlowSolver::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow solver");
    method = prm.get("Method");
    prm.leave_subsection();
  }



  SolverReport
  FlowSolver::solve(const TrilinosWrappers::SparseMatrix &A,
                    TrilinosWrappers::MPI::Vector        &x,
                    const TrilinosWrappers::MPI::Vector  &b)
  {
    SolverReport report;
    report.solver = "MUMPS";

    // Amesos is called directly (not through deal.II's SolverDirect) to set
    // the MUMPS workspace: strongly drag-coupled systems pivot a lot and
    // overflow the default estimate (INFOG(1) = -9). The factorisation
    // refers to A and must not outlive this call.
    Epetra_LinearProblem problem(
      const_cast<Epetra_CrsMatrix *>(&A.trilinos_matrix()),
      &x.trilinos_vector(),
      const_cast<Epetra_MultiVector *>(
        static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
    int workspace_increase = 200; // percent over MUMPS's estimate
    for (unsigned int attempt = 0;; ++attempt)
      {
        Amesos_Mumps           mumps(problem);
        Teuchos::ParameterList quiet;
        quiet.set("OutputLevel", 0); // failures are reported by the exception
        mumps.SetParameters(quiet);
        mumps.SetICNTL(14, workspace_increase);
        int error = mumps.SymbolicFactorization();
        if (error == 0)
          error = mumps.NumericFactorization();
        if (error == 0)
          error = mumps.Solve();
        if (error == 0)
          break;
        // -9 and -8 are workspace shortfalls: retry with four times more.
        const int infog1 = mumps.GetINFOG()[0];
        if ((infog1 != -9 && infog1 != -8) || attempt == 3)
          throw std::runtime_error("The MUMPS factorisation of the flow system "
                                   "failed with INFOG(1) = " +
                                   std::to_string(infog1) + ".");
        workspace_increase *= 4;
      }

    TrilinosWrappers::MPI::Vector residual(b);
    A.vmult(residual, x);
    residual -= b;
    const double norm_b      = b.l2_norm();
    report.relative_residual = norm_b > 0 ? residual.l2_norm() / norm_b :
                                            residual.l2_norm();
    return report;
  }
} // namespace dilatant
