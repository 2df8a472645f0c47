# The grading harness's own tests: the protocol, the sandbox, judging, and whole gradings of
# fixture submissions (reference, stub, a planted mistake, hostile ones) with graded tests of
# its own (fixtures/uv_mapping_selftest.cpp, ids uv_mapping.selftest.*), which are compiled only
# into these programs.
#   ctest --test-dir build/<preset> -L grading_harness

find_package(GTest REQUIRED)
include(GoogleTest)

add_library(texel_selftest_graded_objects OBJECT fixtures/uv_mapping_selftest.cpp)
target_link_libraries(texel_selftest_graded_objects PUBLIC texel_base)
# A hidden self-test (fixtures/selftest_hidden_rubric.json), kept out of the visible runner as
# tests/hidden/ is.
add_library(texel_selftest_hidden_graded_objects OBJECT fixtures/uv_mapping_selftest_hidden.cpp)
target_link_libraries(texel_selftest_hidden_graded_objects PUBLIC texel_base)
target_compile_definitions(texel_selftest_hidden_graded_objects PRIVATE TEXEL_GRADED_TEST_HIDDEN=1)

# Unit tests, with every lab's bodies (like lab_grader).
add_executable(grading_unit_tests protocol_test.cpp judging_test.cpp sandbox_test.cpp judges_robustness_test.cpp
               submission_build_test.cpp report_text_test.cpp reports_test.cpp symbol_check_test.cpp
               $<TARGET_OBJECTS:texel_selftest_graded_objects> $<TARGET_OBJECTS:texel_selftest_hidden_graded_objects>
               $<TARGET_OBJECTS:texel_graded_tests_objects>)
target_link_libraries(grading_unit_tests PRIVATE texel_grading_tools texel_grading GTest::gtest_main)
texel_build_paths(grading_unit_tests TEXEL_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
gtest_discover_tests(grading_unit_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS "grading_harness" DISCOVERY_TIMEOUT 60)

if(NOT TARGET texel_judge)
  return()  # the student release: no judge to test
endif()

# A judge over the self-test graded tests, and its runner kit.
set(selftest_kit ${CMAKE_CURRENT_BINARY_DIR}/selftest-runner-kit.json)
texel_runner_kit(OUTPUT ${selftest_kit} VISIBLE texel_selftest_graded_objects
                 HIDDEN texel_selftest_graded_objects texel_selftest_hidden_graded_objects)
add_executable(texel_selftest_judge ${PROJECT_SOURCE_DIR}/grading/judge_main.cpp
               $<TARGET_OBJECTS:texel_selftest_hidden_graded_objects>)
texel_link_judge(texel_selftest_judge texel_selftest_graded_objects)
texel_build_paths(texel_selftest_judge TEXEL_SOURCE_DIR "${PROJECT_SOURCE_DIR}" TEXEL_RUNNER_KIT "${selftest_kit}")
add_dependencies(texel_selftest_judge texel_runner_kit texel_selftest_graded_objects texel_selftest_hidden_graded_objects)

# The judge's own process: traps instead of student bodies (a death test proves it).
add_executable(grading_judge_tests judge_process_test.cpp $<TARGET_OBJECTS:texel_selftest_graded_objects>)
texel_link_judge(grading_judge_tests texel_selftest_graded_objects)
target_link_libraries(grading_judge_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(grading_judge_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS "grading_harness" DISCOVERY_TIMEOUT 60)

# Whole gradings through the command line: texel_selftest_judge on the fixture submissions, the
# batch mode and its determinism, texel grade on the working tree, texel release.
add_executable(grading_end_to_end_tests end_to_end_test.cpp)
target_link_libraries(grading_end_to_end_tests PRIVATE texel_warnings nlohmann_json::nlohmann_json GTest::gtest_main)
texel_build_paths(grading_end_to_end_tests
  TEXEL_SOURCE_DIR "${PROJECT_SOURCE_DIR}"
  TEXEL_SELFTEST_JUDGE "$<TARGET_FILE:texel_selftest_judge>"
  TEXEL_JUDGE "$<TARGET_FILE:texel_judge>"
  TEXEL_BINARY "$<TARGET_FILE:texel>"
  TEXEL_SELFTEST_RUBRIC "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/selftest_rubric.json"
  TEXEL_SELFTEST_HIDDEN_RUBRIC "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/selftest_hidden_rubric.json"
  TEXEL_MAKE_SUBMISSIONS "${CMAKE_CURRENT_SOURCE_DIR}/make-submissions.sh"
  TEXEL_CMAKE_COMMAND "${CMAKE_COMMAND}")
add_dependencies(grading_end_to_end_tests texel_selftest_judge texel_judge texel)
gtest_discover_tests(grading_end_to_end_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     PROPERTIES LABELS "grading_harness;end_to_end" DISCOVERY_TIMEOUT 60)
# Two tests listen for the lock the hostile_hidden_peek fixture's hidden runner takes on
# /usr/bin/env, a file every sandbox shares with the host: run at once by ctest -j, the hidden
# runner of one would be heard by the visible runners of the other (seen once under load). They
# share a ctest resource lock, so they never overlap.
set(lock_script ${CMAKE_CURRENT_BINARY_DIR}/grading_end_to_end_tests_locks.cmake)
file(WRITE ${lock_script}
     "foreach(test IN LISTS grading_end_to_end_tests_TESTS)\n"
     "  if(test MATCHES \"^(GradeSubmission[.]VisibleTestsCannotSeeOrHearTheHiddenOnes|"
     "GradeBatch[.]NoSubmissionsHiddenTestsRunBesideAnothersVisibleOnes)$\")\n"
     "    set_tests_properties(\"\${test}\" PROPERTIES RESOURCE_LOCK hidden_peek_flock)\n"
     "  endif()\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${lock_script})

# The slow checks (a full build each; not in grading_harness): the student tree builds and passes
# every test with its README's test command (./scripts/test.sh, viewer and its Xvfb tests
# included), its viewer's reference pane is the reference and its stubs score 0
# (check-release.sh says how); Gradescope's setup.sh builds the autograder under a temporary
# root and run_autograder grades the reference (full points) and the stubs (0).
#   ctest --test-dir build/<preset> -L release_build_slow   (not matched by -L grading)
add_test(NAME grading.release_builds_and_stubs_score_zero
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-release.sh $<TARGET_FILE:texel> ${CMAKE_CURRENT_BINARY_DIR}/release-check)
add_test(NAME grading.gradescope_full_setup
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulate-gradescope-check.sh $<TARGET_FILE:texel> ${CMAKE_CURRENT_BINARY_DIR}/gradescope-check
                 ${CMAKE_CURRENT_SOURCE_DIR}/make-submissions.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(grading.release_builds_and_stubs_score_zero grading.gradescope_full_setup
                     PROPERTIES LABELS "release_build_slow" TIMEOUT 3600 RUN_SERIAL TRUE)
# Not under ASan: the released tree links this build's instrumented reference objects in a
# build without the sanitizers (tests/CMakeLists.txt, "no_asan").
set_tests_properties(grading.release_builds_and_stubs_score_zero PROPERTIES LABELS "release_build_slow;no_asan")

# A student grading with the visible rubric is not warned about the hidden tests; an instructor
# who forgets visible tests in a rubric still is (grading/rubric.hpp, unlisted_tests).
add_test(NAME grading.visible_rubric_does_not_warn_about_hidden_tests
         COMMAND lab_grader --rubric ${PROJECT_SOURCE_DIR}/tests/01_uv_mapping/rubric.json --step L01.1 --as reference)
set_tests_properties(grading.visible_rubric_does_not_warn_about_hidden_tests
                     PROPERTIES FAIL_REGULAR_EXPRESSION "in no rubric given" LABELS "grading")
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/hidden/01_uv_mapping/rubric.json)
  add_test(NAME grading.hidden_rubric_alone_warns_about_visible_tests
           COMMAND lab_grader --rubric ${PROJECT_SOURCE_DIR}/tests/hidden/01_uv_mapping/rubric.json --as reference)
  set_tests_properties(grading.hidden_rubric_alone_warns_about_visible_tests
                       PROPERTIES PASS_REGULAR_EXPRESSION "warning: test uv_mapping[.]sphere_uv[.]axes is in no rubric given"
                                  LABELS "grading")
endif()
