#ifndef dilatant_discretization_cell_neighbours_h
#define dilatant_discretization_cell_neighbours_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria_iterator_base.h>

#include <array>
#include <vector>

namespace dilatant
{
  /**
   * The cell across face @p f of @p cell (across a periodic boundary too),
   * or an invalid iterator on the domain boundary.
   */
  template <typename Iterator>
  Iterator
  cell_across(const Iterator &cell, const unsigned int f)
  {
    if (!cell->at_boundary(f))
      return cell->neighbor(f);
    if (cell->has_periodic_neighbor(f))
      return cell->periodic_neighbor(f);
    return Iterator();
  }

  /**
   * The active cells across face @p f of the active @p cell: none on the
   * domain boundary, the neighbour (across a periodic boundary too), or,
   * where the face meets finer cells, those cells in the order of its
   * subfaces (neighbor_child_on_subface). Across a periodic boundary the
   * cells must have one size (refused otherwise).
   */
  template <typename Iterator>
  std::vector<Iterator>
  cells_across(const Iterator &cell, const unsigned int f)
  {
    const Iterator across = cell_across(cell, f);
    if (across.state() != dealii::IteratorState::valid)
      return {};
    if (!across->has_children())
      return {across};
    AssertThrow(!cell->at_boundary(f),
                dealii::ExcMessage("Across a periodic boundary the cells must have one "
                                   "size on its two sides."));
    std::vector<Iterator> finer;
    for (unsigned int sf = 0; sf < cell->face(f)->n_children(); ++sf)
      finer.push_back(cell->neighbor_child_on_subface(f, sf));
    return finer;
  }

  /**
   * The faces of @p cell whose outward directions point most nearly along
   * and against @p unit_down (gravity): {below, above}; -1 where no face
   * points that way at all.
   */
  template <int dim, typename Iterator>
  std::array<int, 2>
  faces_below_and_above(const Iterator &cell, const dealii::Tensor<1, dim> &unit_down)
  {
    std::array<int, 2> faces{{-1, -1}};
    double             lowest = 0, highest = 0;
    for (const unsigned int f : cell->face_indices())
      {
        dealii::Tensor<1, dim> normal = cell->face(f)->center() - cell->center();
        const double           along  = normal * unit_down / normal.norm();
        if (along > lowest)
          {
            lowest   = along;
            faces[0] = f;
          }
        if (along < highest)
          {
            highest  = along;
            faces[1] = f;
          }
      }
    return faces;
  }
  /**
   * @p value(neighbour) of the face neighbours of @p cell most nearly
   * below and above it along @p unit_down: {below, above}; -1 where there
   * is none (a wall, the domain boundary, a refined neighbour).
   */
  template <int dim, typename Iterator, typename Value>
  std::array<double, 2>
  values_below_and_above(const Iterator               &cell,
                         const dealii::Tensor<1, dim> &unit_down,
                         const Value                  &value)
  {
    const auto            faces = faces_below_and_above(cell, unit_down);
    std::array<double, 2> values{{-1., -1.}};
    for (const unsigned int i : {0u, 1u})
      if (faces[i] >= 0)
        if (const auto neighbor = cell_across(cell, faces[i]);
            neighbor.state() == dealii::IteratorState::valid && !neighbor->has_children())
          values[i] = value(neighbor);
    return values;
  }

  /**
   * The faces of a cell at the surface of a packing, in any orientation:
   * @p packing, the face towards the neighbour with the most grains among
   * those not above the cell (grains lie on a packing below or beside
   * them, never under one), and @p surface, the face opposite it, with the
   * values of the neighbours across them. Both -1 where no neighbour holds
   * more than the cell, or where either neighbour is missing (a wall, the
   * domain boundary) or of another size (a refinement interface). On a bed
   * of layers it is the cell below and the cell above.
   */
  struct SurfaceFaces
  {
    int    packing        = -1;
    int    surface        = -1;
    double packing_value  = -1;
    double beyond_value   = -1;
  };

  template <int dim, typename Iterator, typename Value>
  SurfaceFaces
  surface_faces(const Iterator &cell, const dealii::Tensor<1, dim> &unit_down, const Value &value)
  {
    const auto same_size = [&](const Iterator &n) {
      return n.state() == dealii::IteratorState::valid && !n->has_children() &&
             n->level() == cell->level();
    };
    const int    above = faces_below_and_above(cell, unit_down)[1];
    SurfaceFaces faces;
    double       most = value(cell);
    for (const unsigned int f : cell->face_indices())
      if (int(f) != above)
        if (const auto n = cell_across(cell, f); same_size(n) && value(n) > most)
          {
            most          = value(n);
            faces.packing = f;
          }
    if (faces.packing < 0)
      return faces;
    // Faces 2a and 2a+1 of a deal.II cell are opposite along axis a.
    const unsigned int opposite = faces.packing ^ 1u;
    const auto         beyond   = cell_across(cell, opposite);
    if (!same_size(beyond))
      return SurfaceFaces();
    faces.surface       = opposite;
    faces.packing_value = most;
    faces.beyond_value  = value(beyond);
    return faces;
  }
} // namespace dilatant

#endif
