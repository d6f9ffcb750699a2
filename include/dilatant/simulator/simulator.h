#ifndef dilatant_simulator_simulator_h
#define dilatant_simulator_simulator_h

#include <dilatant/discretization/flow_nonlinear_solver.h>
#include <dilatant/discretization/flow_solver.h>
#include <dilatant/discretization/flow_system.h>
#include <dilatant/discretization/transport_system.h>
#include <dilatant/mesh/refinement.h>
#include <dilatant/mesh/tank_geometry.h>
#include <dilatant/output/field_output.h>
#include <dilatant/output/probes.h>
#include <dilatant/output/reference_solution.h>
#include <dilatant/output/statistics.h>
#include <dilatant/postprocess/postprocessor.h>
#include <dilatant/scene/boundary_conditions.h>
#include <dilatant/scene/gate.h>
#include <dilatant/scene/granular_state.h>
#include <dilatant/scene/initial_state.h>
#include <dilatant/scene/packing_surface_options.h>
#include <dilatant/scene/rheology.h>
#include <dilatant/scene/two_phase_flow.h>
#include <dilatant/time_stepping/step_size_limits.h>
#include <dilatant/time_stepping/time_step_control.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <mpi.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace dilatant
{
  /**
   * The time loop of a scene. Constructing a Simulator reads and checks
   * every entry of the parameter file and touches nothing else; run() then
   * creates the output directory, writes the expanded parameters into it,
   * builds the mesh and the fields and steps through time.
   *
   * The work is split by concern over source/simulator/: simulator.cc (entries,
   * the time loop, step cuts, the gate's release, recording a step),
   * setup.cc (run files, mesh and fields, what the scene's steps are
   * limited by), solver_schemes.cc (the flow solve of a
   * step, the transport, the coupling passes), helper_functions.cc (field
   * output and derived quantities).
   */
  template <int dim>
  class Simulator
  {
  public:
    /** Declare every entry of the code, each class its own subsection. */
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Parse @p prm; throws InputError on any bad or inconsistent entry. */
    Simulator(dealii::ParameterHandler &prm, const MPI_Comm comm, std::ostream &log);

    /** Throws InputError if the output directory cannot be created. */
    void
    check_output_directory() const;

    void
    run();

  private:
    /** phi, phi_pl and p_ss: what a step changes besides the flow. */
    struct CellFields
    {
      dealii::TrilinosWrappers::MPI::Vector phi, phi_pl, p_ss;
    };

    // setup.cc
    /** Create the output directory; write the expanded parameters (and
     *  the lithostatic column) into it. */
    void
    write_run_files();
    void
    setup_mesh_and_fields();
    /** phi of the initial state on the current mesh, phi_pl and p_ss at
     *  their initial values. */
    void
    set_initial_state();
    void
    print_mesh_summary();
    /** The step-size limits the scene needs. */
    void
    create_step_size_limits();

    // simulator.cc
    /** The step from @p time: the nominal step cut by the limits. */
    StepSizeLimit
    choose_step_size(const double time, const double previous_step_size) const;
    /**
     * Advance from @p time by @p step_size, repeated from the step's start
     * with half the step size while it fails (at most 'Maximum step cuts'
     * times; @p step_size is then the one taken); then the run stops.
     */
    FlowStepReport
    take_step(const unsigned int step,
              const double       time,
              double            &step_size,
              const double       previous_step_size);
    /** Without the gate other DoFs are constrained: new pattern, new factors. */
    void
    release_gate();
    /** The progress line: simulated time, percent, wall time, time left. */
    void
    report_progress(const double time) const;
    /** Add the step's row to the statistics, print it, write field output. */
    void
    record_step(const unsigned int    step,
                const double          time,
                const double          step_size,
                const FlowStepReport &flow);

    // solver_schemes.cc
    /**
     * Solve the flow at @p time (the end of a step of size @p step_size)
     * by the nonlinear iterations from the last solution; throws
     * std::runtime_error if they do not converge.
     */
    FlowStepReport
    solve_flow(const unsigned int                           step,
               const double                                 time,
               const double                                 step_size,
               const double                                 previous_step_size,
               const dealii::TrilinosWrappers::MPI::Vector *previous_pass = nullptr);
    /**
     * The passes of flow and transport of one step from @p start: one, or
     * until the state at the end of the step settles ('Coupling scheme').
     */
    FlowStepReport
    advance_step(const unsigned int step,
                 const double       time,
                 const double       step_size,
                 const double       previous_step_size,
                 const CellFields  &start);
    /** phi, phi_pl and p_ss moved by the ghosted @p new_flow, then the sources. */
    void
    transport_step(const dealii::TrilinosWrappers::MPI::Vector &new_flow,
                   const double                                 step_size);
    CellFields
    cell_fields() const;
    void
    set_cell_fields(const CellFields &fields);

    // mesh_adaptation.cc
    /** Per active cell: the merged, normalised indicators of 'Mesh
     *  refinement/Refinement criteria' (0 on cells not owned here). */
    dealii::Vector<float>
    refinement_indicators() const;
    /** Flag cells by the indicators, the buffer and the levels, and
     *  prepare the flags; whether any cell on any rank is to change. */
    bool
    flag_cells_for_adaptation();
    /** Refine and coarsen the mesh by the indicators, and carry the flow
     *  solutions, phi, phi_pl and p_ss to it; at @p time (for the
     *  constraints). Whether the mesh changed (if not, nothing else did). */
    bool
    adapt_mesh(const double time);

    // helper_functions.cc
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
    /** The flow solution with the pressure a user sees (zero mean where no
     *  boundary sets its level). */
    dealii::TrilinosWrappers::MPI::Vector
    shown_flow(const dealii::TrilinosWrappers::MPI::Vector &solution) const;
    /** Write the fields (flow solution @p shown, owned) for @p time. */
    std::string
    write_fields(const double time, const dealii::TrilinosWrappers::MPI::Vector &shown);
    /** Write the last good state if not on disk yet, and throw @p failure
     *  with where that state is. */
    [[noreturn]] void
    stop_with_last_good_state(const std::exception &failure, const unsigned int cuts);
    /** Rewrite the statistics text table (rank 0). */
    void
    write_statistics_table();

    MPI_Comm                   comm;
    dealii::ConditionalOStream log;
    /** Wall time by phase, and since the run began ('Report wall time'). */
    dealii::TimerOutput timer;
    dealii::Timer       wall_clock;
    bool                report_wall_time = true;
    /** Wall time (s) at which the text table was last written (rank 0). */
    double statistics_table_written = -1;

    std::string output_directory;
    std::string expanded_parameters_prm;
    std::string expanded_parameters_json;
    /** What limited the last step size, and what its transport did. */
    std::string     step_limit = "time step";
    TransportReport transport;
    /** What the dilatancy and p_ss sources of the last step did. */
    GranularSourceReport granular_sources;
    /** Time and field file ("-" if none) of the last recorded step. */
    double      last_recorded_time = 0;
    std::string last_fields_file   = "-";
    /** Solid volume at the first recorded step, the reference of the
     *  conservation check. */
    double initial_solid_volume = 0;
    /** Width of the smallest cell (m). */
    double smallest_cell = 0;
    /** Whether the next step starts BDF anew (the mesh was adapted). */
    bool bdf_restart = false;
    /** Relative change of the solid volume by the last mesh adaptation. */
    double adaptation_volume_change = 0;

    TankGeometry<dim>        geometry;
    MeshRefinement           mesh_refinement;
    InitialState<dim>        initial_state;
    Gate<dim>                gate;
    TimeStepControl          time_step_control;
    BoundaryConditions<dim>  boundary_conditions;
    TwoPhaseFlow<dim>        two_phase_flow;
    Rheology                 rheology;
    FlowNonlinearSolver<dim> nonlinear_solver;
    FlowSolver               flow_solver;
    ReferenceSolution<dim>   reference_solution;
    Probes<dim>              probes;
    GranularState<dim>       granular;
    PackingSurfaceOptions    packing_surface;
    FieldOutput<dim>         field_output;
    Statistics               statistics;

    StepSizeController<dim>                          step_size_controller;
    std::vector<std::unique_ptr<Postprocessor<dim>>> postprocessors;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    FlowSystem<dim>                                   flow_system;
    TransportSystem<dim>                              transport_system;

    /**
     * Flow solution [u_s | u_f | p] of the last step, owned entries, with
     * the pressure in the gauge of the solver (pinned DoF when no boundary
     * sets the level), and the two before it (ghosted) for BDF.
     */
    dealii::TrilinosWrappers::MPI::Vector flow_solution;
    dealii::TrilinosWrappers::MPI::Vector flow_old;
    dealii::TrilinosWrappers::MPI::Vector flow_older;
  };
} // namespace dilatant

#endif
