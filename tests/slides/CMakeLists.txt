# The slide decks (label slides): one deck, built by the fixture test slides.build_deck, read as
# a file and opened in headless Chromium (slides_test.cpp). The decks need texel for their
# figures and pandoc (slides/CMakeLists.txt); without pandoc the tests fail and say so.
if(NOT TARGET texel)
  return()
endif()
find_program(PANDOC pandoc)
set(slides_test_deck 01_uv_mapping)  # a deck with figures of several sizes, tables and code

add_executable(slides_tests slides_test.cpp)
target_link_libraries(slides_tests PRIVATE GTest::gtest_main PkgConfig::STB texel_warnings)
set(slides_have_pandoc 0)
if(PANDOC)
  set(slides_have_pandoc 1)
endif()
texel_build_paths(slides_tests
  TEXEL_SLIDE_SOURCE "${PROJECT_SOURCE_DIR}/slides/${slides_test_deck}.md"
  TEXEL_SLIDE_DECK "${CMAKE_BINARY_DIR}/slides/${slides_test_deck}.html"
  TEXEL_SLIDES_SCRATCH "${CMAKE_CURRENT_BINARY_DIR}/scratch"
  TEXEL_HAVE_PANDOC "${slides_have_pandoc}")

# The deck is not part of the default build (the slides target builds every deck); this test
# builds the one the others open: its figures (a few renders) and one pandoc run.
if(PANDOC)
  add_test(NAME slides.build_deck
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target slides_deck_${slides_test_deck})
  set_tests_properties(slides.build_deck PROPERTIES FIXTURES_SETUP slides_deck LABELS slides TIMEOUT 300)
endif()
gtest_discover_tests(slides_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS "slides" FIXTURES_REQUIRED slides_deck TIMEOUT 120
  DISCOVERY_TIMEOUT 60)
