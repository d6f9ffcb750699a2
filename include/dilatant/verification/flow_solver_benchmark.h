#ifndef dilatant_verification_flow_solver_benchmark_h
#define dilatant_verification_flow_solver_benchmark_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <mpi.h>

#include <ostream>
#include <vector>

namespace dilatant
{
  /**
   * Wall time of the flow solvers on a bed-like two-phase system (a solid
   * fraction front 0.6 -> 1e-3 across the unit square, Engelund-like drag
   * growing as phi^3, solid viscosity proportional to phi) on a sequence of
   * uniform meshes: a fresh MUMPS factorisation and solve, FGMRES with the
   * factorisation of a matrix before a Picard-sized change (front moved a
   * quarter cell, viscosities +-30 %, drag x1.3), FGMRES with block AMG, and, as the yardstick, a MUMPS solve
   * of a Taylor-Hood Stokes system with about the same number of DoFs.
   * Medians over repetitions; prints one table row per mesh. Not a test:
   * doc/benchmarks/ holds the script that runs it and its tables.
   */
  class FlowSolverBenchmark
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    FlowSolverBenchmark(dealii::ParameterHandler &prm,
                        const MPI_Comm            comm,
                        std::ostream             &log);

    void
    run();

  private:
    MPI_Comm                   comm;
    dealii::ConditionalOStream log;

    std::vector<unsigned int> refinements;
    double                    drag               = 1e7;
    double                    viscosity_contrast = 1e4;
    unsigned int              repetitions        = 3;
    unsigned int              amg_max_iterations = 100;
  };
} // namespace dilatant

#endif
