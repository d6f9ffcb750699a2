#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>
#include <dilatant/scene/initial_state.h>

#include <algorithm>
#include <utility>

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
                        Patterns::Double(0., 1.),
                        "Solid volume fraction phi_0 of the granular column "
                        "at gate removal; the fluid above and beside it is "
                        "clear (phi = 0). Must stay below 'Granular "
                        "rheology/Random close packing'. Units: none (volume "
                        "fraction).");
      prm.declare_entry("Column profile",
                        "uniform",
                        Patterns::Selection("uniform|lithostatic"),
                        "Solid fraction inside the column. 'uniform': "
                        "'Column solid fraction' everywhere. 'lithostatic': "
                        "the column settled under its buoyant weight on its "
                        "contact pressure at a fixed plastic fraction "
                        "phi_pl,0 (dp_c/dz = (rho_s - rho_f) g phi, p_c = 0 at "
                        "the top; contact law of 'Granular rheology'); phi "
                        "rises from phi_pl,0 at the top with depth. The run "
                        "reports the mean phi_o and the bed height h_o.");
      prm.declare_entry("Initial plastic solid fraction",
                        "0.609",
                        Patterns::Double(0., 1.),
                        "phi_pl,0 of the lithostatic column (the paper: "
                        "0.609 dense, 0.54 loose Rondon columns); at most "
                        "'Granular rheology/Random close packing'. Units: "
                        "none.");
      prm.declare_entry("Solid fraction function",
                        "",
                        Patterns::Anything(),
                        "If not empty: the initial solid fraction as a "
                        "function of x and y (m), replacing the column (its "
                        "values must lie in [0, 'Granular rheology/Random "
                        "close packing'))). Units: none.");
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
      profile                  = prm.get("Column profile");
      initial_plastic_fraction = prm.get_double("Initial plastic solid fraction");
      const std::string expression = prm.get("Solid fraction function");
      solid_fraction_function.reset();
      if (!expression.empty())
        {
          solid_fraction_function = parse_function_entry<dim>(
            "Initial state/Solid fraction function", expression, 1, false);
        }
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  InitialState<dim>::prepare(const TankGeometry<dim>         &geometry,
                             const physics::GranularRheology &law,
                             const double                     buoyant_weight)
  {
    if (!is_lithostatic())
      return;
    column_top = geometry.column_height;
    column     = physics::lithostatic_column(law,
                                         initial_plastic_fraction,
                                         buoyant_weight,
                                         geometry.column_height);
  }



  template <int dim>
  void
  InitialState<dim>::check_range(const TankGeometry<dim>         &geometry,
                                 const physics::GranularRheology &law) const
  {
    const double      rcp = law.random_close_packing;
    const std::string below_rcp =
      "below 'Granular rheology/Random close packing' (" + format_number(rcp) + ")";
    require_entry(column_solid_fraction < rcp,
                  "Initial state/Column solid fraction",
                  format_number(column_solid_fraction),
                  "it must be " + below_rcp);
    require_entry(initial_plastic_fraction <= rcp,
                  "Initial state/Initial plastic solid fraction",
                  format_number(initial_plastic_fraction),
                  "it must be at most 'Granular rheology/Random close packing' (" +
                    format_number(rcp) + ")");
    if (!solid_fraction_function)
      return;
    // Sampled on a fine lattice of the tank (the mesh does not exist yet).
    const unsigned int n = 200;
    for (unsigned int i = 0; i <= n; ++i)
      for (unsigned int j = 0; j <= n; ++j)
        {
          Point<dim> point;
          point[0]         = geometry.tank_length * i / n;
          point[dim - 1]   = geometry.tank_height * j / n;
          const double phi = solid_fraction_function->value(point);
          require_entry(phi >= 0 && phi < rcp,
                        "Initial state/Solid fraction function",
                        format_number(phi) + " at (" +
                          format_number(point[0]) + ", " +
                          format_number(point[dim - 1]) + ")",
                        "values must lie in [0, " + format_number(rcp) +
                          "), 'Granular rheology/Random close packing'");
        }
  }



  template <int dim>
  double
  InitialState<dim>::solid_fraction(const TankGeometry<dim> &geometry,
                                    const Point<dim>        &point) const
  {
    if (is_lithostatic())
      return column.solid_fraction_at_depth(column_top - point[dim - 1]) *
             geometry.column_indicator(point);
    return column_solid_fraction * geometry.column_indicator(point);
  }



  template <int dim>
  double
  InitialState<dim>::cell_solid_fraction(const TankGeometry<dim> &geometry,
                                         const BoundingBox<dim>  &cell) const
  {
    if (solid_fraction_function)
      return solid_fraction_function->value(cell.center());
    const auto [lower, upper] = cell.get_boundary_points();
    // The column's share of the cell along x (its face) and y (its top).
    double     share  = 1;
    Point<dim> centre = cell.center();
    for (const auto &[axis, edge] :
         {std::pair<unsigned int, double>{0, geometry.column_length},
          {dim - 1, geometry.column_height}})
      {
        const double inside = std::clamp(edge, lower[axis], upper[axis]) - lower[axis];
        share *= inside / (upper[axis] - lower[axis]);
        centre[axis] = lower[axis] + inside / 2;
      }
    if (share <= 0)
      return 0;
    if (share >= 1 - 1e-12) // a whole cell: the profile at its centre
      return solid_fraction(geometry, cell.center());
    return share * solid_fraction(geometry, centre);
  }



  template class InitialState<2>;
} // namespace dilatant
