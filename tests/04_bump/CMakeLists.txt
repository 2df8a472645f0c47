# Lab 04 (bump): the self-checks of its graded tests (grading/CMakeLists.txt).
#   ctest --test-dir build/<preset> -L bump
# The graded tests themselves (tests/04_bump/*.cpp and tests/hidden/04_bump/*.cpp) are compiled
# into lab_grader by grading/CMakeLists.txt.
set(bump_rubrics tests/04_bump/rubric.json)
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/hidden/04_bump/rubric.json)
  list(APPEND bump_rubrics tests/hidden/04_bump/rubric.json)
endif()

set(bump_rubric_args)
foreach(rubric IN LISTS bump_rubrics)
  list(APPEND bump_rubric_args --rubric ${PROJECT_SOURCE_DIR}/${rubric})
endforeach()

# The reference earns every point; the untouched stubs earn none.
texel_add_lab_selfchecks(LAB bump RUBRICS ${bump_rubrics})

# Every scene of the lab loads and renders with `texel render` (small, with the reference).
if(TARGET texel)
  foreach(scene height_noise grazing_plane normal_map_mirrored normal_map_checker normal_map_sphere displace_grid)
    add_test(NAME bump.scene_renders.${scene}
             COMMAND texel render labs/04_bump/scenes/${scene}.json --width 64 --height 48
                     -o ${CMAKE_CURRENT_BINARY_DIR}/scenes/${scene}.png
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(bump.scene_renders.${scene} PROPERTIES LABELS "bump;grading")
  endforeach()
  # The hook site: the Blinn-Phong shader decodes normal maps with the selected L04.4. With the
  # stub (--lab L04.4=student) the normal-mapped quad shows the placeholder checker, so the image
  # differs from the reference's; the reference's image itself is pinned by
  # cli.render_hashes_unchanged (the same bits as the shader's code before the lab existed).
  set(hook_dir ${CMAKE_CURRENT_BINARY_DIR}/hook)
  add_test(NAME bump.hook_site_calls_decode_normal_map
           COMMAND sh -c "mkdir -p '${hook_dir}' && \"$0\" render labs/04_bump/scenes/normal_map_checker.json --width 64 --height 48 -o '${hook_dir}/reference.png' && \"$0\" render labs/04_bump/scenes/normal_map_checker.json --width 64 --height 48 --lab L04.4=student -o '${hook_dir}/stub.png' && ! cmp -s '${hook_dir}/reference.png' '${hook_dir}/stub.png'"
                   $<TARGET_FILE:texel>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bump.hook_site_calls_decode_normal_map PROPERTIES LABELS "bump;grading")
endif()

# Each planted mistake (mistakes/<name>.cpp, a complete alternative student file) fails its
# step, and the failing test names it. (The folder holds near-complete solutions: a student
# release leaves it out.)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mistakes)
  # name                          step   the mistake the judge must name
  set(bump_planted_mistakes
      "gradient_u_plus_one_over_w   L04.1 (u + 1) / W used for u + 1/W"
      "gradient_sign_reversed       L04.1 the difference's sign reversed"
      "gradient_central_not_halved  L04.1 central difference not divided by 2 du"
      "bump_k_ignored               L04.2 k ignored"
      "bump_not_flipped             L04.2 not flipped to the geometric normal's side"
      "bump_not_normalized          L04.2 bumped normal not normalized"
      "tangent_handedness_ignored   L04.3 handedness ignored on a mirrored chart"
      "tangent_nan_degenerate       L04.3 NaN for degenerate uv"
      "decode_no_remap              L04.4 without the [0, 1] -> [-1, 1] remap"
      "decode_srgb                  L04.4 normal map read as sRGB"
      "decode_handedness_ignored    L04.4 handedness ignored"
      "decode_no_gram_schmidt       L04.4 no Gram-Schmidt"
      "decode_directx_as_opengl     L04.4 DirectX green used as OpenGL"
      "displace_not_normalized      L04.5 normal not normalized before displacing"
      "displace_midlevel_ignored    L04.5 midlevel ignored")
  foreach(entry IN LISTS bump_planted_mistakes)
    string(REGEX MATCH "^([a-z0-9_]+) +(L04\\.[0-9]) (.+)$" matched "${entry}")
    texel_add_mistake_check(LAB bump NAME ${CMAKE_MATCH_1} SOURCE tests/04_bump/mistakes/${CMAKE_MATCH_1}.cpp
                            RUBRICS ${bump_rubrics} EXPECT_MISTAKE "${CMAKE_MATCH_3}" STEP ${CMAKE_MATCH_2})
  endforeach()
endif()

# Instructors' tree only (tests/hidden is not in the student release): a correct solution written
# differently from the reference earns every point, so the tolerances accept correct code.
set(bump_solutions ${PROJECT_SOURCE_DIR}/tests/hidden/04_bump/solutions)
if(EXISTS ${bump_solutions})
  foreach(solution direct_float)
    set(target lab_grader_bump_solution_${solution})
    add_executable(${target} $<TARGET_OBJECTS:texel_graded_tests> $<TARGET_OBJECTS:texel_graded_tests_objects>
                   ${bump_solutions}/${solution}.cpp)
    target_link_libraries(${target} PRIVATE texel_grading CLI11::CLI11)
    add_test(NAME bump.solution_scores_full.${solution}
             COMMAND ${target} ${bump_rubric_args} --as student --expect-score full
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(bump.solution_scores_full.${solution} PROPERTIES LABELS "bump;grading")
  endforeach()
endif()
