#include <dilatant/discretization/cell_field.h>
#include <dilatant/discretization/contact_pressure_gradient.h>
#include <dilatant/discretization/dof_cell.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/physics/strain_rate.h>
#include <dilatant/scene/two_phase_flow.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <memory>

// The coefficient model of a scene's two-phase flow: what the flow system
// assembles at the quadrature points of a cell, from the state of an iterate.
namespace dilatant
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    class Coefficients : public FlowCoefficientModel<dim>
    {
    public:
      Coefficients(const TwoPhaseFlow<dim>                   &flow,
                   const typename TwoPhaseFlow<dim>::State &state)
        : flow(flow)
        , state(state)
        , quadrature(FlowSystem<dim>::quadrature())
        , phi_values(state.solid_fraction_dofs->get_fe(), quadrature, update_values)
        , phi_face_values(state.solid_fraction_dofs->get_fe(),
                          QGauss<dim - 1>(3),
                          update_values)
        , flow_values(state.flow_dofs->get_fe(), quadrature, update_values)
        , flow_values_gradients(state.flow_dofs->get_fe(),
                                quadrature,
                                update_gradients | update_JxW_values)
        , strain_rate(quadrature.size())
        , phi(quadrature.size())
        , u_s(quadrature.size())
        , u_f(quadrature.size())
        , u_s_old(quadrature.size())
        , u_f_old(quadrature.size())
        , u_s_older(quadrature.size())
        , u_f_older(quadrature.size())
      {
        flow.solid_viscosity->set_time(state.time);
        if (flow.uses_contact_pressure())
          {
            Assert(state.granular != nullptr, ExcInternalError());
            typename ContactPressureGradient<dim>::Inputs inputs;
            inputs.law     = state.rheology;
            inputs.packing = [&state = this->state](const auto &phi_cell) {
              const auto   i   = cell_dof(phi_cell);
              const double phi = std::max(double((*state.solid_fraction)[i]), 0.);
              // Passes after the first read phi_pl of the end of the step.
              const double change =
                state.previous_pass == nullptr ?
                  state.granular->expected_plastic_change(*state.rheology, i, state.step_size) :
                  0.;
              return CellPacking{phi,
                                 state.granular->plastic_fraction(i),
                                 state.granular->shear_pressure(i),
                                 state.granular->packed_fraction(i, phi),
                                 change,
                                 state.granular->resting_pressure(i)};
            };
            inputs.flow_dofs               = state.flow_dofs;
            inputs.iterate                 = state.iterate;
            inputs.previous_pass           = state.previous_pass;
            inputs.step_start_fluxes       = state.step_start_fluxes;
            const Tensor<1, dim> g         = flow.weight_gravity();
            if (g.norm() > 0)
              inputs.unit_down = g / g.norm();
            inputs.linear_surface_gradient = flow.linear_surface_gradient;
            contact = std::make_unique<ContactPressureGradient<dim>>(inputs);
          }
      }

      void
      evaluate(const typename Triangulation<dim>::active_cell_iterator &cell,
               const std::vector<Point<dim>> &points,
               FlowCoefficients<dim>         &c) const override
      {
        AssertDimension(points.size(), quadrature.size());
        const auto phi_cell = dof_cell<dim>(cell, *state.solid_fraction_dofs);
        phi_values.reinit(phi_cell);
        phi_values.get_function_values(*state.solid_fraction, phi);

        const auto flow_cell = dof_cell<dim>(cell, *state.flow_dofs);
        flow_values.reinit(flow_cell);
        const FEValuesExtractors::Vector solid(0), fluid(dim);
        // The closures are evaluated with the last iterate.
        flow_values[solid].get_function_values(*state.iterate, u_s);
        flow_values[fluid].get_function_values(*state.iterate, u_f);
        const bool inertia = flow.inertia != Inertia::off;
        if (inertia)
          {
            flow_values[solid].get_function_values(*state.old, u_s_old);
            flow_values[fluid].get_function_values(*state.old, u_f_old);
            flow_values[solid].get_function_values(*state.older, u_s_older);
            flow_values[fluid].get_function_values(*state.older, u_f_older);
          }

        const double rho_s = flow.solid_density, rho_f = flow.fluid_density;
        const double nu_f  = flow.fluid_kinematic_viscosity;
        const auto  &a     = state.bdf;
        const Tensor<1, dim> weight_gravity = flow.weight_gravity();

        c.advection = flow.convection;
        const bool newton = flow.newton();
        c.viscosity_tangent = newton;
        c.contact   = flow.uses_contact_pressure();
        if (c.contact)
          contact->reconstruct(phi_cell, state.step_size, c);
        c.unit_fraction_weight = (rho_s - rho_f) * weight_gravity;
        // The frictional viscosity: |S| of the iterate, p_s = p_c at the end
        // of the step as the iterate compacts the cell.
        double solid_pressure = 0, packing_pressure = 0;
        if (flow.frictional_viscosity)
          {
            flow_values_gradients.reinit(flow_cell);
            flow_values_gradients[solid].get_function_symmetric_gradients(
              *state.iterate, strain_rate);
            // The iterate's compaction rate: its cell-mean divergence, or
            // with upwind ratios (passes after the first) its weighted face
            // fluxes, computed with the ratios.
            double compaction = 0;
            if (c.contact && contact->upwind_weighted())
              {
                const std::vector<double> &fluxes = contact->iterate_fluxes();
                for (const unsigned int f : phi_cell->face_indices())
                  compaction += c.contact_faces[f].upwind_ratio * fluxes[f];
                compaction /= phi_cell->measure();
              }
            else
              {
                double volume = 0;
                for (unsigned int q = 0; q < points.size(); ++q)
                  {
                    compaction += trace(strain_rate[q]) * flow_values_gradients.JxW(q);
                    volume += flow_values_gradients.JxW(q);
                  }
                compaction /= volume;
              }
            c.solid_pressure_iterate_change = -c.contact_bulk_viscosity * compaction;
            solid_pressure = std::max(
              c.contact_pressure_start + c.solid_pressure_iterate_change, 0.);
            packing_pressure =
              c.contact ? std::max(solid_pressure + contact->packing_pressure_excess(), 0.) :
                          solid_pressure;
          }
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            // The Q1 interpolant of a field in [0, phi_rcp) stays in it.
            const double phi_q = std::max(phi[q], 0.);
            c.solid_fraction[q]          = phi_q;

            if (flow.frictional_viscosity)
              {
                const auto &law = *state.rheology;
                const double shear_rate = physics::shear_rate(strain_rate[q]);
                const double I          = physics::viscous_number(
                  law, rho_f * nu_f, shear_rate, packing_pressure);
                const double friction = physics::friction_coefficient(law, I);
                const double nu = physics::solid_kinematic_viscosity(
                  law, friction, solid_pressure, shear_rate, rho_s);
                c.solid_viscosity[q] =
                  rho_s * nu + flow.clear_fluid.background_solid_viscosity;
                if (newton)
                  {
                    // Bounded so that the tangent stays positive definite.
                    const double r =
                      std::max(physics::frictional_viscosity_log_slope(law, I, friction, nu,
                                                                       shear_rate),
                               -flow.newton_tangent_safety);
                    c.solid_viscosity_slope[q] = rho_s * nu * r;
                    c.solid_strain_rate[q]     = strain_rate[q];
                    c.solid_viscosity_pressure_slope[q] =
                      physics::frictional_viscosity_pressure_derivative(
                        law, I, friction, nu, solid_pressure, packing_pressure, shear_rate);
                  }
              }
            else
              c.solid_viscosity[q] =
                flow.solid_viscosity->value(points[q]) +
                flow.clear_fluid.background_solid_viscosity;
            c.fluid_viscosity[q] = rho_f * nu_f * (1 - phi_q);

            const double relative_speed = (u_f[q] - u_s[q]).norm();
            c.masking_drag[q] = physics::masking_drag_coefficient(flow.clear_fluid, phi_q);
            c.drag[q] = physics::interphase_drag_coefficient(
                          flow.drag, phi_q, relative_speed, rho_f, nu_f) +
                        c.masking_drag[q];

            // Buoyant weight of the grains (p is the excess pore pressure);
            // a suspended share acts on the face fluxes (flow assembly).
            c.solid_force[q] = (1 - c.suspended_share) * phi_q * c.unit_fraction_weight;
            c.fluid_force[q] = Tensor<1, dim>();
            c.mass_source[q] = 0;
            c.solid_mass[q] = c.fluid_mass[q] = 0;
            if (inertia)
              {
                const double phi_i =
                  physics::inertial_solid_fraction(flow.clear_fluid, phi_q);
                const double dt  = state.step_size;
                const double m_s = rho_s * phi_i / dt;
                const double m_f = rho_f * (1 - phi_q) / dt;
                c.solid_mass[q]  = a[0] * m_s;
                c.fluid_mass[q]  = a[0] * m_f;
                c.solid_force[q] -= m_s * (a[1] * u_s_old[q] + a[2] * u_s_older[q]);
                c.fluid_force[q] -= m_f * (a[1] * u_f_old[q] + a[2] * u_f_older[q]);
                if (flow.convection)
                  {
                    c.solid_advection[q] = rho_s * phi_i * u_s[q];
                    c.fluid_advection[q] = rho_f * (1 - phi_q) * u_f[q];
                  }
              }
          }
      }

      void
      boundary_solid_fraction(
        const typename Triangulation<dim>::active_cell_iterator &cell,
        const unsigned int                                      face_no,
        [[maybe_unused]] const std::vector<Point<dim>>         &points,
        std::vector<double> &solid_fraction) const override
      {
        const auto phi_cell = dof_cell<dim>(cell, *state.solid_fraction_dofs);
        phi_face_values.reinit(phi_cell, face_no);
        AssertDimension(points.size(), phi_face_values.n_quadrature_points);
        phi_face_values.get_function_values(*state.solid_fraction, solid_fraction);
        for (double &phi : solid_fraction)
          phi = std::max(phi, 0.);
      }

    private:
      const TwoPhaseFlow<dim>                  &flow;
      const typename TwoPhaseFlow<dim>::State state;
      const Quadrature<dim>                     quadrature;
      mutable FEValues<dim>                     phi_values;
      mutable FEFaceValues<dim>                 phi_face_values;
      mutable FEValues<dim>                     flow_values;
      mutable FEValues<dim>                     flow_values_gradients;
      mutable std::vector<SymmetricTensor<2, dim>> strain_rate;
      // The contact pressure's start value and gradient (with 'Solid
      // pressure = contact pressure').
      mutable std::unique_ptr<ContactPressureGradient<dim>> contact;
      mutable std::vector<double>               phi;
      mutable std::vector<Tensor<1, dim>>       u_s, u_f, u_s_old, u_f_old,
        u_s_older, u_f_older;
    };
  } // namespace



  template <int dim>
  std::unique_ptr<FlowCoefficientModel<dim>>
  TwoPhaseFlow<dim>::coefficients(const State &state) const
  {
    return std::make_unique<Coefficients<dim>>(*this, state);
  }

  template std::unique_ptr<FlowCoefficientModel<2>>
  TwoPhaseFlow<2>::coefficients(const State &) const;
} // namespace dilatant
