# The grading harness. Three kinds of programs run graded tests, linked from the same objects:
#   lab_grader, texel       student and reference bodies side by side (local feedback)
#   texel_judge             the reference bodies and traps instead of any student body: the
#                           process that decides a score never contains student code
#   a submission's runner   (one per lab, linked by `texel grade --submission` from the runner
#                           kit below) the submission's bodies of the lab graded, traps instead
#                           of that lab's reference, the other labs' reference and pristine stubs

# Everything here is harness (cmake/harness_optimization.cmake): the graded tests render and
# sample through framework/, which keeps the build type's flags.
texel_harness_optimization()

# ---- what every program that runs graded tests needs ------------------------------------------
add_library(texel_grading_runtime_objects OBJECT
  registry.cpp rubric.cpp run_local.cpp judging.cpp outputs_io.cpp runner.cpp report_text.cpp)
target_link_libraries(texel_grading_runtime_objects PUBLIC texel_base nlohmann_json::nlohmann_json)

# As before: the runtime with every lab's bodies (lab_grader, tests).
add_library(texel_grading STATIC $<TARGET_OBJECTS:texel_grading_runtime_objects>)
target_link_libraries(texel_grading PUBLIC texel_framework nlohmann_json::nlohmann_json)

# The judging side: sandbox, submission builds, reports, the grade command, releases. No lab code.
# OpenSSL (libssl-dev) for SHA-256: the build cache's keys (sha256.hpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(texel_grading_tools STATIC
  sandbox.cpp runner_kit.cpp submission_build.cpp grade_submission.cpp reports.cpp grade_cli.cpp release.cpp sha256.cpp symbol_check.cpp build_budget.cpp)
target_link_libraries(texel_grading_tools PUBLIC texel_base CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE OpenSSL::Crypto)

# ---- the graded tests -------------------------------------------------------------------------
# Every lab's graded tests, visible and (in the instructors' tree) hidden. They register
# themselves from static initializers, so they are linked as objects, never from an archive.
file(GLOB TEXEL_GRADED_TEST_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/tests/[0-9][0-9]_*/*.cpp
     ${PROJECT_SOURCE_DIR}/tests/hidden/[0-9][0-9]_*/*.cpp)
if(NOT TEXEL_GRADED_TEST_SOURCES)
  # No lab has graded tests yet: an empty object keeps every target below well-formed.
  set(empty_source ${CMAKE_CURRENT_BINARY_DIR}/no_graded_tests.cpp)
  file(WRITE ${empty_source} "// No graded tests in tests/NN_name/ yet.\n")
  set(TEXEL_GRADED_TEST_SOURCES ${empty_source})
endif()
add_library(texel_graded_tests_objects OBJECT ${TEXEL_GRADED_TEST_SOURCES})
target_link_libraries(texel_graded_tests_objects PUBLIC texel_base)
# The hidden tests register as hidden (graded_test.hpp): the judge runs them in the runner of
# hidden tests, after the visible ones.
file(GLOB TEXEL_HIDDEN_GRADED_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/hidden/[0-9][0-9]_*/*.cpp)
if(TEXEL_HIDDEN_GRADED_TEST_SOURCES)
  set_source_files_properties(${TEXEL_HIDDEN_GRADED_TEST_SOURCES} PROPERTIES COMPILE_DEFINITIONS TEXEL_GRADED_TEST_HIDDEN=1)
endif()

# lab_grader's main with the tests, compiled once and linked into lab_grader and each mistake grader.
add_library(texel_graded_tests OBJECT lab_grader_main.cpp)
target_link_libraries(texel_graded_tests PUBLIC texel_grading CLI11::CLI11)
add_executable(lab_grader $<TARGET_OBJECTS:texel_graded_tests> $<TARGET_OBJECTS:texel_graded_tests_objects>)
target_link_libraries(lab_grader PRIVATE texel_grading CLI11::CLI11)

# ---- self-checks of a lab's graded tests ---------------------------------------------------
# texel_add_lab_selfchecks(LAB uv_mapping RUBRICS tests/01_uv_mapping/rubric.json ...)
#   ctest: the reference bodies earn full points; the untouched stubs earn 0.
# Both are instructors' checks: the student release (no reference sources, no planted mistakes)
# registers neither.
function(texel_add_lab_selfchecks)
  if(NOT TEXEL_HAVE_REFERENCE_SOURCES)
    return()
  endif()
  cmake_parse_arguments(ARG "" "LAB" "RUBRICS" ${ARGN})
  set(rubric_args)
  foreach(rubric IN LISTS ARG_RUBRICS)
    list(APPEND rubric_args --rubric ${PROJECT_SOURCE_DIR}/${rubric})
  endforeach()
  add_test(NAME ${ARG_LAB}.reference_scores_full
           COMMAND lab_grader ${rubric_args} --as reference --expect-score full
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME ${ARG_LAB}.stubs_score_zero
           COMMAND lab_grader ${rubric_args} --as student --expect-score 0
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${ARG_LAB}.reference_scores_full ${ARG_LAB}.stubs_score_zero
                       PROPERTIES LABELS "${ARG_LAB};grading")
endfunction()

# texel_add_mistake_check(LAB uv_mapping NAME v_flipped SOURCE tests/01_uv_mapping/mistakes/v_flipped.cpp
#                         RUBRICS tests/01_uv_mapping/rubric.json EXPECT_MISTAKE "v flipped" STEP L01.1)
#   A planted mistake is a complete alternative to the lab's student file (it defines every
#   function of labs/NN/student/NAME.cpp). Linked into a grader of its own, it replaces the
#   stubs (a static library member is only pulled in for symbols nothing else defines).
#   ctest: the mistake fails its step, and the failing test names the mistake.
function(texel_add_mistake_check)
  cmake_parse_arguments(ARG "" "LAB;NAME;SOURCE;EXPECT_MISTAKE;STEP" "RUBRICS" ${ARGN})
  if(NOT TEXEL_HAVE_REFERENCE_SOURCES OR NOT EXISTS ${PROJECT_SOURCE_DIR}/${ARG_SOURCE})
    return()
  endif()
  set(target lab_grader_${ARG_LAB}_${ARG_NAME})
  add_executable(${target} $<TARGET_OBJECTS:texel_graded_tests> $<TARGET_OBJECTS:texel_graded_tests_objects>
                 ${PROJECT_SOURCE_DIR}/${ARG_SOURCE})
  target_link_libraries(${target} PRIVATE texel_grading CLI11::CLI11)
  set(rubric_args)
  foreach(rubric IN LISTS ARG_RUBRICS)
    list(APPEND rubric_args --rubric ${PROJECT_SOURCE_DIR}/${rubric})
  endforeach()
  add_test(NAME ${ARG_LAB}.mistake.${ARG_NAME}
           COMMAND ${target} ${rubric_args} --as student --step ${ARG_STEP} --expect-mistake "${ARG_EXPECT_MISTAKE}"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${ARG_LAB}.mistake.${ARG_NAME} PROPERTIES LABELS "${ARG_LAB};grading;mistakes")
endfunction()

if(NOT TEXEL_HAVE_REFERENCE_SOURCES)
  # The student release: no judge and no runner kit (they need the reference sources).
  return()
endif()

# ---- traps ------------------------------------------------------------------------------------
add_library(texel_trap_objects OBJECT traps/trap.cpp)
target_link_libraries(texel_trap_objects PUBLIC texel_base)
add_library(texel_student_trap_objects OBJECT traps/student_traps.cpp)
target_link_libraries(texel_student_trap_objects PUBLIC texel_base)
add_library(texel_reference_trap_fused_objects OBJECT traps/reference_traps_fused.cpp)
target_link_libraries(texel_reference_trap_fused_objects PUBLIC texel_base)
# Each lab's reference traps: one source, compiled once per lab over its list of steps.
foreach(lab IN LISTS TEXEL_LABS)
  add_library(texel_reference_trap_${lab}_objects OBJECT traps/reference_traps.cpp)
  target_link_libraries(texel_reference_trap_${lab}_objects PUBLIC texel_base)
  target_compile_definitions(texel_reference_trap_${lab}_objects PRIVATE TEXEL_TRAP_LAB_NAME=${lab}
                             TEXEL_TRAP_LAB_STEPS="labs/${TEXEL_LAB_DIR_${lab}}/${lab}_steps.def")
endforeach()

add_library(texel_runner_main_objects OBJECT runner_main.cpp)
target_link_libraries(texel_runner_main_objects PUBLIC texel_base)

# The system libraries every program of the framework links, after texel_base.
set(TEXEL_SYSTEM_LINK_LIBRARIES
    $<TARGET_LINKER_FILE:tinyobjloader::tinyobjloader> ${STB_LINK_LIBRARIES} ${OpenMP_CXX_LIBRARIES})
# Also for kits written from other folders (tests/grading's self-test kit), where this folder's
# variables are not seen.
set_property(GLOBAL PROPERTY TEXEL_SYSTEM_LINK_LIBRARIES "${TEXEL_SYSTEM_LINK_LIBRARIES}")

# ---- the judge --------------------------------------------------------------------------------
# texel_link_judge(TARGET TESTS_OBJECT_LIBRARY): makes TARGET a judge over those graded tests.
function(texel_link_judge target tests)
  set(objects $<TARGET_OBJECTS:${tests}> $<TARGET_OBJECTS:texel_grading_runtime_objects>
              $<TARGET_OBJECTS:texel_student_trap_objects> $<TARGET_OBJECTS:texel_trap_objects>
              $<TARGET_OBJECTS:texel_dispatch_objects>)
  foreach(library IN LISTS TEXEL_REFERENCE_OBJECT_LIBRARIES)
    list(APPEND objects $<TARGET_OBJECTS:${library}>)
  endforeach()
  target_sources(${target} PRIVATE ${objects})
  target_link_libraries(${target} PRIVATE texel_grading_tools texel_framework_core texel_base)
endfunction()

# ---- the runner kit ---------------------------------------------------------------------------
# texel_runner_kit(OUTPUT FILE VISIBLE OBJECT_LIBRARY... {HIDDEN OBJECT_LIBRARY... | PER_LAB_HIDDEN}):
# writes the kit (PER_LAB_HIDDEN: each lab's runner of hidden tests has the visible tests and
# texel_hidden_graded_tests_LAB_objects, that lab's hidden tests only)
# (grading/runner_kit.hpp). Each lab gets two runners: one with the VISIBLE graded tests only
# (the runner of the visible tests, whose output students see), and one with the HIDDEN ones
# too (run after the visible tests have finished, one at a time). "callable" lists what a
# submission's code may call directly: the dispatch tables and the framework; any symbol it
# uses that only the rest defines (graded tests and their models, the grading runtime, traps,
# the other labs' code) is refused before linking.
function(texel_runner_kit)
  cmake_parse_arguments(ARG "PER_LAB_HIDDEN" "OUTPUT" "VISIBLE;HIDDEN" ${ARGN})
  set(output ${ARG_OUTPUT})
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  separate_arguments(cxx_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${config}}")
  separate_arguments(link_flags UNIX_COMMAND "${CMAKE_EXE_LINKER_FLAGS} ${CMAKE_EXE_LINKER_FLAGS_${config}}")
  list(GET TEXEL_LABS 0 first_lab)
  set(probe texel_student_${first_lab}_objects)
  set(q "\"")
  set(sep "\",\"")
  set(compile_flags ${cxx_flags} ${CMAKE_CXX20_STANDARD_COMPILE_OPTION})
  list(JOIN compile_flags "${sep}" compile_flags_json)
  set(compile_json "${q}${compile_flags_json}${sep}$<JOIN:$<TARGET_PROPERTY:${probe},COMPILE_OPTIONS>,${sep}>${sep}-D$<JOIN:$<TARGET_PROPERTY:${probe},COMPILE_DEFINITIONS>,${sep}-D>${q}")
  list(JOIN link_flags "${sep}" link_flags_json)
  get_property(system_libraries GLOBAL PROPERTY TEXEL_SYSTEM_LINK_LIBRARIES)
  set(libraries $<TARGET_FILE:texel_framework_core> $<TARGET_FILE:texel_base> ${system_libraries})
  list(JOIN libraries "${sep}" libraries_json)
  set(callable_json "${q}$<JOIN:$<TARGET_OBJECTS:texel_dispatch_objects>,${sep}>${sep}$<TARGET_FILE:texel_framework_core>${sep}$<TARGET_FILE:texel_base>${q}")

  set(labs_json "")
  foreach(lab IN LISTS TEXEL_LABS)
    set(others "")
    list(FIND TEXEL_FUSED_REFERENCE_LABS ${lab} fused_index)
    if(fused_index GREATER -1)
      list(APPEND others texel_reference_trap_fused_objects)
    elseif(TARGET texel_reference_fused_objects)
      list(APPEND others texel_reference_fused_objects)
    endif()
    foreach(other IN LISTS TEXEL_LABS)
      if(NOT other STREQUAL lab)
        foreach(candidate texel_reference_${other}_objects texel_student_${other}_objects)
          if(TARGET ${candidate})
            list(APPEND others ${candidate})
          endif()
        endforeach()
      endif()
    endforeach()
    # The lab's own hidden tests only, where the tree has them per lab (no other lab's hidden
    # test is in its runner of hidden tests).
    set(ARG_HIDDEN_OF_LAB ${ARG_HIDDEN})
    if(ARG_PER_LAB_HIDDEN)
      set(ARG_HIDDEN_OF_LAB ${ARG_VISIBLE})
      if(TARGET texel_hidden_graded_tests_${lab}_objects)
        list(APPEND ARG_HIDDEN_OF_LAB texel_hidden_graded_tests_${lab}_objects)
      endif()
    endif()
    foreach(kind visible hidden_of_lab)
      string(TOUPPER ${kind} kind_upper)
      set(libs texel_runner_main_objects texel_grading_runtime_objects ${ARG_${kind_upper}} texel_trap_objects
               texel_reference_trap_${lab}_objects texel_dispatch_objects ${others})
      set(objects_json_${kind} "")
      foreach(library IN LISTS libs)
        string(APPEND objects_json_${kind} "${q}$<JOIN:$<TARGET_OBJECTS:${library}>,${sep}>${q},")
      endforeach()
    endforeach()
    if(labs_json)
      string(APPEND labs_json ",\n")
    endif()
    string(APPEND labs_json "    {\"name\": \"${lab}\", \"directory\": \"${TEXEL_LAB_DIR_${lab}}\",\n"
                            "     \"objects\": [${objects_json_visible}\"\"],\n"
                            "     \"hidden_objects\": [${objects_json_hidden_of_lab}\"\"],\n"
                            "     \"libraries\": [${q}${libraries_json}${q}],\n"
                            "     \"callable\": [${callable_json}]}")
  endforeach()

  file(GENERATE OUTPUT ${output} CONTENT "{
  \"source_dir\": \"${PROJECT_SOURCE_DIR}\",
  \"binary_dir\": \"${PROJECT_BINARY_DIR}\",
  \"compiler\": \"${CMAKE_CXX_COMPILER}\",
  \"compile_flags\": [${compile_json}],
  \"link_flags\": [${q}${link_flags_json}${q}],
  \"visible_folders\": [\"framework\", \"labs\"],
  \"labs\": [
${labs_json}
  ]
}
")
endfunction()

# The visible graded tests alone, for the runner of the visible tests (no hidden test's code,
# inputs or expected values in the process whose output students see).
file(GLOB TEXEL_VISIBLE_GRADED_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/[0-9][0-9]_*/*.cpp)
if(TEXEL_VISIBLE_GRADED_TEST_SOURCES STREQUAL TEXEL_GRADED_TEST_SOURCES)
  set(TEXEL_VISIBLE_GRADED_TESTS_LIBRARY texel_graded_tests_objects)
else()
  if(NOT TEXEL_VISIBLE_GRADED_TEST_SOURCES)
    set(TEXEL_VISIBLE_GRADED_TEST_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/no_visible_graded_tests.cpp)
    file(WRITE ${TEXEL_VISIBLE_GRADED_TEST_SOURCES} "// No visible graded tests.\n")
  endif()
  add_library(texel_visible_graded_tests_objects OBJECT ${TEXEL_VISIBLE_GRADED_TEST_SOURCES})
  target_link_libraries(texel_visible_graded_tests_objects PUBLIC texel_base)
  set(TEXEL_VISIBLE_GRADED_TESTS_LIBRARY texel_visible_graded_tests_objects)
endif()

# Each lab's hidden tests alone, for that lab's runner of hidden tests.
set(hidden_test_libraries "")
foreach(lab IN LISTS TEXEL_LABS)
  file(GLOB lab_hidden_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/hidden/${TEXEL_LAB_DIR_${lab}}/*.cpp)
  if(lab_hidden_sources)
    add_library(texel_hidden_graded_tests_${lab}_objects OBJECT ${lab_hidden_sources})
    target_link_libraries(texel_hidden_graded_tests_${lab}_objects PUBLIC texel_base)
    list(APPEND hidden_test_libraries texel_hidden_graded_tests_${lab}_objects)
  endif()
endforeach()

set(TEXEL_RUNNER_KIT_FILE ${CMAKE_CURRENT_BINARY_DIR}/runner-kit.json)
texel_runner_kit(OUTPUT ${TEXEL_RUNNER_KIT_FILE} VISIBLE ${TEXEL_VISIBLE_GRADED_TESTS_LIBRARY} PER_LAB_HIDDEN)

# Everything the kit names, built by default (and by `--target texel_runner_kit` on Gradescope).
set(kit_dependencies texel_runner_main_objects texel_grading_runtime_objects texel_graded_tests_objects
    ${TEXEL_VISIBLE_GRADED_TESTS_LIBRARY} ${hidden_test_libraries}
    texel_trap_objects texel_reference_trap_fused_objects texel_dispatch_objects texel_framework_core texel_base
    ${TEXEL_REFERENCE_OBJECT_LIBRARIES} ${TEXEL_STUDENT_OBJECT_LIBRARIES})
foreach(lab IN LISTS TEXEL_LABS)
  list(APPEND kit_dependencies texel_reference_trap_${lab}_objects)
endforeach()
add_custom_target(texel_runner_kit ALL)
add_dependencies(texel_runner_kit ${kit_dependencies})

add_executable(texel_judge judge_main.cpp)
texel_link_judge(texel_judge texel_graded_tests_objects)
texel_build_paths(texel_judge TEXEL_SOURCE_DIR "${PROJECT_SOURCE_DIR}" TEXEL_RUNNER_KIT "${TEXEL_RUNNER_KIT_FILE}")
add_dependencies(texel_judge texel_runner_kit)
