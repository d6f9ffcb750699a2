#ifndef dilatant_discretization_flow_solver_h
#define dilatant_discretization_flow_solver_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>

namespace dilatant
{
  /** What a solve did: the solver and the final relative residual. */
  struct SolverReport
  {
    std::string  solver;
    double       relative_residual = 0;
  };

  /**
   * Linear solver of the monolithic flow system. "direct": a sparse LU
   * factorisation by MUMPS through Trilinos Amesos, for every matrix.
   */
  class FlowSolver
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Solve A x = b; x holds owned entries only. */
    SolverReport
    solve(const dealii::TrilinosWrappers::SparseMatrix &A,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b);

    std::string method = "direct";
  };
} // namespace dilatant

#endif
