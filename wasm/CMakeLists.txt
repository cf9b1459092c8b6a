# The core as one ES module for the page and the node tests: build/wasm/mmrl.mjs + mmrl.wasm.
# Only configured under Emscripten (the top-level CMakeLists adds this folder instead of native/).

# C++ exceptions must be catchable everywhere (the bindings turn them into JS Errors),
# so the core libraries get -fexceptions too, not only the bindings.
# MMRL_WASM_SIMD (e.g. -msimd128) lets clang vectorize the search loops with wasm SIMD.
set(MMRL_WASM_SIMD "-msimd128" CACHE STRING "wasm SIMD flags for the core")
foreach(lib mmrl_io mmrl_anim mmrl_bvh mmrl_synth mmrl_db mmrl_search mmrl_matcher mmrl_env mmrl_quality mmrl_pose mmrl_crowd)
  if(TARGET ${lib})
    get_target_property(_type ${lib} TYPE)
    if(_type STREQUAL "STATIC_LIBRARY")
      target_compile_options(${lib} PRIVATE -fexceptions ${MMRL_WASM_SIMD})
    endif()
  endif()
endforeach()

file(GLOB wasm_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mmrl_wasm ${wasm_srcs})
set_target_properties(mmrl_wasm PROPERTIES OUTPUT_NAME mmrl SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(mmrl_wasm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mmrl_wasm PRIVATE mmrl_core)
target_compile_options(mmrl_wasm PRIVATE -fexceptions -Wall -Wextra)
target_link_options(mmrl_wasm PRIVATE
  --bind -fexceptions -O3
  -sALLOW_MEMORY_GROWTH=1
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createMmrl
  -sENVIRONMENT=web,worker,node)
