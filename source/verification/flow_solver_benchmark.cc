#include <dilatant/discretization/flow_solver.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/verification/flow_solver_benchmark.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    constexpr int dim = 2;

    /**
     * The bed-like system. A Picard-sized change of it: the front moved up
     * by @p shift, the viscosities modulated by +-@p modulation, the drag
     * scaled by @p drag_factor.
     */
    class BedCoefficients : public FlowCoefficientModel<dim>
    {
    public:
      BedCoefficients(const double drag,
                      const double contrast,
                      const double shift       = 0,
                      const double modulation  = 0,
                      const double drag_factor = 1)
        : drag(drag)
        , contrast(contrast)
        , shift(shift)
        , modulation(modulation)
        , drag_factor(drag_factor)
      {}

      void
      evaluate(const typename Triangulation<dim>::active_cell_iterator &,
               const std::vector<Point<dim>> &points,
               FlowCoefficients<dim>         &c) const override
      {
        const double eta_f = 1.2e-2; // rho_f nu_f of the Rondon fluid
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            // A front 0.6 -> 1e-3 of width 0.05 around a wavy bed surface.
            const double x = points[q][0], y = points[q][1];
            const double surface =
              0.5 + shift + 0.1 * std::sin(2 * numbers::PI * x);
            const double factor =
              1 + modulation * std::sin(3 * numbers::PI * x) *
                    std::sin(3 * numbers::PI * y);
            const double t       = std::tanh((surface - y) / 0.05);
            const double phi     = 0.3005 + 0.2995 * t;
            const double share   = phi / 0.6;
            c.solid_fraction[q]  = phi;
            c.fluid_viscosity[q]         = factor * eta_f * (1 - phi);
            c.solid_viscosity[q] = factor * (contrast * eta_f * share + 1e-4);
            // Engelund-like phi^3 growth plus the masking drag of clear fluid.
            c.drag[q]       = drag_factor * (drag * share * share * share +
                                       1e6 * std::max(1 - phi / 1e-3, 0.));
            c.solid_mass[q] = c.fluid_mass[q] = 0;
            c.solid_force[q]    = Tensor<1, dim>();
            c.solid_force[q][1] = -phi * 1490 * 9.81;
            c.fluid_force[q]    = Tensor<1, dim>();
            c.mass_source[q]    = 0;
          }
      }

      void
      boundary_solid_fraction(const typename Triangulation<dim>::active_cell_iterator &,
                              const unsigned int,
                              const std::vector<Point<dim>> &points,
                              std::vector<double>           &phi) const override
      {
        // Walls are no-slip here: the boundary term vanishes whatever phi.
        std::fill(phi.begin(), phi.end(), 0.);
        (void)points;
      }

    private:
      double drag, contrast, shift, modulation, drag_factor;
    };

    double
    median(std::vector<double> v)
    {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** Wall time (s) of @p f, the same on every rank. */
    double
    wall_time(const MPI_Comm comm, const std::function<void()> &f)
    {
      MPI_Barrier(comm);
      const auto start = std::chrono::steady_clock::now();
      f();
      MPI_Barrier(comm);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
      return Utilities::MPI::max(seconds, comm);
    }

    /** Peak resident memory of the process (MB), summed over ranks. */
    double
    peak_memory_mb(const MPI_Comm comm)
    {
      Utilities::System::MemoryStats stats;
      Utilities::System::get_memory_stats(stats);
      return Utilities::MPI::sum(stats.VmHWM / 1024., comm);
    }

    /**
     * A Taylor-Hood Stokes system -div(2 eta e(u)) + grad p = f, div u = 0
     * on an n x n mesh of the unit square, no-slip walls; returns the wall
     * time of one MUMPS solve and the DoF count.
     */
    std::pair<double, types::global_dof_index>
    stokes_solve(const MPI_Comm comm, const unsigned int n, FlowSolver &direct)
    {
      parallel::distributed::Triangulation<dim> triangulation(comm);
      GridGenerator::subdivided_hyper_cube(triangulation, n, 0, 1);
      const FESystem<dim> fe(FE_Q<dim>(2), dim, FE_Q<dim>(1), 1);
      DoFHandler<dim>     dof_handler(triangulation);
      dof_handler.distribute_dofs(fe);
      DoFRenumbering::component_wise(dof_handler, std::vector<unsigned int>{0, 0, 1});
      const IndexSet owned = dof_handler.locally_owned_dofs();
      IndexSet       relevant;
      DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);

      AffineConstraints<double> constraints(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      VectorTools::interpolate_boundary_values(dof_handler,
                                               0,
                                               Functions::ZeroFunction<dim>(dim + 1),
                                               constraints,
                                               ComponentMask({true, true, false}));
      const types::global_dof_index first_pressure =
        DoFTools::count_dofs_per_fe_block(dof_handler, std::vector<unsigned int>{0, 0, 1})[0];
      if (relevant.is_element(first_pressure))
        constraints.add_line(first_pressure);
      constraints.close();

      TrilinosWrappers::SparsityPattern sparsity(owned, owned, relevant, comm);
      DoFTools::make_sparsity_pattern(dof_handler, sparsity, constraints, false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      TrilinosWrappers::SparseMatrix matrix;
      matrix.reinit(sparsity);
      TrilinosWrappers::MPI::Vector rhs(owned, comm), solution(owned, comm);

      const QGauss<dim> quadrature(3);
      FEValues<dim>     fe_values(fe, quadrature,
                              update_values | update_gradients |
                                update_quadrature_points | update_JxW_values);
      const unsigned int n_dofs = fe.n_dofs_per_cell();
      FullMatrix<double> cell_matrix(n_dofs, n_dofs);
      Vector<double>     cell_rhs(n_dofs);
      std::vector<types::global_dof_index> indices(n_dofs);
      const FEValuesExtractors::Vector     velocity(0);
      const FEValuesExtractors::Scalar     pressure(dim);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell_matrix = 0;
            cell_rhs    = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const auto e_i = fe_values[velocity].symmetric_gradient(i, q);
                  const double div_i = fe_values[velocity].divergence(i, q);
                  const double q_i   = fe_values[pressure].value(i, q);
                  for (unsigned int j = 0; j < n_dofs; ++j)
                    cell_matrix(i, j) +=
                      (2 * 1.2e-2 * (e_i * fe_values[velocity].symmetric_gradient(j, q)) -
                       div_i * fe_values[pressure].value(j, q) -
                       q_i * fe_values[velocity].divergence(j, q)) *
                      fe_values.JxW(q);
                  cell_rhs(i) += -fe_values[velocity].value(i, q)[1] *
                                 fe_values.quadrature_point(q)[0] * fe_values.JxW(q);
                }
            cell->get_dof_indices(indices);
            constraints.distribute_local_to_global(cell_matrix, cell_rhs, indices,
                                                   matrix, rhs);
          }
      matrix.compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);
      const double seconds =
        wall_time(comm, [&]() { direct.solve(matrix, solution, rhs); });
      return {seconds, dof_handler.n_dofs()};
    }
  } // namespace



  void
  FlowSolverBenchmark::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Flow solver benchmark");
    {
      prm.declare_entry("Refinements",
                        "4, 5, 6, 7",
                        Patterns::List(Patterns::Integer(1, 10)),
                        "Uniform refinements of the unit square, one table "
                        "row each (4: 4.6k DoFs ... 7: 280k DoFs). Units: "
                        "none.");
      prm.declare_entry("Drag coefficient",
                        "1e7",
                        Patterns::Double(0.),
                        "Drag in the bed (phi = 0.6); it falls as phi^3 "
                        "across the front. Units: kg m^-3 s^-1.");
      prm.declare_entry("Viscosity contrast",
                        "1e4",
                        Patterns::Double(0.),
                        "Solid viscosity in the bed over the fluid viscosity "
                        "(1.2e-2 Pa s). Units: none.");
      prm.declare_entry("Repetitions",
                        "3",
                        Patterns::Integer(1),
                        "Each timing is the median of this many runs. Units: "
                        "none.");
      prm.declare_entry("AMG maximum iterations",
                        "100",
                        Patterns::Integer(1),
                        "FGMRES iterations after which the block AMG solve "
                        "counts as not converged (it is timed once). Units: "
                        "none.");
    }
    prm.leave_subsection();
  }



  FlowSolverBenchmark::FlowSolverBenchmark(ParameterHandler &prm,
                                           const MPI_Comm    comm,
                                           std::ostream     &out)
    : comm(comm)
    , log(out, Utilities::MPI::this_mpi_process(comm) == 0)
  {
    prm.enter_subsection("Flow solver benchmark");
    refinements.clear();
    for (const auto &r : Utilities::split_string_list(prm.get("Refinements")))
      refinements.push_back(Utilities::string_to_int(r));
    drag               = prm.get_double("Drag coefficient");
    viscosity_contrast = prm.get_double("Viscosity contrast");
    repetitions        = prm.get_integer("Repetitions");
    amg_max_iterations = prm.get_integer("AMG maximum iterations");
    prm.leave_subsection();
  }



  void
  FlowSolverBenchmark::run()
  {
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
    log << "Flow solver benchmark: drag " << drag
        << " kg m^-3 s^-1 in the bed, viscosity contrast " << viscosity_contrast
        << ", " << ranks << " rank(s), medians of " << repetitions
        << " runs; times in s, memory in MB." << std::endl
        << "| DoFs | MUMPS (s) | MUMPS memory | reused (s) | reused its | "
           "reused / fresh | block AMG (s) | AMG its | Stokes DoFs | Stokes "
           "MUMPS (s) | two-phase / Stokes | peak RSS |"
        << std::endl
        << "|---|---|---|---|---|---|---|---|---|---|---|---|" << std::endl;

    for (const unsigned int refinement : refinements)
      {
        parallel::distributed::Triangulation<dim> triangulation(comm);
        GridGenerator::hyper_cube(triangulation, 0, 1);
        triangulation.refine_global(refinement);
        FlowSystem<dim> flow(triangulation);
        flow.setup_dofs(
          [](const DoFHandler<dim> &dofs, AffineConstraints<double> &c) {
            VectorTools::interpolate_boundary_values(
              dofs, 0, Functions::ZeroFunction<dim>(2 * dim + 1), c,
              ComponentMask({true, true, true, true, false}));
          },
          /*fix_pressure_constant=*/true);

        // The change between two Picard iterates or time steps: front up by
        // a quarter cell, viscosities +-30 %, drag x1.3.
        const double          h = 1. / (1u << refinement);
        const BedCoefficients before(drag, viscosity_contrast);
        const BedCoefficients after(drag, viscosity_contrast, 0.25 * h, 0.3, 1.3);
        TrilinosWrappers::MPI::Vector solution = flow.make_owned_vector();

        // Fresh factorisation and solve of the changed matrix.
        FlowSolver direct;
        flow.assemble(after);
        std::vector<double> fresh_times;
        double              mumps_memory = 0;
        for (unsigned int r = 0; r < repetitions; ++r)
          fresh_times.push_back(wall_time(comm, [&]() {
            solution             = 0;
            const auto report    = direct.solve(flow.get_matrix(), solution, flow.get_rhs());
            mumps_memory         = report.factorization_memory_mb;
          }));

        // Reused: factorise the matrix before the change, solve after it.
        std::vector<double> reused_times;
        unsigned int        reused_iterations = 0;
        for (unsigned int r = 0; r < repetitions; ++r)
          {
            FlowSolver reused;
            reused.method = "FGMRES with reused factorization";
            reused.refactorization_threshold = 1000;
            flow.assemble(before);
            solution = 0;
            reused.solve(flow.get_matrix(), solution, flow.get_rhs());
            flow.assemble(after);
            reused_times.push_back(wall_time(comm, [&]() {
              solution          = 0;
              const auto report = reused.solve(flow.get_matrix(), solution, flow.get_rhs());
              reused_iterations = report.iterations;
            }));
          }

        // Block AMG, timed once (it may run to its iteration limit).
        FlowSolver amg;
        amg.method         = "FGMRES with block AMG";
        amg.max_iterations = amg_max_iterations;
        flow.assemble(after, true);
        const auto   modes = flow.constant_modes();
        std::string  amg_iterations;
        const double amg_time = wall_time(comm, [&]() {
          solution = 0;
          try
            {
              const auto report = amg.solve(flow.get_matrix(), solution,
                                            flow.get_rhs(),
                                            &flow.get_block_preconditioner(),
                                            modes);
              amg_iterations = std::to_string(report.iterations);
            }
          catch (const std::runtime_error &)
            {
              amg_iterations = "no conv. in " + std::to_string(amg_max_iterations);
            }
        });

        // Stokes with about as many DoFs: 17 n^2 two-phase vs 9 m^2 Stokes.
        const unsigned int n = 1u << refinement;
        const unsigned int m =
          static_cast<unsigned int>(std::round(n * std::sqrt(17. / 9.)));
        std::vector<double>     stokes_times;
        types::global_dof_index stokes_dofs = 0;
        for (unsigned int r = 0; r < repetitions; ++r)
          {
            FlowSolver stokes_solver;
            const auto result = stokes_solve(comm, m, stokes_solver);
            stokes_times.push_back(result.first);
            stokes_dofs = result.second;
          }

        const double fresh  = median(fresh_times);
        const double reused = median(reused_times);
        const double stokes = median(stokes_times);
        std::ostringstream row;
        row << std::setprecision(3) << "| " << flow.n_dofs() << " | " << fresh
            << " | " << mumps_memory << " | " << reused << " | "
            << reused_iterations << " | " << reused / fresh << " | " << amg_time
            << " | " << amg_iterations << " | " << stokes_dofs << " | "
            << stokes << " | " << fresh / stokes << " | "
            << peak_memory_mb(comm) << " |";
        log << row.str() << std::endl;
      }
  }
} // namespace dilatant
