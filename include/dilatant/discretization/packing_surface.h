#ifndef dilatant_discretization_packing_surface_h
#define dilatant_discretization_packing_surface_h

#include <cmath>

namespace dilatant
{
  /**
   * Where the surface of a packing lies inside a partly filled cell, read
   * from the mean solid pressures of two face neighbours along one axis:
   * the partial cell (width h_partial) on the side of the surface, the full
   * cell (width h_full) on the side of the packing, and a pressure that
   * falls linearly, with gradient G, to 0 at the surface, a distance a past
   * their shared face. The cell means are then
   *   p_full = G (a + h_full / 2),   p_partial = G a^2 / (2 h_partial),
   * exact for the linear pressure of a packing at rest under its weight.
   * This is the 'linear profile' reading of 'Packing
   * surface/Cell pressure gradient' (doc/model.md, "Contact pressure").
   */

  /**
   * The largest ratio p_partial / p_full of the reading: the surface at
   * the far face of the partial cell (a = h_partial). Above it the two
   * cells are full and the centre difference is exact.
   */
  inline double
  partial_cell_pressure_ratio(const double h_partial, const double h_full)
  {
    return h_partial / (2 * h_partial + h_full);
  }

  /**
   * The depth a (m) of the packing inside the partial cell for the ratio
   * r = p_partial / p_full, the positive root of
   * a^2 - 2 r h_partial a - r h_partial h_full = 0: 0 at r = 0, h_partial at
   * r = partial_cell_pressure_ratio(). It grows like sqrt(r) from 0.
   */
  inline double
  packing_depth_in_partial_cell(const double pressure_ratio,
                                const double h_partial,
                                const double h_full)
  {
    const double r = pressure_ratio * h_partial;
    return r + std::sqrt(r * r + r * h_full);
  }

  /**
   * The packing's gradient over the whole partial cell per unit pressure
   * of the full cell (1/m): G a / h_partial with G = p_full / (a + h_full/2),
   * the mean of a gradient G that acts over the depth a only.
   */
  inline double
  partial_cell_gradient_weight(const double depth,
                               const double h_partial,
                               const double h_full)
  {
    return depth / (h_partial * (depth + h_full / 2));
  }

  /**
   * The solid pressure of a surface cell that rests on a support, with
   * 'Packing surface/Surface cell support = own weight': the weight above
   * its centre of its grains spread over its height @p height, in its
   * surface share @p share: share phi W h / 2, W = (rho_s - rho_f) g along
   * gravity (@p buoyant_weight, Pa/m).
   */
  inline double
  resting_surface_pressure(const double phi,
                           const double share,
                           const double buoyant_weight,
                           const double height)
  {
    return phi > 0 ? 0.5 * share * phi * buoyant_weight * height : 0.;
  }

  /**
   * The share of the packing's gradient in the gradient of a partial cell
   * of solid fraction @p phi whose neighbour beyond it, away from the
   * packing, holds @p phi_beyond: 1 - phi_beyond/phi clamped to [0, 1]; 1
   * under clear fluid, 0 where the far side is as full as the cell (the
   * cell then is no surface).
   */
  inline double
  partial_cell_surface_share(const double phi_beyond, const double phi)
  {
    if (phi <= 0)
      return 0;
    const double share = 1 - phi_beyond / phi;
    return share < 0 ? 0. : (share > 1 ? 1. : share);
  }
  /**
   * 'Packing surface/Transport = sharp surface': the part of its
   * phi that a cell carries out through its surface face (surface_faces():
   * the upper face on a bed). A cell of solid fraction @p phi beside
   * @p phi_above beyond that face, whose grains form a packing of
   * @p phi_packed against its packing neighbour
   * (physics::packed_solid_fraction), holds clear fluid at that face
   * until the packing fills it: of the fill f = phi/phi_packed, nothing
   * leaves below @p onset_fill, all of phi at f = 1, linearly between.
   * Weighted by the surface share s = clamp(1 - phi_above/phi, 0, 1), so
   * that a cell inside a packing (s ~ 0) is the upwind cell it always was:
   *   1 - s (1 - clamp((f - onset_fill)/(1 - onset_fill), 0, 1)).
   */
  inline double
  surface_outflow_share(const double phi,
                        const double phi_packed,
                        const double phi_above,
                        const double onset_fill)
  {
    if (!(phi > 0) || !(phi_packed > phi))
      return 1;
    const double fill = phi / phi_packed;
    const double ramp = fill <= onset_fill ? 0. : (fill - onset_fill) / (1 - onset_fill);
    return 1 - partial_cell_surface_share(phi_above, phi) * (1 - ramp);
  }
} // namespace dilatant

#endif
