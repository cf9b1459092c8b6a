// mmrl: motion matching driven by a deep-RL policy. Subcommands come from cmd_*.cpp.
#include <algorithm>
#include <exception>
#include <iostream>

#include "native/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"mmrl - motion matching driven by a deep-RL policy"};
  app.require_subcommand(1);
  auto& regs = mmrl::cli::registry();
  std::sort(regs.begin(), regs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& r : regs) r.fn(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "mmrl: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
