#ifndef dilatant_mesh_tank_geometry_h
#define dilatant_mesh_tank_geometry_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <string>
#include <utility>
#include <vector>

namespace dilatant
{
  /**
   * Boundary ids of the tank. Every other part of the code (boundary
   * conditions, probes, output) refers to boundaries by these names.
   */
  namespace BoundaryId
  {
    constexpr dealii::types::boundary_id left   = 0;
    constexpr dealii::types::boundary_id right  = 1;
    constexpr dealii::types::boundary_id bottom = 2;
    constexpr dealii::types::boundary_id top    = 3;
    constexpr dealii::types::boundary_id outlet = 4;
  } // namespace BoundaryId

  /**
   * Symbolic names of the boundary ids, as written in parameter files, in
   * the order of the ids.
   */
  const std::vector<std::pair<std::string, dealii::types::boundary_id>> &
  boundary_names();

  /** The id of the boundary called @p name; throws for an unknown name. */
  dealii::types::boundary_id
  boundary_id(const std::string &name);

  /**
   * A rectangular tank [0, L_t] x [0, H_t] (x along the bottom, y up) with a
   * rectangular granular column [0, L_c] x [0, H_c] against the left wall,
   * held by a gate that is removed at t = 0. An optional outlet patch on one
   * wall gets a boundary id of its own (the pump of the breaching tank).
   */
  template <int dim>
  class TankGeometry
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse subsection "Geometry"; throws InputError on bad values. */
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /**
     * Fill @p triangulation (empty) with the coarse mesh of the tank and set
     * the boundary ids. The outlet is marked on coarse faces, so that every
     * refined or repartitioned mesh inherits it; its extent is therefore that
     * of the coarse faces whose centres lie inside [start, end].
     */
    void
    create_coarse_mesh(dealii::Triangulation<dim> &triangulation) const;

    /**
     * 1 inside the initial granular column, 0 outside, and on its edge the
     * mean of the two sides (1/2 on the top and the gate, 1/4 at the corner).
     * With that convention the nodal interpolant of the column on a mesh
     * whose lines meet the column edges holds exactly the column's volume.
     */
    double
    column_indicator(const dealii::Point<dim> &point) const;

    double tank_length   = 0;
    double tank_height   = 0;
    double column_length = 0;
    double column_height = 0;

    unsigned int x_repetitions = 1;
    unsigned int y_repetitions = 1;

    /** Wall that carries the outlet patch, or "none". */
    std::string outlet_wall  = "none";
    double      outlet_start = 0;
    double      outlet_end   = 0;
  };
} // namespace dilatant

#endif
