#ifndef dilatant_scene_packing_surface_options_h
#define dilatant_scene_packing_surface_options_h

#include <deal.II/base/parameter_handler.h>

namespace dilatant
{
  /**
   * How the cells at the surface of a packing, partly filled as the surface
   * passes through them, are read: subsection "Packing surface", declared
   * and parsed here, used by the granular state (closures, p_ss cap), the
   * rheology (fill threshold), the contact-pressure gradient and the
   * transport of phi.
   */
  struct PackingSurfaceOptions
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    static PackingSurfaceOptions
    parse_parameters(dealii::ParameterHandler &prm);

    /** 'Cell closures = packed part' (else 'cell mean'). */
    bool packed_cells = false;
    /** 'Cell pressure cap': what caps the p_ss of a surface cell. */
    enum class SurfaceCap
    {
      cell_below,
      linear_profile,
      cell_weight
    } pressure_cap = SurfaceCap::cell_below;
    /** 'Cell fill threshold'. */
    double fill_threshold = 0.1;
    /** 'Cell pressure gradient = linear profile' (else 'face distance'). */
    bool linear_pressure_gradient = false;
    /** 'Transport = sharp surface' (else 'upwind'). */
    bool sharp_transport = false;
    /** 'Surface cell support = own weight' (else 'contacts'). */
    bool resting_weight = false;
    /** 'Outflow onset fill'. */
    double outflow_onset_fill = 0.9;
  };
} // namespace dilatant

#endif
