# Lab 01 (uv_mapping): the self-checks of its graded tests (grading/CMakeLists.txt).
#   ctest --test-dir build/<preset> -L uv_mapping
# The graded tests themselves (tests/01_uv_mapping/*.cpp and tests/hidden/01_uv_mapping/*.cpp)
# are compiled into lab_grader by grading/CMakeLists.txt.
set(uv_mapping_rubrics tests/01_uv_mapping/rubric.json)
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/hidden/01_uv_mapping/rubric.json)
  list(APPEND uv_mapping_rubrics tests/hidden/01_uv_mapping/rubric.json)
endif()

set(uv_mapping_rubric_args)
foreach(rubric IN LISTS uv_mapping_rubrics)
  list(APPEND uv_mapping_rubric_args --rubric ${PROJECT_SOURCE_DIR}/${rubric})
endforeach()

# The reference earns every point; the untouched stubs earn none.
texel_add_lab_selfchecks(LAB uv_mapping RUBRICS ${uv_mapping_rubrics})

# The graded tests render copies of the lab's scenes; the copies must match the files.
add_test(NAME uv_mapping.scene_copies_match
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_scene_copies.cmake)
set_tests_properties(uv_mapping.scene_copies_match PROPERTIES LABELS "uv_mapping;grading")
# Every scene of the lab loads and renders with `texel render` (small, with the reference).
if(TARGET texel)
  foreach(scene sphere_seam_poles interpolate_uv wrap_modes magnify_nearest magnify_bilinear nearest_vs_bilinear)
    add_test(NAME uv_mapping.scene_renders.${scene}
             COMMAND texel render labs/01_uv_mapping/scenes/${scene}.json --width 64 --height 48
                     -o ${CMAKE_CURRENT_BINARY_DIR}/scenes/${scene}.png
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(uv_mapping.scene_renders.${scene} PROPERTIES LABELS "uv_mapping;grading")
  endforeach()
endif()

# Each planted mistake (mistakes/<name>.cpp, a complete alternative student file) fails its
# step, and the failing test names it. (The folder holds near-complete solutions: a student
# release may leave it out.)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mistakes)
  # name                             step   the mistake the judge must name
  set(uv_mapping_planted_mistakes
      "sphere_v_flipped                 L01.1 v flipped"
      "sphere_atan                      L01.1 atan instead of atan2"
      "sphere_phi_not_shifted           L01.1 phi not shifted into"
      "sphere_pole_atan2                L01.1 phi not 0 at the poles"
      "sphere_nan_at_center             L01.1 NaN at the center"
      "interpolate_b1_with_uv2          L01.2 barycentric weights swapped"
      "interpolate_shifted_components   L01.2 barycentric components shifted"
      "wrap_repeat_percent              L01.3 repeat with % gives negative indices"
      "wrap_mirror_off_by_one           L01.3 mirrored repeat off by one"
      "wrap_border_reads_edge           L01.3 clamp to border reads the edge texel"
      "nearest_round                    L01.4 round instead of floor"
      "nearest_truncate                 L01.4 truncation toward zero"
      "bilinear_no_half_texel           L01.5 half-texel offset missing"
      "bilinear_truncate                L01.5 truncation toward zero"
      "bilinear_weights_swapped         L01.5 bilinear weights swapped")
  foreach(entry IN LISTS uv_mapping_planted_mistakes)
    string(REGEX MATCH "^([a-z0-9_]+) +(L01\\.[0-9]) (.+)$" matched "${entry}")
    texel_add_mistake_check(LAB uv_mapping NAME ${CMAKE_MATCH_1} SOURCE tests/01_uv_mapping/mistakes/${CMAKE_MATCH_1}.cpp
                            RUBRICS ${uv_mapping_rubrics} EXPECT_MISTAKE "${CMAKE_MATCH_3}" STEP ${CMAKE_MATCH_2})
  endforeach()
endif()

# Instructors' tree only (tests/hidden is not in the student release): correct solutions
# written differently from the reference earn every point, so the tolerances accept correct code.
set(uv_mapping_solutions ${PROJECT_SOURCE_DIR}/tests/hidden/01_uv_mapping/solutions)
if(EXISTS ${uv_mapping_solutions})
  foreach(solution direct_float lecture_forms)
    set(target lab_grader_uv_mapping_solution_${solution})
    add_executable(${target} $<TARGET_OBJECTS:texel_graded_tests> $<TARGET_OBJECTS:texel_graded_tests_objects>
                   ${uv_mapping_solutions}/${solution}.cpp)
    target_link_libraries(${target} PRIVATE texel_grading CLI11::CLI11)
    add_test(NAME uv_mapping.solution_scores_full.${solution}
             COMMAND ${target} ${uv_mapping_rubric_args} --as student --expect-score full
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(uv_mapping.solution_scores_full.${solution} PROPERTIES LABELS "uv_mapping;grading")
  endforeach()
endif()
