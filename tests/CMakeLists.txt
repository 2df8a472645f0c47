find_package(GTest REQUIRED)
include(GoogleTest)

# Every test program here and below is harness (cmake/harness_optimization.cmake).
texel_harness_optimization()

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
  set(area_paths TEXEL_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
  if(area STREQUAL "labs")  # the registry test asks ctest about this tree's labels
    list(APPEND area_paths TEXEL_BINARY_DIR "${PROJECT_BINARY_DIR}" TEXEL_CTEST_COMMAND "${CMAKE_CTEST_COMMAND}")
    target_link_libraries(${area}_tests PRIVATE nlohmann_json::nlohmann_json)  # it reads the rubrics
  endif()
  texel_build_paths(${area}_tests ${area_paths})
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

# The numerical stress tests, one per known pitfall, and seeded random scenes (label stress;
# docs/testing.md, "The stress suite").
add_subdirectory(stress)

# The slide decks as HTML, opened in headless Chromium (label slides).
add_subdirectory(slides)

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
# The asan test preset excludes this label (CMakePresets.json). Every test listed here but the
# last (the release check, which has a reason of its own) starts a program of this build (a
# judge or a runner, ASan-instrumented like everything else in that
# build) inside the grading sandbox, which sets an address-space limit (RLIMIT_AS, 2 GiB by
# default, grading/sandbox.hpp). ASan maps about 20 TB of shadow memory at start-up, so such a
# child dies before main() under any such limit: the test would only measure the sanitizer.
# The same tests run in the release and debug presets. Regular expressions over the gtest
# names of each program's discovered tests, with the labels the program gives its tests:
#   texel_label_no_asan(<dir> <test program> "<its labels>" <regex>...)
# cli.render_hashes_unchanged (tests/cli/CMakeLists.txt) has the label too, for a reason of its
# own: its pinned hashes are of the release build's images, so it runs once, in the release stage.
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
# the runner cannot even start ("ReserveShadowMemoryRange failed ... Perhaps you're using
# ulimit -v", so every graded test scores 0), and AHugeAllocationCostsThatTestOnly tests that
# very limit. Release.TheAutograderFollowsGradescopesLayout ends the same way: its
# run_autograder grades a submission with this build's self-test judge. The other Release.*
# tests run no sandboxed child and stay in.
if(TARGET grading_end_to_end_tests)
  texel_label_no_asan(${CMAKE_CURRENT_SOURCE_DIR}/grading grading_end_to_end_tests "grading_harness;end_to_end"
                      "^GradeSubmission[.]" "^GradeBatch[.]" "^GradeReport[.]" "^GradeWorkingTree[.]"
                      "^Release[.]TheAutograderFollowsGradescopesLayout$")
endif()

# grading.release_builds_and_stubs_score_zero (label release_build_slow; tests/grading/CMakeLists.txt
# gives it no_asan, since properties of a test that is not discovered can only be set where it
# is added): `texel release` ships lib/libtexel_reference.a, an archive of this build's
# reference objects, and the released tree links it in a release build without the sanitizers.
# Objects of an ASan build call the ASan runtime, so that link fails (undefined __asan_init,
# __asan_register_globals, ...): the test can only pass where the instructors' build is not
# instrumented. The other release_build_slow test, grading.gradescope_full_setup, builds the
# autograder from sources and stays in.

# ---- programs that load Mesa's OpenGL: no leak check ---------------------------------------------
# Under ASan, the processes of these tests that draw with Mesa's llvmpipe (through EGL, or
# under Xvfb) end with LeakSanitizer reporting 112 bytes in two 56-byte blocks that point only
# at each other (a cycle, so both are "indirect"), allocated with calloc by the driver's code,
# through which ASan's frame-pointer unwinder cannot walk: the stack ends in garbage (a "frame"
# in a read-only page of libubsan), so no suppression can name the driver. (glcheck tests that
# make a context and only clear it report nothing.) The tests below keep ASan and UBSan (which
# still abort on the first error) and turn only the leak check off, with LSAN_OPTIONS, which
# LeakSanitizer reads after ASAN_OPTIONS; in a build without the sanitizers the variable does
# nothing. Leaks of the framework itself are still checked by every other test, which runs the
# same code without OpenGL.
#   texel_test_without_leak_check(<dir> <test program>)   (for a program's discovered tests;
# tests/bench/CMakeLists.txt sets the same for bench_e2e, a test that is not discovered)
function(texel_test_without_leak_check directory program)
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${program}_no_leak_check.cmake)
  file(WRITE ${script}
       "if(${program}_TESTS)\n"
       "  set_tests_properties(\${${program}_TESTS} PROPERTIES ENVIRONMENT \"LSAN_OPTIONS=detect_leaks=0\")\n"
       "endif()\n")
  set_property(DIRECTORY ${directory} APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
# glcheck_tests: every test that draws a textured triangle (the others create and clear a
# context only, and leak nothing, but one rule for the program is simpler to keep right).
if(TARGET glcheck_tests)
  texel_test_without_leak_check(${CMAKE_CURRENT_SOURCE_DIR}/glcheck glcheck_tests)
endif()
# viewer_e2e_tests: texel-view draws its panes with OpenGL under Xvfb.
if(TARGET viewer_e2e_tests)
  texel_test_without_leak_check(${CMAKE_CURRENT_SOURCE_DIR}/viewer viewer_e2e_tests)
endif()

# ---- fuzzing (preset "fuzz": clang, libFuzzer; scripts/fuzz.sh) --------------------------------
option(TEXEL_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(TEXEL_BUILD_FUZZ)
  add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_BINARY_DIR}/fuzz)
endif()
