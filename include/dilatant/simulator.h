#ifndef dilatant_simulator_h
#define dilatant_simulator_h

#include <dilatant/discretization/flow_solver.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/time_step_control.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/mesh/refinement.h>
#include <dilatant/mesh/tank_geometry.h>
#include <dilatant/output/field_output.h>
#include <dilatant/output/probes.h>
#include <dilatant/scene/granular_state.h>
#include <dilatant/output/reference_solution.h>
#include <dilatant/output/statistics.h>
#include <dilatant/scene/boundary_conditions.h>
#include <dilatant/scene/initial_state.h>
#include <dilatant/scene/rheology.h>
#include <dilatant/scene/two_phase_flow.h>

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

    /** What the flow solve of one step did. */
    struct FlowStepReport
    {
      bool         solved               = false;
      unsigned int nonlinear_iterations = 0;
      unsigned int linear_iterations    = 0;
      unsigned int factorizations       = 0;
      std::string  solver;
      /** Whether the iterations were restarted with damped updates. */
      bool restarted = false;
      /** Flow and transport passes of the step, and the last change. */
      unsigned int coupling_passes = 1;
      double       coupling_change = 0;
    };

    /**
     * Solve the flow at @p time (the end of a step of size @p step_size)
     * by Picard iterations from the last solution; throws
     * std::runtime_error if they do not converge.
     */
    FlowStepReport
    solve_flow(const unsigned int step,
               const double       time,
               const double       step_size,
               const double       previous_step_size,
               const dealii::TrilinosWrappers::MPI::Vector *previous_pass = nullptr);

    /**
     * Write phi per row of cells (same centre height): mean, smallest and
     * largest value, and the row means of u_s and u_f at the cell centres;
     * for laterally uniform verification scenes.
     */
    void
    write_solid_fraction_rows(const std::string &filename, const double time) const;

    /** Solid volume of the cells with centre beyond x (or not). */
    double
    solid_volume_beyond(const double x, const bool beyond) const;

    /** p_c(phi, phi_pl) of the locally owned cells (0 elsewhere). */
    dealii::Vector<float>
    cell_contact_pressure() const;

    /** Write the fields (flow solution @p shown, owned) for @p time. */
    std::string
    write_fields(const double                                 time,
                 const dealii::TrilinosWrappers::MPI::Vector &shown);

    /** Add the step's row to the statistics, print it, write field output. */
    void
    record_step(const unsigned int    step,
                const double          time,
                const double          step_size,
                const bool            last_step,
                const FlowStepReport &flow);

    MPI_Comm                 comm;
    dealii::ConditionalOStream log;

    std::string output_directory;
    std::string expanded_parameters_prm;
    std::string expanded_parameters_json;
    /** What limited the last step size, and what its transport did. */
    std::string     step_limit = "time step";
    TransportReport transport;
    /** Time and field file ("-" if none) of the last recorded step. */
    double      last_recorded_time = 0;
    std::string last_fields_file   = "-";
    /** Solid volume at t = 0, the reference of the conservation check. */
    double initial_solid_volume = 0;
    /** max(|u_f|, |u_f - u_s|) of the last recorded step (m/s), and the
     *  width of the smallest cell (m), for the fluid Courant number. */
    double last_fastest_fluid_speed = 0;
    double smallest_cell = 0;
    /** phi at t = 0, for the largest change of phi since then. */
    dealii::TrilinosWrappers::MPI::Vector initial_solid_fraction;

    TankGeometry<dim>  geometry;
    MeshRefinement     mesh_refinement;
    InitialState<dim>  initial_state;
    TimeStepControl    time_step_control;
    BoundaryConditions<dim> boundary_conditions;
    TwoPhaseFlow<dim>  two_phase_flow;
    Rheology           rheology;
    FlowSolver         flow_solver;
    ReferenceSolution<dim> reference_solution;
    Probes<dim>        probes;
    GranularState<dim> granular;
    /** What the dilatancy and p_ss sources of the last step did. */
    GranularSourceReport granular_sources;
    FieldOutput<dim>   field_output;
    Statistics         statistics;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    FlowSystem<dim>                                   flow_system;
    TransportSystem<dim>                              transport_system;

    /**
     * Flow solution [u_s | u_f | p (| p_c)] of the last step, owned entries, with
     * the pressure in the gauge of the solver (pinned DoF when no boundary
     * sets the level), and the two before it (ghosted) for BDF.
     */
    dealii::TrilinosWrappers::MPI::Vector flow_solution;
    dealii::TrilinosWrappers::MPI::Vector flow_old;
    dealii::TrilinosWrappers::MPI::Vector flow_older;
  };
} // namespace dilatant

#endif
