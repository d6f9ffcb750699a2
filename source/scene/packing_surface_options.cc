#include <dilatant/input_error.h>
#include <dilatant/physics/granular_rheology.h>
#include <dilatant/scene/packing_surface_options.h>

namespace dilatant
{
  using namespace dealii;

  void
  PackingSurfaceOptions::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Packing surface");
    prm.declare_entry(
      "Cell closures",
      "cell mean",
      Patterns::Selection("cell mean|packed part"),
      "With 'Two-phase flow/Shear-induced pressure': how a cell at the surface of a "
      "packing, partly filled as the surface passes through it, reads p_ss. "
      "'packed part': its grains form a packing of solid fraction phi_e = "
      "phi + s (phi_below - phi)^+, s = clamp(1 - phi_above/phi, 0, 1), "
      "phi_below that of its packing neighbour (the face neighbour with the "
      "most grains, more than the cell, among those not above it) and "
      "phi_above that of the neighbour opposite it, in any orientation (below "
      "and above on a bed, the packing and the fluid beside a flank), which fills "
      "the part f = phi/phi_e of the cell. p_inf is that of phi_e; the "
      "pressure of the packing, p_c + w(phi_e) g(f) p_ss, is the one of its "
      "viscous number (frictional viscosity and dilatancy law); the cell's "
      "mean solid pressure is p_c + f w(phi_e) g(f) p_ss (g: 'Cell fill "
      "threshold'). Inside a packing phi_e = phi "
      "and both are p_c + w(phi) p_ss. The packing of a surface cell is the "
      "top of its neighbour's packing: its p_ss is held to at most the p_ss "
      "of that neighbour, in the cell's share s. 'cell mean': phi_e = phi "
      "everywhere: a partly filled surface cell cannot carry its weight by "
      "its solid pressure. The avalanche scene uses 'packed part' with "
      "'Transport = sharp surface' and 'Cell pressure cap = cell weight' "
      "(doc/model.md, 'Surface cells'; measured against the defaults in "
      "doc/verification/inclined_plane_avalanche.md).");

    prm.declare_entry(
      "Cell pressure cap",
      "cell below",
      Patterns::Selection("cell below|linear profile|cell weight"),
      "With 'Cell closures = packed part': the cap of the p_ss of a "
      "surface cell, in its surface share s; 'below' is its packing "
      "neighbour ('Cell closures'; the cell below on a bed) in all three. "
      "'cell below': the p_ss of that cell. 'linear profile': under clear fluid, the mean over the "
      "packed part of a pressure that falls linearly from the p_ss of the "
      "cell below, at its centre, to 0 at the packing's surface, r = f/(1 + "
      "2 f) of it on a uniform mesh (f the packed fraction of the cell's "
      "height): in steady shear the weight the packed part carries; where "
      "more grains lie on the cell, the p_ss below: (1 - s + s r) times it. "
      "'cell weight': the share r of it that makes the cell's mean solid "
      "pressure the weight above its centre of the grains spread over their "
      "cells, as the discretisation spreads them (1/(1 + 2 f) on a uniform "
      "mesh under clear fluid), with the grains of the cell above; in the "
      "share of that cell that has more grains on it, the p_ss below. The "
      "avalanche scene uses 'cell weight' (doc/model.md, 'Surface cells', "
      "compares the three).");

      prm.declare_entry("Cell fill threshold",
                        format_number(physics::GranularRheology().surface_fill_threshold),
                        Patterns::Double(0., 0.5),
                        "Guard of 'Cell closures = packed part'"
                        ": a cell whose packing fills less than "
                        "this part of it (phi/phi_e) holds only a trace of "
                        "grains, with no p_ss; the weight of p_ss falls from "
                        "the fill at twice this to 0 at this. Must be > 0 "
                        "and at most 0.5. Units: none.");

      prm.declare_entry("Cell pressure gradient",
                        "face distance",
                        Patterns::Selection("face distance|linear profile"),
                        "With 'Two-phase flow/Solid pressure = contact pressure': how the "
                        "solid-pressure gradient reconstructed in a cell "
                        "reads a face neighbour that holds only the top of "
                        "the cell's packing. 'face distance': a neighbour "
                        "with solid pressure counts as a full cell (centre "
                        "difference), one without as the surface of the "
                        "packing at the shared face; the switch between the "
                        "two jumps by a factor 2 as soon as the neighbour's "
                        "pressure turns positive. 'linear profile': a "
                        "neighbour with less than h_n/(2 h_n + h) of the "
                        "cell's pressure (1/3 on a uniform mesh; h, h_n the "
                        "widths of the cell and the neighbour along the "
                        "axis) holds the surface inside it, where a pressure "
                        "falling linearly to 0 gives both cell means; the "
                        "neighbour's own gradient is then that of the "
                        "packing over the part of it the packing fills, in "
                        "the share 1 - phi_beyond/phi_n (phi_beyond of its "
                        "neighbour on the far side), the rest its centre "
                        "differences. Continuous in the pressures, equal to "
                        "the centre difference from that ratio on, and "
                        "exact for a packing at rest (doc/model.md, "
                        "\"Contact pressure\", with its measured effect).");

      prm.declare_entry("Transport",
                        "upwind",
                        Patterns::Selection("upwind|sharp surface"),
                        "How phi crosses the surface face of a cell (the face "
                        "opposite its packing neighbour, as in 'Cell "
                        "closures'; the upper face on a bed). 'upwind': with the "
                        "cell's mean phi, so a packing rising through a cell "
                        "leaks grains into the clear fluid above long before "
                        "its surface reaches that face. 'sharp surface': a "
                        "cell beside sparser grains holds its phi as a "
                        "packing of phi_e against its packing neighbour (phi_e as in "
                        "'Cell closures = packed part') and lets "
                        "out only the share 1 - s (1 - r) of it, s = "
                        "clamp(1 - phi_above/phi, 0, 1), r rising from 0 at "
                        "the fill phi/phi_e = 'Outflow onset fill' "
                        "to 1 when full: a cell inside a packing (s ~ 0) is "
                        "the upwind cell. Conservative; needs 'Two-phase "
                        "flow/Transport solid fraction' and gravity. The "
                        "avalanche scene uses it (doc/model.md, 'Transport of "
                        "phi').");

      prm.declare_entry("Surface cell support",
                        "contacts",
                        Patterns::Selection("contacts|own weight"),
                        "With 'Two-phase flow/Solid pressure = contact pressure': "
                        "the solid pressure of a cell at the surface of a "
                        "packing that rests on grains in contact or on a wall "
                        "(the face neighbour most nearly below it along "
                        "gravity). 'contacts': the contact pressure of its "
                        "mean phi, 0 once phi < phi_pl, so its grains have "
                        "no friction and spread as a suspension. 'own "
                        "weight': at least s phi (rho_s - rho_f) g h / 2, "
                        "the weight above its centre of its grains spread "
                        "over its height h, in its surface share s = "
                        "clamp(1 - phi_above/phi, 0, 1): its grains rest on "
                        "the support, with friction. Needs 'Cell pressure "
                        "gradient = linear profile', which reads a "
                        "neighbour with little pressure continuously. The "
                        "Rondon scenes use it (doc/validation/rondon.md).");

      prm.declare_entry("Outflow onset fill",
                        "0.9",
                        Patterns::Double(0., 0.999),
                        "'Transport = sharp surface': the fill "
                        "phi/phi_e of a surface cell from which its grains "
                        "begin to leave through its surface face (all of them "
                        "at fill 1). Units: none.");
    prm.leave_subsection();
  }



  PackingSurfaceOptions
  PackingSurfaceOptions::parse_parameters(ParameterHandler &prm)
  {
    PackingSurfaceOptions options;
    prm.enter_subsection("Packing surface");
    options.packed_cells = prm.get("Cell closures") == "packed part";
    options.resting_weight = prm.get("Surface cell support") == "own weight";
    const std::string cap = prm.get("Cell pressure cap");
    options.pressure_cap  = cap == "linear profile" ? SurfaceCap::linear_profile :
                            cap == "cell weight"    ? SurfaceCap::cell_weight :
                                                      SurfaceCap::cell_below;
    require_entry(options.pressure_cap == SurfaceCap::cell_below || options.packed_cells,
                  "Packing surface/Cell pressure cap",
                  cap,
                  "needs 'Packing surface/Cell closures = packed part'");
    options.fill_threshold = prm.get_double("Cell fill threshold");
    require_entry(options.fill_threshold > 0,
                  "Packing surface/Cell fill threshold",
                  prm.get("Cell fill threshold"),
                  "it must be > 0");
    options.linear_pressure_gradient = prm.get("Cell pressure gradient") == "linear profile";
    require_entry(!options.resting_weight || options.linear_pressure_gradient,
                  "Packing surface/Surface cell support",
                  prm.get("Surface cell support"),
                  "needs 'Packing surface/Cell pressure gradient = linear profile' (with "
                  "'face distance' a trace of grains above a packing would switch its "
                  "gradient to the centre difference)");
    options.sharp_transport          = prm.get("Transport") == "sharp surface";
    options.outflow_onset_fill       = prm.get_double("Outflow onset fill");
    prm.leave_subsection();
    return options;
  }
} // namespace dilatant
