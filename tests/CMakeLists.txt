find_package(Catch2 2 REQUIRED)
include(Catch)

# Real mocap lives beside the project (never in it); tests that need it skip cleanly
# only when the folder is absent, and say so.
get_filename_component(_mocap_default "${PROJECT_SOURCE_DIR}/../shared/mocap" ABSOLUTE)
set(MMRL_MOCAP_DIR "${_mocap_default}" CACHE PATH "Folder with cmu16/ and cmu-mb/ real mocap")

add_library(mmrl_catch_main STATIC catch_main.cpp)
target_link_libraries(mmrl_catch_main PUBLIC Catch2::Catch2)
target_include_directories(mmrl_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mmrl_add_tests(io DEPS mmrl_io)
mmrl_add_tests(anim DEPS mmrl_anim)
mmrl_add_tests(bvh DEPS mmrl_bvh)
mmrl_add_tests(synth DEPS mmrl_synth)
mmrl_add_tests(db DEPS mmrl_db mmrl_synth)
mmrl_add_tests(search DEPS mmrl_search mmrl_synth)
mmrl_add_tests(matcher DEPS mmrl_matcher mmrl_synth)
mmrl_add_tests(env DEPS mmrl_env mmrl_synth)
mmrl_add_tests(quality DEPS mmrl_quality)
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
  # Training over ranks on 127.0.0.1; the fault tests run ranks as processes of mmrl_toy_rank.
  mmrl_add_tests(dist DEPS mmrl_ppo mmrl_core)
  add_executable(mmrl_toy_rank dist/toy_rank_main.cpp)
  target_link_libraries(mmrl_toy_rank PRIVATE mmrl_ppo)
  target_include_directories(mmrl_toy_rank PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(mmrl_dist_tests mmrl_toy_rank)
  target_compile_definitions(mmrl_dist_tests PRIVATE MMRL_TOY_RANK="$<TARGET_FILE:mmrl_toy_rank>")
  add_test(NAME "mmrl train --nproc 2: same run twice, resume, a killed rank named; bench train --data-parallel"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dist/train_cli_ranks.sh $<TARGET_FILE:mmrl> ${CMAKE_CURRENT_BINARY_DIR}/train_cli_ranks)
  set_tests_properties("mmrl train --nproc 2: same run twice, resume, a killed rank named; bench train --data-parallel" PROPERTIES TIMEOUT 300)
  add_test(NAME "bench train --seeds and experiment ablation over 2 ranks give one process's runs"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dist/spread_runs_cli.sh $<TARGET_FILE:mmrl> ${CMAKE_CURRENT_BINARY_DIR}/spread_runs_cli)
  set_tests_properties("bench train --seeds and experiment ablation over 2 ranks give one process's runs" PROPERTIES TIMEOUT 300)
  # The CLI as a user runs it: bad options and paths, kill -9 at every file write.
  mmrl_add_tests(cli DEPS mmrl_onnx mmrl_core)
  target_compile_definitions(mmrl_cli_tests PRIVATE MMRL_CLI="$<TARGET_FILE:mmrl>")
  add_dependencies(mmrl_cli_tests mmrl)
endif()

# Public BVH files from Debian packages (scripts/setup.sh installs assimp-testmodels); skipped without them.
add_executable(mmrl_debian_bvh_check external/debian_bvh_check.cpp)
target_link_libraries(mmrl_debian_bvh_check PRIVATE mmrl_db mmrl_synth)
add_test(NAME debian_bvh_files COMMAND mmrl_debian_bvh_check)
set_tests_properties(debian_bvh_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
