#ifndef dilatant_discretization_flow_speeds_h
#define dilatant_discretization_flow_speeds_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dilatant
{
  /** Largest |u_s|, |u_f| and |u_f - u_s| at the velocity nodes (m/s). */
  struct FlowSpeeds
  {
    double solid = 0, fluid = 0, relative = 0;
  };

  /** The speeds of the ghosted flow @p solution, the same on all ranks. */
  template <int dim>
  FlowSpeeds
  max_speeds(const dealii::DoFHandler<dim>               &flow_dofs,
             const dealii::TrilinosWrappers::MPI::Vector &solution);
} // namespace dilatant

#endif
