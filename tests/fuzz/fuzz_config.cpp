// libFuzzer target: the trainer's JSON config reader and its --set key=value overrides.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "native/ppo/ppo_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mmrl::ppo::PpoConfig c = mmrl::ppo::config_from_json(text);
    mmrl::ppo::config_from_json(mmrl::ppo::to_json(c));  // what is written reads back
  } catch (const std::runtime_error&) {
  }
  try {
    mmrl::ppo::PpoConfig c;
    mmrl::ppo::apply_override(c, text.substr(0, text.find('\n')));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
