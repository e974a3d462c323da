# SPDX-License-Identifier: MIT
# libFuzzer harnesses (clang only). Configure a separate build with
#   CC=clang CXX=clang++ cmake -B build-fuzz -DPALPATE_FUZZERS=ON -DPALPATE_BUILD_TESTS=OFF
# scripts/fuzz.sh does that and runs each harness for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PALPATE_FUZZERS needs clang (CXX=clang++)")
endif()

# One harness per reader: the same entry point the app uses (loadVolume), fed a file with the extension
# that selects that reader. fuzz_raw also takes the RAW import parameters from its input (rawfuzzinput.h);
# every fuzz_*.cpp here is one more harness (deformation state, TF JSON, ...).
set(loader_harnesses
  "raw|.raw" "scivis|_8x6x5_uint16.raw" "voreen_dat|.dat" "den|.den" "nrrd|.nrrd" "nhdr|.nhdr"
  "nifti|.nii" "nifti_gz|.nii.gz" "dicom|.dcm")
foreach(entry IN LISTS loader_harnesses)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 ext)
  add_executable(fuzz_${name} fuzzvolumeloader.cpp fuzzinput.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE PALPATE_FUZZ_EXTENSION="${ext}")
  if(name STREQUAL "raw")
    target_compile_definitions(fuzz_${name} PRIVATE PALPATE_FUZZ_RAW)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE palpate_core)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

file(GLOB other_harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src IN LISTS other_harnesses)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} fuzzinput.cpp)
  target_link_libraries(${name} PRIVATE palpate_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
