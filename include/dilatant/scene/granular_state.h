#ifndef dilatant_scene_granular_state_h
#define dilatant_scene_granular_state_h

#include <dilatant/scene/packing_surface_options.h>
#include <dilatant/physics/granular_rheology.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>
#include <deal.II/lac/trilinos_vector.h>

namespace dilatant
{
  template <int dim>
  class TransportSystem;
  template <int dim>
  class SolidFaceFluxes;

  /** What the sources of a step did, for the step-size control. */
  struct GranularSourceReport
  {
    /** Largest |delta| |S| (1/s): relative rate of change of phi_pl. */
    double max_plastic_rate = 0;
    /** Largest p_ss after the step (Pa). */
    double max_shear_pressure = 0;
    /** Smallest and largest phi_pl of cells with grains. */
    double min_plastic_fraction = 0;
    double max_plastic_fraction = 0;
  };

  /**
   * The state of the packing besides phi, one value per cell like phi:
   * the plastic solid fraction phi_pl (dilatancy) and the shear-induced
   * pressure p_ss, each only if the scene switches it on (subsection
   * "Two-phase flow": 'Dilatancy', 'Shear-induced pressure'). Both move
   * with the grains (TransportSystem::advect) and change by their sources,
   * integrated exactly over the step with |S|, I_v and phi of its end:
   *   d phi_pl/dt = -phi_pl delta |S|,  delta = K1 (phi - phi_inf(I_v)),
   *   d p_ss/dt   = -K2 (p_ss - p_inf) |S|.
   */
  template <int dim>
  class GranularState
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    bool dilatancy              = false;
    bool shear_induced_pressure = false;
    /**
     * 'Packing surface/Cell closures = packed part': a cell at the surface of a
     * packing reads p_ss as its packed part (physics::packed_solid_fraction,
     * physics::shear_pressure_weight); 'cell mean': at the cell's mean phi.
     */
    bool packed_surface_cells = false;
    /**
     * 'Packing surface/Cell pressure cap': the p_ss of a surface cell is capped, in
     * its surface share, by that of the cell below ('cell below'), or by
     * physics::linear_surface_shear_pressure_cap ('linear profile') or
     * physics::cell_weight_surface_shear_pressure_cap ('cell weight') of it.
     */
    using SurfaceCap       = PackingSurfaceOptions::SurfaceCap;
    SurfaceCap surface_cap = SurfaceCap::cell_below;

    /**
     * The packed reading phi_e of every cell from the current phi of
     * @p transport and its face neighbours along gravity @p down (only
     * with p_ss and packed surface cells). Called whenever phi changes
     * before the flow or the sources use it.
     */
    void
    update_surface_packing(const TransportSystem<dim>   &transport,
                           const dealii::Tensor<1, dim> &down);

    /**
     * 'Packing surface/Surface cell support = own weight': the least solid
     * pressure of every cell (resting_surface_pressure) from the current
     * phi of @p transport, where the face neighbour most nearly below it
     * along @p gravity is a wall or has contacts (p_c > 0), with buoyant
     * weight @p density_difference |g|. Called with update_surface_packing().
     */
    void
    update_resting_pressure(const TransportSystem<dim>      &transport,
                            const dealii::Tensor<1, dim>    &gravity,
                            const double                     density_difference,
                            const physics::GranularRheology &law);

    /** The least solid pressure of a cell from update_resting_pressure() (Pa). */
    double
    resting_pressure(const dealii::types::global_dof_index i) const
    {
      return resting_solid_pressure.size() == 0 ? 0. : double(resting_solid_pressure[i]);
    }

    /** 'Packing surface/Surface cell support = own weight'. */
    bool resting_weight = false;

    /** phi_e of a cell with solid fraction @p phi (its DoF index @p i). */
    double
    packed_fraction(const dealii::types::global_dof_index i, const double phi) const
    {
      return packed_solid_fraction.size() == 0 ? phi : double(packed_solid_fraction[i]);
    }

    /** phi_pl = @p initial_plastic_fraction and p_ss = 0 in every cell. */
    void
    initialize(const TransportSystem<dim> &transport,
               const double                initial_plastic_fraction);

    /** Move both fields with the solid face fluxes of a flow solution. */
    void
    advect(const TransportSystem<dim>  &transport,
           const SolidFaceFluxes<dim>  &solid_fluxes,
           const double                 dt);

    /**
     * The exact source update over @p dt, with phi (ghosted, per cell)
     * and the cell means of |S| of the solid velocity of @p flow.
     */
    GranularSourceReport
    apply_sources(const TransportSystem<dim>                 &transport,
                  const dealii::DoFHandler<dim>               &flow_dofs,
                  const dealii::TrilinosWrappers::MPI::Vector &flow,
                  const physics::GranularRheology             &law,
                  const double fluid_dynamic_viscosity,
                  const double dt);

    /**
     * p_c(phi, phi_pl) per cell of @p transport's triangulation, by active
     * cell index (the locally owned cells; 0 elsewhere).
     */
    dealii::Vector<float>
    cell_contact_pressure(const TransportSystem<dim>      &transport,
                          const physics::GranularRheology &law) const;

    /** phi_pl of a cell (its DoF index in the phi layout). */
    double
    plastic_fraction(const dealii::types::global_dof_index i) const
    {
      return dilatancy ? double(phi_pl[i]) : uniform_plastic_fraction;
    }

    /**
     * The change of phi_pl of a cell over a step of @p dt at its last
     * rate delta |S| (physics::evolved_plastic_fraction; 0 before the first
     * step and without dilatancy).
     */
    double
    expected_plastic_change(const physics::GranularRheology      &law,
                            const dealii::types::global_dof_index i,
                            const double                          dt) const
    {
      if (!dilatancy || plastic_rate.size() == 0)
        return 0.;
      const double now = phi_pl[i];
      return physics::evolved_plastic_fraction(law, now, plastic_rate[i], 1., dt) - now;
    }

    /** p_ss of a cell. */
    double
    shear_pressure(const dealii::types::global_dof_index i) const
    {
      return shear_induced_pressure ? double(p_ss[i]) : 0.;
    }

    /** Ghosted fields (empty when switched off). */
    dealii::TrilinosWrappers::MPI::Vector phi_pl;
    /** delta |S| of each cell's last source update (1/s; with phi_pl). */
    dealii::TrilinosWrappers::MPI::Vector plastic_rate;
    dealii::TrilinosWrappers::MPI::Vector p_ss;
    /** Per cell (ghosted; empty unless 'own weight'): see resting_pressure(). */
    dealii::TrilinosWrappers::MPI::Vector resting_solid_pressure;
    /** phi_e per cell (ghosted; empty unless 'packed part' with p_ss). */
    dealii::TrilinosWrappers::MPI::Vector packed_solid_fraction;
    /**
     * Per cell (ghosted; only with 'Packing surface/Cell pressure cap = cell
     * weight'): its surface share s = clamp(1 - phi_above/phi, 0, 1), 1 if
     * the cell is empty, 0 if it has no face neighbour above (what lies on
     * it is not known). The cap of the cell below reads it.
     */
    dealii::TrilinosWrappers::MPI::Vector upper_surface_share;

  private:
    /**
     * The p_ss @p relaxed of a surface cell (phi_e > phi_K) held to the
     * cap of 'Packing surface/Cell pressure cap' in its surface share,
     * from the cells below and above it along gravity (@p phi: the ghosted
     * solid fraction); unchanged without both neighbours.
     */
    double
    surface_capped_shear_pressure(
      const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
      const dealii::TrilinosWrappers::MPI::Vector                  &phi,
      double                                                        phi_K,
      double                                                        phi_e,
      double                                                        relaxed) const;

    double uniform_plastic_fraction = 0;
    /** Unit gravity of the last update_surface_packing(), for the p_ss cap. */
    dealii::Tensor<1, dim> surface_down;
  };
} // namespace dilatant

#endif
