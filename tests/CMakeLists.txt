find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per folder of tests/framework (texture, scene, pipeline, render, ...),
# one ctest entry per test, labelled "framework" and the folder's name.
file(GLOB TEXEL_TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/framework
     ${CMAKE_CURRENT_SOURCE_DIR}/framework/*)
foreach(area IN LISTS TEXEL_TEST_AREAS)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/framework/${area})
    continue()
  endif()
  file(GLOB area_sources CONFIGURE_DEPENDS framework/${area}/*.cpp)
  if(NOT area_sources)
    continue()
  endif()
  add_executable(${area}_tests ${area_sources})
  target_link_libraries(${area}_tests PRIVATE texel_framework GTest::gtest_main GTest::gmock)
  target_compile_definitions(${area}_tests PRIVATE TEXEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${area}_tests
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests re-splits PROPERTIES values, so LABELS "framework;${area}" would keep
  # only "framework" (and no escaping survives it). Instead, a script that ctest includes after
  # the discovered tests labels every test in their list (${area}_tests_TESTS).
  set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/${area}_tests_labels.cmake)
  file(WRITE ${labels_script}
       "if(${area}_tests_TESTS)\n"
       "  set_tests_properties(\${${area}_tests_TESTS} PROPERTIES LABELS \"framework;${area}\")\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
endforeach()

# End-to-end tests of the command line (bad input, stats, the demo).
add_subdirectory(cli)

# Each lab's graded-test self-checks (tests/NN_name/CMakeLists.txt; see grading/CMakeLists.txt).
file(GLOB TEXEL_LAB_TEST_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*/CMakeLists.txt)
foreach(list_file IN LISTS TEXEL_LAB_TEST_LISTS)
  get_filename_component(lab_dir ${list_file} DIRECTORY)
  add_subdirectory(${lab_dir})
endforeach()

# End-to-end tests of `texel bench` (label bench).
if(TARGET texel)
  add_subdirectory(bench)
endif()

# The numerical stress tests of DESIGN.md's pitfalls and seeded random scenes (label stress).
add_subdirectory(stress)

# The OpenGL cross-check (skips itself where no EGL/OpenGL can be had).
if(TARGET texel_gl)
  add_subdirectory(glcheck)
endif()

# The viewer's unit tests and its end-to-end tests under Xvfb.
if(TARGET texel-view)
  add_subdirectory(viewer)
endif()

# The grader's own tests (the top-level CMakeLists.txt adds them only if this file did not).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grading/CMakeLists.txt)
  add_subdirectory(grading)
endif()

# ---- tests that cannot run under AddressSanitizer: label "no_asan" ----------------------------
# The asan test preset excludes this label (CMakePresets.json). Every test listed here starts a
# program of this build (a judge or a runner, ASan-instrumented like everything else in that
# build) inside the grading sandbox, which sets an address-space limit (RLIMIT_AS, 2 GiB by
# default, grading/sandbox.hpp). ASan maps about 20 TB of shadow memory at start-up, so such a
# child dies before main() under any such limit: the test would only measure the sanitizer.
# The same tests run in the release and debug presets. Regular expressions over the gtest
# names of each program's discovered tests, with the labels the program gives its tests:
#   texel_label_no_asan(<dir> <test program> "<its labels>" <regex>...)
function(texel_label_no_asan directory program labels)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${program}_no_asan.cmake)
  set(text "foreach(test IN LISTS ${program}_TESTS)\n")
  foreach(pattern IN LISTS ARGN)
    string(APPEND text "  if(test MATCHES \"${pattern}\")\n"
                       "    set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${labels};no_asan\")\n"
                       "  endif()\n")
  endforeach()
  string(APPEND text "endforeach()\n")
  file(WRITE ${script} "${text}")
  set_property(DIRECTORY ${directory} APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

# grading_end_to_end_tests: GradeSubmission.*, GradeBatch.*, GradeReport.* and
# GradeWorkingTree.* grade through the judge, which runs each submission's runner in the
# sandbox under the --memory address-space limit (1 GiB, grading/grade_cli.hpp); under ASan
# the runner cannot even start, and AHugeAllocationCostsThatTestOnly tests that very limit.
# The other suites of the program (Release.*) run no sandboxed child and stay in.
if(TARGET grading_end_to_end_tests)
  texel_label_no_asan(${CMAKE_CURRENT_SOURCE_DIR}/grading grading_end_to_end_tests "grading_harness;end_to_end"
                      "^GradeSubmission[.]" "^GradeBatch[.]" "^GradeReport[.]" "^GradeWorkingTree[.]")
endif()

# ---- fuzzing (preset "fuzz": clang, libFuzzer; scripts/fuzz.sh) --------------------------------
option(TEXEL_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(TEXEL_BUILD_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_BINARY_DIR}/fuzz)
endif()
