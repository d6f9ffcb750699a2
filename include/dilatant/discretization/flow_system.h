#ifndef dilatant_discretization_flow_system_h
#define dilatant_discretization_flow_system_h

#include <dilatant/discretization/flow_coefficients.h>

#include <deal.II/base/index_set.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <vector>

namespace dilatant
{
  /**
   * The monolithic two-phase flow system: solid velocity u_s and fluid
   * velocity u_f in Q2, excess pore pressure p in Q1 (Taylor-Hood), DoFs
   * numbered by block [u_s | u_f | p]. The equations are those of
   * FlowCoefficients; the pressure terms phi grad p and (1-phi) grad p are
   * the adjoint of the mixture continuity, so the matrix is symmetric.
   */
  template <int dim>
  class FlowSystem
  {
  public:
    enum Block : unsigned int
    {
      solid_velocity = 0,
      fluid_velocity = 1,
      pore_pressure  = 2
    };

    /** Adds Dirichlet constraints (velocities, pressure) to the given object. */
    using ConstraintBuilder =
      std::function<void(const dealii::DoFHandler<dim> &,
                         dealii::AffineConstraints<double> &)>;

    explicit FlowSystem(const dealii::parallel::distributed::Triangulation<dim>
                          &triangulation);

    /**
     * Distribute and renumber the DoFs, build hanging-node and boundary
     * constraints and, if @p fix_pressure_constant, pin one pressure DoF
     * (when no boundary sets the pressure level).
     */
    void
    setup_dofs(const ConstraintBuilder &boundary_constraints = {},
               const bool               fix_pressure_constant = false);

    /** Assemble matrix and right-hand side from @p model. */
    void
    assemble(const FlowCoefficientModel<dim> &model);

    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }

    const dealii::FESystem<dim> &
    get_fe() const
    {
      return fe;
    }

    /** Number of DoFs in each block, over all ranks. */
    const std::vector<dealii::types::global_dof_index> &
    dofs_per_block() const
    {
      return n_dofs_per_block;
    }

    dealii::types::global_dof_index
    n_dofs() const
    {
      return dof_handler.n_dofs();
    }

    const dealii::TrilinosWrappers::SparseMatrix &
    get_matrix() const
    {
      return matrix;
    }

    const dealii::TrilinosWrappers::MPI::Vector &
    get_rhs() const
    {
      return rhs;
    }

    const dealii::AffineConstraints<double> &
    get_constraints() const
    {
      return constraints;
    }

    /** Vector layouts: owned entries only, and owned + ghosts. */
    dealii::TrilinosWrappers::MPI::Vector
    make_owned_vector() const;

    dealii::TrilinosWrappers::MPI::Vector
    make_ghosted_vector() const;

    /**
     * Shift the pressure of the owned vector @p solution by a constant so
     * that its mean over the domain is @p mean.
     */
    void
    set_pressure_mean(dealii::TrilinosWrappers::MPI::Vector &solution,
                      const double                           mean) const;

  private:
    dealii::FESystem<dim>                        fe;
    dealii::DoFHandler<dim>                      dof_handler;
    std::vector<dealii::types::global_dof_index> n_dofs_per_block;
    dealii::IndexSet                             owned_dofs;
    dealii::IndexSet                             relevant_dofs;
    dealii::AffineConstraints<double>            constraints;

    dealii::TrilinosWrappers::SparseMatrix matrix;
    dealii::TrilinosWrappers::MPI::Vector  rhs;
  };
} // namespace dilatant

#endif
