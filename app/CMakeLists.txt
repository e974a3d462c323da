# SPDX-License-Identifier: MIT
palpate_glob_sources(app_sources ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(palpate ${app_sources})
target_link_libraries(palpate PRIVATE palpate_ui)
palpate_set_warnings(palpate)
install(TARGETS palpate RUNTIME DESTINATION bin)
if(PALPATE_SANITIZE)
  # The sanitizer build's app is run by the GUI tests (tst_recovery) and must exit as cleanly as they do: keeps
  # Mesa's DRI driver mapped until LeakSanitizer has scanned it (see the file).
  target_sources(palpate PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizer/keepmodulesloaded.cpp)
endif()
