#ifndef dilatant_output_field_output_h
#define dilatant_output_field_output_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/numerics/data_out.h>

#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace dilatant
{
  /**
   * Field output for ParaView: one VTU file per rank and a PVTU record per
   * output time in <output directory>/fields/, and fields.pvd listing them
   * all with their times (open fields.pvd to see the whole run).
   */
  template <int dim>
  class FieldOutput
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /** Set the output directory; it must exist when write() is called. */
    void
    initialize(const std::string &output_directory, const MPI_Comm comm);

    /** Is an output due at @p time (always at the first and last step)? */
    bool
    due(const double time, const bool last_step) const;

    /**
     * Write @p data_out (patches already built) for @p time and update the
     * .pvd record. Returns the name of the PVTU file, relative to the output
     * directory.
     */
    std::string
    write(const dealii::DataOut<dim> &data_out, const double time);

    double time_between_output = 0;

  private:
    std::string directory;
    MPI_Comm    comm = MPI_COMM_NULL;
    /** Time of the next output; the first output is at the start. */
    double next_output_time = 0;
    bool   written_once      = false;
    std::vector<std::pair<double, std::string>> records;
  };
} // namespace dilatant

#endif
