// The power of each term of the flow equations on their solution.
#include <dilatant/discretization/flow_power_budget.h>
#include <dilatant/discretization/raviart_thomas.h>
#include <dilatant/discretization/solid_face_fluxes.h>
#include <dilatant/physics/strain_rate.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <numeric>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  FlowPowerBudget
  flow_power_budget(const FlowSystem<dim>               &system,
                    const FlowCoefficientModel<dim>     &model,
                    const TrilinosWrappers::MPI::Vector &solution,
                    const double                         rho_s,
                    const double                         rho_f)
  {
    const DoFHandler<dim> &dofs       = system.get_dof_handler();
    const Quadrature<dim>  quadrature = FlowSystem<dim>::quadrature();
    const QGauss<dim - 1>  face_quadrature(3);
    FEValues<dim>          fe_values(system.get_fe(),
                            quadrature,
                            update_values | update_gradients | update_quadrature_points |
                              update_JxW_values);
    FEFaceValues<dim>                face_values(system.get_fe(),
                                  face_quadrature,
                                  update_values | update_normal_vectors | update_JxW_values);
    const FEValuesExtractors::Vector     solid(0), fluid(dim);
    const FEValuesExtractors::Scalar     pressure(2 * dim);
    const unsigned int                   n_q = quadrature.size();
    std::vector<Tensor<1, dim>>          u(n_q), w(n_q), grad_p(n_q);
    std::vector<SymmetricTensor<2, dim>> e_u(n_q), e_w(n_q);

    // The solid face fluxes of the own cells (by subfaces on hanging
    // faces, as the assembly takes Pi v); a neighbour's divergence sets its
    // implicit p_c in the cell's reconstructed gradient.
    const SolidFaceFluxes<dim> fluxes(dofs, dofs, solution);
    std::vector<double>        neighbor_fluxes;
    const auto divergence = [&](const typename DoFHandler<dim>::active_cell_iterator &cell) {
      if (cell->is_locally_owned())
        {
          const auto f = fluxes.of(cell);
          return std::accumulate(f.begin(), f.end(), 0.);
        }
      cell_solid_face_fluxes(face_values, cell, solution, neighbor_fluxes);
      return std::accumulate(neighbor_fluxes.begin(), neighbor_fluxes.end(), 0.);
    };
    // Over the (sub)faces F of a cell: int_K Pi u_s = sum_F flux_F (x_F -
    // x_K), and with suspended grains sum_F phi_F rho' g . (x_F - x_K) flux_F.
    struct FaceFluxMoments
    {
      Tensor<1, dim> integral_pi_u;
      double         suspended_weight = 0;
    };
    const auto face_flux_moments = [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
                                       const FlowCoefficients<dim>                          &c) {
      FaceFluxMoments m;
      const auto      add = [&](const double flux, const Tensor<1, dim> &lever, const double phi_f) {
        m.integral_pi_u += flux * lever;
        m.suspended_weight += phi_f * flux * (c.unit_fraction_weight * lever);
      };
      const bool suspended = c.suspended_share > 0;
      for (const unsigned int f : cell->face_indices())
        {
          const auto subfaces = fluxes.of_subfaces(cell, f);
          if (subfaces.size() == 0)
            add(fluxes.of(cell)[f],
                cell->face(f)->center() - cell->center(),
                suspended ? c.carried_fraction[f][0] : 0.);
          for (unsigned int sf = 0; sf < subfaces.size(); ++sf)
            add(subfaces[sf],
                cell->face(f)->child(sf)->center() - cell->center(),
                suspended ? c.carried_fraction[f][sf] : 0.);
        }
      return m;
    };

    FlowPowerBudget       b;
    FlowCoefficients<dim> c;
    c.resize(n_q);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          model.evaluate(cell, fe_values.get_quadrature_points(), c);
          Assert(!c.contact || !c.contact_faces.empty(), ExcInternalError());
          fe_values[solid].get_function_values(solution, u);
          fe_values[fluid].get_function_values(solution, w);
          fe_values[solid].get_function_symmetric_gradients(solution, e_u);
          fe_values[fluid].get_function_symmetric_gradients(solution, e_w);
          fe_values[pressure].get_function_gradients(solution, grad_p);
          Tensor<1, dim> integral_u;
          double         phi_integral = 0;
          // A suspended share of the weight and of phi grad p acts on
          // Pi u_s (FlowCoefficients::suspended_share).
          const double s         = c.suspended_share;
          const auto   face_flux = [&](const unsigned int f) { return fluxes.of(cell)[f]; };
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double         JxW    = fe_values.JxW(q);
              const double         phi    = c.solid_fraction[q];
              const Tensor<1, dim> weight = (1 - s) * phi * c.unit_fraction_weight;
              const Tensor<1, dim> u_p =
                s > 0 ? u[q] + s * (raviart_thomas_value(cell, face_flux,
                                                         fe_values.quadrature_point(q)) -
                                    u[q]) :
                        u[q];
              b.weight += weight * u[q] * JxW;
              // solid_force holds the weight and the old-time inertia.
              b.inertia += (c.solid_mass[q] * u[q] * u[q] - (c.solid_force[q] - weight) * u[q] +
                            c.fluid_mass[q] * w[q] * w[q] - c.fluid_force[q] * w[q]) *
                           JxW;
              b.solid_viscous += 2 * c.solid_viscosity[q] * physics::deviatoric_square(e_u[q]) * JxW;
              b.fluid_viscous += 2 * c.fluid_viscosity[q] * physics::deviatoric_square(e_w[q]) * JxW;
              // In a suspended cell the grains' drag acts on u_p and holds
              // u_s to it (flow assembly); the masking drag acts on u_s.
              const double grain_drag = s > 0 ? c.drag[q] - c.masking_drag[q] : 0.;
              b.drag += (c.drag[q] - grain_drag) * (u[q] - w[q]).norm_square() * JxW;
              if (s > 0)
                b.drag += grain_drag *
                          ((u_p - w[q]).norm_square() + (2 - s) / s * (u[q] - u_p).norm_square()) *
                          JxW;
              b.pore_pressure += grad_p[q] * (phi * u_p + (1 - phi) * w[q]) * JxW;
              b.kinetic_energy +=
                (rho_s * phi * u[q].norm_square() + rho_f * (1 - phi) * w[q].norm_square()) / 2 *
                JxW;
              integral_u += u[q] * JxW;
              phi_integral += phi * JxW;
            }
          const FaceFluxMoments moments = face_flux_moments(cell, c);
          b.weight += s * moments.suspended_weight;
          const Tensor<1, dim> non_flux = integral_u - moments.integral_pi_u;
          // phi is one value per cell in the scenes: its mean.
          const double weight_non_flux =
            (1 - s) * phi_integral / cell->measure() * c.unit_fraction_weight * non_flux;
          b.weight_without_face_flux += weight_non_flux;
          if (!c.contact || c.contact_pressure_start <= 0)
            b.weight_without_face_flux_free += weight_non_flux;
          if (!c.contact)
            continue;
          // The end-of-step p_c as the assembly linearises it: the own cell
          // with its upwind ratios, the neighbours with their divergence.
          double compaction = 0;
          for (const unsigned int f : cell->face_indices())
            compaction += c.contact_faces[f].upwind_ratio * fluxes.of(cell)[f];
          const double p_end = c.contact_pressure_start -
                               c.contact_bulk_viscosity / cell->measure() * compaction;
          Tensor<1, dim> g;
          for (const auto &face : c.contact_neighbours)
            {
              double p_neighbor = 0;
              if (face.neighbor_in_contact)
                {
                  const typename DoFHandler<dim>::active_cell_iterator neighbor =
                    face.subface_no == numbers::invalid_unsigned_int ?
                      cell->neighbor(face.face_no) :
                      cell->neighbor_child_on_subface(face.face_no, face.subface_no);
                  p_neighbor = face.neighbor_pressure_start - face.neighbor_bulk_viscosity /
                                                                neighbor->measure() *
                                                                divergence(neighbor);
                }
              g += face.gradient_weight * (p_neighbor - face.own_pressure_factor * p_end);
            }
          b.contact_face_flux += -p_end * divergence(cell);
          b.contact_without_face_flux += g * non_flux;
        }
    FlowPowerBudget sum;
    const auto      add_up = [&](double FlowPowerBudget::*term) {
      sum.*term = Utilities::MPI::sum(b.*term, dofs.get_communicator());
    };
    for (const auto term : {&FlowPowerBudget::weight,
                            &FlowPowerBudget::weight_without_face_flux,
                            &FlowPowerBudget::weight_without_face_flux_free,
                            &FlowPowerBudget::inertia,
                            &FlowPowerBudget::solid_viscous,
                            &FlowPowerBudget::fluid_viscous,
                            &FlowPowerBudget::drag,
                            &FlowPowerBudget::pore_pressure,
                            &FlowPowerBudget::contact_face_flux,
                            &FlowPowerBudget::contact_without_face_flux,
                            &FlowPowerBudget::kinetic_energy})
      add_up(term);
    return sum;
  }

  template FlowPowerBudget
  flow_power_budget(const FlowSystem<2> &,
                    const FlowCoefficientModel<2> &,
                    const TrilinosWrappers::MPI::Vector &,
                    const double,
                    const double);
} // namespace dilatant
