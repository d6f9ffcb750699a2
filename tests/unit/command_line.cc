// The command line and the parameter checks: every kind of bad input is
// rejected with exit code 2, one message naming the file, the entry (and the
// line where deal.II knows it) and what is allowed, and no output written.
// A valid file passes --validate without writing anything, and a run writes
// the expanded parameters, which read back to the same values.

#include <dilatant/command_line.h>

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
  namespace fs = std::filesystem;

  int
  run(const std::vector<std::string> &arguments, std::string &out, std::string &err)
  {
    std::ostringstream out_stream, err_stream;
    const int          code = dilatant::run_command_line(arguments,
                                                MPI_COMM_WORLD,
                                                out_stream,
                                                err_stream);
    out = out_stream.str();
    err = err_stream.str();
    return code;
  }

  void
  write_file(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
  }

  // Each case: a file name, its content, and the mode that reads it.
  void
  check_rejected(const std::string &title,
                 const std::string &filename,
                 const std::string &content,
                 const bool         validate_only)
  {
    fs::remove_all("rejected_results");
    if (!content.empty())
      write_file(filename, "set Output directory = rejected_results\n" + content);
    std::string out, err;
    const int   code =
      validate_only ? run({"--validate", filename}, out, err) : run({filename}, out, err);
    std::cout << "== " << title << (validate_only ? " (--validate)" : " (run)") << '\n'
              << "exit code " << code << '\n'
              << "stdout: '" << out << "'\n"
              << err
              << "output directory created: "
              << (fs::exists("rejected_results") ? "yes" : "no") << "\n\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  for (const bool validate_only : {true, false})
    {
      check_rejected("unknown entry", "unknown_entry.prm", "set Tank lenght = 1\n", validate_only);
      check_rejected("unknown subsection",
                     "unknown_subsection.prm",
                     "subsection Geometri\n  set Tank length = 1\nend\n",
                     validate_only);
      check_rejected("value of the wrong type",
                     "wrong_type.prm",
                     "subsection Geometry\n  set X repetitions = 2.5\nend\n",
                     validate_only);
      check_rejected("value out of range",
                     "out_of_range.prm",
                     "subsection Time stepping\n  set Maximum Courant number = 1.5\nend\n",
                     validate_only);
      check_rejected("value not in a selection",
                     "not_in_selection.prm",
                     "subsection Geometry\n  subsection Outlet\n    set Wall = roof\n  end\nend\n",
                     validate_only);
      check_rejected("entries that contradict each other",
                     "column_too_long.prm",
                     "subsection Geometry\n  set Tank length = 0.1\n  set Column length = 0.2\nend\n",
                     validate_only);
      check_rejected("zero where > 0 is required",
                     "zero_time_step.prm",
                     "subsection Time stepping\n  set Time step = 0\nend\n",
                     validate_only);
      check_rejected("outlet without a coarse face",
                     "outlet_too_small.prm",
                     "subsection Geometry\n  subsection Outlet\n    set Wall = right\n"
                     "    set Start = 0.001\n    set End = 0.002\n  end\nend\n",
                     validate_only);
      check_rejected("missing end", "missing_end.prm", "subsection Geometry\n", validate_only);
      check_rejected("missing file", "no_such_file.prm", "", validate_only);
    }

  // An output directory that cannot be created: its parent is a file.
  write_file("plain_file", "not a directory\n");
  write_file("bad_directory.prm", "set Output directory = plain_file/results\n");
  {
    std::string out, err;
    const int   code = run({"bad_directory.prm"}, out, err);
    std::cout << "== output directory below a file (run)\nexit code " << code << '\n'
              << err << "output directory created: "
              << (fs::exists("plain_file/results") ? "yes" : "no") << "\n\n";
  }

  // Bad command lines.
  for (const std::vector<std::string> &arguments :
       std::vector<std::vector<std::string>>{{},
                                             {"--validate"},
                                             {"--frobnicate", "a.prm"},
                                             {"--print-parameters", "xml"}})
    {
      std::string out, err;
      const int   code = run(arguments, out, err);
      std::cout << "== command line with " << arguments.size()
                << " arguments: exit code " << code << ", first line of stderr: "
                << err.substr(0, err.find('\n')) << '\n';
    }

  // A valid file: --validate writes nothing, a run writes the expanded
  // parameters, which read back to the values of the file.
  fs::remove_all("valid_results");
  write_file("valid.prm",
             "set Output directory = valid_results\n"
             "subsection Geometry\n  set Column height = 0.03\nend\n"
             "subsection Time stepping\n  set End time = 0.02\nend\n");
  {
    std::string out, err;
    int         code = run({"--validate", "valid.prm"}, out, err);
    std::cout << "\n== valid file (--validate)\nexit code " << code << '\n'
              << out << "stderr: '" << err << "'\n"
              << "output directory created: "
              << (fs::exists("valid_results") ? "yes" : "no") << '\n';

    code = run({"valid.prm"}, out, err);
    std::cout << "== valid file (run)\nexit code " << code << ", stderr: '" << err
              << "'\n";
    for (const std::string file : {"parameters.prm",
                                   "parameters.json",
                                   "statistics",
                                   "fields.pvd",
                                   "fields/fields_00000.pvtu",
                                   "fields/fields_00001.pvtu"})
      std::cout << "valid_results/" << file << ": "
                << (fs::exists("valid_results/" + file) ? "written" : "missing")
                << '\n';

    // The expanded file is itself a valid input with the same values.
    code = run({"--validate", "valid_results/parameters.prm"}, out, err);
    std::cout << "expanded parameters validate with exit code " << code << '\n';
    std::ifstream expanded("valid_results/parameters.prm");
    std::string   line;
    while (std::getline(expanded, line))
      if (line.find("set Column height") != std::string::npos ||
          line.find("set End time") != std::string::npos)
        std::cout << "expanded:" << line << '\n';
  }
}
