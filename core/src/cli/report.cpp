#include "report/report.hpp"

#include <iostream>

#include "cli/commands.hpp"
#include "interrupt.hpp"

namespace hebbsim::cli {

Action add_report(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report", "figures (PNG, SVG) and index.html from a sweep's or a run's outputs");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "a `hebbsim sweep --out` or `hebbsim run --out` directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  return [dir]() {
    catch_interrupts();
    auto figures = write_report(*dir);
    std::cout << "wrote " << figures.size() << " figures and " << *dir << "/report/index.html\n";
    return 0;
  };
}

}  // namespace hebbsim::cli
