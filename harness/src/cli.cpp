#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "harness/commands.hpp"

namespace harness {

CLI::Validator countInRange(long long max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        const std::string expected = "expected a whole number from 1 to " + std::to_string(max) + ", found '" + text + "'";
        if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos) return expected;
        const long long value = std::stoll(text);
        return value >= 1 && value <= max ? std::string() : expected;
      },
      "INT in [1, " + std::to_string(max) + "]");
}

CLI::Validator nonEmptyPath() {
  return CLI::Validator([](std::string& text) { return text.empty() ? std::string("expected a path, found ''") : std::string(); },
                        "PATH");
}

void buildCli(CLI::App& app) {
  app.description("Experiment harness for robot skill learning: DMP + behavior tree + BLS in Bullet.");
  app.set_version_flag("--version", std::string("harness ") + gitDescription());
  app.require_subcommand(1);
  addRunCommand(app);
  addFitCommand(app);
  addRolloutCommand(app);
  addProbeCommand(app);
  addTableCommand(app);
  addCompareCommand(app);
  addPlotCommand(app);
  addTreeCommand(app);
  addMergeCommand(app);
  addValidateCommand(app);
  addViewCommand(app);
}

int runCli(int argc, const char* const* argv) {
  CLI::App app{"harness"};
  buildCli(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Flag errors are bad input too: one line, exit 2. CLI11's own words for a missing command name none.
    if (app.get_subcommands().empty() && std::string(e.what()).find("subcommand") != std::string::npos) {
      std::string names;
      const CLI::App& all = app;
      for (const CLI::App* sub : all.get_subcommands([](const CLI::App*) { return true; })) names += (names.empty() ? "" : ", ") + sub->get_name();
      std::cerr << "harness: give a command: " << names << " (harness --help describes them)\n";
    } else {
      std::cerr << "harness: " << e.what() << '\n';
    }
    return common::kExitBadInput;
  } catch (const common::InputError& e) {
    std::cerr << "harness: " << e.what() << '\n';
    return common::kExitBadInput;
  } catch (const ExitStatus& e) {
    std::cerr << "harness: " << e.what() << '\n';
    return e.code;
  } catch (const NotImplemented& e) {
    std::cerr << "harness: " << e.what() << '\n';
    return common::kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // Creating or listing a folder the user named (--out that is a file, a read-only or full filesystem).
    std::cerr << "harness: " << e.path1().string() << ": " << common::describeErrno(e.code().value()) << '\n';
    return common::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "harness: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace harness
