#include <catch2/catch.hpp>

#include "native/ppo/plot_script.h"

using namespace mmrl::ppo;

TEST_CASE("the curves script plots every run and names the task", "[ppo][plot]") {
  const std::vector<PlotRun> runs = {{"/r/a/log.csv", "teacher"}, {"/r/b/log.csv", "ppo-alone"}};
  const std::string s = curves_script(runs, "/o/curves.png", "/o/curves.svg", "obstacles");
  CHECK(s.find("'PPO + motion matching: obstacles task'") != std::string::npos);
  CHECK(s.find("'/r/a/log.csv'") != std::string::npos);
  CHECK(s.find("'/r/b/log.csv'") != std::string::npos);
  CHECK(s.find("/o/curves.png") != std::string::npos);
  CHECK(s.find("/o/curves.svg") != std::string::npos);
  const std::string mixed = curves_script(runs, "/o/c.png", "/o/c.svg", "");
  CHECK(mixed.find("'PPO + motion matching'") != std::string::npos);
  CHECK(mixed.find(" task'") == std::string::npos);
}
