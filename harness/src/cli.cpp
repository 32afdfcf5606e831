#include <exception>
#include <iostream>

#include "common/input_error.hpp"
#include "harness/commands.hpp"

namespace harness {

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
    // Flag errors are bad input too: one line, exit 2.
    std::cerr << "harness: " << e.what() << '\n';
    return common::kExitBadInput;
  } catch (const common::InputError& e) {
    std::cerr << "harness: " << e.what() << '\n';
    return common::kExitBadInput;
  } catch (const NotImplemented& e) {
    std::cerr << "harness: " << e.what() << '\n';
    return common::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "harness: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace harness
