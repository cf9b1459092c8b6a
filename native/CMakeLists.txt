find_package(Torch REQUIRED)
find_package(ONNX REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Includes point one way: core -> tasks -> onnx -> ppo and eval -> cli.
function(mmrl_native_library name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(mmrl_${name} STATIC ${srcs})
  target_include_directories(mmrl_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mmrl_${name} PUBLIC ${L_DEPS})
  target_compile_options(mmrl_${name} PRIVATE -Wall -Wextra)
endfunction()

# The tasks as batches of envs (what the trainer steps and evaluation plays), and a run's database.
mmrl_native_library(tasks DEPS mmrl_core)
# ONNX export / import / native evaluation of an exported policy (libonnx, no libtorch).
mmrl_native_library(onnx DEPS mmrl_core onnx onnx_proto nlohmann_json::nlohmann_json)
# PPO trainer (libtorch); policy_weights.h (plain data) is what it hands the exporter.
mmrl_native_library(ppo DEPS mmrl_tasks ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
# Evaluation on fixed episodes and the controllers it plays (baseline, planner, search, noise, ONNX).
mmrl_native_library(eval DEPS mmrl_tasks mmrl_onnx nlohmann_json::nlohmann_json)

# The CLI: each subsystem registers its subcommands from its own cmd_*.cpp.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(mmrl ${cli_srcs})
target_link_libraries(mmrl PRIVATE mmrl_core mmrl_tasks mmrl_ppo mmrl_eval mmrl_onnx CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(mmrl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})  # build/native/mmrl

# Distributed training (native/ppo/distributed.cpp): libtorch's c10d with Gloo. Debian's libtorch
# has ProcessGroupGloo and TCPStore built in; its headers need gloo's (libgloo-dev) and USE_C10D_GLOO.
find_library(MMRL_GLOO_LIBRARY gloo REQUIRED)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ppo/distributed.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO)
target_link_libraries(mmrl_ppo PUBLIC ${MMRL_GLOO_LIBRARY})
