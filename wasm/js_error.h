#pragma once
// C++ exceptions must never abort the module: every binding runs its body through guard(),
// which turns an exception into a JS Error("mmrl: ...") the page can catch and show.
#include <exception>
#include <string>

#include <emscripten/val.h>

namespace mmrl::wasm {

[[noreturn]] inline void throw_js_error(const std::string& what) {
  const std::string msg = what.rfind("mmrl:", 0) == 0 ? what : "mmrl: " + what;
  emscripten::val::global("Error").new_(msg).throw_();
}

template <class F>
auto guard(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw_js_error(e.what());
  } catch (...) {
    throw_js_error("unknown C++ exception");
  }
}

}  // namespace mmrl::wasm
