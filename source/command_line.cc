#include <dilatant/command_line.h>
#include <dilatant/input_error.h>
#include <dilatant/parameter_file.h>
#include <dilatant/simulator/simulator.h>
#include <dilatant/verification/flow_convergence_study.h>
#include <dilatant/verification/flow_solver_benchmark.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>

namespace dilatant
{
  using namespace dealii;

  namespace
  {
    constexpr int dim = 2;

    const char *const usage =
      "Usage: dilatant FILE.prm                  run the scene in FILE.prm\n"
      "       dilatant --validate FILE.prm       check FILE.prm, run nothing, write nothing\n"
      "       dilatant --print-parameters [prm|json]\n"
      "                                          print every entry with its default,\n"
      "                                          allowed values and documentation\n"
      "       dilatant --help                    this text\n"
      "Run on N MPI ranks with: mpirun -n N dilatant FILE.prm\n"
      "Exit codes: 0 success, 1 the run failed, 2 bad command line or input.\n";
  } // namespace



  int
  run_command_line(const std::vector<std::string> &arguments,
                   const MPI_Comm                  comm,
                   std::ostream                   &out,
                   std::ostream                   &err)
  {
    const bool  root = (Utilities::MPI::this_mpi_process(comm) == 0);
    const auto  say  = [root](std::ostream &stream, const std::string &text) {
      if (root)
        stream << text << std::flush;
    };

    if (arguments.size() == 1 &&
        (arguments[0] == "--help" || arguments[0] == "-h"))
      {
        say(out, usage);
        return ExitCode::success;
      }

    ParameterHandler prm;
    prm.declare_entry("Program",
                      "scene",
                      Patterns::Selection(
                        "scene|flow convergence study|flow solver benchmark"),
                      "What a run does. 'scene': simulate the scene of this "
                      "file. 'flow convergence study': solve the flow system "
                      "for a manufactured solution on a sequence of meshes "
                      "and print the errors and rates (subsection 'Flow "
                      "convergence study'). 'flow solver benchmark': time "
                      "the flow solvers against a Stokes solve (subsection "
                      "'Flow solver benchmark', doc/benchmarks/).");
    Simulator<dim>::declare_parameters(prm);
    FlowConvergenceStudy::declare_parameters(prm);
    FlowSolverBenchmark::declare_parameters(prm);

    if (!arguments.empty() && arguments[0] == "--print-parameters")
      {
        const std::string format = arguments.size() > 1 ? arguments[1] : "prm";
        if (arguments.size() > 2 || (format != "prm" && format != "json"))
          {
            say(err, "dilatant: --print-parameters takes 'prm' or 'json'.\n");
            return ExitCode::bad_input;
          }
        if (root)
          prm.print_parameters(out,
                               format == "prm" ? ParameterHandler::PRM :
                                                 ParameterHandler::JSON);
        return ExitCode::success;
      }

    const bool validate_only = !arguments.empty() && arguments[0] == "--validate";
    const std::size_t n_expected = validate_only ? 2 : 1;
    if (!arguments.empty() && !validate_only && arguments[0].rfind("-", 0) == 0)
      {
        say(err, "dilatant: unknown option '" + arguments[0] + "'.\n" + usage);
        return ExitCode::bad_input;
      }
    if (arguments.size() != n_expected)
      {
        say(err, std::string("dilatant: unexpected command line.\n") + usage);
        return ExitCode::bad_input;
      }
    const std::string &filename = arguments.back();

    try
      {
        read_parameter_file(prm, filename);
        // Constructing a program parses and checks every entry it reads;
        // only run() writes anything.
        std::function<void()> run;
        std::unique_ptr<FlowConvergenceStudy> study;
        std::unique_ptr<FlowSolverBenchmark>  benchmark;
        std::unique_ptr<Simulator<dim>>       simulator;
        if (prm.get("Program") == "flow convergence study")
          {
            study = std::make_unique<FlowConvergenceStudy>(prm, comm, out);
            run   = [&study]() { study->run(); };
          }
        else if (prm.get("Program") == "flow solver benchmark")
          {
            benchmark = std::make_unique<FlowSolverBenchmark>(prm, comm, out);
            run       = [&benchmark]() { benchmark->run(); };
          }
        else
          {
            simulator = std::make_unique<Simulator<dim>>(prm, comm, out);
            simulator->check_output_directory();
            run = [&simulator]() { simulator->run(); };
          }
        if (validate_only)
          say(out, "dilatant: '" + filename + "' is valid.\n");
        else
          run();
        return ExitCode::success;
      }
    catch (const InputError &error)
      {
        say(err,
            "dilatant: error in parameter file '" + filename + "':\n  " +
              error.what() +
              "\nRun 'dilatant --print-parameters' for every entry and its "
              "allowed values. Nothing was written.\n");
        return ExitCode::bad_input;
      }
    catch (const std::exception &error)
      {
        // Raised on one rank only, possibly: print it wherever it happened.
        err << "dilatant: the run of '" << filename
            << "' failed: " << exception_message(error) << std::endl;
        if (Utilities::MPI::n_mpi_processes(comm) > 1)
          MPI_Abort(comm, ExitCode::run_failed);
        return ExitCode::run_failed;
      }
  }
} // namespace dilatant
