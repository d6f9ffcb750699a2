#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/packing_surface.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/input_error.h>
#include <dilatant/physics/strain_rate.h>
#include <dilatant/scene/granular_state.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  GranularState<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Two-phase flow");
    prm.declare_entry("Dilatancy",
                      "false",
                      Patterns::Bool(),
                      "Whether the plastic solid fraction phi_pl evolves by "
                      "the dilatancy law d phi_pl/dt = -phi_pl delta |S|, "
                      "delta = K1 (phi - phi_inf(I_v)) (a field moving with "
                      "the grains). 'false': phi_pl is the 'Initial state/"
                      "Initial plastic solid fraction' everywhere and "
                      "nothing of it is stored or computed.");
    prm.declare_entry("Shear-induced pressure",
                      "false",
                      Patterns::Bool(),
                      "Whether the solid pressure includes the shear-induced "
                      "pressure p_ss, d p_ss/dt = -K2 (p_ss - p_inf) |S| (a "
                      "field moving with the grains, 0 at t = 0), so that "
                      "p_s = p_c + p_ss. 'false': p_s = p_c and nothing of "
                      "it is stored or computed.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  GranularState<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Two-phase flow");
    dilatancy              = prm.get_bool("Dilatancy");
    shear_induced_pressure = prm.get_bool("Shear-induced pressure");
    prm.leave_subsection();
    const PackingSurfaceOptions surface = PackingSurfaceOptions::parse_parameters(prm);
    packed_surface_cells                = surface.packed_cells;
    surface_cap                         = surface.pressure_cap;
    resting_weight                      = surface.resting_weight;
  }



  template <int dim>
  void
  GranularState<dim>::update_resting_pressure(const TransportSystem<dim>      &transport,
                                              const Tensor<1, dim>            &gravity,
                                              const double                     density_difference,
                                              const physics::GranularRheology &law)
  {
    if (!resting_weight || gravity.norm() == 0)
      return;
    const auto &dofs = transport.get_dof_handler();
    const auto &phi  = transport.solid_fraction();
    TrilinosWrappers::MPI::Vector pressure(dofs.locally_owned_dofs(), dofs.get_communicator());
    const auto value = [&](const auto &cell) { return std::max(cell_value(phi, cell), 0.); };
    const Tensor<1, dim> unit_down = gravity / gravity.norm();
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double phi_K = value(cell);
          const auto   i     = cell_dof(cell);
          pressure[i]        = 0;
          const auto faces   = faces_below_and_above(cell, unit_down);
          if (phi_K <= 0 || faces[0] < 0)
            continue;
          // The support: a wall, or a neighbour whose grains touch.
          const auto below     = cell_across(cell, faces[0]);
          const bool supported =
            below.state() != IteratorState::valid ||
            (!below->has_children() &&
             physics::contact_pressure(law, value(below), plastic_fraction(cell_dof(below))) > 0);
          if (!supported)
            continue;
          // No neighbour above (the domain's top, a refined neighbour)
          // counts as clear fluid.
          const double phi_above = values_below_and_above(cell, unit_down, value)[1];
          const double share =
            partial_cell_surface_share(std::max(phi_above, 0.), phi_K);
          // The weight per height along the face normal below (g cos theta
          // on a tilted bed).
          const Tensor<1, dim> half = cell->face(faces[0])->center() - cell->center();
          const double weight = density_difference * gravity.norm() *
                                std::abs(unit_down * half) / half.norm();
          pressure[i] = resting_surface_pressure(phi_K, share, weight, 2 * half.norm());
        }
    pressure.compress(VectorOperation::insert);
    // The layout of the present mesh (it may have been adapted).
    resting_solid_pressure = transport.make_field(0.);
    resting_solid_pressure = pressure;
  }



  template <int dim>
  void
  GranularState<dim>::initialize(const TransportSystem<dim> &transport,
                                 const double initial_plastic_fraction)
  {
    uniform_plastic_fraction = initial_plastic_fraction;
    if (dilatancy)
      {
        phi_pl       = transport.make_field(initial_plastic_fraction);
        plastic_rate = transport.make_field(0.);
      }
    if (shear_induced_pressure)
      p_ss = transport.make_field(0.);
  }



  template <int dim>
  void
  GranularState<dim>::update_surface_packing(const TransportSystem<dim> &transport,
                                             const Tensor<1, dim>       &down)
  {
    if (!shear_induced_pressure || !packed_surface_cells)
      return;
    const auto &dofs = transport.get_dof_handler();
    const auto &phi  = transport.solid_fraction();
    TrilinosWrappers::MPI::Vector packed(dofs.locally_owned_dofs(),
                                         dofs.get_communicator());
    const bool weight_cap = surface_cap == SurfaceCap::cell_weight;
    TrilinosWrappers::MPI::Vector share;
    if (weight_cap)
      share.reinit(dofs.locally_owned_dofs(), dofs.get_communicator());
    const auto value = [&](const auto &cell) { return std::max(cell_value(phi, cell), 0.); };
    const Tensor<1, dim> unit_down = down / down.norm();
    surface_down = unit_down;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double phi_K = value(cell);
          const auto i = cell_dof(cell);
          // The packing beside or below the cell, in any orientation.
          const SurfaceFaces faces = surface_faces(cell, unit_down, value);
          packed[i] = faces.surface < 0 ?
                        phi_K :
                        physics::packed_solid_fraction(phi_K,
                                                       faces.packing_value,
                                                       faces.beyond_value);
          if (weight_cap)
            {
              // The share along gravity: the face neighbour most nearly
              // above (-1 without one: a wall, the domain boundary, a
              // refined neighbour).
              const double phi_above = values_below_and_above(cell, unit_down, value)[1];
              share[i] = phi_K <= 0     ? 1. :
                         phi_above < 0 ? 0. :
                                         partial_cell_surface_share(phi_above, phi_K);
            }
        }
    packed.compress(VectorOperation::insert);
    if (packed_solid_fraction.size() == 0)
      packed_solid_fraction = transport.make_field(0.);
    packed_solid_fraction = packed;
    if (weight_cap)
      {
        share.compress(VectorOperation::insert);
        if (upper_surface_share.size() == 0)
          upper_surface_share = transport.make_field(0.);
        upper_surface_share = share;
      }
  }



  template <int dim>
  void
  GranularState<dim>::advect(const TransportSystem<dim> &transport,
                             const SolidFaceFluxes<dim> &solid_fluxes,
                             const double                dt)
  {
    if (dilatancy)
      transport.advect(solid_fluxes, dt, phi_pl);
    if (shear_induced_pressure)
      transport.advect(solid_fluxes, dt, p_ss);
  }



  template <int dim>
  double
  GranularState<dim>::surface_capped_shear_pressure(
    const typename DoFHandler<dim>::active_cell_iterator &cell,
    const TrilinosWrappers::MPI::Vector                  &phi,
    const double                                          phi_K,
    const double                                          phi_e,
    const double                                          relaxed) const
  {
    std::array<double, 2> pressures{{-1., -1.}}, fractions{{-1., -1.}};
    // Widths, across the surface, of this cell, of the one on the side of
    // its packing ('below') and of the one beyond its surface ('above'); the
    // surface share of the one beyond. On a bed of layers these are the
    // cells below and above.
    double     height = 0, height_below = 0, height_above = 0, share_above = 0;
    const auto value  = [&](const auto &c) { return std::max(cell_value(phi, c), 0.); };
    const SurfaceFaces surface = surface_faces(cell, surface_down, value);
    const std::array<int, 2> faces{{surface.packing, surface.surface}};
    for (const unsigned int k : {0u, 1u})
      if (faces[k] >= 0)
        {
          const auto n = cell_across(cell, faces[k]);
          const auto j = cell_dof(n);
          pressures[k] = shear_pressure(j);
          fractions[k] = std::max(double(phi[j]), 0.);
          const Point<dim> face = cell->face(faces[k])->center();
          if (k == 0)
            {
              height       = 2 * (face - cell->center()).norm();
              height_below = 2 * (face - n->center()).norm();
            }
          else
            {
              height_above = 2 * (face - n->center()).norm();
              if (upper_surface_share.size() != 0)
                share_above = upper_surface_share[j];
            }
        }
    if (pressures[0] >= 0 && fractions[1] >= 0)
      {
        const double share = partial_cell_surface_share(fractions[1], phi_K);
        double cap = pressures[0];
        if (surface_cap == SurfaceCap::linear_profile)
          cap = physics::linear_surface_shear_pressure_cap(
            pressures[0], phi_K / phi_e, share, height, height_below);
        else if (surface_cap == SurfaceCap::cell_weight)
          cap = physics::cell_weight_surface_shear_pressure_cap(pressures[0],
                                                                phi_K,
                                                                phi_e,
                                                                fractions[0],
                                                                fractions[1],
                                                                share_above,
                                                                height,
                                                                height_below,
                                                                height_above);
        return physics::surface_capped_shear_pressure(relaxed, cap, share);
      }
    return relaxed;
  }



  template <int dim>
  GranularSourceReport
  GranularState<dim>::apply_sources(const TransportSystem<dim>          &transport,
                                    const DoFHandler<dim>               &flow_dofs,
                                    const TrilinosWrappers::MPI::Vector &flow,
                                    const physics::GranularRheology     &law,
                                    const double fluid_dynamic_viscosity,
                                    const double dt)
  {
    GranularSourceReport report;
    report.min_plastic_fraction = std::numeric_limits<double>::max();
    report.max_plastic_fraction = 0;
    if (!dilatancy && !shear_induced_pressure)
      return report;

    const QGauss<dim>                quadrature(2);
    FEValues<dim>                    values(flow_dofs.get_fe(), quadrature,
                                            update_gradients | update_JxW_values);
    std::vector<SymmetricTensor<2, dim>> e(quadrature.size());
    const FEValuesExtractors::Vector solid(0);
    const auto &dofs = transport.get_dof_handler();
    const auto &phi  = transport.solid_fraction();
    TrilinosWrappers::MPI::Vector next_pl, next_ss, next_rate;
    if (dilatancy)
      {
        next_pl.reinit(dofs.locally_owned_dofs(), dofs.get_communicator());
        next_rate.reinit(dofs.locally_owned_dofs(), dofs.get_communicator());
      }
    if (shear_induced_pressure)
      next_ss.reinit(dofs.locally_owned_dofs(), dofs.get_communicator());
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto i = cell_dof(cell);
          values.reinit(dof_cell<dim>(cell, flow_dofs));
          values[solid].get_function_symmetric_gradients(flow, e);
          // Cell mean of |S| = sqrt(2 S:S), S the 3-D deviator.
          double shear_rate = 0, volume = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              shear_rate += physics::shear_rate(e[q]) * values.JxW(q);
              volume += values.JxW(q);
            }
          shear_rate /= volume;

          const double phi_K  = std::max(double(phi[i]), 0.);
          const double phi_pl = plastic_fraction(i);
          // I_v of the cell's packing (the packed part of a surface cell).
          const double phi_e = packed_fraction(i, phi_K);
          const double I     = physics::viscous_number(
            law,
            fluid_dynamic_viscosity,
            shear_rate,
            std::max(physics::packing_solid_pressure(law, phi_K, phi_pl, shear_pressure(i), phi_e),
                     resting_pressure(i)));
          // Below the network fraction both fields only move with the
          // grains (see 'Granular network solid fraction'); p_ss is 0 also
          // in a trace of grains above a packing (fill below the threshold).
          const bool network = phi_K > law.network_solid_fraction;
          const bool packing_network =
            physics::shear_pressure_weight(law, phi_K, phi_e) > 0;
          if (dilatancy)
            {
              const double delta = physics::dilatancy_coefficient(
                law, phi_K, physics::equilibrium_solid_fraction(law, I));
              const bool evolves =
                network && physics::plastic_fraction_evolves(phi_K, phi_pl);
              next_pl[i] = evolves ? physics::evolved_plastic_fraction(
                                       law, phi_pl, delta, shear_rate, dt) :
                                     phi_pl;
              next_rate[i] = evolves ? delta * shear_rate : 0.;
              // The log reports phi_pl of the network cells below the cap
              // phi_rcp; the step limit counts those whose phi_pl evolves.
              if (network && next_pl[i] < law.random_close_packing)
                {
                  if (evolves)
                    report.max_plastic_rate =
                      std::max(report.max_plastic_rate, std::abs(delta) * shear_rate);
                  report.min_plastic_fraction =
                    std::min(report.min_plastic_fraction, double(next_pl[i]));
                  report.max_plastic_fraction =
                    std::max(report.max_plastic_fraction, double(next_pl[i]));
                }
            }
          if (shear_induced_pressure)
            {
              const double p_inf = physics::stationary_shear_pressure(
                law, fluid_dynamic_viscosity, shear_rate, phi_e);
              next_ss[i] = packing_network ?
                             physics::relaxed_shear_pressure(law,
                                                             shear_pressure(i),
                                                             p_inf,
                                                             shear_rate,
                                                             dt) :
                             0.;
              // The packing of a surface cell is the top of the packing of
              // the cell below it: its p_ss (which grows with the shear
              // rate, here that of a cell mostly of clear fluid) at most
              // the p_ss of that cell (its value before the step's
              // sources), or with 'linear profile' the mean over the packed
              // part of a pressure falling linearly from it to the surface,
              // blended with the cell below's by the share of the top
              // covered by grains, or with 'cell weight' the share of it
              // that makes the cell's mean solid pressure the weight above
              // its centre (known where nothing lies on the cell above), in
              // the cell's surface share s (0 inside a packing, 1 under
              // clear fluid).
              if (packed_surface_cells && phi_e > phi_K)
                next_ss[i] = surface_capped_shear_pressure(cell, phi, phi_K, phi_e, next_ss[i]);
              report.max_shear_pressure =
                std::max(report.max_shear_pressure, double(next_ss[i]));
            }
        }
    const MPI_Comm comm = dofs.get_communicator();
    if (dilatancy)
      {
        next_pl.compress(VectorOperation::insert);
        phi_pl = next_pl;
        next_rate.compress(VectorOperation::insert);
        plastic_rate = next_rate;
      }
    if (shear_induced_pressure)
      {
        next_ss.compress(VectorOperation::insert);
        p_ss = next_ss;
      }
    report.max_plastic_rate   = Utilities::MPI::max(report.max_plastic_rate, comm);
    report.max_shear_pressure = Utilities::MPI::max(report.max_shear_pressure, comm);
    report.min_plastic_fraction = Utilities::MPI::min(report.min_plastic_fraction, comm);
    report.max_plastic_fraction = Utilities::MPI::max(report.max_plastic_fraction, comm);
    return report;
  }

  template <int dim>
  Vector<float>
  GranularState<dim>::cell_contact_pressure(const TransportSystem<dim>      &transport,
                                            const physics::GranularRheology &law) const
  {
    const auto   &dofs = transport.get_dof_handler();
    Vector<float> p_c(dofs.get_triangulation().n_active_cells());
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        p_c[cell->active_cell_index()] = physics::contact_pressure(
          law, cell_value(transport.solid_fraction(), cell), plastic_fraction(cell_dof(cell)));
    return p_c;
  }

  template class GranularState<2>;
} // namespace dilatant
