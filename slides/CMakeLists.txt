# Figures for the lecture slides, rendered by the reference, and the decks that show them:
# `cmake --build --preset release --target slides` writes both to build/<preset>/slides/. Each lab adds its figures in
# slides/NN_name.cmake (with add_custom_command / add_custom_target and add_dependencies(slides ...)).
# The figure tools are harness (cmake/harness_optimization.cmake); the reference they call is not.
texel_harness_optimization()
add_custom_target(slides)
file(GLOB TEXEL_SLIDE_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cmake)
foreach(fragment IN LISTS TEXEL_SLIDE_FRAGMENTS)
  include(${fragment})
endforeach()

# ---- the decks ---------------------------------------------------------------------------------
# Each slides/NN_name.md becomes build/<preset>/slides/NN_name.html, one self-contained file a
# lecturer can open in any browser with no network: pandoc's dzslides writer, with its script,
# the style of slides/deck.css and every figure (as a data: URI) inside the file. A deck is
# built after its lab's figures; a figure that is missing fails the build (--fail-if-warnings),
# so a deck never shows a broken image. tests/slides opens a deck in headless Chromium.
find_program(PANDOC pandoc)
file(GLOB TEXEL_SLIDE_DECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.md)
if(NOT PANDOC)
  message(STATUS "pandoc not found: the slides target renders the figures but no decks "
                 "(scripts/install-deps.sh installs it)")
elseif(TEXEL_SLIDE_DECKS)
  # pandoc 2.19 renamed --self-contained to --embed-resources --standalone (Debian 12 has 2.17).
  execute_process(COMMAND ${PANDOC} --version OUTPUT_VARIABLE pandoc_version_text ERROR_QUIET)
  string(REGEX MATCH "[0-9]+\\.[0-9]+(\\.[0-9]+)*" pandoc_version "${pandoc_version_text}")
  if(pandoc_version VERSION_LESS 2.19)
    set(pandoc_embed --self-contained)
  else()
    set(pandoc_embed --embed-resources --standalone)
  endif()

  # The figure targets the fragments above defined (slides_NN_name, or slides_name).
  get_property(slide_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  list(FILTER slide_targets INCLUDE REGEX "^slides_")

  set(deck_dir ${CMAKE_BINARY_DIR}/slides)
  foreach(deck IN LISTS TEXEL_SLIDE_DECKS)
    get_filename_component(stem ${deck} NAME_WE)
    string(REGEX REPLACE "^[0-9][0-9]_" "" lab ${stem})
    # The browser tab's title: the deck's first "# " heading.
    file(STRINGS ${deck} deck_title REGEX "^# " LIMIT_COUNT 1)
    string(REGEX REPLACE "^# +" "" deck_title "${deck_title}")
    if(deck_title STREQUAL "")
      set(deck_title ${stem})
    endif()
    # The figures the deck shows, ![...](NAME.png): rendered into ${deck_dir}, or, for a picture
    # that is not rendered, a file beside the deck in slides/.
    file(STRINGS ${deck} image_lines REGEX "!\\[[^]]*\\]\\([^)]+\\)")
    set(deck_figures)
    foreach(line IN LISTS image_lines)
      string(REGEX MATCHALL "!\\[[^]]*\\]\\([^)]+\\)" images "${line}")
      foreach(image IN LISTS images)
        string(REGEX REPLACE "^.*\\(([^) ]+).*$" "\\1" figure "${image}")
        if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${figure})
          list(APPEND deck_figures ${CMAKE_CURRENT_SOURCE_DIR}/${figure})
        else()
          list(APPEND deck_figures ${deck_dir}/${figure})
        endif()
      endforeach()
    endforeach()
    list(REMOVE_DUPLICATES deck_figures)

    set(html ${deck_dir}/${stem}.html)
    add_custom_command(
      OUTPUT ${html}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${deck_dir}
      COMMAND ${PANDOC} ${deck} --from markdown --to dzslides ${pandoc_embed} --fail-if-warnings
              --css ${CMAKE_CURRENT_SOURCE_DIR}/deck.css
              --include-after-body ${CMAKE_CURRENT_SOURCE_DIR}/deck-fit.html
              --resource-path ${deck_dir}:${CMAKE_CURRENT_SOURCE_DIR} --metadata "pagetitle=${deck_title}" -o ${html}
      DEPENDS ${deck} ${deck_figures} ${CMAKE_CURRENT_SOURCE_DIR}/deck.css
              ${CMAKE_CURRENT_SOURCE_DIR}/deck-fit.html
      COMMENT "Slide deck ${stem}.html"
      VERBATIM)
    add_custom_target(slides_deck_${stem} DEPENDS ${html})
    # After the lab's figure target; a deck whose lab has none waits for every figure target.
    set(figure_targets ${slide_targets})
    list(FILTER figure_targets INCLUDE REGEX "^slides_(${stem}|${lab})$")
    if(NOT figure_targets)
      set(figure_targets ${slide_targets})
    endif()
    if(figure_targets)
      add_dependencies(slides_deck_${stem} ${figure_targets})
    endif()
    add_dependencies(slides slides_deck_${stem})
  endforeach()
endif()
