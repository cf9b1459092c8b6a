#pragma once
// Each subsystem adds its subcommands from its own cmd_*.cpp with a static registrar:
//   static mmrl::cli::Registrar reg("synth", [](CLI::App& app) { ... app.add_subcommand(...) ... });
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace mmrl::cli {

using RegisterFn = std::function<void(CLI::App&)>;

struct Registration {
  std::string name;
  RegisterFn fn;
};

inline std::vector<Registration>& registry() {
  static std::vector<Registration> r;
  return r;
}

struct Registrar {
  Registrar(std::string name, RegisterFn fn) { registry().push_back({std::move(name), std::move(fn)}); }
};

}  // namespace mmrl::cli
