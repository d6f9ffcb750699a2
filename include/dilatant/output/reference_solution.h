#ifndef dilatant_output_reference_solution_h
#define dilatant_output_reference_solution_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <string>

namespace dilatant
{
  /** Errors of the flow solution against a reference, scaled (see below). */
  struct ReferenceErrors
  {
    double solid_velocity = 0;
    double fluid_velocity = 0;
    double pore_pressure  = 0;
    /** Whether all three are at most the tolerance. */
    bool within_tolerance = true;
  };

  /**
   * Compares the flow solution with a known one (an exact solution of a
   * verification scene) at every time step, from subsection "Reference
   * solution": root-mean-square errors over the domain divided by a
   * velocity and a pressure scale, e_u = ||u_h - u||_L2 / (U |Omega|^1/2),
   * e_p = ||p_h - p||_L2 / (P |Omega|^1/2), and whether they are within a
   * tolerance. The pressure is compared as it is; where no boundary sets
   * its level the computed pressure has zero mean, and so must the
   * reference.
   */
  template <int dim>
  class ReferenceSolution
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    bool
    enabled() const
    {
      return active;
    }

    /** @p solution is the ghosted flow solution [u_s | u_f | p] at @p time. */
    ReferenceErrors
    errors(const dealii::DoFHandler<dim>             &dof_handler,
           const dealii::TrilinosWrappers::MPI::Vector &solution,
           const double                               time) const;

    double tolerance          = 1e-10;
    double velocity_tolerance = 1e-10;

  private:
    bool   active         = false;
    double velocity_scale = 1;
    double pressure_scale = 1;
    std::unique_ptr<dealii::FunctionParser<dim>> reference;
  };
} // namespace dilatant

#endif
