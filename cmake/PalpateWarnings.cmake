# SPDX-License-Identifier: MIT
# palpate_set_warnings(target): the warning flags every Palpate target carries.
function(palpate_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -pedantic)
  if(PALPATE_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(PALPATE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(PALPATE_FUZZERS)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# palpate_glob_sources(out dir...): every .cpp/.h under the given folders. New files join their
# layer's target without editing CMake, so parallel work on one layer does not collide here.
function(palpate_glob_sources out)
  set(files)
  foreach(dir IN LISTS ARGN)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${dir}/*.cpp ${dir}/*.h)
    list(APPEND files ${found})
  endforeach()
  set(${out} ${files} PARENT_SCOPE)
endfunction()
