#include <dilatant/input_error.h>
#include <dilatant/mesh/tank_geometry.h>

#include <deal.II/grid/grid_generator.h>

#include <stdexcept>

namespace dilatant
{
  using namespace dealii;

  const std::vector<std::pair<std::string, types::boundary_id>> &
  boundary_names()
  {
    static const std::vector<std::pair<std::string, types::boundary_id>> names = {
      {"left", BoundaryId::left},
      {"right", BoundaryId::right},
      {"bottom", BoundaryId::bottom},
      {"top", BoundaryId::top},
      {"outlet", BoundaryId::outlet}};
    return names;
  }



  types::boundary_id
  boundary_id(const std::string &name)
  {
    for (const auto &[known, id] : boundary_names())
      if (known == name)
        return id;
    throw std::invalid_argument("Unknown boundary name '" + name + "'.");
  }



  template <int dim>
  void
  TankGeometry<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    {
      prm.declare_entry("Tank length",
                        "0.2",
                        Patterns::Double(0.),
                        "Horizontal extent L_t of the tank, from the left "
                        "(back) wall at x = 0 to the right wall. Units: m.");
      prm.declare_entry("Tank height",
                        "0.08",
                        Patterns::Double(0.),
                        "Vertical extent H_t of the tank, from the bottom at "
                        "y = 0 to the top. Units: m.");
      prm.declare_entry("Column length",
                        "0.06",
                        Patterns::Double(0.),
                        "Horizontal extent L_0 of the initial granular "
                        "column, which stands against the left wall. Must "
                        "not exceed the tank length. Units: m.");
      prm.declare_entry("Column height",
                        "0.042",
                        Patterns::Double(0.),
                        "Vertical extent H_0 of the initial granular column. "
                        "Must not exceed the tank height. Units: m.");
      prm.declare_entry("X repetitions",
                        "5",
                        Patterns::Integer(1),
                        "Number of coarse cells along x, before the initial "
                        "global refinement. Choose it with the y repetitions "
                        "so that coarse cells are about square. Units: none.");
      prm.declare_entry("Y repetitions",
                        "2",
                        Patterns::Integer(1),
                        "Number of coarse cells along y, before the initial "
                        "global refinement. Units: none.");

      prm.enter_subsection("Outlet");
      {
        prm.declare_entry("Wall",
                          "none",
                          Patterns::Selection("none|left|right|bottom|top"),
                          "Wall that carries an outlet patch with boundary "
                          "name 'outlet' (for example the pump of the "
                          "breaching tank), or 'none'.");
        prm.declare_entry("Start",
                          "0",
                          Patterns::Double(0.),
                          "Start of the outlet patch along its wall: the y "
                          "coordinate on the left and right walls, the x "
                          "coordinate on the bottom and top. Coarse faces "
                          "whose centres lie in [Start, End] form the patch. "
                          "Units: m.");
        prm.declare_entry("End",
                          "0",
                          Patterns::Double(0.),
                          "End of the outlet patch along its wall (see "
                          "Start). Units: m.");
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  TankGeometry<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    {
      tank_length   = prm.get_double("Tank length");
      tank_height   = prm.get_double("Tank height");
      column_length = prm.get_double("Column length");
      column_height = prm.get_double("Column height");
      x_repetitions = prm.get_integer("X repetitions");
      y_repetitions = prm.get_integer("Y repetitions");

      require_entry(tank_length > 0,
                    "Geometry/Tank length",
                    prm.get("Tank length"),
                    "it must be > 0 m");
      require_entry(tank_height > 0,
                    "Geometry/Tank height",
                    prm.get("Tank height"),
                    "it must be > 0 m");
      require_entry(column_length <= tank_length,
                    "Geometry/Column length",
                    prm.get("Column length"),
                    "the column must fit in the tank: at most the "
                    "'Geometry/Tank length' of " +
                      prm.get("Tank length") + " m");
      require_entry(column_height <= tank_height,
                    "Geometry/Column height",
                    prm.get("Column height"),
                    "the column must fit in the tank: at most the "
                    "'Geometry/Tank height' of " +
                      prm.get("Tank height") + " m");

      prm.enter_subsection("Outlet");
      {
        outlet_wall  = prm.get("Wall");
        outlet_start = prm.get_double("Start");
        outlet_end   = prm.get_double("End");
        if (outlet_wall != "none")
          {
            const bool   vertical_wall = (outlet_wall == "left" ||
                                        outlet_wall == "right");
            const double wall_length =
              vertical_wall ? tank_height : tank_length;
            require_entry(outlet_start < outlet_end,
                          "Geometry/Outlet/Start",
                          prm.get("Start"),
                          "it must be smaller than 'Geometry/Outlet/End' (" +
                            prm.get("End") + " m)");
            require_entry(outlet_end <= wall_length,
                          "Geometry/Outlet/End",
                          prm.get("End"),
                          "the outlet must lie on the " + outlet_wall +
                            " wall, whose length is " +
                            format_number(wall_length) + " m");
            // The patch is made of coarse faces: it must contain a centre.
            const unsigned int n_faces =
              vertical_wall ? y_repetitions : x_repetitions;
            const double face_size = wall_length / n_faces;
            bool         has_face  = false;
            for (unsigned int i = 0; i < n_faces; ++i)
              {
                const double centre = (i + 0.5) * face_size;
                has_face |=
                  (centre >= outlet_start && centre <= outlet_end);
              }
            require_entry(has_face,
                          "Geometry/Outlet/Start",
                          prm.get("Start"),
                          "the interval [Start, End] = [" + prm.get("Start") +
                            ", " + prm.get("End") +
                            "] m contains no centre of a coarse face (coarse "
                            "faces on that wall are " +
                            format_number(face_size) +
                            " m long); widen the interval or raise the "
                            "repetitions");
          }
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  TankGeometry<dim>::create_coarse_mesh(Triangulation<dim> &triangulation) const
  {
    static_assert(dim == 2, "The tank geometry is two-dimensional.");
    GridGenerator::subdivided_hyper_rectangle(triangulation,
                                              {x_repetitions, y_repetitions},
                                              Point<dim>(0, 0),
                                              Point<dim>(tank_length,
                                                         tank_height),
                                              /*colorize=*/true);
    // colorize numbers faces x=0, x=L, y=0, y=H as 0, 1, 2, 3, which is the
    // order of BoundaryId. Mark the outlet on the coarse faces.
    if (outlet_wall == "none")
      return;
    const types::boundary_id wall = boundary_id(outlet_wall);
    const unsigned int       along =
      (wall == BoundaryId::left || wall == BoundaryId::right) ? 1 : 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && face->boundary_id() == wall)
          {
            const double c = face->center()[along];
            if (c >= outlet_start && c <= outlet_end)
              face->set_boundary_id(BoundaryId::outlet);
          }
  }



  template <int dim>
  double
  TankGeometry<dim>::column_indicator(const Point<dim> &point) const
  {
    // A relative tolerance catches mesh nodes on the column edge.
    const double tolerance = 1e-10 * std::max(tank_length, tank_height);
    const auto   step      = [tolerance](const double x, const double edge) {
      return x < edge - tolerance ? 1. : (x <= edge + tolerance ? 0.5 : 0.);
    };
    return step(point[0], column_length) * step(point[1], column_height);
  }



  template class TankGeometry<2>;
} // namespace dilatant
