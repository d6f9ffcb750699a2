#include <dilatant/input_error.h>
#include <dilatant/scene/gate.h>

#include <deal.II/base/utilities.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  Gate<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Gate");
    {
      prm.declare_entry("Settling time",
                        "0",
                        Patterns::Double(0.),
                        "A sedimentation stage before the release: the run "
                        "starts at t = -(this time) with the column held by "
                        "the gate, which is removed at t = 0. The grains "
                        "settle onto their contact pressure meanwhile. 0: no "
                        "gate, no settling stage. Units: s.");
      prm.declare_entry("Position",
                        "column face",
                        Patterns::Anything(),
                        "x of the gate, a vertical line over the tank height "
                        "(impermeable and free-slip for both phases): "
                        "'column face', the face of the column at x = "
                        "'Geometry/Column length', or a number inside the "
                        "tank. Units: m.");
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  Gate<dim>::parse_parameters(ParameterHandler &prm, const TankGeometry<dim> &geometry)
  {
    prm.enter_subsection("Gate");
    {
      settling_time            = prm.get_double("Settling time");
      const std::string entry  = prm.get("Position");
      const std::string allowed = "it must be 'column face' or a position x in (0, " +
                                  format_number(geometry.tank_length) + ") m";
      if (entry == "column face")
        position = geometry.column_length;
      else
        {
          try
            {
              position = Utilities::string_to_double(entry);
            }
          catch (...)
            {
              require_entry(false, "Gate/Position", entry, allowed);
            }
          require_entry(position > 0 && position < geometry.tank_length,
                        "Gate/Position",
                        entry,
                        allowed);
        }
    }
    prm.leave_subsection();
  }

  template class Gate<2>;
} // namespace dilatant
