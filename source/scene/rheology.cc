#include <dilatant/input_error.h>
#include <dilatant/scene/packing_surface_options.h>
#include <dilatant/scene/rheology.h>

namespace dilatant
{
  using namespace dealii;

  void
  Rheology::declare_parameters(ParameterHandler &prm)
  {
    const physics::GranularRheology d; // the paper's values
    const auto number = [](const double v) { return format_number(v); };
    prm.enter_subsection("Granular rheology");
    {
      prm.declare_entry("Static friction coefficient", number(d.static_friction),
                        Patterns::Double(0.),
                        "mu_s of mu(I_v) = mu_s + dmu / (I_0 / I_v + 1). Units: none.");
      prm.declare_entry("Friction coefficient increment", number(d.friction_increment),
                        Patterns::Double(0.),
                        "dmu of mu(I_v). Units: none.");
      prm.declare_entry("Reference viscous number", number(d.reference_viscous_number),
                        Patterns::Double(0.),
                        "I_0 of mu(I_v). Must be > 0. Units: none.");
      prm.declare_entry("Critical solid fraction", number(d.critical_solid_fraction),
                        Patterns::Double(0., 0.625),
                        "phi_c, the solid fraction of quasi-static shear; "
                        "phi_inf = phi_c / (1 + sqrt(I_v)). Units: none.");
      prm.declare_entry("Random close packing", number(d.random_close_packing),
                        Patterns::Double(0., 1.),
                        "phi_rcp of the contact pressure law. Units: none.");
      prm.declare_entry("Contact modulus", number(d.contact_modulus),
                        Patterns::Double(0.),
                        "E of p_c = E (phi - phi_pl)^3 / (phi_rcp - phi)^5. "
                        "The paper uses 0.1 to 100 Pa. Units: Pa.");
      prm.declare_entry("Contact pressure law", "paper",
                        Patterns::Selection("paper|linear"),
                        "'paper': p_c = E (phi - phi_pl)^3 / (phi_rcp - phi)^5 "
                        "for phi >= phi_pl. 'linear': p_c = M (phi - phi_pl) "
                        "for phi >= phi_pl, with M the 'Linear contact "
                        "modulus' (for verification against linear "
                        "consolidation theory).");
      prm.declare_entry("Linear contact modulus", number(d.linear_contact_modulus),
                        Patterns::Double(0.),
                        "M of the linear contact pressure law. Units: Pa.");
      prm.declare_entry("Dilatancy factor", number(d.dilatancy_factor),
                        Patterns::Double(0.),
                        "K1 of delta = K1 (phi - phi_inf). Units: none.");
      prm.declare_entry("Shear-induced pressure relaxation factor",
                        number(d.relaxation_factor), Patterns::Double(0.),
                        "K2 of d p_ss/dt = -K2 (p_ss - p_inf) |S|. Units: none.");
      prm.declare_entry("Maximum dilatancy coefficient", number(d.max_dilatancy),
                        Patterns::Double(0.),
                        "Guard: delta is clamped to [-this, this]. Units: none.");
      prm.declare_entry("Shear rate regularization", number(d.shear_rate_regularization),
                        Patterns::Double(0.),
                        "Guard: lambda_r of nu_s = mu p_s / (rho_s sqrt(|S|^2 + "
                        "lambda_r^2)). Must be > 0. Units: 1/s.");
      prm.declare_entry("Maximum solid kinematic viscosity",
                        number(d.max_solid_viscosity), Patterns::Double(0.),
                        "Guard: nu_s is capped at this. Units: m^2/s.");
      prm.declare_entry("Viscous number pressure floor", number(d.pressure_floor),
                        Patterns::Double(0.),
                        "Guard: I_v = rho_f nu_f |S| / max(p_s, this). Must be "
                        "> 0. Units: Pa.");
      prm.declare_entry("Contact pressure guard distance",
                        number(d.contact_guard_distance), Patterns::Double(0., 0.1),
                        "Guard: above phi_rcp - this, p_c continues along its "
                        "tangent (C1, finite at and beyond phi_rcp). Must be > 0. "
                        "Units: none.");
      prm.declare_entry("Shear-induced pressure guard",
                        number(d.shear_pressure_guard), Patterns::Double(0., 1.),
                        "Guard: p_inf = rho_f nu_f |S| / max(|phi_c/phi - 1|, "
                        "this)^2. Must be > 0. Units: none.");
      prm.declare_entry("Granular network solid fraction",
                        number(d.network_solid_fraction),
                        Patterns::Double(0., 1.),
                        "Dilatancy and the shear-induced pressure are laws of "
                        "a sheared packing: in cells with phi at most this "
                        "the grains form no network, p_ss is 0 and phi_pl does "
                        "not change (it only moves with the grains). A nearly "
                        "empty cell above a packing must not carry the "
                        "packing's p_ss: the drag that holds its grains "
                        "vanishes like phi^2, the push of grad p_ss does not. "
                        "Also the guard of p_inf: it uses max(phi, this). "
                        "Must be > 0. Units: none.");
      prm.declare_entry("Granular network transition width",
                        number(d.network_transition_width),
                        Patterns::Double(0., 1.),
                        "Guard: p_ss enters the solid pressure with a weight "
                        "rising linearly from 0 at the network fraction to 1 "
                        "at the network fraction plus this, so that p_s has "
                        "no jump where a cell crosses the network fraction. "
                        "Must be > 0. Units: none.");
      prm.declare_entry("Mixture viscosity maximum packing",
                        number(d.mixture_max_packing), Patterns::Double(0., 1.),
                        "phi_max of nu_mix = nu_f (1 + 2.5 phi / (1 - "
                        "phi/phi_max)). Units: none.");
      prm.declare_entry("Mixture viscosity guard", number(d.mixture_guard),
                        Patterns::Double(0., 1.),
                        "Guard: 1 - phi/phi_max is floored at this. Must be > 0. "
                        "Units: none.");
    }
    prm.leave_subsection();
  }



  void
  Rheology::parse_parameters(ParameterHandler &prm)
  {
    law.surface_fill_threshold = PackingSurfaceOptions::parse_parameters(prm).fill_threshold;
    prm.enter_subsection("Granular rheology");
    {
      law.static_friction          = prm.get_double("Static friction coefficient");
      law.friction_increment       = prm.get_double("Friction coefficient increment");
      law.reference_viscous_number = prm.get_double("Reference viscous number");
      law.critical_solid_fraction  = prm.get_double("Critical solid fraction");
      law.random_close_packing     = prm.get_double("Random close packing");
      law.contact_modulus          = prm.get_double("Contact modulus");
      law.linear_contact_law = prm.get("Contact pressure law") == "linear";
      law.linear_contact_modulus = prm.get_double("Linear contact modulus");
      law.dilatancy_factor         = prm.get_double("Dilatancy factor");
      law.relaxation_factor =
        prm.get_double("Shear-induced pressure relaxation factor");
      law.max_dilatancy = prm.get_double("Maximum dilatancy coefficient");
      law.shear_rate_regularization = prm.get_double("Shear rate regularization");
      law.max_solid_viscosity = prm.get_double("Maximum solid kinematic viscosity");
      law.pressure_floor      = prm.get_double("Viscous number pressure floor");
      law.contact_guard_distance =
        prm.get_double("Contact pressure guard distance");
      law.shear_pressure_guard = prm.get_double("Shear-induced pressure guard");
      law.network_solid_fraction =
        prm.get_double("Granular network solid fraction");
      law.network_transition_width =
        prm.get_double("Granular network transition width");
      law.mixture_max_packing = prm.get_double("Mixture viscosity maximum packing");
      law.mixture_guard       = prm.get_double("Mixture viscosity guard");

      const std::string path = "Granular rheology/";
      for (const auto &[entry, value] :
           {std::pair<const char *, double>{"Reference viscous number",
                                            law.reference_viscous_number},
            {"Shear rate regularization", law.shear_rate_regularization},
            {"Viscous number pressure floor", law.pressure_floor},
            {"Contact pressure guard distance", law.contact_guard_distance},
            {"Shear-induced pressure guard", law.shear_pressure_guard},
            {"Granular network solid fraction", law.network_solid_fraction},
            {"Granular network transition width", law.network_transition_width},
            {"Mixture viscosity guard", law.mixture_guard}})
        require_entry(value > 0, path + entry, prm.get(entry), "it must be > 0");
      require_entry(law.critical_solid_fraction < law.random_close_packing,
                    path + "Critical solid fraction",
                    prm.get("Critical solid fraction"),
                    "it must be below 'Random close packing' (" +
                      prm.get("Random close packing") + ")");
    }
    prm.leave_subsection();
  }
} // namespace dilatant
