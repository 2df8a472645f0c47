# Lab 03 (MIP mapping): the figure tools and the figures of slides/03_mipmap.md, rendered by
# the reference into ${CMAKE_BINARY_DIR}/slides/ (`cmake --build --preset release --target slides`).
#
#   mipmap_lod_figure      lambda / level / probe count of a scene as false color, with a legend
#   mipmap_pyramid_figure  the pyramid of a scene's texture, level by level
# Both take --lab mipmap=student, so students use them to look at steps L03.1 to L03.3 before
# the renderer can show them (see labs/03_mipmap/README.md).
add_executable(mipmap_lod_figure ${CMAKE_CURRENT_SOURCE_DIR}/tools/lod_figure.cpp)
add_executable(mipmap_pyramid_figure ${CMAKE_CURRENT_SOURCE_DIR}/tools/pyramid_figure.cpp)
foreach(tool mipmap_lod_figure mipmap_pyramid_figure)
  target_link_libraries(${tool} PRIVATE texel_framework CLI11::CLI11)
endforeach()

set(mipmap_scenes ${PROJECT_SOURCE_DIR}/labs/03_mipmap/scenes)
set(mipmap_figures_dir ${CMAKE_BINARY_DIR}/slides)
set(mipmap_figures)

# mipmap_figure(OUTPUT name.png SCENE scene.json TOOL target [ARGS args...]): one figure,
# `target args... scene -o name.png`, rebuilt when the scene or the tool changes.
function(mipmap_figure)
  cmake_parse_arguments(ARG "" "OUTPUT;SCENE;TOOL" "ARGS" ${ARGN})
  set(output ${mipmap_figures_dir}/${ARG_OUTPUT})
  add_custom_command(OUTPUT ${output}
                     COMMAND $<TARGET_FILE:${ARG_TOOL}> ${ARG_ARGS} ${mipmap_scenes}/${ARG_SCENE} -o ${output}
                     DEPENDS ${mipmap_scenes}/${ARG_SCENE} ${ARG_TOOL}
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     COMMENT "slides: ${ARG_OUTPUT}"
                     VERBATIM)
  set(mipmap_figures ${mipmap_figures} ${output} PARENT_SCOPE)
endfunction()

# The knobs on the grazing ground plane: none, nearest-level, trilinear, 4x and 16x anisotropic.
foreach(variant none nearest trilinear aniso4 aniso16)
  mipmap_figure(OUTPUT 03_mipmap_ground_${variant}.png SCENE ground_${variant}.json TOOL texel ARGS render)
endforeach()
# The scenes of the steps, in color.
mipmap_figure(OUTPUT 03_mipmap_pyramid_levels.png SCENE pyramid_levels.json TOOL texel ARGS render)
mipmap_figure(OUTPUT 03_mipmap_oblique_quad.png SCENE oblique_quad.json TOOL texel ARGS render)
# The pyramid of a 90 x 60 texture, enlarged and at true size.
mipmap_figure(OUTPUT 03_mipmap_pyramid_same_size.png SCENE pyramid_levels.json
              TOOL mipmap_pyramid_figure ARGS --layout same --size 120)
mipmap_figure(OUTPUT 03_mipmap_pyramid_true_size.png SCENE pyramid_levels.json
              TOOL mipmap_pyramid_figure ARGS --layout true --size 180)
# lambda as false color: the oblique quad, the bias and clamps, the ground plane; the levels
# the ground plane reads (nearest and trilinear) and its anisotropic probe counts.
mipmap_figure(OUTPUT 03_mipmap_lambda_oblique_quad.png SCENE oblique_quad.json TOOL mipmap_lod_figure)
mipmap_figure(OUTPUT 03_mipmap_lambda_bias_clamps.png SCENE lod_bias_clamps.json TOOL mipmap_lod_figure)
mipmap_figure(OUTPUT 03_mipmap_lambda_ground.png SCENE ground_trilinear.json TOOL mipmap_lod_figure)
mipmap_figure(OUTPUT 03_mipmap_level_ground_nearest.png SCENE ground_nearest.json
              TOOL mipmap_lod_figure ARGS --quantity level --max 8)
mipmap_figure(OUTPUT 03_mipmap_level_ground_trilinear.png SCENE ground_trilinear.json
              TOOL mipmap_lod_figure ARGS --quantity level --max 8)
mipmap_figure(OUTPUT 03_mipmap_probes_ground_aniso16.png SCENE ground_aniso16.json
              TOOL mipmap_lod_figure ARGS --quantity probes)

add_custom_target(slides_mipmap DEPENDS ${mipmap_figures})
add_dependencies(slides slides_mipmap)
