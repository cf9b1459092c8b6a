# libFuzzer targets with ASan + UBSan (clang only): scripts/build-fuzz.sh configures build/fuzz with
# MMRL_FUZZ=ON and the sanitizer flags for every library, then scripts/fuzz.sh runs them on the
# committed seed corpora in corpus/<target>/.
find_package(Protobuf REQUIRED)  # ONNX's targets name protobuf::libprotobuf
find_package(ONNX REQUIRED)
find_package(nlohmann_json REQUIRED)

# The pieces of native/ the fuzzers reach, without libtorch.
add_library(mmrl_fuzz_onnx STATIC
  ${PROJECT_SOURCE_DIR}/native/onnx/onnx_policy.cpp
  ${PROJECT_SOURCE_DIR}/native/onnx/onnx_export.cpp
  ${PROJECT_SOURCE_DIR}/native/onnx/graph_ops.cpp
  ${PROJECT_SOURCE_DIR}/native/onnx/weights_checksum.cpp)
target_include_directories(mmrl_fuzz_onnx PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mmrl_fuzz_onnx PUBLIC mmrl_core onnx onnx_proto)
add_library(mmrl_fuzz_config STATIC ${PROJECT_SOURCE_DIR}/native/ppo/ppo_config.cpp)
target_include_directories(mmrl_fuzz_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mmrl_fuzz_config PUBLIC mmrl_core nlohmann_json::nlohmann_json)  # the scene keys are checked by the core

function(mmrl_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

mmrl_fuzzer(fuzz_bvh mmrl_core)
mmrl_fuzzer(fuzz_database mmrl_core)
mmrl_fuzzer(fuzz_config mmrl_fuzz_config)
mmrl_fuzzer(fuzz_role_map mmrl_core)
mmrl_fuzzer(fuzz_onnx mmrl_fuzz_onnx)

add_executable(mmrl_fuzz_seeds make_seeds.cpp)
target_include_directories(mmrl_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(mmrl_fuzz_seeds PRIVATE mmrl_fuzz_onnx)
