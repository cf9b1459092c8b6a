# One static library per core subsystem folder (shared/<name>/*.cpp), so a
# subsystem builds and tests on its own and data flows one way through DEPS.
function(mmrl_add_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(srcs)
    add_library(mmrl_${name} STATIC ${srcs})
    target_include_directories(mmrl_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(mmrl_${name} PUBLIC Eigen3::Eigen ${M_DEPS})
    target_compile_options(mmrl_${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  else()
    add_library(mmrl_${name} INTERFACE)
    target_include_directories(mmrl_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(mmrl_${name} INTERFACE Eigen3::Eigen ${M_DEPS})
  endif()
endfunction()

# tests/<name>/*_test.cpp -> one Catch2 executable per subsystem, discovered by ctest. A test whose
# name the discovery cannot pass back to Catch (a ';' splits a CMake list) would run nothing and pass:
# "No test cases matched" fails it instead.
function(mmrl_add_tests name)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(mmrl_${name}_tests ${srcs})
  target_link_libraries(mmrl_${name}_tests PRIVATE mmrl_catch_main ${T_DEPS})
  target_compile_definitions(mmrl_${name}_tests PRIVATE
    MMRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MMRL_MOCAP_DIR="${MMRL_MOCAP_DIR}")
  catch_discover_tests(mmrl_${name}_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES TIMEOUT 900 SKIP_REGULAR_EXPRESSION "MMRL_SKIPPED:" FAIL_REGULAR_EXPRESSION "No test cases matched"
               LABELS ${name})
endfunction()
