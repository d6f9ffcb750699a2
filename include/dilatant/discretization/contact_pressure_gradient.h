#ifndef dilatant_discretization_contact_pressure_gradient_h
#define dilatant_discretization_contact_pressure_gradient_h

#include <dilatant/discretization/flow_coefficients.h>
#include <dilatant/discretization/solid_face_fluxes.h>
#include <dilatant/physics/granular_rheology.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <vector>

namespace dilatant
{
  /**
   * phi, phi_pl and p_ss of a cell, and phi_e, the solid fraction of its
   * packing (that of the packed part of a surface cell).
   */
  struct CellPacking
  {
    double phi, phi_pl, p_ss, phi_e;
    /** The change of phi_pl expected over the step at the cell's last
     *  dilatancy rate (0 in coupling passes after the first). */
    double phi_pl_change = 0;
    /** The least solid pressure of a cell resting on a support (Pa;
     *  'Packing surface/Surface cell support = own weight', else 0). */
    double p_rest = 0;
  };

  /**
   * The solid pressure of a cell as the flow system takes it (contact
   * pressure implicit in the step): its start value p_c(phi^n, phi_pl) +
   * (d p_c/d phi_pl) Delta phi_pl + p_ss, Delta phi_pl the plastic change
   * expected over the step, its bulk viscosity dt phi dp_c/dphi, and the
   * weights of its
   * reconstructed gradient: per axis the mean of the differences to the
   * face neighbours over their centre distance; towards a neighbour without
   * solid pressure the difference is taken over the distance to the shared
   * face, the surface of the packing; wall faces are left out. With 'linear
   * profile' a neighbour with little pressure holds the surface inside it,
   * and a cell with little pressure next to a packing takes that packing's
   * gradient (packing_surface.h). The cells must be rectangles (the tank
   * meshes are); a face that meets finer cells gives one term per finer
   * cell, each with its share of the face.
   */
  template <int dim>
  class ContactPressureGradient
  {
  public:
    /** What the reconstruction reads. */
    struct Inputs
    {
      const physics::GranularRheology *law = nullptr;
      /** The packing of a cell of the phi DoF handler. */
      std::function<CellPacking(const typename dealii::DoFHandler<dim>::cell_iterator &)>
        packing;
      /** The flow DoFs, the current iterate and, in coupling passes after
       *  the first, the flow of the previous pass (ghosted; else nullptr). */
      const dealii::DoFHandler<dim>               *flow_dofs     = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *iterate       = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *previous_pass = nullptr;
      /** The solid face fluxes at the step's start (u^n), and the unit
       *  vector along gravity: for the weight of suspended grains
       *  (FlowCoefficients::suspended_share; none without them). */
      const SolidFaceFluxes<dim> *step_start_fluxes = nullptr;
      dealii::Tensor<1, dim>      unit_down;
      /** 'Packing surface/Cell pressure gradient = linear profile'. */
      bool linear_surface_gradient = false;
    };

    explicit ContactPressureGradient(const Inputs &inputs);

    /**
     * Set the contact fields of @p c (start pressure, bulk viscosity, the
     * faces' weights) for @p phi_cell, a cell of the phi DoF handler, in a
     * step of size @p step_size.
     */
    void
    reconstruct(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
                const double                                                  step_size,
                FlowCoefficients<dim>                                        &c);

    /** Of the last cell: p_s inside its packing minus its p_s (0 except in
     *  a partly filled surface cell), which the viscous number reads. */
    double
    packing_pressure_excess() const
    {
      return excess;
    }

    /** Of the last cell: whether its contact faces carry upwind ratios;
     *  then iterate_fluxes() are the iterate's face fluxes int_f u_s . n. */
    bool
    upwind_weighted() const
    {
      return upwind;
    }

    const std::vector<double> &
    iterate_fluxes() const
    {
      return fluxes;
    }

  private:
    /** What a face neighbour says of the cell's gradient along the face's
     *  axis: the distance of the difference, and, with 'linear profile',
     *  whether the cell holds the top of the neighbour's packing. */
    struct FaceReading
    {
      unsigned int axis                 = 0;
      double       length               = 0;
      bool         holds_top_of_packing = false;
      double       partial_weight       = 0;
      double       packing_pressure     = 0;
      /** The point of the difference (neighbour centre, or the face)
       *  minus the cell centre. */
      dealii::Tensor<1, dim> offset;
    };

    /** Correct the weights of c.contact_neighbours for differences taken
     *  to points beside their axis. */
    void
    remove_off_axis_offsets(const std::vector<unsigned int>           &axis_of_part,
                            const std::vector<dealii::Tensor<1, dim>> &offset,
                            FlowCoefficients<dim>                     &c) const;

    /** dt phi dp_c/dphi of a packing (Pa s). */
    double
    bulk_viscosity(const CellPacking &k, double step_size) const;

    /** p_c + W p_ss of a packing at the start of the step, with the
     *  expected plastic change linearised into p_c (Pa). */
    double
    start_pressure(const CellPacking &k) const;

    /** Cell mean of div u_s of the previous pass (0 in the first). */
    double
    previous_mean_divergence(const typename dealii::DoFHandler<dim>::cell_iterator &phi_cell);

    /** c.contact_pressure_start and, in passes after the first, the
     *  faces' upwind ratios. */
    void
    set_start_pressure(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
                       const CellPacking                                            &own,
                       double                                                        p_c,
                       FlowCoefficients<dim>                                        &c);

    /** The faces' weights of the reconstructed gradient of a cell with
     *  solid pressure @p p_c. */
    void
    set_gradient_weights(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
                         const CellPacking                                            &own,
                         double                                                        p_c,
                         double                                                        step_size,
                         FlowCoefficients<dim>                                        &c);

    /** The suspended share of the cell and the phi its faces carry. */
    void
    set_suspended_share(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
                        const CellPacking                                            &own,
                        FlowCoefficients<dim>                                        &c) const;

    /** Whether the face neighbour most nearly below @p phi_cell along
     *  gravity is a packing in contact (p_c > 0). */
    bool
    rests_on_contact(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell) const;

    /** Read @p neighbor, across face face.face_no (or one of its
     *  subfaces); sets the neighbour's fields of @p face when its packing
     *  is in contact. */
    FaceReading
    read_face(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
              const typename dealii::DoFHandler<dim>::cell_iterator        &neighbor,
              double                                                        p_c,
              double                                                        step_size,
              typename FlowCoefficients<dim>::ContactNeighbour             &face);

    /** phi across face @p f: of the neighbour, the mean of the finer
     *  neighbours across it, or 0 on the domain boundary. */
    double
    phi_across(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
               unsigned int                                                  f) const;

    /** int_f u_s . n over each face f of the cell, u_s of @p flow_vector. */
    void
    face_fluxes(const typename dealii::DoFHandler<dim>::active_cell_iterator &phi_cell,
                const dealii::TrilinosWrappers::MPI::Vector                  &flow_vector,
                std::vector<double>                                          &fluxes);

    const Inputs                        inputs;
    dealii::FEValues<dim>               flow_values_gradients;
    dealii::FEFaceValues<dim>           flow_face_values;
    std::vector<double>                 divergence, fluxes, previous_fluxes;
    bool                                upwind = false;
    double                              excess = 0;
  };
} // namespace dilatant

#endif
