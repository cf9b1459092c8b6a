find_package(Catch2 2 REQUIRED)
include(Catch)

# Real mocap lives beside the project (never in it); tests that need it skip cleanly
# only when the folder is absent, and say so.
get_filename_component(_mocap_default "${PROJECT_SOURCE_DIR}/../shared/mocap" ABSOLUTE)
set(MMRL_MOCAP_DIR "${_mocap_default}" CACHE PATH "Folder with cmu16/ and cmu-mb/ real mocap")

add_library(mmrl_catch_main STATIC catch_main.cpp)
target_link_libraries(mmrl_catch_main PUBLIC Catch2::Catch2)
target_include_directories(mmrl_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mmrl_add_tests(anim DEPS mmrl_anim)
mmrl_add_tests(bvh DEPS mmrl_bvh)
mmrl_add_tests(synth DEPS mmrl_synth)
mmrl_add_tests(db DEPS mmrl_db mmrl_synth)
mmrl_add_tests(search DEPS mmrl_search mmrl_synth)
mmrl_add_tests(matcher DEPS mmrl_matcher mmrl_synth)
mmrl_add_tests(env DEPS mmrl_env mmrl_synth)
mmrl_add_tests(pose DEPS mmrl_pose mmrl_env mmrl_synth)
mmrl_add_tests(crowd DEPS mmrl_crowd mmrl_synth)
mmrl_add_tests(realdata DEPS mmrl_db mmrl_synth)
mmrl_add_tests(import DEPS mmrl_db mmrl_synth)
if(MMRL_BUILD_NATIVE)
  # Imported targets from native/ are directory-scoped: find them here too for the ppo tests.
  find_package(Torch REQUIRED)
  find_package(ONNX REQUIRED)
  mmrl_add_tests(ppo DEPS mmrl_ppo mmrl_eval mmrl_onnx mmrl_core)
  mmrl_add_tests(eval DEPS mmrl_eval mmrl_ppo mmrl_core)
endif()

# Public BVH files from Debian packages (scripts/setup.sh installs assimp-testmodels); skipped without them.
add_executable(mmrl_debian_bvh_check external/debian_bvh_check.cpp)
target_link_libraries(mmrl_debian_bvh_check PRIVATE mmrl_db mmrl_synth)
add_test(NAME debian_bvh_files COMMAND mmrl_debian_bvh_check)
set_tests_properties(debian_bvh_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
