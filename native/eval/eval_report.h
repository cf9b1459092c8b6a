#pragma once
// How evaluation results are shown and stored (CLI output, eval.json).
#include <string>

#include "native/eval/evaluate.h"

namespace mmrl::eval {

std::string format_eval(const std::string& label, const EvalResult& r);  // a few aligned lines
std::string eval_json(const std::string& label, const EvalResult& r);   // one JSON object
std::string format_eval_table(const std::string& label_a, const EvalResult& a, const std::string& label_b,
                              const EvalResult& b);  // side by side
std::string process_command_line();  // this process's argv joined with spaces (metadata)

}  // namespace mmrl::eval
