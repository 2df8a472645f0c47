# Lab 01's slide figures (slides/01_uv_mapping.md), rendered by the reference with `texel render`
# into ${CMAKE_BINARY_DIR}/slides/: `cmake --build --preset release --target slides`.
if(TARGET texel)
  set(uv_mapping_scenes ${PROJECT_SOURCE_DIR}/labs/01_uv_mapping/scenes)
  set(uv_mapping_figure_dir ${CMAKE_BINARY_DIR}/slides)
  set(uv_mapping_figures)

  # uv_mapping_figure(NAME SCENE WIDTH HEIGHT) -> slides/01_uv_mapping_NAME.png
  function(uv_mapping_figure name scene width height)
    set(output ${uv_mapping_figure_dir}/01_uv_mapping_${name}.png)
    add_custom_command(
      OUTPUT ${output}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${uv_mapping_figure_dir}
      COMMAND $<TARGET_FILE:texel> render ${uv_mapping_scenes}/${scene}.json --width ${width} --height ${height}
              -o ${output}
      DEPENDS texel ${uv_mapping_scenes}/${scene}.json
      COMMENT "Slide figure 01_uv_mapping_${name}.png"
      VERBATIM)
    set(uv_mapping_figures ${uv_mapping_figures} ${output} PARENT_SCOPE)
  endfunction()

  uv_mapping_figure(sphere sphere_seam_poles 640 320)          # the parametrization: poles and seam
  uv_mapping_figure(interpolate interpolate_uv 480 360)        # per-vertex uv across triangles
  uv_mapping_figure(wrap_modes wrap_modes 900 300)             # repeat, mirrored, clamp, border
  uv_mapping_figure(magnify_nearest magnify_nearest 480 320)   # the knob, one side ...
  uv_mapping_figure(magnify_bilinear magnify_bilinear 480 320) # ... and the other
  uv_mapping_figure(nearest_vs_bilinear nearest_vs_bilinear 720 270)

  add_custom_target(slides_01_uv_mapping DEPENDS ${uv_mapping_figures})
  add_dependencies(slides slides_01_uv_mapping)
endif()
