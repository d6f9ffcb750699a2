#include <dilatant/discretization/cell_field.h>
#include <dilatant/input_error.h>
#include <dilatant/output/output_directory.h>
#include <dilatant/postprocess/deposit_statistics.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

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
                      "deposit height of a column of cells is the upper "
                      "crossing of the phi = 'Solid fraction threshold' "
                      "isoline, phi interpolated linearly between the cell "
                      "centres. Needs 'Two-phase flow/Transport solid "
                      "fraction'. Where the mesh is refined locally, the "
                      "columns are those of the finest cells, and a coarser "
                      "cell counts in each column it spans.");
    prm.declare_entry("Solid fraction threshold",
                      "0.25",
                      Double(0., 1.),
                      "phi of the isoline that bounds the deposit. Must be > 0. "
                      "Units: none.");
    prm.declare_entry("Front thickness",
                      "1e-3",
                      Double(0.),
                      "A column of cells is part of the front when its "
                      "deposit is thicker than this. Units: m.");
    prm.declare_entry("Profile times",
                      "",
                      dealii::Patterns::List(Double(0.)),
                      "Times at which the deposit profile (the height of "
                      "every column of cells, as for the front) is written "
                      "to 'deposit_profiles.csv' in the output directory, at "
                      "the first step at or after each; the file names the "
                      "step's time. Comma-separated, increasing. Needs "
                      "'Two-phase flow/Transport solid fraction'. Units: s.");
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
    settings.profile_times   = dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get("Profile times")));
    require_entry(settings.solid_fraction > 0,
                  "Deposit/Solid fraction threshold",
                  prm.get("Solid fraction threshold"),
                  "must be > 0");
    require_entry(std::is_sorted(settings.profile_times.begin(), settings.profile_times.end()),
                  "Deposit/Profile times",
                  prm.get("Profile times"),
                  "must be increasing");
    prm.leave_subsection();
    return settings;
  }



  double
  isoline_height(const std::vector<std::array<double, 3>> &cells, const double threshold)
  {
    for (std::size_t k = cells.size(); k-- > 0;)
      if (cells[k][2] >= threshold)
        {
          if (k + 1 == cells.size())
            return cells[k][1];
          const double centre       = (cells[k][0] + cells[k][1]) / 2;
          const double centre_above = (cells[k + 1][0] + cells[k + 1][1]) / 2;
          return centre + (cells[k][2] - threshold) / (cells[k][2] - cells[k + 1][2]) *
                            (centre_above - centre);
        }
    return 0;
  }



  template <int dim>
  std::vector<DepositColumn>
  DepositStatistics<dim>::profile(const TransportSystem<dim> &transport) const
  {
    const auto &phi  = transport.solid_fraction();
    const auto &dofs = transport.get_dof_handler();
    // Every cell as (left, right, bottom, top, phi), from all ranks.
    std::vector<double> local;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto [lower, upper] = cell->bounding_box().get_boundary_points();
          local.insert(local.end(),
                       {lower[0], upper[0], lower[dim - 1], upper[dim - 1], cell_value(phi, cell)});
        }
    const auto parts = dealii::Utilities::MPI::all_gather(dofs.get_communicator(), local);
    // The columns lie between consecutive cell edges in x (those of the
    // finest cells where the mesh is refined locally), keyed in units of
    // 1e-9 m so that the cells of one column share their edges exactly; a
    // coarser cell belongs to every column it spans.
    const auto key = [](const double x) { return std::llround(x * 1e9); };
    std::map<long long, double> edges;
    for (const auto &part : parts)
      for (std::size_t i = 0; i < part.size(); i += 5)
        for (const double x : {part[i], part[i + 1]})
          edges.emplace(key(x), x);
    std::vector<long long> keys;
    for (const auto &edge : edges)
      keys.push_back(edge.first);
    std::vector<std::vector<std::array<double, 3>>> cells(keys.size() - 1);
    for (const auto &part : parts)
      for (std::size_t i = 0; i < part.size(); i += 5)
        {
          const auto first = std::lower_bound(keys.begin(), keys.end(), key(part[i]));
          const auto last  = std::lower_bound(keys.begin(), keys.end(), key(part[i + 1]));
          for (auto k = first; k != last; ++k)
            cells[k - keys.begin()].push_back({{part[i + 2], part[i + 3], part[i + 4]}});
        }
    std::vector<DepositColumn> columns;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
      {
        std::sort(cells[k].begin(), cells[k].end());
        columns.push_back({edges[keys[k]],
                           keys[k + 1] * 1e-9,
                           isoline_height(cells[k], settings.solid_fraction)});
      }
    return columns;
  }



  template <int dim>
  void
  DepositStatistics<dim>::write_profile(const double                      time,
                                        const std::vector<DepositColumn> &columns)
  {
    std::ostringstream rows;
    rows << std::setprecision(8);
    for (const auto &column : columns)
      rows << time << ',' << (column.x_left + column.x_right) / 2 << ',' << column.height
           << '\n';
    profile_rows += rows.str();
    write_whole_file(profile_file, [this](std::ostream &out) {
      out << "Time (s),x (m),Deposit height (m)\n" << profile_rows;
    });
  }



  template <int dim>
  void
  DepositStatistics<dim>::execute(const StepRecord<dim>      &record,
                                  Statistics                 &statistics,
                                  dealii::ConditionalOStream &log)
  {
    // Whether this step reached the next listed time (to round-off).
    const auto next_time_reached = [&]() {
      return profiles_written < settings.profile_times.size() &&
             record.time >=
               settings.profile_times[profiles_written] - 1e-9 * std::max(1., record.time);
    };
    const bool profile_due = next_time_reached();
    if (!settings.report_front && !profile_due)
      return;
    const std::vector<DepositColumn> columns = profile(record.transport_system);
    if (settings.report_front)
      {
        double front = 0;
        for (const auto &column : columns)
          if (column.height > settings.front_thickness)
            front = std::max(front, column.x_right);
        statistics.add("Front position (m)", front);
        log << "      deposit: front at x = " << std::setprecision(4) << front << " m"
            << std::setprecision(6) << std::endl;
      }
    if (profile_due)
      {
        // Every listed time this step has reached (steps may be longer than
        // the interval between two listed times).
        while (next_time_reached())
          ++profiles_written;
        if (dealii::Utilities::MPI::this_mpi_process(
              record.transport_system.get_dof_handler().get_communicator()) == 0)
          write_profile(record.time, columns);
        log << "      deposit: profile at t = " << record.time << " s -> deposit_profiles.csv"
            << std::endl;
      }
  }

  template class DepositStatistics<2>;
} // namespace dilatant
