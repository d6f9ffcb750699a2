#include <dilatant/discretization/flow_system.h>
#include <dilatant/input_error.h>
#include <dilatant/verification/flow_convergence_study.h>

#include <deal.II/base/convergence_table.h>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/numerics/vector_tools.h>

#include <Sacado.hpp>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    constexpr int dim = 2;

    // First and second derivatives by nested forward-mode AD.
    using AD1 = Sacado::Fad::DFad<double>;
    using AD2 = Sacado::Fad::DFad<AD1>;

    struct Settings
    {
      double drag, fluid_viscosity, viscosity_contrast;
      bool   balanced;
    };

    /** The manufactured fields, for any number type. */
    template <typename T>
    struct Fields
    {
      T phi, p, us[dim], uf[dim], eta_s, eta_f;
    };

    template <typename T>
    Fields<T>
    manufactured(const T &x, const T &y, const Settings &s)
    {
      using std::cos;
      using std::sin;
      const double pi = numbers::PI;
      Fields<T>    f;
      // phi in [0.001, 0.6].
      f.phi   = 0.3005 + 0.2995 * sin(pi * x) * cos(pi * y);
      // Balanced: the solid moves as 1 / (viscosity contrast), so that its
      // viscous stress stays of the order of the pressure, and u_f = u_s + w
      // with w ~ 1 / beta, so that drag balances the pressure gradient as
      // in a packed bed.
      const double us_scale = s.balanced ? 1 / s.viscosity_contrast : 1.;
      const double w_scale  = s.balanced ? 1 / (1 + s.drag) : 1.;
      f.us[0] = us_scale * sin(pi * x) * sin(pi * y);
      f.us[1] = us_scale * (cos(pi * x) * cos(pi * y) + x * y * y);
      f.uf[0] = f.us[0] + w_scale * (x * cos(pi * y) + y * y - sin(pi * x) * sin(pi * y));
      f.uf[1] = f.us[1] + w_scale * (y * sin(pi * x) - x - cos(pi * x) * cos(pi * y) - x * y * y);
      f.p     = cos(pi * x) * sin(pi * y) + x * y;
      f.eta_f = s.fluid_viscosity * (1 + 0.5 * x * y);
      f.eta_s = s.viscosity_contrast * s.fluid_viscosity *
                (1 + 0.5 * cos(pi * x) * cos(pi * y));
      return f;
    }

    /** Values, gradients and Hessians of the manufactured fields at a point. */
    struct PointData
    {
      double         phi, p, eta_s, eta_f;
      Tensor<1, dim> grad_phi, grad_p, grad_eta_s, grad_eta_f;
      Tensor<1, dim> us, uf;
      Tensor<2, dim> grad_us, grad_uf;          // [i][j] = d u_i / d x_j
      Tensor<3, dim> hess_us, hess_uf;          // [i][j][k] = d2 u_i / dx_j dx_k
    };

    PointData
    evaluate_point(const Point<dim> &point, const Settings &s)
    {
      AD2 X[dim];
      for (unsigned int d = 0; d < dim; ++d)
        X[d] = AD2(dim, d, AD1(dim, d, point[d]));
      const Fields<AD2> f = manufactured(X[0], X[1], s);

      PointData out;
      const auto gradient = [](const AD2 &v) {
        Tensor<1, dim> g;
        for (unsigned int d = 0; d < dim; ++d)
          g[d] = v.dx(d).val();
        return g;
      };
      out.phi        = f.phi.val().val();
      out.p          = f.p.val().val();
      out.eta_s      = f.eta_s.val().val();
      out.eta_f      = f.eta_f.val().val();
      out.grad_phi   = gradient(f.phi);
      out.grad_p     = gradient(f.p);
      out.grad_eta_s = gradient(f.eta_s);
      out.grad_eta_f = gradient(f.eta_f);
      for (unsigned int i = 0; i < dim; ++i)
        {
          out.us[i] = f.us[i].val().val();
          out.uf[i] = f.uf[i].val().val();
          for (unsigned int j = 0; j < dim; ++j)
            {
              out.grad_us[i][j] = f.us[i].dx(j).val();
              out.grad_uf[i][j] = f.uf[i].dx(j).val();
              for (unsigned int k = 0; k < dim; ++k)
                {
                  out.hess_us[i][j][k] = f.us[i].dx(j).dx(k);
                  out.hess_uf[i][j][k] = f.uf[i].dx(j).dx(k);
                }
            }
        }
      return out;
    }

    /** div(2 eta S(u)), S(u) = sym grad u - div u I / 3. */
    Tensor<1, dim>
    viscous_divergence(const double          eta,
                       const Tensor<1, dim> &grad_eta,
                       const Tensor<2, dim> &grad_u,
                       const Tensor<3, dim> &hess_u)
    {
      const double   div_u = trace(grad_u);
      Tensor<1, dim> grad_div_u;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          grad_div_u[i] += hess_u[j][j][i];
      Tensor<1, dim> result;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            const double S_ij = 0.5 * (grad_u[i][j] + grad_u[j][i]) -
                                (i == j ? div_u / 3 : 0.);
            const double dS_ij_dj = 0.5 * (hess_u[i][j][j] + hess_u[j][i][j]) -
                                    (i == j ? grad_div_u[i] / 3 : 0.);
            result[i] += 2 * (grad_eta[j] * S_ij + eta * dS_ij_dj);
          }
      return result;
    }

    class ManufacturedCoefficients : public FlowCoefficientModel<dim>
    {
    public:
      explicit ManufacturedCoefficients(const Settings &s)
        : settings(s)
      {}

      void
      evaluate(const typename Triangulation<dim>::active_cell_iterator &,
               const std::vector<Point<dim>> &points,
               FlowCoefficients<dim>         &c) const override
      {
        for (unsigned int k = 0; k < points.size(); ++k)
          {
            const PointData d    = evaluate_point(points[k], settings);
            const double    beta = settings.drag;
            c.solid_fraction[k]          = d.phi;
            c.solid_viscosity[k]         = d.eta_s;
            c.fluid_viscosity[k]         = d.eta_f;
            c.drag[k]                    = beta;
            c.solid_mass[k]              = 0;
            c.fluid_mass[k]              = 0;
            c.solid_force[k] =
              -viscous_divergence(d.eta_s, d.grad_eta_s, d.grad_us, d.hess_us) +
              d.phi * d.grad_p + beta * (d.us - d.uf);
            c.fluid_force[k] =
              -viscous_divergence(d.eta_f, d.grad_eta_f, d.grad_uf, d.hess_uf) +
              (1 - d.phi) * d.grad_p + beta * (d.uf - d.us);
            // div(phi u_s + (1-phi) u_f)
            c.mass_source[k] = d.phi * trace(d.grad_us) + d.grad_phi * d.us +
                               (1 - d.phi) * trace(d.grad_uf) - d.grad_phi * d.uf;
          }
      }

      void
      boundary_solid_fraction(const typename Triangulation<dim>::active_cell_iterator &,
                              const unsigned int,
                              const std::vector<Point<dim>> &points,
                              std::vector<double>           &phi) const override
      {
        for (unsigned int k = 0; k < points.size(); ++k)
          phi[k] = manufactured(points[k][0], points[k][1], settings).phi;
      }

    private:
      Settings settings;
    };

    /** The exact (u_s, u_f, p) as a deal.II Function. */
    class ExactSolution : public Function<dim>
    {
    public:
      explicit ExactSolution(const Settings &s)
        : Function<dim>(2 * dim + 1)
        , settings(s)
      {}

      double
      value(const Point<dim> &x, const unsigned int component) const override
      {
        const Fields<double> f = manufactured(x[0], x[1], settings);
        return component < dim     ? f.us[component] :
               component < 2 * dim ? f.uf[component - dim] :
                                     f.p;
      }

      Tensor<1, dim>
      gradient(const Point<dim> &x, const unsigned int component) const override
      {
        const PointData d = evaluate_point(x, settings);
        return component < dim     ? d.grad_us[component] :
               component < 2 * dim ? d.grad_uf[component - dim] :
                                     d.grad_p;
      }

    private:
      Settings settings;
    };
  } // namespace



  void
  FlowConvergenceStudy::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow convergence study");
    {
      prm.declare_entry("Coarsest refinement",
                        "2",
                        Patterns::Integer(0, 10),
                        "Uniform refinements of the unit square on the "
                        "coarsest mesh of the sequence. Units: none.");
      prm.declare_entry("Number of refinement levels",
                        "4",
                        Patterns::Integer(2, 10),
                        "Number of meshes, each refined once more than the "
                        "previous one. Units: none.");
      prm.declare_entry("Drag coefficient",
                        "1",
                        Patterns::Double(0.),
                        "Constant drag coefficient beta coupling the phases. "
                        "Units: kg m^-3 s^-1.");
      prm.declare_entry("Fluid viscosity",
                        "1",
                        Patterns::Double(0.),
                        "Scale of the fluid dynamic viscosity, which varies "
                        "as (1 + x y / 2) over the square. Must be > 0. "
                        "Units: Pa s.");
      prm.declare_entry("Viscosity contrast",
                        "1",
                        Patterns::Double(0.),
                        "Ratio of the solid to the fluid viscosity scale; the "
                        "solid viscosity varies as (1 + cos(pi x) cos(pi y) / "
                        "2). Must be > 0. Units: none.");
      prm.declare_entry("Balanced manufactured solution",
                        "true",
                        Patterns::Bool(),
                        "If true, the solid velocity of the manufactured "
                        "solution is divided by the viscosity contrast and "
                        "the relative velocity u_f - u_s by (1 + beta / (1 "
                        "kg m^-3 s^-1)): viscous stresses, drag and pressure "
                        "gradient are then of one size, as in a bed where "
                        "drag balances the pressure gradient. If false, "
                        "both are O(1) whatever beta and the contrast, and "
                        "the drag or the solid viscous force dominates the "
                        "forcing by those factors.");
    }
    prm.leave_subsection();
  }



  FlowConvergenceStudy::FlowConvergenceStudy(ParameterHandler &prm,
                                             const MPI_Comm    comm,
                                             std::ostream     &out)
    : comm(comm)
    , log(out, Utilities::MPI::this_mpi_process(comm) == 0)
  {
    solver.parse_parameters(prm);
    prm.enter_subsection("Flow convergence study");
    {
      coarsest_refinement = prm.get_integer("Coarsest refinement");
      n_levels            = prm.get_integer("Number of refinement levels");
      drag                = prm.get_double("Drag coefficient");
      fluid_viscosity     = prm.get_double("Fluid viscosity");
      viscosity_contrast  = prm.get_double("Viscosity contrast");
      balanced = prm.get_bool("Balanced manufactured solution");
      require_entry(fluid_viscosity > 0,
                    "Flow convergence study/Fluid viscosity",
                    prm.get("Fluid viscosity"),
                    "it must be > 0 Pa s");
      require_entry(viscosity_contrast > 0,
                    "Flow convergence study/Viscosity contrast",
                    prm.get("Viscosity contrast"),
                    "it must be > 0");
    }
    prm.leave_subsection();
  }



  void
  FlowConvergenceStudy::run()
  {
    const Settings settings{drag,
                            fluid_viscosity,
                            viscosity_contrast,
                            balanced};
    const ManufacturedCoefficients coefficients(settings);
    const ExactSolution            exact(settings);

    log << "Flow convergence study: manufactured solution on the unit square, "
        << "drag " << drag << " kg m^-3 s^-1, fluid viscosity "
        << fluid_viscosity << " Pa s, viscosity contrast " << viscosity_contrast
        << (balanced ? ", balanced" : ", unbalanced") << std::endl
        << "Errors are relative: |error| / |exact| in each norm." << std::endl;

    ConvergenceTable table;
    for (unsigned int level = 0; level < n_levels; ++level)
      {
        parallel::distributed::Triangulation<dim> triangulation(comm);
        GridGenerator::hyper_cube(triangulation, 0, 1);
        triangulation.refine_global(coarsest_refinement + level);

        FlowSystem<dim> flow(triangulation);
        // Exact velocities on the whole boundary; the pressure level is free.
        flow.setup_dofs(
          [&exact](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
            std::vector<bool> velocities(2 * dim + 1, true);
            velocities[2 * dim] = false;
            VectorTools::interpolate_boundary_values(dofs, 0, exact, c,
                                                     ComponentMask(velocities));
          },
          /*fix_pressure_constant=*/true);
        const bool block_preconditioner = solver.needs_block_preconditioner();
        flow.assemble(coefficients, block_preconditioner);

        TrilinosWrappers::MPI::Vector solution = flow.make_owned_vector();
        const SolverReport report = solver.solve(
          flow.get_matrix(),
          solution,
          flow.get_rhs(),
          block_preconditioner ? &flow.get_block_preconditioner() : nullptr,
          block_preconditioner ? flow.constant_modes() :
                                 std::vector<std::vector<bool>>());
        flow.get_constraints().distribute(solution);

        // Shift the discrete pressure to the mean of the exact one, which is
        // integrated (the mean of its interpolant would carry an O(h^2) error).
        double local_integral = 0;
        {
          const QGauss<dim> quadrature(4);
          FEValues<dim>     fe_values(flow.get_fe(),
                                  quadrature,
                                  update_quadrature_points | update_JxW_values);
          for (const auto &cell : flow.get_dof_handler().active_cell_iterators())
            if (cell->is_locally_owned())
              {
                fe_values.reinit(cell);
                for (unsigned int k = 0; k < quadrature.size(); ++k)
                  local_integral +=
                    exact.value(fe_values.quadrature_point(k), 2 * dim) *
                    fe_values.JxW(k);
              }
        }
        const double exact_mean = Utilities::MPI::sum(local_integral, comm);
        flow.set_pressure_mean(solution, exact_mean);

        TrilinosWrappers::MPI::Vector ghosted = flow.make_ghosted_vector();
        ghosted                               = solution;

        TrilinosWrappers::MPI::Vector zero = flow.make_ghosted_vector();
        const auto norm_of_difference = [&](const TrilinosWrappers::MPI::Vector &u,
                                            const unsigned int first,
                                            const unsigned int n_components,
                                            const VectorTools::NormType norm) {
          const ComponentSelectFunction<dim> mask(
            std::make_pair(first, first + n_components), 2 * dim + 1);
          Vector<double> cellwise(triangulation.n_active_cells());
          VectorTools::integrate_difference(flow.get_dof_handler(), u, exact,
                                            cellwise, QGauss<dim>(5), norm, &mask);
          return VectorTools::compute_global_error(triangulation, cellwise, norm);
        };
        const auto error = [&](const unsigned int first,
                               const unsigned int n_components,
                               const VectorTools::NormType norm) {
          return norm_of_difference(ghosted, first, n_components, norm) /
                 norm_of_difference(zero, first, n_components, norm);
        };

        table.add_value("cells", triangulation.n_global_active_cells());
        table.add_value("DoFs", flow.n_dofs());
        table.add_value("u_s L2", error(0, dim, VectorTools::L2_norm));
        table.add_value("u_s H1", error(0, dim, VectorTools::H1_seminorm));
        table.add_value("u_f L2", error(dim, dim, VectorTools::L2_norm));
        table.add_value("u_f H1", error(dim, dim, VectorTools::H1_seminorm));
        table.add_value("p L2", error(2 * dim, 1, VectorTools::L2_norm));
        table.add_value("p H1", error(2 * dim, 1, VectorTools::H1_seminorm));
        // Direct solves reach round-off; FGMRES stops at its tolerance.
        const double residual_bound =
          report.solver == "MUMPS" ? 1e-8 : 10 * solver.relative_tolerance;
        log << "  level " << level << ": " << flow.n_dofs() << " DoFs, solver "
            << report.solver;
        if (report.solver != "MUMPS")
          log << " (" << report.iterations << " iterations)";
        log << ", relative residual "
            << (report.relative_residual < residual_bound ? "below " : "ABOVE ")
            << (report.solver == "MUMPS" ? std::string("1e-8") :
                                           format_number(residual_bound))
            << std::endl;
      }

    for (const std::string column :
         {"u_s L2", "u_s H1", "u_f L2", "u_f H1", "p L2", "p H1"})
      {
        table.set_precision(column, 3);
        table.set_scientific(column, true);
        table.evaluate_convergence_rates(column, ConvergenceTable::reduction_rate_log2);
      }
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      table.write_text(log.get_stream());
  }
} // namespace dilatant
