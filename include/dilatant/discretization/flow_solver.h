#ifndef dilatant_discretization_flow_solver_h
#define dilatant_discretization_flow_solver_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>
#include <vector>

namespace dilatant
{
  /** What a solve did. */
  struct SolverReport
  {
    /** "MUMPS", "FGMRES/MUMPS" or "FGMRES/AMG". */
    std::string  solver;
    /** Krylov iterations (0 for the direct solver). */
    unsigned int iterations = 0;
    /** Whether this solve computed a new MUMPS factorisation. */
    bool         factorised = false;
    /** MUMPS memory of the factorisation in use, all ranks (MB, INFOG(22)). */
    double       factorization_memory_mb = 0;
    double       relative_residual = 0;
  };

  /**
   * Linear solver of the monolithic flow system, from subsection
   * "Flow solver":
   *  - "direct": sparse LU factorisation by MUMPS (Trilinos Amesos) of every
   *    matrix;
   *  - "FGMRES with reused factorization": FGMRES preconditioned by the MUMPS
   *    factorisation of an earlier matrix, refactorised when the iteration
   *    count passes a threshold or the mesh changed;
   *  - "FGMRES with block AMG" (experimental): FGMRES preconditioned by one
   *    AMG V-cycle on a block-diagonal matrix (velocity block, pressure Schur
   *    complement approximation), see doc/flow_solvers.md.
   */
  class FlowSolver
  {
  public:
    FlowSolver();
    ~FlowSolver();

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Whether solve() needs the block-diagonal preconditioner matrix. */
    bool
    needs_block_preconditioner() const;

    /**
     * Solve A x = b; x holds owned entries only and is the initial guess of
     * the iterative methods. @p block_preconditioner and @p constant_modes
     * (per component, as DoFTools::extract_constant_modes gives them) are
     * used by the block AMG method only. FGMRES may also stop once |b - A x|
     * is below @p residual_target (l2; 0: only the relative tolerance
     * counts). Throws std::runtime_error if the solve fails.
     */
    SolverReport
    solve(const dealii::TrilinosWrappers::SparseMatrix &A,
          dealii::TrilinosWrappers::MPI::Vector        &x,
          const dealii::TrilinosWrappers::MPI::Vector  &b,
          const dealii::TrilinosWrappers::SparseMatrix *block_preconditioner =
            nullptr,
          const std::vector<std::vector<bool>> &constant_modes  = {},
          const double                          residual_target = 0);

    /** Forget a kept factorisation (e.g. after the mesh changed). */
    void
    clear();

    std::string  method                      = "direct";
    double       relative_tolerance          = 1e-10;
    unsigned int max_iterations              = 200;
    unsigned int refactorization_threshold   = 20;

  private:
    class Factorization;
    std::unique_ptr<Factorization> factorization;
    bool                           refactorize_next = false;
    /** Solves that factorise their own matrix without trying the kept
     *  factors, and how many the next give-up on kept factors sets. */
    unsigned int fresh_solves_left = 0;
    unsigned int fresh_solves_after_give_up = 0;
  };
} // namespace dilatant

#endif
