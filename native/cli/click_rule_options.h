#pragma once
// The page's click rules (shared/env/click_target.h) as command-line options, for the commands that
// play them (`mmrl click`, `mmrl eval`): one set of names, ranges and meanings.
#include <string>

#include <CLI/CLI.hpp>

#include "shared/env/click_target.h"

namespace mmrl::cli {

struct ClickRuleOptions {  // < 0: the page's value (plane_click_rule)
  float present = -1.0f, brake = -1.0f, brake_min_speed = -1.0f, reach = -1.0f;
};

// Registers --present, --brake, --brake-min-speed and --reach on `cmd`, in `group` (empty: the default).
void add_click_rule_options(CLI::App* cmd, ClickRuleOptions* o, const std::string& group = "");

// `rule` with every option that was given in place of the page's value.
ClickTargetRule with_options(ClickTargetRule rule, const ClickRuleOptions& o);

}  // namespace mmrl::cli
