# SPDX-License-Identifier: MIT
palpate_glob_sources(ui_sources ${CMAKE_CURRENT_SOURCE_DIR})
add_library(palpate_ui STATIC ${ui_sources})
target_link_libraries(palpate_ui PUBLIC palpate_render Qt6::Widgets Qt6::OpenGLWidgets)
palpate_set_warnings(palpate_ui)
