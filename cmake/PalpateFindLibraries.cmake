# SPDX-License-Identifier: MIT
# Debian 12's NIFTIConfig.cmake points at /usr/lib/libznz.so.3.0.0, which the package installs under the
# multiarch directory instead, so the imported targets fail. Find the libraries directly.
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI_NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(NIFTI_NIFTIIO_LIBRARY niftiio REQUIRED)
find_library(NIFTI_ZNZ_LIBRARY znz REQUIRED)
add_library(palpate_nifti INTERFACE)
target_include_directories(palpate_nifti SYSTEM INTERFACE ${NIFTI_INCLUDE_DIR})
target_compile_definitions(palpate_nifti INTERFACE HAVE_ZLIB)
target_link_libraries(palpate_nifti INTERFACE ${NIFTI_NIFTI2_LIBRARY} ${NIFTI_NIFTIIO_LIBRARY} ${NIFTI_ZNZ_LIBRARY} ZLIB::ZLIB m)

# Teem's TeemLibraryDepends.cmake names a library path inside Debian's build tree; find it directly too.
find_path(TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(TEEM_LIBRARY teem REQUIRED)
add_library(palpate_teem INTERFACE)
target_include_directories(palpate_teem SYSTEM INTERFACE ${TEEM_INCLUDE_DIR})
target_link_libraries(palpate_teem INTERFACE ${TEEM_LIBRARY} ZLIB::ZLIB m)
