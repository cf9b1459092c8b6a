#include "shared/quality/quality_format.h"

#include <cstdio>
#include <functional>

#include "shared/env/json_text.h"

namespace mmrl {
namespace {

using json_text::number;

std::string distribution_json(const Distribution& d) {
  return "{\"samples\":" + std::to_string(d.samples) + ",\"mean\":" + number(d.mean) + ",\"p50\":" + number(d.p50) +
         ",\"p95\":" + number(d.p95) + ",\"p99\":" + number(d.p99) + ",\"max\":" + number(d.max) + "}";
}

std::string field(const char* key, const std::string& value, bool first = false) {
  return std::string(first ? "" : ",") + "\"" + key + "\":" + value;
}

std::string cell(const char* format, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

std::string motion_quality_json(const MotionQuality& q) {
  std::string s = "{";
  s += field("frames", std::to_string(q.frames), true);
  s += field("seconds", number(q.seconds));
  s += field("foot_skate", distribution_json(q.foot_skate));
  s += field("foot_skate_left_mean", number(q.foot_skate_left_mean));
  s += field("foot_skate_right_mean", number(q.foot_skate_right_mean));
  s += field("planted_foot_height", distribution_json(q.planted_foot_height));
  s += field("frozen_frames", std::to_string(q.frozen_frames));
  s += field("frozen_ratio", number(q.frozen_ratio));
  s += field("held_frames", std::to_string(q.held_frames));
  s += field("held_ratio", number(q.held_ratio));
  s += field("transitions", std::to_string(q.transitions));
  s += field("transitions_per_second", number(q.transitions_per_second));
  s += field("rewinds", std::to_string(q.rewinds));
  s += field("pose_jump", distribution_json(q.pose_jump));
  s += field("pose_change", distribution_json(q.pose_change));
  s += field("root_speed", distribution_json(q.root_speed));
  s += field("root_acceleration", distribution_json(q.root_acceleration));
  s += field("yaw_rate", distribution_json(q.yaw_rate));
  s += field("hip_height", distribution_json(q.hip_height));
  s += field("hip_band", "[" + number(q.hip_band_min) + "," + number(q.hip_band_max) + "]");
  s += field("hip_outside_ratio", number(q.hip_outside_ratio));
  return s + "}";
}

std::string arrival_summary_json(const ArrivalSummary& a) {
  std::string s = "{";
  s += field("runs", std::to_string(a.runs), true);
  s += field("successes", std::to_string(a.successes));
  s += field("success_ratio", number(a.success_ratio));
  s += field("time_to_target", distribution_json(a.time_to_target));
  s += field("near", std::to_string(a.near));
  s += field("overshoot", distribution_json(a.overshoot));
  s += field("settled", std::to_string(a.settled));
  s += field("settled_ratio", number(a.settled_ratio));
  s += field("settle_seconds", distribution_json(a.settle_seconds));
  s += field("final_distance", distribution_json(a.final_distance));
  s += field("speed_after_settle", distribution_json(a.speed_after_settle));
  return s + "}";
}

std::string arrival_run_json(const ArrivalRun& r) {
  std::string s = "{";
  s += field("success", r.success ? "true" : "false", true);
  s += field("time_to_target", number(r.time_to_target));
  s += field("near", r.near ? "true" : "false");
  s += field("overshoot", number(r.overshoot));
  s += field("settled", r.settled ? "true" : "false");
  s += field("settle_seconds", number(r.settle_seconds));
  s += field("final_distance", number(r.final_distance));
  s += field("final_speed", number(r.final_speed));
  s += field("speed_after_settle", number(r.speed_after_settle));
  s += field("seconds", number(r.seconds));
  return s + "}";
}

std::string format_quality_table(const std::vector<QualityColumn>& columns) {
  using MotionGet = std::function<std::string(const MotionQuality&)>;
  using ArrivalGet = std::function<std::string(const ArrivalSummary&)>;
  const int width = 14;
  char buf[256];
  std::string out;
  auto row = [&](const char* name, const std::vector<std::string>& cells) {
    std::snprintf(buf, sizeof buf, "  %-34s", name);
    out += buf;
    for (const std::string& c : cells) {
      std::snprintf(buf, sizeof buf, " %*s", width, c.c_str());
      out += buf;
    }
    out += "\n";
  };
  std::vector<std::string> head;
  for (const QualityColumn& c : columns) head.push_back(c.label.substr(0, width));
  row("motion quality (played frames)", head);
  auto motion = [&](const char* name, const MotionGet& get) {
    std::vector<std::string> cells;
    for (const QualityColumn& c : columns) cells.push_back(c.motion ? get(*c.motion) : "-");
    row(name, cells);
  };
  auto arrival = [&](const char* name, const ArrivalGet& get) {
    std::vector<std::string> cells;
    for (const QualityColumn& c : columns) cells.push_back(c.arrival ? get(*c.arrival) : "-");
    row(name, cells);
  };
  motion("seconds played", [](auto& q) { return cell("%.1f", q.seconds); });
  motion("foot skate mean / p95 (m/s)", [](auto& q) {
    return cell("%.3f", q.foot_skate.mean) + " / " + cell("%.2f", q.foot_skate.p95); });
  motion("foot skate left / right mean (m/s)", [](auto& q) {
    return cell("%.3f", q.foot_skate_left_mean) + " / " + cell("%.3f", q.foot_skate_right_mean); });
  motion("planted foot height p95 (m)", [](auto& q) { return cell("%.3f", q.planted_foot_height.p95); });
  motion("frozen/glide frames", [](auto& q) { return std::to_string(q.frozen_frames) + cell(" (%.2f%%)", 100 * q.frozen_ratio); });
  motion("held frames", [](auto& q) { return std::to_string(q.held_frames) + cell(" (%.2f%%)", 100 * q.held_ratio); });
  motion("transitions per second", [](auto& q) { return cell("%.2f", q.transitions_per_second); });
  motion("rewinds (back < 1 s in the clip)", [](auto& q) { return std::to_string(q.rewinds); });
  motion("pose jump p95 / max (cm)", [](auto& q) {
    return cell("%.1f", 100 * q.pose_jump.p95) + " / " + cell("%.1f", 100 * q.pose_jump.max); });
  motion("pose change per frame p95 (cm)", [](auto& q) { return cell("%.1f", 100 * q.pose_change.p95); });
  motion("root speed p99 (m/s)", [](auto& q) { return cell("%.2f", q.root_speed.p99); });
  motion("root acceleration p99 (m/s2)", [](auto& q) { return cell("%.1f", q.root_acceleration.p99); });
  motion("yaw rate p99 (rad/s)", [](auto& q) { return cell("%.2f", q.yaw_rate.p99); });
  motion("hips outside the data's band", [](auto& q) { return cell("%.2f%%", 100 * q.hip_outside_ratio); });
  bool any_arrival = false;
  for (const QualityColumn& c : columns) any_arrival |= c.arrival != nullptr;
  if (!any_arrival) return out;
  arrival("success", [](auto& a) { return std::to_string(a.successes) + "/" + std::to_string(a.runs); });
  arrival("time to target mean (s)", [](auto& a) { return cell("%.3f", a.time_to_target.mean); });
  arrival("overshoot mean / p95 (m)", [](auto& a) {
    return cell("%.2f", a.overshoot.mean) + " / " + cell("%.2f", a.overshoot.p95); });
  arrival("settled within 2 s of success", [](auto& a) { return cell("%.1f%%", 100 * a.settled_ratio); });
  arrival("settle time mean (s)", [](auto& a) { return cell("%.2f", a.settle_seconds.mean); });
  arrival("final distance mean / max (m)", [](auto& a) {
    return cell("%.2f", a.final_distance.mean) + " / " + cell("%.2f", a.final_distance.max); });
  arrival("speed after settling max (m/s)", [](auto& a) { return cell("%.2f", a.speed_after_settle.max); });
  return out;
}

}  // namespace mmrl
