#ifndef dilatant_scene_boundary_conditions_h
#define dilatant_scene_boundary_conditions_h

#include <deal.II/base/function_parser.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>

#include <map>
#include <memory>
#include <string>

namespace dilatant
{
  /**
   * Velocity condition of one phase on one boundary of the tank.
   *  - no_slip:   u = 0.
   *  - free_slip: u.n = 0, zero tangential viscous traction (the tank walls
   *               are axis-aligned, so this sets one velocity component).
   *  - prescribed: u = g(x, y, t) from a function.
   *  - open:      no velocity constraint, zero viscous traction, pore
   *               pressure prescribed: flow leaves or enters as the pressure
   *               drives it (inlet-outlet).
   *  - open_normal: open, but the tangential velocity is zero, so fluid
   *               crosses the boundary along its normal (a channel end).
   */
  enum class VelocityCondition
  {
    no_slip,
    free_slip,
    prescribed,
    open,
    open_normal
  };

  /**
   * Boundary conditions of the flow per boundary id (by the names of
   * TankGeometry) and per phase, from subsection "Boundary conditions".
   * The pore pressure is prescribed on every boundary where a phase is open.
   */
  template <int dim>
  class BoundaryConditions
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * Parse; throws InputError for an expression that does not parse.
     * @p outlet_wall is the wall that carries the outlet patch ("left",
     * "right", "bottom", "top" or "none"): it gives the outlet's normal.
     */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &outlet_wall);

    /**
     * Add the velocity and pressure constraints at time @p time to
     * @p constraints for the flow DoF handler (components: dim solid
     * velocity, dim fluid velocity, pressure). Prescribed and no-slip values
     * take precedence over free-slip at shared corners.
     */
    void
    make_flow_constraints(const dealii::DoFHandler<dim>     &dof_handler,
                          dealii::AffineConstraints<double> &constraints,
                          const double                       time) const;

    /** Whether left and right are one periodic boundary. */
    bool
    is_periodic() const
    {
      return periodic;
    }

    /**
     * Make the coarse mesh periodic in x if the scene asks for it; call
     * before refining it.
     */
    void
    make_periodic(dealii::parallel::distributed::Triangulation<dim> &triangulation) const;

    /**
     * Hold both phases at x = @p position for 0 <= y <= @p height (zero
     * x-velocity: an impermeable, free-slip gate) in the constraints of
     * every time t <= 0; removed for t > 0 (the DoFs it constrains
     * change: rebuild the sparsity pattern then).
     */
    void
    set_gate(const double position, const double height)
    {
      gate        = true;
      gate_x      = position;
      gate_height = height;
    }

    /** Whether some boundary prescribes the pore pressure level. */
    bool
    pressure_is_prescribed() const;

    VelocityCondition
    condition(const std::string &boundary, const unsigned int phase) const;

  private:
    struct BoundaryData
    {
      dealii::types::boundary_id id;
      /** Velocity component normal to the boundary (axis-aligned walls). */
      unsigned int normal_component;
      VelocityCondition          velocity[2];
      /** Components: dim solid velocity, dim fluid velocity, pressure. */
      std::unique_ptr<dealii::FunctionParser<dim>> values;
    };
    std::map<std::string, BoundaryData> boundaries;
    bool                                periodic = false;
    bool                                gate     = false;
    double                              gate_x = 0, gate_height = 0;
  };
} // namespace dilatant

#endif
