#ifndef dilatant_discretization_transport_system_h
#define dilatant_discretization_transport_system_h

#include <dilatant/discretization/solid_face_fluxes.h>

#include <utility>
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>

namespace dilatant
{
  /** What one transport step did. */
  struct TransportReport
  {
    /** Largest Courant number dt * (outflow rate of a cell) / |cell|. */
    double       courant_number = 0;
    /** Cells whose phi left [0, phi_max) and was set back, and the solid
     *  volume that setting back added (negative: removed), m^2 in 2D. */
    unsigned int limited_cells  = 0;
    double       limiter_volume = 0;
    /** Largest |phi^{n+1} - phi^n| of a cell in the step. */
    double max_change = 0;
  };

  /**
   * The solid volume fraction phi, piecewise constant on the cells (FE_DGQ
   * of degree 0), moved by the solid velocity with the conservative
   * upwind finite-volume scheme
   *   phi_K^{n+1} = phi_K^n - dt / |K| sum_faces int_f (u_s . n) phi_upwind,
   * which conserves the solid volume exactly on a closed tank (each face
   * flux leaves one cell and enters its neighbour) and keeps phi >= 0 while
   * the Courant number is at most 1. Clear fluid (phi = 0) enters through
   * inflow boundaries.
   */
  template <int dim>
  class TransportSystem
  {
  public:
    explicit TransportSystem(
      const dealii::parallel::distributed::Triangulation<dim> &triangulation);

    void
    setup_dofs();

    /** Set phi of every cell to @p cell_mean of its bounding box. */
    void
    set_solid_fraction(
      const std::function<double(const dealii::BoundingBox<dim> &)> &cell_mean);

    /** Integral of phi over the domain: solid volume (per unit width in 2D). */
    double
    solid_volume() const;

    /**
     * The largest step (s) for which the Courant number of the solid
     * velocity (components 0..dim-1 of the ghosted @p flow_solution on
     * @p flow_dofs) stays at most 1: 1 / max_K (outflow rate / |K|);
     * infinity if nothing flows.
     */
    double
    stable_step_size(const dealii::DoFHandler<dim>             &flow_dofs,
                     const dealii::TrilinosWrappers::MPI::Vector &flow_solution) const;

    /**
     * 'Packing surface/Transport = sharp surface': from now on a
     * cell lets out through its surface face (surface_faces(), gravity
     * @p down: the upper face on a bed, the outer one at a flank) only the
     * share surface_outflow_share() of its phi, so that a packing that
     * grows into a cell fills it before grains enter the clear fluid
     * beyond (@p onset_fill: the fill from which they begin to).
     * Conservative: each face carries one value.
     */
    void
    set_sharp_surface(const dealii::Tensor<1, dim> &down, const double onset_fill);

    /**
     * One explicit upwind step of size @p dt with the solid velocity of
     * @p flow_solution. Values that leave [0, @p max_solid_fraction) are
     * set back to the nearest bound and counted.
     */
    TransportReport
    advance(const dealii::DoFHandler<dim>             &flow_dofs,
            const dealii::TrilinosWrappers::MPI::Vector &flow_solution,
            const double                               dt,
            const double                               max_solid_fraction);
    /** The same with the solid face fluxes of that solution. */
    TransportReport
    advance(const SolidFaceFluxes<dim> &solid_fluxes,
            const double                dt,
            const double                max_solid_fraction);

    /**
     * One explicit upwind step, with the solid face fluxes of a solution,
     * of u_s . grad q = 0 for a property q of the grains (ghosted, the layout of phi), e.g. phi_pl or p_ss:
     *   q_K^{n+1} = q_K^n - dt / |K| sum_inflow faces int_f (u_s . n) (q_L - q_K),
     * a convex combination of old values while the Courant number is at
     * most 1; through the domain boundary the cell keeps its value.
     */
    void
    advect(const SolidFaceFluxes<dim>            &solid_fluxes,
           const double                           dt,
           dealii::TrilinosWrappers::MPI::Vector &q) const;

    /**
     * Before the triangulation is refined or coarsened: keep phi and the
     * cell fields @p others (ghosted, the layout of phi) for the transfer.
     */
    void
    prepare_for_mesh_change(const std::vector<const dealii::TrilinosWrappers::MPI::Vector *>
                              &others = {});

    /**
     * After execute_coarsening_and_refinement(): the DoFs of the new mesh
     * and phi and @p others (in the order given to prepare, resized and
     * ghosted) on it. A refined cell's children take its value, a coarsened
     * cell the volume-weighted mean of its children (FE_DGQ(0): the L2
     * projection), so the integral of every field is unchanged and its
     * bounds are kept.
     */
    void
    finish_mesh_change(const std::vector<dealii::TrilinosWrappers::MPI::Vector *> &others = {});

    /** A ghosted cell field with the layout of phi, every value @p value. */
    dealii::TrilinosWrappers::MPI::Vector
    make_field(const double value) const;

    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }

    /** Replace phi (ghosted, same layout), e.g. to repeat a step. */
    void
    set_solid_fraction(const dealii::TrilinosWrappers::MPI::Vector &ghosted)
    {
      phi = ghosted;
    }

    /** phi with ghost entries, for output and assembly. */
    const dealii::TrilinosWrappers::MPI::Vector &
    solid_fraction() const
    {
      return phi;
    }

  private:
    /**
     * The share of phi each cell lets out through its surface face, and
     * that face's number (-1 where the cell is no surface; surface_faces()),
     * both ghosted.
     */
    std::pair<dealii::TrilinosWrappers::MPI::Vector, dealii::TrilinosWrappers::MPI::Vector>
    surface_outflow_shares() const;

    bool                   sharp_surface = false;
    dealii::Tensor<1, dim> unit_down;
    double                 surface_onset_fill = 1;

    dealii::FE_DGQ<dim>                   fe;
    dealii::DoFHandler<dim>               dof_handler;
    dealii::TrilinosWrappers::MPI::Vector phi;
    std::unique_ptr<
      dealii::parallel::distributed::SolutionTransfer<dim, dealii::TrilinosWrappers::MPI::Vector>>
      transfer;
  };
} // namespace dilatant

#endif
