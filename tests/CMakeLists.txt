# SPDX-License-Identifier: MIT
# Every tests/<label>/tst_<name>.cpp is one QtTest executable and one CTest test carrying that label.
# Each label links the lowest layer its tests need: unit/integration -> core, gl -> render, gui -> ui.
# Helper sources shared by tests live in tests/common/.
# Helpers named render*/gui* need GL or widgets and go into palpate_testcommon_gui; the rest link core only.
palpate_glob_sources(test_common_sources ${CMAKE_CURRENT_SOURCE_DIR}/common)
set(test_common_gui_sources ${test_common_sources})
list(FILTER test_common_gui_sources INCLUDE REGEX "/common/(render|gui)[^/]*$")
list(FILTER test_common_sources EXCLUDE REGEX "/common/(render|gui)[^/]*$")
add_library(palpate_testcommon STATIC ${test_common_sources})
target_link_libraries(palpate_testcommon PUBLIC palpate_core Qt6::Test)
target_include_directories(palpate_testcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
palpate_set_warnings(palpate_testcommon)
add_library(palpate_testcommon_gui STATIC ${test_common_gui_sources} ${CMAKE_CURRENT_SOURCE_DIR}/common/README.md)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/common/README.md PROPERTIES HEADER_FILE_ONLY ON)
target_link_libraries(palpate_testcommon_gui PUBLIC palpate_testcommon palpate_ui Qt6::Test)
palpate_set_warnings(palpate_testcommon_gui)

set(PALPATE_TEST_TIMEOUT_unit 300)
set(PALPATE_TEST_TIMEOUT_integration 600)
set(PALPATE_TEST_TIMEOUT_gl 600)
set(PALPATE_TEST_TIMEOUT_gui 600)
# A test whose code, not its label's GL or widgets, needs a higher layer links it here (LodController is plain
# arithmetic that lives in render/).
set(PALPATE_TEST_LINKS_tst_lodcontroller palpate_render)

foreach(label unit integration gl gui)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/tst_*.cpp)
  foreach(src IN LISTS test_sources)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    if(label STREQUAL "gui")
      target_link_libraries(${name} PRIVATE palpate_ui palpate_testcommon_gui Qt6::Test)
    elseif(label STREQUAL "gl")
      target_link_libraries(${name} PRIVATE palpate_render palpate_testcommon_gui Qt6::Test)
    else()
      target_link_libraries(${name} PRIVATE palpate_core palpate_testcommon Qt6::Test)
    endif()
    if(DEFINED PALPATE_TEST_LINKS_${name})
      target_link_libraries(${name} PRIVATE ${PALPATE_TEST_LINKS_${name}})
    endif()
    if(PALPATE_SANITIZE AND label MATCHES "^(gl|gui)$")
      # Keeps Mesa's DRI driver mapped until LeakSanitizer has scanned it (see the file).
      target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/keepmodulesloaded.cpp)
    endif()
    target_compile_definitions(${name} PRIVATE
      PALPATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PALPATE_BINARY_DIR="${PROJECT_BINARY_DIR}")
    palpate_set_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    if(label STREQUAL "gui")
      # GUI tests share one X display: parallel ones steal each other's focus and window activation.
      set_tests_properties(${name} PROPERTIES RESOURCE_LOCK x_display)
    endif()
    # A QtTest run that skipped something and failed nothing is a skip, not a pass (QtTest exits 0 for it).
    # One that failed does not match and fails on its exit code, skips or not.
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${PALPATE_TEST_TIMEOUT_${label}}
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;PALPATE_APP=$<TARGET_FILE:palpate>"
      SKIP_REGULAR_EXPRESSION "Totals: [0-9]+ passed, 0 failed, [1-9][0-9]* skipped")
  endforeach()
endforeach()

# The tree matches .clang-format (scripts/format.sh applies it); a change that does not fails here, hence in CI.
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
set_tests_properties(format PROPERTIES LABELS unit)

add_subdirectory(bench)
