#pragma once
// Running the `riley` program from end-to-end tests: a scratch directory per test program, the
// exit status and the combined output of a command line, text files in and out. The test target
// defines RILEY_EXECUTABLE_PATH (the program: "$<TARGET_FILE:riley>").
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace riley::test {

struct CliResult {
  int status;          // exit status (-1 when killed by a signal)
  std::string output;  // stdout and stderr
};

// A directory in the system's temporary folder, unique to this test program (NAME_<pid>).
inline std::filesystem::path scratch_directory(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

// Runs `riley ARGUMENTS` (a shell command line), capturing its output in DIRECTORY/log.txt.
inline CliResult run_riley(const std::string& arguments, const std::filesystem::path& directory) {
  const std::filesystem::path log = directory / "log.txt";
  const std::string command =
      std::string(RILEY_EXECUTABLE_PATH) + " " + arguments + " > " + log.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(log)};
}

}  // namespace riley::test
