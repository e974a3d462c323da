# SPDX-License-Identifier: MIT
palpate_glob_sources(render_sources ${CMAKE_CURRENT_SOURCE_DIR})
add_library(palpate_render STATIC ${render_sources})
target_link_libraries(palpate_render PUBLIC palpate_core Qt6::Gui Qt6::OpenGL)
file(GLOB shader_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/shaders/*)
qt_add_resources(palpate_render "palpate_shaders"
  PREFIX "/shaders"
  BASE ${PROJECT_SOURCE_DIR}/resources/shaders
  FILES ${shader_files})
palpate_set_warnings(palpate_render)
