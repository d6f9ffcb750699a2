#include <dilatant/input_error.h>
#include <dilatant/output/output_directory.h>

#include <deal.II/base/mpi.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace dilatant
{
  namespace fs = std::filesystem;

  namespace
  {
    [[noreturn]] void
    reject(const std::string &directory, const std::string &reason)
    {
      throw InputError("The entry 'Output directory' has the value '" +
                       directory + "', which cannot be used: " + reason +
                       ". Choose a directory that can be created and "
                       "written.");
    }
  } // namespace



  void
  check_output_directory(const std::string &directory)
  {
    if (directory.empty())
      reject(directory, "it is empty");

    std::error_code error;
    const fs::path  path(directory);
    if (fs::exists(path, error))
      {
        if (!fs::is_directory(path, error))
          reject(directory, "it exists and is not a directory");
        if (access(path.c_str(), W_OK | X_OK) != 0)
          reject(directory, "it is not writable");
        return;
      }

    // Walk up to the nearest existing ancestor: it must be a writable
    // directory, otherwise create_directories() would fail.
    fs::path ancestor = path.parent_path();
    while (!ancestor.empty() && !fs::exists(ancestor, error))
      ancestor = ancestor.parent_path();
    if (ancestor.empty())
      ancestor = ".";
    if (!fs::is_directory(ancestor, error))
      reject(directory,
             "'" + ancestor.string() + "' is in its path and is not a directory");
    if (access(ancestor.c_str(), W_OK | X_OK) != 0)
      reject(directory, "'" + ancestor.string() + "' is not writable");
  }



  void
  create_output_directory(const std::string &directory, const MPI_Comm comm)
  {
    std::string failure;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::error_code error;
        fs::create_directories(directory, error);
        if (error)
          failure = error.message();
        else if (!fs::is_directory(directory, error))
          failure = "it is not a directory";
      }
    failure = dealii::Utilities::MPI::broadcast(comm, failure, 0);
    if (!failure.empty())
      reject(directory, failure);
  }



  void
  write_whole_file(const std::string &filename, const std::function<void(std::ostream &)> &write)
  {
    const std::string temporary = filename + ".tmp";
    {
      std::ofstream out(temporary);
      write(out);
      if (!out)
        throw std::runtime_error("Could not write '" + temporary + "'.");
    }
    if (std::rename(temporary.c_str(), filename.c_str()) != 0)
      throw std::runtime_error("Could not rename '" + temporary + "' to '" + filename + "'.");
  }
} // namespace dilatant
