#pragma once
// One file per subcommand under harness/commands/. Each add*Command registers its options and callback.
// Callbacks signal bad input by throwing common::InputError; main() turns that into one line and exit 2.
#include <CLI/CLI.hpp>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace harness {

const char* gitDescription();

/// Thrown by subcommands that are registered but not built yet: the CLI says so and exits 2.
struct NotImplemented : std::runtime_error {
  explicit NotImplemented(const std::string& command)
      : std::runtime_error(command + ": not implemented yet") {}
};

/// Exit statuses of `harness run` besides 0 (every run done), 1 (internal error) and 2 (bad input): its
/// results are written, but some runs, or all of them, failed (summary.json lists them under failed_runs).
inline constexpr int kExitSomeRunsFailed = 3;
inline constexpr int kExitAllRunsFailed = 4;

/// Thrown by a subcommand that finished its work but must not report success: the CLI prints the message
/// on one line and exits with `code`.
struct ExitStatus : std::runtime_error {
  ExitStatus(int exit_code, const std::string& message) : std::runtime_error(message), code(exit_code) {}
  int code;
};

/// Flag checks whose messages say what is expected (CLI11's PositiveNumber prints a range ending in
/// DBL_MAX's 309 digits): a whole number in [1, max], and a path that is not empty.
CLI::Validator countInRange(long long max);
CLI::Validator nonEmptyPath();

void addRunCommand(CLI::App& app);
void addFitCommand(CLI::App& app);
void addRolloutCommand(CLI::App& app);
void addProbeCommand(CLI::App& app);
void addTableCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addPlotCommand(CLI::App& app);
void addTreeCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addValidateCommand(CLI::App& app);
void addViewCommand(CLI::App& app);

/// The functions behind `validate`, `table` and `compare`, for programs that embed the harness (the Python
/// module): each throws common::InputError with the one line the CLI prints after "harness: ".
/// Checks one file as `harness validate FILE` does.
void validateFile(const std::string& path);
/// Prints what `harness table DIR... [--paper]` prints, one directory at a time.
void writeTables(std::ostream& out, const std::vector<std::string>& dirs, bool paper);
/// What `harness compare DIR... [--against GROUP]` prints (`against` empty: groups matched by name).
std::string compareText(const std::vector<std::string>& dirs, const std::string& against);

/// Builds the whole CLI. Exposed so tests can parse argument vectors in-process.
void buildCli(CLI::App& app);

/// Runs the CLI on argv and returns the exit code (0 ok, 2 bad input, 1 internal failure, 3 and 4: see
/// kExitSomeRunsFailed).
int runCli(int argc, const char* const* argv);

}  // namespace harness
