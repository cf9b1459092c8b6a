// Env's shared pieces: the single-env step and the layout descriptions.
#include "shared/env/env.h"

#include <string>

#include "shared/db/features.h"
#include "shared/env/json_text.h"

namespace mmrl {

void Env::end_step(const SearchResult& result, StepInfo& info) {
  start_step(result, info);
  while (!play_frame(info)) {
  }
}

StepInfo Env::step(const float* action) {
  StepInfo info;
  float query[feature::kDims];
  SearchResult result;
  if (begin_step(action, query, info)) {
    const SearchIndex* index = search_index();
    result = index ? index->search(query) : search_brute_force(matcher().database(), query);
  }
  end_step(result, info);
  return info;
}

const ObservationLayout::Slice* ObservationLayout::find(const std::string& name) const {
  for (const Slice& s : slices)
    if (s.name == name) return &s;
  return nullptr;
}

std::string ObservationLayout::to_json() const {
  using json_text::number;
  using json_text::quote;
  std::string s = "{\"size\":" + std::to_string(size()) + ",\"slices\":[";
  for (size_t i = 0; i < slices.size(); ++i) {
    const Slice& sl = slices[i];
    if (i) s += ",";
    s += "{\"name\":" + quote(sl.name) + ",\"begin\":" + std::to_string(sl.begin) +
         ",\"size\":" + std::to_string(sl.size) + ",\"description\":" + quote(sl.description) + "}";
  }
  s += "],\"params\":{";
  for (size_t i = 0; i < params.size(); ++i) {
    if (i) s += ",";
    s += quote(params[i].first) + ":" + number(params[i].second);
  }
  return s + "},\"frame\":\"character root: +Z forward, +X left, metres\"}";
}

namespace {

const char* kActionNames[ActionLayout::kSize] = {
    "traj_pos_x_20", "traj_pos_z_20", "traj_pos_x_40", "traj_pos_z_40", "traj_pos_x_60", "traj_pos_z_60",
    "traj_dir_x_20", "traj_dir_z_20", "traj_dir_x_40", "traj_dir_z_40", "traj_dir_x_60", "traj_dir_z_60"};

std::string action_json(const Database* db) {
  using json_text::number;
  using json_text::quote;
  std::string s = "{\"size\":" + std::to_string(ActionLayout::kSize) +
                  ",\"feature_begin\":" + std::to_string(feature::kTrajectoryBegin) +
                  ",\"normalization\":" +
                  quote("normalized = (raw - feature_mean[d]) / feature_scale[d], d = feature_begin + i") +
                  ",\"clamp\":" + quote("NaN/inf rejected; values clamped to the database's feature_min/max") +
                  ",\"frame\":" + quote("character root: +Z forward, +X left, metres") +
                  ",\"frames_ahead\":[20,40,60],\"fps\":60,\"names\":[";
  for (int i = 0; i < ActionLayout::kSize; ++i) s += std::string(i ? "," : "") + quote(kActionNames[i]);
  s += "]";
  if (db) {
    auto list = [&](const char* key, auto get) {
      s += ",\"" + std::string(key) + "\":[";
      for (int i = 0; i < ActionLayout::kSize; ++i)
        s += std::string(i ? "," : "") + number(get(feature::kTrajectoryBegin + i));
      s += "]";
    };
    list("mean", [&](int d) { return db->feature_mean[d]; });
    list("scale", [&](int d) { return db->feature_scale[d]; });
    if (db->feature_min.size() == static_cast<size_t>(feature::kDims) &&
        db->feature_max.size() == static_cast<size_t>(feature::kDims)) {
      list("min", [&](int d) { return db->feature_min[d]; });
      list("max", [&](int d) { return db->feature_max[d]; });
    }
    s += ",\"database_id\":" + quote(std::to_string(db->id));
  }
  return s + "}";
}

}  // namespace

std::string ActionLayout::to_json() { return action_json(nullptr); }
std::string ActionLayout::to_json(const Database& db) { return action_json(&db); }

}  // namespace mmrl
