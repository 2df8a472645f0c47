file(GLOB TEXEL_APP_SOURCES CONFIGURE_DEPENDS *.cpp)
if(TEXEL_APP_SOURCES)
  add_executable(texel ${TEXEL_APP_SOURCES})
  target_link_libraries(texel PRIVATE texel_framework CLI11::CLI11)
endif()

# texel bench (apps/texel/bench_*): JSON output, the default scenes' folder, and the OpenGL
# cross-check (--vs-gl) only where glcheck's texel_gl exists, so texel builds without GL too.
if(TARGET texel)
  target_link_libraries(texel PRIVATE nlohmann_json::nlohmann_json)
  set_property(SOURCE bench_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               "TEXEL_BENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  if(TARGET texel_gl)
    target_link_libraries(texel PRIVATE texel_gl)
    set_property(SOURCE bench_gl.cpp APPEND PROPERTY COMPILE_DEFINITIONS TEXEL_BENCH_HAVE_GL=1)
    set_property(SOURCE bench_gl_cube.cpp APPEND PROPERTY COMPILE_DEFINITIONS TEXEL_BENCH_HAVE_GL=1)
  endif()
endif()
