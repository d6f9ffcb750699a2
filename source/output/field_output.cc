#include <dilatant/output/field_output.h>
#include <dilatant/output/output_directory.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <filesystem>

namespace dilatant
{
  using namespace dealii;

  template <int dim>
  void
  FieldOutput<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Field output");
    {
      prm.declare_entry("Time between field output",
                        "0.1",
                        Patterns::Double(0.),
                        "Simulated time between two field outputs; 0 writes "
                        "every time step. The initial and the final state "
                        "are always written. Units: s.");
    }
    prm.leave_subsection();
  }



  template <int dim>
  void
  FieldOutput<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Field output");
    time_between_output = prm.get_double("Time between field output");
    prm.leave_subsection();
  }



  template <int dim>
  void
  FieldOutput<dim>::initialize(const std::string &output_directory,
                               const MPI_Comm     mpi_comm)
  {
    directory = output_directory;
    comm      = mpi_comm;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::filesystem::create_directories(directory + "/fields");
    // Other ranks write into fields/ only after rank 0 created it.
    MPI_Barrier(comm);
  }



  template <int dim>
  bool
  FieldOutput<dim>::due(const double time, const bool last_step) const
  {
    return !written_once || last_step ||
           time >= next_output_time - 1e-12 * std::max(1., time);
  }



  template <int dim>
  std::string
  FieldOutput<dim>::write(const DataOut<dim> &data_out, const double time)
  {
    const unsigned int counter = records.size();
    const std::string  pvtu    = data_out.write_vtu_with_pvtu_record(
      directory + "/fields/", "fields", counter, comm, 5);
    records.emplace_back(time, "fields/" + pvtu);

    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        write_whole_file(directory + "/fields.pvd",
                         [this](std::ostream &out) { DataOutBase::write_pvd_record(out, records); });
      }

    written_once = true;
    // The next output time lies on the grid k * interval after this one.
    if (time_between_output > 0)
      while (next_output_time <= time + 1e-12 * std::max(1., time))
        next_output_time += time_between_output;
    return "fields/" + pvtu;
  }

  template class FieldOutput<2>;
} // namespace dilatant
