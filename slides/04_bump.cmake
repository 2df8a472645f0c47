# Lab 04's slide figures (slides/04_bump.md), rendered by the reference with `texel render`
# into ${CMAKE_BINARY_DIR}/slides/: `cmake --build --preset release --target slides`.
if(TARGET texel)
  set(bump_scenes ${PROJECT_SOURCE_DIR}/labs/04_bump/scenes)
  set(bump_figure_dir ${CMAKE_BINARY_DIR}/slides)
  set(bump_figures)

  # bump_figure(NAME SCENE WIDTH HEIGHT) -> slides/04_bump_NAME.png
  function(bump_figure name scene width height)
    set(output ${bump_figure_dir}/04_bump_${name}.png)
    add_custom_command(
      OUTPUT ${output}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${bump_figure_dir}
      COMMAND $<TARGET_FILE:texel> render ${bump_scenes}/${scene}.json --width ${width} --height ${height} -o ${output}
      DEPENDS texel ${bump_scenes}/${scene}.json
      COMMENT "Slide figure 04_bump_${name}.png"
      VERBATIM)
    set(bump_figures ${bump_figures} ${output} PARENT_SCOPE)
  endfunction()

  bump_figure(height height_noise 480 480)                  # the height map h(u, v)
  bump_figure(grazing grazing_plane 640 360)                # grazing light: where a tilt shows most
  bump_figure(mirrored normal_map_mirrored 640 320)         # handedness on a mirrored chart
  bump_figure(checker normal_map_checker 480 480)           # the decode: flat and tilted cells
  bump_figure(sphere normal_map_sphere 480 480)             # a normal map on a curved surface
  bump_figure(displace_grid displace_grid 640 360)          # the tessellation displacement moves

  add_custom_target(slides_04_bump DEPENDS ${bump_figures})
  add_dependencies(slides slides_04_bump)
endif()
