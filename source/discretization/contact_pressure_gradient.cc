#include <dilatant/discretization/cell_neighbours.h>
#include <dilatant/discretization/contact_pressure_gradient.h>
#include <dilatant/discretization/solid_face_fluxes.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/packing_surface.h>

#include <deal.II/base/quadrature_lib.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  ContactPressureGradient<dim>::ContactPressureGradient(const Inputs &inputs)
    : inputs(inputs)
    , flow_values_gradients(inputs.flow_dofs->get_fe(),
                            FlowSystem<dim>::quadrature(),
                            update_gradients | update_JxW_values)
    , flow_face_values(inputs.flow_dofs->get_fe(),
                       QGauss<dim - 1>(3),
                       update_values | update_normal_vectors | update_JxW_values)
    , divergence(FlowSystem<dim>::quadrature().size())
  {}



  template <int dim>
  void
  ContactPressureGradient<dim>::face_fluxes(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const TrilinosWrappers::MPI::Vector                  &flow_vector,
    std::vector<double>                                  &fluxes)
  {
    cell_solid_face_fluxes(flow_face_values,
                           dof_cell<dim>(phi_cell, *inputs.flow_dofs),
                           flow_vector,
                           fluxes);
  }



  template <int dim>
  void
  ContactPressureGradient<dim>::reconstruct(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const double                                          step_size,
    FlowCoefficients<dim>                                &c)
  {
    const auto &law            = *inputs.law;
    const auto  value          = [&](const auto &some_cell) { return inputs.packing(some_cell); };
    const auto  bulk_viscosity = [&](const CellPacking &k) {
      return step_size * k.phi *
             physics::contact_pressure_derivative(law, k.phi, k.phi_pl);
    };
    // The solid pressure p_c + W p_ss at the start of the step (W the
    // network weight, times the fill in a surface cell; the sources
    // keep p_ss at 0 where the grains form no network).
    const auto pressure = [&](const CellPacking &k) {
      return physics::solid_pressure(law, k.phi, k.phi_pl, k.p_ss, k.phi_e);
    };
    // Passes after the first linearise about the state the last pass
    // ended with: p_c(phi^k) + zeta mean div u_s^k is the start value.
    const auto mean_divergence = [&](const auto &some_cell) {
      if (inputs.previous_pass == nullptr)
        return 0.;
      flow_values_gradients.reinit(dof_cell<dim>(some_cell, *inputs.flow_dofs));
      const FEValuesExtractors::Vector solid(0);
      flow_values_gradients[solid].get_function_divergences(
        *inputs.previous_pass, divergence);
      double integral = 0, volume = 0;
      for (unsigned int q = 0; q < divergence.size(); ++q)
        {
          integral += divergence[q] * flow_values_gradients.JxW(q);
          volume += flow_values_gradients.JxW(q);
        }
      return integral / volume;
    };
    const CellPacking own = value(phi_cell);
    const double  p_c = pressure(own);
    // The viscous number reads the pressure of the cell's packing.
    excess =
      physics::packing_solid_pressure(law, own.phi, own.phi_pl, own.p_ss, own.phi_e) -
      p_c;
    c.contact_bulk_viscosity = bulk_viscosity(own);

    const unsigned int n_faces = phi_cell->n_faces();
    c.contact_faces.assign(n_faces, typename FlowCoefficients<dim>::ContactFace());
    // Passes after the first: upwind ratios by the iterate's face
    // fluxes, as the transport step will take them (solid entering
    // from a neighbour, across a periodic boundary too, brings its
    // phi; through the domain boundary none). The fixed point of the
    // passes does not depend on them, only how fast they reach it: at
    // the surface of a packing the own-cell weights let each pass see
    // the surface cell empty anew (31 passes instead of 8 in
    // tests/app/coupled_lithostatic_rest). The first pass (and the
    // single pass) keeps the own-cell weights: linearised about the
    // start of the step, the emptying surface cell would turn into
    // tension (a rigid translation does not compact the packing).
    // 'fluxes' keeps the iterate's face fluxes (iterate_fluxes()).
    upwind =
      inputs.previous_pass != nullptr && c.contact_bulk_viscosity > 0;
    if (upwind)
      {
        face_fluxes(phi_cell, *inputs.iterate, fluxes);
        for (const unsigned int f : phi_cell->face_indices())
          if (fluxes[f] < 0)
            {
              const auto   across = cell_across(phi_cell, f);
              const double upwind =
                across.state() == IteratorState::valid ? value(across).phi : 0.;
              c.contact_faces[f].upwind_ratio = upwind / own.phi;
            }
      }
    c.contact_pressure_start = p_c;
    if (upwind)
      {
        face_fluxes(phi_cell, *inputs.previous_pass, previous_fluxes);
        double compaction = 0;
        for (const unsigned int f : phi_cell->face_indices())
          compaction += c.contact_faces[f].upwind_ratio * previous_fluxes[f];
        c.contact_pressure_start +=
          c.contact_bulk_viscosity * compaction / phi_cell->measure();
      }
    // Cells without solid pressure (no contacts, no p_ss) get no g.
    if (p_c <= 0)
      return;
    std::vector<unsigned int>   axis_of_face(n_faces, 0);
    std::vector<double>         length(n_faces, 0.);
    std::array<unsigned int, 3> count = {{0, 0, 0}};
    // 'linear profile': per axis, the face towards the packing of which
    // this cell holds only the top, its weight, and that packing's p_s.
    constexpr unsigned int      none = numbers::invalid_unsigned_int;
    std::array<unsigned int, 3> partial_face = {{none, none, none}};
    std::array<double, 3>       partial_weight = {{0, 0, 0}};
    std::array<double, 3>       packing_pressure = {{0, 0, 0}};
    for (const unsigned int f : phi_cell->face_indices())
      if (!phi_cell->at_boundary(f))
        {
          const auto neighbor = phi_cell->neighbor(f);
          AssertThrow(!neighbor->has_children(),
                      ExcMessage("The contact pressure needs a mesh "
                                 "without hanging nodes."));
          auto                &face          = c.contact_faces[f];
          const CellPacking    other         = value(neighbor);
          const double         p_neighbor    = pressure(other);
          const Tensor<1, dim> centre_offset = neighbor->center() - phi_cell->center();
          const Tensor<1, dim> face_offset =
            phi_cell->face(f)->center() - phi_cell->center();
          unsigned int axis = 0;
          for (unsigned int d = 1; d < dim; ++d)
            if (std::abs(centre_offset[d]) > std::abs(centre_offset[axis]))
              axis = d;
          axis_of_face[f] = axis;
          ++count[axis];
          // Widths along the axis, and the side of the neighbour.
          const double h_own      = 2 * std::abs(face_offset[axis]);
          const double h_neighbor = 2 * std::abs(centre_offset[axis]) - h_own;
          const double side       = centre_offset[axis] > 0 ? 1. : -1.;
          const bool   linear     = inputs.linear_surface_gradient;
          if (p_neighbor <= 0)
            // The surface of the packing at the shared face.
            length[f] = face_offset[axis];
          else if (linear &&
                   p_neighbor <
                     partial_cell_pressure_ratio(h_neighbor, h_own) * p_c)
            // The surface inside the neighbour.
            length[f] = side * (h_own / 2 + packing_depth_in_partial_cell(
                                              p_neighbor / p_c, h_neighbor, h_own));
          else
            {
              face.neighbor_in_contact     = true;
              face.neighbor_bulk_viscosity = bulk_viscosity(other);
              face.neighbor_pressure_start =
                p_neighbor +
                face.neighbor_bulk_viscosity * mean_divergence(neighbor);
              length[f] = centre_offset[axis];
              if (linear &&
                  p_c < partial_cell_pressure_ratio(h_own, h_neighbor) * p_neighbor &&
                  p_neighbor > packing_pressure[axis])
                {
                  // This cell holds the top of the neighbour's packing,
                  // to the depth a: its mean gradient is the packing's
                  // G = p_n / (a + h_n / 2) over a of its width.
                  const double a = packing_depth_in_partial_cell(p_c / p_neighbor,
                                                                 h_own,
                                                                 h_neighbor);
                  partial_face[axis]     = f;
                  partial_weight[axis] =
                    side * partial_cell_gradient_weight(a, h_own, h_neighbor);
                  packing_pressure[axis] = p_neighbor;
                }
            }
        }
    // The share of the packing's gradient in the axis's g: 1 where
    // clear fluid lies beyond the cell (phi 0 on the side away from the
    // packing, or the domain boundary), falling to 0 where that side
    // is as full as the cell (then the cell is not the top and the
    // centre differences hold), like s of the packed reading.
    const auto surface_share = [&](const unsigned int towards_packing) {
      const unsigned int beyond = towards_packing ^ 1; // the opposite face
      const auto   across     = cell_across(phi_cell, beyond);
      const double phi_beyond =
        across.state() == IteratorState::valid ? value(across).phi : 0.;
      return partial_cell_surface_share(phi_beyond, own.phi);
    };
    std::array<double, 3> share = {{0, 0, 0}};
    for (unsigned int d = 0; d < dim; ++d)
      if (partial_face[d] != none)
        share[d] = surface_share(partial_face[d]);
    for (const unsigned int f : phi_cell->face_indices())
      {
        auto              &face = c.contact_faces[f];
        const unsigned int axis = axis_of_face[f];
        const double centre_weight = length[f] != 0 ? 1. / (length[f] * count[axis]) : 0.;
        face.gradient_weight[axis] = (1 - share[axis]) * centre_weight;
        if (f == partial_face[axis])
          {
            face.gradient_weight[axis] += share[axis] * partial_weight[axis];
            face.own_pressure_factor =
              (1 - share[axis]) * centre_weight / face.gradient_weight[axis];
          }
      }
  }

  template class ContactPressureGradient<2>;
} // namespace dilatant
