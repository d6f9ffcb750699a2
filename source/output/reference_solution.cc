#include <dilatant/function_entry.h>
#include <dilatant/input_error.h>
#include <dilatant/output/reference_solution.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  ReferenceSolution<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Reference solution");
    {
      prm.declare_entry("Compare with reference",
                        "false",
                        Patterns::Bool(),
                        "Whether every time step compares the flow solution "
                        "with the functions below and reports the scaled "
                        "root-mean-square errors (in the log and the "
                        "statistics).");
      prm.declare_entry("Solid velocity",
                        "0; 0",
                        Patterns::Anything(),
                        "Reference u_s: components separated by ';' in x, "
                        "y (m) and t (s). Units: m/s.");
      prm.declare_entry("Fluid velocity",
                        "0; 0",
                        Patterns::Anything(),
                        "Reference u_f: components separated by ';' in x, "
                        "y (m) and t (s). Units: m/s.");
      prm.declare_entry("Pore pressure",
                        "0",
                        Patterns::Anything(),
                        "Reference excess pore pressure in x, y (m) and t "
                        "(s). Units: Pa.");
      prm.declare_entry("Velocity scale",
                        "1",
                        Patterns::Double(0.),
                        "U: velocity errors are divided by it. Units: m/s.");
      prm.declare_entry("Pressure scale",
                        "1",
                        Patterns::Double(0.),
                        "P: pressure errors are divided by it. Units: Pa.");
      prm.declare_entry("Tolerance",
                        "1e-10",
                        Patterns::Double(0.),
                        "The log states whether every scaled error is at "
                        "most this (the velocity errors: at most 'Velocity "
                        "tolerance' if that is set). Units: none.");
      prm.declare_entry("Velocity tolerance",
                        "0",
                        Patterns::Double(0.),
                        "Tolerance of the scaled velocity errors if they "
                        "converge more slowly than the pressure's (e.g. at "
                        "boundary layers); 0 takes 'Tolerance'. Units: none.");
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  ReferenceSolution<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Reference solution");
    active         = prm.get_bool("Compare with reference");
    velocity_scale = prm.get_double("Velocity scale");
    pressure_scale = prm.get_double("Pressure scale");
    tolerance      = prm.get_double("Tolerance");
    velocity_tolerance = prm.get_double("Velocity tolerance");
    if (velocity_tolerance == 0)
      velocity_tolerance = tolerance;
    require_entry(velocity_scale > 0,
                  "Reference solution/Velocity scale",
                  prm.get("Velocity scale"),
                  "it must be positive");
    require_entry(pressure_scale > 0,
                  "Reference solution/Pressure scale",
                  prm.get("Pressure scale"),
                  "it must be positive");
    const std::string expression = prm.get("Solid velocity") + ";" +
                                   prm.get("Fluid velocity") + ";" +
                                   prm.get("Pore pressure");
    reference = parse_function_entry<dim>(
      "Reference solution/Solid velocity, Fluid velocity, Pore pressure",
      expression,
      2 * dim + 1,
      true);
    prm.leave_subsection();
  }



  template <int dim>
  ReferenceErrors
  ReferenceSolution<dim>::errors(const DoFHandler<dim>               &dof_handler,
                                 const TrilinosWrappers::MPI::Vector &solution,
                                 const double                         time) const
  {
    reference->set_time(time);
    const QGauss<dim> quadrature(4);
    FEValues<dim>     fe_values(dof_handler.get_fe(),
                            quadrature,
                            update_values | update_quadrature_points |
                              update_JxW_values);
    const unsigned int          n_q = quadrature.size();
    std::vector<Vector<double>> computed(n_q, Vector<double>(2 * dim + 1));
    Vector<double>              exact(2 * dim + 1);

    // Integrals of the squared errors of u_s, u_f, p, and the area.
    double squared[3] = {0, 0, 0}, area = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(solution, computed);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              reference->vector_value(fe_values.quadrature_point(q), exact);
              const double JxW = fe_values.JxW(q);
              for (unsigned int d = 0; d < dim; ++d)
                {
                  squared[0] += std::pow(computed[q][d] - exact[d], 2) * JxW;
                  squared[1] +=
                    std::pow(computed[q][dim + d] - exact[dim + d], 2) * JxW;
                }
              squared[2] +=
                std::pow(computed[q][2 * dim] - exact[2 * dim], 2) * JxW;
              area += JxW;
            }
        }
    const MPI_Comm comm = dof_handler.get_communicator();
    for (double &s : squared)
      s = Utilities::MPI::sum(s, comm);
    area = Utilities::MPI::sum(area, comm);

    ReferenceErrors e;
    e.solid_velocity = std::sqrt(squared[0] / area) / velocity_scale;
    e.fluid_velocity = std::sqrt(squared[1] / area) / velocity_scale;
    e.pore_pressure  = std::sqrt(squared[2] / area) / pressure_scale;
    e.within_tolerance = e.solid_velocity <= velocity_tolerance &&
                         e.fluid_velocity <= velocity_tolerance &&
                         e.pore_pressure <= tolerance;
    return e;
  }

  template class ReferenceSolution<2>;
} // namespace dilatant
