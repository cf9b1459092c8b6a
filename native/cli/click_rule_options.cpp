#include "native/cli/click_rule_options.h"

#include "native/cli/option_ranges.h"

namespace mmrl::cli {

void add_click_rule_options(CLI::App* cmd, ClickRuleOptions* o, const std::string& group) {
  auto in = [&](CLI::Option* opt) { if (!group.empty()) opt->group(group); };
  in(cmd->add_option("--present", o->present, "plane: metres, the farthest goal the policy observes (0: as it is; default: the page's)")
         ->check(in_range<float>(0.0f, 1000.0f)));
  in(cmd->add_option("--brake", o->brake, "plane: seconds, a run's stop starts once the target is nearer than speed * this / 2 (default: the page's)")
         ->check(in_range<float>(0.0f, 10.0f)));
  in(cmd->add_option("--brake-min-speed", o->brake_min_speed, "plane: m/s, only faster runs brake early (default: the page's)")
         ->check(in_range<float>(0.0f, 20.0f)));
  in(cmd->add_option("--reach", o->reach, "plane: metres, the farthest the arrival query's positions reach (default: the page's)")
         ->check(in_range<float>(0.1f, 10.0f)));
}

ClickTargetRule with_options(ClickTargetRule rule, const ClickRuleOptions& o) {
  if (o.present >= 0.0f) rule.present_distance = o.present;
  if (o.brake >= 0.0f) rule.brake_seconds = o.brake;
  if (o.brake_min_speed >= 0.0f) rule.brake_min_speed = o.brake_min_speed;
  if (o.reach >= 0.0f) rule.arrival_reach_max = o.reach;
  return rule;
}

}  // namespace mmrl::cli
