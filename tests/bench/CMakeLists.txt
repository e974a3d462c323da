# SPDX-License-Identifier: MIT
palpate_glob_sources(bench_sources ${CMAKE_CURRENT_SOURCE_DIR})
if(bench_sources)
  add_executable(palpate-bench ${bench_sources})
  target_link_libraries(palpate-bench PRIVATE palpate_ui)
  palpate_set_warnings(palpate-bench)
endif()
