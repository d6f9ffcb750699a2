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
} // namespace dilatant

#endif
