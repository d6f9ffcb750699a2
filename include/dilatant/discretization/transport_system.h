#ifndef dilatant_discretization_transport_system_h
#define dilatant_discretization_transport_system_h

#include <deal.II/base/function.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dilatant
{
  /**
   * The solid volume fraction phi on its own mesh field. Its space is
   * provisionally Q1; the transport scheme that moves it is chosen with the
   * transport equations.
   */
  template <int dim>
  class TransportSystem
  {
  public:
    explicit TransportSystem(
      const dealii::parallel::distributed::Triangulation<dim> &triangulation);

    void
    setup_dofs();

    /** Set phi to the nodal interpolant of @p solid_fraction. */
    void
    interpolate_solid_fraction(const dealii::Function<dim> &solid_fraction);

    /** Integral of phi over the domain: solid volume (per unit width in 2D). */
    double
    solid_volume() const;

    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }

    /** phi with ghost entries, for output and assembly. */
    const dealii::TrilinosWrappers::MPI::Vector &
    solid_fraction() const
    {
      return phi;
    }

  private:
    dealii::FE_Q<dim>                     fe;
    dealii::DoFHandler<dim>               dof_handler;
    dealii::AffineConstraints<double>     constraints;
    dealii::TrilinosWrappers::MPI::Vector phi;
  };
} // namespace dilatant

#endif
