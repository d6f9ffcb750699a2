#ifndef dilatant_scene_initial_state_h
#define dilatant_scene_initial_state_h

#include <dilatant/mesh/tank_geometry.h>
#include <dilatant/physics/lithostatic_column.h>

#include <memory>
#include <string>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /**
   * The state at gate removal (t = 0): a granular column of uniform solid
   * fraction in clear fluid at rest, or a solid fraction given as a function
   * (verification scenes).
   */
  template <int dim>
  class InitialState
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /**
     * With 'Column profile = lithostatic': compute phi(y) of the column
     * settled on its contact pressure at phi_pl,0, for the contact law
     * @p law and the buoyant weight (rho_s - rho_f) g (N/m^3).
     */
    void
    prepare(const TankGeometry<dim>         &geometry,
            const physics::GranularRheology &law,
            const double                     buoyant_weight);

    /** Whether the column is lithostatic, and then its profile. */
    bool
    is_lithostatic() const
    {
      return profile == "lithostatic";
    }

    const physics::LithostaticColumn &
    lithostatic_profile() const
    {
      return column;
    }

    /**
     * Throws InputError unless phi_0 and the solid fraction function in the
     * tank lie in [0, phi_rcp) and phi_pl,0 is at most phi_rcp (@p law).
     */
    void
    check_range(const TankGeometry<dim> &geometry, const physics::GranularRheology &law) const;

    /**
     * The initial solid fraction of a cell, given by its bounding box
     * @p cell: a 'Solid fraction function' at its centre; in the column
     * scene, in a cell inside or outside the column phi_0 at its centre, in
     * a cell the column's top or face cuts the column's share of the cell
     * times phi_0 at the centre of that share, so that the column holds its
     * solid volume on any mesh.
     */
    double
    cell_solid_fraction(const TankGeometry<dim>        &geometry,
                        const dealii::BoundingBox<dim> &cell) const;

    /** phi_0, the solid fraction of a uniform column. */
    double column_solid_fraction = 0;

    /** "uniform" or "lithostatic", and phi_pl,0 of the latter. */
    std::string profile                   = "uniform";
    double      initial_plastic_fraction = 0.609;


    /** A user function phi(x, y) that replaces the column, if given. */
    std::shared_ptr<dealii::FunctionParser<dim>> solid_fraction_function;

  private:
    /** phi_0 (uniform or lithostatic) times the column indicator. */
    double
    solid_fraction(const TankGeometry<dim>  &geometry,
                   const dealii::Point<dim> &point) const;

    physics::LithostaticColumn column;
    double                     column_top = 0;
  };
} // namespace dilatant

#endif
