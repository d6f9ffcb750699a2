#ifndef dilatant_simulator_h
#define dilatant_simulator_h

#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/time_step_control.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/mesh/refinement.h>
#include <dilatant/mesh/tank_geometry.h>
#include <dilatant/output/field_output.h>
#include <dilatant/output/statistics.h>
#include <dilatant/scene/initial_state.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

#include <mpi.h>

#include <ostream>
#include <string>

namespace dilatant
{
  /**
   * The time loop of a scene. Constructing a Simulator reads and checks
   * every entry of the parameter file and touches nothing else; run() then
   * creates the output directory, writes the expanded parameters into it,
   * builds the mesh and the fields and steps through time.
   */
  template <int dim>
  class Simulator
  {
  public:
    /** Declare every entry of the code, each class its own subsection. */
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse @p prm; throws InputError on any bad or inconsistent entry. */
    Simulator(dealii::ParameterHandler &prm,
              const MPI_Comm            comm,
              std::ostream             &log);

    /** Throws InputError if the output directory cannot be created. */
    void
    check_output_directory() const;

    void
    run();

  private:
    void
    setup_mesh_and_fields();

    void
    print_mesh_summary();

    /** Add the step's row to the statistics, print it, write field output. */
    void
    record_step(const unsigned int step,
                const double       time,
                const double       step_size,
                const bool         last_step);

    MPI_Comm                 comm;
    dealii::ConditionalOStream log;

    std::string output_directory;
    std::string expanded_parameters_prm;
    std::string expanded_parameters_json;
    /** Solid volume at t = 0, the reference of the conservation check. */
    double initial_solid_volume = 0;

    TankGeometry<dim>  geometry;
    MeshRefinement     mesh_refinement;
    InitialState<dim>  initial_state;
    TimeStepControl    time_step_control;
    FieldOutput<dim>   field_output;
    Statistics         statistics;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    FlowSystem<dim>                                   flow_system;
    TransportSystem<dim>                              transport_system;
  };
} // namespace dilatant

#endif
