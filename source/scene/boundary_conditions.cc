#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>
#include <dilatant/mesh/tank_geometry.h>
#include <dilatant/scene/boundary_conditions.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    const char *condition_names =
      "no-slip|free-slip|prescribed velocity|open|open, normal flow";

    VelocityCondition
    parse_condition(const std::string &name)
    {
      if (name == "no-slip")
        return VelocityCondition::no_slip;
      if (name == "free-slip")
        return VelocityCondition::free_slip;
      if (name == "prescribed velocity")
        return VelocityCondition::prescribed;
      if (name == "open")
        return VelocityCondition::open;
      return VelocityCondition::open_normal;
    }

    bool
    is_open(const VelocityCondition c)
    {
      return c == VelocityCondition::open || c == VelocityCondition::open_normal;
    }

  } // namespace



  template <int dim>
  void
  BoundaryConditions<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    prm.declare_entry("Periodic in x",
                      "false",
                      Patterns::Bool(),
                      "Whether the left and right boundaries are one: "
                      "everything leaving through the right enters through "
                      "the left (an infinite layer, e.g. down a slope). Then "
                      "the conditions of 'left' and 'right' are not used, "
                      "and the tank must have no outlet on them.");
    for (const auto &[name, id] : boundary_names())
      {
        (void)id;
        prm.enter_subsection(name);
        {
          const std::string choices =
            " 'no-slip': u = 0. 'free-slip': zero normal velocity and zero "
            "tangential viscous traction. 'prescribed velocity': u from the "
            "velocity function below. 'open': no velocity constraint, zero "
            "viscous traction and the pore pressure set by 'Pressure "
            "function' (inflow and outflow as the pressure drives them). "
            "'open, normal flow': open with zero tangential velocity (flow "
            "along the normal, e.g. a channel inlet or outlet).";
          prm.declare_entry("Solid velocity",
                            "no-slip",
                            Patterns::Selection(condition_names),
                            "Condition on the solid velocity u_s on boundary '" +
                              name + "'." + choices);
          prm.declare_entry("Fluid velocity",
                            "no-slip",
                            Patterns::Selection(condition_names),
                            "Condition on the fluid velocity u_f on boundary '" +
                              name + "'." + choices);
          prm.declare_entry("Solid velocity function",
                            "0; 0",
                            Patterns::Anything(),
                            "Components of u_s, separated by ';', as "
                            "functions of x, y (m) and t (s), used with "
                            "'prescribed velocity'. Units: m/s.");
          prm.declare_entry("Fluid velocity function",
                            "0; 0",
                            Patterns::Anything(),
                            "Components of u_f, separated by ';', as "
                            "functions of x, y (m) and t (s), used with "
                            "'prescribed velocity'. Units: m/s.");
          prm.declare_entry("Pressure function",
                            "0",
                            Patterns::Anything(),
                            "Excess pore pressure on the boundary as a "
                            "function of x, y (m) and t (s), used where a "
                            "phase is open. Units: Pa.");
        }
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }



  template <int dim>
  void
  BoundaryConditions<dim>::parse_parameters(ParameterHandler  &prm,
                                            const std::string &outlet_wall)
  {
    boundaries.clear();
    prm.enter_subsection("Boundary conditions");
    periodic = prm.get_bool("Periodic in x");
    require_entry(!periodic || (outlet_wall != "left" && outlet_wall != "right"),
                  "Boundary conditions/Periodic in x",
                  prm.get("Periodic in x"),
                  "a periodic tank cannot have its outlet on the left or "
                  "right wall (Geometry/Outlet)");
    for (const auto &[name, id] : boundary_names())
      {
        prm.enter_subsection(name);
        const std::string path = "Boundary conditions/" + name + "/";
        BoundaryData      data;
        data.id          = id;
        data.velocity[0] = parse_condition(prm.get("Solid velocity"));
        data.velocity[1] = parse_condition(prm.get("Fluid velocity"));

        const std::string wall = (name == "outlet") ? outlet_wall : name;
        data.normal_component  = (wall == "bottom" || wall == "top") ? 1 : 0;

        const std::string solid    = prm.get("Solid velocity function");
        const std::string fluid    = prm.get("Fluid velocity function");
        const std::string pressure = prm.get("Pressure function");
        // Each entry on its own first, so that an error names its entry.
        parse_function_entry<dim>(path + "Solid velocity function", solid, dim, true);
        parse_function_entry<dim>(path + "Fluid velocity function", fluid, dim, true);
        parse_function_entry<dim>(path + "Pressure function", pressure, 1, true);
        data.values = parse_function_entry<dim>(path + "velocity and pressure functions",
                                                solid + ";" + fluid + ";" + pressure,
                                                2 * dim + 1,
                                                true);
        prm.leave_subsection();
        boundaries.emplace(name, std::move(data));
      }
    prm.leave_subsection();
  }



  template <int dim>
  VelocityCondition
  BoundaryConditions<dim>::condition(const std::string &boundary,
                                     const unsigned int phase) const
  {
    return boundaries.at(boundary).velocity[phase];
  }



  template <int dim>
  bool
  BoundaryConditions<dim>::pressure_is_prescribed() const
  {
    for (const auto &[name, data] : boundaries)
      if (!(periodic && (name == "left" || name == "right")) &&
          (is_open(data.velocity[0]) || is_open(data.velocity[1])))
        return true;
    return false;
  }



  template <int dim>
  void
  BoundaryConditions<dim>::make_flow_constraints(
    const DoFHandler<dim>     &dof_handler,
    AffineConstraints<double> &constraints,
    const double               time) const
  {
    const unsigned int n_components = 2 * dim + 1;
    if (periodic)
      DoFTools::make_periodicity_constraints(dof_handler,
                                             boundary_id("left"),
                                             boundary_id("right"),
                                             0,
                                             constraints);
    if (gate && time <= 0)
      {
        // The gate of the settling stage: zero x-velocity of both phases
        // on the line x = gate_x, 0 <= y <= gate_height; on owned and ghost
        // cells alike, so that every rank constrains the same DoFs.
        const auto        &fe = dof_handler.get_fe();
        const Quadrature<dim> support(fe.get_unit_support_points());
        FEValues<dim>        values(fe, support, update_quadrature_points);
        std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
        const double tolerance = 1e-9 * std::max(gate_x, gate_height);
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (!cell->is_artificial())
            {
              values.reinit(cell);
              cell->get_dof_indices(indices);
              for (unsigned int i = 0; i < indices.size(); ++i)
                {
                  const unsigned int component = fe.system_to_component_index(i).first;
                  const Point<dim>  &point     = values.quadrature_point(i);
                  if ((component == 0 || component == dim) &&
                      std::abs(point[0] - gate_x) < tolerance &&
                      point[dim - 1] <= gate_height + tolerance &&
                      !constraints.is_constrained(indices[i]))
                    constraints.add_line(indices[i]);
                }
            }
      }
    // interpolate_boundary_values() leaves DoFs that are already constrained
    // alone, so the order of the passes sets the precedence at corners:
    // full velocity (no-slip, prescribed), then pressure, then single
    // components (free-slip, open normal flow).
    for (const unsigned int pass : {0u, 1u, 2u})
      for (const auto &[name, data] : boundaries)
        {
          if (periodic && (name == "left" || name == "right"))
            continue;
          data.values->set_time(time);
          std::vector<bool> mask(n_components, false);
          for (unsigned int phase = 0; phase < 2; ++phase)
            {
              const VelocityCondition c     = data.velocity[phase];
              const unsigned int      first = phase * dim;
              if (pass == 0 && (c == VelocityCondition::no_slip ||
                                c == VelocityCondition::prescribed))
                for (unsigned int d = 0; d < dim; ++d)
                  mask[first + d] = true;
              if (pass == 2 && c == VelocityCondition::free_slip)
                mask[first + data.normal_component] = true;
              if (pass == 2 && c == VelocityCondition::open_normal)
                for (unsigned int d = 0; d < dim; ++d)
                  if (d != data.normal_component)
                    mask[first + d] = true;
              if (pass == 1 && is_open(c))
                mask[2 * dim] = true;
            }
          if (std::find(mask.begin(), mask.end(), true) == mask.end())
            continue;

          // No-slip and free-slip components are zero whatever the function.
          Functions::ZeroFunction<dim> zero(n_components);
          const bool                   use_function =
            (pass == 1) ||
            (pass == 0 &&
             (data.velocity[0] == VelocityCondition::prescribed ||
              data.velocity[1] == VelocityCondition::prescribed));
          if (pass == 0 && use_function)
            {
              // Mixed no-slip / prescribed on one boundary: two calls.
              for (unsigned int phase = 0; phase < 2; ++phase)
                {
                  std::vector<bool> phase_mask(n_components, false);
                  for (unsigned int d = 0; d < dim; ++d)
                    phase_mask[phase * dim + d] = mask[phase * dim + d];
                  const bool prescribed =
                    data.velocity[phase] == VelocityCondition::prescribed;
                  VectorTools::interpolate_boundary_values(
                    dof_handler,
                    data.id,
                    prescribed ? static_cast<const Function<dim> &>(*data.values) :
                                 static_cast<const Function<dim> &>(zero),
                    constraints,
                    ComponentMask(phase_mask));
                }
            }
          else
            VectorTools::interpolate_boundary_values(
              dof_handler,
              data.id,
              use_function ? static_cast<const Function<dim> &>(*data.values) :
                             static_cast<const Function<dim> &>(zero),
              constraints,
              ComponentMask(mask));
        }
  }

  template <int dim>
  void
  BoundaryConditions<dim>::make_periodic(
    parallel::distributed::Triangulation<dim> &triangulation) const
  {
    if (!periodic)
      return;
    std::vector<GridTools::PeriodicFacePair<
      typename parallel::distributed::Triangulation<dim>::cell_iterator>>
      pairs;
    GridTools::collect_periodic_faces(
      triangulation, boundary_id("left"), boundary_id("right"), 0, pairs);
    triangulation.add_periodicity(pairs);
  }

  template class BoundaryConditions<2>;
} // namespace dilatant
