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
  double
  ContactPressureGradient<dim>::bulk_viscosity(const CellPacking &k,
                                               const double       step_size) const
  {
    return step_size * k.phi *
           physics::contact_pressure_derivative(*inputs.law, k.phi, k.phi_pl);
  }



  template <int dim>
  double
  ContactPressureGradient<dim>::start_pressure(const CellPacking &k) const
  {
    // p_c + W p_ss at the start of the step (W the network weight, times
    // the fill in a surface cell; the sources keep p_ss at 0 where the
    // grains form no network). The plastic change the dilatancy will make
    // over the step enters p_c to first order, as the change of phi does
    // through the bulk viscosity: p_c depends on phi - phi_pl, so the
    // flow dilates the packing as its phi_pl falls instead of one step
    // later, and the step need not resolve the fall of phi_pl in p_c.
    // A surface cell resting on a support carries at least the weight of
    // its own grains ('Surface cell support = own weight').
    return std::max(physics::solid_pressure(*inputs.law, k.phi, k.phi_pl, k.p_ss, k.phi_e) +
                      physics::contact_pressure_plastic_change(
                        *inputs.law, k.phi, k.phi_pl, k.phi_pl_change),
                    k.p_rest);
  }



  template <int dim>
  double
  ContactPressureGradient<dim>::previous_mean_divergence(
    const typename DoFHandler<dim>::cell_iterator &phi_cell)
  {
    // Passes after the first linearise about the state the last pass
    // ended with: p_c(phi^k) + zeta mean div u_s^k is the start value.
    if (inputs.previous_pass == nullptr)
      return 0.;
    flow_values_gradients.reinit(dof_cell<dim>(phi_cell, *inputs.flow_dofs));
    const FEValuesExtractors::Vector solid(0);
    flow_values_gradients[solid].get_function_divergences(*inputs.previous_pass,
                                                          divergence);
    double integral = 0, volume = 0;
    for (unsigned int q = 0; q < divergence.size(); ++q)
      {
        integral += divergence[q] * flow_values_gradients.JxW(q);
        volume += flow_values_gradients.JxW(q);
      }
    return integral / volume;
  }



  template <int dim>
  void
  ContactPressureGradient<dim>::reconstruct(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const double                                          step_size,
    FlowCoefficients<dim>                                &c)
  {
    const CellPacking own = inputs.packing(phi_cell);
    const double      p_c = start_pressure(own);
    // The viscous number reads the pressure of the cell's packing.
    excess =
      physics::packing_solid_pressure(*inputs.law, own.phi, own.phi_pl, own.p_ss, own.phi_e) -
      physics::solid_pressure(*inputs.law, own.phi, own.phi_pl, own.p_ss, own.phi_e);
    c.contact_bulk_viscosity = bulk_viscosity(own, step_size);
    c.contact_faces.assign(phi_cell->n_faces(),
                           typename FlowCoefficients<dim>::ContactFace());
    c.contact_neighbours.clear();
    set_start_pressure(phi_cell, own, p_c, c);
    // Cells without solid pressure (no contacts, no p_ss) get no g.
    if (p_c > 0)
      set_gradient_weights(phi_cell, own, p_c, step_size, c);
    set_suspended_share(phi_cell, own, c);
  }



  template <int dim>
  void
  ContactPressureGradient<dim>::set_suspended_share(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const CellPacking                                    &own,
    FlowCoefficients<dim>                                &c) const
  {
    c.suspended_share = 0;
    if (inputs.step_start_fluxes == nullptr || c.contact_pressure_start > 0 ||
        c.contact_bulk_viscosity > 0 || own.phi_pl <= 0 || rests_on_contact(phi_cell))
      return;
    c.suspended_share = 1 - std::min(own.phi / own.phi_pl, 1.);
    // Where the solid leaves, the cell's own phi; where it enters, the
    // neighbour's (0 through the domain boundary), as the transport.
    const auto carried = [&](const double flux, const auto &across, const unsigned int k) {
      return flux >= 0 ? own.phi : across.empty() ? 0. : inputs.packing(across[k]).phi;
    };
    c.carried_fraction.resize(phi_cell->n_faces());
    for (const unsigned int f : phi_cell->face_indices())
      {
        const auto across   = cells_across(phi_cell, f);
        const auto subfaces = inputs.step_start_fluxes->of_subfaces(phi_cell, f);
        if (subfaces.size() == 0)
          c.carried_fraction[f][0] = carried(inputs.step_start_fluxes->of(phi_cell)[f], across, 0);
        for (unsigned int sf = 0; sf < subfaces.size(); ++sf)
          c.carried_fraction[f][sf] = carried(subfaces[sf], across, sf);
      }
  }



  template <int dim>
  bool
  ContactPressureGradient<dim>::rests_on_contact(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell) const
  {
    const int below = faces_below_and_above(phi_cell, inputs.unit_down)[0];
    if (below < 0)
      return false;
    for (const auto &cell : cells_across(phi_cell, below))
      if (start_pressure(inputs.packing(cell)) > 0)
        return true;
    return false;
  }



  template <int dim>
  void
  ContactPressureGradient<dim>::set_start_pressure(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const CellPacking                                    &own,
    const double                                          p_c,
    FlowCoefficients<dim>                                &c)
  {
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
    upwind = inputs.previous_pass != nullptr && c.contact_bulk_viscosity > 0;
    c.contact_pressure_start = p_c;
    if (!upwind)
      return;
    face_fluxes(phi_cell, *inputs.iterate, fluxes);
    for (const unsigned int f : phi_cell->face_indices())
      if (fluxes[f] < 0)
        {
          c.contact_faces[f].upwind_ratio = phi_across(phi_cell, f) / own.phi;
        }
    face_fluxes(phi_cell, *inputs.previous_pass, previous_fluxes);
    double compaction = 0;
    for (const unsigned int f : phi_cell->face_indices())
      compaction += c.contact_faces[f].upwind_ratio * previous_fluxes[f];
    c.contact_pressure_start += c.contact_bulk_viscosity * compaction / phi_cell->measure();
  }



  template <int dim>
  typename ContactPressureGradient<dim>::FaceReading
  ContactPressureGradient<dim>::read_face(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const typename DoFHandler<dim>::cell_iterator        &neighbor,
    const double                                          p_c,
    const double                                          step_size,
    typename FlowCoefficients<dim>::ContactNeighbour     &face)
  {
    const unsigned int   f     = face.face_no;
    const CellPacking    other         = inputs.packing(neighbor);
    const double         p_neighbor    = start_pressure(other);
    const Tensor<1, dim> centre_offset = neighbor->center() - phi_cell->center();
    const Tensor<1, dim> face_offset   = phi_cell->face(f)->center() - phi_cell->center();
    FaceReading          reading;
    for (unsigned int d = 1; d < dim; ++d)
      if (std::abs(centre_offset[d]) > std::abs(centre_offset[reading.axis]))
        reading.axis = d;
    const unsigned int axis = reading.axis;
    // Widths along the axis, and the side of the neighbour.
    const double h_own      = 2 * std::abs(face_offset[axis]);
    const double h_neighbor = 2 * std::abs(centre_offset[axis]) - h_own;
    const double side       = centre_offset[axis] > 0 ? 1. : -1.;
    const bool   linear     = inputs.linear_surface_gradient;
    reading.offset = centre_offset;
    if (p_neighbor <= 0)
      {
        // The surface of the packing at the shared face (subface).
        reading.length = face_offset[axis];
        reading.offset = (face.subface_no == numbers::invalid_unsigned_int ?
                            phi_cell->face(f)->center() :
                            phi_cell->face(f)->child(face.subface_no)->center()) -
                         phi_cell->center();
      }
    else if (linear && p_neighbor < partial_cell_pressure_ratio(h_neighbor, h_own) * p_c)
      // The surface inside the neighbour.
      reading.length =
        side * (h_own / 2 + packing_depth_in_partial_cell(p_neighbor / p_c, h_neighbor, h_own));
    else
      {
        face.neighbor_in_contact     = true;
        face.neighbor_bulk_viscosity = bulk_viscosity(other, step_size);
        face.neighbor_pressure_start =
          p_neighbor + face.neighbor_bulk_viscosity * previous_mean_divergence(neighbor);
        reading.length = centre_offset[axis];
        if (linear && p_c < partial_cell_pressure_ratio(h_own, h_neighbor) * p_neighbor)
          {
            // This cell holds the top of the neighbour's packing, to the
            // depth a: its mean gradient is the packing's
            // G = p_n / (a + h_n / 2) over a of its width.
            const double a = packing_depth_in_partial_cell(p_c / p_neighbor, h_own, h_neighbor);
            reading.holds_top_of_packing = true;
            reading.partial_weight = side * partial_cell_gradient_weight(a, h_own, h_neighbor);
            reading.packing_pressure = p_neighbor;
          }
      }
    return reading;
  }



  template <int dim>
  void
  ContactPressureGradient<dim>::set_gradient_weights(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const CellPacking                                    &own,
    const double                                          p_c,
    const double                                          step_size,
    FlowCoefficients<dim>                                &c)
  {
    // One part per face neighbour: the neighbour across an interior face,
    // or each finer cell across a face that meets finer cells, with its
    // share of the face.
    std::vector<typename DoFHandler<dim>::cell_iterator> neighbours;
    std::vector<double>                                  share_of_face;
    for (const unsigned int f : phi_cell->face_indices())
      if (!phi_cell->at_boundary(f))
        {
          const auto across = cells_across(phi_cell, f);
          for (unsigned int sf = 0; sf < across.size(); ++sf)
            {
              typename FlowCoefficients<dim>::ContactNeighbour part;
              part.face_no = f;
              if (across.size() > 1)
                part.subface_no = sf;
              c.contact_neighbours.push_back(part);
              neighbours.push_back(across[sf]);
              share_of_face.push_back(1. / across.size());
            }
        }
    const unsigned int          n_parts = neighbours.size();
    std::vector<unsigned int>   axis_of_part(n_parts, 0);
    std::vector<Tensor<1, dim>> offset(n_parts);
    std::vector<double>         length(n_parts, 0.);
    std::array<double, 3>       count = {{0, 0, 0}};
    // 'linear profile': per axis, the neighbour of whose packing this cell
    // holds only the top, its weight, and that packing's p_s.
    constexpr unsigned int      none = numbers::invalid_unsigned_int;
    std::array<unsigned int, 3> partial_part     = {{none, none, none}};
    std::array<double, 3>       partial_weight   = {{0, 0, 0}};
    std::array<double, 3>       packing_pressure = {{0, 0, 0}};
    for (unsigned int k = 0; k < n_parts; ++k)
      {
        const FaceReading reading =
          read_face(phi_cell, neighbours[k], p_c, step_size, c.contact_neighbours[k]);
        const unsigned int axis = reading.axis;
        axis_of_part[k]         = axis;
        offset[k]               = reading.offset;
        count[axis] += share_of_face[k];
        length[k] = reading.length;
        if (reading.holds_top_of_packing && reading.packing_pressure > packing_pressure[axis])
          {
            partial_part[axis]     = k;
            partial_weight[axis]   = reading.partial_weight;
            packing_pressure[axis] = reading.packing_pressure;
          }
      }
    // The share of the packing's gradient in the axis's g: 1 where
    // clear fluid lies beyond the cell (phi 0 on the side away from the
    // packing, or the domain boundary), falling to 0 where that side
    // is as full as the cell (then the cell is not the top and the
    // centre differences hold), like s of the packed reading.
    std::array<double, 3> share = {{0, 0, 0}};
    for (unsigned int d = 0; d < dim; ++d)
      if (partial_part[d] != none)
        share[d] = partial_cell_surface_share(
          phi_across(phi_cell, c.contact_neighbours[partial_part[d]].face_no ^ 1), // opposite face
          own.phi);
    for (unsigned int k = 0; k < n_parts; ++k)
      {
        auto              &part          = c.contact_neighbours[k];
        const unsigned int axis          = axis_of_part[k];
        const double       centre_weight = length[k] != 0 ? 1. / (length[k] * count[axis]) : 0.;
        part.gradient_weight[axis]       = (1 - share[axis]) * centre_weight * share_of_face[k];
        if (k == partial_part[axis])
          {
            part.gradient_weight[axis] += share[axis] * partial_weight[axis];
            part.own_pressure_factor =
              (1 - share[axis]) * centre_weight * share_of_face[k] / part.gradient_weight[axis];
          }
      }
    remove_off_axis_offsets(axis_of_part, offset, c);
  }



  template <int dim>
  void
  ContactPressureGradient<dim>::remove_off_axis_offsets(
    const std::vector<unsigned int>   &axis_of_part,
    const std::vector<Tensor<1, dim>> &offset,
    FlowCoefficients<dim>             &c) const
  {
    // A difference along axis a to a point beside the axis (a neighbour
    // across a face that meets finer or coarser cells) also holds g_b d_b
    // of the other axes b: g_a - sum_b C_ab g_b, C_ab = sum_{n on a} w_n d_n,b,
    // takes it out, so that a linear pressure gives its gradient exactly.
    // As g_b is linear in the pressures, this moves weight to the parts
    // of axis b. On meshes without hanging faces every C_ab is 0.
    double C[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    bool   beside  = false;
    auto  &parts   = c.contact_neighbours;
    for (unsigned int k = 0; k < parts.size(); ++k)
      for (unsigned int b = 0; b < dim; ++b)
        // (Offsets of round-off size, as on a uniform mesh, are none.)
        if (b != axis_of_part[k] &&
            std::abs(offset[k][b]) > 1e-10 * std::abs(offset[k][axis_of_part[k]]))
          {
            C[axis_of_part[k]][b] += parts[k].gradient_weight[axis_of_part[k]] * offset[k][b];
            beside = true;
          }
    if (!beside)
      return;
    for (unsigned int k = 0; k < parts.size(); ++k)
      {
        const unsigned int b = axis_of_part[k];
        for (unsigned int a = 0; a < dim; ++a)
          if (a != b)
            parts[k].gradient_weight[a] -= C[a][b] * parts[k].gradient_weight[b];
      }
  }



  template <int dim>
  double
  ContactPressureGradient<dim>::phi_across(
    const typename DoFHandler<dim>::active_cell_iterator &phi_cell,
    const unsigned int                                    f) const
  {
    const auto across = cells_across(phi_cell, f);
    double     sum    = 0;
    for (const auto &neighbour : across)
      sum += inputs.packing(neighbour).phi;
    return across.empty() ? 0. : sum / across.size();
  }

  template class ContactPressureGradient<2>;
} // namespace dilatant
