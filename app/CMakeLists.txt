# SPDX-License-Identifier: MIT
palpate_glob_sources(app_sources ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(palpate ${app_sources})
target_link_libraries(palpate PRIVATE palpate_ui)
palpate_set_warnings(palpate)
install(TARGETS palpate RUNTIME DESTINATION bin)
