#ifndef dilatant_verification_flow_convergence_study_h
#define dilatant_verification_flow_convergence_study_h

#include <dilatant/discretization/flow_solver.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <mpi.h>

#include <ostream>
#include <string>

namespace dilatant
{
  /**
   * Mesh convergence of the flow solver against a manufactured solution on
   * the unit square: smooth u_s, u_f, p, a solid fraction phi(x) between
   * 1e-3 and 0.6 and variable viscosities; the forcing, the mass source and
   * the boundary values follow from them exactly (automatic
   * differentiation). Prints L2 and H1 errors of u_s, u_f and p with their
   * rates on a sequence of uniform refinements.
   */
  class FlowConvergenceStudy
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    FlowConvergenceStudy(dealii::ParameterHandler &prm,
                         const MPI_Comm            comm,
                         std::ostream             &log);

    void
    run();

  private:
    MPI_Comm                   comm;
    dealii::ConditionalOStream log;
    FlowSolver                 solver;

    unsigned int coarsest_refinement = 2;
    unsigned int n_levels            = 4;
    double       drag                = 1;
    double       fluid_viscosity     = 1;
    double       viscosity_contrast  = 1;
    bool         balanced            = true;
  };
} // namespace dilatant

#endif
