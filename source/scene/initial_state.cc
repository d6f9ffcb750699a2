#include <dilatant/input_error.h>
#include <dilatant/scene/initial_state.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  InitialState<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial state");
    {
      prm.declare_entry("Column solid fraction",
                        "0.61",
                        Patterns::Double(0., 0.625),
                        "Solid volume fraction phi_0 of the granular column "
                        "at gate removal; the fluid above and beside it is "
                        "clear (phi = 0). Must stay below random close "
                        "packing, 0.625. Units: none (volume fraction).");
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  InitialState<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial state");
    {
      column_solid_fraction = prm.get_double("Column solid fraction");
      require_entry(column_solid_fraction < 0.625,
                    "Initial state/Column solid fraction",
                    prm.get("Column solid fraction"),
                    "it must be below random close packing, 0.625");
    }
    prm.leave_subsection();
  }



  template <int dim>
  double
  InitialState<dim>::solid_fraction(const TankGeometry<dim> &geometry,
                                    const Point<dim>        &point) const
  {
    return column_solid_fraction * geometry.column_indicator(point);
  }



  template <int dim>
  InitialState<dim>::SolidFraction::SolidFraction(
    const InitialState      &state,
    const TankGeometry<dim> &geometry)
    : state(state)
    , geometry(geometry)
  {}



  template <int dim>
  double
  InitialState<dim>::SolidFraction::value(const Point<dim> &point,
                                          const unsigned int) const
  {
    return state.solid_fraction(geometry, point);
  }

  template class InitialState<2>;
} // namespace dilatant
