#ifndef dilatant_scene_gate_h
#define dilatant_scene_gate_h

#include <dilatant/mesh/tank_geometry.h>

#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /**
   * The gate that holds the column during a settling stage, subsection
   * "Gate": a vertical line over the tank height, impermeable and free-slip
   * for both phases, removed at t = 0. The run then starts at t = -(settling
   * time).
   */
  template <int dim>
  class Gate
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Throws InputError if the position is not inside the tank. */
    void
    parse_parameters(dealii::ParameterHandler &prm, const TankGeometry<dim> &geometry);

    /** Whether the scene has a settling stage behind the gate. */
    bool
    present() const
    {
      return settling_time > 0;
    }

    /** The time the run starts at (s). */
    double
    start_time() const
    {
      return present() ? -settling_time : 0.;
    }

    /** Whether a step of size @p step_size from @p time ends at the release. */
    static bool
    released_by(const double time, const double step_size)
    {
      return time < 0 && time + step_size >= -1e-12;
    }

    /** Length of the settling stage (s); 0: no gate. */
    double settling_time = 0;
    /** x of the gate (m). */
    double position = 0;
  };
} // namespace dilatant

#endif
