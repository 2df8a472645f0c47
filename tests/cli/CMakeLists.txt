# End-to-end tests of the texel command line: each runs the real binary in a scratch folder.
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE texel_framework GTest::gtest_main nlohmann_json::nlohmann_json)
texel_build_paths(cli_tests
  TEXEL_BINARY "$<TARGET_FILE:texel>"
  TEXEL_CLI_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data"
  TEXEL_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests texel)
gtest_discover_tests(cli_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS "cli"
  DISCOVERY_TIMEOUT 60)

# Every scene renders to the bytes of render_hashes.txt (render_hashes.sh says when to rewrite
# it). Release only: the pins are of the release build's arithmetic.
add_test(NAME cli.render_hashes_unchanged
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_hashes.sh $<TARGET_FILE:texel> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/render_hashes.txt)
set_tests_properties(cli.render_hashes_unchanged PROPERTIES LABELS "cli;no_asan")
