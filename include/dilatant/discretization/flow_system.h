#ifndef dilatant_discretization_flow_system_h
#define dilatant_discretization_flow_system_h

#include <dilatant/discretization/cell_matrix_scatter.h>
#include <dilatant/discretization/flow_coefficients.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <functional>
#include <vector>

namespace dilatant
{
  /**
   * The monolithic two-phase flow system: solid velocity u_s and fluid
   * velocity u_f in Q2, excess pore pressure p in Q1 (Taylor-Hood), DoFs
   * numbered by block [u_s | u_f | p]. The equations are those of
   * FlowCoefficients; the pressure terms phi grad p and (1-phi) grad p are
   * the adjoint of the mixture continuity in its integrated form
   * int grad q . (phi u_s + (1-phi) u_f) (plus a boundary term that only
   * prescribed-velocity boundaries feel), so phi needs no gradient and the
   * matrix is symmetric away from such boundaries unless convection is
   * present.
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
     * Whether coefficient models may switch the contact pressure on (its
     * reconstructed gradient couples face neighbours, which the sparsity
     * pattern must allow); call before setup_dofs().
     */
    void
    use_contact_pressure(const bool contact_pressure)
    {
      contact_pressure_coupling = contact_pressure;
    }

    /**
     * Distribute and renumber the DoFs, build hanging-node and boundary
     * constraints and, if @p fix_pressure_constant, pin one pressure DoF
     * (when no boundary sets the pressure level).
     */
    void
    setup_dofs(const ConstraintBuilder &boundary_constraints = {},
               const bool               fix_pressure_constant = false);

    /**
     * Rebuild the constraints and the sparsity pattern on the current DoFs,
     * for constraints that change which DoFs are constrained (e.g. a gate
     * that is removed); solution vectors keep their layout.
     */
    void
    rebuild_constraints_and_pattern(const ConstraintBuilder &boundary_constraints,
                                    const bool               fix_pressure_constant);

    /**
     * Rebuild hanging-node and boundary constraints on the current DoFs,
     * e.g. for boundary values at a new time. The constrained DoFs must be
     * those of setup_dofs() (the sparsity pattern is kept).
     */
    void
    update_constraints(const ConstraintBuilder &boundary_constraints,
                       const bool               fix_pressure_constant);

    /** The cell quadrature of the assembly (coefficient models use it). */
    static dealii::Quadrature<dim>
    quadrature();

    /**
     * Assemble matrix and right-hand side from @p model. With
     * @p block_preconditioner, also the block-diagonal matrix of the AMG
     * preconditioner: the velocity block of the system, no coupling to p,
     * and in the pressure block the Schur complement approximation
     *   (phi^2/eta_s + (1-phi)^2/eta_f) M_p + (1-phi)^2/(beta + eta/h^2) L_p
     * (decoupled Stokes limit plus Darcy flow, the Darcy permeability capped
     * at the cell scale h^2/eta, eta = eta_s + eta_f).
     */
    void
    assemble(const FlowCoefficientModel<dim> &model,
             const bool                       block_preconditioner = false);

    const dealii::TrilinosWrappers::SparseMatrix &
    get_block_preconditioner() const
    {
      return preconditioner_matrix;
    }

    /** Constant modes per component, for AMG. */
    std::vector<std::vector<bool>>
    constant_modes() const;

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
     * The owned vector @p v as a ghosted block vector [u_s | u_f | p], each
     * block numbered from 0 with contiguous owned ranges.
     */
    dealii::TrilinosWrappers::MPI::BlockVector
    make_ghosted_block_vector(const dealii::TrilinosWrappers::MPI::Vector &v) const;

    /**
     * Shift the pressure of the owned vector @p solution by a constant so
     * that its mean over the domain is @p mean.
     */
    void
    set_pressure_mean(dealii::TrilinosWrappers::MPI::Vector &solution,
                      const double                           mean) const;

  private:
    bool                                         contact_pressure_coupling = false;
    dealii::FESystem<dim>                        fe;
    // Local indices of a cell's shape functions, by block: the assembly
    // couples only the blocks the equations couple (the neighbours'
    // contact-pressure blocks: solid rows and columns only).
    std::array<std::vector<unsigned int>, 3>     shape_functions_of_block;
    dealii::DoFHandler<dim>                      dof_handler;
    std::vector<dealii::types::global_dof_index> n_dofs_per_block;
    dealii::IndexSet                             owned_dofs;
    dealii::IndexSet                             relevant_dofs;
    dealii::AffineConstraints<double>            constraints;

    dealii::TrilinosWrappers::SparseMatrix matrix;
    dealii::TrilinosWrappers::SparseMatrix preconditioner_matrix;
    dealii::TrilinosWrappers::MPI::Vector  rhs;
    // The positions of the unconstrained cells' entries in the matrix
    // (empty: to be found by the next assembly).
    CellMatrixScatter scatter;
  };
} // namespace dilatant

#endif
