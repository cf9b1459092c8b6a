find_package(Torch REQUIRED)
find_package(ONNX REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# PPO trainer (libtorch).
file(GLOB ppo_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ppo/*.cpp)
add_library(mmrl_ppo STATIC ${ppo_srcs})
target_include_directories(mmrl_ppo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mmrl_ppo PUBLIC mmrl_core ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)

# ONNX export / import / native evaluation of an exported policy (libonnx, no libtorch).
file(GLOB onnx_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/onnx/*.cpp)
add_library(mmrl_onnx STATIC ${onnx_srcs})
target_include_directories(mmrl_onnx PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mmrl_onnx PUBLIC mmrl_core onnx onnx_proto nlohmann_json::nlohmann_json)

# Motion-quality evaluation (fixed episodes through shared/quality's meter).
file(GLOB quality_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quality/*.cpp)
add_library(mmrl_quality_eval STATIC ${quality_srcs})
target_include_directories(mmrl_quality_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mmrl_quality_eval PUBLIC mmrl_ppo)

# The CLI: each subsystem registers its subcommands from its own cmd_*.cpp.
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(mmrl ${cli_srcs})
target_link_libraries(mmrl PRIVATE mmrl_core mmrl_ppo mmrl_onnx mmrl_quality_eval CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(mmrl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})  # build/native/mmrl
