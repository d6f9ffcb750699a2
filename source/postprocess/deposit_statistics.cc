#include <dilatant/discretization/cell_field.h>
#include <dilatant/input_error.h>
#include <dilatant/postprocess/deposit_statistics.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <map>

namespace dilatant
{
  template <int dim>
  void
  DepositStatistics<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    prm.enter_subsection("Deposit");
    prm.declare_entry("Report front",
                      "false",
                      Bool(),
                      "Whether every step reports the front of the deposit "
                      "(statistics column 'Front position (m)' and a log "
                      "line): the right edge of the last column of cells "
                      "whose deposit is thicker than 'Front thickness'. The "
                      "deposit of a column of cells is the height of its "
                      "cells with phi of at least 'Solid fraction "
                      "threshold'. Needs 'Two-phase flow/Transport solid "
                      "fraction'; uniform meshes.");
    prm.declare_entry("Solid fraction threshold",
                      "0.25",
                      Double(0., 1.),
                      "phi at and above which a cell belongs to the deposit "
                      "(the isoline of the deposit profile). Must be > 0. "
                      "Units: none.");
    prm.declare_entry("Front thickness",
                      "1e-3",
                      Double(0.),
                      "A column of cells is part of the front when its "
                      "deposit is thicker than this. Units: m.");
    prm.leave_subsection();
  }



  template <int dim>
  DepositSettings
  DepositStatistics<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Deposit");
    DepositSettings settings;
    settings.report_front    = prm.get_bool("Report front");
    settings.solid_fraction  = prm.get_double("Solid fraction threshold");
    settings.front_thickness = prm.get_double("Front thickness");
    require_entry(settings.solid_fraction > 0,
                  "Deposit/Solid fraction threshold",
                  prm.get("Solid fraction threshold"),
                  "must be > 0");
    prm.leave_subsection();
    return settings;
  }



  template <int dim>
  void
  DepositStatistics<dim>::execute(const StepRecord<dim>      &record,
                                  Statistics                 &statistics,
                                  dealii::ConditionalOStream &log)
  {
    const auto &phi  = record.transport_system.solid_fraction();
    const auto &dofs = record.transport_system.get_dof_handler();
    // Deposit thickness by the right edge of its column of cells; the key
    // is that edge in units of 1e-9 m, so that the cells of one column
    // share it exactly.
    std::map<long long, double> thickness;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned() && cell_value(phi, cell) >= settings.solid_fraction)
        {
          const auto   box   = cell->bounding_box();
          const double right = box.get_boundary_points().second[0];
          thickness[std::llround(right * 1e9)] += box.side_length(dim - 1);
        }
    const auto all =
      dealii::Utilities::MPI::all_gather(dofs.get_communicator(), thickness);
    std::map<long long, double> columns;
    for (const auto &part : all)
      for (const auto &[edge, height] : part)
        columns[edge] += height;
    double front = 0;
    for (const auto &[edge, height] : columns)
      if (height > settings.front_thickness)
        front = std::max(front, edge * 1e-9);

    statistics.add("Front position (m)", front);
    log << "      deposit: front at x = " << std::setprecision(4) << front << " m"
        << std::setprecision(6) << std::endl;
  }

  template class DepositStatistics<2>;
} // namespace dilatant
