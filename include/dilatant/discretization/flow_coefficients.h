#ifndef dilatant_discretization_flow_coefficients_h
#define dilatant_discretization_flow_coefficients_h

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <vector>

namespace dilatant
{
  /**
   * Everything the two-phase flow equations need at the quadrature points of
   * one cell. The flow system does not know where these come from: closures
   * of the granular model in a scene, exact formulas in a verification.
   *
   * Solid:  m_s u_s + (a_s.grad) u_s - div(2 eta_s S(u_s)) + phi grad p
   *           + beta (u_s - u_f) = f_s
   * Fluid:  m_f u_f + (a_f.grad) u_f - div(2 eta_f S(u_f)) + (1-phi) grad p
   *           + beta (u_f - u_s) = f_f
   * Mixture continuity: div(phi u_s + (1-phi) u_f) = g, in weak form
   *   int grad q . (phi u_s + (1-phi) u_f) - int_boundary q (...) . n
   *     = int q g,
   * so phi needs no derivative and may jump between cells.
   * with S(u) = sym grad u - (1/3) div u I the deviatoric strain rate.
   */
  template <int dim>
  struct FlowCoefficients
  {
    void
    resize(const unsigned int n_points)
    {
      solid_fraction.resize(n_points);
      solid_viscosity.resize(n_points);
      fluid_viscosity.resize(n_points);
      drag.resize(n_points);
      masking_drag.resize(n_points);
      solid_mass.resize(n_points);
      fluid_mass.resize(n_points);
      solid_force.resize(n_points);
      fluid_force.resize(n_points);
      mass_source.resize(n_points);
      solid_advection.resize(n_points);
      fluid_advection.resize(n_points);
      solid_viscosity_slope.resize(n_points);
      solid_strain_rate.resize(n_points);
      solid_viscosity_pressure_slope.resize(n_points);
    }

    /** phi (volume fraction; it may jump between cells). */
    std::vector<double> solid_fraction;
    /** Dynamic viscosities eta_s, eta_f of the phase stresses (Pa s). */
    std::vector<double> solid_viscosity;
    std::vector<double> fluid_viscosity;
    /** Drag coefficient beta (kg m^-3 s^-1). */
    std::vector<double> drag;
    /** The part of beta that ties a masked solid to the fluid (clear
     *  fluid), which acts on the whole of u_s also in a suspended cell. */
    std::vector<double> masking_drag;
    /** Implicit inertia m_s, m_f (kg m^-3 s^-1), e.g. rho_s phi / dt; 0 steady. */
    std::vector<double> solid_mass;
    std::vector<double> fluid_mass;
    /** Right-hand sides f_s, f_f (N m^-3): weight, old-time inertia, sources. */
    std::vector<dealii::Tensor<1, dim>> solid_force;
    std::vector<dealii::Tensor<1, dim>> fluid_force;
    /** Volume source g of the mixture continuity (1/s); 0 in physics. */
    std::vector<double> mass_source;
    /**
     * Whether the convection terms are present, and their advecting mass
     * fluxes a_s, a_f (kg m^-2 s^-1), e.g. rho_s phi u_s of the last Picard
     * iterate. Set advection = false to skip them (the matrix stays
     * symmetric).
     */
    bool                                advection = false;
    std::vector<dealii::Tensor<1, dim>> solid_advection;
    std::vector<dealii::Tensor<1, dim>> fluid_advection;

    /**
     * Newton linearisation of a strain-rate dependent solid viscosity
     * eta_s(|S|) at the iterate u^k: with viscosity_tangent, the system
     * gets the derivative term
     *   int 2 eta_s r (S^k : S(u)) (S^k : S(v)) / (S^k : S^k)
     * on the left and int 2 eta_s r (S^k : S(v)) on the right, r = d ln
     * eta_s / d ln |S| at S^k = S(u^k), so that the solve is one Newton step
     * for the viscous stress (the residual A(u^k) u^k - b is unchanged).
     * solid_viscosity_slope holds eta_s r (Pa s), solid_strain_rate the
     * symmetric gradient e(u^k) (1/s).
     */
    bool                                         viscosity_tangent = false;
    std::vector<double>                          solid_viscosity_slope;
    std::vector<dealii::SymmetricTensor<2, dim>> solid_strain_rate;
    /**
     * With viscosity_tangent and contact, the viscosity also depends on the
     * iterate through the cell's solid pressure p_s = contact_pressure_start
     * - contact_bulk_viscosity * mean div u_s (below); Newton then also gets
     *   -int 2 (d eta_s/d p_s) (S^k : S(v)) contact_bulk_viscosity mean div u
     * on the left and the same with u^k on the right.
     * solid_viscosity_pressure_slope holds d eta_s / d p_s (s), 0 where p_s
     * is clamped at 0 or eta_s at its cap.
     */
    std::vector<double> solid_viscosity_pressure_slope;
    /** -contact_bulk_viscosity * mean div u^k_s of the iterate (Pa). */
    double solid_pressure_iterate_change = 0;

    /**
     * The contact pressure of the grains, one value per cell (phi is
     * constant in a cell). With contact = true the solid momentum gets
     * grad p_c with p_c at the end of the step linearised implicitly,
     *   p_c = contact_pressure_start - contact_bulk_viscosity * mean div u_s,
     * i.e. p_c(phi^n) - dt phi dp_c/dphi div u_s (Pa, Pa s). Its gradient
     * acts on the face fluxes of the solid velocity through the jumps of p_c
     * between cells, and on the rest of the solid velocity (cell-interior
     * and tangential parts) through a gradient g reconstructed from the
     * face neighbours, also implicit:
     *   g = sum_neighbours gradient_weight_n (p_c,neighbour - p_c),
     * where the neighbour's p_c enters if its grains touch, and 0 (the
     * surface of the packing) if not; wall faces have weight 0. Where the
     * cell holds only the top of its neighbour's packing ('Packing
     * surface/Cell pressure gradient = linear profile') its own p_c enters that face's
     * term only in part:
     *   g = sum_neighbours gradient_weight_n (p_c,neighbour - own_pressure_factor_n p_c),
     * own_pressure_factor = 0 where the cell is all surface (clear fluid
     * beyond it). See doc/model.md, "Contact pressure".
     *
     * The column of the cell's own implicit change is sum_faces
     * upwind_ratio_f * flux_f(u) (mean div u_s above stands for it over
     * the cell volume). upwind_ratio_f = 1 makes it the cell-mean
     * divergence (the first coupling pass, the single pass). Passes after
     * the first follow the transport step: over a face where the solid
     * enters (by the iterate's flux) phi changes with the phi of the cell
     * it comes from, upwind_ratio_f = phi_upwind,f / phi_K (0 where clear
     * fluid enters).
     */
    struct ContactFace
    {
      double upwind_ratio = 1;
    };
    /**
     * The part of g from one face neighbour: the neighbour across face
     * face_no, or, where that face meets finer cells, the one across its
     * subface subface_no (each of them with its share of the face).
     */
    struct ContactNeighbour
    {
      unsigned int           face_no    = 0;
      unsigned int           subface_no = dealii::numbers::invalid_unsigned_int;
      dealii::Tensor<1, dim> gradient_weight; // 1/m
      bool                   neighbor_in_contact     = false;
      double                 own_pressure_factor     = 1;
      double                 neighbor_pressure_start = 0;
      double                 neighbor_bulk_viscosity = 0;
    };
    /**
     * Suspended grains (doc/model.md, "Weight of suspended grains"). In a
     * cell without solid pressure whose neighbour below is no packing in
     * contact, the share suspended_share = 1 - min(phi/phi_pl, 1) of the
     * weight and of the solid's phi grad p (with its adjoint in the
     * continuity) acts on Pi v_s, the lowest-order Raviart-Thomas
     * interpolant of v_s, instead of v_s; the weight on each face's flux
     * with the phi the transport carries through it by the solid flux at
     * the step's start (carried_fraction, per face and subface, index 0
     * where the face meets no finer cells), lever x_F - x_K:
     *   int weight . v_s  :=  (1 - s) int phi rho' g . v_s
     *                          + s sum_F phi_F rho' g . (x_F - x_K) flux_F(v_s).
     * Its work is then what the transport releases. 0 elsewhere;
     * solid_force holds the rest of the weight.
     */
    double suspended_share = 0;
    std::vector<std::array<double, dealii::GeometryInfo<dim>::max_children_per_face>>
      carried_fraction;
    /** (rho_s - rho_f) g, the weight of a unit solid fraction (N m^-3),
     *  of which solid_force holds (1 - suspended_share) phi; 0 in a model
     *  that puts no weight of grains there. */
    dealii::Tensor<1, dim> unit_fraction_weight;

    bool                          contact                = false;
    double                        contact_pressure_start = 0;
    double                        contact_bulk_viscosity = 0;
    std::vector<ContactFace>      contact_faces;
    std::vector<ContactNeighbour> contact_neighbours;
  };

  /** Fills FlowCoefficients on a cell, and phi on its boundary faces. */
  template <int dim>
  class FlowCoefficientModel
  {
  public:
    virtual ~FlowCoefficientModel() = default;

    /** At the quadrature points of the flow system's cell quadrature. */
    virtual void
    evaluate(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
             const std::vector<dealii::Point<dim>> &points,
             FlowCoefficients<dim>                 &coefficients) const = 0;

    /**
     * phi at the quadrature points of face @p face_no (on the domain
     * boundary) of @p cell, from the cell's side; the points are those of
     * the flow system's face quadrature.
     */
    virtual void
    boundary_solid_fraction(
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
      const unsigned int                     face_no,
      const std::vector<dealii::Point<dim>> &points,
      std::vector<double>                   &solid_fraction) const = 0;
  };
} // namespace dilatant

#endif
